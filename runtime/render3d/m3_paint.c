/* m3_paint: the painter's algorithm — depth sort with the overlap tests of
 * Newell, Newell and Sancha (1972), as given by Foley, van Dam et al.
 * (Computer Graphics, 15.5.1). Polygons are sorted farthest first by their
 * farthest depth; before the farthest polygon P is painted it is checked
 * against every Q whose depth range overlaps P's, and P may go first if
 *   1. their x extents do not overlap, or
 *   2. their y extents do not overlap, or
 *   3. P lies wholly behind Q's plane, or
 *   4. Q lies wholly in front of P's plane, or
 *   5. their projections do not overlap (separating axis test; convex only).
 * If all five fail and Q can go first (Q behind P's plane, or P in front of
 * Q's plane), Q is moved in front of P and marked. Limitation: polygons are
 * never split, so a cyclic overlap (a Q already moved once) or two polygons
 * that interpenetrate cannot be ordered; they are painted in the sorted order
 * and counted in stats.unresolved — use the z-buffer, scan-line or BSP
 * method for such scenes. The tests run in screen space on the projected
 * polygons, where the viewer looks along +depth for every projection. */
#include "m3_int.h"

#include <stdlib.h>
#include <string.h>

#define DEPTH_EPS 1e-9

/* Depth of polygon q's plane at vertex v. */
static double plane_at(const M3Poly *q, const M3SVert *v)
{
    return q->za * (v->x / 256.0) + q->zb * (v->y / 256.0) + q->zc;
}

/* Every vertex of a lies behind (sign +1) or in front of (sign -1) b's
 * plane, to within DEPTH_EPS. */
static bool all_side(const M3R *r, const M3Poly *a, const M3Poly *b, int sign)
{
    if (!(b->flags & M3P_PLANE))
        return false;
    const M3SVert *v = r->sv + a->first;
    for (int i = 0; i < a->n; i++) {
        double d = (v[i].z - plane_at(b, &v[i])) * sign;
        if (d < -DEPTH_EPS)
            return false;
    }
    return true;
}

/* Project polygon p on the axis (ax, ay): its extent [lo, hi]. */
static void project(const M3R *r, const M3Poly *p, double ax, double ay, double *lo, double *hi)
{
    const M3SVert *v = r->sv + p->first;
    *lo = *hi = v[0].x * ax + v[0].y * ay;
    for (int i = 1; i < p->n; i++) {
        double t = v[i].x * ax + v[i].y * ay;
        *lo = fmin(*lo, t);
        *hi = fmax(*hi, t);
    }
}

/* Some edge normal of a separates a and b (touching counts as apart). */
static bool separated_by(const M3R *r, const M3Poly *a, const M3Poly *b)
{
    const M3SVert *v = r->sv + a->first;
    for (int i = 0; i < a->n; i++) {
        const M3SVert *p = &v[i], *q = &v[(i + 1) % a->n];
        double ax = -(double)(q->y - p->y), ay = (double)(q->x - p->x), l0, h0, l1, h1;
        if (ax == 0 && ay == 0)
            continue;
        project(r, a, ax, ay, &l0, &h0);
        project(r, b, ax, ay, &l1, &h1);
        if (h0 <= l1 || h1 <= l0)
            return true;
    }
    return false;
}

static bool projections_apart(const M3R *r, const M3Poly *a, const M3Poly *b)
{
    if (!(a->flags & M3P_CONVEX) || !(b->flags & M3P_CONVEX))
        return false; /* cannot tell cheaply: assume they overlap */
    return separated_by(r, a, b) || separated_by(r, b, a);
}

/* Newell's tests 1-5: may p be painted before q? */
static bool p_before_q(M3R *r, const M3Poly *p, const M3Poly *q)
{
    r->st->sort_tests++;
    if (p->x1 <= q->x0 || q->x1 <= p->x0 || p->y1 <= q->y0 || q->y1 <= p->y0)
        return true;
    if (!(p->flags & M3P_PLANE) || !(q->flags & M3P_PLANE))
        return true; /* a zero-area polygon covers no pixel */
    return all_side(r, p, q, +1) || all_side(r, q, p, -1) || projections_apart(r, p, q);
}

/* The reversed tests 3' and 4': may q be painted before p? */
static bool q_before_p(const M3R *r, const M3Poly *p, const M3Poly *q)
{
    return all_side(r, q, p, +1) || all_side(r, p, q, -1);
}

typedef struct SortKey {
    double zmax; /* farthest depth */
    int i;       /* polygon index */
} SortKey;

/* Farthest first, then submission order (a total order: deterministic). */
static int cmp_far(const void *a, const void *b)
{
    const SortKey *x = a, *y = b;
    if (x->zmax != y->zmax)
        return x->zmax > y->zmax ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

/* order = polygon indices sorted farthest first. */
static int sort_far(M3R *r, int *order, int n)
{
    SortKey *k = rs_calloc(r->ctx, (size_t)n + 1, sizeof *k);
    if (!k)
        return RS_ERR;
    for (int i = 0; i < n; i++) {
        k[i].zmax = r->polys[i].zmax;
        k[i].i = i;
    }
    qsort(k, (size_t)n, sizeof *k, cmp_far);
    for (int i = 0; i < n; i++)
        order[i] = k[i].i;
    rs_free(r->ctx, k);
    return RS_OK;
}

/* Check order[i] against the polygons after it; 1 if one was moved in
 * front of it (then order[i] is the moved one). */
static int settle(M3R *r, int *order, uint8_t *marked, int i, int n)
{
    const M3Poly *P = &r->polys[order[i]];
    for (int j = i + 1; j < n; j++) {
        const M3Poly *Q = &r->polys[order[j]];
        if (Q->zmax <= P->zmin) /* the rest is sorted: no depth overlap from here */
            break;
        if (p_before_q(r, P, Q))
            continue;
        if (!marked[order[j]] && q_before_p(r, P, Q)) {
            int q = order[j];
            memmove(order + i + 1, order + i, (size_t)(j - i) * sizeof *order);
            order[i] = q;
            marked[q] = 1;
            r->st->reorders++;
            return 1;
        }
        r->st->unresolved++;
    }
    return 0;
}

int m3_painter(M3R *r)
{
    int n = r->np;
    int *order = rs_calloc(r->ctx, (size_t)n + 1, sizeof *order);
    uint8_t *marked = rs_calloc(r->ctx, (size_t)n + 1, 1);
    if (!order || !marked) {
        rs_free(r->ctx, order);
        rs_free(r->ctx, marked);
        return RS_ERR;
    }
    int rc = sort_far(r, order, n);
    for (int i = 0; i < n && rc == RS_OK;) {
        if (!settle(r, order, marked, i, n))
            i++;
        if (m3_tick(r) != RS_OK)
            rc = RS_STOP;
    }
    if (rc == RS_OK)
        rc = m3_paint_in_order(r, order, n);
    rs_free(r->ctx, order);
    rs_free(r->ctx, marked);
    return rc;
}
