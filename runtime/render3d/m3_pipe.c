/* m3_pipe: the render pipeline — per solid: transform the vertices to clip
 * space; per face: the back-face test, flat shading, and the face handed to
 * the polygon list (m3_clip.c); then the chosen hidden-surface method over
 * that list, through the method table. */
#include "m3_int.h"

#include <stdlib.h>
#include <string.h>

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
        if ((i & 4095) == 4095 && rs_poll(r->ctx) != RS_OK)
            return RS_STOP;
        M3Vec4 p = {m->v[i].x, m->v[i].y, m->v[i].z, 1.0};
        M3Vec4 c = m3_apply4(&pvm, p);
        if (!(isfinite(c.x) && isfinite(c.y) && isfinite(c.z) && isfinite(c.w)))
            return rs_fail(r->ctx, "render: solid %d has coordinates that are not finite after "
                           "its transform", si + 1);
        f->clip[i] = c;
        f->code[i] = m3_outcode(&c);
        if (!f->code[i])
            f->scr[i] = m3_project(r, &c, 1);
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
    return m3_commit(r, n, flags, &paint, &s->edge);
}

static int do_solid(M3R *r, Front *f, const M3Solid *s, int si, const M3RenderOpts *o,
                    M3WList *bsp)
{
    bool world = o->backface || o->shading == M3_SHADE_FLAT || bsp;
    int vrc = solid_vertices(r, f, s, si, world);
    if (vrc != RS_OK)
        return vrc;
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

/* The hidden-surface methods: what happens to each polygon as it is
 * projected, whether the method takes the faces in world space as well
 * (they go to r->world), and what runs once every face is in (NULL: the
 * polygons were painted as they came). */
typedef struct Method {
    M3Stream stream;
    bool world;
    int (*finish)(M3R *r);
} Method;

static const Method methods[] = {
    [M3_HSR_NONE] = {M3_PAINT, false, NULL},
    [M3_HSR_ZBUFFER] = {M3_ZTEST, false, m3_zbuffer},
    [M3_HSR_SCANLINE] = {M3_COLLECT, false, m3_scanline},
    [M3_HSR_PAINTER] = {M3_COLLECT, false, m3_painter},
    [M3_HSR_BSP] = {M3_PAINT, true, m3_bsp},
};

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
    const Method *m = &methods[o->hsr];
    r.stream = m->stream;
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
    r.world = m->world ? &wl : NULL;
    int rc = RS_OK;
    for (int i = 0; i < sc->nsolids && rc == RS_OK; i++)
        rc = do_solid(&r, &f, &sc->solids[i], i, o, r.world);
    front_free(ctx, &f);
    if (rc == RS_OK && m->finish)
        rc = m->finish(&r);
    m3_wlist_free(ctx, &wl);
    r_free(&r);
    return rc;
}
