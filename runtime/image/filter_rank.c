/* filter_rank: median (Huang's sliding histogram), minimum/maximum (van Herk
 * / Gil-Werman), the bilateral-lite noise reduction and Canny edges (see
 * filter.h). All keep alpha. */
#include "filter.h"

#include "adjust.h"
#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* {====== Median ======} */

typedef struct MedState {
    uint16_t hist[3][256];
    int med[3];    /* current median per channel */
    int lt[3];     /* values below med in the window */
} MedState;

/* Add (d = 1) or remove (d = -1) one column of the window: pixel column
 * `col` (padded index) of the 2r+1 rows. */
static void med_column(MedState *m, const uint8_t *const *rows, int nrows, int col, int d)
{
    for (int j = 0; j < nrows; j++) {
        const uint8_t *p = rows[j] + 4 * col;
        for (int c = 0; c < 3; c++) {
            m->hist[c][p[c]] = (uint16_t)(m->hist[c][p[c]] + d);
            if (p[c] < m->med[c])
                m->lt[c] += d;
        }
    }
}

/* Move each channel's median so that lt <= half < lt + hist[med]. */
static void med_settle(MedState *m, int half)
{
    for (int c = 0; c < 3; c++) {
        int v = m->med[c], lt = m->lt[c];
        const uint16_t *h = m->hist[c];
        while (lt > half)
            lt -= h[--v];
        while (lt + h[v] <= half)
            lt += h[v++];
        m->med[c] = v;
        m->lt[c] = lt;
    }
}

static void median_row(MedState *m, const uint8_t *const *rows, int r, uint8_t *dst, int w)
{
    int k = 2 * r + 1, half = k * k / 2;
    memset(m, 0, sizeof *m);
    for (int col = 0; col < k; col++)
        med_column(m, rows, k, col, 1);
    med_settle(m, half);
    for (int x = 0; x < w; x++) {
        if (x > 0) {
            med_column(m, rows, k, x - 1, -1);
            med_column(m, rows, k, x + 2 * r, 1);
            med_settle(m, half);
        }
        for (int c = 0; c < 3; c++)
            dst[4 * x + c] = (uint8_t)m->med[c];
    }
}

static int median_run(RsCtx *ctx, RsImage *img, int r, FltEdge edge)
{
    FltpRows rc;
    MedState *m = rs_malloc(ctx, sizeof *m);
    const uint8_t **rows = fltp_alloc(ctx, 2 * (size_t)r + 1, sizeof *rows);
    int ok = m && rows && fltp_rows_init(ctx, &rc, img, r, r, edge, 4, NULL, NULL) == RS_OK;
    int res = ok ? RS_OK : RS_ERR;
    for (int y = 0; ok && y < img->h && res == RS_OK; y++) {
        for (int j = -r; j <= r; j++)
            rows[j + r] = fltp_rows_get(&rc, y + j);
        median_row(m, rows, r, rs_px(img, 0, y), img->w);
        res = rs_tick(ctx, (uint64_t)img->w * (uint64_t)(2 * r + 1));
    }
    if (ok)
        fltp_rows_free(ctx, &rc);
    rs_free(ctx, m);
    rs_free(ctx, rows);
    return res;
}

int flt_median(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge)
{
    const char *op = "median";
    if (fltp_check(ctx, op, img, sel) || fltp_irange(ctx, op, "radius", radius, 1, 100) ||
        fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    RsImage *orig;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    return fltp_sel_apply(ctx, img, orig, sel, median_run(ctx, img, radius, edge));
}

/* {====== Minimum / maximum: van Herk / Gil-Werman ======} */

/* Running extremum over windows of k = 2r+1 along a sequence of L entries of
 * `lanes` bytes each (s), into out (L - 2r entries): out[x] = ext(s[x..x+k-1])
 * = ext(h[x], g[x+k-1]) with g the prefix and h the suffix extremum within
 * blocks of k. g and h are scratch of L*lanes bytes. */
static void vhgw(const uint8_t *s, uint8_t *out, uint8_t *g, uint8_t *h, int L, int lanes, int k,
                 bool mx)
{
    for (int i = 0; i < L; i++) {
        const uint8_t *si = s + (size_t)i * lanes;
        uint8_t *gi = g + (size_t)i * lanes;
        if (i % k == 0)
            memcpy(gi, si, (size_t)lanes);
        else
            for (int c = 0; c < lanes; c++) {
                uint8_t a = gi[c - lanes], b = si[c];
                gi[c] = mx ? (a > b ? a : b) : (a < b ? a : b);
            }
    }
    for (int i = L - 1; i >= 0; i--) {
        const uint8_t *si = s + (size_t)i * lanes;
        uint8_t *hi = h + (size_t)i * lanes;
        if (i % k == k - 1 || i == L - 1)
            memcpy(hi, si, (size_t)lanes);
        else
            for (int c = 0; c < lanes; c++) {
                uint8_t a = hi[c + lanes], b = si[c];
                hi[c] = mx ? (a > b ? a : b) : (a < b ? a : b);
            }
    }
    for (int x = 0; x + k <= L; x++) {
        const uint8_t *a = h + (size_t)x * lanes, *b = g + (size_t)(x + k - 1) * lanes;
        uint8_t *o = out + (size_t)x * lanes;
        for (int c = 0; c < lanes; c++)
            o[c] = mx ? (a[c] > b[c] ? a[c] : b[c]) : (a[c] < b[c] ? a[c] : b[c]);
    }
}

#define STRIP 16 /* pixel columns per vertical strip */

typedef struct Morph {
    int r;
    bool mx;
    FltEdge edge;
    uint8_t *seq, *g, *h, *out; /* scratch, max(w, h) + 2r entries of STRIP*4 bytes */
} Morph;

static void morph_rows(RsImage *img, Morph *m)
{
    int w = img->w, L = w + 2 * m->r;
    for (int y = 0; y < img->h; y++) {
        uint8_t *row = rs_px(img, 0, y);
        for (int i = 0; i < L; i++)
            memcpy(m->seq + 4 * (size_t)i, row + 4 * flt_edge_index(i - m->r, w, m->edge), 4);
        vhgw(m->seq, m->out, m->g, m->h, L, 4, 2 * m->r + 1, m->mx);
        for (int x = 0; x < w; x++)
            memcpy(row + 4 * x, m->out + 4 * x, 3);
    }
}

static void morph_cols(RsImage *img, Morph *m)
{
    int h = img->h, L = h + 2 * m->r;
    for (int x0 = 0; x0 < img->w; x0 += STRIP) {
        int sw = img->w - x0 < STRIP ? img->w - x0 : STRIP, lanes = 4 * sw;
        for (int i = 0; i < L; i++)
            memcpy(m->seq + (size_t)i * lanes, rs_px(img, x0, flt_edge_index(i - m->r, h, m->edge)),
                   (size_t)lanes);
        vhgw(m->seq, m->out, m->g, m->h, L, lanes, 2 * m->r + 1, m->mx);
        for (int y = 0; y < h; y++) {
            uint8_t *d = rs_px(img, x0, y);
            const uint8_t *s = m->out + (size_t)y * lanes;
            for (int x = 0; x < sw; x++)
                memcpy(d + 4 * x, s + 4 * x, 3);
        }
    }
}

static int morph(RsCtx *ctx, RsImage *img, const RsImage *sel, int r, FltEdge edge, bool mx)
{
    const char *op = mx ? "maximum" : "minimum";
    if (fltp_check(ctx, op, img, sel) || fltp_irange(ctx, op, "radius", r, 1, 1000) ||
        fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    Morph m = {r, mx, edge, NULL, NULL, NULL, NULL};
    size_t L = (size_t)(img->w > img->h ? img->w : img->h) + 2 * (size_t)r;
    RsImage *orig;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    m.seq = fltp_alloc(ctx, L, 4 * STRIP);
    m.g = m.seq ? fltp_alloc(ctx, L, 4 * STRIP) : NULL;
    m.h = m.g ? fltp_alloc(ctx, L, 4 * STRIP) : NULL;
    m.out = m.h ? fltp_alloc(ctx, L, 4 * STRIP) : NULL;
    int rc = m.out ? RS_OK : RS_ERR;
    if (rc == RS_OK) {
        morph_rows(img, &m);
        rc = rs_tick(ctx, (uint64_t)img->w * (uint64_t)img->h);
    }
    if (rc == RS_OK) {
        morph_cols(img, &m);
        rc = rs_tick(ctx, (uint64_t)img->w * (uint64_t)img->h);
    }
    rs_free(ctx, m.seq);
    rs_free(ctx, m.g);
    rs_free(ctx, m.h);
    rs_free(ctx, m.out);
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

int flt_minimum(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge)
{
    return morph(ctx, img, sel, radius, edge, false);
}

int flt_maximum(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge)
{
    return morph(ctx, img, sel, radius, edge, true);
}

/* {====== Noise reduction (bilateral-lite) ======} */

void flt_denoise_defaults(FltDenoise *p)
{
    p->radius = 2;
    p->strength = 25;
}

static void denoise_row(const float *wt, const uint8_t *const *rows, int r, uint8_t *dst, int w)
{
    int k = 2 * r + 1;
    for (int x = 0; x < w; x++)
        for (int c = 0; c < 3; c++) {
            int centre = rows[r][4 * (x + r) + c];
            double sum = 0, norm = 0;
            for (int j = 0; j < k; j++) {
                const uint8_t *p = rows[j] + 4 * x + c;
                for (int i = 0; i < k; i++) {
                    int v = p[4 * i], d = v - centre;
                    double q = wt[d < 0 ? -d : d];
                    sum += q * v;
                    norm += q;
                }
            }
            dst[4 * x + c] = fltp_u8(sum / norm);
        }
}

int flt_denoise(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltDenoise *p, FltEdge edge)
{
    const char *op = "denoise";
    if (fltp_check(ctx, op, img, sel) || fltp_irange(ctx, op, "radius", p->radius, 1, 10) ||
        fltp_range(ctx, op, "strength", p->strength, 1, 255) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    float wt[256];
    for (int d = 0; d < 256; d++)
        wt[d] = (float)exp(-(double)d * d / (2 * p->strength * p->strength));
    int r = p->radius;
    RsImage *orig;
    FltpRows rc;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    if (fltp_rows_init(ctx, &rc, img, r, r, edge, 4, NULL, NULL) != RS_OK)
        return fltp_sel_apply(ctx, img, orig, sel, RS_ERR);
    const uint8_t *rows[21];
    int res = RS_OK;
    for (int y = 0; y < img->h && res == RS_OK; y++) {
        for (int j = -r; j <= r; j++)
            rows[j + r] = fltp_rows_get(&rc, y + j);
        denoise_row(wt, rows, r, rs_px(img, 0, y), img->w);
        res = rs_tick(ctx, (uint64_t)img->w * (uint64_t)((2 * r + 1) * (2 * r + 1)));
    }
    fltp_rows_free(ctx, &rc);
    return fltp_sel_apply(ctx, img, orig, sel, res);
}

/* {====== Canny ======} */

typedef struct Canny {
    int w, h;
    uint8_t *gray;  /* blurred gray, w*h */
    float *mag;     /* gradient magnitude */
    uint8_t *dir;   /* 0: horizontal gradient, 1: 45 deg, 2: vertical, 3: 135 deg */
    uint8_t *mark;  /* 0 none, 1 weak, 2 strong/accepted */
    int *stack;
} Canny;

static int canny_g(const Canny *c, int x, int y, FltEdge e)
{
    return c->gray[(size_t)flt_edge_index(y, c->h, e) * c->w + flt_edge_index(x, c->w, e)];
}

static void canny_gradient(Canny *c, FltEdge e)
{
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            int a = canny_g(c, x - 1, y - 1, e), b = canny_g(c, x, y - 1, e);
            int d = canny_g(c, x + 1, y - 1, e), l = canny_g(c, x - 1, y, e);
            int r = canny_g(c, x + 1, y, e), f = canny_g(c, x - 1, y + 1, e);
            int g = canny_g(c, x, y + 1, e), h = canny_g(c, x + 1, y + 1, e);
            int gx = (d + 2 * r + h) - (a + 2 * l + f), gy = (f + 2 * g + h) - (a + 2 * b + d);
            size_t i = (size_t)y * c->w + x;
            c->mag[i] = (float)sqrt((double)(gx * gx + gy * gy));
            /* quantise the gradient direction to 0, 45, 90, 135 degrees (y down) */
            double ang = atan2((double)gy, (double)gx) * 180 / M_PI;
            ang = ang < 0 ? ang + 180 : ang;
            c->dir[i] = (uint8_t)((int)floor((ang + 22.5) / 45) % 4);
        }
}

/* Non-maximum suppression and double threshold into mark. */
static void canny_nms(Canny *c, float lo, float hi)
{
    static const int off[4][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            size_t i = (size_t)y * c->w + x;
            float m = c->mag[i], n1 = 0, n2 = 0;
            int dx = off[c->dir[i]][0], dy = off[c->dir[i]][1];
            if (x + dx >= 0 && x + dx < c->w && y + dy >= 0 && y + dy < c->h)
                n1 = c->mag[(size_t)(y + dy) * c->w + x + dx];
            if (x - dx >= 0 && x - dx < c->w && y - dy >= 0 && y - dy < c->h)
                n2 = c->mag[(size_t)(y - dy) * c->w + x - dx];
            bool peak = m >= n1 && m > n2;
            c->mark[i] = !peak || m < lo ? 0 : m >= hi ? 2 : 1;
        }
}

/* Hysteresis: weak pixels 8-connected to a strong one become edges. */
static void canny_link(Canny *c)
{
    size_t n = (size_t)c->w * c->h;
    for (size_t s = 0; s < n; s++) {
        if (c->mark[s] != 2)
            continue;
        int top = 0;
        c->stack[top++] = (int)s;
        c->mark[s] = 3;
        while (top > 0) {
            int i = c->stack[--top], x = i % c->w, y = i / c->w;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= c->w || ny >= c->h)
                        continue;
                    size_t j = (size_t)ny * c->w + nx;
                    if (c->mark[j] == 1 || c->mark[j] == 2) {
                        c->mark[j] = 3;
                        c->stack[top++] = (int)j;
                    }
                }
        }
    }
}

static int canny_gray(RsCtx *ctx, Canny *c, const RsImage *img, FltEdge edge)
{
    RsImage *g = rs_image_clone(ctx, img);
    if (!g)
        return RS_ERR;
    int rc = RS_OK;
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++) {
            uint8_t *p = rs_px(g, x, y);
            p[0] = p[1] = p[2] = adj_gray_value(ADJ_GRAY_REC709, p);
            p[3] = 255;
        }
    rc = flt_gaussian(ctx, g, NULL, 1.4, edge);
    for (int y = 0; rc == RS_OK && y < g->h; y++)
        for (int x = 0; x < g->w; x++)
            c->gray[(size_t)y * c->w + x] = rs_px(g, x, y)[0];
    rs_image_free(ctx, g);
    return rc;
}

int fltp_canny(RsCtx *ctx, RsImage *img, FltEdge edge)
{
    Canny c = {img->w, img->h, NULL, NULL, NULL, NULL, NULL};
    size_t n = (size_t)img->w * img->h;
    c.gray = fltp_alloc(ctx, n, 1);
    c.mag = c.gray ? fltp_alloc(ctx, n, sizeof(float)) : NULL;
    c.dir = c.mag ? fltp_alloc(ctx, n, 1) : NULL;
    c.mark = c.dir ? fltp_alloc(ctx, n, 1) : NULL;
    c.stack = c.mark ? fltp_alloc(ctx, n, sizeof(int)) : NULL;
    int rc = c.stack ? canny_gray(ctx, &c, img, edge) : RS_ERR;
    if (rc == RS_OK) {
        canny_gradient(&c, edge);
        canny_nms(&c, 40, 100);
        canny_link(&c);
        for (int y = 0; y < img->h; y++)
            for (int x = 0; x < img->w; x++) {
                uint8_t *p = rs_px(img, x, y);
                p[0] = p[1] = p[2] = c.mark[(size_t)y * img->w + x] == 3 ? 255 : 0;
            }
        rc = rs_tick(ctx, (uint64_t)n * 20);
    }
    rs_free(ctx, c.gray);
    rs_free(ctx, c.mag);
    rs_free(ctx, c.dir);
    rs_free(ctx, c.mark);
    rs_free(ctx, c.stack);
    return rc;
}
