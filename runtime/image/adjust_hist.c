/* adjust_hist: histograms (numbers and a plot image), auto levels, auto
 * contrast and histogram equalization. Formulas are in adjust.h. */
#include "adjust.h"

#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* {====== Histogram ======} */

int adj_histogram(RsCtx *ctx, const RsImage *img, const RsImage *sel, AdjHistogram *out)
{
    if (fltp_check(ctx, "histogram", img, sel) != RS_OK)
        return RS_ERR;
    memset(out, 0, sizeof *out);
    for (int y = 0; y < img->h; y++) {
        const uint8_t *p = rs_px(img, 0, y);
        const uint8_t *s = sel ? rs_px(sel, 0, y) : NULL;
        for (int x = 0; x < img->w; x++, p += 4) {
            if (p[3] == 0 || (s && s[4 * x] == 0))
                continue;
            out->bin[ADJ_HIST_R][p[0]]++;
            out->bin[ADJ_HIST_G][p[1]]++;
            out->bin[ADJ_HIST_B][p[2]]++;
            out->bin[ADJ_HIST_A][p[3]]++;
            out->bin[ADJ_HIST_LUMA][(13933u * p[0] + 46871u * p[1] + 4732u * p[2] + 32768u) >> 16]++;
            out->count++;
        }
        if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

void adj_plot_defaults(AdjPlotOpts *o)
{
    o->w = 256;
    o->h = 128;
    o->rgb = true;
    o->luma = true;
    o->log = false;
}

/* Bar heights in pixels of channel c for every column of the plot. */
static void plot_heights(const AdjHistogram *hg, const AdjPlotOpts *o, int c, double mx,
                         int *out)
{
    for (int x = 0; x < o->w; x++) {
        uint64_t n = hg->bin[c][x * 256 / o->w];
        double v = o->log ? log1p((double)n) : (double)n;
        out[x] = mx > 0 ? (int)(v / mx * o->h + 0.5) : 0;
    }
}

/* The largest plotted value (after the log if any). */
static double plot_max(const AdjHistogram *hg, const AdjPlotOpts *o)
{
    double mx = 0;
    for (int c = 0; c < ADJ_HIST_N; c++) {
        if ((c < 3 && !o->rgb) || c == ADJ_HIST_A || (c == ADJ_HIST_LUMA && !o->luma))
            continue;
        for (int i = 0; i < 256; i++) {
            double v = o->log ? log1p((double)hg->bin[c][i]) : (double)hg->bin[c][i];
            mx = v > mx ? v : mx;
        }
    }
    return mx;
}

/* Draw the plot: each R/G/B bar multiplies white by its filter colour; the
 * top of the luma bar is a black line. */
static void plot_draw(RsImage *im, const AdjPlotOpts *o, int *const hts[4])
{
    static const uint8_t filt[3][3] = {{255, 115, 115}, {115, 255, 115}, {115, 115, 255}};
    for (int y = 0; y < o->h; y++) {
        uint8_t *p = rs_px(im, 0, y);
        int level = o->h - y; /* bar heights >= level cover this row */
        for (int x = 0; x < o->w; x++, p += 4) {
            unsigned c[3] = {255, 255, 255};
            for (int k = 0; o->rgb && k < 3; k++)
                if (hts[k][x] >= level)
                    for (int i = 0; i < 3; i++)
                        c[i] = (c[i] * filt[k][i] + 127) / 255;
            if (o->luma && hts[3][x] == level)
                c[0] = c[1] = c[2] = 0;
            p[0] = (uint8_t)c[0];
            p[1] = (uint8_t)c[1];
            p[2] = (uint8_t)c[2];
            p[3] = 255;
        }
    }
}

RsImage *adj_histogram_plot(RsCtx *ctx, const AdjHistogram *hg, const AdjPlotOpts *o)
{
    AdjPlotOpts d;
    if (!o) {
        adj_plot_defaults(&d);
        o = &d;
    }
    if (fltp_irange(ctx, "histogram_plot", "width", o->w, 64, 4096) ||
        fltp_irange(ctx, "histogram_plot", "height", o->h, 32, 4096))
        return NULL;
    RsImage *im = rs_image_new(ctx, o->w, o->h, NULL);
    int *h = fltp_alloc(ctx, (size_t)o->w * 4, sizeof(int));
    if (!im || !h) {
        rs_image_free(ctx, im);
        rs_free(ctx, h);
        return NULL;
    }
    double mx = plot_max(hg, o);
    int *hts[4] = {h, h + o->w, h + 2 * o->w, h + 3 * o->w};
    for (int c = 0; c < 3; c++)
        plot_heights(hg, o, c, mx, hts[c]);
    plot_heights(hg, o, ADJ_HIST_LUMA, mx, hts[3]);
    plot_draw(im, o, hts);
    rs_free(ctx, h);
    return im;
}

/* {====== Auto levels / auto contrast ======} */

/* Percentile bounds of a histogram: lo is the first value whose cumulative
 * count exceeds clip_low% of n, hi the last value with more than clip_high%
 * of n at or above it. Returns 0 if the range is empty (flat channel). */
static int hist_bounds(const uint64_t *bin, uint64_t n, double clip_low, double clip_high,
                       int *lo, int *hi)
{
    double tl = (double)n * clip_low / 100, th = (double)n * clip_high / 100;
    uint64_t acc = 0;
    *lo = 0;
    for (int v = 0; v < 256; v++) {
        acc += bin[v];
        if ((double)acc > tl) {
            *lo = v;
            break;
        }
    }
    acc = 0;
    *hi = 255;
    for (int v = 255; v >= 0; v--) {
        acc += bin[v];
        if ((double)acc > th) {
            *hi = v;
            break;
        }
    }
    return *hi > *lo;
}

/* lut = the linear stretch of lo..hi to 0..255, or the identity. */
static void stretch_lut(uint8_t *lut, int ok, int lo, int hi)
{
    for (int i = 0; i < 256; i++) {
        if (!ok) {
            lut[i] = (uint8_t)i;
            continue;
        }
        int num = (i - lo) * 255 * 2 + (hi - lo);
        lut[i] = i <= lo ? 0 : i >= hi ? 255 : (uint8_t)(num / (2 * (hi - lo)));
    }
}

static int auto_common(RsCtx *ctx, RsImage *img, const RsImage *sel, double clip_low,
                       double clip_high, bool joint, const char *op)
{
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "clip low", clip_low, 0, 50) ||
        fltp_range(ctx, op, "clip high", clip_high, 0, 50))
        return RS_ERR;
    AdjHistogram *hg = rs_malloc(ctx, sizeof *hg);
    if (!hg)
        return RS_ERR;
    int rc = adj_histogram(ctx, img, sel, hg);
    uint8_t lut[3][256];
    if (rc == RS_OK && joint) {
        uint64_t sum[256];
        for (int v = 0; v < 256; v++)
            sum[v] = hg->bin[0][v] + hg->bin[1][v] + hg->bin[2][v];
        int lo, hi, ok = hist_bounds(sum, 3 * hg->count, clip_low, clip_high, &lo, &hi);
        for (int c = 0; c < 3; c++)
            stretch_lut(lut[c], ok, lo, hi);
    } else if (rc == RS_OK) {
        for (int c = 0; c < 3; c++) {
            int lo, hi, ok = hist_bounds(hg->bin[c], hg->count, clip_low, clip_high, &lo, &hi);
            stretch_lut(lut[c], ok, lo, hi);
        }
    }
    rs_free(ctx, hg);
    return rc == RS_OK ? adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, op) : rc;
}

int adj_auto_levels(RsCtx *ctx, RsImage *img, const RsImage *sel, double clip_low,
                    double clip_high)
{
    return auto_common(ctx, img, sel, clip_low, clip_high, false, "auto_levels");
}

int adj_auto_contrast(RsCtx *ctx, RsImage *img, const RsImage *sel, double clip_low,
                      double clip_high)
{
    return auto_common(ctx, img, sel, clip_low, clip_high, true, "auto_contrast");
}

/* {====== Equalization ======} */

static void equalize_lut(const uint64_t *bin, uint8_t *lut)
{
    uint64_t n = 0, cmin = 0, acc = 0;
    for (int v = 0; v < 256; v++)
        n += bin[v];
    for (int v = 0; v < 256 && !cmin; v++)
        cmin = bin[v];
    for (int v = 0; v < 256; v++) {
        acc += bin[v];
        if (n <= cmin) {
            lut[v] = (uint8_t)v; /* one value (or none): nothing to spread */
            continue;
        }
        uint64_t num = acc > cmin ? acc - cmin : 0, den = n - cmin;
        lut[v] = (uint8_t)((num * 510 + den) / (2 * den));
    }
}

int adj_equalize(RsCtx *ctx, RsImage *img, const RsImage *sel, bool joint)
{
    if (fltp_check(ctx, "equalize", img, sel) != RS_OK)
        return RS_ERR;
    AdjHistogram *hg = rs_malloc(ctx, sizeof *hg);
    if (!hg)
        return RS_ERR;
    int rc = adj_histogram(ctx, img, sel, hg);
    uint8_t lut[3][256];
    if (rc == RS_OK && joint) {
        uint64_t sum[256];
        for (int v = 0; v < 256; v++)
            sum[v] = hg->bin[0][v] + hg->bin[1][v] + hg->bin[2][v];
        equalize_lut(sum, lut[0]);
        memcpy(lut[1], lut[0], 256);
        memcpy(lut[2], lut[0], 256);
    } else if (rc == RS_OK) {
        for (int c = 0; c < 3; c++)
            equalize_lut(hg->bin[c], lut[c]);
    }
    rs_free(ctx, hg);
    return rc == RS_OK ? adj_apply_lut(ctx, img, sel, (const uint8_t(*)[256])lut, "equalize") : rc;
}
