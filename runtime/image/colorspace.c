/* colorspace: sRGB, linear, XYZ, CIELAB, HSV, HSL and CMYK formulas, document
 * modes (gray, bitmap, indexed, duotone, ...) and channel split/merge.
 * References: IEC 61966-2-1:1999 (sRGB), CIE 15:2004 (CIELAB), A. R. Smith,
 * "Color gamut transform pairs", SIGGRAPH 1978 (HSV), Joblove & Greenberg 1978
 * (HSL), Bayer 1973 (ordered dither), Floyd & Steinberg 1976. */
#include "colorspace.h"

#include "codec/quantize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* {====== sRGB, XYZ, CIELAB ======} */

double cs_srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

double cs_linear_to_srgb(double l)
{
    if (l <= 0.0031308)
        return 12.92 * l;
    return 1.055 * pow(l, 1.0 / 2.4) - 0.055;
}

/* Linear sRGB -> XYZ (D65); rows give X, Y, Z. */
static const double rgb2xyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                     {0.2126729, 0.7151522, 0.0721750},
                                     {0.0193339, 0.1191920, 0.9503041}};
/* XYZ -> linear sRGB, the inverse of rgb2xyz to 7 digits. */
static const double xyz2rgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                     {-0.9692660, 1.8760108, 0.0415560},
                                     {0.0556434, -0.2040259, 1.0572252}};
/* D65 reference white, Y = 1. */
static const double d65[3] = {0.95047, 1.0, 1.08883};

static void mat3(const double m[3][3], const double v[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}

void cs_rgb_to_xyz(const double rgb[3], double xyz[3])
{
    double lin[3];
    for (int k = 0; k < 3; k++)
        lin[k] = cs_srgb_to_linear(rgb[k]);
    mat3(rgb2xyz, lin, xyz);
}

void cs_xyz_to_rgb(const double xyz[3], double rgb[3])
{
    double lin[3];
    mat3(xyz2rgb, xyz, lin);
    for (int k = 0; k < 3; k++)
        rgb[k] = lin[k] < 0.0 ? -cs_linear_to_srgb(-lin[k]) : cs_linear_to_srgb(lin[k]);
}

/* CIE f(t) = t^(1/3) above (6/29)^3, else t / (3 (6/29)^2) + 4/29; and f^-1. */
static double lab_f(double t)
{
    const double d = 6.0 / 29.0;
    return t > d * d * d ? cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

static double lab_finv(double t)
{
    const double d = 6.0 / 29.0;
    return t > d ? t * t * t : 3.0 * d * d * (t - 4.0 / 29.0);
}

static void xyz_to_lab(const double xyz[3], double lab[3])
{
    double fx = lab_f(xyz[0] / d65[0]), fy = lab_f(xyz[1] / d65[1]);
    double fz = lab_f(xyz[2] / d65[2]);
    lab[0] = 116.0 * fy - 16.0;
    lab[1] = 500.0 * (fx - fy);
    lab[2] = 200.0 * (fy - fz);
}

void cs_rgb_to_lab(const double rgb[3], double lab[3])
{
    double xyz[3];
    cs_rgb_to_xyz(rgb, xyz);
    xyz_to_lab(xyz, lab);
}

void cs_lab_to_rgb(const double lab[3], double rgb[3])
{
    double fy = (lab[0] + 16.0) / 116.0;
    double fx = fy + lab[1] / 500.0, fz = fy - lab[2] / 200.0;
    double xyz[3] = {d65[0] * lab_finv(fx), d65[1] * lab_finv(fy), d65[2] * lab_finv(fz)};
    cs_xyz_to_rgb(xyz, rgb);
}

/* {====== HSV, HSL, CMYK, gray ======} */

/* Hue in degrees [0,360) of the hexcone, given max, min = max - c > 0. */
static double hue_of(const double rgb[3], double max, double c)
{
    double h;
    if (max == rgb[0])
        h = fmod((rgb[1] - rgb[2]) / c, 6.0);
    else if (max == rgb[1])
        h = (rgb[2] - rgb[0]) / c + 2.0;
    else
        h = (rgb[0] - rgb[1]) / c + 4.0;
    h *= 60.0;
    if (h < 0.0)
        h += 360.0;
    return h >= 360.0 ? 0.0 : h;
}

void cs_rgb_to_hsv(const double rgb[3], double hsv[3])
{
    double max = fmax(rgb[0], fmax(rgb[1], rgb[2]));
    double min = fmin(rgb[0], fmin(rgb[1], rgb[2]));
    double c = max - min;
    hsv[0] = c > 0.0 ? hue_of(rgb, max, c) : 0.0;
    hsv[1] = max > 0.0 ? c / max : 0.0;
    hsv[2] = max;
}

/* The hexcone's RGB from chroma c, hue h (degrees) and offset m. */
static void hexcone(double h, double c, double m, double rgb[3])
{
    double hp = fmod(h, 360.0);
    if (hp < 0.0)
        hp += 360.0;
    hp /= 60.0;
    double x = c * (1.0 - fabs(fmod(hp, 2.0) - 1.0));
    int sector = (int)hp; /* 0..5 */
    static const int pick[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1},
                                   {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
    double v[3] = {c, x, 0.0}; /* pick[s][k]: which of c, x, 0 channel k gets */
    if (sector > 5)
        sector = 5;
    for (int k = 0; k < 3; k++)
        rgb[k] = v[pick[sector][k]] + m;
}

void cs_hsv_to_rgb(const double hsv[3], double rgb[3])
{
    double c = hsv[2] * hsv[1];
    hexcone(hsv[0], c, hsv[2] - c, rgb);
}

void cs_rgb_to_hsl(const double rgb[3], double hsl[3])
{
    double max = fmax(rgb[0], fmax(rgb[1], rgb[2]));
    double min = fmin(rgb[0], fmin(rgb[1], rgb[2]));
    double c = max - min, l = (max + min) / 2.0;
    double den = 1.0 - fabs(2.0 * l - 1.0);
    hsl[0] = c > 0.0 ? hue_of(rgb, max, c) : 0.0;
    hsl[1] = c > 0.0 && den > 0.0 ? c / den : 0.0;
    hsl[2] = l;
}

void cs_hsl_to_rgb(const double hsl[3], double rgb[3])
{
    double c = (1.0 - fabs(2.0 * hsl[2] - 1.0)) * hsl[1];
    hexcone(hsl[0], c, hsl[2] - c / 2.0, rgb);
}

void cs_rgb_to_cmyk(const double rgb[3], double gcr, double cmyk[4])
{
    /* gray component = min(1-R, 1-G, 1-B); K takes gcr of it */
    double gray = fmin(1.0 - rgb[0], fmin(1.0 - rgb[1], 1.0 - rgb[2]));
    double k = gcr * gray;
    cmyk[3] = k;
    for (int i = 0; i < 3; i++)
        cmyk[i] = k < 1.0 ? (1.0 - rgb[i] - k) / (1.0 - k) : 0.0;
}

void cs_cmyk_to_rgb(const double cmyk[4], double rgb[3])
{
    for (int i = 0; i < 3; i++)
        rgb[i] = (1.0 - cmyk[i]) * (1.0 - cmyk[3]);
}

double cs_gray(CsGray f, const double rgb[3])
{
    switch (f) {
    case CS_GRAY_REC709: return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    case CS_GRAY_LINEAR: {
        double y = 0.2126729 * cs_srgb_to_linear(rgb[0]) + 0.7151522 * cs_srgb_to_linear(rgb[1]) +
                   0.0721750 * cs_srgb_to_linear(rgb[2]);
        return cs_linear_to_srgb(y);
    }
    default: return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2];
    }
}

/* {====== Mode names and checks ======} */

static const char *const mode_names[CS_MODE_COUNT] = {
    "rgb", "gray", "indexed", "bitmap", "cmyk", "lab", "hsb", "duotone",
};

/* strcmp ignoring ASCII case. */
static int name_eq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        int ca = (*a >= 'A' && *a <= 'Z') ? *a - 'A' + 'a' : *a;
        if (ca != *b)
            return 0;
    }
    return *a == *b;
}

const char *cs_mode_name(CsModeKind k)
{
    return (unsigned)k < CS_MODE_COUNT ? mode_names[k] : "?";
}

int cs_mode_from_name(const char *name)
{
    if (!name)
        return -1;
    for (int i = 0; i < CS_MODE_COUNT; i++)
        if (name_eq(name, mode_names[i]))
            return i;
    if (name_eq(name, "grey") || name_eq(name, "grayscale") || name_eq(name, "greyscale"))
        return CS_MODE_GRAY;
    if (name_eq(name, "hsv"))
        return CS_MODE_HSB;
    return -1;
}

int cs_bitmap_from_name(const char *name)
{
    static const struct {
        const char *name;
        CsBitmap m;
    } t[] = {{"threshold", CS_BITMAP_THRESHOLD}, {"ordered", CS_BITMAP_BAYER},
             {"bayer", CS_BITMAP_BAYER},         {"floyd-steinberg", CS_BITMAP_FLOYD},
             {"floyd", CS_BITMAP_FLOYD},         {"fs", CS_BITMAP_FLOYD},
             {"diffusion", CS_BITMAP_FLOYD},     {"halftone", CS_BITMAP_HALFTONE}};
    if (!name)
        return -1;
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        if (name_eq(name, t[i].name))
            return (int)t[i].m;
    return -1;
}

void cs_mode_defaults(CsMode *m, CsModeKind kind)
{
    memset(m, 0, sizeof *m);
    m->kind = kind;
    m->gray = CS_GRAY_REC601;
    m->colors = 256;
    m->bitmap = CS_BITMAP_THRESHOLD;
    m->threshold = 128;
    m->cell = 8.0;
    m->angle = 45.0;
    m->gcr = 1.0;
    m->quantize = cs_quantize_qz;
    static const uint8_t ink2[3] = {255, 128, 0};
    memcpy(m->ink[1], ink2, 3);
}

static int check_bitmap(RsCtx *ctx, const CsMode *m)
{
    if ((unsigned)m->bitmap > CS_BITMAP_HALFTONE)
        return rs_fail(ctx, "mode bitmap: unknown method %d", (int)m->bitmap);
    if (m->threshold < 0 || m->threshold > 256)
        return rs_fail(ctx, "mode bitmap: threshold must be 0..256, got %d", m->threshold);
    if (!(m->cell >= 2.0 && m->cell <= 256.0))
        return rs_fail(ctx, "mode bitmap: halftone cell must be 2..256 pixels, got %g", m->cell);
    if (!isfinite(m->angle))
        return rs_fail(ctx, "mode bitmap: halftone angle must be a finite number");
    return RS_OK;
}

int cs_mode_check(RsCtx *ctx, const CsMode *m)
{
    if ((unsigned)m->kind >= CS_MODE_COUNT)
        return rs_fail(ctx, "mode: unknown mode %d", (int)m->kind);
    if ((unsigned)m->gray > CS_GRAY_LINEAR)
        return rs_fail(ctx, "mode %s: unknown gray formula %d", cs_mode_name(m->kind),
                       (int)m->gray);
    switch (m->kind) {
    case CS_MODE_INDEXED:
        if (m->colors < 2 || m->colors > 256)
            return rs_fail(ctx, "mode indexed: colors must be 2..256, got %d", m->colors);
        return RS_OK;
    case CS_MODE_BITMAP: return check_bitmap(ctx, m);
    case CS_MODE_CMYK:
        if (!(m->gcr >= 0.0 && m->gcr <= 1.0))
            return rs_fail(ctx, "mode cmyk: black generation must be 0..1, got %g", m->gcr);
        return RS_OK;
    default: return RS_OK;
    }
}

/* {====== Mode conversions ======} */

/* Nearest byte of 255 v, v clamped to [0,1]. */
static uint8_t to_byte(double v)
{
    v = v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
    return (uint8_t)(v * 255.0 + 0.5);
}

static void px_rgb(const uint8_t *p, double rgb[3])
{
    for (int k = 0; k < 3; k++)
        rgb[k] = p[k] / 255.0;
}

/* Gray byte of every pixel by formula f, written to R, G and B. */
static int to_gray(RsCtx *ctx, RsImage *img, CsGray f)
{
    for (int y = 0; y < img->h; y++) {
        uint8_t *p = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++, p += 4) {
            double rgb[3];
            px_rgb(p, rgb);
            p[0] = p[1] = p[2] = to_byte(cs_gray(f, rgb));
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* Bayer's ordered-dither index 0..63 at (x, y): M(2n) = 4 M(n) + M2 with
 * M2 = [0 2; 3 1], the low bits of x, y choosing the most significant part. */
static int bayer8(int x, int y)
{
    static const int m2[2][2] = {{0, 2}, {3, 1}}; /* [y][x] */
    int v = 0;
    for (int i = 0; i < 3; i++)
        v = v * 4 + m2[(y >> i) & 1][(x >> i) & 1];
    return v;
}

/* Halftone dot screen. A pixel centre is rotated by the screen angle into
 * cell coordinates (u, v); the cosine spot function s = (cos 2pi u + cos 2pi
 * v) / 2 orders the points of a cell from the dot's centre outwards. As a
 * PostScript threshold array does, the dot for darkness d covers the
 * fraction d of the cell that ranks highest: thr[g] is the spot value at rank
 * round(d * N) among N = 64x64 samples of one cell, and a pixel is black iff
 * s > thr[g]. */
enum { HT_SAMPLES = 64 };

static double spot(double u, double v)
{
    const double two_pi = 6.283185307179586;
    return (cos(two_pi * u) + cos(two_pi * v)) / 2.0;
}

static int cmp_desc(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? 1 : x > y ? -1 : 0;
}

/* thr[g] for every gray g (see above). */
static int halftone_thresholds(RsCtx *ctx, double thr[256])
{
    const int n = HT_SAMPLES * HT_SAMPLES;
    double *s = rs_malloc(ctx, sizeof *s * (size_t)n);
    if (!s)
        return RS_ERR;
    for (int j = 0; j < HT_SAMPLES; j++)
        for (int i = 0; i < HT_SAMPLES; i++)
            s[j * HT_SAMPLES + i] = spot((i + 0.5) / HT_SAMPLES, (j + 0.5) / HT_SAMPLES);
    qsort(s, (size_t)n, sizeof *s, cmp_desc);
    for (int g = 0; g < 256; g++) {
        int black = (int)((255 - g) * (double)n / 255.0 + 0.5); /* samples to cover */
        thr[g] = black == 0 ? 2.0 : black >= n ? -2.0 : (s[black - 1] + s[black]) / 2.0;
    }
    rs_free(ctx, s);
    return RS_OK;
}

static int halftone_black(int x, int y, int g, double cell, double ca, double sa,
                          const double thr[256])
{
    double px = x + 0.5, py = y + 0.5;
    double u = (px * ca + py * sa) / cell, v = (-px * sa + py * ca) / cell;
    return spot(u, v) > thr[g];
}

/* Threshold, Bayer or halftone on an image already converted to gray. */
static int bitmap_pointwise(RsCtx *ctx, RsImage *img, const CsMode *m)
{
    double rad = m->angle * (3.141592653589793 / 180.0);
    double ca = cos(rad), sa = sin(rad), thr[256];
    if (m->bitmap == CS_BITMAP_HALFTONE && halftone_thresholds(ctx, thr) != RS_OK)
        return RS_ERR;
    for (int y = 0; y < img->h; y++) {
        uint8_t *p = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++, p += 4) {
            int g = p[0], white;
            if (m->bitmap == CS_BITMAP_THRESHOLD)
                white = g >= m->threshold;
            else if (m->bitmap == CS_BITMAP_BAYER)
                white = 128 * g > (2 * bayer8(x, y) + 1) * 255; /* g/255 > (M+.5)/64 */
            else
                white = !halftone_black(x, y, g, m->cell, ca, sa, thr);
            p[0] = p[1] = p[2] = white ? 255 : 0;
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* Floyd-Steinberg on a gray image, serpentine. Errors are kept in 1/16
 * pixel units: 7/16 ahead, 3/16 behind below, 5/16 below (each rounded
 * toward zero) and the exact rest ahead below, so no error is lost. */
static int bitmap_floyd(RsCtx *ctx, RsImage *img)
{
    size_t n = (size_t)img->w + 2;
    int *buf = rs_calloc(ctx, 2 * n, sizeof *buf);
    if (!buf)
        return RS_ERR;
    int *cur = buf + 1, *nxt = buf + n + 1;
    for (int y = 0; y < img->h; y++) {
        int dir = (y & 1) ? -1 : 1, x = dir > 0 ? 0 : img->w - 1;
        for (int i = 0; i < img->w; i++, x += dir) {
            uint8_t *p = rs_px(img, x, y);
            int v16 = p[0] * 16 + cur[x];
            int out = v16 >= 128 * 16 ? 255 : 0;
            int e = v16 - out * 16, e7 = 7 * e / 16, e3 = 3 * e / 16, e5 = 5 * e / 16;
            cur[x + dir] += e7;
            nxt[x - dir] += e3;
            nxt[x] += e5;
            nxt[x + dir] += e - e7 - e3 - e5;
            p[0] = p[1] = p[2] = (uint8_t)out;
        }
        int *t = cur;
        cur = nxt;
        nxt = t;
        memset(nxt - 1, 0, n * sizeof *nxt);
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK) {
            rs_free(ctx, buf);
            return RS_STOP;
        }
    }
    rs_free(ctx, buf);
    return RS_OK;
}

/* Duotone: gray g on white paper printed with two inks of coverage 1 - g
 * each; an ink of colour I lets through 1 - cover (1 - I) of each channel. */
static int duotone(RsCtx *ctx, RsImage *img, const CsMode *m)
{
    for (int y = 0; y < img->h; y++) {
        uint8_t *p = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++, p += 4) {
            double rgb[3];
            px_rgb(p, rgb);
            double cover = 1.0 - cs_gray(m->gray, rgb);
            for (int k = 0; k < 3; k++) {
                double t1 = 1.0 - cover * (1.0 - m->ink[0][k] / 255.0);
                double t2 = 1.0 - cover * (1.0 - m->ink[1][k] / 255.0);
                p[k] = to_byte(t1 * t2);
            }
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

int cs_quantize_qz(void *ud, RsCtx *ctx, RsImage *img, int colors, bool dither)
{
    (void)ud;
    RsIndexed *ix = qz_quantize(ctx, img, colors, dither ? QZ_DITHER_FS : QZ_DITHER_NONE);
    if (!ix)
        return ctx->stopped ? RS_STOP : RS_ERR;
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++)
            memcpy(rs_px(img, x, y), ix->pal[ix->px[(size_t)y * (size_t)img->w + (size_t)x]], 4);
    rs_indexed_free(ctx, ix);
    return RS_OK;
}

int cs_apply_mode(RsCtx *ctx, RsImage *img, const CsMode *m)
{
    if (cs_mode_check(ctx, m) != RS_OK)
        return RS_ERR;
    switch (m->kind) {
    case CS_MODE_GRAY: return to_gray(ctx, img, m->gray);
    case CS_MODE_BITMAP: {
        int rc = to_gray(ctx, img, m->gray);
        if (rc != RS_OK)
            return rc;
        return m->bitmap == CS_BITMAP_FLOYD ? bitmap_floyd(ctx, img)
                                            : bitmap_pointwise(ctx, img, m);
    }
    case CS_MODE_INDEXED:
        if (!m->quantize)
            return rs_fail(ctx, "mode indexed: no quantizer is available");
        return m->quantize(m->quantize_ud, ctx, img, m->colors, m->dither);
    case CS_MODE_DUOTONE: return duotone(ctx, img, m);
    default:
        /* rgb, cmyk, lab, hsb: every sRGB colour is exactly representable in
         * these (naive) spaces, so the pixels stay as they are */
        return RS_OK;
    }
}

/* {====== Channels ======} */

CsSpace cs_mode_space(CsModeKind k)
{
    switch (k) {
    case CS_MODE_GRAY:
    case CS_MODE_BITMAP: return CS_SPACE_GRAY;
    case CS_MODE_CMYK: return CS_SPACE_CMYK;
    case CS_MODE_LAB: return CS_SPACE_LAB;
    case CS_MODE_HSB: return CS_SPACE_HSB;
    default: return CS_SPACE_RGB;
    }
}

int cs_space_channels(CsSpace sp)
{
    switch (sp) {
    case CS_SPACE_GRAY: return 1;
    case CS_SPACE_CMYK: return 4;
    default: return 3;
    }
}

const char *cs_channel_name(CsSpace sp, int i)
{
    static const char *const names[CS_SPACE_COUNT][4] = {
        {"R", "G", "B", NULL}, {"gray", NULL, NULL, NULL}, {"C", "M", "Y", "K"},
        {"L*", "a*", "b*", NULL}, {"H", "S", "B", NULL},    {"H", "S", "L", NULL}};
    if ((unsigned)sp >= CS_SPACE_COUNT || i < 0 || i > cs_space_channels(sp))
        return "?";
    return i == cs_space_channels(sp) ? "A" : names[sp][i];
}

/* Nearest integer byte of v clamped to 0..255. */
static uint8_t clamp_byte(double v)
{
    v = v < 0.0 ? 0.0 : v > 255.0 ? 255.0 : v;
    return (uint8_t)(v + 0.5);
}

/* The 8-bit channel values of one pixel in space sp (header comment). */
static void encode_px(CsSpace sp, const uint8_t *p, double gcr, uint8_t out[4])
{
    double rgb[3], v[4];
    px_rgb(p, rgb);
    switch (sp) {
    case CS_SPACE_GRAY: out[0] = to_byte(cs_gray(CS_GRAY_REC601, rgb)); return;
    case CS_SPACE_CMYK:
        cs_rgb_to_cmyk(rgb, gcr, v);
        for (int k = 0; k < 4; k++)
            out[k] = (uint8_t)(255 - to_byte(v[k]));
        return;
    case CS_SPACE_LAB:
        cs_rgb_to_lab(rgb, v);
        out[0] = clamp_byte(v[0] * 255.0 / 100.0);
        out[1] = clamp_byte(v[1] + 128.0);
        out[2] = clamp_byte(v[2] + 128.0);
        return;
    case CS_SPACE_HSB:
    case CS_SPACE_HSL:
        (sp == CS_SPACE_HSB ? cs_rgb_to_hsv : cs_rgb_to_hsl)(rgb, v);
        out[0] = clamp_byte(v[0] * 255.0 / 360.0);
        out[1] = to_byte(v[1]);
        out[2] = to_byte(v[2]);
        return;
    default: memcpy(out, p, 3); return;
    }
}

/* The RGB of one pixel from its 8-bit channel values in space sp. */
static void decode_px(CsSpace sp, const uint8_t in[4], uint8_t *p)
{
    double rgb[3], v[4];
    switch (sp) {
    case CS_SPACE_GRAY: p[0] = p[1] = p[2] = in[0]; return;
    case CS_SPACE_CMYK:
        for (int k = 0; k < 4; k++)
            v[k] = (255 - in[k]) / 255.0;
        cs_cmyk_to_rgb(v, rgb);
        break;
    case CS_SPACE_LAB:
        v[0] = in[0] * 100.0 / 255.0;
        v[1] = in[1] - 128.0;
        v[2] = in[2] - 128.0;
        cs_lab_to_rgb(v, rgb);
        break;
    case CS_SPACE_HSB:
    case CS_SPACE_HSL:
        v[0] = in[0] * 360.0 / 255.0;
        v[1] = in[1] / 255.0;
        v[2] = in[2] / 255.0;
        (sp == CS_SPACE_HSB ? cs_hsv_to_rgb : cs_hsl_to_rgb)(v, rgb);
        break;
    default: memcpy(p, in, 3); return;
    }
    for (int k = 0; k < 3; k++)
        p[k] = to_byte(rgb[k]);
}

static void free_all(RsCtx *ctx, RsImage **im, int n)
{
    for (int i = 0; i < n; i++)
        rs_image_free(ctx, im[i]);
}

int cs_split(RsCtx *ctx, const RsImage *img, CsSpace sp, double gcr, bool with_alpha,
             RsImage **out, int *n)
{
    if ((unsigned)sp >= CS_SPACE_COUNT)
        return rs_fail(ctx, "channels: unknown colour space %d", (int)sp);
    if (sp == CS_SPACE_CMYK && !(gcr >= 0.0 && gcr <= 1.0))
        return rs_fail(ctx, "channels: black generation must be 0..1, got %g", gcr);
    int nc = cs_space_channels(sp), total = nc + (with_alpha ? 1 : 0);
    RsImage *im[5] = {NULL};
    static const uint8_t opaque[4] = {0, 0, 0, 255};
    for (int i = 0; i < total; i++)
        if (!(im[i] = rs_image_new(ctx, img->w, img->h, opaque))) {
            free_all(ctx, im, i);
            return RS_ERR;
        }
    for (int y = 0; y < img->h; y++) {
        for (int x = 0; x < img->w; x++) {
            const uint8_t *p = rs_px(img, x, y);
            uint8_t v[5];
            encode_px(sp, p, gcr, v);
            v[nc] = p[3];
            for (int i = 0; i < total; i++) {
                uint8_t *q = rs_px(im[i], x, y);
                q[0] = q[1] = q[2] = v[i];
            }
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK) {
            free_all(ctx, im, total);
            return RS_STOP;
        }
    }
    memcpy(out, im, sizeof(RsImage *) * (size_t)total);
    *n = total;
    return RS_OK;
}

static int check_merge(RsCtx *ctx, CsSpace sp, RsImage *const *ch, int n)
{
    static const char *const space_names[CS_SPACE_COUNT] = {"rgb", "gray", "cmyk",
                                                            "lab", "hsb", "hsl"};
    if ((unsigned)sp >= CS_SPACE_COUNT)
        return rs_fail(ctx, "merge: unknown colour space %d", (int)sp);
    int nc = cs_space_channels(sp);
    if (n != nc && n != nc + 1)
        return rs_fail(ctx, "merge: %s takes %d or %d channel images, got %d",
                       space_names[sp], nc, nc + 1, n);
    for (int i = 1; i < n; i++)
        if (ch[i]->w != ch[0]->w || ch[i]->h != ch[0]->h)
            return rs_fail(ctx, "merge: channel %d is %dx%d, channel 1 is %dx%d", i + 1,
                           ch[i]->w, ch[i]->h, ch[0]->w, ch[0]->h);
    return RS_OK;
}

RsImage *cs_merge(RsCtx *ctx, CsSpace sp, RsImage *const *ch, int n)
{
    if (check_merge(ctx, sp, ch, n) != RS_OK)
        return NULL;
    int nc = cs_space_channels(sp);
    RsImage *out = rs_image_new(ctx, ch[0]->w, ch[0]->h, NULL);
    if (!out)
        return NULL;
    for (int y = 0; y < out->h; y++) {
        for (int x = 0; x < out->w; x++) {
            uint8_t v[5], *p = rs_px(out, x, y);
            for (int i = 0; i < n; i++)
                v[i] = rs_px(ch[i], x, y)[0];
            decode_px(sp, v, p);
            p[3] = n > nc ? v[nc] : 255;
        }
        if (rs_tick(ctx, (uint64_t)out->w) != RS_OK) {
            rs_image_free(ctx, out);
            return NULL;
        }
    }
    return out;
}
