#ifndef GFX_INDEXED_H
#define GFX_INDEXED_H
/*
 * indexed: a palette image (one byte per pixel indexing a palette of at most
 * 256 RGBA entries), the hand-off between the quantizer (quantize.h), which
 * makes one, and the palette writers (png_opt.h, the GIF encoder).
 *
 * Ownership: an RsIndexed and its px buffer are both allocated with
 * rs_malloc on the same RsCtx; rs_indexed_free frees both. Every index in px
 * must be < ncolors (writers check and refuse otherwise).
 */
#include "rs.h"

#include <stdint.h>

typedef struct RsIndexed {
    int w, h;            /* size in pixels, both >= 1 */
    uint8_t *px;         /* w*h indices, row-major, no padding */
    int ncolors;         /* palette entries in use, 1..256 */
    uint8_t pal[256][4]; /* palette, RGBA with straight alpha */
} RsIndexed;

/* Free an indexed image and its pixels; NULL is allowed. */
void rs_indexed_free(RsCtx *ctx, RsIndexed *im);

#endif
