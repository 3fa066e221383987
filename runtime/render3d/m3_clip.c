/* m3_clip: the screen-polygon list that the hidden-surface methods
 * consume — clipping a clip-space face against the view volume in
 * homogeneous coordinates (Sutherland-Hodgman), projection to the viewport
 * in 1/256 pixel, the depth plane and bounding box of each polygon, and the
 * work counter behind every method's stop check (m3_tick). It calls no
 * method: the pipeline (m3_pipe.c) and the methods call it. */
#include "m3_int.h"

#include <stdlib.h>
#include <string.h>

/* {====== Clipping ======} */

/* Signed distance of v to view-volume plane k (inside >= 0):
 * w+x, w-x, w+y, w-y, w+z (near), w-z (far). */
static double plane_dist(const M3Vec4 *v, int k)
{
    switch (k) {
    case 0: return v->w + v->x;
    case 1: return v->w - v->x;
    case 2: return v->w + v->y;
    case 3: return v->w - v->y;
    case 4: return v->w + v->z;
    default: return v->w - v->z;
    }
}

uint8_t m3_outcode(const M3Vec4 *v)
{
    uint8_t c = 0;
    for (int k = 0; k < 6; k++)
        if (!(plane_dist(v, k) >= 0))
            c |= (uint8_t)(1 << k);
    return c;
}

/* The point where edge in->out crosses plane k, always computed from the
 * inside end so that two faces sharing the edge get the same point. */
static M3Vec4 cross_point(const M3Vec4 *in, const M3Vec4 *out, int k)
{
    double di = plane_dist(in, k), dout = plane_dist(out, k), t = di / (di - dout);
    M3Vec4 p = {in->x + t * (out->x - in->x), in->y + t * (out->y - in->y),
                in->z + t * (out->z - in->z), in->w + t * (out->w - in->w)};
    return p;
}

/* Clip polygon (a, ea, n) against plane k into (b, eb); returns the new
 * count (at most 2n). Edge flags follow the pieces of original edges; edges
 * along the plane get 0. */
static int clip_plane(const M3Vec4 *a, const uint8_t *ea, int n, M3Vec4 *b, uint8_t *eb, int k)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const M3Vec4 *p = &a[i], *q = &a[i + 1 < n ? i + 1 : 0];
        bool pin = plane_dist(p, k) >= 0, qin = plane_dist(q, k) >= 0;
        if (pin) {
            b[m] = *p;
            eb[m++] = ea[i];
        }
        if (pin != qin) {
            b[m] = pin ? cross_point(p, q, k) : cross_point(q, p, k);
            eb[m++] = pin ? 0 : ea[i];
        }
    }
    return m;
}

/* Make room for 2n+1 vertices in both clipping buffers. */
static int clip_room(M3R *r, int n)
{
    size_t need = 2 * (size_t)n + 1, c[4];
    if (need <= (size_t)r->ccap)
        return RS_OK;
    for (int i = 0; i < 4; i++)
        c[i] = (size_t)r->ccap;
    if (rs_grow(r->ctx, (void **)&r->cva, &c[0], need, sizeof *r->cva) != RS_OK ||
        rs_grow(r->ctx, (void **)&r->cvb, &c[1], need, sizeof *r->cvb) != RS_OK ||
        rs_grow(r->ctx, (void **)&r->cea, &c[2], need, 1) != RS_OK ||
        rs_grow(r->ctx, (void **)&r->ceb, &c[3], need, 1) != RS_OK)
        return RS_ERR;
    r->ccap = (int)c[0];
    return RS_OK;
}

/* Clip against every plane in `planes`, ping-ponging between the two
 * scratch buffers; *v and *e then point at the result. -1 on failure. */
static int clip_all(M3R *r, const M3Vec4 **v, const uint8_t **e, int n, uint8_t planes)
{
    int cur = 0; /* where the polygon is: 0 the caller's arrays, 1 cva, 2 cvb */
    for (int k = 0; k < 6 && n >= 3; k++) {
        if (!(planes & (1 << k)))
            continue;
        if (clip_room(r, n) != RS_OK) /* may move the buffers */
            return -1;
        const M3Vec4 *src = cur == 0 ? *v : cur == 1 ? r->cva : r->cvb;
        const uint8_t *se = cur == 0 ? *e : cur == 1 ? r->cea : r->ceb;
        M3Vec4 *dst = cur == 1 ? r->cvb : r->cva;
        uint8_t *de = cur == 1 ? r->ceb : r->cea;
        n = clip_plane(src, se, n, dst, de, k);
        cur = cur == 1 ? 2 : 1;
    }
    if (cur) {
        *v = cur == 1 ? r->cva : r->cvb;
        *e = cur == 1 ? r->cea : r->ceb;
    }
    return n;
}

/* {====== Projection to the screen ======} */

/* Depth plane, bounding box, depth range and convexity of polygon p. */
static void poly_setup(M3Poly *p, const M3SVert *v)
{
    double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
    p->x0 = p->x1 = v[0].x;
    p->y0 = p->y1 = v[0].y;
    p->zmin = p->zmax = v[0].z;
    for (int i = 0; i < p->n; i++) {
        const M3SVert *a = &v[i], *b = &v[i + 1 < p->n ? i + 1 : 0];
        double ax = a->x / 256.0, ay = a->y / 256.0, bx = b->x / 256.0, by = b->y / 256.0;
        /* Newell's normal of the polygon in (pixel x, pixel y, depth) */
        nx += (ay - by) * (a->z + b->z);
        ny += (a->z - b->z) * (ax + bx);
        nz += (ax - bx) * (ay + by);
        cx += ax;
        cy += ay;
        cz += a->z;
        p->x0 = a->x < p->x0 ? a->x : p->x0;
        p->x1 = a->x > p->x1 ? a->x : p->x1;
        p->y0 = a->y < p->y0 ? a->y : p->y0;
        p->y1 = a->y > p->y1 ? a->y : p->y1;
        p->zmin = a->z < p->zmin ? a->z : p->zmin;
        p->zmax = a->z > p->zmax ? a->z : p->zmax;
    }
    if (nz != 0) {
        /* nx x + ny y + nz z = n . centroid */
        double d = (nx * cx + ny * cy + nz * cz) / p->n;
        p->za = -nx / nz;
        p->zb = -ny / nz;
        p->zc = d / nz;
        p->flags |= M3P_PLANE;
    }
}

/* Convex in screen space: all turns one way and y turns back only twice
 * (which rules out stars that wind twice). Zero-length edges are skipped. */
static bool is_convex(const M3SVert *v, int n)
{
    int sign = 0, ychanges = 0, lastdy = 0;
    for (int i = 0; i < n; i++) {
        const M3SVert *a = &v[i], *b = &v[(i + 1) % n], *c = &v[(i + 2) % n];
        int64_t cr = ((int64_t)b->x - a->x) * ((int64_t)c->y - b->y) -
                     ((int64_t)b->y - a->y) * ((int64_t)c->x - b->x);
        int s = (cr > 0) - (cr < 0);
        if (s && sign && s != sign)
            return false;
        if (s)
            sign = s;
        int dy = (b->y > a->y) - (b->y < a->y);
        if (dy && lastdy && dy != lastdy)
            ychanges++;
        if (dy)
            lastdy = dy;
    }
    return ychanges <= 2;
}

int m3_reserve(M3R *r, size_t m, size_t nv)
{
    size_t capp = (size_t)r->capp;
    if (rs_grow(r->ctx, (void **)&r->polys, &capp, (size_t)r->np + m, sizeof *r->polys) != RS_OK ||
        rs_grow(r->ctx, (void **)&r->sv, &r->capsv, r->nsv + nv, sizeof *r->sv) != RS_OK)
        return RS_ERR;
    r->capp = (int)capp;
    return RS_OK;
}

/* A clip-space vertex (w > 0) in the viewport, in 1/256 pixel. */
M3SVert m3_project(const M3R *r, const M3Vec4 *v, uint8_t edge)
{
    double iw = 1.0 / v->w;
    double sx = r->vx + (v->x * iw + 1) * 0.5 * r->vw;
    double sy = r->vy + (1 - v->y * iw) * 0.5 * r->vh;
    sx = sx < -1e5 ? -1e5 : sx > 1e5 ? 1e5 : sx; /* only clip rounding gets near these */
    sy = sy < -1e5 ? -1e5 : sy > 1e5 ? 1e5 : sy;
    M3SVert s;
    s.x = (int32_t)floor(sx * M3_SUB + 0.5);
    s.y = (int32_t)floor(sy * M3_SUB + 0.5);
    s.z = (v->z * iw + 1) * 0.5;
    s.edge = edge;
    return s;
}

/* Append the polygon whose n vertices were just written at r->sv + r->nsv
 * (room reserved), then act on it as r->stream says. */
int m3_commit(M3R *r, int n, uint8_t flags, const RsPaint *paint, const RsPaint *edgepaint)
{
    if (n > r->maxn) {
        size_t cap = (size_t)r->maxn;
        if (rs_grow(r->ctx, (void **)&r->xs, &cap, (size_t)n, sizeof *r->xs) != RS_OK)
            return RS_ERR;
        r->maxn = (int)cap;
    }
    const M3SVert *sv = r->sv + r->nsv;
    M3Poly *p = &r->polys[r->np];
    p->first = (int)r->nsv;
    p->n = n;
    p->flags = flags;
    p->paint = *paint;
    p->edge = *edgepaint;
    poly_setup(p, sv);
    if (n == 3 || is_convex(sv, n))
        p->flags |= M3P_CONVEX;
    r->st->polygons++;
    bool keep = true;
    if (r->stream == M3_ZTEST) {
        m3_fill_polygon(r, p, true);
        keep = (flags & M3P_EDGES) != 0;
    } else if (r->stream == M3_PAINT) {
        m3_fill_polygon(r, p, false);
        if (flags & M3P_EDGES)
            m3_draw_edges(r, p, false);
        keep = false;
    }
    if (keep) {
        r->nsv += (size_t)n;
        r->np++;
    }
    return RS_OK;
}

/* Project clipped vertices and append the polygon. */
static int add_clipped(M3R *r, const M3Vec4 *v, const uint8_t *e, int n, uint8_t flags,
                       const RsPaint *paint, const RsPaint *edgepaint)
{
    for (int i = 0; i < n; i++)
        if (!(v[i].w > 0))
            return RS_OK; /* only a degenerate sliver can get here */
    if (m3_reserve(r, 1, (size_t)n) != RS_OK)
        return RS_ERR;
    M3SVert *sv = r->sv + r->nsv;
    for (int i = 0; i < n; i++)
        sv[i] = m3_project(r, &v[i], e[i]);
    return m3_commit(r, n, flags, paint, edgepaint);
}

int m3_emit(M3R *r, const M3Vec4 *clip, const uint8_t *edge, int n, uint8_t flags,
            const RsPaint *paint, const RsPaint *edgepaint)
{
    uint8_t all = 0xFF, any = 0;
    for (int i = 0; i < n; i++) {
        uint8_t c = m3_outcode(&clip[i]);
        all &= c;
        any |= c;
    }
    if (all) { /* every vertex outside one plane */
        r->st->faces_outside++;
        return RS_OK;
    }
    if (any) {
        r->st->faces_clipped++;
        n = clip_all(r, &clip, &edge, n, any);
        if (n < 0)
            return RS_ERR;
        if (n < 3)
            return RS_OK;
    }
    return add_clipped(r, clip, edge, n, flags, paint, edgepaint);
}
