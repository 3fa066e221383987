/* Unit tests of runtime/resample: known patterns for every filter (nearest
 * 2x of a 2x2, bilinear of a ramp, shrinking a checkerboard gives mid gray),
 * premultiplied alpha, size errors, crop / trim / canvas size exact
 * rectangles, fit rectangles, drawing with clipping, OOM and stop. */
#include "check.h"
#include "codec/load.h"
#include "codec/png_io.h"
#include "image/resample.h"

#include <stdlib.h>

static void set(RsImage *im, int x, int y, int r, int g, int b, int a)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = (uint8_t)r, p[1] = (uint8_t)g, p[2] = (uint8_t)b, p[3] = (uint8_t)a;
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

static RsImage *gray_image(RsCtx *ctx, int w, int h, const int *v)
{
    RsImage *im = rs_image_new(ctx, w, h, NULL);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            set(im, x, y, v[y * w + x], v[y * w + x], v[y * w + x], 255);
    return im;
}

/* {====== Known patterns ======} */

static void test_nearest(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 2, 2, NULL);
    set(im, 0, 0, 255, 0, 0, 255);
    set(im, 1, 0, 0, 255, 0, 255);
    set(im, 0, 1, 0, 0, 255, 255);
    set(im, 1, 1, 9, 9, 9, 100);
    RsImage *big = img_resize(ctx, im, 4, 4, IMG_RS_NEAREST);
    CHECK(big != NULL);
    for (int y = 0; big && y < 4; y++)
        for (int x = 0; x < 4; x++)
            CHECK(memcmp(rs_px(big, x, y), rs_px(im, x / 2, y / 2), 4) == 0);
    /* 4x4 -> 2x2 samples pixel centres 1 and 3 */
    RsImage *back = img_resize(ctx, big, 2, 2, IMG_RS_NEAREST);
    CHECK(back && rs_image_equal(back, im));
    /* row 0, 2 -> 3: sample points 1/3, 1, 5/3 -> pixels 0, 1, 1 */
    RsImage *row = img_crop(ctx, im, 0, 0, 2, 1);
    RsImage *three = img_resize(ctx, row, 3, 1, IMG_RS_NEAREST);
    rs_image_free(ctx, row);
    CHECK(three && px_is(three, 0, 0, 255, 0, 0, 255) && px_is(three, 1, 0, 0, 255, 0, 255) &&
          px_is(three, 2, 0, 0, 255, 0, 255));
    rs_image_free(ctx, three);
    rs_image_free(ctx, back);
    rs_image_free(ctx, big);
    rs_image_free(ctx, im);
}

/* Bilinear 4 -> 8 of the ramp 0, 40, 80, 120: output j samples at
 * (j + 0.5) / 2 - 0.5 in pixel-centre units: -0.25, 0.25, ... 3.25;
 * the ends see one pixel only (taps outside are dropped):
 * 0, 0.75*0+0.25*40 = 10, 30, 50, 70, 90, 110, 120. */
static void test_bilinear_ramp(RsCtx *ctx)
{
    static const int ramp[4] = {0, 40, 80, 120}, want[8] = {0, 10, 30, 50, 70, 90, 110, 120};
    RsImage *h = gray_image(ctx, 4, 1, ramp), *v = gray_image(ctx, 1, 4, ramp);
    RsImage *h2 = img_resize(ctx, h, 8, 1, IMG_RS_BILINEAR);
    RsImage *v2 = img_resize(ctx, v, 1, 8, IMG_RS_BILINEAR);
    CHECK(h2 && v2);
    for (int i = 0; h2 && v2 && i < 8; i++) {
        CHECK(px_is(h2, i, 0, want[i], want[i], want[i], 255));
        CHECK(px_is(v2, 0, i, want[i], want[i], want[i], 255));
    }
    /* 2x shrink of 0,40,80,120 with the triangle widened to 2 pixels:
     * output 0 at centre 1.0 (source units): taps 0 (w 3/4), 1 (3/4),
     * 2 (1/4) -> (0*3 + 40*3 + 80) / 7 = 28.57 -> 29; output 1 at 3.0:
     * taps 1 (1/4), 2 (3/4), 3 (3/4) -> (40 + 240 + 360) / 7 = 91.43 -> 91 */
    RsImage *h3 = img_resize(ctx, h, 2, 1, IMG_RS_BILINEAR);
    CHECK(h3 && px_is(h3, 0, 0, 29, 29, 29, 255) && px_is(h3, 1, 0, 91, 91, 91, 255));
    rs_image_free(ctx, h3);
    rs_image_free(ctx, h2);
    rs_image_free(ctx, v2);
    rs_image_free(ctx, h);
    rs_image_free(ctx, v);
}

static RsImage *checker(RsCtx *ctx, int n)
{
    RsImage *im = rs_image_new(ctx, n, n, NULL);
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            int v = (x + y) & 1 ? 255 : 0;
            set(im, x, y, v, v, v, 255);
        }
    return im;
}

/* Shrinking a 1-pixel checkerboard: every filtered output averages equal
 * amounts of black and white (the taps pair up symmetrically around each
 * centre), so it is mid gray, 127.5 -> 127 or 128; nearest aliases to pure
 * black or white. Near the border the dropped taps bias it a little. */
static void test_checker(RsCtx *ctx)
{
    RsImage *c = checker(ctx, 64);
    for (int f = IMG_RS_NEAREST; f < IMG_RS_COUNT; f++) {
        RsImage *s = img_resize(ctx, c, 8, 8, (ImgResample)f);
        RsImage *one = img_resize(ctx, c, 1, 1, (ImgResample)f);
        CHECK(s && one);
        if (!s || !one)
            continue;
        int bad = 0, worst = 0;
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                int v = rs_px(s, x, y)[0];
                /* all taps inside: centre +- support * 8 within 0..64 */
                int sup = f == IMG_RS_BILINEAR ? 8 : f == IMG_RS_BICUBIC ? 16 : 24;
                bool inner = (x * 8 + 4 >= sup && x * 8 + 4 + sup <= 64) &&
                             (y * 8 + 4 >= sup && y * 8 + 4 + sup <= 64);
                if (f == IMG_RS_NEAREST)
                    bad += v != 0 && v != 255;
                else if (inner)
                    bad += v != 127 && v != 128;
                worst = abs(v - 128) > worst ? abs(v - 128) : worst;
            }
        CHECK_INT(bad, 0);
        if (getenv("RT_RESAMPLE_DUMP"))
            printf("checker %s: worst border difference %d\n", img_resample_name((ImgResample)f), worst);
        if (f != IMG_RS_NEAREST) {
            CHECK(worst <= 2); /* border pixels (measured: 1) */
            int v = rs_px(one, 0, 0)[0];
            CHECK(v == 127 || v == 128);
        }
        rs_image_free(ctx, s);
        rs_image_free(ctx, one);
    }
    rs_image_free(ctx, c);
}

/* A constant image stays exactly constant under every filter and size. */
static void test_constant(RsCtx *ctx)
{
    uint8_t c1[4] = {10, 200, 30, 255}, c2[4] = {10, 200, 30, 128};
    for (int k = 0; k < 2; k++) {
        RsImage *im = rs_image_new(ctx, 7, 5, k ? c2 : c1);
        static const int sizes[3][2] = {{13, 3}, {3, 11}, {1, 1}};
        for (int f = 0; f < IMG_RS_COUNT; f++)
            for (int s = 0; s < 3; s++) {
                RsImage *o = img_resize(ctx, im, sizes[s][0], sizes[s][1], (ImgResample)f);
                RsImage *want = rs_image_new(ctx, sizes[s][0], sizes[s][1], k ? c2 : c1);
                CHECK(o && rs_image_equal(o, want));
                rs_image_free(ctx, o);
                rs_image_free(ctx, want);
            }
        rs_image_free(ctx, im);
    }
}

/* Transparent red beside opaque blue: filtering premultiplied keeps the red
 * out. Output 1 of 2 -> 4 takes 3/4 of the transparent pixel and 1/4 of
 * the blue one: alpha 63.75 -> 64, colour pure blue. */
static void test_premultiplied(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 2, 1, NULL);
    set(im, 0, 0, 255, 0, 0, 0);
    set(im, 1, 0, 0, 0, 255, 255);
    RsImage *o = img_resize(ctx, im, 4, 1, IMG_RS_BILINEAR);
    CHECK(o && px_is(o, 0, 0, 0, 0, 0, 0) && px_is(o, 1, 0, 0, 0, 255, 64) &&
          px_is(o, 2, 0, 0, 0, 255, 191) && px_is(o, 3, 0, 0, 0, 255, 255));
    rs_image_free(ctx, o);
    rs_image_free(ctx, im);
}

/* Catmull-Rom overshoots at a step; the result is clamped, never wraps. */
static void test_bicubic_step(RsCtx *ctx)
{
    static const int step[4] = {0, 0, 255, 255};
    RsImage *im = gray_image(ctx, 4, 1, step);
    for (int f = IMG_RS_BICUBIC; f <= IMG_RS_LANCZOS3; f++) {
        RsImage *o = img_resize(ctx, im, 16, 1, (ImgResample)f);
        CHECK(o != NULL);
        int mono = 1;
        for (int x = 1; o && x < 16; x++)
            mono &= rs_px(o, x, 0)[0] >= rs_px(o, x - 1, 0)[0];
        CHECK(mono || f == IMG_RS_LANCZOS3); /* Lanczos may ring past its clamp */
        /* bicubic: exact ends; Lanczos' positive third lobe rings a little
         * (measured 12 and 243), never wrapping around */
        if (f == IMG_RS_BICUBIC)
            CHECK(o && rs_px(o, 0, 0)[0] == 0 && rs_px(o, 15, 0)[0] == 255);
        else
            CHECK(o && rs_px(o, 0, 0)[0] < 20 && rs_px(o, 15, 0)[0] > 235);
        /* the symmetric midpoint between pixels 1 and 2 */
        CHECK(o && rs_px(o, 7, 0)[0] + rs_px(o, 8, 0)[0] == 255);
        rs_image_free(ctx, o);
    }
    rs_image_free(ctx, im);
}

/* Bicubic weights at the mid point (offsets 1.5 and 0.5): Keys a = -0.5
 * gives -0.0625 and 0.5625, so the 4 -> 8 output at centre 1.25 of the
 * ramp 0, 40, 80, 120 interpolates linearly: 50. */
static void test_bicubic_ramp(RsCtx *ctx)
{
    static const int ramp[4] = {0, 40, 80, 120};
    RsImage *im = gray_image(ctx, 4, 1, ramp);
    RsImage *o = img_resize(ctx, im, 8, 1, IMG_RS_BICUBIC);
    /* interior outputs reproduce the linear ramp exactly (cubic convolution
     * is exact on linear data when all 4 taps are inside) */
    CHECK(o && px_is(o, 3, 0, 50, 50, 50, 255) && px_is(o, 4, 0, 70, 70, 70, 255));
    rs_image_free(ctx, o);
    rs_image_free(ctx, im);
}

/* {====== Errors ======} */

static void test_sizes(RsCtx *ctx)
{
    RsImage *im = checker(ctx, 4);
    CHECK(img_resize(ctx, im, 0, 10, IMG_RS_BILINEAR) == NULL);
    CHECK_STR(ctx->err, "resize to 0x10: each side must be at least 1");
    CHECK(img_resize(ctx, im, 100000, 100000, IMG_RS_LANCZOS3) == NULL);
    CHECK_STR(ctx->err, "resize to 100000x100000: larger than the limit of 16384 pixels per side");
    CHECK(img_resize(ctx, im, 16384, 16384, IMG_RS_NEAREST) == NULL);
    CHECK_STR(ctx->err, "resize to 16384x16384: larger than the limit of 256 MiB of pixels");
    CHECK(img_resize(ctx, im, -5, 3, IMG_RS_NEAREST) == NULL);
    CHECK_STR(ctx->err, "resize to -5x3: each side must be at least 1");
    CHECK(img_canvas_size(ctx, im, 0, 0, IMG_ANCHOR_CENTER, NULL) == NULL);
    CHECK_STR(ctx->err, "canvas size to 0x0: each side must be at least 1");
    CHECK_INT(img_resample_parse("lanczos3"), IMG_RS_LANCZOS3);
    CHECK_INT(img_resample_parse("bicubic"), IMG_RS_BICUBIC);
    CHECK_INT(img_resample_parse("cubic"), -1);
    CHECK_STR(img_resample_name(IMG_RS_LANCZOS3), "lanczos");
    CHECK_INT(img_fit_parse("cover"), IMG_FIT_COVER);
    CHECK_INT(img_fit_parse("stretch"), -1);
    CHECK_INT(img_anchor_parse("bottom-right"), IMG_ANCHOR_SE);
    CHECK_INT(img_anchor_parse("c"), IMG_ANCHOR_CENTER);
    rs_image_free(ctx, im);
}

/* {====== Crop, trim, canvas size ======} */

/* 6x4 image where pixel (x, y) has R = x, G = y. */
static RsImage *coords(RsCtx *ctx, int w, int h)
{
    RsImage *im = rs_image_new(ctx, w, h, NULL);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            set(im, x, y, x, y, 7, 255);
    return im;
}

static void test_crop(RsCtx *ctx)
{
    RsImage *im = coords(ctx, 6, 4);
    RsImage *c = img_crop(ctx, im, 2, 1, 3, 2);
    CHECK(c && c->w == 3 && c->h == 2 && px_is(c, 0, 0, 2, 1, 7, 255) &&
          px_is(c, 2, 1, 4, 2, 7, 255));
    rs_image_free(ctx, c);
    c = img_crop(ctx, im, -2, 2, 4, 10); /* intersected: x 0..1, y 2..3 */
    CHECK(c && c->w == 2 && c->h == 2 && px_is(c, 0, 0, 0, 2, 7, 255) &&
          px_is(c, 1, 1, 1, 3, 7, 255));
    rs_image_free(ctx, c);
    CHECK(img_crop(ctx, im, 6, 0, 2, 2) == NULL);
    CHECK_STR(ctx->err, "crop 2x2 at 6,0 lies outside the 6x4 image");
    CHECK(img_crop(ctx, im, 0, 0, 0, 2) == NULL);
    CHECK_STR(ctx->err, "crop 0x2: each side must be at least 1");
    rs_image_free(ctx, im);
}

static void test_trim(RsCtx *ctx)
{
    uint8_t white[4] = {255, 255, 255, 255};
    RsImage *im = rs_image_new(ctx, 20, 15, white);
    for (int y = 6; y < 10; y++)
        for (int x = 5; x < 8; x++)
            set(im, x, y, 200, 0, 0, 255);
    ImgRect r = img_trim_rect(im, 0);
    CHECK(r.x == 5 && r.y == 6 && r.w == 3 && r.h == 4);
    /* faint noise in the border: kept at tolerance 0, trimmed at 2 */
    set(im, 0, 14, 254, 253, 255, 255);
    set(im, 19, 3, 255, 255, 255, 254);
    r = img_trim_rect(im, 0);
    CHECK(r.x == 0 && r.y == 3 && r.w == 20 && r.h == 12);
    r = img_trim_rect(im, 2);
    CHECK(r.x == 5 && r.y == 6 && r.w == 3 && r.h == 4);
    RsImage *t = img_trim(ctx, im, 2);
    CHECK(t && t->w == 3 && t->h == 4 && px_is(t, 0, 0, 200, 0, 0, 255));
    rs_image_free(ctx, t);
    /* uniform: nothing to trim */
    rs_image_fill(im, white);
    r = img_trim_rect(im, 0);
    CHECK(r.x == 0 && r.y == 0 && r.w == 20 && r.h == 15);
    rs_image_free(ctx, im);
}

static void test_canvas_size(RsCtx *ctx)
{
    RsImage *im = coords(ctx, 2, 2);
    uint8_t fill[4] = {1, 2, 3, 4};
    RsImage *c = img_canvas_size(ctx, im, 4, 3, IMG_ANCHOR_SE, fill);
    CHECK(c && px_is(c, 2, 1, 0, 0, 7, 255) && px_is(c, 3, 2, 1, 1, 7, 255) &&
          px_is(c, 1, 1, 1, 2, 3, 4) && px_is(c, 3, 0, 1, 2, 3, 4));
    rs_image_free(ctx, c);
    /* centre: slack 2 -> x 1; slack 1 -> y 0 */
    c = img_canvas_size(ctx, im, 4, 3, IMG_ANCHOR_CENTER, NULL);
    CHECK(c && px_is(c, 1, 0, 0, 0, 7, 255) && px_is(c, 0, 0, 0, 0, 0, 0) &&
          px_is(c, 2, 1, 1, 1, 7, 255) && px_is(c, 1, 2, 0, 0, 0, 0));
    rs_image_free(ctx, c);
    rs_image_free(ctx, im);
    /* smaller canvas crops: 1x1 centre of a 3x3 is its middle pixel */
    im = coords(ctx, 3, 3);
    c = img_canvas_size(ctx, im, 1, 1, IMG_ANCHOR_CENTER, NULL);
    CHECK(c && px_is(c, 0, 0, 1, 1, 7, 255));
    rs_image_free(ctx, c);
    c = img_canvas_size(ctx, im, 2, 1, IMG_ANCHOR_NE, NULL);
    CHECK(c && px_is(c, 0, 0, 1, 0, 7, 255) && px_is(c, 1, 0, 2, 0, 7, 255));
    rs_image_free(ctx, c);
    rs_image_free(ctx, im);
}

/* {====== Fit and draw ======} */

static int rect_is(ImgRect r, int x, int y, int w, int h)
{
    if (r.x == x && r.y == y && r.w == w && r.h == h)
        return 1;
    fprintf(stderr, "  rect %d,%d %dx%d, expected %d,%d %dx%d\n", r.x, r.y, r.w, r.h, x, y, w, h);
    return 0;
}

static void test_fit(RsCtx *ctx)
{
    ImgRect r;
    CHECK_INT(img_fit_rect(ctx, 400, 200, 100, 100, IMG_FIT_CONTAIN, IMG_ANCHOR_CENTER, &r), RS_OK);
    CHECK(rect_is(r, 0, 25, 100, 50));
    img_fit_rect(ctx, 400, 200, 100, 100, IMG_FIT_COVER, IMG_ANCHOR_CENTER, &r);
    CHECK(rect_is(r, -50, 0, 200, 100));
    img_fit_rect(ctx, 400, 200, 100, 100, IMG_FIT_COVER, IMG_ANCHOR_NW, &r);
    CHECK(rect_is(r, 0, 0, 200, 100));
    img_fit_rect(ctx, 400, 200, 100, 100, IMG_FIT_COVER, IMG_ANCHOR_SE, &r);
    CHECK(rect_is(r, -100, 0, 200, 100));
    img_fit_rect(ctx, 400, 200, 100, 100, IMG_FIT_FILL, IMG_ANCHOR_CENTER, &r);
    CHECK(rect_is(r, 0, 0, 100, 100));
    /* 3x2 into 10x10: 10 x 6.67 -> 7 rows, slack 3 -> y 1 */
    img_fit_rect(ctx, 3, 2, 10, 10, IMG_FIT_CONTAIN, IMG_ANCHOR_CENTER, &r);
    CHECK(rect_is(r, 0, 1, 10, 7));
    /* a tall image contained in a wide box, anchored right */
    img_fit_rect(ctx, 100, 300, 600, 150, IMG_FIT_CONTAIN, IMG_ANCHOR_E, &r);
    CHECK(rect_is(r, 550, 0, 50, 150));
    /* cover of a tall image: slack -150 centres at -75 */
    img_fit_rect(ctx, 100, 300, 150, 150, IMG_FIT_COVER, IMG_ANCHOR_CENTER, &r);
    CHECK(rect_is(r, 0, -150, 150, 450));
    CHECK_INT(img_fit_rect(ctx, 0, 5, 10, 10, IMG_FIT_CONTAIN, IMG_ANCHOR_CENTER, &r), RS_ERR);
    CHECK_STR(ctx->err, "fit 0x5 into 10x10: each side must be at least 1");
}

static void test_draw(RsCtx *ctx)
{
    RsImage *src = rs_image_new(ctx, 2, 2, NULL);
    set(src, 0, 0, 255, 0, 0, 255);
    set(src, 1, 0, 0, 255, 0, 255);
    set(src, 0, 1, 0, 0, 255, 255);
    set(src, 1, 1, 0, 0, 0, 0); /* transparent: leaves the canvas */
    uint8_t gray[4] = {50, 50, 50, 255};
    RsImage *img = rs_image_new(ctx, 8, 8, gray);
    uint8_t index[64];
    memset(index, 3, sizeof index);
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, img, index, 8, &pal);
    CHECK_INT(img_draw(ctx, &c, src, (ImgRect){1, 1, 4, 4}, IMG_RS_NEAREST), RS_OK);
    CHECK(px_is(img, 1, 1, 255, 0, 0, 255) && px_is(img, 2, 2, 255, 0, 0, 255));
    CHECK(px_is(img, 3, 1, 0, 255, 0, 255) && px_is(img, 1, 4, 0, 0, 255, 255));
    CHECK(px_is(img, 4, 4, 50, 50, 50, 255) && px_is(img, 0, 0, 50, 50, 50, 255));
    CHECK_INT(index[1 * 8 + 1], RS_NOINDEX);
    CHECK_INT(index[4 * 8 + 4], 3);
    CHECK_INT(index[0], 3);
    rs_image_free(ctx, img);
    rs_image_free(ctx, src);
}

/* Drawing a rectangle that hangs off the canvas resamples only the visible
 * part, and gives the same pixels as resizing it whole. */
static void test_draw_partial(RsCtx *ctx)
{
    const char *dir = getenv("GFX_DATA");
    char path[512];
    snprintf(path, sizeof path, "%s/coffee.png", dir ? dir : "../../../../examples/data");
    RsImage *photo = img_load_file(ctx, path, NULL);
    CHECK(photo != NULL);
    if (!photo)
        return;
    RsImage *src = img_crop(ctx, photo, 100, 100, 60, 40);
    for (int f = 0; f < IMG_RS_COUNT; f++) {
        ImgRect place = {-13, -7, 97, 53}; /* enlarges; also try a shrink below */
        for (int k = 0; k < 2; k++) {
            if (k)
                place = (ImgRect){-5, 3, 23, 17};
            RsImage *whole = img_resize(ctx, src, place.w, place.h, (ImgResample)f);
            RsImage *canvas = rs_image_new(ctx, 40, 30, NULL);
            RsCanvas c;
            RsPalette pal;
            rs_palette_default(&pal);
            rs_canvas_init(&c, canvas, NULL, 0, &pal);
            CHECK_INT(img_draw(ctx, &c, src, place, (ImgResample)f), RS_OK);
            int bad = 0;
            for (int y = 0; y < 30; y++)
                for (int x = 0; x < 40; x++) {
                    int sx = x - place.x, sy = y - place.y;
                    bool in = sx >= 0 && sy >= 0 && sx < place.w && sy < place.h;
                    const uint8_t *p = rs_px(canvas, x, y);
                    bad += in ? memcmp(p, rs_px(whole, sx, sy), 4) != 0 : p[3] != 0;
                }
            CHECK_INT(bad, 0);
            rs_image_free(ctx, canvas);
            rs_image_free(ctx, whole);
        }
    }
    rs_image_free(ctx, src);
    rs_image_free(ctx, photo);
}

/* {====== A photo: determinism and a golden hash (image checked by eye) ======} */

static void test_photo(RsCtx *ctx)
{
    const char *dir = getenv("GFX_DATA");
    char path[512];
    snprintf(path, sizeof path, "%s/astronaut.png", dir ? dir : "../../../../examples/data");
    RsImage *photo = img_load_file(ctx, path, NULL);
    CHECK(photo != NULL);
    if (!photo)
        return;
    /* 512x512 -> 160x120 of every filter, viewed side by side before these
     * were recorded (nearest aliased, bilinear soft, bicubic and Lanczos
     * sharper, no artifacts) */
    static const uint64_t golden[IMG_RS_COUNT] = {0x775b7cecd68ff2c4ULL, 0x112a7d29e1ecb453ULL,
                                                  0xdac12c3fcd218f37ULL, 0x1c20dd1d8b64655bULL};
    for (int f = 0; f < IMG_RS_COUNT; f++) {
        RsImage *a = img_resize(ctx, photo, 160, 120, (ImgResample)f);
        RsImage *b = img_resize(ctx, photo, 160, 120, (ImgResample)f);
        CHECK(a && b && rs_image_equal(a, b));
        uint64_t h = a ? check_fnv(a->px, (size_t)160 * 120 * 4, 0) : 0;
        if (getenv("RT_RESAMPLE_DUMP") && a) {
            char out[64];
            snprintf(out, sizeof out, "rt_resample_%s.png", img_resample_name((ImgResample)f));
            png_save(ctx, out, a, NULL);
            printf("%s: 0x%016llxULL\n", out, (unsigned long long)h);
        }
        if (golden[f])
            CHECK(h == golden[f]);
        rs_image_free(ctx, a);
        rs_image_free(ctx, b);
    }
    rs_image_free(ctx, photo);
}

/* {====== Out of memory and stop ======} */


static void test_oom(RsCtx *ctx)
{
    RsImage *im = checker(ctx, 16);
    for (int f = 0; f < IMG_RS_COUNT; f++) {
        int ok = 0;
        for (int n = 0; n < 30 && !ok; n++) {
            RsCtx c;
            rs_ctx_init(&c);
            c.alloc = failing_alloc;
            alloc_budget = n;
            RsImage *o = img_resize(&c, im, 5, 37, (ImgResample)f);
            if (o)
                ok = 1;
            else
                CHECK_STR(c.err, "out of memory");
            rs_image_free(&c, o);
        }
        CHECK(ok);
    }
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
    RsImage *im = checker(ctx, 64);
    RsCtx c;
    rs_ctx_init(&c);
    c.tick = stop_now;
    CHECK(img_resize(&c, im, 1000, 1000, IMG_RS_BICUBIC) == NULL);
    CHECK_STR(c.err, "stopped");
    CHECK(c.stopped);
    rs_image_free(ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_nearest(&ctx);
    test_bilinear_ramp(&ctx);
    test_checker(&ctx);
    test_constant(&ctx);
    test_premultiplied(&ctx);
    test_bicubic_step(&ctx);
    test_bicubic_ramp(&ctx);
    test_sizes(&ctx);
    test_crop(&ctx);
    test_trim(&ctx);
    test_canvas_size(&ctx);
    test_fit(&ctx);
    test_draw(&ctx);
    test_draw_partial(&ctx);
    test_photo(&ctx);
    test_oom(&ctx);
    test_stop(&ctx);
    return check_done("rt_resample");
}
