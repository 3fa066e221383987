/* filter: edge modes, general convolution, sharpen, unsharp mask, emboss,
 * edge detection and motion blur (see filter.h). The blurs are in
 * filter_blur.c, the rank filters in filter_rank.c, the edge index of every
 * filter in flt_priv.c.
 *
 * flt_convolve has two paths with the same results: kernels with integer
 * weights, an integer divisor and an integer bias (sharpen, emboss, edge
 * kernels) run in exact integer arithmetic (16-bit lanes with SSE2 when the
 * sums fit); others run in double precision. Both read the original rows
 * through the row cache of flt_priv.h and write each output row in place. */
#include "filter.h"

#include "adjust.h"
#include "flt_priv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#if defined(__SSE2__) && !defined(GFX_NO_SIMD)
#include <emmintrin.h>
#define FLT_SSE2 1
#endif

/* {====== Edge modes ======} */

static const char *const edge_names[FLT_EDGE_COUNT] = {"clamp", "wrap", "mirror"};

const char *flt_edge_name(FltEdge e)
{
    return (int)e >= 0 && e < FLT_EDGE_COUNT ? edge_names[e] : "?";
}

int flt_edge_parse(const char *name)
{
    for (int i = 0; i < FLT_EDGE_COUNT; i++)
        if (strcmp(name, edge_names[i]) == 0)
            return i;
    return -1;
}

/* {====== Kernel checks ======} */

void flt_kernel_init(FltKernel *k, int w, int h, const double *weights)
{
    k->w = w;
    k->h = h;
    k->k = weights;
    k->divisor = 0;
    k->bias = 0;
    k->alpha = FLT_ALPHA_KEEP;
}

static int kernel_check(RsCtx *ctx, const FltKernel *k)
{
    const char *op = "convolve";
    if (k->w < 1 || k->h < 1 || k->w > FLT_KERNEL_MAX || k->h > FLT_KERNEL_MAX ||
        k->w % 2 == 0 || k->h % 2 == 0)
        return rs_fail(ctx, "convolve: kernel size %dx%d must be odd and at most %d", k->w, k->h,
                       FLT_KERNEL_MAX);
    if (!k->k)
        return rs_fail(ctx, "convolve: no kernel weights");
    for (int i = 0; i < k->w * k->h; i++)
        if (!isfinite(k->k[i]))
            return rs_fail(ctx, "convolve: kernel weight %d is not a finite number", i);
    if (!isfinite(k->divisor))
        return rs_fail(ctx, "convolve: divisor is not a finite number");
    if (fltp_range(ctx, op, "bias", k->bias, -255, 255))
        return RS_ERR;
    if (k->alpha != FLT_ALPHA_KEEP && k->alpha != FLT_ALPHA_PREMUL)
        return rs_fail(ctx, "convolve: unknown alpha mode %d", (int)k->alpha);
    return RS_OK;
}

/* The effective divisor: as given, or the weight sum, or 1. */
static double kernel_divisor(const FltKernel *k)
{
    if (k->divisor != 0)
        return k->divisor;
    double s = 0;
    for (int i = 0; i < k->w * k->h; i++)
        s += k->k[i];
    return s != 0 ? s : 1;
}

/* {====== Integer path ======} */

#define TAPS_MAX (FLT_KERNEL_MAX * FLT_KERNEL_MAX)

typedef struct IntConv {
    int n;                /* nonzero taps */
    int dy[TAPS_MAX];     /* row offset + R (index into the fetched rows) */
    int off[TAPS_MAX];    /* byte offset in the padded row: 4*(dx + px) */
    int16_t w[TAPS_MAX];  /* weights */
    int div;              /* integer divisor >= 1 */
    int bias;             /* integer bias, added as bias*div to the sum */
    bool small;           /* sum |w|*255 + |bias*div| fits int16 */
} IntConv;

/* Fill ic if the kernel is integral; returns false otherwise. */
static bool int_kernel(const FltKernel *k, double div, IntConv *ic)
{
    if (div != floor(div) || div < 1 || div > 1 << 20 || k->bias != floor(k->bias))
        return false;
    long sum = 0;
    ic->n = 0;
    for (int y = 0; y < k->h; y++)
        for (int x = 0; x < k->w; x++) {
            double v = k->k[y * k->w + x];
            if (v != floor(v) || fabs(v) > 4096)
                return false;
            if (v == 0)
                continue;
            ic->dy[ic->n] = y;
            ic->off[ic->n] = 4 * x;
            ic->w[ic->n++] = (int16_t)v;
            sum += labs((long)v);
        }
    ic->div = (int)div;
    ic->bias = (int)k->bias;
    ic->small = sum * 255 + labs((long)ic->bias * ic->div) <= 32767 && ic->div == 1;
    return true;
}

/* One output row of the integer path: n = 4*w values into out. */
static void int_row(const IntConv *ic, const uint8_t *const *rows, uint8_t *out, int n)
{
    int i = 0;
#if FLT_SSE2
    if (ic->small) {
        const __m128i zero = _mm_setzero_si128(), b = _mm_set1_epi16((short)ic->bias);
        for (; i + 16 <= n; i += 16) {
            __m128i lo = b, hi = b;
            for (int t = 0; t < ic->n; t++) {
                __m128i v = _mm_loadu_si128((const __m128i *)(rows[ic->dy[t]] + ic->off[t] + i));
                __m128i w = _mm_set1_epi16(ic->w[t]);
                lo = _mm_add_epi16(lo, _mm_mullo_epi16(_mm_unpacklo_epi8(v, zero), w));
                hi = _mm_add_epi16(hi, _mm_mullo_epi16(_mm_unpackhi_epi8(v, zero), w));
            }
            _mm_storeu_si128((__m128i *)(out + i), _mm_packus_epi16(lo, hi));
        }
    }
#endif
    for (; i < n; i++) {
        int32_t acc = ic->bias * ic->div;
        for (int t = 0; t < ic->n; t++)
            acc += ic->w[t] * rows[ic->dy[t]][ic->off[t] + i];
        int v = acc <= 0 ? 0 : (int)((2 * (int64_t)acc + ic->div) / (2 * ic->div));
        out[i] = (uint8_t)(v > 255 ? 255 : v);
    }
}

/* Write the R, G, B of n pixels from src over dst, keeping dst's alpha. */
static void store_rgb(uint8_t *dst, const uint8_t *src, int npx)
{
    for (int x = 0; x < npx; x++, dst += 4, src += 4) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
    }
}

static int conv_int(RsCtx *ctx, RsImage *img, const FltKernel *k, const IntConv *ic, FltEdge edge)
{
    int R = k->h / 2, px = k->w / 2, n = 4 * img->w;
    FltpRows rc;
    uint8_t *out = fltp_alloc(ctx, (size_t)img->w, 4);
    if (!out || fltp_rows_init(ctx, &rc, img, R, px, edge, 4, NULL, NULL) != RS_OK) {
        rs_free(ctx, out);
        return RS_ERR;
    }
    const uint8_t *rows[FLT_KERNEL_MAX];
    int rc_ = RS_OK;
    for (int y = 0; y < img->h && rc_ == RS_OK; y++) {
        for (int j = 0; j < k->h; j++)
            rows[j] = fltp_rows_get(&rc, y + j - R);
        int_row(ic, rows, out, n);
        store_rgb(rs_px(img, 0, y), out, img->w);
        rc_ = rs_tick(ctx, (uint64_t)img->w * (uint64_t)ic->n);
    }
    fltp_rows_free(ctx, &rc);
    rs_free(ctx, out);
    return rc_;
}

/* {====== Double path ======} */

/* Padded float rows: straight R, G, B, A or premultiplied (c*a/255, a). */
static void fill_float(const FltpRows *rc, const uint8_t *src, void *dst)
{
    float *d = dst;
    bool premul = rc->job != NULL;
    int w = rc->img->w;
    for (int x = -rc->px; x < w + rc->px; x++) {
        const uint8_t *p = src + 4 * flt_edge_index(x, w, rc->edge);
        float *q = d + 4 * (size_t)(x + rc->px);
        float a = premul ? p[3] / 255.0f : 1.0f;
        q[0] = p[0] * a;
        q[1] = p[1] * a;
        q[2] = p[2] * a;
        q[3] = p[3];
    }
}

typedef struct DblConv {
    const FltKernel *k;
    double scale;   /* 1/divisor */
    bool premul;
    double *acc;    /* 4*w accumulators */
} DblConv;

static void dbl_row(const DblConv *dc, const float *const *rows, uint8_t *dst, int w)
{
    const FltKernel *k = dc->k;
    int n = 4 * w;
    for (int i = 0; i < n; i++)
        dc->acc[i] = 0;
    for (int j = 0; j < k->h; j++)
        for (int x = 0; x < k->w; x++) {
            double wt = k->k[j * k->w + x];
            const float *r = rows[j] + 4 * x;
            if (wt != 0)
                for (int i = 0; i < n; i++)
                    dc->acc[i] += wt * r[i];
        }
    for (int x = 0; x < w; x++, dst += 4) {
        const double *a = dc->acc + 4 * x;
        if (!dc->premul) {
            for (int c = 0; c < 3; c++)
                dst[c] = fltp_u8(a[c] * dc->scale + k->bias);
            continue;
        }
        double al = a[3] * dc->scale;
        dst[3] = fltp_u8(al);
        for (int c = 0; c < 3; c++)
            dst[c] = al > 0 ? fltp_u8(a[c] * dc->scale * 255 / al + k->bias) : 0;
    }
}

static int conv_double(RsCtx *ctx, RsImage *img, const FltKernel *k, double div, FltEdge edge)
{
    DblConv dc = {k, 1 / div, k->alpha == FLT_ALPHA_PREMUL, NULL};
    int R = k->h / 2, px = k->w / 2;
    FltpRows rc;
    dc.acc = fltp_alloc(ctx, (size_t)img->w * 4, sizeof(double));
    if (!dc.acc || fltp_rows_init(ctx, &rc, img, R, px, edge, 4 * sizeof(float), fill_float,
                                  dc.premul ? &dc : NULL) != RS_OK) {
        rs_free(ctx, dc.acc);
        return RS_ERR;
    }
    const float *rows[FLT_KERNEL_MAX];
    int rc_ = RS_OK;
    for (int y = 0; y < img->h && rc_ == RS_OK; y++) {
        for (int j = 0; j < k->h; j++)
            rows[j] = fltp_rows_get(&rc, y + j - R);
        dbl_row(&dc, rows, rs_px(img, 0, y), img->w);
        rc_ = rs_tick(ctx, (uint64_t)img->w * (uint64_t)(k->w * k->h));
    }
    fltp_rows_free(ctx, &rc);
    rs_free(ctx, dc.acc);
    return rc_;
}

int flt_convolve(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltKernel *k, FltEdge edge)
{
    if (fltp_check(ctx, "convolve", img, sel) || kernel_check(ctx, k) ||
        fltp_edge_ok(ctx, "convolve", edge))
        return RS_ERR;
    double div = kernel_divisor(k);
    IntConv *ic = rs_malloc(ctx, sizeof *ic);
    RsImage *orig;
    if (!ic || fltp_sel_save(ctx, img, sel, &orig) != RS_OK) {
        rs_free(ctx, ic);
        return RS_ERR;
    }
    int rc;
    if (k->alpha == FLT_ALPHA_KEEP && int_kernel(k, div, ic))
        rc = conv_int(ctx, img, k, ic, edge);
    else
        rc = conv_double(ctx, img, k, div, edge);
    rs_free(ctx, ic);
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

/* {====== Sharpen, emboss ======} */

int flt_sharpen(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, FltEdge edge)
{
    if (fltp_check(ctx, "sharpen", img, sel) ||
        fltp_range(ctx, "sharpen", "amount", amount, 0, 10))
        return RS_ERR;
    double a = amount;
    double w[9] = {0, -a, 0, -a, 1 + 4 * a, -a, 0, -a, 0};
    FltKernel k;
    flt_kernel_init(&k, 3, 3, w);
    k.divisor = 1;
    return flt_convolve(ctx, img, sel, &k, edge);
}

int flt_emboss(RsCtx *ctx, RsImage *img, const RsImage *sel, FltEdge edge)
{
    static const double w[9] = {-2, -1, 0, -1, 1, 1, 0, 1, 2};
    FltKernel k;
    flt_kernel_init(&k, 3, 3, w);
    k.divisor = 1;
    if (fltp_check(ctx, "emboss", img, sel) != RS_OK)
        return RS_ERR;
    return flt_convolve(ctx, img, sel, &k, edge);
}

/* {====== Unsharp mask ======} */

void flt_unsharp_defaults(FltUnsharp *p)
{
    p->amount = 1;
    p->radius = 1;
    p->threshold = 0;
}

static void unsharp_rows(RsImage *img, const RsImage *blur, const FltUnsharp *p)
{
    for (int y = 0; y < img->h; y++) {
        uint8_t *d = rs_px(img, 0, y);
        const uint8_t *b = rs_px(blur, 0, y);
        for (int x = 0; x < img->w; x++, d += 4, b += 4)
            for (int c = 0; c < 3; c++) {
                int diff = d[c] - b[c];
                if (abs(diff) > p->threshold)
                    d[c] = fltp_u8(d[c] + p->amount * diff);
            }
    }
}

int flt_unsharp(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltUnsharp *p, FltEdge edge)
{
    const char *op = "unsharp";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "amount", p->amount, 0, 10) ||
        fltp_range(ctx, op, "radius", p->radius, 0.1, 250) ||
        fltp_irange(ctx, op, "threshold", p->threshold, 0, 255) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    RsImage *blur = rs_image_clone(ctx, img), *orig;
    if (!blur)
        return RS_ERR;
    int rc = fltp_sel_save(ctx, img, sel, &orig);
    if (rc == RS_OK)
        rc = flt_gaussian(ctx, blur, NULL, p->radius, edge);
    if (rc == RS_OK)
        unsharp_rows(img, blur, p);
    rs_image_free(ctx, blur);
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

/* {====== Edge detection ======} */

/* Gradient magnitude (or |Laplacian|) of channel value v at byte i of the
 * three padded rows r0, r1, r2 (pixel stride 4). */
static int edge_value(FltEdgeOp op, const uint8_t *r0, const uint8_t *r1, const uint8_t *r2, int i)
{
    int l = i - 4, c = i, r = i + 4;
    if (op == FLT_LAPLACE4)
        return abs(r0[c] + r2[c] + r1[l] + r1[r] - 4 * r1[c]);
    if (op == FLT_LAPLACE8)
        return abs(r0[l] + r0[c] + r0[r] + r1[l] + r1[r] + r2[l] + r2[c] + r2[r] - 8 * r1[c]);
    int m = op == FLT_SOBEL ? 2 : 1;
    int gx = (r0[r] - r0[l]) + m * (r1[r] - r1[l]) + (r2[r] - r2[l]);
    int gy = (r2[l] - r0[l]) + m * (r2[c] - r0[c]) + (r2[r] - r0[r]);
    return (int)lrint(sqrt((double)(gx * gx + gy * gy)));
}

static int edges_3x3(RsCtx *ctx, RsImage *img, FltEdgeOp op, FltEdge edge)
{
    FltpRows rc;
    if (fltp_rows_init(ctx, &rc, img, 1, 1, edge, 4, NULL, NULL) != RS_OK)
        return RS_ERR;
    int rc_ = RS_OK;
    for (int y = 0; y < img->h && rc_ == RS_OK; y++) {
        const uint8_t *r0 = fltp_rows_get(&rc, y - 1), *r1 = fltp_rows_get(&rc, y);
        const uint8_t *r2 = fltp_rows_get(&rc, y + 1);
        uint8_t *d = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++)
            for (int c = 0; c < 3; c++) {
                int v = edge_value(op, r0, r1, r2, 4 * (x + 1) + c);
                d[4 * x + c] = (uint8_t)(v > 255 ? 255 : v);
            }
        rc_ = rs_tick(ctx, (uint64_t)img->w * 9);
    }
    fltp_rows_free(ctx, &rc);
    return rc_;
}

int flt_edge_op_parse(const char *name)
{
    static const char *const names[] = {"sobel", "prewitt", "laplace4", "laplace8", "canny"};
    for (int i = 0; i < 5; i++)
        if (strcmp(name, names[i]) == 0)
            return i;
    return strcmp(name, "laplace") == 0 ? FLT_LAPLACE4 : -1;
}

int flt_edges(RsCtx *ctx, RsImage *img, const RsImage *sel, FltEdgeOp op, FltEdge edge)
{
    if (fltp_check(ctx, "edges", img, sel) || fltp_edge_ok(ctx, "edges", edge))
        return RS_ERR;
    if ((int)op < FLT_SOBEL || op > FLT_CANNY)
        return rs_fail(ctx, "edges: unknown operator %d", (int)op);
    RsImage *orig;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    int rc = op == FLT_CANNY ? fltp_canny(ctx, img, edge) : edges_3x3(ctx, img, op, edge);
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

/* {====== Motion blur ======} */

static int motion_run(RsCtx *ctx, RsImage *img, const RsImage *src, double angle, double dist,
                      FltEdge edge)
{
    int ns = (int)floor(dist) + 1;
    double a = angle * M_PI / 180, dx = cos(a), dy = -sin(a);
    for (int y = 0; y < img->h; y++) {
        uint8_t *d = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++, d += 4) {
            double acc[4] = {0, 0, 0, 0}, s[4];
            for (int i = 0; i < ns; i++) {
                double t = i - (ns - 1) / 2.0;
                fltp_sample(src, x + 0.5 + t * dx, y + 0.5 + t * dy, edge, s);
                for (int c = 0; c < 4; c++)
                    acc[c] += s[c];
            }
            for (int c = 0; c < 4; c++)
                acc[c] /= ns;
            fltp_store_premul(acc, d);
        }
        if (rs_tick(ctx, (uint64_t)img->w * (uint64_t)ns) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

int flt_motion_blur(RsCtx *ctx, RsImage *img, const RsImage *sel, double angle, double distance,
                    FltEdge edge)
{
    const char *op = "motion_blur";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "angle", angle, -3600, 3600) ||
        fltp_range(ctx, op, "distance", distance, 0, 1000) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    if (distance < 1)
        return RS_OK;
    RsImage *src = rs_image_clone(ctx, img);
    if (!src)
        return RS_ERR;
    int rc = motion_run(ctx, img, src, angle, distance, edge);
    if (sel && rc == RS_OK)
        for (int y = 0; y < img->h; y++)
            fltp_mix_row(rs_px(img, 0, y), rs_px(src, 0, y), rs_px(sel, 0, y), img->w);
    rs_image_free(ctx, src);
    return rc;
}
