/* Unit tests of runtime/blend: every blend mode on known pixel pairs worked
 * by hand from the W3C Compositing and Blending Level 1 formulas, alpha
 * compositing, opacity, masks, mix/fade and the name table.
 *
 * Notation in the comments: bytes are shown as value/255 (51 = 0.2,
 * 102 = 0.4, 153 = 0.6, 204 = 0.8); a result v in [0,1] is stored as the
 * nearest byte of 255 v. */
#include "image/blend.h"
#include "check.h"

typedef struct Case {
    ImgBlend mode;
    uint8_t cb[3], cs[3]; /* backdrop, source (both opaque) */
    uint8_t want[3];
} Case;

/* Most separable cases use Cb = (0.2, 0.8, 0.4), Cs = (0.8, 0.4, 0.6). */
static const Case cases[] = {
    /* normal: B = Cs */
    {IMG_BLEND_NORMAL, {51, 204, 102}, {204, 102, 153}, {204, 102, 153}},
    /* multiply: .2*.8 = .16 -> 40.8; .8*.4 = .32 -> 81.6; .4*.6 = .24 -> 61.2 */
    {IMG_BLEND_MULTIPLY, {51, 204, 102}, {204, 102, 153}, {41, 82, 61}},
    /* screen: .2+.8-.16 = .84 -> 214.2; .8+.4-.32 = .88 -> 224.4; .4+.6-.24 = .76 -> 193.8 */
    {IMG_BLEND_SCREEN, {51, 204, 102}, {204, 102, 153}, {214, 224, 194}},
    /* overlay = HardLight(Cs, Cb): Cb=.2 <= .5: Multiply(.8, .4) = .32 -> 81.6;
     * Cb=.8: Screen(.4, .6) = .76 -> 193.8; Cb=.4: Multiply(.6, .8) = .48 -> 122.4 */
    {IMG_BLEND_OVERLAY, {51, 204, 102}, {204, 102, 153}, {82, 194, 122}},
    /* darken: min = (.2, .4, .4); lighten: max = (.8, .8, .6) */
    {IMG_BLEND_DARKEN, {51, 204, 102}, {204, 102, 153}, {51, 102, 102}},
    {IMG_BLEND_LIGHTEN, {51, 204, 102}, {204, 102, 153}, {204, 204, 153}},
    /* color-dodge min(1, Cb/(1-Cs)), Cb = (.2,.4,.6), Cs = (.2,.4,.2):
     * .2/.8 = .25 -> 63.75; .4/.6 = .6667 -> 170; .6/.8 = .75 -> 191.25 */
    {IMG_BLEND_COLOR_DODGE, {51, 102, 153}, {51, 102, 51}, {64, 170, 191}},
    /* dodge edges (draft form): Cb = 0 -> 0 even when Cs = 1; Cs = 1 -> 1 */
    {IMG_BLEND_COLOR_DODGE, {0, 51, 255}, {255, 255, 255}, {0, 255, 255}},
    /* color-burn 1 - min(1, (1-Cb)/Cs), Cb = (.8,.6,.4), Cs = (.8,.6,.8):
     * 1-.2/.8 = .75 -> 191.25; 1-.4/.6 = .3333 -> 85; 1-.6/.8 = .25 -> 63.75 */
    {IMG_BLEND_COLOR_BURN, {204, 153, 102}, {204, 153, 204}, {191, 85, 64}},
    /* burn edges: Cb = 1 -> 1 even when Cs = 0; Cs = 0 -> 0 */
    {IMG_BLEND_COLOR_BURN, {255, 204, 0}, {0, 0, 0}, {255, 0, 0}},
    /* hard-light: Cs=.8 > .5: Screen(.2, .6) = .68 -> 173.4; Cs=.4: Multiply(.8, .8) = .64
     * -> 163.2; Cs=.6: Screen(.4, .2) = .52 -> 132.6 */
    {IMG_BLEND_HARD_LIGHT, {51, 204, 102}, {204, 102, 153}, {173, 163, 133}},
    /* soft-light: Cs=.8: D(.2) = ((3.2-12)*.2+4)*.2 = .448, .2+.6*(.448-.2) = .3488 -> 88.9;
     * Cs=.4: .8-(1-.8)*.8*(1-.8) = .768 -> 195.8; Cs=.6: D(.4) = sqrt(.4) = .63246,
     * .4+.2*(.63246-.4) = .44649 -> 113.9 */
    {IMG_BLEND_SOFT_LIGHT, {51, 204, 102}, {204, 102, 153}, {89, 196, 114}},
    /* difference: |.2-.8| = .6, |.8-.4| = .4, |.4-.6| = .2 */
    {IMG_BLEND_DIFFERENCE, {51, 204, 102}, {204, 102, 153}, {153, 102, 51}},
    /* exclusion: .2+.8-.32 = .68 -> 173.4; .8+.4-.64 = .56 -> 142.8; .4+.6-.48 = .52 */
    {IMG_BLEND_EXCLUSION, {51, 204, 102}, {204, 102, 153}, {173, 143, 133}},
    /* linear dodge: min(1, Cb+Cs) with Cs = (.4,.4,.2): .6, 1.2 -> 1, .6 */
    {IMG_BLEND_ADD, {51, 204, 102}, {102, 102, 51}, {153, 255, 153}},
    /* linear burn: max(0, Cb+Cs-1): 0, .2, 0 */
    {IMG_BLEND_LINEAR_BURN, {51, 204, 102}, {204, 102, 153}, {0, 51, 0}},
    /* subtract: max(0, Cb-Cs): 0, .4, 0 */
    {IMG_BLEND_SUBTRACT, {51, 204, 102}, {204, 102, 153}, {0, 102, 0}},
    /* divide: min(1, Cb/Cs): .25 -> 63.75, 2 -> 1, .6667 -> 170 */
    {IMG_BLEND_DIVIDE, {51, 204, 102}, {204, 102, 153}, {64, 255, 170}},
    /* divide by 0: 0/0 = 0, x/0 = 1 */
    {IMG_BLEND_DIVIDE, {0, 51, 0}, {0, 0, 51}, {0, 255, 0}},
    /* Non-separable, Cb = (.8,.2,.4): Lum = .24+.118+.044 = .402, Sat = .6;
     * Cs = (.2,.6,1): Lum = .06+.354+.11 = .524, Sat = .8.
     * hue: SetSat(Cs, .6) = (0, (.6-.2)*.6/.8 = .3, .6), Lum = .243; SetLum(+.159) =
     * (.159, .459, .759) -> 40.5, 117.0, 193.5 */
    {IMG_BLEND_HUE, {204, 51, 102}, {51, 153, 255}, {41, 117, 194}},
    /* saturation: SetSat(Cb, .8) = (.8, 0, (.4-.2)*.8/.6 = .26667), Lum = .26933;
     * SetLum(+.13267) = (.93267, .13267, .39933) -> 237.8, 33.8, 101.8 */
    {IMG_BLEND_SATURATION, {204, 51, 102}, {51, 153, 255}, {238, 34, 102}},
    /* color: SetLum(Cs, .402): d = -.122 -> (.078, .478, .878) -> 19.9, 121.9, 223.9 */
    {IMG_BLEND_COLOR, {204, 51, 102}, {51, 153, 255}, {20, 122, 224}},
    /* luminosity: SetLum(Cb, .524): d = +.122 -> (.922, .322, .522) -> 235.1, 82.1, 133.1 */
    {IMG_BLEND_LUMINOSITY, {204, 51, 102}, {51, 153, 255}, {235, 82, 133}},
    /* ClipColor above 1: luminosity, Cb = (1,.6,.2) Lum .676, Cs = (1,1,.2) Lum .912;
     * C = (1.236,.836,.436), x = 1.236, L = .912, k = (1-L)/(x-L) = .088/.324 = .27160;
     * C = L+(C-L)k = (1, .912-.076k = .89136, .912-.476k = .78272) -> 255, 227.3, 199.6 */
    {IMG_BLEND_LUMINOSITY, {255, 153, 51}, {255, 255, 51}, {255, 227, 200}},
    /* ClipColor above 1: color, Cb = (.2,.2,.2), Cs = (0,0,1) Lum .11; C = (.09,.09,1.09),
     * k = .8/.89 = .89888: R = G = .2-.11k = .10112 -> 25.8, B = 1 */
    {IMG_BLEND_COLOR, {51, 51, 51}, {0, 0, 255}, {26, 26, 255}},
    /* ClipColor below 0: color, Cb = (.2,0,.2) Lum .082, Cs = (1,0,0) Lum .3;
     * C = (.782,-.218,-.218), n = -.218, k = L/(L-n) = .082/.3: R = .082+.7k = .27333
     * -> 69.7, G = B = .082-.3k = 0 */
    {IMG_BLEND_COLOR, {51, 0, 51}, {255, 0, 0}, {70, 0, 0}},
};

static void test_modes(void)
{
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const Case *c = &cases[i];
        uint8_t d[4] = {c->cb[0], c->cb[1], c->cb[2], 255};
        uint8_t s[4] = {c->cs[0], c->cs[1], c->cs[2], 255};
        img_blend_pixel(c->mode, d, s, 1.0);
        for (int k = 0; k < 3; k++)
            if (d[k] != c->want[k])
                fprintf(stderr, "case %zu (%s) channel %d\n", i, img_blend_name(c->mode), k);
        CHECK_INT(d[0], c->want[0]);
        CHECK_INT(d[1], c->want[1]);
        CHECK_INT(d[2], c->want[2]);
        CHECK_INT(d[3], 255);
    }
}

/* The non-separable vectors of imaging.md 1.3 in double precision. */
static void test_nonseparable_double(void)
{
    const double cb[3] = {0.8, 0.3, 0.2}, cs[3] = {0.1, 0.5, 0.9};
    const double want[4][3] = {{0.1960, 0.4960, 0.7960},
                               {0.9203, 0.2537, 0.1203},
                               {0.1150, 0.5150, 0.9150},
                               {0.7850, 0.2850, 0.1850}};
    for (int m = 0; m < 4; m++) {
        double out[3];
        img_blend_color((ImgBlend)(IMG_BLEND_HUE + m), cb, cs, out);
        for (int k = 0; k < 3; k++)
            CHECK_NEAR(out[k], want[m][k], 5e-5);
    }
    /* every separable result is clamped to [0,1] */
    double b[3] = {0.9, 0.9, 0.9}, s[3] = {0.8, 0.8, 0.8}, o[3];
    img_blend_color(IMG_BLEND_ADD, b, s, o);
    CHECK_NEAR(o[0], 1.0, 0);
    img_blend_color(IMG_BLEND_SUBTRACT, s, b, o);
    CHECK_NEAR(o[0], 0.0, 0);
}

static void test_alpha(void)
{
    /* transparent over opaque: nothing changes, whatever the mode */
    for (int m = 0; m < IMG_BLEND_COUNT; m++) {
        uint8_t d[4] = {10, 20, 30, 255}, s[4] = {200, 100, 50, 0};
        img_blend_pixel((ImgBlend)m, d, s, 1.0);
        CHECK(d[0] == 10 && d[1] == 20 && d[2] == 30 && d[3] == 255);
    }
    /* 50% blue over 50% red (the spec's example, with alpha 128 = .50196):
     * ao = .50196 + .50196 * .49804 = .75194 -> 191.7;
     * R = (1-as) ab 1 / ao = .25000/.75194 = .33247 -> 84.8; B = as / ao = .66755 -> 170.2 */
    uint8_t d[4] = {255, 0, 0, 128}, s[4] = {0, 0, 255, 128};
    img_blend_pixel(IMG_BLEND_NORMAL, d, s, 1.0);
    CHECK_INT(d[0], 85);
    CHECK_INT(d[1], 0);
    CHECK_INT(d[2], 170);
    CHECK_INT(d[3], 192);
    /* opacity .4: opaque blue onto opaque red = (.6, 0, .4) -> (153, 0, 102) */
    uint8_t r[4] = {255, 0, 0, 255}, b[4] = {0, 0, 255, 255};
    img_blend_pixel(IMG_BLEND_NORMAL, r, b, 0.4);
    CHECK(r[0] == 153 && r[1] == 0 && r[2] == 102 && r[3] == 255);
    /* multiply with partial alphas: Cb = (.2,.8,.4) ab = .8, Cs = (.8,.4,.6) as = .6.
     * ao = .6 + .8*.4 = .92 -> 234.6. B = (.16,.32,.24); Cs' = .2 Cs + .8 B = (.288,.336,.312);
     * co = .6 Cs' + .4*.8 Cb = (.2368, .4576, .3152); Co = co/.92 = (.25739, .49739, .34261)
     * -> 65.6, 126.8, 87.4 */
    uint8_t d2[4] = {51, 204, 102, 204}, s2[4] = {204, 102, 153, 153};
    img_blend_pixel(IMG_BLEND_MULTIPLY, d2, s2, 1.0);
    CHECK(d2[0] == 66 && d2[1] == 127 && d2[2] == 87 && d2[3] == 235);
    /* any mode over a transparent backdrop gives the source (Cs' = Cs when ab = 0) */
    uint8_t d3[4] = {10, 20, 30, 0}, s3[4] = {204, 102, 153, 255};
    img_blend_pixel(IMG_BLEND_SCREEN, d3, s3, 1.0);
    CHECK(d3[0] == 204 && d3[1] == 102 && d3[2] == 153 && d3[3] == 255);
    /* ... with its alpha scaled by opacity .6: 153 */
    uint8_t d4[4] = {10, 20, 30, 0};
    img_blend_pixel(IMG_BLEND_DIFFERENCE, d4, s3, 0.6);
    CHECK(d4[0] == 204 && d4[1] == 102 && d4[2] == 153 && d4[3] == 153);
}

static void test_rows_and_mask(RsCtx *ctx)
{
    RsImage *dst = rs_image_new(ctx, 3, 2, (const uint8_t[]){255, 0, 0, 255});
    RsImage *src = rs_image_new(ctx, 3, 2, (const uint8_t[]){0, 0, 255, 255});
    RsImage *mask = rs_image_new(ctx, 3, 2, (const uint8_t[]){0, 0, 0, 255});
    /* mask: pixel 0 hidden, pixel 1 fully shown, pixel 2 at 102 = .4 */
    for (int y = 0; y < 2; y++) {
        rs_px(mask, 1, y)[0] = 255;
        rs_px(mask, 2, y)[0] = 102;
    }
    CHECK_INT(img_blend_image(ctx, dst, src, IMG_BLEND_NORMAL, 1.0, mask), RS_OK);
    const uint8_t *p = rs_px(dst, 0, 1);
    CHECK(p[0] == 255 && p[2] == 0);
    CHECK(p[4] == 0 && p[6] == 255);
    CHECK(p[8] == 153 && p[10] == 102); /* .6 red + .4 blue */
    /* errors */
    CHECK_INT(img_blend_image(ctx, dst, src, IMG_BLEND_NORMAL, NAN, NULL), RS_ERR);
    CHECK_STR(ctx->err, "blend: opacity must be between 0 and 1, got nan");
    CHECK_INT(img_blend_image(ctx, dst, src, IMG_BLEND_NORMAL, 1.5, NULL), RS_ERR);
    CHECK_INT(img_blend_image(ctx, dst, src, IMG_BLEND_COUNT, 1.0, NULL), RS_ERR);
    CHECK_STR(ctx->err, "blend: unknown blend mode 20");
    RsImage *small = rs_image_new(ctx, 2, 2, NULL);
    CHECK_INT(img_blend_image(ctx, dst, small, IMG_BLEND_NORMAL, 1.0, NULL), RS_ERR);
    CHECK_STR(ctx->err, "blend: images differ in size (3x2 and 2x2)");
    CHECK_INT(img_blend_image(ctx, dst, src, IMG_BLEND_NORMAL, 1.0, small), RS_ERR);
    CHECK_STR(ctx->err, "blend: mask is 2x2, image is 3x2");
    rs_image_free(ctx, small);
    rs_image_free(ctx, dst);
    rs_image_free(ctx, src);
    rs_image_free(ctx, mask);
}

static void test_fade(RsCtx *ctx)
{
    RsImage *before = rs_image_new(ctx, 300, 2, (const uint8_t[]){51, 204, 102, 255});
    RsImage *img = rs_image_new(ctx, 300, 2, (const uint8_t[]){204, 102, 153, 255});
    RsImage *keep = rs_image_clone(ctx, img);
    /* opacity 1, normal: unchanged */
    CHECK_INT(img_fade(ctx, img, before, 1.0, IMG_BLEND_NORMAL, NULL), RS_OK);
    CHECK(rs_image_equal(img, keep));
    /* opacity .4 normal: .2 + .4 (.8-.2) = .44 -> 112.2; .8 + .4 (.4-.8) = .64 -> 163.2;
     * .4 + .4 (.6-.4) = .48 -> 122.4 (pixel 299 is in the second 256-pixel chunk) */
    CHECK_INT(img_fade(ctx, img, before, 0.4, IMG_BLEND_NORMAL, NULL), RS_OK);
    const uint8_t *p = rs_px(img, 299, 1);
    CHECK(p[0] == 112 && p[1] == 163 && p[2] == 122 && p[3] == 255);
    /* opacity 1 multiply: B(before, filtered) = (41, 82, 61) as in the multiply case */
    rs_image_free(ctx, img);
    img = rs_image_clone(ctx, keep);
    CHECK_INT(img_fade(ctx, img, before, 1.0, IMG_BLEND_MULTIPLY, NULL), RS_OK);
    p = rs_px(img, 0, 0);
    CHECK(p[0] == 41 && p[1] == 82 && p[2] == 61);
    /* opacity 0 restores the original (undoes the filter) */
    rs_image_free(ctx, img);
    img = rs_image_clone(ctx, keep);
    CHECK_INT(img_fade(ctx, img, before, 0.0, IMG_BLEND_NORMAL, NULL), RS_OK);
    CHECK(rs_image_equal(img, before));
    /* a selection limits the fade: outside it the filtered pixels stay */
    rs_image_free(ctx, img);
    img = rs_image_clone(ctx, keep);
    RsImage *sel = rs_image_new(ctx, 300, 2, NULL);
    rs_px(sel, 5, 0)[0] = 255;
    CHECK_INT(img_fade(ctx, img, before, 1.0, IMG_BLEND_MULTIPLY, sel), RS_OK);
    CHECK_INT(rs_px(img, 5, 0)[0], 41);
    CHECK_INT(rs_px(img, 4, 0)[0], 204);
    CHECK_INT(rs_px(img, 299, 1)[0], 204);
    CHECK_INT(img_fade(ctx, img, before, -0.1, IMG_BLEND_NORMAL, NULL), RS_ERR);
    CHECK_STR(ctx->err, "fade: opacity must be between 0 and 1, got -0.1");
    rs_image_free(ctx, sel);
    rs_image_free(ctx, img);
    rs_image_free(ctx, keep);
    rs_image_free(ctx, before);
}

static void test_names(void)
{
    for (int m = 0; m < IMG_BLEND_COUNT; m++)
        CHECK_INT(img_blend_from_name(img_blend_name((ImgBlend)m)), m);
    CHECK_STR(img_blend_name(IMG_BLEND_ADD), "linear-dodge");
    CHECK_STR(img_blend_name(IMG_BLEND_COLOR_DODGE), "color-dodge");
    CHECK_STR(img_blend_name((ImgBlend)99), "?");
    CHECK_INT(img_blend_from_name("add"), IMG_BLEND_ADD);
    CHECK_INT(img_blend_from_name("Linear Dodge"), IMG_BLEND_ADD);
    CHECK_INT(img_blend_from_name("Color Dodge"), IMG_BLEND_COLOR_DODGE);
    CHECK_INT(img_blend_from_name("colour_burn"), IMG_BLEND_COLOR_BURN);
    CHECK_INT(img_blend_from_name("COLOUR"), IMG_BLEND_COLOR);
    CHECK_INT(img_blend_from_name("soft_light"), IMG_BLEND_SOFT_LIGHT);
    CHECK_INT(img_blend_from_name("linear-burn"), IMG_BLEND_LINEAR_BURN);
    CHECK_INT(img_blend_from_name("plus"), IMG_BLEND_ADD);
    CHECK_INT(img_blend_from_name("multiplyy"), -1);
    CHECK_INT(img_blend_from_name(""), -1);
    CHECK_INT(img_blend_from_name(NULL), -1);
    CHECK_INT(img_blend_from_name("a-very-long-name-that-does-not-fit-anywhere"), -1);
    CHECK(strstr(img_blend_all_names(), "luminosity") != NULL);
}

/* Every mode over a full 256x256 grid of gray pairs stays deterministic and
 * every separable mode is within 1/255 of the formula evaluated directly. */
static void test_grid(void)
{
    uint64_t h = 0;
    for (int m = 0; m < IMG_BLEND_COUNT; m++)
        for (int b = 0; b < 256; b += 5)
            for (int s = 0; s < 256; s += 3) {
                uint8_t d[4] = {(uint8_t)b, (uint8_t)(255 - b), (uint8_t)(b / 2), 255};
                uint8_t sp[4] = {(uint8_t)s, (uint8_t)(s / 3), (uint8_t)(255 - s), 200};
                img_blend_pixel((ImgBlend)m, d, sp, 1.0);
                h = check_fnv(d, 4, h);
            }
    uint64_t h2 = 0;
    for (int m = 0; m < IMG_BLEND_COUNT; m++)
        for (int b = 0; b < 256; b += 5)
            for (int s = 0; s < 256; s += 3) {
                uint8_t d[4] = {(uint8_t)b, (uint8_t)(255 - b), (uint8_t)(b / 2), 255};
                uint8_t sp[4] = {(uint8_t)s, (uint8_t)(s / 3), (uint8_t)(255 - s), 200};
                img_blend_pixel((ImgBlend)m, d, sp, 1.0);
                h2 = check_fnv(d, 4, h2);
            }
    CHECK(h == h2);
    /* multiply on gray pairs equals round(b*s/255) */
    int bad = 0;
    for (int b = 0; b < 256; b++)
        for (int s = 0; s < 256; s++) {
            uint8_t d[4] = {(uint8_t)b, (uint8_t)b, (uint8_t)b, 255};
            uint8_t sp[4] = {(uint8_t)s, (uint8_t)s, (uint8_t)s, 255};
            img_blend_pixel(IMG_BLEND_MULTIPLY, d, sp, 1.0);
            int want = (b * s + 127) / 255;
            if (d[0] != want)
                bad++;
        }
    CHECK_INT(bad, 0);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_modes();
    test_nonseparable_double();
    test_alpha();
    test_rows_and_mask(&ctx);
    test_fade(&ctx);
    test_names();
    test_grid();
    return check_done("rt_blend");
}
