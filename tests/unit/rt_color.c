/* Unit tests of runtime/colorspace: known CIELAB, HSV, HSL and CMYK values,
 * round trips over a grid of colours, gray formulas, the document modes
 * (gray, bitmap with each method, duotone, indexed), channel split/merge and
 * failure paths. */
#include "check.h"
#include "testpng.h"
#include "image/colorspace.h"
#include "codec/png_io.h"

#include <stdlib.h>

static void rgb_of(int r, int g, int b, double out[3])
{
    out[0] = r / 255.0;
    out[1] = g / 255.0;
    out[2] = b / 255.0;
}

/* Lab vectors of imaging.md 1.6, which agree with ImageMagick and vips. */
static void test_lab_known(void)
{
    static const struct {
        int rgb[3];
        double lab[3];
    } v[] = {
        {{255, 255, 255}, {100.0, 0.0, 0.0}},     {{255, 0, 0}, {53.24, 80.09, 67.20}},
        {{0, 255, 0}, {87.73, -86.18, 83.18}},    {{0, 0, 255}, {32.30, 79.19, -107.86}},
        {{128, 128, 128}, {53.59, 0.0, 0.0}},     {{200, 100, 50}, {53.63, 36.31, 45.38}},
        {{0, 0, 0}, {0.0, 0.0, 0.0}},
    };
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        double rgb[3], lab[3];
        rgb_of(v[i].rgb[0], v[i].rgb[1], v[i].rgb[2], rgb);
        cs_rgb_to_lab(rgb, lab);
        for (int k = 0; k < 3; k++)
            CHECK_NEAR(lab[k], v[i].lab[k], 0.006);
    }
    /* white's XYZ is the D65 white point */
    double w[3] = {1, 1, 1}, xyz[3];
    cs_rgb_to_xyz(w, xyz);
    CHECK_NEAR(xyz[0], 0.95047, 1e-6);
    CHECK_NEAR(xyz[1], 1.0, 1e-6);
    CHECK_NEAR(xyz[2], 1.08883, 1e-6);
    /* the transfer curve: 0.5 decodes to 0.21404, linear 0.5 encodes to 0.73536 */
    CHECK_NEAR(cs_srgb_to_linear(0.5), 0.214041, 1e-6);
    CHECK_NEAR(cs_linear_to_srgb(0.5), 0.735357, 1e-6);
    CHECK_NEAR(cs_srgb_to_linear(0.04), 0.04 / 12.92, 1e-15);
}

static void test_hsv_hsl_cmyk_known(void)
{
    double rgb[3], o[4];
    /* (200,100,50): max .7843, min .1961, C = .5882, H = 60 ((G-B)/C mod 6) = 60 * .3333
     * = 20; HSV S = C/V = .75; HSL L = .4902, S = C/(1-|2L-1|) = .5882/.9804 = .6 */
    rgb_of(200, 100, 50, rgb);
    cs_rgb_to_hsv(rgb, o);
    CHECK_NEAR(o[0], 20.0, 1e-9);
    CHECK_NEAR(o[1], 0.75, 1e-9);
    CHECK_NEAR(o[2], 200.0 / 255.0, 1e-12);
    cs_rgb_to_hsl(rgb, o);
    CHECK_NEAR(o[0], 20.0, 1e-9);
    CHECK_NEAR(o[1], 0.6, 1e-9);
    CHECK_NEAR(o[2], 125.0 / 255.0, 1e-12);
    /* full GCR: K = 1 - max = .2157, C = 0, M = (1-.3922-.2157)/.7843 = .5, Y = .75 */
    cs_rgb_to_cmyk(rgb, 1.0, o);
    CHECK_NEAR(o[0], 0.0, 1e-12);
    CHECK_NEAR(o[1], 0.5, 1e-12);
    CHECK_NEAR(o[2], 0.75, 1e-12);
    CHECK_NEAR(o[3], 55.0 / 255.0, 1e-12);
    /* GCR .5 on (.6,.4,.2): gray component min(.4,.6,.8) = .4, K = .2,
     * C = (1-.6-.2)/.8 = .25, M = (1-.4-.2)/.8 = .5, Y = (1-.2-.2)/.8 = .75 */
    double c[3] = {0.6, 0.4, 0.2};
    cs_rgb_to_cmyk(c, 0.5, o);
    CHECK_NEAR(o[0], 0.25, 1e-12);
    CHECK_NEAR(o[1], 0.5, 1e-12);
    CHECK_NEAR(o[2], 0.75, 1e-12);
    CHECK_NEAR(o[3], 0.2, 1e-12);
    /* no black generation: K = 0, C = 1 - R */
    cs_rgb_to_cmyk(c, 0.0, o);
    CHECK_NEAR(o[0], 0.4, 1e-12);
    CHECK_NEAR(o[3], 0.0, 0);
    /* black with full GCR: K = 1, C = M = Y = 0 */
    double k[3] = {0, 0, 0};
    cs_rgb_to_cmyk(k, 1.0, o);
    CHECK(o[0] == 0 && o[1] == 0 && o[2] == 0 && o[3] == 1);
    /* hue sectors: pure colours at 0, 60, ..., 300 */
    static const int hues[6][3] = {{255, 0, 0}, {255, 255, 0}, {0, 255, 0},
                                   {0, 255, 255}, {0, 0, 255}, {255, 0, 255}};
    for (int i = 0; i < 6; i++) {
        rgb_of(hues[i][0], hues[i][1], hues[i][2], rgb);
        cs_rgb_to_hsv(rgb, o);
        CHECK_NEAR(o[0], 60.0 * i, 1e-9);
    }
    /* a gray has hue 0 and saturation 0 */
    rgb_of(77, 77, 77, rgb);
    cs_rgb_to_hsl(rgb, o);
    CHECK(o[0] == 0 && o[1] == 0);
}

/* Double-precision round trips over a grid of 52^3 colours. */
static void test_round_trips(void)
{
    double worst_lab = 0, worst_cmyk = 0, worst_hsv = 0, worst_hsl = 0;
    for (int r = 0; r < 256; r += 5)
        for (int g = 0; g < 256; g += 5)
            for (int b = 0; b < 256; b += 5) {
                double rgb[3], t[4], back[3];
                rgb_of(r, g, b, rgb);
                cs_rgb_to_lab(rgb, t);
                cs_lab_to_rgb(t, back);
                for (int k = 0; k < 3; k++)
                    worst_lab = fmax(worst_lab, fabs(back[k] - rgb[k]));
                for (int gi = 0; gi <= 2; gi++) {
                    cs_rgb_to_cmyk(rgb, gi / 2.0, t);
                    cs_cmyk_to_rgb(t, back);
                    for (int k = 0; k < 3; k++)
                        worst_cmyk = fmax(worst_cmyk, fabs(back[k] - rgb[k]));
                }
                cs_rgb_to_hsv(rgb, t);
                cs_hsv_to_rgb(t, back);
                for (int k = 0; k < 3; k++)
                    worst_hsv = fmax(worst_hsv, fabs(back[k] - rgb[k]));
                cs_rgb_to_hsl(rgb, t);
                cs_hsl_to_rgb(t, back);
                for (int k = 0; k < 3; k++)
                    worst_hsl = fmax(worst_hsl, fabs(back[k] - rgb[k]));
            }
    /* the brief asks for 1/255; the formulas do far better (the Lab matrices are
     * inverses to 7 digits) */
    CHECK(worst_lab < 1.0 / 255.0);
    CHECK(worst_lab < 1e-5); /* measured 1.7e-6 at (255,10,0) */
    CHECK(worst_cmyk < 1e-12);
    CHECK(worst_hsv < 1e-12);
    CHECK(worst_hsl < 1e-12);
}

static void test_gray(void)
{
    double rgb[3];
    /* (0,0,255): 601 .114*255 = 29.07; 709 .0722*255 = 18.41; linear .072175 -> sRGB
     * 1.055 * .072175^(1/2.4) - .055 = .29784 -> 75.95 (imaging.md 1.4 table) */
    rgb_of(0, 0, 255, rgb);
    CHECK_NEAR(cs_gray(CS_GRAY_REC601, rgb) * 255, 29.07, 1e-9);
    CHECK_NEAR(cs_gray(CS_GRAY_REC709, rgb) * 255, 18.411, 1e-9);
    CHECK_NEAR(cs_gray(CS_GRAY_LINEAR, rgb) * 255, 75.9497, 1e-3);
    /* (200,100,50): 59.8+58.7+5.7 = 124.2; 42.52+71.52+3.61 = 117.65; linear 128.11 */
    rgb_of(200, 100, 50, rgb);
    CHECK_NEAR(cs_gray(CS_GRAY_REC601, rgb) * 255, 124.2, 1e-9);
    CHECK_NEAR(cs_gray(CS_GRAY_REC709, rgb) * 255, 117.65, 1e-9);
    CHECK_NEAR(cs_gray(CS_GRAY_LINEAR, rgb) * 255, 128.1136, 1e-3);
}

/* A w x h image: horizontal gray ramp (x*255/(w-1)) or a colour pattern. */
static RsImage *ramp(RsCtx *ctx, int w, int h, int colour)
{
    RsImage *im = rs_image_new(ctx, w, h, NULL);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = rs_px(im, x, y);
            int g = w > 1 ? x * 255 / (w - 1) : 0;
            p[0] = (uint8_t)g;
            p[1] = (uint8_t)(colour ? (y * 255 / (h > 1 ? h - 1 : 1)) : g);
            p[2] = (uint8_t)(colour ? ((x * 7 + y * 13) & 255) : g);
            p[3] = (uint8_t)(colour ? 255 - ((x + y) & 63) : 255);
        }
    return im;
}

static RsImage *uniform(RsCtx *ctx, int w, int h, int g)
{
    return rs_image_new(ctx, w, h, (const uint8_t[]){(uint8_t)g, (uint8_t)g, (uint8_t)g, 255});
}

static int count_white(const RsImage *im)
{
    int n = 0;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            n += rs_px(im, x, y)[0] == 255;
    return n;
}

static void test_mode_gray_bitmap(RsCtx *ctx)
{
    CsMode m;
    cs_mode_defaults(&m, CS_MODE_GRAY);
    RsImage *im = rs_image_new(ctx, 2, 1, (const uint8_t[]){200, 100, 50, 77});
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    const uint8_t *p = rs_px(im, 0, 0);
    CHECK(p[0] == 124 && p[1] == 124 && p[2] == 124 && p[3] == 77); /* alpha kept */
    m.gray = CS_GRAY_REC709;
    rs_image_fill(im, (const uint8_t[]){200, 100, 50, 255});
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK_INT(p[0], 118);
    rs_image_free(ctx, im);

    /* threshold 128 on a 256-wide ramp: x >= 128 white */
    cs_mode_defaults(&m, CS_MODE_BITMAP);
    im = ramp(ctx, 256, 1, 0);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK_INT(rs_px(im, 127, 0)[0], 0);
    CHECK_INT(rs_px(im, 128, 0)[0], 255);
    CHECK_INT(count_white(im), 128);
    rs_image_free(ctx, im);
    /* Bayer: white where 128 g > (2M+1) 255. Gray 128: M <= 31, 32 of 64; gray 64:
     * M <= 15, 16 of 64; gray 0: none; gray 255: all */
    m.bitmap = CS_BITMAP_BAYER;
    static const int bayer_cases[4][2] = {{128, 32}, {64, 16}, {0, 0}, {255, 64}};
    for (int i = 0; i < 4; i++) {
        im = uniform(ctx, 8, 8, bayer_cases[i][0]);
        CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
        CHECK_INT(count_white(im), bayer_cases[i][1]);
        rs_image_free(ctx, im);
    }
    /* the matrix's first row is 0 32 8 40 2 34 10 42: gray 9 (128*9 = 1152 >
     * (2M+1)*255 iff M <= 1) whitens M = 0 and M = 1 only: (0,0) and (4,4) */
    im = uniform(ctx, 8, 8, 9);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK_INT(count_white(im), 2);
    CHECK_INT(rs_px(im, 0, 0)[0], 255);
    CHECK_INT(rs_px(im, 4, 4)[0], 255);
    rs_image_free(ctx, im);
    /* Floyd-Steinberg keeps the mean: a 64x64 gray 64 gives a quarter white */
    m.bitmap = CS_BITMAP_FLOYD;
    im = uniform(ctx, 64, 64, 64);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    int wn = count_white(im);
    CHECK(abs(wn - 64 * 64 * 64 / 255) <= 16);
    rs_image_free(ctx, im);
    /* halftone: coverage close to the darkness on a 128x128 gray 191 (25% dark) */
    m.bitmap = CS_BITMAP_HALFTONE;
    im = uniform(ctx, 128, 128, 191);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    double dark = 1.0 - count_white(im) / (128.0 * 128.0);
    CHECK(fabs(dark - 64.0 / 255.0) < 0.01);
    rs_image_free(ctx, im);
}

/* The four bitmap methods on a 256x64 ramp, side by side (viewed, then hashed). */
static void test_bitmap_golden(RsCtx *ctx)
{
    /* viewed: threshold = black left half, white right; bayer = the 8x8 ordered
     * pattern; floyd = diffusion noise; halftone = 45-degree dots, 8 px cells */
    static const uint64_t golden[4] = {0x3e014502c4f48383ULL, 0x435630fedb01b783ULL,
                                       0x1e96bc539b959cabULL, 0x999e961511a3ff4bULL};
    const char *names[4] = {"threshold", "bayer", "floyd", "halftone"};
    for (int i = 0; i < 4; i++) {
        CsMode m;
        cs_mode_defaults(&m, CS_MODE_BITMAP);
        m.bitmap = (CsBitmap)i;
        RsImage *im = ramp(ctx, 256, 64, 0);
        CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
        uint64_t h = test_image_hash(im);
        if (getenv("GFX_WRITE_PNG")) {
            char path[64];
            snprintf(path, sizeof path, "rt_color_%s.png", names[i]);
            png_save(ctx, path, im, NULL);
            printf("%s %016llx\n", names[i], (unsigned long long)h);
        }
        CHECK(h == golden[i]);
        rs_image_free(ctx, im);
    }
}

static void test_duotone(RsCtx *ctx)
{
    /* gray .6 (153): cover .4; black ink lets through 1-.4 = .6 of every channel;
     * ink (255,128,0) lets through R 1, G 1-.4(1-128/255) = .80078, B .6.
     * Product: R .6 -> 153, G .48047 -> 122.5 -> 123, B .36 -> 91.8 -> 92 */
    CsMode m;
    cs_mode_defaults(&m, CS_MODE_DUOTONE);
    RsImage *im = uniform(ctx, 1, 1, 153);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    const uint8_t *p = rs_px(im, 0, 0);
    CHECK(p[0] == 153 && p[1] == 123 && p[2] == 92 && p[3] == 255);
    /* white paper stays white */
    rs_image_fill(im, (const uint8_t[]){255, 255, 255, 255});
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK(p[0] == 255 && p[1] == 255 && p[2] == 255);
    rs_image_free(ctx, im);
}

/* A fake quantizer: records its arguments and posterizes to 2 levels. */
typedef struct FakeQ {
    int calls, colors;
    bool dither;
} FakeQ;

static int fake_quantize(void *ud, RsCtx *ctx, RsImage *img, int colors, bool dither)
{
    (void)ctx;
    FakeQ *q = ud;
    q->calls++;
    q->colors = colors;
    q->dither = dither;
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++)
            for (int k = 0; k < 3; k++)
                rs_px(img, x, y)[k] = rs_px(img, x, y)[k] >= 128 ? 255 : 0;
    return RS_OK;
}

static void test_indexed_and_checks(RsCtx *ctx)
{
    CsMode m;
    cs_mode_defaults(&m, CS_MODE_INDEXED);
    CHECK(m.quantize == cs_quantize_qz);
    RsImage *im = ramp(ctx, 16, 2, 1);
    m.quantize = NULL;
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode indexed: no quantizer is available");
    FakeQ q = {0, 0, false};
    m.quantize = fake_quantize;
    m.quantize_ud = &q;
    m.colors = 16;
    m.dither = true;
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK(q.calls == 1 && q.colors == 16 && q.dither);
    m.colors = 300;
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode indexed: colors must be 2..256, got 300");
    cs_mode_defaults(&m, CS_MODE_BITMAP);
    m.threshold = 300;
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode bitmap: threshold must be 0..256, got 300");
    m.threshold = 128;
    m.cell = NAN;
    CHECK_INT(cs_mode_check(ctx, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode bitmap: halftone cell must be 2..256 pixels, got nan");
    m.cell = 8;
    m.angle = INFINITY;
    CHECK_INT(cs_mode_check(ctx, &m), RS_ERR);
    cs_mode_defaults(&m, CS_MODE_CMYK);
    m.gcr = 1.5;
    CHECK_INT(cs_mode_check(ctx, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode cmyk: black generation must be 0..1, got 1.5");
    /* cmyk, lab, hsb leave the pixels alone */
    RsImage *keep = rs_image_clone(ctx, im);
    CsModeKind same[4] = {CS_MODE_RGB, CS_MODE_CMYK, CS_MODE_LAB, CS_MODE_HSB};
    for (int i = 0; i < 4; i++) {
        cs_mode_defaults(&m, same[i]);
        CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
        CHECK(rs_image_equal(im, keep));
    }
    rs_image_free(ctx, keep);
    rs_image_free(ctx, im);
    /* the real quantizer: an image of <= N colours is unchanged; a ramp of 256
     * grays comes out with at most 16 distinct colours */
    cs_mode_defaults(&m, CS_MODE_INDEXED);
    m.colors = 16;
    im = ramp(ctx, 16, 1, 0);
    keep = rs_image_clone(ctx, im);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    CHECK(rs_image_equal(im, keep));
    rs_image_free(ctx, keep);
    rs_image_free(ctx, im);
    im = ramp(ctx, 256, 4, 0);
    CHECK_INT(cs_apply_mode(ctx, im, &m), RS_OK);
    int seen[256] = {0}, distinct = 0;
    for (int x = 0; x < 256; x++)
        if (!seen[rs_px(im, x, 2)[0]]++)
            distinct++;
    CHECK(distinct >= 2 && distinct <= 16);
    CHECK(abs(rs_px(im, 200, 0)[0] - 200) <= 16);
    rs_image_free(ctx, im);
    /* names */
    CHECK_INT(cs_mode_from_name("Grayscale"), CS_MODE_GRAY);
    CHECK_INT(cs_mode_from_name("grey"), CS_MODE_GRAY);
    CHECK_INT(cs_mode_from_name("HSV"), CS_MODE_HSB);
    CHECK_INT(cs_mode_from_name("duotone"), CS_MODE_DUOTONE);
    CHECK_INT(cs_mode_from_name("xyz"), -1);
    for (int k = 0; k < CS_MODE_COUNT; k++)
        CHECK_INT(cs_mode_from_name(cs_mode_name((CsModeKind)k)), k);
    CHECK_INT(cs_bitmap_from_name("Floyd-Steinberg"), CS_BITMAP_FLOYD);
    CHECK_INT(cs_bitmap_from_name("ordered"), CS_BITMAP_BAYER);
    CHECK_INT(cs_bitmap_from_name("halftone"), CS_BITMAP_HALFTONE);
    CHECK_INT(cs_bitmap_from_name("random"), -1);
}

/* Largest per-channel difference between two images' RGB, the mean
 * difference in *mean and the number of alpha bytes that differ. */
static int max_diff(const RsImage *a, const RsImage *b, double *mean, int *alpha_bad)
{
    int worst = 0;
    long sum = 0;
    *alpha_bad = 0;
    for (int y = 0; y < a->h; y++)
        for (int x = 0; x < a->w; x++) {
            const uint8_t *p = rs_px(a, x, y), *q = rs_px(b, x, y);
            for (int k = 0; k < 3; k++) {
                worst = abs(p[k] - q[k]) > worst ? abs(p[k] - q[k]) : worst;
                sum += abs(p[k] - q[k]);
            }
            *alpha_bad += p[3] != q[3];
        }
    *mean = (double)sum / (3.0 * a->w * a->h);
    return worst;
}

/* Every colour of a 52^3 grid laid out as a 52*52 x 52 image. */
static RsImage *grid_image(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 52 * 52, 52, NULL);
    for (int r = 0; r < 52; r++)
        for (int g = 0; g < 52; g++)
            for (int b = 0; b < 52; b++) {
                uint8_t *p = rs_px(im, r * 52 + g, b);
                p[0] = (uint8_t)(r * 5);
                p[1] = (uint8_t)(g * 5);
                p[2] = (uint8_t)(b * 5);
                p[3] = (uint8_t)(255 - b);
            }
    return im;
}

static void test_split_merge(RsCtx *ctx)
{
    RsImage *im = grid_image(ctx);
    /* the worst and mean per-channel error after split + merge through each
     * space's 8-bit channels: RGB exact; CMYK plates within 1 (0 measured on this
     * grid); Lab, HSB, HSL are bounded by what was measured, since the 8-bit
     * encodings quantize L* in steps of 100/255, a*, b* in steps of 1 and hue in
     * steps of 360/255 degrees. Lab's worst case (22, at (0,200,255)) is a red
     * channel near 0 where one a* step is a large byte step of the sRGB curve. */
    static const int tol[CS_SPACE_COUNT] = {0, -1, 1, 22, 3, 4};
    static const double tol_mean[CS_SPACE_COUNT] = {0, -1, 0.01, 0.65, 0.245, 0.427};
    for (int sp = 0; sp < CS_SPACE_COUNT; sp++) {
        if (sp == CS_SPACE_GRAY)
            continue;
        RsImage *ch[5];
        int n = 0;
        CHECK_INT(cs_split(ctx, im, (CsSpace)sp, 1.0, true, ch, &n), RS_OK);
        CHECK_INT(n, cs_space_channels((CsSpace)sp) + 1);
        RsImage *back = cs_merge(ctx, (CsSpace)sp, ch, n);
        CHECK(back != NULL);
        double mean;
        int abad, d = max_diff(im, back, &mean, &abad);
        if (d > tol[sp] || mean > tol_mean[sp])
            fprintf(stderr, "space %d: worst %d mean %.4f\n", sp, d, mean);
        CHECK(d <= tol[sp]);
        CHECK(mean <= tol_mean[sp]);
        CHECK_INT(abad, 0);
        rs_image_free(ctx, back);
        for (int i = 0; i < n; i++)
            rs_image_free(ctx, ch[i]);
    }
    /* a gray image splits to one channel and merges back exactly */
    RsImage *g = ramp(ctx, 256, 3, 0), *ch[2];
    int n;
    CHECK_INT(cs_split(ctx, g, CS_SPACE_GRAY, 1.0, false, ch, &n), RS_OK);
    CHECK_INT(n, 1);
    RsImage *back = cs_merge(ctx, CS_SPACE_GRAY, ch, 1);
    CHECK(rs_image_equal(back, g));
    rs_image_free(ctx, back);
    rs_image_free(ctx, ch[0]);
    rs_image_free(ctx, g);
    rs_image_free(ctx, im);
}

static void test_channel_values(RsCtx *ctx)
{
    /* (200,100,50) in CMYK plates: C 0 -> 255, M .5 -> 255-128 = 127, Y .75 ->
     * 255-191 = 64, K 55/255 -> 200; in Lab: L 53.63*2.55 = 136.8 -> 137,
     * a 36.31+128 -> 164, b 45.38+128 -> 173; in HSB: 20*255/360 = 14.2 -> 14, .75 ->
     * 191, V 200 */
    RsImage *im = rs_image_new(ctx, 1, 1, (const uint8_t[]){200, 100, 50, 255});
    RsImage *ch[5];
    int n;
    const int want[3][4] = {{255, 127, 64, 200}, {137, 164, 173, -1}, {14, 191, 200, -1}};
    const CsSpace sp[3] = {CS_SPACE_CMYK, CS_SPACE_LAB, CS_SPACE_HSB};
    for (int s = 0; s < 3; s++) {
        CHECK_INT(cs_split(ctx, im, sp[s], 1.0, false, ch, &n), RS_OK);
        for (int i = 0; i < n; i++) {
            CHECK_INT(rs_px(ch[i], 0, 0)[0], want[s][i]);
            CHECK_INT(rs_px(ch[i], 0, 0)[3], 255);
            rs_image_free(ctx, ch[i]);
        }
    }
    CHECK_STR(cs_channel_name(CS_SPACE_CMYK, 3), "K");
    CHECK_STR(cs_channel_name(CS_SPACE_LAB, 1), "a*");
    CHECK_STR(cs_channel_name(CS_SPACE_LAB, 3), "A");
    CHECK_STR(cs_channel_name(CS_SPACE_GRAY, 2), "?");
    CHECK_INT(cs_mode_space(CS_MODE_BITMAP), CS_SPACE_GRAY);
    CHECK_INT(cs_mode_space(CS_MODE_DUOTONE), CS_SPACE_RGB);
    /* merge errors */
    CHECK_INT(cs_split(ctx, im, CS_SPACE_RGB, 1.0, false, ch, &n), RS_OK);
    CHECK(cs_merge(ctx, CS_SPACE_CMYK, ch, 3) == NULL);
    CHECK_STR(ctx->err, "merge: cmyk takes 4 or 5 channel images, got 3");
    RsImage *big = rs_image_new(ctx, 2, 1, NULL);
    RsImage *mixed[3] = {ch[0], big, ch[2]};
    CHECK(cs_merge(ctx, CS_SPACE_RGB, mixed, 3) == NULL);
    CHECK_STR(ctx->err, "merge: channel 2 is 2x1, channel 1 is 1x1");
    CHECK_INT(cs_split(ctx, im, CS_SPACE_CMYK, NAN, false, ch + 3, &n), RS_ERR);
    CHECK_STR(ctx->err, "channels: black generation must be 0..1, got nan");
    rs_image_free(ctx, big);
    for (int i = 0; i < 3; i++)
        rs_image_free(ctx, ch[i]);
    rs_image_free(ctx, im);
}

/* Out of memory at every allocation of split and Floyd-Steinberg. */
static void test_oom(void)
{
    RsCtx plain;
    rs_ctx_init(&plain);
    RsImage *im = ramp(&plain, 8, 8, 1);
    for (int budget = 0; budget < 12; budget++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        ctx.alloc = failing_alloc;
        alloc_budget = budget;
        RsImage *ch[5];
        int n = 0;
        int rc = cs_split(&ctx, im, CS_SPACE_CMYK, 1.0, true, ch, &n);
        if (rc == RS_OK) {
            for (int i = 0; i < n; i++)
                rs_image_free(&ctx, ch[i]);
        } else {
            CHECK_STR(ctx.err, "out of memory");
        }
        alloc_budget = budget;
        CsMode m;
        cs_mode_defaults(&m, CS_MODE_BITMAP);
        m.bitmap = CS_BITMAP_FLOYD;
        RsImage *c = rs_image_clone(&plain, im);
        rc = cs_apply_mode(&ctx, c, &m);
        CHECK(rc == RS_OK || (budget == 0 && strcmp(ctx.err, "out of memory") == 0));
        rs_image_free(&plain, c);
    }
    rs_image_free(&plain, im);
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
    ctx.tick = stop_now;
    RsImage *im = ramp(&ctx, 512, 256, 1);
    CsMode m;
    cs_mode_defaults(&m, CS_MODE_GRAY);
    CHECK_INT(cs_apply_mode(&ctx, im, &m), RS_STOP);
    CHECK_STR(ctx.err, "stopped");
    RsImage *ch[4];
    int n = 0;
    CHECK_INT(cs_split(&ctx, im, CS_SPACE_RGB, 1.0, false, ch, &n), RS_STOP);
    rs_image_free(&ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_lab_known();
    test_hsv_hsl_cmyk_known();
    test_round_trips();
    test_gray();
    test_mode_gray_bitmap(&ctx);
    test_bitmap_golden(&ctx);
    test_duotone(&ctx);
    test_indexed_and_checks(&ctx);
    test_split_merge(&ctx);
    test_channel_values(&ctx);
    test_oom();
    test_stop();
    return check_done("rt_color");
}
