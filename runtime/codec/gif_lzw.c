/* gif_lzw: GIF LZW compression with free pixels (see gif_lzw.h). */
#include "gif_lzw.h"

#include <stdbool.h>
#include <string.h>

#define LZW_SLOTS 16384 /* dictionary hash slots (at most 4096 entries) */
#define LZW_MAX 4095    /* the dictionary is cleared when the next code would be this */

struct GifLzw {
    uint32_t key[LZW_SLOTS];  /* stamp << 20 | prefix << 8 | pixel */
    uint16_t code[LZW_SLOTS]; /* the entry's code */
    uint32_t stamp;           /* dictionary generation 1..4095 (older keys are empty) */
    uint8_t *buf;             /* framed output */
    size_t cap, len;          /* its capacity and length */
    size_t blk;               /* position of the current sub-block's length byte */
    uint32_t acc;             /* bits not yet written */
    int nacc;                 /* how many */
    int clear, next, width;   /* clear code, next free code, current code width */
    int min_bits;             /* minimum code size */
    int failed;               /* out of memory while writing */
};

GifLzw *gif_lzw_new(RsCtx *ctx, size_t max_pixels)
{
    GifLzw *z = rs_calloc(ctx, 1, sizeof *z);
    if (!z)
        return NULL;
    z->stamp = 1;
    /* worst case: a 12-bit code per pixel, the clears, the sub-block bytes */
    size_t bytes = max_pixels / 2 * 3 + max_pixels / 1024 + 64;
    z->cap = bytes + bytes / 255 + 2;
    z->buf = rs_malloc(ctx, z->cap);
    if (!z->buf) {
        rs_free(ctx, z);
        return NULL;
    }
    return z;
}

void gif_lzw_free(RsCtx *ctx, GifLzw *z)
{
    if (!z)
        return;
    rs_free(ctx, z->buf);
    rs_free(ctx, z);
}

/* {====== Output ======} */

static void lzw_byte(RsCtx *ctx, GifLzw *z, uint8_t b)
{
    if (z->len + 2 > z->cap) {
        size_t cap = z->cap ? z->cap * 2 : 4096;
        uint8_t *nb = rs_realloc(ctx, z->buf, cap);
        if (!nb) {
            z->failed = 1;
            return;
        }
        z->buf = nb;
        z->cap = cap;
    }
    if (z->len == 0 || z->buf[z->blk] == 255) { /* start a sub-block */
        z->blk = z->len;
        z->buf[z->len++] = 0;
    }
    z->buf[z->len++] = b;
    z->buf[z->blk]++;
}

/* Write a code, least significant bit first; then widen codes once the
 * decoder's next entry (one behind ours) no longer fits. */
static void lzw_emit(RsCtx *ctx, GifLzw *z, int code)
{
    z->acc |= (uint32_t)code << z->nacc;
    z->nacc += z->width;
    while (z->nacc >= 8) {
        lzw_byte(ctx, z, (uint8_t)z->acc);
        z->acc >>= 8;
        z->nacc -= 8;
    }
    if (z->next >= 1 << z->width && z->width < 12)
        z->width++;
}

/* {====== Dictionary ======} */

static void lzw_reset(GifLzw *z)
{
    if (++z->stamp == 4096) {
        memset(z->key, 0, sizeof z->key);
        z->stamp = 1;
    }
    z->next = z->clear + 2;
    z->width = z->min_bits + 1;
}

static inline size_t lzw_slot(uint32_t k)
{
    uint32_t h = k * 0x9E3779B1u;
    return (h >> 18) & (LZW_SLOTS - 1);
}

/* The code of string (prefix, pixel), or -1; *slot receives where it is or
 * would go. */
static inline int lzw_find(const GifLzw *z, int prefix, int pixel, size_t *slot)
{
    uint32_t k = z->stamp << 20 | (uint32_t)prefix << 8 | (uint32_t)pixel;
    size_t i = lzw_slot(k & 0xFFFFF);
    while ((z->key[i] >> 20) == z->stamp) {
        if (z->key[i] == k)
            return z->code[i];
        i = (i + 1) & (LZW_SLOTS - 1);
    }
    *slot = i;
    return -1;
}

/* Emit the current string and start a new one with pixel v (whose string
 * (cur, v) was not found at slot). */
static void lzw_break(RsCtx *ctx, GifLzw *z, int cur, int v, size_t slot)
{
    lzw_emit(ctx, z, cur);
    if (z->next >= LZW_MAX) {
        lzw_emit(ctx, z, z->clear);
        lzw_reset(z);
        return;
    }
    z->key[slot] = z->stamp << 20 | (uint32_t)cur << 8 | (uint32_t)v;
    z->code[slot] = (uint16_t)z->next++;
}

/* Whether string `code` followed by pixel i + 1 (either value if it is
 * free) is in the dictionary: a one-pixel look-ahead. */
static bool lzw_next_ok(const GifLzw *z, const GifLzwIn *in, size_t i, int code)
{
    size_t slot;
    if (i + 1 >= in->n)
        return false;
    return lzw_find(z, code, in->px[i + 1], &slot) >= 0 ||
           (in->free[i + 1] && lzw_find(z, code, in->alt, &slot) >= 0);
}

/* GIF_LZW_BEST at free pixel i: extend cur with the alternative or with the
 * colour, preferring the one whose string also continues with the next
 * pixel (the alternative when both or neither do). Returns the extended
 * code, or -1 when neither extends cur: then *v is the value that starts
 * the next string (by the same rule) and *slot where (cur, *v) goes. */
static int lzw_choose(const GifLzw *z, const GifLzwIn *in, size_t i, int cur, int *v,
                      size_t *slot)
{
    size_t sa = 0, sv = 0;
    int ca = lzw_find(z, cur, in->alt, &sa), cv = lzw_find(z, cur, *v, &sv);
    if (ca >= 0 && cv >= 0)
        return !lzw_next_ok(z, in, i, ca) && lzw_next_ok(z, in, i, cv) ? cv : ca;
    if (ca >= 0 || cv >= 0)
        return ca >= 0 ? ca : cv;
    if (!lzw_next_ok(z, in, i, in->alt) && lzw_next_ok(z, in, i, *v)) {
        *slot = sv; /* start the next string with the colour */
        return -1;
    }
    *v = in->alt;
    *slot = sa;
    return -1;
}

int gif_lzw_encode(RsCtx *ctx, GifLzw *z, const GifLzwIn *in, const uint8_t **out, size_t *len)
{
    const uint8_t *px = in->px, *free = in->free;
    size_t n = in->n;
    int alt = in->alt;
    GifLzwFree mode = in->mode;
    z->len = 0;
    z->acc = 0;
    z->nacc = 0;
    z->failed = 0;
    z->min_bits = in->min_bits;
    z->clear = 1 << in->min_bits;
    lzw_reset(z);
    lzw_emit(ctx, z, z->clear);
    bool use_free = free && mode != GIF_LZW_COLOUR;
    int cur = use_free && free[0] ? alt : px[0];
    for (size_t i = 1; i < n; i++) {
        if ((i & 0xFFFF) == 0 && rs_tick(ctx, 0x10000) != RS_OK)
            return RS_STOP; /* a limit of the run: long frames stop part way */
        bool f = use_free && free[i];
        int v = f && mode == GIF_LZW_ALT ? alt : px[i];
        size_t slot = 0;
        int c;
        if (f && mode == GIF_LZW_BEST)
            c = lzw_choose(z, in, i, cur, &v, &slot);
        else
            c = lzw_find(z, cur, v, &slot);
        if (c >= 0) {
            cur = c;
            continue;
        }
        lzw_break(ctx, z, cur, v, slot);
        cur = v;
    }
    lzw_emit(ctx, z, cur);
    lzw_emit(ctx, z, z->clear + 1);
    if (z->nacc > 0)
        lzw_byte(ctx, z, (uint8_t)z->acc);
    if (z->failed)
        return rs_fail(ctx, "out of memory");
    *out = z->buf;
    *len = z->len;
    return RS_OK;
}
