/* d2_poly: pattern spans, scan-line polygon fill (aliased and anti-aliased)
 * and anti-aliased strokes built as polygons. */
#include "d2.h"
#include "d2_span.h"

#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

D2Pen d2_pen(const RsPaint *p)
{
    D2Pen pen;
    pen.paint = *p;
    pen.pattern = D2_STYLE_SOLID;
    pen.thickness = 1;
    return pen;
}

D2Fill d2_fill_solid(const RsPaint *p)
{
    D2Fill f;
    f.fg = *p;
    f.bg = *p;
    memset(f.pat, 0xFF, sizeof f.pat);
    return f;
}

int d2_check_coords(RsCtx *ctx, const double *xy, int n)
{
    for (int i = 0; i < 2 * n; i++) {
        if (!isfinite(xy[i]))
            return rs_fail(ctx, "non-finite coordinate");
        if (fabs(xy[i]) > D2_MAX_COORD)
            return rs_fail(ctx, "coordinate out of range (%g, limit %g)", xy[i], D2_MAX_COORD);
    }
    return RS_OK;
}

/* Write a clipped run with one paint. */
static void span_paint(RsCanvas *c, int x0, int x1, int y, const RsPaint *p)
{
    if (p->op == RS_OP_COPY)
        d2_span_solid(c, x0, x1, y, p);
    else
        rs_span(c, x0, x1, y, p);
}

static inline void fill_span(RsCanvas *c, int x0, int x1, int y, const D2Fill *f);

void d2_fill_span(RsCanvas *c, int x0, int x1, int y, const D2Fill *f)
{
    fill_span(c, x0, x1, y, f);
}

static inline void fill_span(RsCanvas *c, int x0, int x1, int y, const D2Fill *f)
{
    if (x0 > x1) {
        int t = x0;
        x0 = x1;
        x1 = t;
    }
    if (y < c->cy0 || y > c->cy1 || x1 < c->cx0 || x0 > c->cx1)
        return;
    if (x0 < c->cx0)
        x0 = c->cx0;
    if (x1 > c->cx1)
        x1 = c->cx1;
    unsigned row = f->pat[y & 7];
    if (row == 0xFF || row == 0) {
        span_paint(c, x0, x1, y, row ? &f->fg : &f->bg);
        return;
    }
    /* runs of equal bits, each written as one span */
    int x = x0;
    while (x <= x1) {
        int bit = (row >> (7 - (x & 7))) & 1, e = x;
        while (e + 1 <= x1 && (int)((row >> (7 - ((e + 1) & 7))) & 1) == bit)
            e++;
        span_paint(c, x, e, y, bit ? &f->fg : &f->bg);
        x = e + 1;
    }
}

void d2_fill_rect(RsCanvas *c, int x0, int y0, int x1, int y1, const D2Fill *f)
{
    if (y0 > y1) {
        int t = y0;
        y0 = y1;
        y1 = t;
    }
    if (y0 < c->cy0)
        y0 = c->cy0;
    if (y1 > c->cy1)
        y1 = c->cy1;
    for (int y = y0; y <= y1; y++)
        d2_fill_span(c, x0, x1, y, f);
}

/* {====== Edge table ======} */

/* A non-horizontal polygon edge, stored top to bottom. */
typedef struct Edge {
    double x0, y0;  /* upper end */
    double y1;      /* lower end's y (> y0) */
    double slope;   /* dx/dy */
    int row0;       /* aliased fill: first row at or below y0 (clamped to +-2^30) */
    int fixed;      /* 1 if both ends are within FIX_LIMIT/2: the aliased fill steps
                       x in 32.32, else recomputes it every row */
    int dir;        /* +1 if the contour goes downwards here, -1 upwards */
} Edge;

/* A crossing of the current sub-scanline (anti-aliased fill). */
typedef struct Cross {
    double x;
    int dir;
} Cross;

/* An active edge of the aliased fill. The list of them stays sorted by x
 * from row to row, so re-sorting it is nearly free. */
typedef struct Act {
    int64_t fx;     /* x at the current row, 32.32 */
    int64_t fdx;    /* step per row, for stepped edges */
    const Edge *e;  /* NULL for stepped edges; else x is recomputed from it every row */
    int end;        /* first row the edge no longer crosses */
    int dir;        /* +1 if the contour goes downwards here, -1 upwards */
} Act;

#define FIX_LIMIT 1073741824.0 /* 2^30: |x| that 32.32 fixed point holds with room */
#define FIX_ONE 4294967296.0

/* v (|v| <= FIX_LIMIT after clamping) in 32.32 fixed point, rounded. */
static int64_t to_fixed(double v)
{
    v = v < -FIX_LIMIT ? -FIX_LIMIT : v > FIX_LIMIT ? FIX_LIMIT : v;
    double u = v * FIX_ONE + 0.5; /* |u| <= 2^62 + 1/2 */
    int64_t t = (int64_t)u;       /* truncated; floor is one less below zero */
    return t > u ? t - 1 : t;
}

/* Scratch for one fill: edges sorted by y0, the active set and crossings. */
typedef struct Scan {
    Edge *e;
    int ne;
    int *act;       /* indices of active edges */
    int nact;
    Cross *cr;      /* crossings of one sub-scanline (anti-aliased fill) */
    Act *live;      /* active edges of the aliased fill, sorted by x */
    int nlive;
    int next_end;   /* aliased fill: first row at which a live edge ends */
    int next_row;   /* aliased fill: row0 of the next edge to activate (INT_MAX: none) */
    int far;        /* some edge is not stepped (an end beyond FIX_LIMIT/2) */
    double ymin, ymax, xmin, xmax;
    void *heap;     /* one block holding e, cr, live and act when not on the stack */
    RsCtx *ctx;     /* re-sorting counts its moves as work here */
    int stopped;    /* a limit was reached while sorting a row */
} Scan;

enum { SCAN_STACK_EDGES = 64 };

static void edge_add(Scan *s, const double *a, const double *b)
{
    if (a[1] == b[1])
        return;
    Edge *e = &s->e[s->ne++];
    int down = b[1] > a[1];
    const double *t = down ? a : b, *u = down ? b : a;
    e->x0 = t[0];
    e->y0 = t[1];
    e->y1 = u[1];
    e->row0 = t[1] <= -FIX_LIMIT ? -(int)FIX_LIMIT : t[1] >= FIX_LIMIT ? (int)FIX_LIMIT
                                                                     : (int)ceil(t[1]);
    e->slope = (u[0] - t[0]) / (u[1] - t[1]);
    e->fixed = fabs(t[0]) < FIX_LIMIT / 2 && fabs(u[0]) < FIX_LIMIT / 2;
    s->far |= !e->fixed;
    e->dir = down ? 1 : -1;
}

/* Insertion sort of edges by y0 (stable, so ties keep input order). */
static void edges_sort(Edge *e, int n)
{
    for (int i = 1; i < n; i++) {
        Edge k = e[i];
        int j = i - 1;
        while (j >= 0 && e[j].y0 > k.y0) {
            e[j + 1] = e[j];
            j--;
        }
        e[j + 1] = k;
    }
}

/* Merge sort fallback for big polygons (insertion sort is quadratic). */
static void edges_msort(Edge *e, Edge *tmp, int n)
{
    if (n <= 32) {
        edges_sort(e, n);
        return;
    }
    int h = n / 2;
    edges_msort(e, tmp, h);
    edges_msort(e + h, tmp, n - h);
    int i = 0, j = h, k = 0;
    while (i < h && j < n)
        tmp[k++] = e[j].y0 < e[i].y0 ? e[j++] : e[i++];
    while (i < h)
        tmp[k++] = e[i++];
    while (j < n)
        tmp[k++] = e[j++];
    memcpy(e, tmp, sizeof *e * (size_t)n);
}

/* Add every contour's edges and compute the bounding box. */
static void scan_edges(Scan *s, const double *xy, const int *counts, int ncont)
{
    s->ymin = s->xmin = INFINITY;
    s->ymax = s->xmax = -INFINITY;
    const double *p = xy;
    for (int k = 0; k < ncont; k++, p += 2 * counts[k - 1]) {
        int m = counts[k];
        for (int i = 0; i < m; i++) {
            const double *a = p + 2 * i, *b = p + 2 * ((i + 1) % m);
            edge_add(s, a, b);
            s->xmin = fmin(s->xmin, a[0]);
            s->xmax = fmax(s->xmax, a[0]);
            s->ymin = fmin(s->ymin, a[1]);
            s->ymax = fmax(s->ymax, a[1]);
        }
    }
}

/* Build the edge table of the contours. stack must hold SCAN_STACK_EDGES
 * edges' worth of scratch; bigger polygons use the heap. */
static int scan_build(RsCtx *ctx, Scan *s, const double *xy, const int *counts, int ncont,
                      void *stack, size_t stack_bytes)
{
    long total = 0;
    for (int k = 0; k < ncont; k++) {
        if (counts[k] < 0 || counts[k] > D2_MAX_POINTS || total > D2_MAX_POINTS)
            return rs_fail(ctx, "polygon has too many points (limit %d)", D2_MAX_POINTS);
        total += counts[k];
    }
    if (total > D2_MAX_POINTS)
        return rs_fail(ctx, "polygon has too many points (limit %d)", D2_MAX_POINTS);
    if (d2_check_coords(ctx, xy, (int)total) != RS_OK)
        return RS_ERR;
    size_t n = (size_t)total + 1;
    size_t each = 2 * sizeof(Edge) + sizeof(Cross) + sizeof(Act) + sizeof(int);
    size_t bytes = n * each;
    memset(s, 0, sizeof *s);
    s->ctx = ctx;
    char *mem = stack;
    if (bytes > stack_bytes) {
        mem = s->heap = rs_malloc(ctx, bytes);
        if (!mem)
            return RS_ERR;
    }
    s->e = (Edge *)mem;
    s->cr = (Cross *)(mem + n * 2 * sizeof(Edge));
    s->live = (Act *)(mem + n * (2 * sizeof(Edge) + sizeof(Cross)));
    s->act = (int *)(mem + n * (each - sizeof(int)));
    scan_edges(s, xy, counts, ncont);
    if (s->ne > 64)
        edges_msort(s->e, s->e + s->ne, s->ne);
    else
        edges_sort(s->e, s->ne);
    return RS_OK;
}

static void scan_free(RsCtx *ctx, Scan *s)
{
    rs_free(ctx, s->heap);
    s->heap = NULL;
}

/* Crossings of the horizontal line y with the active edges, sorted by x.
 * *next is the first edge (by y0) not yet activated. */
static int scan_cross(Scan *s, double y, int *next)
{
    while (*next < s->ne && s->e[*next].y0 <= y)
        s->act[s->nact++] = (*next)++;
    int m = 0, keep = 0;
    uint64_t moves = 0;
    for (int i = 0; i < s->nact; i++) {
        const Edge *e = &s->e[s->act[i]];
        if (e->y1 <= y)
            continue; /* finished: drop from the active set */
        s->act[keep++] = s->act[i];
        Cross c = {.x = e->x0 + (y - e->y0) * e->slope, .dir = e->dir};
        int j = m++;
        while (j > 0 && s->cr[j - 1].x > c.x) {
            s->cr[j] = s->cr[j - 1];
            j--;
        }
        s->cr[j] = c;
        moves += (uint64_t)(m - 1 - j) + 1;
        if (moves >= 65536 && !s->stopped) { /* many crossings: a long line to sort */
            s->stopped = rs_tick(s->ctx, moves) != RS_OK;
            moves = 0;
        }
    }
    s->nact = keep;
    return s->stopped ? 0 : m;
}

/* {====== Aliased fill ======} */


/* x of edge e at row y in 32.32. */
static int64_t edge_x_at(const Edge *e, int y)
{
    return to_fixed(e->x0 + (y - e->y0) * e->slope);
}

/* Activate edge e at row y (e->y0 <= y < e->y1; last is the last row drawn).
 * Edges with both ends near the canvas are stepped (exact integer steps, so
 * polygons sharing an edge agree on every row); far-away ones are
 * recomputed and clamped every row. */
static void act_start(Act *a, const Edge *e, int y, int last)
{
    a->fx = edge_x_at(e, y);
    a->fdx = fabs(e->slope) < FIX_LIMIT ? to_fixed(e->slope) : 0; /* else: one row */
    a->e = e->fixed ? NULL : e;
    a->end = e->y1 > last ? last + 1 : (int)ceil(e->y1); /* y1 <= row iff ceil(y1) <= row */
    a->dir = e->dir;
}

/* Sort the n live edges by x (insertion sort: they were sorted on the row
 * before). Counts the moves as work; RS_STOP if a limit is reached. */
static inline int live_sort(Scan *s, int n)
{
    Act *l = s->live;
    uint64_t moves = 0;
    for (int i = 1; i < n; i++) {
        if (l[i - 1].fx <= l[i].fx)
            continue;
        Act k = l[i];
        int j = i;
        while (j > 0 && l[j - 1].fx > k.fx) {
            l[j] = l[j - 1];
            j--;
        }
        l[j] = k;
        moves += (uint64_t)(i - j);
        if (moves >= 65536) { /* edges that cross a lot make a row long to sort */
            if (rs_tick(s->ctx, moves) != RS_OK)
                return RS_STOP;
            moves = 0;
        }
    }
    return RS_OK;
}

/* Drop the live edges that end at or before row y; s->next_end becomes
 * the first row at which another one ends. */
static void live_drop(Scan *s, int y)
{
    Act *l = s->live;
    int keep = 0, end = INT_MAX;
    for (int i = 0; i < s->nlive; i++) {
        if (l[i].end <= y)
            continue;
        if (keep != i)
            l[keep] = l[i];
        end = l[i].end < end ? l[i].end : end;
        keep++;
    }
    s->nlive = keep;
    s->next_end = end;
}

/* Move the live edges to row y: drop finished ones, step the others, add
 * those starting at y (*next is the first edge, by y0, not yet looked at),
 * sort. Returns the number of crossings, or -1 if a limit was reached. */
static inline int live_row(Scan *s, int y, int last, int *next)
{
    Act *l = s->live;
    if (y >= s->next_end)
        live_drop(s, y);
    int n = s->nlive, sorted = 1;
    if (s->far) {
        for (int i = 0; i < n; i++)
            l[i].fx = l[i].e ? edge_x_at(l[i].e, y) : l[i].fx + l[i].fdx;
        sorted = 0;
    } else { /* step, and see whether the order still holds (it mostly does) */
        int64_t prev = INT64_MIN;
        for (int i = 0; i < n; i++) {
            int64_t x = l[i].fx + l[i].fdx;
            l[i].fx = x;
            sorted &= prev <= x;
            prev = x;
        }
    }
    if (y >= s->next_row) {
        for (; *next < s->ne && s->e[*next].row0 <= y; (*next)++) { /* y0 <= y */
            const Edge *e = &s->e[*next];
            if (!(e->y1 > y))
                continue; /* between two rows: covers no pixel centre */
            act_start(&l[n], e, y, last);
            s->next_end = l[n].end < s->next_end ? l[n].end : s->next_end;
            n++;
            sorted = 0;
        }
        s->next_row = *next < s->ne ? s->e[*next].row0 : INT_MAX;
    }
    s->nlive = n;
    if (sorted) /* the sort would move nothing */
        return n;
    return live_sort(s, n) == RS_OK ? n : -1;
}

/* First pixel whose centre is at or right of the 32.32 x. */
static inline int fceil(int64_t fx)
{
    return (int)((fx + 0xFFFFFFFFLL) >> 32);
}

/* First pixel whose centre is at or right of the 32.32 x, within [lo, hi]. */
static int fceil_clamp(int64_t fx, int lo, int hi)
{
    if (fx <= (int64_t)lo << 32)
        return lo;
    if (fx > (int64_t)hi << 32)
        return hi;
    return fceil(fx);
}

/* Pixel index of the first centre at or right of x, clamped near [lo, hi]. */
static int ceil_clamp(double x, int lo, int hi)
{
    if (!(x > lo))
        return lo;
    if (x > hi)
        return hi;
    int i = (int)x; /* truncation: x > lo, so this is floor for x >= 0 and below */
    return i < x ? i + 1 : i;
}

/* Fill the spans of row y between the m sorted crossings: pixels whose
 * centre is in [xa, xb), by the rule. */
static inline void live_spans(RsCanvas *c, const Act *l, int m, D2Rule rule, int y, const D2Fill *f,
                       bool solid)
{
    int lo = c->cx0, hi = c->cx1 + 1, wind = 0;
    for (int i = 0; i + 1 < m; i += rule == D2_EVENODD ? 2 : 1) {
        if (rule != D2_EVENODD) {
            wind += l[i].dir;
            if (wind == 0)
                continue;
        }
        int a = fceil_clamp(l[i].fx, lo, hi), b = fceil_clamp(l[i + 1].fx, lo, hi) - 1;
        if (a > b)
            continue;
        if (solid)
            d2_span_solid(c, a, b, y, &f->fg); /* clipped already */
        else
            fill_span(c, a, b, y, f);
    }
}

/* First and last rows whose centres lie in [ymin, ymax), clipped. */
static int scan_rows(const RsCanvas *c, double ymin, double ymax, int *y0, int *y1)
{
    if (!(ymax > ymin) || ymax <= c->cy0 || ymin > c->cy1 + 1)
        return 0;
    *y0 = ceil_clamp(ymin, c->cy0, c->cy1 + 1);
    *y1 = ceil_clamp(ymax, c->cy0, c->cy1 + 1) - 1;
    return *y0 <= *y1;
}

/* Rows y0..y1 of the aliased fill of the edge table s. */
static int fill_rows(RsCtx *ctx, RsCanvas *c, Scan *s, int y0, int y1, D2Rule rule,
                     const D2Fill *f)
{
    bool solid = f->fg.op == RS_OP_COPY;
    for (int k = 0; k < 8; k++)
        solid = solid && f->pat[k] == 0xFF;
    bool fast = solid && rule == D2_EVENODD; /* the usual case, spans written inline */
    int lo = c->cx0, hi = c->cx1 + 1, next = 0;
    /* A polygon a pixel inside the clip needs no clamping: a stepped x
     * strays from its edge by at most 2^-33 pixel per row, so it stays in (lo, hi). */
    bool inside = s->xmin >= lo + 1.0 && s->xmax <= hi - 1.0;
    uint64_t work = 0;
    s->nlive = 0;
    s->next_end = INT_MAX;
    /* edges entirely above the first visible row never activate */
    while (next < s->ne && s->e[next].y1 <= y0)
        next++;
    s->next_row = next < s->ne ? s->e[next].row0 : INT_MAX;
    for (int y = y0; y <= y1; y++) {
        int m = live_row(s, y, y1, &next);
        if (m < 0)
            return RS_STOP;
        const Act *l = s->live;
        if (fast && inside) {
            for (int i = 0; i + 1 < m; i += 2) {
                int a = fceil(l[i].fx), b = fceil(l[i + 1].fx) - 1;
                if (a <= b) {
                    d2_span_solid(c, a, b, y, &f->fg);
                    d2_span_prefetch(c, a, y + 1); /* the next row */
                }
            }
        } else if (fast) {
            for (int i = 0; i + 1 < m; i += 2) {
                int a = fceil_clamp(l[i].fx, lo, hi), b = fceil_clamp(l[i + 1].fx, lo, hi) - 1;
                if (a <= b)
                    d2_span_solid(c, a, b, y, &f->fg);
            }
        } else {
            live_spans(c, l, m, rule, y, f, solid);
        }
        work += (uint64_t)m + 16;
        if (work >= 4096) {
            if (rs_tick(ctx, work) != RS_OK)
                return RS_STOP;
            work = 0;
        }
    }
    return rs_tick(ctx, work);
}

int d2_fill_polys(RsCtx *ctx, RsCanvas *c, const double *xy, const int *counts, int ncont,
                  D2Rule rule, const D2Fill *f)
{
    double stack[SCAN_STACK_EDGES * 16];
    Scan s;
    if (scan_build(ctx, &s, xy, counts, ncont, stack, sizeof stack) != RS_OK)
        return RS_ERR;
    int y0, y1, st = RS_OK;
    if (scan_rows(c, s.ymin, s.ymax, &y0, &y1))
        st = fill_rows(ctx, c, &s, y0, y1, rule, f);
    scan_free(ctx, &s);
    return st;
}

int d2_fill_poly(RsCtx *ctx, RsCanvas *c, const double *xy, int n, D2Rule rule,
                 const D2Fill *f)
{
    if (n < 3)
        return rs_fail(ctx, "a polygon needs at least 3 points (got %d)", n);
    return d2_fill_polys(ctx, c, xy, &n, 1, rule, f);
}

/* {====== Anti-aliased fill ======} */

enum { AA_SUB = 16, AA_ONE = 256 }; /* sub-scanlines per row, coverage units per pixel */

/* Add the coverage of the interval [xa, xb) of one sub-scanline to acc
 * (pixel px covers [px - 0.5, px + 0.5)); acc[0] is pixel x0. */
static void aa_add(int *acc, int x0, int x1, double xa, double xb)
{
    xa = fmax(xa, x0 - 0.5);
    xb = fmin(xb, x1 + 0.5);
    if (!(xb > xa))
        return;
    int pa = (int)floor(xa + 0.5), pb = (int)floor(xb + 0.5);
    if (pb > x1)
        pb = x1;
    if (pa == pb) {
        acc[pa - x0] += (int)((xb - xa) * AA_ONE + 0.5);
        return;
    }
    acc[pa - x0] += (int)((pa + 0.5 - xa) * AA_ONE + 0.5);
    for (int p = pa + 1; p < pb; p++)
        acc[p - x0] += AA_ONE;
    acc[pb - x0] += (int)((xb - (pb - 0.5)) * AA_ONE + 0.5);
}

/* Accumulate one sub-scanline's spans (by the rule) into acc. */
static void aa_subline(Scan *s, int m, D2Rule rule, int *acc, int x0, int x1)
{
    int wind = 0;
    for (int i = 0; i + 1 < m; i++) {
        if (rule == D2_EVENODD) {
            if (i & 1)
                continue;
        } else {
            wind += s->cr[i].dir;
            if (wind == 0)
                continue;
        }
        aa_add(acc, x0, x1, s->cr[i].x, s->cr[i + 1].x);
    }
}

/* Write one row's accumulated coverage and clear it. */
static void aa_flush(RsCanvas *c, int *acc, int x0, int x1, int y, const RsPaint *p)
{
    for (int x = x0; x <= x1; x++) {
        int a = acc[x - x0];
        if (a > 0) {
            int cov = (a * 255 + AA_SUB * AA_ONE / 2) / (AA_SUB * AA_ONE);
            rs_plot_cov(c, x, y, p, cov > 255 ? 255 : cov);
        }
        acc[x - x0] = 0;
    }
}

int d2_fill_polys_aa(RsCtx *ctx, RsCanvas *c, const double *xy, const int *counts,
                     int ncont, D2Rule rule, const RsPaint *p)
{
    double stack[SCAN_STACK_EDGES * 16];
    Scan s;
    if (scan_build(ctx, &s, xy, counts, ncont, stack, sizeof stack) != RS_OK)
        return RS_ERR;
    int st = RS_OK, y0, y1, x0 = c->cx0, x1 = c->cx1, next = 0;
    if (s.xmin > x1 + 1.0 || s.xmax < x0 - 1.0)
        x1 = x0 - 1; /* entirely left or right of the clip */
    else if (s.xmin > x0 + 1.0)
        x0 = (int)floor(s.xmin) - 1;
    if (x1 >= x0 && s.xmax < x1 - 1.0)
        x1 = (int)ceil(s.xmax) + 1;
    if (x0 <= x1 && scan_rows(c, s.ymin - 0.5, s.ymax + 0.5, &y0, &y1)) {
        int *acc = rs_calloc(ctx, (size_t)(x1 - x0 + 1), sizeof *acc);
        if (!acc)
            st = RS_ERR;
        for (int y = y0; acc && y <= y1 && st == RS_OK; y++) {
            for (int k = 0; k < AA_SUB; k++) {
                double sy = y - 0.5 + (k + 0.5) / AA_SUB;
                aa_subline(&s, scan_cross(&s, sy, &next), rule, acc, x0, x1);
            }
            aa_flush(c, acc, x0, x1, y, p);
            st = s.stopped ? RS_STOP : rs_tick(ctx, (uint64_t)(x1 - x0 + 1));
        }
        rs_free(ctx, acc);
    }
    scan_free(ctx, &s);
    return st;
}

/* {====== Anti-aliased strokes ======} */

/* Vertices of a disc polygon for a given radius (enough to look round). */
static int disc_points(double r)
{
    int n = (int)ceil(r * 2.0) + 8;
    return n > 64 ? 64 : n;
}

/* Append a clockwise-on-screen rectangle around segment a-b with half width h. */
static int put_quad(double *o, const double *a, const double *b, double h)
{
    double dx = b[0] - a[0], dy = b[1] - a[1], len = hypot(dx, dy);
    if (!(len > 0))
        return 0;
    double nx = -dy / len * h, ny = dx / len * h;
    double q[8] = {a[0] + nx, a[1] + ny, b[0] + nx, b[1] + ny,
                   b[0] - nx, b[1] - ny, a[0] - nx, a[1] - ny};
    memcpy(o, q, sizeof q);
    return 4;
}

/* Append a disc of n vertices around p, with the same orientation as put_quad. */
static int put_disc(double *o, const double *p, double h, int n)
{
    for (int k = 0; k < n; k++) {
        double t = -2.0 * 3.14159265358979323846 * k / n;
        o[2 * k] = p[0] + h * cos(t);
        o[2 * k + 1] = p[1] + h * sin(t);
    }
    return n;
}

int d2_stroke_aa(RsCtx *ctx, RsCanvas *c, const double *xy, int n, bool closed, double width,
                 const RsPaint *p)
{
    if (n < 1 || n > D2_MAX_POINTS / 128)
        return rs_fail(ctx, "a stroke needs 1..%d points (got %d)", D2_MAX_POINTS / 128, n);
    if (d2_check_coords(ctx, xy, n) != RS_OK)
        return RS_ERR;
    if (!(width > 0) || !isfinite(width))
        return RS_OK;
    double h = width / 2;
    int nd = disc_points(h), nseg = closed && n > 2 ? n : n - 1;
    size_t cap = (size_t)nseg * 4 + (size_t)n * (size_t)nd;
    double *pts = rs_malloc(ctx, cap * 2 * sizeof *pts);
    int *counts = rs_malloc(ctx, ((size_t)nseg + (size_t)n) * sizeof *counts);
    int st = RS_ERR, nc = 0;
    size_t used = 0;
    if (pts && counts) {
        for (int i = 0; i < nseg; i++) {
            int k = put_quad(pts + 2 * used, xy + 2 * i, xy + 2 * ((i + 1) % n), h);
            if (k)
                counts[nc++] = k;
            used += (size_t)k;
        }
        for (int i = 0; i < n; i++) {
            counts[nc++] = put_disc(pts + 2 * used, xy + 2 * i, h, nd);
            used += (size_t)nd;
        }
        st = d2_fill_polys_aa(ctx, c, pts, counts, nc, D2_NONZERO, p);
    }
    rs_free(ctx, pts);
    rs_free(ctx, counts);
    return st;
}
