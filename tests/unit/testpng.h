#ifndef GFX_TESTPNG_H
#define GFX_TESTPNG_H
/*
 * testpng: image helpers for the unit tests: reading PNG files with libpng's
 * simplified API — an oracle independent of runtime/codec/load.c —, loading the
 * sample photos (GFX_DATA, set by ctest, else examples/data seen from the
 * test's own directory) and the golden hash of an image's pixels.
 */
#include "check.h"
#include "core/image.h"

#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The PNG at path as tightly packed RGBA (malloc'ed; free it), or NULL.
 * *format (may be NULL) receives the file's own PNG_FORMAT_*. */
static inline uint8_t *test_read_png(const char *path, int *w, int *h, int *format)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path))
        return NULL;
    if (format)
        *format = (int)im.format;
    im.format = PNG_FORMAT_RGBA;
    uint8_t *buf = malloc(PNG_IMAGE_SIZE(im));
    if (!buf || !png_image_finish_read(&im, NULL, buf, 0, NULL)) {
        free(buf);
        return NULL;
    }
    *w = (int)im.width;
    *h = (int)im.height;
    return buf;
}

/* A sample photo ("astronaut.png", "coffee.png") as an RsImage, or NULL. */
static inline RsImage *test_load_data(RsCtx *ctx, const char *name)
{
    const char *dir = getenv("GFX_DATA");
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir ? dir : "../../../../examples/data", name);
    int w, h;
    uint8_t *px = test_read_png(path, &w, &h, NULL);
    RsImage *im = px ? rs_image_new(ctx, w, h, NULL) : NULL;
    for (int y = 0; im && y < h; y++)
        memcpy(rs_px(im, 0, y), px + (size_t)y * (size_t)w * 4, (size_t)w * 4);
    free(px);
    return im;
}

/* FNV-1a 64 of an image's pixels, row by row (padding excluded): the
 * golden hashes of rendered pictures. */
static inline uint64_t test_image_hash(const RsImage *im)
{
    uint64_t h = 0;
    for (int y = 0; y < im->h; y++)
        h = check_fnv(rs_px(im, 0, y), (size_t)im->w * 4, h);
    return h;
}

#endif
