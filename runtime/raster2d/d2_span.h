#ifndef GFX_D2_SPAN_H
#define GFX_D2_SPAN_H
/*
 * d2_span: the solid-span stores the fills share (internal to raster2d).
 *
 * A filled shape is a run of horizontal spans, most of them short (a
 * polygon's average about 30 pixels, a circle's about 100), so what a span
 * costs besides its bytes decides a fill's speed: these are inline, take a
 * span already clipped, and write the RGBA row in 16-byte stores (SSE2 on
 * x86-64, 8-byte ones elsewhere) and the palette-index plane, when the
 * canvas has one, in 16- or 8-byte stores. Nothing is owned.
 */
#include "core/canvas.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* n >= 1 pixels of colour v at d. Short runs are a few stores that may
 * overlap (each in phase with the pixels, so overlaps rewrite the same
 * colour), chosen by size instead of a loop whose exit the branch predictor
 * misses on every span; long ones store the middle 16-byte aligned (rows are
 * 4-byte aligned) between an unaligned head and tail. */
static inline void d2_store_px(uint8_t *d, size_t n, uint32_t v)
{
    uint8_t *e = d + 4 * n;
#if defined(__SSE2__)
    if (n >= 4) {
        __m128i q = _mm_set1_epi32((int)v);
        if (n <= 8) {
            _mm_storeu_si128((__m128i *)(void *)d, q);
            _mm_storeu_si128((__m128i *)(void *)(e - 16), q);
            return;
        }
        _mm_storeu_si128((__m128i *)(void *)d, q);
        _mm_storeu_si128((__m128i *)(void *)(d + 16), q);
        _mm_storeu_si128((__m128i *)(void *)(e - 32), q);
        _mm_storeu_si128((__m128i *)(void *)(e - 16), q);
        if (n <= 16)
            return;
        uint8_t *p = d + 32;
        if (!((uintptr_t)d & 3)) /* in phase: align the middle */
            p = (uint8_t *)(((uintptr_t)d + 16) & ~(uintptr_t)15);
        for (; p + 32 <= e - 16; p += 32) {
            _mm_storeu_si128((__m128i *)(void *)p, q);
            _mm_storeu_si128((__m128i *)(void *)(p + 16), q);
        }
        if (p + 16 <= e - 16)
            _mm_storeu_si128((__m128i *)(void *)p, q);
        return;
    }
#else
    if (n >= 4) {
        uint64_t w = (uint64_t)v << 32 | v;
        for (size_t i = 0; i + 2 <= n; i += 2)
            memcpy(d + 4 * i, &w, 8);
        memcpy(e - 8, &w, 8);
        return;
    }
#endif
    uint64_t q = (uint64_t)v << 32 | v;
    if (n >= 2) {
        memcpy(d, &q, 8);
        memcpy(e - 8, &q, 8);
    } else {
        memcpy(d, &v, 4);
    }
}

/* n >= 1 bytes of value v at d (the index plane), the same way: a few
 * overlapping stores by size, a loop of 16-byte stores for long runs. */
static inline void d2_store_index(uint8_t *d, size_t n, uint8_t v)
{
    uint8_t *e = d + n;
    uint64_t q = 0x0101010101010101ull * v;
#if defined(__SSE2__)
    if (n >= 16) {
        __m128i w = _mm_set1_epi8((char)v);
        _mm_storeu_si128((__m128i *)(void *)(e - 16), w);
        for (size_t i = 0; i + 16 <= n; i += 16)
            _mm_storeu_si128((__m128i *)(void *)(d + i), w);
        return;
    }
#else
    if (n >= 16) {
        for (size_t i = 0; i + 8 <= n; i += 8)
            memcpy(d + i, &q, 8);
        memcpy(e - 8, &q, 8);
        return;
    }
#endif
    if (n >= 8) {
        memcpy(d, &q, 8);
        memcpy(e - 8, &q, 8);
    } else if (n >= 4) {
        uint32_t w = (uint32_t)q;
        memcpy(d, &w, 4);
        memcpy(e - 4, &w, 4);
    } else {
        d[0] = v;
        d[n / 2] = v;
        d[n - 1] = v;
    }
}

/* Opaque COPY paint over pixels x0..x1 (x0 <= x1) of row y, already
 * clipped: the RGBA and, if the canvas keeps indices, the index plane. */
static inline void d2_span_solid(RsCanvas *c, int x0, int x1, int y, const RsPaint *p)
{
    size_t n = (size_t)(x1 - x0 + 1);
    uint32_t v;
    memcpy(&v, p->rgba, 4);
    d2_store_px(rs_px(c->img, x0, y), n, v);
    uint8_t *ix = rs_canvas_index_put(c, p->index);
    if (ix)
        d2_store_index(ix + (size_t)y * c->index_stride + (size_t)x0, n, p->index);
}

/* Ask for pixel (x, y) (and its index) ahead of a span's stores there, if
 * row y is inside the clip: a fill's rows are a stride apart, a step the
 * hardware prefetchers do not follow for short spans. No effect on pixels. */
static inline void d2_span_prefetch(const RsCanvas *c, int x, int y)
{
#if defined(__GNUC__)
    if (y < c->cy0 || y > c->cy1)
        return;
    __builtin_prefetch(rs_px(c->img, x, y), 1);
    if (c->index)
        __builtin_prefetch(c->index + (size_t)y * c->index_stride + (size_t)x, 1);
#else
    (void)c, (void)x, (void)y;
#endif
}

#endif
