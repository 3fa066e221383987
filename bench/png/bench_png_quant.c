/* bench_png_quant: the 256-colour side of the web-images benchmark. Our
 * save(..., colors: 256) — qz_quantize (median cut + k-means, no dither)
 * written by png_opt_save_colors, at the plain effort (0) and with
 * optimize: true (effort 2) — against `pngquant 256` followed by
 * `optipng -o7`, on the same inputs, in one run: file sizes, PSNR against
 * the original (qz_psnr on the decoded files), times and ratios.
 *
 * Usage: bench_png_quant OUTDIR FILE.png...
 *   Each tool runs once per input. Our time covers load + quantize + encode
 *   + write; pngquant's and optipng's are their whole processes. */
#include "core/image.h"
#include "codec/load.h"
#include "codec/png_opt.h"
#include "codec/quantize.h"

#include <math.h>
#include <stdbool.h>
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

static RsIndexed *quantize_cb(RsCtx *ctx, void *ud, const RsImage *img, int n)
{
    (void)ud;
    return qz_quantize(ctx, img, n, QZ_DITHER_NONE);
}

/* PSNR of the PNG at path against the original pixels, or -1. */
static double psnr_of(RsCtx *ctx, const RsImage *orig, const char *path)
{
    RsImage *back = img_load_file(ctx, path, NULL);
    double p = back ? qz_psnr(orig, back) : -1;
    rs_image_free(ctx, back);
    return p;
}

typedef struct Side {
    long bytes;
    double secs, psnr;
} Side;

static void run_ours(RsCtx *ctx, const char *in, const char *out, int effort, Side *s)
{
    PngOptOpts o = {effort};
    double t0 = now();
    RsImage *im = img_load_file(ctx, in, NULL);
    int rc = im ? png_opt_save_colors(ctx, out, im, 256, quantize_cb, NULL, &o, NULL) : RS_ERR;
    s->secs = now() - t0;
    if (rc != RS_OK)
        fprintf(stderr, "ours failed on %s: %s\n", in, ctx->err);
    s->bytes = rc == RS_OK ? file_size(out) : -1;
    s->psnr = im && rc == RS_OK ? psnr_of(ctx, im, out) : -1;
    rs_image_free(ctx, im);
}

/* pngquant 256 (its default: Floyd-Steinberg dithering, or --nofs), then
 * optipng -o7 on its output. */
static void run_pngquant(RsCtx *ctx, const char *in, const char *out, bool nofs, Side *s)
{
    char cmd[4096];
    remove(out);
    snprintf(cmd, sizeof cmd,
             "pngquant %s --force --output '%s' 256 '%s' && optipng -quiet -o7 '%s'",
             nofs ? "--nofs" : "", out, in, out);
    double t0 = now();
    int rc = system(cmd);
    s->secs = now() - t0;
    s->bytes = rc == 0 ? file_size(out) : -1;
    RsImage *im = img_load_file(ctx, in, NULL);
    s->psnr = im && rc == 0 ? psnr_of(ctx, im, out) : -1;
    rs_image_free(ctx, im);
}

static void print_side(const char *name, const char *who, const Side *s)
{
    printf("%-14s %-22s %9ld %8.2f %8.3f\n", name, who, s->bytes, s->psnr, s->secs);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: bench_png_quant OUTDIR FILE.png...\n");
        return 64;
    }
    const char *dir = argv[1];
    RsCtx ctx;
    rs_ctx_init(&ctx);
    printf("%-14s %-22s %9s %8s %8s\n", "input", "tool", "bytes", "PSNR dB", "time s");
    double r_size = 0, r_psnr = 0, t_q = 0, t_u = 0;
    int n = 0, np = 0;
    for (int i = 2; i < argc; i++) {
        const char *base = strrchr(argv[i], '/');
        base = base ? base + 1 : argv[i];
        char o0[1024], o2[1024], pq[1024], pqn[1024];
        snprintf(o0, sizeof o0, "%s/q_ours0_%s", dir, base);
        snprintf(o2, sizeof o2, "%s/q_ours2_%s", dir, base);
        snprintf(pq, sizeof pq, "%s/q_pngquant_%s", dir, base);
        snprintf(pqn, sizeof pqn, "%s/q_pngquant_nofs_%s", dir, base);
        Side u0, u2, q, qn;
        run_ours(&ctx, argv[i], o0, 0, &u0);
        run_ours(&ctx, argv[i], o2, PNG_OPT_DEFAULT, &u2);
        run_pngquant(&ctx, argv[i], pq, false, &q);
        run_pngquant(&ctx, argv[i], pqn, true, &qn);
        print_side(base, "ours colors:256", &u0);
        print_side(base, "ours + optimize:true", &u2);
        print_side(base, "pngquant 256+optipng", &q);
        print_side(base, "pngquant --nofs+opti", &qn);
        double dq = u2.psnr - q.psnr, dn = u2.psnr - qn.psnr;
        bool exact = isinf(u2.psnr) && isinf(q.psnr);
        printf("%-14s ours(optimize) vs pngquant: size %.3f, PSNR %+.2f dB, time %.2fx; "
               "vs --nofs: size %.3f, PSNR %+.2f dB%s\n",
               base, (double)u2.bytes / (double)q.bytes, exact ? 0.0 : dq, q.secs / u2.secs,
               (double)u2.bytes / (double)qn.bytes, exact ? 0.0 : dn,
               isinf(u2.psnr) ? " (ours lossless)" : "");
        r_size += (double)u2.bytes / (double)q.bytes;
        if (!isinf(dq) && !isnan(dq)) {
            r_psnr += dq;
            np++;
        }
        t_q += q.secs;
        t_u += u2.secs;
        n++;
    }
    printf("mean over %d inputs, ours (optimize: true) vs pngquant 256 + optipng -o7: size ratio "
           "%.3f; PSNR %+.2f dB (mean over the %d inputs where both are lossy); total time "
           "pngquant+optipng %.2f s, ours %.2f s (%.1fx faster)\n",
           n, r_size / n, np ? r_psnr / np : 0.0, np, t_q, t_u, t_q / t_u);
    return 0;
}
