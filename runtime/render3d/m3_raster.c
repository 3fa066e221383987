/* m3_raster: scan conversion shared by every hidden-surface method — the
 * span writer (with or without the depth test), exact triangle and polygon
 * fill with the top-left rule, edge lines — and the work counter behind
 * every method's stop check (m3_tick). It calls nothing else of m3. */
#include "m3_int.h"

#include <stdlib.h>
#include <string.h>

/* Depth-tested span: count every compare, write the nearer pixels. The
 * depth is m3_depth_at's expression, with x + 0.5 stepped exactly. */
static void span_ztest(M3R *r, const M3Poly *p, int y, int x0, int x1, uint8_t *px,
                       uint8_t *ix, float *zb)
{
    const double zrow = m3_zrow(p, y), za = p->za;
    const uint8_t index = p->paint.index;
    uint32_t c;
    memcpy(&c, p->paint.rgba, 4);
    long long written = 0;
    double xc = (double)x0 + 0.5;
    for (int x = x0; x < x1; x++, xc += 1.0) {
        float z = (float)(zrow + za * xc);
        if (z < zb[x]) {
            zb[x] = z;
            memcpy(px + 4 * (size_t)x, &c, 4);
            if (ix)
                ix[x] = index;
            written++;
        }
    }
    r->st->depth_tests += x1 - x0;
    r->st->pixels_written += written;
}

/* Plain span: paint every pixel and record its depth in the depth image. */
static void span_paint(M3R *r, const M3Poly *p, int y, int x0, int x1, uint8_t *px,
                       uint8_t *ix, float *zb)
{
    const double zrow = m3_zrow(p, y), za = p->za;
    uint32_t c;
    memcpy(&c, p->paint.rgba, 4);
    double xc = (double)x0 + 0.5;
    for (int x = x0; x < x1; x++, xc += 1.0) {
        zb[x] = (float)(zrow + za * xc);
        memcpy(px + 4 * (size_t)x, &c, 4);
    }
    if (ix)
        memset(ix + x0, p->paint.index, (size_t)(x1 - x0));
    r->st->pixels_written += x1 - x0;
}

void m3_span(M3R *r, const M3Poly *p, int y, int x0, int x1, bool ztest)
{
    if (y < r->ry0 || y > r->ry1)
        return;
    if (x0 < r->rx0)
        x0 = r->rx0;
    if (x1 > r->rx1 + 1)
        x1 = r->rx1 + 1;
    if (x0 >= x1)
        return;
    uint8_t *px = rs_px(r->cv->img, 0, y);
    uint8_t *ip = rs_canvas_index_put(r->cv, p->paint.index);
    uint8_t *ix = ip ? ip + (size_t)y * r->cv->index_stride : NULL;
    float *zb = r->depth + (size_t)y * r->dstride;
    r->st->spans++;
    if (ztest)
        span_ztest(r, p, y, x0, x1, px, ix, zb);
    else
        span_paint(r, p, y, x0, x1, px, ix, zb);
}

int m3_tick(M3R *r)
{
    const M3Stats *s = r->st;
    uint64_t w = (uint64_t)(s->faces_in + s->polygons + s->pixels_written + s->depth_tests +
                            s->spans + s->lines + s->sort_tests + s->splits);
    uint64_t d = w - r->ticked;
    r->ticked = w;
    return rs_tick(r->ctx, d) == RS_OK ? RS_OK : RS_STOP;
}

/* Fill triangle a, b, c of polygon p: split at the middle vertex, walk the
 * long edge against the two short ones, one span per row. */
static void fill_triangle(M3R *r, const M3Poly *p, const M3SVert *a, const M3SVert *b,
                          const M3SVert *c, bool ztest)
{
    const M3SVert *t;
    if (b->y < a->y) { t = a; a = b; b = t; }
    if (c->y < a->y) { t = a; a = c; c = t; }
    if (c->y < b->y) { t = b; b = c; c = t; }
    /* cross > 0: b lies right of the long edge a-c (y grows downwards) */
    int64_t cross = ((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) -
                    ((int64_t)b->y - a->y) * ((int64_t)c->x - a->x);
    int y = m3_row_of(a->y), ymid = m3_row_of(b->y), yend = m3_row_of(c->y);
    if (y < r->ry0)
        y = r->ry0;
    if (yend > r->ry1 + 1)
        yend = r->ry1 + 1;
    if (cross == 0 || y >= yend)
        return;
    r->st->triangles++;
    M3Edge lng, sh;
    m3_edge_init(&lng, a->x, a->y, c->x, c->y, y);
    bool left = cross > 0;
    for (int part = 0; part < 2; part++) {
        const M3SVert *s0 = part ? b : a, *s1 = part ? c : b;
        int stop = part ? yend : (ymid < yend ? ymid : yend);
        if (y >= stop)
            continue;
        m3_edge_init(&sh, s0->x, s0->y, s1->x, s1->y, y);
        for (; y < stop; y++) {
            int xl = m3_edge_x(left ? &lng : &sh), xr = m3_edge_x(left ? &sh : &lng);
            if (xl < xr)
                m3_span(r, p, y, xl, xr, ztest);
            m3_edge_step(&lng);
            m3_edge_step(&sh);
        }
    }
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* Even-odd fill of any polygon (concave or self-intersecting), row by row:
 * the crossings of every edge that spans the row, sorted, filled in pairs. */
static void fill_parity(M3R *r, const M3Poly *p, bool ztest)
{
    const M3SVert *v = r->sv + p->first;
    int y = m3_row_of(p->y0), yend = m3_row_of(p->y1);
    if (y < r->ry0)
        y = r->ry0;
    if (yend > r->ry1 + 1)
        yend = r->ry1 + 1;
    for (; y < yend; y++) {
        int nx = 0;
        for (int i = 0; i < p->n; i++) {
            const M3SVert *a = &v[i], *b = &v[i + 1 < p->n ? i + 1 : 0];
            if (a->y == b->y)
                continue;
            if (a->y > b->y) {
                const M3SVert *t = a;
                a = b;
                b = t;
            }
            if (y < m3_row_of(a->y) || y >= m3_row_of(b->y))
                continue;
            M3Edge e;
            m3_edge_init(&e, a->x, a->y, b->x, b->y, y);
            r->xs[nx++] = m3_edge_x(&e);
        }
        qsort(r->xs, (size_t)nx, sizeof *r->xs, cmp_int);
        for (int k = 0; k + 1 < nx; k += 2)
            if (r->xs[k] < r->xs[k + 1])
                m3_span(r, p, y, r->xs[k], r->xs[k + 1], ztest);
    }
}

void m3_fill_polygon(M3R *r, const M3Poly *p, bool ztest)
{
    if (!(p->flags & M3P_FILL) || !(p->flags & M3P_PLANE))
        return;
    const M3SVert *v = r->sv + p->first;
    if (p->flags & M3P_CONVEX) {
        for (int i = 1; i + 1 < p->n; i++)
            fill_triangle(r, p, &v[0], &v[i], &v[i + 1], ztest);
        return;
    }
    fill_parity(r, p, ztest);
}

/* Write one line pixel (colour only; lines never change the depth). */
static void line_pixel(M3R *r, const M3Poly *p, int x, int y, double z, double bias, bool ztest)
{
    if (x < r->rx0 || x > r->rx1 || y < r->ry0 || y > r->ry1)
        return;
    float *zb = r->depth + (size_t)y * r->dstride + x;
    if (ztest && !((float)z <= *zb + (float)bias))
        return;
    if (!ztest)
        *zb = (float)z;
    memcpy(rs_px(r->cv->img, x, y), p->edge.rgba, 4);
    uint8_t *ix = rs_canvas_index_put(r->cv, p->edge.index);
    if (ix)
        ix[(size_t)y * r->cv->index_stride + x] = p->edge.index;
    r->st->pixels_written++;
}

/* Bresenham's line between the pixels holding a and b, always drawn from
 * the upper end so that the two faces sharing an edge draw the same pixels;
 * depth linear in the step count (window depth is affine along a projected
 * line). */
static void line(M3R *r, const M3Poly *p, const M3SVert *a, const M3SVert *b, bool ztest)
{
    if (a->y > b->y || (a->y == b->y && a->x > b->x)) { /* the same pixels both ways */
        const M3SVert *t = a;
        a = b;
        b = t;
    }
    int x0 = (int)m3_floordiv(a->x, M3_SUB), y0 = (int)m3_floordiv(a->y, M3_SUB);
    int x1 = (int)m3_floordiv(b->x, M3_SUB), y1 = (int)m3_floordiv(b->y, M3_SUB);
    int dx = abs(x1 - x0), dy = -abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int steps = dx > -dy ? dx : -dy, err = dx + dy;
    double dz = steps ? (b->z - a->z) / steps : 0;
    /* a face may be steep in depth: allow one pixel of its slope */
    double bias = 1e-6 + fabs(dz) + ((p->flags & M3P_PLANE) ? fabs(p->za) + fabs(p->zb) : 0);
    r->st->lines++;
    for (int i = 0;; i++) {
        line_pixel(r, p, x0, y0, a->z + dz * i, bias, ztest);
        if (x0 == x1 && y0 == y1)
            break;
        int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += sy;
        }
    }
}

void m3_draw_edges(M3R *r, const M3Poly *p, bool ztest)
{
    const M3SVert *v = r->sv + p->first;
    for (int i = 0; i < p->n; i++)
        if (v[i].edge)
            line(r, p, &v[i], &v[i + 1 < p->n ? i + 1 : 0], ztest);
}

int m3_paint_in_order(M3R *r, const int *order, int n)
{
    for (int k = 0; k < n; k++) {
        const M3Poly *p = &r->polys[order ? order[k] : k];
        m3_fill_polygon(r, p, false);
        if (p->flags & M3P_EDGES)
            m3_draw_edges(r, p, false);
        if (m3_tick(r) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}
