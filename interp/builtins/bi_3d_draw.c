/* bi_3d_draw: 3D lines, points and axes drawn at once through the camera,
 * and project(p), the screen point of a 3D point (labs 5-7: rotation axes,
 * world axes, normals).
 *
 * Model: unlike solids, which wait in the scene for render(), line3d,
 * point3d and axes draw when called, into the current layer within the 3D
 * viewport, with the current camera, projection and 3D transform, in the
 * drawing colour (setcolor). When the last render covered the canvas they
 * draw on, its depth buffer hides what lies behind the surfaces it drew
 * (depth: false draws over everything). Lines are clipped at the near
 * plane, so a line through the eye never wraps round. */
#include "bi_3d.h"
#include "bgi/bgi.h"
#include "raster2d/d2.h"

#include <math.h>
#include <string.h>

/* What a projection through the current view needs. */
typedef struct View3 {
    M3Mat4 mvp;              /* projection * view * model */
    int vx, vy, vw, vh;      /* viewport in canvas pixels */
    const float *depth;      /* the last render's depth buffer if it covers this canvas */
    int dw;                  /* its row length */
} View3;

/* A point in window coordinates: pixels and depth 0 (near) .. 1 (far). */
typedef struct Win3 {
    double x, y, z;
} Win3;

static void view_setup(Interp *I, View3 *v, bool with_depth)
{
    Bi3D *d = bi_3d_state(I);
    M3Mat4 model = bi_3d_model(I), view, proj;
    bi_3d_viewport(I, d->sc, &v->vx, &v->vy, &v->vw, &v->vh);
    if (m3_scene_matrices(&I->rs, d->sc, (double)v->vw / v->vh, &view, &proj) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    M3Mat4 pv = m3_mul(&proj, &view);
    v->mvp = m3_mul(&pv, &model);
    const ImgDoc *doc = I->doc; /* not created here: project() draws nothing */
    bool same = doc && d->sc->depth && d->sc->dw == doc->w && d->sc->dh == doc->h;
    v->depth = with_depth && same ? d->sc->depth : NULL;
    v->dw = d->sc->dw;
}

static M3Vec4 clip_of(const View3 *v, M3Vec3 p)
{
    return m3_apply4(&v->mvp, (M3Vec4){p.x, p.y, p.z, 1});
}

/* Clip space to window, as the renderer maps it (w > 0). */
static Win3 to_window(const View3 *v, M3Vec4 c)
{
    double iw = 1 / c.w;
    return (Win3){v->vx + (c.x * iw + 1) * 0.5 * v->vw, v->vy + (1 - c.y * iw) * 0.5 * v->vh,
                  (c.z * iw + 1) * 0.5};
}

/* In front of the near plane (-w <= z, and w > 0)? As a signed distance. */
static double near_dist(M3Vec4 c)
{
    return c.z + c.w;
}

static M3Vec4 lerp4(M3Vec4 a, M3Vec4 b, double t)
{
    return (M3Vec4){a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t,
                    a.w + (b.w - a.w) * t};
}

/* Is window point (x, y, z) hidden by the last render's surfaces? */
static bool hidden(const View3 *v, int x, int y, double z)
{
    if (!v->depth || x < 0 || y < 0)
        return false;
    float stored = v->depth[(size_t)y * v->dw + x];
    return isfinite(stored) && z > stored + 1e-6;
}

static void plot(const View3 *v, RsCanvas *cv, int x, int y, double z, const RsPaint *p)
{
    if (x < cv->cx0 || x > cv->cx1 || y < cv->cy0 || y > cv->cy1 || hidden(v, x, y, z))
        return;
    rs_plot(cv, x, y, p);
}

/* Draw the window segment a-b (depth interpolated: window depth is affine
 * along a projected line), clipped to the viewport first. */
static void window_line(Interp *I, const View3 *v, RsCanvas *cv, Win3 a, Win3 b,
                        const RsPaint *p)
{
    D2Window win = {cv->cx0 - 1, cv->cy0 - 1, cv->cx1 + 1, cv->cy1 + 1};
    double x0 = a.x, y0 = a.y, x1 = b.x, y1 = b.y, t0, t1;
    if (!d2_clip_liang_barsky(&win, &x0, &y0, &x1, &y1, &t0, &t1))
        return;
    double z0 = a.z + (b.z - a.z) * t0, z1 = a.z + (b.z - a.z) * t1;
    double dx = x1 - x0, dy = y1 - y0;
    int n = (int)ceil(fmax(fabs(dx), fabs(dy)));
    for (int i = 0; i <= n; i++) {
        double t = n ? (double)i / n : 0;
        plot(v, cv, (int)floor(x0 + dx * t + 0.5), (int)floor(y0 + dy * t + 0.5),
             z0 + (z1 - z0) * t, p);
    }
    if (rs_tick(&I->rs, (uint64_t)n + 1) != RS_OK)
        bi_3d_fail(I, RS_STOP);
}

/* The segment p-q in model space, clipped at the near plane. */
static void segment(Interp *I, const View3 *v, RsCanvas *cv, M3Vec3 p, M3Vec3 q,
                    const RsPaint *paint)
{
    M3Vec4 a = clip_of(v, p), b = clip_of(v, q);
    double da = near_dist(a), db = near_dist(b);
    if (da < 0 && db < 0)
        return;
    if (da < 0)
        a = lerp4(a, b, da / (da - db));
    else if (db < 0)
        b = lerp4(a, b, da / (da - db));
    if (!(a.w > 0 && b.w > 0))
        return;
    window_line(I, v, cv, to_window(v, a), to_window(v, b), paint);
}

/* The canvas to draw on: the current layer, clipped to the 3D viewport. */
static void target(Interp *I, const View3 *v, RsCanvas *cv)
{
    interp_canvas(I, cv);
    rs_canvas_clip(cv, v->vx, v->vy, v->vx + v->vw - 1, v->vy + v->vh - 1);
}

static RsPaint paint_of(Interp *I, BgiColor c)
{
    return bgi_paint(interp_doc(I), c, RS_OP_COPY);
}

/* {====== Builtins ======} */

static Value bi_line3d(Interp *I, BiArgs *a)
{
    M3Vec3 p = bi_3d_point(I, a, 0), q = bi_3d_point(I, a, 1);
    View3 v;
    view_setup(I, &v, bi_bool(a, 2));
    RsCanvas cv;
    target(I, &v, &cv);
    RsPaint paint = paint_of(I, I->gs.bgi.color);
    segment(I, &v, &cv, p, q, &paint);
    return val_nil();
}

static Value bi_point3d(Interp *I, BiArgs *a)
{
    M3Vec3 p = bi_3d_point(I, a, 0);
    int size = bi_int(I, a, 1);
    if (size < 1 || size > 64)
        bi_arg_error(I, a, 1, "size must be 1..64 pixels, got %d", size);
    View3 v;
    view_setup(I, &v, bi_bool(a, 2));
    M3Vec4 c = clip_of(&v, p);
    if (!(near_dist(c) >= 0 && c.w > 0))
        return val_nil(); /* behind the eye */
    Win3 w = to_window(&v, c);
    RsCanvas cv;
    target(I, &v, &cv);
    RsPaint paint = paint_of(I, I->gs.bgi.color);
    int x0 = (int)floor(w.x - size / 2.0 + 0.5), y0 = (int)floor(w.y - size / 2.0 + 0.5);
    for (int y = y0; y < y0 + size; y++)
        for (int x = x0; x < x0 + size; x++)
            plot(&v, &cv, x, y, w.z, &paint);
    return val_nil();
}

/* A label at window point w in the 8x8 BGI font, in colour c. */
static void label(Interp *I, const View3 *v, Win3 w, const char *s, BgiColor c)
{
    BgiState st = I->gs.bgi;
    static const double identity[6] = {1, 0, 0, 1, 0, 0}; /* a, c, b, d, tx, ty */
    memcpy(st.m, identity, sizeof st.m);
    st.vp_left = v->vx, st.vp_top = v->vy;
    st.vp_right = v->vx + v->vw - 1, st.vp_bottom = v->vy + v->vh - 1;
    st.vp_clip = true;
    st.text.font = 0, st.text.direction = 0, st.text.charsize = 1;
    st.text.horiz = 0, st.text.vert = 2;
    bgi_setcolor(&st, c);
    int x = (int)floor(w.x + 0.5) - v->vx + 3, y = (int)floor(w.y + 0.5) - v->vy - 10;
    if (bgi_outtextxy(&I->rs, &st, interp_doc(I), x, y, s) != RS_OK)
        bi_3d_fail(I, RS_ERR);
}

static Value bi_axes(Interp *I, BiArgs *a)
{
    double len = bi_num(a, 0);
    if (!(len > 0 && isfinite(len)))
        bi_arg_error(I, a, 0, "length must be positive and finite");
    View3 v;
    view_setup(I, &v, bi_bool(a, 2));
    RsCanvas cv;
    target(I, &v, &cv);
    static const char *const names[3] = {"x", "y", "z"};
    static const int colors[3] = {12, 10, 9}; /* LIGHTRED, LIGHTGREEN, LIGHTBLUE */
    for (int k = 0; k < 3; k++) {
        M3Vec3 end = m3_vec3(k == 0 ? len : 0, k == 1 ? len : 0, k == 2 ? len : 0);
        BgiColor c = bgi_color_index(colors[k]);
        RsPaint paint = paint_of(I, c);
        segment(I, &v, &cv, m3_vec3(0, 0, 0), end, &paint);
        M3Vec4 e = clip_of(&v, end);
        if (bi_bool(a, 1) && near_dist(e) >= 0 && e.w > 0)
            label(I, &v, to_window(&v, e), names[k], c);
    }
    return val_nil();
}

static Value bi_project(Interp *I, BiArgs *a)
{
    M3Vec3 p = bi_3d_point(I, a, 0);
    View3 v;
    view_setup(I, &v, false);
    M3Vec4 c = clip_of(&v, p);
    if (!(near_dist(c) >= 0 && c.w > 0))
        return val_nil(); /* behind the eye: no screen point */
    Win3 w = to_window(&v, c);
    return val_point(I, w.x + 0.0, w.y + 0.0);
}

const Builtin bi_3d_draw_table[] = {
    {"line3d", bi_line3d, "p:point3, q:point3, depth:bool=true",
     "Draw the 3D line p-q now, through the camera and the current 3D transform, in the drawing "
     "colour; hidden behind what the last render drew (depth: false draws over it)."},
    {"point3d", bi_point3d, "p:point3, size:int=3, depth:bool=true",
     "Draw a 3D point now as a square dot of size pixels, in the drawing colour."},
    {"axes", bi_axes, "length:num=1, labels:bool=true, depth:bool=true",
     "Draw the x (light red), y (light green) and z (light blue) axes from the origin of the "
     "current 3D transform, length units long, labelled."},
    {"project", bi_project, "p:point3",
     "The screen point (x, y) of a 3D point under the current camera, projection, viewport and "
     "3D transform; nil behind the eye."},
    {NULL, NULL, NULL, NULL},
};
