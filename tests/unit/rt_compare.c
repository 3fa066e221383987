/* Unit tests of runtime/image/compare: exact figures on small hand-made
 * pictures (differing, anti-aliased and shifted counts, MAE, PSNR, the
 * bounding box, the difference image's colours), SSIM against a brute-force
 * computation over every window and against its closed form, region, mask
 * and colour confinement, animations frame by frame and the failure paths
 * (bad options, out of memory, a stop request). */
#include "check.h"
#include "image/compare.h"
#include "codec/gif_enc.h"

#include <math.h>
#include <stdlib.h>

static const uint8_t GRAY[4] = {128, 128, 128, 255}, WHITE[4] = {255, 255, 255, 255};
static const uint8_t BLACK[4] = {0, 0, 0, 255}, YEL[4] = {255, 255, 0, 255};

static void fill_rect(RsImage *im, int x0, int y0, int x1, int y1, const uint8_t *c)
{
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            memcpy(rs_px(im, x, y), c, 4);
}

/* A white half-plane x > y * slope + off on gray, 4x4 supersampled when aa. */
static void wedge(RsImage *im, double slope, double off, bool aa)
{
    int n = aa ? 4 : 1;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            int in = 0;
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++) {
                    double sx = x + (i + 0.5) / n, sy = y + (j + 0.5) / n;
                    in += sx > sy * slope + off;
                }
            uint8_t *p = rs_px(im, x, y);
            int v = 128 + (127 * in + n * n / 2) / (n * n);
            p[0] = p[1] = p[2] = (uint8_t)v;
            p[3] = 255;
        }
}

static CmpOpts opts(double threshold, int shift)
{
    CmpOpts o;
    cmp_opts_init(&o);
    o.threshold = threshold;
    o.shift = shift;
    return o;
}

static void test_identical(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 40, 30, GRAY), *b = rs_image_new(ctx, 40, 30, GRAY);
    fill_rect(a, 5, 5, 20, 20, WHITE);
    fill_rect(b, 5, 5, 20, 20, WHITE);
    CmpOpts o = opts(0.1, 0);
    o.want_ssim = true;
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK(r.same_size && r.exact);
    CHECK_INT(r.pixels, 1200);
    CHECK_INT(r.changed, 0);
    CHECK_INT(r.differing, 0);
    CHECK(isinf(r.psnr) && r.psnr > 0);
    CHECK_NEAR(r.ssim, 1, 0);
    CHECK_INT(r.bw, 0);
    RsImage *c = rs_image_new(ctx, 41, 30, GRAY);
    CHECK_INT(cmp_images(ctx, a, c, &o, &r), RS_OK);
    CHECK(!r.same_size);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    rs_image_free(ctx, c);
}

/* A hard-edged square moved right by one pixel: its left and right columns
 * differ (2 x 15 pixels) and are not anti-aliasing; one pixel of shift
 * forgives them all; a real error (three rows missing) survives the shift. */
static void test_shift(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 40, 30, BLACK), *b = rs_image_new(ctx, 40, 30, BLACK);
    fill_rect(a, 10, 5, 25, 20, WHITE);
    fill_rect(b, 11, 5, 26, 20, WHITE);
    CmpOpts o = opts(0.1, 0);
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.changed, 30);
    CHECK_INT(r.differing, 30);
    CHECK_INT(r.antialiased, 0);
    CHECK_INT(r.bx, 10);
    CHECK_INT(r.by, 5);
    CHECK_INT(r.bw, 16);
    CHECK_INT(r.bh, 15);
    o.shift = 1;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 0);
    CHECK_INT(r.shifted, 30);
    CHECK(!r.exact);
    /* three rows missing at the bottom (17..19): a's white pixels of rows
     * 18 and 19 find no white in b within one pixel, b's black pixels of row
     * 17 (inside) no black in a */
    fill_rect(b, 0, 0, 40, 30, BLACK);
    fill_rect(b, 10, 5, 25, 17, WHITE);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.changed, 45);
    CHECK_INT(r.differing, 13 + 15 + 15);
    CHECK_INT(r.by, 17);
    CHECK_INT(r.bh, 3);
    o.shift = 2;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 11 + 15);  /* row 17 inside (x 12..22), row 19 */
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* Anti-aliased edges moved by a quarter pixel are excused as anti-aliasing
 * (counted apart), unless include_aa; hard edges are not anti-aliasing. */
static void test_antialiasing(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 64, 64, NULL), *b = rs_image_new(ctx, 64, 64, NULL);
    wedge(a, 0.5, 10, true);
    wedge(b, 0.5, 10.25, true);
    CmpOpts o = opts(0.1, 0);
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK(r.changed > 40);
    CHECK_INT(r.differing, 0);
    CHECK(r.antialiased > 0);
    CHECK_INT(r.antialiased + r.differing + 0 <= r.changed, 1);
    o.include_aa = true;
    o.threshold = 0;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, r.changed);
    /* hard edge moved by a pixel: every changed pixel counts */
    wedge(a, 0.5, 10, false);
    wedge(b, 0.5, 11, false);
    o = opts(0.1, 0);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK(r.changed > 40);
    CHECK_INT(r.differing, r.changed);
    o.shift = 1;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 0);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* The YIQ threshold: a small change of colour is below 0.1 and counts as
 * changed only; threshold 0 counts it. */
static void test_threshold(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 8, 8, GRAY), *b = rs_image_new(ctx, 8, 8, GRAY);
    const uint8_t near[4] = {136, 128, 128, 255};   /* +8 red */
    fill_rect(b, 2, 2, 4, 4, near);
    CmpOpts o = opts(0.1, 0);
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.changed, 4);
    CHECK_INT(r.differing, 0);
    o.threshold = 0;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 4);
    /* pixelmatch's numbers: delta of (136,128,128) and (128,128,128) */
    double y = 8 * 0.29889531, i = 8 * 0.59597799, q = 8 * 0.21147017;
    CHECK_NEAR(fabs(cmp_yiq_delta(near, GRAY)), 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q,
               1e-9);
    CHECK(cmp_yiq_delta(near, GRAY) < 0);    /* the first is brighter */
    CHECK_NEAR(fabs(cmp_yiq_delta(BLACK, WHITE)), 0.5053 * 255 * 255, 0.01);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* MAE per channel, PSNR and the largest difference, by hand. */
static void test_errors(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 2, 2, BLACK), *b = rs_image_new(ctx, 2, 2, BLACK);
    rs_px(b, 1, 0)[0] = 255;
    rs_px(b, 0, 1)[2] = 40;
    CmpOpts o = opts(0.1, 0);
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_NEAR(r.mae[0], 255.0 / 4, 1e-12);
    CHECK_NEAR(r.mae[1], 0, 0);
    CHECK_NEAR(r.mae[2], 10, 1e-12);
    CHECK_NEAR(r.mae[3], 0, 0);
    CHECK_NEAR(r.mae_rgb, (63.75 + 10) / 3, 1e-12);
    CHECK_INT(r.max_delta, 255);
    double mse = (255.0 * 255 + 40 * 40) / 12;
    CHECK_NEAR(r.psnr, 10 * log10(255.0 * 255 / mse), 1e-9);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* {====== SSIM ======} */

static double luma(const uint8_t *p)
{
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/* SSIM the slow way: every valid 11x11 window of the whole image. */
static double ssim_brute(const RsImage *a, const RsImage *b, double *min)
{
    double g[11], s = 0;
    for (int k = 0; k < 11; k++)
        s += g[k] = exp(-(double)((k - 5) * (k - 5)) / 4.5);
    double sum = 0, lo = 1;
    int n = 0;
    const double c1 = 6.5025, c2 = 58.5225;
    for (int cy = 5; cy < a->h - 5; cy++)
        for (int cx = 5; cx < a->w - 5; cx++) {
            double ua = 0, ub = 0, aa = 0, bb = 0, ab = 0;
            for (int j = 0; j < 11; j++)
                for (int i = 0; i < 11; i++) {
                    double w = g[i] / s * (g[j] / s);
                    double u = luma(rs_px(a, cx - 5 + i, cy - 5 + j));
                    double v = luma(rs_px(b, cx - 5 + i, cy - 5 + j));
                    ua += w * u, ub += w * v, aa += w * u * u, bb += w * v * v, ab += w * u * v;
                }
            double va = aa - ua * ua, vb = bb - ub * ub, cv = ab - ua * ub;
            double v = ((2 * ua * ub + c1) * (2 * cv + c2)) /
                       ((ua * ua + ub * ub + c1) * (va + vb + c2));
            sum += v;
            lo = v < lo ? v : lo;
            n++;
        }
    *min = lo;
    return sum / n;
}

static void test_ssim(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 60, 50, NULL), *b = rs_image_new(ctx, 60, 50, NULL);
    wedge(a, 0.7, 12, true);
    wedge(b, 0.7, 12, true);
    fill_rect(b, 40, 30, 44, 33, BLACK);    /* a small blot */
    CmpOpts o = opts(0.1, 0);
    o.want_ssim = true;
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    double lo, want = ssim_brute(a, b, &lo);
    CHECK_NEAR(r.ssim, want, 1e-9);
    CHECK_NEAR(r.ssim_min, lo, 1e-9);
    CHECK(r.ssim < 1 && r.ssim > 0.9);
    /* everywhere different: a blurred copy */
    wedge(b, 0.7, 14, true);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    want = ssim_brute(a, b, &lo);
    CHECK_NEAR(r.ssim, want, 1e-9);
    CHECK_NEAR(r.ssim_min, lo, 1e-9);
    /* constant images: SSIM = (2ab + C1) / (a^2 + b^2 + C1) */
    fill_rect(a, 0, 0, 60, 50, GRAY);
    const uint8_t g2[4] = {100, 100, 100, 255};
    fill_rect(b, 0, 0, 60, 50, g2);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    double ya = luma(GRAY), yb = luma(g2);
    CHECK_NEAR(r.ssim, (2 * ya * yb + 6.5025) / (ya * ya + yb * yb + 6.5025), 1e-9);
    /* small images: the window shrinks to fit */
    RsImage *s1 = rs_image_new(ctx, 5, 5, GRAY), *s2 = rs_image_new(ctx, 5, 5, g2);
    CHECK_INT(cmp_images(ctx, s1, s2, &o, &r), RS_OK);
    CHECK_NEAR(r.ssim, (2 * ya * yb + 6.5025) / (ya * ya + yb * yb + 6.5025), 1e-9);
    rs_image_free(ctx, s1);
    rs_image_free(ctx, s2);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* {====== Confining the comparison ======} */

static void test_confine(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 40, 30, BLACK), *b = rs_image_new(ctx, 40, 30, BLACK);
    fill_rect(a, 2, 2, 8, 8, YEL);      /* a yellow square, right in b */
    fill_rect(b, 2, 2, 8, 8, YEL);
    fill_rect(a, 20, 10, 30, 20, WHITE); /* a white square, missing in b */
    CmpOpts o = opts(0.1, 0);
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 100);
    /* a region around the yellow square only */
    o.has_region = true, o.rx = 0, o.ry = 0, o.rw = 15, o.rh = 15;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.pixels, 225);
    CHECK_INT(r.differing, 0);
    /* a region hanging over the edge is clipped */
    o.rx = 25, o.ry = 15, o.rw = 100, o.rh = 100;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.pixels, 15 * 15);
    CHECK_INT(r.differing, 25);
    CHECK_INT(r.bx, 25);
    CHECK_INT(r.by, 15);
    /* a mask: white selects, black and transparent do not */
    o = opts(0.1, 0);
    RsImage *m = rs_image_new(ctx, 40, 30, BLACK);
    fill_rect(m, 0, 0, 40, 12, WHITE);
    o.mask = m;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.pixels, 40 * 12);
    CHECK_INT(r.differing, 20);          /* rows 10 and 11 of the white square */
    /* one colour: the yellow shapes only */
    o = opts(0.1, 0);
    o.has_color = true;
    memcpy(o.color, YEL, 4);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.pixels, 36);
    CHECK_INT(r.differing, 0);
    /* the yellow square moved by one pixel: differs, unless shift 1 */
    fill_rect(b, 2, 2, 8, 8, BLACK);
    fill_rect(b, 3, 2, 9, 8, YEL);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.pixels, 42);
    CHECK_INT(r.differing, 12);
    o.shift = 1;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK_INT(r.differing, 0);
    CHECK_INT(r.shifted, 12);
    /* bad options */
    RsImage *small = rs_image_new(ctx, 4, 4, WHITE);
    o = opts(0.1, 0);
    o.mask = small;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_ERR);
    CHECK_STR(ctx->err, "the mask is 4x4 but the images are 40x30");
    o = opts(1.5, 0);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_ERR);
    CHECK_STR(ctx->err, "the threshold must be between 0 and 1, got 1.5");
    o = opts(0.1, 17);
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_ERR);
    CHECK_STR(ctx->err, "the shift must be between 0 and 16, got 17");
    rs_image_free(ctx, small);
    rs_image_free(ctx, m);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* The difference image: red, yellow, and A faded to gray. */
static void test_diff_image(RsCtx *ctx)
{
    RsImage *a = rs_image_new(ctx, 64, 64, NULL), *b = rs_image_new(ctx, 64, 64, NULL);
    wedge(a, 0.5, 10, true);
    wedge(b, 0.5, 10.25, true);
    fill_rect(b, 50, 2, 53, 4, BLACK);
    CmpOpts o = opts(0.1, 0);
    o.want_diff = true;
    CmpResult r;
    CHECK_INT(cmp_images(ctx, a, b, &o, &r), RS_OK);
    CHECK(r.diff && r.diff->w == 64 && r.diff->h == 64);
    int red = 0, yellow = 0, other = 0;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            const uint8_t *p = rs_px(r.diff, x, y);
            if (p[0] == 255 && p[1] == 0 && p[2] == 0)
                red++;
            else if (p[0] == 255 && p[1] == 255 && p[2] == 0)
                yellow++;
            else if (p[0] == p[1] && p[1] == p[2] && p[3] == 255)
                other++;
        }
    CHECK_INT(red, r.differing);
    CHECK_INT(red, 6);
    CHECK_INT(yellow, r.antialiased);
    CHECK_INT(red + yellow + other, 64 * 64);
    /* a gray pixel of a (128) fades to 255 + (Y - 255) * 0.1 */
    CHECK_INT(rs_px(r.diff, 0, 63)[0], 242);
    CHECK_INT(r.bx, 50);
    CHECK_INT(r.bw, 3);
    rs_image_free(ctx, r.diff);
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
}

/* {====== Animations ======} */

static void test_anim(RsCtx *ctx)
{
    RsImage *f[3], *g[3];
    for (int k = 0; k < 3; k++) {
        f[k] = rs_image_new(ctx, 20, 20, BLACK);
        g[k] = rs_image_new(ctx, 20, 20, BLACK);
        fill_rect(f[k], 2 + 4 * k, 2, 6 + 4 * k, 6, WHITE);
        fill_rect(g[k], 2 + 4 * k, 2, 6 + 4 * k, 6, WHITE);
    }
    fill_rect(g[2], 15, 15, 18, 18, WHITE);
    CmpOpts o = opts(0.1, 0);
    o.want_diff = true;
    CmpAnim an;
    cmp_anim_init(&an);
    for (int k = 0; k < 3; k++)
        CHECK_INT(cmp_anim_frame(ctx, &an, f[k], 5, g[k], k == 1 ? 6 : 5, &o), RS_OK);
    cmp_anim_end(&an);
    CHECK_INT(an.frames_a, 3);
    CHECK_INT(an.frames_b, 3);
    CHECK_INT(an.delays_differ, 1);
    CHECK_INT(an.first_bad, 1);
    CHECK_INT(an.worst, 2);
    CHECK_INT(an.total.differing, 9);
    CHECK(an.total.diff != NULL);
    CmpLimits l;
    cmp_limits_init(&l);
    char why[160];
    CHECK(!cmp_passes(&an, &l, why, sizeof why));
    CHECK_STR(why, "1 frame delay differs");
    l.delays = false;
    CHECK(!cmp_passes(&an, &l, why, sizeof why));
    CHECK_STR(why, "9 differing pixels (at most 0 allowed)");
    l.max_diff = 9;
    CHECK(cmp_passes(&an, &l, why, sizeof why));
    cmp_anim_free(ctx, &an);
    /* a frame missing */
    cmp_anim_init(&an);
    CHECK_INT(cmp_anim_frame(ctx, &an, f[0], 5, f[0], 5, &o), RS_OK);
    CHECK_INT(cmp_anim_frame(ctx, &an, f[1], 5, NULL, 0, &o), RS_OK);
    cmp_anim_end(&an);
    CHECK(!cmp_passes(&an, &l, why, sizeof why));
    CHECK_STR(why, "1 frames instead of 2");
    CHECK(!an.total.exact);
    cmp_anim_free(ctx, &an);
    for (int k = 0; k < 3; k++) {
        rs_image_free(ctx, f[k]);
        rs_image_free(ctx, g[k]);
    }
}

/* {====== Failure paths ======} */

static int stop_now(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return 1;
}

static void test_failures(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *a = rs_image_new(&ctx, 300, 300, GRAY), *b = rs_image_new(&ctx, 300, 300, WHITE);
    CmpOpts o = opts(0.1, 1);
    o.want_diff = o.want_ssim = true;
    CmpResult r;
    for (int n = 0; n < 4; n++) {
        RsCtx f;
        rs_ctx_init(&f);
        f.alloc = failing_alloc;
        alloc_budget = n;
        int rc = cmp_images(&f, a, b, &o, &r);
        CHECK(rc == RS_ERR || rc == RS_OK);
        if (rc == RS_OK)
            rs_image_free(&f, r.diff);
        else
            CHECK_STR(f.err, "out of memory");
    }
    RsCtx s;
    rs_ctx_init(&s);
    s.tick = stop_now;
    CHECK_INT(cmp_images(&s, a, b, &o, &r), RS_STOP);
    CHECK(r.diff == NULL);
    CmpAnim an;
    CHECK_INT(cmp_files(&ctx, "no-such-file.png", "x.png", &o, &an), RS_ERR);
    CHECK(strstr(ctx.err, "no-such-file.png") != NULL);
    CHECK_INT(cmp_mems(&ctx, "junk", 4, "a.png", "junk", 4, "b.png", &o, &an), RS_ERR);
    CHECK(strstr(ctx.err, "a.png") != NULL);
    rs_image_free(&ctx, a);
    rs_image_free(&ctx, b);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_identical(&ctx);
    test_shift(&ctx);
    test_antialiasing(&ctx);
    test_threshold(&ctx);
    test_errors(&ctx);
    test_ssim(&ctx);
    test_confine(&ctx);
    test_diff_image(&ctx);
    test_anim(&ctx);
    test_failures();
    return check_done("rt_compare");
}
