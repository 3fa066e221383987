/* bi_img_filter: spatial filters, effects and distortions (runtime/image/filter.h)
 * and gradient fills. Each builtin checks its arguments, packs them into a
 * small struct and runs a wrapper through img_run: on the current layer,
 * inside the selection, undoable once with fade(). */
#include "bi_img.h"

#include "image/blend.h"
#include "image/select.h"

#include <math.h>
#include <string.h>

/* The edge mode of argument i. */
static FltEdge edge_arg(Interp *I, BiArgs *a, int i)
{
    static const char *const names[] = {"clamp", "wrap", "mirror"};
    return (FltEdge)img_choice(I, a, i, "edge", names, 3);
}

/* {====== Convolution and blurs ======} */

typedef struct Conv {
    FltKernel k;
    FltEdge edge;
} Conv;

static int op_convolve(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Conv *c = ud;
    return flt_convolve(ctx, img, sel, &c->k, c->edge);
}

/* The kernel of argument i: rows (a list of equal-length lists of numbers)
 * or a flat list of n*n numbers; both sides odd, at most FLT_KERNEL_MAX. */
static double *kernel_arg(Interp *I, BiArgs *a, int i, int *w, int *h)
{
    ObjList *l = AS_LIST(a->v[i]);
    bool rows = l->len > 0 && val_is(l->items[0], OBJ_LIST);
    int nh = l->len, nw = rows ? AS_LIST(l->items[0])->len : 0;
    if (!rows) {
        nw = nh = (int)lround(sqrt((double)l->len));
        if (nw * nw != l->len)
            bi_arg_error(I, a, i, "a flat kernel must have n*n numbers, got %d", l->len);
    }
    if (nw < 1 || nh < 1 || nw % 2 == 0 || nh % 2 == 0 || nw > FLT_KERNEL_MAX || nh > FLT_KERNEL_MAX)
        bi_arg_error(I, a, i, "kernel sides must be odd, 1..%d, got %dx%d", FLT_KERNEL_MAX, nw, nh);
    double *k = bi_points_buffer(I, (size_t)nw * nh);
    for (int y = 0; y < nh; y++) {
        const ObjList *row = rows ? AS_LIST(l->items[y]) : NULL;
        if (rows && (!val_is(l->items[y], OBJ_LIST) || row->len != nw))
            bi_arg_error(I, a, i, "row %d must be a list of %d numbers", y + 1, nw);
        for (int x = 0; x < nw; x++) {
            Value v = rows ? row->items[x] : l->items[y * nw + x];
            if (v.type != VAL_NUM || !isfinite(v.as.num))
                bi_arg_error(I, a, i, "kernel entries must be finite numbers");
            k[y * nw + x] = v.as.num;
        }
    }
    *w = nw, *h = nh;
    return k;
}

Value img_bi_convolve(Interp *I, BiArgs *a)
{
    Conv c;
    int w, h;
    double *k = kernel_arg(I, a, 0, &w, &h);
    flt_kernel_init(&c.k, w, h, k);
    if (a->given[1]) {
        c.k.divisor = bi_num(a, 1);
        if (c.k.divisor == 0 || !isfinite(c.k.divisor))
            bi_arg_error(I, a, 1, "divisor must be a nonzero number, got %g", c.k.divisor);
    }
    c.k.bias = img_num_in(I, a, 2, -255, 255);
    c.edge = edge_arg(I, a, 3);
    c.k.alpha = bi_bool(a, 4) ? FLT_ALPHA_PREMUL : FLT_ALPHA_KEEP;
    img_run(I, op_convolve, &c);
    return val_nil();
}

/* A filter of one number (or int) and an edge mode. */
typedef struct Simple {
    double v, w;
    int n;
    FltEdge edge;
} Simple;

static int op_box(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_box_blur(ctx, img, sel, s->n, s->edge);
}

Value img_bi_box_blur(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 0, 2000), .edge = edge_arg(I, a, 1)};
    img_run(I, op_box, &s);
    return val_nil();
}

static int op_gauss(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_gaussian(ctx, img, sel, s->v, s->edge);
}

Value img_bi_gaussian_blur(Interp *I, BiArgs *a)
{
    Simple s = {.v = img_num_in(I, a, 0, 0, 500), .edge = edge_arg(I, a, 1)};
    img_run(I, op_gauss, &s);
    return val_nil();
}

static int op_motion(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_motion_blur(ctx, img, sel, s->w, s->v, s->edge);
}

Value img_bi_motion_blur(Interp *I, BiArgs *a)
{
    Simple s = {.v = img_num_in(I, a, 0, 0, 1000), .w = img_num_in(I, a, 1, -3600, 3600),
                .edge = edge_arg(I, a, 2)};
    img_run(I, op_motion, &s);
    return val_nil();
}

static int op_sharpen(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_sharpen(ctx, img, sel, s->v, s->edge);
}

Value img_bi_sharpen(Interp *I, BiArgs *a)
{
    Simple s = {.v = img_num_in(I, a, 0, 0, 10), .edge = edge_arg(I, a, 1)};
    img_run(I, op_sharpen, &s);
    return val_nil();
}

typedef struct Unsharp {
    FltUnsharp p;
    FltEdge edge;
} Unsharp;

static int op_unsharp(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Unsharp *u = ud;
    return flt_unsharp(ctx, img, sel, &u->p, u->edge);
}

Value img_bi_unsharp_mask(Interp *I, BiArgs *a)
{
    Unsharp u;
    flt_unsharp_defaults(&u.p);
    u.p.amount = img_num_in(I, a, 0, 0, 1000) / 100;
    u.p.radius = img_num_in(I, a, 1, 0.1, 250);
    u.p.threshold = img_int_in(I, a, 2, 0, 255);
    u.edge = edge_arg(I, a, 3);
    img_run(I, op_unsharp, &u);
    return val_nil();
}

static int op_emboss(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_emboss(ctx, img, sel, s->edge);
}

Value img_bi_emboss(Interp *I, BiArgs *a)
{
    Simple s = {.edge = edge_arg(I, a, 0)};
    img_run(I, op_emboss, &s);
    return val_nil();
}

static int op_edges(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_edges(ctx, img, sel, (FltEdgeOp)s->n, s->edge);
}

Value img_bi_edges(Interp *I, BiArgs *a)
{
    int m = flt_edge_op_parse(bi_str(a, 0));
    if (m < 0)
        bi_arg_error(I, a, 0, "unknown edge detector \"%s\" (use \"sobel\", \"prewitt\", "
                              "\"laplace\", \"laplace8\" or \"canny\")", bi_str(a, 0));
    Simple s = {.n = m, .edge = edge_arg(I, a, 1)};
    img_run(I, op_edges, &s);
    return val_nil();
}

/* {====== Rank filters and noise ======} */

static int op_median(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_median(ctx, img, sel, s->n, s->edge);
}

static int op_erode(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_minimum(ctx, img, sel, s->n, s->edge);
}

static int op_dilate(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_maximum(ctx, img, sel, s->n, s->edge);
}

Value img_bi_median(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 1, 100), .edge = edge_arg(I, a, 1)};
    img_run(I, op_median, &s);
    return val_nil();
}

Value img_bi_erode(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 1, 1000), .edge = edge_arg(I, a, 1)};
    img_run(I, op_erode, &s);
    return val_nil();
}

Value img_bi_dilate(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 1, 1000), .edge = edge_arg(I, a, 1)};
    img_run(I, op_dilate, &s);
    return val_nil();
}

static int op_noise(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    return flt_noise(ctx, img, sel, ud);
}

Value img_bi_add_noise(Interp *I, BiArgs *a)
{
    FltNoise p;
    flt_noise_defaults(&p);
    p.amount = img_num_in(I, a, 0, 0, 255);
    int k = flt_noise_parse(bi_str(a, 1));
    if (k < 0)
        bi_arg_error(I, a, 1, "unknown noise \"%s\" (use \"gaussian\", \"uniform\" or "
                              "\"salt_pepper\")", bi_str(a, 1));
    p.kind = (FltNoiseKind)k;
    p.mono = bi_bool(a, 2);
    p.seed = (uint64_t)img_int_in(I, a, 3, 0, 1000000000);
    img_run(I, op_noise, &p);
    return val_nil();
}

typedef struct Denoise {
    FltDenoise p;
    FltEdge edge;
} Denoise;

static int op_denoise(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Denoise *d = ud;
    return flt_denoise(ctx, img, sel, &d->p, d->edge);
}

Value img_bi_denoise(Interp *I, BiArgs *a)
{
    Denoise d;
    flt_denoise_defaults(&d.p);
    d.p.radius = img_int_in(I, a, 0, 1, 10);
    d.p.strength = img_num_in(I, a, 1, 1, 255);
    d.edge = edge_arg(I, a, 2);
    img_run(I, op_denoise, &d);
    return val_nil();
}

/* {====== Effects ======} */

static int op_pixelate(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_pixelate(ctx, img, sel, s->n);
}

Value img_bi_pixelate(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 1, 4096)};
    img_run_boxed(I, op_pixelate, &s);
    return val_nil();
}

static int op_oil(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_oil_paint(ctx, img, sel, s->n, (int)s->v);
}

Value img_bi_oil_paint(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 1, 20), .v = img_int_in(I, a, 1, 2, 256)};
    img_run(I, op_oil, &s);
    return val_nil();
}

static int op_vignette(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    return flt_vignette(ctx, img, sel, ud);
}

Value img_bi_vignette(Interp *I, BiArgs *a)
{
    FltVignette p;
    flt_vignette_defaults(&p);
    p.amount = img_num_in(I, a, 0, 0, 1);
    p.radius = img_num_in(I, a, 1, 0, 1);
    p.softness = img_num_in(I, a, 2, 0.01, 2);
    if (a->given[3])
        img_rgb(I, a, 3, p.rgb);
    if (a->given[4]) {
        bi_point(a, 4, &p.cx, &p.cy);
        if (!(p.cx >= 0 && p.cx <= 1 && p.cy >= 0 && p.cy <= 1))
            bi_arg_error(I, a, 4, "the centre is a fraction of the size, (0..1, 0..1), got "
                                  "(%g, %g)", p.cx, p.cy);
    }
    img_run_boxed(I, op_vignette, &p);
    return val_nil();
}

static int op_solarize(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Simple *s = ud;
    return flt_solarize(ctx, img, sel, s->n);
}

Value img_bi_solarize(Interp *I, BiArgs *a)
{
    Simple s = {.n = img_int_in(I, a, 0, 0, 255)};
    img_run(I, op_solarize, &s);
    return val_nil();
}

static int op_halftone(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    return flt_halftone(ctx, img, sel, ud);
}

Value img_bi_halftone(Interp *I, BiArgs *a)
{
    FltHalftone p;
    flt_halftone_defaults(&p);
    p.cell = img_num_in(I, a, 0, 2, 256);
    p.angle = img_num_in(I, a, 1, -3600, 3600);
    p.color = bi_bool(a, 2);
    img_run_boxed(I, op_halftone, &p);
    return val_nil();
}

/* {====== Distortions ======} */

typedef struct Wave {
    FltWave w;
    FltRipple r;
    FltEdge edge;
} Wave;

static int op_wave(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Wave *w = ud;
    return flt_wave(ctx, img, sel, &w->w, w->edge);
}

static int op_ripple(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Wave *w = ud;
    return flt_ripple(ctx, img, sel, &w->r, w->edge);
}

Value img_bi_wave(Interp *I, BiArgs *a)
{
    Wave w;
    flt_wave_defaults(&w.w);
    w.w.amplitude = img_num_in(I, a, 0, 0, 1000);
    w.w.wavelength = img_num_in(I, a, 1, 1, 100000);
    w.w.phase = img_num_in(I, a, 2, -3600, 3600);
    w.w.vertical = bi_bool(a, 3);
    w.edge = edge_arg(I, a, 4);
    img_run_boxed(I, op_wave, &w);
    return val_nil();
}

Value img_bi_ripple(Interp *I, BiArgs *a)
{
    Wave w;
    flt_ripple_defaults(&w.r);
    w.r.amplitude = img_num_in(I, a, 0, 0, 1000);
    w.r.wavelength = img_num_in(I, a, 1, 1, 100000);
    w.r.phase = img_num_in(I, a, 2, -3600, 3600);
    w.edge = edge_arg(I, a, 3);
    img_run_boxed(I, op_ripple, &w);
    return val_nil();
}

/* Twirl, pinch and spherize: an amount, a radius, an edge mode. */
typedef struct Warp {
    double amount, radius;
    FltEdge edge;
    int kind; /* 0 twirl, 1 pinch, 2 spherize */
} Warp;

static int op_warp(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Warp *w = ud;
    if (w->kind == 0)
        return flt_twirl(ctx, img, sel, w->amount, w->radius, w->edge);
    if (w->kind == 1)
        return flt_pinch(ctx, img, sel, w->amount, w->radius, w->edge);
    return flt_spherize(ctx, img, sel, w->amount, w->radius, w->edge);
}

static Value warp(Interp *I, BiArgs *a, int kind)
{
    Warp w = {.kind = kind};
    w.amount = kind == 0 ? img_num_in(I, a, 0, -3600, 3600) : img_num_in(I, a, 0, -100, 100) / 100;
    w.radius = img_num_in(I, a, 1, 0.01, 4);
    w.edge = edge_arg(I, a, 2);
    img_run_boxed(I, op_warp, &w);
    return val_nil();
}

Value img_bi_twirl(Interp *I, BiArgs *a)
{
    return warp(I, a, 0);
}

Value img_bi_pinch(Interp *I, BiArgs *a)
{
    return warp(I, a, 1);
}

Value img_bi_spherize(Interp *I, BiArgs *a)
{
    return warp(I, a, 2);
}

/* {====== Gradients ======} */

typedef struct Grad {
    double x0, y0, dx, dy; /* start and direction */
    uint8_t c1[4], c2[4];
    bool radial;
} Grad;

/* The gradient's parameter t in 0..1 at pixel centre (x, y). */
static double grad_t(const Grad *g, int x, int y)
{
    double px = x + 0.5 - g->x0, py = y + 0.5 - g->y0, len2 = g->dx * g->dx + g->dy * g->dy;
    double t = g->radial ? sqrt((px * px + py * py) / len2) : (px * g->dx + py * g->dy) / len2;
    return t < 0 ? 0 : t > 1 ? 1 : t;
}

/* Paint the gradient over img (source-over), then keep it only inside sel. */
static int op_gradient(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    const Grad *g = ud;
    RsImage *before = sel ? rs_image_clone(ctx, img) : NULL;
    if (sel && !before)
        return RS_ERR;
    for (int y = 0; y < img->h; y++) {
        for (int x = 0; x < img->w; x++) {
            double t = grad_t(g, x, y);
            uint8_t s[4];
            for (int c = 0; c < 4; c++)
                s[c] = (uint8_t)lround(g->c1[c] + (g->c2[c] - g->c1[c]) * t);
            img_blend_pixel(IMG_BLEND_NORMAL, rs_px(img, x, y), s, 1);
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK) {
            rs_image_free(ctx, before);
            return RS_STOP;
        }
    }
    if (sel)
        img_apply_masked(img, before, sel);
    rs_image_free(ctx, before);
    return RS_OK;
}

static void rgba_of(Interp *I, Color c, uint8_t out[4])
{
    img_color_rgb(I, c, out);
    out[3] = c.a;
}

/* gradient(from, to, c1, c2, shape): c1 at from, c2 at to (and beyond). */
Value img_bi_gradient(Interp *I, BiArgs *a)
{
    static const char *const shapes[] = {"linear", "radial"};
    Grad g;
    double x1, y1;
    bi_point(a, 0, &g.x0, &g.y0);
    bi_point(a, 1, &x1, &y1);
    if (!isfinite(g.x0 + g.y0 + x1 + y1))
        bi_arg_error(I, a, 1, "the points must be finite");
    g.dx = x1 - g.x0, g.dy = y1 - g.y0;
    if (g.dx == 0 && g.dy == 0)
        bi_arg_error(I, a, 1, "the end point must differ from the start point");
    rgba_of(I, bi_color(a, 2), g.c1);
    rgba_of(I, bi_color(a, 3), g.c2);
    g.radial = img_choice(I, a, 4, "shape", shapes, 2) == 1;
    /* pixel coordinates like the drawing calls: the centre of pixel (x, y) is (x, y) */
    g.x0 += 0.5, g.y0 += 0.5;
    img_run(I, op_gradient, &g);
    return val_nil();
}
