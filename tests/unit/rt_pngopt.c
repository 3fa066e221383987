/* Unit tests of runtime/png_opt: exact round trips (decoded by libpng's own
 * reader) of photos and flat drawings, the colour type / bit depth chosen for
 * known content, palette + tRNS, metadata-free chunk lists, determinism,
 * indexed images, colors:/max_kb: (with a tiny test quantizer), bad input,
 * atomic writes, out of memory and stop requests. */
#include "check.h"
#include "codec/load.h"
#include "codec/png_io.h"
#include "codec/png_opt.h"

#include <dirent.h>
#include <png.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* {====== Helpers ======} */

/* Decode PNG bytes with libpng's simplified API (the oracle) as RGBA. */
static uint8_t *decode(const uint8_t *d, size_t n, int *w, int *h)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&pi, d, n))
        return NULL;
    pi.format = PNG_FORMAT_RGBA;
    uint8_t *buf = malloc(PNG_IMAGE_SIZE(pi));
    if (!png_image_finish_read(&pi, NULL, buf, 0, NULL)) {
        free(buf);
        return NULL;
    }
    *w = (int)pi.width;
    *h = (int)pi.height;
    return buf;
}

/* Encode im at effort e; check that it decodes to exactly im. */
static int roundtrip(RsCtx *ctx, const RsImage *im, int e, PngOptInfo *info, size_t *size)
{
    PngOptOpts o = {e};
    uint8_t *d = NULL;
    size_t n = 0;
    if (png_opt_encode(ctx, im, &o, &d, &n, info) != RS_OK) {
        fprintf(stderr, "  encode failed: %s\n", ctx->err);
        return 0;
    }
    int w, h, ok = 0;
    uint8_t *px = decode(d, n, &w, &h);
    if (px && w == im->w && h == im->h) {
        ok = 1;
        for (int y = 0; y < h && ok; y++)
            ok = memcmp(px + (size_t)y * (size_t)w * 4, rs_px(im, 0, y), (size_t)w * 4) == 0;
    }
    if (info)
        CHECK_INT(info->bytes, n);
    if (size)
        *size = n;
    free(px);
    rs_free(ctx, d);
    return ok;
}

/* Deterministic pseudo-random numbers for test content. */
static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1103515245u + 12345u;
    return *s >> 16;
}

static RsImage *image_of(RsCtx *ctx, int w, int h)
{
    return rs_image_new(ctx, w, h, NULL);
}

static void set(RsImage *im, int x, int y, int r, int g, int b, int a)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = (uint8_t)r, p[1] = (uint8_t)g, p[2] = (uint8_t)b, p[3] = (uint8_t)a;
}

static const char *data_dir(void)
{
    const char *d = getenv("GFX_DATA");
    return d ? d : "../../../../examples/data";
}

/* {====== Photos and drawings ======} */

static void test_photos(RsCtx *ctx)
{
    static const char *names[2] = {"astronaut.png", "coffee.png"};
    for (int i = 0; i < 2; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", data_dir(), names[i]);
        RsImage *im = img_load_file(ctx, path, NULL);
        CHECK(im != NULL);
        if (!im)
            continue;
        for (int e = 0; e <= 1; e++) {
            PngOptInfo info;
            size_t n;
            CHECK(roundtrip(ctx, im, e, &info, &n));
            CHECK_INT(info.color_type, 2);
            CHECK_INT(info.bit_depth, 8);
            struct stat st;
            CHECK(stat(path, &st) == 0 && (size_t)st.st_size > n);
        }
        rs_image_free(ctx, im);
    }
}

/* A flat drawing: white page, a red box, a blue disc, black lines. */
static RsImage *drawing(RsCtx *ctx)
{
    uint8_t white[4] = {255, 255, 255, 255};
    RsImage *im = rs_image_new(ctx, 160, 120, white);
    for (int y = 0; y < 120; y++)
        for (int x = 0; x < 160; x++) {
            if (x > 10 && x < 60 && y > 20 && y < 70)
                set(im, x, y, 170, 0, 0, 255);
            if ((x - 110) * (x - 110) + (y - 60) * (y - 60) < 900)
                set(im, x, y, 0, 0, 170, 255);
            if (y == 100 || x == 80)
                set(im, x, y, 0, 0, 0, 255);
        }
    return im;
}

static void test_drawing(RsCtx *ctx)
{
    RsImage *im = drawing(ctx);
    size_t sizes[4];
    for (int e = 0; e <= 3; e++) {
        PngOptInfo info;
        CHECK(roundtrip(ctx, im, e, &info, &sizes[e]));
        CHECK_INT(info.color_type, 3); /* 4 colours: palette, 2 bits */
        CHECK_INT(info.bit_depth, 2);
        CHECK_INT(info.ncolors, 4);
        CHECK(!info.trns);
    }
    CHECK(sizes[2] <= sizes[0]);
    CHECK(sizes[3] <= sizes[2]);
    /* smaller than the plain writer's file */
    CHECK_INT(png_save(ctx, "rt_pngopt_plain.png", im, NULL), RS_OK);
    struct stat st;
    CHECK(stat("rt_pngopt_plain.png", &st) == 0 && (size_t)st.st_size > sizes[2]);
    unlink("rt_pngopt_plain.png");
    rs_image_free(ctx, im);
}

/* {====== Colour type and bit depth for known content ======} */

static void expect_type(RsCtx *ctx, RsImage *im, int ctype, int depth, int trns, int line)
{
    PngOptInfo info;
    int ok = roundtrip(ctx, im, 2, &info, NULL);
    if (!ok || info.color_type != ctype || info.bit_depth != depth || (int)info.trns != trns)
        fprintf(stderr, "%s:%d: chose type %d depth %d trns %d (round trip %s), expected %d/%d/%d\n",
                __FILE__, line, info.color_type, info.bit_depth, info.trns, ok ? "ok" : "FAILED",
                ctype, depth, trns);
    CHECK(ok && info.color_type == ctype && info.bit_depth == depth && (int)info.trns == trns);
}

static void test_types(RsCtx *ctx)
{
    uint32_t seed = 1;
    RsImage *im = image_of(ctx, 64, 64);
    /* black/white random: gray 1 bit */
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int v = (lcg(&seed) & 1) * 255;
            set(im, x, y, v, v, v, 255);
        }
    expect_type(ctx, im, 0, 1, 0, __LINE__);
    /* 4 gray levels 0, 85, 170, 255: gray 2 bits */
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int v = (int)(lcg(&seed) & 3) * 85;
            set(im, x, y, v, v, v, 255);
        }
    expect_type(ctx, im, 0, 2, 0, __LINE__);
    /* 16 levels of 17: gray 4 bits */
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int v = (int)(lcg(&seed) & 15) * 17;
            set(im, x, y, v, v, v, 255);
        }
    expect_type(ctx, im, 0, 4, 0, __LINE__);
    /* gray ramp 0..255 and a transparent key value not used opaquely:
     * gray 8 + tRNS key; the ramp skips 7, which is the key */
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int v = (x * 4 + y) & 255;
            if (v == 7)
                v = 8;
            set(im, x, y, v, v, v, 255);
        }
    set(im, 3, 3, 7, 7, 7, 0);
    set(im, 9, 3, 7, 7, 7, 0);
    expect_type(ctx, im, 0, 8, 1, __LINE__);
    /* gray with real alpha: gray+alpha */
    set(im, 5, 5, 50, 50, 50, 128);
    expect_type(ctx, im, 4, 8, 0, __LINE__);
    /* two RGB colours: palette 1 bit */
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            set(im, x, y, (lcg(&seed) & 1) ? 200 : 10, 30, 90, 255);
    expect_type(ctx, im, 3, 1, 0, __LINE__);
    rs_image_free(ctx, im);
}

/* Many colours (a noisy RGB ramp) with binary alpha. */
static void test_alpha_types(RsCtx *ctx)
{
    uint32_t seed = 7;
    RsImage *im = image_of(ctx, 64, 64);
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            set(im, x, y, x * 4, y * 4, (int)(lcg(&seed) & 255) | 1, 255);
    expect_type(ctx, im, 2, 8, 0, __LINE__);
    /* transparent pixels all (0,0,0), never used opaque (blue is odd): key */
    for (int x = 0; x < 64; x++)
        set(im, x, 10, 0, 0, 0, 0);
    expect_type(ctx, im, 2, 8, 1, __LINE__);
    /* an opaque pixel with the key's RGB makes the key impossible: RGBA */
    set(im, 0, 0, 0, 0, 0, 255);
    expect_type(ctx, im, 6, 8, 0, __LINE__);
    set(im, 0, 0, 1, 1, 1, 255);
    /* transparent pixels of two different RGBs: both kept, so RGBA */
    set(im, 1, 10, 9, 9, 9, 0);
    expect_type(ctx, im, 6, 8, 0, __LINE__);
    rs_image_free(ctx, im);
    /* <= 256 colours with partial alpha: palette + tRNS, the translucent
     * entries first so tRNS is exactly as long as needed */
    im = image_of(ctx, 32, 32);
    uint8_t cols[64][3];
    for (int i = 0; i < 64; i++)
        for (int c = 0; c < 3; c++)
            cols[i][c] = (uint8_t)lcg(&seed);
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            const uint8_t *c = cols[(y / 4) * 8 + x / 4];
            set(im, x, y, c[0], c[1], c[2], 255);
        }
    set(im, 0, 0, 1, 2, 3, 0);
    set(im, 1, 0, 1, 2, 3, 128);
    PngOptInfo info;
    CHECK(roundtrip(ctx, im, 2, &info, NULL));
    CHECK_INT(info.color_type, 3);
    CHECK_INT(info.bit_depth, 8);
    CHECK_INT(info.ncolors, 66);
    CHECK(info.trns);
    PngOptOpts o = {2};
    uint8_t *d;
    size_t n;
    CHECK_INT(png_opt_encode(ctx, im, &o, &d, &n, NULL), RS_OK);
    const uint8_t *t = NULL;
    for (size_t i = 0; i + 4 <= n && !t; i++)
        if (memcmp(d + i, "tRNS", 4) == 0)
            t = d + i;
    CHECK(t && t[-1] == 2); /* length 2: two translucent entries */
    rs_free(ctx, d);
    rs_image_free(ctx, im);
}

/* {====== Chunks and determinism ======} */

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* "IHDR PLTE IDAT IEND" for a buffer. */
static void chunk_list(const uint8_t *d, size_t n, char *out, size_t cap)
{
    out[0] = 0;
    for (size_t p = 8; p + 12 <= n; p += 12 + be32(d + p)) {
        size_t l = strlen(out);
        snprintf(out + l, cap - l, "%s%.4s", l ? " " : "", (const char *)d + p + 4);
    }
}

static void test_chunks_determinism(RsCtx *ctx)
{
    char path[512];
    snprintf(path, sizeof path, "%s/coffee.png", data_dir());
    RsImage *photo = img_load_file(ctx, path, NULL);
    RsImage *draw = drawing(ctx);
    CHECK(photo && draw);
    if (!photo || !draw)
        return;
    /* a 64x48 crop keeps this quick */
    RsImage *crop = rs_image_view(ctx, photo, 100, 100, 64, 48);
    for (int e = 0; e <= 3; e++) {
        PngOptOpts o = {e};
        uint8_t *a, *b;
        size_t na, nb;
        CHECK_INT(png_opt_encode(ctx, crop, &o, &a, &na, NULL), RS_OK);
        CHECK_INT(png_opt_encode(ctx, crop, &o, &b, &nb, NULL), RS_OK);
        CHECK(na == nb && memcmp(a, b, na) == 0);
        char list[128];
        chunk_list(a, na, list, sizeof list);
        CHECK_STR(list, "IHDR IDAT IEND");
        rs_free(ctx, a);
        rs_free(ctx, b);
        CHECK_INT(png_opt_encode(ctx, draw, &o, &a, &na, NULL), RS_OK);
        chunk_list(a, na, list, sizeof list);
        CHECK_STR(list, "IHDR PLTE IDAT IEND");
        rs_free(ctx, a);
    }
    CHECK(roundtrip(ctx, crop, 3, NULL, NULL));
    rs_image_free(ctx, crop);
    rs_image_free(ctx, photo);
    rs_image_free(ctx, draw);
}

/* {====== Indexed images ======} */

static RsIndexed *indexed_new(int w, int h, int n, RsCtx *ctx)
{
    RsIndexed *ix = rs_calloc(ctx, 1, sizeof *ix);
    ix->w = w;
    ix->h = h;
    ix->ncolors = n;
    ix->px = rs_calloc(ctx, (size_t)w * (size_t)h, 1);
    return ix;
}

static void test_indexed(RsCtx *ctx)
{
    /* 8 entries, of which 2 unused and 2 duplicates of others; translucent
     * entry 6: 4 distinct colours remain */
    RsIndexed *ix = indexed_new(40, 30, 8, ctx);
    static const uint8_t pal[8][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {9, 9, 9, 9},
                                      {255, 0, 0, 255}, {0, 0, 255, 255}, {7, 7, 7, 255},
                                      {0, 0, 0, 100},   {0, 255, 0, 255}};
    memcpy(ix->pal, pal, sizeof pal);
    static const int used[6] = {0, 1, 3, 4, 6, 7};
    for (int i = 0; i < 40 * 30; i++)
        ix->px[i] = (uint8_t)used[(i / 7 + i / 40) % 6];
    uint8_t *d;
    size_t n;
    PngOptInfo info;
    CHECK_INT(png_opt_encode_indexed(ctx, ix, NULL, &d, &n, &info), RS_OK);
    CHECK_INT(info.color_type, 3);
    CHECK_INT(info.ncolors, 4);
    CHECK_INT(info.bit_depth, 2);
    CHECK(info.trns);
    int w, h;
    uint8_t *px = decode(d, n, &w, &h);
    CHECK(px && w == 40 && h == 30);
    int bad = 0;
    for (int i = 0; px && i < 40 * 30; i++)
        bad += memcmp(px + 4 * i, pal[ix->px[i]], 4) != 0;
    CHECK_INT(bad, 0);
    free(px);
    rs_free(ctx, d);
    /* bad palettes and indices */
    ix->ncolors = 300;
    CHECK_INT(png_opt_encode_indexed(ctx, ix, NULL, &d, &n, NULL), RS_ERR);
    CHECK_STR(ctx->err, "a palette of 300 colours: the count must be 1..256");
    ix->ncolors = 0;
    CHECK_INT(png_opt_save_indexed(ctx, "rt_pngopt_ix.png", ix, NULL, NULL), RS_ERR);
    CHECK_STR(ctx->err,
              "cannot write 'rt_pngopt_ix.png': a palette of 0 colours: the count must be 1..256");
    CHECK(access("rt_pngopt_ix.png", F_OK) != 0);
    ix->ncolors = 5;
    CHECK_INT(png_opt_encode_indexed(ctx, ix, NULL, &d, &n, NULL), RS_ERR);
    CHECK_STR(ctx->err, "pixel index 6 is outside the 5-colour palette");
    ix->ncolors = 8;
    CHECK_INT(png_opt_save_indexed(ctx, "rt_pngopt_ix.png", ix, NULL, &info), RS_OK);
    RsImage *back = img_load_file(ctx, "rt_pngopt_ix.png", NULL);
    CHECK(back && memcmp(rs_px(back, 0, 0), pal[ix->px[0]], 4) == 0);
    rs_image_free(ctx, back);
    unlink("rt_pngopt_ix.png");
    rs_indexed_free(ctx, ix);
}

/* {====== colors: and max_kb: with a test quantizer ======} */

/* Test quantizer: n gray levels, each pixel to the nearest level of its
 * (R + G + B) / 3; counts calls. */
static int q_calls;
static RsIndexed *gray_levels(RsCtx *ctx, void *ud, const RsImage *im, int n)
{
    (void)ud;
    q_calls++;
    RsIndexed *ix = rs_calloc(ctx, 1, sizeof *ix);
    if (!ix)
        return NULL;
    ix->w = im->w;
    ix->h = im->h;
    ix->ncolors = n;
    ix->px = rs_malloc(ctx, (size_t)im->w * (size_t)im->h);
    if (!ix->px) {
        rs_free(ctx, ix);
        return NULL;
    }
    for (int i = 0; i < n; i++) {
        int v = n == 1 ? 0 : i * 255 / (n - 1);
        ix->pal[i][0] = ix->pal[i][1] = ix->pal[i][2] = (uint8_t)v;
        ix->pal[i][3] = 255;
    }
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            const uint8_t *p = rs_px(im, x, y);
            int l = (p[0] + p[1] + p[2]) / 3;
            ix->px[y * im->w + x] = (uint8_t)(n == 1 ? 0 : (l * (n - 1) + 127) / 255);
        }
    return ix;
}

static long fsize(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static void test_colors_max(RsCtx *ctx)
{
    char path[512];
    snprintf(path, sizeof path, "%s/astronaut.png", data_dir());
    RsImage *photo = img_load_file(ctx, path, NULL);
    CHECK(photo != NULL);
    if (!photo)
        return;
    RsImage *im = rs_image_view(ctx, photo, 200, 100, 128, 128);
    PngOptOpts o = {1};
    q_calls = 0;
    CHECK_INT(png_opt_save_colors(ctx, "rt_c.png", im, 300, gray_levels, NULL, &o, NULL), RS_ERR);
    CHECK_STR(ctx->err, "cannot write 'rt_c.png': a palette of 300 colours: the count must be "
                        "1..256");
    CHECK_INT(png_opt_save_colors(ctx, "rt_c.png", im, 0, gray_levels, NULL, &o, NULL), RS_ERR);
    CHECK_INT(q_calls, 0);
    PngOptInfo info;
    CHECK_INT(png_opt_save_colors(ctx, "rt_c.png", im, 16, gray_levels, NULL, &o, &info), RS_OK);
    CHECK(info.ncolors <= 16 && (info.color_type == 3 || info.color_type == 0));
    CHECK_INT(fsize("rt_c.png"), info.bytes);
    unlink("rt_c.png");
    /* max_bytes: a roomy budget keeps it lossless */
    uint8_t *d;
    size_t lossless;
    CHECK_INT(png_opt_encode(ctx, im, &o, &d, &lossless, NULL), RS_OK);
    rs_free(ctx, d);
    int chosen = -1;
    CHECK_INT(png_opt_save_max_bytes(ctx, "rt_m.png", im, lossless, gray_levels, NULL, &o,
                                     &chosen, &info), RS_OK);
    CHECK_INT(chosen, 0);
    CHECK_INT(fsize("rt_m.png"), (long)lossless);
    /* a tight one picks a colour count that fits */
    size_t budget = 6000;
    CHECK_INT(png_opt_save_max_bytes(ctx, "rt_m.png", im, budget, gray_levels, NULL, &o,
                                     &chosen, &info), RS_OK);
    CHECK(chosen >= 2 && chosen < 256);
    CHECK(fsize("rt_m.png") <= (long)budget && fsize("rt_m.png") == (long)info.bytes);
    /* one colour more than chosen does not fit (as the search saw it) */
    RsIndexed *ix = gray_levels(ctx, NULL, im, chosen + 1);
    CHECK_INT(png_opt_encode_indexed(ctx, ix, &o, &d, &lossless, NULL), RS_OK);
    CHECK(lossless > budget);
    rs_free(ctx, d);
    rs_indexed_free(ctx, ix);
    /* too small for 2 colours: an error, and the earlier file is untouched */
    long before = fsize("rt_m.png");
    CHECK_INT(png_opt_save_max_bytes(ctx, "rt_m.png", im, 100, gray_levels, NULL, &o, &chosen,
                                     NULL), RS_ERR);
    CHECK(strncmp(ctx->err, "cannot fit 'rt_m.png' in 100 bytes: 2 colours already take ", 59) ==
          0);
    CHECK_INT(fsize("rt_m.png"), before);
    CHECK_INT(png_opt_save_max_bytes(ctx, "rt_m.png", im, 100, NULL, NULL, &o, &chosen, NULL),
              RS_ERR);
    CHECK(strncmp(ctx->err, "cannot fit 'rt_m.png' in 100 bytes: the lossless PNG takes ", 59) ==
          0);
    unlink("rt_m.png");
    rs_image_free(ctx, im);
    rs_image_free(ctx, photo);
}

/* {====== Failure paths ======} */

static int no_temp_files(void)
{
    DIR *d = opendir(".");
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += strstr(e->d_name, ".tmp") != NULL;
    if (d)
        closedir(d);
    return n == 0;
}

static void test_bad_paths(RsCtx *ctx)
{
    RsImage *im = drawing(ctx);
    CHECK_INT(png_opt_save(ctx, "no-such-dir/x.png", im, NULL, NULL), RS_ERR);
    CHECK_STR(ctx->err, "cannot write 'no-such-dir/x.png': No such file or directory");
    mkdir("rt_pngopt_dir", 0777);
    CHECK_INT(png_opt_save(ctx, "rt_pngopt_dir", im, NULL, NULL), RS_ERR);
    CHECK_STR(ctx->err, "cannot write 'rt_pngopt_dir': it is a folder");
    rmdir("rt_pngopt_dir");
    CHECK(no_temp_files());
    rs_image_free(ctx, im);
}


static void test_oom(RsCtx *ctx)
{
    RsImage *im = drawing(ctx);
    int ok = 0;
    for (int n = 0; n < 200 && !ok; n++) {
        RsCtx c;
        rs_ctx_init(&c);
        c.alloc = failing_alloc;
        alloc_budget = n;
        PngOptOpts o = {1};
        uint8_t *d = NULL;
        size_t len;
        int rc = png_opt_encode(&c, im, &o, &d, &len, NULL);
        if (rc == RS_OK)
            ok = 1;
        else
            CHECK_STR(c.err, "out of memory");
        rs_free(&c, d);
    }
    CHECK(ok);
    rs_image_free(ctx, im);
}

static int stop_now(void *ud, uint64_t w)
{
    (void)ud;
    (void)w;
    return 1;
}

static void test_stop(RsCtx *ctx)
{
    uint32_t seed = 3;
    RsImage *im = image_of(ctx, 300, 300); /* big enough to reach the tick hook */
    for (int y = 0; y < 300; y++)
        for (int x = 0; x < 300; x++)
            set(im, x, y, (int)(lcg(&seed) & 255), x & 255, y & 255, 255);
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = stop_now;
    CHECK_INT(png_opt_save(&c, "rt_stop.png", im, NULL, NULL), RS_STOP);
    CHECK_STR(c.err, "stopped");
    CHECK(access("rt_stop.png", F_OK) != 0);
    rs_image_free(ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_photos(&ctx);
    test_drawing(&ctx);
    test_types(&ctx);
    test_alpha_types(&ctx);
    test_chunks_determinism(&ctx);
    test_indexed(&ctx);
    test_colors_max(&ctx);
    test_bad_paths(&ctx);
    test_oom(&ctx);
    test_stop(&ctx);
    return check_done("rt_pngopt");
}
