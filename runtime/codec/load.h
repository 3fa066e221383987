#ifndef GFX_LOAD_H
#define GFX_LOAD_H
/*
 * load: image input. PNG (libpng), GIF (giflib, every frame composited) and
 * JPEG (libjpeg-turbo) files or memory buffers become RsImage values (RGBA8,
 * straight alpha). The format is detected from the first bytes, never from
 * the file name.
 *
 * Safety: every size is checked against the caller's limits (ImgLoadOpts)
 * from the header, BEFORE any pixel memory is allocated or any pixel data
 * decoded. Corrupt, truncated or hostile files give an error, never a crash:
 * libpng/libjpeg longjmps are contained here, GIF frame rectangles must lie
 * inside the logical screen and palette indices inside the palette.
 *
 * Work: decoding counts work through rs_tick — the pixels of every row
 * decoded (for a progressive or multi-scan JPEG every row of every scan, all
 * of which libjpeg reads before the first output row) and the bytes of GIF
 * extension blocks — so a step or time limit stops a hostile file midway:
 * the call then fails with RS_STOP's reason left in ctx->err and
 * ctx->stopped set. A JPEG with more than 500 scans is refused ("JPEG has
 * more than 500 scans, the limit"); encoders write about ten.
 *
 * Errors: every failure leaves ctx->err as "cannot load 'NAME': REASON",
 * e.g. "cannot load 'x.png': truncated PNG file" or "cannot load 'y.dat': not
 * a PNG, GIF or JPEG file" (docs/imageio.md lists them all).
 *
 * Colour: pixel values are returned as stored. PNG gAMA is ignored unless
 * ImgLoadOpts.apply_gamma is set (then libpng converts the file's gamma to
 * sRGB's ~2.2, and only when the file has gAMA and no sRGB/iCCP chunk).
 * ICC profiles are ignored. 16-bit samples are scaled to 8 bits with
 * rounding (v * 255 / 65535, rounded to nearest).
 *
 * Ownership: returned RsImage/ImgAnim/ImgGifReader values are owned by the
 * caller and freed with rs_image_free / img_anim_free / img_gif_close. Memory
 * buffers passed in are borrowed; a reader made from memory must not outlive
 * its buffer.
 */
#include "core/image.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Formats recognised by their magic bytes. */
typedef enum ImgFormat {
    IMG_FORMAT_UNKNOWN = 0,
    IMG_FORMAT_PNG,  /* 89 'PNG' 0D 0A 1A 0A */
    IMG_FORMAT_GIF,  /* "GIF87a" or "GIF89a" */
    IMG_FORMAT_JPEG  /* FF D8 FF */
} ImgFormat;

/* Limits and choices for loading. A zero field means "the default"; limits
 * above the hard ceilings (RS_MAX_SIDE, RS_MAX_BYTES, ...) are clamped to
 * them, so a caller can only lower them. */
typedef struct ImgLoadOpts {
    int max_side;        /* pixels per side; default and ceiling RS_MAX_SIDE */
    size_t max_bytes;    /* RGBA bytes of one image or frame; default RS_MAX_BYTES */
    size_t max_file;     /* bytes of the file itself; default IMG_LOAD_MAX_FILE */
    int max_frames;      /* GIF frames; default and ceiling IMG_LOAD_MAX_FRAMES */
    size_t max_total;    /* RGBA bytes summed over all frames of an ImgAnim;
                          * default and ceiling RS_MAX_BYTES */
    bool apply_gamma;    /* PNG: convert gAMA to sRGB (default: values as stored) */
    bool exif_orient;    /* JPEG: apply the EXIF orientation tag (default: ignore) */
} ImgLoadOpts;

#define IMG_LOAD_MAX_FILE ((size_t)256 << 20) /* 256 MiB */
#define IMG_LOAD_MAX_FRAMES 10000

/* An animation: every frame fully composited onto the logical screen. */
typedef struct ImgAnim {
    int w, h;          /* screen size; every frame is w x h */
    int nframes;       /* >= 1 */
    RsImage **frames;  /* owned, nframes entries */
    int *delays;       /* owned, per-frame delay in 1/100 s (0 for stills) */
    int loop;          /* NETSCAPE2.0 loop count (0 = forever), -1 if absent */
} ImgAnim;

/* The format of a buffer from its magic bytes (n may be anything). */
ImgFormat img_detect(const void *data, size_t n);

/* Human name of a format: "PNG", "GIF", "JPEG" or "unknown". */
const char *img_format_name(ImgFormat f);

/* {====== Whole images ======} */

/* Load one image (for a GIF: its first frame, composited) from a file.
 * opts may be NULL. Returns an owned image, or NULL with ctx->err set. */
RsImage *img_load_file(RsCtx *ctx, const char *path, const ImgLoadOpts *opts);

/* The same from memory; `name` is only used in error messages. */
RsImage *img_load_mem(RsCtx *ctx, const void *data, size_t n, const char *name,
                      const ImgLoadOpts *opts);

/* Frame k (0-based) of a GIF, composited with every frame before it; for
 * PNG/JPEG only k = 0 exists. *delay_cs (may be NULL) gets the frame's delay
 * in 1/100 s. NULL with "... has only N frames" when k is out of range. */
RsImage *img_load_frame_file(RsCtx *ctx, const char *path, int k, int *delay_cs,
                             const ImgLoadOpts *opts);
RsImage *img_load_frame_mem(RsCtx *ctx, const void *data, size_t n, const char *name, int k,
                            int *delay_cs, const ImgLoadOpts *opts);

/* Frame k of a file opened through the context's file policy (confine.h;
 * its errors read "cannot load 'path': ..."), path as the script gave it.
 * A PNG is decoded as it is read, so the compressed file is never whole in
 * memory (64 KiB of it at a time); a GIF or JPEG is read whole first. The
 * errors and limits are img_load_frame_mem's ("the file changed while being
 * read" when it shrinks under the reader). */
RsImage *img_load_path(RsCtx *ctx, const char *path, int k, int *delay_cs,
                       const ImgLoadOpts *opts);

/* Every frame (PNG/JPEG give one frame with delay 0 and loop -1). The summed
 * size is checked against opts->max_total before each frame is kept. */
ImgAnim *img_load_anim_file(RsCtx *ctx, const char *path, const ImgLoadOpts *opts);
ImgAnim *img_load_anim_mem(RsCtx *ctx, const void *data, size_t n, const char *name,
                           const ImgLoadOpts *opts);

/* Free an animation and its frames; NULL is allowed. */
void img_anim_free(RsCtx *ctx, ImgAnim *a);

/* {====== GIF frame by frame (memory stays one screen) ======}
 *
 * Compositing rules: the screen starts fully transparent; a frame's
 * transparent index leaves the screen pixel as it was; after a frame is
 * shown, disposal 2 clears its rectangle to transparent (as browsers do; the
 * GIF background colour is ignored) and disposal 3 restores the rectangle to
 * what it was before the frame; 0 and 1 leave it. */

typedef struct ImgGifReader ImgGifReader;

/* Start reading a GIF from memory (borrowed until img_gif_close). Checks the
 * signature and the screen size against opts. NULL on failure. */
ImgGifReader *img_gif_open(RsCtx *ctx, const void *data, size_t n, const char *name,
                           const ImgLoadOpts *opts);

/* Decode the next frame: returns 1 and sets *screen (owned by the reader,
 * valid until the next call) and *delay_cs (may be NULL); returns 0 after the
 * last frame; RS_ERR or RS_STOP on failure (the reader is then unusable). */
int img_gif_next(RsCtx *ctx, ImgGifReader *r, const RsImage **screen, int *delay_cs);

/* Screen size and loop count (-1 if no NETSCAPE2.0 block seen yet). */
void img_gif_info(const ImgGifReader *r, int *w, int *h, int *loop);

/* Free a reader; NULL is allowed. */
void img_gif_close(RsCtx *ctx, ImgGifReader *r);

#endif
