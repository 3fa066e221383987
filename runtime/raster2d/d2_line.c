/* d2_line: Bresenham (clipped exactly, styled, thick), DDA, float-endpoint
 * lines, Xiaolin Wu's anti-aliased lines and polylines. */
#include "d2.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BIG_COORD (1LL << 29) /* beyond this, lines are clipped in floating point first */

/* A line in canonical form: pixel i (0..da) is at major a0 + i and minor
 * b0 + sb * k(i), k(i) = ceil((2 i db - da) / (2 da)) (Bresenham's rounding,
 * ties towards the start). */
typedef struct Walk {
    long long a0, b0;  /* first pixel (major, minor) */
    long long da, db;  /* major length >= 0, |minor delta| <= da */
    int sb;            /* minor direction, +1 or -1 */
    int xmajor;        /* 1 if the major axis is x */
    int swapped;       /* 1 if the endpoints were swapped to walk forwards */
} Walk;

static long long floor_div(long long p, long long q)
{
    long long d = p / q;
    return (p % q != 0 && (p < 0) != (q < 0)) ? d - 1 : d;
}

static void walk_init(Walk *w, long long x0, long long y0, long long x1, long long y1)
{
    long long dx = x1 - x0, dy = y1 - y0;
    w->xmajor = llabs(dx) >= llabs(dy);
    long long da = w->xmajor ? dx : dy;
    w->swapped = da < 0;
    if (w->swapped) {
        long long t = x0;
        x0 = x1, x1 = t, t = y0, y0 = y1, y1 = t;
        dx = -dx, dy = -dy;
    }
    w->a0 = w->xmajor ? x0 : y0;
    w->b0 = w->xmajor ? y0 : x0;
    w->da = w->xmajor ? dx : dy;
    long long db = w->xmajor ? dy : dx;
    w->sb = db < 0 ? -1 : 1;
    w->db = llabs(db);
}

/* Steps [*ia, *ib] whose pixel lies in the clip rectangle widened by
 * `margin` across the minor axis. Returns 0 if none. */
static int walk_range(const Walk *w, const RsCanvas *c, int margin, long long *ia, long long *ib)
{
    long long amin = w->xmajor ? c->cx0 : c->cy0, amax = w->xmajor ? c->cx1 : c->cy1;
    long long bmin = (w->xmajor ? c->cy0 : c->cx0) - margin;
    long long bmax = (w->xmajor ? c->cy1 : c->cx1) + margin;
    long long lo = amin - w->a0 > 0 ? amin - w->a0 : 0;
    long long hi = amax - w->a0 < w->da ? amax - w->a0 : w->da;
    long long klo = w->sb > 0 ? bmin - w->b0 : w->b0 - bmax;
    long long khi = w->sb > 0 ? bmax - w->b0 : w->b0 - bmin;
    if (lo > hi || khi < 0 || klo > w->db)
        return 0;
    if (w->db > 0) {
        /* k(i) >= klo  <=>  i > da (2 klo - 1) / (2 db);  k(i) <= khi  <=>  i <= da (2 khi + 1) / (2 db) */
        if (klo >= 1) {
            long long m = floor_div(w->da * (2 * klo - 1), 2 * w->db) + 1;
            lo = m > lo ? m : lo;
        }
        if (khi < w->db) {
            long long m = floor_div(w->da * (2 * khi + 1), 2 * w->db);
            hi = m < hi ? m : hi;
        }
    }
    *ia = lo;
    *ib = hi;
    return lo <= hi;
}

/* k(i) and Bresenham's decision variable before stepping from i. */
static void walk_at(const Walk *w, long long i, long long *k, long long *d)
{
    *k = w->da ? -floor_div(-(2 * i * w->db - w->da), 2 * w->da) : 0;
    *d = 2 * w->db * (i + 1) - w->da - 2 * w->da * *k;
}

/* Fast path: solid 1-pixel COPY line, every pixel inside the clip. */
static void walk_copy(RsCanvas *c, const Walk *w, long long ia, long long ib, const RsPaint *p)
{
    long long k, d;
    walk_at(w, ia, &k, &d);
    int x = (int)(w->xmajor ? w->a0 + ia : w->b0 + w->sb * k);
    int y = (int)(w->xmajor ? w->b0 + w->sb * k : w->a0 + ia);
    ptrdiff_t st = (ptrdiff_t)c->img->stride, ist = (ptrdiff_t)c->index_stride;
    ptrdiff_t sa = w->xmajor ? 4 : st, sb = w->xmajor ? w->sb * st : w->sb * 4;
    ptrdiff_t ia_ = w->xmajor ? 1 : ist, ib_ = w->xmajor ? w->sb * ist : w->sb;
    uint8_t *px = rs_px(c->img, x, y);
    uint32_t v;
    memcpy(&v, p->rgba, 4);
    long long two_da = 2 * w->da, two_db = 2 * w->db, n = ib - ia + 1;
    uint8_t *ix = rs_canvas_index_put(c, p->index);
    if (ix) {
        uint8_t *ip = ix + (size_t)y * c->index_stride + x, idx = p->index;
        for (; n > 0; n--, px += sa, ip += ia_) {
            memcpy(px, &v, 4);
            *ip = idx;
            if (d > 0)
                px += sb, ip += ib_, d -= two_da;
            d += two_db;
        }
        return;
    }
    for (; n > 0; n--, px += sa) {
        memcpy(px, &v, 4);
        if (d > 0)
            px += sb, d -= two_da;
        d += two_db;
    }
}

/* General path: style pattern, thickness, any write op (pixels clipped). */
static void walk_general(RsCanvas *c, const Walk *w, long long ia, long long ib, const D2Pen *pen,
                         unsigned pattern)
{
    int t = pen->thickness, lo = (t - 1) / 2, hi = t / 2;
    long long k, d;
    walk_at(w, ia, &k, &d);
    for (long long i = ia; i <= ib; i++) {
        long long j = w->swapped ? w->da - i : i;
        if ((pattern >> (15 - (j & 15))) & 1) {
            int a = (int)(w->a0 + i), b = (int)(w->b0 + w->sb * k);
            if (w->xmajor) {
                for (int o = -lo; o <= hi; o++)
                    rs_plot(c, a, b + o, &pen->paint);
            } else {
                rs_span(c, b - lo, b + hi, a, &pen->paint);
            }
        }
        if (d > 0)
            k++, d -= 2 * w->da;
        d += 2 * w->db;
    }
}

/* A line whose coordinates fit comfortably in 64-bit Bresenham maths. */
static void line_int(RsCanvas *c, long long x0, long long y0, long long x1, long long y1,
                     const D2Pen *pen, unsigned pattern)
{
    Walk w;
    walk_init(&w, x0, y0, x1, y1);
    int t = pen->thickness < 1 ? 1 : pen->thickness > D2_MAX_THICKNESS ? D2_MAX_THICKNESS
                                                                        : pen->thickness;
    D2Pen p = *pen;
    p.thickness = t;
    long long ia, ib;
    if (!walk_range(&w, c, t / 2 + 1, &ia, &ib))
        return;
    if (t == 1 && (pattern & 0xFFFF) == 0xFFFF && pen->paint.op == RS_OP_COPY) {
        if (walk_range(&w, c, 0, &ia, &ib))
            walk_copy(c, &w, ia, ib, &pen->paint);
        return;
    }
    walk_general(c, &w, ia, ib, &p, pattern);
}

static unsigned rotl16(unsigned v, long long k)
{
    unsigned s = (unsigned)(k & 15);
    v &= 0xFFFF;
    return s ? ((v << s) | (v >> (16 - s))) & 0xFFFF : v;
}

/* Clip a float segment to the clip rectangle widened by m pixels. */
static int clip_wide(const RsCanvas *c, double m, double *x0, double *y0, double *x1, double *y1,
                     double *t0)
{
    D2Window win = {c->cx0 - m, c->cy0 - m, c->cx1 + m, c->cy1 + m};
    return d2_clip_liang_barsky(&win, x0, y0, x1, y1, t0, NULL);
}

/* Draw a float segment: clip, round to pixels, keep the pattern's phase. */
static void line_float(RsCanvas *c, double x0, double y0, double x1, double y1, const D2Pen *pen)
{
    double len = fmax(fabs(x1 - x0), fabs(y1 - y0)), t0 = 0;
    double m = (pen->thickness > D2_MAX_THICKNESS ? D2_MAX_THICKNESS : pen->thickness) / 2 + 2;
    if (!clip_wide(c, m, &x0, &y0, &x1, &y1, &t0))
        return;
    long long skip = (long long)floor(t0 * len + 0.5);
    line_int(c, (long long)floor(x0 + 0.5), (long long)floor(y0 + 0.5), (long long)floor(x1 + 0.5),
             (long long)floor(y1 + 0.5), pen, rotl16(pen->pattern, skip));
}

void d2_line(RsCanvas *c, int x0, int y0, int x1, int y1, const D2Pen *pen)
{
    if (llabs(x0) > BIG_COORD || llabs(y0) > BIG_COORD || llabs(x1) > BIG_COORD ||
        llabs(y1) > BIG_COORD) {
        line_float(c, x0, y0, x1, y1, pen);
        return;
    }
    line_int(c, x0, y0, x1, y1, pen, pen->pattern);
}

void d2_line_bresenham(RsCanvas *c, int x0, int y0, int x1, int y1, const RsPaint *p)
{
    D2Pen pen = d2_pen(p);
    d2_line(c, x0, y0, x1, y1, &pen);
}

void d2_line_dda(RsCanvas *c, int x0, int y0, int x1, int y1, const RsPaint *p)
{
    double dx = (double)x1 - x0, dy = (double)y1 - y0;
    double steps = fmax(fabs(dx), fabs(dy));
    if (steps == 0) {
        rs_plot(c, x0, y0, p);
        return;
    }
    /* only the steps near the clip rectangle are visited */
    double ax = x0, ay = y0, bx = x1, by = y1, t0 = 0, t1 = 1;
    D2Window win = {c->cx0 - 1.0, c->cy0 - 1.0, c->cx1 + 1.0, c->cy1 + 1.0};
    if (!d2_clip_liang_barsky(&win, &ax, &ay, &bx, &by, &t0, &t1))
        return;
    double ia = fmax(0, floor(t0 * steps) - 1), ib = fmin(steps, ceil(t1 * steps) + 1);
    for (double i = ia; i <= ib; i++) {
        double x = floor(x0 + i * dx / steps + 0.5), y = floor(y0 + i * dy / steps + 0.5);
        if (x >= c->cx0 && x <= c->cx1 && y >= c->cy0 && y <= c->cy1)
            rs_plot(c, (int)x, (int)y, p);
    }
}

int d2_line_f(RsCtx *ctx, RsCanvas *c, double x0, double y0, double x1, double y1,
              const D2Pen *pen)
{
    double v[4] = {x0, y0, x1, y1};
    if (d2_check_coords(ctx, v, 2) != RS_OK)
        return RS_ERR;
    line_float(c, x0, y0, x1, y1, pen);
    return RS_OK;
}

/* {====== Xiaolin Wu (1991) ======} */

static double fpart(double v)
{
    return v - floor(v);
}

/* Plot with coverage f (0..1); steep lines have x and y swapped. */
static void wu_plot(RsCanvas *c, int steep, double a, double b, double f, const RsPaint *p)
{
    int cov = (int)(f * 255.0 + 0.5);
    if (steep)
        rs_plot_cov(c, (int)b, (int)a, p, cov);
    else
        rs_plot_cov(c, (int)a, (int)b, p, cov);
}

/* One endpoint of a Wu line: returns its pixel column (major axis). */
static double wu_end(RsCanvas *c, int steep, double x, double y, double grad, int last,
                     const RsPaint *p)
{
    double xe = floor(x + 0.5), ye = y + grad * (xe - x);
    double gap = last ? fpart(x + 0.5) : 1.0 - fpart(x + 0.5);
    wu_plot(c, steep, xe, floor(ye), (1.0 - fpart(ye)) * gap, p);
    wu_plot(c, steep, xe, floor(ye) + 1, fpart(ye) * gap, p);
    return xe;
}

int d2_line_wu(RsCtx *ctx, RsCanvas *c, double x0, double y0, double x1, double y1,
               const RsPaint *p)
{
    double v[4] = {x0, y0, x1, y1};
    if (d2_check_coords(ctx, v, 2) != RS_OK)
        return RS_ERR;
    if (!clip_wide(c, 2.0, &x0, &y0, &x1, &y1, NULL))
        return RS_OK;
    int steep = fabs(y1 - y0) > fabs(x1 - x0);
    if (steep) {
        double t = x0;
        x0 = y0, y0 = t, t = x1, x1 = y1, y1 = t;
    }
    if (x0 > x1) {
        double t = x0;
        x0 = x1, x1 = t, t = y0, y0 = y1, y1 = t;
    }
    double dx = x1 - x0, grad = dx == 0 ? 1.0 : (y1 - y0) / dx;
    double xa = wu_end(c, steep, x0, y0, grad, 0, p);
    double xb = xa == floor(x1 + 0.5) ? xa : wu_end(c, steep, x1, y1, grad, 1, p);
    for (double x = xa + 1; x < xb; x++) {
        double y = y0 + grad * (x - x0);
        wu_plot(c, steep, x, floor(y), 1.0 - fpart(y), p);
        wu_plot(c, steep, x, floor(y) + 1, fpart(y), p);
    }
    return RS_OK;
}

int d2_polyline(RsCtx *ctx, RsCanvas *c, const double *xy, int n, bool closed, const D2Pen *pen)
{
    if (n < 1 || n > D2_MAX_POINTS)
        return rs_fail(ctx, "a polyline needs 1..%d points (got %d)", D2_MAX_POINTS, n);
    if (d2_check_coords(ctx, xy, n) != RS_OK)
        return RS_ERR;
    if (n == 1) {
        line_float(c, xy[0], xy[1], xy[0], xy[1], pen);
        return RS_OK;
    }
    for (int i = 0; i + 1 < n; i++)
        line_float(c, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], pen);
    if (closed && n > 2)
        line_float(c, xy[2 * n - 2], xy[2 * n - 1], xy[0], xy[1], pen);
    return rs_tick(ctx, (uint64_t)n);
}
