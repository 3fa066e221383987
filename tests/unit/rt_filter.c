/* Unit tests of runtime/filter: edge modes, convolution against small
 * hand-computed kernels, blurs (sums, symmetry, a slow reference), edges,
 * rank filters, seeded noise, effects, distortions, selections, bad
 * parameters, out of memory and stopping. */
#include "check.h"
#include "testpng.h"
#include "image/filter.h"
#include "codec/png_io.h"

#include <png.h>
#include <stdlib.h>
#include <unistd.h>

/* {====== Helpers ======} */

/* A w x h opaque image filled with gray v. */
static RsImage *flat(RsCtx *ctx, int w, int h, int v)
{
    uint8_t c[4] = {(uint8_t)v, (uint8_t)v, (uint8_t)v, 255};
    return rs_image_new(ctx, w, h, c);
}

static void set_gray(RsImage *im, int x, int y, int v)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = p[1] = p[2] = (uint8_t)v;
}

static int gray(const RsImage *im, int x, int y)
{
    return rs_px(im, x, y)[0];
}

/* {====== Edge modes and kernels ======} */

static void test_edge_index(void)
{
    CHECK_INT(flt_edge_index(-1, 5, FLT_EDGE_CLAMP), 0);
    CHECK_INT(flt_edge_index(-1, 5, FLT_EDGE_WRAP), 4);
    CHECK_INT(flt_edge_index(-1, 5, FLT_EDGE_MIRROR), 1);
    CHECK_INT(flt_edge_index(5, 5, FLT_EDGE_CLAMP), 4);
    CHECK_INT(flt_edge_index(5, 5, FLT_EDGE_WRAP), 0);
    CHECK_INT(flt_edge_index(5, 5, FLT_EDGE_MIRROR), 3);
    CHECK_INT(flt_edge_index(-7, 5, FLT_EDGE_MIRROR), 1);  /* period 8 */
    CHECK_INT(flt_edge_index(13, 5, FLT_EDGE_MIRROR), 3);
    CHECK_INT(flt_edge_index(-12, 5, FLT_EDGE_WRAP), 3);
    CHECK_INT(flt_edge_index(-3, 1, FLT_EDGE_MIRROR), 0);
    CHECK_INT(flt_edge_index(2, 5, FLT_EDGE_MIRROR), 2);
    CHECK_STR(flt_edge_name(FLT_EDGE_WRAP), "wrap");
    CHECK_INT(flt_edge_parse("mirror"), FLT_EDGE_MIRROR);
    CHECK_INT(flt_edge_parse("reflect"), -1);
    CHECK_INT(flt_edge_op_parse("prewitt"), FLT_PREWITT);
    CHECK_INT(flt_edge_op_parse("laplace"), FLT_LAPLACE4);
    CHECK_INT(flt_edge_op_parse("roberts"), -1);
    CHECK_INT(flt_noise_parse("salt-pepper"), FLT_NOISE_SALT_PEPPER);
    CHECK_INT(flt_noise_parse("uniform"), FLT_NOISE_UNIFORM);
    CHECK_INT(flt_noise_parse("pink"), -1);
}

/* A single white pixel blurred by a 3x3 box: 255/9 = 28.33 on the 3x3. */
static void test_box_pixel(RsCtx *ctx)
{
    static const double ones[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
    for (int path = 0; path < 3; path++) {
        RsImage *im = flat(ctx, 5, 5, 0);
        set_gray(im, 2, 2, 255);
        FltKernel k;
        flt_kernel_init(&k, 3, 3, ones);
        if (path == 0)
            CHECK_INT(flt_convolve(ctx, im, NULL, &k, FLT_EDGE_CLAMP), RS_OK); /* integer */
        else if (path == 1) {
            k.alpha = FLT_ALPHA_PREMUL; /* the double path */
            CHECK_INT(flt_convolve(ctx, im, NULL, &k, FLT_EDGE_CLAMP), RS_OK);
        } else
            CHECK_INT(flt_box_blur(ctx, im, NULL, 1, FLT_EDGE_CLAMP), RS_OK);
        int bad = 0;
        for (int y = 0; y < 5; y++)
            for (int x = 0; x < 5; x++) {
                int want = abs(x - 2) <= 1 && abs(y - 2) <= 1 ? 28 : 0;
                bad += gray(im, x, y) != want || rs_px(im, x, y)[3] != 255;
            }
        CHECK_INT(bad, 0);
        rs_image_free(ctx, im);
    }
}

/* Edge modes at the borders: the kernel [1 0 0] reads the left neighbour. */
static void test_edge_modes(RsCtx *ctx)
{
    static const double left[3] = {1, 0, 0}, right[3] = {0, 0, 1};
    static const int want_l[3] = {10, 50, 20}, want_r[3] = {50, 10, 40};
    for (int e = 0; e < FLT_EDGE_COUNT; e++) {
        for (int side = 0; side < 2; side++) {
            RsImage *im = flat(ctx, 5, 1, 0);
            for (int x = 0; x < 5; x++)
                set_gray(im, x, 0, 10 * (x + 1));
            FltKernel k;
            flt_kernel_init(&k, 3, 1, side ? right : left);
            CHECK_INT(flt_convolve(ctx, im, NULL, &k, (FltEdge)e), RS_OK);
            CHECK_INT(gray(im, side ? 4 : 0, 0), side ? want_r[e] : want_l[e]);
            CHECK_INT(gray(im, 2, 0), side ? 40 : 20);
            rs_image_free(ctx, im);
        }
    }
    /* the same vertically, through a blur: a 1x3 column 0, 90, 255 with
     * box radius 1: clamp top = (0+0+90)/3 = 30, wrap = (255+0+90)/3 = 115 */
    static const int want_top[3] = {30, 115, 60};
    for (int e = 0; e < FLT_EDGE_COUNT; e++) {
        RsImage *im = flat(ctx, 1, 3, 0);
        set_gray(im, 0, 1, 90);
        set_gray(im, 0, 2, 255);
        CHECK_INT(flt_box_blur(ctx, im, NULL, 1, (FltEdge)e), RS_OK);
        CHECK_INT(gray(im, 0, 0), want_top[e]);
        CHECK_INT(gray(im, 0, 1), 115);
        rs_image_free(ctx, im);
    }
}

static void test_kernels(RsCtx *ctx)
{
    /* sharpen [0 -1 0; -1 5 -1; 0 -1 0]: 120 on 100 -> 200 at the centre,
     * 5*100 - 3*100 - 120 = 80 beside it, diagonals unchanged */
    RsImage *im = flat(ctx, 5, 5, 100);
    set_gray(im, 2, 2, 120);
    CHECK_INT(flt_sharpen(ctx, im, NULL, 1, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 2, 2), 200);
    CHECK_INT(gray(im, 2, 1), 80);
    CHECK_INT(gray(im, 3, 2), 80);
    CHECK_INT(gray(im, 1, 1), 100);
    CHECK_INT(gray(im, 0, 0), 100);
    rs_image_free(ctx, im);
    /* a fractional amount runs in double precision: a = 0.5, 1 + 4a = 3 */
    im = flat(ctx, 3, 3, 100);
    set_gray(im, 1, 1, 120);
    CHECK_INT(flt_sharpen(ctx, im, NULL, 0.5, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 1, 1), 160); /* 3*120 - 2*100 */
    CHECK_INT(gray(im, 1, 0), 90);  /* 3*100 - 0.5*(100+100+120+100) = 90 */
    rs_image_free(ctx, im);
    /* emboss and a bias: on a flat area emboss (sum 1) changes nothing;
     * divisor 2 and bias 10: (4*50)/2... */
    im = flat(ctx, 4, 4, 77);
    CHECK_INT(flt_emboss(ctx, im, NULL, FLT_EDGE_MIRROR), RS_OK);
    CHECK_INT(gray(im, 1, 2), 77);
    static const double k3[9] = {0, 1, 0, 1, 0, 1, 0, 1, 0};
    FltKernel k;
    flt_kernel_init(&k, 3, 3, k3);
    k.divisor = 8;
    k.bias = 10;
    CHECK_INT(flt_convolve(ctx, im, NULL, &k, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 1, 1), 49); /* 4*77/8 + 10 = 48.5 -> 49 */
    rs_image_free(ctx, im);
    /* bad kernels */
    im = flat(ctx, 4, 4, 0);
    flt_kernel_init(&k, 2, 3, k3);
    CHECK_INT(flt_convolve(ctx, im, NULL, &k, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "convolve: kernel size 2x3 must be odd and at most 63");
    double bad[9] = {0, 0, 0, 0, NAN, 0, 0, 0, 0};
    flt_kernel_init(&k, 3, 3, bad);
    CHECK_INT(flt_convolve(ctx, im, NULL, &k, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "convolve: kernel weight 4 is not a finite number");
    flt_kernel_init(&k, 3, 3, k3);
    CHECK_INT(flt_convolve(ctx, im, NULL, &k, (FltEdge)7), RS_ERR);
    CHECK_STR(ctx->err, "convolve: edge mode 7 is not one of clamp, wrap, mirror");
    rs_image_free(ctx, im);
}

/* Sobel, Prewitt and Laplacians of a vertical edge 0 | 20 (x >= 3). */
static void test_edges(RsCtx *ctx)
{
    static const FltEdgeOp ops[4] = {FLT_SOBEL, FLT_PREWITT, FLT_LAPLACE4, FLT_LAPLACE8};
    static const int at2[4] = {80, 60, 20, 60}, at3[4] = {80, 60, 20, 60};
    for (int i = 0; i < 4; i++) {
        RsImage *im = flat(ctx, 6, 4, 0);
        for (int y = 0; y < 4; y++)
            for (int x = 3; x < 6; x++)
                set_gray(im, x, y, 20);
        CHECK_INT(flt_edges(ctx, im, NULL, ops[i], FLT_EDGE_CLAMP), RS_OK);
        int bad = 0;
        for (int y = 0; y < 4; y++)
            bad += gray(im, 0, y) != 0 || gray(im, 1, y) != 0 || gray(im, 2, y) != at2[i] ||
                   gray(im, 3, y) != at3[i] || gray(im, 4, y) != 0 || gray(im, 5, y) != 0;
        CHECK_INT(bad, 0);
        rs_image_free(ctx, im);
    }
    /* a strong step saturates at 255 */
    RsImage *im = flat(ctx, 4, 3, 0);
    for (int y = 0; y < 3; y++)
        set_gray(im, 3, y, 255);
    flt_edges(ctx, im, NULL, FLT_SOBEL, FLT_EDGE_CLAMP);
    CHECK_INT(gray(im, 2, 1), 255);
    rs_image_free(ctx, im);
    /* Canny of a square: a one-pixel closed contour, nothing inside */
    im = flat(ctx, 40, 40, 0);
    for (int y = 10; y < 30; y++)
        for (int x = 10; x < 30; x++)
            set_gray(im, x, y, 200);
    CHECK_INT(flt_edges(ctx, im, NULL, FLT_CANNY, FLT_EDGE_CLAMP), RS_OK);
    int on = 0, inside = 0, far = 0;
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 40; x++) {
            int v = gray(im, x, y);
            CHECK(v == 0 || v == 255);
            on += v == 255;
            inside += v && x > 12 && x < 27 && y > 12 && y < 27;
            far += v && (x < 7 || x > 32 || y < 7 || y > 32);
        }
    CHECK(on >= 70 && on <= 90); /* about 4*19 */
    CHECK_INT(inside, 0);
    CHECK_INT(far, 0);
    CHECK_INT(flt_edges(ctx, im, NULL, (FltEdgeOp)9, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "edges: unknown operator 9");
    rs_image_free(ctx, im);
}

/* {====== Gaussian ======} */

/* Slow reference: the true gaussian (double precision, |x| <= 4 sigma) with
 * clamped edges, on channel 0. */
static void gauss_ref(const RsImage *in, double sigma, double *out)
{
    int r = (int)ceil(4 * sigma), w = in->w, h = in->h;
    double *k = malloc(sizeof(double) * (size_t)(2 * r + 1)), s = 0;
    double *tmp = malloc(sizeof(double) * (size_t)(w * h));
    for (int i = -r; i <= r; i++)
        s += k[i + r] = exp(-(double)i * i / (2 * sigma * sigma));
    for (int i = 0; i <= 2 * r; i++)
        k[i] /= s;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double a = 0;
            for (int i = -r; i <= r; i++)
                a += k[i + r] * gray(in, flt_edge_index(x + i, w, FLT_EDGE_CLAMP), y);
            tmp[y * w + x] = a;
        }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double a = 0;
            for (int i = -r; i <= r; i++)
                a += k[i + r] * tmp[flt_edge_index(y + i, h, FLT_EDGE_CLAMP) * w + x];
            out[y * w + x] = a;
        }
    free(k);
    free(tmp);
}

/* Max and mean |ours - reference| for sigma on a seeded noisy test card. */
static void gauss_vs_ref(RsCtx *ctx, double sigma, double *maxd, double *meand)
{
    RsImage *im = flat(ctx, 96, 80, 0);
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            set_gray(im, x, y, ((x / 12 + y / 10) % 2) * 200 + (x * 7 + y * 13) % 50);
    double *ref = malloc(sizeof(double) * 96 * 80);
    gauss_ref(im, sigma, ref);
    CHECK_INT(flt_gaussian(ctx, im, NULL, sigma, FLT_EDGE_CLAMP), RS_OK);
    *maxd = *meand = 0;
    for (int i = 0; i < 96 * 80; i++) {
        double d = fabs(gray(im, i % 96, i / 96) - ref[i]);
        *maxd = d > *maxd ? d : *maxd;
        *meand += d / (96 * 80);
    }
    free(ref);
    rs_image_free(ctx, im);
}

static void test_gaussian(RsCtx *ctx)
{
    /* a delta: symmetric left/right and up/down, the sum kept, flat stays flat */
    RsImage *im = flat(ctx, 121, 121, 0);
    for (int y = 50; y <= 70; y++)
        for (int x = 50; x <= 70; x++)
            set_gray(im, x, y, 255);
    for (int pass = 0; pass < 2; pass++) {
        RsImage *c = rs_image_clone(ctx, im);
        double sigma = pass ? 11 : 1.5; /* exact kernel, then the box cascade */
        CHECK_INT(flt_gaussian(ctx, c, NULL, sigma, FLT_EDGE_CLAMP), RS_OK);
        long sum = 0;
        int asym = 0;
        for (int y = 0; y < 121; y++)
            for (int x = 0; x < 121; x++) {
                sum += gray(c, x, y);
                asym += gray(c, x, y) != gray(c, 120 - x, y) || gray(c, x, y) != gray(c, x, 120 - y);
            }
        CHECK_INT(asym, 0);
        CHECK_NEAR(sum, 441 * 255, 441 * 255 * 0.005);
        CHECK(gray(c, 60, 60) >= gray(c, 60, 48) && gray(c, 60, 48) > gray(c, 60, 40));
        rs_image_free(ctx, c);
    }
    rs_image_free(ctx, im);
    for (int e = 0; e < FLT_EDGE_COUNT; e++) {
        im = flat(ctx, 17, 9, 123);
        RsImage *o = rs_image_clone(ctx, im);
        CHECK_INT(flt_gaussian(ctx, im, NULL, 2.5, (FltEdge)e), RS_OK);
        CHECK(rs_image_equal(im, o));
        CHECK_INT(flt_gaussian(ctx, im, NULL, 30, (FltEdge)e), RS_OK); /* radius > size */
        CHECK(rs_image_equal(im, o));
        rs_image_free(ctx, o);
        rs_image_free(ctx, im);
    }
    /* against the slow reference: the exact kernel is within 1 level; the
     * box cascade (sigma > FLT_GAUSS_EXACT_MAX) within the stated bound */
    double mx, mean;
    static const double exact[3] = {0.8, 2, FLT_GAUSS_EXACT_MAX};
    for (int i = 0; i < 3; i++) {
        gauss_vs_ref(ctx, exact[i], &mx, &mean);
        CHECK(mx <= 1.0);
        CHECK(mean <= 0.5);
    }
    static const double boxes[3] = {10.5, 12, 30};
    for (int i = 0; i < 3; i++) {
        gauss_vs_ref(ctx, boxes[i], &mx, &mean);
        CHECK(mx <= 3.0);
        CHECK(mean <= 1.0);
        printf("rt_filter: gaussian sigma %g (boxes) vs reference: max %.2f mean %.3f levels\n",
               boxes[i], mx, mean);
    }
    /* bad sigma */
    im = flat(ctx, 4, 4, 0);
    CHECK_INT(flt_gaussian(ctx, im, NULL, -1, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "gaussian: sigma must be between 0 and 500, got -1");
    CHECK_INT(flt_gaussian(ctx, im, NULL, NAN, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "gaussian: sigma must be between 0 and 500, got nan");
    CHECK_INT(flt_box_blur(ctx, im, NULL, 3, (FltEdge)-1), RS_ERR);
    CHECK_STR(ctx->err, "box_blur: edge mode -1 is not one of clamp, wrap, mirror");
    rs_image_free(ctx, im);
}

/* Premultiplied: a transparent red half does not bleed into an opaque blue. */
static void test_premultiplied(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 16, 4, NULL);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 16; x++) {
            uint8_t *p = rs_px(im, x, y);
            p[0] = x < 8 ? 255 : 0;
            p[2] = x < 8 ? 0 : 255;
            p[3] = x < 8 ? 0 : 255;
        }
    for (int op = 0; op < 3; op++) {
        RsImage *c = rs_image_clone(ctx, im);
        if (op == 0)
            flt_gaussian(ctx, c, NULL, 2, FLT_EDGE_CLAMP);
        else if (op == 1)
            flt_box_blur(ctx, c, NULL, 2, FLT_EDGE_CLAMP);
        else
            flt_motion_blur(ctx, c, NULL, 0, 5, FLT_EDGE_CLAMP);
        const uint8_t *p = rs_px(c, 7, 1), *q = rs_px(c, 8, 1);
        CHECK(p[3] > 0 && p[3] < 255 && q[3] < 255);
        CHECK(p[0] == 0 && p[2] == 255 && q[0] == 0 && q[2] == 255);
        rs_image_free(ctx, c);
    }
    rs_image_free(ctx, im);
}

/* {====== Rank filters ======} */

static void test_rank(RsCtx *ctx)
{
    /* the median of 1..9 is 5 */
    RsImage *im = flat(ctx, 3, 3, 0);
    for (int i = 0; i < 9; i++)
        set_gray(im, i % 3, i / 3, (i * 4) % 9 + 1);
    CHECK_INT(flt_median(ctx, im, NULL, 1, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 1, 1), 5);
    rs_image_free(ctx, im);
    /* salt and pepper noise on 100: a 3x3 median removes isolated specks */
    im = flat(ctx, 9, 9, 100);
    static const int salt[6][3] = {{1, 1, 255}, {4, 4, 0}, {7, 2, 255}, {2, 7, 0}, {0, 8, 255}, {8, 0, 0}};
    for (int i = 0; i < 6; i++)
        set_gray(im, salt[i][0], salt[i][1], salt[i][2]);
    CHECK_INT(flt_median(ctx, im, NULL, 1, FLT_EDGE_MIRROR), RS_OK);
    int bad = 0;
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 9; x++)
            bad += gray(im, x, y) != 100;
    CHECK_INT(bad, 0);
    CHECK_INT(flt_median(ctx, im, NULL, 0, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "median: radius must be between 1 and 100, got 0");
    rs_image_free(ctx, im);
    /* dilate a white pixel to a 3x3 block, erode it back to the pixel */
    im = flat(ctx, 7, 7, 0);
    set_gray(im, 3, 3, 255);
    CHECK_INT(flt_maximum(ctx, im, NULL, 1, FLT_EDGE_CLAMP), RS_OK);
    bad = 0;
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 7; x++)
            bad += gray(im, x, y) != (abs(x - 3) <= 1 && abs(y - 3) <= 1 ? 255 : 0);
    CHECK_INT(bad, 0);
    CHECK_INT(flt_minimum(ctx, im, NULL, 1, FLT_EDGE_CLAMP), RS_OK);
    bad = 0;
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 7; x++)
            bad += gray(im, x, y) != (x == 3 && y == 3 ? 255 : 0);
    CHECK_INT(bad, 0);
    /* a radius larger than the image: the global extremum everywhere */
    set_gray(im, 0, 6, 9);
    CHECK_INT(flt_maximum(ctx, im, NULL, 40, FLT_EDGE_WRAP), RS_OK);
    CHECK(gray(im, 6, 0) == 255 && gray(im, 0, 6) == 255);
    rs_image_free(ctx, im);
    /* denoise: a flat area stays flat; a strong edge is kept */
    im = flat(ctx, 10, 6, 50);
    for (int y = 0; y < 6; y++)
        for (int x = 5; x < 10; x++)
            set_gray(im, x, y, 250);
    FltDenoise d;
    flt_denoise_defaults(&d);
    CHECK_INT(flt_denoise(ctx, im, NULL, &d, FLT_EDGE_CLAMP), RS_OK);
    CHECK(gray(im, 4, 3) == 50 && gray(im, 5, 3) == 250 && gray(im, 0, 0) == 50);
    rs_image_free(ctx, im);
}

/* {====== Noise and effects ======} */

static void test_noise(RsCtx *ctx)
{
    FltNoise p;
    flt_noise_defaults(&p);
    RsImage *a = flat(ctx, 64, 64, 128), *b = flat(ctx, 64, 64, 128);
    CHECK_INT(flt_noise(ctx, a, NULL, &p), RS_OK);
    CHECK_INT(flt_noise(ctx, b, NULL, &p), RS_OK);
    CHECK(rs_image_equal(a, b)); /* same seed, same bytes */
    double sum = 0, sq = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            double v = gray(a, x, y) - 128.0;
            sum += v;
            sq += v * v;
        }
    CHECK_NEAR(sum / 4096, 0, 1.0);
    CHECK_NEAR(sqrt(sq / 4096), 16, 1.0);
    /* a selection sees exactly the full-image values inside it */
    RsImage *c = flat(ctx, 64, 64, 128), *sel = flat(ctx, 64, 64, 0);
    for (int y = 10; y < 20; y++)
        for (int x = 30; x < 50; x++)
            set_gray(sel, x, y, 255);
    CHECK_INT(flt_noise(ctx, c, sel, &p), RS_OK);
    int bad = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            bool in = y >= 10 && y < 20 && x >= 30 && x < 50;
            bad += in ? memcmp(rs_px(c, x, y), rs_px(a, x, y), 4) != 0 : gray(c, x, y) != 128;
        }
    CHECK_INT(bad, 0);
    /* another seed differs; salt and pepper only makes 0 or 255 */
    p.seed = 2;
    flt_noise(ctx, b, NULL, &p);
    CHECK(!rs_image_equal(a, b));
    rs_image_free(ctx, b);
    b = flat(ctx, 64, 64, 128);
    p.kind = FLT_NOISE_SALT_PEPPER;
    p.amount = 25.5; /* 10 % */
    flt_noise(ctx, b, NULL, &p);
    int salt = 0, pep = 0, other = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            int v = gray(b, x, y);
            salt += v == 255;
            pep += v == 0;
            other += v != 255 && v != 0 && v != 128;
        }
    CHECK_INT(other, 0);
    CHECK(salt + pep > 300 && salt + pep < 520);
    p.amount = 300;
    CHECK_INT(flt_noise(ctx, b, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "noise: amount must be between 0 and 255, got 300");
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    rs_image_free(ctx, c);
    rs_image_free(ctx, sel);
}

static void test_effects(RsCtx *ctx)
{
    /* pixelate 2: premultiplied means of 2x2 cells; the last cell is cut */
    RsImage *im = rs_image_new(ctx, 3, 2, NULL);
    static const uint8_t px[6][4] = {{100, 0, 0, 255}, {0, 0, 0, 0}, {9, 9, 9, 255},
                                     {200, 0, 0, 255}, {60, 0, 0, 255}, {11, 11, 11, 255}};
    for (int i = 0; i < 6; i++)
        memcpy(rs_px(im, i % 3, i / 3), px[i], 4);
    CHECK_INT(flt_pixelate(ctx, im, NULL, 2), RS_OK);
    const uint8_t *p = rs_px(im, 1, 1);
    CHECK(p[0] == 120 && p[3] == 191); /* (100+200+60)/3, 765/4 = 191.25 */
    CHECK(rs_px(im, 2, 0)[0] == 10 && rs_px(im, 2, 1)[0] == 10);
    rs_image_free(ctx, im);
    /* solarize 128 on a ramp */
    im = flat(ctx, 256, 1, 0);
    for (int x = 0; x < 256; x++)
        set_gray(im, x, 0, x);
    CHECK_INT(flt_solarize(ctx, im, NULL, 128), RS_OK);
    CHECK(gray(im, 128, 0) == 128 && gray(im, 129, 0) == 126 && gray(im, 255, 0) == 0 &&
          gray(im, 3, 0) == 3);
    rs_image_free(ctx, im);
    /* vignette: the centre is kept, corners go towards the colour by amount */
    FltVignette v;
    flt_vignette_defaults(&v);
    im = flat(ctx, 21, 21, 200);
    CHECK_INT(flt_vignette(ctx, im, NULL, &v), RS_OK);
    CHECK_INT(gray(im, 10, 10), 200);
    CHECK_INT(gray(im, 0, 0), 44); /* d = 0.9524, smoothstep(0.9048)*0.8 = 0.7796: 44.07 */
    rs_image_free(ctx, im);
    /* oil paint and halftone of flat areas */
    im = flat(ctx, 12, 12, 90);
    CHECK_INT(flt_oil_paint(ctx, im, NULL, 3, 16), RS_OK);
    CHECK_INT(gray(im, 5, 5), 90);
    rs_image_free(ctx, im);
    FltHalftone ht;
    flt_halftone_defaults(&ht);
    RsImage *w = flat(ctx, 16, 16, 255), *k = flat(ctx, 16, 16, 0);
    flt_halftone(ctx, w, NULL, &ht);
    flt_halftone(ctx, k, NULL, &ht);
    int bad = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            bad += gray(w, x, y) != 255 || gray(k, x, y) != 0;
    CHECK_INT(bad, 0);
    ht.cell = 1;
    CHECK_INT(flt_halftone(ctx, w, NULL, &ht), RS_ERR);
    CHECK_STR(ctx->err, "halftone: cell must be between 2 and 256, got 1");
    rs_image_free(ctx, w);
    rs_image_free(ctx, k);
    /* mid gray halftone: about half the area inked */
    im = flat(ctx, 64, 64, 128);
    ht.cell = 8;
    flt_halftone(ctx, im, NULL, &ht);
    long s = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            s += gray(im, x, y);
    CHECK_NEAR(s / 4096.0, 128, 12);
    rs_image_free(ctx, im);
    /* unsharp and motion blur of flat areas; a vertical line moves sideways */
    FltUnsharp u;
    flt_unsharp_defaults(&u);
    im = flat(ctx, 9, 9, 60);
    CHECK_INT(flt_unsharp(ctx, im, NULL, &u, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 4, 4), 60);
    set_gray(im, 4, 4, 100);
    u.threshold = 50; /* |100 - blur| is about 40*(1-w0) < 50: unchanged */
    CHECK_INT(flt_unsharp(ctx, im, NULL, &u, FLT_EDGE_CLAMP), RS_OK);
    CHECK_INT(gray(im, 4, 4), 100);
    u.threshold = 0;
    CHECK_INT(flt_unsharp(ctx, im, NULL, &u, FLT_EDGE_CLAMP), RS_OK);
    CHECK(gray(im, 4, 4) > 100 && gray(im, 3, 4) < 60);
    rs_image_free(ctx, im);
    im = flat(ctx, 11, 5, 0);
    for (int y = 0; y < 5; y++)
        set_gray(im, 5, y, 250);
    CHECK_INT(flt_motion_blur(ctx, im, NULL, 0, 4, FLT_EDGE_CLAMP), RS_OK); /* 5 taps */
    CHECK(gray(im, 5, 2) == 50 && gray(im, 3, 2) == 50 && gray(im, 7, 2) == 50 && gray(im, 2, 2) == 0);
    rs_image_free(ctx, im);
}

/* {====== Distortions ======} */

static void test_distort(RsCtx *ctx)
{
    /* 21x21 with a unique centre pixel: each keeps the size and the centre */
    for (int op = 0; op < 5; op++) {
        RsImage *im = flat(ctx, 21, 21, 0);
        for (int y = 0; y < 21; y++)
            for (int x = 0; x < 21; x++)
                set_gray(im, x, y, (x * 11 + y * 3) % 200);
        set_gray(im, 10, 10, 250);
        int rc;
        FltRipple rp;
        flt_ripple_defaults(&rp);
        FltWave wv;
        flt_wave_defaults(&wv);
        wv.phase = -360.0 * 10.5 / 60; /* sin(...) = 0 at the centre column */
        switch (op) {
        case 0: rc = flt_twirl(ctx, im, NULL, 170, 1, FLT_EDGE_CLAMP); break;
        case 1: rc = flt_pinch(ctx, im, NULL, 0.7, 1, FLT_EDGE_CLAMP); break;
        case 2: rc = flt_spherize(ctx, im, NULL, -0.8, 1, FLT_EDGE_MIRROR); break;
        case 3: rc = flt_ripple(ctx, im, NULL, &rp, FLT_EDGE_WRAP); break;
        default: rc = flt_wave(ctx, im, NULL, &wv, FLT_EDGE_CLAMP); break;
        }
        CHECK_INT(rc, RS_OK);
        CHECK(im->w == 21 && im->h == 21);
        CHECK_INT(gray(im, 10, 10), 250);
        rs_image_free(ctx, im);
    }
    /* zero strength is the identity; outside the radius nothing moves */
    RsImage *im = flat(ctx, 15, 9, 0), *o;
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 15; x++)
            set_gray(im, x, y, x * 17);
    o = rs_image_clone(ctx, im);
    CHECK_INT(flt_spherize(ctx, im, NULL, 0, 1, FLT_EDGE_CLAMP), RS_OK);
    CHECK(rs_image_equal(im, o));
    CHECK_INT(flt_twirl(ctx, im, NULL, 90, 0.5, FLT_EDGE_CLAMP), RS_OK);
    CHECK(gray(im, 0, 0) == 0 && gray(im, 14, 8) == 238);
    CHECK_INT(flt_pinch(ctx, im, NULL, 2, 1, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "pinch: amount must be between -1 and 1, got 2");
    CHECK_INT(flt_twirl(ctx, im, NULL, 90, 0, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "twirl: radius must be between 0.01 and 4, got 0");
    /* a wave of amplitude 1 and wavelength 4 shifts column x by -sin(2*pi*(x+0.5)/4) */
    rs_image_free(ctx, im);
    im = flat(ctx, 4, 5, 0);
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 4; x++)
            set_gray(im, x, y, y * 50);
    FltWave wv = {1, 4, 0, false};
    CHECK_INT(flt_wave(ctx, im, NULL, &wv, FLT_EDGE_CLAMP), RS_OK);
    /* x = 0: sin(pi/4) = 0.7071, source y = 2 - 0.7071: 100 - 35.36 = 64.6 */
    CHECK_INT(gray(im, 0, 2), 65);
    CHECK_INT(gray(im, 2, 2), 135); /* sin(5pi/4) < 0: 100 + 35.36 */
    rs_image_free(ctx, im);
    rs_image_free(ctx, o);
}

/* {====== Selections ======} */

static void test_selection(RsCtx *ctx)
{
    RsImage *base = flat(ctx, 24, 16, 0);
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 24; x++)
            set_gray(base, x, y, (x * 37 + y * 91) % 256);
    RsImage *sel = flat(ctx, 24, 16, 0);
    for (int y = 4; y < 12; y++)
        for (int x = 6; x < 18; x++)
            set_gray(sel, x, y, x == 6 ? 100 : 255);
    for (int op = 0; op < 8; op++) {
        RsImage *im = rs_image_clone(ctx, base), *full = rs_image_clone(ctx, base);
        FltWave wv;
        flt_wave_defaults(&wv);
        for (int pass = 0; pass < 2; pass++) {
            RsImage *t = pass ? full : im;
            const RsImage *s = pass ? NULL : sel;
            switch (op) {
            case 0: flt_gaussian(ctx, t, s, 3, FLT_EDGE_CLAMP); break;
            case 1: flt_sharpen(ctx, t, s, 1, FLT_EDGE_CLAMP); break;
            case 2: flt_median(ctx, t, s, 2, FLT_EDGE_CLAMP); break;
            case 3: flt_maximum(ctx, t, s, 2, FLT_EDGE_CLAMP); break;
            case 4: flt_twirl(ctx, t, s, 90, 1, FLT_EDGE_CLAMP); break;
            case 5: flt_pixelate(ctx, t, s, 4); break;
            case 6: flt_edges(ctx, t, s, FLT_SOBEL, FLT_EDGE_CLAMP); break;
            default: flt_wave(ctx, t, s, &wv, FLT_EDGE_MIRROR); break;
            }
        }
        int outside = 0, inside = 0, partial = 0;
        for (int y = 0; y < 16; y++)
            for (int x = 0; x < 24; x++) {
                int a = gray(sel, x, y);
                const uint8_t *p = rs_px(im, x, y), *b = rs_px(base, x, y), *f = rs_px(full, x, y);
                if (a == 0)
                    outside += memcmp(p, b, 4) != 0;
                else if (a == 255)
                    inside += memcmp(p, f, 4) != 0;
                else
                    partial += p[0] != (b[0] * 155 + f[0] * 100 + 127) / 255;
            }
        CHECK_INT(outside, 0);
        CHECK_INT(inside, 0);
        CHECK_INT(partial, 0);
        rs_image_free(ctx, im);
        rs_image_free(ctx, full);
    }
    RsImage *small = flat(ctx, 3, 3, 0);
    CHECK_INT(flt_gaussian(ctx, base, small, 2, FLT_EDGE_CLAMP), RS_ERR);
    CHECK_STR(ctx->err, "gaussian: selection is 3x3 but the image is 24x16");
    rs_image_free(ctx, small);
    rs_image_free(ctx, sel);
    rs_image_free(ctx, base);
}

/* Views: a filter on a view equals the filter on a copy of that rectangle,
 * and pixels around the view are untouched. */
static void test_views(RsCtx *ctx)
{
    RsImage *big = flat(ctx, 20, 20, 0);
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 20; x++)
            set_gray(big, x, y, (x * 29 + y * 53) % 256);
    RsImage *orig = rs_image_clone(ctx, big);
    for (int op = 0; op < 4; op++) {
        RsImage *v = rs_image_view(ctx, big, 5, 4, 10, 11), *c = rs_image_clone(ctx, v);
        RsImage *targets[2] = {v, c};
        for (int i = 0; i < 2; i++) {
            if (op == 0)
                flt_gaussian(ctx, targets[i], NULL, 1.5, FLT_EDGE_MIRROR);
            else if (op == 1)
                flt_gaussian(ctx, targets[i], NULL, 13, FLT_EDGE_WRAP);
            else if (op == 2)
                flt_sharpen(ctx, targets[i], NULL, 1, FLT_EDGE_CLAMP);
            else
                flt_median(ctx, targets[i], NULL, 1, FLT_EDGE_CLAMP);
        }
        CHECK(rs_image_equal(v, c));
        int outside = 0;
        for (int y = 0; y < 20; y++)
            for (int x = 0; x < 20; x++)
                if (x < 5 || x >= 15 || y < 4 || y >= 15)
                    outside += memcmp(rs_px(big, x, y), rs_px(orig, x, y), 4) != 0;
        CHECK_INT(outside, 0);
        rs_image_free(ctx, v);
        rs_image_free(ctx, c);
    }
    rs_image_free(ctx, orig);
    rs_image_free(ctx, big);
}

/* {====== Photo: determinism and golden hashes (images looked at) ======} */

static void test_photo(RsCtx *ctx)
{
    RsImage *photo = test_load_data(ctx, "astronaut.png");
    if (!photo) {
        printf("rt_filter: GFX_DATA photo not found, photo checks skipped\n");
        return;
    }
    static const char *const names[6] = {"gauss2", "gauss20", "oil", "halftone", "twirl", "canny"};
    static const uint64_t want[6] = {0x38fe03745e87f841ULL, 0xdef21e0b92fbb39fULL,
                                     0x5364f470369fbfccULL, 0xefcb352555517ca8ULL,
                                     0xc02b6a677d8a0fc2ULL, 0xa30c4ba1c0d90103ULL};
    for (int op = 0; op < 6; op++) {
        RsImage *a = rs_image_clone(ctx, photo), *b = rs_image_clone(ctx, photo);
        FltHalftone ht;
        flt_halftone_defaults(&ht);
        for (int pass = 0; pass < 2; pass++) {
            RsImage *t = pass ? b : a;
            switch (op) {
            case 0: flt_gaussian(ctx, t, NULL, 2, FLT_EDGE_CLAMP); break;
            case 1: flt_gaussian(ctx, t, NULL, 20, FLT_EDGE_MIRROR); break;
            case 2: flt_oil_paint(ctx, t, NULL, 4, 20); break;
            case 3: flt_halftone(ctx, t, NULL, &ht); break;
            case 4: flt_twirl(ctx, t, NULL, 180, 0.9, FLT_EDGE_CLAMP); break;
            default: flt_edges(ctx, t, NULL, FLT_CANNY, FLT_EDGE_CLAMP); break;
            }
        }
        CHECK(rs_image_equal(a, b));
        char path[64];
        snprintf(path, sizeof path, "rt_filter_%s.png", names[op]);
        png_save(ctx, path, a, NULL);
        uint64_t h = test_image_hash(a);
        if (h != want[op])
            printf("%s: hash 0x%016" PRIx64 "\n", names[op], h);
        CHECK(h == want[op]);
        if (h == want[op]) /* else keep the PNG to look at */
            unlink(path);
        rs_image_free(ctx, a);
        rs_image_free(ctx, b);
    }
    rs_image_free(ctx, photo);
}

/* {====== Failure paths ======} */

static void test_oom(void)
{
    for (int op = 0; op < 9; op++)
        for (int n = 0; n < 12; n++) {
            RsCtx ctx;
            rs_ctx_init(&ctx);
            RsImage *im = flat(&ctx, 20, 20, 50), *sel = flat(&ctx, 20, 20, 255);
            set_gray(im, 3, 3, 200);
            RsImage *want = rs_image_clone(&ctx, im);
            ctx.alloc = failing_alloc;
            alloc_budget = n;
            FltUnsharp u;
            flt_unsharp_defaults(&u);
            int rc;
            switch (op) {
            case 0: rc = flt_gaussian(&ctx, im, sel, 2, FLT_EDGE_CLAMP); break;
            case 1: rc = flt_gaussian(&ctx, im, sel, 14, FLT_EDGE_WRAP); break;
            case 2: rc = flt_sharpen(&ctx, im, sel, 1, FLT_EDGE_CLAMP); break;
            case 3: rc = flt_sharpen(&ctx, im, sel, 0.3, FLT_EDGE_CLAMP); break;
            case 4: rc = flt_median(&ctx, im, sel, 2, FLT_EDGE_CLAMP); break;
            case 5: rc = flt_minimum(&ctx, im, sel, 2, FLT_EDGE_CLAMP); break;
            case 6: rc = flt_unsharp(&ctx, im, sel, &u, FLT_EDGE_CLAMP); break;
            case 7: rc = flt_edges(&ctx, im, sel, FLT_CANNY, FLT_EDGE_CLAMP); break;
            default: rc = flt_oil_paint(&ctx, im, sel, 2, 8); break;
            }
            CHECK(rc == RS_OK || strcmp(ctx.err, "out of memory") == 0);
            ctx.alloc = failing_alloc;
            alloc_budget = 1 << 20;
            rs_image_free(&ctx, im);
            rs_image_free(&ctx, sel);
            rs_image_free(&ctx, want);
        }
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
    RsImage *im = flat(&ctx, 300, 300, 10);
    ctx.tick = stop_now;
    CHECK_INT(flt_gaussian(&ctx, im, NULL, 3, FLT_EDGE_CLAMP), RS_STOP);
    ctx.stopped = 0;
    CHECK_INT(flt_median(&ctx, im, NULL, 3, FLT_EDGE_CLAMP), RS_STOP);
    ctx.stopped = 0;
    CHECK_INT(flt_twirl(&ctx, im, NULL, 30, 1, FLT_EDGE_CLAMP), RS_STOP);
    CHECK_STR(ctx.err, "stopped");
    ctx.tick = NULL;
    rs_image_free(&ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_edge_index();
    test_box_pixel(&ctx);
    test_edge_modes(&ctx);
    test_kernels(&ctx);
    test_edges(&ctx);
    test_gaussian(&ctx);
    test_premultiplied(&ctx);
    test_rank(&ctx);
    test_noise(&ctx);
    test_effects(&ctx);
    test_distort(&ctx);
    test_selection(&ctx);
    test_views(&ctx);
    test_photo(&ctx);
    test_oom();
    test_stop();
    return check_done("rt_filter");
}
