#ifndef GFX_RS_H
#define GFX_RS_H
/*
 * rs: the runtime context shared by every runtime/ module.
 *
 * runtime/ is a C library that knows nothing of the gfxlab language. Every
 * entry point that can allocate, fail or run for long takes an RsCtx *:
 *   - all memory goes through rs_malloc/rs_realloc/rs_free, which call the
 *     context's allocator hook (so the interpreter can count bytes against a
 *     memory limit and a test can fail the Nth allocation);
 *   - a failing call returns a status (RS_ERR, -1) or NULL and leaves a
 *     one-line reason in ctx->err (no printing, no exit);
 *   - long loops call rs_tick(ctx, work) now and then; rs_tick is the one
 *     place where a run's steps, CPU time and wall time are checked against
 *     the limits kept in the context, so an encoder, a filter and the
 *     language's evaluator all stop the same way: the call fails with
 *     RS_STOP and ctx->limit says which limit was reached.
 *
 * The caller owns the RsCtx. rs_ctx_init gives a context that uses malloc and
 * never stops. Nothing here is global: two contexts are independent.
 */
#include <stddef.h>
#include <stdint.h>

enum { RS_OK = 0, RS_ERR = -1, RS_STOP = -2 };

/* Allocator hook, realloc-like: ptr NULL allocates, nsize 0 frees (return
 * NULL). osize is the old size of ptr (0 when ptr is NULL). Returns NULL iff
 * the request cannot be met. */
typedef void *(*RsAllocFn)(void *ud, void *ptr, size_t osize, size_t nsize);

/* Work hook: called at every check of the limits (see rs_tick) with the
 * work counted since the last call (pixels, triangles, iterations).
 * Nonzero means stop (a stop request: ctx->err becomes "stopped"), except
 * RS_TICK_REASON: stop with the reason the hook wrote into ctx->err. */
typedef int (*RsTickFn)(void *ud, uint64_t work);
#define RS_TICK_REASON 2

/* The limits a run can reach; rs_limit_name gives the name reports use. */
typedef enum RsLimit {
    RS_LIMIT_NONE = 0,
    RS_LIMIT_CPU,     /* "cpu_time": CPU seconds of the process */
    RS_LIMIT_WALL,    /* "wall_time": seconds since the run started */
    RS_LIMIT_STEPS,   /* "steps" */
    RS_LIMIT_MEMORY,  /* "memory" */
    RS_LIMIT_DEPTH,   /* "depth": nested calls */
    RS_LIMIT_SIDE,    /* "canvas_side" */
    RS_LIMIT_PIXELS,  /* "canvas_pixels": bytes of RGBA of one image */
    RS_LIMIT_STDOUT,  /* "stdout_bytes" */
    RS_LIMIT_FILES,   /* "output_files" */
    RS_LIMIT_BYTES,   /* "output_bytes" */
    RS_LIMIT_STRING,  /* "string_length" */
    RS_LIMIT_LIST,    /* "list_length" */
    RS_LIMIT_LAYERS,  /* "layers" */
    RS_LIMIT_FRAMES,  /* "frames" */
    RS_LIMIT_COUNT
} RsLimit;

struct RsFiles;

typedef struct RsCtx {
    RsAllocFn alloc;  /* allocator hook; never NULL after rs_ctx_init */
    void *alloc_ud;   /* passed to alloc */
    RsTickFn tick;    /* work hook, or NULL */
    void *tick_ud;    /* passed to tick */
    uint64_t pending; /* work counted since the last check */
    int stopped;      /* set once a limit or the hook stopped the run */
    char err[256];    /* reason for the last failure, "" if none */
    /* limits, checked by rs_tick and rs_check (0 = none) */
    uint64_t *steps;  /* the step counter charged (64 units of work = 1 step):
                         &own_steps, or the owner's own counter */
    uint64_t own_steps;
    uint64_t step_rem;/* work not yet a whole step (0..63) */
    uint64_t max_steps;
    double max_cpu;   /* CPU seconds of the process (all its threads) */
    double max_wall;  /* seconds of wall time after wall_start */
    double wall_start;/* rs_clock_wall() when the run started */
    RsLimit limit;    /* the limit that stopped the run, RS_LIMIT_NONE if none */
    double next_poll; /* rs_poll checks again at this coarse clock reading */
    struct RsFiles *files; /* the file policy (confine.h), NULL = paths as given */
} RsCtx;

/* Initialise ctx with malloc/free, no tick hook, no limits, no file policy
 * and an empty error. */
void rs_ctx_init(RsCtx *ctx);

/* {====== Memory ======}
 * Every block carries its size in a hidden header, so rs_free needs no size.
 * On failure these return NULL and set ctx->err to "out of memory". */
void *rs_malloc(RsCtx *ctx, size_t n);
void *rs_calloc(RsCtx *ctx, size_t count, size_t size); /* zeroed, overflow-checked */
void *rs_realloc(RsCtx *ctx, void *p, size_t n);
void rs_free(RsCtx *ctx, void *p);                       /* p may be NULL */
char *rs_strdup(RsCtx *ctx, const char *s);

/* Make room for need elements of size elem in the growable array *p of
 * capacity *cap (both updated; the capacity at least doubles). RS_OK, or
 * RS_ERR when out of memory (the array is then unchanged). */
int rs_grow(RsCtx *ctx, void **p, size_t *cap, size_t need, size_t elem);

/* Overflow-checked size arithmetic: store a*b (or a*b*c) in *out and return
 * 1, or return 0 if it does not fit in size_t. */
int rs_mul2(size_t a, size_t b, size_t *out);
int rs_mul3(size_t a, size_t b, size_t c, size_t *out);

/* {====== Errors and work ======} */

/* Format a reason into ctx->err and return RS_ERR (ctx->limit is cleared
 * unless the run has stopped). */
int rs_fail(RsCtx *ctx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The same for a request past a fixed limit (layers, frames, ...) that the
 * run survives: RS_ERR with ctx->limit set to `limit`. */
int rs_fail_limit(RsCtx *ctx, RsLimit limit, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Work units between two checks of the limits. */
#define RS_TICK_QUANTUM 65536u

/* Count `work` units (a pixel, a triangle, an iteration: 64 units make a
 * step). Returns RS_OK, or RS_STOP once a limit is reached or the hook asked
 * to stop; then ctx->stopped is set, ctx->limit names the limit (or is
 * RS_LIMIT_NONE for the hook) and ctx->err describes it ("CPU time limit of
 * 2 seconds reached", "stopped"). Cheap: the limits are checked every
 * RS_TICK_QUANTUM units. */
int rs_tick_slow(RsCtx *ctx);
static inline int rs_tick(RsCtx *ctx, uint64_t work)
{
    ctx->pending += work;
    if (ctx->pending < RS_TICK_QUANTUM && !ctx->stopped)
        return RS_OK;
    return rs_tick_slow(ctx);
}

/* Count work that cannot stop part way (an allocation): the next rs_tick
 * or rs_check sees it. */
static inline void rs_count(RsCtx *ctx, uint64_t work)
{
    ctx->pending += work;
}

/* Charge the pending work and check every limit now. RS_OK or RS_STOP. */
int rs_check(RsCtx *ctx);

/* Before a step that cannot stop part way and is expected to take about
 * `seconds` of CPU (a piece handed to a compressor): check every limit now,
 * and stop already if the step would carry the run past its CPU or wall
 * time limit, so a run ends within a step's length before the limit rather
 * than a step's length after it. RS_OK or RS_STOP (reason as rs_tick's). */
int rs_check_ahead(RsCtx *ctx, double seconds);

/* Check the limits if a few milliseconds have passed since the last
 * check (one coarse clock reading otherwise): for callers that cannot
 * count their work, such as the dispatcher of the language's builtins.
 * RS_OK or RS_STOP. */
int rs_poll(RsCtx *ctx);

/* Stop the run because `limit` was reached, with a reason (ctx->err).
 * Returns RS_STOP. */
int rs_stop(RsCtx *ctx, RsLimit limit, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* "cpu_time", "wall_time", "steps", ... ("" for RS_LIMIT_NONE). */
const char *rs_limit_name(RsLimit limit);

/* Seconds on the monotonic clock, and CPU seconds used by the process. */
double rs_clock_wall(void);
double rs_clock_cpu(void);

#endif
