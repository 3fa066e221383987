#ifndef GFX_BI_IO_PRIV_H
#define GFX_BI_IO_PRIV_H
/*
 * bi_io_priv: what the files of the web domain share (bi_io.c: saving,
 * identify, quality; bi_io_geom.c: resize, crop, trim, fit, quantize on image
 * values and on the document; bi_io_web.c: webpage()).
 *
 * Nothing here raises unless its comment says so; functions that only
 * compute return RS_OK / RS_ERR / RS_STOP with the reason in I->rs.err, so a
 * caller can free what it holds before raising.
 */
#include "builtins.h"
#include "codec/load.h"
#include "codec/png_opt.h"
#include "codec/quantize.h"
#include "image/resample.h"

#include <stdbool.h>
#include <stddef.h>

/* How a PNG is to be written (save, save_image, webpage). */
typedef struct IoPng {
    int colors;          /* 1..256: a quantized palette PNG; 0: lossless */
    QzDither dither;     /* dithering when quantizing */
    bool optimize;       /* lossless: the thorough search instead of one quick encoding */
    size_t max_bytes;    /* > 0: the best quality that fits (lossless or 2..256 colours) */
    bool level_set;      /* compression: given */
    int level;           /* compression: 0 (stored) .. 9 (smallest) of a plain save */
} IoPng;

/* The builtins of the other files; bi_io.c has the one table. */
Value bi_resize(Interp *I, BiArgs *a);
Value bi_crop(Interp *I, BiArgs *a);
Value bi_trim(Interp *I, BiArgs *a);
Value bi_extent(Interp *I, BiArgs *a);
Value bi_fit(Interp *I, BiArgs *a);
Value bi_quantize(Interp *I, BiArgs *a);
Value bi_image_size(Interp *I, BiArgs *a);
Value bi_canvas_size(Interp *I, BiArgs *a);
Value bi_crop_canvas(Interp *I, BiArgs *a);
Value bi_trim_canvas(Interp *I, BiArgs *a);
Value bi_webpage(Interp *I, BiArgs *a);
Value bi_compare(Interp *I, BiArgs *a);   /* bi_io_compare.c */

/* Free what a failed webpage() call left; io_web_free also frees I->io
 * (bi_io_free). */
void io_web_release(Interp *I);
void io_web_free(Interp *I);

/* {====== Options (raise on bad arguments) ======} */

/* Read colors: (argument ic), dither: (id), optimize: (io) and max_kb: (ik)
 * of a save-like builtin into *o. Raises on bad values and bad combinations. */
void io_png_args(Interp *I, BiArgs *a, int ic, int id, int io, int ik, IoPng *o);

/* Read compression: (argument il) into *o (after io_png_args). Raises on a
 * level outside 0..9 and with optimize: true. */
void io_png_level(Interp *I, BiArgs *a, int il, IoPng *o);

/* The dither of argument i: nil/false "none", true "floyd-steinberg", or a
 * name qz_dither_parse knows. Raises on anything else. */
QzDither io_dither_arg(Interp *I, BiArgs *a, int i);

/* A resampling filter name of argument i. Raises on an unknown name. */
int io_filter_arg(Interp *I, BiArgs *a, int i);

/* An anchor name of argument i. Raises on an unknown name. */
int io_anchor_arg(Interp *I, BiArgs *a, int i);

/* Check that a w x h result is allowed by the interpreter's limits; raises
 * "bad argument #i to 'name' (size WxH ...)" at argument i otherwise. */
void io_check_size(Interp *I, BiArgs *a, int i, long w, long h);

/* {====== Writing (no raising) ======} */

/* Write im to the resolved path as o says, atomically (png_opt: one quick
 * encoding, the thorough search, a quantized palette or the best fit in
 * max_bytes). info may be NULL; *ncolors_out (may be NULL) gets the colour
 * count of a quantized file, 0 for a lossless one. */
int io_png_write(Interp *I, const char *path, const RsImage *im, const IoPng *o,
                 PngOptInfo *info, int *ncolors_out);

/* Raise the failure of a write: class 74 at argument ipath when it is an I/O
 * error ("cannot write ..."), the limit when stopped, else class 70 at
 * argument iother (-1: at the call). */
_Noreturn void io_write_fail(Interp *I, BiArgs *a, int ipath, int iother, int rc);

/* {====== Files ======} */

/* What identify() tells of a file. */
typedef struct IoInfo {
    ImgFormat format;      /* IMG_FORMAT_PNG, _GIF or _JPEG */
    int w, h;
    long bytes;            /* file size */
    int color_type;        /* PNG: 0, 2, 3, 4 or 6; else -1 */
    int bit_depth;         /* PNG: 1..16; else 8 */
    int palette;           /* PNG: PLTE entries; else 0 */
    bool trns, interlaced; /* PNG: a tRNS chunk; Adam7 */
    char chunks[64][5];    /* PNG: chunk types in file order (first 64) */
    int nchunks;
} IoInfo;

/* Read what the header of a file says (path found by the file policy) (the image is decoded only
 * for JPEG, whose size is in a later marker). RS_ERR with "cannot read ..."
 * or "... is not a PNG, GIF or JPEG file" in I->rs.err. */
int io_identify(Interp *I, const char *path, IoInfo *out);

/* "PNG palette 8-bit" / "PNG RGB 8-bit" / "JPEG" / "GIF": a format label. */
void io_format_label(const IoInfo *in, char *buf, size_t cap);

/* The PNG colour type name: "gray", "rgb", "palette", "gray+alpha", "rgba". */
const char *io_color_type_name(int ct);

/* Check that path ends in .png (case-insensitive); raise at argument i. */
void io_require_png(Interp *I, BiArgs *a, int i, const char *path);

#endif
