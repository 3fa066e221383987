#ifndef GFX_GIF_LZW_H
#define GFX_GIF_LZW_H
/*
 * gif_lzw: the LZW compressor behind gif_enc, for pixels that may be either
 * of two values. A pixel the screen already shows ("free") may be written
 * as its colour index or as the frame's transparent index; the compressor
 * picks, pixel by pixel, whichever extends the current dictionary string,
 * which gives longer strings (a smaller file) than deciding beforehand.
 * The output is a GIF image data stream framed in sub-blocks of at most 255
 * bytes, to be written with giflib's EGifPutCode/EGifPutCodeNext after
 * EGifPutImageDesc (which writes the minimum code size byte itself).
 *
 * Code stream rules (GIF89a appendix F): codes start at min_bits + 1 bits
 * and grow to 12; clear = 1 << min_bits, end = clear + 1. The dictionary is
 * reset with a clear code when the next code would be 4095, as giflib
 * does. (Keeping a full dictionary longer, a "deferred clear", and clearing
 * earlier were both tried; on the benchmark animations neither was smaller.)
 *
 * Ownership: a GifLzw is created by gif_lzw_new and freed by gif_lzw_free;
 * the output buffer belongs to it and is valid until the next encode.
 */
#include "core/rs.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct GifLzw GifLzw;

/* How free pixels are chosen. */
typedef enum GifLzwFree {
    GIF_LZW_COLOUR = 0, /* always the colour index (free is ignored) */
    GIF_LZW_ALT,        /* always the alternative (transparent) index */
    GIF_LZW_BEST        /* whichever continues the current string, looking one
                           pixel ahead; the alternative when both or neither do */
} GifLzwFree;

/* What to compress. */
typedef struct GifLzwIn {
    const uint8_t *px;   /* n indices, each < 1 << min_bits */
    const uint8_t *free; /* n flags (nonzero: the pixel may be alt instead), or NULL */
    size_t n;            /* pixel count, >= 1 */
    int alt;             /* the alternative (transparent) index */
    int min_bits;        /* minimum code size, 2..8 */
    GifLzwFree mode;     /* how free pixels are chosen */
} GifLzwIn;

/* New compressor whose output buffer is sized for images of up to
 * max_pixels pixels (so it never grows), or NULL (out of memory). */
GifLzw *gif_lzw_new(RsCtx *ctx, size_t max_pixels);

/* Free a compressor; NULL is allowed. */
void gif_lzw_free(RsCtx *ctx, GifLzw *z);

/* Compress in. On success *out and *len receive the framed data
 * (sub-blocks, without the final empty block), owned by z and valid until
 * the next call. Returns RS_OK, RS_ERR ("out of memory") or RS_STOP (a
 * limit of the run, seen through rs_tick every 65536 pixels). */
int gif_lzw_encode(RsCtx *ctx, GifLzw *z, const GifLzwIn *in, const uint8_t **out, size_t *len);

#endif
