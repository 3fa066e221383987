/* d2_curve: midpoint circle and ellipse, arcs with thickness, filled
 * ellipses and pie slices; huge radii fall back to float polygons. */
#include "d2.h"
#include "d2_span.h"

#include <limits.h>
#include <math.h>

#define PI 3.14159265358979323846
#define MAX_POLY_PTS 65536 /* vertices of a huge-radius curve polygon */

/* Where the first-quadrant points (a, b) of a curve go: a >= 0 to the
 * right, b >= 0 upwards from the centre. */
typedef struct Sink {
    int *ext;              /* if set: record ext[b] = max a, draw nothing */
    RsCanvas *c;           /* else plot the 4 mirror images into c */
    const RsPaint *p;
    long long cx, cy;      /* centre */
    int filter;            /* 1 to keep only pixels in the angle range */
    double nx, ny;         /* angle normalisation (ry, rx) */
    int st, span;          /* angle range (normalised) */
} Sink;

/* Is offset (dx, dy) (dy down) within the sink's angle range? */
static int in_arc(const Sink *s, long long dx, long long dy)
{
    double u = (double)dx * s->nx, v = -(double)dy * s->ny;
    if (u == 0 && v == 0)
        return 1;
    double a = atan2(v, u) * (180.0 / PI);
    if (a < 0)
        a += 360.0;
    double rel = a - s->st;
    if (rel < 0)
        rel += 360.0;
    if (rel >= 360.0 - 1e-9)
        rel = 0;
    return rel <= s->span + 1e-9;
}

static void sink_plot(const Sink *s, long long dx, long long dy)
{
    long long x = s->cx + dx, y = s->cy + dy;
    const RsCanvas *c = s->c;
    if (x < c->cx0 || x > c->cx1 || y < c->cy0 || y > c->cy1)
        return;
    if (s->filter && !in_arc(s, dx, dy))
        return;
    rs_plot(s->c, (int)x, (int)y, s->p);
}

/* One first-quadrant point: its mirror images, each distinct pixel once. */
static void sink_quad(Sink *s, int a, int b)
{
    if (s->ext) {
        if (a > s->ext[b])
            s->ext[b] = a;
        return;
    }
    sink_plot(s, a, -b);
    if (a)
        sink_plot(s, -a, -b);
    if (b)
        sink_plot(s, a, b);
    if (a && b)
        sink_plot(s, -a, b);
}

/* Midpoint circle over the octant x <= y, mirrored to the quadrant. */
static void gen_circle(Sink *s, int r)
{
    long long x = 0, y = r, d = 1 - (long long)r;
    while (x <= y) {
        sink_quad(s, (int)x, (int)y);
        if (x != y)
            sink_quad(s, (int)y, (int)x);
        if (d < 0) {
            d += 2 * x + 3;
        } else {
            d += 2 * (x - y) + 5;
            y--;
        }
        x++;
    }
}

/* Midpoint ellipse, region 1 (slope > -1) then region 2; p is 4x the
 * textbook decision variable so every quantity stays an integer. */
static void gen_ellipse(Sink *s, int rx, int ry)
{
    long long a2 = (long long)rx * rx, b2 = (long long)ry * ry;
    long long x = 0, y = ry, px = 0, py = 2 * a2 * y;
    long long p = 4 * b2 - 4 * a2 * ry + a2;
    sink_quad(s, 0, ry);
    while (px < py) {
        x++;
        px += 2 * b2;
        if (p < 0) {
            p += 4 * (b2 + px);
        } else {
            y--;
            py -= 2 * a2;
            p += 4 * (b2 + px - py);
        }
        sink_quad(s, (int)x, (int)y);
    }
    p = b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
    while (y > 0) {
        y--;
        py -= 2 * a2;
        if (p > 0) {
            p += 4 * (a2 - py);
        } else {
            x++;
            px += 2 * b2;
            p += 4 * (a2 - py + px);
        }
        sink_quad(s, (int)x, (int)y);
    }
}

/* The curve of radii (rx, ry) >= 0: circle, ellipse or degenerate line. */
static void gen_curve(Sink *s, int rx, int ry)
{
    if (rx == 0 || ry == 0) {
        for (int a = 0; a <= rx; a++)
            for (int b = 0; b <= ry; b++)
                if (a == 0 || b == 0)
                    sink_quad(s, a, b);
    } else if (rx == ry) {
        gen_circle(s, rx);
    } else {
        gen_ellipse(s, rx, ry);
    }
}

static Sink sink_make(RsCanvas *c, const RsPaint *p, int cx, int cy, int rx, int ry)
{
    Sink s = {0};
    s.c = c;
    s.p = p;
    s.cx = cx;
    s.cy = cy;
    s.nx = rx && ry ? ry : 1;
    s.ny = rx && ry ? rx : 1;
    return s;
}

/* Is the box of the curve (radii + margin) outside the clip rectangle? */
static int off_clip(const RsCanvas *c, long long cx, long long cy, long long rx, long long ry)
{
    return cx + rx < c->cx0 || cx - rx > c->cx1 || cy + ry < c->cy0 || cy - ry > c->cy1;
}

static int neg_radius(RsCtx *ctx, int rx, int ry)
{
    return rs_fail(ctx, "radius must not be negative (got %d)", rx < 0 ? rx : ry);
}

int d2_arc_span(int *st, int end)
{
    long long s = *st, e = end;
    if (e < s)
        e += ((s - e + 359) / 360) * 360;
    long long span = e - s > 360 ? 360 : e - s;
    *st = (int)(((s % 360) + 360) % 360);
    return (int)span;
}

/* cos and sin of integer degrees, exact at multiples of 90. */
static void cos_sin_deg(int a, double *c, double *s)
{
    a = ((a % 360) + 360) % 360;
    static const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    if (a % 90 == 0) {
        *c = cs[a / 90][0];
        *s = cs[a / 90][1];
        return;
    }
    *c = cos(a * (PI / 180.0));
    *s = sin(a * (PI / 180.0));
}

static int clamp_int(double v)
{
    return v < INT_MIN ? INT_MIN : v > INT_MAX ? INT_MAX : (int)v;
}

void d2_arc_point(int cx, int cy, int rx, int ry, int a, int *x, int *y)
{
    double c, s;
    cos_sin_deg(a, &c, &s);
    *x = clamp_int((double)cx + round(rx * c));
    *y = clamp_int((double)cy - round(ry * s));
}

int d2_ellipse_points(double cx, double cy, double rx, double ry, double a0, double a1,
                      double *xy, int max_pts)
{
    double r = fmax(fabs(rx), fabs(ry)), sweep = fabs(a1 - a0) * (PI / 180.0);
    double step = r > 0.1 ? 2.0 * acos(1.0 - 0.1 / r) : PI / 4;
    double nd = ceil(sweep / step);
    int n = nd < 1 ? 1 : nd > max_pts - 1 ? max_pts - 1 : (int)nd;
    for (int k = 0; k <= n; k++) {
        double t = (a0 + (a1 - a0) * k / n) * (PI / 180.0);
        xy[2 * k] = cx + rx * cos(t);
        xy[2 * k + 1] = cy - ry * sin(t);
    }
    return n + 1;
}

/* {====== Thin curves ======} */

/* Huge radii: the arc as a polyline (or the pie as a polygon, pie = 1). */
static int big_curve(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st, int span,
                     int t, const RsPaint *p, const D2Fill *fill)
{
    double *xy = rs_malloc(ctx, sizeof *xy * 2 * (MAX_POLY_PTS + 1));
    if (!xy)
        return RS_ERR;
    int n = 0;
    if (fill && span < 360) {
        xy[0] = cx;
        xy[1] = cy;
        n = 1;
    }
    n += d2_ellipse_points(cx, cy, rx, ry, st, st + span, xy + 2 * n, MAX_POLY_PTS);
    int r;
    if (fill) {
        r = d2_fill_poly(ctx, c, xy, n, D2_EVENODD, fill);
    } else {
        D2Pen pen = d2_pen(p);
        pen.thickness = t;
        r = d2_polyline(ctx, c, xy, n, false, &pen);
    }
    rs_free(ctx, xy);
    return r;
}

int d2_circle(RsCtx *ctx, RsCanvas *c, int cx, int cy, int r, const RsPaint *p)
{
    if (r < 0)
        return neg_radius(ctx, r, r);
    if (r > D2_EXACT_RADIUS)
        return big_curve(ctx, c, cx, cy, r, r, 0, 360, 1, p, NULL);
    if (off_clip(c, cx, cy, r, r))
        return RS_OK;
    Sink s = sink_make(c, p, cx, cy, r, r);
    gen_circle(&s, r);
    return rs_tick(ctx, (uint64_t)r * 8);
}

int d2_ellipse(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, const RsPaint *p)
{
    if (rx < 0 || ry < 0)
        return neg_radius(ctx, rx, ry);
    if (rx > D2_EXACT_RADIUS || ry > D2_EXACT_RADIUS)
        return big_curve(ctx, c, cx, cy, rx, ry, 0, 360, 1, p, NULL);
    if (off_clip(c, cx, cy, rx, ry))
        return RS_OK;
    Sink s = sink_make(c, p, cx, cy, rx, ry);
    if (rx == 0 || ry == 0)
        gen_curve(&s, rx, ry);
    else
        gen_ellipse(&s, rx, ry);
    return rs_tick(ctx, (uint64_t)(rx + ry) * 4);
}

/* {====== Row extents and rings ======} */

enum { EXT_STACK = 1024 };

/* ext[k] (k = 0..ry) = the largest |dx| of the outline pixels in row
 * cy +- k of the curve (rx, ry). buf holds EXT_STACK ints; bigger curves
 * get a heap block returned through *heap. NULL on out of memory. */
static int *ext_make(RsCtx *ctx, int rx, int ry, int *buf, int **heap)
{
    int *ext = buf;
    *heap = NULL;
    if (ry + 1 > EXT_STACK) {
        ext = *heap = rs_malloc(ctx, sizeof *ext * ((size_t)ry + 1));
        if (!ext)
            return NULL;
    }
    for (int k = 0; k <= ry; k++)
        ext[k] = -1;
    Sink s = {0};
    s.ext = ext;
    gen_curve(&s, rx, ry);
    return ext;
}

/* Paint offsets a..b of row dy, clipped, either solid (f NULL: s->p) or
 * with a pattern, and only the angle range when s->filter is set. */
static void row_run(const Sink *s, long long a, long long b, long long dy, const D2Fill *f)
{
    RsCanvas *c = s->c;
    long long y = s->cy + dy;
    if (y < c->cy0 || y > c->cy1)
        return;
    long long x0 = s->cx + a < c->cx0 ? c->cx0 - s->cx : a;
    long long x1 = s->cx + b > c->cx1 ? c->cx1 - s->cx : b;
    for (long long x = x0; x <= x1;) {
        if (s->filter && !in_arc(s, x, dy)) {
            x++;
            continue;
        }
        long long e = x;
        while (s->filter && e + 1 <= x1 && in_arc(s, e + 1, dy))
            e++;
        if (!s->filter)
            e = x1;
        if (f)
            d2_fill_span(c, (int)(s->cx + x), (int)(s->cx + e), (int)y, f);
        else
            rs_span(c, (int)(s->cx + x), (int)(s->cx + e), (int)y, s->p);
        x = e + 1;
    }
}

/* Rows of the region between outer extents eo (rows 0..ro) and inner
 * extents ei (rows 0..ri; ri < 0 for no hole), mirrored up and down. */
static int rows_paint(RsCtx *ctx, const Sink *s, const int *eo, int ro, const int *ei, int ri,
                      const D2Fill *f)
{
    for (int k = 0; k <= ro; k++) {
        for (int side = 0; side < (k ? 2 : 1); side++) {
            long long dy = side ? k : -k;
            if (k <= ri && ei[k] >= 0) {
                row_run(s, -eo[k], -ei[k] - 1, dy, f);
                row_run(s, ei[k] + 1, eo[k], dy, f);
            } else {
                row_run(s, -eo[k], eo[k], dy, f);
            }
        }
        if (rs_tick(ctx, (uint64_t)eo[k] * 2 + 1) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* Is f one opaque COPY paint with every pattern bit set? */
static int fill_is_solid(const D2Fill *f)
{
    int solid = f->fg.op == RS_OP_COPY;
    for (int k = 0; k < 8; k++)
        solid = solid && f->pat[k] == 0xFF;
    return solid;
}

/* rows_paint for a whole solid shape: rows cy - k and cy + k both span
 * cx - ext[k] .. cx + ext[k], clipped once for the pair and written with
 * the inline span stores. */
static int rows_solid(RsCtx *ctx, RsCanvas *c, long long cx, long long cy, const int *ext,
                      int ry, const RsPaint *p)
{
    for (int k = 0; k <= ry; k++) {
        long long a = cx - ext[k], b = cx + ext[k];
        a = a < c->cx0 ? c->cx0 : a;
        b = b > c->cx1 ? c->cx1 : b;
        if (a <= b) {
            if (cy - k >= c->cy0 && cy - k <= c->cy1)
                d2_span_solid(c, (int)a, (int)b, (int)(cy - k), p);
            if (k && cy + k >= c->cy0 && cy + k <= c->cy1)
                d2_span_solid(c, (int)a, (int)b, (int)(cy + k), p);
        }
        if (rs_tick(ctx, (uint64_t)ext[k] * 2 + 1) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* The ring of thickness t around the curve (rx, ry): outer radii + t/2,
 * hole = filled rows of radii - (t-1)/2 - 1. */
static int ring(RsCtx *ctx, Sink *s, int rx, int ry, int t)
{
    int hi = t / 2, lo = (t - 1) / 2;
    int orx = rx + hi, ory = ry + hi, irx = rx - lo - 1, iry = ry - lo - 1;
    int b1[EXT_STACK], b2[EXT_STACK], *h1, *h2 = NULL, st = RS_ERR;
    int *eo = ext_make(ctx, orx, ory, b1, &h1), *ei = NULL;
    int hole = irx >= 0 && iry >= 0;
    if (eo && hole)
        ei = ext_make(ctx, irx, iry, b2, &h2);
    if (eo && (!hole || ei))
        st = rows_paint(ctx, s, eo, ory, ei, hole ? iry : -1, NULL);
    rs_free(ctx, h1);
    rs_free(ctx, h2);
    return st;
}

int d2_arc(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st, int end,
           int thickness, const RsPaint *p)
{
    if (rx < 0 || ry < 0)
        return neg_radius(ctx, rx, ry);
    int t = thickness < 1 ? 1 : thickness > D2_MAX_THICKNESS ? D2_MAX_THICKNESS : thickness;
    int span = d2_arc_span(&st, end);
    if (rx > D2_EXACT_RADIUS || ry > D2_EXACT_RADIUS)
        return big_curve(ctx, c, cx, cy, rx, ry, st, span, t, p, NULL);
    if (off_clip(c, cx, cy, (long long)rx + t, (long long)ry + t))
        return RS_OK;
    if (span == 0) {
        int x, y;
        d2_arc_point(cx, cy, rx, ry, st, &x, &y);
        D2Pen pen = d2_pen(p);
        pen.thickness = t;
        d2_line(c, x, y, x, y, &pen);
        return RS_OK;
    }
    Sink s = sink_make(c, p, cx, cy, rx, ry);
    s.filter = span < 360;
    s.st = st;
    s.span = span;
    if (t > 1)
        return ring(ctx, &s, rx, ry, t);
    gen_curve(&s, rx, ry);
    return rs_tick(ctx, (uint64_t)(rx + ry) * 4);
}

/* {====== Filled shapes ======} */

static int fill_region(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st,
                       int span, const D2Fill *f)
{
    if (off_clip(c, cx, cy, rx, ry))
        return RS_OK;
    int buf[EXT_STACK], *heap;
    int *ext = ext_make(ctx, rx, ry, buf, &heap);
    if (!ext)
        return RS_ERR;
    Sink s = sink_make(c, &f->fg, cx, cy, rx, ry);
    s.filter = span < 360;
    s.st = st;
    s.span = span;
    int r = span >= 360 && fill_is_solid(f) ? rows_solid(ctx, c, cx, cy, ext, ry, &f->fg)
                                            : rows_paint(ctx, &s, ext, ry, NULL, -1, f);
    rs_free(ctx, heap);
    return r;
}

int d2_fill_ellipse(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, const D2Fill *f)
{
    if (rx < 0 || ry < 0)
        return neg_radius(ctx, rx, ry);
    if (rx > D2_EXACT_RADIUS || ry > D2_EXACT_RADIUS)
        return big_curve(ctx, c, cx, cy, rx, ry, 0, 360, 1, NULL, f);
    return fill_region(ctx, c, cx, cy, rx, ry, 0, 360, f);
}

int d2_fill_pie(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st, int end,
                const D2Fill *f)
{
    if (rx < 0 || ry < 0)
        return neg_radius(ctx, rx, ry);
    int span = d2_arc_span(&st, end);
    if (rx > D2_EXACT_RADIUS || ry > D2_EXACT_RADIUS)
        return big_curve(ctx, c, cx, cy, rx, ry, st, span, 1, NULL, f);
    return fill_region(ctx, c, cx, cy, rx, ry, st, span, f);
}
