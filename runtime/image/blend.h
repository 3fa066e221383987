#ifndef GFX_BLEND_H
#define GFX_BLEND_H
/*
 * blend: blend modes and alpha compositing of straight-alpha RGBA8 pixels.
 *
 * Every mode of W3C "Compositing and Blending Level 1" (the 12 separable
 * modes and the 4 non-separable ones built on Lum/Sat/ClipColor/SetLum/
 * SetSat), plus Photoshop's linear dodge (add), linear burn, subtract and
 * divide, combined with Porter-Duff source-over exactly as the spec's
 * "general formula" does (docs/layers.md has every formula):
 *
 *     as' = as * opacity * coverage
 *     Cs' = (1 - ab) * Cs + ab * B(Cb, Cs)
 *     ao  = as' + ab * (1 - as')
 *     Co  = (as' * Cs' + (1 - as') * ab * Cb) / ao      (0 when ao = 0)
 *
 * All arithmetic is in double on values c/255, each result is rounded to the
 * nearest byte (halves up); no premultiplied values are used by blending. The
 * build's -ffp-contract=off makes the bytes identical at every optimization
 * level. A source pixel whose effective alpha is 0 leaves the backdrop's
 * bytes untouched.
 *
 * Besides source-over, "mix" composites a filtered or adjusted image onto its
 * own original (Photoshop's Edit > Fade, adjustment layers, filters inside a
 * selection): every channel, alpha included, goes from the original towards
 * the blended result by t = opacity * coverage.
 *
 * This module allocates nothing except in the whole-image helpers, which
 * take an RsCtx for errors and work counting. Nothing here is global state.
 */
#include "core/image.h"

#include <stdint.h>

/* Blend modes for compositing a layer onto what is below it. */
typedef enum ImgBlend {
    IMG_BLEND_NORMAL = 0,
    IMG_BLEND_MULTIPLY,
    IMG_BLEND_SCREEN,
    IMG_BLEND_OVERLAY,
    IMG_BLEND_DARKEN,
    IMG_BLEND_LIGHTEN,
    IMG_BLEND_COLOR_DODGE,
    IMG_BLEND_COLOR_BURN,
    IMG_BLEND_HARD_LIGHT,
    IMG_BLEND_SOFT_LIGHT,
    IMG_BLEND_DIFFERENCE,
    IMG_BLEND_EXCLUSION,
    IMG_BLEND_HUE,
    IMG_BLEND_SATURATION,
    IMG_BLEND_COLOR,
    IMG_BLEND_LUMINOSITY,
    IMG_BLEND_ADD,          /* linear dodge */
    IMG_BLEND_LINEAR_BURN,
    IMG_BLEND_SUBTRACT,
    IMG_BLEND_DIVIDE,
    IMG_BLEND_COUNT
} ImgBlend;

/* {====== Names ======} */

/* Canonical name of a mode: the W3C name ("color-dodge", "soft-light") or,
 * for the Photoshop extras, "linear-dodge", "linear-burn", "subtract",
 * "divide". "?" for a value out of range. */
const char *img_blend_name(ImgBlend m);

/* Mode for a name, or -1 if unknown. Case, '_' and ' ' versus '-', and the
 * British "colour" are ignored; aliases: "add" and "plus" = linear-dodge,
 * "burn"/"dodge" = color-burn/color-dodge. "Color Dodge" and "color_dodge"
 * both give IMG_BLEND_COLOR_DODGE. */
int img_blend_from_name(const char *name);

/* All canonical names, comma-separated, for error messages
 * ("normal, multiply, ..."). */
const char *img_blend_all_names(void);

/* {====== One pixel (values in [0,1]) ======} */

/* B(Cb, Cs) for one colour: cb backdrop, cs source, out result, each 3
 * channels in [0,1]; the result is clamped to [0,1]. */
void img_blend_color(ImgBlend m, const double cb[3], const double cs[3], double out[3]);

/* Source-over with blending of one straight-alpha pixel: s onto d (both
 * RGBA8), source alpha scaled by t (opacity * coverage, in [0,1]). */
void img_blend_pixel(ImgBlend m, uint8_t d[4], const uint8_t s[4], double t);

/* {====== Rows ======} */

/* Source-over w pixels of src onto dst with mode m and opacity (0..1). mask,
 * if not NULL, gives a coverage byte per pixel at mask[x * mstep] (use
 * mstep 4 for the R channel of an RGBA mask row). */
void img_blend_row(uint8_t *dst, const uint8_t *src, int w, ImgBlend m, double opacity,
                   const uint8_t *mask, int mstep);

/* Mix w pixels: dst (the original) goes towards B(dst, src) by t = opacity *
 * coverage on every channel: colour = Cd + t * (B(Cd, Cs) - Cd), alpha =
 * ad + t * (as - ad). With m NORMAL and t = 1 the result is src. */
void img_blend_mix_row(uint8_t *dst, const uint8_t *src, int w, ImgBlend m, double opacity,
                       const uint8_t *mask, int mstep);

/* {====== Whole images ======} */

/* Source-over src onto dst (same size) with mode, opacity (finite, 0..1)
 * and an optional mask image of the same size (R channel = coverage).
 * Returns RS_OK, RS_ERR (size mismatch, bad opacity) or RS_STOP. */
int img_blend_image(RsCtx *ctx, RsImage *dst, const RsImage *src, ImgBlend m, double opacity,
                    const RsImage *mask);

/* Photoshop's Edit > Fade: img holds the result of the last filter or
 * adjustment and before the pixels it was applied to (same size). img
 * becomes before mixed towards B(before, img) by opacity (0..1) times the
 * selection sel (R channel, NULL = everywhere). Fade at opacity 1 in normal
 * mode changes nothing; at opacity 0 it undoes the filter. Returns RS_OK,
 * RS_ERR (size mismatch, bad opacity or mode) or RS_STOP. */
int img_fade(RsCtx *ctx, RsImage *img, const RsImage *before, double opacity, ImgBlend m,
             const RsImage *sel);

#endif
