/* Unit tests of the 3D builtins (interp/builtins/bi_3d.c) for what scripts cannot
 * check on their own: every allocation failing in turn during a 3D script
 * (a clean error, no leak under ASan), the scene's face limit and the OBJ
 * face limit at their edges (with models generated here), a step limit
 * reached inside render(), the z-buffer and scan-line methods agreeing on
 * whole 640x480 scenes of many random solids, and byte-identical output
 * from two interpreters. */
#include "builtins.h"
#include "check.h"
#include "interp.h"
#include "render3d/m3.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Run src in a fresh interpreter with limits lim (NULL: defaults), output
 * to /dev/null; returns the exit class; *out receives the interpreter
 * (the caller frees it) when out is not NULL. */
static int run(const char *src, const Limits *lim, Interp **out)
{
    Interp *I = interp_new(lim);
    FILE *devnull = fopen("/dev/null", "w");
    I->out = devnull;
    int rc = interp_run(I, "in_3d.gfx", src, strlen(src), false);
    I->out = stdout;
    fclose(devnull);
    if (out)
        *out = I;
    else
        interp_free(I);
    return rc;
}

/* A 3D script that touches every kind of allocation the domain makes,
 * records (stats(), mesh_info()) and the 3D lines included. */
static const char *const oom_src =
    "canvas(48, 36)\n"
    "camera(eye: (4, 3, 6)); perspective(fov: 45)\n"
    "with rotate_y(30), fill(RED) { cube(2, colors: [RED, GREEN]) }\n"
    "with translate(3, 0, 0), outline(WHITE) { cone(segments: 12) }\n"
    "let m = mesh([(1,1,1), (-1,-1,1), (-1,1,-1), (1,-1,-1)],\n"
    "             [[0,1,3], [0,2,1], [0,3,2], [1,2,3]])\n"
    "with translate(-3, 0, 0) { solid(m) }\n"
    "let q = load_obj(\"in_3d_quad.obj\")\n"
    "with translate(0, 2, 0) { solid(q, colors: [YELLOW]) }\n"
    "render(hsr: \"scanline\", keep: true)\n"
    "render(hsr: \"backface+painter\", keep: true)\n"
    "render(hsr: \"bsp\")\n"
    "let d = depth_image()\n"
    "show(\"depth\")\n"
    "print(mesh_info(m))\n"
    "print(stats())\n"
    "axes(2); line3d((0, 0, 0), (1, 1, 1)); point3d((1, 0, 0))\n"
    "print(project((1, 2, 3)))\n";

/* Fail allocation N for every N until the script succeeds: each failure is
 * a clean "out of memory" error (ASan reports any leak). */
static void test_oom(void)
{
    FILE *f = fopen("in_3d_quad.obj", "w");
    CHECK(f != NULL);
    if (f) {
        fputs("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n", f);
        fclose(f);
    }
    int failures = 0, ok_at = 0;
    for (uint64_t n = 1; n < 5000 && !ok_at; n++) {
        Interp *I = interp_new(NULL);
        FILE *devnull = fopen("/dev/null", "w");
        I->out = devnull;
        I->fail_at = I->alloc_count + n;
        int rc = interp_run(I, "oom.gfx", oom_src, strlen(oom_src), false);
        if (rc == 0) {
            ok_at = (int)n;
        } else {
            failures++;
            CHECK_INT(rc, 70);
            if (!strstr(I->err.msg, "out of memory"))
                fprintf(stderr, "allocation %d: %s\n", (int)n, I->err.msg);
            CHECK(strstr(I->err.msg, "out of memory") != NULL);
        }
        fclose(devnull);
        interp_free(I);
    }
    CHECK(ok_at > 50);
    CHECK_INT(failures, ok_at - 1);
    unlink("in_3d_quad.obj");
}

/* An OBJ file of 3 vertices and polygons of up to 4000 corners (the
 * reader's limit per line is 4095 items), which fan-triangulate into
 * `faces` (zero-area) triangles in all. */
static void write_fan_obj(const char *path, long faces)
{
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\n", f);
    while (faces > 0) {
        long n = faces < 3998 ? faces : 3998; /* n triangles: n + 2 corners */
        fputs("f", f);
        for (long k = 0; k < n + 2; k++)
            fputs(k % 3 == 0 ? " 1" : k % 3 == 1 ? " 2" : " 3", f);
        fputs("\n", f);
        faces -= n;
    }
    fclose(f);
}

/* The scene holds at most 4,000,000 faces: two solids sharing one mesh of
 * 2,000,000 faces fit exactly, one face more does not. */
static void test_scene_limit(void)
{
    write_fan_obj("in_3d_fan.obj", 2000000);
    const char *at_limit = "let m = load_obj(\"in_3d_fan.obj\")\n"
                           "solid(m)\nsolid(m)\nprint(mesh_info(m).faces)\n";
    CHECK_INT(run(at_limit, NULL, NULL), 0);
    const char *past = "let m = load_obj(\"in_3d_fan.obj\")\n"
                       "solid(m)\nsolid(m)\ncube(1)\n";
    Interp *I;
    CHECK_INT(run(past, NULL, &I), 70);
    CHECK_STR(I->err.msg, "cube: the scene would have more than 4000000 faces (it has 4000000); "
                          "render it or call clear_scene() first");
    interp_free(I);
    /* after clear_scene() there is room again */
    const char *cleared = "let m = load_obj(\"in_3d_fan.obj\")\n"
                          "solid(m)\nsolid(m)\nclear_scene()\ncube(1)\n";
    CHECK_INT(run(cleared, NULL, NULL), 0);
    unlink("in_3d_fan.obj");
}

/* A model of 10 million faces is refused by the reader with the line. */
static void test_obj_face_limit(void)
{
    write_fan_obj("in_3d_big.obj", 10000000);
    Interp *I;
    CHECK_INT(run("let m = load_obj(\"in_3d_big.obj\")\n", NULL, &I), 70);
    CHECK_STR(I->err.msg,
              "load_obj: malformed OBJ 'in_3d_big.obj': line 1004: more than 4000000 faces");
    interp_free(I);
    unlink("in_3d_big.obj");
}

/* A step limit reached while rendering stops the render with the limit's
 * error, not a crash or a partial success. */
static void test_step_limit(void)
{
    Limits lim;
    memset(&lim, 0, sizeof lim);
    lim.max_steps = 2000;
    const char *src = "canvas(800, 600)\nsphere(segments: 200, rings: 100)\n"
                      "render(hsr: \"zbuffer\")\n";
    Interp *I;
    CHECK_INT(run(src, &lim, &I), 70);
    CHECK(strstr(I->err.msg, "step limit") != NULL);
    interp_free(I);
}

/* The RGBA bytes of the current layer of I's document (a copy). */
static uint8_t *layer_copy(Interp *I, int *w, int *h)
{
    ImgDoc *d = I->doc;
    RsImage *im = d->layers[d->current]->img;
    *w = im->w;
    *h = im->h;
    uint8_t *buf = malloc((size_t)im->w * (size_t)im->h * 4);
    for (int y = 0; buf && y < im->h; y++)
        memcpy(buf + (size_t)y * (size_t)im->w * 4, im->px + (size_t)y * im->stride,
               (size_t)im->w * 4);
    return buf;
}

/* Pixels that differ between two RGBA buffers of n pixels. */
static long count_diff(const uint8_t *a, const uint8_t *b, size_t n)
{
    long diff = 0;
    for (size_t i = 0; i < n; i++)
        diff += memcmp(a + 4 * i, b + 4 * i, 4) != 0;
    return diff;
}

/* Random scenes of non-intersecting and of interpenetrating solids: the
 * z-buffer and the scan-line method give the same image (docs/render3d.md:
 * identical on every test scene; the scan line's rounded split point may
 * flip at most one pixel per row on an intersection line). */
static void test_zbuffer_equals_scanline(void)
{
    static const char *const scenes[] = {
        /* separate solids on a grid, random sizes, turns and colours */
        "seed(%d)\nfor i in 0..5 { for j in 0..4 {\n"
        "  with translate(i * 2.4 - 4.8, j * 2.4 - 3.6, random() * 2 - 1),\n"
        "       rotate_y(random(360)), rotate_x(random(360)),\n"
        "       fill(rgb(random(256), random(256), random(256))) {\n"
        "    let k = random(4)\n"
        "    if k == 0 { cube(1 + random()) } else if k == 1 { sphere(r: 0.5 + random() * 0.5) }\n"
        "    else if k == 2 { cone(r: 0.9, h: 1.6) } else { torus(r: 0.7, tube: 0.25) }\n"
        "  } } }\n",
        /* interpenetrating solids around the origin */
        "seed(%d)\nfor i in 0..12 {\n"
        "  with translate(random() * 4 - 2, random() * 4 - 2, random() * 4 - 2),\n"
        "       rotate_y(random(360)), rotate_z(random(360)),\n"
        "       fill(rgb(random(256), random(256), random(256))) { box(3, 0.5, 2) }\n"
        "}\n",
    };
    for (int s = 0; s < 2; s++)
        for (int seed = 1; seed <= 3; seed++) {
            char src[2048];
            int n = snprintf(src, sizeof src, "canvas(640, 480)\n"
                             "camera(eye: (2, 3, 12)); perspective(fov: 50)\n");
            snprintf(src + n, sizeof src - (size_t)n, scenes[s], seed);
            strncat(src, "render(hsr: \"zbuffer\", keep: true)\n",
                    sizeof src - strlen(src) - 1);
            Interp *I;
            CHECK_INT(run(src, NULL, &I), 0);
            int w, h;
            uint8_t *z = layer_copy(I, &w, &h);
            const char *again = "cleardevice()\nrender(hsr: \"scanline\")\n";
            CHECK_INT(interp_run(I, "again.gfx", again, strlen(again), false), 0);
            uint8_t *sl = layer_copy(I, &w, &h);
            long covered = 0;
            for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
                covered += z[4 * i] | z[4 * i + 1] | z[4 * i + 2] ? 1 : 0;
            long diff = count_diff(z, sl, (size_t)w * (size_t)h);
            if (diff)
                fprintf(stderr, "scene %d seed %d: %ld of %ld pixels differ\n", s, seed, diff,
                        covered);
            CHECK(covered > 20000);
            CHECK(diff <= (s == 0 ? 0 : h)); /* interpenetrating: <= one per row */
            free(z);
            free(sl);
            interp_free(I);
        }
}

/* Two interpreters running the same script produce the same bytes. */
static void test_deterministic(void)
{
    const char *src = "canvas(320, 240)\n"
                      "with rotate_y(30), fill(RED) { cube(2) }\n"
                      "with translate(3, 0, 0), fill(GREEN), outline(WHITE) { cone() }\n"
                      "with translate(-3, 0, 0), fill(BLUE) { cylinder() }\n"
                      "render(hsr: \"painter\")\n";
    Interp *a, *b;
    CHECK_INT(run(src, NULL, &a), 0);
    CHECK_INT(run(src, NULL, &b), 0);
    int w, h;
    uint8_t *pa = layer_copy(a, &w, &h), *pb = layer_copy(b, &w, &h);
    CHECK(memcmp(pa, pb, (size_t)w * (size_t)h * 4) == 0);
    free(pa);
    free(pb);
    interp_free(a);
    interp_free(b);
}

int main(void)
{
    test_oom();
    test_scene_limit();
    test_obj_face_limit();
    test_step_limit();
    test_zbuffer_equals_scanline();
    test_deterministic();
    return check_done("in_3d");
}
