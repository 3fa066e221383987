/* bench_quantize: our 256-colour quantizer against pngquant 256 on the shared
 * photos, one run, printing sizes (after optipng -o2 on both), PSNR against
 * the original (ImageMagick `compare -metric PSNR` and our qz_psnr), times
 * and ratios. Usage: bench_quantize OUTDIR IMAGE.png...   (see README.md) */
#include "codec/quantize.h"

#include "../median.h"
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

static RsImage *load_png(RsCtx *ctx, const char *path)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path))
        return NULL;
    im.format = PNG_FORMAT_RGBA;
    RsImage *img = rs_image_new(ctx, (int)im.width, (int)im.height, NULL);
    if (!img || !png_image_finish_read(&im, NULL, img->px, (png_int_32)img->stride, NULL))
        return NULL;
    return img;
}

/* Palette PNG at zlib level 9 (tRNS only when some entry is not opaque). */
static int save_indexed(const char *path, const RsIndexed *ix)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fclose(f);
        return -1;
    }
    png_init_io(png, f);
    png_set_compression_level(png, 9);
    int bits = ix->ncolors <= 2 ? 1 : ix->ncolors <= 4 ? 2 : ix->ncolors <= 16 ? 4 : 8;
    png_set_IHDR(png, info, (png_uint_32)ix->w, (png_uint_32)ix->h, bits, PNG_COLOR_TYPE_PALETTE,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_color pal[256];
    png_byte trns[256];
    int ntrns = 0;
    for (int i = 0; i < ix->ncolors; i++) {
        pal[i].red = ix->pal[i][0];
        pal[i].green = ix->pal[i][1];
        pal[i].blue = ix->pal[i][2];
        trns[i] = ix->pal[i][3];
        if (trns[i] != 255)
            ntrns = i + 1;
    }
    png_set_PLTE(png, info, pal, ix->ncolors);
    if (ntrns)
        png_set_tRNS(png, info, trns, ntrns, NULL);
    png_write_info(png, info);
    png_set_packing(png);
    for (int y = 0; y < ix->h; y++)
        png_write_row(png, ix->px + (size_t)y * ix->w);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
    return 0;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Run a shell command and return its wall time in seconds (-1 on failure). */
static double run(const char *cmd)
{
    double t0 = now();
    int rc = system(cmd);
    return rc == 0 ? now() - t0 : -1;
}

/* PSNR by ImageMagick's compare (it prints to stderr). */
static double im_psnr(const char *a, const char *b)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "compare -metric PSNR '%s' '%s' null: 2>&1", a, b);
    FILE *p = popen(cmd, "r");
    if (!p)
        return -1;
    char buf[256] = "";
    if (!fgets(buf, sizeof buf, p))
        buf[0] = 0;
    pclose(p);
    if (strncmp(buf, "inf", 3) == 0)
        return 1e9;
    return atof(buf);
}

static double our_psnr(RsCtx *ctx, const RsImage *orig, const char *path)
{
    RsImage *b = load_png(ctx, path);
    double v = b ? qz_psnr(orig, b) : -1;
    rs_image_free(ctx, b);
    return v;
}

/* optipng -o2 in place on a copy; returns the optimized size. */
static long optimize(const char *in, const char *out)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "rm -f '%s' && optipng -quiet -o2 -out '%s' '%s'", out, out, in);
    return run(cmd) >= 0 ? file_size(out) : -1;
}

typedef struct Row {
    const char *name;
    double secs, qsecs; /* wall time end to end; of the quantization alone (ours) */
    long size, osize;
    double psnr_im, psnr_ours;
} Row;

static void report(const Row *r)
{
    printf("  %-28s %7.1f ms", r->name, r->secs * 1000);
    if (r->qsecs > 0)
        printf(" (quantize %5.1f)", r->qsecs * 1000);
    else
        printf("                 ");
    printf(" %8ld B %8ld B after optipng -o2  PSNR %6.2f dB (IM compare) %6.2f dB (qz_psnr)\n",
           r->size, r->osize, r->psnr_im, r->psnr_ours);
}

static void measure(RsCtx *ctx, const RsImage *orig, const char *src, const char *out,
                    const char *outopt, Row *r)
{
    r->size = file_size(out);
    r->osize = optimize(out, outopt);
    r->psnr_im = im_psnr(src, outopt);
    r->psnr_ours = our_psnr(ctx, orig, outopt);
}

static int bench_one(RsCtx *ctx, const char *dir, const char *src)
{
    const char *base = strrchr(src, '/') ? strrchr(src, '/') + 1 : src;
    char tag[256];
    snprintf(tag, sizeof tag, "%.*s", (int)(strcspn(base, ".")), base);
    RsImage *img = load_png(ctx, src);
    if (!img) {
        fprintf(stderr, "cannot load %s\n", src);
        return 1;
    }
    printf("%s (%dx%d)\n", base, img->w, img->h);
    static const struct {
        const char *name, *tag;
        QzDither d;
    } ours[] = {{"ours 256, no dither", "none", QZ_DITHER_NONE},
                {"ours 256, Floyd-Steinberg", "fs", QZ_DITHER_FS},
                {"ours 256, ordered", "ord", QZ_DITHER_ORDERED}};
    Row rows[6];
    char out[1024], outopt[1024], cmd[4096];
    /* ours and pngquant in turn, ROUNDS times (default 3): the times are
     * medians and the time ratios the medians of the per-round ratios */
    const char *re = getenv("ROUNDS");
    int rounds = re ? atoi(re) : 3;
    rounds = rounds < 1 ? 1 : rounds > 16 ? 16 : rounds;
    double t[6][16], q[3][16];
    for (int k = 0; k < rounds; k++) {
    for (int i = 0; i < 3; i++) {
        snprintf(out, sizeof out, "%s/%s_qz_%s.png", dir, tag, ours[i].tag);
        snprintf(outopt, sizeof outopt, "%s/%s_qz_%s_opt.png", dir, tag, ours[i].tag);
        double t0 = now(); /* end to end, as pngquant: decode, quantize, write */
        RsImage *in = load_png(ctx, src);
        double t1 = now();
        RsIndexed *ix = in ? qz_quantize(ctx, in, 256, ours[i].d) : NULL;
        double t2 = now();
        if (!ix || save_indexed(out, ix) != 0) {
            fprintf(stderr, "quantize failed: %s\n", ctx->err);
            return 1;
        }
        t[i][k] = now() - t0;
        q[i][k] = t2 - t1;
        rs_indexed_free(ctx, ix);
        rs_image_free(ctx, in);
        rows[i].name = ours[i].name;
        if (k == 0)
            measure(ctx, img, src, out, outopt, &rows[i]);
    }
    static const struct {
        const char *name, *tag, *args;
    } pq[] = {{"pngquant 256 (default, FS)", "pq", ""},
              {"pngquant 256 --nofs", "pqnofs", "--nofs"},
              {"pngquant 256, 1 thread", "pq1", "OMP_NUM_THREADS=1"}};
    for (int i = 0; i < 3; i++) {
        snprintf(out, sizeof out, "%s/%s_%s.png", dir, tag, pq[i].tag);
        snprintf(outopt, sizeof outopt, "%s/%s_%s_opt.png", dir, tag, pq[i].tag);
        if (i == 2)
            snprintf(cmd, sizeof cmd, "%s pngquant 256 --force --output '%s' '%s'", pq[i].args,
                     out, src);
        else
            snprintf(cmd, sizeof cmd, "pngquant 256 %s --force --output '%s' '%s'", pq[i].args,
                     out, src);
        t[3 + i][k] = run(cmd);
        rows[3 + i].qsecs = 0;
        rows[3 + i].name = pq[i].name;
        if (k == 0)
            measure(ctx, img, src, out, outopt, &rows[3 + i]);
    }
    }
    /* per-round ratios: none/pq, fs/pq, none/nofs, none/pq1, fs/pq1 */
    static const int pairs[5][2] = {{0, 3}, {1, 3}, {0, 4}, {0, 5}, {1, 5}};
    double ratio[5], tmp[16];
    for (int j = 0; j < 5; j++) {
        for (int k = 0; k < rounds; k++)
            tmp[k] = t[pairs[j][0]][k] / t[pairs[j][1]][k];
        ratio[j] = median(tmp, rounds);
    }
    for (int i = 0; i < 6; i++) {
        rows[i].secs = median(t[i], rounds);
        rows[i].qsecs = i < 3 ? median(q[i], rounds) : 0;
        report(&rows[i]);
    }
    printf("  ratios vs pngquant default: none size %.3f, dPSNR %+.2f dB, time %.2fx; "
           "fs size %.3f, dPSNR %+.2f dB, time %.2fx\n",
           (double)rows[0].osize / rows[3].osize, rows[0].psnr_im - rows[3].psnr_im, ratio[0],
           (double)rows[1].osize / rows[3].osize, rows[1].psnr_im - rows[3].psnr_im, ratio[1]);
    printf("  ratios vs pngquant --nofs:  none size %.3f, dPSNR %+.2f dB, time %.2fx\n",
           (double)rows[0].osize / rows[4].osize, rows[0].psnr_im - rows[4].psnr_im, ratio[2]);
    printf("  time vs pngquant 1 thread:  none %.2fx, fs %.2fx (medians of %d rounds)\n",
           ratio[3], ratio[4], rounds);
    rs_image_free(ctx, img);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s OUTDIR IMAGE.png...\n", argv[0]);
        return 2;
    }
    RsCtx ctx;
    rs_ctx_init(&ctx);
    int rc = 0;
    for (int i = 2; i < argc; i++)
        rc |= bench_one(&ctx, argv[1], argv[i]);
    return rc;
}
