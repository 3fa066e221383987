#ifndef GFX_SELECT_H
#define GFX_SELECT_H
/*
 * select: selections as gray masks, and how filters apply inside them.
 *
 * A selection is an ordinary RsImage the size of the document whose R
 * channel is the amount selected, 0 (outside) .. 255 (inside); the functions
 * here keep G = B = R and A = 255 so it can be viewed or saved as is. Partial
 * values come from anti-aliased edges and feathering. Shapes combine with
 * what is selected already by an ImgSelOp, as fuzzy sets do:
 *     replace: s    add: max(m, s)    subtract: min(m, 255 - s)
 *     intersect: min(m, s)
 * Anti-aliasing: rectangles get exact area coverage; ellipses and polygons
 * use 16 sub-scanlines per pixel row with exact horizontal coverage on each
 * (so edges along pixel boundaries are exact 0 / 255).
 *
 * The gray-plane helpers (blur, dilate, erode) work on one byte channel of an
 * image in place; layer styles (doc.c) use them for shadows, glows and
 * strokes.
 *
 * Ownership: img_sel_new returns an image the caller frees with
 * rs_image_free; everything else works in place on caller-owned images.
 */
#include "core/image.h"

#include <stdbool.h>
#include <stdint.h>

/* How a new shape combines with the current selection. */
typedef enum ImgSelOp {
    IMG_SEL_REPLACE = 0,
    IMG_SEL_ADD,
    IMG_SEL_SUBTRACT,
    IMG_SEL_INTERSECT
} ImgSelOp;

/* {====== Making selections ======} */

/* New w x h selection with every pixel `value` (0 = nothing, 255 = all).
 * NULL on failure. */
RsImage *img_sel_new(RsCtx *ctx, int w, int h, uint8_t value);

/* Select everything (255) or nothing (0): every pixel becomes value. */
void img_sel_fill(RsImage *sel, uint8_t value);

/* Rectangle with corner (x, y) and size w x h in pixel units (pixel (i, j)
 * covers [i, i+1) x [j, j+1)); coverage is the exact overlap area. w, h
 * must be >= 0 and all values finite. RS_OK, RS_ERR or RS_STOP. */
int img_sel_rect(RsCtx *ctx, RsImage *sel, double x, double y, double w, double h,
                 ImgSelOp op);

/* Ellipse centred at (cx, cy) with radii rx, ry >= 0 (an ellipse of
 * radius r through pixel centres: cx = x + 0.5). */
int img_sel_ellipse(RsCtx *ctx, RsImage *sel, double cx, double cy, double rx, double ry,
                    ImgSelOp op);

/* Polygon through n >= 3 points xy[0..2n-1] (x, y pairs), closed, nonzero
 * winding rule. */
int img_sel_polygon(RsCtx *ctx, RsImage *sel, const double *xy, int n, ImgSelOp op);

/* Magic wand: select the pixels of img (same size as sel) whose colour is
 * within `tolerance` (0..255) of the colour at (x, y) on every channel
 * (R, G, B and A: max |c - seed| <= tolerance). contiguous: only those
 * 4-connected to (x, y) through such pixels; otherwise every such pixel. */
int img_sel_color(RsCtx *ctx, RsImage *sel, const RsImage *img, int x, int y, int tolerance,
                  bool contiguous, ImgSelOp op);

/* Combine a shape mask (same size, R channel) into sel with op. */
int img_sel_combine(RsCtx *ctx, RsImage *sel, const RsImage *shape, ImgSelOp op);

/* Invert: every amount m becomes 255 - m. */
void img_sel_invert(RsImage *sel);

/* Feather: blur the selection with a Gaussian of sigma = radius (0..1000;
 * 0 does nothing), approximated by three box blurs; edges of the image
 * extend (a full selection stays full). */
int img_sel_feather(RsCtx *ctx, RsImage *sel, double radius);

/* Grow (r > 0) or shrink (r < 0) by |r| pixels (|r| <= 1000) with a disc: a
 * gray dilation or erosion. The image border does not shrink a selection. */
int img_sel_grow(RsCtx *ctx, RsImage *sel, int r);

/* Bounding box (inclusive) of the pixels with a nonzero amount; false if
 * nothing is selected. */
bool img_sel_bounds(const RsImage *sel, int *x0, int *y0, int *x1, int *y1);

/* {====== Applying inside a selection ======} */

/* dst holds a filtered copy of `before`: blend it back with the original by
 * the selection (R channel of sel), every channel including alpha:
 *     dst = (before * (255 - s) + dst * s + 127) / 255
 * so pixels outside the selection are exactly `before` and those inside
 * exactly the filtered ones. sel NULL keeps dst. All three images must have
 * the same size: RS_ERR (no message: there is no context) otherwise. */
int img_apply_masked(RsImage *dst, const RsImage *before, const RsImage *sel);

/* {====== Gray planes ======} */

/* One byte channel of an image: sample (x, y) is px[y * stride + x * step]. */
typedef struct ImgPlane {
    uint8_t *px;   /* sample (0, 0) */
    int w, h;      /* size */
    int step;      /* bytes between samples of a row (4 for a channel of RGBA, 1 packed) */
    size_t stride; /* bytes between rows */
} ImgPlane;

/* Channel c (0 R, 1 G, 2 B, 3 A) of an image as a plane. */
ImgPlane img_plane_of(RsImage *im, int c);

/* Gaussian blur of a plane, sigma 0..1000 (0: nothing), by three box blurs
 * (Kovesi 2010's widths for n = 3) in 8.8 fixed point. Outside the plane is
 * the nearest edge sample if extend, else 0. RS_OK, RS_ERR or RS_STOP. */
int img_plane_blur(RsCtx *ctx, const ImgPlane *p, double sigma, bool extend);

/* Gray dilation (max) / erosion (min) with the disc of radius r (0..1000:
 * offsets dx^2 + dy^2 <= r^2); samples outside the plane read as `outside`. */
int img_plane_dilate(RsCtx *ctx, const ImgPlane *p, int r, uint8_t outside);
int img_plane_erode(RsCtx *ctx, const ImgPlane *p, int r, uint8_t outside);

#endif
