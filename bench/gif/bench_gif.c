/* bench_gif: a 120-frame 320x240 animation (three solid shapes moving and
 * rotating over a crop of the coffee photo). Writes the frames as PNGs and
 * two unoptimized GIFs (full frames), then in one run measures:
 *   - our encoder (GIF_PAL_AUTO, no dither): size, time (PNG decode + encode);
 *   - gifsicle -O3 on (a) ImageMagick's unoptimized GIF (per-frame palettes)
 *     and (b) an unoptimized GIF with our palette on every full frame;
 *   - ImageMagick `convert -delay 4 -loop 0 frames/[*].png out.gif`: time;
 * and the mean PSNR of every decoded GIF against the true-colour frames.
 * Usage: bench_gif OUTDIR PHOTO.png   (see README.md) */
#include "codec/gif_enc.h"
#include "codec/png_io.h"

#include "../median.h"
#include <gif_lib.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define W 320
#define H 240
#define N 120

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

static long fsize(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static double run(const char *cmd)
{
    double t0 = now();
    int rc = system(cmd);
    return rc == 0 ? now() - t0 : -1;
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

/* {====== The animation ======} */

static void set(RsImage *im, int x, int y, const uint8_t *c)
{
    if (x >= 0 && y >= 0 && x < im->w && y < im->h)
        memcpy(rs_px(im, x, y), c, 4);
}

/* Convex polygon (n vertices, counter-clockwise or clockwise) sampled at
 * pixel centres. */
static void poly(RsImage *im, const double *px, const double *py, int n, const uint8_t *c)
{
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int i = 0; i < n; i++) {
        x0 = fmin(x0, px[i]), x1 = fmax(x1, px[i]), y0 = fmin(y0, py[i]), y1 = fmax(y1, py[i]);
    }
    for (int y = (int)floor(y0); y <= (int)ceil(y1); y++)
        for (int x = (int)floor(x0); x <= (int)ceil(x1); x++) {
            double sx = x + 0.5, sy = y + 0.5;
            int pos = 0, neg = 0;
            for (int i = 0; i < n; i++) {
                int j = (i + 1) % n;
                double cr = (px[j] - px[i]) * (sy - py[i]) - (py[j] - py[i]) * (sx - px[i]);
                pos += cr > 0, neg += cr < 0;
            }
            if (pos == 0 || neg == 0)
                set(im, x, y, c);
        }
}

static void regular(RsImage *im, double cx, double cy, double r, int n, double deg,
                    const uint8_t *c)
{
    double px[8], py[8];
    for (int i = 0; i < n; i++) {
        double a = (deg + 360.0 * i / n) * M_PI / 180.0;
        px[i] = cx + r * cos(a);
        py[i] = cy + r * sin(a);
    }
    poly(im, px, py, n, c);
}

static void disc(RsImage *im, double cx, double cy, double r, const uint8_t *c)
{
    for (int y = (int)(cy - r); y <= (int)(cy + r) + 1; y++)
        for (int x = (int)(cx - r); x <= (int)(cx + r) + 1; x++)
            if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r)
                set(im, x, y, c);
}

static void make_frame(const RsImage *bg, RsImage *f, int i)
{
    static const uint8_t orange[4] = {255, 140, 0, 255}, blue[4] = {30, 144, 255, 255},
                         red[4] = {220, 20, 60, 255}, white[4] = {250, 250, 250, 255};
    double t = (double)i / N;
    for (int y = 0; y < H; y++)
        memcpy(rs_px(f, 0, y), rs_px(bg, 140, 80 + y), W * 4);
    regular(f, 160, 120, 70, 4, 360 * t, orange);
    regular(f, 160, 120, 25, 4, -720 * t, white);
    disc(f, 30 + 260 * t, 200, 20, blue);
    regular(f, 70, 60, 40, 3, -360 * t, red);
}

/* {====== A reference decoder: composed frames, PSNR against the sources ======} */

typedef struct Frames {
    RsImage *f[N];
} Frames;

static double gif_psnr(RsCtx *ctx, const char *path, const Frames *src, int *nframes)
{
    int err;
    GifFileType *g = DGifOpenFileName(path, &err);
    if (!g)
        return -1;
    RsImage *scr = rs_image_new(ctx, W, H, NULL), *saved = rs_image_new(ctx, W, H, NULL);
    GraphicsControlBlock gcb = {0, false, 0, -1};
    GifRecordType t;
    double sum = 0;
    int n = 0;
    uint8_t row[W];
    do {
        if (DGifGetRecordType(g, &t) == GIF_ERROR)
            break;
        if (t == EXTENSION_RECORD_TYPE) {
            int code;
            GifByteType *ext;
            DGifGetExtension(g, &code, &ext);
            if (code == GRAPHICS_EXT_FUNC_CODE && ext)
                DGifExtensionToGCB(ext[0], ext + 1, &gcb);
            while (ext && DGifGetExtensionNext(g, &ext) == GIF_OK && ext)
                ;
        } else if (t == IMAGE_DESC_RECORD_TYPE) {
            DGifGetImageDesc(g);
            GifImageDesc *im = &g->Image;
            ColorMapObject *map = im->ColorMap ? im->ColorMap : g->SColorMap;
            memcpy(saved->px, scr->px, (size_t)W * H * 4);
            for (int y = 0; y < im->Height; y++) {
                DGifGetLine(g, row, im->Width);
                for (int x = 0; x < im->Width; x++)
                    if (row[x] != gcb.TransparentColor) {
                        GifColorType c = map->Colors[row[x]];
                        uint8_t v[4] = {c.Red, c.Green, c.Blue, 255};
                        memcpy(rs_px(scr, im->Left + x, im->Top + y), v, 4);
                    }
            }
            if (n < N)
                sum += qz_psnr(src->f[n], scr);
            n++;
            if (gcb.DisposalMode == DISPOSE_BACKGROUND)
                for (int y = 0; y < im->Height; y++)
                    memset(rs_px(scr, im->Left, im->Top + y), 0, (size_t)im->Width * 4);
            else if (gcb.DisposalMode == DISPOSE_PREVIOUS)
                memcpy(scr->px, saved->px, (size_t)W * H * 4);
            gcb = (GraphicsControlBlock){0, false, 0, -1};
        }
    } while (t != TERMINATE_RECORD_TYPE);
    DGifCloseFile(g, &err);
    rs_image_free(ctx, scr);
    rs_image_free(ctx, saved);
    *nframes = n;
    return n ? sum / n : -1;
}

/* {====== Unoptimized GIF with one palette repeated as every frame's local table ======} */

static int write_unoptimized(RsCtx *ctx, const char *path, const Frames *fr)
{
    QzHist *h = qz_hist_new(ctx);
    for (int i = 0; i < N; i++)
        qz_hist_add(ctx, h, fr->f[i]);
    QzPalette p;
    if (qz_palette_reserve(ctx, h, 256, &p) != RS_OK)
        return -1;
    qz_hist_free(ctx, h);
    GifColorType cols[256] = {{0, 0, 0}};
    for (int i = 0; i < p.n; i++)
        cols[i] = (GifColorType){p.rgba[i][0], p.rgba[i][1], p.rgba[i][2]};
    ColorMapObject *map = GifMakeMapObject(256, cols);
    int err;
    GifFileType *g = EGifOpenFileName(path, false, &err);
    EGifSetGifVersion(g, true);
    EGifPutScreenDesc(g, W, H, 8, 0, NULL);
    unsigned char loop[3] = {1, 0, 0};
    EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE);
    EGifPutExtensionBlock(g, 11, "NETSCAPE2.0");
    EGifPutExtensionBlock(g, 3, loop);
    EGifPutExtensionTrailer(g);
    for (int i = 0; i < N; i++) {
        RsIndexed *ix = qz_remap(ctx, fr->f[i], &p, QZ_DITHER_NONE);
        GraphicsControlBlock gcb = {DISPOSE_DO_NOT, false, 4, NO_TRANSPARENT_COLOR};
        GifByteType ext[4];
        EGifGCBToExtension(&gcb, ext);
        EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, ext);
        EGifPutImageDesc(g, 0, 0, W, H, false, map);
        for (int y = 0; y < H; y++)
            EGifPutLine(g, ix->px + (size_t)y * W, W);
        rs_indexed_free(ctx, ix);
    }
    GifFreeMapObject(map);
    return EGifCloseFile(g, &err) == GIF_OK ? 0 : -1;
}

/* Our encoder from the PNG files (decode included), or from memory. */
static double encode_ours(RsCtx *ctx, const char *dir, const char *out, const Frames *mem)
{
    double t0 = now();
    GifEnc *e = gif_enc_open(ctx, out, W, H, &(GifEncOpts){.loop = 0});
    for (int i = 0; e && i < N; i++) {
        char p[1024];
        snprintf(p, sizeof p, "%s/frames/frame_%03d.png", dir, i);
        RsImage *f = mem ? mem->f[i] : load_png(ctx, p);
        if (!f || gif_enc_add_frame(e, f, 4) != RS_OK)
            return -1;
        if (!mem)
            rs_image_free(ctx, f);
    }
    if (!e || gif_enc_close(e) != RS_OK) {
        fprintf(stderr, "encode failed: %s\n", ctx->err);
        return -1;
    }
    return now() - t0;
}

static void row(const char *name, const char *path, double secs, RsCtx *ctx, const Frames *fr)
{
    int n = 0;
    double ps = gif_psnr(ctx, path, fr, &n);
    printf("  %-44s %9ld B  %8.1f ms  %3d frames  mean PSNR %.2f dB\n", name, fsize(path),
           secs * 1000, n, ps);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s OUTDIR PHOTO.png\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *bg = load_png(&ctx, argv[2]);
    if (!bg || bg->w < 140 + W || bg->h < 80 + H) {
        fprintf(stderr, "cannot use %s (needs at least 460x320)\n", argv[2]);
        return 1;
    }
    char p[1024], q[1024], cmd[4096];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s/frames' && rm -f '%s'/frames/*.png", dir, dir);
    run(cmd);
    Frames fr;
    for (int i = 0; i < N; i++) {
        fr.f[i] = rs_image_new(&ctx, W, H, NULL);
        make_frame(bg, fr.f[i], i);
        snprintf(p, sizeof p, "%s/frames/frame_%03d.png", dir, i);
        png_save(&ctx, p, fr.f[i], NULL);
    }
    printf("%d frames %dx%d over a crop of %s\n", N, W, H, argv[2]);
    /* ours (from the PNGs) and ImageMagick in turn, ROUNDS times (default
     * 3): the medians, and the median of the per-round ratios */
    const char *re = getenv("ROUNDS");
    int rounds = re ? atoi(re) : 3;
    rounds = rounds < 1 ? 1 : rounds > 16 ? 16 : rounds;
    double to[16], ti[16], tr[16];
    snprintf(p, sizeof p, "%s/ours.gif", dir);
    snprintf(cmd, sizeof cmd, "convert -delay 4 -loop 0 '%s'/frames/*.png '%s/im.gif'", dir, dir);
    for (int k = 0; k < rounds; k++) {
        to[k] = encode_ours(&ctx, dir, p, NULL);
        ti[k] = run(cmd);
        tr[k] = to[k] / ti[k];
    }
    double t_ours = median(to, rounds), t_im = median(ti, rounds), ratio = median(tr, rounds);
    snprintf(q, sizeof q, "%s/ours_mem.gif", dir);
    double t_mem = encode_ours(&ctx, dir, q, &fr);
    snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", p, q);
    int same = run(cmd) >= 0;
    snprintf(cmd, sizeof cmd, "gifsicle -O3 '%s/im.gif' -o '%s/gs_im.gif'", dir, dir);
    double t_gs_im = run(cmd);
    snprintf(p, sizeof p, "%s/unopt_shared.gif", dir);
    write_unoptimized(&ctx, p, &fr);
    snprintf(cmd, sizeof cmd, "gifsicle -O3 '%s' -o '%s/gs_shared.gif'", p, dir);
    double t_gs_sh = run(cmd);
    snprintf(p, sizeof p, "%s/ours.gif", dir);
    row("ours (PNG decode + encode)", p, t_ours, &ctx, &fr);
    row("ours (frames in memory)", q, t_mem, &ctx, &fr);
    snprintf(p, sizeof p, "%s/im.gif", dir);
    row("ImageMagick convert -delay 4 -loop 0 (a)", p, t_im, &ctx, &fr);
    snprintf(p, sizeof p, "%s/gs_im.gif", dir);
    row("gifsicle -O3 on (a)", p, t_gs_im, &ctx, &fr);
    snprintf(p, sizeof p, "%s/unopt_shared.gif", dir);
    row("unoptimized, our palette on full frames (b)", p, 0, &ctx, &fr);
    snprintf(p, sizeof p, "%s/gs_shared.gif", dir);
    row("gifsicle -O3 on (b)", p, t_gs_sh, &ctx, &fr);
    snprintf(p, sizeof p, "%s/ours.gif", dir);
    long ours = fsize(p);
    snprintf(q, sizeof q, "%s/gs_im.gif", dir);
    long gsa = fsize(q);
    snprintf(q, sizeof q, "%s/gs_shared.gif", dir);
    long gsb = fsize(q);
    printf("ratios: size ours/gifsicle-O3(a) %.3f, ours/gifsicle-O3(b) %.3f; "
           "time ours/ImageMagick %.3f (median of %d rounds); in-memory and from-PNG outputs "
           "%s\n", (double)ours / gsa, (double)ours / gsb, ratio, rounds,
           same ? "identical" : "DIFFER");
    return 0;
}
