#ifndef GFX_IMAGE_H
#define GFX_IMAGE_H
/*
 * image: the RGBA8 pixel buffer every runtime module draws into or reads.
 *
 * Pixels are 4 bytes R, G, B, A with straight (not premultiplied) alpha, rows
 * top to bottom, addressed by `stride` (bytes per row) so that a view of a
 * sub-rectangle shares the parent's memory without a copy.
 *
 * Ownership: rs_image_new returns an image that owns its pixels; free it with
 * rs_image_free. rs_image_view returns a non-owning view (free it too: that
 * frees only the struct). An image must not outlive the image it views.
 */
#include "rs.h"

#include <stdbool.h>
#include <stdint.h>

typedef struct RsImage {
    int w, h;        /* size in pixels, both >= 1 */
    size_t stride;   /* bytes from one row to the next, >= 4*w */
    uint8_t *px;     /* first byte of pixel (0,0) */
    bool owns;       /* true if px is ours to free */
} RsImage;

/* Hard ceilings that no configuration can raise. */
#define RS_MAX_SIDE 16384                     /* pixels per side */
#define RS_MAX_BYTES ((size_t)256 << 20)      /* 256 MiB of RGBA per image */

/* Pixel address; x, y must be in range. */
static inline uint8_t *rs_px(const RsImage *im, int x, int y)
{
    return im->px + (size_t)y * im->stride + (size_t)x * 4;
}

/* Check that a w x h RGBA image is allowed (1..max_side per side and at most
 * max_bytes of pixels; pass 0 for the hard ceilings). Returns RS_OK or RS_ERR
 * with a reason such as "image size 20000x10 exceeds the limit of 16384
 * pixels per side". */
int rs_image_check_size(RsCtx *ctx, long w, long h, int max_side, size_t max_bytes);

/* New w x h image filled with `rgba` (4 bytes, NULL = transparent black).
 * Checks the hard ceilings; filling counts one unit of work per pixel
 * (rs_count: seen by the next check of the limits). NULL on failure
 * (ctx->err says why). */
RsImage *rs_image_new(RsCtx *ctx, int w, int h, const uint8_t *rgba);

/* Non-owning view of the rectangle (x, y, w, h), which must lie inside im. */
RsImage *rs_image_view(RsCtx *ctx, const RsImage *im, int x, int y, int w, int h);

/* Deep copy (owning, tightly packed), counted as work like rs_image_new. */
RsImage *rs_image_clone(RsCtx *ctx, const RsImage *im);

/* Free an image or view; NULL is allowed. */
void rs_image_free(RsCtx *ctx, RsImage *im);

/* Fill every pixel with rgba (4 bytes). */
void rs_image_fill(RsImage *im, const uint8_t *rgba);

/* True if every pixel of im has alpha 255. */
bool rs_image_opaque(const RsImage *im);

/* True if both images have the same size and identical pixels. */
bool rs_image_equal(const RsImage *a, const RsImage *b);

#endif
