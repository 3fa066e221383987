#ifndef GFX_COLORSPACE_H
#define GFX_COLORSPACE_H
/*
 * colorspace: colour-space formulas, colour "modes" of a document, and
 * splitting an image into channel images and merging them back.
 *
 * Single-colour conversions work on doubles: sRGB, linear RGB, HSV and HSL
 * saturation/value/lightness and CMYK inks in [0,1], hue in degrees [0,360),
 * CIE XYZ with Y(white) = 1, CIELAB L* in [0,100] and a*, b* unbounded (about
 * -128..127 for sRGB colours). Formulas (docs/layers.md):
 *   - sRGB transfer curve and matrices: IEC 61966-2-1, white D65, 2 degrees;
 *   - CIELAB: CIE 15 (2004), white D65 (0.95047, 1, 1.08883);
 *   - HSV/HSB and HSL: Smith 1978 / Joblove-Greenberg 1978 hexcone forms;
 *   - CMYK: gray-component replacement (GCR) with an amount g in [0,1],
 *     K = g * min(1-R, 1-G, 1-B), C = (1-R-K)/(1-K) (likewise M, Y), which is
 *     exactly invertible: R = (1-C)(1-K). g = 1 is full black generation, g = 0
 *     uses no black ink. There is no ICC profile or ink limit ("naive" CMYK).
 *
 * A document mode (CsMode) is what mode("gray"), mode("bitmap", ...) and so
 * on set. Pixels always stay RGBA8; cs_apply_mode converts an image in place
 * to what the mode can represent (gray: R=G=B; bitmap: black or white; cmyk,
 * lab, hsb: the colour after a round trip through that mode's 8-bit
 * channels; indexed: the quantizer's palette; duotone: two inks on paper).
 * Alpha is kept by every mode.
 *
 * Channel images (cs_split) are RGBA8 gray images (R=G=B=value, A=255), one
 * per channel, with these 8-bit encodings:
 *   R, G, B, A, gray: the byte itself;
 *   C, M, Y, K plates: 255 - round(255 * ink), dark where the ink is (as a
 *     printing plate looks);
 *   L*: round(L* * 255 / 100); a*, b*: round(a* + 128) clamped to 0..255 (the
 *     8-bit CIELAB encoding of ICC and Photoshop);
 *   H: round(H * 255 / 360) (so 255 is just short of a whole turn), S, B, L:
 *     round(255 * value).
 *
 * Ownership: images made here belong to the caller (free with
 * rs_image_free). Nothing here is global state.
 */
#include "core/image.h"

#include <stdbool.h>
#include <stdint.h>

/* {====== Single colours ======} */

/* sRGB transfer curve: decode c <= 0.04045 ? c/12.92 : ((c+0.055)/1.055)^2.4
 * and its inverse l <= 0.0031308 ? 12.92 l : 1.055 l^(1/2.4) - 0.055. */
double cs_srgb_to_linear(double c);
double cs_linear_to_srgb(double l);

/* Gamma-encoded sRGB -> CIE XYZ (D65) and back (back is not clamped). */
void cs_rgb_to_xyz(const double rgb[3], double xyz[3]);
void cs_xyz_to_rgb(const double xyz[3], double rgb[3]);

/* sRGB <-> CIELAB (D65). lab_to_rgb is not clamped: out-of-gamut Lab colours
 * give components outside [0,1]. */
void cs_rgb_to_lab(const double rgb[3], double lab[3]);
void cs_lab_to_rgb(const double lab[3], double rgb[3]);

/* RGB <-> HSV (= HSB). hsv[0] = H in [0,360) (0 for grays), S, V in [0,1]. */
void cs_rgb_to_hsv(const double rgb[3], double hsv[3]);
void cs_hsv_to_rgb(const double hsv[3], double rgb[3]);

/* RGB <-> HSL. hsl[0] = H in [0,360), S, L in [0,1]. */
void cs_rgb_to_hsl(const double rgb[3], double hsl[3]);
void cs_hsl_to_rgb(const double hsl[3], double rgb[3]);

/* RGB <-> CMYK with gray-component replacement amount gcr in [0,1] (see the
 * header comment). cmyk_to_rgb inverts it for any gcr. */
void cs_rgb_to_cmyk(const double rgb[3], double gcr, double cmyk[4]);
void cs_cmyk_to_rgb(const double cmyk[4], double rgb[3]);

/* Gray formulas for the gray, bitmap and duotone modes. */
typedef enum CsGray {
    CS_GRAY_REC601 = 0, /* Y' = 0.299 R' + 0.587 G' + 0.114 B' on encoded values (default) */
    CS_GRAY_REC709,     /* Y' = 0.2126 R' + 0.7152 G' + 0.0722 B' on encoded values */
    CS_GRAY_LINEAR      /* Y = 0.2126729 R + 0.7151522 G + 0.0721750 B on linear light,
                           then sRGB-encoded */
} CsGray;

/* Gray value in [0,1] of an sRGB colour by formula f. */
double cs_gray(CsGray f, const double rgb[3]);

/* {====== Document modes ======} */

typedef enum CsModeKind {
    CS_MODE_RGB = 0,
    CS_MODE_GRAY,
    CS_MODE_INDEXED,
    CS_MODE_BITMAP,
    CS_MODE_CMYK,
    CS_MODE_LAB,
    CS_MODE_HSB,
    CS_MODE_DUOTONE,
    CS_MODE_COUNT
} CsModeKind;

/* How the bitmap mode turns gray into black and white. */
typedef enum CsBitmap {
    CS_BITMAP_THRESHOLD = 0, /* white iff gray >= threshold */
    CS_BITMAP_BAYER,         /* ordered dither, 8x8 Bayer matrix */
    CS_BITMAP_FLOYD,         /* Floyd-Steinberg error diffusion, serpentine */
    CS_BITMAP_HALFTONE       /* amplitude-modulated dot screen (cell size, angle) */
} CsBitmap;

/* The quantizer the indexed mode calls: reduce img in place to at most
 * `colors` colours (dithered if asked). Returns RS_OK, RS_ERR or RS_STOP. */
typedef int (*CsQuantizeFn)(void *ud, RsCtx *ctx, RsImage *img, int colors, bool dither);

/* The default quantizer (cs_mode_defaults puts it in every CsMode): the
 * quantize module's qz_quantize (median cut + k-means) with Floyd-Steinberg
 * when dither is true, else nearest colour; ud is unused. */
int cs_quantize_qz(void *ud, RsCtx *ctx, RsImage *img, int colors, bool dither);

typedef struct CsMode {
    CsModeKind kind;       /* which mode */
    CsGray gray;           /* gray formula (gray, bitmap, duotone); default REC601 */
    int colors;            /* indexed: 2..256 colours; default 256 */
    bool dither;           /* indexed: dither when quantizing; default false */
    CsQuantizeFn quantize; /* indexed: the quantizer (default cs_quantize_qz); NULL makes
                              indexed fail */
    void *quantize_ud;     /* passed to quantize */
    CsBitmap bitmap;       /* bitmap: method; default THRESHOLD */
    int threshold;         /* bitmap THRESHOLD: 0..256, default 128 */
    double cell;           /* bitmap HALFTONE: cell size in pixels, 2..256, default 8 */
    double angle;          /* bitmap HALFTONE: screen angle in degrees, default 45 */
    double gcr;            /* cmyk: black generation amount 0..1, default 1 */
    uint8_t ink[2][3];     /* duotone: the two inks' RGB; default black and (255,128,0) */
} CsMode;

/* Fill m with the defaults above for mode `kind`. */
void cs_mode_defaults(CsMode *m, CsModeKind kind);

/* Mode for a name ("rgb", "gray"/"grey"/"grayscale", "indexed", "bitmap",
 * "cmyk", "lab", "hsb"/"hsv", "duotone"; case ignored), or -1. */
int cs_mode_from_name(const char *name);

/* Canonical name of a mode kind ("?" if out of range). */
const char *cs_mode_name(CsModeKind k);

/* Bitmap method for a name ("threshold", "ordered"/"bayer",
 * "floyd-steinberg"/"floyd"/"fs"/"diffusion", "halftone"), or -1. */
int cs_bitmap_from_name(const char *name);

/* Range-check every field m->kind uses. RS_OK, or RS_ERR with a message
 * such as "mode bitmap: threshold must be 0..256, got 300". */
int cs_mode_check(RsCtx *ctx, const CsMode *m);

/* Convert img in place to what mode m can represent (see the header
 * comment). RS_OK, RS_ERR (bad mode, indexed without a quantizer, out of
 * memory) or RS_STOP. */
int cs_apply_mode(RsCtx *ctx, RsImage *img, const CsMode *m);

/* {====== Channels ======} */

typedef enum CsSpace {
    CS_SPACE_RGB = 0, /* R, G, B */
    CS_SPACE_GRAY,    /* gray (Rec.601 luma) */
    CS_SPACE_CMYK,    /* C, M, Y, K plates */
    CS_SPACE_LAB,     /* L*, a*, b* */
    CS_SPACE_HSB,     /* H, S, B */
    CS_SPACE_HSL,     /* H, S, L */
    CS_SPACE_COUNT
} CsSpace;

/* The channel space that goes with a mode (rgb, indexed, duotone: RGB; gray,
 * bitmap: GRAY; cmyk: CMYK; lab: LAB; hsb: HSB). */
CsSpace cs_mode_space(CsModeKind k);

/* Number of colour channels of a space (1, 3 or 4), without alpha. */
int cs_space_channels(CsSpace sp);

/* Name of channel i of a space ("R", "C", "L*", "a*", "H", ...; "A" for the
 * alpha channel at i == cs_space_channels(sp)), or "?". */
const char *cs_channel_name(CsSpace sp, int i);

/* Split img into channel images out[0..n-1] (n = cs_space_channels(sp), plus
 * one alpha image last if with_alpha; out needs room for 5). gcr (0..1) is
 * used and checked by CMYK only. Every image is new and the caller's. On
 * failure nothing is left allocated and out is untouched. Returns RS_OK,
 * RS_ERR or RS_STOP. */
int cs_split(RsCtx *ctx, const RsImage *img, CsSpace sp, double gcr, bool with_alpha,
             RsImage **out, int *n);

/* Merge n channel images (all the same size; the R channel of each is read)
 * back into a new RGBA image: n = cs_space_channels(sp) gives an opaque image,
 * one more takes alpha from the last. NULL on failure (wrong count or sizes,
 * out of memory, stopped). split then merge returns the image for RGB and
 * gray images in RGB/GRAY, and within the 8-bit encodings' rounding for the
 * other spaces. */
RsImage *cs_merge(RsCtx *ctx, CsSpace sp, RsImage *const *ch, int n);

#endif
