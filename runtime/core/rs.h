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
 *   - long loops call rs_tick(ctx, work) now and then; when the hook says
 *     stop (a step or time limit was reached) the call fails with RS_STOP.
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

/* Work hook: called by long-running operations with the amount of work done
 * since the last call (pixels, triangles, iterations). Nonzero means stop. */
typedef int (*RsTickFn)(void *ud, uint64_t work);

typedef struct RsCtx {
    RsAllocFn alloc;  /* allocator hook; never NULL after rs_ctx_init */
    void *alloc_ud;   /* passed to alloc */
    RsTickFn tick;    /* work hook, or NULL for "never stop" */
    void *tick_ud;    /* passed to tick */
    uint64_t pending; /* work counted but not yet reported to tick */
    int stopped;      /* set once tick asked to stop */
    char err[256];    /* reason for the last failure, "" if none */
} RsCtx;

/* Initialise ctx with malloc/free, no tick hook and an empty error. */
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

/* Format a reason into ctx->err and return RS_ERR. */
int rs_fail(RsCtx *ctx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Count `work` units. Returns RS_OK, or RS_STOP (with ctx->err set to
 * "stopped") once the tick hook has asked to stop. Cheap: the hook is only
 * called every 65536 units. */
int rs_tick(RsCtx *ctx, uint64_t work);

#endif
