/* effects: seeded noise, pixelate, oil paint, vignette, solarize, halftone
 * (see filter.h). */
#include "filter.h"

#include "adjust.h"
#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* {====== Seeded noise ======} */

void flt_noise_defaults(FltNoise *p)
{
    p->kind = FLT_NOISE_GAUSSIAN;
    p->amount = 16;
    p->mono = false;
    p->seed = 1;
}

int flt_noise_parse(const char *name)
{
    if (strcmp(name, "gaussian") == 0)
        return FLT_NOISE_GAUSSIAN;
    if (strcmp(name, "uniform") == 0)
        return FLT_NOISE_UNIFORM;
    if (strcmp(name, "salt_pepper") == 0 || strcmp(name, "salt-pepper") == 0)
        return FLT_NOISE_SALT_PEPPER;
    return -1;
}

/* splitmix64 finaliser (Steele, Lea, Flood 2014; constants from the paper). */
static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* Uniform in [0, 1) from the top 53 bits. */
static double unit(uint64_t z)
{
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* The noise value of draw k (channel, or 3 for mono) at pixel (x, y). */
static double noise_value(const FltNoise *p, int x, int y, int k)
{
    uint64_t base = mix64(p->seed ^ mix64(((uint64_t)(uint32_t)y << 32) | (uint32_t)x));
    uint64_t z1 = mix64(base + 2 * (uint64_t)k), z2 = mix64(base + 2 * (uint64_t)k + 1);
    if (p->kind == FLT_NOISE_UNIFORM)
        return (2 * unit(z1) - 1) * p->amount;
    /* Box-Muller; u1 in (0, 1] */
    double u1 = 1 - unit(z1), u2 = unit(z2);
    return sqrt(-2 * log(u1)) * cos(2 * M_PI * u2) * p->amount;
}

static void noise_row(const void *pp, uint8_t *row, int n, int y)
{
    const FltNoise *p = pp;
    for (int x = 0; x < n; x++, row += 4) {
        if (p->kind == FLT_NOISE_SALT_PEPPER) {
            uint64_t z = mix64(p->seed ^ mix64(((uint64_t)(uint32_t)y << 32) | (uint32_t)x));
            if (unit(z) < p->amount / 255)
                row[0] = row[1] = row[2] = (mix64(z) & 1) ? 255 : 0;
            continue;
        }
        double m = p->mono ? noise_value(p, x, y, 3) : 0;
        for (int c = 0; c < 3; c++)
            row[c] = fltp_u8(row[c] + (p->mono ? m : noise_value(p, x, y, c)));
    }
}

int flt_noise(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltNoise *p)
{
    const char *op = "noise";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "amount", p->amount, 0, 255) ||
        fltp_irange(ctx, op, "kind", (long)p->kind, FLT_NOISE_GAUSSIAN, FLT_NOISE_SALT_PEPPER))
        return RS_ERR;
    return fltp_rows(ctx, img, sel, noise_row, p);
}

/* {====== Pixelate ======} */

/* The premultiplied mean of the cell at (x0, y0) (cw x ch pixels) into out. */
static void cell_mean(const RsImage *img, int x0, int y0, int cw, int ch, uint8_t out[4])
{
    uint64_t s[4] = {0, 0, 0, 0};
    for (int y = y0; y < y0 + ch; y++) {
        const uint8_t *p = rs_px(img, x0, y);
        for (int x = 0; x < cw; x++, p += 4) {
            for (int c = 0; c < 3; c++)
                s[c] += (uint64_t)p[c] * p[3];
            s[3] += p[3];
        }
    }
    uint64_t n = (uint64_t)cw * ch;
    out[3] = (uint8_t)((2 * s[3] + n) / (2 * n));
    for (int c = 0; c < 3; c++)
        out[c] = s[3] ? (uint8_t)((2 * s[c] + s[3]) / (2 * s[3])) : 0;
}

static void cell_fill(RsImage *img, int x0, int y0, int cw, int ch, const uint8_t v[4])
{
    for (int y = y0; y < y0 + ch; y++) {
        uint8_t *p = rs_px(img, x0, y);
        for (int x = 0; x < cw; x++, p += 4)
            memcpy(p, v, 4);
    }
}

int flt_pixelate(RsCtx *ctx, RsImage *img, const RsImage *sel, int cell)
{
    if (fltp_check(ctx, "pixelate", img, sel) ||
        fltp_irange(ctx, "pixelate", "cell", cell, 1, 4096))
        return RS_ERR;
    RsImage *orig;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    int rc = RS_OK;
    for (int y0 = 0; y0 < img->h && rc == RS_OK; y0 += cell) {
        int ch = img->h - y0 < cell ? img->h - y0 : cell;
        for (int x0 = 0; x0 < img->w; x0 += cell) {
            int cw = img->w - x0 < cell ? img->w - x0 : cell;
            uint8_t v[4];
            cell_mean(img, x0, y0, cw, ch, v);
            cell_fill(img, x0, y0, cw, ch, v);
        }
        rc = rs_tick(ctx, (uint64_t)img->w * (uint64_t)ch);
    }
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

/* {====== Oil paint (intensity bins) ======} */

typedef struct Oil {
    int levels;
    uint32_t count[256];
    uint32_t sum[256][3];
} Oil;

/* Add (d = 1) or remove (d = -1) padded column col of the window rows. */
static void oil_column(Oil *o, const uint8_t *const *rows, int k, int col, int d)
{
    for (int j = 0; j < k; j++) {
        const uint8_t *p = rows[j] + 4 * col;
        int b = adj_gray_value(ADJ_GRAY_REC709, p) * o->levels / 256;
        o->count[b] += (uint32_t)d;
        for (int c = 0; c < 3; c++)
            o->sum[b][c] += (uint32_t)(d * p[c]);
    }
}

static void oil_pick(const Oil *o, uint8_t *dst)
{
    int best = 0;
    for (int b = 1; b < o->levels; b++)
        if (o->count[b] > o->count[best])
            best = b;
    uint32_t n = o->count[best];
    for (int c = 0; c < 3; c++)
        dst[c] = (uint8_t)((2 * o->sum[best][c] + n) / (2 * n));
}

static void oil_row(Oil *o, const uint8_t *const *rows, int r, uint8_t *dst, int w)
{
    int k = 2 * r + 1;
    memset(o->count, 0, sizeof o->count);
    memset(o->sum, 0, sizeof o->sum);
    for (int col = 0; col < k; col++)
        oil_column(o, rows, k, col, 1);
    for (int x = 0; x < w; x++) {
        if (x > 0) {
            oil_column(o, rows, k, x - 1, -1);
            oil_column(o, rows, k, x + 2 * r, 1);
        }
        oil_pick(o, dst + 4 * x);
    }
}

int flt_oil_paint(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, int levels)
{
    const char *op = "oil_paint";
    if (fltp_check(ctx, op, img, sel) || fltp_irange(ctx, op, "radius", radius, 1, 20) ||
        fltp_irange(ctx, op, "levels", levels, 2, 256))
        return RS_ERR;
    RsImage *orig;
    FltpRows rc;
    Oil *o = rs_malloc(ctx, sizeof *o);
    if (!o || fltp_sel_save(ctx, img, sel, &orig) != RS_OK) {
        rs_free(ctx, o);
        return RS_ERR;
    }
    o->levels = levels;
    int res = fltp_rows_init(ctx, &rc, img, radius, radius, FLT_EDGE_CLAMP, 4, NULL, NULL);
    const uint8_t *rows[41];
    for (int y = 0; res == RS_OK && y < img->h; y++) {
        for (int j = -radius; j <= radius; j++)
            rows[j + radius] = fltp_rows_get(&rc, y + j);
        oil_row(o, rows, radius, rs_px(img, 0, y), img->w);
        res = rs_tick(ctx, (uint64_t)img->w * (uint64_t)(4 * radius + 2 + levels));
    }
    if (rc.tag)
        fltp_rows_free(ctx, &rc);
    rs_free(ctx, o);
    return fltp_sel_apply(ctx, img, orig, sel, res);
}

/* {====== Vignette ======} */

void flt_vignette_defaults(FltVignette *p)
{
    p->cx = p->cy = 0.5;
    p->radius = 0.5;
    p->softness = 0.5;
    p->amount = 0.8;
    memset(p->rgb, 0, 3);
}

typedef struct VigJob {
    const FltVignette *p;
    double cx, cy, dmax; /* centre in pixels, distance to the farthest corner */
} VigJob;

static void vignette_row(const void *pp, uint8_t *row, int n, int y)
{
    const VigJob *j = pp;
    const FltVignette *p = j->p;
    for (int x = 0; x < n; x++, row += 4) {
        double dx = x + 0.5 - j->cx, dy = y + 0.5 - j->cy;
        double d = j->dmax > 0 ? sqrt(dx * dx + dy * dy) / j->dmax : 0;
        double t = fltp_clamp01((d - p->radius) / p->softness);
        t = t * t * (3 - 2 * t) * p->amount; /* smoothstep */
        for (int c = 0; c < 3; c++)
            row[c] = fltp_u8(row[c] + (p->rgb[c] - row[c]) * t);
    }
}

int flt_vignette(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltVignette *p)
{
    const char *op = "vignette";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "centre x", p->cx, 0, 1) ||
        fltp_range(ctx, op, "centre y", p->cy, 0, 1) ||
        fltp_range(ctx, op, "radius", p->radius, 0, 1) ||
        fltp_range(ctx, op, "softness", p->softness, 0.01, 2) ||
        fltp_range(ctx, op, "amount", p->amount, 0, 1))
        return RS_ERR;
    VigJob j = {p, p->cx * img->w, p->cy * img->h, 0};
    double fx = j.cx > img->w - j.cx ? j.cx : img->w - j.cx;
    double fy = j.cy > img->h - j.cy ? j.cy : img->h - j.cy;
    j.dmax = sqrt(fx * fx + fy * fy);
    return fltp_rows(ctx, img, sel, vignette_row, &j);
}

/* {====== Solarize ======} */

int flt_solarize(RsCtx *ctx, RsImage *img, const RsImage *sel, int threshold)
{
    if (fltp_check(ctx, "solarize", img, sel) ||
        fltp_irange(ctx, "solarize", "threshold", threshold, 0, 255))
        return RS_ERR;
    uint8_t lut[3][256];
    for (int i = 0; i < 256; i++)
        lut[0][i] = lut[1][i] = lut[2][i] = (uint8_t)(i > threshold ? 255 - i : i);
    return adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "solarize");
}

/* {====== Halftone ======} */

void flt_halftone_defaults(FltHalftone *p)
{
    p->cell = 8;
    p->angle = 45;
    p->color = false;
}

/* Ink coverage 0..1 at pixel centre (px, py) of a screen at angle a
 * (radians) for darkness ink. */
static double dot_cover(double px, double py, double cell, double a, double ink)
{
    double u = (px * cos(a) + py * sin(a)) / cell, v = (-px * sin(a) + py * cos(a)) / cell;
    double fu = u - floor(u) - 0.5, fv = v - floor(v) - 0.5;
    if (ink <= 0 || ink >= 1)
        return ink <= 0 ? 0 : 1; /* paper or solid ink: no dot edges */
    if (ink <= 0.5) {
        double rho = sqrt(ink / M_PI), r = sqrt(fu * fu + fv * fv);
        return fltp_clamp01((rho - r) * cell + 0.5);
    }
    /* a white dot centred on the cell corner */
    double cu = fu < 0 ? fu + 0.5 : fu - 0.5, cv = fv < 0 ? fv + 0.5 : fv - 0.5;
    double rho = sqrt((1 - ink) / M_PI), r = sqrt(cu * cu + cv * cv);
    return 1 - fltp_clamp01((rho - r) * cell + 0.5);
}

static void halftone_row(const void *pp, uint8_t *row, int n, int y)
{
    const FltHalftone *p = pp;
    double a = p->angle * M_PI / 180;
    static const double off[3] = {15, 75, 0};
    for (int x = 0; x < n; x++, row += 4) {
        double px = x + 0.5, py = y + 0.5;
        if (!p->color) {
            double ink = 1 - adj_gray_value(ADJ_GRAY_REC709, row) / 255.0;
            row[0] = row[1] = row[2] = fltp_u8(255 * (1 - dot_cover(px, py, p->cell, a, ink)));
            continue;
        }
        for (int c = 0; c < 3; c++) {
            double ac = a + off[c] * M_PI / 180, ink = 1 - row[c] / 255.0;
            row[c] = fltp_u8(255 * (1 - dot_cover(px, py, p->cell, ac, ink)));
        }
    }
}

int flt_halftone(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltHalftone *p)
{
    if (fltp_check(ctx, "halftone", img, sel) ||
        fltp_range(ctx, "halftone", "cell", p->cell, 2, 256) ||
        fltp_range(ctx, "halftone", "angle", p->angle, -3600, 3600))
        return RS_ERR;
    return fltp_rows(ctx, img, sel, halftone_row, p);
}
