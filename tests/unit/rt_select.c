/* Unit tests of runtime/select: exact masks of rectangles, polygons and
 * ellipses, combination ops, magic wand with tolerance, feathering, growing,
 * applying a filter inside a selection, the gray-plane helpers, and failure
 * paths (bad arguments, out of memory, stop). */
#include "check.h"
#include "testpng.h"
#include "codec/png_io.h"
#include "image/select.h"

#include <stdlib.h>

static uint8_t at(const RsImage *s, int x, int y)
{
    return rs_px(s, x, y)[0];
}

/* Compare a selection with a w x h table of expected amounts. */
static void check_mask(const RsImage *s, const uint8_t *want, int line)
{
    int bad = 0;
    for (int y = 0; y < s->h; y++)
        for (int x = 0; x < s->w; x++) {
            const uint8_t *p = rs_px(s, x, y);
            if (p[0] != want[y * s->w + x] || p[1] != p[0] || p[2] != p[0] || p[3] != 255) {
                if (bad++ < 4)
                    fprintf(stderr, "line %d: (%d,%d) = %d, expected %d\n", line, x, y, p[0],
                            want[y * s->w + x]);
            }
        }
    CHECK_INT(bad, 0);
}

static void test_rect(RsCtx *ctx)
{
    RsImage *s = img_sel_new(ctx, 6, 4, 0);
    CHECK_INT(img_sel_rect(ctx, s, 1, 1, 3, 2, IMG_SEL_REPLACE), RS_OK);
    static const uint8_t want[] = {0, 0,   0,   0,   0, 0,  /* */
                                   0, 255, 255, 255, 0, 0,  /* x 1..3, y 1..2 */
                                   0, 255, 255, 255, 0, 0,  /* */
                                   0, 0,   0,   0,   0, 0};
    check_mask(s, want, __LINE__);
    /* fractional: [0.5, 1.5) x [0, 1) covers half of pixels 0 and 1 -> 127.5 -> 128;
     * [0.25, 0.75)^2 inside pixel (0, 1)... shifted down one row: a quarter -> 63.75 -> 64 */
    CHECK_INT(img_sel_rect(ctx, s, 0.5, 0, 1, 1, IMG_SEL_REPLACE), RS_OK);
    CHECK_INT(img_sel_rect(ctx, s, 0.25, 1.25, 0.5, 0.5, IMG_SEL_ADD), RS_OK);
    static const uint8_t want2[] = {128, 128, 0, 0, 0, 0, /* */
                                    64,  0,   0, 0, 0, 0, /* */
                                    0,   0,   0, 0, 0, 0, /* */
                                    0,   0,   0, 0, 0, 0};
    check_mask(s, want2, __LINE__);
    /* a rectangle partly or wholly off the image is clipped */
    CHECK_INT(img_sel_rect(ctx, s, -10, -10, 12, 11, IMG_SEL_REPLACE), RS_OK);
    CHECK_INT(at(s, 1, 0), 255);
    CHECK_INT(at(s, 2, 0), 0);
    CHECK_INT(at(s, 0, 1), 0);
    CHECK_INT(img_sel_rect(ctx, s, 1e300, -1e300, 1e300, 1e300, IMG_SEL_REPLACE), RS_OK);
    CHECK_INT(at(s, 0, 0), 0);
    /* errors */
    CHECK_INT(img_sel_rect(ctx, s, NAN, 0, 1, 1, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "select rect: coordinates must be finite numbers");
    CHECK_INT(img_sel_rect(ctx, s, 0, 0, -1, 1, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "select rect: size must not be negative, got -1x1");
    CHECK_INT(img_sel_rect(ctx, s, 0, 0, 1, 1, (ImgSelOp)9), RS_ERR);
    CHECK_STR(ctx->err, "select rect: unknown selection operation 9");
    rs_image_free(ctx, s);
}

static void test_ops(RsCtx *ctx)
{
    RsImage *s = img_sel_new(ctx, 4, 1, 0);
    /* pixels: rect A = x 0..1, rect B = x 1..2 */
    img_sel_rect(ctx, s, 0, 0, 2, 1, IMG_SEL_REPLACE);
    img_sel_rect(ctx, s, 1, 0, 2, 1, IMG_SEL_ADD);
    check_mask(s, (const uint8_t[]){255, 255, 255, 0}, __LINE__);
    img_sel_rect(ctx, s, 0, 0, 2, 1, IMG_SEL_REPLACE);
    img_sel_rect(ctx, s, 1, 0, 2, 1, IMG_SEL_SUBTRACT);
    check_mask(s, (const uint8_t[]){255, 0, 0, 0}, __LINE__);
    img_sel_rect(ctx, s, 0, 0, 2, 1, IMG_SEL_REPLACE);
    img_sel_rect(ctx, s, 1, 0, 2, 1, IMG_SEL_INTERSECT);
    check_mask(s, (const uint8_t[]){0, 255, 0, 0}, __LINE__);
    img_sel_invert(s);
    check_mask(s, (const uint8_t[]){255, 0, 255, 255}, __LINE__);
    /* fuzzy amounts: m = 200, s = 100: add max = 200, subtract min(200, 155) = 155,
     * intersect min = 100 */
    RsImage *shape = img_sel_new(ctx, 4, 1, 100);
    img_sel_fill(s, 200);
    CHECK_INT(img_sel_combine(ctx, s, shape, IMG_SEL_ADD), RS_OK);
    CHECK_INT(at(s, 0, 0), 200);
    CHECK_INT(img_sel_combine(ctx, s, shape, IMG_SEL_SUBTRACT), RS_OK);
    CHECK_INT(at(s, 0, 0), 155);
    CHECK_INT(img_sel_combine(ctx, s, shape, IMG_SEL_INTERSECT), RS_OK);
    CHECK_INT(at(s, 0, 0), 100);
    RsImage *wrong = img_sel_new(ctx, 3, 1, 0);
    CHECK_INT(img_sel_combine(ctx, s, wrong, IMG_SEL_ADD), RS_ERR);
    CHECK_STR(ctx->err, "select: mask is 3x1, selection is 4x1");
    int x0, y0, x1, y1;
    img_sel_fill(s, 0);
    CHECK(!img_sel_bounds(s, &x0, &y0, &x1, &y1));
    rs_px(s, 2, 0)[0] = 1;
    CHECK(img_sel_bounds(s, &x0, &y0, &x1, &y1) && x0 == 2 && x1 == 2 && y0 == 0 && y1 == 0);
    rs_image_free(ctx, wrong);
    rs_image_free(ctx, shape);
    rs_image_free(ctx, s);
}

static void test_polygon(RsCtx *ctx)
{
    /* an axis-aligned square polygon equals the rectangle exactly */
    RsImage *a = img_sel_new(ctx, 6, 5, 0), *b = img_sel_new(ctx, 6, 5, 0);
    const double sq[] = {1, 1, 4, 1, 4, 3, 1, 3};
    CHECK_INT(img_sel_polygon(ctx, a, sq, 4, IMG_SEL_REPLACE), RS_OK);
    img_sel_rect(ctx, b, 1, 1, 3, 2, IMG_SEL_REPLACE);
    CHECK(rs_image_equal(a, b));
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    /* triangle (0,0) (4,0) (0,4): pixels with i + j < 3 are inside; i + j = 3 are cut
     * corner to corner by x + y = 4, on each sub-scanline the covered length in the
     * pixel is linear in y, so the 16 midpoints give exactly 1/2 -> 127.5 -> 128 */
    RsImage *t = img_sel_new(ctx, 4, 4, 0);
    const double tri[] = {0, 0, 4, 0, 0, 4};
    CHECK_INT(img_sel_polygon(ctx, t, tri, 3, IMG_SEL_REPLACE), RS_OK);
    static const uint8_t want[] = {255, 255, 255, 128, /* */
                                   255, 255, 128, 0,   /* */
                                   255, 128, 0,   0,   /* */
                                   128, 0,   0,   0};
    check_mask(t, want, __LINE__);
    /* clockwise or counter-clockwise, the same; a square walked twice (winding 2)
     * is still fully selected under the nonzero rule */
    const double tri_ccw[] = {0, 0, 0, 4, 4, 0};
    img_sel_fill(t, 0);
    img_sel_polygon(ctx, t, tri_ccw, 3, IMG_SEL_REPLACE);
    check_mask(t, want, __LINE__);
    const double twice[] = {0, 0, 2, 0, 2, 2, 0, 2, 0, 0, 2, 0, 2, 2, 0, 2};
    img_sel_polygon(ctx, t, twice, 8, IMG_SEL_REPLACE);
    CHECK_INT(at(t, 1, 1), 255);
    CHECK_INT(at(t, 2, 2), 0);
    /* errors */
    CHECK_INT(img_sel_polygon(ctx, t, tri, 2, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "select polygon: needs at least 3 points, got 2");
    const double bad[] = {0, 0, 1, INFINITY, 2, 2};
    CHECK_INT(img_sel_polygon(ctx, t, bad, 3, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "select polygon: coordinates must be finite numbers");
    rs_image_free(ctx, t);
}

/* Area of the ellipse inside pixel (x, y) by 256 x 256 point sampling: an
 * oracle independent of the sub-scanline rasterizer. */
static double ellipse_area(double cx, double cy, double rx, double ry, int x, int y)
{
    int in = 0;
    for (int j = 0; j < 256; j++)
        for (int i = 0; i < 256; i++) {
            double dx = (x + (i + 0.5) / 256 - cx) / rx, dy = (y + (j + 0.5) / 256 - cy) / ry;
            in += dx * dx + dy * dy < 1.0;
        }
    return in / 65536.0;
}

static void test_ellipse(RsCtx *ctx)
{
    /* circle r = 2 centred on the corner (3, 3) of a 6x6: the four middle pixels are
     * inside, the image corners outside, and the mask is symmetric */
    RsImage *s = img_sel_new(ctx, 6, 6, 0);
    CHECK_INT(img_sel_ellipse(ctx, s, 3, 3, 2, 2, IMG_SEL_REPLACE), RS_OK);
    CHECK(at(s, 2, 2) == 255 && at(s, 3, 2) == 255 && at(s, 2, 3) == 255 && at(s, 3, 3) == 255);
    CHECK_INT(at(s, 0, 0), 0);
    CHECK_INT(at(s, 5, 5), 0);
    int sym = 0, worst = 0;
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 6; x++) {
            sym += at(s, x, y) != at(s, 5 - x, y) || at(s, x, y) != at(s, y, x);
            int want = (int)(ellipse_area(3, 3, 2, 2, x, y) * 255 + 0.5);
            worst = abs(at(s, x, y) - want) > worst ? abs(at(s, x, y) - want) : worst;
        }
    CHECK_INT(sym, 0);
    /* the exact mask. With the centre at the origin, one quadrant of the circle
     * (area pi) covers pixel [0,1]^2 fully; pixel [1,2]x[0,1] has area
     * (sqrt3 - 1) + int_sqrt3^2 sqrt(4 - x^2) dx = .7321 + (pi - (sqrt3/2 + 2pi/3))
     * = .7321 + .1812 = .9133 -> 232.9; pixel [1,2]^2 has pi - 1 - 2 * .9133 = .3150
     * -> 80.3 */
    static const uint8_t want[36] = {0, 0,   0,   0,   0,   0, /* */
                                     0, 80,  233, 233, 80,  0, /* */
                                     0, 233, 255, 255, 233, 0, /* */
                                     0, 233, 255, 255, 233, 0, /* */
                                     0, 80,  233, 233, 80,  0, /* */
                                     0, 0,   0,   0,   0,   0};
    check_mask(s, want, __LINE__);
    /* within 3/255 of the sampled area (measured worst: see the message) */
    if (worst > 3)
        fprintf(stderr, "ellipse worst %d\n", worst);
    CHECK(worst <= 3);
    /* the total equals the area pi r^2 = 12.566 within 0.05 pixels */
    double total = 0;
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 6; x++)
            total += at(s, x, y) / 255.0;
    CHECK_NEAR(total, 3.14159265358979 * 4, 0.05);
    /* a degenerate ellipse selects nothing (replace clears) */
    CHECK_INT(img_sel_ellipse(ctx, s, 3, 3, 0, 2, IMG_SEL_REPLACE), RS_OK);
    CHECK(!img_sel_bounds(s, &(int){0}, &(int){0}, &(int){0}, &(int){0}));
    CHECK_INT(img_sel_ellipse(ctx, s, 3, 3, -1, 2, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "select ellipse: radii must not be negative, got -1, 2");
    rs_image_free(ctx, s);
    /* a larger ellipse minus a smaller one, viewed then hashed */
    RsImage *big = img_sel_new(ctx, 64, 48, 0);
    img_sel_ellipse(ctx, big, 32, 24, 30, 20, IMG_SEL_REPLACE);
    img_sel_ellipse(ctx, big, 40, 20, 10.5, 7.25, IMG_SEL_SUBTRACT);
    if (getenv("GFX_WRITE_PNG")) {
        png_save(ctx, "rt_select_ellipse.png", big, NULL);
        printf("ellipse %016llx\n", (unsigned long long)test_image_hash(big));
    }
    /* viewed: a white 60x40 ellipse with a black 21x14.5 hole up and right */
    CHECK(test_image_hash(big) == 0xff75422fb65c66a3ULL);
    rs_image_free(ctx, big);
}

static void test_wand(RsCtx *ctx)
{
    /* 7x3: columns 0..2 gray 100 (pixel (1,1) is 105), column 3 red, columns 4..6
     * gray 100 again, pixel (6,2) gray 97 */
    RsImage *im = rs_image_new(ctx, 7, 3, (const uint8_t[]){100, 100, 100, 255});
    for (int y = 0; y < 3; y++)
        memcpy(rs_px(im, 3, y), (const uint8_t[]){200, 0, 0, 255}, 4);
    rs_px(im, 1, 1)[0] = 105;
    rs_px(im, 6, 2)[2] = 97;
    RsImage *s = img_sel_new(ctx, 7, 3, 0);
    /* tolerance 0, contiguous: the left block without (1,1) */
    CHECK_INT(img_sel_color(ctx, s, im, 0, 0, 0, true, IMG_SEL_REPLACE), RS_OK);
    check_mask(s, (const uint8_t[]){255, 255, 255, 0, 0, 0, 0, /* */
                                    255, 0,   255, 0, 0, 0, 0, /* */
                                    255, 255, 255, 0, 0, 0, 0},
               __LINE__);
    /* tolerance 4 still excludes 105 (|105-100| = 5); 5 includes it */
    img_sel_color(ctx, s, im, 0, 0, 4, true, IMG_SEL_REPLACE);
    CHECK_INT(at(s, 1, 1), 0);
    img_sel_color(ctx, s, im, 0, 0, 5, true, IMG_SEL_REPLACE);
    CHECK_INT(at(s, 1, 1), 255);
    CHECK_INT(at(s, 4, 0), 0); /* the red column separates the blocks */
    /* global: both blocks; 97 is within 5 too, red is not */
    img_sel_color(ctx, s, im, 0, 0, 5, false, IMG_SEL_REPLACE);
    check_mask(s, (const uint8_t[]){255, 255, 255, 0, 255, 255, 255, /* */
                                    255, 255, 255, 0, 255, 255, 255, /* */
                                    255, 255, 255, 0, 255, 255, 255},
               __LINE__);
    img_sel_color(ctx, s, im, 0, 0, 2, false, IMG_SEL_REPLACE);
    CHECK_INT(at(s, 6, 2), 0);
    /* 4-connected only: a diagonal neighbour does not join */
    RsImage *d = rs_image_new(ctx, 2, 2, (const uint8_t[]){0, 0, 0, 255});
    memcpy(rs_px(d, 1, 1), rs_px(d, 0, 0), 4);
    memcpy(rs_px(d, 1, 0), (const uint8_t[]){255, 255, 255, 255}, 4);
    memcpy(rs_px(d, 0, 1), (const uint8_t[]){255, 255, 255, 255}, 4);
    RsImage *ds = img_sel_new(ctx, 2, 2, 0);
    img_sel_color(ctx, ds, d, 0, 0, 0, true, IMG_SEL_REPLACE);
    check_mask(ds, (const uint8_t[]){255, 0, 0, 0}, __LINE__);
    /* a spiral-ish maze: contiguous fill follows a long winding path */
    RsImage *maze = rs_image_new(ctx, 41, 41, (const uint8_t[]){255, 255, 255, 255});
    for (int k = 2; k < 20; k += 2)
        for (int i = k; i <= 40 - k; i++) { /* square rings with a gap */
            const uint8_t black[4] = {0, 0, 0, 255};
            if (i != k + 1) {
                memcpy(rs_px(maze, i, k), black, 4);
                memcpy(rs_px(maze, i, 40 - k), black, 4);
                memcpy(rs_px(maze, k, i), black, 4);
                memcpy(rs_px(maze, 40 - k, i), black, 4);
            }
        }
    RsImage *ms = img_sel_new(ctx, 41, 41, 0);
    CHECK_INT(img_sel_color(ctx, ms, maze, 0, 0, 10, true, IMG_SEL_REPLACE), RS_OK);
    CHECK_INT(at(ms, 20, 20), 255); /* reached the centre through the gaps */
    CHECK_INT(at(ms, 2, 2), 0);
    /* errors */
    CHECK_INT(img_sel_color(ctx, s, im, 7, 0, 5, true, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "magic wand: point (7, 0) is outside the 7x3 image");
    CHECK_INT(img_sel_color(ctx, s, im, 0, 0, 256, true, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "magic wand: tolerance must be 0..255, got 256");
    CHECK_INT(img_sel_color(ctx, ds, im, 0, 0, 5, true, IMG_SEL_REPLACE), RS_ERR);
    CHECK_STR(ctx->err, "magic wand: image is 7x3, selection is 2x2");
    rs_image_free(ctx, maze);
    rs_image_free(ctx, ms);
    rs_image_free(ctx, d);
    rs_image_free(ctx, ds);
    rs_image_free(ctx, s);
    rs_image_free(ctx, im);
}

static void test_feather_and_blur(RsCtx *ctx)
{
    /* sigma 0.8: box widths (Kovesi) 1, 1, 3, so one 3-box each way. An impulse of
     * 255 (65280 in 8.8) -> rows: 65280/3 = 21760 each; columns: (21760+1)/3 = 7253
     * -> (7253+128) >> 8 = 28 on the 3x3 around it, 0 elsewhere */
    RsImage *s = img_sel_new(ctx, 5, 5, 0);
    rs_px(s, 2, 2)[0] = 255;
    CHECK_INT(img_sel_feather(ctx, s, 0.8), RS_OK);
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 5; x++)
            CHECK_INT(at(s, x, y), (abs(x - 2) <= 1 && abs(y - 2) <= 1) ? 28 : 0);
    CHECK_INT(rs_px(s, 2, 2)[1], 28);
    /* feathering a full selection keeps it full (edges extend) */
    img_sel_fill(s, 255);
    CHECK_INT(img_sel_feather(ctx, s, 3), RS_OK);
    CHECK_INT(at(s, 0, 0), 255);
    /* radius 0 changes nothing; bad radii */
    CHECK_INT(img_sel_feather(ctx, s, 0), RS_OK);
    CHECK_INT(img_sel_feather(ctx, s, NAN), RS_ERR);
    CHECK_STR(ctx->err, "feather: radius must be 0..1000, got nan");
    rs_image_free(ctx, s);
    /* a half-plane edge feathered by 4 is symmetric about the edge and monotone */
    RsImage *h = img_sel_new(ctx, 40, 3, 0);
    img_sel_rect(ctx, h, 20, 0, 20, 3, IMG_SEL_REPLACE);
    CHECK_INT(img_sel_feather(ctx, h, 4), RS_OK);
    int mono = 1, symm = 1;
    for (int x = 1; x < 40; x++)
        mono &= at(h, x, 1) >= at(h, x - 1, 1);
    for (int x = 0; x < 20; x++)
        symm &= abs(at(h, x, 1) + at(h, 39 - x, 1) - 255) <= 1;
    CHECK(mono && symm);
    CHECK(at(h, 19, 1) > 90 && at(h, 19, 1) < 128);
    CHECK_INT(at(h, 0, 1), 0);
    CHECK_INT(at(h, 39, 1), 255);
    rs_image_free(ctx, h);
    /* a plane blur with zero edges spreads an alpha channel and keeps its sum
     * (within rounding) when the kernel stays inside */
    RsImage *a = rs_image_new(ctx, 31, 31, NULL);
    rs_px(a, 15, 15)[3] = 255;
    rs_px(a, 14, 15)[3] = 255;
    ImgPlane p = img_plane_of(a, 3);
    CHECK_INT(img_plane_blur(ctx, &p, 2.0, false), RS_OK);
    int sum = 0;
    for (int y = 0; y < 31; y++)
        for (int x = 0; x < 31; x++)
            sum += rs_px(a, x, y)[3];
    CHECK(abs(sum - 510) <= 40);
    CHECK_INT(rs_px(a, 15, 15)[0], 0); /* other channels untouched */
    CHECK_INT(img_plane_blur(ctx, &p, 1001, false), RS_ERR);
    CHECK_STR(ctx->err, "blur: sigma must be 0..1000, got 1001");
    rs_image_free(ctx, a);
}

static void test_grow(RsCtx *ctx)
{
    /* one pixel grown by 2 is the disc dx^2 + dy^2 <= 4: 13 pixels */
    RsImage *s = img_sel_new(ctx, 7, 7, 0);
    rs_px(s, 3, 3)[0] = 255;
    CHECK_INT(img_sel_grow(ctx, s, 2), RS_OK);
    int n = 0, bad = 0;
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 7; x++) {
            int in = (x - 3) * (x - 3) + (y - 3) * (y - 3) <= 4;
            n += at(s, x, y) == 255;
            bad += at(s, x, y) != (in ? 255 : 0);
        }
    CHECK_INT(n, 13);
    CHECK_INT(bad, 0);
    /* shrinking the disc by 2 leaves its centre only */
    CHECK_INT(img_sel_grow(ctx, s, -2), RS_OK);
    n = 0;
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 7; x++)
            n += at(s, x, y) != 0;
    CHECK(n == 1 && at(s, 3, 3) == 255);
    /* the image border does not shrink a full selection */
    img_sel_fill(s, 255);
    CHECK_INT(img_sel_grow(ctx, s, -3), RS_OK);
    CHECK_INT(at(s, 0, 0), 255);
    /* a plane dilation with outside = 0 vs erosion with outside = 0 at the border */
    RsImage *a = rs_image_new(ctx, 5, 1, (const uint8_t[]){0, 0, 0, 255});
    ImgPlane p = img_plane_of(a, 3);
    CHECK_INT(img_plane_erode(ctx, &p, 1, 0), RS_OK);
    CHECK(rs_px(a, 0, 0)[3] == 0 && rs_px(a, 1, 0)[3] == 0 && rs_px(a, 2, 0)[3] == 0);
    rs_image_fill(a, (const uint8_t[]){0, 0, 0, 255});
    CHECK_INT(img_plane_erode(ctx, &p, 1, 255), RS_OK);
    CHECK(rs_px(a, 0, 0)[3] == 255 && rs_px(a, 4, 0)[3] == 255);
    CHECK_INT(img_sel_grow(ctx, s, 2000), RS_ERR);
    CHECK_STR(ctx->err, "grow: radius must be -1000..1000, got 2000");
    CHECK_INT(img_plane_dilate(ctx, &p, -1, 0), RS_ERR);
    CHECK_STR(ctx->err, "dilate: radius must be 0..1000, got -1");
    rs_image_free(ctx, a);
    rs_image_free(ctx, s);
}

static void test_apply_masked(RsCtx *ctx)
{
    RsImage *before = rs_image_new(ctx, 3, 1, (const uint8_t[]){100, 100, 100, 255});
    RsImage *dst = rs_image_new(ctx, 3, 1, (const uint8_t[]){200, 0, 255, 55});
    RsImage *sel = img_sel_new(ctx, 3, 1, 0);
    rs_px(sel, 1, 0)[0] = 128;
    rs_px(sel, 2, 0)[0] = 255;
    CHECK_INT(img_apply_masked(dst, before, sel), RS_OK);
    /* s = 0: before; s = 255: filtered; s = 128: (100*127 + 200*128 + 127)/255 = 150,
     * G (100*127 + 0 + 127)/255 = 50, B (12700 + 32640 + 127)/255 = 178,
     * A (255*127 + 55*128 + 127)/255 = 155 */
    const uint8_t *p = rs_px(dst, 0, 0);
    CHECK(p[0] == 100 && p[1] == 100 && p[2] == 100 && p[3] == 255);
    CHECK(p[4] == 150 && p[5] == 50 && p[6] == 178 && p[7] == 155);
    CHECK(p[8] == 200 && p[9] == 0 && p[10] == 255 && p[11] == 55);
    CHECK_INT(img_apply_masked(dst, before, NULL), RS_OK);
    RsImage *small = img_sel_new(ctx, 2, 1, 0);
    CHECK_INT(img_apply_masked(dst, before, small), RS_ERR);
    CHECK_INT(img_apply_masked(dst, small, sel), RS_ERR);
    rs_image_free(ctx, small);
    rs_image_free(ctx, sel);
    rs_image_free(ctx, dst);
    rs_image_free(ctx, before);
}

/* Every allocation of every operation failing in turn: no leak, no crash,
 * "out of memory" as the reason. */
static void test_oom(void)
{
    RsCtx plain;
    rs_ctx_init(&plain);
    RsImage *img = rs_image_new(&plain, 300, 20, (const uint8_t[]){9, 9, 9, 255});
    const double tri[] = {0, 0, 300, 0, 0, 20};
    for (int budget = 0; budget < 10; budget++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        ctx.alloc = failing_alloc;
        RsImage *s = img_sel_new(&plain, 300, 20, 0);
        int rc[6];
        alloc_budget = budget;
        rc[0] = img_sel_ellipse(&ctx, s, 10, 10, 5, 5, IMG_SEL_REPLACE);
        alloc_budget = budget;
        rc[1] = img_sel_polygon(&ctx, s, tri, 3, IMG_SEL_ADD);
        alloc_budget = budget;
        rc[2] = img_sel_color(&ctx, s, img, 0, 0, 0, true, IMG_SEL_REPLACE);
        alloc_budget = budget;
        rc[3] = img_sel_feather(&ctx, s, 2);
        alloc_budget = budget;
        rc[4] = img_sel_grow(&ctx, s, 2);
        alloc_budget = budget;
        rc[5] = img_sel_grow(&ctx, s, -2);
        for (int i = 0; i < 6; i++)
            CHECK(rc[i] == RS_OK || (rc[i] == RS_ERR && strcmp(ctx.err, "out of memory") == 0));
        if (budget == 0)
            for (int i = 0; i < 6; i++)
                CHECK_INT(rc[i], RS_ERR);
        rs_image_free(&plain, s);
    }
    rs_image_free(&plain, img);
}

static int stop_now(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return 1;
}

static void test_stop(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.tick = stop_now;
    RsImage *img = rs_image_new(&ctx, 512, 300, (const uint8_t[]){9, 9, 9, 255});
    RsImage *s = img_sel_new(&ctx, 512, 300, 0);
    CHECK_INT(img_sel_rect(&ctx, s, 0, 0, 512, 300, IMG_SEL_REPLACE), RS_STOP);
    CHECK_INT(img_sel_color(&ctx, s, img, 0, 0, 0, true, IMG_SEL_REPLACE), RS_STOP);
    CHECK_INT(img_sel_feather(&ctx, s, 2), RS_STOP);
    CHECK_INT(img_sel_grow(&ctx, s, 2), RS_STOP);
    CHECK_STR(ctx.err, "stopped");
    rs_image_free(&ctx, s);
    rs_image_free(&ctx, img);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_rect(&ctx);
    test_ops(&ctx);
    test_polygon(&ctx);
    test_ellipse(&ctx);
    test_wand(&ctx);
    test_feather_and_blur(&ctx);
    test_grow(&ctx);
    test_apply_masked(&ctx);
    test_oom();
    test_stop();
    return check_done("rt_select");
}
