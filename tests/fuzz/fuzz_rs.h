#ifndef GFX_FUZZ_RS_H
#define GFX_FUZZ_RS_H
/*
 * fuzz_rs: the runtime context the runtime/ fuzz targets run in. Memory goes
 * through a counting allocator that refuses to hold more than a cap (so a
 * hostile size ends as "out of memory", which is a normal outcome) and that
 * aborts if anything is still allocated when the input is done (a leak
 * through the rs funnel); work goes to a tick hook that asks to stop past a
 * budget (so a decoder that does not tick shows up as a libFuzzer timeout).
 *
 * Header-only: each target is one .c file built with
 * -fsanitize=fuzzer,address,undefined (CMake option GFX_FUZZ).
 */
#include "core/rs.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct FuzzRs {
    RsCtx ctx;
    size_t live, cap;     /* bytes held now, most allowed at once */
    uint64_t work, budget; /* work reported through the tick hook, where it stops */
} FuzzRs;

static void *fuzz_alloc(void *ud, void *p, size_t osize, size_t nsize)
{
    FuzzRs *f = ud;
    if (nsize == 0) {
        free(p);
        f->live -= osize;
        return NULL;
    }
    if (nsize > osize && nsize - osize > f->cap - f->live)
        return NULL;
    void *q = realloc(p, nsize);
    if (q)
        f->live = f->live - osize + nsize;
    return q;
}

static int fuzz_tick(void *ud, uint64_t work)
{
    FuzzRs *f = ud;
    f->work += work;
    return f->work > f->budget;
}

/* A context holding at most cap bytes that stops after budget work units. */
static void fuzz_rs_init(FuzzRs *f, size_t cap, uint64_t budget)
{
    rs_ctx_init(&f->ctx);
    f->live = 0;
    f->cap = cap;
    f->work = 0;
    f->budget = budget;
    f->ctx.alloc = fuzz_alloc;
    f->ctx.alloc_ud = f;
    f->ctx.tick = fuzz_tick;
    f->ctx.tick_ud = f;
}

/* Everything allocated must have been freed. */
static void fuzz_rs_done(FuzzRs *f)
{
    if (f->live != 0) {
        fprintf(stderr, "fuzz: %zu bytes still allocated through the rs funnel\n", f->live);
        abort();
    }
}

/* Every failure must leave a reason. */
static void fuzz_rs_reason(const FuzzRs *f)
{
    if (!f->ctx.err[0]) {
        fprintf(stderr, "fuzz: a call failed without a reason in ctx->err\n");
        abort();
    }
}

#endif
