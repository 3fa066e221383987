/* Unit tests of runtime/load: PNG input (every colour type and bit depth,
 * palette + tRNS, 16-bit, interlaced, gAMA), limits, bad files, OOM. The
 * test files are written here with libpng's write API, into memory. */
#include "check.h"
#include "codec/load.h"

#include <png.h>
#include <stdlib.h>
#include <unistd.h>
#include <zlib.h>

/* {====== Writing test PNGs with libpng ======} */

typedef struct Buf {
    uint8_t *p;
    size_t n, cap;
} Buf;

static void buf_put(Buf *b, const void *d, size_t n)
{
    if (b->n + n > b->cap) {
        b->cap = (b->n + n) * 2 + 64;
        b->p = realloc(b->p, b->cap);
    }
    memcpy(b->p + b->n, d, n);
    b->n += n;
}

static void wr_cb(png_structp png, png_bytep d, size_t n)
{
    buf_put(png_get_io_ptr(png), d, n);
}

static void fl_cb(png_structp png)
{
    (void)png;
}

/* What to put in a test PNG. samples: rows of packed samples as PNG wants
 * them (the caller packs sub-byte depths and big-endian 16-bit). */
typedef struct Spec {
    int w, h, ctype, depth, interlace;
    const uint8_t *rows;   /* h rows of rowbytes each */
    int npal;              /* palette entries (ctype 3) */
    const uint8_t *pal;    /* npal * 3 */
    int ntrans;            /* tRNS: palette alphas, or 1 for a colour key */
    const uint8_t *trans;  /* palette alphas */
    png_color_16 key;      /* colour key for gray/RGB tRNS */
    double gamma;          /* gAMA if > 0 */
} Spec;

static size_t spec_rowbytes(const Spec *s)
{
    int ch = s->ctype == 0 || s->ctype == 3 ? 1 : s->ctype == 4 ? 2 : s->ctype == 2 ? 3 : 4;
    return ((size_t)s->w * (size_t)ch * (size_t)s->depth + 7) / 8;
}

static Buf write_png(const Spec *s)
{
    Buf b = {0};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "test PNG writer failed\n");
        exit(2);
    }
    png_set_write_fn(png, &b, wr_cb, fl_cb);
    png_set_IHDR(png, info, (png_uint_32)s->w, (png_uint_32)s->h, s->depth, s->ctype,
                 s->interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (s->ctype == 3) {
        png_color pal[256];
        for (int i = 0; i < s->npal; i++) {
            pal[i].red = s->pal[3 * i];
            pal[i].green = s->pal[3 * i + 1];
            pal[i].blue = s->pal[3 * i + 2];
        }
        png_set_PLTE(png, info, pal, s->npal);
        if (s->ntrans)
            png_set_tRNS(png, info, s->trans, s->ntrans, NULL);
    } else if (s->ntrans) {
        png_color_16 k = s->key;
        png_set_tRNS(png, info, NULL, 1, &k);
    }
    if (s->gamma > 0)
        png_set_gAMA(png, info, s->gamma);
    png_write_info(png, info);
    png_bytep *rows = malloc(sizeof *rows * (size_t)s->h);
    for (int y = 0; y < s->h; y++)
        rows[y] = (png_bytep)s->rows + (size_t)y * spec_rowbytes(s);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    free(rows);
    return b;
}

/* Load from memory with default options. */
static RsImage *load(RsCtx *ctx, const Buf *b)
{
    return img_load_mem(ctx, b->p, b->n, "t.png", NULL);
}

static int px_is(const RsImage *im, int x, int y, int r, int g, int b, int a)
{
    const uint8_t *p = rs_px(im, x, y);
    if (p[0] == r && p[1] == g && p[2] == b && p[3] == a)
        return 1;
    fprintf(stderr, "  pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d,%d\n", x, y, p[0], p[1],
            p[2], p[3], r, g, b, a);
    return 0;
}

/* {====== Colour types and depths ======} */

/* Gray at depth d: sample value x % levels along a row of 16. */
static void test_gray_depths(RsCtx *ctx)
{
    static const int depths[4] = {1, 2, 4, 8};
    for (int k = 0; k < 4; k++) {
        int d = depths[k], levels = 1 << d, w = 16;
        uint8_t row[16] = {0};
        for (int x = 0; x < w; x++) {
            int v = x % levels;
            int bit = x * d;
            row[bit / 8] |= (uint8_t)(v << (8 - d - bit % 8));
        }
        Spec s = {w, 1, 0, d, 0, row, 0, NULL, 0, NULL, {0}, 0};
        Buf b = write_png(&s);
        RsImage *im = load(ctx, &b);
        CHECK(im != NULL);
        for (int x = 0; im && x < w; x++) {
            int v = (x % levels) * 255 / (levels - 1);
            CHECK(px_is(im, x, 0, v, v, v, 255));
        }
        rs_image_free(ctx, im);
        free(b.p);
    }
}

/* 16-bit gray: 257k maps to k exactly; 257k+100 rounds down, +200 up. */
static void test_gray16(RsCtx *ctx)
{
    static const unsigned v[4] = {0, 257 * 10 + 100, 257 * 10 + 200, 65535};
    static const int want[4] = {0, 10, 11, 255};
    uint8_t row[8];
    for (int i = 0; i < 4; i++) {
        row[2 * i] = (uint8_t)(v[i] >> 8);
        row[2 * i + 1] = (uint8_t)v[i];
    }
    Spec s = {4, 1, 0, 16, 0, row, 0, NULL, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    RsImage *im = load(ctx, &b);
    CHECK(im != NULL);
    for (int i = 0; im && i < 4; i++)
        CHECK(px_is(im, i, 0, want[i], want[i], want[i], 255));
    rs_image_free(ctx, im);
    free(b.p);
}

/* Gray+alpha, RGB and RGBA at 8 and 16 bits: the same 3 pixels. */
static void test_direct_types(RsCtx *ctx)
{
    static const uint8_t rgba[3][4] = {{10, 20, 30, 40}, {200, 100, 0, 255}, {255, 255, 255, 0}};
    static const int types[3] = {4, 2, 6};
    for (int t = 0; t < 3; t++)
        for (int d = 8; d <= 16; d += 8) {
            uint8_t row[24];
            size_t n = 0;
            for (int x = 0; x < 3; x++) {
                int ch[4], nc = 0;
                if (types[t] == 4) {
                    ch[nc++] = rgba[x][0];
                    ch[nc++] = rgba[x][3];
                } else {
                    for (int c = 0; c < (types[t] == 6 ? 4 : 3); c++)
                        ch[nc++] = rgba[x][c];
                }
                for (int c = 0; c < nc; c++) {
                    row[n++] = (uint8_t)ch[c];
                    if (d == 16)
                        row[n++] = (uint8_t)ch[c]; /* 257 * v */
                }
            }
            Spec s = {3, 1, types[t], d, 0, row, 0, NULL, 0, NULL, {0}, 0};
            Buf b = write_png(&s);
            RsImage *im = load(ctx, &b);
            CHECK(im != NULL);
            for (int x = 0; im && x < 3; x++) {
                const uint8_t *q = rgba[x];
                if (types[t] == 4)
                    CHECK(px_is(im, x, 0, q[0], q[0], q[0], q[3]));
                else
                    CHECK(px_is(im, x, 0, q[0], q[1], q[2], types[t] == 6 ? q[3] : 255));
            }
            rs_image_free(ctx, im);
            free(b.p);
        }
}

/* Palettes at 1, 2, 4, 8 bits with a partial tRNS. */
static void test_palette(RsCtx *ctx)
{
    uint8_t pal[256 * 3], trans[2] = {0, 128};
    for (int i = 0; i < 256; i++) {
        pal[3 * i] = (uint8_t)i;
        pal[3 * i + 1] = (uint8_t)(255 - i);
        pal[3 * i + 2] = (uint8_t)(i * 7);
    }
    static const int depths[4] = {1, 2, 4, 8};
    for (int k = 0; k < 4; k++) {
        int d = depths[k], n = 1 << d, w = 16;
        uint8_t row[16] = {0};
        for (int x = 0; x < w; x++) {
            int v = (x * 5) % n, bit = x * d;
            row[bit / 8] |= (uint8_t)(v << (8 - d - bit % 8));
        }
        Spec s = {w, 1, 3, d, 0, row, n, pal, 2, trans, {0}, 0};
        Buf b = write_png(&s);
        RsImage *im = load(ctx, &b);
        CHECK(im != NULL);
        for (int x = 0; im && x < w; x++) {
            int i = (x * 5) % n;
            int a = i == 0 ? 0 : i == 1 ? 128 : 255;
            CHECK(px_is(im, x, 0, i, 255 - i, (i * 7) & 255, a));
        }
        rs_image_free(ctx, im);
        free(b.p);
    }
}

/* tRNS colour keys for gray and RGB make exactly the key colour transparent. */
static void test_color_key(RsCtx *ctx)
{
    uint8_t g[3] = {5, 77, 5};
    Spec s = {3, 1, 0, 8, 0, g, 0, NULL, 1, NULL, {0, 0, 0, 0, 77}, 0};
    Buf b = write_png(&s);
    RsImage *im = load(ctx, &b);
    CHECK(im && px_is(im, 0, 0, 5, 5, 5, 255) && px_is(im, 1, 0, 77, 77, 77, 0));
    rs_image_free(ctx, im);
    free(b.p);
    uint8_t rgb[6] = {1, 2, 3, 1, 2, 4};
    Spec s2 = {2, 1, 2, 8, 0, rgb, 0, NULL, 1, NULL, {0, 1, 2, 3, 0}, 0};
    b = write_png(&s2);
    im = load(ctx, &b);
    CHECK(im && px_is(im, 0, 0, 1, 2, 3, 0) && px_is(im, 1, 0, 1, 2, 4, 255));
    rs_image_free(ctx, im);
    free(b.p);
}

/* Adam7 gives the same pixels as the same image written without it. */
static void test_interlaced(RsCtx *ctx)
{
    enum { W = 13, H = 11 };
    static uint8_t rgb[H][W * 3], idx[H][(W * 4 + 7) / 8];
    uint8_t pal[16 * 3];
    for (int i = 0; i < 48; i++)
        pal[i] = (uint8_t)(i * 5);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            rgb[y][3 * x] = (uint8_t)(x * 19);
            rgb[y][3 * x + 1] = (uint8_t)(y * 23);
            rgb[y][3 * x + 2] = (uint8_t)(x * y);
            int v = (x + 3 * y) % 16, bit = x * 4;
            idx[y][bit / 8] |= (uint8_t)(v << (4 - bit % 8));
        }
    for (int t = 0; t < 2; t++) {
        Spec s = {W, H, t ? 3 : 2, t ? 4 : 8, 0, t ? idx[0] : rgb[0], 16, pal,
                  0, NULL, {0}, 0};
        Buf plain = write_png(&s);
        s.interlace = 1;
        Buf adam = write_png(&s);
        CHECK(plain.n != adam.n);
        RsImage *a = load(ctx, &plain), *b = load(ctx, &adam);
        CHECK(a && b && rs_image_equal(a, b));
        if (a && !t)
            CHECK(px_is(a, 12, 10, 12 * 19, 10 * 23, 120, 255));
        if (a && t)
            CHECK(px_is(a, 12, 10, 42 % 16 * 15, 42 % 16 * 15 + 5, 42 % 16 * 15 + 10, 255));
        rs_image_free(ctx, a);
        rs_image_free(ctx, b);
        free(plain.p);
        free(adam.p);
    }
}

/* gAMA 1.0 (linear samples) is converted only when asked. */
static void test_gamma(RsCtx *ctx)
{
    uint8_t g[2] = {128, 255};
    Spec s = {2, 1, 0, 8, 0, g, 0, NULL, 0, NULL, {0}, 1.0};
    Buf b = write_png(&s);
    RsImage *im = load(ctx, &b);
    CHECK(im && px_is(im, 0, 0, 128, 128, 128, 255));
    rs_image_free(ctx, im);
    ImgLoadOpts o = {0};
    o.apply_gamma = true;
    im = img_load_mem(ctx, b.p, b.n, "t.png", &o);
    int want = (int)floor(255.0 * pow(128 / 255.0, 1 / 2.2) + 0.5); /* 186 */
    CHECK_INT(want, 186);
    CHECK(im && px_is(im, 0, 0, want, want, want, 255) && px_is(im, 1, 0, 255, 255, 255, 255));
    rs_image_free(ctx, im);
    free(b.p);
    /* gAMA 1/2.2 is already sRGB-like: unchanged */
    s.gamma = 1 / 2.2;
    b = write_png(&s);
    im = img_load_mem(ctx, b.p, b.n, "t.png", &o);
    CHECK(im && px_is(im, 0, 0, 128, 128, 128, 255));
    rs_image_free(ctx, im);
    free(b.p);
}

/* {====== Bad files ======} */

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A PNG that is only a signature and an IHDR claiming w x h. */
static size_t crafted_ihdr(uint8_t out[33], uint32_t w, uint32_t h)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', 13, 10, 26, 10};
    memcpy(out, sig, 8);
    put_be32(out + 8, 13);
    memcpy(out + 12, "IHDR", 4);
    put_be32(out + 16, w);
    put_be32(out + 20, h);
    out[24] = 8;
    out[25] = 6;
    out[26] = out[27] = out[28] = 0;
    put_be32(out + 29, (uint32_t)crc32(0, out + 12, 17));
    return 33;
}

/* Counting allocator: the largest single request. */
static size_t biggest;
static void *counting_alloc(void *ud, void *p, size_t os, size_t ns)
{
    (void)ud;
    (void)os;
    if (ns == 0) {
        free(p);
        return NULL;
    }
    if (ns > biggest)
        biggest = ns;
    return realloc(p, ns);
}

static void test_oversized(void)
{
    RsCtx c;
    rs_ctx_init(&c);
    c.alloc = counting_alloc;
    uint8_t hdr[33];
    size_t n = crafted_ihdr(hdr, 70000, 70000);
    biggest = 0;
    CHECK(img_load_mem(&c, hdr, n, "big.png", NULL) == NULL);
    CHECK_STR(c.err, "cannot load 'big.png': image is 70000x70000, larger than the limit of "
                     "16384 pixels per side");
    CHECK(biggest < 4096); /* refused before libpng or any pixel buffer */
    n = crafted_ihdr(hdr, 10000, 10000);
    CHECK(img_load_mem(&c, hdr, n, "big.png", NULL) == NULL);
    CHECK_STR(c.err, "cannot load 'big.png': image is 10000x10000, larger than the limit of "
                     "256 MiB of pixels");
    n = crafted_ihdr(hdr, 0, 5);
    CHECK(img_load_mem(&c, hdr, n, "zero.png", NULL) == NULL);
    CHECK_STR(c.err, "cannot load 'zero.png': image is 0x5, which is empty");
    CHECK(biggest < 4096);
    /* caller limits: at the limit loads, one past is refused */
    uint8_t px[5 * 3] = {0};
    Spec s = {5, 1, 2, 8, 0, px, 0, NULL, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    ImgLoadOpts o = {0};
    o.max_side = 5;
    RsImage *im = img_load_mem(&c, b.p, b.n, "t.png", &o);
    CHECK(im != NULL);
    rs_image_free(&c, im);
    o.max_side = 4;
    CHECK(img_load_mem(&c, b.p, b.n, "t.png", &o) == NULL);
    CHECK_STR(c.err, "cannot load 't.png': image is 5x1, larger than the limit of 4 pixels per "
                     "side");
    o.max_side = 0;
    o.max_bytes = 19;
    CHECK(img_load_mem(&c, b.p, b.n, "t.png", &o) == NULL);
    CHECK_STR(c.err, "cannot load 't.png': image is 5x1, larger than the limit of 19 bytes of "
                     "pixels");
    o.max_bytes = 0;
    o.max_file = 10;
    CHECK(img_load_mem(&c, b.p, b.n, "t.png", &o) == NULL);
    CHECK(strstr(c.err, "larger than the limit of 10 bytes") != NULL);
    free(b.p);
}

/* Regression (a 7 MB PNG of 1000 zTXt chunks, each inflating to 7 MB, took
 * four minutes and 2 GB, and no limit saw it): text and other unused
 * ancillary chunks are skipped unread. */
static void test_text_bomb(void)
{
    uint8_t px[3] = {10, 20, 30};
    Spec s = {1, 1, 2, 8, 0, px, 0, NULL, 0, NULL, {0}, 0};
    Buf png = write_png(&s);
    size_t big = (size_t)4 << 20;
    uint8_t *text = calloc(1, big + 9);
    memcpy(text, "Comment", 8); /* keyword, NUL, then method 0 and the deflated text */
    uLongf zn = compressBound((uLong)big);
    uint8_t *chunk = malloc(zn + 21);
    CHECK(compress2(chunk + 17, &zn, text + 9, (uLong)big, 9) == Z_OK);
    memcpy(chunk + 8, text, 9);
    put_be32(chunk, (uint32_t)zn + 9);
    memcpy(chunk + 4, "zTXt", 4);
    put_be32(chunk + 17 + zn, (uint32_t)crc32(0, chunk + 4, (uInt)zn + 13));
    Buf b = {0};
    buf_put(&b, png.p, 33); /* signature and IHDR */
    for (int i = 0; i < 200; i++)
        buf_put(&b, chunk, zn + 21);
    buf_put(&b, png.p + 33, png.n - 33);
    RsCtx c;
    rs_ctx_init(&c);
    c.alloc = counting_alloc;
    biggest = 0;
    RsImage *im = img_load_mem(&c, b.p, b.n, "bomb.png", NULL);
    CHECK(im && px_is(im, 0, 0, 10, 20, 30, 255));
    CHECK(biggest < ((size_t)1 << 20)); /* no text was inflated */
    rs_image_free(&c, im);
    free(b.p);
    free(chunk);
    free(text);
    free(png.p);
}

/* Every truncation of a valid PNG fails cleanly with a named reason. */
static void test_truncated(RsCtx *ctx)
{
    uint8_t px[8 * 8 * 4];
    for (int i = 0; i < (int)sizeof px; i++)
        px[i] = (uint8_t)(i * 37);
    Spec s = {8, 8, 6, 8, 1, px, 0, NULL, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    int bad = 0, truncated = 0;
    for (size_t n = 0; n < b.n; n++) {
        RsImage *im = img_load_mem(ctx, b.p, n, "cut.png", NULL);
        if (im || strncmp(ctx->err, "cannot load 'cut.png': ", 23) != 0)
            bad++;
        if (!im && strcmp(ctx->err, "cannot load 'cut.png': truncated PNG file") == 0)
            truncated++;
        rs_image_free(ctx, im);
    }
    CHECK_INT(bad, 0);
    CHECK((size_t)truncated >= b.n - 8); /* everything past the signature */
    CHECK(img_load_mem(ctx, b.p, 0, "cut.png", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'cut.png': empty file");
    CHECK(img_load_mem(ctx, b.p, 4, "cut.png", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'cut.png': not a PNG, GIF or JPEG file");
    /* a flipped byte inside IDAT: CRC error, named */
    size_t idat = 8;
    while (idat < b.n && memcmp(b.p + idat + 4, "IDAT", 4) != 0)
        idat += 12 + be32(b.p + idat);
    CHECK(idat < b.n);
    b.p[idat + 10] ^= 0x55;
    CHECK(img_load_mem(ctx, b.p, b.n, "bad.png", NULL) == NULL);
    CHECK(strncmp(ctx->err, "cannot load 'bad.png': corrupt PNG file (", 41) == 0);
    free(b.p);
}

/* Palette index past the PLTE: an error, not a read past the palette. */
static void test_bad_index(RsCtx *ctx)
{
    uint8_t pal[6] = {0, 0, 0, 255, 255, 255}, row[3] = {0, 1, 5};
    Spec s = {3, 1, 3, 8, 0, row, 2, pal, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    CHECK(load(ctx, &b) == NULL);
    CHECK_STR(ctx->err, "cannot load 't.png': pixel index 5 is outside the 2-colour palette");
    free(b.p);
}

static void test_files(RsCtx *ctx)
{
    CHECK(img_load_file(ctx, "no-such-file.png", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'no-such-file.png': No such file or directory");
    CHECK(img_load_file(ctx, ".", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load '.': not a regular file");
    FILE *f = fopen("rt_load.txt", "wb");
    fputs("hello, not an image", f);
    fclose(f);
    CHECK(img_load_file(ctx, "rt_load.txt", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'rt_load.txt': not a PNG, GIF or JPEG file");
    unlink("rt_load.txt");
    CHECK_INT(img_detect("GIF89a", 6), IMG_FORMAT_GIF);
    CHECK_INT(img_detect("\xFF\xD8\xFF\xE0", 4), IMG_FORMAT_JPEG);
    CHECK_STR(img_format_name(IMG_FORMAT_JPEG), "JPEG");
}

/* The real photos load and match libpng's simplified reader. */
static void test_photos(RsCtx *ctx)
{
    const char *dir = getenv("GFX_DATA");
    if (!dir)
        dir = "../../../../examples/data";
    static const char *names[2] = {"astronaut.png", "coffee.png"};
    static const int ws[2] = {512, 600}, hs[2] = {512, 400};
    for (int i = 0; i < 2; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        RsImage *im = img_load_file(ctx, path, NULL);
        CHECK(im != NULL);
        if (!im)
            continue;
        CHECK_INT(im->w, ws[i]);
        CHECK_INT(im->h, hs[i]);
        png_image pi;
        memset(&pi, 0, sizeof pi);
        pi.version = PNG_IMAGE_VERSION;
        CHECK(png_image_begin_read_from_file(&pi, path));
        pi.format = PNG_FORMAT_RGBA;
        uint8_t *ref = malloc(PNG_IMAGE_SIZE(pi));
        CHECK(png_image_finish_read(&pi, NULL, ref, 0, NULL));
        CHECK(memcmp(ref, im->px, PNG_IMAGE_SIZE(pi)) == 0);
        free(ref);
        /* frame 1 of a still is an error */
        CHECK(img_load_frame_file(ctx, path, 1, NULL, NULL) == NULL);
        CHECK(strstr(ctx->err, "frame 1 requested but the PNG has only 1 frame") != NULL);
        ImgAnim *a = img_load_anim_file(ctx, path, NULL);
        CHECK(a && a->nframes == 1 && a->w == ws[i] && a->loop == -1 && a->delays[0] == 0);
        CHECK(a && rs_image_equal(a->frames[0], im));
        img_anim_free(ctx, a);
        rs_image_free(ctx, im);
    }
}

/* {====== Out of memory ======} */


static void test_oom(void)
{
    uint8_t px[6 * 4 * 4];
    for (int i = 0; i < (int)sizeof px; i++)
        px[i] = (uint8_t)(i * 11);
    Spec s = {6, 4, 6, 8, 1, px, 0, NULL, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    int ok = 0;
    for (int n = 0; n < 60 && !ok; n++) {
        RsCtx c;
        rs_ctx_init(&c);
        c.alloc = failing_alloc;
        alloc_budget = n;
        RsImage *im = img_load_mem(&c, b.p, b.n, "m.png", NULL);
        if (im)
            ok = 1;
        else
            CHECK_STR(c.err, "cannot load 'm.png': out of memory");
        rs_image_free(&c, im);
    }
    CHECK(ok);
    free(b.p);
}

/* A tick hook that stops at once: loading stops with "stopped". */
static int stop_now(void *ud, uint64_t w)
{
    (void)ud;
    (void)w;
    return 1;
}

static void test_stop(void)
{
    static uint8_t px[300 * 300 * 3];
    Spec s = {300, 300, 2, 8, 0, px, 0, NULL, 0, NULL, {0}, 0};
    Buf b = write_png(&s);
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = stop_now;
    CHECK(img_load_mem(&c, b.p, b.n, "s.png", NULL) == NULL);
    CHECK_STR(c.err, "stopped");
    free(b.p);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_gray_depths(&ctx);
    test_gray16(&ctx);
    test_direct_types(&ctx);
    test_palette(&ctx);
    test_color_key(&ctx);
    test_interlaced(&ctx);
    test_gamma(&ctx);
    test_oversized();
    test_truncated(&ctx);
    test_bad_index(&ctx);
    test_files(&ctx);
    test_photos(&ctx);
    test_oom();
    test_stop();
    test_text_bomb();
    return check_done("rt_load");
}
