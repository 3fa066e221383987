/* Unit tests of runtime/m3 math: degree trig, 4x4 transforms, inverse,
 * printing, view and projection matrices (expected values by hand). */
#include "check.h"
#include "render3d/m3.h"

#include <stdlib.h>

static void check_vec(M3Vec3 v, double x, double y, double z, double eps, int line)
{
    check_count++;
    if (!(fabs(v.x - x) <= eps && fabs(v.y - y) <= eps && fabs(v.z - z) <= eps)) {
        check_failures++;
        fprintf(stderr, "%s:%d: got (%.17g, %.17g, %.17g), expected (%g, %g, %g)\n", __FILE__,
                line, v.x, v.y, v.z, x, y, z);
    }
}
#define CHECK_VEC(v, x, y, z) check_vec((v), (x), (y), (z), 0.0, __LINE__)
#define CHECK_VEC_NEAR(v, x, y, z, e) check_vec((v), (x), (y), (z), (e), __LINE__)

static void test_trig(void)
{
    /* exact where the value is known: no 6.1e-17 for cos(90) */
    CHECK(m3_cos_deg(90) == 0.0);
    CHECK(m3_sin_deg(30) == 0.5);
    CHECK(m3_cos_deg(60) == 0.5);
    CHECK(m3_sin_deg(90) == 1.0);
    CHECK(m3_sin_deg(180) == 0.0);
    CHECK(m3_cos_deg(180) == -1.0);
    CHECK(m3_sin_deg(270) == -1.0);
    CHECK(m3_cos_deg(270) == 0.0);
    CHECK(m3_sin_deg(-90) == -1.0);
    CHECK(m3_cos_deg(-270) == 0.0);
    CHECK(m3_sin_deg(390) == 0.5);
    CHECK(m3_sin_deg(-330) == 0.5);
    CHECK(m3_cos_deg(720) == 1.0);
    CHECK(m3_sin_deg(45) == sqrt(0.5));
    CHECK(m3_cos_deg(135) == -sqrt(0.5));
    CHECK(m3_sin_deg(120) == sqrt(3.0) / 2);
    CHECK(m3_cos_deg(150) == -sqrt(3.0) / 2);
    CHECK(m3_sin_deg(210) == -0.5);
    CHECK_NEAR(m3_sin_deg(10), sin(10 * 3.14159265358979323846 / 180), 1e-16);
    CHECK_NEAR(m3_cos_deg(80), cos(80 * 3.14159265358979323846 / 180), 1e-16);
    CHECK(isnan(m3_sin_deg(NAN)) && isnan(m3_cos_deg(INFINITY)));
}

static void test_basic_transforms(void)
{
    M3Vec3 x = m3_vec3(1, 0, 0), y = m3_vec3(0, 1, 0), z = m3_vec3(0, 0, 1);
    M3Mat4 rz = m3_rotate_z(90), rx = m3_rotate_x(90), ry = m3_rotate_y(90);
    CHECK_VEC(m3_apply_point(&rz, x), 0, 1, 0); /* exactly */
    CHECK_VEC(m3_apply_point(&rz, y), -1, 0, 0);
    CHECK_VEC(m3_apply_point(&rx, y), 0, 0, 1);
    CHECK_VEC(m3_apply_point(&ry, z), 1, 0, 0);
    CHECK_VEC(m3_apply_point(&ry, x), 0, 0, -1);
    M3Mat4 r30 = m3_rotate_z(30);
    CHECK_VEC(m3_apply_point(&r30, x), sqrt(3.0) / 2, 0.5, 0);
    /* a * b applies b first */
    M3Mat4 t = m3_translate(1, 2, 3), s = m3_scale(2, 2, 2);
    M3Mat4 ts = m3_mul(&t, &s), st = m3_mul(&s, &t);
    CHECK_VEC(m3_apply_point(&ts, m3_vec3(1, 1, 1)), 3, 4, 5);
    CHECK_VEC(m3_apply_point(&st, m3_vec3(1, 1, 1)), 4, 6, 8);
    CHECK_VEC(m3_apply_dir(&ts, m3_vec3(1, 1, 1)), 2, 2, 2); /* no translation */
    M3Mat4 sa = m3_scale_about(2, 3, 4, m3_vec3(1, 1, 1));
    CHECK_VEC(m3_apply_point(&sa, m3_vec3(1, 1, 1)), 1, 1, 1);
    CHECK_VEC(m3_apply_point(&sa, m3_vec3(2, 2, 2)), 3, 4, 5);
    /* reflections and shears */
    M3Mat4 rf = m3_reflect(M3_PLANE_XY);
    CHECK_VEC(m3_apply_point(&rf, m3_vec3(1, 2, 3)), 1, 2, -3);
    rf = m3_reflect(M3_PLANE_YZ);
    CHECK_VEC(m3_apply_point(&rf, m3_vec3(1, 2, 3)), -1, 2, 3);
    rf = m3_reflect(M3_PLANE_ZX);
    CHECK_VEC(m3_apply_point(&rf, m3_vec3(1, 2, 3)), 1, -2, 3);
    CHECK(m3_det(&rf) == -1.0);
    M3Mat4 sh = m3_shear(M3_SHEAR_XY, 2);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(1, 1, 0)), 3, 1, 0);
    sh = m3_shear(M3_SHEAR_ZY, 0.5);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(0, 2, 1)), 0, 2, 2);
    sh = m3_shear(M3_SHEAR_YX, -1);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(3, 1, 0)), 3, -2, 0);
    sh = m3_shear(M3_SHEAR_XZ, 1);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(0, 0, 2)), 2, 0, 2);
    sh = m3_shear(M3_SHEAR_YZ, 3);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(0, 0, 1)), 0, 3, 1);
    sh = m3_shear(M3_SHEAR_ZX, 1);
    CHECK_VEC(m3_apply_point(&sh, m3_vec3(1, 0, 0)), 1, 0, 1);
    CHECK(m3_det(&sh) == 1.0);
    M3Mat4 sc = m3_scale(2, 3, 4);
    CHECK(m3_det(&sc) == 24.0);
    /* normals go through the inverse transpose */
    M3Mat4 sx = m3_scale(2, 1, 1);
    CHECK_VEC_NEAR(m3_apply_normal(&sx, m3_vec3(1, 1, 0)), 1 / sqrt(5.0), 2 / sqrt(5.0), 0, 1e-15);
    CHECK_VEC_NEAR(m3_apply_normal(&rf, m3_vec3(0, 1, 0)), 0, -1, 0, 0);
}

static void test_rotate_axis(RsCtx *ctx)
{
    M3Mat4 m;
    /* about the z axis through (1,0,0): (2,0,0) -> (1,1,0), exactly */
    CHECK_INT(m3_rotate_axis(ctx, &m, 90, m3_vec3(0, 0, 5), m3_vec3(1, 0, 0)), RS_OK);
    CHECK_VEC(m3_apply_point(&m, m3_vec3(2, 0, 0)), 1, 1, 0);
    CHECK_VEC(m3_apply_point(&m, m3_vec3(1, 0, 7)), 1, 0, 7); /* points on the axis stay */
    /* 120 degrees about (1,1,1) cycles the axes */
    CHECK_INT(m3_rotate_axis(ctx, &m, 120, m3_vec3(1, 1, 1), m3_vec3(0, 0, 0)), RS_OK);
    CHECK_VEC_NEAR(m3_apply_point(&m, m3_vec3(1, 0, 0)), 0, 1, 0, 1e-15);
    CHECK_VEC_NEAR(m3_apply_point(&m, m3_vec3(0, 1, 0)), 0, 0, 1, 1e-15);
    /* agrees with rotate_x */
    CHECK_INT(m3_rotate_axis(ctx, &m, 37, m3_vec3(1, 0, 0), m3_vec3(0, 0, 0)), RS_OK);
    M3Mat4 rx = m3_rotate_x(37);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            CHECK_NEAR(m.m[i][j], rx.m[i][j], 1e-15);
    CHECK_INT(m3_rotate_axis(ctx, &m, 30, m3_vec3(0, 0, 0), m3_vec3(0, 0, 0)), RS_ERR);
    CHECK_STR(ctx->err, "rotate: the axis must be a nonzero vector");
    CHECK_INT(m3_rotate_axis(ctx, &m, 30, m3_vec3(NAN, 0, 1), m3_vec3(0, 0, 0)), RS_ERR);
}

static void test_inverse(RsCtx *ctx)
{
    M3Mat4 a = m3_translate(1, -2, 3), b = m3_rotate_z(30), c = m3_scale(2, 3, 4),
           d = m3_shear(M3_SHEAR_XZ, 0.7), e = m3_rotate_x(-50);
    M3Mat4 m = m3_mul(&a, &b);
    m = m3_mul(&m, &c);
    m = m3_mul(&m, &d);
    m = m3_mul(&m, &e);
    M3Mat4 inv, id;
    CHECK_INT(m3_inverse(ctx, &m, &inv), RS_OK);
    id = m3_mul(&inv, &m);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            CHECK_NEAR(id.m[i][j], i == j ? 1.0 : 0.0, 1e-14);
    id = m3_mul(&m, &inv);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            CHECK_NEAR(id.m[i][j], i == j ? 1.0 : 0.0, 1e-14);
    /* exact for simple ones */
    CHECK_INT(m3_inverse(ctx, &a, &inv), RS_OK);
    CHECK(inv.m[0][3] == -1 && inv.m[1][3] == 2 && inv.m[2][3] == -3);
    M3Mat4 flat = m3_scale(1, 0, 1);
    CHECK_INT(m3_inverse(ctx, &flat, &inv), RS_ERR);
    CHECK_STR(ctx->err, "matrix is singular");
    M3Mat4 nan = m3_translate(NAN, 0, 0);
    CHECK_INT(m3_inverse(ctx, &nan, &inv), RS_ERR);
    CHECK(!m3_mat_finite(&nan));
}

static void test_format(void)
{
    char buf[512];
    M3Mat4 id = m3_identity();
    int n = m3_mat_format(&id, buf, sizeof buf);
    CHECK_STR(buf, "[ 1 0 0 0 ]\n[ 0 1 0 0 ]\n[ 0 0 1 0 ]\n[ 0 0 0 1 ]");
    CHECK_INT(n, (int)strlen(buf));
    M3Mat4 t = m3_translate(1.5, -2, 0);
    m3_mat_format(&t, buf, sizeof buf);
    CHECK_STR(buf, "[   1   0   0 1.5 ]\n[   0   1   0  -2 ]\n[   0   0   1   0 ]\n[   0   0   0   1 ]");
    M3Mat4 r = m3_rotate_z(180); /* -sin(180) is -0: printed as 0 */
    m3_mat_format(&r, buf, sizeof buf);
    CHECK_STR(buf, "[ -1  0  0  0 ]\n[  0 -1  0  0 ]\n[  0  0  1  0 ]\n[  0  0  0  1 ]");
    char small[8];
    n = m3_mat_format(&id, small, sizeof small);
    CHECK_STR(small, "[ 1 0 0");
    CHECK_INT(n, 47);
}

static void test_view_projection(RsCtx *ctx)
{
    M3Mat4 v;
    CHECK_INT(m3_look_at(ctx, m3_vec3(0, 0, 5), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0), &v), RS_OK);
    M3Mat4 t = m3_translate(0, 0, -5);
    CHECK(memcmp(&v, &t, sizeof v) == 0);
    CHECK_INT(m3_look_at(ctx, m3_vec3(1, 2, 3), m3_vec3(1, 2, 3), m3_vec3(0, 1, 0), &v), RS_ERR);
    CHECK_STR(ctx->err, "camera: eye and target are the same point");
    CHECK_INT(m3_look_at(ctx, m3_vec3(0, 5, 0), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0), &v), RS_ERR);
    CHECK_STR(ctx->err, "camera: up must be a nonzero vector not parallel to the view direction");
    CHECK_INT(m3_look_at(ctx, m3_vec3(0, 0, NAN), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0), &v), RS_ERR);
    /* a camera on +x looking at the origin sees +z on its left (-x in eye) */
    CHECK_INT(m3_look_at(ctx, m3_vec3(5, 0, 0), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0), &v), RS_OK);
    CHECK_VEC_NEAR(m3_apply_point(&v, m3_vec3(0, 0, 1)), -1, 0, -5, 1e-15);
    /* gluPerspective(90, 1, 1, 3): cot 45 = 1, near -> -1, far -> +1 */
    M3Mat4 p = m3_perspective(90, 1, 1, 3);
    CHECK(p.m[0][0] == 1 && p.m[1][1] == 1 && p.m[2][2] == -2 && p.m[2][3] == -3 &&
          p.m[3][2] == -1 && p.m[3][3] == 0);
    CHECK_VEC(m3_apply_point(&p, m3_vec3(0, 0, -1)), 0, 0, -1);
    CHECK_VEC(m3_apply_point(&p, m3_vec3(1, 0, -3)), 1.0 / 3, 0, 1);
    p = m3_perspective(60, 2, 1, 10);
    CHECK_NEAR(p.m[1][1], sqrt(3.0), 1e-15);
    CHECK_NEAR(p.m[0][0], sqrt(3.0) / 2, 1e-15);
    M3Mat4 o = m3_ortho(-2, 2, -1, 1, 1, 3);
    CHECK_VEC(m3_apply_point(&o, m3_vec3(2, 1, -3)), 1, 1, 1);
    CHECK_VEC(m3_apply_point(&o, m3_vec3(-2, -1, -1)), -1, -1, -1);
}

static void test_scene_projections(RsCtx *ctx)
{
    M3Scene *sc = m3_scene_new(ctx);
    CHECK(sc != NULL);
    M3Mat4 view, proj, pv;
    /* cavalier: a point 1 behind the target shifts by (cos 45, sin 45) */
    CHECK_INT(m3_scene_oblique(ctx, sc, 1.0, 45, 2, -10, 10), RS_OK);
    CHECK_INT(m3_scene_matrices(ctx, sc, 1.0, &view, &proj), RS_OK);
    pv = m3_mul(&proj, &view);
    CHECK_VEC_NEAR(m3_apply_point(&pv, m3_vec3(0, 0, -1)), sqrt(0.5), sqrt(0.5), 0.7, 1e-12);
    CHECK_VEC_NEAR(m3_apply_point(&pv, m3_vec3(0.5, 0.25, 0)), 0.5, 0.25, 0.6, 1e-12);
    /* cabinet halves the receding axis */
    CHECK_INT(m3_scene_oblique(ctx, sc, 0.5, 30, 2, -10, 10), RS_OK);
    CHECK_INT(m3_scene_matrices(ctx, sc, 1.0, &view, &proj), RS_OK);
    pv = m3_mul(&proj, &view);
    M3Vec3 q = m3_apply_point(&pv, m3_vec3(0, 0, -2));
    CHECK_NEAR(q.x, sqrt(3.0) / 2, 1e-12);
    CHECK_NEAR(q.y, 0.5, 1e-12);
    /* named views move the camera around the target at its distance */
    CHECK_INT(m3_scene_camera(ctx, sc, m3_vec3(3, 4, 0), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0)), RS_OK);
    CHECK_INT(m3_scene_orthographic(ctx, sc, M3_VIEW_TOP, 4, -10, 10), RS_OK);
    CHECK_VEC(sc->cam.eye, 0, 5, 0);
    CHECK_INT(m3_scene_matrices(ctx, sc, 1.0, &view, &proj), RS_OK);
    pv = m3_mul(&proj, &view);
    /* top view: +x right, -z up on screen */
    CHECK_VEC_NEAR(m3_apply_point(&pv, m3_vec3(2, 0, -2)), 1, 1, 0.5, 1e-12);
    CHECK_INT(m3_scene_orthographic(ctx, sc, M3_VIEW_SIDE, 4, -10, 10), RS_OK);
    CHECK_VEC(sc->cam.eye, 5, 0, 0);
    CHECK_INT(m3_scene_orthographic(ctx, sc, M3_VIEW_ISOMETRIC, 4, -10, 10), RS_OK);
    CHECK_VEC_NEAR(sc->cam.eye, 5 / sqrt(3.0), 5 / sqrt(3.0), 5 / sqrt(3.0), 1e-15);
    CHECK_INT(m3_scene_matrices(ctx, sc, 1.0, &view, &proj), RS_OK);
    pv = m3_mul(&proj, &view);
    /* isometric: the three unit axes project to equal lengths, 120 degrees apart */
    M3Vec3 o = m3_apply_point(&pv, m3_vec3(0, 0, 0)), ax[3];
    for (int i = 0; i < 3; i++) {
        ax[i] = m3_sub(m3_apply_point(&pv, m3_vec3(i == 0, i == 1, i == 2)), o);
        ax[i].z = 0;
    }
    CHECK_NEAR(m3_length(ax[0]), m3_length(ax[1]), 1e-12);
    CHECK_NEAR(m3_length(ax[1]), m3_length(ax[2]), 1e-12);
    CHECK_NEAR(m3_dot(ax[0], ax[2]) / m3_dot(ax[0], ax[0]), -0.5, 1e-12);
    CHECK_VEC_NEAR(ax[1], 0, m3_length(ax[1]), 0, 1e-12); /* y stays vertical */
    /* argument checks */
    CHECK_INT(m3_scene_perspective(ctx, sc, 180, 0.1, 10), RS_ERR);
    CHECK_STR(ctx->err, "perspective: fov must be between 0 and 180 degrees, exclusive (got 180)");
    CHECK_INT(m3_scene_perspective(ctx, sc, 0, 0.1, 10), RS_ERR);
    CHECK_STR(ctx->err, "perspective: fov must be between 0 and 180 degrees, exclusive (got 0)");
    CHECK_INT(m3_scene_perspective(ctx, sc, NAN, 0.1, 10), RS_ERR);
    CHECK_INT(m3_scene_perspective(ctx, sc, 45, 0, 10), RS_ERR);
    CHECK_STR(ctx->err, "perspective: near must be positive (got 0)");
    CHECK_INT(m3_scene_perspective(ctx, sc, 45, 2, 1), RS_ERR);
    CHECK_STR(ctx->err, "perspective: far must be greater than near (got 1)");
    CHECK_INT(m3_scene_orthographic(ctx, sc, M3_VIEW_FRONT, 0, -1, 1), RS_ERR);
    CHECK_STR(ctx->err, "orthographic: height must be positive and finite (got 0)");
    CHECK_INT(m3_scene_oblique(ctx, sc, 0, 45, 2, -1, 1), RS_ERR);
    CHECK_STR(ctx->err, "oblique: factor must be in (0, 10] (got 0)");
    CHECK_INT(m3_scene_camera(ctx, sc, m3_vec3(1, 1, 1), m3_vec3(1, 1, 1), m3_vec3(0, 1, 0)), RS_ERR);
    CHECK_STR(ctx->err, "camera: eye and target are the same point");
    CHECK_INT(m3_scene_viewport(ctx, sc, 0, 0, 0, 10), RS_ERR);
    CHECK_STR(ctx->err, "viewport: 0x10 at (0, 0) is out of range");
    m3_scene_free(ctx, sc);
}

static void test_parse_hsr(RsCtx *ctx)
{
    M3RenderOpts o = {M3_HSR_NONE, false, M3_SHADE_FLAT};
    CHECK_INT(m3_parse_hsr(ctx, "zbuffer", &o), RS_OK);
    CHECK(o.hsr == M3_HSR_ZBUFFER && !o.backface);
    CHECK_INT(m3_parse_hsr(ctx, "backface", &o), RS_OK);
    CHECK(o.hsr == M3_HSR_NONE && o.backface);
    CHECK_INT(m3_parse_hsr(ctx, "backface + scanline", &o), RS_OK);
    CHECK(o.hsr == M3_HSR_SCANLINE && o.backface);
    CHECK_INT(m3_parse_hsr(ctx, "painter,backface", &o), RS_OK);
    CHECK(o.hsr == M3_HSR_PAINTER && o.backface);
    CHECK_INT(m3_parse_hsr(ctx, "bsp", &o), RS_OK);
    CHECK(o.hsr == M3_HSR_BSP && !o.backface);
    CHECK_INT(m3_parse_hsr(ctx, "zbufer", &o), RS_ERR);
    CHECK_STR(ctx->err, "unknown hidden-surface method 'zbufer' (expected none, backface, zbuffer, "
                        "scanline, painter or bsp)");
    CHECK_INT(m3_parse_hsr(ctx, "zbuffer+scanline", &o), RS_ERR);
    CHECK_INT(m3_parse_hsr(ctx, "", &o), RS_ERR);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_trig();
    test_basic_transforms();
    test_rotate_axis(&ctx);
    test_inverse(&ctx);
    test_format();
    test_view_projection(&ctx);
    test_scene_projections(&ctx);
    test_parse_hsr(&ctx);
    return check_done("rt_m3_math");
}
