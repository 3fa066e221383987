#ifndef GFX_PNG_IO_H
#define GFX_PNG_IO_H
/*
 * png_io: PNG output (and, later, input) through libpng.
 *
 * Files are written atomically: the bytes go to a temporary file in the
 * target's directory, which is renamed over the target only when complete, so
 * a failed or interrupted save never leaves a partial file. Output is
 * deterministic: no time or text chunks, fixed compression settings.
 */
#include "core/confine.h"
#include "core/image.h"

#include <stdbool.h>
#include <stdio.h>

/* Colour type choices for png_save. */
typedef enum PngColor {
    PNG_AUTO = 0,  /* smallest of gray / gray+alpha / RGB / RGBA that is lossless */
    PNG_GRAY,
    PNG_GRAY_ALPHA,
    PNG_RGB,
    PNG_RGBA
} PngColor;

typedef struct PngSaveOpts {
    PngColor color;   /* colour type; PNG_AUTO picks by content */
    int level;        /* zlib level 0..9; -1 = default (6) */
} PngSaveOpts;

/* Write im to path as PNG, atomically. Returns RS_OK or RS_ERR with ctx->err
 * naming the reason ("cannot write 'out/x.png': No such file or directory"). */
int png_save(RsCtx *ctx, const char *path, const RsImage *im, const PngSaveOpts *opts);

/* The PNG file of im in memory: *out (allocated on ctx, free with rs_free)
 * holds *n bytes, the same bytes png_save would write. RS_OK or RS_ERR. */
int png_encode(RsCtx *ctx, const RsImage *im, const PngSaveOpts *opts, uint8_t **out, size_t *n);

/* The colour type PNG_AUTO would choose for im. */
PngColor png_auto_color(const RsImage *im);

#endif
