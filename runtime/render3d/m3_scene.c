/* m3_scene: the scene (solids, camera, projection, viewport), method names,
 * stats text and the depth image. */
#include "m3_int.h"

#include <stdio.h>
#include <string.h>

M3Scene *m3_scene_new(RsCtx *ctx)
{
    M3Scene *sc = rs_calloc(ctx, 1, sizeof *sc);
    if (!sc)
        return NULL;
    sc->max_faces = 4LL * M3_MAX_FACES;
    sc->cam.eye = m3_vec3(0, 0, 6);
    sc->cam.at = m3_vec3(0, 0, 0);
    sc->cam.up = m3_vec3(0, 1, 0);
    sc->proj.kind = M3_PROJ_PERSPECTIVE;
    sc->proj.fov = 60;
    sc->proj.near = 0.1;
    sc->proj.far = 100;
    sc->proj.height = 6;
    sc->proj.angle = 45;
    sc->proj.factor = 1;
    return sc;
}

void m3_scene_clear(RsCtx *ctx, M3Scene *sc)
{
    for (int i = 0; i < sc->nsolids; i++) {
        m3_mesh_free(ctx, sc->solids[i].mesh);
        rs_free(ctx, sc->solids[i].faces);
    }
    sc->nsolids = 0;
    sc->nfaces = 0;
}

void m3_scene_free(RsCtx *ctx, M3Scene *sc)
{
    if (!sc)
        return;
    m3_scene_clear(ctx, sc);
    rs_free(ctx, sc->solids);
    rs_free(ctx, sc->depth);
    rs_free(ctx, sc);
}

void m3_style_default(M3Style *st)
{
    static const uint8_t gray[4] = {200, 200, 200, 255}, black[4] = {0, 0, 0, 255};
    memset(st, 0, sizeof *st);
    st->fill = rs_paint_rgba(gray, RS_OP_COPY);
    st->edge = rs_paint_rgba(black, RS_OP_COPY);
    st->draw = M3_DRAW_FILLED;
}

/* Colours are drawn opaque with COPY whatever the paint said. */
static RsPaint opaque(RsPaint p)
{
    p.rgba[3] = 255;
    p.op = RS_OP_COPY;
    return p;
}

int m3_scene_add(RsCtx *ctx, M3Scene *sc, M3Mesh *mesh, const M3Mat4 *model,
                 const M3Style *style)
{
    if (!m3_mat_finite(model))
        return rs_fail(ctx, "solid: its transform is not finite");
    if (sc->nfaces + mesh->nfaces > sc->max_faces)
        return rs_fail(ctx, "scene: more than %lld faces", sc->max_faces);
    if (sc->nsolids == sc->cap) {
        int nc = sc->cap ? sc->cap * 2 : 16;
        M3Solid *ns = rs_realloc(ctx, sc->solids, (size_t)nc * sizeof *ns);
        if (!ns)
            return RS_ERR;
        sc->solids = ns;
        sc->cap = nc;
    }
    M3Solid *s = &sc->solids[sc->nsolids];
    memset(s, 0, sizeof *s);
    if (style->faces && style->nfaces_fill > 0) {
        s->faces = rs_calloc(ctx, (size_t)mesh->nfaces, sizeof *s->faces);
        if (!s->faces)
            return RS_ERR;
        for (int f = 0; f < mesh->nfaces; f++)
            s->faces[f] = opaque(style->faces[f % style->nfaces_fill]);
    }
    s->mesh = m3_mesh_ref(mesh);
    s->model = *model;
    s->fill = opaque(style->fill);
    s->edge = opaque(style->edge);
    s->draw = style->draw;
    sc->nsolids++;
    sc->nfaces += mesh->nfaces;
    return RS_OK;
}

int m3_scene_camera(RsCtx *ctx, M3Scene *sc, M3Vec3 eye, M3Vec3 at, M3Vec3 up)
{
    M3Mat4 v;
    if (m3_look_at(ctx, eye, at, up, &v) != RS_OK)
        return RS_ERR;
    sc->cam.eye = eye;
    sc->cam.at = at;
    sc->cam.up = up;
    return RS_OK;
}

int m3_scene_perspective(RsCtx *ctx, M3Scene *sc, double fov, double near, double far)
{
    if (!(fov > 0 && fov < 180))
        return rs_fail(ctx, "perspective: fov must be between 0 and 180 degrees, exclusive "
                            "(got %g)", fov);
    if (!(near > 0 && isfinite(near)))
        return rs_fail(ctx, "perspective: near must be positive (got %g)", near);
    if (!(far > near && isfinite(far)))
        return rs_fail(ctx, "perspective: far must be greater than near (got %g)", far);
    sc->proj.kind = M3_PROJ_PERSPECTIVE;
    sc->proj.fov = fov;
    sc->proj.near = near;
    sc->proj.far = far;
    return RS_OK;
}

static int check_parallel(RsCtx *ctx, const char *who, double height, double near, double far)
{
    if (!(height > 0 && isfinite(height)))
        return rs_fail(ctx, "%s: height must be positive and finite (got %g)", who, height);
    if (!(isfinite(near) && isfinite(far) && far > near))
        return rs_fail(ctx, "%s: far must be greater than near", who);
    return RS_OK;
}

/* Put the camera at its current distance from the target along a view. */
static int place_camera(RsCtx *ctx, M3Scene *sc, M3View view)
{
    static const double dirs[5][6] = {
        {0, 0, 0, 0, 0, 0},  {0, 0, 1, 0, 1, 0}, {0, 1, 0, 0, 0, -1},
        {1, 0, 0, 0, 1, 0},  {1, 1, 1, 0, 1, 0}};
    if ((int)view < 0 || view > M3_VIEW_ISOMETRIC)
        return rs_fail(ctx, "orthographic: unknown view");
    if (view == M3_VIEW_KEEP)
        return RS_OK;
    const double *d = dirs[view];
    double dist = m3_length(m3_sub(sc->cam.eye, sc->cam.at));
    M3Vec3 dir = m3_normalize(m3_vec3(d[0], d[1], d[2]));
    return m3_scene_camera(ctx, sc, m3_add(sc->cam.at, m3_mulv(dir, dist)), sc->cam.at,
                           m3_vec3(d[3], d[4], d[5]));
}

int m3_scene_orthographic(RsCtx *ctx, M3Scene *sc, M3View view, double height,
                          double near, double far)
{
    if (check_parallel(ctx, "orthographic", height, near, far) != RS_OK ||
        place_camera(ctx, sc, view) != RS_OK)
        return RS_ERR;
    sc->proj.kind = M3_PROJ_ORTHO;
    sc->proj.height = height;
    sc->proj.near = near;
    sc->proj.far = far;
    return RS_OK;
}

int m3_scene_oblique(RsCtx *ctx, M3Scene *sc, double factor, double angle, double height,
                     double near, double far)
{
    if (!(factor > 0 && factor <= 10))
        return rs_fail(ctx, "oblique: factor must be in (0, 10] (got %g)", factor);
    if (!isfinite(angle))
        return rs_fail(ctx, "oblique: angle must be finite");
    if (check_parallel(ctx, "oblique", height, near, far) != RS_OK ||
        place_camera(ctx, sc, M3_VIEW_FRONT) != RS_OK)
        return RS_ERR;
    sc->proj.kind = M3_PROJ_OBLIQUE;
    sc->proj.factor = factor;
    sc->proj.angle = angle;
    sc->proj.height = height;
    sc->proj.near = near;
    sc->proj.far = far;
    return RS_OK;
}

int m3_scene_viewport(RsCtx *ctx, M3Scene *sc, int x, int y, int w, int h)
{
    if (w < 1 || h < 1 || w > RS_MAX_SIDE || h > RS_MAX_SIDE || x < -RS_MAX_SIDE ||
        y < -RS_MAX_SIDE || x > RS_MAX_SIDE || y > RS_MAX_SIDE)
        return rs_fail(ctx, "viewport: %dx%d at (%d, %d) is out of range", w, h, x, y);
    sc->vx = x;
    sc->vy = y;
    sc->vw = w;
    sc->vh = h;
    return RS_OK;
}

void m3_scene_viewport_reset(M3Scene *sc)
{
    sc->vx = sc->vy = sc->vw = sc->vh = 0;
}

int m3_scene_matrices(RsCtx *ctx, const M3Scene *sc, double aspect, M3Mat4 *view,
                      M3Mat4 *proj)
{
    const M3Projection *p = &sc->proj;
    if (m3_look_at(ctx, sc->cam.eye, sc->cam.at, sc->cam.up, view) != RS_OK)
        return RS_ERR;
    if (p->kind == M3_PROJ_PERSPECTIVE) {
        *proj = m3_perspective(p->fov, aspect, p->near, p->far);
        return RS_OK;
    }
    double hh = p->height / 2, hw = hh * aspect;
    *proj = m3_ortho(-hw, hw, -hh, hh, p->near, p->far);
    if (p->kind == M3_PROJ_OBLIQUE) {
        /* shear in eye space about the plane through the target: a point d
         * behind it moves by factor*d along the angle */
        double zref = m3_length(m3_sub(sc->cam.at, sc->cam.eye));
        double c = p->factor * m3_cos_deg(p->angle), s = p->factor * m3_sin_deg(p->angle);
        M3Mat4 h = m3_identity();
        h.m[0][2] = -c;
        h.m[0][3] = -c * zref;
        h.m[1][2] = -s;
        h.m[1][3] = -s * zref;
        *proj = m3_mul(proj, &h);
    }
    return RS_OK;
}

/* {====== Method names, stats, depth image ======} */

/* Copy the next name of a "+" or ","-separated list into out. */
static const char *next_name(const char *s, char *out, size_t n)
{
    while (*s == ' ')
        s++;
    size_t k = 0;
    while (*s && *s != '+' && *s != ',') {
        if (k + 1 < n)
            out[k++] = *s;
        s++;
    }
    while (k > 0 && out[k - 1] == ' ')
        k--;
    out[k] = '\0';
    return *s ? s + 1 : NULL;
}

int m3_parse_hsr(RsCtx *ctx, const char *name, M3RenderOpts *o)
{
    static const char *names[] = {"none", "zbuffer", "scanline", "painter", "bsp"};
    M3Hsr hsr = M3_HSR_NONE;
    bool back = false, have = false;
    const char *s = name;
    do {
        char w[32];
        s = next_name(s, w, sizeof w);
        int k = -1;
        for (int i = 0; i < 5; i++)
            if (strcmp(w, names[i]) == 0)
                k = i;
        if (strcmp(w, "backface") == 0)
            back = true;
        else if (k < 0 || (have && (M3Hsr)k != hsr))
            return rs_fail(ctx, "unknown hidden-surface method '%s' (expected none, backface, "
                           "zbuffer, scanline, painter or bsp)", name);
        else {
            hsr = (M3Hsr)k;
            have = true;
        }
    } while (s);
    o->hsr = hsr;
    o->backface = back;
    return RS_OK;
}

int m3_stats_format(const M3Stats *st, char *buf, size_t n)
{
    char extra[160] = "";
    if (st->sort_tests || st->reorders || st->unresolved || st->splits || st->bsp_nodes)
        snprintf(extra, sizeof extra, ", sort tests %lld, reorders %lld, unresolved %lld, "
                 "splits %lld, bsp nodes %lld", st->sort_tests, st->reorders, st->unresolved,
                 st->splits, st->bsp_nodes);
    return snprintf(buf, n, "faces in %lld, culled %lld, clipped %lld, outside %lld, "
                    "polygons %lld, triangles %lld, pixels written %lld, depth tests %lld, "
                    "spans %lld, lines %lld%s",
                    st->faces_in, st->faces_culled, st->faces_clipped, st->faces_outside,
                    st->polygons, st->triangles, st->pixels_written, st->depth_tests, st->spans,
                    st->lines, extra);
}

RsImage *m3_depth_image(RsCtx *ctx, const M3Scene *sc)
{
    if (!sc->depth) {
        rs_fail(ctx, "depth: nothing has been rendered yet");
        return NULL;
    }
    size_t n = (size_t)sc->dw * (size_t)sc->dh;
    float lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++)
        if (isfinite(sc->depth[i])) {
            lo = sc->depth[i] < lo ? sc->depth[i] : lo;
            hi = sc->depth[i] > hi ? sc->depth[i] : hi;
        }
    static const uint8_t black[4] = {0, 0, 0, 255};
    RsImage *im = rs_image_new(ctx, sc->dw, sc->dh, black);
    if (!im)
        return NULL;
    double range = hi > lo ? (double)hi - lo : 1.0;
    for (int y = 0; y < sc->dh; y++)
        for (int x = 0; x < sc->dw; x++) {
            float d = sc->depth[(size_t)y * sc->dw + x];
            if (!isfinite(d))
                continue;
            /* nearest white, farthest gray 48 */
            int g = (int)floor(255 - (255 - 48) * ((double)d - lo) / range + 0.5);
            uint8_t *p = rs_px(im, x, y);
            p[0] = p[1] = p[2] = (uint8_t)(g < 48 ? 48 : g > 255 ? 255 : g);
        }
    return im;
}
