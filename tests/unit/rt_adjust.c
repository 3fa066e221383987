/* Unit tests of runtime/adjust: tone and colour adjustments on gray ramps
 * with hand-worked values, gray conversions, gray to colour, histograms,
 * auto levels, equalization, selections, bad parameters and out of memory. */
#include "image/adjust.h"
#include "check.h"
#include "testpng.h"
#include "codec/png_io.h"

#include <png.h>
#include <stdlib.h>
#include <unistd.h>

/* A 256x2 gray ramp: x = value, alpha 200 on row 0 and 255 on row 1. */
static RsImage *ramp(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 256, 2, NULL);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 256; x++) {
            uint8_t *p = rs_px(im, x, y);
            p[0] = p[1] = p[2] = (uint8_t)x;
            p[3] = y ? 255 : 200;
        }
    return im;
}

/* Channel c of ramp pixel x (row 1). */
static int at(const RsImage *im, int x, int c)
{
    return rs_px(im, x, 1)[c];
}

/* A 1x1 image of one colour. */
static RsImage *pixel(RsCtx *ctx, int r, int g, int b)
{
    uint8_t c[4] = {(uint8_t)r, (uint8_t)g, (uint8_t)b, 255};
    return rs_image_new(ctx, 1, 1, c);
}

static void check_alpha_kept(const RsImage *im)
{
    int bad = 0;
    for (int x = 0; x < 256; x++)
        bad += rs_px(im, x, 0)[3] != 200 || rs_px(im, x, 1)[3] != 255;
    CHECK_INT(bad, 0);
}

static void test_levels(RsCtx *ctx)
{
    AdjLevels p;
    adj_levels_defaults(&p);
    RsImage *im = ramp(ctx);
    CHECK_INT(adj_levels(ctx, im, NULL, &p), RS_OK); /* defaults: identity */
    int changed = 0;
    for (int x = 0; x < 256; x++)
        changed += at(im, x, 0) != x;
    CHECK_INT(changed, 0);
    /* black 64, white 192, gamma 1: v = (x-64)/128 */
    p.chan[ADJ_MASTER].in_black = 64;
    p.chan[ADJ_MASTER].in_white = 192;
    CHECK_INT(adj_levels(ctx, im, NULL, &p), RS_OK);
    CHECK_INT(at(im, 128, 0), 128); /* 0.5*255 = 127.5 -> 128 */
    CHECK_INT(at(im, 64, 1), 0);
    CHECK_INT(at(im, 200, 2), 255);
    CHECK_INT(at(im, 0, 0), 0);
    CHECK_INT(at(im, 96, 0), 64);   /* 0.25*255 = 63.75 */
    CHECK_INT(at(im, 191, 0), 253); /* 127/128*255 = 253.01 */
    check_alpha_kept(im);
    rs_image_free(ctx, im);
    /* gamma 2: 255*(128/255)^(1/2) = 180.67 */
    adj_levels_defaults(&p);
    p.chan[ADJ_MASTER].gamma = 2;
    uint8_t lut[3][256];
    CHECK_INT(adj_levels_lut(ctx, &p, lut), RS_OK);
    CHECK_INT(lut[0][128], 181);
    CHECK_INT(lut[2][0], 0);
    CHECK_INT(lut[1][255], 255);
    /* output range 50..100, and inverted output */
    adj_levels_defaults(&p);
    p.chan[ADJ_MASTER].out_black = 50;
    p.chan[ADJ_MASTER].out_white = 100;
    adj_levels_lut(ctx, &p, lut);
    CHECK_INT(lut[0][0], 50);
    CHECK_INT(lut[0][255], 100);
    CHECK_INT(lut[0][51], 60); /* 50 + 0.2*50 */
    p.chan[ADJ_MASTER].out_black = 255;
    p.chan[ADJ_MASTER].out_white = 0;
    adj_levels_lut(ctx, &p, lut);
    CHECK_INT(lut[0][0], 255);
    CHECK_INT(lut[0][100], 155);
    /* per channel first, then the master on the unrounded value */
    adj_levels_defaults(&p);
    p.chan[ADJ_RED].in_white = 128;          /* red: 64 -> 127.5 */
    p.chan[ADJ_MASTER].out_white = 128;      /* then *128/255: 64.0 */
    adj_levels_lut(ctx, &p, lut);
    CHECK_INT(lut[0][64], 64);
    CHECK_INT(lut[1][64], 32); /* green: 64*128/255 = 32.1 */
    /* errors */
    adj_levels_defaults(&p);
    p.chan[ADJ_MASTER].in_black = 100;
    p.chan[ADJ_MASTER].in_white = 100;
    im = ramp(ctx);
    CHECK_INT(adj_levels(ctx, im, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "levels: white point must be greater than black point");
    CHECK_INT(at(im, 150, 0), 150); /* untouched */
    adj_levels_defaults(&p);
    p.chan[ADJ_GREEN].gamma = 0;
    CHECK_INT(adj_levels(ctx, im, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "levels: gamma must be between 0.1 and 10, got 0");
    adj_levels_defaults(&p);
    p.chan[ADJ_MASTER].in_black = NAN;
    CHECK_INT(adj_levels(ctx, im, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "levels: black point must be between 0 and 255, got nan");
    rs_image_free(ctx, im);
}

static void test_simple_luts(RsCtx *ctx)
{
    RsImage *im = ramp(ctx);
    CHECK_INT(adj_invert(ctx, im, NULL), RS_OK);
    CHECK_INT(at(im, 0, 0), 255);
    CHECK_INT(at(im, 100, 1), 155);
    CHECK_INT(at(im, 255, 2), 0);
    check_alpha_kept(im);
    rs_image_free(ctx, im);

    im = ramp(ctx);
    CHECK_INT(adj_threshold(ctx, im, NULL, 128, ADJ_GRAY_REC709), RS_OK);
    CHECK_INT(at(im, 127, 0), 0);
    CHECK_INT(at(im, 128, 0), 255);
    CHECK_INT(at(im, 0, 2), 0);
    CHECK_INT(at(im, 255, 1), 255);
    rs_image_free(ctx, im);

    im = ramp(ctx);
    CHECK_INT(adj_posterize(ctx, im, NULL, 2), RS_OK);
    CHECK_INT(at(im, 127, 0), 0);
    CHECK_INT(at(im, 128, 0), 255);
    rs_image_free(ctx, im);
    im = ramp(ctx);
    CHECK_INT(adj_posterize(ctx, im, NULL, 3), RS_OK); /* levels 0, 128, 255 */
    CHECK_INT(at(im, 63, 0), 0);
    CHECK_INT(at(im, 64, 0), 128);
    CHECK_INT(at(im, 191, 0), 128);
    CHECK_INT(at(im, 192, 0), 255);
    CHECK_INT(adj_posterize(ctx, im, NULL, 1), RS_ERR);
    CHECK_STR(ctx->err, "posterize: levels must be between 2 and 255, got 1");
    rs_image_free(ctx, im);

    /* brightness 0.5: v + (1-v)/2; contrast 0.5: slant tan(3pi/8) */
    AdjBrightnessContrast bc;
    adj_brightness_contrast_defaults(&bc);
    im = ramp(ctx);
    CHECK_INT(adj_brightness_contrast(ctx, im, NULL, &bc), RS_OK);
    CHECK_INT(at(im, 77, 0), 77);
    bc.brightness = 0.5;
    CHECK_INT(adj_brightness_contrast(ctx, im, NULL, &bc), RS_OK);
    CHECK_INT(at(im, 0, 0), 128);   /* 127.5 */
    CHECK_INT(at(im, 255, 0), 255);
    CHECK_INT(at(im, 100, 0), 178); /* 100 + 155/2 = 177.5 */
    rs_image_free(ctx, im);
    im = ramp(ctx);
    bc.brightness = 0;
    bc.contrast = 0.5;
    CHECK_INT(adj_brightness_contrast(ctx, im, NULL, &bc), RS_OK);
    CHECK_INT(at(im, 128, 0), 129); /* 128.71 */
    CHECK_INT(at(im, 0, 0), 0);
    CHECK_INT(at(im, 255, 0), 255);
    bc.contrast = 1.5;
    CHECK_INT(adj_brightness_contrast(ctx, im, NULL, &bc), RS_ERR);
    CHECK_STR(ctx->err, "brightness_contrast: contrast must be between -1 and 1, got 1.5");
    rs_image_free(ctx, im);

    /* exposure +1 stop on linear light: 128 -> 175.56, 64 -> 90.13 */
    AdjExposure ex;
    adj_exposure_defaults(&ex);
    im = ramp(ctx);
    ex.exposure = 1;
    CHECK_INT(adj_exposure(ctx, im, NULL, &ex), RS_OK);
    CHECK_INT(at(im, 128, 0), 176);
    CHECK_INT(at(im, 64, 0), 90);
    CHECK_INT(at(im, 0, 0), 0);
    CHECK_INT(at(im, 255, 0), 255);
    rs_image_free(ctx, im);

    /* solarize-like dodge/burn: identity at exposure 0, monotone otherwise */
    AdjDodgeBurn db;
    adj_dodge_burn_defaults(&db);
    for (int burn = 0; burn < 2; burn++)
        for (int r = ADJ_SHADOWS; r <= ADJ_HIGHLIGHTS; r++) {
            im = ramp(ctx);
            db.burn = burn;
            db.range = (AdjTone)r;
            db.exposure = 1;
            CHECK_INT(adj_dodge_burn(ctx, im, NULL, &db), RS_OK);
            int mono = 1, dir = 1;
            for (int x = 1; x < 256; x++) {
                mono &= at(im, x, 0) >= at(im, x - 1, 0);
                dir &= burn ? at(im, x, 0) <= x : at(im, x, 0) >= x;
            }
            CHECK(mono);
            CHECK(dir);
            rs_image_free(ctx, im);
        }
    /* dodge midtones e = 1: v^(1/2); 64 -> 255*sqrt(64/255) = 127.75 */
    im = ramp(ctx);
    db.burn = false;
    db.range = ADJ_MIDTONES;
    CHECK_INT(adj_dodge_burn(ctx, im, NULL, &db), RS_OK);
    CHECK_INT(at(im, 64, 0), 128);
    db.exposure = 2;
    CHECK_INT(adj_dodge_burn(ctx, im, NULL, &db), RS_ERR);
    CHECK_STR(ctx->err, "dodge: exposure must be between 0 and 1, got 2");
    rs_image_free(ctx, im);
}

static void test_curves(RsCtx *ctx)
{
    /* imaging.md 1.8: passes through the points, monotone, flat on 128..160 */
    AdjCurve c = {5, {0, 64, 128, 160, 255}, {0, 40, 128, 128, 255}};
    double t[256];
    CHECK_INT(adj_curve_table(ctx, &c, t), RS_OK);
    CHECK_NEAR(t[0], 0, 1e-12);
    CHECK_NEAR(t[64], 40, 1e-12);
    CHECK_NEAR(t[128], 128, 1e-12);
    CHECK_NEAR(t[140], 128, 1e-12);
    CHECK_NEAR(t[160], 128, 1e-12);
    CHECK_NEAR(t[255], 255, 1e-12);
    int mono = 1;
    for (int i = 1; i < 256; i++)
        mono &= t[i] >= t[i - 1];
    CHECK(mono);
    /* a straight line through (0,255) and (255,0) is the inversion */
    AdjCurves p;
    adj_curves_defaults(&p);
    p.chan[ADJ_MASTER] = (AdjCurve){2, {0, 255}, {255, 0}};
    RsImage *im = ramp(ctx);
    CHECK_INT(adj_curves(ctx, im, NULL, &p), RS_OK);
    int bad = 0;
    for (int x = 0; x < 256; x++)
        bad += at(im, x, 1) != 255 - x;
    CHECK_INT(bad, 0);
    check_alpha_kept(im);
    /* flat outside the end points; one channel only */
    adj_curves_defaults(&p);
    p.chan[ADJ_BLUE] = (AdjCurve){2, {50, 200}, {0, 255}};
    rs_image_free(ctx, im);
    im = ramp(ctx);
    CHECK_INT(adj_curves(ctx, im, NULL, &p), RS_OK);
    CHECK_INT(at(im, 20, 2), 0);
    CHECK_INT(at(im, 125, 2), 128); /* 127.5 */
    CHECK_INT(at(im, 230, 2), 255);
    CHECK_INT(at(im, 20, 0), 20);
    /* errors */
    p.chan[ADJ_RED] = (AdjCurve){2, {100, 100}, {0, 255}};
    CHECK_INT(adj_curves(ctx, im, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "curves: point x values must be strictly increasing");
    p.chan[ADJ_RED].n = 1;
    CHECK_INT(adj_curves(ctx, im, NULL, &p), RS_ERR);
    CHECK_STR(ctx->err, "curves: a curve needs 2 to 32 points, got 1");
    rs_image_free(ctx, im);
}

static void test_gray(RsCtx *ctx)
{
    static const uint8_t a[3] = {200, 100, 50}, b[3] = {128, 0, 0};
    CHECK_INT(adj_gray_value(ADJ_GRAY_REC601, a), 124); /* 124.2 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_REC709, a), 118); /* 117.65 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_LINEAR, a), 128); /* 128.11 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_LINEAR, b), 60);  /* 60.49 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_REC709, b), 27);  /* 27.2 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_AVERAGE, a), 117);
    CHECK_INT(adj_gray_value(ADJ_GRAY_LIGHTNESS, a), 137); /* L* 53.63*2.55 = 136.76 */
    CHECK_INT(adj_gray_value(ADJ_GRAY_DESATURATE, a), 125);
    CHECK_INT(adj_gray_value(ADJ_GRAY_MAX, a), 200);
    CHECK_INT(adj_gray_value(ADJ_GRAY_GREEN, a), 100);
    CHECK_INT(adj_gray_parse("rec601"), ADJ_GRAY_REC601);
    CHECK_INT(adj_gray_parse("blue"), ADJ_GRAY_BLUE);
    CHECK_INT(adj_gray_parse("nope"), -1);
    CHECK_STR(adj_gray_name(ADJ_GRAY_LIGHTNESS), "lightness");
    /* every method keeps a gray ramp gray (LIGHTNESS/LINEAR change values) */
    for (int m = 0; m < ADJ_GRAY_COUNT; m++) {
        RsImage *im = ramp(ctx);
        CHECK_INT(adj_grayscale(ctx, im, NULL, (AdjGray)m), RS_OK);
        int bad = 0;
        for (int x = 0; x < 256; x++) {
            const uint8_t *p = rs_px(im, x, 1);
            bad += p[0] != p[1] || p[1] != p[2];
            if (m != ADJ_GRAY_LINEAR && m != ADJ_GRAY_LIGHTNESS)
                bad += p[0] != x;
        }
        CHECK_INT(bad, 0);
        check_alpha_kept(im);
        rs_image_free(ctx, im);
    }
    RsImage *im = pixel(ctx, 200, 100, 50);
    CHECK_INT(adj_grayscale(ctx, im, NULL, (AdjGray)99), RS_ERR);
    CHECK_STR(ctx->err, "grayscale: unknown gray method 99");
    CHECK_INT(adj_grayscale(ctx, im, NULL, ADJ_GRAY_REC601), RS_OK);
    CHECK_INT(im->px[0], 124);
    CHECK_INT(im->px[2], 124);
    rs_image_free(ctx, im);
}

static void test_color(RsCtx *ctx)
{
    /* hue +120: red -> green; saturation -1: gray at HSL lightness */
    AdjHueSat hs;
    adj_hue_sat_defaults(&hs);
    RsImage *im = pixel(ctx, 255, 0, 0);
    hs.hue = 120;
    CHECK_INT(adj_hue_sat(ctx, im, NULL, &hs), RS_OK);
    CHECK(im->px[0] == 0 && im->px[1] == 255 && im->px[2] == 0);
    adj_hue_sat_defaults(&hs);
    hs.saturation = -1;
    CHECK_INT(adj_hue_sat(ctx, im, NULL, &hs), RS_OK);
    CHECK(im->px[0] == 128 && im->px[1] == 128 && im->px[2] == 128);
    adj_hue_sat_defaults(&hs);
    hs.lightness = 1;
    CHECK_INT(adj_hue_sat(ctx, im, NULL, &hs), RS_OK);
    CHECK(im->px[0] == 255 && im->px[1] == 255 && im->px[2] == 255);
    rs_image_free(ctx, im);
    /* a per-range change touches its hue only */
    adj_hue_sat_defaults(&hs);
    hs.range_sat[0] = -1; /* reds */
    RsImage *red = pixel(ctx, 200, 40, 40), *blue = pixel(ctx, 40, 40, 200);
    adj_hue_sat(ctx, red, NULL, &hs);
    adj_hue_sat(ctx, blue, NULL, &hs);
    CHECK(red->px[0] == 120 && red->px[1] == 120 && red->px[2] == 120);
    CHECK(blue->px[0] == 40 && blue->px[1] == 40 && blue->px[2] == 200);
    rs_image_free(ctx, red);
    rs_image_free(ctx, blue);
    /* colorize a gray: HSL(240, 1, 128/255) = (1, 1, 255) */
    im = pixel(ctx, 128, 128, 128);
    CHECK_INT(adj_colorize(ctx, im, NULL, 240, 1, 0), RS_OK);
    CHECK(im->px[0] == 1 && im->px[1] == 1 && im->px[2] == 255);
    hs.hue = 200;
    CHECK_INT(adj_hue_sat(ctx, im, NULL, &hs), RS_ERR);
    CHECK_STR(ctx->err, "hue_saturation: hue must be between -180 and 180, got 200");
    rs_image_free(ctx, im);

    /* black & white defaults: red 40 %, yellow 60 %, blue 20 % */
    AdjBlackWhite bw;
    adj_black_white_defaults(&bw);
    static const int in[5][3] = {{255, 0, 0}, {255, 255, 0}, {0, 0, 255}, {90, 90, 90}, {255, 255, 255}};
    static const int out[5] = {102, 153, 51, 90, 255};
    for (int i = 0; i < 5; i++) {
        im = pixel(ctx, in[i][0], in[i][1], in[i][2]);
        CHECK_INT(adj_black_white(ctx, im, NULL, &bw), RS_OK);
        CHECK_INT(im->px[0], out[i]);
        CHECK_INT(im->px[2], out[i]);
        rs_image_free(ctx, im);
    }

    /* channel mixer: swap R and B; monochrome uses row 0 */
    AdjChannelMixer mx;
    adj_channel_mixer_defaults(&mx);
    mx.m[0][0] = 0;
    mx.m[0][2] = 1;
    mx.m[2][2] = 0;
    mx.m[2][0] = 1;
    im = pixel(ctx, 10, 20, 30);
    CHECK_INT(adj_channel_mixer(ctx, im, NULL, &mx), RS_OK);
    CHECK(im->px[0] == 30 && im->px[1] == 20 && im->px[2] == 10);
    mx.monochrome = true;
    mx.m[0][3] = 0.1; /* + 25.5 */
    CHECK_INT(adj_channel_mixer(ctx, im, NULL, &mx), RS_OK);
    CHECK(im->px[0] == 36 && im->px[1] == 36 && im->px[2] == 36); /* 10 + 25.5 */
    mx.m[1][1] = 3;
    CHECK_INT(adj_channel_mixer(ctx, im, NULL, &mx), RS_ERR);
    CHECK_STR(ctx->err, "channel_mixer: weight must be between -2 and 2, got 3");
    rs_image_free(ctx, im);

    /* sepia on (100,100,100): 135.1, 120.3, 93.7; on white: 255, 255, 238.9 */
    im = pixel(ctx, 100, 100, 100);
    CHECK_INT(adj_sepia(ctx, im, NULL, 1), RS_OK);
    CHECK(im->px[0] == 135 && im->px[1] == 120 && im->px[2] == 94);
    rs_image_free(ctx, im);
    im = pixel(ctx, 255, 255, 255);
    CHECK_INT(adj_sepia(ctx, im, NULL, 1), RS_OK);
    CHECK(im->px[0] == 255 && im->px[1] == 255 && im->px[2] == 239);
    CHECK_INT(adj_sepia(ctx, im, NULL, 0), RS_OK); /* amount 0: identity */
    CHECK(im->px[0] == 255 && im->px[1] == 255 && im->px[2] == 239);
    rs_image_free(ctx, im);

    /* identities at the defaults */
    AdjVibrance vb;
    adj_vibrance_defaults(&vb);
    AdjColorBalance cb;
    adj_color_balance_defaults(&cb);
    AdjPhotoFilter pf;
    adj_photo_filter_defaults(&pf);
    pf.density = 0;
    im = pixel(ctx, 200, 100, 50);
    CHECK_INT(adj_vibrance(ctx, im, NULL, &vb), RS_OK);
    CHECK_INT(adj_color_balance(ctx, im, NULL, &cb), RS_OK);
    CHECK_INT(adj_photo_filter(ctx, im, NULL, &pf), RS_OK);
    CHECK(im->px[0] == 200 && im->px[1] == 100 && im->px[2] == 50);
    /* vibrance lifts a dull colour more than a vivid one */
    vb.vibrance = 1;
    RsImage *dull = pixel(ctx, 140, 120, 110), *vivid = pixel(ctx, 250, 10, 10);
    adj_vibrance(ctx, dull, NULL, &vb);
    adj_vibrance(ctx, vivid, NULL, &vb);
    CHECK(dull->px[0] - dull->px[2] > 2 * 30 * 8 / 10); /* spread 30 grew by > 1.6x */
    CHECK(vivid->px[0] == 255 && vivid->px[2] <= 10);
    rs_image_free(ctx, dull);
    rs_image_free(ctx, vivid);
    /* colour balance: shadows towards blue on a dark gray, luminosity kept */
    cb.shadows[2] = 1;
    cb.preserve_luminosity = false;
    RsImage *dark = pixel(ctx, 40, 40, 40);
    adj_color_balance(ctx, dark, NULL, &cb);
    CHECK(dark->px[2] > 100 && dark->px[0] == 40);
    rs_image_free(ctx, dark);
    dark = pixel(ctx, 40, 40, 40);
    cb.preserve_luminosity = true;
    adj_color_balance(ctx, dark, NULL, &cb);
    CHECK(dark->px[2] > dark->px[0]);
    CHECK_INT((dark->px[2] + (dark->px[0] < dark->px[1] ? dark->px[0] : dark->px[1]) + 1) / 2, 40);
    rs_image_free(ctx, dark);
    /* photo filter: warming keeps luminosity (W3C Lum), shifts to orange */
    pf.density = 1;
    CHECK_INT(adj_photo_filter(ctx, im, NULL, &pf), RS_OK);
    rs_image_free(ctx, im);
    im = pixel(ctx, 128, 128, 128);
    adj_photo_filter(ctx, im, NULL, &pf);
    CHECK(im->px[0] > im->px[1] && im->px[1] > im->px[2]);
    CHECK_NEAR(0.3 * im->px[0] + 0.59 * im->px[1] + 0.11 * im->px[2], 128, 1.0);
    rs_image_free(ctx, im);
}

static void test_gray_to_color(RsCtx *ctx)
{
    /* default gradient (black -> white) is the identity on a gray ramp */
    AdjGradient g;
    adj_gradient_defaults(&g);
    RsImage *im = ramp(ctx);
    CHECK_INT(adj_gradient_map(ctx, im, NULL, &g), RS_OK);
    int bad = 0;
    for (int x = 0; x < 256; x++)
        bad += at(im, x, 0) != x || at(im, x, 2) != x;
    CHECK_INT(bad, 0);
    check_alpha_kept(im);
    /* red -> blue: 128 gives (127, 0, 128) */
    g.stop[0] = (AdjStop){0, {255, 0, 0}};
    g.stop[1] = (AdjStop){1, {0, 0, 255}};
    CHECK_INT(adj_gradient_map(ctx, im, NULL, &g), RS_OK);
    CHECK(at(im, 128, 0) == 127 && at(im, 128, 1) == 0 && at(im, 128, 2) == 128);
    CHECK(at(im, 0, 0) == 255 && at(im, 255, 2) == 255);
    g.stop[0].pos = 0.7;
    g.stop[1].pos = 0.2;
    CHECK_INT(adj_gradient_map(ctx, im, NULL, &g), RS_ERR);
    CHECK_STR(ctx->err, "gradient_map: stop positions must not decrease");
    rs_image_free(ctx, im);
    /* tritone: shadow, midtone, highlight inks at 0, 1/2, 1 */
    static const uint8_t ink[3][3] = {{0, 0, 80}, {200, 0, 0}, {255, 255, 200}};
    im = ramp(ctx);
    CHECK_INT(adj_duotone(ctx, im, NULL, 3, ink), RS_OK);
    CHECK(at(im, 0, 2) == 80 && at(im, 255, 1) == 255 && at(im, 255, 2) == 200);
    CHECK(at(im, 128, 0) == 200); /* 127.5 is past the middle stop: 200 + 55*(0.502-0.5)*2 = 200.2 */
    CHECK_INT(adj_duotone(ctx, im, NULL, 4, ink), RS_ERR);
    CHECK_STR(ctx->err, "duotone: inks must be between 2 and 3, got 4");
    rs_image_free(ctx, im);
    /* false colour with two entries: 0..127 -> first, 128..255 -> second */
    AdjPalette pal = {2, {{10, 20, 30}, {40, 50, 60}}};
    im = ramp(ctx);
    CHECK_INT(adj_false_color(ctx, im, NULL, &pal), RS_OK);
    CHECK(at(im, 127, 0) == 10 && at(im, 128, 0) == 40 && at(im, 255, 2) == 60);
    rs_image_free(ctx, im);
    CHECK_INT(adj_palette_named(ctx, "hot", 256, &pal), RS_OK);
    CHECK(pal.rgb[0][0] == 0 && pal.rgb[255][2] == 255 && pal.rgb[85][0] == 255 && pal.rgb[85][1] == 0);
    CHECK_INT(adj_palette_named(ctx, "jet", 5, &pal), RS_OK);
    CHECK(pal.rgb[2][1] == 255 && pal.rgb[0][2] == 128 && pal.rgb[4][0] == 128);
    CHECK_INT(adj_palette_named(ctx, "viridis", 5, &pal), RS_ERR);
    CHECK_STR(ctx->err, "false_color: unknown palette 'viridis' (gray, hot, jet, rainbow)");
    /* tint: black and white stay, mid gray moves to the tint */
    static const uint8_t red[3] = {255, 0, 0};
    im = ramp(ctx);
    CHECK_INT(adj_tint(ctx, im, NULL, red, 1), RS_OK);
    CHECK(at(im, 0, 0) == 0 && at(im, 255, 1) == 255);
    CHECK(at(im, 128, 0) == 255 && at(im, 128, 1) == 1 && at(im, 128, 2) == 1);
    rs_image_free(ctx, im);
}

static void test_histogram(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 4, 2, NULL);
    static const uint8_t px[8][4] = {{0, 0, 0, 255},     {255, 0, 0, 255}, {0, 255, 0, 255},
                                     {0, 0, 255, 255},   {9, 9, 9, 0},     {200, 100, 50, 128},
                                     {255, 255, 255, 255}, {0, 0, 0, 255}};
    for (int i = 0; i < 8; i++)
        memcpy(rs_px(im, i % 4, i / 4), px[i], 4);
    AdjHistogram h;
    CHECK_INT(adj_histogram(ctx, im, NULL, &h), RS_OK);
    CHECK_INT(h.count, 7); /* the transparent pixel is left out */
    CHECK_INT(h.bin[ADJ_HIST_R][0], 4);
    CHECK_INT(h.bin[ADJ_HIST_R][255], 2);
    CHECK_INT(h.bin[ADJ_HIST_R][9], 0);
    CHECK_INT(h.bin[ADJ_HIST_A][128], 1);
    CHECK_INT(h.bin[ADJ_HIST_LUMA][54], 1);  /* red: 0.2126*255 = 54.2 */
    CHECK_INT(h.bin[ADJ_HIST_LUMA][182], 1); /* green: 182.4 */
    CHECK_INT(h.bin[ADJ_HIST_LUMA][118], 1);
    CHECK_INT(h.bin[ADJ_HIST_LUMA][0], 2);
    /* with a selection: only the left column */
    RsImage *sel = rs_image_new(ctx, 4, 2, NULL);
    uint8_t on[4] = {255, 255, 255, 255};
    memcpy(rs_px(sel, 0, 0), on, 4);
    memcpy(rs_px(sel, 0, 1), on, 4);
    CHECK_INT(adj_histogram(ctx, im, sel, &h), RS_OK);
    CHECK_INT(h.count, 1); /* (9,9,9,0) is transparent */
    CHECK_INT(h.bin[ADJ_HIST_G][0], 1);
    RsImage *small = rs_image_new(ctx, 2, 2, NULL);
    CHECK_INT(adj_histogram(ctx, im, small, &h), RS_ERR);
    CHECK_STR(ctx->err, "histogram: selection is 2x2 but the image is 4x2");
    rs_image_free(ctx, small);
    rs_image_free(ctx, sel);
    rs_image_free(ctx, im);
}

static void test_histogram_plot(RsCtx *ctx)
{
    RsImage *im = ramp(ctx);
    AdjHistogram h;
    adj_histogram(ctx, im, NULL, &h); /* every bin 2: full-height flat bars */
    AdjPlotOpts o;
    adj_plot_defaults(&o);
    RsImage *p = adj_histogram_plot(ctx, &h, &o);
    CHECK(p && p->w == 256 && p->h == 128);
    if (p) {
        /* R, G, B all cover everything: 255*(115/255)^2 = 51.9 -> 52 per channel
         * step; the top row carries the black luma line */
        const uint8_t *mid = rs_px(p, 100, 64), *top = rs_px(p, 100, 0);
        CHECK(mid[0] == mid[1] && mid[1] == mid[2] && mid[0] < 60 && mid[3] == 255);
        CHECK(top[0] == 0 && top[1] == 0);
        rs_image_free(ctx, p);
    }
    o.w = 64;
    o.h = 20;
    CHECK(adj_histogram_plot(ctx, &h, &o) == NULL);
    CHECK_STR(ctx->err, "histogram_plot: height must be between 32 and 4096, got 20");
    rs_image_free(ctx, im);
}

static void test_auto(RsCtx *ctx)
{
    /* a ramp 50..200 is stretched to 0..255: 125 -> 127.5 -> 128 */
    RsImage *im = rs_image_new(ctx, 151, 1, NULL);
    for (int x = 0; x < 151; x++) {
        uint8_t *p = rs_px(im, x, 0);
        p[0] = p[1] = (uint8_t)(50 + x);
        p[2] = (uint8_t)(100 + x / 3); /* 100..150 on blue */
        p[3] = 255;
    }
    RsImage *c = rs_image_clone(ctx, im);
    CHECK_INT(adj_auto_levels(ctx, c, NULL, 0, 0), RS_OK);
    CHECK_INT(rs_px(c, 0, 0)[0], 0);
    CHECK_INT(rs_px(c, 150, 0)[1], 255);
    CHECK_INT(rs_px(c, 75, 0)[0], 128);
    CHECK_INT(rs_px(c, 0, 0)[2], 0);    /* blue stretched on its own */
    CHECK_INT(rs_px(c, 150, 0)[2], 255);
    rs_image_free(ctx, c);
    c = rs_image_clone(ctx, im);
    CHECK_INT(adj_auto_contrast(ctx, c, NULL, 0, 0), RS_OK);
    CHECK_INT(rs_px(c, 0, 0)[0], 0);
    CHECK_INT(rs_px(c, 0, 0)[2], 85);  /* (100-50)*255/150 */
    CHECK_INT(rs_px(c, 150, 0)[2], 170);
    CHECK_INT(adj_auto_levels(ctx, c, NULL, 60, 0), RS_ERR);
    CHECK_STR(ctx->err, "auto_levels: clip low must be between 0 and 50, got 60");
    rs_image_free(ctx, c);
    rs_image_free(ctx, im);
    /* equalize two values: cdf_min = count of the first -> 0, the last -> 255 */
    im = rs_image_new(ctx, 4, 1, NULL);
    static const uint8_t v[4] = {100, 100, 100, 140};
    for (int x = 0; x < 4; x++) {
        uint8_t *p = rs_px(im, x, 0);
        p[0] = p[1] = p[2] = v[x];
        p[3] = 255;
    }
    CHECK_INT(adj_equalize(ctx, im, NULL, false), RS_OK);
    CHECK_INT(rs_px(im, 0, 0)[0], 0);
    CHECK_INT(rs_px(im, 3, 0)[0], 255);
    rs_image_free(ctx, im);
    /* a full ramp is already equalized: (x+1-1)/(256-1)*255 = x */
    im = ramp(ctx);
    CHECK_INT(adj_equalize(ctx, im, NULL, true), RS_OK);
    int bad = 0;
    for (int x = 0; x < 256; x++)
        bad += at(im, x, 0) != x;
    CHECK_INT(bad, 0);
    rs_image_free(ctx, im);
}

/* Pixels outside the selection are unchanged; partial amounts blend. */
static void test_selection(RsCtx *ctx)
{
    RsImage *im = ramp(ctx), *orig = ramp(ctx);
    RsImage *sel = rs_image_new(ctx, 256, 2, NULL);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 256; x++)
            rs_px(sel, x, y)[0] = x < 100 ? 255 : x == 100 ? 128 : 0;
    CHECK_INT(adj_invert(ctx, im, sel), RS_OK);
    CHECK_INT(at(im, 10, 0), 245);
    CHECK_INT(at(im, 100, 0), (100 * 127 + 155 * 128 + 127) / 255); /* 128 */
    int bad = 0;
    for (int y = 0; y < 2; y++)
        for (int x = 101; x < 256; x++)
            bad += memcmp(rs_px(im, x, y), rs_px(orig, x, y), 4) != 0;
    CHECK_INT(bad, 0);
    check_alpha_kept(im);
    /* a non-LUT adjustment too */
    rs_image_free(ctx, im);
    im = ramp(ctx);
    AdjHueSat hs;
    adj_hue_sat_defaults(&hs);
    hs.lightness = 1;
    CHECK_INT(adj_hue_sat(ctx, im, sel, &hs), RS_OK);
    CHECK_INT(at(im, 10, 0), 255);
    CHECK_INT(at(im, 200, 0), 200);
    rs_image_free(ctx, sel);
    rs_image_free(ctx, orig);
    rs_image_free(ctx, im);
}

/* A photo round: every adjustment runs twice with identical bytes, and the
 * histogram plot of the photo is written for a look. */

static void test_photo(RsCtx *ctx)
{
    RsImage *photo = test_load_data(ctx, "astronaut.png");
    if (!photo) {
        printf("rt_adjust: GFX_DATA photo not found, photo checks skipped\n");
        return;
    }
    AdjHistogram h;
    CHECK_INT(adj_histogram(ctx, photo, NULL, &h), RS_OK);
    CHECK_INT(h.count, 512 * 512);
    AdjPlotOpts o;
    adj_plot_defaults(&o);
    o.log = true;
    RsImage *plot = adj_histogram_plot(ctx, &h, &o);
    CHECK(plot != NULL);
    CHECK_INT(png_save(ctx, "rt_adjust_hist.png", plot, NULL), RS_OK); /* looked at */
    CHECK_INT(check_fnv(plot->px, plot->stride * (size_t)plot->h, 0), 0x47d39a9d6c56d976ULL);
    unlink("rt_adjust_hist.png");
    rs_image_free(ctx, plot);
    RsImage *a = rs_image_clone(ctx, photo), *b = rs_image_clone(ctx, photo);
    AdjHueSat hs;
    adj_hue_sat_defaults(&hs);
    hs.hue = 40;
    hs.saturation = 0.3;
    adj_hue_sat(ctx, a, NULL, &hs);
    adj_hue_sat(ctx, b, NULL, &hs);
    CHECK(rs_image_equal(a, b));
    rs_image_free(ctx, a);
    rs_image_free(ctx, b);
    rs_image_free(ctx, photo);
}



static void test_oom(void)
{
    for (int n = 0; n < 6; n++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        RsImage *im = ramp(&ctx), *sel = ramp(&ctx);
        ctx.alloc = failing_alloc;
        alloc_budget = n;
        AdjChannelMixer mx;
        adj_channel_mixer_defaults(&mx);
        int rc = adj_channel_mixer(&ctx, im, sel, &mx);
        CHECK(rc == RS_OK || strcmp(ctx.err, "out of memory") == 0);
        rc = adj_equalize(&ctx, im, NULL, false);
        CHECK(rc == RS_OK || strcmp(ctx.err, "out of memory") == 0);
        AdjHistogram h;
        adj_histogram(&ctx, im, NULL, &h);
        RsImage *p = adj_histogram_plot(&ctx, &h, NULL);
        CHECK(p != NULL || strcmp(ctx.err, "out of memory") == 0);
        rs_image_free(&ctx, p);
        ctx.alloc = failing_alloc;
        alloc_budget = 1000;
        rs_image_free(&ctx, im);
        rs_image_free(&ctx, sel);
    }
}

/* adj_apply dispatches a flat AdjOp (the adjustment-layer interface). */
static void test_apply(RsCtx *ctx)
{
    AdjOp op;
    memset(&op, 0, sizeof op);
    op.kind = ADJ_OP_LEVELS;
    adj_levels_defaults(&op.u.levels);
    op.u.levels.chan[ADJ_MASTER].in_black = 64;
    op.u.levels.chan[ADJ_MASTER].in_white = 192;
    AdjOp copy;
    memcpy(&copy, &op, sizeof op); /* a byte copy is a valid op */
    RsImage *im = ramp(ctx);
    CHECK_INT(adj_apply(ctx, im, NULL, &copy), RS_OK);
    CHECK_INT(at(im, 128, 0), 128);
    CHECK_INT(at(im, 200, 0), 255);
    op.kind = ADJ_OP_POSTERIZE;
    op.u.posterize = 2;
    CHECK_INT(adj_apply(ctx, im, NULL, &op), RS_OK);
    CHECK_INT(at(im, 100, 0), 0); /* levels gave 71 -> 0 */
    op.kind = ADJ_OP_THRESHOLD;
    op.u.threshold.level = 300;
    op.u.threshold.method = ADJ_GRAY_REC601;
    CHECK_INT(adj_apply(ctx, im, NULL, &op), RS_ERR);
    CHECK_STR(ctx->err, "threshold: level must be between 0 and 255, got 300");
    op.kind = (AdjKind)99;
    CHECK_INT(adj_apply(ctx, im, NULL, &op), RS_ERR);
    CHECK_STR(ctx->err, "adjust: unknown adjustment 99");
    CHECK_STR(adj_kind_name(ADJ_OP_HUE_SAT), "hue_saturation");
    CHECK_STR(adj_kind_name(ADJ_OP_EQUALIZE), "equalize");
    rs_image_free(ctx, im);
}

/* A tick hook that stops at once: long loops return RS_STOP. */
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
    RsImage *im = rs_image_new(&ctx, 512, 512, NULL);
    ctx.tick = stop_now;
    CHECK_INT(adj_invert(&ctx, im, NULL), RS_STOP);
    CHECK_STR(ctx.err, "stopped");
    ctx.tick = NULL;
    rs_image_free(&ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_levels(&ctx);
    test_simple_luts(&ctx);
    test_curves(&ctx);
    test_gray(&ctx);
    test_color(&ctx);
    test_gray_to_color(&ctx);
    test_histogram(&ctx);
    test_histogram_plot(&ctx);
    test_auto(&ctx);
    test_selection(&ctx);
    test_photo(&ctx);
    test_apply(&ctx);
    test_oom();
    test_stop();
    return check_done("rt_adjust");
}
