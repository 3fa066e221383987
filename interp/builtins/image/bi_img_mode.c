/* bi_img_mode: colour modes of the document (mode()), splitting images into
 * channel images and merging them (channels(), merge()), and single-colour
 * conversions between sRGB and CIELAB, CMYK, HSV and HSL
 * (runtime/image/colorspace.h). */
#include "bi_img.h"

#include "image/colorspace.h"

#include <math.h>
#include <string.h>

/* {====== Modes ======} */

/* mode()'s option arguments, by index, and the modes each belongs to. */
enum { M_COLORS = 1, M_DITHER, M_METHOD, M_THRESHOLD, M_CELL, M_ANGLE, M_GRAY, M_GCR, M_INKS };

/* Raise if option i was given for a mode it does not belong to. */
static void option_for(Interp *I, BiArgs *a, int i, CsModeKind k, unsigned modes, const char *which)
{
    if (a->given[i] && !(modes & (1u << k)))
        bi_arg_error(I, a, i, "this option belongs to mode %s, not \"%s\"", which, cs_mode_name(k));
}

#define BIT(k) (1u << (k))

static void mode_check_options(Interp *I, BiArgs *a, CsModeKind k)
{
    unsigned bitmap = BIT(CS_MODE_BITMAP), grayish = BIT(CS_MODE_GRAY) | bitmap | BIT(CS_MODE_DUOTONE);
    option_for(I, a, M_COLORS, k, BIT(CS_MODE_INDEXED), "\"indexed\"");
    option_for(I, a, M_DITHER, k, BIT(CS_MODE_INDEXED), "\"indexed\"");
    option_for(I, a, M_METHOD, k, bitmap, "\"bitmap\"");
    option_for(I, a, M_THRESHOLD, k, bitmap, "\"bitmap\"");
    option_for(I, a, M_CELL, k, bitmap, "\"bitmap\"");
    option_for(I, a, M_ANGLE, k, bitmap, "\"bitmap\"");
    option_for(I, a, M_GRAY, k, grayish, "\"gray\", \"bitmap\" or \"duotone\"");
    option_for(I, a, M_GCR, k, BIT(CS_MODE_CMYK), "\"cmyk\"");
    option_for(I, a, M_INKS, k, BIT(CS_MODE_DUOTONE), "\"duotone\"");
}

/* The two inks of duotone (argument M_INKS: a list of two colours). */
static void mode_inks(Interp *I, BiArgs *a, CsMode *m)
{
    if (!val_is(a->v[M_INKS], OBJ_LIST) || AS_LIST(a->v[M_INKS])->len != 2)
        bi_arg_error(I, a, M_INKS, "inks must be a list of two colours");
    for (int k = 0; k < 2; k++) {
        Value v = AS_LIST(a->v[M_INKS])->items[k];
        if (v.type != VAL_COLOR)
            bi_arg_error(I, a, M_INKS, "ink %d: colour expected, got %s", k + 1, val_type_name(v));
        img_color_rgb(I, v.as.color, m->ink[k]);
    }
}

static void mode_options(Interp *I, BiArgs *a, CsMode *m)
{
    if (a->given[M_COLORS])
        m->colors = img_int_in(I, a, M_COLORS, 2, 256);
    if (a->given[M_DITHER])
        m->dither = bi_bool(a, M_DITHER);
    if (a->given[M_METHOD]) {
        int b = cs_bitmap_from_name(bi_str(a, M_METHOD));
        if (b < 0)
            bi_arg_error(I, a, M_METHOD, "unknown bitmap method \"%s\" (use \"threshold\", "
                                         "\"ordered\", \"floyd-steinberg\" or \"halftone\")",
                         bi_str(a, M_METHOD));
        m->bitmap = (CsBitmap)b;
    }
    if (a->given[M_THRESHOLD])
        m->threshold = img_int_in(I, a, M_THRESHOLD, 0, 256);
    if (a->given[M_CELL])
        m->cell = img_num_in(I, a, M_CELL, 2, 256);
    if (a->given[M_ANGLE])
        m->angle = img_num_in(I, a, M_ANGLE, -3600, 3600);
    if (a->given[M_GRAY]) {
        static const char *const grays[] = {"rec601", "rec709", "linear"};
        m->gray = (CsGray)img_choice(I, a, M_GRAY, "gray", grays, 3);
    }
    if (a->given[M_GCR])
        m->gcr = img_num_in(I, a, M_GCR, 0, 100) / 100;
    if (a->given[M_INKS])
        mode_inks(I, a, m);
}

/* mode(name, options...): set the document's colour mode; returns its name
 * (mode() alone returns the current one). */
Value img_bi_mode(Interp *I, BiArgs *a)
{
    ImgDoc *d = img_doc(I);
    if (!a->given[0]) {
        for (int i = 1; i < a->n; i++)
            if (a->given[i])
                bi_arg_error(I, a, i, "options need a mode name");
        return val_cstr(I, cs_mode_name(d->mode.kind));
    }
    int k = cs_mode_from_name(bi_str(a, 0));
    if (k < 0)
        bi_arg_error(I, a, 0, "unknown mode \"%s\" (use \"rgb\", \"gray\", \"indexed\", "
                              "\"bitmap\", \"cmyk\", \"lab\", \"hsb\" or \"duotone\")", bi_str(a, 0));
    mode_check_options(I, a, (CsModeKind)k);
    CsMode m;
    cs_mode_defaults(&m, (CsModeKind)k);
    mode_options(I, a, &m);
    if (img_doc_set_mode(&I->rs, d, &m) != RS_OK)
        img_fail(I, RS_ERR);
    return val_cstr(I, cs_mode_name(m.kind));
}

/* {====== Channels ======} */

/* The channel space of argument i, or the document mode's when not given. */
static const char *const space_names[] = {"rgb", "gray", "cmyk", "lab", "hsb", "hsl"};

static CsSpace space_arg(Interp *I, BiArgs *a, int i)
{
    const char *const *names = space_names;
    if (!a->given[i] || a->v[i].type == VAL_NIL)
        return cs_mode_space(img_doc(I)->mode.kind);
    if (strcmp(bi_str(a, i), "hsv") == 0)
        return CS_SPACE_HSB;
    return (CsSpace)img_choice(I, a, i, "space", names, 6);
}

/* The black generation of the document's mode (1 unless it is cmyk). */
static double doc_gcr(Interp *I)
{
    const ImgDoc *d = img_doc(I);
    return d->mode.kind == CS_MODE_CMYK ? d->mode.gcr : 1;
}

/* channels(img, space:, alpha:): a list of gray channel images. */
Value img_bi_channels(Interp *I, BiArgs *a)
{
    CsSpace sp = space_arg(I, a, 1);
    double gcr = doc_gcr(I);
    RsImage *own = NULL; /* the composite: nothing below raises before it is freed */
    if (!a->given[0] && !(own = img_doc_composite(&I->rs, img_doc(I))))
        img_fail(I, RS_ERR);
    const RsImage *src = own ? own : img_arg(I, a, 0);
    RsImage *out[5];
    int n;
    int rc = cs_split(&I->rs, src, sp, gcr, bi_bool(a, 2), out, &n);
    rs_image_free(&I->rs, own);
    if (rc != RS_OK)
        img_fail(I, rc);
    img_orphans_push(I, out, n);
    return img_orphans_list(I);
}

/* merge(channels, space:): one image from channel images. */
Value img_bi_merge(Interp *I, BiArgs *a)
{
    CsSpace sp = space_arg(I, a, 1);
    ObjList *l = AS_LIST(a->v[0]);
    int want = cs_space_channels(sp);
    if (l->len != want && l->len != want + 1)
        bi_arg_error(I, a, 0, "space \"%s\" needs %d channel images (or %d with alpha), got %d",
                     space_names[sp], want, want + 1, l->len);
    RsImage *ch[5];
    for (int i = 0; i < l->len; i++) {
        BgiImage *b = bi_image_of(l->items[i]);
        if (!b)
            bi_arg_error(I, a, 0, "item %d: image expected, got %s", i + 1,
                         val_type_name(l->items[i]));
        if (b->w != bi_image_of(l->items[0])->w || b->h != bi_image_of(l->items[0])->h)
            bi_arg_error(I, a, 0, "item %d is %dx%d, the first is %dx%d", i + 1, b->w, b->h,
                         bi_image_of(l->items[0])->w, bi_image_of(l->items[0])->h);
        ch[i] = b->rgba;
    }
    RsImage *im = cs_merge(&I->rs, sp, ch, l->len);
    if (!im)
        img_fail(I, RS_ERR);
    return img_value(I, im);
}

/* {====== Single colours ======} */

/* A colour argument as sRGB in 0..1. */
static void rgb01(Interp *I, BiArgs *a, int i, double out[3])
{
    uint8_t rgb[3];
    img_rgb(I, a, i, rgb);
    for (int k = 0; k < 3; k++)
        out[k] = rgb[k] / 255.0;
}

/* A colour from sRGB in 0..1 (clamped, rounded to nearest). */
static Value color01(const double rgb[3])
{
    uint8_t b[3];
    for (int k = 0; k < 3; k++) {
        double v = rgb[k] != rgb[k] ? 0 : rgb[k] < 0 ? 0 : rgb[k] > 1 ? 1 : rgb[k];
        b[k] = (uint8_t)lround(v * 255);
    }
    Color c = {b[0], b[1], b[2], 255, COLOR_RGB};
    return val_color(c);
}

/* A tuple of n numbers rounded to 4 decimals (the formulas' constants have
 * 7 digits: white is L* = 100.0000039 unrounded; 1e-4 is far below what an
 * 8-bit colour can show), with -0 as 0. */
static Value nums(Interp *I, const double *v, int n)
{
    Value t = val_tuple(I, n);
    for (int k = 0; k < n; k++)
        AS_TUPLE(t)->items[k] = val_num(round(v[k] * 1e4) / 1e4 + 0.0);
    return t;
}

static double finite_arg(Interp *I, BiArgs *a, int i)
{
    double v = bi_num(a, i);
    if (!isfinite(v))
        bi_arg_error(I, a, i, "number must be finite, got %g", v);
    return v;
}

Value img_bi_rgb_to_lab(Interp *I, BiArgs *a)
{
    double rgb[3], lab[3];
    rgb01(I, a, 0, rgb);
    cs_rgb_to_lab(rgb, lab);
    return nums(I, lab, 3);
}

Value img_bi_lab_to_rgb(Interp *I, BiArgs *a)
{
    double lab[3] = {img_num_in(I, a, 0, 0, 100), finite_arg(I, a, 1), finite_arg(I, a, 2)}, rgb[3];
    cs_lab_to_rgb(lab, rgb);
    return color01(rgb);
}

Value img_bi_rgb_to_cmyk(Interp *I, BiArgs *a)
{
    double rgb[3], cmyk[4];
    rgb01(I, a, 0, rgb);
    cs_rgb_to_cmyk(rgb, img_num_in(I, a, 1, 0, 100) / 100, cmyk);
    for (int k = 0; k < 4; k++)
        cmyk[k] *= 100;
    return nums(I, cmyk, 4);
}

Value img_bi_cmyk_to_rgb(Interp *I, BiArgs *a)
{
    double cmyk[4], rgb[3];
    for (int k = 0; k < 4; k++)
        cmyk[k] = img_num_in(I, a, k, 0, 100) / 100;
    cs_cmyk_to_rgb(cmyk, rgb);
    return color01(rgb);
}

Value img_bi_rgb_to_hsv(Interp *I, BiArgs *a)
{
    double rgb[3], hsv[3];
    rgb01(I, a, 0, rgb);
    cs_rgb_to_hsv(rgb, hsv);
    return nums(I, hsv, 3);
}

Value img_bi_rgb_to_hsl(Interp *I, BiArgs *a)
{
    double rgb[3], hsl[3];
    rgb01(I, a, 0, rgb);
    cs_rgb_to_hsl(rgb, hsl);
    return nums(I, hsl, 3);
}

Value img_bi_hsl_to_rgb(Interp *I, BiArgs *a)
{
    double h = fmod(finite_arg(I, a, 0), 360);
    double hsl[3] = {h < 0 ? h + 360 : h, img_num_in(I, a, 1, 0, 1), img_num_in(I, a, 2, 0, 1)};
    double rgb[3];
    cs_hsl_to_rgb(hsl, rgb);
    return color01(rgb);
}
