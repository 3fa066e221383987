/* Unit tests of runtime/m3 meshes: generator counts, closedness, outward
 * winding, placement, argument errors, mesh from lists, the OBJ reader and
 * out-of-memory paths. */
#include "check.h"
#include "render3d/m3.h"

#include <stdlib.h>

/* Closed (every edge shared by exactly two faces) with consistent winding. */
static void check_closed(RsCtx *ctx, const M3Mesh *m, long want_open, int line)
{
    long open = -1, bad = -1;
    check_count++;
    if (m3_mesh_check_closed(ctx, m, &open, &bad) != RS_OK || open != want_open || bad != 0) {
        check_failures++;
        fprintf(stderr, "%s:%d: open edges %ld (want %ld), inconsistent %ld\n", __FILE__, line,
                open, want_open, bad);
    }
}

static M3Vec3 face_centroid(const M3Mesh *m, int f)
{
    M3Vec3 c = {0, 0, 0};
    int n = m->fstart[f + 1] - m->fstart[f];
    for (int i = 0; i < n; i++)
        c = m3_add(c, m->v[m->fidx[m->fstart[f] + i]]);
    return m3_mulv(c, 1.0 / n);
}

/* Every face normal points away from the origin (convex solids). */
static int outward_faces(const M3Mesh *m)
{
    int ok = 0;
    for (int f = 0; f < m->nfaces; f++)
        ok += m3_dot(m->fn[f], face_centroid(m, f)) > 0;
    return ok;
}

/* Extent of the vertices along each axis. */
static void bounds(const M3Mesh *m, M3Vec3 *lo, M3Vec3 *hi)
{
    *lo = *hi = m->v[0];
    for (int i = 1; i < m->nverts; i++) {
        lo->x = fmin(lo->x, m->v[i].x);
        lo->y = fmin(lo->y, m->v[i].y);
        lo->z = fmin(lo->z, m->v[i].z);
        hi->x = fmax(hi->x, m->v[i].x);
        hi->y = fmax(hi->y, m->v[i].y);
        hi->z = fmax(hi->z, m->v[i].z);
    }
}

/* Counts, closedness and outward normals of a convex generated solid. */
static void check_convex(RsCtx *ctx, M3Mesh *m, int nv, int nf, int line)
{
    check_count++;
    if (!m || m->nverts != nv || m->nfaces != nf) {
        check_failures++;
        fprintf(stderr, "%s:%d: mesh %p has %d vertices, %d faces; expected %d, %d (%s)\n",
                __FILE__, line, (void *)m, m ? m->nverts : -1, m ? m->nfaces : -1, nv, nf,
                ctx->err);
        return;
    }
    check_closed(ctx, m, 0, line);
    check_count++;
    if (outward_faces(m) != nf) {
        check_failures++;
        fprintf(stderr, "%s:%d: %d of %d faces point outward\n", __FILE__, line, outward_faces(m), nf);
    }
    m3_mesh_free(ctx, m);
}
#define CHECK_CONVEX(m, nv, nf) check_convex(ctx, (m), (nv), (nf), __LINE__)

static void test_generators(RsCtx *ctx)
{
    CHECK_CONVEX(m3_box(ctx, 2, 4, 6), 8, 6);
    CHECK_CONVEX(m3_cube(ctx, 1), 8, 6);
    CHECK_CONVEX(m3_cone(ctx, 1, 2, 8), 9, 9);
    CHECK_CONVEX(m3_frustum(ctx, 1, 0.5, 2, 8), 16, 10);
    CHECK_CONVEX(m3_frustum(ctx, 1, 0, 2, 5), 6, 6);  /* a cone */
    CHECK_CONVEX(m3_frustum(ctx, 0, 1, 2, 5), 6, 6);  /* an upside-down cone */
    CHECK_CONVEX(m3_cylinder(ctx, 1, 2, 12), 24, 14);
    CHECK_CONVEX(m3_cylinder(ctx, 1, 2, 3), 6, 5);
    CHECK_CONVEX(m3_sphere(ctx, 1, 8, 4), 26, 32);
    CHECK_CONVEX(m3_sphere(ctx, 1, 3, 2), 5, 6);
    CHECK_CONVEX(m3_pyramid(ctx, 4, 1, 1), 5, 5);
    CHECK_CONVEX(m3_prism(ctx, 6, 1, 1), 12, 8);
    /* the torus: closed, normals away from the tube's centre line */
    M3Mesh *t = m3_torus(ctx, 2, 0.5, 8, 6);
    CHECK(t && t->nverts == 48 && t->nfaces == 48);
    check_closed(ctx, t, 0, __LINE__);
    int out = 0;
    for (int f = 0; t && f < t->nfaces; f++) {
        M3Vec3 c = face_centroid(t, f), ring = m3_mulv(m3_normalize(m3_vec3(c.x, 0, c.z)), 2);
        out += m3_dot(t->fn[f], m3_sub(c, ring)) > 0;
    }
    CHECK_INT(out, 48);
    m3_mesh_free(ctx, t);
    /* the grid is open: its border edges belong to one face */
    M3Mesh *g = m3_grid(ctx, 2, 3, 4, 5);
    CHECK(g && g->nverts == 30 && g->nfaces == 20);
    check_closed(ctx, g, 18, __LINE__);
    for (int f = 0; g && f < g->nfaces; f++)
        CHECK(g->fn[f].x == 0 && g->fn[f].y == 1 && g->fn[f].z == 0);
    m3_mesh_free(ctx, g);
    M3Mesh *p = m3_plane(ctx, 2, 2);
    CHECK(p && p->nfaces == 1 && p->nverts == 4);
    check_closed(ctx, p, 4, __LINE__);
    m3_mesh_free(ctx, p);
}

static void test_placement(RsCtx *ctx)
{
    M3Vec3 lo, hi;
    M3Mesh *b = m3_box(ctx, 2, 4, 6);
    bounds(b, &lo, &hi);
    CHECK(lo.x == -1 && hi.x == 1 && lo.y == -2 && hi.y == 2 && lo.z == -3 && hi.z == 3);
    /* the +z face is face 4, its normal exactly +z */
    CHECK(b->fn[4].x == 0 && b->fn[4].y == 0 && b->fn[4].z == 1);
    m3_mesh_free(ctx, b);
    /* cylinders and cones stand on the y axis, centred */
    M3Mesh *c = m3_cylinder(ctx, 1.5, 3, 16);
    bounds(c, &lo, &hi);
    CHECK(lo.y == -1.5 && hi.y == 1.5);
    CHECK_NEAR(hi.x, 1.5 * m3_cos_deg(11.25), 1e-15);
    m3_mesh_free(ctx, c);
    M3Mesh *k = m3_cone(ctx, 1, 2, 8);
    CHECK(k->v[8].x == 0 && k->v[8].y == 1 && k->v[8].z == 0); /* apex */
    m3_mesh_free(ctx, k);
    /* a 4-sided pyramid of circumradius sqrt 2 has a 2 x 2 axis-aligned base */
    M3Mesh *py = m3_pyramid(ctx, 4, sqrt(2.0), 2);
    for (int i = 0; i < 4; i++) {
        CHECK_NEAR(fabs(py->v[i].x), 1, 1e-15);
        CHECK_NEAR(fabs(py->v[i].z), 1, 1e-15);
        CHECK(py->v[i].y == -1);
    }
    m3_mesh_free(ctx, py);
    M3Mesh *s = m3_sphere(ctx, 2, 16, 8);
    bounds(s, &lo, &hi);
    CHECK(hi.y == 2 && lo.y == -2);
    for (int i = 0; i < s->nverts; i++)
        CHECK_NEAR(m3_length(s->v[i]), 2, 1e-14);
    m3_mesh_free(ctx, s);
    M3Mesh *to = m3_torus(ctx, 2, 0.5, 12, 8);
    bounds(to, &lo, &hi);
    CHECK(hi.y == 0.5 && lo.y == -0.5 && hi.z == 2.5);
    m3_mesh_free(ctx, to);
}

static void test_generator_errors(RsCtx *ctx)
{
    CHECK(m3_cone(ctx, 1, 2, 0) == NULL);
    CHECK_STR(ctx->err, "cone: segments must be between 3 and 65536 (got 0)");
    CHECK(m3_cylinder(ctx, 1, 2, 2) == NULL);
    CHECK_STR(ctx->err, "cylinder: segments must be between 3 and 65536 (got 2)");
    CHECK(m3_sphere(ctx, 1, 8, 1) == NULL);
    CHECK_STR(ctx->err, "sphere: rings must be between 2 and 65536 (got 1)");
    CHECK(m3_sphere(ctx, 1, 5000, 2000) == NULL);
    CHECK_STR(ctx->err, "sphere: 10000000 faces exceeds the limit of 4000000");
    CHECK(m3_box(ctx, -1, 1, 1) == NULL);
    CHECK_STR(ctx->err, "box: width must be positive and finite");
    CHECK(m3_cube(ctx, 0) == NULL);
    CHECK_STR(ctx->err, "cube: size must be positive and finite");
    CHECK(m3_cylinder(ctx, NAN, 1, 8) == NULL);
    CHECK_STR(ctx->err, "cylinder: radius must be positive and finite");
    CHECK(m3_cone(ctx, 1, INFINITY, 8) == NULL);
    CHECK_STR(ctx->err, "cone: height must be positive and finite");
    CHECK(m3_frustum(ctx, 0, 0, 1, 8) == NULL);
    CHECK_STR(ctx->err, "frustum: radii must be finite, >= 0 and not both 0");
    CHECK(m3_torus(ctx, 1, 0.3, 2, 8) == NULL);
    CHECK_STR(ctx->err, "torus: segments must be between 3 and 65536 (got 2)");
    CHECK(m3_pyramid(ctx, 70000, 1, 1) == NULL);
    CHECK_STR(ctx->err, "pyramid: sides must be between 3 and 65536 (got 70000)");
    CHECK(m3_grid(ctx, 1, 1, 0, 1) == NULL);
    CHECK_STR(ctx->err, "grid: nx must be between 1 and 65536 (got 0)");
    CHECK(m3_plane(ctx, 1, -1) == NULL);
    CHECK_STR(ctx->err, "plane: depth must be positive and finite");
}

static void test_mesh_lists(RsCtx *ctx)
{
    /* a tetrahedron, counter-clockwise from outside */
    M3Vec3 v[4] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    int idx[12] = {0, 1, 3, 0, 2, 1, 0, 3, 2, 1, 2, 3}, cnt[4] = {3, 3, 3, 3};
    M3Mesh *m = m3_mesh_new(ctx, v, 4, idx, cnt, 4, 0);
    CHECK(m != NULL);
    check_closed(ctx, m, 0, __LINE__);
    CHECK_INT(outward_faces(m), 4);
    M3Mesh *c = m3_mesh_clone(ctx, m);
    CHECK(c && c != m && c->nfaces == 4 && memcmp(c->fidx, m->fidx, sizeof idx) == 0);
    m3_mesh_free(ctx, c);
    CHECK(m3_mesh_ref(m) == m && m->refs == 2);
    m3_mesh_free(ctx, m);
    CHECK_INT(m->refs, 1);
    m3_mesh_free(ctx, m);
    /* a zero-area face is accepted (it draws nothing) and has a zero normal */
    int deg[3] = {0, 1, 0}, three[1] = {3};
    m = m3_mesh_new(ctx, v, 4, deg, three, 1, 0);
    CHECK(m && m->fn[0].x == 0 && m->fn[0].y == 0 && m->fn[0].z == 0);
    m3_mesh_free(ctx, m);
    /* errors */
    int bad[3] = {0, 1, 9};
    CHECK(m3_mesh_new(ctx, v, 4, bad, three, 1, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: face 0 index 9 out of range (4 vertices)");
    int two[2] = {3, 2};
    CHECK(m3_mesh_new(ctx, v, 4, idx, two, 2, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: face 1 has 2 vertices (at least 3 needed)");
    M3Vec3 nan[4] = {{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}, {0, 0, 1}};
    CHECK(m3_mesh_new(ctx, nan, 4, idx, cnt, 4, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: vertex 2 is not finite");
    M3Vec3 inf[1] = {{INFINITY, 0, 0}};
    CHECK(m3_mesh_new(ctx, inf, 1, deg, three, 1, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: vertex 0 is not finite");
    CHECK(m3_mesh_new(ctx, v, 4, idx, cnt, 10000000, 0) == NULL); /* checked before reading */
    CHECK_STR(ctx->err, "mesh: 10000000 faces exceeds the limit of 4000000");
    CHECK(m3_mesh_new(ctx, v, 4, idx, cnt, 4, 3) == NULL);
    CHECK_STR(ctx->err, "mesh: 4 faces exceeds the limit of 3");
    CHECK(m3_mesh_new(ctx, v, 0, idx, cnt, 4, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: no vertices");
    CHECK(m3_mesh_new(ctx, v, 4, idx, cnt, 0, 0) == NULL);
    CHECK_STR(ctx->err, "mesh: no faces");
}

static M3Mesh *obj(RsCtx *ctx, const char *text, bool tri)
{
    M3ObjOpts o = {tri, 0, 0};
    return m3_obj_parse(ctx, text, strlen(text), &o);
}

#define CHECK_OBJ_ERR(text, msg)                                                          \
    do {                                                                                  \
        M3Mesh *m_ = obj(ctx, (text), false);                                             \
        CHECK(m_ == NULL);                                                                \
        CHECK_STR(ctx->err, (msg));                                                       \
        m3_mesh_free(ctx, m_);                                                            \
    } while (0)

static void test_obj(RsCtx *ctx)
{
    /* an octahedron with every corner form, CRLF lines, a comment and junk
     * statements that carry no geometry */
    const char *oct = "# octahedron\r\no oct\r\nmtllib x.mtl\nv 1 0 0\nv -1 0 0\nv 0 1 0\n"
                      "v 0 -1 0\nv 0 0 1\nv 0 0 -1 1.0\nvt 0 0\nvn 0 0 1\nusemtl m\ns off\n"
                      "f 1 3 5\nf 3/1 2/1 5/1\nf 2//1 4//1 5//1\nf 4/1/1 1/1/1 5/1/1\n"
                      "f -6 -1 -4\nf 3 6 2\nf 2 6 4\nf 4 6 1\n";
    M3Mesh *m = obj(ctx, oct, false);
    CHECK(m != NULL);
    if (m) {
        CHECK_INT(m->nverts, 6);
        CHECK_INT(m->nfaces, 8);
        check_closed(ctx, m, 0, __LINE__);
        CHECK_INT(outward_faces(m), 8);
        CHECK(m->cn != NULL);
        CHECK(m->cn && m->cn[6].z == 1);       /* face 2 named normal 1 */
        CHECK(m->cn && m->cn[0].x == m->vn[0].x); /* face 0 named none: computed */
        CHECK(m->fidx[12] == 0 && m->fidx[13] == 5 && m->fidx[14] == 2); /* -6 -1 -4 */
    }
    m3_mesh_free(ctx, m);
    /* polygons kept or fan-triangulated */
    const char *quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3 5 4\n";
    m = obj(ctx, quad, false);
    CHECK(m && m->nfaces == 1 && m->fstart[1] == 5 && m->cn == NULL);
    m3_mesh_free(ctx, m);
    m = obj(ctx, quad, true);
    CHECK(m && m->nfaces == 3);
    if (m) {
        static const int want[9] = {0, 1, 2, 0, 2, 4, 0, 4, 3};
        CHECK(memcmp(m->fidx, want, sizeof want) == 0);
        CHECK(m->fn[0].z == 1 && m->fn[2].z == 1);
    }
    m3_mesh_free(ctx, m);
    M3ObjOpts lim = {true, 2, 0};
    CHECK(m3_obj_parse(ctx, quad, strlen(quad), &lim) == NULL);
    CHECK_STR(ctx->err, "malformed OBJ: line 6: more than 2 faces");
    M3ObjOpts vlim = {false, 0, 3};
    CHECK(m3_obj_parse(ctx, quad, strlen(quad), &vlim) == NULL);
    CHECK_STR(ctx->err, "malformed OBJ: line 4: more than 3 vertices");
}

static void test_obj_errors(RsCtx *ctx)
{
    /* the face comes before most of its vertices: checked against all 31 */
    char text[1024] = "";
    for (int i = 0; i < 11; i++)
        strcat(text, "v 0 0 0\n");
    strcat(text, "f 1 2 40\n");
    for (int i = 0; i < 20; i++)
        strcat(text, "v 1 1 1\n");
    CHECK_OBJ_ERR(text, "malformed OBJ: line 12: face index 40 out of range (31 vertices)");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 40 # far\n",
                  "malformed OBJ: line 4: face index 40 out of range (3 vertices)");
    CHECK_OBJ_ERR("v 1 2\n", "malformed OBJ: line 1: expected 3 coordinates after 'v'");
    CHECK_OBJ_ERR("\n\nv 1 x 3\n", "malformed OBJ: line 3: bad number 'x'");
    CHECK_OBJ_ERR("v nan 0 0\n", "malformed OBJ: line 1: vertex coordinate is not finite");
    CHECK_OBJ_ERR("v 1e999 0 0\n", "malformed OBJ: line 1: vertex coordinate is not finite");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n",
                  "malformed OBJ: line 4: face has 2 vertices (at least 3 needed)");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                  "malformed OBJ: line 4: face index 0 is invalid (indices start at 1)");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n",
                  "malformed OBJ: line 4: bad face corner '1/2/3/4'");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n", "malformed OBJ: line 4: bad face corner 'a'");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1x 2 3\n",
                  "malformed OBJ: line 4: bad face corner '1x'");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//9 2//1 3//1\n",
                  "malformed OBJ: line 5: normal index 9 out of range (1 normals)");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n",
                  "malformed OBJ: line 4: face index -4 out of range (3 vertices)");
    CHECK_OBJ_ERR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n",
                  "malformed OBJ: line 4: bad face corner '99999999999999999999'");
    CHECK_OBJ_ERR("vn 0 0\n", "malformed OBJ: line 1: expected 3 numbers after 'vn'");
    CHECK_OBJ_ERR("# nothing\n\n", "malformed OBJ: no faces");
    CHECK_OBJ_ERR("", "malformed OBJ: no faces");
    static const char nul[] = "v 0 0 0\nv 1\0 0 0\n";
    M3Mesh *m = m3_obj_parse(ctx, nul, sizeof nul - 1, NULL);
    CHECK(m == NULL);
    CHECK_STR(ctx->err, "malformed OBJ: line 2: NUL byte in text");
    CHECK(m3_obj_load(ctx, "no-such-file.obj", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot read 'no-such-file.obj': No such file or directory");
}

/* The hand-written example model. */
static void test_house(RsCtx *ctx)
{
    const char *dir = getenv("GFX_TESTS");
    char path[1024];
    snprintf(path, sizeof path, "%s/../examples/models/house.obj", dir ? dir : "../../tests");
    M3Mesh *m = m3_obj_load(ctx, path, NULL);
    CHECK(m != NULL);
    if (!m) {
        fprintf(stderr, "%s\n", ctx->err);
        return;
    }
    CHECK_INT(m->nverts, 10);
    CHECK_INT(m->nfaces, 7);
    check_closed(ctx, m, 0, __LINE__);
    CHECK_INT(outward_faces(m), 7);
    m3_mesh_free(ctx, m);
    M3ObjOpts tri = {true, 0, 0};
    m = m3_obj_load(ctx, path, &tri);
    CHECK(m && m->nfaces == 16);
    if (m)
        check_closed(ctx, m, 0, __LINE__);
    m3_mesh_free(ctx, m);
}


static void test_oom(void)
{
    const char *oct = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nvn 0 0 1\n"
                      "f 1//1 3//1 5//1\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\n"
                      "f 1 4 6\n";
    int ok = 0;
    for (int n = 0; n < 40; n++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        ctx.alloc = failing_alloc;
        alloc_budget = n;
        M3Mesh *a = m3_sphere(&ctx, 1, 8, 4);
        M3Mesh *b = m3_obj_parse(&ctx, oct, strlen(oct), NULL);
        M3Mesh *c = a ? m3_mesh_clone(&ctx, a) : NULL;
        if (!a || !b || !c)
            CHECK_STR(ctx.err, "out of memory");
        else
            ok++;
        m3_mesh_free(&ctx, a);
        m3_mesh_free(&ctx, b);
        m3_mesh_free(&ctx, c);
    }
    CHECK(ok > 0); /* the budget eventually suffices */
}

/* Work seen by the tick hook, which stops past stop_at. */
static uint64_t obj_work, obj_stop_at;
static int obj_tick(void *ud, uint64_t w)
{
    (void)ud;
    obj_work += w;
    return obj_work >= obj_stop_at;
}

/* Regression (an OBJ with millions of faces ran past the limits): the
 * reader counts its bytes and corners as work and stops when asked. */
static void test_obj_stop(void)
{
    size_t nf = 200000, n = 0;
    char *text = malloc(24 + nf * 8 + 1);
    n += (size_t)sprintf(text, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    for (size_t i = 0; i < nf; i++)
        n += (size_t)sprintf(text + n, "f 1 2 3\n");
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = obj_tick;
    obj_work = 0;
    obj_stop_at = (uint64_t)-1;
    M3Mesh *m = m3_obj_parse(&c, text, n, NULL);
    CHECK(m && m->nfaces == (int)nf);
    m3_mesh_free(&c, m);
    CHECK(obj_work + c.pending == n + 3 * nf); /* every byte, every corner */
    rs_ctx_init(&c);
    c.tick = obj_tick;
    obj_work = 0;
    obj_stop_at = n / 2;
    CHECK(m3_obj_parse(&c, text, n, NULL) == NULL);
    CHECK(c.stopped);
    CHECK_STR(c.err, "stopped");
    CHECK(obj_work < n); /* stopped while reading, not after */
    free(text);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_generators(&ctx);
    test_placement(&ctx);
    test_generator_errors(&ctx);
    test_mesh_lists(&ctx);
    test_obj(&ctx);
    test_obj_errors(&ctx);
    test_house(&ctx);
    test_oom();
    test_obj_stop();
    return check_done("rt_m3_mesh");
}
