/* Unit tests of runtime/quantize: exact palettes, known splits, dither
 * patterns on a gray ramp, PSNR values, errors, out-of-memory and stop
 * paths, and the quality on a real photo. */
#include "check.h"
#include "testpng.h"
#include "codec/png_io.h"
#include "codec/quantize.h"

#include <png.h>
#include <stdlib.h>

/* FNV-1a of the astronaut's indices and palette at 256 colours, no dither
 * (the image was checked by eye: rt_quantize_astronaut.png). */
#define GOLDEN_ASTRONAUT 0xb423990c73551b9eULL

static void put(RsImage *im, int x, int y, int r, int g, int b, int a)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = (uint8_t)r, p[1] = (uint8_t)g, p[2] = (uint8_t)b, p[3] = (uint8_t)a;
}

static int idx(const RsIndexed *ix, int x, int y)
{
    return ix->px[(size_t)y * ix->w + x];
}

/* Bayer matrix by its recursive definition: M2 = [0 2; 3 1] and
 * M2n(x, y) = 4 Mn(x mod n, y mod n) + M2(x div n, y div n). */
static int bayer(int x, int y, int n)
{
    static const int m2[2][2] = {{0, 2}, {3, 1}};
    if (n == 2)
        return m2[y][x];
    int h = n / 2;
    return 4 * bayer(x % h, y % h, h) + m2[y / h][x / h];
}

static void test_errors(RsCtx *ctx)
{
    CHECK_INT(qz_check_colors(ctx, 0), RS_ERR);
    CHECK_STR(ctx->err, "colors must be between 1 and 256, got 0");
    CHECK_INT(qz_check_colors(ctx, 300), RS_ERR);
    CHECK_STR(ctx->err, "colors must be between 1 and 256, got 300");
    CHECK_INT(qz_check_colors(ctx, 1), RS_OK);
    CHECK_INT(qz_check_colors(ctx, 256), RS_OK);
    RsImage *im = rs_image_new(ctx, 2, 2, NULL);
    CHECK(qz_quantize(ctx, im, 0, QZ_DITHER_NONE) == NULL);
    CHECK_STR(ctx->err, "colors must be between 1 and 256, got 0");
    CHECK(qz_quantize(ctx, im, 300, QZ_DITHER_FS) == NULL);
    CHECK_STR(ctx->err, "colors must be between 1 and 256, got 300");
    QzHist *h = qz_hist_new(ctx);
    QzPalette p;
    CHECK_INT(qz_palette_reserve(ctx, h, 1, &p), RS_ERR);
    CHECK_STR(ctx->err, "colors must be between 2 and 256 with a transparent entry, got 1");
    qz_hist_free(ctx, h);
    QzDither d;
    CHECK_INT(qz_dither_parse(ctx, "floyd-steinberg", &d), RS_OK);
    CHECK_INT(d, QZ_DITHER_FS);
    CHECK_INT(qz_dither_parse(ctx, "ordered", &d), RS_OK);
    CHECK_INT(d, QZ_DITHER_ORDERED);
    CHECK_INT(qz_dither_parse(ctx, "none", &d), RS_OK);
    CHECK_INT(d, QZ_DITHER_NONE);
    CHECK_INT(qz_dither_parse(ctx, "riemersma", &d), RS_ERR);
    CHECK_STR(ctx->err,
              "unknown dither 'riemersma' (expected none, ordered or floyd-steinberg)");
    rs_image_free(ctx, im);
}

/* At most N colours: the palette is exactly them, remapping is lossless. */
static void test_exact(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 8, 4, NULL);
    static const int cols[7][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30},
                                   {200, 200, 0}, {1, 1, 1}, {254, 254, 254}};
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 8; x++) {
            int k = (x + 3 * y) % 8;
            if (k == 7)
                put(im, x, y, 0, 0, 0, 0); /* transparent */
            else
                put(im, x, y, cols[k][0], cols[k][1], cols[k][2], 255);
        }
    for (int dith = QZ_DITHER_NONE; dith <= QZ_DITHER_FS; dith++) {
        RsIndexed *ix = qz_quantize(ctx, im, 16, (QzDither)dith);
        CHECK(ix != NULL);
        if (!ix)
            continue;
        CHECK_INT(ix->ncolors, 8);
        CHECK_INT(ix->pal[0][3], 0); /* the transparent entry comes first */
        RsImage *back = qz_expand(ctx, ix);
        CHECK(rs_image_equal(back, im));
        CHECK(isinf(qz_psnr(im, back)) && qz_psnr(im, back) > 0);
        CHECK_NEAR(qz_mse(im, back), 0, 0);
        rs_image_free(ctx, back);
        rs_indexed_free(ctx, ix);
    }
    /* exactly N colours requested: still exact */
    RsIndexed *ix = qz_quantize(ctx, im, 8, QZ_DITHER_NONE);
    CHECK(ix && ix->ncolors == 8);
    rs_indexed_free(ctx, ix);
    rs_image_free(ctx, im);
}

/* Two clusters: {10,10,20,20} and {200,200,200,230}; 2 colours are their
 * means, 15 and 207.5 (rounded half up to 208), darker first. */
static void test_two_colours(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 4, 2, NULL);
    static const int v[8] = {10, 10, 20, 20, 200, 200, 200, 230};
    for (int i = 0; i < 8; i++)
        put(im, i % 4, i / 4, v[i], v[i], v[i], 255);
    RsIndexed *ix = qz_quantize(ctx, im, 2, QZ_DITHER_NONE);
    CHECK(ix != NULL);
    if (ix) {
        CHECK_INT(ix->ncolors, 2);
        CHECK(ix->pal[0][0] == 15 && ix->pal[0][1] == 15 && ix->pal[0][2] == 15 &&
              ix->pal[0][3] == 255);
        CHECK(ix->pal[1][0] == 208 && ix->pal[1][1] == 208 && ix->pal[1][2] == 208);
        for (int i = 0; i < 8; i++)
            CHECK_INT(idx(ix, i % 4, i / 4), i < 4 ? 0 : 1);
        rs_indexed_free(ctx, ix);
    }
    /* one colour: the mean of everything, (60 + 830) / 8 = 111.25 -> 111 */
    ix = qz_quantize(ctx, im, 1, QZ_DITHER_NONE);
    CHECK(ix && ix->ncolors == 1 && ix->pal[0][0] == 111 && ix->pal[0][3] == 255);
    rs_indexed_free(ctx, ix);
    rs_image_free(ctx, im);
}

/* A horizontal gray ramp (v = x) on a black/white palette. */
static void test_dither_ramp(RsCtx *ctx)
{
    QzPalette bw = {.n = 2, .transparent = -1, .rgba = {{0, 0, 0, 255}, {255, 255, 255, 255}}};
    RsImage *ramp = rs_image_new(ctx, 256, 64, NULL);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 256; x++)
            put(ramp, x, y, x, x, x, 255);
    /* none: a threshold at the midpoint, 127.5 */
    RsIndexed *ix = qz_remap(ctx, ramp, &bw, QZ_DITHER_NONE);
    int bad = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 256; x++)
            bad += idx(ix, x, y) != (x >= 128);
    CHECK_INT(bad, 0);
    rs_indexed_free(ctx, ix);
    /* ordered: pixel white iff v + round((2M - 63) * 255 / 128) >= 128, so
     * at v = 128 iff M >= 32, at v = 64 iff M >= 48, at v = 192 iff M >= 16 */
    ix = qz_remap(ctx, ramp, &bw, QZ_DITHER_ORDERED);
    bad = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 256; x++) {
            int off = (2 * bayer(x & 7, y & 7, 8) - 63) * 255;
            off = off >= 0 ? (off + 64) / 128 : -((-off + 64) / 128);
            bad += idx(ix, x, y) != (x + off >= 128 && x > 0) || (x == 255 && !idx(ix, x, y));
        }
    CHECK_INT(bad, 0);
    rs_indexed_free(ctx, ix);
    static const int level[3] = {64, 128, 192}, whites[3] = {16, 32, 48};
    for (int k = 0; k < 3; k++) { /* one 8x8 block of a flat level */
        RsImage *flat = rs_image_new(ctx, 8, 8, (const uint8_t[4]){(uint8_t)level[k],
                                     (uint8_t)level[k], (uint8_t)level[k], 255});
        ix = qz_remap(ctx, flat, &bw, QZ_DITHER_ORDERED);
        int white = 0;
        bad = 0;
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                white += idx(ix, x, y);
                bad += idx(ix, x, y) != (bayer(x, y, 8) >= 64 - whites[k]);
            }
        CHECK_INT(white, whites[k]);
        CHECK_INT(bad, 0);
        rs_indexed_free(ctx, ix);
        rs_image_free(ctx, flat);
    }
    /* Floyd-Steinberg: ends pure, density rising with the level */
    ix = qz_remap(ctx, ramp, &bw, QZ_DITHER_FS);
    int band[8] = {0};
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 256; x++)
            band[x / 32] += idx(ix, x, y);
    bad = 0;
    for (int y = 0; y < 64; y++)
        bad += idx(ix, 0, y) != 0 || idx(ix, 255, y) != 1;
    CHECK_INT(bad, 0);
    for (int b = 1; b < 8; b++)
        CHECK(band[b] >= band[b - 1]);
    CHECK(band[0] < 64 * 32 / 10 && band[7] > 64 * 32 * 9 / 10);
    CHECK(band[3] + band[4] > 64 * 64 * 3 / 10 && band[3] + band[4] < 64 * 64 * 7 / 10);
    rs_indexed_free(ctx, ix);
    rs_image_free(ctx, ramp);
}

static void test_psnr(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 10, 10, (const uint8_t[4]){0, 0, 0, 255});
    RsImage *b = rs_image_clone(ctx, a);
    rs_px(b, 3, 4)[0] = 10;
    /* MSE = 10^2 / (100 pixels * 3 channels) = 1/3; PSNR = 10 log10(255^2 * 3) */
    CHECK_NEAR(qz_mse(a, b), 1.0 / 3.0, 1e-12);
    CHECK_NEAR(qz_psnr(a, b), 52.90201615587573, 1e-9);
    /* a pixel with alpha < 255 brings alpha in: 4 channels, MSE = 100 / 400 */
    rs_px(b, 0, 0)[3] = 254;
    rs_px(a, 0, 0)[3] = 254;
    CHECK_NEAR(qz_psnr(a, b), 54.15140352195873, 1e-9);
    CHECK(isinf(qz_psnr(a, a)));
    RsImage *c = rs_image_new(ctx, 5, 5, NULL);
    CHECK(qz_psnr(a, c) < 0);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    rs_image_free(ctx, c);
}

/* One palette for two images (the GIF encoder's shared palette), and the
 * transparent entry never taken by an opaque pixel. */
static void test_shared_and_alpha(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 3, 1, NULL), *b = rs_image_new(ctx, 3, 1, NULL);
    for (int x = 0; x < 3; x++) {
        put(a, x, 0, 50 * x, 0, 0, 255);
        put(b, x, 0, 0, 60 * x + 10, 0, 255);
    }
    QzHist *h = qz_hist_new(ctx);
    CHECK_INT(qz_hist_add(ctx, h, a), RS_OK);
    CHECK_INT(qz_hist_add(ctx, h, b), RS_OK);
    CHECK_INT(qz_hist_colors(h), 6);
    CHECK(qz_hist_exact(h));
    QzPalette p;
    CHECK_INT(qz_palette(ctx, h, 6, &p), RS_OK);
    CHECK_INT(p.n, 6);
    CHECK_INT(p.transparent, -1);
    uint64_t use[6];
    CHECK_INT(qz_hist_usage(ctx, h, &p, use), RS_OK);
    for (int i = 0; i < 6; i++)
        CHECK_INT(use[i], 1);
    for (int k = 0; k < 2; k++) {
        RsImage *src = k ? b : a;
        RsIndexed *ix = qz_remap(ctx, src, &p, QZ_DITHER_FS);
        RsImage *back = qz_expand(ctx, ix);
        CHECK(rs_image_equal(back, src));
        rs_image_free(ctx, back);
        rs_indexed_free(ctx, ix);
    }
    CHECK_INT(qz_palette_reserve(ctx, h, 4, &p), RS_OK);
    CHECK(p.n == 4 && p.transparent == 0 && p.rgba[0][3] == 0);
    qz_hist_free(ctx, h);
    QzPalette tp = {.n = 2, .transparent = 0, .rgba = {{0, 0, 0, 0}, {200, 200, 200, 255}}};
    CHECK_INT(qz_nearest(&tp, (const uint8_t[4]){0, 0, 0, 255}), 1);
    CHECK_INT(qz_nearest(&tp, (const uint8_t[4]){90, 0, 0, 0}), 0);
    RsImage *c = rs_image_new(ctx, 2, 1, NULL);
    put(c, 0, 0, 0, 0, 0, 255);
    put(c, 1, 0, 9, 9, 9, 0);
    for (int dith = QZ_DITHER_NONE; dith <= QZ_DITHER_FS; dith++) {
        RsIndexed *ix = qz_remap(ctx, c, &tp, (QzDither)dith);
        CHECK(ix && idx(ix, 0, 0) == 1 && idx(ix, 1, 0) == 0);
        rs_indexed_free(ctx, ix);
    }
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    rs_image_free(ctx, c);
}

/* More distinct colours than the histogram keeps: it posterizes and still
 * gives a good palette. */
static void test_posterize(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 1024, 512, NULL);
    for (int y = 0; y < 512; y++)
        for (int x = 0; x < 1024; x++)
            put(im, x, y, x & 255, y & 255, (x >> 8) * 32 + (y >> 8) * 128 + 16, 255);
    QzHist *h = qz_hist_new(ctx);
    CHECK_INT(qz_hist_add(ctx, h, im), RS_OK);
    CHECK(!qz_hist_exact(h));
    CHECK(qz_hist_colors(h) <= QZ_HIST_MAX);
    QzPalette p;
    CHECK_INT(qz_palette(ctx, h, 256, &p), RS_OK);
    CHECK_INT(p.n, 256);
    RsIndexed *ix = qz_remap(ctx, im, &p, QZ_DITHER_NONE);
    RsImage *back = qz_expand(ctx, ix);
    CHECK(qz_psnr(im, back) > 26.0); /* 524288 evenly spread colours in 256 */
    rs_image_free(ctx, back);
    rs_indexed_free(ctx, ix);
    qz_hist_free(ctx, h);
    rs_image_free(ctx, im);
}


/* The astronaut photo at 256 colours: quality floors (pngquant 256 scores
 * 37.69 dB with its dithering, 37.92 dB without: imaging.md 4.5), run to
 * run identical output, and a golden hash of the no-dither result (looked
 * at: rt_quantize_astronaut.png). */
static void test_photo(RsCtx *ctx)
{
    RsImage *im = test_load_data(ctx, "astronaut.png");
    CHECK(im != NULL);
    if (!im)
        return;
    static const double floor_db[3] = {38.0, 37.0, 35.5};
    for (int dith = QZ_DITHER_NONE; dith <= QZ_DITHER_FS; dith++) {
        RsIndexed *ix = qz_quantize(ctx, im, 256, (QzDither)dith);
        RsIndexed *again = qz_quantize(ctx, im, 256, (QzDither)dith);
        CHECK(ix && again);
        if (!ix || !again)
            continue;
        CHECK(memcmp(ix->px, again->px, (size_t)ix->w * ix->h) == 0);
        CHECK(memcmp(ix->pal, again->pal, sizeof ix->pal) == 0);
        RsImage *back = qz_expand(ctx, ix);
        double db = qz_psnr(im, back);
        int k = dith == QZ_DITHER_NONE ? 0 : dith == QZ_DITHER_FS ? 1 : 2;
        CHECK(db >= floor_db[k]);
        if (dith == QZ_DITHER_NONE) {
            png_save(ctx, "rt_quantize_astronaut.png", back, NULL);
            uint64_t hsh = check_fnv(ix->px, (size_t)ix->w * ix->h, 0);
            hsh = check_fnv(ix->pal, sizeof ix->pal, hsh);
            printf("astronaut 256 colours: %.2f dB, hash %016llx\n", db, (unsigned long long)hsh);
            CHECK(hsh == GOLDEN_ASTRONAUT);
        }
        rs_image_free(ctx, back);
        rs_indexed_free(ctx, ix);
        rs_indexed_free(ctx, again);
    }
    rs_image_free(ctx, im);
}

/* {====== Failure paths ======} */

typedef struct Mem {
    long budget; /* allocations left (-1: unlimited) */
    size_t cur;  /* bytes live */
} Mem;

static void *mem_alloc(void *ud, void *p, size_t os, size_t ns)
{
    Mem *m = ud;
    if (ns == 0) {
        m->cur -= os;
        free(p);
        return NULL;
    }
    if (m->budget >= 0 && m->budget-- == 0)
        return NULL;
    void *q = realloc(p, ns);
    if (q)
        m->cur += ns - os;
    return q;
}

static void test_oom(void)
{
    bool done = false;
    for (long n = 0; n < 200 && !done; n++) {
        Mem m = {n, 0};
        RsCtx c;
        rs_ctx_init(&c);
        c.alloc = mem_alloc;
        c.alloc_ud = &m;
        RsImage *im = rs_image_new(&c, 40, 30, NULL);
        RsIndexed *ix = NULL;
        if (im) {
            for (int y = 0; y < 30; y++)
                for (int x = 0; x < 40; x++)
                    put(im, x, y, x * 6, y * 8, (x * y) & 255, 255);
            ix = qz_quantize(&c, im, 16, (QzDither)(n % 3));
        }
        if (!ix)
            CHECK_STR(c.err, "out of memory");
        done = ix != NULL;
        rs_indexed_free(&c, ix);
        rs_image_free(&c, im);
        CHECK_INT(m.cur, 0);
    }
    CHECK(done);
}

static int stop_now(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return 1;
}

static void test_stop(void)
{
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = stop_now;
    RsImage *im = rs_image_new(&c, 300, 300, NULL);
    for (int y = 0; y < 300; y++)
        for (int x = 0; x < 300; x++)
            put(im, x, y, x, y, x ^ y, 255);
    CHECK(qz_quantize(&c, im, 64, QZ_DITHER_NONE) == NULL);
    CHECK_STR(c.err, "stopped");
    rs_image_free(&c, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_errors(&ctx);
    test_exact(&ctx);
    test_two_colours(&ctx);
    test_dither_ramp(&ctx);
    test_psnr(&ctx);
    test_shared_and_alpha(&ctx);
    test_posterize(&ctx);
    test_photo(&ctx);
    test_oom();
    test_stop();
    return check_done("rt_quantize");
}
