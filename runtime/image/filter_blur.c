/* filter_blur: separable box and gaussian blurs (see filter.h).
 *
 * The engine streams the image once, in place:
 *   1. every source row is converted to a working line of int16 in Q7
 *      (value*128; premultiplied by alpha unless the image is opaque), padded
 *      on both sides through the edge mode, and filtered horizontally by a
 *      chain of 1-D stages;
 *   2. the filtered rows are pushed in order (j = -R .. h-1+R, R the total
 *      vertical radius, row j read through the edge mode) through the same
 *      chain of stages vertically, each stage keeping a ring of its last
 *      2r+1 input rows; the last stage yields output row y, which is
 *      converted back to RGBA8 and written over the image row y.
 * Output row y is written only after source row y+R was read, so later
 * reads of the rows near the top and bottom (edge reflections or wraps) come
 * from a cache of their filtered rows taken before anything was written.
 *
 * Stages: EXACT convolves with 2r+1 weights in Q14 that sum to 16384 (so a
 * flat area stays exactly flat); BOX is a running sum (constant cost per
 * pixel for any radius) scaled by 1/(2r+1) in float, rounded to nearest.
 * Every stage rounds back to Q7 (1/128 of a level). The inner loops use SSE2
 * where available and AVX2 when the CPU has it (checked at run time); the
 * scalar code computes the same integers (build with -DGFX_NO_SIMD or
 * -DGFX_NO_AVX2 to check).
 */
#include "filter.h"

#include "flt_priv.h"

#include <math.h>
#include <string.h>

#if defined(__SSE2__) && !defined(GFX_NO_SIMD)
#include <emmintrin.h>
#define BLUR_SSE2 1
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(GFX_NO_SIMD) && !defined(GFX_NO_AVX2)
#include <immintrin.h>
#define BLUR_AVX2 1 /* compiled per function, chosen at run time */
#endif

#define BLUR_MAX_STAGES 3
#define BLUR_MAX_TAPS 64
/* The exact kernel reaches 3 sigma each side (plus a pad); with
 * FLT_GAUSS_EXACT_MAX = 10 that is 62 taps. (An integer copy of the limit:
 * a cast of a floating constant is not a constant expression for clang.) */
#define BLUR_EXACT_MAX_INT 10
_Static_assert(2 * 3 * BLUR_EXACT_MAX_INT + 2 <= BLUR_MAX_TAPS,
               "the exact kernel's taps (plus a pad) must fit BLUR_MAX_TAPS");

typedef enum { ST_EXACT, ST_BOX } StageKind;

/* One 1-D stage, used both horizontally and vertically. */
typedef struct Stage {
    StageKind kind;
    int r;                      /* radius: the stage reads 2r+1 inputs */
    int16_t wq[BLUR_MAX_TAPS];  /* EXACT: Q14 weights, sum 16384; wq[2r+1] = 0 pads a pair */
    float inv;                  /* BOX: 1/(2r+1) */
    /* vertical state */
    int16_t *ring;              /* 2r+1 rows of n values */
    int32_t *acc;               /* BOX: running column sums, n values */
    int count;                  /* inputs received */
} Stage;

typedef struct Blur {
    RsImage *img;
    FltEdge edge;
    bool opaque;          /* no premultiplication needed */
    int w, h, n;          /* n = 4*w values per row */
    int nst;              /* stages */
    Stage st[BLUR_MAX_STAGES];
    int R;                /* total radius = sum of stage radii */
    int16_t *line[2];     /* padded work lines, (w + 2R)*4 values */
    int16_t *out;         /* a filtered row, n values */
    int16_t *cache;       /* filtered rows of the cached sources */
    int lo, hi;           /* sources [0, lo) and [hi, h) are cached */
} Blur;

/* {====== Conversions ======} */

/* RGBA8 row -> Q7 values (premultiplied unless opaque). */
static void to_q7(const uint8_t *src, int16_t *dst, int npx, bool opaque)
{
    if (opaque) {
        int i = 0, n = 4 * npx;
#if BLUR_SSE2
        const __m128i zero = _mm_setzero_si128();
        for (; i + 16 <= n; i += 16) {
            __m128i v = _mm_loadu_si128((const __m128i *)(src + i));
            _mm_storeu_si128((__m128i *)(dst + i), _mm_slli_epi16(_mm_unpacklo_epi8(v, zero), 7));
            _mm_storeu_si128((__m128i *)(dst + i + 8), _mm_slli_epi16(_mm_unpackhi_epi8(v, zero), 7));
        }
#endif
        for (; i < n; i++)
            dst[i] = (int16_t)(src[i] << 7);
        return;
    }
    for (int x = 0; x < npx; x++, src += 4, dst += 4) {
        unsigned a = src[3];
        for (int c = 0; c < 3; c++)
            dst[c] = (int16_t)((src[c] * a * 256u + 255u) / 510u); /* round(c*a*128/255) */
        dst[3] = (int16_t)(a << 7);
    }
}

/* Q7 values -> RGBA8 row (un-premultiplied unless opaque). */
static void from_q7(const int16_t *src, uint8_t *dst, int npx, bool opaque)
{
    if (opaque) {
        int i = 0, n = 4 * npx;
#if BLUR_SSE2
        const __m128i r = _mm_set1_epi16(64);
        for (; i + 16 <= n; i += 16) {
            __m128i a = _mm_loadu_si128((const __m128i *)(src + i));
            __m128i b = _mm_loadu_si128((const __m128i *)(src + i + 8));
            a = _mm_srai_epi16(_mm_adds_epi16(a, r), 7);
            b = _mm_srai_epi16(_mm_adds_epi16(b, r), 7);
            _mm_storeu_si128((__m128i *)(dst + i), _mm_packus_epi16(a, b));
        }
#endif
        for (; i < n; i++) {
            int v = (src[i] + 64) >> 7;
            dst[i] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
        }
        return;
    }
    for (int x = 0; x < npx; x++, src += 4, dst += 4) {
        int A = src[3];
        int a = (A + 64) >> 7;
        dst[3] = (uint8_t)(a < 0 ? 0 : a > 255 ? 255 : a);
        for (int c = 0; c < 3; c++) {
            int v = A > 0 ? (int)(((int64_t)src[c] * 510 + A) / (2 * (int64_t)A)) : 0;
            dst[c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
        }
    }
}

/* {====== 1-D kernels ======} */

#if BLUR_AVX2
/* AVX2 body of exact_v: 16 values per step, same integers.
 * Returns the number of values done (a multiple of 16). */
__attribute__((target("avx2"))) static int exact_v_avx2(const int16_t *const *rows, int16_t *out,
                                                        int n, const int16_t *wq, int taps)
{
    int i = 0;
    const __m256i half = _mm256_set1_epi32(8192);
    for (; i + 16 <= n; i += 16) {
        __m256i lo = half, hi = half;
        for (int k = 0; k < taps; k += 2) {
            __m256i a = _mm256_loadu_si256((const __m256i *)(rows[k] + i));
            __m256i b = _mm256_loadu_si256((const __m256i *)(rows[k + 1] + i));
            __m256i wk = _mm256_set1_epi32((int)(uint16_t)wq[k] | ((int)wq[k + 1] << 16));
            lo = _mm256_add_epi32(lo, _mm256_madd_epi16(_mm256_unpacklo_epi16(a, b), wk));
            hi = _mm256_add_epi32(hi, _mm256_madd_epi16(_mm256_unpackhi_epi16(a, b), wk));
        }
        /* unpack and pack both work within 128-bit lanes, so the order is restored */
        __m256i r = _mm256_packs_epi32(_mm256_srai_epi32(lo, 14), _mm256_srai_epi32(hi, 14));
        _mm256_storeu_si256((__m256i *)(out + i), r);
    }
    return i;
}

/* AVX-512BW: 32 values per step, same integers (lanes as in AVX2). */
__attribute__((target("avx512bw"))) static int exact_v_avx512(const int16_t *const *rows,
                                                              int16_t *out, int n,
                                                              const int16_t *wq, int taps)
{
    int i = 0;
    const __m512i half = _mm512_set1_epi32(8192);
    for (; i + 32 <= n; i += 32) {
        __m512i lo = half, hi = half;
        for (int k = 0; k < taps; k += 2) {
            __m512i a = _mm512_loadu_si512((const void *)(rows[k] + i));
            __m512i b = _mm512_loadu_si512((const void *)(rows[k + 1] + i));
            __m512i wk = _mm512_set1_epi32((int)(uint16_t)wq[k] | ((int)wq[k + 1] << 16));
            lo = _mm512_add_epi32(lo, _mm512_madd_epi16(_mm512_unpacklo_epi16(a, b), wk));
            hi = _mm512_add_epi32(hi, _mm512_madd_epi16(_mm512_unpackhi_epi16(a, b), wk));
        }
        __m512i r = _mm512_packs_epi32(_mm512_srai_epi32(lo, 14), _mm512_srai_epi32(hi, 14));
        _mm512_storeu_si512((void *)(out + i), r);
    }
    return i;
}

static bool have_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}

static bool have_avx512(void)
{
    return __builtin_cpu_supports("avx512bw");
}
#endif

/* out[i] = round(sum_k wq[k]*rows[k][i] / 16384), taps even. */
static void exact_v(const int16_t *const *rows, int16_t *out, int n, const int16_t *wq, int taps)
{
    int i = 0;
#if BLUR_AVX2
    if (have_avx512())
        i = exact_v_avx512(rows, out, n, wq, taps);
    else if (have_avx2())
        i = exact_v_avx2(rows, out, n, wq, taps);
#endif
#if BLUR_SSE2
    const __m128i half = _mm_set1_epi32(8192);
    for (; i + 8 <= n; i += 8) {
        __m128i lo = half, hi = half;
        for (int k = 0; k < taps; k += 2) {
            __m128i a = _mm_loadu_si128((const __m128i *)(rows[k] + i));
            __m128i b = _mm_loadu_si128((const __m128i *)(rows[k + 1] + i));
            __m128i wk = _mm_set1_epi32((int)(uint16_t)wq[k] | ((int)wq[k + 1] << 16));
            lo = _mm_add_epi32(lo, _mm_madd_epi16(_mm_unpacklo_epi16(a, b), wk));
            hi = _mm_add_epi32(hi, _mm_madd_epi16(_mm_unpackhi_epi16(a, b), wk));
        }
        lo = _mm_srai_epi32(lo, 14);
        hi = _mm_srai_epi32(hi, 14);
        _mm_storeu_si128((__m128i *)(out + i), _mm_packs_epi32(lo, hi));
    }
#endif
    for (; i < n; i++) {
        int32_t acc = 8192;
        for (int k = 0; k < taps; k++)
            acc += wq[k] * rows[k][i];
        out[i] = (int16_t)(acc >> 14);
    }
}

/* out[i] = round(sum_k wq[k]*in[i + 4k] / 16384): the same sum with row k
 * starting k pixels further along the one padded line. */
static void exact_h(const int16_t *in, int16_t *out, int n, const int16_t *wq, int taps)
{
    const int16_t *rows[BLUR_MAX_TAPS];
    for (int k = 0; k < taps; k++)
        rows[k] = in + 4 * k;
    exact_v(rows, out, n, wq, taps);
}

/* Round a float in +-2^22 to the nearest integer, ties to even, as
 * _mm_cvtps_epi32 does under the default rounding mode (no libm call). */
static inline int16_t round_q7(float x)
{
    float t = x + 12582912.0f; /* 1.5 * 2^23: the sum keeps no fraction bits */
    return (int16_t)(int)(t - 12582912.0f);
}

/* Horizontal box: out[i] = round(sum_{k=0..2r} in[i + 4k] * inv), i < n. */
static void box_h(const int16_t *in, int16_t *out, int n, int r, float inv)
{
#if BLUR_SSE2
    /* one pixel (4 channels) per step; the running sum is sequential */
    __m128i acc = _mm_setzero_si128();
    const __m128 vinv = _mm_set1_ps(inv);
    for (int k = 0; k < 2 * r; k++) {
        __m128i v = _mm_loadl_epi64((const __m128i *)(in + 4 * k));
        acc = _mm_add_epi32(acc, _mm_srai_epi32(_mm_unpacklo_epi16(v, v), 16));
    }
    const int16_t *padd = in + 8 * r, *psub = in;
    for (int i = 0; i < n; i += 4, padd += 4, psub += 4) {
        __m128i a = _mm_loadl_epi64((const __m128i *)padd);
        __m128i b = _mm_loadl_epi64((const __m128i *)psub);
        acc = _mm_add_epi32(acc, _mm_srai_epi32(_mm_unpacklo_epi16(a, a), 16));
        __m128i q = _mm_cvtps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(acc), vinv));
        _mm_storel_epi64((__m128i *)(out + i), _mm_packs_epi32(q, q));
        acc = _mm_sub_epi32(acc, _mm_srai_epi32(_mm_unpacklo_epi16(b, b), 16));
    }
#else
    int32_t s[4] = {0, 0, 0, 0};
    for (int k = 0; k < 2 * r; k++)
        for (int c = 0; c < 4; c++)
            s[c] += in[4 * k + c];
    const int16_t *add = in + 8 * r, *sub = in;
    for (int i = 0; i < n; i += 4, add += 4, sub += 4, out += 4)
        for (int c = 0; c < 4; c++) {
            s[c] += add[c];
            out[c] = round_q7((float)s[c] * inv);
            s[c] -= sub[c];
        }
#endif
}

/* Vertical box update: acc += add - sub (sub may be NULL); out = round(acc*inv). */
static void box_v(int32_t *acc, const int16_t *add, const int16_t *sub, int16_t *out, int n,
                  float inv)
{
    int i = 0;
#if BLUR_SSE2
    const __m128 vinv = _mm_set1_ps(inv);
    const __m128i zero = _mm_setzero_si128();
    for (; i + 8 <= n; i += 8) {
        __m128i a = _mm_loadu_si128((const __m128i *)(add + i));
        __m128i s = sub ? _mm_loadu_si128((const __m128i *)(sub + i)) : zero;
        __m128i alo = _mm_srai_epi32(_mm_unpacklo_epi16(a, a), 16);
        __m128i ahi = _mm_srai_epi32(_mm_unpackhi_epi16(a, a), 16);
        __m128i slo = _mm_srai_epi32(_mm_unpacklo_epi16(s, s), 16);
        __m128i shi = _mm_srai_epi32(_mm_unpackhi_epi16(s, s), 16);
        __m128i lo = _mm_add_epi32(_mm_loadu_si128((const __m128i *)(acc + i)), _mm_sub_epi32(alo, slo));
        __m128i hi = _mm_add_epi32(_mm_loadu_si128((const __m128i *)(acc + i + 4)), _mm_sub_epi32(ahi, shi));
        _mm_storeu_si128((__m128i *)(acc + i), lo);
        _mm_storeu_si128((__m128i *)(acc + i + 4), hi);
        __m128i qlo = _mm_cvtps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(lo), vinv));
        __m128i qhi = _mm_cvtps_epi32(_mm_mul_ps(_mm_cvtepi32_ps(hi), vinv));
        _mm_storeu_si128((__m128i *)(out + i), _mm_packs_epi32(qlo, qhi));
    }
#endif
    for (; i < n; i++) {
        acc[i] += add[i] - (sub ? sub[i] : 0);
        out[i] = round_q7((float)acc[i] * inv);
    }
}

/* {====== Stage set-up ======} */

/* Exact gaussian stage: Q14 weights of exp(-x^2/(2 sigma^2)), |x| <= ceil(3 sigma),
 * rounded, the centre adjusted so that they sum to exactly 16384. */
static void stage_exact(Stage *s, double sigma)
{
    int r = (int)ceil(3 * sigma);
    if (r < 1)
        r = 1;
    double wd[BLUR_MAX_TAPS], sum = 0;
    for (int k = -r; k <= r; k++) /* the centre is 1 even when 2 sigma^2 underflows to 0 */
        sum += wd[k + r] = k == 0 ? 1 : exp(-(double)k * k / (2 * sigma * sigma));
    int total = 0;
    memset(s, 0, sizeof *s);
    for (int k = 0; k <= 2 * r; k++)
        total += s->wq[k] = (int16_t)floor(wd[k] / sum * 16384 + 0.5);
    s->wq[r] = (int16_t)(s->wq[r] + 16384 - total);
    s->kind = ST_EXACT;
    s->r = r;
}

static void stage_box(Stage *s, int r)
{
    memset(s, 0, sizeof *s);
    s->kind = ST_BOX;
    s->r = r;
    s->inv = 1.0f / (float)(2 * r + 1);
}

/* Box widths for a 3-pass approximation of a gaussian (Kovesi 2010, after
 * Wells 1986): m passes of width wl and 3-m of wl+2, with
 * wl the largest odd integer <= sqrt(12 sigma^2/3 + 1). */
static void stages_boxes(Blur *b, double sigma)
{
    const int n = 3;
    double wi = sqrt(12 * sigma * sigma / n + 1);
    int wl = (int)floor(wi);
    if (wl % 2 == 0)
        wl--;
    int wu = wl + 2;
    double mi = (12 * sigma * sigma - n * wl * wl - 4.0 * n * wl - 3.0 * n) / (-4.0 * wl - 4);
    int m = (int)floor(mi + 0.5);
    m = m < 0 ? 0 : m > n ? n : m;
    b->nst = n;
    for (int i = 0; i < n; i++)
        stage_box(&b->st[i], ((i < m ? wl : wu) - 1) / 2);
}

/* {====== Horizontal pass: one source row -> one filtered row ======} */

static void blur_row_h(Blur *b, int sy, int16_t *dst)
{
    const uint8_t *src = rs_px(b->img, 0, sy);
    int16_t *pad = b->line[0], *tmp = b->line[1];
    int R = b->R, w = b->w;
    to_q7(src, pad + 4 * R, w, b->opaque);
    for (int j = -R; j < 0; j++) {
        int m = flt_edge_index(j, w, b->edge);
        to_q7(src + 4 * m, pad + 4 * (j + R), 1, b->opaque);
        m = flt_edge_index(w - 1 - j, w, b->edge);
        to_q7(src + 4 * m, pad + 4 * (w - 1 - j + R), 1, b->opaque);
    }
    int len = w + 2 * R; /* pixels in the current line */
    for (int i = 0; i < b->nst; i++) {
        const Stage *s = &b->st[i];
        int olen = len - 2 * s->r;
        int16_t *o = i == b->nst - 1 ? dst : tmp;
        if (s->kind == ST_EXACT)
            exact_h(pad, o, 4 * olen, s->wq, 2 * s->r + 2);
        else
            box_h(pad, o, 4 * olen, s->r, s->inv);
        if (o == tmp) {
            b->line[1] = pad;
            b->line[0] = tmp;
            pad = tmp;
            tmp = b->line[1];
        }
        len = olen;
    }
}

/* {====== Vertical pass ======} */

/* The filtered row of source j (any index; through the edge mode). A row
 * that has to be computed goes straight into the first stage's next ring
 * slot (stage_push then needs no copy). */
static const int16_t *blur_source(Blur *b, int j)
{
    int m = flt_edge_index(j, b->h, b->edge);
    if (m < b->lo)
        return b->cache + (size_t)m * b->n;
    if (m >= b->hi)
        return b->cache + (size_t)(b->lo + m - b->hi) * b->n;
    const Stage *s = &b->st[0];
    int16_t *dst = s->ring + (size_t)(s->count % (2 * s->r + 1)) * b->n;
    if (s->kind == ST_BOX && s->count >= 2 * s->r + 1)
        dst = b->out; /* the slot still holds the row the box subtracts */
    blur_row_h(b, m, dst);
    return dst;
}

/* Push one row into stage i; returns the stage's output row or NULL if its
 * window is not full yet. */
static const int16_t *stage_push(Blur *b, int i, const int16_t *row, int16_t *outbuf)
{
    Stage *s = &b->st[i];
    int k = 2 * s->r + 1, slot = s->count % k;
    int16_t *dst = s->ring + (size_t)slot * b->n;
    if (s->kind == ST_BOX) {
        const int16_t *sub = s->count >= k ? dst : NULL;
        if (s->count < k - 1) { /* still filling: accumulate only */
            for (int x = 0; x < b->n; x++)
                s->acc[x] += row[x];
            if (row != dst)
                memcpy(dst, row, (size_t)b->n * sizeof *row);
            s->count++;
            return NULL;
        }
        box_v(s->acc, row, sub, outbuf, b->n, s->inv);
        if (row != dst)
            memcpy(dst, row, (size_t)b->n * sizeof *row);
        s->count++;
        return outbuf;
    }
    if (row != dst)
        memcpy(dst, row, (size_t)b->n * sizeof *row);
    s->count++;
    if (s->count < k)
        return NULL;
    const int16_t *rows[BLUR_MAX_TAPS];
    for (int t = 0; t < k; t++)
        rows[t] = s->ring + (size_t)((s->count + t) % k) * b->n;
    rows[k] = rows[k - 1]; /* weight 0: pads the last pair */
    exact_v(rows, outbuf, b->n, s->wq, k + 1);
    return outbuf;
}

static int blur_vertical(RsCtx *ctx, Blur *b, int16_t *tmp)
{
    int y = 0;
    for (int j = -b->R; j < b->h + b->R; j++) {
        const int16_t *row = blur_source(b, j);
        for (int i = 0; i < b->nst && row; i++)
            row = stage_push(b, i, row, tmp + (size_t)i * b->n);
        if (!row)
            continue;
        from_q7(row, rs_px(b->img, 0, y), b->w, b->opaque);
        y++;
        if (rs_tick(ctx, (uint64_t)b->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* {====== Driver ======} */

static void blur_free(RsCtx *ctx, Blur *b)
{
    rs_free(ctx, b->line[0]);
    rs_free(ctx, b->line[1]);
    rs_free(ctx, b->out);
    rs_free(ctx, b->cache);
    for (int i = 0; i < b->nst; i++) {
        rs_free(ctx, b->st[i].ring);
        rs_free(ctx, b->st[i].acc);
    }
}

static int blur_alloc(RsCtx *ctx, Blur *b)
{
    size_t lw = ((size_t)b->w + 2 * (size_t)b->R) * 4 + 8;
    b->lo = b->h < b->R + 1 ? b->h : b->R + 1;
    b->hi = b->h - 1 - b->R > b->lo ? b->h - 1 - b->R : b->lo;
    size_t ncache = (size_t)b->lo + (size_t)(b->h - b->hi);
    b->line[0] = fltp_alloc(ctx, lw, sizeof(int16_t));
    b->line[1] = b->line[0] ? fltp_alloc(ctx, lw, sizeof(int16_t)) : NULL;
    b->out = b->line[1] ? fltp_alloc(ctx, (size_t)b->n * (BLUR_MAX_STAGES + 1), 2) : NULL;
    b->cache = b->out ? fltp_alloc(ctx, ncache * (size_t)b->n, sizeof(int16_t)) : NULL;
    if (!b->cache)
        return RS_ERR;
    /* the exact kernels read (and multiply by 0) a few values past a line */
    memset(b->line[0], 0, lw * sizeof(int16_t));
    memset(b->line[1], 0, lw * sizeof(int16_t));
    for (int i = 0; i < b->nst; i++) {
        Stage *s = &b->st[i];
        s->ring = fltp_alloc(ctx, (size_t)(2 * s->r + 1) * (size_t)b->n, sizeof(int16_t));
        if (!s->ring)
            return RS_ERR;
        if (s->kind == ST_BOX && !(s->acc = rs_calloc(ctx, (size_t)b->n, sizeof(int32_t))))
            return RS_ERR;
    }
    return RS_OK;
}

/* Run the stages set up in b over img (in place). */
static int blur_run(RsCtx *ctx, Blur *b, RsImage *img, FltEdge edge)
{
    b->img = img;
    b->edge = edge;
    b->w = img->w;
    b->h = img->h;
    b->n = 4 * img->w;
    b->opaque = fltp_opaque(img);
    b->R = 0;
    for (int i = 0; i < b->nst; i++)
        b->R += b->st[i].r;
    int rc = blur_alloc(ctx, b);
    for (int m = 0; rc == RS_OK && m < b->h; m++) {
        if (m == b->lo)
            m = b->hi;
        if (m >= b->h)
            break;
        size_t slot = m < b->lo ? (size_t)m : (size_t)(b->lo + m - b->hi);
        blur_row_h(b, m, b->cache + slot * b->n);
    }
    if (rc == RS_OK)
        rc = blur_vertical(ctx, b, b->out + b->n);
    blur_free(ctx, b);
    return rc;
}

static int blur_common(RsCtx *ctx, RsImage *img, const RsImage *sel, Blur *b, FltEdge edge)
{
    RsImage *orig;
    if (fltp_sel_save(ctx, img, sel, &orig) != RS_OK)
        return RS_ERR;
    int rc = blur_run(ctx, b, img, edge);
    return fltp_sel_apply(ctx, img, orig, sel, rc);
}

int flt_box_blur(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge)
{
    const char *op = "box_blur";
    if (fltp_check(ctx, op, img, sel) || fltp_irange(ctx, op, "radius", radius, 0, 2000) ||
        fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    if (radius == 0)
        return RS_OK;
    Blur b;
    memset(&b, 0, sizeof b);
    b.nst = 1;
    stage_box(&b.st[0], radius);
    return blur_common(ctx, img, sel, &b, edge);
}

int flt_gaussian(RsCtx *ctx, RsImage *img, const RsImage *sel, double sigma, FltEdge edge)
{
    const char *op = "gaussian";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "sigma", sigma, 0, 500) ||
        fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    if (sigma == 0)
        return RS_OK;
    Blur b;
    memset(&b, 0, sizeof b);
    if (sigma <= FLT_GAUSS_EXACT_MAX) {
        b.nst = 1;
        stage_exact(&b.st[0], sigma);
    } else {
        stages_boxes(&b, sigma);
    }
    return blur_common(ctx, img, sel, &b, edge);
}
