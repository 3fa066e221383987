/* image: RGBA8 buffers with checked sizes and stride-addressed views. */
#include "image.h"

#include <string.h>

int rs_image_check_size(RsCtx *ctx, long w, long h, int max_side, size_t max_bytes)
{
    if (max_side <= 0 || max_side > RS_MAX_SIDE)
        max_side = RS_MAX_SIDE;
    if (max_bytes == 0 || max_bytes > RS_MAX_BYTES)
        max_bytes = RS_MAX_BYTES;
    if (w < 1 || h < 1)
        return rs_fail(ctx, "image size %ldx%ld is empty (each side must be at least 1)", w, h);
    if (w > max_side || h > max_side)
        return rs_fail(ctx, "image size %ldx%ld exceeds the limit of %d pixels per side", w, h,
                       max_side);
    size_t bytes;
    if (!rs_mul3((size_t)w, (size_t)h, 4, &bytes) || bytes > max_bytes)
        return rs_fail(ctx, "image size %ldx%ld exceeds the limit of %zu MiB of pixels", w, h,
                       max_bytes >> 20);
    return RS_OK;
}

RsImage *rs_image_new(RsCtx *ctx, int w, int h, const uint8_t *rgba)
{
    if (rs_image_check_size(ctx, w, h, 0, 0) != RS_OK)
        return NULL;
    RsImage *im = rs_malloc(ctx, sizeof *im);
    if (!im)
        return NULL;
    im->w = w;
    im->h = h;
    im->stride = (size_t)w * 4;
    im->owns = true;
    im->px = rs_malloc(ctx, im->stride * (size_t)h);
    if (!im->px) {
        rs_free(ctx, im);
        return NULL;
    }
    static const uint8_t clear[4] = {0, 0, 0, 0};
    uint32_t v;
    memcpy(&v, rgba ? rgba : clear, 4);
    for (int y = 0; y < h; y++) {
        uint8_t *row = rs_px(im, 0, y);
        for (int x = 0; x < w; x++)
            memcpy(row + 4 * x, &v, 4);
    }
    rs_count(ctx, (uint64_t)w * (uint64_t)h); /* the first touch of its pages is work */
    return im;
}

RsImage *rs_image_view(RsCtx *ctx, const RsImage *im, int x, int y, int w, int h)
{
    RsImage *v = rs_malloc(ctx, sizeof *v);
    if (!v)
        return NULL;
    v->w = w;
    v->h = h;
    v->stride = im->stride;
    v->px = rs_px(im, x, y);
    v->owns = false;
    return v;
}

RsImage *rs_image_clone(RsCtx *ctx, const RsImage *im)
{
    RsImage *c = rs_image_new(ctx, im->w, im->h, NULL);
    if (!c)
        return NULL;
    for (int y = 0; y < im->h; y++)
        memcpy(rs_px(c, 0, y), rs_px(im, 0, y), (size_t)im->w * 4);
    rs_count(ctx, (uint64_t)im->w * (uint64_t)im->h);
    return c;
}

void rs_image_free(RsCtx *ctx, RsImage *im)
{
    if (!im)
        return;
    if (im->owns)
        rs_free(ctx, im->px);
    rs_free(ctx, im);
}

void rs_image_fill(RsImage *im, const uint8_t *rgba)
{
    uint32_t v;
    memcpy(&v, rgba, 4);
    for (int y = 0; y < im->h; y++) {
        uint8_t *row = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++)
            memcpy(row + 4 * x, &v, 4);
    }
}

bool rs_image_equal(const RsImage *a, const RsImage *b)
{
    if (a->w != b->w || a->h != b->h)
        return false;
    for (int y = 0; y < a->h; y++)
        if (memcmp(rs_px(a, 0, y), rs_px(b, 0, y), (size_t)a->w * 4) != 0)
            return false;
    return true;
}

bool rs_image_opaque(const RsImage *im)
{
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++)
            if (p[4 * x + 3] != 255)
                return false;
    }
    return true;
}
