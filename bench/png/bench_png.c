/* bench_png: our lossless PNG optimizer (runtime/png_opt) against
 * `optipng -o7` on the same inputs, in one run: sizes, times and ratios.
 *
 * Usage: bench_png OUTDIR [EFFORT...] -- FILE.png...
 *   Writes OUTDIR/lab_flat.png and OUTDIR/lab_aa.png (lab drawings made
 *   here) and benchmarks them with every FILE given. optipng and ours run in
 *   turn, ROUNDS times (environment, default 3); the times are medians and
 *   the speed-up is the median of the per-round ratios. Our time covers
 *   load + optimize + write, optipng's its whole process. Our output is
 *   decoded again and compared with the input pixels. */
#include "core/image.h"
#include "codec/load.h"
#include "codec/png_io.h"
#include "codec/png_opt.h"

#include "../median.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* {====== Lab drawings: shapes on a plain background ======} */

static const uint8_t ega[8][3] = {{0, 0, 170},   {0, 170, 0},   {170, 0, 0},    {255, 255, 85},
                                  {170, 0, 170}, {0, 170, 170}, {85, 85, 255},  {0, 0, 0}};

/* Coverage 0..16 of pixel (x, y) by shape k, from 4x4 subsamples (aa) or
 * the pixel centre only. */
static int cover(int k, int x, int y, int aa)
{
    int hits = 0, n = aa ? 4 : 1;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double px = x + (aa ? (i + 0.5) / 4 : 0.5), py = y + (aa ? (j + 0.5) / 4 : 0.5);
            double cx = 120 + 60 * k, cy = 110 + 40 * (k % 3);
            int in = 0;
            if (k % 4 == 0) /* circle */
                in = (px - cx) * (px - cx) + (py - cy) * (py - cy) < 50 * 50;
            else if (k % 4 == 1) /* rectangle outline, 6 px thick */
                in = px > cx - 60 && px < cx + 60 && py > cy - 40 && py < cy + 40 &&
                     !(px > cx - 54 && px < cx + 54 && py > cy - 34 && py < cy + 34);
            else if (k % 4 == 2) /* triangle */
                in = py < cy + 45 && py - (cy - 45) > 1.8 * (px - cx) &&
                     py - (cy - 45) > -1.8 * (px - cx);
            else /* thick diagonal line */
                in = px > cx - 80 && px < cx + 80 &&
                     (py - cy - 0.5 * (px - cx)) * (py - cy - 0.5 * (px - cx)) < 16;
            hits += in;
        }
    return aa ? hits : hits * 16;
}

/* A 640x480 white page with eight flat-colour shapes, a border and grid. */
static RsImage *lab_drawing(RsCtx *ctx, int aa)
{
    uint8_t white[4] = {255, 255, 255, 255};
    RsImage *im = rs_image_new(ctx, 640, 480, white);
    for (int y = 0; y < 480; y++)
        for (int x = 0; x < 640; x++) {
            uint8_t *p = rs_px(im, x, y);
            if (x < 4 || y < 4 || x >= 636 || y >= 476 || (x % 80 == 0 && y > 300))
                memset(p, 0, 3);
            for (int k = 0; k < 8; k++) {
                int c = cover(k, x, y, aa);
                for (int ch = 0; ch < 3 && c; ch++)
                    p[ch] = (uint8_t)((ega[k][ch] * c + p[ch] * (16 - c) + 8) / 16);
            }
        }
    return im;
}

/* {====== Running both sides ======} */

enum { MAX_ROUNDS = 32 };

typedef struct Row {
    const char *name;
    long in, opti, ours;
    double t_opti, t_ours, speedup;
    int same;
    PngOptInfo info;
} Row;

static void run_optipng(const char *in, const char *out, Row *r)
{
    char cmd[2048];
    remove(out);
    snprintf(cmd, sizeof cmd, "optipng -quiet -o7 -out '%s' '%s'", out, in);
    double t0 = now();
    int rc = system(cmd);
    r->t_opti = now() - t0;
    r->opti = rc == 0 ? file_size(out) : -1;
}

static void run_ours(RsCtx *ctx, const char *in, const char *out, int effort, Row *r)
{
    PngOptOpts o = {.effort = effort};
    double t0 = now();
    RsImage *im = img_load_file(ctx, in, NULL);
    int rc = im ? png_opt_save(ctx, out, im, &o, &r->info) : RS_ERR;
    r->t_ours = now() - t0;
    r->ours = rc == RS_OK ? file_size(out) : -1;
    if (rc != RS_OK)
        fprintf(stderr, "ours failed on %s: %s\n", in, ctx->err);
    RsImage *back = rc == RS_OK ? img_load_file(ctx, out, NULL) : NULL;
    r->same = im && back && rs_image_equal(im, back);
    rs_image_free(ctx, back);
    rs_image_free(ctx, im);
}

static void print_row(const Row *r, int effort)
{
    printf("%-14s %9ld %9ld %9ld %3d %7.4f %8.2f %8.2f %7.1fx  ct%d/%d f%d z%d/%d/%d n%d %s\n",
           r->name, r->in, r->opti, r->ours, effort, (double)r->ours / (double)r->opti,
           r->t_opti, r->t_ours, r->speedup, r->info.color_type, r->info.bit_depth,
           r->info.filter, r->info.zlevel, r->info.zmem, r->info.zstrategy, r->info.trials,
           r->same ? "lossless" : "PIXELS DIFFER");
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: bench_png OUTDIR [EFFORT...] -- FILE.png...\n");
        return 64;
    }
    const char *dir = argv[1];
    int efforts[4], ne = 0, a = 2;
    for (; a < argc && strcmp(argv[a], "--") != 0 && ne < 4; a++)
        efforts[ne++] = atoi(argv[a]);
    if (ne == 0)
        efforts[ne++] = PNG_OPT_DEFAULT;
    if (a < argc && strcmp(argv[a], "--") == 0)
        a++;
    const char *re = getenv("ROUNDS");
    int rounds = re ? atoi(re) : 3;
    rounds = rounds < 1 ? 1 : rounds > MAX_ROUNDS ? MAX_ROUNDS : rounds;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char lab[2][1024];
    for (int aa = 0; aa < 2; aa++) {
        snprintf(lab[aa], sizeof lab[aa], "%s/%s", dir, aa ? "lab_aa.png" : "lab_flat.png");
        RsImage *im = lab_drawing(&ctx, aa);
        if (!im || png_save(&ctx, lab[aa], im, NULL) != RS_OK) {
            fprintf(stderr, "cannot make %s: %s\n", lab[aa], ctx.err);
            return 70;
        }
        rs_image_free(&ctx, im);
    }
    int nin = argc - a + 2;
    const char **ins = malloc(sizeof *ins * (size_t)nin);
    for (int i = 0; i < argc - a; i++)
        ins[i] = argv[a + i];
    ins[nin - 2] = lab[0];
    ins[nin - 1] = lab[1];
    printf("%-14s %9s %9s %9s %3s %7s %8s %8s %8s  %s\n", "input", "in B", "optipng", "ours",
           "eff", "ratio", "t_opti", "t_ours", "speedup", "chosen");
    double sum_ratio = 0, t_o = 0, t_u = 0;
    int rows = 0;
    for (int i = 0; i < nin; i++) {
        Row r = {0};
        const char *base = strrchr(ins[i], '/');
        r.name = base ? base + 1 : ins[i];
        r.in = file_size(ins[i]);
        char out_o[1024], out_u[1024];
        snprintf(out_o, sizeof out_o, "%s/optipng_%s", dir, r.name);
        for (int e = 0; e < ne; e++) {
            snprintf(out_u, sizeof out_u, "%s/ours%d_%s", dir, efforts[e], r.name);
            /* optipng and ours in turn, rounds times: the median of the
             * per-round time ratios (the sizes are the same every round) */
            double to[MAX_ROUNDS], tu[MAX_ROUNDS], q[MAX_ROUNDS];
            for (int k = 0; k < rounds; k++) {
                run_optipng(ins[i], out_o, &r);
                run_ours(&ctx, ins[i], out_u, efforts[e], &r);
                to[k] = r.t_opti;
                tu[k] = r.t_ours;
                q[k] = r.t_opti / r.t_ours;
            }
            r.t_opti = median(to, rounds);
            r.t_ours = median(tu, rounds);
            r.speedup = median(q, rounds);
            print_row(&r, efforts[e]);
            if (e == 0) {
                sum_ratio += (double)r.ours / (double)r.opti;
                t_o += r.t_opti;
                t_u += r.t_ours;
                rows++;
            }
        }
    }
    printf("mean size ratio (ours/optipng, effort %d): %.4f; total time optipng %.2f s, "
           "ours %.2f s (%.1fx faster; medians of %d rounds)\n",
           efforts[0], sum_ratio / rows, t_o, t_u, t_o / t_u, rounds);
    free(ins);
    return 0;
}
