#ifndef GFX_BENCH_MEDIAN_H
#define GFX_BENCH_MEDIAN_H
/* median: the median of a few measurements (the benches report medians of
 * per-round ratios). Header-only, for the bench programs. */
#include <stdlib.h>
#include <string.h>

static int bench_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of v[0..n), n <= 64 (v is not changed). */
static inline double median(const double *v, int n)
{
    double w[64];
    n = n > 64 ? 64 : n;
    memcpy(w, v, sizeof *w * (size_t)n);
    qsort(w, (size_t)n, sizeof *w, bench_cmp_double);
    return n % 2 ? w[n / 2] : (w[n / 2 - 1] + w[n / 2]) / 2;
}

#endif
