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

/* Write im to path as PNG (libpng), atomically. Returns RS_OK, RS_ERR with
 * ctx->err naming the reason ("cannot write 'out/x.png': No such file or
 * directory"), or RS_STOP when the tick hook stopped it (a tick per row; no
 * file is left). */
int png_save(RsCtx *ctx, const char *path, const RsImage *im, const PngSaveOpts *opts);

/* The PNG file of im in memory: *out (allocated on ctx, free with rs_free)
 * holds *n bytes, the same bytes png_save would write. RS_OK or RS_ERR. */
int png_encode(RsCtx *ctx, const RsImage *im, const PngSaveOpts *opts, uint8_t **out, size_t *n);

/* The colour type PNG_AUTO would choose for im. */
PngColor png_auto_color(const RsImage *im);

/* {====== One zlib stream in bounded pieces (shared by the PNG writers) ======}
 *
 * PngZ compresses the filtered scanlines of a PNG into one zlib stream and
 * hands the compressed bytes, in order, to a sink. The data is cut into
 * pieces (1 MiB; 256 KiB at level 9) that libdeflate compresses one call at
 * a time; rs_tick counts every piece, so a limit stops a save between two
 * calls. The pieces are joined into one stream: the last block of each piece
 * loses its "final" flag and is followed by an empty stored block (what
 * zlib's Z_SYNC_FLUSH writes), so the next piece starts on a byte boundary.
 * Pieces do not refer back into earlier pieces (about 0.1% larger than one
 * call on the whole data).
 *
 * Levels 0..9 are those of save(..., compression:): 0 stores, 1 is the
 * fastest and 9 the smallest. From level 6 up a piece of 8-bit samples whose
 * bytes have a high order-0 entropy (noise, as in photos: 3 bits per byte or
 * more) goes to libdeflate's near-optimal parser, which beats lazy matching
 * on it by about 4% at little cost; smooth pieces (blurred or upscaled
 * images), where the near-optimal parser is five times slower and zlib's
 * level 9 fifteen times, use lazy matching. Packed samples (palette indices,
 * gray of 1, 2 or 4 bits: drawings) go to zlib at level 9 in one stream,
 * which is up to 25% smaller than libdeflate's lazy matching on them and
 * fast on such content (still ticking every 64 KiB). Level 9 uses
 * libdeflate's slowest setting (12) for everything. The output is a
 * function of the data and the level only.
 *
 * libdeflate allocates its compressor (up to a few MiB at the high levels)
 * with malloc; everything else goes through ctx. */
#define PNG_LEVEL_DEFAULT 6

/* Receives compressed bytes. RS_OK, or RS_ERR/RS_STOP to abandon. */
typedef int (*PngSinkFn)(void *ud, const uint8_t *data, size_t n);

typedef struct PngZ PngZ;

/* A new stream at level (clamped to 0..9) into sink; packed: the data are
 * palette indices or packed gray samples. NULL when out of memory (ctx->err
 * set). */
PngZ *png_z_new(RsCtx *ctx, int level, bool packed, PngSinkFn sink, void *ud);

/* Add n bytes of uncompressed data; full pieces are compressed and sent.
 * RS_OK, RS_ERR (ctx->err) or RS_STOP, and whatever the sink returned. */
int png_z_put(PngZ *z, const void *data, size_t n);

/* Compress what is left and end the stream (Adler-32 trailer). */
int png_z_finish(PngZ *z);

/* Free the stream (z may be NULL). */
void png_z_free(PngZ *z);

/* Write one PNG chunk (length, type, data, CRC) to sink. */
int png_put_chunk(PngSinkFn sink, void *ud, const char *type, const uint8_t *data, size_t n);

#endif
