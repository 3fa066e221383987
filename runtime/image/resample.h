#ifndef GFX_RESAMPLE_H
#define GFX_RESAMPLE_H
/*
 * resample: image geometry. Resizing with nearest, bilinear, bicubic and
 * Lanczos-3 filters; crop; trim (auto-crop uniform borders); canvas size;
 * fitting an image into a box (contain / cover / fill); drawing an image
 * onto a canvas at a position and size.
 *
 * Resizing is separable (horizontal pass, then vertical) in float on
 * premultiplied alpha, so transparent pixels never bleed their colour into
 * visible ones. When shrinking by a factor s the kernel is widened by 1/s
 * (every source pixel contributes: correct antialiasing). Source pixel i has
 * its centre at i + 0.5; output pixel j samples the source at
 * (j + 0.5) * src / dst. Taps outside the image are dropped and the weights
 * renormalised. Kernels:
 *   bilinear  triangle, support 1;
 *   bicubic   Keys' cubic convolution with a = -0.5 (Catmull-Rom), support 2;
 *   lanczos3  sinc(x) sinc(x/3) for |x| < 3.
 * Nearest copies the source pixel whose centre is nearest (ties to the
 * left/top), with no filtering. Results are rounded to nearest and clamped,
 * deterministic on every run and build (no FMA contraction, no libm in the
 * per-pixel path).
 *
 * Ownership: functions returning RsImage * return a new owned image (free
 * with rs_image_free) or NULL with ctx->err set; sources are borrowed and
 * never changed. Sizes are checked (1..RS_MAX_SIDE per side, RS_MAX_BYTES)
 * before anything is allocated.
 */
#include "core/canvas.h"
#include "core/image.h"

#include <stdint.h>

/* Resampling filters. */
typedef enum ImgResample {
    IMG_RS_NEAREST = 0,
    IMG_RS_BILINEAR,
    IMG_RS_BICUBIC,
    IMG_RS_LANCZOS3,
    IMG_RS_COUNT
} ImgResample;

/* How an image fits a box. */
typedef enum ImgFit {
    IMG_FIT_CONTAIN = 0, /* scale to fit inside, keep the aspect ratio (letterbox) */
    IMG_FIT_COVER,       /* scale to cover the box, keep the aspect ratio (crop) */
    IMG_FIT_FILL,        /* stretch to the box exactly */
    IMG_FIT_COUNT
} ImgFit;

/* Anchors: a 3x3 grid, column = a % 3 (left, centre, right), row = a / 3
 * (top, middle, bottom). */
typedef enum ImgAnchor {
    IMG_ANCHOR_NW = 0, IMG_ANCHOR_N, IMG_ANCHOR_NE,
    IMG_ANCHOR_W, IMG_ANCHOR_CENTER, IMG_ANCHOR_E,
    IMG_ANCHOR_SW, IMG_ANCHOR_S, IMG_ANCHOR_SE,
    IMG_ANCHOR_COUNT
} ImgAnchor;

/* A rectangle in pixels; w, h >= 0; x, y may be negative (cover). */
typedef struct ImgRect {
    int x, y, w, h;
} ImgRect;

/* {====== Names (for the language's string arguments) ======} */

/* "nearest", "bilinear", "bicubic", "lanczos" (or "lanczos3"): the enum
 * value, or -1 if unknown. */
int img_resample_parse(const char *name);
const char *img_resample_name(ImgResample f);

/* "contain", "cover", "fill": the enum value, or -1. */
int img_fit_parse(const char *name);

/* "nw", "n", "ne", "w", "center" (or "c"), "e", "sw", "s", "se", also
 * "top-left", "top", "top-right", "left", "right", "bottom-left", "bottom",
 * "bottom-right": the enum value, or -1. */
int img_anchor_parse(const char *name);

/* {====== Resizing ======} */

/* src resized to w x h with filter f. Errors: "resize to 0x10: each side
 * must be at least 1", "resize to 100000x100000: larger than the limit of
 * 16384 pixels per side", "... of 256 MiB of pixels", "out of memory",
 * "stopped" (RS_STOP via ctx->stopped). */
RsImage *img_resize(RsCtx *ctx, const RsImage *src, int w, int h, ImgResample f);

/* {====== Cropping and canvas ======} */

/* A copy of the part of src inside (x, y, w, h), intersected with src.
 * Error if w or h < 1 or the intersection is empty ("crop 10x10 at 50,50
 * lies outside the 20x20 image"). */
RsImage *img_crop(RsCtx *ctx, const RsImage *src, int x, int y, int w, int h);

/* The bounding box of the pixels that differ from the top-left corner pixel
 * by more than tolerance (0..255) in some channel (alpha included). If none
 * differ, the whole image (nothing to trim). */
ImgRect img_trim_rect(const RsImage *src, int tolerance);

/* A copy of src cropped to img_trim_rect. */
RsImage *img_trim(RsCtx *ctx, const RsImage *src, int tolerance);

/* A new w x h image filled with fill (RGBA, NULL = transparent) with src
 * placed at the anchor (cropped when larger). */
RsImage *img_canvas_size(RsCtx *ctx, const RsImage *src, int w, int h, ImgAnchor a,
                         const uint8_t *fill);

/* {====== Fitting and drawing ======} */

/* Where an sw x sh image goes in a bw x bh box for the fit mode, aligned by
 * the anchor: contain and cover keep the aspect ratio (sizes rounded to
 * nearest, at least 1); the rectangle is relative to the box's top-left
 * corner and, for cover, extends past the box. RS_ERR with a reason if a
 * size is < 1. */
int img_fit_rect(RsCtx *ctx, int sw, int sh, int bw, int bh, ImgFit fit, ImgAnchor a,
                 ImgRect *out);

/* Draw src scaled to the rectangle `place` onto the canvas with
 * source-over, clipped to the canvas clip rectangle; drawn pixels lose their
 * palette index (RS_NOINDEX). Only the visible part is resampled. */
int img_draw(RsCtx *ctx, RsCanvas *dst, const RsImage *src, ImgRect place, ImgResample f);

#endif
