/* compare: differing pixels under a colour threshold, shift tolerance and
 * anti-aliasing, MAE, PSNR, SSIM, the difference image, animations frame by
 * frame (see compare.h). */
#include "compare.h"

#include "codec/load.h"
#include "core/confine.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cmp_opts_init(CmpOpts *o)
{
    memset(o, 0, sizeof *o);
    o->threshold = 0.1;
}

void cmp_limits_init(CmpLimits *l)
{
    memset(l, 0, sizeof *l);
    l->max_diff = 0;
    l->max_diff_ratio = -1;
    l->max_mae = -1;
    l->min_psnr = -1;
    l->min_ssim = -1;
    l->delays = true;
}

/* {====== Colour distance (pixelmatch's YIQ) ======} */

static uint32_t word_at(const uint8_t *p)
{
    uint32_t w;
    memcpy(&w, p, 4);
    return w;
}

/* Channel c with alpha a (0..255) composited over white. */
static double over_white(int c, int a)
{
    return 255.0 + (c - 255.0) * (a / 255.0);
}

static double luma_y(double r, double g, double b)
{
    return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}

static void composite(const uint8_t *p, double *r, double *g, double *b)
{
    if (p[3] == 255) {
        *r = p[0], *g = p[1], *b = p[2];
    } else {
        *r = over_white(p[0], p[3]);
        *g = over_white(p[1], p[3]);
        *b = over_white(p[2], p[3]);
    }
}

double cmp_yiq_delta(const uint8_t *p, const uint8_t *q)
{
    if (word_at(p) == word_at(q))
        return 0;
    double r1, g1, b1, r2, g2, b2;
    composite(p, &r1, &g1, &b1);
    composite(q, &r2, &g2, &b2);
    double y1 = luma_y(r1, g1, b1), y2 = luma_y(r2, g2, b2), y = y1 - y2;
    double i = (r1 * 0.59597799 - g1 * 0.27417610 - b1 * 0.32180189) -
               (r2 * 0.59597799 - g2 * 0.27417610 - b2 * 0.32180189);
    double q2 = (r1 * 0.21147017 - g1 * 0.52261711 + b1 * 0.31114694) -
                (r2 * 0.21147017 - g2 * 0.52261711 + b2 * 0.31114694);
    double d = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q2 * q2;
    return y1 > y2 ? -d : d;
}

/* Brightness difference of two pixels (the anti-aliasing test's measure). */
static double bright_delta(const uint8_t *p, const uint8_t *q)
{
    if (word_at(p) == word_at(q))
        return 0;
    double r1, g1, b1, r2, g2, b2;
    composite(p, &r1, &g1, &b1);
    composite(q, &r2, &g2, &b2);
    return luma_y(r1, g1, b1) - luma_y(r2, g2, b2);
}

/* {====== Anti-aliasing (Vysniauskas 2009, as in pixelmatch) ======} */

static bool on_border(const RsImage *im, int x, int y)
{
    return x == 0 || y == 0 || x == im->w - 1 || y == im->h - 1;
}

/* At least three of the pixel's eight neighbours equal it (border pixels
 * count one neighbour already). */
static bool many_siblings(const RsImage *im, int x1, int y1)
{
    uint32_t c = word_at(rs_px(im, x1, y1));
    int zeroes = on_border(im, x1, y1);
    for (int y = y1 - 1; y <= y1 + 1; y++)
        for (int x = x1 - 1; x <= x1 + 1; x++) {
            if ((x == x1 && y == y1) || x < 0 || y < 0 || x >= im->w || y >= im->h)
                continue;
            if (word_at(rs_px(im, x, y)) == c && ++zeroes > 2)
                return true;
        }
    return false;
}

/* Whether the pixel (x1, y1) of im looks like an anti-aliased edge pixel,
 * other being the image it is compared with. */
static bool antialiased(const RsImage *im, int x1, int y1, const RsImage *other)
{
    const uint8_t *c = rs_px(im, x1, y1);
    int zeroes = on_border(im, x1, y1);
    double lo = 0, hi = 0;
    int lox = 0, loy = 0, hix = 0, hiy = 0;
    for (int y = y1 - 1; y <= y1 + 1; y++)
        for (int x = x1 - 1; x <= x1 + 1; x++) {
            if ((x == x1 && y == y1) || x < 0 || y < 0 || x >= im->w || y >= im->h)
                continue;
            double d = bright_delta(c, rs_px(im, x, y));
            if (d == 0) {
                if (++zeroes > 2)
                    return false;
            } else if (d < lo) {
                lo = d, lox = x, loy = y;
            } else if (d > hi) {
                hi = d, hix = x, hiy = y;
            }
        }
    if (lo == 0 || hi == 0)
        return false;
    return (many_siblings(im, lox, loy) && many_siblings(other, lox, loy)) ||
           (many_siblings(im, hix, hiy) && many_siblings(other, hix, hiy));
}

/* {====== The comparison pass ======} */

typedef struct Pass {
    const RsImage *a, *b;
    const CmpOpts *o;
    double maxd;           /* 35215 * threshold^2 */
    int x0, y0, x1, y1;    /* the compared rectangle, x1/y1 exclusive */
    uint32_t color;        /* the colour of colour mode, as a word */
    uint64_t abs_sum[4];
    uint64_t sq_sum[4];
    int cx0, cy0, cx1, cy1;/* bounding box of changed pixels (inclusive), cx0 > cx1 if none */
    CmpResult *r;
    /* colour mode: whether a pixel value has the colour, remembered by value
     * (pictures hold few distinct values) */
    uint32_t ckey[64];
    uint8_t cval[64];      /* 0 unknown, 1 no, 2 yes */
    /* the difference image's red and yellow pixels, painted after the pass
     * (only when something differs): index * 2 + (1 for anti-aliased) */
    RsCtx *ctx;
    uint64_t *marks;
    size_t nmarks, cap_marks;
    bool oom;
} Pass;

static const uint8_t RED[4] = {255, 0, 0, 255}, YELLOW[4] = {255, 255, 0, 255};

static bool masked_in(const Pass *s, int x, int y)
{
    if (!s->o->mask)
        return true;
    const uint8_t *m = rs_px(s->o->mask, x, y);
    return m[3] != 0 && (m[0] | m[1] | m[2]) != 0;
}

static bool has_color(Pass *s, const uint8_t *p)
{
    uint32_t w = word_at(p);
    if (w == s->color)
        return true;
    unsigned k = (w * 2654435761u) >> 26;
    if (s->cval[k] && s->ckey[k] == w)
        return s->cval[k] == 2;
    bool in = fabs(cmp_yiq_delta(p, s->o->color)) <= s->maxd;
    s->ckey[k] = w;
    s->cval[k] = in ? 2 : 1;
    return in;
}

/* Some pixel of `in` within the shift of (x, y) matches p (colour mode: has
 * the colour). */
static bool match_near(Pass *s, const uint8_t *p, const RsImage *in, int x, int y)
{
    int n = s->o->shift;
    int ya = y - n < 0 ? 0 : y - n, yb = y + n >= in->h ? in->h - 1 : y + n;
    int xa = x - n < 0 ? 0 : x - n, xb = x + n >= in->w ? in->w - 1 : x + n;
    for (int j = ya; j <= yb; j++)
        for (int i = xa; i <= xb; i++) {
            const uint8_t *q = rs_px(in, i, j);
            if (s->o->has_color ? has_color(s, q) : fabs(cmp_yiq_delta(p, q)) <= s->maxd)
                return true;
        }
    return false;
}

static void paint(Pass *s, int x, int y, bool aa)
{
    if (!s->o->want_diff || s->oom)
        return;
    if (s->nmarks == s->cap_marks &&
        rs_grow(s->ctx, (void **)&s->marks, &s->cap_marks, s->nmarks + 1, sizeof *s->marks) != RS_OK) {
        s->oom = true;
        return;
    }
    s->marks[s->nmarks++] = ((uint64_t)y * (uint64_t)s->a->w + (uint64_t)x) * 2 + aa;
}

static void count_diff(Pass *s, int x, int y)
{
    CmpResult *r = s->r;
    if (r->differing++ == 0) {
        r->bx = x, r->by = y, r->bw = 1, r->bh = 1;
    } else {
        int x1 = r->bx + r->bw, y1 = r->by + r->bh;
        if (x < r->bx) r->bx = x;
        if (y < r->by) r->by = y;
        if (x + 1 > x1) x1 = x + 1;
        if (y + 1 > y1) y1 = y + 1;
        r->bw = x1 - r->bx, r->bh = y1 - r->by;
    }
    paint(s, x, y, false);
}

static void add_error(Pass *s, const uint8_t *p, const uint8_t *q, int x, int y)
{
    for (int k = 0; k < 4; k++) {
        int d = p[k] > q[k] ? p[k] - q[k] : q[k] - p[k];
        s->abs_sum[k] += (uint64_t)d;
        s->sq_sum[k] += (uint64_t)(d * d);
        if (d > s->r->max_delta)
            s->r->max_delta = d;
    }
    s->r->changed++;
    if (x < s->cx0) s->cx0 = x;
    if (x > s->cx1) s->cx1 = x;
    if (y < s->cy0) s->cy0 = y;
    if (y > s->cy1) s->cy1 = y;
}

/* A pixel that changed, in the ordinary mode. */
static void judge_pixel(Pass *s, int x, int y, const uint8_t *p, const uint8_t *q)
{
    add_error(s, p, q, x, y);
    if (fabs(cmp_yiq_delta(p, q)) <= s->maxd)
        return;
    if (s->o->shift > 0 && match_near(s, p, s->b, x, y) && match_near(s, q, s->a, x, y)) {
        s->r->shifted++;
        return;
    }
    if (!s->o->include_aa && (antialiased(s->a, x, y, s->b) || antialiased(s->b, x, y, s->a))) {
        s->r->antialiased++;
        paint(s, x, y, true);
        return;
    }
    count_diff(s, x, y);
}

/* A pixel where at least one image has the colour, in colour mode. */
static void judge_shape(Pass *s, int x, int y, const uint8_t *p, const uint8_t *q, bool ia,
                        bool ib)
{
    s->r->pixels++;
    if (word_at(p) != word_at(q))
        add_error(s, p, q, x, y);
    if (ia == ib)
        return;
    const RsImage *other = ia ? s->b : s->a;
    if (s->o->shift > 0 && match_near(s, NULL, other, x, y)) {
        s->r->shifted++;
        return;
    }
    count_diff(s, x, y);
}

/* A row in colour mode. Pictures come in runs of equal pixels, so the
 * colour test of the last value is reused; a row equal in both images only
 * counts its pixels of the colour. */
static void shape_row(Pass *s, int y, const uint8_t *pa, const uint8_t *pb, bool same)
{
    uint32_t lw = 0, lq = 0;
    bool lin = false, lqin = false, have = false, haveq = false;
    if (same && !s->o->mask) {
        for (int x = s->x0; x < s->x1;) {
            uint32_t w = word_at(pa + 4 * x);
            int run = x + 1;
            while (run < s->x1 && word_at(pa + 4 * run) == w)
                run++;
            if (has_color(s, pa + 4 * x))
                s->r->pixels += run - x;
            x = run;
        }
        return;
    }
    for (int x = s->x0; x < s->x1; x++) {
        const uint8_t *p = pa + 4 * x, *q = pb + 4 * x;
        uint32_t w = word_at(p), v = word_at(q);
        if (!have || w != lw)
            lw = w, lin = has_color(s, p), have = true;
        if (s->o->mask && !masked_in(s, x, y))
            continue;
        if (same) {
            s->r->pixels += lin;
            continue;
        }
        bool ib = lin;
        if (v != w) {
            if (!haveq || v != lq)
                lq = v, lqin = has_color(s, q), haveq = true;
            ib = lqin;
        }
        if (lin || ib)
            judge_shape(s, x, y, p, q, lin, ib);
    }
}

static void pass_row(Pass *s, int y)
{
    const uint8_t *pa = rs_px(s->a, 0, y), *pb = rs_px(s->b, 0, y);
    size_t off = (size_t)s->x0 * 4, len = (size_t)(s->x1 - s->x0) * 4;
    bool same = memcmp(pa + off, pb + off, len) == 0;
    if (s->o->has_color) {
        shape_row(s, y, pa, pb, same);
        return;
    }
    if (same && !s->o->mask) {
        s->r->pixels += s->x1 - s->x0;
        return;
    }
    for (int x = s->x0; x < s->x1; x++) {
        const uint8_t *p = pa + 4 * x, *q = pb + 4 * x;
        if (s->o->mask && !masked_in(s, x, y))
            continue;
        s->r->pixels++;
        if (word_at(p) != word_at(q))
            judge_pixel(s, x, y, p, q);
    }
}

/* {====== The difference image ======} */

/* A gray copy of a faded to a tenth (pixelmatch's alpha 0.1), differing
 * pixels red, anti-aliased ones yellow. */
static RsImage *faded_copy(RsCtx *ctx, const RsImage *a)
{
    RsImage *d = rs_image_new(ctx, a->w, a->h, NULL);
    if (!d)
        return NULL;
    for (int y = 0; y < a->h; y++) {
        const uint8_t *p = rs_px(a, 0, y);
        uint8_t *o = rs_px(d, 0, y);
        uint32_t last = 0, grey = 0;
        bool have = false;
        for (int x = 0; x < a->w; x++, p += 4, o += 4) {
            uint32_t w = word_at(p);
            if (!have || w != last) {   /* runs of one colour are common */
                double v = 255.0 + (luma_y(p[0], p[1], p[2]) - 255.0) * (0.1 * p[3] / 255.0);
                int g = (int)floor(v + 0.5);
                uint8_t c = (uint8_t)(g < 0 ? 0 : g > 255 ? 255 : g);
                const uint8_t px[4] = {c, c, c, 255};
                grey = word_at(px);
                last = w, have = true;
            }
            memcpy(o, &grey, 4);
        }
    }
    return d;
}

/* {====== SSIM ======} */

enum { SSIM_R = 5 };

typedef struct Ssim {
    int r;                 /* window radius (5, or less for small images) */
    double g[2 * SSIM_R + 1];
    int x0, y0, x1, y1;    /* valid window centres, inclusive */
} Ssim;

static void ssim_setup(Ssim *w, const Pass *s)
{
    int rw = s->x1 - s->x0, rh = s->y1 - s->y0, m = rw < rh ? rw : rh;
    w->r = (m - 1) / 2 < SSIM_R ? (m - 1) / 2 : SSIM_R;
    double sum = 0;
    for (int k = -w->r; k <= w->r; k++)
        sum += w->g[k + w->r] = exp(-(double)(k * k) / (2 * 1.5 * 1.5));
    for (int k = 0; k <= 2 * w->r; k++)
        w->g[k] /= sum;
    w->x0 = s->x0 + w->r, w->x1 = s->x1 - 1 - w->r;
    w->y0 = s->y0 + w->r, w->y1 = s->y1 - 1 - w->r;
}

static double pixel_luma(const uint8_t *p)
{
    double r, g, b;
    composite(p, &r, &g, &b);
    return 0.299 * r + 0.587 * g + 0.114 * b;
}

/* Whether a window centre takes part (mask and colour confine it). */
static bool centre_in(Pass *s, int x, int y)
{
    if (!masked_in(s, x, y))
        return false;
    return !s->o->has_color || has_color(s, rs_px(s->a, x, y)) || has_color(s, rs_px(s->b, x, y));
}

/* The five horizontally filtered quantities of input row y for centres
 * cx0..cx1: mean of a, of b, of a^2, of b^2, of ab. */
static void ssim_hrow(Pass *s, const Ssim *w, int y, int cx0, int cx1, double *row,
                      double *la, double *lb)
{
    int n = cx1 - cx0 + 1, in0 = cx0 - w->r, nin = n + 2 * w->r;
    for (int i = 0; i < nin; i++) {
        la[i] = pixel_luma(rs_px(s->a, in0 + i, y));
        lb[i] = pixel_luma(rs_px(s->b, in0 + i, y));
    }
    for (int i = 0; i < n; i++) {
        double m[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k <= 2 * w->r; k++) {
            double g = w->g[k], u = la[i + k], v = lb[i + k];
            m[0] += g * u, m[1] += g * v;
            m[2] += g * (u * u), m[3] += g * (v * v), m[4] += g * (u * v);
        }
        for (int q = 0; q < 5; q++)
            row[q * n + i] = m[q];
    }
}

static double ssim_value(const double *m)
{
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    double ua = m[0], ub = m[1];
    double va = m[2] - ua * ua, vb = m[3] - ub * ub, cov = m[4] - ua * ub;
    return ((2 * ua * ub + c1) * (2 * cov + c2)) / ((ua * ua + ub * ub + c1) * (va + vb + c2));
}

/* The running SSIM sums. */
typedef struct SsimSum {
    int64_t near;          /* windows computed */
    double sum, lo;
} SsimSum;

/* The windows of one row of centres cy, cx0.. (n of them); the ring buf
 * holds the horizontally filtered rows, k = 2r + 1 of them. */
static void ssim_centres(Pass *s, const Ssim *w, const double *buf, int n, int cx0, int cy0,
                         int cy, bool plain, SsimSum *acc)
{
    int k = 2 * w->r + 1;
    for (int i = 0; i < n; i++) {
        if (!plain && !centre_in(s, cx0 + i, cy))
            continue;
        double m[5] = {0, 0, 0, 0, 0};
        for (int t = 0; t < k; t++) {
            const double *row = buf + (size_t)5 * n * ((cy + t - cy0) % k);
            for (int q = 0; q < 5; q++)
                m[q] += w->g[t] * row[q * n + i];
        }
        double v = ssim_value(m);
        acc->sum += v;
        acc->near++;
        if (v < acc->lo)
            acc->lo = v;
    }
}

/* The centres that take part (mask and colour confine them). */
static int64_t ssim_total(Pass *s, const Ssim *w, bool plain)
{
    if (plain)
        return (int64_t)(w->x1 - w->x0 + 1) * (w->y1 - w->y0 + 1);
    int64_t total = 0;
    for (int y = w->y0; y <= w->y1; y++)
        for (int x = w->x0; x <= w->x1; x++)
            total += centre_in(s, x, y);
    return total;
}

/* SSIM over the centres whose windows touch a changed pixel; every other
 * window sees equal pixels and scores exactly 1. */
static int ssim_run(RsCtx *ctx, Pass *s, CmpResult *r)
{
    Ssim w;
    ssim_setup(&w, s);
    bool plain = !s->o->mask && !s->o->has_color;
    int64_t total = ssim_total(s, &w, plain);
    SsimSum acc = {0, 0, 1};
    int cx0 = s->cx0 - w.r, cx1 = s->cx1 + w.r, cy0 = s->cy0 - w.r, cy1 = s->cy1 + w.r;
    if (cx0 < w.x0) cx0 = w.x0;
    if (cy0 < w.y0) cy0 = w.y0;
    if (cx1 > w.x1) cx1 = w.x1;
    if (cy1 > w.y1) cy1 = w.y1;
    if (cx0 <= cx1 && cy0 <= cy1) {
        int n = cx1 - cx0 + 1, k = 2 * w.r + 1, nin = n + 2 * w.r;
        double *buf = rs_malloc(ctx, sizeof(double) * ((size_t)5 * n * k + 2 * (size_t)nin));
        if (!buf)
            return RS_ERR;
        double *la = buf + (size_t)5 * n * k, *lb = la + nin;
        for (int y = cy0 - w.r; y <= cy1 + w.r; y++) {
            ssim_hrow(s, &w, y, cx0, cx1, buf + (size_t)5 * n * ((y - cy0 + w.r) % k), la, lb);
            if (y - w.r >= cy0)
                ssim_centres(s, &w, buf, n, cx0, cy0, y - w.r, plain, &acc);
            if (rs_tick(ctx, (uint64_t)n * 8) != RS_OK) {
                rs_free(ctx, buf);
                return RS_STOP;
            }
        }
        rs_free(ctx, buf);
    }
    r->ssim = total > 0 ? (acc.sum + (double)(total - acc.near)) / (double)total : 1;
    r->ssim_min = acc.lo;
    return RS_OK;
}

/* {====== cmp_images ======} */

static bool any_alpha(const Pass *s)
{
    for (int y = s->y0; y < s->y1; y++) {
        const uint8_t *p = rs_px(s->a, 0, y), *q = rs_px(s->b, 0, y);
        uint8_t all = 255;
        for (int x = s->x0; x < s->x1; x++)
            all &= (uint8_t)(p[4 * x + 3] & q[4 * x + 3]);
        if (all != 255)
            return true;
    }
    return false;
}

static void finish_errors(Pass *s, CmpResult *r)
{
    r->exact = r->changed == 0;
    double n = r->pixels > 0 ? (double)r->pixels : 1;
    for (int k = 0; k < 4; k++)
        r->mae[k] = (double)s->abs_sum[k] / n;
    r->mae_rgb = (r->mae[0] + r->mae[1] + r->mae[2]) / 3;
    if (r->changed == 0) {
        r->mse = 0;
        r->psnr = INFINITY;
        return;
    }
    int nc = any_alpha(s) ? 4 : 3;
    uint64_t sq = 0;
    for (int k = 0; k < nc; k++)
        sq += s->sq_sum[k];
    r->mse = (double)sq / (n * nc);
    r->psnr = 10.0 * log10(255.0 * 255.0 / r->mse);
}

static int check_opts(RsCtx *ctx, const RsImage *a, const CmpOpts *o)
{
    if (!(o->threshold >= 0 && o->threshold <= 1))
        return rs_fail(ctx, "the threshold must be between 0 and 1, got %g", o->threshold);
    if (o->shift < 0 || o->shift > CMP_MAX_SHIFT)
        return rs_fail(ctx, "the shift must be between 0 and %d, got %d", CMP_MAX_SHIFT, o->shift);
    if (o->mask && (o->mask->w != a->w || o->mask->h != a->h))
        return rs_fail(ctx, "the mask is %dx%d but the images are %dx%d", o->mask->w, o->mask->h,
                       a->w, a->h);
    if (o->has_region && (o->rw <= 0 || o->rh <= 0))
        return rs_fail(ctx, "the region %dx%d is empty", o->rw, o->rh);
    return RS_OK;
}

static void set_rect(Pass *s, const RsImage *a, const CmpOpts *o)
{
    s->x0 = 0, s->y0 = 0, s->x1 = a->w, s->y1 = a->h;
    if (o->has_region) {
        s->x0 = o->rx < 0 ? 0 : o->rx;
        s->y0 = o->ry < 0 ? 0 : o->ry;
        long x1 = (long)o->rx + o->rw, y1 = (long)o->ry + o->rh;
        s->x1 = x1 < a->w ? (int)x1 : a->w;
        s->y1 = y1 < a->h ? (int)y1 : a->h;
        if (s->x1 < s->x0) s->x1 = s->x0;
        if (s->y1 < s->y0) s->y1 = s->y0;
    }
}

int cmp_images(RsCtx *ctx, const RsImage *a, const RsImage *b, const CmpOpts *o,
               CmpResult *r)
{
    memset(r, 0, sizeof *r);
    r->ssim = r->ssim_min = 1;
    if (a->w != b->w || a->h != b->h)
        return RS_OK;
    r->same_size = true;
    if (check_opts(ctx, a, o) != RS_OK)
        return RS_ERR;
    Pass s = {.a = a, .b = b, .o = o, .r = r, .maxd = 35215.0 * o->threshold * o->threshold,
              .ctx = ctx};
    s.color = word_at(o->color);
    s.cx0 = s.cy0 = 1 << 30, s.cx1 = s.cy1 = -1;
    set_rect(&s, a, o);
    for (int y = s.y0; y < s.y1; y++) {
        pass_row(&s, y);
        if (rs_tick(ctx, (uint64_t)(s.x1 - s.x0)) != RS_OK)
            goto stop;
    }
    if (o->want_diff && r->changed > 0 && !s.oom && (r->diff = faded_copy(ctx, a))) {
        for (size_t i = 0; i < s.nmarks; i++) {
            uint64_t k = s.marks[i] / 2;
            memcpy(rs_px(r->diff, (int)(k % (uint64_t)a->w), (int)(k / (uint64_t)a->w)),
                   s.marks[i] & 1 ? YELLOW : RED, 4);
        }
    }
    rs_free(ctx, s.marks);
    if (o->want_diff && r->changed > 0 && !r->diff)
        return rs_fail(ctx, "out of memory");
    finish_errors(&s, r);
    if (o->want_ssim && r->changed > 0 && s.x1 > s.x0 && s.y1 > s.y0) {
        int rc = ssim_run(ctx, &s, r);
        if (rc != RS_OK) {
            rs_image_free(ctx, r->diff);
            r->diff = NULL;
            return rc;
        }
    }
    return RS_OK;
stop:
    rs_free(ctx, s.marks);
    return RS_STOP;
}

/* {====== Animations ======} */

void cmp_anim_init(CmpAnim *an)
{
    memset(an, 0, sizeof *an);
    an->first_bad = an->worst = -1;
    an->same_size = true;
    an->total.ssim = an->total.ssim_min = 1;
}

static void union_bbox(CmpResult *t, const CmpResult *r)
{
    if (r->bw == 0)
        return;
    if (t->bw == 0) {
        t->bx = r->bx, t->by = r->by, t->bw = r->bw, t->bh = r->bh;
        return;
    }
    int x1 = t->bx + t->bw, y1 = t->by + t->bh;
    if (r->bx < t->bx) t->bx = r->bx;
    if (r->by < t->by) t->by = r->by;
    if (r->bx + r->bw > x1) x1 = r->bx + r->bw;
    if (r->by + r->bh > y1) y1 = r->by + r->bh;
    t->bw = x1 - t->bx, t->bh = y1 - t->by;
}

static void add_frame(RsCtx *ctx, CmpAnim *an, CmpResult *r, int k)
{
    CmpResult *t = &an->total;
    t->pixels += r->pixels, t->changed += r->changed, t->differing += r->differing;
    t->antialiased += r->antialiased, t->shifted += r->shifted;
    for (int c = 0; c < 4; c++)
        an->abs_sum[c] += r->mae[c] * (double)r->pixels;
    an->sse += r->mse * (double)r->pixels;
    an->mse_n += r->pixels;
    if (r->max_delta > t->max_delta)
        t->max_delta = r->max_delta;
    an->ssim_sum += r->ssim;
    if (r->ssim_min < t->ssim_min)
        t->ssim_min = r->ssim_min;
    an->paired++;
    union_bbox(t, r);
    if (r->differing > 0)
        an->frames_differ++;
    if (r->differing > 0 && (an->worst < 0 || r->differing > an->worst_count)) {
        an->worst = k;
        an->worst_count = r->differing;
        rs_image_free(ctx, t->diff);
        t->diff = r->diff;
        r->diff = NULL;
    } else if (!t->diff && an->worst < 0) {
        t->diff = r->diff;     /* a frame's picture until one differs */
        r->diff = NULL;
    }
    rs_image_free(ctx, r->diff);
}

int cmp_anim_frame(RsCtx *ctx, CmpAnim *an, const RsImage *a, int delay_a, const RsImage *b,
                   int delay_b, const CmpOpts *opts)
{
    int k = an->frames_a > an->frames_b ? an->frames_a : an->frames_b;
    if (a && an->frames_a == 0)
        an->wa = a->w, an->ha = a->h;
    if (b && an->frames_b == 0)
        an->wb = b->w, an->hb = b->h;
    an->frames_a += a != NULL;
    an->frames_b += b != NULL;
    bool bad = false;
    if (!a || !b) {
        an->frames_differ++;
        bad = true;
    } else {
        CmpResult r;
        int rc = cmp_images(ctx, a, b, opts, &r);
        if (rc != RS_OK)
            return rc;
        if (!r.same_size) {
            an->same_size = false;
            bad = true;
        } else {
            bad = r.differing > 0 || delay_a != delay_b;
            an->delays_differ += delay_a != delay_b;
            add_frame(ctx, an, &r, k);
        }
    }
    if (bad && an->first_bad < 0)
        an->first_bad = k;
    return RS_OK;
}

void cmp_anim_end(CmpAnim *an)
{
    CmpResult *t = &an->total;
    t->same_size = an->same_size;
    t->exact = an->same_size && t->changed == 0 && an->frames_a == an->frames_b &&
               an->delays_differ == 0;
    double n = an->mse_n > 0 ? (double)an->mse_n : 1;
    for (int c = 0; c < 4; c++)
        t->mae[c] = an->abs_sum[c] / n;
    t->mae_rgb = (t->mae[0] + t->mae[1] + t->mae[2]) / 3;
    t->mse = an->sse / n;
    t->psnr = t->mse > 0 ? 10.0 * log10(255.0 * 255.0 / t->mse) : INFINITY;
    t->ssim = an->paired > 0 ? an->ssim_sum / an->paired : 1;
}

void cmp_anim_free(RsCtx *ctx, CmpAnim *an)
{
    rs_image_free(ctx, an->total.diff);
    an->total.diff = NULL;
}

/* {====== Files ======} */

/* One side of a file comparison: a GIF read frame by frame, or one image. */
typedef struct Source {
    void *data;            /* file bytes (GIF) */
    ImgGifReader *gif;
    RsImage *still;
    const ImgAnim *anim;   /* or frames in memory */
    int next;              /* the next frame of anim */
    bool done;
} Source;

static void source_close(RsCtx *ctx, Source *s);

/* A source over file bytes (borrowed: the caller keeps data until it is
 * closed; a still image is decoded at once). */
static int source_mem(RsCtx *ctx, Source *s, const void *data, size_t n, const char *name)
{
    memset(s, 0, sizeof *s);
    if (img_detect(data, n) == IMG_FORMAT_GIF) {
        s->gif = img_gif_open(ctx, data, n, name, NULL);
        return s->gif ? RS_OK : RS_ERR;
    }
    s->still = img_load_mem(ctx, data, n, name, NULL);
    return s->still ? RS_OK : RS_ERR;
}

static int source_open(RsCtx *ctx, Source *s, const char *path)
{
    size_t n = 0;
    void *data = rs_read_file(ctx, path, IMG_LOAD_MAX_FILE, "load", &n);
    if (!data)
        return RS_ERR;
    int rc = source_mem(ctx, s, data, n, path);
    s->data = data;   /* owned now */
    if (rc != RS_OK)
        source_close(ctx, s);
    return rc;
}

/* The next frame, or NULL at the end (*rc says whether that was an error). */
static const RsImage *source_next(RsCtx *ctx, Source *s, int *delay, int *rc)
{
    *rc = RS_OK;
    *delay = 0;
    if (s->done)
        return NULL;
    if (s->anim) {
        if (s->next >= s->anim->nframes) {
            s->done = true;
            return NULL;
        }
        *delay = s->anim->delays ? s->anim->delays[s->next] : 0;
        return s->anim->frames[s->next++];
    }
    if (s->still) {
        s->done = true;
        return s->still;
    }
    const RsImage *screen = NULL;
    int got = img_gif_next(ctx, s->gif, &screen, delay);
    if (got == 1)
        return screen;
    s->done = true;
    *rc = got == 0 ? RS_OK : got;
    return NULL;
}

static void source_close(RsCtx *ctx, Source *s)
{
    img_gif_close(ctx, s->gif);
    rs_image_free(ctx, s->still);
    rs_free(ctx, s->data);
}

/* Compare two open sources frame by frame; closes both. */
static int compare_sources(RsCtx *ctx, Source *sa, Source *sb, const CmpOpts *opts,
                           CmpAnim *an)
{
    int rc = RS_OK;
    for (;;) {
        int da, db, rca, rcb;
        const RsImage *fa = source_next(ctx, sa, &da, &rca);
        const RsImage *fb = source_next(ctx, sb, &db, &rcb);
        rc = rca != RS_OK ? rca : rcb;
        if (rc != RS_OK || (!fa && !fb))
            break;
        rc = cmp_anim_frame(ctx, an, fa, da, fb, db, opts);
        if (rc != RS_OK)
            break;
    }
    source_close(ctx, sa);
    source_close(ctx, sb);
    if (rc != RS_OK) {
        cmp_anim_free(ctx, an);
        return rc;
    }
    cmp_anim_end(an);
    return RS_OK;
}

int cmp_files(RsCtx *ctx, const char *path_a, const char *path_b, const CmpOpts *opts,
              CmpAnim *an)
{
    cmp_anim_init(an);
    Source sa, sb;
    if (source_open(ctx, &sa, path_a) != RS_OK)
        return RS_ERR;
    if (source_open(ctx, &sb, path_b) != RS_OK) {
        source_close(ctx, &sa);
        return RS_ERR;
    }
    return compare_sources(ctx, &sa, &sb, opts, an);
}

int cmp_mems(RsCtx *ctx, const void *a, size_t na, const char *name_a, const void *b,
             size_t nb, const char *name_b, const CmpOpts *opts, CmpAnim *an)
{
    cmp_anim_init(an);
    Source sa, sb;
    if (source_mem(ctx, &sa, a, na, name_a) != RS_OK)
        return RS_ERR;
    if (source_mem(ctx, &sb, b, nb, name_b) != RS_OK) {
        source_close(ctx, &sa);
        return RS_ERR;
    }
    return compare_sources(ctx, &sa, &sb, opts, an);
}

int cmp_anim_file(RsCtx *ctx, const ImgAnim *a, const char *path_b, const CmpOpts *opts,
                  CmpAnim *an)
{
    cmp_anim_init(an);
    Source sa = {.anim = a}, sb;
    if (source_open(ctx, &sb, path_b) != RS_OK)
        return RS_ERR;
    return compare_sources(ctx, &sa, &sb, opts, an);
}

int cmp_anims(RsCtx *ctx, const ImgAnim *a, const ImgAnim *b, const CmpOpts *opts,
              CmpAnim *an)
{
    cmp_anim_init(an);
    Source sa = {.anim = a}, sb = {.anim = b};
    return compare_sources(ctx, &sa, &sb, opts, an);
}

/* {====== Verdicts ======} */

bool cmp_passes(const CmpAnim *an, const CmpLimits *l, char *why, size_t cap)
{
    const CmpResult *t = &an->total;
    char tmp[160];
    if (!why)
        why = tmp, cap = sizeof tmp;
    why[0] = 0;
    if (!an->same_size)
        snprintf(why, cap, "the size is %dx%d instead of %dx%d", an->wb, an->hb, an->wa, an->ha);
    else if (an->frames_a != an->frames_b)
        snprintf(why, cap, "%d frames instead of %d", an->frames_b, an->frames_a);
    else if (l->delays && an->delays_differ > 0)
        snprintf(why, cap, "%d frame delay%s differ%s", an->delays_differ,
                 an->delays_differ == 1 ? "" : "s", an->delays_differ == 1 ? "s" : "");
    else if (l->exact && !t->exact)
        snprintf(why, cap, "%lld pixels are not identical", (long long)t->changed);
    else if (l->max_diff >= 0 && t->differing > l->max_diff)
        snprintf(why, cap, "%lld differing pixels (at most %lld allowed)",
                 (long long)t->differing, (long long)l->max_diff);
    else if (l->max_diff_ratio >= 0 && t->pixels > 0 &&
             (double)t->differing / (double)t->pixels > l->max_diff_ratio)
        snprintf(why, cap, "%.3g%% of the pixels differ (at most %.3g%% allowed)",
                 100.0 * (double)t->differing / (double)t->pixels, 100.0 * l->max_diff_ratio);
    else if (l->max_mae >= 0 && t->mae_rgb > l->max_mae)
        snprintf(why, cap, "mean absolute error %.3f (at most %.3f allowed)", t->mae_rgb,
                 l->max_mae);
    else if (l->min_psnr >= 0 && t->psnr < l->min_psnr)
        snprintf(why, cap, "PSNR %.2f dB (at least %.2f dB needed)", t->psnr, l->min_psnr);
    else if (l->min_ssim >= 0 && t->ssim < l->min_ssim)
        snprintf(why, cap, "SSIM %.4f (at least %.4f needed)", t->ssim, l->min_ssim);
    return why[0] == 0;
}
