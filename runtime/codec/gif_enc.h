#ifndef GFX_GIF_ENC_H
#define GFX_GIF_ENC_H
/*
 * gif_enc: a streaming animated-GIF encoder on giflib's sequential EGif API.
 *
 * Frames are handed over one at a time as they are made (gif_enc_add_frame)
 * and never kept: the encoder holds only a few full-frame buffers (the
 * previous frame, the screen a decoder shows, one pending frame), so memory
 * does not grow with the frame count. For each frame it
 *   - crops to the rectangle that differs from what a decoder shows then,
 *   - marks unchanged pixels transparent where that makes the frame smaller
 *     (it compresses the candidates and keeps the smallest),
 *   - chooses the previous frame's disposal (none, background, previous),
 *   - writes the per-frame delay; the NETSCAPE2.0 extension sets the loop.
 * Palette (GifPalMode): with GIF_PAL_AUTO the encoder cannot know whether
 * one palette fits every frame until the last one, so it spills frames
 * (only the changed rectangle of each) to a temporary file and accumulates a
 * colour histogram, then encodes in a second pass at gif_enc_close.
 * Pixels with alpha < 128 become transparent, the others opaque.
 *
 * The file appears only when gif_enc_close succeeds (written to a temporary
 * file beside it and renamed: rs_atomic_open/rs_atomic_close).
 *
 * Ownership: gif_enc_open returns an encoder owned by the caller; exactly
 * one of gif_enc_close or gif_enc_abort frees it. Frames passed to
 * gif_enc_add_frame stay the caller's. The encoder keeps the RsCtx pointer
 * it was opened with; the context must outlive it.
 */
#include "core/image.h"
#include "quantize.h"

#include <stdbool.h>

/* Palette strategy. */
typedef enum GifPalMode {
    GIF_PAL_AUTO = 0, /* one global palette when all colours fit in 256; else a local
                         palette per frame when each changed rectangle fits; else one
                         global palette quantized from all frames (two passes) */
    GIF_PAL_GLOBAL,   /* always one global palette (exact if it fits, else quantized
                         from the histogram of all frames; two passes) */
    GIF_PAL_LOCAL,    /* a palette per frame: exact when the changed rectangle has at
                         most 255 colours, else quantized for that rectangle */
    GIF_PAL_SHARED    /* the caller's palette (opts.shared) for every frame */
} GifPalMode;

/* What an encoder did, filled in by a successful gif_enc_close. */
typedef struct GifEncStats {
    int frames;          /* frames written */
    int local_palettes;  /* frames written with a local colour table */
    int transparent;     /* frames that use the transparent index */
    int disposal[4];     /* frames by disposal method 0..3 (of the GCB) */
    bool global_palette; /* a global colour table was written */
    bool quantized;      /* colours were reduced (the output is not exact) */
    long bytes;          /* size of the file */
} GifEncStats;

/* Encoder options; zero-initialized means: loop forever, GIF_PAL_AUTO,
 * 256 colours, no dither, no statistics. */
typedef struct GifEncOpts {
    int loop;                /* 0 = forever, N >= 1 = N plays in all (1 writes no loop
                                extension), -1 = no loop extension */
    GifPalMode palette;      /* palette strategy */
    const QzPalette *shared; /* GIF_PAL_SHARED: the palette (copied at open) */
    int colors;              /* colours when quantizing, 2..256 (0 = 256), a transparent
                                entry included */
    QzDither dither;         /* dither when quantizing; pixels unchanged from the previous
                                frame keep their index whatever the dither */
    GifEncStats *stats;      /* if not NULL, filled in by a successful gif_enc_close */
} GifEncOpts;

/* Encoder (opaque). */
typedef struct GifEnc GifEnc;

/* Open an encoder for a w x h animation written to path. Checks the size
 * (1..65535 per side and the image limits) and the options. NULL on failure
 * with ctx->err set (e.g. "cannot write 'd/x.gif': No such file or
 * directory"). */
GifEnc *gif_enc_open(RsCtx *ctx, const char *path, int w, int h, const GifEncOpts *opts);

/* Add a frame (same size as the animation) shown for delay_cs hundredths of
 * a second (0..65535). Returns RS_OK, RS_ERR or RS_STOP; after a failure
 * the encoder only accepts gif_enc_abort (or gif_enc_close, which fails). */
int gif_enc_add_frame(GifEnc *enc, const RsImage *frame, int delay_cs);

/* Finish the file, rename it into place and free the encoder. Fails (and
 * leaves no file) when no frame was added or an earlier call failed.
 * Returns RS_OK, RS_ERR or RS_STOP. */
int gif_enc_close(GifEnc *enc);

/* Discard everything (no file is left) and free the encoder; NULL is
 * allowed. */
void gif_enc_abort(GifEnc *enc);

/* Write one still image as a GIF (no loop extension), atomically. opts may
 * be NULL (GIF_PAL_AUTO, 256 colours, no dither). */
int gif_write_single(RsCtx *ctx, const char *path, const RsImage *im, const GifEncOpts *opts);

#endif
