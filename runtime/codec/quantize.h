#ifndef GFX_QUANTIZE_H
#define GFX_QUANTIZE_H
/*
 * quantize: colour quantization (a palette of 1..256 RGBA colours for one
 * image or for many images/frames together) and remapping to that palette
 * with no dithering, ordered (Bayer 8x8) dithering or serpentine
 * Floyd-Steinberg error diffusion; plus the PSNR quality measure.
 *
 * Algorithm (docs/gif.md has the references): a histogram of the exact
 * colours (posterized only past QZ_HIST_MAX distinct colours), a
 * variance-minimizing median cut (each split is the box with the largest
 * weighted squared error, cut along its widest axis at the position that
 * minimizes the two halves' error, as in Wu 1991), then k-means (Lloyd)
 * iterations on the histogram. Distances are squared differences of the
 * gamma-encoded sRGB values (roughly perceptually spaced, unlike linear
 * light) with channel weights QZ_W_R/G/B/A. Fully transparent pixels
 * (alpha 0) all map to one transparent palette entry. Everything is integer
 * or exactly-ordered double arithmetic: the same input gives the same output
 * on every run and optimization level.
 *
 * Ownership: a QzHist is created by qz_hist_new and freed by qz_hist_free.
 * QzPalette is a plain value. qz_quantize returns an RsIndexed the caller
 * frees with rs_indexed_free.
 */
#include "core/image.h"
#include "core/indexed.h"

#include <stdbool.h>
#include <stdint.h>

/* Channel weights of the colour distance (R, G, B, alpha). */
#define QZ_W_R 4
#define QZ_W_G 5
#define QZ_W_B 4
#define QZ_W_A 4

/* Distinct colours a histogram keeps exactly; past this it drops one more
 * low bit per channel (posterizes) and keeps counting. */
#define QZ_HIST_MAX (1 << 18)

/* Dithering of qz_remap. */
typedef enum QzDither {
    QZ_DITHER_NONE = 0, /* nearest colour per pixel */
    QZ_DITHER_ORDERED,  /* Bayer 8x8 threshold added before the nearest search
                           (pixels exactly equal to an entry are left as they are) */
    QZ_DITHER_FS        /* Floyd-Steinberg, serpentine, 3/4 of the error passed on,
                           target clamped to 0..255 */
} QzDither;

/* A palette. Entries are distinct. */
typedef struct QzPalette {
    int n;                /* entries in use, 1..256 */
    uint8_t rgba[256][4]; /* colours, straight alpha */
    int transparent;      /* index of the entry with alpha 0, or -1 if none */
} QzPalette;

/* Colour histogram accumulated over one or more images (opaque). */
typedef struct QzHist QzHist;

/* {====== Histogram ======} */

/* New empty histogram, or NULL (out of memory). */
QzHist *qz_hist_new(RsCtx *ctx);

/* Free a histogram; NULL is allowed. */
void qz_hist_free(RsCtx *ctx, QzHist *h);

/* Count every pixel of im (any view). Pixels with alpha 0 all count as one
 * transparent colour. Returns RS_OK, RS_ERR (out of memory) or RS_STOP. */
int qz_hist_add(RsCtx *ctx, QzHist *h, const RsImage *im);

/* Count n packed pixels (4 bytes R,G,B,A each, any alignment). */
int qz_hist_add_pixels(RsCtx *ctx, QzHist *h, const uint8_t *rgba, size_t n);

/* Distinct colours counted so far (after posterization, if any). */
size_t qz_hist_colors(const QzHist *h);

/* True while no posterization has happened (the colours are exact). */
bool qz_hist_exact(const QzHist *h);

/* {====== Palettes ======} */

/* Check a colour count: RS_OK for 1..256, else RS_ERR with the reason
 * "colors must be between 1 and 256, got N". */
int qz_check_colors(RsCtx *ctx, int ncolors);

/* Choose a palette of at most ncolors (1..256) entries for the colours in h.
 * When h has no more than ncolors distinct exact colours the palette is
 * exactly those colours (remapping is then lossless). A transparent entry is
 * included iff h counted a transparent pixel and ncolors >= 2. An empty
 * histogram gives one opaque black entry. Returns RS_OK, RS_ERR or RS_STOP. */
int qz_palette(RsCtx *ctx, const QzHist *h, int ncolors, QzPalette *out);

/* Same, reserving one entry for transparency: the palette gets at most
 * ncolors - 1 visible colours plus a transparent entry (always present).
 * ncolors must be 2..256. Used by the GIF encoder for frame differencing. */
int qz_palette_reserve(RsCtx *ctx, const QzHist *h, int ncolors, QzPalette *out);

/* Index of the entry nearest to rgba (4 bytes), ties to the lowest index.
 * Alpha 0 maps to the transparent entry when there is one; any other pixel
 * maps to the nearest other entry (as in qz_remap). */
int qz_nearest(const QzPalette *pal, const uint8_t *rgba);

/* For each palette entry, how many pixels counted in h map to it (nearest
 * entry as qz_nearest). counts has pal->n elements. RS_OK, or RS_ERR when
 * out of memory. */
int qz_hist_usage(RsCtx *ctx, const QzHist *h, const QzPalette *pal, uint64_t *counts);

/* {====== Remapping ======} */

/* Remap src to pal into out (rows of src->w indices, out_stride bytes apart).
 * (ox, oy) is the position of src's (0,0) in the whole picture, so that the
 * ordered pattern of a cropped part lines up with the whole. keep, if not
 * NULL, marks pixels (keep_stride bytes per row, nonzero = keep) whose index
 * already in out is kept as it is; under Floyd-Steinberg their error is still
 * diffused, so unchanged parts of an animation keep their indices.
 * Returns RS_OK, RS_ERR (out of memory) or RS_STOP. */
int qz_remap_into(RsCtx *ctx, const RsImage *src, const QzPalette *pal, QzDither dither,
                  int ox, int oy, uint8_t *out, size_t out_stride, const uint8_t *keep,
                  size_t keep_stride);

/* Remap src to pal: a new RsIndexed (w x h, ncolors = pal->n, palette
 * copied), or NULL with ctx->err set. */
RsIndexed *qz_remap(RsCtx *ctx, const RsImage *src, const QzPalette *pal, QzDither dither);

/* Quantize one image: histogram, palette of at most ncolors (1..256), remap.
 * NULL with ctx->err set on failure (bad ncolors, out of memory, stopped). */
RsIndexed *qz_quantize(RsCtx *ctx, const RsImage *src, int ncolors, QzDither dither);

/* Parse a dither name: "none", "ordered" (also "bayer"), "floyd-steinberg"
 * (also "fs"). RS_OK, or RS_ERR with a reason naming the valid choices. */
int qz_dither_parse(RsCtx *ctx, const char *name, QzDither *out);

/* {====== Quality ======} */

/* Mean squared error between two images of the same size over R, G, B, or
 * R, G, B, A when either image has a pixel with alpha < 255. Returns a
 * negative value if the sizes differ. */
double qz_mse(const RsImage *a, const RsImage *b);

/* PSNR in dB, 10*log10(255^2 / MSE); INFINITY when the images are equal,
 * a negative value if the sizes differ. */
double qz_psnr(const RsImage *a, const RsImage *b);

/* Expand an indexed image back to RGBA (a new image), or NULL. */
RsImage *qz_expand(RsCtx *ctx, const RsIndexed *ix);

#endif
