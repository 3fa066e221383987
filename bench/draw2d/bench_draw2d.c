/* bench_draw2d [runs [phase]] (BENCH_PNG=1 also writes ours-N.png and
 * cairo-N.png): gfxlab's d2 rasterizers against cairo (CAIRO_ANTIALIAS_NONE)
 * doing the same work in one run on a 1920x1080 canvas: 100k random lines,
 * 10k filled polygons, 10k filled circles. Prints each time (best of N
 * runs) and the ratios ours/cairo: of the best times, and the median of
 * the per-run ratios (each run times both sides back to back). Not a test: see README.md. */
#include "core/canvas.h"
#include "raster2d/d2.h"

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 1920, H = 1080, NLINES = 100000, NPOLYS = 10000, NCIRCLES = 10000, MAXV = 8 };

/* Deterministic input: splitmix64. */
static uint64_t rng_state = 12345;
static uint64_t rng(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
static int rnd(int n)
{
    return (int)(rng() % (uint64_t)n);
}

typedef struct Work {
    int lines[NLINES][4];
    uint32_t line_rgb[NLINES];
    double polys[NPOLYS][2 * MAXV];
    int poly_n[NPOLYS];
    uint32_t poly_rgb[NPOLYS];
    int circles[NCIRCLES][3];
    uint32_t circle_rgb[NCIRCLES];
} Work;

static void make_work(Work *w)
{
    for (int i = 0; i < NLINES; i++) {
        w->lines[i][0] = rnd(W), w->lines[i][1] = rnd(H);
        w->lines[i][2] = rnd(W), w->lines[i][3] = rnd(H);
        w->line_rgb[i] = (uint32_t)rng() & 0xFFFFFF;
    }
    for (int i = 0; i < NPOLYS; i++) {
        int n = 3 + rnd(MAXV - 2), bx = rnd(W - 200), by = rnd(H - 200);
        w->poly_n[i] = n;
        for (int k = 0; k < n; k++) {
            w->polys[i][2 * k] = bx + rnd(20000) / 100.0;
            w->polys[i][2 * k + 1] = by + rnd(20000) / 100.0;
        }
        w->poly_rgb[i] = (uint32_t)rng() & 0xFFFFFF;
    }
    for (int i = 0; i < NCIRCLES; i++) {
        w->circles[i][0] = rnd(W), w->circles[i][1] = rnd(H), w->circles[i][2] = 2 + rnd(99);
        w->circle_rgb[i] = (uint32_t)rng() & 0xFFFFFF;
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static RsPaint paint_of(uint32_t rgb)
{
    uint8_t c[4] = {(uint8_t)(rgb >> 16), (uint8_t)(rgb >> 8), (uint8_t)rgb, 255};
    return rs_paint_rgba(c, RS_OP_COPY);
}

/* {====== ours ======} */

static double ours(const Work *w, RsCanvas *c, RsCtx *ctx, int phase)
{
    double t = now();
    if (phase == 0) {
        for (int i = 0; i < NLINES; i++) {
            RsPaint p = paint_of(w->line_rgb[i]);
            d2_line_bresenham(c, w->lines[i][0], w->lines[i][1], w->lines[i][2], w->lines[i][3],
                              &p);
        }
    } else if (phase == 1) {
        for (int i = 0; i < NPOLYS; i++) {
            RsPaint p = paint_of(w->poly_rgb[i]);
            D2Fill f = d2_fill_solid(&p);
            d2_fill_poly(ctx, c, w->polys[i], w->poly_n[i], D2_EVENODD, &f);
        }
    } else {
        for (int i = 0; i < NCIRCLES; i++) {
            RsPaint p = paint_of(w->circle_rgb[i]);
            D2Fill f = d2_fill_solid(&p);
            d2_fill_ellipse(ctx, c, w->circles[i][0], w->circles[i][1], w->circles[i][2],
                            w->circles[i][2], &f);
        }
    }
    return now() - t;
}

/* {====== cairo ======} */

static void set_rgb(cairo_t *cr, uint32_t rgb)
{
    cairo_set_source_rgb(cr, ((rgb >> 16) & 255) / 255.0, ((rgb >> 8) & 255) / 255.0,
                         (rgb & 255) / 255.0);
}

static double with_cairo(const Work *w, cairo_t *cr, int phase)
{
    double t = now();
    if (phase == 0) {
        for (int i = 0; i < NLINES; i++) {
            set_rgb(cr, w->line_rgb[i]);
            cairo_move_to(cr, w->lines[i][0] + 0.5, w->lines[i][1] + 0.5);
            cairo_line_to(cr, w->lines[i][2] + 0.5, w->lines[i][3] + 0.5);
            cairo_stroke(cr);
        }
    } else if (phase == 1) {
        for (int i = 0; i < NPOLYS; i++) {
            set_rgb(cr, w->poly_rgb[i]);
            cairo_move_to(cr, w->polys[i][0] + 0.5, w->polys[i][1] + 0.5);
            for (int k = 1; k < w->poly_n[i]; k++)
                cairo_line_to(cr, w->polys[i][2 * k] + 0.5, w->polys[i][2 * k + 1] + 0.5);
            cairo_close_path(cr);
            cairo_fill(cr);
        }
    } else {
        for (int i = 0; i < NCIRCLES; i++) {
            set_rgb(cr, w->circle_rgb[i]);
            cairo_arc(cr, w->circles[i][0] + 0.5, w->circles[i][1] + 0.5, w->circles[i][2], 0,
                      2 * 3.14159265358979323846);
            cairo_fill(cr);
        }
    }
    cairo_surface_flush(cairo_get_target(cr));
    return now() - t;
}

/* Write our canvas as PNG (through cairo) to compare the two renders by eye. */
static void save_ours(const RsImage *img, const char *path)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
    uint8_t *d = cairo_image_surface_get_data(s);
    int st = cairo_image_surface_get_stride(s);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = rs_px(img, x, y);
            uint32_t v = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
            memcpy(d + (size_t)y * st + 4 * x, &v, 4);
        }
    cairo_surface_mark_dirty(s);
    cairo_surface_write_to_png(s, path);
    cairo_surface_destroy(s);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 9, only = argc > 2 ? atoi(argv[2]) : -1;
    Work *w = malloc(sizeof *w);
    make_work(w);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *img = rs_image_new(&ctx, W, H, NULL);
    uint8_t *index = malloc((size_t)W * H); /* a BGI palette-index plane, as ImgDoc layers have */
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, img, index, W, &pal);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
    cairo_t *cr = cairo_create(s);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    cairo_set_line_width(cr, 1.0);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    static const char *names[3] = {"100k lines", "10k filled polygons", "10k filled circles"};
    printf("%-22s %12s %12s %8s %8s\n", "work (1920x1080)", "ours (s)", "cairo (s)", "ratio",
           "median");
    for (int ph = 0; ph < 3; ph++) {
        if (only >= 0 && ph != only)
            continue;
        double a = 1e9, b = 1e9, ratio[64];
        runs = runs < 1 ? 1 : runs > 64 ? 64 : runs;
        for (int r = 0; r < runs; r++) {
            /* back to back, so both sides of one ratio see the same machine load */
            double ta = ours(w, &c, &ctx, ph), tb = with_cairo(w, cr, ph);
            a = ta < a ? ta : a;
            b = tb < b ? tb : b;
            ratio[r] = ta / tb;
        }
        for (int i = 1; i < runs; i++) /* insertion sort: median of the ratios */
            for (int j = i; j > 0 && ratio[j - 1] > ratio[j]; j--) {
                double t = ratio[j];
                ratio[j] = ratio[j - 1], ratio[j - 1] = t;
            }
        printf("%-22s %12.4f %12.4f %8.3f %8.3f\n", names[ph], a, b, a / b, ratio[runs / 2]);
        if (getenv("BENCH_PNG")) {
            char path[64];
            snprintf(path, sizeof path, "ours-%d.png", ph);
            save_ours(img, path);
            snprintf(path, sizeof path, "cairo-%d.png", ph);
            cairo_surface_write_to_png(s, path);
        }
        rs_image_fill(img, (const uint8_t[4]){0, 0, 0, 255});
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_paint(cr);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    rs_image_free(&ctx, img);
    free(index);
    free(w);
    return 0;
}
