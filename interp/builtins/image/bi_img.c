/* bi_img: the image-editing language (bi_img.h): the domain state, shared
 * helpers, loading and drawing images, image values, layers, masks,
 * adjustment layers, layer styles, selections, fade, and the domain's table
 * (whose other rows live in bi_img_adjust.c, bi_img_filter.c and
 * bi_img_mode.c). docs/lang/image.md is the user's reference. */
#include "bi_img.h"

#include "image/blend.h"
#include "eval.h"
#include "resolve.h"
#include "codec/load.h"
#include "image/resample.h"
#include "image/select.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* {====== State ======} */

int bi_img_init(Interp *I)
{
    I->img = NULL; /* created on first use */
    return 0;
}

static void fade_clear(Interp *I, BiImg *st)
{
    rs_image_free(&I->rs, st->fade_before);
    rs_image_free(&I->rs, st->fade_sel);
    st->fade_before = st->fade_sel = NULL;
    st->fade_doc = NULL;
    st->fade_layer = NULL;
}

static void orphans_free(Interp *I, BiImg *st)
{
    for (int i = 0; i < st->norphan; i++)
        rs_image_free(&I->rs, st->orphan[i]);
    st->norphan = 0;
}

/* Room for n more orphans; false when out of memory. */
static bool orphans_reserve(Interp *I, BiImg *st, int n)
{
    if (st->norphan + n <= st->caporphan)
        return true;
    int cap = st->norphan + n < 16 ? 16 : st->norphan + n;
    RsImage **p = rs_realloc(&I->rs, st->orphan, sizeof(RsImage *) * (size_t)cap);
    if (!p)
        return false;
    st->orphan = p;
    st->caporphan = cap;
    return true;
}

void bi_img_free(Interp *I)
{
    BiImg *st = I->img;
    if (!st)
        return;
    rs_image_free(&I->rs, st->sel);
    fade_clear(I, st);
    orphans_free(I, st);
    rs_free(&I->rs, st->orphan);
    for (int i = 0; i < st->nscope; i++)
        rs_image_free(&I->rs, st->scope[i].start);
    rs_free(&I->rs, st);
    I->img = NULL;
}

void bi_img_mark(Interp *I)
{
    (void)I; /* the state holds no Values */
}

BiImg *img_state(Interp *I)
{
    if (!I->img) {
        I->img = rs_calloc(&I->rs, 1, sizeof(BiImg));
        if (!I->img)
            interp_rs_fail(I, RS_ERR);
    }
    return I->img;
}

/* {====== Block scopes ======} */

static bool scope_alive(const Interp *I, const ImgScope *s)
{
    return s->sp < I->sp && I->stack[s->sp].type == VAL_OBJ && I->stack[s->sp].as.obj == s->marker;
}

/* Index of layer pointer l in d, or -1 (pointers are only compared). */
static int layer_index(const ImgDoc *d, const ImgLayer *l)
{
    for (int i = 0; l && i < d->nlayers; i++)
        if (d->layers[i] == l)
            return i;
    return -1;
}

/* Put back the layer that was current before a block, if it still exists. */
static void restore_current(Interp *I, ImgDoc *d, const ImgLayer *prev)
{
    int i = layer_index(d, prev);
    if (i >= 0)
        img_doc_set_current(&I->rs, d, i);
}

/* End a mask block's temporary layer (after an error, or once its pixels
 * were turned into the mask). */
static void drop_temp_layer(Interp *I, ImgScope *s)
{
    if (I->doc && I->doc == s->doc) {
        int t = layer_index(I->doc, s->temp);
        if (t >= 0)
            img_doc_remove(&I->rs, I->doc, t);
        restore_current(I, I->doc, s->prev);
    }
}

/* Scopes whose block was left by an error: clean up after them. */
static void scopes_sweep(Interp *I, BiImg *st)
{
    while (st->nscope > 0 && !scope_alive(I, &st->scope[st->nscope - 1])) {
        ImgScope *s = &st->scope[--st->nscope];
        if (s->kind == IMG_SCOPE_MASK)
            drop_temp_layer(I, s);
        else if (I->doc && I->doc == s->doc)
            restore_current(I, I->doc, s->prev);
        if (s->kind == IMG_SCOPE_ADJUST)
            st->nrec = 0;
        rs_image_free(&I->rs, s->start);
        s->start = NULL;
    }
}

/* Open a scope: push a fresh marker object (popped by scope_close). */
static ImgScope *scope_open(Interp *I, int kind)
{
    BiImg *st = img_state(I);
    if (st->nscope >= IMG_MAX_SCOPES)
        bi_error(I, "layer, mask and adjustment blocks nest at most %d deep", IMG_MAX_SCOPES);
    Value marker = val_list(I, 0);
    interp_push(I, marker);
    ImgScope *s = &st->scope[st->nscope++];
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->sp = I->sp - 1;
    s->marker = marker.as.obj;
    s->doc = I->doc;
    return s;
}

static void scope_close(Interp *I)
{
    BiImg *st = img_state(I);
    ImgScope *s = &st->scope[--st->nscope];
    rs_image_free(&I->rs, s->start);
    s->start = NULL;
    interp_popn(I, 1);
}

/* The innermost live scope of a kind, or NULL. */
static ImgScope *scope_top(Interp *I, int kind)
{
    BiImg *st = img_state(I);
    scopes_sweep(I, st);
    if (st->nscope > 0 && st->scope[st->nscope - 1].kind == kind)
        return &st->scope[st->nscope - 1];
    return NULL;
}

/* Whether any live scope is of a kind. */
static bool scope_any(Interp *I, int kind)
{
    BiImg *st = img_state(I);
    scopes_sweep(I, st);
    for (int i = 0; i < st->nscope; i++)
        if (st->scope[i].kind == kind)
            return true;
    return false;
}

/* {====== Shared helpers ======} */

ImgDoc *img_doc(Interp *I)
{
    ImgDoc *d = interp_doc(I);
    BiImg *st = img_state(I);
    scopes_sweep(I, st);
    if (st->sel && (st->sel->w != d->w || st->sel->h != d->h)) {
        rs_image_free(&I->rs, st->sel); /* from a canvas of another size */
        st->sel = NULL;
    }
    orphans_free(I, st);
    return d;
}

const RsImage *img_selection(Interp *I)
{
    img_doc(I);
    return I->img->sel;
}

ImgLayer *img_target(Interp *I)
{
    ImgDoc *d = img_doc(I);
    ImgLayer *l = d->layers[d->current];
    if (!l->img)
        bi_error(I, "'%s' is an adjustment layer, which has no pixels (draw on its mask with "
                    "mask(\"%s\") { ... })", l->name, l->name);
    return l;
}

_Noreturn void img_fail(Interp *I, int rc)
{
    if (rc == RS_ERR) {
        /* drop a leading "op: " of the runtime's message */
        char *e = I->rs.err, *colon = strstr(e, ": ");
        size_t n = colon ? (size_t)(colon - e) : 0;
        if (colon && n < 24 && strspn(e, "abcdefghijklmnopqrstuvwxyz_ &/-") == n)
            memmove(e, colon + 2, strlen(colon + 2) + 1);
    }
    interp_rs_fail(I, rc);
}

double img_num_in(Interp *I, BiArgs *a, int i, double lo, double hi)
{
    double v = bi_num(a, i);
    if (!(v >= lo && v <= hi))
        bi_arg_error(I, a, i, "must be between %g and %g, got %g", lo, hi, v);
    return v;
}

int img_int_in(Interp *I, BiArgs *a, int i, int lo, int hi)
{
    double v = bi_num(a, i);
    if (!(v >= lo && v <= hi))
        bi_arg_error(I, a, i, "must be between %d and %d, got %g", lo, hi, v);
    return (int)bi_to_int(v);
}

void img_color_rgb(Interp *I, Color c, uint8_t rgb[3])
{
    if (c.index != COLOR_RGB) {
        memcpy(rgb, interp_doc(I)->pal.rgb[c.index & 15], 3);
        return;
    }
    rgb[0] = c.r, rgb[1] = c.g, rgb[2] = c.b;
}

void img_rgb(Interp *I, BiArgs *a, int i, uint8_t rgb[3])
{
    img_color_rgb(I, bi_color(a, i), rgb);
}

int img_choice(Interp *I, BiArgs *a, int i, const char *what, const char *const *names, int n)
{
    const char *s = bi_str(a, i);
    for (int k = 0; k < n; k++)
        if (strcmp(s, names[k]) == 0)
            return k;
    StrBuf *b = interp_scratch(I);
    for (int k = 0; k < n; k++)
        sb_printf(b, "%s\"%s\"", k == 0 ? "" : k == n - 1 ? " or " : ", ", names[k]);
    bi_arg_error(I, a, i, "%s must be %s, got \"%s\"", what, b->s, s);
}

Value img_value(Interp *I, RsImage *im)
{
    return bi_image_from_rgba(I, im);
}



void img_orphans_push(Interp *I, RsImage **ims, int n)
{
    BiImg *st = I->img;
    if (!st || !orphans_reserve(I, st, n)) {
        for (int i = 0; i < n; i++)
            rs_image_free(&I->rs, ims[i]);
        interp_rs_fail(I, RS_ERR);
    }
    for (int i = 0; i < n; i++)
        st->orphan[st->norphan++] = ims[i];
}

Value img_orphans_list(Interp *I)
{
    BiImg *st = img_state(I);
    Value list = val_list(I, st->norphan);
    while (st->norphan > 0) {
        RsImage *im = st->orphan[0];
        memmove(st->orphan, st->orphan + 1, sizeof(RsImage *) * (size_t)--st->norphan);
        val_list_push(I, AS_LIST(list), img_value(I, im));
    }
    return list;
}

const RsImage *img_arg(Interp *I, BiArgs *a, int i)
{
    return bi_image_arg(I, a, i)->rgba;
}

/* "no layer named 'x' (layers: a, b)". */
static _Noreturn void no_layer(Interp *I, BiArgs *a, int i, const ImgDoc *d, const char *name)
{
    StrBuf *b = interp_scratch(I);
    for (int k = 0; k < d->nlayers; k++)
        sb_printf(b, "%s%s", k ? ", " : "", d->layers[k]->name);
    bi_arg_error(I, a, i, "no layer named '%s' (layers: %s)", name, b->s);
}

ImgLayer *img_layer_arg(Interp *I, BiArgs *a, int i)
{
    ImgDoc *d = img_doc(I);
    if (!a->given[i] || a->v[i].type == VAL_NIL)
        return d->layers[d->current];
    int k = img_doc_find(d, bi_str(a, i));
    if (k < 0)
        no_layer(I, a, i, d, bi_str(a, i));
    return d->layers[k];
}

/* Index of the layer of argument i (the current layer if not given). */
static int layer_arg_index(Interp *I, BiArgs *a, int i)
{
    ImgDoc *d = img_doc(I);
    return layer_index(d, img_layer_arg(I, a, i));
}

/* FNV-1a of an image's pixels (for fade()'s "changed since" check). */
static uint64_t image_hash(const RsImage *im)
{
    uint64_t h = 1469598103934665603ull;
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < 4 * im->w; x++)
            h = (h ^ p[x]) * 1099511628211ull;
    }
    return h;
}

/* Pixels that an operation changed lose their palette index, so that
 * setpalette does not paint them back. */
static void drop_changed_index(Interp *I, const ImgDoc *d, ImgLayer *l, const RsImage *before)
{
    if (!l->index && l->index_fill == RS_NOINDEX)
        return;
    if (img_layer_index(&I->rs, d, l) != RS_OK)
        interp_rs_fail(I, RS_ERR);
    for (int y = 0; y < d->h; y++) {
        const uint8_t *p = rs_px(l->img, 0, y), *q = rs_px(before, 0, y);
        uint8_t *ix = l->index + (size_t)y * (size_t)d->w;
        for (int x = 0; x < d->w; x++)
            if (memcmp(p + 4 * x, q + 4 * x, 4) != 0)
                ix[x] = RS_NOINDEX;
    }
}

/* Run op on img inside sel, or (boxed) on views of the selection's bounding
 * box, so that the op's geometry (centre, cells, edges) is the box's. */
static int run_op(RsCtx *ctx, RsImage *img, const RsImage *sel, ImgOpFn op, const void *ud,
                  bool boxed)
{
    int x0, y0, x1, y1;
    if (!boxed || !sel)
        return op(ctx, img, sel, ud);
    if (!img_sel_bounds(sel, &x0, &y0, &x1, &y1))
        return RS_OK; /* nothing selected */
    RsImage *v = rs_image_view(ctx, img, x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    RsImage *sv = v ? rs_image_view(ctx, sel, x0, y0, x1 - x0 + 1, y1 - y0 + 1) : NULL;
    int rc = sv ? op(ctx, v, sv, ud) : RS_ERR;
    rs_image_free(ctx, sv);
    rs_image_free(ctx, v);
    return rc;
}

/* Can fade() still be called? Only if some source mentions it, or at the
 * prompt (where the next line is not known yet): a script's text is all
 * known before it runs. */
static bool fade_possible(const Interp *I)
{
    for (const Source *s = I->sources; s; s = s->next)
        if (strcmp(s->name, "<repl>") == 0 || strstr(s->text, "fade"))
            return true;
    return false;
}

/* Does any pixel of layer l carry a palette index? */
static bool has_index(const ImgDoc *d, const ImgLayer *l)
{
    size_t n = (size_t)d->w * (size_t)d->h;
    if (!l->index)
        return l->index_fill != RS_NOINDEX;
    for (size_t i = 0; i < n; i++)
        if (l->index[i] != RS_NOINDEX)
            return true;
    return false;
}

/* The layer as it was before an operation is kept for fade() and to find
 * the pixels that lose their palette index; a run that needs neither skips
 * the copy (a whole layer of memory and time). */
static void run_layer(Interp *I, ImgOpFn op, const void *ud, bool boxed)
{
    ImgLayer *l = img_target(I);
    ImgDoc *d = I->doc;
    BiImg *st = I->img;
    const RsImage *sel = st->sel;
    bool fade = fade_possible(I);
    fade_clear(I, st);
    if (fade || has_index(d, l)) {
        st->fade_before = rs_image_clone(&I->rs, l->img);
        if (!st->fade_before || (fade && sel && !(st->fade_sel = rs_image_clone(&I->rs, sel)))) {
            fade_clear(I, st);
            interp_rs_fail(I, RS_ERR);
        }
    }
    int rc = run_op(&I->rs, l->img, sel, op, ud, boxed);
    if (st->fade_before)
        drop_changed_index(I, d, l, st->fade_before);
    if (rc != RS_OK || !fade) {
        fade_clear(I, st);
        if (rc != RS_OK)
            img_fail(I, rc);
        return;
    }
    st->fade_doc = d;
    st->fade_layer = l;
    st->fade_hash = image_hash(l->img);
}

void img_run(Interp *I, ImgOpFn op, const void *ud)
{
    run_layer(I, op, ud, false);
}

void img_run_boxed(Interp *I, ImgOpFn op, const void *ud)
{
    run_layer(I, op, ud, true);
}

/* Check an adjustment's parameters by applying it to a tiny image. */
static void adjust_check(Interp *I, const AdjOp *op)
{
    static const uint8_t gray[4] = {128, 128, 128, 255};
    RsImage *t = rs_image_new(&I->rs, 2, 2, gray);
    if (!t)
        interp_rs_fail(I, RS_ERR);
    int rc = adj_apply(&I->rs, t, NULL, op);
    rs_image_free(&I->rs, t);
    if (rc != RS_OK)
        img_fail(I, rc);
}

void img_adjust(Interp *I, const AdjOp *op)
{
    img_doc(I);
    BiImg *st = I->img;
    if (scope_top(I, IMG_SCOPE_ADJUST)) {
        adjust_check(I, op);
        if (st->nrec >= IMG_MAX_RECORD)
            bi_error(I, "an adjustment layer holds at most %d adjustments", IMG_MAX_RECORD);
        st->rec[st->nrec++] = *op;
        return;
    }
    img_run(I, adj_apply, op); /* adj_apply has the ImgOpFn shape */
}

/* {====== Loading ======} */

/* Loader limits from the interpreter's. */
static ImgLoadOpts load_opts(const Interp *I)
{
    ImgLoadOpts o;
    memset(&o, 0, sizeof o);
    o.max_side = I->lim.max_side;
    o.max_bytes = I->lim.max_pixel_bytes;
    return o;
}

/* load(path, frame): a PNG, GIF (one frame, composited) or JPEG file. */
static Value bi_load(Interp *I, BiArgs *a)
{
    int frame = a->given[1] ? bi_int(I, a, 1) : 0;
    if (frame < 0)
        bi_arg_error(I, a, 1, "frame must not be negative, got %d", frame);
    const char *path = bi_path_arg(I, a, 0, "load");
    ImgLoadOpts o = load_opts(I);
    RsImage *im = img_load_path(&I->rs, path, frame, NULL, &o); /* a PNG is streamed */
    if (!im)
        bi_io_fail(I, a->call);
    return img_value(I, im);
}

/* load_frames(path): every frame of a GIF (a list of images). */
static Value bi_load_frames(Interp *I, BiArgs *a)
{
    size_t n;
    unsigned char *data = bi_read_arg(I, a, 0, IMG_LOAD_MAX_FILE, "load", &n);
    ImgLoadOpts o = load_opts(I);
    ImgAnim *an = img_load_anim_mem(&I->rs, data, n, bi_str(a, 0), &o);
    rs_free(&I->rs, data);
    if (!an)
        bi_io_fail(I, a->call);
    BiImg *st = img_state(I);
    orphans_free(I, st);
    if (!orphans_reserve(I, st, an->nframes)) {
        img_anim_free(&I->rs, an);
        interp_rs_fail(I, RS_ERR);
    }
    for (int i = 0; i < an->nframes; i++) { /* the frames pass to the orphans */
        st->orphan[st->norphan++] = an->frames[i];
        an->frames[i] = NULL;
    }
    img_anim_free(&I->rs, an);
    return img_orphans_list(I);
}

/* {====== Drawing images ======} */

/* The current transform as x' = sx*x + tx, y' = sy*y + ty; raise if it
 * rotates, shears or mirrors. */
static void image_xform(Interp *I, double *sx, double *sy, double *tx, double *ty)
{
    bi_need_2d(I);
    const double *m = I->gs.xf;
    if (m[1] != 0 || m[3] != 0 || m[0] <= 0 || m[4] <= 0)
        bi_error(I, "images are drawn with translate and scale only (the current transform "
                    "rotates, shears or mirrors)");
    *sx = m[0], *sy = m[4], *tx = m[2], *ty = m[5];
}

static int parse_name(Interp *I, BiArgs *a, int i, int (*parse)(const char *), const char *what,
                      const char *choices)
{
    int k = parse(bi_str(a, i));
    if (k < 0)
        bi_arg_error(I, a, i, "unknown %s \"%s\" (use %s)", what, bi_str(a, i), choices);
    return k;
}

/* The box of image(): (x, y, w, h) in user units; w/h 0 = not given. */
typedef struct ImgBox {
    double x, y, w, h;
} ImgBox;

/* Where image() puts an iw x ih image. */
static ImgRect image_place(Interp *I, BiArgs *a, int iw, int ih, ImgBox b)
{
    double sx, sy, tx, ty;
    image_xform(I, &sx, &sy, &tx, &ty);
    int dw, dh;
    interp_doc_size(I, &dw, &dh);
    bool fit = a->given[5];
    if (fit && !b.w && !b.h) {            /* fit into the canvas from (x, y) */
        b.w = (dw - tx) / sx - b.x;
        b.h = (dh - ty) / sy - b.y;
    }
    if (!fit) {
        double k = a->given[7] ? img_num_in(I, a, 7, 1e-6, 1e6) : 1;
        if (!b.w && !b.h)
            b.w = iw * k, b.h = ih * k;
        else if (!b.h)
            b.h = b.w * ih / iw;
        else if (!b.w)
            b.w = b.h * iw / ih;
    }
    double x0 = sx * b.x + tx, y0 = sy * b.y + ty;
    double x1 = sx * (b.x + b.w) + tx, y1 = sy * (b.y + b.h) + ty;
    ImgRect r = {(int)lround(x0), (int)lround(y0), (int)lround(x1) - (int)lround(x0),
                 (int)lround(y1) - (int)lround(y0)};
    if (r.w < 1 || r.h < 1)
        bi_error(I, "the image would be drawn %dx%d pixels (each side must be at least 1)", r.w,
                 r.h);
    if (fit) {
        int f = parse_name(I, a, 5, img_fit_parse, "fit", "\"contain\", \"cover\" or \"fill\"");
        int an = a->given[6] ? parse_name(I, a, 6, img_anchor_parse, "anchor",
                                          "\"center\", \"top-left\", \"top\", ..., \"se\"")
                             : IMG_ANCHOR_CENTER;
        ImgRect in;
        if (img_fit_rect(&I->rs, iw, ih, r.w, r.h, (ImgFit)f, (ImgAnchor)an, &in) != RS_OK)
            img_fail(I, RS_ERR);
        in.x += r.x, in.y += r.y;
        r = in;
    }
    return r;
}

static double coord_arg(Interp *I, BiArgs *a, int i)
{
    double v = bi_num(a, i);
    if (!(fabs(v) <= 1e7))
        bi_arg_error(I, a, i, "coordinate out of range, got %g", v);
    return v;
}

/* Is argument i an image value nobody else holds: a load() call written as
 * the argument itself? (A variable, a list or a function may keep any
 * other value.) */
static bool fresh_image_arg(const BiArgs *a, int i)
{
    const Ast *n = a->node[i];
    if (n && n->kind == AST_NAMED)
        n = n->a;
    if (!n || n->kind != AST_CALL || n->a->kind != AST_IDENT || n->a->scope != SC_BUILTIN)
        return false;
    const Builtin *b = n->a->ref;
    return b && strcmp(b->name, "load") == 0;
}

/* Drawing bim at r would replace every pixel of the current layer with
 * bim's (the canvas's size at its origin, every pixel opaque, a pixel
 * layer): let the layer take bim's pixels instead of copying them, or make
 * the document from them when it does not exist yet, so that the photo is
 * not in memory twice. Only for a value nobody else holds (the caller
 * checks): it keeps a 1x1 transparent image. False: draw as usual. */
static bool adopt_image(Interp *I, BgiImage *bim, ImgRect r)
{
    RsImage *px = bim->rgba;
    int dw, dh;
    interp_doc_size(I, &dw, &dh);
    if (r.x != 0 || r.y != 0 || r.w != bim->w || r.h != bim->h || bim->w != dw ||
        bim->h != dh || bim->index || !px->owns || px->stride != (size_t)px->w * 4 ||
        (I->doc && !I->doc->layers[I->doc->current]->img) || !rs_image_opaque(px))
        return false;
    ImgDoc *d = I->doc ? img_doc(I) : NULL; /* may raise: before anything is allocated */
    RsImage *stub = rs_image_new(&I->rs, 1, 1, NULL);
    if (!stub)
        return false;
    if (!d && !(d = img_doc_adopt(&I->rs, px))) {
        rs_image_free(&I->rs, stub);
        return false;
    }
    /* the pixels change owner: the document's now, never both */
    bim->rgba = stub;
    bim->w = bim->h = 1;
    if (I->doc) {
        img_layer_adopt(&I->rs, d, d->layers[d->current], px);
        return true;
    }
    I->doc = d; /* what interp_doc would make, with the photo drawn over it */
    I->touched = true;
    img_doc(I);
    return true;
}

/* image(img, x, y, w, h, fit:, anchor:, scale:, filter:) */
static Value bi_image(Interp *I, BiArgs *a)
{
    BgiImage *bim = bi_image_arg(I, a, 0);
    ImgBox b = {coord_arg(I, a, 1), coord_arg(I, a, 2), 0, 0};
    for (int i = 3; i <= 4; i++)
        if (a->given[i]) {
            double v = coord_arg(I, a, i);
            if (!(v > 0))
                bi_arg_error(I, a, i, "size must be positive, got %g", v);
            *(i == 3 ? &b.w : &b.h) = v;
        }
    if (a->given[7] && (a->given[5] || a->given[3] || a->given[4]))
        bi_arg_error(I, a, 7, "scale: cannot be combined with a size or fit:");
    if (a->given[5] && a->given[3] != a->given[4])
        bi_arg_error(I, a, 5, "fit: needs both w and h (or neither: the canvas)");
    int filt = a->given[8] ? parse_name(I, a, 8, img_resample_parse, "filter",
                                        "\"nearest\", \"bilinear\", \"bicubic\" or \"lanczos\"")
                           : IMG_RS_BILINEAR;
    ImgRect r = image_place(I, a, bim->w, bim->h, b);
    if (fresh_image_arg(a, 0) && adopt_image(I, bim, r))
        return val_nil();
    ImgDoc *d = img_doc(I);
    RsCanvas c;
    img_doc_canvas(d, &c);
    int rc = img_draw(&I->rs, &c, bim->rgba, r, (ImgResample)filt);
    if (rc != RS_OK)
        img_fail(I, rc);
    return val_nil();
}

/* pixel(img, x, y): the colour of a pixel of an image value, nil outside. */
static Value bi_pixel(Interp *I, BiArgs *a)
{
    const RsImage *im = img_arg(I, a, 0);
    int x = bi_int(I, a, 1), y = bi_int(I, a, 2);
    if (x < 0 || y < 0 || x >= im->w || y >= im->h)
        return val_nil();
    const uint8_t *p = rs_px(im, x, y);
    Color c = {p[0], p[1], p[2], p[3], COLOR_RGB};
    return val_color(c);
}

/* snapshot(): the composite (what save() writes) as an image value. */
static Value bi_snapshot(Interp *I, BiArgs *a)
{
    (void)a;
    RsImage *im = img_doc_composite(&I->rs, img_doc(I));
    if (!im)
        img_fail(I, RS_ERR);
    return img_value(I, im);
}

/* layer_image(name): one layer as it shows alone (save(path, layer: name)). */
static Value bi_layer_image(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0);
    if (!I->doc->layers[i]->img)
        bi_error(I, "'%s' is an adjustment layer, which has no pixels of its own",
                 I->doc->layers[i]->name);
    RsImage *im = img_doc_render_layer(&I->rs, I->doc, i);
    if (!im)
        img_fail(I, RS_ERR);
    return img_value(I, im);
}

/* {====== Layers ======} */

/* Apply layer()'s options opacity (1), blend (2), visible (3). */
static void layer_options(Interp *I, BiArgs *a, ImgLayer *l)
{
    if (a->given[1])
        l->opacity = (float)img_num_in(I, a, 1, 0, 1);
    if (a->given[2]) {
        int m = img_blend_from_name(bi_str(a, 2));
        if (m < 0)
            bi_arg_error(I, a, 2, "unknown blend mode \"%s\" (use %s)", bi_str(a, 2),
                         img_blend_all_names());
        l->blend = (ImgBlend)m;
    }
    if (a->given[3])
        l->visible = bi_bool(a, 3);
}

/* The layer called name: found, or added on top (made current either way). */
static ImgLayer *layer_get(Interp *I, BiArgs *a, bool *created)
{
    ImgDoc *d = img_doc(I);
    const char *name = bi_str(a, 0);
    if (!name[0])
        bi_arg_error(I, a, 0, "layer name must not be empty");
    int k = img_doc_find(d, name);
    *created = k < 0;
    if (k >= 0) {
        img_doc_set_current(&I->rs, d, k);
        return d->layers[k];
    }
    ImgLayer *l = img_doc_add_layer(&I->rs, d, name);
    if (!l)
        img_fail(I, RS_ERR);
    return l;
}

/* Run the call's block with layer l current, then make prev current again
 * (also when the block raised: see scopes_sweep); break/continue/return are
 * handed on. */
static void run_in_layer(Interp *I, BiArgs *a, ImgLayer *prev)
{
    ImgDoc *d = I->doc;
    scope_open(I, IMG_SCOPE_LAYER)->prev = prev;
    int st = bi_run_block(I, a);
    scope_close(I);
    if (I->doc == d)
        restore_current(I, d, prev);
    if (st != EV_NORMAL)
        I->pending = st;
}

/* layer(name, opacity:, blend:, visible:) { ... } */
static Value bi_layer(Interp *I, BiArgs *a)
{
    ImgDoc *d = img_doc(I);
    ImgLayer *prev = d->layers[d->current];
    bool created;
    ImgLayer *l = layer_get(I, a, &created);
    layer_options(I, a, l);
    if (a->block)
        run_in_layer(I, a, prev);
    return val_nil();
}

/* layers(): the layer names, bottom first. */
static Value bi_layers(Interp *I, BiArgs *a)
{
    (void)a;
    ImgDoc *d = img_doc(I);
    Value list = val_list(I, d->nlayers);
    for (int i = 0; i < d->nlayers; i++)
        val_list_push(I, AS_LIST(list), val_cstr(I, d->layers[i]->name));
    return list;
}

static Value bi_current_layer(Interp *I, BiArgs *a)
{
    (void)a;
    ImgDoc *d = img_doc(I);
    return val_cstr(I, d->layers[d->current]->name);
}

/* layer_info(name): {name, kind, opacity, blend, visible, mask, index}. */
static Value bi_layer_info(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0);
    const ImgLayer *l = I->doc->layers[i];
    static const char *const names[] = {"name", "kind", "opacity", "blend",
                                        "visible", "mask", "index"};
    Value v[7];
    v[0] = val_cstr(I, l->name);
    v[1] = val_cstr(I, l->img ? "pixels" : "adjustment");
    v[2] = val_num(round(l->opacity * 1e6) / 1e6);
    v[3] = val_cstr(I, img_blend_name(l->blend));
    v[4] = val_bool(l->visible);
    v[5] = val_bool(l->mask && l->img);
    v[6] = val_num(i);
    return val_record(I, 7, names, v);
}

static void check_rc(Interp *I, int rc)
{
    if (rc != RS_OK)
        img_fail(I, rc);
}

static Value bi_delete_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0); /* may create the document: before I->doc is read */
    check_rc(I, img_doc_remove(&I->rs, I->doc, i));
    return val_nil();
}

static Value bi_rename_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0);
    if (!bi_str(a, 1)[0])
        bi_arg_error(I, a, 1, "layer name must not be empty");
    check_rc(I, img_doc_rename(&I->rs, I->doc, i, bi_str(a, 1)));
    return val_nil();
}

static Value bi_raise_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0); /* may create the document: before I->doc is read */
    check_rc(I, img_doc_raise(&I->rs, I->doc, i));
    return val_nil();
}

static Value bi_lower_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0); /* may create the document: before I->doc is read */
    check_rc(I, img_doc_lower(&I->rs, I->doc, i));
    return val_nil();
}

/* move_layer(name, above:, below:, to:): exactly one of the three. */
static Value bi_move_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0);
    int n = a->given[1] + a->given[2] + a->given[3];
    if (n != 1)
        bi_error(I, "give exactly one of above:, below: or to:");
    ImgDoc *d = I->doc;
    if (a->given[3]) {
        int to = bi_int(I, a, 3);
        if (to < 0 || to >= d->nlayers)
            bi_arg_error(I, a, 3, "position must be 0..%d (0 is the bottom), got %d",
                         d->nlayers - 1, to);
        check_rc(I, img_doc_move(&I->rs, d, i, to));
        return val_nil();
    }
    int k = a->given[1] ? 1 : 2;
    int j = layer_arg_index(I, a, k);
    if (j == i)
        bi_arg_error(I, a, k, "a layer cannot be moved %s itself", k == 1 ? "above" : "below");
    check_rc(I, k == 1 ? img_doc_move_above(&I->rs, d, i, j) : img_doc_move_below(&I->rs, d, i, j));
    return val_nil();
}

static Value bi_duplicate_layer(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0);
    const char *name = a->given[1] ? bi_str(a, 1) : NULL;
    if (name && !name[0])
        bi_arg_error(I, a, 1, "layer name must not be empty");
    ImgLayer *l = img_doc_duplicate(&I->rs, I->doc, i, name);
    if (!l)
        img_fail(I, RS_ERR);
    return val_cstr(I, l->name);
}

static Value bi_merge_down(Interp *I, BiArgs *a)
{
    int i = layer_arg_index(I, a, 0); /* may create the document: before I->doc is read */
    check_rc(I, img_doc_merge_down(&I->rs, I->doc, i));
    return val_nil();
}

static Value bi_flatten(Interp *I, BiArgs *a)
{
    (void)a;
    check_rc(I, img_doc_flatten(&I->rs, img_doc(I)));
    return val_nil();
}

static Value bi_hide(Interp *I, BiArgs *a)
{
    img_layer_arg(I, a, 0)->visible = false;
    return val_nil();
}

/* show(name): make a layer visible; show("depth") (when no layer has that
 * name) draws the last 3D render's depth buffer (bi_3d.c). */
static Value bi_show(Interp *I, BiArgs *a)
{
    if (val_is(a->v[0], OBJ_STR) && strcmp(bi_str(a, 0), "depth") == 0 &&
        (!I->doc || img_doc_find(I->doc, "depth") < 0))
        return bi_3d_show_depth(I, a);
    img_layer_arg(I, a, 0)->visible = true;
    return val_nil();
}

/* translate_layer(dx, dy, layer:, mask:): move pixels (and a linked mask). */
static Value bi_translate_layer(Interp *I, BiArgs *a)
{
    int dx = img_int_in(I, a, 0, -RS_MAX_SIDE, RS_MAX_SIDE);
    int dy = img_int_in(I, a, 1, -RS_MAX_SIDE, RS_MAX_SIDE);
    ImgLayer *l = img_layer_arg(I, a, 2);
    if (bi_bool(a, 3)) {
        if (!l->mask)
            bi_error(I, "layer '%s' has no mask", l->name);
        check_rc(I, img_layer_translate_mask(&I->rs, I->doc, l, dx, dy));
    } else {
        check_rc(I, img_layer_translate(&I->rs, I->doc, l, dx, dy));
    }
    return val_nil();
}

/* The current layer's pixels become those of the layer named by argument 0
 * (inside the selection only, when there is one). */
Value bi_img_copy(Interp *I, BiArgs *a)
{
    ImgLayer *dst = img_target(I);
    ImgLayer *src = img_layer_arg(I, a, 0);
    if (!src->img)
        bi_error(I, "'%s' is an adjustment layer, which has no pixels", src->name);
    if (src == dst)
        return val_nil();
    ImgDoc *d = I->doc;
    const RsImage *sel = I->img->sel;
    if (img_layer_index(&I->rs, d, dst) != RS_OK || img_layer_index(&I->rs, d, src) != RS_OK)
        interp_rs_fail(I, RS_ERR);
    RsImage *before = sel ? rs_image_clone(&I->rs, dst->img) : NULL;
    if (sel && !before)
        interp_rs_fail(I, RS_ERR);
    for (int y = 0; y < d->h; y++) {
        memcpy(rs_px(dst->img, 0, y), rs_px(src->img, 0, y), 4 * (size_t)d->w);
        uint8_t *di = dst->index + (size_t)y * d->w, *si = src->index + (size_t)y * d->w;
        for (int x = 0; x < d->w; x++) {
            int s = sel ? rs_px(sel, x, y)[0] : 255; /* partly copied: no index */
            di[x] = s == 255 ? si[x] : s == 0 ? di[x] : RS_NOINDEX;
        }
    }
    if (sel)
        img_apply_masked(dst->img, before, sel);
    rs_image_free(&I->rs, before);
    return val_nil();
}

/* {====== Masks ======} */

/* The gray (Rec.601) of a temporary mask layer's pixel over black. */
static uint8_t mask_gray(const uint8_t *p)
{
    uint32_t g = (19595u * p[0] + 38470u * p[1] + 7471u * p[2] + 32768u) >> 16;
    return (uint8_t)((g * p[3] + 127) / 255);
}

/* Copy a mask into the (opaque) pixels of the temporary layer. */
static void mask_to_layer(const ImgDoc *d, const RsImage *mask, ImgLayer *t)
{
    for (int y = 0; y < d->h; y++)
        for (int x = 0; x < d->w; x++) {
            uint8_t v = rs_px(mask, x, y)[0], *p = rs_px(t->img, x, y);
            p[0] = p[1] = p[2] = v;
            p[3] = 255;
        }
}

/* Fill the areas enclosed by what was drawn: pixels unchanged from `start`
 * that cannot reach the border through unchanged pixels become `value`. */
static void fill_enclosed(Interp *I, const ImgDoc *d, RsImage *img, const RsImage *start,
                          uint8_t value)
{
    size_t n = (size_t)d->w * (size_t)d->h;
    uint8_t *seen = rs_calloc(&I->rs, n, 1);
    int *stack = seen ? rs_malloc(&I->rs, n * sizeof(int)) : NULL;
    if (!stack) {
        rs_free(&I->rs, seen);
        interp_rs_fail(I, RS_ERR);
    }
    size_t top = 0;
    for (int y = 0; y < d->h; y++)
        for (int x = 0; x < d->w; x++) {
            size_t k = (size_t)y * d->w + x;
            bool same = memcmp(rs_px(img, x, y), rs_px(start, x, y), 4) == 0;
            bool border = x == 0 || y == 0 || x == d->w - 1 || y == d->h - 1;
            seen[k] = same ? 1 : 2;           /* 1 undrawn, 2 drawn, 3 reached */
            if (same && border)
                stack[top++] = (int)k, seen[k] = 3;
        }
    while (top > 0) {
        int k = stack[--top], x = k % d->w, y = k / d->w;
        int nb[4] = {x > 0 ? k - 1 : -1, x < d->w - 1 ? k + 1 : -1, y > 0 ? k - d->w : -1,
                     y < d->h - 1 ? k + d->w : -1};
        for (int j = 0; j < 4; j++)
            if (nb[j] >= 0 && seen[nb[j]] == 1)
                seen[nb[j]] = 3, stack[top++] = nb[j];
    }
    for (size_t k = 0; k < n; k++)
        if (seen[k] == 1) {
            uint8_t *p = rs_px(img, (int)(k % d->w), (int)(k / d->w));
            p[0] = p[1] = p[2] = value;
            p[3] = 255;
        }
    rs_free(&I->rs, stack);
    rs_free(&I->rs, seen);
}

/* The value a new mask starts with from reveal: (argument i). */
static int reveal_value(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    if (v.type == VAL_BOOL)
        return v.as.b ? 255 : 0;
    if (strcmp(bi_str(a, i), "all") == 0)
        return 255;
    if (strcmp(bi_str(a, i), "none") == 0)
        return 0;
    if (strcmp(bi_str(a, i), "selection") == 0)
        return -1;
    bi_arg_error(I, a, i, "reveal must be true, false, \"all\", \"none\" or \"selection\", got \"%s\"",
                 bi_str(a, i));
}

/* Make sure l has a mask: new ones start hidden (0), or as reveal: says. */
static void mask_prepare(Interp *I, BiArgs *a, ImgLayer *l)
{
    ImgDoc *d = I->doc;
    if (!a->given[1] && l->mask)
        return;
    int v = a->given[1] ? reveal_value(I, a, 1) : 0;
    if (v < 0) {
        if (!I->img->sel)
            bi_arg_error(I, a, 1, "there is no selection (use select_rect(...) and the like)");
        check_rc(I, img_layer_set_mask(&I->rs, d, l, I->img->sel));
    } else {
        check_rc(I, img_layer_add_mask(&I->rs, d, l, (uint8_t)v));
    }
}

/* The colour a mask block draws with: white, solid. */
static void mask_gstate(Interp *I)
{
    BgiState *b = &I->gs.bgi;
    b->color = bgi_color_rgba(255, 255, 255, 255);
    b->fill_style = BGI_SOLID_FILL;
    b->fill_color = b->color;
    b->write_mode = BGI_COPY_PUT;
    I->gs.solid_fill_set = false;
}

/* The gray of a BGI colour (a fill colour) on this document. */
static uint8_t bgi_gray(const ImgDoc *d, BgiColor c)
{
    uint8_t p[4] = {c.rgba[0], c.rgba[1], c.rgba[2], 255};
    if (c.index >= 0)
        memcpy(p, d->pal.rgb[c.index & 15], 3);
    return mask_gray(p);
}

/* The block of mask(): draw on a hidden layer that starts as the mask, then
 * turn it into the mask. */
static void mask_block(Interp *I, BiArgs *a, ImgLayer *l)
{
    ImgDoc *d = I->doc;
    ImgScope *s = scope_open(I, IMG_SCOPE_MASK);
    s->target = l;
    s->prev = d->layers[d->current];
    s->gs = I->gs;
    char name[80];
    snprintf(name, sizeof name, "(mask of %.60s)", l->name);
    s->temp = img_doc_add_layer(&I->rs, d, name);
    if (!s->temp) {
        scope_close(I);
        img_fail(I, RS_ERR);
    }
    s->temp->visible = false;
    mask_to_layer(d, l->mask, s->temp);
    s->start = rs_image_clone(&I->rs, s->temp->img);
    if (!s->start)
        interp_rs_fail(I, RS_ERR); /* the scope is swept on the next use */
    mask_gstate(I);
    int st = bi_run_block(I, a);
    s = &I->img->scope[I->img->nscope - 1];
    bool filled = I->gs.solid_fill_set;
    BgiColor fillc = I->gs.bgi.fill_color;
    I->gs = s->gs;
    if (I->doc == d && layer_index(d, s->temp) >= 0 && layer_index(d, l) >= 0 && l->mask) {
        if (filled)
            fill_enclosed(I, d, s->temp->img, s->start, bgi_gray(d, fillc));
        for (int y = 0; y < d->h; y++)
            for (int x = 0; x < d->w; x++) {
                uint8_t v = mask_gray(rs_px(s->temp->img, x, y)), *m = rs_px(l->mask, x, y);
                m[0] = m[1] = m[2] = v;
                m[3] = 255;
            }
    }
    s->prev = l; /* as in an editor, the layer whose mask was drawn becomes current */
    drop_temp_layer(I, s);
    scope_close(I);
    if (st != EV_NORMAL)
        I->pending = st;
}

/* mask(layer, reveal:, linked:, enabled:) { ... } */
static Value bi_mask(Interp *I, BiArgs *a)
{
    ImgLayer *l = img_layer_arg(I, a, 0);
    mask_prepare(I, a, l);
    img_doc_set_current(&I->rs, I->doc, layer_index(I->doc, l));
    if (a->given[2])
        l->mask_linked = bi_bool(a, 2);
    if (a->given[3])
        l->mask_off = !bi_bool(a, 3);
    if (a->block)
        mask_block(I, a, l);
    return val_nil();
}

static Value bi_remove_mask(Interp *I, BiArgs *a)
{
    img_layer_remove_mask(&I->rs, img_layer_arg(I, a, 0));
    return val_nil();
}

static Value bi_apply_mask(Interp *I, BiArgs *a)
{
    ImgLayer *l = img_layer_arg(I, a, 0);
    if (!l->img)
        bi_error(I, "'%s' is an adjustment layer: its mask cannot be applied", l->name);
    if (!l->mask)
        bi_error(I, "layer '%s' has no mask", l->name);
    check_rc(I, img_layer_apply_mask(&I->rs, I->doc, l));
    return val_nil();
}

/* {====== Adjustment layers ======} */

/* The parameters of an adjustment layer: the adjustments in order. */
typedef struct AdjChain {
    int n;
    AdjOp op[];
} AdjChain;

static int adj_chain(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *p)
{
    const AdjChain *c = p;
    for (int i = 0; i < c->n; i++) {
        int rc = adj_apply(ctx, img, sel, &c->op[i]);
        if (rc != RS_OK)
            return rc;
    }
    return RS_OK;
}

/* Store the recorded adjustments into layer l. */
static void adjustment_store(Interp *I, ImgLayer *l)
{
    BiImg *st = I->img;
    size_t size = offsetof(AdjChain, op) + sizeof(AdjOp) * (size_t)st->nrec;
    AdjChain *c = rs_malloc(&I->rs, size);
    if (!c)
        interp_rs_fail(I, RS_ERR);
    c->n = st->nrec;
    memcpy(c->op, st->rec, sizeof(AdjOp) * (size_t)st->nrec);
    int rc = img_layer_set_adjustment(&I->rs, l, adj_chain, c, size);
    rs_free(&I->rs, c);
    st->nrec = 0;
    check_rc(I, rc);
}

/* adjustment(name, opacity:, blend:, visible:) { levels(...); ... } */
static Value bi_adjustment(Interp *I, BiArgs *a)
{
    ImgDoc *d = img_doc(I);
    const char *name = bi_str(a, 0);
    if (!name[0])
        bi_arg_error(I, a, 0, "layer name must not be empty");
    if (scope_any(I, IMG_SCOPE_ADJUST))
        bi_error(I, "adjustment blocks cannot be nested");
    ImgLayer *prev = d->layers[d->current];
    int k = img_doc_find(d, name);
    ImgLayer *l;
    if (k >= 0) {
        l = d->layers[k];
        if (l->img)
            bi_arg_error(I, a, 0, "'%s' is a pixel layer, not an adjustment layer", name);
        img_doc_set_current(&I->rs, d, k);
    } else {
        AdjChain empty = {0};
        l = img_doc_add_adjustment(&I->rs, d, name, adj_chain, &empty, sizeof empty);
        if (!l)
            img_fail(I, RS_ERR);
    }
    layer_options(I, a, l);
    scope_open(I, IMG_SCOPE_ADJUST)->prev = prev;
    I->img->nrec = 0;
    int st = bi_run_block(I, a);
    scope_close(I);
    if (I->doc == d && layer_index(d, l) >= 0) {
        if (I->img->nrec == 0 && k < 0) {
            img_doc_remove(&I->rs, d, layer_index(d, l));
            restore_current(I, d, prev);
            bi_error(I, "the block made no adjustment (call levels(...), curves(...), ... in it)");
        }
        if (I->img->nrec > 0)
            adjustment_store(I, l);
        restore_current(I, d, prev);
    }
    I->img->nrec = 0;
    if (st != EV_NORMAL)
        I->pending = st;
    return val_nil();
}

/* {====== Layer styles ======} */

/* The options shared by the style builtins, by argument index. */
typedef struct StyleArgs {
    int dx, dy, blur, color, opacity, spread, blend, size, position, layer;
} StyleArgs;

static void style_blend(Interp *I, BiArgs *a, int i, ImgStyle *s)
{
    int m = img_blend_from_name(bi_str(a, i));
    if (m < 0)
        bi_arg_error(I, a, i, "unknown blend mode \"%s\" (use %s)", bi_str(a, i),
                     img_blend_all_names());
    s->blend = (ImgBlend)m;
}

/* Fill s from the defaults of kind k and the arguments named in sa. */
static void style_from_args(Interp *I, BiArgs *a, const StyleArgs *sa, ImgStyleKind k, ImgStyle *s)
{
    img_style_defaults(s, k);
    if (sa->dx >= 0 && a->given[sa->dx])
        s->dx = img_int_in(I, a, sa->dx, -4096, 4096);
    if (sa->dy >= 0 && a->given[sa->dy])
        s->dy = img_int_in(I, a, sa->dy, -4096, 4096);
    if (sa->blur >= 0 && a->given[sa->blur])
        s->blur = img_num_in(I, a, sa->blur, 0, 1000);
    if (a->given[sa->color])
        img_rgb(I, a, sa->color, s->rgb);
    if (a->given[sa->opacity])
        s->opacity = img_num_in(I, a, sa->opacity, 0, 1);
    if (sa->spread >= 0 && a->given[sa->spread])
        s->spread = img_int_in(I, a, sa->spread, 0, 1000);
    if (a->given[sa->blend])
        style_blend(I, a, sa->blend, s);
    if (sa->size >= 0 && a->given[sa->size])
        s->size = img_int_in(I, a, sa->size, 1, 1000);
    if (sa->position >= 0 && a->given[sa->position]) {
        int p = img_stroke_pos_from_name(bi_str(a, sa->position));
        if (p < 0)
            bi_arg_error(I, a, sa->position, "position must be \"outside\", \"inside\" or "
                                             "\"center\", got \"%s\"", bi_str(a, sa->position));
        s->pos = (ImgStrokePos)p;
    }
}

static void style_set(Interp *I, BiArgs *a, const StyleArgs *sa, ImgStyleKind k)
{
    ImgLayer *l = img_layer_arg(I, a, sa->layer);
    if (!l->img)
        bi_error(I, "'%s' is an adjustment layer, which cannot have layer styles", l->name);
    ImgStyle s;
    style_from_args(I, a, sa, k, &s);
    check_rc(I, img_layer_set_style(&I->rs, l, k, &s));
}

static Value bi_drop_shadow(Interp *I, BiArgs *a)
{
    static const StyleArgs sa = {0, 1, 2, 3, 4, 5, 6, -1, -1, 7};
    style_set(I, a, &sa, IMG_STYLE_DROP_SHADOW);
    return val_nil();
}

static Value bi_inner_shadow(Interp *I, BiArgs *a)
{
    static const StyleArgs sa = {0, 1, 2, 3, 4, 5, 6, -1, -1, 7};
    style_set(I, a, &sa, IMG_STYLE_INNER_SHADOW);
    return val_nil();
}

static Value bi_outer_glow(Interp *I, BiArgs *a)
{
    static const StyleArgs sa = {-1, -1, 0, 1, 2, 3, 4, -1, -1, 5};
    style_set(I, a, &sa, IMG_STYLE_OUTER_GLOW);
    return val_nil();
}

/* stroke() is also p5.js's outline colour: stroke(RED), stroke(255, 0, 0)
 * and stroke(255) (out of the style's sizes) get the gfxlab way instead of
 * a layer style nobody asked for. */
_Noreturn static void stroke_p5(Interp *I, BiArgs *a, int i)
{
    bi_arg_error(I, a, i, "stroke(size, color, position) is the layer style, an outline around "
                          "the layer's pixels; p5.js's stroke colour is setcolor(c) or color(c) "
                          "here, and its strokeWeight linewidth(n)");
}

static Value bi_stroke(Interp *I, BiArgs *a)
{
    static const StyleArgs sa = {-1, -1, -1, 1, 3, -1, 4, 0, 2, 5};
    if (a->v[0].type == VAL_COLOR)
        stroke_p5(I, a, 0);
    if (a->v[2].type == VAL_NUM)
        stroke_p5(I, a, 2);
    if (a->given[0] && !(bi_num(a, 0) >= 1 && bi_num(a, 0) <= 250)) {
        char num[32];
        val_format_num(num, sizeof num, bi_num(a, 0));
        bi_arg_error(I, a, 0, "the size of a stroke is 1..250 pixels (as in Photoshop), got %s; "
                              "p5.js's stroke colour is setcolor(c) or color(c) here", num);
    }
    style_set(I, a, &sa, IMG_STYLE_STROKE);
    return val_nil();
}

/* clear_style(kind, layer:): switch one effect (or all) off. */
static Value bi_clear_style(Interp *I, BiArgs *a)
{
    ImgLayer *l = img_layer_arg(I, a, 1);
    int k = IMG_STYLE_COUNT;
    if (a->given[0]) {
        k = img_style_from_name(bi_str(a, 0));
        if (k < 0)
            bi_arg_error(I, a, 0, "unknown layer style \"%s\" (use \"drop-shadow\", "
                                  "\"inner-shadow\", \"outer-glow\" or \"stroke\")", bi_str(a, 0));
    }
    img_layer_clear_style(l, (ImgStyleKind)k);
    return val_nil();
}

/* {====== Selections ======} */

static const char *const sel_ops[] = {"replace", "add", "subtract", "intersect"};

/* The selection to draw a shape into (a new empty one if there is none). */
static RsImage *sel_for(Interp *I, BiArgs *a, int op_arg, ImgSelOp *op)
{
    ImgDoc *d = img_doc(I);
    BiImg *st = I->img;
    *op = (ImgSelOp)img_choice(I, a, op_arg, "op", sel_ops, 4);
    if (!st->sel) {
        st->sel = img_sel_new(&I->rs, d->w, d->h, 0);
        if (!st->sel)
            interp_rs_fail(I, RS_ERR);
    }
    return st->sel;
}

static Value bi_select_rect(Interp *I, BiArgs *a)
{
    double x = coord_arg(I, a, 0), y = coord_arg(I, a, 1);
    double w = coord_arg(I, a, 2), h = coord_arg(I, a, 3);
    if (w < 0 || h < 0)
        bi_arg_error(I, a, w < 0 ? 2 : 3, "size must not be negative, got %g", w < 0 ? w : h);
    ImgSelOp op;
    RsImage *s = sel_for(I, a, 4, &op);
    check_rc(I, img_sel_rect(&I->rs, s, x, y, w, h, op));
    return val_nil();
}

static Value bi_select_ellipse(Interp *I, BiArgs *a)
{
    double cx = coord_arg(I, a, 0), cy = coord_arg(I, a, 1), rx = coord_arg(I, a, 2);
    double ry = a->given[3] ? coord_arg(I, a, 3) : rx;
    if (rx < 0 || ry < 0)
        bi_arg_error(I, a, rx < 0 ? 2 : 3, "radius must not be negative, got %g", rx < 0 ? rx : ry);
    ImgSelOp op;
    RsImage *s = sel_for(I, a, 4, &op);
    check_rc(I, img_sel_ellipse(&I->rs, s, cx, cy, rx, ry, op));
    return val_nil();
}

static Value bi_select_polygon(Interp *I, BiArgs *a)
{
    int n;
    double *xy = bi_points(I, a, 0, &n);
    if (n < 3)
        bi_arg_error(I, a, 0, "a polygon needs at least 3 points, got %d", n);
    ImgSelOp op;
    RsImage *s = sel_for(I, a, 1, &op);
    xy = bi_points(I, a, 0, &n); /* sel_for may have used the scratch buffers */
    check_rc(I, img_sel_polygon(&I->rs, s, xy, n, op));
    return val_nil();
}

/* select_color(x, y, tolerance:, contiguous:, op:, sample:): the magic wand
 * on the current layer ("layer") or on the composite ("all"). */
static Value bi_select_color(Interp *I, BiArgs *a)
{
    static const char *const samples[] = {"layer", "all"};
    ImgDoc *d = img_doc(I);
    int x = bi_int(I, a, 0), y = bi_int(I, a, 1);
    if (x < 0 || y < 0 || x >= d->w || y >= d->h)
        bi_error(I, "(%d, %d) is outside the %dx%d canvas", x, y, d->w, d->h);
    int tol = img_int_in(I, a, 2, 0, 255);
    bool all = img_choice(I, a, 5, "sample", samples, 2) == 1;
    ImgLayer *l = d->layers[d->current];
    if (!all && !l->img)
        bi_error(I, "'%s' is an adjustment layer (use sample: \"all\")", l->name);
    ImgSelOp op;
    RsImage *s = sel_for(I, a, 4, &op);
    RsImage *src = all ? img_doc_composite(&I->rs, d) : l->img;
    if (!src)
        img_fail(I, RS_ERR);
    int rc = img_sel_color(&I->rs, s, src, x, y, tol, bi_bool(a, 3), op);
    if (all)
        rs_image_free(&I->rs, src);
    check_rc(I, rc);
    return val_nil();
}

static Value bi_select_all(Interp *I, BiArgs *a)
{
    (void)a;
    ImgDoc *d = img_doc(I);
    BiImg *st = I->img;
    if (!st->sel && !(st->sel = img_sel_new(&I->rs, d->w, d->h, 255)))
        interp_rs_fail(I, RS_ERR);
    img_sel_fill(st->sel, 255);
    return val_nil();
}

static Value bi_deselect(Interp *I, BiArgs *a)
{
    (void)a;
    BiImg *st = img_state(I);
    rs_image_free(&I->rs, st->sel);
    st->sel = NULL;
    return val_nil();
}

/* The selection, which must exist (argument-free builtins name it). */
static RsImage *sel_needed(Interp *I)
{
    img_doc(I);
    if (!I->img->sel)
        bi_error(I, "there is no selection (use select_rect(...) and the like first)");
    return I->img->sel;
}

static Value bi_select_invert(Interp *I, BiArgs *a)
{
    (void)a;
    ImgDoc *d = img_doc(I);
    BiImg *st = I->img;
    if (!st->sel) { /* nothing selected: the inverse is everything */
        st->sel = img_sel_new(&I->rs, d->w, d->h, 255);
        if (!st->sel)
            interp_rs_fail(I, RS_ERR);
        return val_nil();
    }
    img_sel_invert(st->sel);
    return val_nil();
}

static Value bi_feather(Interp *I, BiArgs *a)
{
    double r = img_num_in(I, a, 0, 0, 1000);
    check_rc(I, img_sel_feather(&I->rs, sel_needed(I), r));
    return val_nil();
}

static Value bi_select_grow(Interp *I, BiArgs *a)
{
    int r = img_int_in(I, a, 0, 0, 1000);
    check_rc(I, img_sel_grow(&I->rs, sel_needed(I), r));
    return val_nil();
}

static Value bi_select_shrink(Interp *I, BiArgs *a)
{
    int r = img_int_in(I, a, 0, 0, 1000);
    check_rc(I, img_sel_grow(&I->rs, sel_needed(I), -r));
    return val_nil();
}

/* selection(): the selection as a gray image, or nil. */
static Value bi_selection(Interp *I, BiArgs *a)
{
    (void)a;
    const RsImage *s = img_selection(I);
    if (!s)
        return val_nil();
    RsImage *c = rs_image_clone(&I->rs, s);
    if (!c)
        interp_rs_fail(I, RS_ERR);
    return img_value(I, c);
}

/* selection_bounds(): {x, y, w, h} of the selected pixels, or nil. */
static Value bi_selection_bounds(Interp *I, BiArgs *a)
{
    (void)a;
    const RsImage *s = img_selection(I);
    int x0, y0, x1, y1;
    if (!s || !img_sel_bounds(s, &x0, &y0, &x1, &y1))
        return val_nil();
    static const char *const names[] = {"x", "y", "w", "h"};
    Value v[4] = {val_num(x0), val_num(y0), val_num(x1 - x0 + 1), val_num(y1 - y0 + 1)};
    return val_record(I, 4, names, v);
}

/* {====== Fade ======} */

/* fade(opacity, mode): Photoshop's Edit > Fade for the last filter or
 * adjustment, once, if the layer has not changed since. */
static Value bi_fade(Interp *I, BiArgs *a)
{
    double opacity = img_num_in(I, a, 0, 0, 1);
    int m = img_blend_from_name(bi_str(a, 1));
    if (m < 0)
        bi_arg_error(I, a, 1, "unknown blend mode \"%s\" (use %s)", bi_str(a, 1),
                     img_blend_all_names());
    ImgDoc *d = img_doc(I);
    BiImg *st = I->img;
    int i = st->fade_before && st->fade_doc == d ? layer_index(d, st->fade_layer) : -1;
    if (i < 0)
        bi_error(I, "nothing to fade (fade() follows a filter or adjustment)");
    ImgLayer *l = d->layers[i];
    if (!l->img || l->img->w != st->fade_before->w || l->img->h != st->fade_before->h ||
        image_hash(l->img) != st->fade_hash)
        bi_error(I, "layer '%s' changed after the last filter or adjustment", l->name);
    int rc = img_fade(&I->rs, l->img, st->fade_before, opacity, (ImgBlend)m, st->fade_sel);
    fade_clear(I, st);
    check_rc(I, rc);
    return val_nil();
}

/* invert() without an argument (see bi_img.h): Photoshop's Invert. */
Value bi_img_invert(Interp *I, BiArgs *a)
{
    return img_bi_negate(I, a);
}

/* {====== Table ======} */

#define STYLE_TAIL "color:color?, opacity:num?, spread:int?, blend:str?, layer:str?"

const Builtin bi_img_table[] = {
    /* loading and image values */
    {"load", bi_load, "path:str, frame:int?",
     "Load a PNG, GIF (frame: k, composited; default the first) or JPEG file as an image."},
    {"load_frames", bi_load_frames, "path:str",
     "Every frame of a GIF (or the one image of a PNG/JPEG) as a list of images."},
    {"image", bi_image,
     "img:image, x:num=0, y:num=0, w:num?, h:num?, fit:str?, anchor:str?, scale:num?, "
     "filter:str?",
     "Draw an image into the current layer at (x, y): natural size (times scale:), w x h, or "
     "fitted into the box (fit: \"contain\", \"cover\", \"fill\"; no size: the canvas)."},
    {"pixel", bi_pixel, "img:image, x:int, y:int",
     "The colour of pixel (x, y) of an image, nil outside."},
    {"snapshot", bi_snapshot, "", "The composite of the visible layers (what save writes) as an image."},
    {"layer_image", bi_layer_image, "name:str?",
     "A layer as it shows alone (mask, opacity, styles) as an image."},
    /* layers */
    {"layer", bi_layer, "name:str, opacity:num?, blend:str?, visible:bool?, {}?",
     "Select (or add, transparent, on top) a layer and set its options; with a block, draw "
     "into it and then go back to the previous layer."},
    {"layers", bi_layers, "", "The layer names, bottom first."},
    {"current_layer", bi_current_layer, "", "The name of the current layer."},
    {"layer_info", bi_layer_info, "name:str?",
     "{name, kind, opacity, blend, visible, mask, index} of a layer."},
    {"delete_layer", bi_delete_layer, "name:str?", "Remove a layer (not the last one)."},
    {"rename_layer", bi_rename_layer, "name:str, new_name:str", "Rename a layer."},
    {"raise_layer", bi_raise_layer, "name:str?", "Move a layer one step up the stack."},
    {"lower_layer", bi_lower_layer, "name:str?", "Move a layer one step down the stack."},
    {"move_layer", bi_move_layer, "name:str, above:str?, below:str?, to:int?",
     "Put a layer directly above or below another, or at stack position to: (0 = bottom)."},
    {"duplicate_layer", bi_duplicate_layer, "name:str?, new_name:str?",
     "Copy a layer (pixels, mask, styles, options) just above it; returns the copy's name."},
    {"merge_down", bi_merge_down, "name:str?",
     "Composite a layer onto the one below it, which keeps its name and options."},
    {"flatten", bi_flatten, "", "Replace all layers by their composite, one layer \"background\"."},
    {"hide", bi_hide, "name:str?", "Hide a layer."},
    {"show", bi_show, "name:str?",
     "Show a hidden layer; show(\"depth\") draws the last 3D render's depth buffer as gray."},
    {"translate_layer", bi_translate_layer, "dx:int, dy:int, layer:str?, mask:bool=false",
     "Move a layer's pixels (and its linked mask; mask: true moves only the mask)."},
    {"copy_layer", bi_img_copy, "name:str",
     "Copy another layer's pixels into the current layer (inside the selection)."},
    /* masks */
    {"mask", bi_mask, "layer:str?, reveal:bool|str?, linked:bool?, enabled:bool?, {}?",
     "Give a layer a mask (new masks hide all; reveal: true, \"selection\"); with a block, draw "
     "on it in white (fill(c) also fills enclosed shapes)."},
    {"remove_mask", bi_remove_mask, "layer:str?", "Drop a layer's mask."},
    {"apply_mask", bi_apply_mask, "layer:str?", "Bake a layer's mask into its alpha."},
    {"adjustment", bi_adjustment, "name:str, opacity:num?, blend:str?, visible:bool?, {}",
     "An adjustment layer: the adjustments called in the block apply, non-destructively, to "
     "everything below it."},
    /* layer styles */
    {"drop_shadow", bi_drop_shadow, "dx:int?, dy:int?, blur:num?, " STYLE_TAIL,
     "Drop shadow on the current layer (default black 75% multiply, (5, 5), blur 3)."},
    {"inner_shadow", bi_inner_shadow, "dx:int?, dy:int?, blur:num?, " STYLE_TAIL,
     "Inner shadow (default black 75% multiply, (3, 3), blur 2)."},
    {"outer_glow", bi_outer_glow, "blur:num?, " STYLE_TAIL,
     "Outer glow (default #ffffbe 75% screen, blur 4)."},
    {"stroke", bi_stroke,
     "size:int|color?, color:color?, position:str|num?, opacity:num?, blend:str?, layer:str?",
     "Layer style: a stroke of the layer's outline, size 1..250 px (default black, 3 px, "
     "\"outside\"; also \"inside\", \"center\"). Not p5.js's stroke colour: that is "
     "setcolor(c)."},
    {"clear_style", bi_clear_style, "kind:str?, layer:str?",
     "Switch a layer style off (\"drop-shadow\", ...; default all)."},
    /* selections */
    {"select_rect", bi_select_rect, "x:num, y:num, w:num, h:num, op:str=\"replace\"",
     "Select a rectangle (op: \"replace\", \"add\", \"subtract\", \"intersect\")."},
    {"select_ellipse", bi_select_ellipse, "cx:num, cy:num, rx:num, ry:num?, op:str=\"replace\"",
     "Select an ellipse (anti-aliased edge)."},
    {"select_polygon", bi_select_polygon, "points:list, op:str=\"replace\"",
     "Select a polygon (nonzero winding)."},
    {"select_color", bi_select_color,
     "x:int, y:int, tolerance:int=32, contiguous:bool=true, op:str=\"replace\", "
     "sample:str=\"layer\"",
     "Magic wand: select the pixels within tolerance of the colour at (x, y)."},
    {"select_all", bi_select_all, "", "Select everything."},
    {"deselect", bi_deselect, "", "Drop the selection (operations apply everywhere)."},
    {"select_invert", bi_select_invert, "", "Invert the selection."},
    {"feather", bi_feather, "radius:num", "Feather the selection (a Gaussian of sigma radius)."},
    {"select_grow", bi_select_grow, "px:int", "Grow the selection by px pixels."},
    {"select_shrink", bi_select_shrink, "px:int", "Shrink the selection by px pixels."},
    {"selection", bi_selection, "", "The selection as a gray image, or nil."},
    {"selection_bounds", bi_selection_bounds, "",
     "{x, y, w, h} of the selected pixels, or nil."},
    {"fade", bi_fade, "opacity:num, mode:str=\"normal\"",
     "Fade the last filter or adjustment to opacity with a blend mode (Edit > Fade)."},
    /* adjustments (bi_img_adjust.c) */
    {"brightness_contrast", img_bi_brightness_contrast, "brightness:num=0, contrast:num=0",
     "Brightness and contrast, -100..100 each."},
    {"levels", img_bi_levels,
     "black:num=0, white:num=255, gamma:num=1, out_black:num=0, out_white:num=255, "
     "channel:str=\"rgb\"",
     "Levels: input black and white points, gamma, output range (channel: \"red\", ...)."},
    {"curves", img_bi_curves, "points:list, channel:str=\"rgb\"",
     "Curves through control points [(in, out), ...] in 0..255 (monotone cubic)."},
    {"exposure", img_bi_exposure, "exposure:num=0, offset:num=0, gamma:num=1",
     "Exposure in stops, offset and gamma, on linear light."},
    {"negate", img_bi_negate, "", "Invert the colours (Photoshop's Invert)."},
    {"posterize", img_bi_posterize, "levels:int=4", "Posterize to levels (2..255) per channel."},
    {"threshold", img_bi_threshold, "level:int=128, method:str=\"rec601\"",
     "Black and white: gray >= level is white."},
    {"color_balance", img_bi_color_balance,
     "shadows:point3?, midtones:point3?, highlights:point3?, preserve_luminosity:bool=true",
     "Colour balance: (cyan-red, magenta-green, yellow-blue) shifts, -100..100, per tonal range."},
    {"dodge", img_bi_dodge, "exposure:num=50, range:str=\"midtones\"",
     "Lighten a tonal range (inside the selection: the region), exposure 0..100."},
    {"burn", img_bi_burn, "exposure:num=50, range:str=\"midtones\"",
     "Darken a tonal range (inside the selection: the region), exposure 0..100."},
    {"hue_saturation", img_bi_hue_saturation,
     "hue:num=0, saturation:num=0, lightness:num=0, colorize:bool=false, range:str?",
     "Hue (degrees), saturation and lightness (-100..100); colorize: true sets hue 0..360, "
     "saturation 0..100."},
    {"vibrance", img_bi_vibrance, "vibrance:num=0, saturation:num=0",
     "Vibrance (boosts dull colours most) and saturation, -100..100."},
    {"channel_mixer", img_bi_channel_mixer,
     "red:list?, green:list?, blue:list?, monochrome:bool=false",
     "Channel mixer: each output [r%, g%, b%, constant%] (monochrome: red: is the gray)."},
    {"photo_filter", img_bi_photo_filter,
     "color:color?, density:num=25, preserve_luminosity:bool=true",
     "Photo filter: a colour filter (default warming #ec8a00) of density 0..100."},
    {"black_white", img_bi_black_white,
     "reds:num=40, yellows:num=60, greens:num=40, cyans:num=60, blues:num=20, magentas:num=80, "
     "tint:color?",
     "Black & white with per-hue weights in percent (Photoshop's defaults), optionally tinted."},
    {"grayscale", img_bi_grayscale, "method:str=\"rec601\"",
     "Colour to gray: \"rec601\", \"rec709\", \"linear\", \"average\", \"lightness\", "
     "\"desaturate\", \"max\", \"red\", \"green\", \"blue\"."},
    {"desaturate", img_bi_desaturate, "", "Photoshop's Desaturate: gray = (max + min) / 2."},
    {"sepia", img_bi_sepia, "amount:num=100", "Sepia tone (the CSS matrix), amount 0..100."},
    {"gradient_map", img_bi_gradient_map, "colors:list",
     "Map gray to a gradient: [c1, c2, ...] evenly spaced, or [(pos 0..1, c), ...]."},
    {"duotone", img_bi_duotone, "shadows:color, highlights:color, midtones:color?",
     "Gray to two inks (or three with midtones:, a tritone)."},
    {"false_color", img_bi_false_color, "palette:str|list=\"jet\", colors:int=256",
     "False colour: gray picks a colour of a palette (\"jet\", \"hot\", \"rainbow\", \"gray\" "
     "or a list)."},
    {"tint", img_bi_tint, "color:color, amount:num=100",
     "Tint the midtones towards a colour, amount 0..100."},
    {"colorize", img_bi_colorize, "hue:num, saturation:num=25, lightness:num=0",
     "Gray to colour: every pixel gets the hue (0..360) and saturation (0..100)."},
    {"auto_levels", img_bi_auto_levels, "clip:num=0.1",
     "Stretch each channel's range (clip: percent ignored at each end)."},
    {"auto_contrast", img_bi_auto_contrast, "clip:num=0.1",
     "Stretch the combined range of R, G, B (colours keep their balance)."},
    {"equalize", img_bi_equalize, "joint:bool=false",
     "Histogram equalization, per channel (joint: one table for R, G, B)."},
    {"histogram", img_bi_histogram,
     "img:image?, plot:bool=false, w:int=256, h:int=128, log:bool=false, channels:str=\"all\"",
     "{r, g, b, a, luma, count} of an image (default the current layer); plot: true draws it "
     "as an image."},
    /* filters (bi_img_filter.c) */
    {"convolve", img_bi_convolve, "kernel:list, divisor:num?, bias:num=0, edge:str=\"clamp\", "
     "alpha:bool=false",
     "Convolve with a kernel (a list of rows, or a flat square list); edge: \"clamp\", "
     "\"wrap\", \"mirror\"."},
    {"box_blur", img_bi_box_blur, "radius:int, edge:str=\"clamp\"",
     "Mean over a (2r+1) square (constant cost for any radius)."},
    {"gaussian_blur", img_bi_gaussian_blur, "radius:num, edge:str=\"clamp\"",
     "Gaussian blur; radius is the standard deviation in pixels."},
    {"motion_blur", img_bi_motion_blur, "distance:num, angle:num=0, edge:str=\"clamp\"",
     "Blur along a line of distance pixels at angle degrees, counter-clockwise on screen from +x."},
    {"sharpen", img_bi_sharpen, "amount:num=1, edge:str=\"clamp\"",
     "Sharpen with [0 -a 0; -a 1+4a -a; 0 -a 0]."},
    {"unsharp_mask", img_bi_unsharp_mask,
     "amount:num=100, radius:num=1, threshold:int=0, edge:str=\"clamp\"",
     "Unsharp mask: amount percent, radius (sigma), threshold 0..255."},
    {"emboss", img_bi_emboss, "edge:str=\"clamp\"", "Emboss with [-2 -1 0; -1 1 1; 0 1 2]."},
    {"edges", img_bi_edges, "method:str=\"sobel\", edge:str=\"clamp\"",
     "Edge detection: \"sobel\", \"prewitt\", \"laplace\" (4), \"laplace8\", \"canny\"."},
    {"median", img_bi_median, "radius:int=1, edge:str=\"clamp\"", "Median over a (2r+1) square."},
    {"erode", img_bi_erode, "radius:int=1, edge:str=\"clamp\"", "Minimum over a (2r+1) square."},
    {"dilate", img_bi_dilate, "radius:int=1, edge:str=\"clamp\"", "Maximum over a (2r+1) square."},
    {"add_noise", img_bi_add_noise,
     "amount:num=16, kind:str=\"gaussian\", mono:bool=false, seed:int=1",
     "Seeded noise: \"gaussian\" (sigma), \"uniform\" (half range), \"salt_pepper\"."},
    {"denoise", img_bi_denoise, "radius:int=2, strength:num=25, edge:str=\"clamp\"",
     "Noise reduction (edge-preserving mean)."},
    {"pixelate", img_bi_pixelate, "cell:int=8", "Mosaic of cell x cell blocks."},
    {"oil_paint", img_bi_oil_paint, "radius:int=3, levels:int=20", "Oil paint effect."},
    {"vignette", img_bi_vignette,
     "amount:num=0.8, radius:num=0.5, softness:num=0.5, color:color?, center:point?",
     "Darken towards the corners (radius, softness as fractions of the half diagonal)."},
    {"solarize", img_bi_solarize, "threshold:int=128", "Invert every channel above threshold."},
    {"halftone", img_bi_halftone, "cell:num=8, angle:num=45, color:bool=false",
     "Halftone dot screen turned by angle degrees, clockwise on screen (color: true, C, M, Y "
     "screens at angle + 15, + 75, + 0)."},
    {"wave", img_bi_wave,
     "amplitude:num=10, wavelength:num=60, phase:num=0, vertical:bool=false, edge:str=\"clamp\"",
     "Wave distortion (columns shift; vertical: rows shift); phase in degrees."},
    {"ripple", img_bi_ripple, "amplitude:num=4, wavelength:num=20, phase:num=0, "
     "edge:str=\"clamp\"", "Concentric ripples around the centre; phase in degrees."},
    {"twirl", img_bi_twirl, "angle:num=90, radius:num=1, edge:str=\"clamp\"",
     "Twirl around the centre by angle degrees, counter-clockwise on screen (radius: fraction of "
     "half the smaller side)."},
    {"pinch", img_bi_pinch, "amount:num=50, radius:num=1, edge:str=\"clamp\"",
     "Pinch (amount 0..100) or bulge (-100..0)."},
    {"spherize", img_bi_spherize, "amount:num=100, radius:num=1, edge:str=\"clamp\"",
     "Spherize: a bulge (amount 0..100) or a hollow (-100..0)."},
    {"gradient", img_bi_gradient,
     "from:point, to:point, c1:color=BLACK, c2:color=WHITE, shape:str=\"linear\"",
     "Fill with a gradient from c1 at from to c2 at to (\"linear\", \"radial\"), inside the "
     "selection."},
    /* colour modes (bi_img_mode.c) */
    {"mode", img_bi_mode,
     "name:str?, colors:int?, dither:bool?, method:str?, threshold:int?, cell:num?, angle:num?, "
     "gray:str?, gcr:num?, inks:list?",
     "Set the colour mode (\"rgb\", \"gray\", \"indexed\", \"bitmap\", \"cmyk\", \"lab\", "
     "\"hsb\", \"duotone\") with its options (a bitmap halftone's angle: degrees, clockwise on "
     "screen); returns the mode's name."},
    {"channels", img_bi_channels, "img:image?, space:str?, alpha:bool=false",
     "Split an image (default the composite) into channel images (space: default the mode's)."},
    {"merge", img_bi_merge, "channels:list, space:str=\"rgb\"",
     "Join channel images back into one image."},
    {"rgb_to_lab", img_bi_rgb_to_lab, "c:color", "(L*, a*, b*) of a colour (D65)."},
    {"lab_to_rgb", img_bi_lab_to_rgb, "l:num, a:num, b:num",
     "The colour of a CIELAB value (clamped to sRGB)."},
    {"rgb_to_cmyk", img_bi_rgb_to_cmyk, "c:color, gcr:num=100",
     "(C, M, Y, K) in percent, with gray-component black generation gcr percent."},
    {"cmyk_to_rgb", img_bi_cmyk_to_rgb, "c:num, m:num, y:num, k:num",
     "The colour of CMYK inks in percent."},
    {"rgb_to_hsv", img_bi_rgb_to_hsv, "c:color", "(H degrees, S, V in 0..1) of a colour."},
    {"rgb_to_hsl", img_bi_rgb_to_hsl, "c:color", "(H degrees, S, L in 0..1) of a colour."},
    {"hsl_to_rgb", img_bi_hsl_to_rgb, "h:num, s:num, l:num",
     "The colour of hue (degrees), saturation and lightness (0..1)."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_img_consts[] = {
    {NULL, {0}, NULL},
};
