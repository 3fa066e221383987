/* blend: W3C Compositing and Blending Level 1 blend modes and source-over.
 * Formulas: https://www.w3.org/TR/compositing-1/ (sections 5.8 "Blending",
 * 9 "Porter Duff compositing", 10 "Blend modes"); docs/layers.md repeats them. */
#include "blend.h"

#include <math.h>
#include <string.h>

/* {====== Names ======} */

static const char *const blend_names[IMG_BLEND_COUNT] = {
    "normal",      "multiply",     "screen",     "overlay",    "darken",
    "lighten",     "color-dodge",  "color-burn", "hard-light", "soft-light",
    "difference",  "exclusion",    "hue",        "saturation", "color",
    "luminosity",  "linear-dodge", "linear-burn", "subtract",  "divide",
};

/* Extra spellings accepted by img_blend_from_name (already normalised). */
static const struct {
    const char *name;
    ImgBlend mode;
} blend_aliases[] = {
    {"add", IMG_BLEND_ADD},           {"plus", IMG_BLEND_ADD},
    {"dodge", IMG_BLEND_COLOR_DODGE}, {"burn", IMG_BLEND_COLOR_BURN},
    {"lineardodge", IMG_BLEND_ADD},   {"linearburn", IMG_BLEND_LINEAR_BURN},
    {"colordodge", IMG_BLEND_COLOR_DODGE}, {"colorburn", IMG_BLEND_COLOR_BURN},
    {"hardlight", IMG_BLEND_HARD_LIGHT},   {"softlight", IMG_BLEND_SOFT_LIGHT},
};

const char *img_blend_name(ImgBlend m)
{
    return (unsigned)m < IMG_BLEND_COUNT ? blend_names[m] : "?";
}

const char *img_blend_all_names(void)
{
    return "normal, multiply, screen, overlay, darken, lighten, color-dodge, color-burn, "
           "hard-light, soft-light, difference, exclusion, hue, saturation, color, luminosity, "
           "linear-dodge (add), linear-burn, subtract, divide";
}

/* Lower-case, '_' and ' ' to '-', "colour" to "color". 0 if too long. */
static int normalise_name(const char *s, char *out, size_t cap)
{
    size_t n = 0;
    for (; *s; s++) {
        char c = *s;
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c == '_' || c == ' ')
            c = '-';
        if (c == 'u' && n >= 4 && memcmp(out + n - 4, "colo", 4) == 0 && (s[1] | 0x20) == 'r')
            continue; /* colour -> color */
        if (n + 1 >= cap)
            return 0;
        out[n++] = c;
    }
    out[n] = '\0';
    return 1;
}

int img_blend_from_name(const char *name)
{
    char buf[32];
    if (!name || !normalise_name(name, buf, sizeof buf))
        return -1;
    for (int i = 0; i < IMG_BLEND_COUNT; i++)
        if (strcmp(buf, blend_names[i]) == 0)
            return i;
    for (size_t i = 0; i < sizeof blend_aliases / sizeof blend_aliases[0]; i++)
        if (strcmp(buf, blend_aliases[i].name) == 0)
            return (int)blend_aliases[i].mode;
    return -1;
}

/* {====== Separable modes: B(Cb, Cs) per channel ======} */

static double clamp01(double v)
{
    return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

static double multiply(double b, double s)
{
    return b * s;
}

static double screen(double b, double s)
{
    return b + s - b * s;
}

/* hard-light: Cs <= 0.5 ? Multiply(Cb, 2Cs) : Screen(Cb, 2Cs - 1) */
static double hard_light(double b, double s)
{
    return s <= 0.5 ? multiply(b, 2.0 * s) : screen(b, 2.0 * s - 1.0);
}

/* soft-light with D(Cb) = Cb <= 0.25 ? ((16Cb - 12)Cb + 4)Cb : sqrt(Cb) */
static double soft_light(double b, double s)
{
    if (s <= 0.5)
        return b - (1.0 - 2.0 * s) * b * (1.0 - b);
    double d = b <= 0.25 ? ((16.0 * b - 12.0) * b + 4.0) * b : sqrt(b);
    return b + (2.0 * s - 1.0) * (d - b);
}

/* color-dodge and color-burn in the editor's-draft form, which tests the
 * backdrop first: dodge(0, 1) = 0 and burn(1, 0) = 1 (docs/layers.md). */
static double color_dodge(double b, double s)
{
    if (b == 0.0)
        return 0.0;
    if (s == 1.0)
        return 1.0;
    double v = b / (1.0 - s);
    return v < 1.0 ? v : 1.0;
}

static double color_burn(double b, double s)
{
    if (b == 1.0)
        return 1.0;
    if (s == 0.0)
        return 0.0;
    double v = (1.0 - b) / s;
    return 1.0 - (v < 1.0 ? v : 1.0);
}

/* divide: Cb / Cs clamped; Cs = 0 gives 1 unless Cb = 0 too (then 0). */
static double divide(double b, double s)
{
    if (s == 0.0)
        return b == 0.0 ? 0.0 : 1.0;
    double v = b / s;
    return v < 1.0 ? v : 1.0;
}

static double separable(ImgBlend m, double b, double s)
{
    switch (m) {
    case IMG_BLEND_MULTIPLY: return multiply(b, s);
    case IMG_BLEND_SCREEN: return screen(b, s);
    case IMG_BLEND_OVERLAY: return hard_light(s, b);
    case IMG_BLEND_DARKEN: return b < s ? b : s;
    case IMG_BLEND_LIGHTEN: return b > s ? b : s;
    case IMG_BLEND_COLOR_DODGE: return color_dodge(b, s);
    case IMG_BLEND_COLOR_BURN: return color_burn(b, s);
    case IMG_BLEND_HARD_LIGHT: return hard_light(b, s);
    case IMG_BLEND_SOFT_LIGHT: return soft_light(b, s);
    case IMG_BLEND_DIFFERENCE: return fabs(b - s);
    case IMG_BLEND_EXCLUSION: return b + s - 2.0 * b * s;
    case IMG_BLEND_ADD: return b + s;
    case IMG_BLEND_LINEAR_BURN: return b + s - 1.0;
    case IMG_BLEND_SUBTRACT: return b - s;
    case IMG_BLEND_DIVIDE: return divide(b, s);
    default: return s;
    }
}

/* {====== Non-separable modes (W3C section 10.2) ======} */

static double lum(const double c[3])
{
    return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2];
}

static void clip_color(double c[3])
{
    double l = lum(c);
    double n = fmin(c[0], fmin(c[1], c[2]));
    double x = fmax(c[0], fmax(c[1], c[2]));
    if (n < 0.0)
        for (int k = 0; k < 3; k++)
            c[k] = l + ((c[k] - l) * l) / (l - n);
    if (x > 1.0)
        for (int k = 0; k < 3; k++)
            c[k] = l + ((c[k] - l) * (1.0 - l)) / (x - l);
}

static void set_lum(const double c[3], double l, double out[3])
{
    double d = l - lum(c);
    for (int k = 0; k < 3; k++)
        out[k] = c[k] + d;
    clip_color(out);
}

static double sat(const double c[3])
{
    return fmax(c[0], fmax(c[1], c[2])) - fmin(c[0], fmin(c[1], c[2]));
}

/* SetSat: the components sorted (stably) into min, mid, max. */
static void set_sat(const double c[3], double s, double out[3])
{
    int i[3] = {0, 1, 2};
    for (int a = 1; a < 3; a++)
        for (int b = a; b > 0 && c[i[b - 1]] > c[i[b]]; b--) {
            int t = i[b];
            i[b] = i[b - 1];
            i[b - 1] = t;
        }
    double cmin = c[i[0]], cmid = c[i[1]], cmax = c[i[2]];
    if (cmax > cmin) {
        out[i[1]] = ((cmid - cmin) * s) / (cmax - cmin);
        out[i[2]] = s;
    } else {
        out[i[1]] = out[i[2]] = 0.0;
    }
    out[i[0]] = 0.0;
}

static void non_separable(ImgBlend m, const double cb[3], const double cs[3], double out[3])
{
    double t[3];
    switch (m) {
    case IMG_BLEND_HUE:
        set_sat(cs, sat(cb), t);
        set_lum(t, lum(cb), out);
        break;
    case IMG_BLEND_SATURATION:
        set_sat(cb, sat(cs), t);
        set_lum(t, lum(cb), out);
        break;
    case IMG_BLEND_COLOR:
        set_lum(cs, lum(cb), out);
        break;
    default: /* luminosity */
        set_lum(cb, lum(cs), out);
        break;
    }
}

void img_blend_color(ImgBlend m, const double cb[3], const double cs[3], double out[3])
{
    if (m >= IMG_BLEND_HUE && m <= IMG_BLEND_LUMINOSITY)
        non_separable(m, cb, cs, out);
    else
        for (int k = 0; k < 3; k++)
            out[k] = separable(m, cb[k], cs[k]);
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(out[k]);
}

/* {====== Pixels and rows ======} */

/* Nearest byte of v in [0,1] (clamped), halves up. */
static uint8_t to_byte(double v)
{
    v = clamp01(v);
    return (uint8_t)(v * 255.0 + 0.5);
}

/* Nearest byte of v in [0,255] (clamped), halves up. */
static uint8_t to_byte255(double v)
{
    v = v < 0.0 ? 0.0 : v > 255.0 ? 255.0 : v;
    return (uint8_t)(v + 0.5);
}

/* Normal mode: B = Cs makes Cs' = Cs, so Co = (as Cs + (1-as) ab Cb) / ao;
 * worked on the 0..255 scale. */
static void normal_pixel(uint8_t d[4], const uint8_t s[4], double as)
{
    double ab = d[3] / 255.0, ao = as + ab * (1.0 - as);
    double kb = (1.0 - as) * ab, inv = 1.0 / ao;
    for (int k = 0; k < 3; k++)
        d[k] = to_byte255((as * s[k] + kb * d[k]) * inv);
    d[3] = to_byte(ao);
}

void img_blend_pixel(ImgBlend m, uint8_t d[4], const uint8_t s[4], double t)
{
    double as = s[3] / 255.0 * t;
    if (!(as > 0.0))
        return;
    if (m == IMG_BLEND_NORMAL) {
        if (as >= 1.0)
            memcpy(d, s, 4);
        else
            normal_pixel(d, s, as);
        return;
    }
    double ab = d[3] / 255.0, cb[3], cs[3], bl[3];
    for (int k = 0; k < 3; k++) {
        cb[k] = d[k] / 255.0;
        cs[k] = s[k] / 255.0;
    }
    img_blend_color(m, cb, cs, bl);
    double ao = as + ab * (1.0 - as), inv = 255.0 / ao;
    for (int k = 0; k < 3; k++) {
        double csp = (1.0 - ab) * cs[k] + ab * bl[k]; /* source mixed with B */
        double co = as * csp + (1.0 - as) * ab * cb[k]; /* premultiplied result */
        d[k] = to_byte255(co * inv);
    }
    d[3] = to_byte(ao);
}

/* Mix one pixel: d towards B(d, s) by t. */
static void mix_pixel(ImgBlend m, uint8_t d[4], const uint8_t s[4], double t)
{
    if (!(t > 0.0))
        return;
    if (m == IMG_BLEND_NORMAL && t >= 1.0) {
        memcpy(d, s, 4);
        return;
    }
    double cb[3], cs[3], bl[3];
    for (int k = 0; k < 3; k++) {
        cb[k] = d[k] / 255.0;
        cs[k] = s[k] / 255.0;
    }
    if (m == IMG_BLEND_NORMAL)
        memcpy(bl, cs, sizeof bl);
    else
        img_blend_color(m, cb, cs, bl);
    for (int k = 0; k < 3; k++)
        d[k] = to_byte(cb[k] + t * (bl[k] - cb[k]));
    double ab = d[3] / 255.0, as = s[3] / 255.0;
    d[3] = to_byte(ab + t * (as - ab));
}

void img_blend_row(uint8_t *dst, const uint8_t *src, int w, ImgBlend m, double opacity,
                   const uint8_t *mask, int mstep)
{
    for (int x = 0; x < w; x++, dst += 4, src += 4) {
        double t = mask ? opacity * (mask[(size_t)x * (size_t)mstep] / 255.0) : opacity;
        img_blend_pixel(m, dst, src, t);
    }
}

void img_blend_mix_row(uint8_t *dst, const uint8_t *src, int w, ImgBlend m, double opacity,
                       const uint8_t *mask, int mstep)
{
    for (int x = 0; x < w; x++, dst += 4, src += 4) {
        double t = mask ? opacity * (mask[(size_t)x * (size_t)mstep] / 255.0) : opacity;
        mix_pixel(m, dst, src, t);
    }
}

/* {====== Whole images ======} */

/* Shared argument checks of the whole-image functions. */
static int check_args(RsCtx *ctx, const char *what, const RsImage *a, const RsImage *b,
                      const RsImage *mask, ImgBlend m, double opacity)
{
    if (a->w != b->w || a->h != b->h)
        return rs_fail(ctx, "%s: images differ in size (%dx%d and %dx%d)", what, a->w, a->h,
                       b->w, b->h);
    if (mask && (mask->w != a->w || mask->h != a->h))
        return rs_fail(ctx, "%s: mask is %dx%d, image is %dx%d", what, mask->w, mask->h, a->w,
                       a->h);
    if ((unsigned)m >= IMG_BLEND_COUNT)
        return rs_fail(ctx, "%s: unknown blend mode %d", what, (int)m);
    if (!(opacity >= 0.0 && opacity <= 1.0))
        return rs_fail(ctx, "%s: opacity must be between 0 and 1, got %g", what, opacity);
    return RS_OK;
}

int img_blend_image(RsCtx *ctx, RsImage *dst, const RsImage *src, ImgBlend m, double opacity,
                    const RsImage *mask)
{
    if (check_args(ctx, "blend", dst, src, mask, m, opacity) != RS_OK)
        return RS_ERR;
    for (int y = 0; y < dst->h; y++) {
        img_blend_row(rs_px(dst, 0, y), rs_px(src, 0, y), dst->w, m, opacity,
                      mask ? rs_px(mask, 0, y) : NULL, 4);
        if (rs_tick(ctx, (uint64_t)dst->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

enum { FADE_CHUNK = 256 };

/* Fade n pixels: faded = before mixed towards B(before, img) by opacity;
 * then img goes towards faded by the selection (outside it img stays). */
static void fade_chunk(uint8_t *img, const uint8_t *before, int n, ImgBlend m, double opacity,
                       const uint8_t *sel)
{
    uint8_t filtered[4 * FADE_CHUNK], faded[4 * FADE_CHUNK];
    memcpy(filtered, img, (size_t)n * 4);
    memcpy(faded, before, (size_t)n * 4);
    img_blend_mix_row(faded, filtered, n, m, opacity, NULL, 4);
    if (!sel) {
        memcpy(img, faded, (size_t)n * 4);
        return;
    }
    img_blend_mix_row(img, faded, n, IMG_BLEND_NORMAL, 1.0, sel, 4);
}

int img_fade(RsCtx *ctx, RsImage *img, const RsImage *before, double opacity, ImgBlend m,
             const RsImage *sel)
{
    if (check_args(ctx, "fade", img, before, sel, m, opacity) != RS_OK)
        return RS_ERR;
    for (int y = 0; y < img->h; y++) {
        for (int x0 = 0; x0 < img->w; x0 += FADE_CHUNK)
            fade_chunk(rs_px(img, x0, y), rs_px(before, x0, y),
                       img->w - x0 < FADE_CHUNK ? img->w - x0 : FADE_CHUNK, m, opacity,
                       sel ? rs_px(sel, x0, y) : NULL);
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}
