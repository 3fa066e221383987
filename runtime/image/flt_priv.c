/* flt_priv: shared checks, selection mixing, row driver and colour helpers
 * for the adjust and filter modules (internal). */
#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* The source index of position i in a row or column of n under edge mode e
 * (declared in filter.h: every filter and the blurs use it). */
int flt_edge_index(int i, int n, FltEdge e)
{
    if (i >= 0 && i < n)
        return i;
    if (e == FLT_EDGE_WRAP) {
        int m = i % n;
        return m < 0 ? m + n : m;
    }
    if (e == FLT_EDGE_MIRROR) {
        if (n == 1)
            return 0;
        int p = 2 * n - 2, m = i % p;
        m = m < 0 ? m + p : m;
        return m < n ? m : p - m;
    }
    return i < 0 ? 0 : n - 1;
}

int fltp_check(RsCtx *ctx, const char *op, const RsImage *img, const RsImage *sel)
{
    if (!img)
        return rs_fail(ctx, "%s: no image", op);
    if (sel && (sel->w != img->w || sel->h != img->h))
        return rs_fail(ctx, "%s: selection is %dx%d but the image is %dx%d", op, sel->w, sel->h,
                       img->w, img->h);
    return RS_OK;
}

int fltp_range(RsCtx *ctx, const char *op, const char *what, double v, double lo, double hi)
{
    if (v >= lo && v <= hi)
        return RS_OK;
    return rs_fail(ctx, "%s: %s must be between %g and %g, got %g", op, what, lo, hi, v);
}

int fltp_irange(RsCtx *ctx, const char *op, const char *what, long v, long lo, long hi)
{
    if (v >= lo && v <= hi)
        return RS_OK;
    return rs_fail(ctx, "%s: %s must be between %ld and %ld, got %ld", op, what, lo, hi, v);
}

int fltp_edge_ok(RsCtx *ctx, const char *op, FltEdge e)
{
    if ((int)e >= 0 && e < FLT_EDGE_COUNT)
        return RS_OK;
    return rs_fail(ctx, "%s: edge mode %d is not one of clamp, wrap, mirror", op, (int)e);
}

void *fltp_alloc(RsCtx *ctx, size_t count, size_t size)
{
    size_t n;
    if (!rs_mul2(count, size, &n)) {
        rs_fail(ctx, "out of memory");
        return NULL;
    }
    return rs_malloc(ctx, n ? n : 1);
}

void fltp_mix_row(uint8_t *dst, const uint8_t *orig, const uint8_t *selrow, int n)
{
    for (int x = 0; x < n; x++, dst += 4, orig += 4, selrow += 4) {
        unsigned a = selrow[0];
        if (a == 255)
            continue;
        if (a == 0) {
            memcpy(dst, orig, 4);
            continue;
        }
        for (int c = 0; c < 4; c++)
            dst[c] = (uint8_t)((orig[c] * (255u - a) + dst[c] * a + 127u) / 255u);
    }
}

int fltp_rows(RsCtx *ctx, RsImage *img, const RsImage *sel, FltpRowFn fn, const void *p)
{
    uint8_t *save = NULL;
    if (sel && !(save = fltp_alloc(ctx, (size_t)img->w, 4)))
        return RS_ERR;
    int rc = RS_OK;
    for (int y = 0; y < img->h; y++) {
        uint8_t *row = rs_px(img, 0, y);
        if (save)
            memcpy(save, row, (size_t)img->w * 4);
        fn(p, row, img->w, y);
        if (save)
            fltp_mix_row(row, save, rs_px(sel, 0, y), img->w);
        if ((rc = rs_tick(ctx, (uint64_t)img->w)) != RS_OK)
            break;
    }
    rs_free(ctx, save);
    return rc;
}

int fltp_sel_save(RsCtx *ctx, const RsImage *img, const RsImage *sel, RsImage **orig)
{
    *orig = NULL;
    if (!sel)
        return RS_OK;
    *orig = rs_image_clone(ctx, img);
    return *orig ? RS_OK : RS_ERR;
}

int fltp_sel_apply(RsCtx *ctx, RsImage *img, RsImage *orig, const RsImage *sel, int rc)
{
    if (orig && rc == RS_OK)
        for (int y = 0; y < img->h; y++)
            fltp_mix_row(rs_px(img, 0, y), rs_px(orig, 0, y), rs_px(sel, 0, y), img->w);
    rs_image_free(ctx, orig);
    return rc;
}

bool fltp_opaque(const RsImage *img)
{
    for (int y = 0; y < img->h; y++) {
        const uint8_t *p = rs_px(img, 0, y);
        uint32_t acc[4] = {~0u, ~0u, ~0u, ~0u}, v;
        int x = 0;
        for (; x + 4 <= img->w; x += 4)
            for (int k = 0; k < 4; k++) {
                memcpy(&v, p + 4 * (x + k), 4);
                acc[k] &= v;
            }
        for (; x < img->w; x++) {
            memcpy(&v, p + 4 * x, 4);
            acc[0] &= v;
        }
        uint32_t all = acc[0] & acc[1] & acc[2] & acc[3];
        const uint8_t *b = (const uint8_t *)&all;
        if (b[3] != 255) /* byte 3 of each pixel is alpha, whatever the endianness */
            return false;
    }
    return true;
}

double fltp_srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

double fltp_linear_to_srgb(double l)
{
    return l <= 0.0031308 ? 12.92 * l : 1.055 * pow(l, 1.0 / 2.4) - 0.055;
}

/* HSL after imaging.md 1.5 (the usual hexcone formulas), hue as turns. */
void fltp_rgb_to_hsl(double r, double g, double b, double *h, double *s, double *l)
{
    double mx = fmax(r, fmax(g, b)), mn = fmin(r, fmin(g, b)), c = mx - mn;
    *l = (mx + mn) / 2;
    if (c <= 0) {
        *h = 0;
        *s = 0;
        return;
    }
    *s = c / (1 - fabs(2 * *l - 1));
    double hh;
    if (mx == r)
        hh = fmod((g - b) / c, 6.0);
    else if (mx == g)
        hh = (b - r) / c + 2;
    else
        hh = (r - g) / c + 4;
    if (hh < 0)
        hh += 6;
    *h = hh / 6;
}

void fltp_hsl_to_rgb(double h, double s, double l, double *r, double *g, double *b)
{
    double c = (1 - fabs(2 * l - 1)) * s;
    double hp = (h - floor(h)) * 6;
    double x = c * (1 - fabs(fmod(hp, 2.0) - 1));
    double m = l - c / 2, r1 = 0, g1 = 0, b1 = 0;
    switch ((int)hp) {
    case 0: r1 = c; g1 = x; break;
    case 1: r1 = x; g1 = c; break;
    case 2: g1 = c; b1 = x; break;
    case 3: g1 = x; b1 = c; break;
    case 4: r1 = x; b1 = c; break;
    default: r1 = c; b1 = x; break;
    }
    *r = r1 + m;
    *g = g1 + m;
    *b = b1 + m;
}

/* {====== Row cache ======} */

void fltp_fill_rgba(const FltpRows *rc, const uint8_t *src, void *dst)
{
    uint8_t *d = dst;
    int w = rc->img->w, px = rc->px;
    memcpy(d + (size_t)px * 4, src, (size_t)w * 4);
    for (int j = 1; j <= px; j++) {
        memcpy(d + (size_t)(px - j) * 4, src + 4 * flt_edge_index(-j, w, rc->edge), 4);
        memcpy(d + (size_t)(px + w - 1 + j) * 4, src + 4 * flt_edge_index(w - 1 + j, w, rc->edge),
               4);
    }
}

int fltp_rows_init(RsCtx *ctx, FltpRows *rc, const RsImage *img, int R, int px, FltEdge edge,
                   size_t elem, FltpFillFn fill, const void *job)
{
    memset(rc, 0, sizeof *rc);
    rc->img = img;
    rc->edge = edge;
    rc->R = R;
    rc->px = px;
    rc->elem = fill ? elem : 4;
    rc->fill = fill ? fill : fltp_fill_rgba;
    rc->job = job;
    rc->rowbytes = ((size_t)img->w + 2 * (size_t)px) * rc->elem;
    int h = img->h;
    rc->lo = h < R + 1 ? h : R + 1;
    rc->hi = h - 1 - R > rc->lo ? h - 1 - R : rc->lo;
    size_t ncache = (size_t)rc->lo + (size_t)(h - rc->hi), nring = 2 * (size_t)R + 1;
    rc->cache = fltp_alloc(ctx, ncache, rc->rowbytes);
    rc->ring = rc->cache ? fltp_alloc(ctx, nring, rc->rowbytes) : NULL;
    rc->tag = rc->ring ? fltp_alloc(ctx, nring, sizeof(int)) : NULL;
    if (!rc->tag) {
        fltp_rows_free(ctx, rc);
        return RS_ERR;
    }
    for (size_t i = 0; i < nring; i++)
        rc->tag[i] = -1;
    for (int m = 0; m < rc->lo; m++)
        rc->fill(rc, rs_px(img, 0, m), rc->cache + (size_t)m * rc->rowbytes);
    for (int m = rc->hi; m < h; m++)
        rc->fill(rc, rs_px(img, 0, m), rc->cache + (size_t)(rc->lo + m - rc->hi) * rc->rowbytes);
    return RS_OK;
}

const void *fltp_rows_get(FltpRows *rc, int j)
{
    int m = flt_edge_index(j, rc->img->h, rc->edge);
    if (m < rc->lo)
        return rc->cache + (size_t)m * rc->rowbytes;
    if (m >= rc->hi)
        return rc->cache + (size_t)(rc->lo + m - rc->hi) * rc->rowbytes;
    int slot = m % (2 * rc->R + 1);
    uint8_t *d = rc->ring + (size_t)slot * rc->rowbytes;
    if (rc->tag[slot] != m) {
        rc->fill(rc, rs_px(rc->img, 0, m), d);
        rc->tag[slot] = m;
    }
    return d;
}

void fltp_rows_free(RsCtx *ctx, FltpRows *rc)
{
    rs_free(ctx, rc->cache);
    rs_free(ctx, rc->ring);
    rs_free(ctx, rc->tag);
    rc->cache = rc->ring = NULL;
    rc->tag = NULL;
}

/* {====== Bilinear sampling ======} */

void fltp_sample(const RsImage *img, double sx, double sy, FltEdge edge, double out[4])
{
    double u = sx - 0.5, v = sy - 0.5;
    double fu = floor(u), fv = floor(v);
    /* keep the index arithmetic in int range for far-away points */
    fu = fu < -1e8 ? -1e8 : fu > 1e8 ? 1e8 : fu;
    fv = fv < -1e8 ? -1e8 : fv > 1e8 ? 1e8 : fv;
    double ax = u - fu, ay = v - fv;
    ax = ax < 0 ? 0 : ax > 1 ? 1 : ax;
    ay = ay < 0 ? 0 : ay > 1 ? 1 : ay;
    int x0 = (int)fu, y0 = (int)fv;
    int xs[2] = {flt_edge_index(x0, img->w, edge), flt_edge_index(x0 + 1, img->w, edge)};
    int ys[2] = {flt_edge_index(y0, img->h, edge), flt_edge_index(y0 + 1, img->h, edge)};
    double wts[4] = {(1 - ax) * (1 - ay), ax * (1 - ay), (1 - ax) * ay, ax * ay};
    out[0] = out[1] = out[2] = out[3] = 0;
    for (int k = 0; k < 4; k++) {
        const uint8_t *p = rs_px(img, xs[k & 1], ys[k >> 1]);
        double a = p[3] * wts[k];
        out[0] += p[0] * a;
        out[1] += p[1] * a;
        out[2] += p[2] * a;
        out[3] += a;
    }
    out[0] /= 255;
    out[1] /= 255;
    out[2] /= 255;
}

void fltp_store_premul(const double v[4], uint8_t *px)
{
    double a = v[3];
    px[3] = fltp_u8(a);
    for (int c = 0; c < 3; c++)
        px[c] = a > 0 ? fltp_u8(v[c] * 255 / a) : 0;
}
