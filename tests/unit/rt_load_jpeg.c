/* Unit tests of runtime/load for JPEG: RGB, grayscale, CMYK with and without
 * the Adobe (inverted) convention, EXIF orientation, truncation, corruption
 * and oversized headers. The files are written here with libjpeg. */
#include "check.h"
#include "codec/load.h"

#include <stdlib.h>

#include <jpeglib.h>

/* Colour space and what to put in the file. */
typedef struct JSpec {
    int w, h;
    J_COLOR_SPACE cs;      /* JCS_RGB, JCS_GRAYSCALE or JCS_CMYK */
    int comps;             /* 3, 1, 4 */
    const uint8_t *px;     /* w*h*comps samples */
    int adobe;             /* write the Adobe marker (CMYK) */
    const uint8_t *app1;   /* EXIF payload or NULL */
    unsigned app1_len;
} JSpec;

/* write_jpeg writes progressive files (libjpeg's simple progression: 10
 * scans for YCbCr) while this is set. */
static int write_progressive;

static uint8_t *write_jpeg(const JSpec *s, size_t *n)
{
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr e;
    c.err = jpeg_std_error(&e);
    jpeg_create_compress(&c);
    unsigned char *out = NULL;
    unsigned long len = 0;
    jpeg_mem_dest(&c, &out, &len);
    c.image_width = (JDIMENSION)s->w;
    c.image_height = (JDIMENSION)s->h;
    c.input_components = s->comps;
    c.in_color_space = s->cs;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 100, TRUE);
    if (s->cs == JCS_CMYK)
        c.write_Adobe_marker = s->adobe ? TRUE : FALSE;
    if (write_progressive)
        jpeg_simple_progression(&c);
    jpeg_start_compress(&c, TRUE);
    if (s->app1)
        jpeg_write_marker(&c, JPEG_APP0 + 1, s->app1, s->app1_len);
    while (c.next_scanline < c.image_height) {
        JSAMPROW row = (JSAMPROW)s->px + (size_t)c.next_scanline * (size_t)(s->w * s->comps);
        jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    *n = len;
    return out;
}

/* Pixel within tol of (r, g, b), alpha 255. */
static int near(const RsImage *im, int x, int y, int r, int g, int b, int tol)
{
    const uint8_t *p = rs_px(im, x, y);
    if (abs(p[0] - r) <= tol && abs(p[1] - g) <= tol && abs(p[2] - b) <= tol && p[3] == 255)
        return 1;
    fprintf(stderr, "  pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d (+-%d)\n", x, y, p[0],
            p[1], p[2], p[3], r, g, b, tol);
    return 0;
}

/* 16x16: left half (200, 40, 40), right half (30, 60, 220). */
static uint8_t *two_halves(int w, int h)
{
    uint8_t *px = malloc((size_t)w * (size_t)h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = px + 3 * (y * w + x);
            int left = x < w / 2;
            p[0] = left ? 200 : 30;
            p[1] = left ? 40 : 60;
            p[2] = left ? 40 : 220;
        }
    return px;
}

static void test_rgb_gray(RsCtx *ctx)
{
    uint8_t *px = two_halves(16, 16);
    JSpec s = {16, 16, JCS_RGB, 3, px, 0, NULL, 0};
    size_t n;
    uint8_t *f = write_jpeg(&s, &n);
    RsImage *im = img_load_mem(ctx, f, n, "t.jpg", NULL);
    CHECK(im && im->w == 16 && im->h == 16);
    /* away from the edge between halves, quality 100 is within a few levels */
    CHECK(im && near(im, 2, 8, 200, 40, 40, 6) && near(im, 13, 3, 30, 60, 220, 6));
    rs_image_free(ctx, im);
    free(f);
    uint8_t g[8 * 8];
    for (int i = 0; i < 64; i++)
        g[i] = (uint8_t)(i < 32 ? 50 : 180);
    JSpec s2 = {8, 8, JCS_GRAYSCALE, 1, g, 0, NULL, 0};
    f = write_jpeg(&s2, &n);
    im = img_load_mem(ctx, f, n, "g.jpg", NULL);
    CHECK(im != NULL);
    if (im) {
        const uint8_t *p = rs_px(im, 3, 1);
        CHECK(p[0] == p[1] && p[1] == p[2] && abs(p[0] - 50) <= 3);
        CHECK(near(im, 3, 6, 180, 180, 180, 3));
    }
    rs_image_free(ctx, im);
    free(f);
    free(px);
}

/* Red ink (C=0, M=Y=255, K=0) as stored by Adobe (inverted) and plainly. */
static void test_cmyk(RsCtx *ctx)
{
    uint8_t inv[8 * 8 * 4], plain[8 * 8 * 4];
    for (int i = 0; i < 64; i++) {
        uint8_t ink[4] = {0, 255, 255, 0};
        if (i >= 32) { /* lower half: 50% K only -> gray 128 */
            ink[1] = ink[2] = 0;
            ink[3] = 127;
        }
        for (int c = 0; c < 4; c++) {
            plain[4 * i + c] = ink[c];
            inv[4 * i + c] = (uint8_t)(255 - ink[c]);
        }
    }
    for (int adobe = 0; adobe < 2; adobe++) {
        JSpec s = {8, 8, JCS_CMYK, 4, adobe ? inv : plain, adobe, NULL, 0};
        size_t n;
        uint8_t *f = write_jpeg(&s, &n);
        RsImage *im = img_load_mem(ctx, f, n, "k.jpg", NULL);
        CHECK(im != NULL);
        CHECK(im && near(im, 4, 1, 255, 0, 0, 3));
        CHECK(im && near(im, 4, 6, 128, 128, 128, 3));
        rs_image_free(ctx, im);
        free(f);
    }
}

/* EXIF orientation 6 (rotate 90 degrees clockwise): the 16x8 two-halves
 * image becomes 8x16 with the left half (red) on top. */
static void test_orientation(RsCtx *ctx)
{
    uint8_t *px = two_halves(16, 8);
    static const uint8_t exif[] = {'E', 'x', 'i', 'f', 0, 0,
                                   'M', 'M', 0, 42, 0, 0, 0, 8, /* TIFF header, IFD at 8 */
                                   0, 1,                        /* one entry */
                                   0x01, 0x12, 0, 3, 0, 0, 0, 1, 0, 6, 0, 0, /* orientation 6 */
                                   0, 0, 0, 0};
    JSpec s = {16, 8, JCS_RGB, 3, px, 0, exif, sizeof exif};
    size_t n;
    uint8_t *f = write_jpeg(&s, &n);
    RsImage *im = img_load_mem(ctx, f, n, "o.jpg", NULL);
    CHECK(im && im->w == 16 && im->h == 8); /* ignored by default */
    rs_image_free(ctx, im);
    ImgLoadOpts o = {0};
    o.exif_orient = true;
    im = img_load_mem(ctx, f, n, "o.jpg", &o);
    CHECK(im && im->w == 8 && im->h == 16);
    CHECK(im && near(im, 4, 2, 200, 40, 40, 6) && near(im, 4, 13, 30, 60, 220, 6));
    rs_image_free(ctx, im);
    free(f);
    free(px);
}

/* Counting allocator: the largest single request through the context. */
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

static void test_bad(RsCtx *ctx)
{
    uint8_t *px = two_halves(32, 32);
    JSpec s = {32, 32, JCS_RGB, 3, px, 0, NULL, 0};
    size_t n;
    uint8_t *f = write_jpeg(&s, &n);
    int bad = 0, truncated = 0;
    for (size_t k = 0; k < n; k += 7) {
        RsImage *im = img_load_mem(ctx, f, k, "cut.jpg", NULL);
        if (im || strncmp(ctx->err, "cannot load 'cut.jpg': ", 23) != 0)
            bad++;
        if (!im && strcmp(ctx->err, "cannot load 'cut.jpg': truncated JPEG file") == 0)
            truncated++;
        rs_image_free(ctx, im);
    }
    CHECK_INT(bad, 0);
    CHECK(truncated > (int)(n / 7) / 2);
    /* find SOF0 (FF C0) and claim 20000 x 20000 */
    size_t sof = 2;
    while (sof + 9 < n && !(f[sof] == 0xFF && f[sof + 1] == 0xC0))
        sof++;
    CHECK(sof + 9 < n);
    uint8_t *big = malloc(n);
    memcpy(big, f, n);
    big[sof + 5] = 20000 >> 8;
    big[sof + 6] = 20000 & 255;
    big[sof + 7] = 20000 >> 8;
    big[sof + 8] = 20000 & 255;
    RsCtx cc;
    rs_ctx_init(&cc);
    cc.alloc = counting_alloc;
    biggest = 0;
    CHECK(img_load_mem(&cc, big, n, "big.jpg", NULL) == NULL);
    CHECK_STR(cc.err, "cannot load 'big.jpg': image is 20000x20000, larger than the limit of "
                      "16384 pixels per side");
    CHECK(biggest < 4096); /* no pixel buffer was asked for */
    /* a lowered limit refuses the real 32x32 header the same way */
    ImgLoadOpts o = {0};
    o.max_side = 31;
    CHECK(img_load_mem(ctx, f, n, "t.jpg", &o) == NULL);
    CHECK_STR(ctx->err, "cannot load 't.jpg': image is 32x32, larger than the limit of 31 "
                        "pixels per side");
    /* a wrecked SOF (precision 3) is corrupt, with libjpeg's reason */
    memcpy(big, f, n);
    big[sof + 4] = 3;
    CHECK(img_load_mem(ctx, big, n, "bad.jpg", NULL) == NULL);
    CHECK(strncmp(ctx->err, "cannot load 'bad.jpg': corrupt JPEG file (", 42) == 0);
    free(big);
    free(f);
    free(px);
}


static void test_oom(void)
{
    uint8_t *px = two_halves(16, 16);
    JSpec s = {16, 16, JCS_RGB, 3, px, 0, NULL, 0};
    size_t n;
    uint8_t *f = write_jpeg(&s, &n);
    int ok = 0;
    for (int k = 0; k < 10 && !ok; k++) {
        RsCtx c;
        rs_ctx_init(&c);
        c.alloc = failing_alloc;
        alloc_budget = k;
        RsImage *im = img_load_mem(&c, f, n, "m.jpg", NULL);
        if (im)
            ok = 1;
        else
            CHECK_STR(c.err, "cannot load 'm.jpg': out of memory");
        rs_image_free(&c, im);
    }
    CHECK(ok);
    free(f);
    free(px);
}

/* Work seen by a tick hook; stops once past `stop_at` (0: never). */
static uint64_t work_seen, stop_at;
static int count_work(void *ud, uint64_t w)
{
    (void)ud;
    work_seen += w;
    return stop_at && work_seen >= stop_at;
}

/* Regression (a progressive JPEG repeating one scan decoded for 26 s under
 * a 3 s limit): libjpeg reads every scan of a progressive file inside
 * jpeg_start_decompress, before the first row, so the rows alone did not
 * show the work. Every row of every scan counts now, and a stop request
 * during the scans ends the load with the hook's reason. */
static void test_progressive_scans_count(void)
{
    uint8_t *px = two_halves(256, 256);
    JSpec s = {256, 256, JCS_RGB, 3, px, 0, NULL, 0};
    size_t nb, np;
    uint8_t *base = write_jpeg(&s, &nb);
    write_progressive = 1;
    uint8_t *prog = write_jpeg(&s, &np);
    write_progressive = 0;
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = count_work;
    work_seen = stop_at = 0;
    RsImage *im = img_load_mem(&c, base, nb, "b.jpg", NULL);
    CHECK(im != NULL);
    rs_image_free(&c, im);
    uint64_t base_work = work_seen + c.pending;
    rs_ctx_init(&c);
    c.tick = count_work;
    work_seen = 0;
    im = img_load_mem(&c, prog, np, "p.jpg", NULL);
    CHECK(im != NULL);
    CHECK(im && near(im, 10, 10, 200, 40, 40, 8));
    rs_image_free(&c, im);
    uint64_t prog_work = work_seen + c.pending;
    /* baseline: the new image's pixels, one scan read and one pass out
     * (3 x 65536); progressive: 10 scans */
    CHECK(base_work == 3 * 256 * 256);
    CHECK(prog_work >= 10 * 256 * 256);
    /* stop inside the scans, long before the first output row */
    rs_ctx_init(&c);
    c.tick = count_work;
    work_seen = 0;
    stop_at = 65536;
    CHECK(img_load_mem(&c, prog, np, "p.jpg", NULL) == NULL);
    CHECK(c.stopped);
    CHECK_STR(c.err, "stopped");
    free(base);
    free(prog);
    free(px);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_rgb_gray(&ctx);
    test_cmyk(&ctx);
    test_orientation(&ctx);
    test_bad(&ctx);
    test_oom();
    test_progressive_scans_count();
    return check_done("rt_load_jpeg");
}
