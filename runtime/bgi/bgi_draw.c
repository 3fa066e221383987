/* bgi_draw: the BGI drawing calls on top of d2, exact with the identity
 * (or an integer translation), as float polygons under other transforms
 * or in anti-aliased mode. */
#include "bgi.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define EXACT_LIMIT 1073741824.0 /* device coordinates beyond 2^30 take the float path */
#define CURVE_PTS 65536          /* most vertices of one transformed curve */

/* {====== Mapping ======} */

/* Map a user point to integer device pixels exactly (identity or integer
 * translation, no anti-aliasing). Returns 0 when the float path is needed. */
static int exact_pt(const BgiState *st, double x, double y, int *X, int *Y)
{
    const double *m = st->m;
    if (st->aa || m[0] != 1 || m[1] != 0 || m[2] != 0 || m[3] != 1 || m[4] != floor(m[4]) ||
        m[5] != floor(m[5]))
        return 0;
    double dx, dy;
    bgi_to_device(st, x, y, &dx, &dy);
    if (!(fabs(dx) < EXACT_LIMIT && fabs(dy) < EXACT_LIMIT))
        return 0;
    *X = (int)dx;
    *Y = (int)dy;
    return 1;
}

#if defined(__GNUC__)
#define ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ALWAYS_INLINE inline
#endif

/* A user point rounded to the nearest device pixel (putpixel, seeds).
 * Returns 0 if it is far outside any canvas. Inline: putpixel maps one
 * point per call. */
static ALWAYS_INLINE int round_pt(const BgiState *st, double x, double y, int *X, int *Y)
{
    double dx, dy;
    bgi_to_device(st, x, y, &dx, &dy);
    if (!(fabs(dx) < 4e15 && fabs(dy) < 4e15))
        return 0; /* far out (or nan): floor would give the same answer below */
    /* floor(v + 0.5) without a libm call (exact below 2^52) */
    double fx = (double)(int64_t)(dx + 0.5), fy = (double)(int64_t)(dy + 0.5);
    dx = fx > dx + 0.5 ? fx - 1 : fx;
    dy = fy > dy + 0.5 ? fy - 1 : fy;
    if (!(fabs(dx) < EXACT_LIMIT && fabs(dy) < EXACT_LIMIT))
        return 0;
    *X = (int)dx;
    *Y = (int)dy;
    return 1;
}

/* Map n user points (xy, 2n doubles) to device space into out. */
static void map_pts(const BgiState *st, const double *xy, int n, double *out)
{
    for (int i = 0; i < n; i++)
        bgi_to_device(st, xy[2 * i], xy[2 * i + 1], &out[2 * i], &out[2 * i + 1]);
}

/* The pen of line-type calls (write mode) or of outlines (COPY). */
static D2Pen state_pen(const BgiState *st, const ImgDoc *d, int line_type)
{
    RsOp op = line_type ? (RsOp)st->write_mode : RS_OP_COPY;
    D2Pen pen;
    pen.paint = bgi_paint(d, st->color, op);
    pen.pattern = (uint16_t)bgi_line_pattern(st);
    pen.thickness = st->thickness;
    return pen;
}

/* The current fill: pattern 1 bits in the fill colour, 0 bits background. */
static D2Fill state_fill(const BgiState *st, const ImgDoc *d)
{
    D2Fill f;
    f.fg = bgi_paint(d, st->fill_color, RS_OP_COPY);
    f.bg = bgi_paint(d, bgi_color_index(0), RS_OP_COPY);
    bgi_fill_tile(st, st->fill_style, f.pat);
    return f;
}

static int fill_is_solid(const D2Fill *f)
{
    for (int i = 0; i < 8; i++)
        if (f->pat[i] != 0xFF)
            return 0;
    return 1;
}

/* {====== Segments, polylines, polygons ======} */

/* One segment between user points with a pen. */
static int seg(RsCtx *ctx, const BgiState *st, RsCanvas *c, double x0, double y0, double x1,
               double y1, const D2Pen *pen)
{
    int X0, Y0, X1, Y1;
    if (exact_pt(st, x0, y0, &X0, &Y0) && exact_pt(st, x1, y1, &X1, &Y1)) {
        d2_line(c, X0, Y0, X1, Y1, pen);
        return RS_OK;
    }
    double a[4];
    bgi_to_device(st, x0, y0, &a[0], &a[1]);
    bgi_to_device(st, x1, y1, &a[2], &a[3]);
    if (!st->aa)
        return d2_line_f(ctx, c, a[0], a[1], a[2], a[3], pen);
    if (pen->thickness <= 1)
        return d2_line_wu(ctx, c, a[0], a[1], a[2], a[3], &pen->paint);
    return d2_stroke_aa(ctx, c, a, 2, false, pen->thickness, &pen->paint);
}

/* A polyline of n user points; segment by segment (style restarts at each
 * vertex) or, anti-aliased, as one stroke. */
static int polyline(RsCtx *ctx, const BgiState *st, RsCanvas *c, const double *xy, int n,
                    bool closed, const D2Pen *pen)
{
    if (!st->aa) {
        int r = RS_OK;
        for (int i = 0; i + 1 < n && r == RS_OK; i++)
            r = seg(ctx, st, c, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], pen);
        if (r == RS_OK && closed && n > 2)
            r = seg(ctx, st, c, xy[2 * n - 2], xy[2 * n - 1], xy[0], xy[1], pen);
        if (r == RS_OK && n == 1)
            r = seg(ctx, st, c, xy[0], xy[1], xy[0], xy[1], pen);
        return r;
    }
    double *dev = rs_malloc(ctx, sizeof *dev * 2 * (size_t)n);
    if (!dev)
        return RS_ERR;
    map_pts(st, xy, n, dev);
    int r = d2_stroke_aa(ctx, c, dev, n, closed, pen->thickness, &pen->paint);
    rs_free(ctx, dev);
    return r;
}

/* Fill n user points (a polygon) with the fill, anti-aliased when asked
 * and the fill is solid. */
static int polyfill(RsCtx *ctx, const BgiState *st, RsCanvas *c, const double *xy, int n,
                    D2Rule rule, const D2Fill *f)
{
    double *dev = rs_malloc(ctx, sizeof *dev * 2 * (size_t)n);
    if (!dev)
        return RS_ERR;
    map_pts(st, xy, n, dev);
    int r = st->aa && fill_is_solid(f) ? d2_fill_polys_aa(ctx, c, dev, &n, 1, rule, &f->fg)
                                       : d2_fill_polys(ctx, c, dev, &n, 1, rule, f);
    rs_free(ctx, dev);
    return r;
}

/* int pairs to doubles (n points), or NULL. */
static double *int_pts(RsCtx *ctx, int n, const int *pts)
{
    double *xy = rs_malloc(ctx, sizeof *xy * 2 * (size_t)n);
    if (xy)
        for (int i = 0; i < 2 * n; i++)
            xy[i] = pts[i];
    return xy;
}

/* {====== Curves ======} */

/* Points of the user-space ellipse arc from angle a0 over span degrees,
 * mapped to the device, dense enough for the device size. *n gets the
 * count (>= 2); NULL on out of memory. A pie prepends the centre. */
static double *curve_pts(RsCtx *ctx, const BgiState *st, double x, double y, double rx,
                         double ry, int a0, int span, int pie, int *n)
{
    const double *m = st->m;
    double norm = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3]);
    double r = fmax(rx, ry) * norm, sweep = span * (PI / 180.0);
    double step = r > 0.1 ? 2.0 * acos(1.0 - 0.1 / r) : PI / 4;
    double nd = ceil(sweep / step);
    int k = nd < 1 ? 1 : nd > CURVE_PTS - 2 ? CURVE_PTS - 2 : (int)nd;
    double *xy = rs_malloc(ctx, sizeof *xy * 2 * ((size_t)k + 2));
    if (!xy)
        return NULL;
    int o = 0;
    if (pie)
        bgi_to_device(st, x, y, &xy[0], &xy[1]), o = 1;
    for (int i = 0; i <= k; i++) {
        double t = (a0 + (double)span * i / k) * (PI / 180.0);
        bgi_to_device(st, x + rx * cos(t), y - ry * sin(t), &xy[2 * (o + i)],
                      &xy[2 * (o + i) + 1]);
    }
    *n = k + 1 + o;
    return xy;
}

/* Outline of an ellipse arc in paint p with the state's thickness. */
static int curve_outline(RsCtx *ctx, const BgiState *st, RsCanvas *c, int x, int y, int rx,
                         int ry, int a0, int a1, const RsPaint *p)
{
    int X, Y;
    if (exact_pt(st, x, y, &X, &Y))
        return d2_arc(ctx, c, X, Y, rx, ry, a0, a1, st->thickness, p);
    if (rx < 0 || ry < 0)
        return rs_fail(ctx, "radius must not be negative (got %d)", rx < 0 ? rx : ry);
    int n, span = d2_arc_span(&a0, a1);
    double *xy = curve_pts(ctx, st, x, y, rx, ry, a0, span, 0, &n);
    if (!xy)
        return RS_ERR;
    int r;
    if (st->aa) {
        r = d2_stroke_aa(ctx, c, xy, n, span == 360, st->thickness, p);
    } else {
        D2Pen pen = d2_pen(p);
        pen.thickness = st->thickness;
        r = d2_polyline(ctx, c, xy, n, false, &pen);
    }
    rs_free(ctx, xy);
    return r;
}

/* Filled ellipse (pie = 0) or pie slice with the state's fill. */
static int curve_fill(RsCtx *ctx, const BgiState *st, RsCanvas *c, const D2Fill *f, int x,
                      int y, int rx, int ry, int a0, int a1, int pie)
{
    int X, Y;
    if (exact_pt(st, x, y, &X, &Y))
        return pie ? d2_fill_pie(ctx, c, X, Y, rx, ry, a0, a1, f)
                   : d2_fill_ellipse(ctx, c, X, Y, rx, ry, f);
    if (rx < 0 || ry < 0)
        return rs_fail(ctx, "radius must not be negative (got %d)", rx < 0 ? rx : ry);
    int n, span = d2_arc_span(&a0, a1);
    double *xy = curve_pts(ctx, st, x, y, rx, ry, a0, span, pie && span < 360, &n);
    if (!xy)
        return RS_ERR;
    int r = st->aa && fill_is_solid(f) ? d2_fill_polys_aa(ctx, c, xy, &n, 1, D2_EVENODD, &f->fg)
                                       : d2_fill_polys(ctx, c, xy, &n, 1, D2_EVENODD, f);
    rs_free(ctx, xy);
    return r;
}

/* The circle's y radius: r * xasp / yasp, rounded. */
static int aspect_ry(const BgiState *st, int r)
{
    return (int)floor((double)r * st->aspect_x / st->aspect_y + 0.5);
}

static void set_arc(BgiState *st, int x, int y, int rx, int ry, int a0, int a1)
{
    st->arc.x = x;
    st->arc.y = y;
    d2_arc_point(x, y, rx, ry, a0, &st->arc.xstart, &st->arc.ystart);
    d2_arc_point(x, y, rx, ry, a1, &st->arc.xend, &st->arc.yend);
}

/* {====== Public calls ======} */

void bgi_initgraph(BgiState *st, ImgDoc *d)
{
    bgi_graphdefaults(st, d);
    bgi_cleardevice(st, d);
    st->result = BGI_grOk;
}

void bgi_cleardevice(BgiState *st, ImgDoc *d)
{
    RsPaint p = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    img_layer_fill(d, d->layers[d->current], &p);
    st->cpx = st->cpy = 0;
}

void bgi_clearviewport(BgiState *st, ImgDoc *d)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    rs_canvas_clip(&c, st->vp_left, st->vp_top, st->vp_right, st->vp_bottom);
    RsPaint p = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    D2Fill f = d2_fill_solid(&p);
    d2_fill_rect(&c, st->vp_left, st->vp_top, st->vp_right, st->vp_bottom, &f);
    st->cpx = st->cpy = 0;
}

int bgi_putpixel(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor col)
{
    int X, Y;
    if (!round_pt(st, x, y, &X, &Y))
        return RS_OK;
    RsPaint p = bgi_paint(d, col, RS_OP_COPY);
    ImgLayer *l = d->layers[d->current];
    if (!l->img || p.op != RS_OP_COPY) { /* a mask being painted, or a blend */
        RsCanvas c;
        bgi_canvas(st, d, &c);
        rs_plot(&c, X, Y, &p);
        return RS_OK;
    }
    /* the common case, as rs_plot on bgi_canvas would do it: one clip test
     * (the layer, and the viewport when clipping), the pixel counted, and
     * its colour and palette index written in place */
    if (X < 0 || Y < 0 || X >= l->img->w || Y >= l->img->h)
        return RS_OK;
    if (st->vp_clip &&
        (X < st->vp_left || X > st->vp_right || Y < st->vp_top || Y > st->vp_bottom))
        return RS_OK;
    /* a layer without its plane yet makes it for an index other than the
     * one all its pixels have (before the pixel is counted: a caller may
     * try again on another path) */
    if (!l->index && p.index != l->index_fill && img_layer_index(ctx, d, l) != RS_OK)
        return RS_ERR;
    if (d->ctx && rs_tick(d->ctx, 1) != RS_OK)
        return RS_OK; /* stopped: the caller sees ctx->stopped */
    memcpy(rs_px(l->img, X, Y), p.rgba, 4);
    if (l->index)
        l->index[(size_t)Y * (size_t)d->w + (size_t)X] = p.index;
    return RS_OK;
}

BgiColor bgi_getpixel(const BgiState *st, ImgDoc *d, int x, int y)
{
    RsCanvas c;
    int X, Y;
    uint8_t rgba[4], idx;
    img_doc_canvas(d, &c);
    if (!round_pt(st, x, y, &X, &Y) || !rs_read(&c, X, Y, rgba, &idx))
        return bgi_color_index(0);
    if (idx != RS_NOINDEX)
        return bgi_color_index(idx);
    return bgi_color_rgba(rgba[0], rgba[1], rgba[2], rgba[3]);
}

int bgi_line(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Pen pen = state_pen(st, d, 1);
    return seg(ctx, st, &c, x0, y0, x1, y1, &pen);
}

int bgi_lineto(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y)
{
    int r = bgi_line(ctx, st, d, st->cpx, st->cpy, x, y);
    st->cpx = x;
    st->cpy = y;
    return r;
}

int bgi_linerel(RsCtx *ctx, BgiState *st, ImgDoc *d, int dx, int dy)
{
    int x = (int)((unsigned)st->cpx + (unsigned)dx), y = (int)((unsigned)st->cpy + (unsigned)dy);
    return bgi_lineto(ctx, st, d, x, y);
}

/* Rectangle outline with a pen: exact edges without repeated corners, or
 * a closed 4-gon through the transform. */
static int rect_outline(RsCtx *ctx, const BgiState *st, RsCanvas *c, int l, int t, int r, int b,
                        const D2Pen *pen)
{
    int X0, Y0, X1, Y1;
    if (l > r)
        X0 = l, l = r, r = X0;
    if (t > b)
        Y0 = t, t = b, b = Y0;
    if (exact_pt(st, l, t, &X0, &Y0) && exact_pt(st, r, b, &X1, &Y1)) {
        d2_line(c, X0, Y0, X1, Y0, pen);
        if (Y1 != Y0)
            d2_line(c, X0, Y1, X1, Y1, pen);
        if (Y1 - Y0 >= 2) {
            d2_line(c, X0, Y0 + 1, X0, Y1 - 1, pen);
            if (X1 != X0)
                d2_line(c, X1, Y0 + 1, X1, Y1 - 1, pen);
        }
        return RS_OK;
    }
    double q[8] = {l, t, r, t, r, b, l, b};
    return polyline(ctx, st, c, q, 4, true, pen);
}

int bgi_rectangle(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Pen pen = state_pen(st, d, 1);
    return rect_outline(ctx, st, &c, l, t, r, b, &pen);
}

int bgi_drawpoly(RsCtx *ctx, BgiState *st, ImgDoc *d, int n, const int *pts)
{
    if (n < 1 || n > D2_MAX_POINTS) {
        st->result = BGI_grError;
        return rs_fail(ctx, "drawpoly needs 1..%d points (got %d)", D2_MAX_POINTS, n);
    }
    double *xy = int_pts(ctx, n, pts);
    if (!xy)
        return RS_ERR;
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Pen pen = state_pen(st, d, 1);
    int r = polyline(ctx, st, &c, xy, n, false, &pen);
    rs_free(ctx, xy);
    return r;
}

int bgi_circle(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int r)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    return curve_outline(ctx, st, &c, x, y, r, aspect_ry(st, r), 0, 360, &p);
}

int bgi_arc(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int r)
{
    return bgi_ellipse(ctx, st, d, x, y, st_a, end_a, r, aspect_ry(st, r));
}

int bgi_ellipse(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int rx,
                int ry)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    int r = curve_outline(ctx, st, &c, x, y, rx, ry, st_a, end_a, &p);
    if (r == RS_OK)
        set_arc(st, x, y, rx, ry, st_a, end_a);
    return r;
}

int bgi_bar(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Fill f = state_fill(st, d);
    int X0, Y0, X1, Y1;
    if (exact_pt(st, l, t, &X0, &Y0) && exact_pt(st, r, b, &X1, &Y1)) {
        d2_fill_rect(&c, X0, Y0, X1, Y1, &f);
        return RS_OK;
    }
    double lo = fmin(l, r) - 0.5, hi = fmax(l, r) + 0.5, to = fmin(t, b) - 0.5,
           bo = fmax(t, b) + 0.5;
    double q[8] = {lo, to, hi, to, hi, bo, lo, bo};
    return polyfill(ctx, st, &c, q, 4, D2_EVENODD, &f);
}

int bgi_bar3d(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b, int depth,
              int top)
{
    if (l > r) {
        int k = l;
        l = r, r = k;
    }
    if (t > b) {
        int k = t;
        t = b, b = k;
    }
    int res = bgi_bar(ctx, st, d, l, t, r, b);
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Pen pen = state_pen(st, d, 0);
    if (res == RS_OK)
        res = rect_outline(ctx, st, &c, l, t, r, b, &pen);
    double dd = depth;
    if (res == RS_OK && top) {
        double q[8] = {l, t, l + dd, t - dd, r + dd, t - dd, r, t};
        res = polyline(ctx, st, &c, q, 4, false, &pen);
    }
    if (res == RS_OK && depth != 0) {
        double q[6] = {r + dd, t - dd, r + dd, b - dd, r, b};
        res = polyline(ctx, st, &c, q, 3, false, &pen);
    }
    return res;
}

/* Fill, outline arc and (for slices) the two radii of a filled curve. */
static int filled_curve(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int a0, int a1,
                        int rx, int ry, int pie)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Fill f = state_fill(st, d);
    int r = curve_fill(ctx, st, &c, &f, x, y, rx, ry, a0, a1, pie);
    if (r != RS_OK) {
        if (r == RS_ERR)
            st->result = BGI_grNoScanMem;
        return r;
    }
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    r = curve_outline(ctx, st, &c, x, y, rx, ry, a0, a1, &p);
    int s = a0, span = d2_arc_span(&s, a1);
    if (r == RS_OK && pie && span < 360) {
        D2Pen pen = d2_pen(&p);
        pen.thickness = st->thickness;
        double ca = cos(s * PI / 180), sa = sin(s * PI / 180);
        double cb = cos((s + span) * PI / 180), sb = sin((s + span) * PI / 180);
        int xs, ys, xe, ye, X, Y;
        d2_arc_point(x, y, rx, ry, s, &xs, &ys);
        d2_arc_point(x, y, rx, ry, s + span, &xe, &ye);
        int ex = exact_pt(st, x, y, &X, &Y); /* exact: to the rounded arc ends */
        r = seg(ctx, st, &c, x, y, ex ? xs : x + rx * ca, ex ? ys : y - ry * sa, &pen);
        if (r == RS_OK)
            r = seg(ctx, st, &c, x, y, ex ? xe : x + rx * cb, ex ? ye : y - ry * sb, &pen);
    }
    if (r == RS_OK && pie)
        set_arc(st, x, y, rx, ry, a0, a1);
    return r;
}

int bgi_fillellipse(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int rx, int ry)
{
    return filled_curve(ctx, st, d, x, y, 0, 360, rx, ry, 0);
}

int bgi_pieslice(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int r)
{
    return filled_curve(ctx, st, d, x, y, st_a, end_a, r, aspect_ry(st, r), 1);
}

int bgi_sector(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int rx,
               int ry)
{
    return filled_curve(ctx, st, d, x, y, st_a, end_a, rx, ry, 1);
}

int bgi_fillpoly(RsCtx *ctx, BgiState *st, ImgDoc *d, int n, const int *pts)
{
    if (n < 3 || n > D2_MAX_POINTS) {
        st->result = BGI_grError;
        return rs_fail(ctx, "fillpoly needs 3..%d points (got %d)", D2_MAX_POINTS, n);
    }
    double *xy = int_pts(ctx, n, pts);
    if (!xy)
        return RS_ERR;
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Fill f = state_fill(st, d);
    D2Pen pen = state_pen(st, d, 0);
    int r = polyfill(ctx, st, &c, xy, n, D2_EVENODD, &f);
    if (r == RS_ERR)
        st->result = BGI_grNoScanMem;
    if (r == RS_OK)
        r = polyline(ctx, st, &c, xy, n, true, &pen);
    rs_free(ctx, xy);
    return r;
}

/* Seed fills at a device seed inside the viewport. */
static int seed_fill(RsCtx *ctx, BgiState *st, ImgDoc *d, int X, int Y, const BgiColor *border,
                     int conn)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    rs_canvas_clip(&c, st->vp_left, st->vp_top, st->vp_right, st->vp_bottom);
    D2Fill f = state_fill(st, d);
    int r;
    if (border) {
        RsPaint b = bgi_paint(d, *border, RS_OP_COPY);
        r = d2_boundary_fill(ctx, &c, X, Y, &b, &f, conn);
    } else {
        r = d2_flood_fill(ctx, &c, X, Y, &f, conn);
    }
    if (r == RS_ERR)
        st->result = BGI_grNoFloodMem;
    return r;
}

int bgi_floodfill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor border)
{
    int X, Y;
    if (!round_pt(st, x, y, &X, &Y))
        return RS_OK;
    return seed_fill(ctx, st, d, X, Y, &border, 4);
}

/* {====== The course's algorithms ======} */

/* v + o, saturated to the int range. */
static int off(int v, int o)
{
    long long s = (long long)v + o;
    return s > 2147483647 ? 2147483647 : s < -2147483647 - 1 ? -2147483647 - 1 : (int)s;
}

int bgi_line_dda(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1)
{
    (void)ctx;
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    d2_line_dda(&c, off(x0, st->vp_left), off(y0, st->vp_top), off(x1, st->vp_left),
                off(y1, st->vp_top), &p);
    return RS_OK;
}

int bgi_line_bresenham(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1)
{
    (void)ctx;
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    d2_line_bresenham(&c, off(x0, st->vp_left), off(y0, st->vp_top), off(x1, st->vp_left),
                      off(y1, st->vp_top), &p);
    return RS_OK;
}

int bgi_circle_midpoint(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int r)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    return d2_circle(ctx, &c, off(x, st->vp_left), off(y, st->vp_top), r, &p);
}

int bgi_ellipse_midpoint(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int rx, int ry)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    return d2_ellipse(ctx, &c, off(x, st->vp_left), off(y, st->vp_top), rx, ry, &p);
}

int bgi_scanfill(RsCtx *ctx, BgiState *st, ImgDoc *d, const double *xy, int n, D2Rule rule)
{
    if (n < 3 || n > D2_MAX_POINTS)
        return rs_fail(ctx, "a polygon needs 3..%d points (got %d)", D2_MAX_POINTS, n);
    if (d2_check_coords(ctx, xy, n) != RS_OK)
        return RS_ERR;
    RsCanvas c;
    bgi_canvas(st, d, &c);
    D2Fill f = state_fill(st, d);
    return polyfill(ctx, st, &c, xy, n, rule, &f);
}

int bgi_boundary_fill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor border,
                      int conn)
{
    return seed_fill(ctx, st, d, off(x, st->vp_left), off(y, st->vp_top), &border, conn);
}

int bgi_flood_fill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int conn)
{
    return seed_fill(ctx, st, d, off(x, st->vp_left), off(y, st->vp_top), NULL, conn);
}
