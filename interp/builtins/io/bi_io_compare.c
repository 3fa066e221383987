/* bi_io_compare: compare(a, b, ...) over runtime/image/compare, and the
 * option and figure conversions grading specs share (see bi_compare.h). */
#include "bi_compare.h"

#include "builtins/bi_image.h"
#include "bi_io_priv.h"

#include <math.h>
#include <string.h>

/* {====== Options ======} */

static double limit_arg(Interp *I, BiArgs *a, int i, double none)
{
    if (!a->given[i] && a->v[i].type == VAL_NIL)
        return none;
    double d = bi_num(a, i);
    if (!(d >= 0) || isinf(d))
        bi_arg_error(I, a, i, "a limit must be a finite number >= 0, got %g", d);
    return d;
}

static void region_arg(Interp *I, BiArgs *a, int i, CmpOpts *o)
{
    if (a->v[i].type == VAL_NIL)
        return;
    ObjList *l = AS_LIST(a->v[i]);
    double v[4];
    for (int k = 0; k < 4 && k < l->len; k++)
        v[k] = l->items[k].type == VAL_NUM ? l->items[k].as.num : NAN;
    if (l->len != 4 || !(fabs(v[0]) < 1e9 && fabs(v[1]) < 1e9 && v[2] >= 1 && v[2] < 1e9 &&
                         v[3] >= 1 && v[3] < 1e9))
        bi_arg_error(I, a, i, "the region must be [x, y, w, h] with w and h >= 1");
    o->has_region = true;
    o->rx = (int)floor(v[0]), o->ry = (int)floor(v[1]);
    o->rw = (int)floor(v[2]), o->rh = (int)floor(v[3]);
}

void bi_compare_args(Interp *I, BiArgs *a, int f, CmpOpts *o, CmpLimits *l)
{
    cmp_opts_init(o);
    cmp_limits_init(l);
    o->threshold = bi_num(a, f);
    if (!(o->threshold >= 0 && o->threshold <= 1))
        bi_arg_error(I, a, f, "the threshold must be between 0 and 1, got %g", o->threshold);
    o->shift = bi_int(I, a, f + 1);
    if (o->shift < 0 || o->shift > CMP_MAX_SHIFT)
        bi_arg_error(I, a, f + 1, "the shift must be between 0 and %d, got %d", CMP_MAX_SHIFT,
                     o->shift);
    o->include_aa = bi_bool(a, f + 2);
    region_arg(I, a, f + 3, o);
    if (a->v[f + 4].type != VAL_NIL)
        o->mask = bi_image_arg(I, a, f + 4)->rgba;
    if (a->v[f + 5].type != VAL_NIL) {
        Color c = bi_color(a, f + 5);
        o->has_color = true;
        o->color[0] = c.r, o->color[1] = c.g, o->color[2] = c.b, o->color[3] = c.a;
    }
    l->exact = bi_bool(a, f + 6);
    l->max_diff = (int64_t)limit_arg(I, a, f + 7, 0);
    l->max_diff_ratio = limit_arg(I, a, f + 8, -1);
    l->max_mae = limit_arg(I, a, f + 9, -1);
    l->min_psnr = limit_arg(I, a, f + 10, -1);
    l->min_ssim = limit_arg(I, a, f + 11, -1);
    l->delays = bi_bool(a, f + 12);
    /* no differing pixel is the verdict only when no other limit is given */
    bool other = l->exact || l->max_diff_ratio >= 0 || l->max_mae >= 0 || l->min_psnr >= 0 ||
                 l->min_ssim >= 0;
    if (other && !a->given[f + 7])
        l->max_diff = -1;
    if (l->min_ssim > 1)
        bi_arg_error(I, a, f + 11, "SSIM is at most 1, got %g", l->min_ssim);
}

/* {====== Figures ======} */

Value bi_compare_record(Interp *I, CmpAnim *an, const CmpLimits *l)
{
    const CmpResult *t = &an->total;
    Value diff = val_nil();
    if (t->diff) {   /* first: once a value, nothing can leak it */
        RsImage *d = an->total.diff;
        an->total.diff = NULL;
        diff = bi_image_from_rgba(I, d);
    }
    char why[160];
    bool ok = cmp_passes(an, l, why, sizeof why);
    Value mae = val_list(I, 4);
    for (int k = 0; k < 4; k++)
        val_list_push(I, AS_LIST(mae), val_num(t->mae[k]));
    Value bbox = val_nil();
    if (t->bw > 0) {
        bbox = val_list(I, 4);
        int b[4] = {t->bx, t->by, t->bw, t->bh};
        for (int k = 0; k < 4; k++)
            val_list_push(I, AS_LIST(bbox), val_num(b[k]));
    }
    static const char *const names[] = {
        "match", "why", "same_size", "exact", "frames", "pixels", "changed", "differing",
        "antialiased", "shifted", "ratio", "mae", "mae_rgb", "max_delta", "psnr", "ssim",
        "ssim_min", "bbox", "diff"};
    Value vals[19] = {
        val_bool(ok), ok ? val_nil() : val_cstr(I, why), val_bool(an->same_size),
        val_bool(t->exact), val_num(an->frames_b), val_num((double)t->pixels),
        val_num((double)t->changed), val_num((double)t->differing),
        val_num((double)t->antialiased), val_num((double)t->shifted),
        val_num(t->pixels > 0 ? (double)t->differing / (double)t->pixels : 0), mae,
        val_num(t->mae_rgb), val_num(t->max_delta), val_num(t->psnr), val_num(t->ssim),
        val_num(t->ssim_min), bbox, diff};
    return val_record(I, 19, names, vals);
}

/* {====== compare() ======} */

static void compare_fail(Interp *I, CmpAnim *an, int rc)
{
    cmp_anim_free(&I->rs, an);
    interp_rs_fail(I, rc);
}

static void free_bytes(Interp *I, void *p)
{
    rs_free(&I->rs, p);
}

/* Two file names: their bytes read through the file funnel (the sandbox's
 * rules and the lookup hold), compared as files (GIFs frame by frame). */
static void compare_paths(Interp *I, BiArgs *a, const CmpOpts *o, CmpAnim *an)
{
    size_t na, nb;
    unsigned char *da = bi_read_arg(I, a, 0, IMG_LOAD_MAX_FILE, "read", &na);
    interp_hold(I, da, free_bytes);   /* freed if the second read raises */
    unsigned char *db = bi_read_arg(I, a, 1, IMG_LOAD_MAX_FILE, "read", &nb);
    int rc = cmp_mems(&I->rs, da, na, bi_str(a, 0), db, nb, bi_str(a, 1), o, an);
    rs_free(&I->rs, db);
    rs_free(&I->rs, da);
    interp_release(I);
    if (rc == RS_ERR)
        interp_raise(I, 74, a->call, "compare: %s", I->rs.err);
    if (rc != RS_OK)
        interp_rs_fail(I, rc);
}

static BgiImage *image_or_file(Interp *I, BiArgs *a, int i)
{
    if (a->v[i].type != VAL_OBJ || a->v[i].as.obj->type != OBJ_STR)
        return bi_image_arg(I, a, i);
    size_t n;
    unsigned char *data = bi_read_arg(I, a, i, IMG_LOAD_MAX_FILE, "read", &n);
    RsImage *im = img_load_mem(&I->rs, data, n, bi_str(a, i), NULL);
    rs_free(&I->rs, data);
    if (!im)
        interp_raise(I, 74, a->node[i], "compare: %s", I->rs.err);
    Value v = bi_image_from_rgba(I, im);
    a->v[i] = v;   /* an argument slot keeps it reachable */
    return bi_image_of(v);
}

/* compare(a, b, ...): how alike two images (or two image files) are. */
Value bi_compare(Interp *I, BiArgs *a)
{
    CmpOpts o;
    CmpLimits l;
    bi_compare_args(I, a, 2, &o, &l);
    o.want_ssim = true;
    o.want_diff = bi_bool(a, 2 + BI_COMPARE_NOPTS);
    CmpAnim an;
    cmp_anim_init(&an);
    bool files = a->v[0].type == VAL_OBJ && a->v[0].as.obj->type == OBJ_STR &&
                 a->v[1].type == VAL_OBJ && a->v[1].as.obj->type == OBJ_STR;
    if (files) {
        compare_paths(I, a, &o, &an);
    } else {
        BgiImage *x = image_or_file(I, a, 0), *y = image_or_file(I, a, 1);
        if (o.mask && (o.mask->w != x->w || o.mask->h != x->h))
            bi_arg_error(I, a, 6, "the mask is %dx%d but the images are %dx%d", o.mask->w,
                         o.mask->h, x->w, x->h);
        interp_steps(I, (uint64_t)x->w * (uint64_t)x->h / 64);
        int rc = cmp_anim_frame(&I->rs, &an, x->rgba, 0, y->rgba, 0, &o);
        if (rc != RS_OK)
            compare_fail(I, &an, rc);
        cmp_anim_end(&an);
    }
    return bi_compare_record(I, &an, &l);
}
