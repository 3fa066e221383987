/* adjust: tone adjustments computed as 256-entry tables (LUTs) per channel:
 * brightness/contrast, levels, curves, exposure, invert, posterize, colour
 * balance, dodge/burn. See adjust.h for the formulas. */
#include "adjust.h"

#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* {====== LUT application ======} */

typedef struct LutJob {
    const uint8_t (*lut)[256];
} LutJob;

static void lut_row(const void *p, uint8_t *row, int n, int y)
{
    const uint8_t(*lut)[256] = ((const LutJob *)p)->lut;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        row[0] = lut[0][row[0]];
        row[1] = lut[1][row[1]];
        row[2] = lut[2][row[2]];
    }
}

int adj_apply_lut(RsCtx *ctx, RsImage *img, const RsImage *sel, const uint8_t lut[3][256],
                  const char *op)
{
    if (fltp_check(ctx, op ? op : "lut", img, sel) != RS_OK)
        return RS_ERR;
    LutJob job = {lut};
    return fltp_rows(ctx, img, sel, lut_row, &job);
}

/* Fill lut[c][i] = round(255*f(i/255, c, p)) for the three channels. */
typedef double (*ToneFn)(double v, int c, const void *p);

static void make_lut(uint8_t lut[3][256], ToneFn f, const void *p)
{
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 256; i++)
            lut[c][i] = fltp_u8(255.0 * f(i / 255.0, c, p));
}

/* {====== Brightness / contrast ======} */

void adj_brightness_contrast_defaults(AdjBrightnessContrast *p)
{
    p->brightness = 0;
    p->contrast = 0;
}

static double bc_fn(double v, int c, const void *pp)
{
    const AdjBrightnessContrast *p = pp;
    (void)c;
    /* GIMP brightness-contrast: brightness first, then the contrast slant */
    v = p->brightness < 0 ? v * (1 + p->brightness) : v + (1 - v) * p->brightness;
    double slant = tan((p->contrast + 1) * M_PI / 4);
    return fltp_clamp01((v - 0.5) * slant + 0.5);
}

int adj_brightness_contrast(RsCtx *ctx, RsImage *img, const RsImage *sel,
                            const AdjBrightnessContrast *p)
{
    const char *op = "brightness_contrast";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "brightness", p->brightness, -1, 1) ||
        fltp_range(ctx, op, "contrast", p->contrast, -1, 1))
        return RS_ERR;
    uint8_t lut[3][256];
    make_lut(lut, bc_fn, p);
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, op);
}

/* {====== Levels ======} */

static void levels_chan_defaults(AdjLevelsChan *c)
{
    c->in_black = 0;
    c->in_white = 255;
    c->gamma = 1;
    c->out_black = 0;
    c->out_white = 255;
}

void adj_levels_defaults(AdjLevels *p)
{
    for (int i = 0; i < ADJ_NCHAN; i++)
        levels_chan_defaults(&p->chan[i]);
}

static int levels_check(RsCtx *ctx, const AdjLevelsChan *c)
{
    const char *op = "levels";
    if (fltp_range(ctx, op, "black point", c->in_black, 0, 255) ||
        fltp_range(ctx, op, "white point", c->in_white, 0, 255) ||
        fltp_range(ctx, op, "gamma", c->gamma, 0.1, 10) ||
        fltp_range(ctx, op, "output black", c->out_black, 0, 255) ||
        fltp_range(ctx, op, "output white", c->out_white, 0, 255))
        return RS_ERR;
    if (!(c->in_white > c->in_black))
        return rs_fail(ctx, "levels: white point must be greater than black point");
    return RS_OK;
}

/* GIMP levels on a value in 0..255 units, unrounded. */
static double levels_map(const AdjLevelsChan *c, double x)
{
    double v = fltp_clamp01((x - c->in_black) / (c->in_white - c->in_black));
    if (c->gamma != 1 && v > 0)
        v = pow(v, 1 / c->gamma);
    return c->out_black + v * (c->out_white - c->out_black);
}

int adj_levels_lut(RsCtx *ctx, const AdjLevels *p, uint8_t lut[3][256])
{
    for (int i = 0; i < ADJ_NCHAN; i++)
        if (levels_check(ctx, &p->chan[i]) != RS_OK)
            return RS_ERR;
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 256; i++) {
            /* the channel's own levels, then the master on the unrounded value */
            double v = levels_map(&p->chan[ADJ_RED + c], i);
            v = levels_map(&p->chan[ADJ_MASTER], v);
            lut[c][i] = fltp_u8(v);
        }
    return RS_OK;
}

int adj_levels(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjLevels *p)
{
    uint8_t lut[3][256];
    if (fltp_check(ctx, "levels", img, sel) || adj_levels_lut(ctx, p, lut))
        return RS_ERR;
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "levels");
}

/* {====== Curves: monotone cubic Hermite (Fritsch & Carlson 1980) ======} */

void adj_curves_defaults(AdjCurves *p)
{
    memset(p, 0, sizeof *p);
}

static int curve_check(RsCtx *ctx, const AdjCurve *c)
{
    const char *op = "curves";
    if (c->n == 0)
        return RS_OK;
    if (c->n < 2 || c->n > ADJ_CURVE_MAX)
        return rs_fail(ctx, "curves: a curve needs 2 to %d points, got %d", ADJ_CURVE_MAX, c->n);
    for (int i = 0; i < c->n; i++) {
        if (fltp_range(ctx, op, "point x", c->x[i], 0, 255) ||
            fltp_range(ctx, op, "point y", c->y[i], 0, 255))
            return RS_ERR;
        if (i > 0 && !(c->x[i] > c->x[i - 1]))
            return rs_fail(ctx, "curves: point x values must be strictly increasing");
    }
    return RS_OK;
}

/* Tangents m[k] of the Fritsch-Carlson scheme (imaging.md 1.8). */
static void curve_tangents(const AdjCurve *c, double *m)
{
    int n = c->n;
    double d[ADJ_CURVE_MAX] = {0};
    for (int k = 0; k < n - 1; k++)
        d[k] = (c->y[k + 1] - c->y[k]) / (c->x[k + 1] - c->x[k]);
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for (int k = 1; k < n - 1; k++)
        m[k] = d[k - 1] * d[k] <= 0 ? 0 : (d[k - 1] + d[k]) / 2;
    for (int k = 0; k < n - 1; k++) {
        if (d[k] == 0) {
            m[k] = m[k + 1] = 0;
            continue;
        }
        double a = m[k] / d[k], b = m[k + 1] / d[k], s = a * a + b * b;
        if (s > 9) {
            double t = 3 / sqrt(s);
            m[k] = t * a * d[k];
            m[k + 1] = t * b * d[k];
        }
    }
}

/* Cubic Hermite on segment k at x. */
static double curve_hermite(const AdjCurve *c, const double *m, int k, double x)
{
    double h = c->x[k + 1] - c->x[k], t = (x - c->x[k]) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * c->y[k] + (t3 - 2 * t2 + t) * h * m[k] +
           (-2 * t3 + 3 * t2) * c->y[k + 1] + (t3 - t2) * h * m[k + 1];
}

int adj_curve_table(RsCtx *ctx, const AdjCurve *c, double out[256])
{
    if (curve_check(ctx, c) != RS_OK)
        return RS_ERR;
    if (c->n == 0) {
        for (int i = 0; i < 256; i++)
            out[i] = i;
        return RS_OK;
    }
    double m[ADJ_CURVE_MAX];
    curve_tangents(c, m);
    int k = 0;
    for (int i = 0; i < 256; i++) {
        if (i <= c->x[0]) {
            out[i] = c->y[0];
            continue;
        }
        if (i >= c->x[c->n - 1]) {
            out[i] = c->y[c->n - 1];
            continue;
        }
        while (i > c->x[k + 1])
            k++;
        double v = curve_hermite(c, m, k, i);
        out[i] = v < 0 ? 0 : v > 255 ? 255 : v;
    }
    return RS_OK;
}

int adj_curves(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjCurves *p)
{
    if (fltp_check(ctx, "curves", img, sel) != RS_OK)
        return RS_ERR;
    double t[ADJ_NCHAN][256];
    for (int i = 0; i < ADJ_NCHAN; i++)
        if (adj_curve_table(ctx, &p->chan[i], t[i]) != RS_OK)
            return RS_ERR;
    uint8_t lut[3][256];
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 256; i++) {
            /* channel curve, then the master curve at the rounded value */
            int v = fltp_u8(t[ADJ_RED + c][i]);
            lut[c][i] = fltp_u8(t[ADJ_MASTER][v]);
        }
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "curves");
}

/* {====== Exposure, invert, posterize ======} */

void adj_exposure_defaults(AdjExposure *p)
{
    p->exposure = 0;
    p->offset = 0;
    p->gamma = 1;
}

static double exposure_fn(double v, int c, const void *pp)
{
    const AdjExposure *p = pp;
    (void)c;
    double l = fltp_srgb_to_linear(v) * pow(2.0, p->exposure) + p->offset;
    l = fltp_clamp01(l);
    if (p->gamma != 1 && l > 0)
        l = pow(l, 1 / p->gamma);
    return fltp_linear_to_srgb(l);
}

int adj_exposure(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjExposure *p)
{
    const char *op = "exposure";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "exposure", p->exposure, -10, 10) ||
        fltp_range(ctx, op, "offset", p->offset, -0.5, 0.5) ||
        fltp_range(ctx, op, "gamma", p->gamma, 0.1, 10))
        return RS_ERR;
    uint8_t lut[3][256];
    make_lut(lut, exposure_fn, p);
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, op);
}

int adj_invert(RsCtx *ctx, RsImage *img, const RsImage *sel)
{
    if (fltp_check(ctx, "invert", img, sel) != RS_OK)
        return RS_ERR;
    uint8_t lut[3][256];
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 256; i++)
            lut[c][i] = (uint8_t)(255 - i);
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "invert");
}

int adj_posterize(RsCtx *ctx, RsImage *img, const RsImage *sel, int levels)
{
    if (fltp_check(ctx, "posterize", img, sel) ||
        fltp_irange(ctx, "posterize", "levels", levels, 2, 255))
        return RS_ERR;
    uint8_t lut[3][256];
    int n = levels - 1;
    for (int i = 0; i < 256; i++) {
        /* the nearest of n+1 evenly spaced levels; i*n/255 is never a tie */
        int q = (2 * i * n + 255) / 510;
        int v = (q * 510 + n) / (2 * n);
        lut[0][i] = lut[1][i] = lut[2][i] = (uint8_t)v;
    }
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "posterize");
}

/* {====== Colour balance ======} */

void adj_color_balance_defaults(AdjColorBalance *p)
{
    memset(p, 0, sizeof *p);
    p->preserve_luminosity = true;
}

/* Tone weights of the three ranges (adjust.h). */
static double cb_clamp(double v)
{
    return fltp_clamp01(v);
}

static double cb_fn(double v, int c, const void *pp)
{
    const AdjColorBalance *p = pp;
    const double a = 0.25, b = 0.333, scale = 0.7;
    double ws = cb_clamp((b - v) / a + 0.5) * scale;
    double wh = cb_clamp((v - (1 - b)) / a + 0.5) * scale;
    double wm = cb_clamp((v - b) / a + 0.5) * cb_clamp(((1 - b) - v) / a + 0.5) * scale;
    return fltp_clamp01(v + ws * p->shadows[c] + wm * p->midtones[c] + wh * p->highlights[c]);
}

typedef struct CbJob {
    uint8_t lut[3][256];
} CbJob;

/* Apply the LUT, then restore the HSL lightness of the original pixel. */
static void cb_row(const void *pp, uint8_t *row, int n, int y)
{
    const CbJob *j = pp;
    (void)y;
    for (int x = 0; x < n; x++, row += 4) {
        int mx0 = row[0] > row[1] ? row[0] : row[1], mn0 = row[0] < row[1] ? row[0] : row[1];
        mx0 = mx0 > row[2] ? mx0 : row[2];
        mn0 = mn0 < row[2] ? mn0 : row[2];
        double r = j->lut[0][row[0]] / 255.0, g = j->lut[1][row[1]] / 255.0;
        double b = j->lut[2][row[2]] / 255.0, h, s, l;
        fltp_rgb_to_hsl(r, g, b, &h, &s, &l);
        fltp_hsl_to_rgb(h, s, (mx0 + mn0) / 510.0, &r, &g, &b);
        row[0] = fltp_u8(r * 255);
        row[1] = fltp_u8(g * 255);
        row[2] = fltp_u8(b * 255);
    }
}

int adj_color_balance(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjColorBalance *p)
{
    const char *op = "color_balance";
    if (fltp_check(ctx, op, img, sel))
        return RS_ERR;
    for (int c = 0; c < 3; c++)
        if (fltp_range(ctx, op, "shadows", p->shadows[c], -1, 1) ||
            fltp_range(ctx, op, "midtones", p->midtones[c], -1, 1) ||
            fltp_range(ctx, op, "highlights", p->highlights[c], -1, 1))
            return RS_ERR;
    CbJob j;
    make_lut(j.lut, cb_fn, p);
    if (!p->preserve_luminosity)
        return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])j.lut, op);
    return fltp_rows(ctx, img, sel, cb_row, &j);
}

/* {====== Dodge and burn ======} */

void adj_dodge_burn_defaults(AdjDodgeBurn *p)
{
    p->burn = false;
    p->range = ADJ_MIDTONES;
    p->exposure = 0.5;
}

static double db_fn(double v, int c, const void *pp)
{
    const AdjDodgeBurn *p = pp;
    double e = p->exposure;
    (void)c;
    if (!p->burn) {
        if (p->range == ADJ_SHADOWS)
            return v + e / 2 * (1 - v) * (1 - v);
        if (p->range == ADJ_MIDTONES)
            return pow(v, 1 / (1 + e));
        return fltp_clamp01(v * (1 + e * v / 2));
    }
    if (p->range == ADJ_SHADOWS)
        return v * (1 - e * (1 - v));
    if (p->range == ADJ_MIDTONES)
        return pow(v, 1 + e);
    return v * (1 - e * v / 2);
}

int adj_dodge_burn(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjDodgeBurn *p)
{
    const char *op = p->burn ? "burn" : "dodge";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "exposure", p->exposure, 0, 1) ||
        fltp_irange(ctx, op, "range", (long)p->range, ADJ_SHADOWS, ADJ_HIGHLIGHTS))
        return RS_ERR;
    uint8_t lut[3][256];
    make_lut(lut, db_fn, p);
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, op);
}
