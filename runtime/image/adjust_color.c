/* adjust_color: colour adjustments (hue/saturation, vibrance, channel mixer,
 * photo filter, black & white, threshold), colour to gray, and gray to
 * colour (sepia, gradient map, duotone, false colour, tint, colorize).
 * Formulas are in adjust.h. */
#include "adjust.h"

#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* {====== Gray values ======} */

static const char *const gray_names[ADJ_GRAY_COUNT] = {
    "rec601", "rec709", "linear", "average", "lightness", "desaturate", "max", "red", "green", "blue",
};

const char *adj_gray_name(AdjGray method)
{
    return (int)method >= 0 && method < ADJ_GRAY_COUNT ? gray_names[method] : "?";
}

int adj_gray_parse(const char *name)
{
    for (int i = 0; i < ADJ_GRAY_COUNT; i++)
        if (strcmp(name, gray_names[i]) == 0)
            return i;
    return -1;
}

/* Linear-light luminance Y (sRGB primaries, imaging.md 1.4/1.6). */
static double gray_linear_y(const uint8_t rgb[3])
{
    return 0.2126729 * fltp_srgb_to_linear(rgb[0] / 255.0) +
           0.7151522 * fltp_srgb_to_linear(rgb[1] / 255.0) +
           0.0721750 * fltp_srgb_to_linear(rgb[2] / 255.0);
}

/* CIE L* (D65, Yn = 1) of a linear Y. */
static double cie_lstar(double y)
{
    const double e = 216.0 / 24389.0; /* (6/29)^3 */
    double f = y > e ? cbrt(y) : y / (3 * (6.0 / 29) * (6.0 / 29)) + 4.0 / 29;
    return 116 * f - 16;
}

static int imax3(int a, int b, int c)
{
    int m = a > b ? a : b;
    return m > c ? m : c;
}

static int imin3(int a, int b, int c)
{
    int m = a < b ? a : b;
    return m < c ? m : c;
}

uint8_t adj_gray_value(AdjGray method, const uint8_t rgb[3])
{
    unsigned r = rgb[0], g = rgb[1], b = rgb[2];
    switch (method) {
    case ADJ_GRAY_REC601: return (uint8_t)((19595 * r + 38470 * g + 7471 * b + 32768) >> 16);
    case ADJ_GRAY_REC709: return (uint8_t)((13933 * r + 46871 * g + 4732 * b + 32768) >> 16);
    case ADJ_GRAY_LINEAR: return fltp_u8(255 * fltp_linear_to_srgb(gray_linear_y(rgb)));
    case ADJ_GRAY_AVERAGE: return (uint8_t)((r + g + b + 1) / 3);
    case ADJ_GRAY_LIGHTNESS: return fltp_u8(cie_lstar(gray_linear_y(rgb)) * 2.55);
    case ADJ_GRAY_DESATURATE:
        return (uint8_t)((imax3((int)r, (int)g, (int)b) + imin3((int)r, (int)g, (int)b) + 1) / 2);
    case ADJ_GRAY_MAX: return (uint8_t)imax3((int)r, (int)g, (int)b);
    case ADJ_GRAY_RED: return (uint8_t)r;
    case ADJ_GRAY_GREEN: return (uint8_t)g;
    default: return (uint8_t)b;
    }
}

static void gray_row(const void *p, uint8_t *row, int n, int y)
{
    AdjGray m = *(const AdjGray *)p;
    (void)y;
    if (m == ADJ_GRAY_REC709) { /* the common case, inlined */
        for (int x = 0; x < n; x++, row += 4) {
            unsigned v = (13933u * row[0] + 46871u * row[1] + 4732u * row[2] + 32768u) >> 16;
            row[0] = row[1] = row[2] = (uint8_t)v;
        }
        return;
    }
    for (int x = 0; x < n; x++, row += 4)
        row[0] = row[1] = row[2] = adj_gray_value(m, row);
}

static int gray_check(RsCtx *ctx, const char *op, AdjGray m)
{
    if ((int)m < 0 || m >= ADJ_GRAY_COUNT)
        return rs_fail(ctx, "%s: unknown gray method %d", op, (int)m);
    return RS_OK;
}

int adj_grayscale(RsCtx *ctx, RsImage *img, const RsImage *sel, AdjGray method)
{
    if (fltp_check(ctx, "grayscale", img, sel) || gray_check(ctx, "grayscale", method))
        return RS_ERR;
    return fltp_rows(ctx, img, sel, gray_row, &method);
}

typedef struct ThreshJob {
    AdjGray method;
    int level;
} ThreshJob;

static void thresh_row(const void *p, uint8_t *row, int n, int y)
{
    const ThreshJob *j = p;
    (void)y;
    for (int x = 0; x < n; x++, row += 4)
        row[0] = row[1] = row[2] = adj_gray_value(j->method, row) >= j->level ? 255 : 0;
}

int adj_threshold(RsCtx *ctx, RsImage *img, const RsImage *sel, int level, AdjGray method)
{
    if (fltp_check(ctx, "threshold", img, sel) || gray_check(ctx, "threshold", method) ||
        fltp_irange(ctx, "threshold", "level", level, 0, 255))
        return RS_ERR;
    ThreshJob j = {method, level};
    return fltp_rows(ctx, img, sel, thresh_row, &j);
}

/* {====== Hue / saturation / lightness ======} */

void adj_hue_sat_defaults(AdjHueSat *p)
{
    memset(p, 0, sizeof *p);
    p->colorize_sat = 0.25;
}

/* Weight of hue sector k (centre 60k degrees) at hue h degrees. */
static double sector_weight(double h, int k, double overlap)
{
    double d = fabs(h - 60.0 * k);
    if (d > 180)
        d = 360 - d;
    double b = 30 * overlap;
    if (b <= 0)
        return d < 30 ? 1 : d == 30 ? 0.5 : 0;
    return fltp_clamp01((30 + b - d) / (2 * b));
}

/* The lightness map of adjust.h. */
static double light_map(double l, double t)
{
    t = t < -1 ? -1 : t > 1 ? 1 : t;
    return t < 0 ? l * (1 + t) : l + t * (1 - l);
}

static void hue_sat_pixel(const AdjHueSat *p, uint8_t *px)
{
    double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0, h, s, l;
    fltp_rgb_to_hsl(r, g, b, &h, &s, &l);
    double dh = p->hue, ds = p->saturation, dl = p->lightness;
    if (p->colorize) {
        h = p->colorize_hue / 360;
        s = p->colorize_sat;
    } else if (s > 0) {
        for (int k = 0; k < 6; k++) {
            double w = sector_weight(h * 360, k, p->overlap);
            dh += w * p->range_hue[k];
            ds += w * p->range_sat[k];
            dl += w * p->range_light[k];
        }
        h += dh / 360;
        s = fltp_clamp01(s * (1 + ds));
    }
    l = light_map(l, dl);
    fltp_hsl_to_rgb(h - floor(h), s, l, &r, &g, &b);
    px[0] = fltp_u8(r * 255);
    px[1] = fltp_u8(g * 255);
    px[2] = fltp_u8(b * 255);
}

static void hue_sat_row(const void *p, uint8_t *row, int n, int y)
{
    (void)y;
    for (int x = 0; x < n; x++, row += 4)
        hue_sat_pixel(p, row);
}

int adj_hue_sat(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjHueSat *p)
{
    const char *op = "hue_saturation";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "hue", p->hue, -180, 180) ||
        fltp_range(ctx, op, "saturation", p->saturation, -1, 1) ||
        fltp_range(ctx, op, "lightness", p->lightness, -1, 1) ||
        fltp_range(ctx, op, "overlap", p->overlap, 0, 1) ||
        fltp_range(ctx, op, "colorize hue", p->colorize_hue, 0, 360) ||
        fltp_range(ctx, op, "colorize saturation", p->colorize_sat, 0, 1))
        return RS_ERR;
    for (int k = 0; k < 6; k++)
        if (fltp_range(ctx, op, "range hue", p->range_hue[k], -180, 180) ||
            fltp_range(ctx, op, "range saturation", p->range_sat[k], -1, 1) ||
            fltp_range(ctx, op, "range lightness", p->range_light[k], -1, 1))
            return RS_ERR;
    return fltp_rows(ctx, img, sel, hue_sat_row, p);
}

int adj_colorize(RsCtx *ctx, RsImage *img, const RsImage *sel, double hue, double sat,
                 double lightness)
{
    AdjHueSat p;
    adj_hue_sat_defaults(&p);
    p.colorize = true;
    p.colorize_hue = hue;
    p.colorize_sat = sat;
    p.lightness = lightness;
    return adj_hue_sat(ctx, img, sel, &p);
}

/* {====== Vibrance ======} */

void adj_vibrance_defaults(AdjVibrance *p)
{
    p->vibrance = 0;
    p->saturation = 0;
}

static void vibrance_row(const void *pp, uint8_t *row, int n, int y)
{
    const AdjVibrance *p = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        double yl = (0.2126 * row[0] + 0.7152 * row[1] + 0.0722 * row[2]) / 255;
        double c = (imax3(row[0], row[1], row[2]) - imin3(row[0], row[1], row[2])) / 255.0;
        double k = (1 + p->vibrance * (1 - c)) * (1 + p->saturation);
        for (int i = 0; i < 3; i++)
            row[i] = fltp_u8(255 * (yl + (row[i] / 255.0 - yl) * k));
    }
}

int adj_vibrance(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjVibrance *p)
{
    const char *op = "vibrance";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "vibrance", p->vibrance, -1, 1) ||
        fltp_range(ctx, op, "saturation", p->saturation, -1, 1))
        return RS_ERR;
    return fltp_rows(ctx, img, sel, vibrance_row, p);
}

/* {====== Channel mixer ======} */

void adj_channel_mixer_defaults(AdjChannelMixer *p)
{
    memset(p, 0, sizeof *p);
    for (int i = 0; i < 3; i++)
        p->m[i][i] = 1;
}

typedef struct MixJob {
    float t[3][3][256]; /* t[o][i][v] = m[o][i]*v */
    float k[3];         /* m[o][3]*255 */
} MixJob;

static void mixer_row(const void *pp, uint8_t *row, int n, int y)
{
    const MixJob *j = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        uint8_t r = row[0], g = row[1], b = row[2];
        for (int o = 0; o < 3; o++)
            row[o] = fltp_u8((double)j->t[o][0][r] + j->t[o][1][g] + j->t[o][2][b] + j->k[o]);
    }
}

int adj_channel_mixer(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjChannelMixer *p)
{
    const char *op = "channel_mixer";
    if (fltp_check(ctx, op, img, sel))
        return RS_ERR;
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < 4; i++)
            if (fltp_range(ctx, op, i < 3 ? "weight" : "constant", p->m[o][i], i < 3 ? -2 : -1,
                           i < 3 ? 2 : 1))
                return RS_ERR;
    MixJob *j = rs_malloc(ctx, sizeof *j);
    if (!j)
        return RS_ERR;
    for (int o = 0; o < 3; o++) {
        int ro = p->monochrome ? 0 : o;
        for (int i = 0; i < 3; i++)
            for (int v = 0; v < 256; v++)
                j->t[o][i][v] = (float)(p->m[ro][i] * v);
        j->k[o] = (float)(p->m[ro][3] * 255);
    }
    int rc = fltp_rows(ctx, img, sel, mixer_row, j);
    rs_free(ctx, j);
    return rc;
}

/* {====== Photo filter (W3C SetLum / ClipColor) ======} */

void adj_photo_filter_defaults(AdjPhotoFilter *p)
{
    p->rgb[0] = 236;
    p->rgb[1] = 138;
    p->rgb[2] = 0;
    p->density = 0.25;
    p->preserve_luminosity = true;
}

static double w3c_lum(const double c[3])
{
    return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2];
}

/* SetLum(c, l) with ClipColor, Compositing and Blending 1 section 9.2. */
static void w3c_set_lum(double c[3], double l)
{
    double d = l - w3c_lum(c);
    for (int i = 0; i < 3; i++)
        c[i] += d;
    double L = w3c_lum(c), n = fmin(c[0], fmin(c[1], c[2])), x = fmax(c[0], fmax(c[1], c[2]));
    for (int i = 0; i < 3; i++) {
        if (n < 0 && L - n > 0)
            c[i] = L + (c[i] - L) * L / (L - n);
        if (x > 1 && x - L > 0)
            c[i] = L + (c[i] - L) * (1 - L) / (x - L);
    }
}

static void photo_row(const void *pp, uint8_t *row, int n, int y)
{
    const AdjPhotoFilter *p = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        double c[3], o[3];
        for (int i = 0; i < 3; i++) {
            o[i] = row[i] / 255.0;
            c[i] = o[i] + (o[i] * p->rgb[i] / 255.0 - o[i]) * p->density;
        }
        if (p->preserve_luminosity)
            w3c_set_lum(c, w3c_lum(o));
        for (int i = 0; i < 3; i++)
            row[i] = fltp_u8(255 * c[i]);
    }
}

int adj_photo_filter(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjPhotoFilter *p)
{
    if (fltp_check(ctx, "photo_filter", img, sel) ||
        fltp_range(ctx, "photo_filter", "density", p->density, 0, 1))
        return RS_ERR;
    return fltp_rows(ctx, img, sel, photo_row, p);
}

/* {====== Black & white ======} */

void adj_black_white_defaults(AdjBlackWhite *p)
{
    static const double w[6] = {0.4, 0.6, 0.4, 0.6, 0.2, 0.8};
    memcpy(p->weight, w, sizeof w);
    p->tint = false;
    p->tint_hue = 42;
    p->tint_sat = 0.25;
}

/* Gray of one pixel by the per-hue weights (adjust.h). */
static double bw_gray(const AdjBlackWhite *p, const uint8_t *px)
{
    int hi = 0, lo = 0;
    for (int i = 1; i < 3; i++) {
        if (px[i] > px[hi])
            hi = i;
        if (px[i] < px[lo])
            lo = i;
    }
    if (hi == lo)
        lo = (hi + 1) % 3;
    int mid = 3 - hi - lo;
    /* secondary of the pair {hi, mid}: yellow (R+G), cyan (G+B), magenta (R+B) */
    static const int pair[3][3] = {{-1, 1, 5}, {1, -1, 3}, {5, 3, -1}};
    double mn = px[lo], md = px[mid], mx = px[hi];
    return mn + (md - mn) * p->weight[pair[hi][mid]] + (mx - md) * p->weight[2 * hi];
}

static void bw_row(const void *pp, uint8_t *row, int n, int y)
{
    const AdjBlackWhite *p = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        uint8_t g = fltp_u8(bw_gray(p, row));
        if (!p->tint) {
            row[0] = row[1] = row[2] = g;
            continue;
        }
        double r, gg, b;
        fltp_hsl_to_rgb(p->tint_hue / 360, p->tint_sat, g / 255.0, &r, &gg, &b);
        row[0] = fltp_u8(255 * r);
        row[1] = fltp_u8(255 * gg);
        row[2] = fltp_u8(255 * b);
    }
}

int adj_black_white(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjBlackWhite *p)
{
    const char *op = "black_white";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "tint hue", p->tint_hue, 0, 360) ||
        fltp_range(ctx, op, "tint saturation", p->tint_sat, 0, 1))
        return RS_ERR;
    for (int k = 0; k < 6; k++)
        if (fltp_range(ctx, op, "weight", p->weight[k], -2, 3))
            return RS_ERR;
    return fltp_rows(ctx, img, sel, bw_row, p);
}

/* {====== Gray to colour ======} */

typedef struct MapJob {
    uint8_t map[256][3]; /* colour for each Rec.709 gray level */
} MapJob;

static void map_row(const void *pp, uint8_t *row, int n, int y)
{
    const MapJob *j = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        unsigned g = (13933u * row[0] + 46871u * row[1] + 4732u * row[2] + 32768u) >> 16;
        memcpy(row, j->map[g], 3);
    }
}

int adj_sepia(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount)
{
    if (fltp_check(ctx, "sepia", img, sel) || fltp_range(ctx, "sepia", "amount", amount, 0, 1))
        return RS_ERR;
    /* CSS Filter Effects 1, sepia(a): M = a*S + (1-a)*I */
    static const double s[3][3] = {
        {0.393, 0.769, 0.189}, {0.349, 0.686, 0.168}, {0.272, 0.534, 0.131}};
    AdjChannelMixer m;
    adj_channel_mixer_defaults(&m);
    for (int o = 0; o < 3; o++)
        for (int i = 0; i < 3; i++)
            m.m[o][i] = amount * s[o][i] + (1 - amount) * (o == i);
    return adj_channel_mixer(ctx, img, sel, &m);
}

void adj_gradient_defaults(AdjGradient *p)
{
    memset(p, 0, sizeof *p);
    p->n = 2;
    p->stop[1].pos = 1;
    memset(p->stop[1].rgb, 255, 3);
}

static int gradient_check(RsCtx *ctx, const AdjGradient *p)
{
    if (p->n < 2 || p->n > ADJ_GRADIENT_MAX)
        return rs_fail(ctx, "gradient_map: a gradient needs 2 to %d stops, got %d",
                       ADJ_GRADIENT_MAX, p->n);
    for (int i = 0; i < p->n; i++) {
        if (fltp_range(ctx, "gradient_map", "stop position", p->stop[i].pos, 0, 1))
            return RS_ERR;
        if (i > 0 && p->stop[i].pos < p->stop[i - 1].pos)
            return rs_fail(ctx, "gradient_map: stop positions must not decrease");
    }
    return RS_OK;
}

/* Colour of the gradient at t: the last stop at or before t and the next. */
static void gradient_at(const AdjGradient *p, double t, uint8_t out[3])
{
    int k = 0;
    while (k + 1 < p->n && p->stop[k + 1].pos <= t)
        k++;
    const AdjStop *a = &p->stop[k];
    if (t <= p->stop[0].pos || k + 1 >= p->n) {
        memcpy(out, (t <= p->stop[0].pos ? &p->stop[0] : a)->rgb, 3);
        return;
    }
    const AdjStop *b = &p->stop[k + 1];
    double f = (t - a->pos) / (b->pos - a->pos);
    for (int i = 0; i < 3; i++)
        out[i] = fltp_u8(a->rgb[i] + (b->rgb[i] - a->rgb[i]) * f);
}

int adj_gradient_map(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjGradient *p)
{
    if (fltp_check(ctx, "gradient_map", img, sel) || gradient_check(ctx, p))
        return RS_ERR;
    MapJob j;
    for (int g = 0; g < 256; g++)
        gradient_at(p, g / 255.0, j.map[g]);
    return fltp_rows(ctx, img, sel, map_row, &j);
}

int adj_duotone(RsCtx *ctx, RsImage *img, const RsImage *sel, int n, const uint8_t ink[][3])
{
    if (fltp_check(ctx, "duotone", img, sel) || fltp_irange(ctx, "duotone", "inks", n, 2, 3))
        return RS_ERR;
    AdjGradient g;
    g.n = n;
    for (int i = 0; i < n; i++) {
        g.stop[i].pos = (double)i / (n - 1);
        memcpy(g.stop[i].rgb, ink[i], 3);
    }
    return adj_gradient_map(ctx, img, sel, &g);
}

/* Built-in palettes by formula, t in 0..1. */
static void palette_colour(const char *name, double t, double rgb[3])
{
    if (strcmp(name, "hot") == 0) {
        rgb[0] = fltp_clamp01(3 * t);
        rgb[1] = fltp_clamp01(3 * t - 1);
        rgb[2] = fltp_clamp01(3 * t - 2);
    } else if (strcmp(name, "jet") == 0) {
        rgb[0] = fltp_clamp01(1.5 - fabs(4 * t - 3));
        rgb[1] = fltp_clamp01(1.5 - fabs(4 * t - 2));
        rgb[2] = fltp_clamp01(1.5 - fabs(4 * t - 1));
    } else if (strcmp(name, "rainbow") == 0) {
        fltp_hsl_to_rgb((1 - t) * 0.75, 1, 0.5, &rgb[0], &rgb[1], &rgb[2]);
    } else {
        rgb[0] = rgb[1] = rgb[2] = t;
    }
}

int adj_palette_named(RsCtx *ctx, const char *name, int n, AdjPalette *out)
{
    static const char *const names[] = {"gray", "hot", "jet", "rainbow"};
    int known = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        known |= strcmp(name, names[i]) == 0;
    if (!known)
        return rs_fail(ctx, "false_color: unknown palette '%s' (gray, hot, jet, rainbow)", name);
    if (fltp_irange(ctx, "false_color", "palette size", n, 1, 256))
        return RS_ERR;
    out->n = n;
    for (int i = 0; i < n; i++) {
        double rgb[3];
        palette_colour(name, n == 1 ? 0 : (double)i / (n - 1), rgb);
        for (int c = 0; c < 3; c++)
            out->rgb[i][c] = fltp_u8(255 * rgb[c]);
    }
    return RS_OK;
}

int adj_false_color(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjPalette *p)
{
    if (fltp_check(ctx, "false_color", img, sel) ||
        fltp_irange(ctx, "false_color", "palette size", p->n, 1, 256))
        return RS_ERR;
    MapJob j;
    for (int g = 0; g < 256; g++)
        memcpy(j.map[g], p->rgb[g * p->n / 256], 3);
    return fltp_rows(ctx, img, sel, map_row, &j);
}

typedef struct TintJob {
    double t[3];  /* tint - 0.5 per channel (0..1 units) */
    double amount;
} TintJob;

static void tint_row(const void *pp, uint8_t *row, int n, int y)
{
    const TintJob *j = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        double yl = (0.2126 * row[0] + 0.7152 * row[1] + 0.0722 * row[2]) / 255;
        double w = j->amount * 4 * yl * (1 - yl);
        for (int i = 0; i < 3; i++)
            row[i] = fltp_u8(255 * (row[i] / 255.0 + w * j->t[i]));
    }
}

int adj_tint(RsCtx *ctx, RsImage *img, const RsImage *sel, const uint8_t rgb[3], double amount)
{
    if (fltp_check(ctx, "tint", img, sel) || fltp_range(ctx, "tint", "amount", amount, 0, 1))
        return RS_ERR;
    TintJob j;
    for (int i = 0; i < 3; i++)
        j.t[i] = rgb[i] / 255.0 - 0.5;
    j.amount = amount;
    return fltp_rows(ctx, img, sel, tint_row, &j);
}
