/* term_enc: the byte buffer, base64, and the two protocols that carry a
 * whole picture file in base64 (kitty graphics, iTerm2 inline images). The
 * half-blocks are in term_blocks.c, the sixels in term_sixel.c. */
#include "term_enc.h"

#include "png_io.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <zlib.h>

/* {====== The buffer ======} */

void term_buf_free(RsCtx *ctx, TermBuf *b)
{
    rs_free(ctx, b->s);
    memset(b, 0, sizeof *b);
}

int term_buf_add(RsCtx *ctx, TermBuf *b, const void *p, size_t n)
{
    void *s = b->s;
    if (n + 1 > b->cap - b->len || !b->s) {
        if (rs_grow(ctx, &s, &b->cap, b->len + n + 1, 1) != RS_OK)
            return RS_ERR;
        b->s = s;
    }
    memcpy(b->s + b->len, p, n);
    b->len += n;
    b->s[b->len] = 0;
    return RS_OK;
}

int term_buf_str(RsCtx *ctx, TermBuf *b, const char *s)
{
    return term_buf_add(ctx, b, s, strlen(s));
}

int term_buf_fmt(RsCtx *ctx, TermBuf *b, const char *fmt, ...)
{
    char small[256];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return rs_fail(ctx, "cannot format terminal text");
    if ((size_t)n < sizeof small)
        return term_buf_add(ctx, b, small, (size_t)n);
    char *big = rs_malloc(ctx, (size_t)n + 1);
    if (!big)
        return RS_ERR;
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    int rc = term_buf_add(ctx, b, big, (size_t)n);
    rs_free(ctx, big);
    return rc;
}

int term_base64(RsCtx *ctx, TermBuf *b, const uint8_t *p, size_t n)
{
    static const char digits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char quad[4];
    for (size_t i = 0; i < n; i += 3) {
        /* three bytes (zeros past the end) make four six-bit digits */
        uint32_t v = (uint32_t)p[i] << 16;
        if (i + 1 < n)
            v |= (uint32_t)p[i + 1] << 8;
        if (i + 2 < n)
            v |= p[i + 2];
        quad[0] = digits[v >> 18 & 63];
        quad[1] = digits[v >> 12 & 63];
        quad[2] = i + 1 < n ? digits[v >> 6 & 63] : '=';
        quad[3] = i + 2 < n ? digits[v & 63] : '=';
        if (term_buf_add(ctx, b, quad, 4) != RS_OK)
            return RS_ERR;
    }
    return RS_OK;
}

/* {====== kitty ======} */

/* The pixels of im packed row after row (im may be a view with a stride). */
static uint8_t *packed_rgba(RsCtx *ctx, const RsImage *im, size_t *n)
{
    if (!rs_mul3((size_t)im->w, (size_t)im->h, 4, n)) {
        rs_fail(ctx, "out of memory");
        return NULL;
    }
    uint8_t *px = rs_malloc(ctx, *n);
    for (int y = 0; px && y < im->h; y++)
        memcpy(px + (size_t)y * im->w * 4, rs_px(im, 0, y), (size_t)im->w * 4);
    return px;
}

/* zlib's compress of n bytes into a new block (*zn bytes). */
static uint8_t *deflate_all(RsCtx *ctx, const uint8_t *p, size_t n, size_t *zn)
{
    uLongf cap = compressBound((uLong)n);
    uint8_t *z = rs_malloc(ctx, cap);
    if (!z)
        return NULL;
    if (compress2(z, &cap, p, (uLong)n, 6) != Z_OK) {
        rs_free(ctx, z);
        rs_fail(ctx, "cannot compress the picture for the terminal");
        return NULL;
    }
    *zn = cap;
    return z;
}

/* The keys of the first chunk: format, size, placement, name. */
static int kitty_keys(RsCtx *ctx, TermBuf *b, const RsImage *im, unsigned id, int cols, int rows)
{
    if (term_buf_fmt(ctx, b, "\033_Ga=T,f=32,o=z,q=2,C=1,s=%d,v=%d", im->w, im->h) != RS_OK)
        return RS_ERR;
    if (cols > 0 && rows > 0 && term_buf_fmt(ctx, b, ",c=%d,r=%d", cols, rows) != RS_OK)
        return RS_ERR;
    if (id && term_buf_fmt(ctx, b, ",i=%u", id) != RS_OK)
        return RS_ERR;
    return RS_OK;
}

int term_kitty(RsCtx *ctx, TermBuf *b, const RsImage *im, unsigned id, int cols, int rows)
{
    size_t n, zn;
    uint8_t *px = packed_rgba(ctx, im, &n);
    uint8_t *z = px ? deflate_all(ctx, px, n, &zn) : NULL;
    rs_free(ctx, px);
    TermBuf enc = {0};
    int rc = z ? term_base64(ctx, &enc, z, zn) : RS_ERR;
    rs_free(ctx, z);
    enum { CHUNK = 4096 };
    for (size_t at = 0; rc == RS_OK && at < enc.len; at += CHUNK) {
        size_t part = enc.len - at < CHUNK ? enc.len - at : CHUNK;
        int more = at + part < enc.len;
        if (at == 0 && (rc = kitty_keys(ctx, b, im, id, cols, rows)) == RS_OK)
            rc = term_buf_fmt(ctx, b, ",m=%d;", more);
        else if (at > 0)
            rc = term_buf_fmt(ctx, b, "\033_Gm=%d;", more);
        if (rc == RS_OK)
            rc = term_buf_add(ctx, b, enc.s + at, part);
        if (rc == RS_OK)
            rc = term_buf_str(ctx, b, "\033\\");
    }
    term_buf_free(ctx, &enc);
    return rc;
}

/* {====== iTerm2 ======} */

int term_iterm(RsCtx *ctx, TermBuf *b, const RsImage *im, int cols, int rows)
{
    uint8_t *png;
    size_t n;
    if (png_encode(ctx, im, NULL, &png, &n) != RS_OK)
        return RS_ERR;
    int rc = cols > 0 && rows > 0
                 ? term_buf_fmt(ctx, b, "\033]1337;File=inline=1;size=%zu;width=%d;height=%d;"
                                "preserveAspectRatio=1:", n, cols, rows)
                 : term_buf_fmt(ctx, b, "\033]1337;File=inline=1;size=%zu;width=%dpx;"
                                "height=%dpx;preserveAspectRatio=1:", n, im->w, im->h);
    if (rc == RS_OK)
        rc = term_base64(ctx, b, png, n);
    if (rc == RS_OK)
        rc = term_buf_str(ctx, b, "\a");
    rs_free(ctx, png);
    return rc;
}
