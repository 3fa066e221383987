/* d2_seed: boundary fill and flood fill, 4- or 8-connected, iterative
 * scan-line seed fill (after Heckbert, "A Seed Fill Algorithm", Graphics
 * Gems, 1990) with an explicit stack and a visited bitmap. */
#include "d2.h"

#include <string.h>

/* What a fill is looking for. */
typedef struct Seed {
    RsCanvas *c;
    const D2Fill *f;
    int boundary;        /* 1: inside = not the key colour; 0: inside = the key colour */
    uint8_t key_idx;     /* key palette index or RS_NOINDEX */
    uint8_t key_rgba[4]; /* key colour */
    uint8_t *seen;       /* visited bits over the clip rectangle */
    size_t seen_stride;  /* bytes per row of seen */
    int *stack;          /* pending seeds as (x, y) pairs */
    size_t top, cap;     /* used and allocated pairs */
} Seed;

/* Same colour as the key: by index when both have one, else by RGBA. */
static int is_key(const Seed *s, int x, int y)
{
    const RsCanvas *c = s->c;
    const uint8_t *ix = rs_canvas_plane(c);
    uint8_t idx = ix ? ix[(size_t)y * c->index_stride + x] : c->index_fill;
    if (idx != RS_NOINDEX && s->key_idx != RS_NOINDEX)
        return idx == s->key_idx;
    return memcmp(rs_px(c->img, x, y), s->key_rgba, 4) == 0;
}

static int seen(const Seed *s, int x, int y)
{
    size_t bx = (size_t)(x - s->c->cx0), by = (size_t)(y - s->c->cy0);
    return (s->seen[by * s->seen_stride + bx / 8] >> (bx & 7)) & 1;
}

/* A pixel the fill must still paint (the caller checks the clip). */
static int inside(const Seed *s, int x, int y)
{
    return !seen(s, x, y) && is_key(s, x, y) != s->boundary;
}

static void mark(Seed *s, int x0, int x1, int y)
{
    uint8_t *row = s->seen + (size_t)(y - s->c->cy0) * s->seen_stride;
    for (int x = x0; x <= x1; x++) {
        size_t bx = (size_t)(x - s->c->cx0);
        row[bx / 8] |= (uint8_t)(1u << (bx & 7));
    }
}

static int push(RsCtx *ctx, Seed *s, int x, int y)
{
    if (s->top == s->cap) {
        size_t ncap = s->cap ? s->cap * 2 : 256, bytes;
        if (!rs_mul3(ncap, 2, sizeof(int), &bytes))
            return rs_fail(ctx, "out of memory");
        int *n = rs_realloc(ctx, s->stack, bytes);
        if (!n)
            return RS_ERR;
        s->stack = n;
        s->cap = ncap;
    }
    s->stack[2 * s->top] = x;
    s->stack[2 * s->top + 1] = y;
    s->top++;
    return RS_OK;
}

/* Push the first pixel of every inside run of row y within x0..x1. */
static int push_runs(RsCtx *ctx, Seed *s, int x0, int x1, int y)
{
    const RsCanvas *c = s->c;
    if (y < c->cy0 || y > c->cy1)
        return RS_OK;
    if (x0 < c->cx0)
        x0 = c->cx0;
    if (x1 > c->cx1)
        x1 = c->cx1;
    int prev = 0;
    for (int x = x0; x <= x1; x++) {
        int in = inside(s, x, y);
        if (in && !prev && push(ctx, s, x, y) != RS_OK)
            return RS_ERR;
        prev = in;
    }
    return RS_OK;
}

/* Pop seeds until the stack is empty: grow each into its span, paint it and
 * queue the runs it touches above and below. */
static int seed_run(RsCtx *ctx, Seed *s, int conn)
{
    const RsCanvas *c = s->c;
    int d = conn == 8 ? 1 : 0;
    while (s->top > 0) {
        s->top--;
        int x = s->stack[2 * s->top], y = s->stack[2 * s->top + 1];
        if (!inside(s, x, y))
            continue;
        int xl = x, xr = x;
        while (xl > c->cx0 && inside(s, xl - 1, y))
            xl--;
        while (xr < c->cx1 && inside(s, xr + 1, y))
            xr++;
        mark(s, xl, xr, y);
        d2_fill_span(s->c, xl, xr, y, s->f);
        if (push_runs(ctx, s, xl - d, xr + d, y - 1) != RS_OK ||
            push_runs(ctx, s, xl - d, xr + d, y + 1) != RS_OK)
            return RS_ERR;
        if (rs_tick(ctx, (uint64_t)(xr - xl + 1) * 3) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

static int seed_fill(RsCtx *ctx, Seed *s, int x, int y, int conn)
{
    RsCanvas *c = s->c;
    if (conn != 4 && conn != 8)
        return rs_fail(ctx, "connectivity must be 4 or 8 (got %d)", conn);
    if (x < c->cx0 || x > c->cx1 || y < c->cy0 || y > c->cy1 || c->cx0 > c->cx1 ||
        c->cy0 > c->cy1)
        return RS_OK;
    size_t w = (size_t)(c->cx1 - c->cx0 + 1), h = (size_t)(c->cy1 - c->cy0 + 1);
    s->seen_stride = (w + 7) / 8;
    s->seen = rs_calloc(ctx, s->seen_stride, h);
    if (!s->seen)
        return RS_ERR;
    int r = push(ctx, s, x, y);
    if (r == RS_OK)
        r = seed_run(ctx, s, conn);
    rs_free(ctx, s->seen);
    rs_free(ctx, s->stack);
    return r;
}

int d2_boundary_fill(RsCtx *ctx, RsCanvas *c, int x, int y, const RsPaint *border,
                     const D2Fill *f, int conn)
{
    Seed s = {0};
    s.c = c;
    s.f = f;
    s.boundary = 1;
    s.key_idx = border->index;
    memcpy(s.key_rgba, border->rgba, 4);
    return seed_fill(ctx, &s, x, y, conn);
}

int d2_flood_fill(RsCtx *ctx, RsCanvas *c, int x, int y, const D2Fill *f, int conn)
{
    Seed s = {0};
    s.c = c;
    s.f = f;
    s.boundary = 0;
    if (!rs_read(c, x, y, s.key_rgba, &s.key_idx))
        return RS_OK;
    return seed_fill(ctx, &s, x, y, conn);
}
