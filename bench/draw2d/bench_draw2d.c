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

#include "../median.h"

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

/* The paint of shape i's colour: a direct RGB colour, or (bgi) a BGI
 * palette entry picked from the same random number. */
static RsPaint paint_of(uint32_t rgb, const RsPalette *bgi)
{
    if (bgi)
        return rs_paint_index(bgi, (int)(rgb % 16), RS_OP_COPY);
    uint8_t c[4] = {(uint8_t)(rgb >> 16), (uint8_t)(rgb >> 8), (uint8_t)rgb, 255};
    return rs_paint_rgba(c, RS_OP_COPY);
}

/* {====== ours ======} */

/* One phase on c: RGB colours when bgi is NULL, else palette colours. */
static double ours(const Work *w, RsCanvas *c, RsCtx *ctx, int phase, const RsPalette *bgi)
{
    double t = now();
    if (phase == 0) {
        for (int i = 0; i < NLINES; i++) {
            RsPaint p = paint_of(w->line_rgb[i], bgi);
            d2_line_bresenham(c, w->lines[i][0], w->lines[i][1], w->lines[i][2], w->lines[i][3],
                              &p);
        }
    } else if (phase == 1) {
        for (int i = 0; i < NPOLYS; i++) {
            RsPaint p = paint_of(w->poly_rgb[i], bgi);
            D2Fill f = d2_fill_solid(&p);
            d2_fill_poly(ctx, c, w->polys[i], w->poly_n[i], D2_EVENODD, &f);
        }
    } else {
        for (int i = 0; i < NCIRCLES; i++) {
            RsPaint p = paint_of(w->circle_rgb[i], bgi);
            D2Fill f = d2_fill_solid(&p);
            d2_fill_ellipse(ctx, c, w->circles[i][0], w->circles[i][1], w->circles[i][2],
                            w->circles[i][2], &f);
        }
    }
    return now() - t;
}

/* {====== the floor: memset of the same spans ======} */

/* The horizontal runs one phase paints, shape after shape, found by drawing
 * each shape alone on a scratch canvas (untimed). */
typedef struct Spans {
    int (*s)[3]; /* y, x0, x1 */
    uint32_t *rgb;
    size_t n, cap;
} Spans;

static void spans_add(Spans *sp, int y, int x0, int x1, uint32_t rgb)
{
    if (sp->n == sp->cap) {
        sp->cap = sp->cap ? 2 * sp->cap : 1 << 16;
        sp->s = realloc(sp->s, sp->cap * sizeof *sp->s);
        sp->rgb = realloc(sp->rgb, sp->cap * sizeof *sp->rgb);
        if (!sp->s || !sp->rgb)
            abort();
    }
    sp->s[sp->n][0] = y, sp->s[sp->n][1] = x0, sp->s[sp->n][2] = x1;
    sp->rgb[sp->n++] = rgb;
}

/* Record the runs of marked pixels in rows y0..y1, columns x0..x1, and
 * clear them. */
static void spans_take(Spans *sp, RsImage *img, int x0, int y0, int x1, int y1, uint32_t rgb)
{
    x0 = x0 < 0 ? 0 : x0, y0 = y0 < 0 ? 0 : y0;
    x1 = x1 >= W ? W - 1 : x1, y1 = y1 >= H ? H - 1 : y1;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            if (!rs_px(img, x, y)[0])
                continue;
            int e = x;
            while (e < x1 && rs_px(img, e + 1, y)[0])
                e++;
            spans_add(sp, y, x, e, rgb);
            memset(rs_px(img, x, y), 0, 4 * (size_t)(e - x + 1));
            x = e;
        }
}

static void spans_make(const Work *w, RsCtx *ctx, int phase, Spans *sp)
{
    RsImage *img = rs_image_new(ctx, W, H, NULL);
    RsCanvas c;
    rs_canvas_init(&c, img, NULL, 0, NULL);
    RsPaint p = rs_paint_rgba((const uint8_t[4]){255, 255, 255, 255}, RS_OP_COPY);
    D2Fill f = d2_fill_solid(&p);
    rs_image_fill(img, (const uint8_t[4]){0, 0, 0, 255});
    memset(sp, 0, sizeof *sp);
    for (int i = 0; phase == 1 && i < NPOLYS; i++) {
        d2_fill_poly(ctx, &c, w->polys[i], w->poly_n[i], D2_EVENODD, &f);
        int x = (int)w->polys[i][0], y = (int)w->polys[i][1];
        for (int k = 1; k < w->poly_n[i]; k++) { /* the box: 200x200 at (bx, by) */
            x = w->polys[i][2 * k] < x ? (int)w->polys[i][2 * k] : x;
            y = w->polys[i][2 * k + 1] < y ? (int)w->polys[i][2 * k + 1] : y;
        }
        spans_take(sp, img, x - 1, y - 1, x + 202, y + 202, w->poly_rgb[i]);
    }
    for (int i = 0; phase == 2 && i < NCIRCLES; i++) {
        const int *ci = w->circles[i];
        d2_fill_ellipse(ctx, &c, ci[0], ci[1], ci[2], ci[2], &f);
        spans_take(sp, img, ci[0] - ci[2], ci[1] - ci[2], ci[0] + ci[2], ci[1] + ci[2],
                   w->circle_rgb[i]);
    }
    rs_image_free(ctx, img);
}

/* memset of every span's bytes (4 per pixel, and 1 more in index when
 * not NULL): what writing the pixels costs with nothing else. */
static double floor_run(const Spans *sp, RsImage *img, uint8_t *index)
{
    double t = now();
    for (size_t i = 0; i < sp->n; i++) {
        int y = sp->s[i][0], x0 = sp->s[i][1];
        size_t n = (size_t)(sp->s[i][2] - x0 + 1);
        memset(rs_px(img, x0, y), (int)(sp->rgb[i] & 255), 4 * n);
        if (index)
            memset(index + (size_t)y * W + x0, (int)(sp->rgb[i] % 16), n);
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

/* What one run of a phase measures: 0 ours without the index plane (RGB
 * colours), 1 ours with it (BGI palette colours), 2 and 3 the memset floor
 * of the same spans without and with the plane; every figure is paired with
 * the cairo run of the same round. */
enum { SIDES = 4 };

typedef struct Target {
    RsImage *img;
    uint8_t *index; /* a BGI palette-index plane, as a layer drawn in palette colours has */
    RsCanvas rgb, bgi;
    RsPalette pal;
    cairo_surface_t *s;
    cairo_t *cr;
} Target;

static void target_clear(Target *t)
{
    rs_image_fill(t->img, (const uint8_t[4]){0, 0, 0, 255});
    memset(t->index, 0, (size_t)W * H);
    cairo_set_source_rgb(t->cr, 0, 0, 0);
    cairo_paint(t->cr);
}

/* One round of phase ph: every side once, cairo between the two of ours. */
static double round_of(const Work *w, Target *t, RsCtx *ctx, int ph, const Spans *sp,
                       double out[SIDES])
{
    out[0] = ours(w, &t->rgb, ctx, ph, NULL);
    double tc = with_cairo(w, t->cr, ph);
    out[1] = ours(w, &t->bgi, ctx, ph, &t->pal);
    out[2] = sp ? floor_run(sp, t->img, NULL) : 0;
    out[3] = sp ? floor_run(sp, t->img, t->index) : 0;
    return tc;
}

static void print_row(const char *name, double best, double cbest, const double *ratio, int n)
{
    printf("%-44s %10.4f %10.4f %8.3f %8.3f\n", name, best, cbest, best / cbest,
           median(ratio, n));
}

static void phase(const Work *w, Target *t, RsCtx *ctx, int ph, int runs)
{
    static const char *names[3] = {"100k lines", "10k filled polygons", "10k filled circles"};
    static const char *sides[SIDES] = {"rgb, no index plane", "bgi, index plane",
                                       "memset floor, rgb", "memset floor, bgi"};
    Spans sp = {0};
    if (ph > 0)
        spans_make(w, ctx, ph, &sp);
    double best[SIDES], cbest = 1e9, ratio[SIDES][64], o[SIDES];
    for (int k = 0; k < SIDES; k++)
        best[k] = 1e9;
    for (int r = 0; r < runs; r++) {
        target_clear(t);
        double tc = round_of(w, t, ctx, ph, ph > 0 ? &sp : NULL, o);
        cbest = tc < cbest ? tc : cbest;
        for (int k = 0; k < SIDES; k++) {
            best[k] = o[k] < best[k] ? o[k] : best[k];
            ratio[k][r] = o[k] / tc;
        }
    }
    for (int k = 0; k < (ph > 0 ? SIDES : 2); k++) {
        char name[64];
        snprintf(name, sizeof name, "%s, %s", names[ph], sides[k]);
        print_row(name, best[k], cbest, ratio[k], runs);
    }
    free(sp.s);
    free(sp.rgb);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 9, only = argc > 2 ? atoi(argv[2]) : -1;
    runs = runs < 1 ? 1 : runs > 64 ? 64 : runs;
    Work *w = malloc(sizeof *w);
    make_work(w);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    Target t;
    t.img = rs_image_new(&ctx, W, H, NULL);
    t.index = malloc((size_t)W * H);
    rs_palette_default(&t.pal);
    rs_canvas_init(&t.rgb, t.img, NULL, 0, &t.pal);
    rs_canvas_init(&t.bgi, t.img, t.index, W, &t.pal);
    t.s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
    t.cr = cairo_create(t.s);
    cairo_set_antialias(t.cr, CAIRO_ANTIALIAS_NONE);
    cairo_set_line_width(t.cr, 1.0);
    cairo_set_fill_rule(t.cr, CAIRO_FILL_RULE_EVEN_ODD);
    printf("%-44s %10s %10s %8s %8s\n", "work (1920x1080)", "ours (s)", "cairo (s)", "ratio",
           "median");
    for (int ph = 0; ph < 3; ph++) {
        if (only >= 0 && ph != only)
            continue;
        phase(w, &t, &ctx, ph, runs);
        if (getenv("BENCH_PNG")) { /* the RGB render of the last round, against cairo's */
            char path[64];
            target_clear(&t);
            ours(w, &t.rgb, &ctx, ph, NULL);
            with_cairo(w, t.cr, ph);
            snprintf(path, sizeof path, "ours-%d.png", ph);
            save_ours(t.img, path);
            snprintf(path, sizeof path, "cairo-%d.png", ph);
            cairo_surface_write_to_png(t.s, path);
        }
    }
    cairo_destroy(t.cr);
    cairo_surface_destroy(t.s);
    rs_image_free(&ctx, t.img);
    free(t.index);
    free(w);
    return 0;
}
