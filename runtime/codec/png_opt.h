#ifndef GFX_PNG_OPT_H
#define GFX_PNG_OPT_H
/*
 * png_opt: the optimizing PNG writer (save(..., optimize: true), colors: N,
 * max_kb: N).
 *
 * Effort 0 (a plain save) makes one encoding, streamed: the rows are packed,
 * filtered and compressed (png_io.h's PngZ, at the level asked for) one by
 * one, so only a few rows are in memory besides the image; png_opt_save
 * writes them to the file as they come.
 *
 * Lossless: the image is analysed (gray? alpha needed? a binary alpha that a
 * tRNS colour key can carry? at most 256 colours, so a palette with tRNS?
 * the smallest bit depth 1/2/4/8 that holds every value?), then several
 * encodings are compressed in memory and the smallest is kept: filter
 * strategies (none, each fixed filter, per-row minimum sum of absolute
 * differences, per-row minimum entropy) crossed with zlib level, strategy and
 * memLevel. The file holds only IHDR, PLTE, tRNS, IDAT and IEND (no metadata)
 * and decodes to exactly the input's RGBA, including the colour of fully
 * transparent pixels. Output is deterministic: the same image and effort give
 * the same bytes on every run and build.
 *
 * Files are written atomically (rs_atomic_open/rs_atomic_close): a failed
 * save leaves no file behind and an existing file untouched.
 *
 * Ownership: encoders return a buffer allocated with rs_malloc that the caller
 * frees with rs_free. Images and indexed images passed in are borrowed.
 */
#include "core/image.h"
#include "core/indexed.h"

#include <stdbool.h>
#include <stddef.h>

/* Choices for the optimizer. opts NULL means effort PNG_OPT_DEFAULT. */
typedef struct PngOptOpts {
    int effort;  /* 0 = one encoding (fast), 1 = a few, 2 = thorough (default),
                  * 3 = exhaustive zlib search on the best few; higher levels try
                  * more encodings, so they are smaller in practice (not
                  * guaranteed: each level prunes its own search) */
    bool level_set; /* false: effort 0 compresses at PNG_LEVEL_DEFAULT */
    int level;   /* effort 0: the compression level 0..9 (png_io.h's PngZ levels) */
} PngOptOpts;

/* PngOptInfo.zstrategy of an IDAT made by libdeflate (PngZ) rather than
 * zlib: zlevel is then the PngZ level (effort 0) or libdeflate's 12. */
#define PNG_ZSTRAT_LIBDEFLATE 100

#define PNG_OPT_DEFAULT 2

/* What the optimizer chose (for tests, the REPL and benchmarks). */
typedef struct PngOptInfo {
    int color_type;  /* PNG colour type: 0 gray, 2 RGB, 3 palette, 4 gray+alpha, 6 RGBA */
    int bit_depth;   /* 1, 2, 4 or 8 */
    int ncolors;     /* palette entries written (colour type 3), else 0 */
    bool trns;       /* a tRNS chunk was written */
    int filter;      /* winning filter strategy: 0..4 fixed, 5 min-sum, 6 min-entropy */
    int zlevel;      /* winning zlib level 1..9 (see PNG_ZSTRAT_LIBDEFLATE) */
    int zmem;        /* winning zlib memLevel */
    int zstrategy;   /* winning zlib strategy (Z_DEFAULT_STRATEGY, Z_FILTERED, ...) */
    int trials;      /* compressions run */
    size_t bytes;    /* size of the PNG file */
} PngOptInfo;

/* Quantizer callback for colors:/max_kb:: reduce img to at most ncolors
 * colours (1..256). Returns an owned RsIndexed (free with rs_indexed_free)
 * or NULL with ctx->err set. */
typedef RsIndexed *(*PngQuantizeFn)(RsCtx *ctx, void *ud, const RsImage *img, int ncolors);

/* {====== Lossless ======} */

/* Encode im as the smallest lossless PNG found, into *out (owned, rs_free)
 * of *n bytes. info may be NULL. RS_OK, RS_ERR (ctx->err) or RS_STOP. */
int png_opt_encode(RsCtx *ctx, const RsImage *im, const PngOptOpts *opts, uint8_t **out,
                   size_t *n, PngOptInfo *info);

/* The same, written atomically to path. Errors name the file:
 * "cannot write 'out/x.png': No such file or directory". */
int png_opt_save(RsCtx *ctx, const char *path, const RsImage *im, const PngOptOpts *opts,
                 PngOptInfo *info);

/* {====== Palette images ======} */

/* Encode an indexed image as the smallest palette PNG (unused and duplicate
 * entries dropped, entries reordered, bit depth 1/2/4/8, tRNS only as long as
 * needed, or gray when every entry is an opaque gray that a gray depth holds
 * as compactly). Refuses ncolors outside 1..256 ("a palette of 300 colours:
 * the count must be 1..256") and pixel indices >= ncolors. */
int png_opt_encode_indexed(RsCtx *ctx, const RsIndexed *ix, const PngOptOpts *opts,
                           uint8_t **out, size_t *n, PngOptInfo *info);

/* The same, written atomically to path. */
int png_opt_save_indexed(RsCtx *ctx, const char *path, const RsIndexed *ix,
                         const PngOptOpts *opts, PngOptInfo *info);

/* save(..., colors: N): quantize im to ncolors with q and save the result as
 * the smallest palette PNG. ncolors outside 1..256 is refused before q runs. */
int png_opt_save_colors(RsCtx *ctx, const char *path, const RsImage *im, int ncolors,
                        PngQuantizeFn q, void *q_ud, const PngOptOpts *opts, PngOptInfo *info);

/* save(..., max_kb: N): write the best quality that fits in max_bytes. If
 * the lossless PNG fits it is written and *ncolors_out is 0; otherwise the
 * largest colour count 2..256 whose palette PNG fits (binary search; the
 * size is treated as growing with the count) is written and returned in
 * *ncolors_out. If even 2 colours do not fit: RS_ERR with "cannot fit
 * 'x.png' in 1024 bytes: 2 colours already take 1530 bytes" and no file. */
int png_opt_save_max_bytes(RsCtx *ctx, const char *path, const RsImage *im, size_t max_bytes,
                           PngQuantizeFn q, void *q_ud, const PngOptOpts *opts,
                           int *ncolors_out, PngOptInfo *info);

#endif
