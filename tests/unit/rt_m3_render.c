/* Unit tests of runtime/m3 rendering: exact coverage, back-face culling,
 * agreement between the hidden-surface methods, interpenetrating solids,
 * near-plane clipping, lines, depth image, bad input, out of memory, the
 * tick hook, and golden hashes of the six lab scenes.
 *
 * Set M3_DUMP=dir to write every image the test checks as PNG files. */
#include "check.h"
#include "testpng.h"
#include "render3d/m3.h"
#include "codec/png_io.h"

#include <stdlib.h>

static const uint8_t BG[4] = {0, 0, 0, 255};

/* A canvas, a scene and a place to put them. */
typedef struct Rig {
    RsCtx ctx;
    RsImage *im;
    uint8_t *index; /* palette-index plane */
    RsPalette pal;
    RsCanvas cv;
    M3Scene *sc;
    uint8_t bg[4];  /* what rig_clear paints */
} Rig;

static void rig_init(Rig *r, int w, int h)
{
    rs_ctx_init(&r->ctx);
    r->im = rs_image_new(&r->ctx, w, h, BG);
    r->index = calloc((size_t)w * h, 1);
    memset(r->index, RS_NOINDEX, (size_t)w * h);
    rs_palette_default(&r->pal);
    rs_canvas_init(&r->cv, r->im, r->index, (size_t)w, &r->pal);
    r->sc = m3_scene_new(&r->ctx);
    memcpy(r->bg, BG, 4);
}

static void rig_clear(Rig *r)
{
    rs_image_fill(r->im, r->bg);
    memset(r->index, RS_NOINDEX, (size_t)r->im->w * r->im->h);
}

static void rig_free(Rig *r)
{
    m3_scene_free(&r->ctx, r->sc);
    rs_image_free(&r->ctx, r->im);
    free(r->index);
}

static RsPaint rgb(int r, int g, int b)
{
    uint8_t c[4] = {(uint8_t)r, (uint8_t)g, (uint8_t)b, 255};
    return rs_paint_rgba(c, RS_OP_COPY);
}

/* Add mesh m (the rig's scene takes a reference; ours is dropped). */
static void add(Rig *r, M3Mesh *m, M3Mat4 model, RsPaint fill, M3Draw draw)
{
    M3Style st;
    m3_style_default(&st);
    st.fill = fill;
    st.draw = draw;
    CHECK(m != NULL);
    if (m)
        CHECK_INT(m3_scene_add(&r->ctx, r->sc, m, &model, &st), RS_OK);
    m3_mesh_free(&r->ctx, m);
}

static int render(Rig *r, const char *method, M3Shading sh)
{
    M3RenderOpts o = {M3_HSR_NONE, false, sh};
    CHECK_INT(m3_parse_hsr(&r->ctx, method, &o), RS_OK);
    rig_clear(r);
    return m3_render(&r->ctx, r->sc, &r->cv, &o);
}

static void dump(const RsImage *im, const char *name)
{
    const char *dir = getenv("M3_DUMP");
    if (!dir)
        return;
    char path[512];
    RsCtx ctx;
    rs_ctx_init(&ctx);
    snprintf(path, sizeof path, "%s/%s.png", dir, name);
    png_save(&ctx, path, im, NULL);
}

static const uint8_t *px(const Rig *r, int x, int y)
{
    return rs_px(r->im, x, y);
}

static bool is_rgb(const Rig *r, int x, int y, int R, int G, int B)
{
    const uint8_t *p = px(r, x, y);
    return p[0] == R && p[1] == G && p[2] == B;
}

static long count_diff(const RsImage *a, const RsImage *b)
{
    long n = 0;
    for (int y = 0; y < a->h; y++)
        for (int x = 0; x < a->w; x++)
            n += memcmp(rs_px(a, x, y), rs_px(b, x, y), 4) != 0;
    return n;
}

static long count_covered(const RsImage *a)
{
    long n = 0;
    for (int y = 0; y < a->h; y++)
        for (int x = 0; x < a->w; x++)
            n += memcmp(rs_px(a, x, y), BG, 4) != 0;
    return n;
}

/* {====== Exact coverage ======} */

/* A 2.1-unit box seen orthographically from the front at 10 px per unit:
 * its front face spans x, y in [9.5, 30.5] pixels, so with pixel centres at
 * +0.5 the top-left rule covers exactly columns and rows 9..29. Every
 * method must give exactly that. */
static void test_exact_square(void)
{
    static const char *methods[] = {"none", "zbuffer", "scanline", "painter", "bsp",
                                    "backface", "backface+zbuffer", "backface+scanline"};
    Rig r;
    rig_init(&r, 40, 40);
    CHECK_INT(m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 10), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0)),
              RS_OK);
    CHECK_INT(m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_KEEP, 4, 0.1, 100), RS_OK);
    add(&r, m3_box(&r.ctx, 2.1, 2.1, 2.1), m3_identity(), rgb(200, 10, 20), M3_DRAW_FILLED);
    for (size_t k = 0; k < sizeof methods / sizeof *methods; k++) {
        CHECK_INT(render(&r, methods[k], M3_SHADE_NONE), RS_OK);
        int bad = 0;
        for (int y = 0; y < 40; y++)
            for (int x = 0; x < 40; x++) {
                bool in = x >= 9 && x <= 29 && y >= 9 && y <= 29;
                bad += in ? !is_rgb(&r, x, y, 200, 10, 20) : !is_rgb(&r, x, y, 0, 0, 0);
            }
        if (bad)
            fprintf(stderr, "method %s: %d pixels wrong\n", methods[k], bad);
        CHECK_INT(bad, 0);
    }
    dump(r.im, "exact_square");
    /* the stats of the last one (backface + scanline): 3 faces face away,
     * 2 are edge-on, 1 is drawn as one span per row */
    CHECK_INT(r.sc->stats.faces_in, 6);
    CHECK_INT(r.sc->stats.faces_culled, 5);
    CHECK_INT(r.sc->stats.polygons, 1);
    CHECK_INT(r.sc->stats.pixels_written, 21 * 21);
    CHECK_INT(r.sc->stats.spans, 21);
    CHECK_INT(r.sc->stats.depth_tests, 0); /* one polygon per span: nothing to compare */
    /* z-buffer without culling: the front and back faces both cover the
     * square; the four edge-on sides reach the rasterizer with no area */
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_NONE), RS_OK);
    CHECK_INT(r.sc->stats.polygons, 6);
    CHECK_INT(r.sc->stats.depth_tests, 2 * 21 * 21);
    CHECK_INT(r.sc->stats.triangles, 4);
    /* shading none keeps a BGI palette colour's index; flat shading drops it */
    r.sc->solids[0].fill = rs_paint_index(&r.pal, 4, RS_OP_COPY);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_NONE), RS_OK);
    CHECK_INT(r.index[20 * 40 + 20], 4);
    CHECK_INT(r.index[0], RS_NOINDEX);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.index[20 * 40 + 20], RS_NOINDEX);
    /* face-on to the light: ambient + diffuse = 1, the exact colour */
    CHECK(is_rgb(&r, 20, 20, 0xAA, 0, 0));
    rig_free(&r);
}

/* Lines: a wireframe cube front-on; its outline runs through the pixels
 * holding the projected corners (10 and 30). */
static void test_wireframe(void)
{
    Rig r;
    rig_init(&r, 41, 41);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 10), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_KEEP, 4.1, 0.1, 100);
    M3Style st;
    m3_style_default(&st);
    st.draw = M3_DRAW_WIREFRAME;
    st.edge = rgb(255, 255, 0);
    M3Mesh *c = m3_cube(&r.ctx, 2);
    M3Mat4 id = m3_identity();
    m3_scene_add(&r.ctx, r.sc, c, &id, &st);
    m3_mesh_free(&r.ctx, c);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_NONE), RS_OK);
    dump(r.im, "wireframe");
    int on = 0, off = 0;
    for (int y = 0; y < 41; y++)
        for (int x = 0; x < 41; x++) {
            bool edge = ((x == 10 || x == 30) && y >= 10 && y <= 30) ||
                        ((y == 10 || y == 30) && x >= 10 && x <= 30);
            if (edge)
                on += is_rgb(&r, x, y, 255, 255, 0);
            else
                off += is_rgb(&r, x, y, 0, 0, 0);
        }
    CHECK_INT(on, 80);
    CHECK_INT(off, 41 * 41 - 80);
    CHECK_INT(r.sc->stats.lines, 24);
    /* backface culling removes the hidden edges: only the front square and
     * nothing of the back face or the edge-on sides */
    CHECK_INT(render(&r, "backface", M3_SHADE_NONE), RS_OK);
    CHECK_INT(r.sc->stats.lines, 4);
    CHECK(is_rgb(&r, 10, 20, 255, 255, 0) && is_rgb(&r, 20, 30, 255, 255, 0));
    rig_free(&r);
}

/* {====== Back-face culling ======} */

static void test_backface(void)
{
    Rig r;
    rig_init(&r, 64, 64);
    add(&r, m3_cube(&r.ctx, 2), m3_identity(), rgb(200, 200, 200), M3_DRAW_FILLED);
    /* seen from a corner: three faces towards the eye, three away */
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(4, 4, 4), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r.ctx, r.sc, 60, 0.1, 100);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 3);
    CHECK_INT(r.sc->stats.polygons, 3);
    RsImage *culled = rs_image_clone(&r.ctx, r.im);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 0);
    CHECK_INT(count_diff(culled, r.im), 0); /* culling alone is exact for one convex solid */
    m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_ISOMETRIC, 4, -10, 10);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 3);
    /* isometric: the three faces have equal shading (equal angles to the view) */
    CHECK(memcmp(px(&r, 32, 20), px(&r, 22, 38), 3) == 0);
    CHECK(memcmp(px(&r, 32, 20), px(&r, 42, 38), 3) == 0);
    rs_image_free(&r.ctx, culled);
    /* a cube off to the side of a camera looking down -z: in perspective
     * its inner side (-x) faces the eye, in a parallel view it is edge-on.
     * A test against the fixed view direction would get this wrong. */
    r.sc->solids[0].model = m3_translate(3, 0, 0);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 6), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r.ctx, r.sc, 90, 0.1, 100);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 4);
    culled = rs_image_clone(&r.ctx, r.im);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(count_diff(culled, r.im), 0);
    rs_image_free(&r.ctx, culled);
    m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_KEEP, 10, 0.1, 100);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 5);
    /* oblique projectors come from up and to the right: the cube's +x and
     * +y faces show, so three faces are drawn */
    m3_scene_oblique(&r.ctx, r.sc, 1, 45, 10, -50, 50);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 3);
    /* a mirrored cube is still culled right (the transform's determinant
     * flips the winding back) */
    r.sc->solids[0].model = m3_reflect(M3_PLANE_YZ);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(-4, 4, 4), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r.ctx, r.sc, 60, 0.1, 100);
    CHECK_INT(render(&r, "backface", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_culled, 3);
    culled = rs_image_clone(&r.ctx, r.im);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(count_diff(culled, r.im), 0);
    rs_image_free(&r.ctx, culled);
    rig_free(&r);
}

/* {====== Methods agree ======} */

/* Opaque, non-intersecting solids of every kind at different depths. */
static void solids_scene(Rig *r, M3Draw draw)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(4, 3, 6), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r->ctx, r->sc, 45, 0.1, 100);
    M3Mat4 a = m3_rotate_y(30);
    add(r, m3_cube(&r->ctx, 2), a, rgb(220, 40, 40), draw);
    add(r, m3_cone(&r->ctx, 1, 2, 32), m3_translate(3, 0, 0), rgb(40, 200, 40), draw);
    add(r, m3_cylinder(&r->ctx, 1, 2, 32), m3_translate(-3, 0, 0), rgb(40, 40, 220), draw);
    add(r, m3_sphere(&r->ctx, 0.8, 24, 12), m3_translate(0, 0, 2.5), rgb(220, 220, 40), draw);
    add(r, m3_torus(&r->ctx, 1.2, 0.3, 32, 12), m3_translate(0, 1.6, 0), rgb(200, 100, 220), draw);
    add(r, m3_pyramid(&r->ctx, 5, 0.7, 1.2), m3_translate(2.5, 0.5, 2.5), rgb(90, 200, 200), draw);
}

/* Render with every method; images[0] is the z-buffer's. */
static void render_all(Rig *r, const char *const *methods, int n, RsImage **out)
{
    for (int k = 0; k < n; k++) {
        CHECK_INT(render(r, methods[k], M3_SHADE_FLAT), RS_OK);
        out[k] = rs_image_clone(&r->ctx, r->im);
    }
}

static void test_methods_agree(void)
{
    static const char *const m[] = {"zbuffer", "scanline", "painter", "bsp",
                                    "backface+zbuffer", "backface+scanline", "backface+painter",
                                    "backface+bsp", "backface"};
    RsImage *im[9];
    Rig r;
    rig_init(&r, 320, 240);
    solids_scene(&r, M3_DRAW_FILLED);
    render_all(&r, m, 9, im);
    dump(im[0], "agree_zbuffer");
    dump(im[1], "agree_scanline");
    long covered = count_covered(im[0]);
    CHECK(covered > 20000);
    /* the z-buffer and the scan-line method decide coverage by the same
     * exact rule and depth by the same expression: identical images */
    CHECK_INT(count_diff(im[0], im[1]), 0);
    CHECK_INT(count_diff(im[4], im[5]), 0);
    /* culling removes only hidden faces of these closed solids; without it
     * a back face and a front face meet on each silhouette, where their
     * depths tie: those pixels may go either way (here: none do) */
    CHECK(count_diff(im[0], im[4]) <= 8);
    /* the painter's order is valid here once back faces are gone; the BSP
     * tree splits faces, and where a split point lands on a neighbour's
     * unsplit edge (a T-junction) rounding may flip a pixel */
    CHECK_INT(count_diff(im[4], im[6]), 0);
    CHECK(count_diff(im[4], im[7]) <= covered / 2000);
    /* with back faces, the painter cannot order some of the torus's
     * self-overlapping faces (counted as unresolved) and silhouette ties
     * differ: a bounded handful of pixels */
    long dp = count_diff(im[0], im[2]), db = count_diff(im[0], im[3]);
    CHECK(dp <= covered / 500);
    CHECK(db <= covered / 1000);
    /* back-face culling alone is not enough for several solids */
    CHECK(count_diff(im[4], im[8]) > 100);
    for (int k = 0; k < 9; k++)
        rs_image_free(&r.ctx, im[k]);
    /* the scan-line method compares far fewer depths than the z-buffer */
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    long long zt = r.sc->stats.depth_tests, zw = r.sc->stats.pixels_written;
    CHECK_INT(render(&r, "scanline", M3_SHADE_FLAT), RS_OK);
    CHECK(r.sc->stats.depth_tests * 2 < zt);
    CHECK(r.sc->stats.pixels_written < zw); /* each visible pixel written once */
    CHECK_INT(r.sc->stats.pixels_written, covered);
    CHECK_INT(r.sc->stats.splits, 0); /* nothing interpenetrates */
    rig_free(&r);
}

/* Outlined solids: edges are drawn after the fills against the depth of
 * the visible surface, so z-buffer and scan-line agree exactly. */
static void test_outlines_agree(void)
{
    static const char *const m[] = {"zbuffer", "scanline", "backface+zbuffer", "backface+painter"};
    RsImage *im[4];
    Rig r;
    rig_init(&r, 320, 240);
    solids_scene(&r, M3_DRAW_OUTLINED);
    render_all(&r, m, 4, im);
    dump(im[0], "outlined_zbuffer");
    CHECK_INT(count_diff(im[0], im[1]), 0);
    /* the painter draws each face's edges right after the face, so a later,
     * nearer face may cut an edge pixel the z-buffer's biased edge test
     * keeps (seen on the torus's inner silhouette): a bounded few */
    CHECK(count_diff(im[2], im[3]) <= 64);
    for (int k = 0; k < 4; k++)
        rs_image_free(&r.ctx, im[k]);
    rig_free(&r);
}

/* An L-shaped prism from lists: its two caps are concave hexagons, filled
 * by the even-odd rule (not by fans). Seen from the front, orthographic at
 * 10 px per unit, the notch (x, y in 0..1) must stay empty; every method
 * agrees. */
static void test_concave(void)
{
    M3Vec3 v[12];
    static const double xy[6][2] = {{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}};
    for (int i = 0; i < 6; i++) {
        v[i] = m3_vec3(xy[i][0], xy[i][1], 0.5);
        v[6 + i] = m3_vec3(xy[i][0], xy[i][1], -0.5);
    }
    int idx[6 + 6 + 24], cnt[8], n = 0;
    for (int i = 0; i < 6; i++)
        idx[n++] = i; /* front, counter-clockwise from +z */
    for (int i = 0; i < 6; i++)
        idx[n++] = 11 - i; /* back */
    for (int i = 0; i < 6; i++) { /* sides */
        int j = (i + 1) % 6;
        idx[n++] = i;
        idx[n++] = 6 + i;
        idx[n++] = 6 + j;
        idx[n++] = j;
    }
    for (int f = 0; f < 8; f++)
        cnt[f] = f < 2 ? 6 : 4;
    Rig r;
    rig_init(&r, 40, 40);
    M3Mesh *m = m3_mesh_new(&r.ctx, v, 12, idx, cnt, 8, 0);
    long open = -1, bad = -1;
    CHECK(m && m3_mesh_check_closed(&r.ctx, m, &open, &bad) == RS_OK && open == 0 && bad == 0);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 10), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_KEEP, 4, 0.1, 100);
    add(&r, m, m3_identity(), rgb(255, 128, 0), M3_DRAW_FILLED);
    static const char *const methods[] = {"zbuffer", "scanline", "painter", "bsp", "none"};
    for (int k = 0; k < 5; k++) {
        CHECK_INT(render(&r, methods[k], M3_SHADE_NONE), RS_OK);
        int bad_px = 0;
        for (int y = 0; y < 40; y++)
            for (int x = 0; x < 40; x++) {
                bool in = x >= 10 && x < 30 && y >= 10 && y < 30 && !(x >= 20 && y < 20);
                bad_px += in ? !is_rgb(&r, x, y, 255, 128, 0) : !is_rgb(&r, x, y, 0, 0, 0);
            }
        CHECK_INT(bad_px, 0);
    }
    dump(r.im, "concave");
    rig_free(&r);
}

/* {====== Interpenetrating solids ======} */

/* Cube A (red) axis-aligned at the origin, cube B (green) turned 45 degrees
 * about y and moved 0.5 along x, seen from the front orthographically at 20
 * px per unit: B's front edge (x = 0.5, z = sqrt 2) pokes through A's front
 * face z = 1 between x = 0.5 -+ (sqrt 2 - 1), i.e. x in (0.0858, 0.9142).
 * Left of that A is in front, inside it B, beyond x = 1 only B. */
static void interpenetrating(Rig *r)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(0, 0, 10), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_orthographic(&r->ctx, r->sc, M3_VIEW_KEEP, 4, 0.1, 100);
    add(r, m3_cube(&r->ctx, 2), m3_identity(), rgb(255, 0, 0), M3_DRAW_FILLED);
    M3Mat4 t = m3_translate(0.5, 0, 0), ry = m3_rotate_y(45);
    add(r, m3_cube(&r->ctx, 2), m3_mul(&t, &ry), rgb(0, 255, 0), M3_DRAW_FILLED);
}

/* Screen column of world x at 20 px per unit (100 px canvas, centre 50). */
static int col(double x)
{
    return (int)floor(50 + 20 * x);
}

static void test_interpenetrating(void)
{
    Rig r;
    rig_init(&r, 100, 80);
    interpenetrating(&r);
    static const char *const m[] = {"zbuffer", "scanline", "backface+zbuffer",
                                    "backface+scanline", "bsp"};
    RsImage *im[5];
    for (int k = 0; k < 5; k++) {
        CHECK_INT(render(&r, m[k], M3_SHADE_NONE), RS_OK);
        im[k] = rs_image_clone(&r.ctx, r.im);
        if (k == 1)
            CHECK(r.sc->stats.splits >= 40); /* at least one per row through the line */
        double left = 0.5 - (sqrt(2.0) - 1), right = 0.5 + (sqrt(2.0) - 1);
        for (int y = 22; y < 58; y += 5) { /* rows well inside both cubes */
            CHECK(is_rgb(&r, col(-0.5), y, 255, 0, 0));
            CHECK(is_rgb(&r, col(left) - 1, y, 255, 0, 0));  /* just left of the line */
            CHECK(is_rgb(&r, col(left) + 1, y, 0, 255, 0));  /* just right of it */
            CHECK(is_rgb(&r, col(0.5), y, 0, 255, 0));
            CHECK(is_rgb(&r, col(right) - 1, y, 0, 255, 0));
            CHECK(is_rgb(&r, col(right) + 1, y, 255, 0, 0)); /* A again, to x = 1 */
            CHECK(is_rgb(&r, col(1.2), y, 0, 255, 0));       /* only B */
            CHECK(is_rgb(&r, col(1.95), y, 0, 0, 0));         /* past B's corner */
        }
    }
    dump(im[0], "interpenetrating_zbuffer");
    dump(im[1], "interpenetrating_scanline");
    /* the methods agree except on the intersection lines' pixels, where
     * the split point is rounded: at most one pixel per row per line */
    if (getenv("M3_DUMP"))
        fprintf(stderr, "interpenetrating: zbuffer vs scanline %ld, vs bsp %ld pixels\n",
                count_diff(im[0], im[1]), count_diff(im[0], im[4]));
    CHECK(count_diff(im[0], im[1]) <= 2 * 80);
    CHECK_INT(count_diff(im[0], im[2]), 0);
    CHECK(count_diff(im[0], im[4]) <= 2 * 80);
    for (int k = 0; k < 5; k++)
        rs_image_free(&r.ctx, im[k]);
    /* the painter cannot order interpenetrating faces: it says so */
    CHECK_INT(render(&r, "painter", M3_SHADE_NONE), RS_OK);
    CHECK(r.sc->stats.unresolved > 0);
    rig_free(&r);
}

/* The same in perspective: pixels on both sides of the intersection line,
 * found by projecting its 3D points with the scene's own matrices. */
static void test_interpenetrating_perspective(void)
{
    Rig r;
    rig_init(&r, 160, 120);
    interpenetrating(&r);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(1, 2, 6), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r.ctx, r.sc, 50, 0.5, 50);
    M3Mat4 v, p;
    CHECK_INT(m3_scene_matrices(&r.ctx, r.sc, 160.0 / 120, &v, &p), RS_OK);
    M3Mat4 pv = m3_mul(&p, &v);
    RsImage *first = NULL;
    for (int k = 0; k < 2; k++) {
        CHECK_INT(render(&r, k ? "scanline" : "zbuffer", M3_SHADE_NONE), RS_OK);
        if (!first)
            first = rs_image_clone(&r.ctx, r.im);
        else /* the split points round, at most a pixel per row per line */
            CHECK(count_diff(first, r.im) <= 2 * 120);
        if (first && k && getenv("M3_DUMP"))
            fprintf(stderr, "interpenetrating, perspective: zbuffer vs scanline %ld pixels\n",
                    count_diff(first, r.im));
        dump(r.im, k ? "interpenetrating_persp_scanline" : "interpenetrating_persp_zbuffer");
        for (double y = -0.6; y <= 0.6; y += 0.3) {
            M3Vec3 q = m3_apply_point(&pv, m3_vec3(0.5 - (sqrt(2.0) - 1), y, 1));
            int sx = (int)floor((q.x + 1) * 80), sy = (int)floor((1 - q.y) * 60);
            CHECK(is_rgb(&r, sx - 2, sy, 255, 0, 0));
            CHECK(is_rgb(&r, sx + 2, sy, 0, 255, 0));
        }
    }
    rs_image_free(&r.ctx, first);
    rig_free(&r);
}

/* {====== Clipping ======} */

/* The camera sits inside a long box that runs from behind it to in front
 * of it, off to the right; a blue cube is wholly behind. Near-plane
 * clipping must keep everything behind the eye off the image: no blue, and
 * the box only where its front part projects (right of column ~42). */
static void test_near_clip(void)
{
    static const char *const m[] = {"zbuffer", "scanline", "painter", "bsp", "none"};
    Rig r;
    rig_init(&r, 64, 64);
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 0), m3_vec3(0, 0, -1), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r.ctx, r.sc, 90, 0.5, 50);
    add(&r, m3_box(&r.ctx, 1, 1, 6), m3_translate(1.5, 0, 0), rgb(255, 0, 0), M3_DRAW_OUTLINED);
    add(&r, m3_cube(&r.ctx, 1), m3_translate(0, 0, 5), rgb(0, 0, 255), M3_DRAW_OUTLINED);
    for (int k = 0; k < 5; k++) {
        CHECK_INT(render(&r, m[k], M3_SHADE_NONE), RS_OK);
        if (k == 0)
            dump(r.im, "near_clip");
        int blue = 0, left = 0, red = 0;
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) {
                const uint8_t *p = px(&r, x, y);
                blue += p[2] != 0;
                left += x < 41 && memcmp(p, BG, 4) != 0;
                red += p[0] == 255;
            }
        CHECK_INT(blue, 0);
        CHECK_INT(left, 0);
        CHECK(red > 200);
        CHECK(is_rgb(&r, 50, 32, 255, 0, 0));
        CHECK(r.sc->stats.faces_clipped >= 4);
        CHECK(r.sc->stats.faces_outside >= 5); /* the blue cube's faces */
    }
    rig_free(&r);
}

/* The viewport and the canvas clip rectangle bound every write. */
static void test_viewport_clip(void)
{
    Rig r;
    rig_init(&r, 80, 60);
    add(&r, m3_sphere(&r.ctx, 2, 16, 8), m3_identity(), rgb(250, 250, 250), M3_DRAW_FILLED);
    CHECK_INT(m3_scene_viewport(&r.ctx, r.sc, 10, 5, 40, 30), RS_OK);
    rs_canvas_clip(&r.cv, 0, 0, 79, 25);
    for (int k = 0; k < 3; k++) {
        CHECK_INT(render(&r, k == 0 ? "zbuffer" : k == 1 ? "scanline" : "painter", M3_SHADE_FLAT),
                  RS_OK);
        dump(r.im, "viewport");
        int outside = 0, inside = 0;
        for (int y = 0; y < 60; y++)
            for (int x = 0; x < 80; x++) {
                bool in = x >= 10 && x < 50 && y >= 5 && y <= 25;
                if (in)
                    inside += memcmp(px(&r, x, y), BG, 4) != 0;
                else
                    outside += memcmp(px(&r, x, y), BG, 4) != 0;
            }
        CHECK_INT(outside, 0);
        CHECK(inside > 120); /* a disc of radius ~8 with its bottom clipped */
    }
    /* the whole canvas again; aspect follows the viewport: a sphere stays round */
    m3_scene_viewport_reset(r.sc);
    rs_canvas_init(&r.cv, r.im, r.index, 80, &r.pal);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_NONE), RS_OK);
    int w = 0, h = 0;
    for (int x = 0; x < 80; x++)
        w += !is_rgb(&r, x, 30, 0, 0, 0);
    for (int y = 0; y < 60; y++)
        h += !is_rgb(&r, 40, y, 0, 0, 0);
    CHECK(abs(w - h) <= 1);
    rig_free(&r);
}

/* {====== Depth image ======} */

static void test_depth_image(void)
{
    Rig r;
    rig_init(&r, 40, 40);
    CHECK(m3_depth_image(&r.ctx, r.sc) == NULL);
    CHECK_STR(r.ctx.err, "depth: nothing has been rendered yet");
    m3_scene_camera(&r.ctx, r.sc, m3_vec3(0, 0, 10), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_orthographic(&r.ctx, r.sc, M3_VIEW_KEEP, 4, 0.1, 100);
    add(&r, m3_box(&r.ctx, 2, 2, 2), m3_identity(), rgb(255, 0, 0), M3_DRAW_FILLED);
    add(&r, m3_box(&r.ctx, 3, 1, 1), m3_translate(0, 0, -3), rgb(0, 255, 0), M3_DRAW_FILLED);
    for (int k = 0; k < 2; k++) {
        CHECK_INT(render(&r, k ? "scanline" : "zbuffer", M3_SHADE_NONE), RS_OK);
        RsImage *d = m3_depth_image(&r.ctx, r.sc);
        CHECK(d && d->w == 40 && d->h == 40);
        if (!d)
            continue;
        dump(d, "depth");
        CHECK(rs_px(d, 20, 20)[0] == 255 && rs_px(d, 20, 20)[3] == 255); /* nearest: white */
        CHECK(rs_px(d, 6, 20)[0] == 48);                                  /* farthest: 48 */
        CHECK(rs_px(d, 0, 0)[0] == 0);                                    /* empty: black */
        CHECK(rs_px(d, 20, 20)[1] == 255 && rs_px(d, 6, 20)[2] == 48);   /* gray */
        rs_image_free(&r.ctx, d);
    }
    rig_free(&r);
}

/* {====== Bad input ======} */

static void test_bad_input(void)
{
    Rig r;
    rig_init(&r, 32, 32);
    /* zero-area faces draw nothing and do not disturb the rest */
    M3Vec3 v[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
    int idx[6] = {0, 1, 2, 0, 1, 3}, cnt[2] = {3, 3};
    M3Mesh *m = m3_mesh_new(&r.ctx, v, 4, idx, cnt, 2, 0);
    add(&r, m, m3_identity(), rgb(255, 255, 255), M3_DRAW_FILLED);
    static const char *const all[] = {"zbuffer", "scanline", "painter", "bsp", "none",
                                      "backface+zbuffer"};
    long lit[6];
    for (int k = 0; k < 6; k++) {
        CHECK_INT(render(&r, all[k], M3_SHADE_NONE), RS_OK);
        lit[k] = count_covered(r.im);
    }
    CHECK(lit[0] > 0 && lit[0] == lit[1] && lit[0] == lit[2] && lit[0] == lit[3] && lit[0] == lit[4]);
    /* non-finite transforms are refused when added */
    M3Mesh *c = m3_cube(&r.ctx, 1);
    M3Style st;
    m3_style_default(&st);
    M3Mat4 bad = m3_translate(NAN, 0, 0);
    CHECK_INT(m3_scene_add(&r.ctx, r.sc, c, &bad, &st), RS_ERR);
    CHECK_STR(r.ctx.err, "solid: its transform is not finite");
    /* ... and coordinates that overflow to infinity on the way are caught */
    M3Mat4 big = m3_scale(1e308, 1e308, 1e308); /* finite, but not once projected */
    CHECK_INT(m3_scene_add(&r.ctx, r.sc, c, &big, &st), RS_OK);
    m3_scene_perspective(&r.ctx, r.sc, 10, 0.1, 100);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_NONE), RS_ERR);
    CHECK_STR(r.ctx.err, "render: solid 2 has coordinates that are not finite after its transform");
    /* the scene's face limit */
    m3_scene_clear(&r.ctx, r.sc);
    r.sc->max_faces = 10;
    M3Mat4 id = m3_identity();
    CHECK_INT(m3_scene_add(&r.ctx, r.sc, c, &id, &st), RS_OK);
    CHECK_INT(m3_scene_add(&r.ctx, r.sc, c, &id, &st), RS_ERR);
    CHECK_STR(r.ctx.err, "scene: more than 10 faces");
    m3_mesh_free(&r.ctx, c);
    /* a bad method number */
    M3RenderOpts o = {(M3Hsr)42, false, M3_SHADE_FLAT};
    CHECK_INT(m3_render(&r.ctx, r.sc, &r.cv, &o), RS_ERR);
    CHECK_STR(r.ctx.err, "render: unknown hidden-surface method");
    /* an empty scene renders nothing, successfully */
    m3_scene_clear(&r.ctx, r.sc);
    CHECK_INT(render(&r, "scanline", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(count_covered(r.im), 0);
    rig_free(&r);
}

/* A big mesh: a correct render within the limits, or a clear refusal. */
static void test_big_mesh(void)
{
    Rig r;
    rig_init(&r, 64, 48);
    M3Mesh *s = m3_sphere(&r.ctx, 2, 1000, 250); /* 250000 faces */
    CHECK(s != NULL);
    add(&r, s, m3_identity(), rgb(200, 200, 200), M3_DRAW_FILLED);
    CHECK_INT(render(&r, "zbuffer", M3_SHADE_FLAT), RS_OK);
    CHECK_INT(r.sc->stats.faces_in, 250000);
    RsImage *z = rs_image_clone(&r.ctx, r.im);
    CHECK_INT(render(&r, "backface+scanline", M3_SHADE_FLAT), RS_OK);
    CHECK(count_diff(z, r.im) <= 4);
    rs_image_free(&r.ctx, z);
    CHECK(m3_sphere(&r.ctx, 1, 5000, 2000) == NULL);
    CHECK_STR(r.ctx.err, "sphere: 10000000 faces exceeds the limit of 4000000");
    rig_free(&r);
}

/* {====== Failure paths: memory, stop ======} */

static void test_oom(void)
{
    static const char *const m[] = {"zbuffer", "scanline", "painter", "bsp", "none"};
    for (int k = 0; k < 5; k++) {
        int ok = 0;
        for (int n = 0; n < 80 && !ok; n++) {
            Rig r;
            rig_init(&r, 48, 32);
            solids_scene(&r, M3_DRAW_OUTLINED);
            r.ctx.alloc = failing_alloc;
            alloc_budget = n;
            int rc = render(&r, m[k], M3_SHADE_FLAT);
            if (rc == RS_OK)
                ok = 1;
            else
                CHECK_STR(r.ctx.err, "out of memory");
            alloc_budget = 1 << 30;
            rig_free(&r);
        }
        CHECK(ok);
    }
}

static int stop_after;
static int stop_tick(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return --stop_after < 0;
}

static uint64_t work_seen;
static int count_tick(void *ud, uint64_t work)
{
    (void)ud;
    work_seen += work;
    return 0;
}

static void test_stop(void)
{
    /* the hook hears of the real work (tests, pixels), not just faces */
    static const char *const all[] = {"zbuffer", "scanline", "painter", "bsp"};
    for (int k = 0; k < 4; k++) {
        Rig r;
        rig_init(&r, 160, 120);
        add(&r, m3_sphere(&r.ctx, 2, 60, 30), m3_identity(), rgb(200, 200, 200), M3_DRAW_FILLED);
        r.ctx.tick = count_tick;
        work_seen = 0;
        CHECK_INT(render(&r, all[k], M3_SHADE_FLAT), RS_OK);
        const M3Stats *st = &r.sc->stats;
        long long w = st->faces_in + st->polygons + st->pixels_written + st->depth_tests +
                      st->spans + st->lines + st->sort_tests + st->splits;
        CHECK((long long)work_seen + 65536 >= w && (long long)work_seen <= w);
        rig_free(&r);
    }
    static const char *const m[] = {"zbuffer", "scanline", "painter", "bsp", "none"};
    for (int k = 0; k < 5; k++) {
        Rig r;
        rig_init(&r, 64, 48);
        add(&r, m3_sphere(&r.ctx, 2, 400, 200), m3_identity(), rgb(200, 200, 200),
            M3_DRAW_FILLED);
        r.ctx.tick = stop_tick;
        stop_after = 0;
        CHECK_INT(render(&r, m[k], M3_SHADE_FLAT), RS_STOP);
        CHECK_STR(r.ctx.err, "stopped");
        rig_free(&r);
    }
}

/* {====== The six lab scenes ======} */

static const char *house_path(char *buf, size_t n)
{
    const char *dir = getenv("GFX_TESTS");
    snprintf(buf, n, "%s/../examples/models/house.obj", dir ? dir : "../../tests");
    return buf;
}

/* Lab 4: cube, cone and cylinder with 3D transforms (the labs 4-9 sketch of docs/design.md). */
static void lab_solids(Rig *r)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(4, 3, 6), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r->ctx, r->sc, 45, 0.1, 100);
    add(r, m3_cube(&r->ctx, 2), m3_rotate_y(30), rgb(255, 0, 0), M3_DRAW_FILLED);
    add(r, m3_cone(&r->ctx, 1, 2, 32), m3_translate(3, 0, 0), rgb(0, 200, 0), M3_DRAW_FILLED);
    add(r, m3_cylinder(&r->ctx, 1, 2, 32), m3_translate(-3, 0, 0), rgb(40, 60, 255),
        M3_DRAW_FILLED);
    CHECK_INT(render(r, "zbuffer", M3_SHADE_FLAT), RS_OK);
}

/* Lab 5: composite transforms — rotation about an axis through a point,
 * scaling about a point, reflection, shear — outlined. */
static void lab_transforms(Rig *r)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(2.5, 3.5, 6.5), m3_vec3(0, 0.3, -0.5),
                    m3_vec3(0, 1, 0));
    m3_scene_perspective(&r->ctx, r->sc, 50, 0.1, 100);
    M3Mat4 rot, m;
    M3Mesh *cube = m3_cube(&r->ctx, 1);
    add(r, m3_mesh_ref(cube), m3_identity(), rgb(180, 180, 180), M3_DRAW_WIREFRAME);
    r->sc->solids[0].edge = rgb(255, 255, 255);
    CHECK_INT(m3_rotate_axis(&r->ctx, &rot, 45, m3_vec3(0, 0, 1), m3_vec3(0.5, 0.5, 0)), RS_OK);
    add(r, m3_mesh_ref(cube), rot, rgb(255, 200, 0), M3_DRAW_OUTLINED);
    M3Mat4 t = m3_translate(-2.5, 0, 0);
    M3Mat4 s = m3_scale_about(1.5, 2, 1.5, m3_vec3(-2.5, -0.5, 0));
    m = m3_mul(&s, &t);
    add(r, m3_mesh_ref(cube), m, rgb(0, 200, 255), M3_DRAW_OUTLINED);
    M3Mat4 tp = m3_translate(2.5, 0.8, 0), rf = m3_reflect(M3_PLANE_ZX);
    add(r, m3_pyramid(&r->ctx, 4, 0.8, 1.2), tp, rgb(255, 80, 80), M3_DRAW_OUTLINED);
    m = m3_mul(&rf, &tp);
    add(r, m3_pyramid(&r->ctx, 4, 0.8, 1.2), m, rgb(255, 160, 160), M3_DRAW_OUTLINED);
    M3Mat4 sh = m3_shear(M3_SHEAR_XY, 0.6), tz = m3_translate(0, 0, -2.5);
    m = m3_mul(&tz, &sh);
    add(r, m3_prism(&r->ctx, 6, 0.7, 1.5), m, rgb(120, 255, 120), M3_DRAW_OUTLINED);
    m3_mesh_free(&r->ctx, cube);
    CHECK_INT(render(r, "zbuffer", M3_SHADE_FLAT), RS_OK);
}

/* Lab 6: projections of the house — front, top, side, isometric, cavalier,
 * cabinet — in six viewports. */
static void lab_projections(Rig *r)
{
    char path[1024];
    M3Mesh *house = m3_obj_load(&r->ctx, house_path(path, sizeof path), NULL);
    CHECK(house != NULL);
    add(r, house, m3_rotate_y(0), rgb(230, 200, 150), M3_DRAW_OUTLINED);
    rig_clear(r);
    M3RenderOpts o = {M3_HSR_ZBUFFER, false, M3_SHADE_FLAT};
    for (int k = 0; k < 6; k++) {
        m3_scene_camera(&r->ctx, r->sc, m3_vec3(0, 0, 8), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
        if (k < 4)
            CHECK_INT(m3_scene_orthographic(&r->ctx, r->sc, (M3View)(M3_VIEW_FRONT + k), 4.5,
                                            -20, 20), RS_OK);
        else
            CHECK_INT(m3_scene_oblique(&r->ctx, r->sc, k == 4 ? 1 : 0.5, k == 4 ? 45 : 30, 4.5,
                                       -20, 20), RS_OK);
        CHECK_INT(m3_scene_viewport(&r->ctx, r->sc, (k % 3) * 106 + 1, (k / 3) * 120, 104, 118),
                  RS_OK);
        CHECK_INT(m3_render(&r->ctx, r->sc, &r->cv, &o), RS_OK);
    }
}

/* Lab 7: back-face detection — wireframes with their hidden lines removed
 * by culling alone (each solid is convex). */
static void lab_backface(Rig *r)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(2, 3, 7), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r->ctx, r->sc, 45, 0.1, 100);
    add(r, m3_sphere(&r->ctx, 1.3, 16, 10), m3_translate(-1.7, 0, 0), rgb(0, 0, 0),
        M3_DRAW_WIREFRAME);
    r->sc->solids[0].edge = rgb(120, 255, 120);
    add(r, m3_cylinder(&r->ctx, 1, 2.4, 12), m3_translate(1.7, 0, 0), rgb(0, 0, 0),
        M3_DRAW_WIREFRAME);
    r->sc->solids[1].edge = rgb(255, 220, 80);
    CHECK_INT(render(r, "backface", M3_SHADE_FLAT), RS_OK);
}

/* Labs 8 and 9 share a scene: interpenetrating solids and a floor. */
static void hsr_scene(Rig *r)
{
    m3_scene_camera(&r->ctx, r->sc, m3_vec3(3, 4, 7), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(&r->ctx, r->sc, 45, 0.1, 100);
    add(r, m3_grid(&r->ctx, 8, 8, 8, 8), m3_translate(0, -1, 0), rgb(110, 110, 120),
        M3_DRAW_OUTLINED);
    r->sc->solids[0].edge = rgb(60, 60, 60);
    add(r, m3_cube(&r->ctx, 2), m3_identity(), rgb(230, 60, 50), M3_DRAW_FILLED);
    M3Mat4 ry = m3_rotate_y(45), t = m3_translate(0.9, 0.3, 0.4);
    add(r, m3_cube(&r->ctx, 1.6), m3_mul(&t, &ry), rgb(60, 200, 80), M3_DRAW_FILLED);
    M3Mat4 rx = m3_rotate_x(90), tc = m3_translate(-1.6, 0.2, 0.6);
    add(r, m3_cylinder(&r->ctx, 0.35, 3.2, 24), m3_mul(&tc, &rx), rgb(70, 110, 255),
        M3_DRAW_FILLED);
    add(r, m3_torus(&r->ctx, 0.9, 0.25, 32, 12), m3_translate(-1.6, 0.2, 0.6), rgb(250, 200, 60),
        M3_DRAW_FILLED);
}

static void lab_zbuffer(Rig *r)
{
    hsr_scene(r);
    CHECK_INT(render(r, "zbuffer", M3_SHADE_FLAT), RS_OK);
}

static void lab_scanline(Rig *r)
{
    hsr_scene(r);
    CHECK_INT(render(r, "backface+scanline", M3_SHADE_FLAT), RS_OK);
}

typedef struct Lab {
    const char *name;
    void (*build)(Rig *r);
    uint64_t hash; /* FNV-1a of the image, fixed after looking at it */
} Lab;

static void test_labs(void)
{
    static const Lab labs[] = {
        {"lab4_solids", lab_solids, 0x5fa83def8fd1b039},
        {"lab5_transforms", lab_transforms, 0x539bc938f63089a3},
        {"lab6_projections", lab_projections, 0x5d840b52e36a57d2},
        {"lab7_backface", lab_backface, 0x5f2a56e42d3c4c71},
        {"lab8_zbuffer", lab_zbuffer, 0x913d04e9762b1d13},
        {"lab9_scanline", lab_scanline, 0x913d04e9762b1d13},
    };
    RsImage *z = NULL;
    for (size_t k = 0; k < sizeof labs / sizeof *labs; k++) {
        Rig r;
        rig_init(&r, 320, 240);
        static const uint8_t navy[4] = {24, 28, 48, 255};
        memcpy(r.bg, navy, 4);
        labs[k].build(&r);
        dump(r.im, labs[k].name);
        uint64_t h = test_image_hash(r.im);
        if (h != labs[k].hash)
            fprintf(stderr, "%s: hash 0x%016" PRIx64 "\n", labs[k].name, h);
        CHECK(h == labs[k].hash);
        if (k == 4) {
            RsImage *d = m3_depth_image(&r.ctx, r.sc);
            dump(d, "lab8_depth");
            rs_image_free(&r.ctx, d);
            z = rs_image_clone(&r.ctx, r.im);
        }
        if (k == 5 && z) /* lab 9 draws lab 8's scene: the methods agree exactly */
            CHECK_INT(count_diff(z, r.im), 0);
        rig_free(&r);
    }
    if (z) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        rs_image_free(&ctx, z);
    }
}

int main(void)
{
    test_exact_square();
    test_wireframe();
    test_backface();
    test_methods_agree();
    test_outlines_agree();
    test_concave();
    test_interpenetrating();
    test_interpenetrating_perspective();
    test_near_clip();
    test_viewport_clip();
    test_depth_image();
    test_bad_input();
    test_big_mesh();
    test_oom();
    test_stop();
    test_labs();
    return check_done("rt_m3_render");
}
