#ifndef GFX_TERM_ENC_H
#define GFX_TERM_ENC_H
/*
 * term_enc: pictures as terminal bytes, the preview encoders. Each one turns
 * an RGBA image into the escape sequences of one terminal protocol and
 * appends them to a growable byte buffer; nothing is written anywhere (the
 * caller sends the bytes to its terminal). The image is shown as it is, one
 * image pixel per screen pixel (per half cell for the half-blocks): fitting
 * it to the terminal is the caller's job (image/resample.h).
 *
 *   half-blocks  one character cell per 1x2 pixels: U+2580 (upper half
 *                block) in the top pixel's colour as 24-bit SGR foreground
 *                (38;2;r;g;b) over the bottom pixel's as background
 *                (48;2;r;g;b). Each row of cells ends with SGR 0, and with
 *                EL (erase to the end of the line) when asked, then "\n".
 *                An odd last pixel row is drawn over the default background.
 *   sixel        DEC sixel graphics: DCS P1=0;P2=1;P3=0 q, raster
 *                attributes "1;1;w;h, a palette of at most 256 colours
 *                (quantize.h, Floyd-Steinberg) as #n;2;r;g;b in percent,
 *                then bands of six rows, one pass per colour of the band,
 *                runs of four or more equal sixels as !count.
 *   kitty        the kitty graphics protocol: a=T (transmit and show),
 *                f=32 (RGBA), o=z (zlib), q=2 (no replies), C=1 (the cursor
 *                stays), the payload in base64 chunks of at most 4096 bytes
 *                (m=1 on all but the last).
 *   iterm        iTerm2's inline images: OSC 1337 ; File=inline=1;size=N;
 *                width=..;height=..;preserveAspectRatio=1 : base64 PNG BEL.
 *
 * Alpha: the kitty and iTerm2 forms keep it; the half-blocks and sixels are
 * composited onto an opaque background colour given by the caller.
 *
 * Ownership: a TermBuf is a plain struct the caller zero-initialises; its
 * bytes are allocated on the RsCtx and freed by term_buf_free. Every
 * function returns RS_OK, or RS_ERR with ctx->err set (out of memory); on
 * failure the buffer keeps what it had and may have grown.
 */
#include "core/image.h"

#include <stddef.h>
#include <stdint.h>

typedef struct TermBuf {
    char *s;        /* the bytes (NUL-terminated when len > 0), or NULL */
    size_t len;     /* bytes used */
    size_t cap;     /* bytes allocated */
} TermBuf;

/* {====== The buffer ======} */

void term_buf_free(RsCtx *ctx, TermBuf *b);

/* Append n bytes / a string / printf-formatted text. */
int term_buf_add(RsCtx *ctx, TermBuf *b, const void *p, size_t n);
int term_buf_str(RsCtx *ctx, TermBuf *b, const char *s);
int term_buf_fmt(RsCtx *ctx, TermBuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Append the base64 form (RFC 4648, with '=' padding) of n bytes. */
int term_base64(RsCtx *ctx, TermBuf *b, const uint8_t *p, size_t n);

/* {====== The encoders ======} */

/* Half-block cells of im: ceil(h / 2) lines of w cells. bg (RGB) is what
 * transparent pixels are composited onto; erase_eol adds EL before each
 * newline (for redrawing over older text). */
int term_blocks(RsCtx *ctx, TermBuf *b, const RsImage *im, const uint8_t bg[3], int erase_eol);

/* A sixel image of im composited onto bg (RGB). */
int term_sixel(RsCtx *ctx, TermBuf *b, const RsImage *im, const uint8_t bg[3]);

/* A kitty graphics image shown over cols x rows cells (c=, r=: the
 * terminal scales it; 0 x 0: one pixel per screen pixel), the cursor left
 * where it was (C=1). id > 0 names it (i=id): showing another image with
 * the same id replaces it on the screen; 0 leaves it unnamed. */
int term_kitty(RsCtx *ctx, TermBuf *b, const RsImage *im, unsigned id, int cols, int rows);

/* An iTerm2 inline image (a PNG of im) over cols x rows cells (width=,
 * height= in cells, aspect ratio kept; 0 x 0: its size in pixels). */
int term_iterm(RsCtx *ctx, TermBuf *b, const RsImage *im, int cols, int rows);

#endif
