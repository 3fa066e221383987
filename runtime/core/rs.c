/* rs: runtime context, allocation funnel, errors and work counting. */
#include "rs.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Every block is preceded by this header; 16 bytes keeps max alignment. */
typedef union RsBlock {
    size_t size;
    max_align_t align;
} RsBlock;

static void *default_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    (void)ud;
    (void)osize;
    if (nsize == 0) {
        free(ptr);
        return NULL;
    }
    return realloc(ptr, nsize);
}

void rs_ctx_init(RsCtx *ctx)
{
    memset(ctx, 0, sizeof *ctx);
    ctx->alloc = default_alloc;
    ctx->steps = &ctx->own_steps;
}

int rs_mul2(size_t a, size_t b, size_t *out)
{
    if (a != 0 && b > SIZE_MAX / a)
        return 0;
    *out = a * b;
    return 1;
}

int rs_mul3(size_t a, size_t b, size_t c, size_t *out)
{
    size_t ab;
    return rs_mul2(a, b, &ab) && rs_mul2(ab, c, out);
}

void *rs_realloc(RsCtx *ctx, void *p, size_t n)
{
    RsBlock *old = p ? (RsBlock *)p - 1 : NULL;
    size_t osize = old ? old->size + sizeof(RsBlock) : 0;
    if (n > SIZE_MAX - sizeof(RsBlock)) {
        rs_fail(ctx, "out of memory");
        return NULL;
    }
    RsBlock *b = ctx->alloc(ctx->alloc_ud, old, osize, n + sizeof(RsBlock));
    if (!b) {
        rs_fail(ctx, "out of memory");
        return NULL;
    }
    b->size = n;
    return b + 1;
}

void *rs_malloc(RsCtx *ctx, size_t n)
{
    return rs_realloc(ctx, NULL, n);
}

void *rs_calloc(RsCtx *ctx, size_t count, size_t size)
{
    size_t n;
    if (!rs_mul2(count, size, &n)) {
        rs_fail(ctx, "out of memory");
        return NULL;
    }
    void *p = rs_malloc(ctx, n);
    if (p)
        memset(p, 0, n);
    return p;
}

void rs_free(RsCtx *ctx, void *p)
{
    if (!p)
        return;
    RsBlock *b = (RsBlock *)p - 1;
    ctx->alloc(ctx->alloc_ud, b, b->size + sizeof(RsBlock), 0);
}

int rs_grow(RsCtx *ctx, void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return RS_OK;
    size_t nc = *cap ? *cap : 64, bytes;
    while (nc < need) {
        if (nc > SIZE_MAX / 2)
            return rs_fail(ctx, "out of memory");
        nc *= 2;
    }
    if (!rs_mul2(nc, elem, &bytes))
        return rs_fail(ctx, "out of memory");
    void *q = rs_realloc(ctx, *p, bytes);
    if (!q)
        return RS_ERR;
    *p = q;
    *cap = nc;
    return RS_OK;
}

char *rs_strdup(RsCtx *ctx, const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = rs_malloc(ctx, n);
    if (d)
        memcpy(d, s, n);
    return d;
}

int rs_fail(RsCtx *ctx, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->err, sizeof ctx->err, fmt, ap);
    va_end(ap);
    if (!ctx->stopped)
        ctx->limit = RS_LIMIT_NONE;
    return RS_ERR;
}

int rs_fail_limit(RsCtx *ctx, RsLimit limit, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->err, sizeof ctx->err, fmt, ap);
    va_end(ap);
    if (!ctx->stopped)
        ctx->limit = limit;
    return RS_ERR;
}

/* {====== Limits ======} */

double rs_clock_wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

double rs_clock_cpu(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0)
        return 0;
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

const char *rs_limit_name(RsLimit limit)
{
    static const char *const names[RS_LIMIT_COUNT] = {
        "", "cpu_time", "wall_time", "steps", "memory", "depth", "canvas_side",
        "canvas_pixels", "stdout_bytes", "output_files", "output_bytes", "string_length",
        "list_length", "layers", "frames"};
    return limit > 0 && limit < RS_LIMIT_COUNT ? names[limit] : "";
}

int rs_stop(RsCtx *ctx, RsLimit limit, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->err, sizeof ctx->err, fmt, ap);
    va_end(ap);
    ctx->stopped = 1;
    ctx->limit = limit;
    return RS_STOP;
}

/* The first limit that is reached now, or `ahead` seconds from now, checked
 * cheapest first. */
static int check_limits(RsCtx *ctx, double ahead)
{
    if (ctx->max_steps && *ctx->steps >= ctx->max_steps)
        return rs_stop(ctx, RS_LIMIT_STEPS, "step limit of %llu reached",
                       (unsigned long long)ctx->max_steps);
    if (ctx->max_wall > 0 && rs_clock_wall() - ctx->wall_start + ahead >= ctx->max_wall)
        return rs_stop(ctx, RS_LIMIT_WALL, "wall time limit of %g second%s reached",
                       ctx->max_wall, ctx->max_wall == 1 ? "" : "s");
    if (ctx->max_cpu > 0 && rs_clock_cpu() + ahead >= ctx->max_cpu)
        return rs_stop(ctx, RS_LIMIT_CPU, "CPU time limit of %g second%s reached", ctx->max_cpu,
                       ctx->max_cpu == 1 ? "" : "s");
    return RS_OK;
}

/* Charge the pending work, then check the limits (`ahead` seconds on) and
 * the work hook. */
static int check(RsCtx *ctx, double ahead)
{
    if (ctx->stopped)
        return RS_STOP;
    uint64_t w = ctx->pending;
    ctx->pending = 0;
    ctx->step_rem += w;
    *ctx->steps += ctx->step_rem / 64;
    ctx->step_rem %= 64;
    if (check_limits(ctx, ahead) != RS_OK)
        return RS_STOP;
    int why = ctx->tick ? ctx->tick(ctx->tick_ud, w) : 0;
    if (why) {
        ctx->stopped = 1;
        ctx->limit = RS_LIMIT_NONE;
        if (why != RS_TICK_REASON)
            snprintf(ctx->err, sizeof ctx->err, "stopped");
        return RS_STOP;
    }
    return RS_OK;
}

int rs_check(RsCtx *ctx)
{
    return check(ctx, 0);
}

int rs_check_ahead(RsCtx *ctx, double seconds)
{
    return check(ctx, seconds > 0 ? seconds : 0);
}

int rs_poll(RsCtx *ctx)
{
    if (ctx->stopped)
        return RS_STOP;
    if (!(ctx->max_wall > 0 || ctx->max_cpu > 0 || ctx->tick))
        return RS_OK;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC_COARSE, &ts);
    double now = (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
    if (now < ctx->next_poll)
        return RS_OK;
    ctx->next_poll = now + 0.004;
    return rs_check(ctx);
}

int rs_tick_slow(RsCtx *ctx)
{
    return rs_check(ctx);
}
