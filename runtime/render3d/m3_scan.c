/* m3_scan: the scan-line visible-surface method (Wylie, Romney, Evans and
 * Erdahl 1967; Watkins 1970), an image-space method that works one pixel row
 * at a time and keeps no depth buffer:
 *   - an edge table: every non-horizontal polygon edge, bucketed by the first
 *     row it crosses;
 *   - an active edge list: the edges crossing the current row, sorted by
 *     their crossing, each stepped exactly from row to row (M3Edge);
 *   - walking the row left to right, each edge crossing toggles its polygon
 *     in or out of the active polygon list, and between two crossings the set
 *     of polygons covering the span is constant;
 *   - each span is resolved by comparing the depths of its active polygons at
 *     the span's two ends: a polygon nearest at both ends is nearest all the
 *     way (depths are linear along the row), so the span is filled with it;
 *     otherwise the span is split where the two winners' depths cross
 *     (interpenetrating polygons) and both halves are resolved again.
 * Depth is evaluated with m3_depth_at, and ties go to the lower polygon, as
 * in the z-buffer. The depth of the visible polygon is recorded in the depth
 * image only as output (show("depth") and edge lines use it). */
#include "m3_int.h"

#include <string.h>

typedef struct SEdge {
    M3Edge w;  /* the exact walker */
    int x;     /* crossing on the current row */
    int poly;  /* the polygon it bounds */
    int next;  /* next edge in the same edge-table bucket, or -1 */
} SEdge;

typedef struct Scan {
    M3R *r;
    SEdge *e;      /* the edge table's edges */
    int ne;
    int *bucket;   /* first edge starting on row ry0 + i, or -1 */
    int *ael;      /* active edge list (edge indices sorted by x) */
    int nael;
    int *tmp;      /* merge buffer, as large as ael */
    int *fresh;    /* the edges entering on the current row */
    int *apl;      /* active polygon list of the current span */
    int napl;
    int *apos;     /* per polygon: its position in apl, or -1 */
} Scan;

enum { SPLIT_DEPTH = 48 }; /* deeper splits resolve pixel by pixel */

static void scan_free(RsCtx *ctx, Scan *s)
{
    rs_free(ctx, s->e);
    rs_free(ctx, s->bucket);
    rs_free(ctx, s->ael);
    rs_free(ctx, s->tmp);
    rs_free(ctx, s->fresh);
    rs_free(ctx, s->apl);
    rs_free(ctx, s->apos);
}

/* Count the edges that cross at least one row of the raster rectangle. */
static int edge_rows(const M3R *r, const M3SVert *a, const M3SVert *b, int *y0, int *y1)
{
    if (a->y == b->y)
        return 0;
    const M3SVert *t = a->y < b->y ? a : b, *u = a->y < b->y ? b : a;
    *y0 = m3_row_of(t->y);
    *y1 = m3_row_of(u->y);
    if (*y0 < r->ry0)
        *y0 = r->ry0;
    if (*y1 > r->ry1 + 1)
        *y1 = r->ry1 + 1;
    return *y0 < *y1;
}

static bool scannable(const M3Poly *p)
{
    return (p->flags & M3P_FILL) && (p->flags & M3P_PLANE);
}

/* Build the edge table. */
static int build_et(Scan *s)
{
    M3R *r = s->r;
    int ne = 0, rows = r->ry1 - r->ry0 + 1, y0, y1;
    for (int i = 0; i < r->np; i++)
        for (int k = 0; scannable(&r->polys[i]) && k < r->polys[i].n; k++) {
            const M3SVert *v = r->sv + r->polys[i].first;
            ne += edge_rows(r, &v[k], &v[(k + 1) % r->polys[i].n], &y0, &y1);
        }
    s->e = rs_malloc(r->ctx, ((size_t)ne + 1) * sizeof *s->e);
    s->bucket = rs_malloc(r->ctx, (size_t)rows * sizeof *s->bucket);
    s->ael = rs_malloc(r->ctx, ((size_t)ne + 1) * sizeof *s->ael);
    s->tmp = rs_malloc(r->ctx, ((size_t)ne + 1) * sizeof *s->tmp);
    s->fresh = rs_malloc(r->ctx, ((size_t)ne + 1) * sizeof *s->fresh);
    s->apl = rs_malloc(r->ctx, ((size_t)r->np + 1) * sizeof *s->apl);
    s->apos = rs_malloc(r->ctx, ((size_t)r->np + 1) * sizeof *s->apos);
    if (!s->e || !s->bucket || !s->ael || !s->tmp || !s->fresh || !s->apl || !s->apos)
        return RS_ERR;
    memset(s->bucket, 0xFF, (size_t)rows * sizeof *s->bucket);
    memset(s->apos, 0xFF, ((size_t)r->np + 1) * sizeof *s->apos);
    for (int i = 0; i < r->np; i++)
        for (int k = 0; scannable(&r->polys[i]) && k < r->polys[i].n; k++) {
            const M3SVert *v = r->sv + r->polys[i].first;
            const M3SVert *a = &v[k], *b = &v[(k + 1) % r->polys[i].n];
            if (!edge_rows(r, a, b, &y0, &y1))
                continue;
            const M3SVert *t = a->y < b->y ? a : b, *u = a->y < b->y ? b : a;
            SEdge *e = &s->e[s->ne];
            m3_edge_init(&e->w, t->x, t->y, u->x, u->y, y0);
            e->w.y_end = y1;
            e->x = m3_edge_x(&e->w);
            e->poly = i;
            e->next = s->bucket[y0 - r->ry0];
            s->bucket[y0 - r->ry0] = s->ne++;
        }
    return RS_OK;
}

/* Insertion sort of edge indices by crossing: near-linear on the active
 * edge list, which stays almost sorted from one row to the next. */
static void sort_edges(const Scan *s, int *a, int n)
{
    for (int i = 1; i < n; i++) {
        int k = a[i], x = s->e[k].x, j = i - 1;
        while (j >= 0 && s->e[a[j]].x > x) {
            a[j + 1] = a[j];
            j--;
        }
        a[j + 1] = k;
    }
}

/* Merge the edges starting on row y (sorted on their own) into the active
 * edge list. */
static void add_fresh(Scan *s, int y)
{
    int nf = 0;
    for (int k = s->bucket[y - s->r->ry0]; k >= 0; k = s->e[k].next)
        s->fresh[nf++] = k;
    if (!nf)
        return;
    sort_edges(s, s->fresh, nf);
    int i = 0, j = 0, n = 0;
    while (i < s->nael || j < nf) {
        bool old = j >= nf || (i < s->nael && s->e[s->ael[i]].x <= s->e[s->fresh[j]].x);
        s->tmp[n++] = old ? s->ael[i++] : s->fresh[j++];
    }
    int *t = s->ael;
    s->ael = s->tmp;
    s->tmp = t;
    s->nael = n;
}

/* The active polygon nearest at pixel x of row y (ties: lower index). */
static int nearest(Scan *s, int y, int x)
{
    const M3Poly *P = s->r->polys;
    int best = s->apl[0];
    float bz = m3_depth_at(&P[best], m3_zrow(&P[best], y), x);
    for (int i = 1; i < s->napl; i++) {
        int q = s->apl[i];
        float z = m3_depth_at(&P[q], m3_zrow(&P[q], y), x);
        if (z < bz || (z == bz && q < best)) {
            best = q;
            bz = z;
        }
    }
    s->r->st->depth_tests += s->napl;
    return best;
}

/* Resolve pixels [xa, xb) of row y among the active polygons. */
static void resolve(Scan *s, int y, int xa, int xb, int depth)
{
    M3R *r = s->r;
    if (s->napl == 1) {
        m3_span(r, &r->polys[s->apl[0]], y, xa, xb, false);
        return;
    }
    int a = nearest(s, y, xa), b = xb - xa > 1 ? nearest(s, y, xb - 1) : a;
    if (a == b) { /* nearest at both ends, so nearest throughout */
        m3_span(r, &r->polys[a], y, xa, xb, false);
        return;
    }
    if (depth >= SPLIT_DEPTH) { /* pathological: give each pixel its own span */
        for (int x = xa; x < xb; x++)
            m3_span(r, &r->polys[nearest(s, y, x)], y, x, x + 1, false);
        return;
    }
    /* split where a's and b's depths cross: za_a (x+.5) + zr_a = za_b (x+.5) + zr_b */
    const M3Poly *pa = &r->polys[a], *pb = &r->polys[b];
    double den = pa->za - pb->za, xm = (double)xb - 1;
    if (den != 0)
        xm = (m3_zrow(pb, y) - m3_zrow(pa, y)) / den - 0.5;
    int split = isfinite(xm) ? (int)floor(fmin(fmax(xm, xa), xb - 2)) + 1 : xa + 1;
    if (split <= xa || split >= xb)
        split = xa + (xb - xa) / 2;
    r->st->splits++;
    resolve(s, y, xa, split, depth + 1);
    resolve(s, y, split, xb, depth + 1);
}

/* Toggle polygon p in or out of the active polygon list. */
static void toggle(Scan *s, int p)
{
    if (s->apos[p] >= 0) {
        int at = s->apos[p], last = s->apl[--s->napl];
        s->apl[at] = last;
        s->apos[last] = at;
        s->apos[p] = -1;
    } else {
        s->apos[p] = s->napl;
        s->apl[s->napl++] = p;
    }
}

/* One row: add the edges that start here, walk the crossings, step. */
static void scan_row(Scan *s, int y)
{
    M3R *r = s->r;
    add_fresh(s, y);
    int xprev = 0;
    for (int i = 0; i < s->nael; i++) {
        const SEdge *e = &s->e[s->ael[i]];
        int xa = xprev < r->rx0 ? r->rx0 : xprev, xb = e->x > r->rx1 + 1 ? r->rx1 + 1 : e->x;
        if (s->napl > 0 && xa < xb)
            resolve(s, y, xa, xb, 0);
        toggle(s, e->poly);
        xprev = e->x;
    }
    /* drop the edges that end here, step the rest to the next row */
    int n = 0;
    for (int i = 0; i < s->nael; i++) {
        SEdge *e = &s->e[s->ael[i]];
        if (y + 1 >= e->w.y_end)
            continue;
        m3_edge_step(&e->w);
        e->x = m3_edge_x(&e->w);
        s->ael[n++] = s->ael[i];
    }
    s->nael = n;
    sort_edges(s, s->ael, s->nael); /* crossings may have passed each other */
}

int m3_scanline(M3R *r)
{
    Scan s;
    memset(&s, 0, sizeof s);
    s.r = r;
    int rc = RS_OK;
    if (r->rx0 <= r->rx1 && r->ry0 <= r->ry1) {
        rc = build_et(&s);
        for (int y = r->ry0; rc == RS_OK && y <= r->ry1; y++) {
            scan_row(&s, y);
            if (m3_tick(r) != RS_OK)
                rc = RS_STOP;
        }
    }
    scan_free(r->ctx, &s);
    if (rc != RS_OK)
        return rc;
    for (int i = 0; i < r->np; i++)
        if (r->polys[i].flags & M3P_EDGES)
            m3_draw_edges(r, &r->polys[i], true);
    return RS_OK;
}
