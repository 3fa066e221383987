#ifndef GFX_CHECK_H
#define GFX_CHECK_H
/*
 * check: the tiny assertion kit used by the C unit tests. Each failed check
 * prints file:line and the values; the test's main returns check_done(),
 * which is 1 if anything failed. Include in exactly one .c per test program.
 */
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_failures;
static int check_count;

#define CHECK(cond)                                                                       \
    do {                                                                                  \
        check_count++;                                                                    \
        if (!(cond)) {                                                                    \
            check_failures++;                                                             \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);      \
        }                                                                                 \
    } while (0)

#define CHECK_INT(a, b)                                                                   \
    do {                                                                                  \
        long long check_a_ = (long long)(a), check_b_ = (long long)(b);                   \
        check_count++;                                                                    \
        if (check_a_ != check_b_) {                                                       \
            check_failures++;                                                             \
            fprintf(stderr, "%s:%d: %s == %lld, expected %lld\n", __FILE__, __LINE__, #a, \
                    check_a_, check_b_);                                                  \
        }                                                                                 \
    } while (0)

#define CHECK_NEAR(a, b, eps)                                                             \
    do {                                                                                  \
        double check_a_ = (double)(a), check_b_ = (double)(b);                            \
        check_count++;                                                                    \
        if (!(fabs(check_a_ - check_b_) <= (eps))) {                                      \
            check_failures++;                                                             \
            fprintf(stderr, "%s:%d: %s == %.17g, expected %.17g (+-%g)\n", __FILE__,      \
                    __LINE__, #a, check_a_, check_b_, (double)(eps));                     \
        }                                                                                 \
    } while (0)

#define CHECK_STR(a, b)                                                                   \
    do {                                                                                  \
        const char *check_a_ = (a), *check_b_ = (b);                                      \
        check_count++;                                                                    \
        if (!check_a_ || strcmp(check_a_, check_b_) != 0) {                               \
            check_failures++;                                                             \
            fprintf(stderr, "%s:%d: %s == \"%s\", expected \"%s\"\n", __FILE__, __LINE__, \
                    #a, check_a_ ? check_a_ : "(null)", check_b_);                        \
        }                                                                                 \
    } while (0)

static inline int check_done(const char *name)
{
    if (check_failures)
        fprintf(stderr, "%s: %d of %d checks failed\n", name, check_failures, check_count);
    else
        printf("%s: %d checks passed\n", name, check_count);
    return check_failures ? 1 : 0;
}

/* FNV-1a 64 of a byte range: golden hashes of pixel buffers. */
static inline uint64_t check_fnv(const void *data, size_t n, uint64_t h)
{
    const uint8_t *p = data;
    if (!h)
        h = 1469598103934665603ULL;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

/* An allocator hook (the shape of RsAllocFn) that fails every request once
 * alloc_budget allocations have been granted: set alloc_budget = n and
 * ctx.alloc = failing_alloc to make allocation n + 1 fail. */
static inline int *check_alloc_budget(void)
{
    static int budget;
    return &budget;
}
#define alloc_budget (*check_alloc_budget())

static inline void *failing_alloc(void *ud, void *p, size_t os, size_t ns)
{
    (void)ud;
    (void)os;
    if (ns == 0) {
        free(p);
        return NULL;
    }
    if (alloc_budget-- <= 0)
        return NULL;
    return realloc(p, ns);
}

#endif
