/* bench_filters: our filters and adjustments (runtime/filter, runtime/adjust,
 * runtime/resample) against ImageMagick 6 (`convert-im6.q16`) and libvips
 * (`vips`) on a 4000x3000 photo, in one run; prints ms and ratios.
 *
 * Usage: bench_filters DIR [RUNS]
 *   DIR holds big.png (the photo), big.mpc/big.cache (ImageMagick's
 *   uncompressed copy), big.v (vips's), sharpen.mat; run.sh makes them.
 *
 * What is timed (CPU time, user + system, so that the shared machine's load
 * matters less than it would for wall time):
 *   ours   the library call on an RGBA8 image already in memory (in place;
 *          resize returns a new image), one thread, excluding file I/O; the
 *          image is restored from a copy (untimed) before each run;
 *   IM     `convert-im6.q16 -limit thread 1 big.mpc OP out.mpc` (and
 *          MAGICK_THREAD_LIMIT=1) minus the same command without OP;
 *   vips   `vips OP big.v out.v ...` with VIPS_CONCURRENCY=1 minus
 *          `vips copy big.v out.v`;
 *   each anchor run follows a run of its baseline.
 * Each round runs ours, then IM, then vips; the ratios are the medians of
 * the per-round ratios over RUNS rounds (default 3) of the whole
 * process (anchors) or of the call (ours). The anchors read and write their
 * uncompressed formats, so the subtraction removes start-up and I/O. */
#include "image/adjust.h"
#include "image/filter.h"
#include "codec/png_io.h"
#include "image/resample.h"

#include "../median.h"
#include <fcntl.h>
#include <png.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

/* CPU time of this process (our side is single-threaded). CPU time rather
 * than wall time keeps the numbers usable on the shared, busy machine. */
static double cpu_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static double tv_ms(struct timeval t)
{
    return (double)t.tv_sec * 1e3 + (double)t.tv_usec * 1e-3;
}

/* {====== Running the anchors ======} */

/* Run argv (NULL-terminated) with stdout to /dev/null; its CPU time (user +
 * system, all threads) in ms, or -1 on failure. */
static double run_cmd(char *const argv[])
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    int rc = posix_spawnp(&pid, argv[0], &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1;
    int st;
    struct rusage ru;
    if (wait4(pid, &st, 0, &ru) < 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
        return -1;
    return tv_ms(ru.ru_utime) + tv_ms(ru.ru_stime);
}

/* Split cmd (a copy in buf) on spaces into argv. */
static void split(const char *cmd, char *buf, size_t size, char **argv)
{
    snprintf(buf, size, "%s", cmd);
    int n = 0;
    for (char *tok = strtok(buf, " "); tok && n < 31; tok = strtok(NULL, " "))
        argv[n++] = tok;
    argv[n] = NULL;
}

/* Minimum over runs of a command given as one string. */
static double time_cmd(const char *cmd, int runs)
{
    char buf[1024], *argv[32];
    split(cmd, buf, sizeof buf, argv);
    double best = -1;
    for (int r = 0; r < runs; r++) {
        double t = run_cmd(argv);
        if (t < 0)
            return -1;
        best = best < 0 || t < best ? t : best;
    }
    return best;
}

/* One run of the anchor's cmd right after one of its baseline: the
 * difference in CPU ms (0.1 when lost in the baseline's noise), -1 on
 * failure. */
static double anchor_once(const char *cmd, const char *base)
{
    char b1[1024], b2[1024], *a1[32], *a2[32];
    split(cmd, b1, sizeof b1, a1);
    split(base, b2, sizeof b2, a2);
    double tb = run_cmd(a2), t = run_cmd(a1);
    if (t < 0 || tb < 0)
        return -1;
    return t - tb > 0.1 ? t - tb : 0.1;
}

/* {====== Our side ======} */

typedef enum { OP_GAUSS2, OP_GAUSS20, OP_GRAY, OP_SHARPEN, OP_LEVELS, OP_RESIZE, OP_N } Op;

static const char *const op_names[OP_N] = {"gaussian blur sigma 2", "gaussian blur sigma 20",
                                           "grayscale (Rec.709)",   "3x3 sharpen",
                                           "levels 10%,90%,1.2",    "resize to 50% (Lanczos-3)"};

/* The anchors' commands for each operation (IM, vips). */
static const char *const im_cmd[OP_N] = {
    "-blur 0x2", "-blur 0x20", "-colorspace Gray",
    "-morphology Convolve 3x3:0,-1,0,-1,5,-1,0,-1,0", "-level 10%,90%,1.2", "-resize 50%"};
static const char *const vips_cmd[OP_N] = {
    "vips gaussblur big.v out.v 2", "vips gaussblur big.v out.v 20",
    "vips colourspace big.v out.v b-w", "vips conv big.v out.v sharpen.mat --precision integer",
    "vips maplut big.v out.v lut.v", "vips resize big.v out.v 0.5"};

static void levels_params(AdjLevels *p)
{
    adj_levels_defaults(p);
    p->chan[ADJ_MASTER].in_black = 0.10 * 255;
    p->chan[ADJ_MASTER].in_white = 0.90 * 255;
    p->chan[ADJ_MASTER].gamma = 1.2;
}

/* One run of op on img (restored by the caller); ms, or -1 on error. */
static double ours_once(RsCtx *ctx, RsImage *img, Op op)
{
    AdjLevels lv;
    levels_params(&lv);
    double t0 = cpu_ms();
    int rc = RS_OK;
    RsImage *out = NULL;
    switch (op) {
    case OP_GAUSS2: rc = flt_gaussian(ctx, img, NULL, 2, FLT_EDGE_CLAMP); break;
    case OP_GAUSS20: rc = flt_gaussian(ctx, img, NULL, 20, FLT_EDGE_CLAMP); break;
    case OP_GRAY: rc = adj_grayscale(ctx, img, NULL, ADJ_GRAY_REC709); break;
    case OP_SHARPEN: rc = flt_sharpen(ctx, img, NULL, 1, FLT_EDGE_CLAMP); break;
    case OP_LEVELS: rc = adj_levels(ctx, img, NULL, &lv); break;
    default:
        out = img_resize(ctx, img, img->w / 2, img->h / 2, IMG_RS_LANCZOS3);
        rc = out ? RS_OK : RS_ERR;
        break;
    }
    double t = cpu_ms() - t0;
    rs_image_free(ctx, out);
    if (rc != RS_OK) {
        fprintf(stderr, "bench_filters: %s: %s\n", op_names[op], ctx->err);
        return -1;
    }
    return t;
}

/* One run of op on a fresh copy of src. */
static double ours(RsCtx *ctx, const RsImage *src, RsImage *work, Op op)
{
    memcpy(work->px, src->px, src->stride * (size_t)src->h);
    return ours_once(ctx, work, op);
}

/* {====== Set-up ======} */

static RsImage *load_png(RsCtx *ctx, const char *path)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path))
        return NULL;
    pi.format = PNG_FORMAT_RGBA;
    RsImage *im = rs_image_new(ctx, (int)pi.width, (int)pi.height, NULL);
    if (!im || !png_image_finish_read(&pi, NULL, im->px, (png_int_32)im->stride, NULL)) {
        rs_image_free(ctx, im);
        return NULL;
    }
    return im;
}

/* The levels table as a 256x1 gray PNG, for `vips maplut`. */
static int write_lut(RsCtx *ctx, const char *dir)
{
    AdjLevels lv;
    uint8_t lut[3][256];
    levels_params(&lv);
    if (adj_levels_lut(ctx, &lv, lut) != RS_OK)
        return RS_ERR;
    RsImage *im = rs_image_new(ctx, 256, 1, NULL);
    if (!im)
        return RS_ERR;
    for (int i = 0; i < 256; i++) {
        uint8_t *p = rs_px(im, i, 0);
        p[0] = p[1] = p[2] = lut[0][i];
        p[3] = 255;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/lut.png", dir);
    PngSaveOpts o = {PNG_GRAY, -1};
    int rc = png_save(ctx, path, im, &o);
    rs_image_free(ctx, im);
    return rc;
}

static void print_ratio(double a, double b)
{
    if (a > 0 && b > 0)
        printf(" %8.2f", a / b);
    else
        printf(" %8s", "n/a");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_filters DIR [RUNS]\n");
        return 64;
    }
    int runs = argc > 2 ? atoi(argv[2]) : 3;
    if (chdir(argv[1]) != 0) {
        fprintf(stderr, "bench_filters: cannot enter %s\n", argv[1]);
        return 1;
    }
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *src = load_png(&ctx, "big.png"), *work = src ? rs_image_clone(&ctx, src) : NULL;
    if (!work || write_lut(&ctx, ".") != RS_OK) {
        fprintf(stderr, "bench_filters: cannot load big.png or write the LUT\n");
        return 1;
    }
    time_cmd("vips copy lut.png lut.v", 1);
    setenv("MAGICK_THREAD_LIMIT", "1", 1);
    setenv("VIPS_CONCURRENCY", "1", 1);
    const char *im = "convert-im6.q16 -limit thread 1 big.mpc";
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s out.mpc", im);
    double im_base = time_cmd(cmd, runs);
    double vips_base = time_cmd("vips copy big.v out.v", runs);
    printf("image %dx%d RGBA (anchors: RGB), CPU ms, %d rounds (ours, IM, vips in turn), "
           "medians; one thread\n", src->w, src->h, runs);
    printf("anchor baselines (start-up + uncompressed I/O, subtracted run by run; here): "
           "IM %.1f ms, vips %.1f ms\n", im_base, vips_base);
    printf("%-27s %9s %9s %9s %8s %8s\n", "operation", "ours ms", "IM ms", "vips ms", "ours/IM",
           "ours/vips");
    enum { MAXR = 64 };
    runs = runs < 1 ? 1 : runs > MAXR ? MAXR : runs;
    for (int op = 0; op < OP_N; op++) {
        char base[1024];
        snprintf(cmd, sizeof cmd, "%s %s out.mpc", im, im_cmd[op]);
        snprintf(base, sizeof base, "%s out.mpc", im);
        double o[MAXR], ti[MAXR], tv[MAXR], ri[MAXR], rv[MAXR];
        int ok = 1;
        for (int r = 0; r < runs && ok; r++) { /* ours, IM, vips, ours, IM, vips, ... */
            o[r] = ours(&ctx, src, work, (Op)op);
            ti[r] = anchor_once(cmd, base);
            tv[r] = anchor_once(vips_cmd[op], "vips copy big.v out.v");
            ok = o[r] > 0 && ti[r] > 0 && tv[r] > 0;
            ri[r] = o[r] / ti[r];
            rv[r] = o[r] / tv[r];
        }
        if (!ok) {
            printf("%-27s failed\n", op_names[op]);
            continue;
        }
        /* the medians of the per-round ratios, beside the medians of the times */
        printf("%-27s %9.1f %9.1f %9.1f", op_names[op], median(o, runs), median(ti, runs),
               median(tv, runs));
        print_ratio(median(ri, runs), 1);
        print_ratio(median(rv, runs), 1);
        printf("\n");
        fflush(stdout);
    }
    rs_image_free(&ctx, src);
    rs_image_free(&ctx, work);
    return 0;
}
