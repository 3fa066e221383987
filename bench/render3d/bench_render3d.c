/* bench_render3d: our z-buffer and scan-line renderers against Mesa's
 * software rasterizer (OSMesa) on the same 200,000 triangles at 1920x1080:
 * a 10 x 10 grid of UV spheres of 2,000 triangles each, one flat colour per
 * sphere, depth test on, no culling, no lighting. Prints the best and median
 * time of each side over the runs, triangles/s, pixels written/s and the
 * ratios (the medians of the per-run ratios; the runs interleave the sides). Run with LP_NUM_THREADS=1 (see README.md). */
#include "render3d/m3.h"
#include "codec/png_io.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define W 1920
#define H 1080
#define GRID 10
#define SEG 40
#define RINGS 26 /* 2*SEG + SEG*(RINGS-2)*2 = 2000 triangles per sphere */

#ifndef GL_SAMPLES_PASSED
#define GL_SAMPLES_PASSED 0x8914
#endif
typedef void (*GenQ)(GLsizei, GLuint *);
typedef void (*BeginQ)(GLenum, GLuint);
typedef void (*EndQ)(GLenum);
typedef void (*GetQ)(GLuint, GLenum, GLuint *);

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The sphere with every face fan-split into triangles. */
static M3Mesh *tri_sphere(RsCtx *ctx)
{
    M3Mesh *s = m3_sphere(ctx, 1.0, SEG, RINGS);
    if (!s)
        return NULL;
    int nt = 0;
    for (int f = 0; f < s->nfaces; f++)
        nt += s->fstart[f + 1] - s->fstart[f] - 2;
    int *idx = malloc(sizeof(int) * 3 * nt), *cnt = malloc(sizeof(int) * nt), k = 0;
    for (int f = 0; f < s->nfaces; f++) {
        const int *v = s->fidx + s->fstart[f];
        for (int i = 1; i + 1 < s->fstart[f + 1] - s->fstart[f]; i++) {
            idx[3 * k] = v[0];
            idx[3 * k + 1] = v[i];
            idx[3 * k + 2] = v[i + 1];
            cnt[k++] = 3;
        }
    }
    M3Mesh *m = m3_mesh_new(ctx, s->v, s->nverts, idx, cnt, nt, 0);
    m3_mesh_free(ctx, s);
    free(idx);
    free(cnt);
    return m;
}

/* Sphere (i, j) of the grid: its offset and colour. */
static M3Vec3 offset(int i, int j)
{
    return m3_vec3((i - (GRID - 1) / 2.0) * 2.3, (j - (GRID - 1) / 2.0) * 1.25,
                   ((i * 7 + j * 3) % 5) * -0.6);
}

static void colour(int i, int j, uint8_t c[4])
{
    c[0] = (uint8_t)(40 + 21 * i);
    c[1] = (uint8_t)(40 + 21 * j);
    c[2] = (uint8_t)(200 - 9 * (i + j));
    c[3] = 255;
}

static M3Scene *make_scene(RsCtx *ctx, M3Mesh *m)
{
    M3Scene *sc = m3_scene_new(ctx);
    m3_scene_camera(ctx, sc, m3_vec3(0, 0, 16), m3_vec3(0, 0, 0), m3_vec3(0, 1, 0));
    m3_scene_perspective(ctx, sc, 45, 1, 100);
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            M3Style st;
            m3_style_default(&st);
            uint8_t c[4];
            colour(i, j, c);
            st.fill = rs_paint_rgba(c, RS_OP_COPY);
            M3Vec3 o = offset(i, j);
            M3Mat4 t = m3_translate(o.x, o.y, o.z);
            m3_scene_add(ctx, sc, m, &t, &st);
        }
    return sc;
}

static const uint8_t bg[4] = {0, 0, 0, 255};

/* One render with our method; returns the seconds it took. */
static double run_ours(RsCtx *ctx, M3Scene *sc, RsImage *im, M3Hsr hsr)
{
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas cv;
    rs_canvas_init(&cv, im, NULL, 0, &pal);
    M3RenderOpts o = {hsr, false, M3_SHADE_NONE};
    double t0 = now();
    rs_image_fill(im, bg);
    if (m3_render(ctx, sc, &cv, &o) != RS_OK) {
        fprintf(stderr, "render: %s\n", ctx->err);
        exit(1);
    }
    return now() - t0;
}

/* The same triangles for GL: world-space positions and per-vertex colours. */
typedef struct GlMesh {
    float *pos;
    uint8_t *col;
    unsigned *idx;
    int nv, ni;
} GlMesh;

static GlMesh gl_mesh(const M3Mesh *m)
{
    GlMesh g;
    g.nv = m->nverts * GRID * GRID;
    g.ni = 3 * m->nfaces * GRID * GRID;
    g.pos = malloc(sizeof(float) * 3 * g.nv);
    g.col = malloc(4 * (size_t)g.nv);
    g.idx = malloc(sizeof(unsigned) * g.ni);
    int v = 0, n = 0;
    for (int i = 0; i < GRID; i++)
        for (int j = 0; j < GRID; j++) {
            M3Vec3 o = offset(i, j);
            uint8_t c[4];
            colour(i, j, c);
            int base = v;
            for (int k = 0; k < m->nverts; k++, v++) {
                g.pos[3 * v] = (float)(m->v[k].x + o.x);
                g.pos[3 * v + 1] = (float)(m->v[k].y + o.y);
                g.pos[3 * v + 2] = (float)(m->v[k].z + o.z);
                memcpy(g.col + 4 * v, c, 4);
            }
            for (int k = 0; k < 3 * m->nfaces; k++)
                g.idx[n++] = (unsigned)(base + m->fidx[k]);
        }
    return g;
}

static void load_matrix(GLenum mode, const M3Mat4 *m)
{
    double c[16]; /* GL wants column-major */
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 4; k++)
            c[k * 4 + r] = m->m[r][k];
    glMatrixMode(mode);
    glLoadMatrixd(c);
}

static void gl_draw(const GlMesh *g)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, g->ni, GL_UNSIGNED_INT, g->idx);
    glFinish();
}

/* Samples that passed the depth test in one draw (pixels written). */
static long long gl_pixels(const GlMesh *g)
{
    GenQ gen = (GenQ)OSMesaGetProcAddress("glGenQueries");
    BeginQ begin = (BeginQ)OSMesaGetProcAddress("glBeginQuery");
    EndQ end = (EndQ)OSMesaGetProcAddress("glEndQuery");
    GetQ get = (GetQ)OSMesaGetProcAddress("glGetQueryObjectuiv");
    if (!gen || !begin || !end || !get)
        return -1;
    GLuint q, n = 0;
    gen(1, &q);
    begin(GL_SAMPLES_PASSED, q);
    gl_draw(g);
    end(GL_SAMPLES_PASSED);
    get(q, 0x8866 /* GL_QUERY_RESULT */, &n);
    return n;
}

static double run_gl(const GlMesh *g)
{
    double t0 = now();
    gl_draw(g);
    return now() - t0;
}

/* GL's picture: bottom-up rows, flipped into an image. */
static long diff_pixels(const RsImage *im, const uint8_t *glbuf)
{
    long d = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if (memcmp(rs_px(im, x, y), glbuf + 4 * ((size_t)(H - 1 - y) * W + x), 3))
                d++;
    return d;
}

static void report(const char *name, double med, double best, long long tris, long long px,
                   double ref)
{
    printf("%-22s median %8.2f ms  best %8.2f ms  %7.2f Mtri/s  %8.1f Mpix/s  %5.2fx OSMesa\n",
           name, med * 1e3, best * 1e3, tris / med * 1e-6, px / med * 1e-6, med / ref);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 15;
    if (runs < 1 || runs > 64)
        runs = 15;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    M3Mesh *m = tri_sphere(&ctx);
    M3Scene *sc = make_scene(&ctx, m);
    long long tris = (long long)m->nfaces * GRID * GRID;
    RsImage *im = rs_image_new(&ctx, W, H, bg);

    /* OSMesa with the same matrices */
    uint8_t *glbuf = malloc((size_t)W * H * 4);
    OSMesaContext gc = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!gc || !OSMesaMakeCurrent(gc, glbuf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesa: cannot create a context\n");
        return 1;
    }
    M3Mat4 view, proj;
    m3_scene_matrices(&ctx, sc, (double)W / H, &view, &proj);
    load_matrix(GL_PROJECTION, &proj);
    load_matrix(GL_MODELVIEW, &view);
    glViewport(0, 0, W, H);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    GlMesh g = gl_mesh(m);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, g.pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, g.col);

    printf("scene: %lld triangles (%d spheres of %d), %dx%d, renderer %s\n", tris, GRID * GRID,
           m->nfaces, W, H, (const char *)glGetString(GL_RENDERER));
    gl_draw(&g); /* warm up (shader compile) */
    long long glpx = gl_pixels(&g);
    run_ours(&ctx, sc, im, M3_HSR_ZBUFFER);
    long long zpx = sc->stats.pixels_written;
    long zdiff = diff_pixels(im, glbuf);
    if (getenv("BENCH_PNG"))
        png_save(&ctx, "bench_zbuffer.png", im, NULL);
    run_ours(&ctx, sc, im, M3_HSR_SCANLINE);
    long long spx = sc->stats.pixels_written;
    long sdiff = diff_pixels(im, glbuf);
    /* interleaved, so that a change in the machine's load hits all three */
    double tg[64], tz[64], ts[64], rz[64], rs[64], rsz[64];
    for (int k = 0; k < runs; k++) {
        tg[k] = run_gl(&g);
        tz[k] = run_ours(&ctx, sc, im, M3_HSR_ZBUFFER);
        ts[k] = run_ours(&ctx, sc, im, M3_HSR_SCANLINE);
        rz[k] = tz[k] / tg[k];
        rs[k] = ts[k] / tg[k];
        rsz[k] = ts[k] / tz[k];
    }
    /* the ratios are the medians of the per-run ratios */
    qsort(rz, (size_t)runs, sizeof *rz, cmp_d);
    qsort(rs, (size_t)runs, sizeof *rs, cmp_d);
    qsort(rsz, (size_t)runs, sizeof *rsz, cmp_d);
    qsort(tg, (size_t)runs, sizeof *tg, cmp_d);
    qsort(tz, (size_t)runs, sizeof *tz, cmp_d);
    qsort(ts, (size_t)runs, sizeof *ts, cmp_d);
    double glmed = tg[runs / 2], glbest = tg[0], zmed = tz[runs / 2], zbest = tz[0];
    double smed = ts[runs / 2], sbest = ts[0];

    report("OSMesa (depth test)", glmed, glbest, tris, glpx, glmed);
    report("gfxlab zbuffer", zmed, zbest, tris, zpx, glmed);
    report("gfxlab scanline", smed, sbest, tris, spx, glmed);
    printf("ratio zbuffer/OSMesa %.2f, scanline/OSMesa %.2f, scanline/zbuffer %.2f (medians of "
           "the per-run ratios, %d runs)\n", rz[runs / 2], rs[runs / 2], rsz[runs / 2], runs);
    printf("pixels differing from OSMesa's image: zbuffer %ld, scanline %ld of %d\n", zdiff, sdiff,
           W * H);
    OSMesaDestroyContext(gc);
    free(glbuf);
    free(g.pos);
    free(g.col);
    free(g.idx);
    rs_image_free(&ctx, im);
    m3_scene_free(&ctx, sc);
    m3_mesh_free(&ctx, m);
    return 0;
}
