/* m3_pipe: the render pipeline — per solid: transform the vertices to clip
 * space; per face: the back-face test, flat shading, clipping against the
 * view volume in homogeneous coordinates (Sutherland-Hodgman), projection
 * to the viewport in 1/256 pixel; then the chosen hidden-surface method
 * over the resulting polygon list. */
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

static uint8_t outcode(const M3Vec4 *v)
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
static M3SVert project(const M3R *r, const M3Vec4 *v, uint8_t edge)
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
static int commit(M3R *r, int n, uint8_t flags, const RsPaint *paint, const RsPaint *edgepaint)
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
        sv[i] = project(r, &v[i], e[i]);
    return commit(r, n, flags, paint, edgepaint);
}

int m3_emit(M3R *r, const M3Vec4 *clip, const uint8_t *edge, int n, uint8_t flags,
            const RsPaint *paint, const RsPaint *edgepaint)
{
    uint8_t all = 0xFF, any = 0;
    for (int i = 0; i < n; i++) {
        uint8_t c = outcode(&clip[i]);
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

/* {====== Per solid and per face ======} */

typedef struct Front {
    M3Vec4 *clip;     /* clip-space vertices of the current solid */
    M3Vec3 *world;    /* world-space vertices (when needed) */
    M3SVert *scr;     /* screen vertices (valid where the outcode is 0) */
    uint8_t *code;    /* outcode per vertex: the view-volume planes it is outside */
    size_t capv;
    M3Vec4 *fclip;    /* one face's clip vertices */
    M3Vec3 *fworld;   /* one face's world vertices */
    uint8_t *fedge;   /* one face's edge flags (all 1) */
    size_t capf;
} Front;

static void front_free(RsCtx *ctx, Front *f)
{
    rs_free(ctx, f->clip);
    rs_free(ctx, f->world);
    rs_free(ctx, f->scr);
    rs_free(ctx, f->code);
    rs_free(ctx, f->fclip);
    rs_free(ctx, f->fworld);
    rs_free(ctx, f->fedge);
}

/* Flat shading: Lambert with the light at the eye (or along the projectors
 * of a parallel projection), two-sided, plus ambient. */
static RsPaint shade(const M3R *r, RsPaint c, M3Vec3 n, M3Vec3 centroid, M3Shading sh)
{
    c.rgba[3] = 255;
    c.op = RS_OP_COPY;
    if (sh == M3_SHADE_NONE)
        return c;
    M3Vec3 l = r->cop.w != 0
                   ? m3_sub(m3_vec3(r->cop.x / r->cop.w, r->cop.y / r->cop.w, r->cop.z / r->cop.w),
                            centroid)
                   : m3_vec3(r->cop.x, r->cop.y, r->cop.z);
    double k = M3_AMBIENT + M3_DIFFUSE * fabs(m3_dot(m3_normalize(n), m3_normalize(l)));
    for (int i = 0; i < 3; i++)
        c.rgba[i] = (uint8_t)floor(c.rgba[i] * k + 0.5);
    c.index = RS_NOINDEX;
    return c;
}

static int vertex_room(M3R *r, Front *f, int n)
{
    if ((size_t)n <= f->capv)
        return RS_OK;
    size_t c[4] = {f->capv, f->capv, f->capv, f->capv};
    if (rs_grow(r->ctx, (void **)&f->clip, &c[0], (size_t)n, sizeof *f->clip) != RS_OK ||
        rs_grow(r->ctx, (void **)&f->world, &c[1], (size_t)n, sizeof *f->world) != RS_OK ||
        rs_grow(r->ctx, (void **)&f->scr, &c[2], (size_t)n, sizeof *f->scr) != RS_OK ||
        rs_grow(r->ctx, (void **)&f->code, &c[3], (size_t)n, 1) != RS_OK)
        return RS_ERR;
    f->capv = c[0];
    return RS_OK;
}

/* Transform the vertices of solid s once: clip space, outcode, and the
 * screen position of those inside the view volume. RS_ERR if any is not
 * finite. */
static int solid_vertices(M3R *r, Front *f, const M3Solid *s, int si, bool world)
{
    const M3Mesh *m = s->mesh;
    if (vertex_room(r, f, m->nverts) != RS_OK)
        return RS_ERR;
    M3Mat4 pvm = m3_mul(&r->pv, &s->model);
    for (int i = 0; i < m->nverts; i++) {
        M3Vec4 p = {m->v[i].x, m->v[i].y, m->v[i].z, 1.0};
        M3Vec4 c = m3_apply4(&pvm, p);
        if (!(isfinite(c.x) && isfinite(c.y) && isfinite(c.z) && isfinite(c.w)))
            return rs_fail(r->ctx, "render: solid %d has coordinates that are not finite after "
                           "its transform", si + 1);
        f->clip[i] = c;
        f->code[i] = outcode(&c);
        if (!f->code[i])
            f->scr[i] = project(r, &c, 1);
        if (world)
            f->world[i] = m3_apply_point(&s->model, m->v[i]);
    }
    return RS_OK;
}

/* Room for one face of n vertices in the face scratch. */
static int face_room(M3R *r, Front *f, int n)
{
    if ((size_t)n <= f->capf)
        return RS_OK;
    size_t c1 = f->capf, c2 = f->capf, c3 = f->capf;
    if (rs_grow(r->ctx, (void **)&f->fclip, &c1, (size_t)n, sizeof *f->fclip) != RS_OK ||
        rs_grow(r->ctx, (void **)&f->fworld, &c2, (size_t)n, sizeof *f->fworld) != RS_OK ||
        rs_grow(r->ctx, (void **)&f->fedge, &c3, (size_t)n, 1) != RS_OK)
        return RS_ERR;
    memset(f->fedge, 1, c3);
    f->capf = c1;
    return RS_OK;
}

static uint8_t draw_flags(M3Draw d)
{
    if (d == M3_DRAW_WIREFRAME)
        return M3P_EDGES;
    return d == M3_DRAW_OUTLINED ? M3P_FILL | M3P_EDGES : M3P_FILL;
}

/* Back-face test and shading in world space; false if the face is culled. */
static bool cull_shade(M3R *r, Front *f, const int *idx, int n, double dsign,
                       const M3RenderOpts *o, RsPaint *paint)
{
    M3Vec3 c = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        f->fworld[i] = f->world[idx[i]];
        c = m3_add(c, f->fworld[i]);
    }
    c = m3_mulv(c, 1.0 / n);
    M3Vec3 nn = m3_mulv(m3_newell(f->world, idx, n), dsign);
    /* visible iff the centre of projection C is on the outer side of the
     * face's plane: n . (C.xyz - c C.w) > 0, for a point or a direction */
    M3Vec3 cw = m3_vec3(r->cop.x - c.x * r->cop.w, r->cop.y - c.y * r->cop.w,
                        r->cop.z - c.z * r->cop.w);
    if (o->backface && !(m3_dot(nn, cw) > 0)) {
        r->st->faces_culled++;
        return false;
    }
    *paint = shade(r, *paint, nn, c, o->shading);
    return true;
}

/* One face: cull, shade, then draw or keep it. */
static int do_face(M3R *r, Front *f, const M3Solid *s, int face, double dsign,
                   const M3RenderOpts *o, M3WList *bsp)
{
    const M3Mesh *m = s->mesh;
    const int *idx = m->fidx + m->fstart[face];
    int n = m->fstart[face + 1] - m->fstart[face];
    if (face_room(r, f, n) != RS_OK)
        return RS_ERR;
    RsPaint paint = s->faces ? s->faces[face] : s->fill; /* opaque COPY (m3_scene_add) */
    if ((o->backface || o->shading == M3_SHADE_FLAT || bsp) &&
        !cull_shade(r, f, idx, n, dsign, o, &paint))
        return RS_OK;
    uint8_t flags = draw_flags(s->draw);
    if (bsp)
        return m3_wlist_add(r->ctx, bsp, f->fworld, f->fedge, n, flags, &paint, &s->edge);
    uint8_t any = 0;
    for (int i = 0; i < n; i++)
        any |= f->code[idx[i]];
    if (any) { /* outside or partly outside: the general path */
        for (int i = 0; i < n; i++)
            f->fclip[i] = f->clip[idx[i]];
        return m3_emit(r, f->fclip, f->fedge, n, flags, &paint, &s->edge);
    }
    if (m3_reserve(r, 1, (size_t)n) != RS_OK)
        return RS_ERR;
    M3SVert *sv = r->sv + r->nsv;
    for (int i = 0; i < n; i++)
        sv[i] = f->scr[idx[i]];
    return commit(r, n, flags, &paint, &s->edge);
}

static int do_solid(M3R *r, Front *f, const M3Solid *s, int si, const M3RenderOpts *o,
                    M3WList *bsp)
{
    bool world = o->backface || o->shading == M3_SHADE_FLAT || bsp;
    if (solid_vertices(r, f, s, si, world) != RS_OK)
        return RS_ERR;
    /* a mirroring transform turns counter-clockwise faces clockwise */
    double dsign = m3_det(&s->model) < 0 ? -1.0 : 1.0;
    for (int face = 0; face < s->mesh->nfaces; face++) {
        r->st->faces_in++;
        int rc = do_face(r, f, s, face, dsign, o, bsp);
        if (rc != RS_OK)
            return rc;
        if (m3_tick(r) != RS_OK) /* streamed methods filled the face already */
            return RS_STOP;
    }
    return RS_OK;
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

/* {====== Set-up ======} */

/* Centre of projection in eye space: the eye, or the direction of the
 * projectors (towards the viewer) for parallel projections. */
static M3Vec4 eye_cop(const M3Projection *p)
{
    M3Vec4 c = {0, 0, 0, 1};
    if (p->kind == M3_PROJ_ORTHO) {
        c.z = 1;
        c.w = 0;
    } else if (p->kind == M3_PROJ_OBLIQUE) {
        c.x = p->factor * m3_cos_deg(p->angle);
        c.y = p->factor * m3_sin_deg(p->angle);
        c.z = 1;
        c.w = 0;
    }
    return c;
}

/* The depth buffer: canvas-sized, +inf over the raster rectangle. */
static int depth_setup(M3R *r, M3Scene *sc)
{
    RsImage *im = r->cv->img;
    if (!sc->depth || sc->dw != im->w || sc->dh != im->h) {
        size_t n;
        rs_free(r->ctx, sc->depth);
        sc->depth = NULL;
        if (!rs_mul2((size_t)im->w, (size_t)im->h, &n) ||
            !(sc->depth = rs_calloc(r->ctx, n, sizeof(float))))
            return rs_fail(r->ctx, "out of memory");
        sc->dw = im->w;
        sc->dh = im->h;
        for (size_t i = 0; i < n; i++)
            sc->depth[i] = INFINITY;
    }
    r->depth = sc->depth;
    r->dstride = (size_t)im->w;
    for (int y = r->ry0; y <= r->ry1; y++)
        for (int x = r->rx0; x <= r->rx1; x++)
            r->depth[(size_t)y * r->dstride + x] = INFINITY;
    return RS_OK;
}

/* Viewport, raster rectangle, matrices and centre of projection. */
static int setup(M3R *r, M3Scene *sc)
{
    RsCanvas *cv = r->cv;
    bool whole = sc->vw <= 0;
    r->vx = whole ? 0 : sc->vx;
    r->vy = whole ? 0 : sc->vy;
    r->vw = whole ? cv->img->w : sc->vw;
    r->vh = whole ? cv->img->h : sc->vh;
    r->rx0 = (int)r->vx > cv->cx0 ? (int)r->vx : cv->cx0;
    r->ry0 = (int)r->vy > cv->cy0 ? (int)r->vy : cv->cy0;
    r->rx1 = (int)(r->vx + r->vw) - 1 < cv->cx1 ? (int)(r->vx + r->vw) - 1 : cv->cx1;
    r->ry1 = (int)(r->vy + r->vh) - 1 < cv->cy1 ? (int)(r->vy + r->vh) - 1 : cv->cy1;
    r->rx0 = r->rx0 < 0 ? 0 : r->rx0;
    r->ry0 = r->ry0 < 0 ? 0 : r->ry0;
    r->rx1 = r->rx1 >= cv->img->w ? cv->img->w - 1 : r->rx1;
    r->ry1 = r->ry1 >= cv->img->h ? cv->img->h - 1 : r->ry1;
    M3Mat4 view, proj, inv;
    if (m3_scene_matrices(r->ctx, sc, r->vw / r->vh, &view, &proj) != RS_OK ||
        m3_inverse(r->ctx, &view, &inv) != RS_OK)
        return RS_ERR;
    r->pv = m3_mul(&proj, &view);
    r->cop = m3_apply4(&inv, eye_cop(&sc->proj));
    return depth_setup(r, sc);
}

static void r_free(M3R *r)
{
    rs_free(r->ctx, r->polys);
    rs_free(r->ctx, r->sv);
    rs_free(r->ctx, r->xs);
    rs_free(r->ctx, r->cva);
    rs_free(r->ctx, r->cvb);
    rs_free(r->ctx, r->cea);
    rs_free(r->ctx, r->ceb);
}

/* Run the chosen method over the list. */
static int dispatch(M3R *r, const M3RenderOpts *o, M3WList *bsp)
{
    switch (o->hsr) {
    case M3_HSR_ZBUFFER: return m3_zbuffer(r);
    case M3_HSR_SCANLINE: return m3_scanline(r);
    case M3_HSR_PAINTER: return m3_painter(r);
    case M3_HSR_BSP: return m3_bsp(r, bsp);
    default: return RS_OK; /* painted as they came */
    }
}

/* Total corners of the scene's faces (room for the collected list). */
static size_t scene_corners(const M3Scene *sc)
{
    size_t n = 0;
    for (int i = 0; i < sc->nsolids; i++)
        n += (size_t)sc->solids[i].mesh->fstart[sc->solids[i].mesh->nfaces];
    return n;
}

int m3_render(RsCtx *ctx, M3Scene *sc, RsCanvas *cv, const M3RenderOpts *o)
{
    M3R r;
    memset(&r, 0, sizeof r);
    r.ctx = ctx;
    r.cv = cv;
    r.st = &sc->stats;
    memset(&sc->stats, 0, sizeof sc->stats);
    if ((int)o->hsr < 0 || o->hsr > M3_HSR_BSP)
        return rs_fail(ctx, "render: unknown hidden-surface method");
    r.stream = o->hsr == M3_HSR_ZBUFFER ? M3_ZTEST
               : o->hsr == M3_HSR_NONE || o->hsr == M3_HSR_BSP ? M3_PAINT : M3_COLLECT;
    bool collect = r.stream == M3_COLLECT;
    if (setup(&r, sc) != RS_OK ||
        (collect && m3_reserve(&r, (size_t)sc->nfaces, scene_corners(sc)) != RS_OK)) {
        r_free(&r);
        return RS_ERR;
    }
    Front f;
    memset(&f, 0, sizeof f);
    M3WList wl;
    memset(&wl, 0, sizeof wl);
    M3WList *bsp = o->hsr == M3_HSR_BSP ? &wl : NULL;
    int rc = RS_OK;
    for (int i = 0; i < sc->nsolids && rc == RS_OK; i++)
        rc = do_solid(&r, &f, &sc->solids[i], i, o, bsp);
    front_free(ctx, &f);
    if (rc == RS_OK)
        rc = dispatch(&r, o, bsp);
    m3_wlist_free(ctx, &wl);
    r_free(&r);
    return rc;
}
