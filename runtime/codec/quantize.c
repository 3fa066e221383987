/* quantize: histogram, median cut + k-means palettes, dithered remapping,
 * PSNR (see quantize.h and docs/gif.md). */
#include "quantize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const int qz_w[4] = {QZ_W_R, QZ_W_G, QZ_W_B, QZ_W_A};

/* {====== Histogram ======}
 * An open-addressing hash table of packed colours (R | G<<8 | B<<16 | A<<24,
 * key 0 = transparent) with pixel counts; count 0 marks an empty slot. */

typedef struct QzSlot {
    uint32_t key;   /* packed, posterized colour */
    uint32_t count; /* pixels (saturating), 0 = empty slot */
} QzSlot;

struct QzHist {
    QzSlot *slots; /* cap slots */
    size_t cap;    /* power of two */
    size_t used;   /* occupied slots */
    int shift;     /* low bits dropped from R, G, B (0 = exact) */
};

#define QZ_HIST_CAP0 4096

QzHist *qz_hist_new(RsCtx *ctx)
{
    QzHist *h = rs_malloc(ctx, sizeof *h);
    if (!h)
        return NULL;
    h->cap = QZ_HIST_CAP0;
    h->used = 0;
    h->shift = 0;
    h->slots = rs_calloc(ctx, h->cap, sizeof *h->slots);
    if (!h->slots) {
        rs_free(ctx, h);
        return NULL;
    }
    return h;
}

void qz_hist_free(RsCtx *ctx, QzHist *h)
{
    if (!h)
        return;
    rs_free(ctx, h->slots);
    rs_free(ctx, h);
}

size_t qz_hist_colors(const QzHist *h)
{
    return h->used;
}

bool qz_hist_exact(const QzHist *h)
{
    return h->shift == 0;
}

static inline uint32_t qz_pack(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static inline void qz_unpack(uint32_t k, uint8_t *p)
{
    p[0] = (uint8_t)k;
    p[1] = (uint8_t)(k >> 8);
    p[2] = (uint8_t)(k >> 16);
    p[3] = (uint8_t)(k >> 24);
}

/* The histogram key of a pixel: transparent -> 0, RGB posterized by shift. */
static inline uint32_t qz_key(uint32_t px, int shift)
{
    if ((px >> 24) == 0)
        return 0;
    uint32_t m = (uint32_t)(0xFFu << shift) & 0xFFu;
    return px & (0xFF000000u | m << 16 | m << 8 | m);
}

static inline size_t qz_slot_find(const QzSlot *s, size_t cap, uint32_t key)
{
    uint32_t hsh = (key ^ (key >> 15)) * 0x9E3779B1u;
    size_t i = (size_t)(hsh ^ (hsh >> 16)) & (cap - 1);
    while (s[i].count && s[i].key != key)
        i = (i + 1) & (cap - 1);
    return i;
}

/* Rebuild the table with cap slots and the current shift (merging keys that
 * became equal). */
static int qz_hist_rehash(RsCtx *ctx, QzHist *h, size_t cap)
{
    QzSlot *ns = rs_calloc(ctx, cap, sizeof *ns);
    if (!ns)
        return RS_ERR;
    size_t used = 0;
    for (size_t i = 0; i < h->cap; i++) {
        if (!h->slots[i].count)
            continue;
        uint32_t key = qz_key(h->slots[i].key, h->shift);
        size_t j = qz_slot_find(ns, cap, key);
        if (!ns[j].count)
            used++;
        ns[j].key = key;
        uint32_t c = ns[j].count + h->slots[i].count;
        ns[j].count = c < ns[j].count ? UINT32_MAX : c;
    }
    rs_free(ctx, h->slots);
    h->slots = ns;
    h->cap = cap;
    h->used = used;
    return RS_OK;
}

/* Make room for one more colour: grow, or posterize one more bit. */
static int qz_hist_grow(RsCtx *ctx, QzHist *h)
{
    if (h->cap < (size_t)QZ_HIST_MAX * 2)
        return qz_hist_rehash(ctx, h, h->cap * 2);
    while (h->used + 1 > QZ_HIST_MAX && h->shift < 7) {
        h->shift++;
        if (qz_hist_rehash(ctx, h, h->cap) != RS_OK)
            return RS_ERR;
    }
    return RS_OK;
}

/* Add count pixels of colour px (packed). */
static int qz_hist_put(RsCtx *ctx, QzHist *h, uint32_t px, uint32_t count)
{
    uint32_t key = qz_key(px, h->shift);
    size_t i = qz_slot_find(h->slots, h->cap, key);
    if (!h->slots[i].count) {
        if (h->used + 1 > h->cap / 2) {
            if (qz_hist_grow(ctx, h) != RS_OK)
                return RS_ERR;
            key = qz_key(px, h->shift);
            i = qz_slot_find(h->slots, h->cap, key);
        }
        if (!h->slots[i].count)
            h->used++;
        h->slots[i].key = key;
    }
    uint32_t c = h->slots[i].count + count;
    h->slots[i].count = c < h->slots[i].count ? UINT32_MAX : c;
    return RS_OK;
}

int qz_hist_add_pixels(RsCtx *ctx, QzHist *h, const uint8_t *rgba, size_t n)
{
    size_t i = 0;
    while (i < n) {
        /* count a run of equal pixels at once */
        uint32_t px = qz_pack(rgba + 4 * i);
        size_t j = i + 1;
        while (j < n && j - i < UINT32_MAX && qz_pack(rgba + 4 * j) == px)
            j++;
        if (qz_hist_put(ctx, h, px, (uint32_t)(j - i)) != RS_OK)
            return RS_ERR;
        i = j;
    }
    return RS_OK;
}

int qz_hist_add(RsCtx *ctx, QzHist *h, const RsImage *im)
{
    for (int y = 0; y < im->h; y++) {
        if (qz_hist_add_pixels(ctx, h, rs_px(im, 0, y), (size_t)im->w) != RS_OK)
            return RS_ERR;
        if (rs_tick(ctx, (uint64_t)im->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* {====== Histogram entries ======} */

typedef struct QzEntry {
    uint8_t c[4]; /* representative colour */
    uint32_t key; /* histogram key (unique) */
    uint32_t n;   /* pixels */
} QzEntry;

static int qz_entry_by_key(const void *a, const void *b)
{
    uint32_t x = ((const QzEntry *)a)->key, y = ((const QzEntry *)b)->key;
    return x < y ? -1 : x > y;
}

/* The visible (non-transparent) colours of h, sorted by key, in *out (owned);
 * *ntrans receives the transparent pixel count. */
static int qz_entries(RsCtx *ctx, const QzHist *h, QzEntry **out, size_t *nout, uint64_t *ntrans)
{
    QzEntry *e = rs_calloc(ctx, h->used ? h->used : 1, sizeof *e);
    if (!e)
        return RS_ERR;
    size_t n = 0;
    int half = h->shift ? 1 << (h->shift - 1) : 0;
    *ntrans = 0;
    for (size_t i = 0; i < h->cap; i++) {
        const QzSlot *s = &h->slots[i];
        if (!s->count)
            continue;
        if (s->key == 0) {
            *ntrans = s->count;
            continue;
        }
        qz_unpack(s->key, e[n].c);
        for (int k = 0; k < 3; k++)
            e[n].c[k] = (uint8_t)(e[n].c[k] + half);
        e[n].key = s->key;
        e[n].n = s->count;
        n++;
    }
    qsort(e, n, sizeof *e, qz_entry_by_key);
    *out = e;
    *nout = n;
    return RS_OK;
}

/* {====== Median cut (variance-minimizing splits) ======} */

/* Moments of a set of entries: pixel count, sums and sums of squares. */
typedef struct QzMom {
    double n, s[4], q[4];
} QzMom;

static void qz_mom_add(QzMom *m, const QzEntry *e)
{
    double n = e->n;
    m->n += n;
    for (int k = 0; k < 4; k++) {
        m->s[k] += n * e->c[k];
        m->q[k] += n * e->c[k] * e->c[k];
    }
}

/* Weighted squared error of a set around its mean (one channel or all). */
static double qz_mom_err(const QzMom *m, int k)
{
    return m->n > 0 ? qz_w[k] * (m->q[k] - m->s[k] * m->s[k] / m->n) : 0;
}

static double qz_mom_sse(const QzMom *m)
{
    double e = 0;
    for (int k = 0; k < 4; k++)
        e += qz_mom_err(m, k);
    return e;
}

typedef struct QzBox {
    size_t lo, hi; /* entries [lo, hi) */
    double sse;    /* weighted squared error (0 when it cannot be split) */
} QzBox;

static void qz_box_init(QzBox *b, const QzEntry *e, size_t lo, size_t hi)
{
    QzMom m = {0};
    for (size_t i = lo; i < hi; i++)
        qz_mom_add(&m, &e[i]);
    b->lo = lo;
    b->hi = hi;
    b->sse = hi - lo >= 2 ? qz_mom_sse(&m) : 0;
}

/* Sort e[lo, hi) by channel axis: a stable counting sort through tmp, so the
 * order is fully determined by the previous order (no comparator state). */
static void qz_sort_channel(QzEntry *e, QzEntry *tmp, size_t lo, size_t hi, int axis)
{
    size_t cnt[257] = {0};
    for (size_t i = lo; i < hi; i++)
        cnt[e[i].c[axis] + 1]++;
    for (int v = 0; v < 256; v++)
        cnt[v + 1] += cnt[v];
    for (size_t i = lo; i < hi; i++)
        tmp[cnt[e[i].c[axis]]++] = e[i];
    memcpy(e + lo, tmp, (hi - lo) * sizeof *e);
}

/* The channel along which the box's weighted variance is largest. */
static int qz_box_axis(const QzEntry *e, const QzBox *b)
{
    QzMom m = {0};
    for (size_t i = b->lo; i < b->hi; i++)
        qz_mom_add(&m, &e[i]);
    int axis = 0;
    for (int k = 1; k < 4; k++)
        if (qz_mom_err(&m, k) > qz_mom_err(&m, axis))
            axis = k;
    return axis;
}

/* The cut position in the (sorted) box minimizing the two halves' error.
 * The halves' squared error is sum(q) - sum_k w_k (SL_k^2/NL + SR_k^2/NR)
 * and sum(q) does not depend on the cut, so maximize the second term. */
static size_t qz_best_cut(const QzEntry *e, const QzBox *b)
{
    QzMom tot = {0}, left = {0};
    for (size_t i = b->lo; i < b->hi; i++)
        qz_mom_add(&tot, &e[i]);
    double best = -1;
    size_t cut = b->lo + 1;
    for (size_t i = b->lo; i + 1 < b->hi; i++) {
        double n = e[i].n;
        left.n += n;
        double il = 1.0 / left.n, ir = 1.0 / (tot.n - left.n), gain = 0;
        for (int k = 0; k < 4; k++) {
            left.s[k] += n * e[i].c[k];
            double sr = tot.s[k] - left.s[k];
            gain += qz_w[k] * (left.s[k] * left.s[k] * il + sr * sr * ir);
        }
        if (gain > best) {
            best = gain;
            cut = i + 1;
        }
    }
    return cut;
}

/* Split the entries into at most k boxes; *nb receives the count. */
static int qz_cut(RsCtx *ctx, QzEntry *e, size_t n, int k, QzBox *boxes, int *nb)
{
    QzEntry *tmp = rs_malloc(ctx, n * sizeof *tmp);
    if (!tmp)
        return RS_ERR;
    qz_box_init(&boxes[0], e, 0, n);
    int count = 1;
    while (count < k) {
        int bi = -1;
        for (int i = 0; i < count; i++)
            if (boxes[i].sse > 0 && (bi < 0 || boxes[i].sse > boxes[bi].sse))
                bi = i;
        if (bi < 0)
            break;
        QzBox *b = &boxes[bi];
        qz_sort_channel(e, tmp, b->lo, b->hi, qz_box_axis(e, b));
        size_t cut = qz_best_cut(e, b), hi = b->hi;
        qz_box_init(&boxes[count++], e, cut, hi);
        qz_box_init(b, e, b->lo, cut);
        if (rs_tick(ctx, hi - b->lo) != RS_OK) {
            rs_free(ctx, tmp);
            return RS_STOP;
        }
    }
    rs_free(ctx, tmp);
    *nb = count;
    return RS_OK;
}

/* Each box's weighted mean colour, rounded. */
static void qz_box_means(const QzEntry *e, const QzBox *boxes, int nb, uint8_t (*pal)[4])
{
    for (int i = 0; i < nb; i++) {
        QzMom m = {0};
        for (size_t j = boxes[i].lo; j < boxes[i].hi; j++)
            qz_mom_add(&m, &e[j]);
        for (int k = 0; k < 4; k++)
            pal[i][k] = (uint8_t)floor(m.s[k] / m.n + 0.5);
    }
}

/* {====== Nearest-colour search ======}
 * Palette entries sorted along the channel with the widest weighted spread;
 * a query scans outwards from its position on that axis and stops each side
 * once the axis distance alone exceeds the best full distance. Ties go to
 * the lowest palette index, whatever the starting guess. */

typedef struct QzSearch {
    int n;              /* entries */
    int axis;           /* channel the entries are sorted by */
    int col[256][4];    /* entry colours */
    uint8_t order[256]; /* entry indices by col[.][axis], then index */
    int key[256];       /* col[order[i]][axis] */
} QzSearch;

static void qz_search_init(QzSearch *s, const uint8_t (*pal)[4], int n)
{
    double sum[4] = {0}, sq[4] = {0};
    s->n = n;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 4; k++) {
            s->col[i][k] = pal[i][k];
            sum[k] += pal[i][k];
            sq[k] += (double)pal[i][k] * pal[i][k];
        }
    s->axis = 0;
    double best = -1;
    for (int k = 0; k < 4; k++) {
        double v = qz_w[k] * (sq[k] - sum[k] * sum[k] / n);
        if (v > best) {
            best = v;
            s->axis = k;
        }
    }
    for (int i = 0; i < n; i++) { /* insertion sort: n <= 256 */
        int j = i, v = s->col[i][s->axis];
        while (j > 0 && s->key[j - 1] > v) {
            s->key[j] = s->key[j - 1];
            s->order[j] = s->order[j - 1];
            j--;
        }
        s->key[j] = v;
        s->order[j] = (uint8_t)i;
    }
}

static inline uint32_t qz_dist(const int *a, const int *q)
{
    uint32_t d = 0;
    for (int k = 0; k < 4; k++)
        d += (uint32_t)(qz_w[k] * (a[k] - q[k]) * (a[k] - q[k]));
    return d;
}

/* Test entry i against the best so far. */
static inline void qz_try(const QzSearch *s, int i, const int *q, uint32_t *bd, int *bi)
{
    uint32_t d = qz_dist(s->col[i], q);
    if (d < *bd || (d == *bd && i < *bi)) {
        *bd = d;
        *bi = i;
    }
}

/* Nearest entry to q, starting from the guess (an index, or -1). */
static int qz_search(const QzSearch *s, const int *q, int guess, uint32_t *dist)
{
    uint32_t bd = UINT32_MAX;
    int bi = s->n;
    if (guess >= 0)
        qz_try(s, guess, q, &bd, &bi);
    int v = q[s->axis], lo = 0, hi = s->n;
    while (lo < hi) { /* first position with key >= v */
        int mid = (lo + hi) / 2;
        if (s->key[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    uint32_t wa = (uint32_t)qz_w[s->axis];
    for (int up = lo, dn = lo - 1; up < s->n || dn >= 0;) {
        if (up < s->n) {
            uint32_t d = (uint32_t)(s->key[up] - v);
            if (wa * d * d > bd)
                up = s->n;
            else
                qz_try(s, s->order[up++], q, &bd, &bi);
        }
        if (dn >= 0) {
            uint32_t d = (uint32_t)(v - s->key[dn]);
            if (wa * d * d > bd)
                dn = -1;
            else
                qz_try(s, s->order[dn--], q, &bd, &bi);
        }
    }
    if (dist)
        *dist = bd;
    return bi;
}

/* {====== k-means refinement ======}
 * Lloyd iterations with Hamerly's bounds (G. Hamerly, "Making k-means even
 * faster", SDM 2010): each entry keeps an upper bound on the distance to its
 * colour and a lower bound on the distance to any other; while the upper
 * bound is below both the lower bound and half the gap from its colour to
 * the nearest other colour, the assignment cannot change and no search is
 * made. Distances here are square roots of the weighted squared distance (a
 * norm, so the triangle inequality holds). */

#define QZ_KMEANS_ITERS 10

/* Per-cluster accumulators of one Lloyd iteration. */
typedef struct QzAcc {
    double n, s[4];
} QzAcc;

typedef struct QzKmeans {
    const QzEntry *e; /* histogram entries */
    size_t n;         /* entry count */
    int k;            /* colours */
    uint8_t *assign;  /* colour of each entry */
    double *up, *lo;  /* per entry: bound on own distance, on any other's */
    QzSearch s;       /* search over the current colours */
    QzAcc acc[256];   /* cluster sums */
} QzKmeans;

/* Test entry i against the best two so far. */
static inline void qz_try2(const QzSearch *s, int i, const int *q, uint32_t *b1, uint32_t *b2,
                           int *bi)
{
    uint32_t d = qz_dist(s->col[i], q);
    if (d < *b1 || (d == *b1 && i < *bi)) {
        *b2 = *b1;
        *b1 = d;
        *bi = i;
    } else if (d < *b2) {
        *b2 = d;
    }
}

/* Nearest entry and the distance to the second nearest (for the lower
 * bound): the axis scan of qz_search, pruned by the second-best distance. */
static int qz_search2(const QzSearch *s, const int *q, uint32_t *d1, uint32_t *d2)
{
    uint32_t b1 = UINT32_MAX, b2 = UINT32_MAX;
    int bi = s->n;
    int v = q[s->axis], lo = 0, hi = s->n;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (s->key[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    uint32_t wa = (uint32_t)qz_w[s->axis];
    for (int up = lo, dn = lo - 1; up < s->n || dn >= 0;) {
        if (up < s->n) {
            uint32_t d = (uint32_t)(s->key[up] - v);
            if (wa * d * d > b2)
                up = s->n;
            else
                qz_try2(s, s->order[up++], q, &b1, &b2, &bi);
        }
        if (dn >= 0) {
            uint32_t d = (uint32_t)(v - s->key[dn]);
            if (wa * d * d > b2)
                dn = -1;
            else
                qz_try2(s, s->order[dn--], q, &b1, &b2, &bi);
        }
    }
    *d1 = b1;
    *d2 = b2;
    return bi;
}

/* Half the distance from each colour to its nearest other colour. */
static void qz_half_gaps(const QzSearch *s, double *half)
{
    uint32_t near[256];
    for (int i = 0; i < s->n; i++)
        near[i] = UINT32_MAX;
    for (int i = 0; i < s->n; i++)
        for (int j = i + 1; j < s->n; j++) {
            uint32_t d = qz_dist(s->col[i], s->col[j]);
            near[i] = d < near[i] ? d : near[i];
            near[j] = d < near[j] ? d : near[j];
        }
    for (int i = 0; i < s->n; i++)
        half[i] = near[i] == UINT32_MAX ? INFINITY : 0.5 * sqrt((double)near[i]);
}

/* Assignment step; returns how many entries changed colour. */
static size_t qz_assign(QzKmeans *km, bool first)
{
    double half[256];
    qz_half_gaps(&km->s, half);
    memset(km->acc, 0, sizeof km->acc);
    size_t changed = 0;
    for (size_t i = 0; i < km->n; i++) {
        const QzEntry *e = &km->e[i];
        int q[4] = {e->c[0], e->c[1], e->c[2], e->c[3]};
        int j = km->assign[i];
        double m = half[j] > km->lo[i] ? half[j] : km->lo[i];
        if (first || km->up[i] > m) {
            km->up[i] = sqrt((double)qz_dist(km->s.col[j], q));
            if (first || km->up[i] > m) {
                uint32_t d1, d2;
                int nj = qz_search2(&km->s, q, &d1, &d2);
                changed += nj != j;
                j = nj;
                km->assign[i] = (uint8_t)j;
                km->up[i] = sqrt((double)d1);
                km->lo[i] = sqrt((double)d2);
            }
        }
        QzAcc *a = &km->acc[j];
        a->n += e->n;
        for (int c = 0; c < 4; c++)
            a->s[c] += (double)e->n * e->c[c];
    }
    return changed;
}

/* Update step: colours move to their cluster means (an empty cluster takes
 * the entry with the largest bounded error); bounds widen by the moves. */
static void qz_update(QzKmeans *km, uint8_t (*pal)[4])
{
    double moved[256], maxmove = 0, second = 0, worst = -1;
    size_t wi = 0;
    int jmax = -1;
    for (size_t i = 0; i < km->n; i++)
        if (km->e[i].n * km->up[i] * km->up[i] > worst) {
            worst = km->e[i].n * km->up[i] * km->up[i];
            wi = i;
        }
    bool refilled = false;
    for (int j = 0; j < km->k; j++) {
        int old[4] = {pal[j][0], pal[j][1], pal[j][2], pal[j][3]};
        if (km->acc[j].n > 0) {
            for (int c = 0; c < 4; c++)
                pal[j][c] = (uint8_t)floor(km->acc[j].s[c] / km->acc[j].n + 0.5);
        } else if (!refilled && worst > 0) {
            memcpy(pal[j], km->e[wi].c, 4);
            refilled = true;
        }
        int now[4] = {pal[j][0], pal[j][1], pal[j][2], pal[j][3]};
        moved[j] = sqrt((double)qz_dist(old, now));
        if (moved[j] > maxmove) {
            second = maxmove;
            maxmove = moved[j];
            jmax = j;
        } else if (moved[j] > second) {
            second = moved[j];
        }
    }
    for (size_t i = 0; i < km->n; i++) { /* the other colours moved at most this much */
        int j = km->assign[i];
        km->up[i] += moved[j];
        km->lo[i] -= j == jmax ? second : maxmove;
    }
}

static int qz_kmeans(RsCtx *ctx, const QzEntry *e, size_t n, uint8_t (*pal)[4], int k)
{
    QzKmeans *km = rs_malloc(ctx, sizeof *km);
    if (!km)
        return RS_ERR;
    km->e = e;
    km->n = n;
    km->k = k;
    km->assign = rs_calloc(ctx, n, 1);
    km->up = rs_calloc(ctx, n, sizeof(double));
    km->lo = rs_calloc(ctx, n, sizeof(double));
    int rc = km->assign && km->up && km->lo ? RS_OK : RS_ERR;
    for (int it = 0; rc == RS_OK && it < QZ_KMEANS_ITERS; it++) {
        qz_search_init(&km->s, (const uint8_t(*)[4])pal, k);
        size_t changed = qz_assign(km, it == 0);
        if (it > 0 && changed * 1000 <= n) /* fewer than 0.1% moved: converged */
            break;
        qz_update(km, pal);
        rc = rs_tick(ctx, n * 4);
    }
    rs_free(ctx, km->assign);
    rs_free(ctx, km->up);
    rs_free(ctx, km->lo);
    rs_free(ctx, km);
    return rc;
}

/* {====== Palettes ======} */

int qz_check_colors(RsCtx *ctx, int ncolors)
{
    if (ncolors < 1 || ncolors > 256)
        return rs_fail(ctx, "colors must be between 1 and 256, got %d", ncolors);
    return RS_OK;
}

/* Luma-like sort key of a colour (ties broken by the packed colour). */
static uint64_t qz_order_key(const uint8_t *c)
{
    uint64_t l = (uint64_t)(299 * c[0] + 587 * c[1] + 114 * c[2]);
    return l << 32 | qz_pack(c);
}

/* Finish a palette from k visible colours: drop duplicates, sort by luma,
 * put the transparent entry (if wanted) first. */
static void qz_finish(uint8_t (*col)[4], int k, bool trans, QzPalette *out)
{
    uint64_t keys[256];
    for (int i = 0; i < k; i++)
        keys[i] = qz_order_key(col[i]);
    for (int i = 1; i < k; i++) { /* insertion sort */
        uint64_t v = keys[i];
        int j = i;
        for (; j > 0 && keys[j - 1] > v; j--)
            keys[j] = keys[j - 1];
        keys[j] = v;
    }
    memset(out, 0, sizeof *out);
    out->transparent = -1;
    if (trans)
        out->transparent = out->n++; /* rgba already 0,0,0,0 */
    for (int i = 0; i < k; i++) {
        if (i > 0 && keys[i] == keys[i - 1])
            continue;
        qz_unpack((uint32_t)keys[i], out->rgba[out->n++]);
    }
}

/* Palette for histogram entries: exact when they fit the budget, else a
 * median cut refined by k-means. */
static int qz_build(RsCtx *ctx, QzEntry *e, size_t n, int budget, uint8_t (*col)[4], int *k)
{
    if (n <= (size_t)budget) {
        for (size_t i = 0; i < n; i++)
            memcpy(col[i], e[i].c, 4);
        *k = (int)n;
        return RS_OK;
    }
    QzBox *boxes = rs_malloc(ctx, (size_t)budget * sizeof *boxes);
    if (!boxes)
        return RS_ERR;
    int nb = 0;
    int rc = qz_cut(ctx, e, n, budget, boxes, &nb);
    if (rc == RS_OK) {
        qz_box_means(e, boxes, nb, col);
        qsort(e, n, sizeof *e, qz_entry_by_key); /* canonical order again */
        rc = qz_kmeans(ctx, e, n, col, nb);
    }
    rs_free(ctx, boxes);
    *k = nb;
    return rc;
}

static int qz_palette_impl(RsCtx *ctx, const QzHist *h, int ncolors, bool reserve,
                           QzPalette *out)
{
    QzEntry *e;
    size_t n;
    uint64_t ntrans;
    if (qz_entries(ctx, h, &e, &n, &ntrans) != RS_OK)
        return RS_ERR;
    bool trans = reserve || (ntrans > 0 && (ncolors >= 2 || n == 0));
    int budget = ncolors - (trans ? 1 : 0);
    uint8_t col[256][4];
    int k = 0, rc = RS_OK;
    if (n > 0 && budget > 0)
        rc = qz_build(ctx, e, n, budget, col, &k);
    else if (!trans) { /* empty histogram: one opaque black entry */
        memcpy(col[0], (const uint8_t[4]){0, 0, 0, 255}, 4);
        k = 1;
    }
    rs_free(ctx, e);
    if (rc == RS_OK)
        qz_finish(col, k, trans, out);
    return rc;
}

int qz_palette(RsCtx *ctx, const QzHist *h, int ncolors, QzPalette *out)
{
    if (qz_check_colors(ctx, ncolors) != RS_OK)
        return RS_ERR;
    return qz_palette_impl(ctx, h, ncolors, false, out);
}

int qz_palette_reserve(RsCtx *ctx, const QzHist *h, int ncolors, QzPalette *out)
{
    if (ncolors < 2 || ncolors > 256)
        return rs_fail(ctx, "colors must be between 2 and 256 with a transparent entry, got %d",
                       ncolors);
    return qz_palette_impl(ctx, h, ncolors, true, out);
}

int qz_nearest(const QzPalette *pal, const uint8_t *rgba)
{
    if (rgba[3] == 0 && pal->transparent >= 0)
        return pal->transparent;
    int q[4] = {rgba[0], rgba[1], rgba[2], rgba[3]};
    int bi = -1;
    uint32_t bd = UINT32_MAX;
    for (int i = 0; i < pal->n; i++) {
        if (i == pal->transparent)
            continue;
        int c[4] = {pal->rgba[i][0], pal->rgba[i][1], pal->rgba[i][2], pal->rgba[i][3]};
        uint32_t d = qz_dist(c, q);
        if (d < bd) {
            bd = d;
            bi = i;
        }
    }
    return bi < 0 ? 0 : bi;
}

/* {====== Remapping ======} */

/* Bayer 8x8 threshold matrix (recursive construction, values 0..63). */
static const uint8_t qz_bayer[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38}, {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},  {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37}, {63, 31, 55, 23, 61, 29, 53, 21},
};

#define QZ_CACHE_BITS 12

/* State of one remap call. */
typedef struct QzRemap {
    const QzPalette *pal;
    QzSearch search; /* over the searchable entries (all but the transparent one) */
    uint8_t map[256]; /* search entry -> palette index (increasing) */
    uint32_t *ckey;  /* direct-mapped cache: query colour + 1 (0 = empty) */
    uint8_t *cidx;   /* cached nearest index */
    int spread;      /* ordered dither amplitude in levels */
    int last;        /* previous result, the next search's starting guess */
    int32_t *err[2]; /* Floyd-Steinberg rows of error x16, (w + 2) * 4 each */
} QzRemap;

static inline int qz_clamp255(int v)
{
    return v < 0 ? 0 : v > 255 ? 255 : v;
}

/* Nearest entry for query colour q (0..255 each), through the cache. */
static inline int qz_lookup(QzRemap *r, const int *q)
{
    uint32_t key = (uint32_t)q[0] | (uint32_t)q[1] << 8 | (uint32_t)q[2] << 16 |
                   (uint32_t)q[3] << 24;
    uint32_t hsh = (key ^ (key >> 13)) * 0x9E3779B1u;
    size_t slot = hsh >> (32 - QZ_CACHE_BITS);
    if (r->ckey[slot] == key + 1u && key != UINT32_MAX)
        return r->cidx[slot];
    int i = qz_search(&r->search, q, r->last, NULL);
    r->last = i;
    r->ckey[slot] = key + 1u;
    r->cidx[slot] = r->map[i];
    return r->map[i];
}

/* Ordered-dither amplitude: the median, over the visible entries, of the
 * largest channel difference to the nearest other visible entry. */
static int qz_spread(const QzPalette *pal)
{
    int d[256], n = 0;
    for (int i = 0; i < pal->n; i++) {
        if (i == pal->transparent)
            continue;
        uint32_t bd = UINT32_MAX;
        int cheb = 0;
        int a[4] = {pal->rgba[i][0], pal->rgba[i][1], pal->rgba[i][2], pal->rgba[i][3]};
        for (int j = 0; j < pal->n; j++) {
            if (j == i || j == pal->transparent)
                continue;
            int b[4] = {pal->rgba[j][0], pal->rgba[j][1], pal->rgba[j][2], pal->rgba[j][3]};
            uint32_t dd = qz_dist(a, b);
            if (dd < bd) {
                bd = dd;
                cheb = 0;
                for (int k = 0; k < 3; k++)
                    cheb = abs(a[k] - b[k]) > cheb ? abs(a[k] - b[k]) : cheb;
            }
        }
        if (bd != UINT32_MAX) {
            int j = n++;
            for (; j > 0 && d[j - 1] > cheb; j--)
                d[j] = d[j - 1];
            d[j] = cheb;
        }
    }
    return n ? d[n / 2] : 0;
}

/* Ordered-dither offset at picture position (x, y): the Bayer threshold
 * mapped to (-spread/2, spread/2), rounded to the nearest level. */
static inline int qz_bayer_offset(int spread, int x, int y)
{
    int num = (2 * qz_bayer[y & 7][x & 7] - 63) * spread; /* offset * 128 */
    return num >= 0 ? (num + 64) / 128 : -((-num + 64) / 128);
}

/* One row without error diffusion (none or ordered). */
static void qz_row_plain(QzRemap *r, const uint8_t *src, int w, int ox, int y, bool ordered,
                         uint8_t *out, const uint8_t *keep)
{
    for (int x = 0; x < w; x++, src += 4) {
        if (keep && keep[x])
            continue;
        if (src[3] == 0 && r->pal->transparent >= 0) {
            out[x] = (uint8_t)r->pal->transparent;
            continue;
        }
        int q[4] = {src[0], src[1], src[2], src[3]};
        int i = qz_lookup(r, q);
        if (ordered && memcmp(r->pal->rgba[i], src, 4) != 0) { /* exact colours stay */
            int off = qz_bayer_offset(r->spread, ox + x, y);
            for (int k = 0; k < 3; k++)
                q[k] = qz_clamp255(q[k] + off);
            i = qz_lookup(r, q);
        }
        out[x] = (uint8_t)i;
    }
}

/* Round e/16 to the nearest integer (halves away from zero). */
static inline int qz_div16(int32_t e)
{
    return e >= 0 ? (e + 8) / 16 : -((-e + 8) / 16);
}

/* One Floyd-Steinberg row, left to right when dir = 1, right to left when
 * dir = -1. cur/nxt are this and the next row's errors, indexed x + 1. The
 * error passed on is 3/4 of the pixel's error, truncated toward zero, so
 * errors of one level are not spread: on the shared photos that raised the
 * PSNR from 34.5 to 37.4 dB (astronaut) and from 37.2 to 39.5 dB (coffee)
 * against full-strength diffusion, which spreads noise into smooth areas. */
static void qz_row_fs(QzRemap *r, const uint8_t *src, int w, int dir, uint8_t *out,
                      const uint8_t *keep)
{
    int32_t *cur = r->err[0], *nxt = r->err[1];
    for (int i = 0; i < w; i++) {
        int x = dir > 0 ? i : w - 1 - i;
        const uint8_t *p = src + 4 * x;
        int32_t *ec = cur + 4 * (x + 1);
        if (p[3] == 0 && r->pal->transparent >= 0) {
            if (!(keep && keep[x]))
                out[x] = (uint8_t)r->pal->transparent;
            continue; /* transparent pixels neither take nor pass error */
        }
        int q[4];
        for (int k = 0; k < 4; k++)
            q[k] = qz_clamp255(p[k] + qz_div16(ec[k]));
        if (!(keep && keep[x]))
            out[x] = (uint8_t)qz_lookup(r, q);
        const uint8_t *c = r->pal->rgba[out[x]];
        for (int k = 0; k < 4; k++) {
            int32_t e = (q[k] - c[k]) * 3 / 4; /* 75% strength, truncated: 1-level errors stay */
            ec[4 * dir + k] += 7 * e;
            nxt[4 * (x + 1 - dir) + k] += 3 * e;
            nxt[4 * (x + 1) + k] += 5 * e;
            nxt[4 * (x + 1 + dir) + k] += e;
        }
    }
}

/* Search over the palette without its transparent entry (a pixel with
 * alpha 0 goes to that entry directly, any other pixel to a visible one),
 * unless the transparent entry is all there is. */
static void qz_searchable(const QzPalette *pal, QzSearch *s, uint8_t *map)
{
    uint8_t col[256][4];
    int n = 0;
    for (int i = 0; i < pal->n; i++) {
        if (i == pal->transparent && pal->n > 1)
            continue;
        memcpy(col[n], pal->rgba[i], 4);
        map[n++] = (uint8_t)i;
    }
    qz_search_init(s, (const uint8_t(*)[4])col, n);
}

int qz_hist_usage(RsCtx *ctx, const QzHist *h, const QzPalette *pal, uint64_t *counts)
{
    QzEntry *e;
    size_t n;
    uint64_t ntrans;
    if (qz_entries(ctx, h, &e, &n, &ntrans) != RS_OK)
        return RS_ERR;
    QzSearch s;
    uint8_t map[256];
    qz_searchable(pal, &s, map);
    memset(counts, 0, (size_t)pal->n * sizeof *counts);
    if (pal->transparent >= 0)
        counts[pal->transparent] += ntrans;
    int guess = 0;
    for (size_t i = 0; i < n; i++) {
        int q[4] = {e[i].c[0], e[i].c[1], e[i].c[2], e[i].c[3]};
        guess = qz_search(&s, q, guess, NULL);
        counts[map[guess]] += e[i].n;
    }
    rs_free(ctx, e);
    return RS_OK;
}

static int qz_remap_setup(RsCtx *ctx, QzRemap *r, const QzPalette *pal, QzDither dither, int w)
{
    memset(r, 0, sizeof *r);
    r->pal = pal;
    qz_searchable(pal, &r->search, r->map);
    r->ckey = rs_calloc(ctx, (size_t)1 << QZ_CACHE_BITS, sizeof *r->ckey);
    r->cidx = rs_malloc(ctx, (size_t)1 << QZ_CACHE_BITS);
    if (!r->ckey || !r->cidx)
        return RS_ERR;
    if (dither == QZ_DITHER_ORDERED)
        r->spread = qz_spread(pal);
    if (dither == QZ_DITHER_FS) {
        for (int i = 0; i < 2; i++)
            if (!(r->err[i] = rs_calloc(ctx, ((size_t)w + 2) * 4, sizeof(int32_t))))
                return RS_ERR;
    }
    return RS_OK;
}

static void qz_remap_done(RsCtx *ctx, QzRemap *r)
{
    rs_free(ctx, r->ckey);
    rs_free(ctx, r->cidx);
    rs_free(ctx, r->err[0]);
    rs_free(ctx, r->err[1]);
}

int qz_remap_into(RsCtx *ctx, const RsImage *src, const QzPalette *pal, QzDither dither,
                  int ox, int oy, uint8_t *out, size_t out_stride, const uint8_t *keep,
                  size_t keep_stride)
{
    QzRemap r;
    int rc = qz_remap_setup(ctx, &r, pal, dither, src->w);
    for (int y = 0; rc == RS_OK && y < src->h; y++) {
        uint8_t *o = out + (size_t)y * out_stride;
        const uint8_t *kp = keep ? keep + (size_t)y * keep_stride : NULL;
        if (dither == QZ_DITHER_FS) {
            qz_row_fs(&r, rs_px(src, 0, y), src->w, (y & 1) ? -1 : 1, o, kp);
            int32_t *t = r.err[0]; /* the next row becomes current; clear the new next */
            r.err[0] = r.err[1];
            r.err[1] = t;
            memset(t, 0, ((size_t)src->w + 2) * 4 * sizeof *t);
        } else {
            qz_row_plain(&r, rs_px(src, 0, y), src->w, ox, oy + y,
                         dither == QZ_DITHER_ORDERED, o, kp);
        }
        rc = rs_tick(ctx, (uint64_t)src->w);
    }
    qz_remap_done(ctx, &r);
    return rc;
}

/* A new zeroed w x h RsIndexed. */
static RsIndexed *qz_indexed_new(RsCtx *ctx, int w, int h)
{
    if (rs_image_check_size(ctx, w, h, 0, 0) != RS_OK)
        return NULL;
    RsIndexed *ix = rs_malloc(ctx, sizeof *ix);
    if (!ix)
        return NULL;
    memset(ix, 0, sizeof *ix);
    ix->w = w;
    ix->h = h;
    ix->px = rs_calloc(ctx, (size_t)w, (size_t)h);
    if (!ix->px) {
        rs_free(ctx, ix);
        return NULL;
    }
    return ix;
}

RsIndexed *qz_remap(RsCtx *ctx, const RsImage *src, const QzPalette *pal, QzDither dither)
{
    RsIndexed *ix = qz_indexed_new(ctx, src->w, src->h);
    if (!ix)
        return NULL;
    ix->ncolors = pal->n;
    memcpy(ix->pal, pal->rgba, sizeof ix->pal);
    if (qz_remap_into(ctx, src, pal, dither, 0, 0, ix->px, (size_t)src->w, NULL, 0) != RS_OK) {
        rs_indexed_free(ctx, ix);
        return NULL;
    }
    return ix;
}

RsIndexed *qz_quantize(RsCtx *ctx, const RsImage *src, int ncolors, QzDither dither)
{
    if (qz_check_colors(ctx, ncolors) != RS_OK)
        return NULL;
    QzHist *h = qz_hist_new(ctx);
    if (!h)
        return NULL;
    QzPalette pal;
    int rc = qz_hist_add(ctx, h, src);
    if (rc == RS_OK)
        rc = qz_palette(ctx, h, ncolors, &pal);
    qz_hist_free(ctx, h);
    return rc == RS_OK ? qz_remap(ctx, src, &pal, dither) : NULL;
}

int qz_dither_parse(RsCtx *ctx, const char *name, QzDither *out)
{
    static const struct {
        const char *name;
        QzDither d;
    } names[] = {{"none", QZ_DITHER_NONE},
                 {"ordered", QZ_DITHER_ORDERED},
                 {"bayer", QZ_DITHER_ORDERED},
                 {"floyd-steinberg", QZ_DITHER_FS},
                 {"fs", QZ_DITHER_FS}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(name, names[i].name) == 0) {
            *out = names[i].d;
            return RS_OK;
        }
    return rs_fail(ctx, "unknown dither '%s' (expected none, ordered or floyd-steinberg)", name);
}

/* {====== Quality ======} */

double qz_mse(const RsImage *a, const RsImage *b)
{
    if (a->w != b->w || a->h != b->h)
        return -1;
    int nc = !rs_image_opaque(a) || !rs_image_opaque(b) ? 4 : 3;
    double sum = 0;
    for (int y = 0; y < a->h; y++) {
        const uint8_t *p = rs_px(a, 0, y), *q = rs_px(b, 0, y);
        uint64_t row = 0;
        for (int x = 0; x < a->w; x++)
            for (int k = 0; k < nc; k++) {
                int d = p[4 * x + k] - q[4 * x + k];
                row += (uint64_t)(d * d);
            }
        sum += (double)row;
    }
    return sum / ((double)a->w * a->h * nc);
}

double qz_psnr(const RsImage *a, const RsImage *b)
{
    double mse = qz_mse(a, b);
    if (mse < 0)
        return -1;
    if (mse == 0)
        return INFINITY;
    return 10.0 * log10(255.0 * 255.0 / mse);
}

RsImage *qz_expand(RsCtx *ctx, const RsIndexed *ix)
{
    RsImage *im = rs_image_new(ctx, ix->w, ix->h, NULL);
    if (!im)
        return NULL;
    for (int y = 0; y < ix->h; y++) {
        const uint8_t *s = ix->px + (size_t)y * ix->w;
        uint8_t *d = rs_px(im, 0, y);
        for (int x = 0; x < ix->w; x++)
            memcpy(d + 4 * x, ix->pal[s[x] < ix->ncolors ? s[x] : 0], 4);
    }
    return im;
}
