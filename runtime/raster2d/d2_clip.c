/* d2_clip: the course's clipping algorithms as pure functions
 * (Cohen-Sutherland 1967, Liang-Barsky 1984, Sutherland-Hodgman 1974). */
#include "d2.h"

#include <math.h>

int d2_outcode(const D2Window *w, double x, double y)
{
    int code = 0;
    if (x < w->x0)
        code |= D2_LEFT;
    else if (x > w->x1)
        code |= D2_RIGHT;
    if (y < w->y0)
        code |= D2_TOP;
    else if (y > w->y1)
        code |= D2_BOTTOM;
    return code;
}

static int all_finite(double a, double b, double c, double d)
{
    return isfinite(a) && isfinite(b) && isfinite(c) && isfinite(d);
}

/* Move the outside endpoint (x, y) with outcode `out` onto the window edge
 * it violates, along the line through (x, y) and (ox, oy). */
static void cs_push(const D2Window *w, int out, double *x, double *y, double ox, double oy)
{
    double dx = ox - *x, dy = oy - *y;
    if (out & D2_TOP) {
        *x += dx * (w->y0 - *y) / dy;
        *y = w->y0;
    } else if (out & D2_BOTTOM) {
        *x += dx * (w->y1 - *y) / dy;
        *y = w->y1;
    } else if (out & D2_RIGHT) {
        *y += dy * (w->x1 - *x) / dx;
        *x = w->x1;
    } else {
        *y += dy * (w->x0 - *x) / dx;
        *x = w->x0;
    }
}

int d2_clip_cohen_sutherland(const D2Window *w, double *x0, double *y0, double *x1,
                             double *y1, int *iters)
{
    int n = 0, ok = 0;
    if (all_finite(*x0, *y0, *x1, *y1)) {
        int c0 = d2_outcode(w, *x0, *y0), c1 = d2_outcode(w, *x1, *y1);
        /* each round moves one endpoint onto an edge; 8 rounds always suffice */
        for (;;) {
            if (!(c0 | c1)) {
                ok = 1;
                break;
            }
            if ((c0 & c1) || n >= 8)
                break;
            n++;
            if (c0) {
                cs_push(w, c0, x0, y0, *x1, *y1);
                c0 = d2_outcode(w, *x0, *y0);
            } else {
                cs_push(w, c1, x1, y1, *x0, *y0);
                c1 = d2_outcode(w, *x1, *y1);
            }
        }
    }
    if (iters)
        *iters = n;
    return ok;
}

/* One Liang-Barsky boundary test: p t <= q. Narrows [*t0, *t1]; 0 = reject. */
static int lb_test(double p, double q, double *t0, double *t1)
{
    if (p == 0)
        return q >= 0;
    double r = q / p;
    if (p < 0) {
        if (r > *t1)
            return 0;
        if (r > *t0)
            *t0 = r;
    } else {
        if (r < *t0)
            return 0;
        if (r < *t1)
            *t1 = r;
    }
    return 1;
}

int d2_clip_liang_barsky(const D2Window *w, double *x0, double *y0, double *x1, double *y1,
                         double *t0, double *t1)
{
    double a = 0, b = 1;
    if (!all_finite(*x0, *y0, *x1, *y1))
        return 0;
    double dx = *x1 - *x0, dy = *y1 - *y0;
    if (!lb_test(-dx, *x0 - w->x0, &a, &b) || !lb_test(dx, w->x1 - *x0, &a, &b) ||
        !lb_test(-dy, *y0 - w->y0, &a, &b) || !lb_test(dy, w->y1 - *y0, &a, &b))
        return 0;
    double sx = *x0, sy = *y0;
    if (b < 1) {
        *x1 = sx + b * dx;
        *y1 = sy + b * dy;
    }
    if (a > 0) {
        *x0 = sx + a * dx;
        *y0 = sy + a * dy;
    }
    if (t0)
        *t0 = a;
    if (t1)
        *t1 = b;
    return 1;
}

/* Is (x, y) inside clip edge e (0 left, 1 right, 2 top, 3 bottom)? */
static int sh_inside(const D2Window *w, int e, double x, double y)
{
    switch (e) {
    case 0: return x >= w->x0;
    case 1: return x <= w->x1;
    case 2: return y >= w->y0;
    default: return y <= w->y1;
    }
}

/* Where the segment s -> p crosses the line of clip edge e. */
static void sh_cross(const D2Window *w, int e, const double *s, const double *p, double *o)
{
    if (e < 2) {
        double x = e == 0 ? w->x0 : w->x1;
        o[0] = x;
        o[1] = s[1] + (p[1] - s[1]) * (x - s[0]) / (p[0] - s[0]);
    } else {
        double y = e == 2 ? w->y0 : w->y1;
        o[0] = s[0] + (p[0] - s[0]) * (y - s[1]) / (p[1] - s[1]);
        o[1] = y;
    }
}

/* One Sutherland-Hodgman pass: in (n vertices) against edge e into out
 * (room for 2n); returns the output count. */
static int sh_pass(const D2Window *w, int e, const double *in, int n, double *out)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const double *s = in + 2 * ((i + n - 1) % n), *p = in + 2 * i;
        int sin_ = sh_inside(w, e, s[0], s[1]), pin = sh_inside(w, e, p[0], p[1]);
        if (pin != sin_) {
            sh_cross(w, e, s, p, out + 2 * m);
            m++;
        }
        if (pin) {
            out[2 * m] = p[0];
            out[2 * m + 1] = p[1];
            m++;
        }
    }
    return m;
}

int d2_clip_sutherland_hodgman(RsCtx *ctx, const D2Window *w, const double *xy, int n,
                               double **out, int *nout)
{
    *out = NULL;
    *nout = 0;
    if (n <= 0)
        return RS_OK;
    if (n > D2_MAX_POINTS)
        return rs_fail(ctx, "polygon has too many points (%d, limit %d)", n, D2_MAX_POINTS);
    if (d2_check_coords(ctx, xy, n) != RS_OK)
        return RS_ERR;
    /* a pass emits at most 2 vertices per input vertex */
    double *a = rs_malloc(ctx, (size_t)n * 2 * sizeof *a);
    if (!a)
        return RS_ERR;
    int m = n;
    for (int i = 0; i < 2 * n; i++)
        a[i] = xy[i];
    for (int e = 0; e < 4 && m > 0; e++) {
        double *b = rs_malloc(ctx, (size_t)m * 4 * sizeof *b);
        if (!b) {
            rs_free(ctx, a);
            return RS_ERR;
        }
        m = sh_pass(w, e, a, m, b);
        rs_free(ctx, a);
        a = b;
    }
    if (m == 0) {
        rs_free(ctx, a);
        return RS_OK;
    }
    *out = a;
    *nout = m;
    return RS_OK;
}
