#ifndef GFX_FRAMES_H
#define GFX_FRAMES_H
/*
 * frames: the other ways out for an animation's frames besides GIF (see
 * gif_enc.h): a numbered PNG sequence (dir/frame_0000.png, ...) written as
 * the frames come, and a contact sheet (a grid of scaled frames in one
 * image, e.g. for printing or for an instructor to grade at a glance).
 * Labels on the sheet are the caller's: frames_sheet_cell says where each
 * cell is.
 *
 * Ownership: a FramesSeq is a plain value that borrows its dir and stem
 * strings (they must outlive it). A FramesSheet owns its image (sheet.img)
 * until frames_sheet_free, or until the caller takes it (set img to NULL).
 */
#include "core/image.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* A PNG sequence: frame k is written to dir/stem_NNNN.png (digits digits,
 * zero-padded, 4 if 0). Zero-initialize, then set dir and stem. */
typedef struct FramesSeq {
    const char *dir;  /* directory ("." or "" for the current one), borrowed */
    const char *stem; /* file name before the number (NULL: "frame"), borrowed */
    int digits;       /* width of the number, 1..9 (0: 4) */
    int next;         /* number of the next frame (frames written so far) */
} FramesSeq;

/* The path frame `index` of seq goes to, in buf (n bytes). Returns RS_OK, or
 * RS_ERR if it does not fit ("frame path too long"). */
int frames_seq_path(RsCtx *ctx, const FramesSeq *seq, int index, char *buf, size_t n);

/* Write frame as the next PNG of the sequence (atomically, see png_save)
 * and advance seq->next. Returns RS_OK or RS_ERR (the reason names the
 * file); seq->next does not advance on failure. */
int frames_seq_add(RsCtx *ctx, FramesSeq *seq, const RsImage *frame);

/* A contact sheet being filled. */
typedef struct FramesSheet {
    RsImage *img;       /* the sheet (owned) */
    int cols, rows;     /* grid size in cells */
    int cell_w, cell_h; /* size of one scaled frame */
    int gap;            /* pixels between cells and around the grid */
    int count;          /* frames placed so far */
    int capacity;       /* frames it was made for */
} FramesSheet;

/* Set up a sheet for up to nframes frames of frame_w x frame_h, each scaled
 * by scale (> 0; each side at least 1 pixel, rounded to the nearest) into a
 * grid of cols columns (0: the smallest c with c * c >= nframes), gap pixels
 * apart and around, on background bg (4 bytes RGBA, NULL = transparent).
 * Checks every size (the sheet must be a valid image). Returns RS_OK or
 * RS_ERR. */
int frames_sheet_init(RsCtx *ctx, FramesSheet *sheet, int frame_w, int frame_h, int nframes,
                      int cols, double scale, int gap, const uint8_t *bg);

/* Place frame (any size: it is scaled to the cell with an area-averaging
 * box filter, so shrinking does not alias) in the next cell. RS_ERR when the
 * sheet already holds the nframes it was made for. */
int frames_sheet_add(RsCtx *ctx, FramesSheet *sheet, const RsImage *frame);

/* Top-left corner of cell `index` (0-based, row by row) in the sheet. */
void frames_sheet_cell(const FramesSheet *sheet, int index, int *x, int *y);

/* Free the sheet's image (if still owned); the struct may be reused. */
void frames_sheet_free(RsCtx *ctx, FramesSheet *sheet);

/* Scale src into dst (any sizes) with an area-averaging box filter on
 * premultiplied alpha; each destination pixel is the mean of the source
 * area it covers, partial pixels weighted by coverage. Deterministic. */
void frames_scale_box(const RsImage *src, RsImage *dst);

#endif
