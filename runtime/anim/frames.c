/* frames: PNG sequences and contact sheets (see frames.h). */
#include "frames.h"

#include "codec/png_io.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* {====== PNG sequence ======} */

int frames_seq_path(RsCtx *ctx, const FramesSeq *seq, int index, char *buf, size_t n)
{
    const char *dir = seq->dir ? seq->dir : "";
    const char *stem = seq->stem ? seq->stem : "frame";
    int digits = seq->digits >= 1 && seq->digits <= 9 ? seq->digits : 4;
    int len = snprintf(buf, n, "%s%s%s_%0*d.png", dir, dir[0] ? "/" : "", stem, digits, index);
    if (len < 0 || (size_t)len >= n)
        return rs_fail(ctx, "frame path too long");
    return RS_OK;
}

int frames_seq_add(RsCtx *ctx, FramesSeq *seq, const RsImage *frame)
{
    char path[4096];
    if (frames_seq_path(ctx, seq, seq->next, path, sizeof path) != RS_OK)
        return RS_ERR;
    if (png_save(ctx, path, frame, NULL) != RS_OK)
        return RS_ERR;
    seq->next++;
    return RS_OK;
}

/* {====== Box-filter scaling ======} */

/* Premultiplied sums of the source row segment [x0, x1) (fractional ends
 * weighted by coverage), added with weight wy. */
static void box_row(const RsImage *src, int y, double x0, double x1, double wy, double *acc)
{
    const uint8_t *row = rs_px(src, 0, y);
    for (int x = (int)floor(x0); x < src->w && x < x1; x++) {
        double lo = x > x0 ? x : x0, hi = x + 1 < x1 ? x + 1 : x1;
        double w = (hi - lo) * wy;
        if (w <= 0)
            continue;
        const uint8_t *p = row + 4 * x;
        double a = p[3] * w;
        acc[0] += p[0] * a;
        acc[1] += p[1] * a;
        acc[2] += p[2] * a;
        acc[3] += a;
        acc[4] += w;
    }
}

/* One destination pixel: the mean of the source area it covers. */
static void box_pixel(const RsImage *src, double sx, double sy, int x, int y, uint8_t *out)
{
    double x0 = x * sx, x1 = (x + 1) * sx, y0 = y * sy, y1 = (y + 1) * sy;
    double acc[5] = {0, 0, 0, 0, 0};
    for (int v = (int)floor(y0); v < src->h && v < y1; v++) {
        double lo = v > y0 ? v : y0, hi = v + 1 < y1 ? v + 1 : y1;
        if (hi > lo)
            box_row(src, v, x0, x1, hi - lo, acc);
    }
    if (acc[3] <= 0 || acc[4] <= 0) {
        memset(out, 0, 4);
        return;
    }
    for (int k = 0; k < 3; k++) /* un-premultiply, round half up */
        out[k] = (uint8_t)fmin(255.0, floor(acc[k] / acc[3] + 0.5));
    out[3] = (uint8_t)fmin(255.0, floor(acc[3] / acc[4] + 0.5));
}

void frames_scale_box(const RsImage *src, RsImage *dst)
{
    double sx = (double)src->w / dst->w, sy = (double)src->h / dst->h;
    for (int y = 0; y < dst->h; y++)
        for (int x = 0; x < dst->w; x++)
            box_pixel(src, sx, sy, x, y, rs_px(dst, x, y));
}

/* {====== Contact sheet ======} */

int frames_sheet_init(RsCtx *ctx, FramesSheet *sheet, int frame_w, int frame_h, int nframes,
                      int cols, double scale, int gap, const uint8_t *bg)
{
    memset(sheet, 0, sizeof *sheet);
    if (nframes < 1 || frame_w < 1 || frame_h < 1)
        return rs_fail(ctx, "contact sheet needs at least one frame of at least 1x1");
    if (!(scale > 0) || scale > RS_MAX_SIDE || cols < 0 || gap < 0 || gap > RS_MAX_SIDE)
        return rs_fail(ctx, "contact sheet scale must be > 0, cols and gap >= 0");
    if (cols == 0)
        while ((long)cols * cols < nframes)
            cols++;
    cols = cols > nframes ? nframes : cols;
    int rows = (nframes + cols - 1) / cols;
    double cw = floor(frame_w * scale + 0.5), ch = floor(frame_h * scale + 0.5);
    cw = cw < 1 ? 1 : cw;
    ch = ch < 1 ? 1 : ch;
    double w = cols * (cw + gap) + gap, h = rows * (ch + gap) + gap;
    if (w > RS_MAX_SIDE || h > RS_MAX_SIDE)
        return rs_fail(ctx, "contact sheet %.0fx%.0f exceeds the limit of %d pixels per side", w,
                       h, RS_MAX_SIDE);
    sheet->img = rs_image_new(ctx, (int)w, (int)h, bg);
    if (!sheet->img)
        return RS_ERR;
    sheet->cols = cols;
    sheet->rows = rows;
    sheet->cell_w = (int)cw;
    sheet->cell_h = (int)ch;
    sheet->gap = gap;
    sheet->capacity = nframes;
    return RS_OK;
}

void frames_sheet_cell(const FramesSheet *sheet, int index, int *x, int *y)
{
    *x = sheet->gap + (index % sheet->cols) * (sheet->cell_w + sheet->gap);
    *y = sheet->gap + (index / sheet->cols) * (sheet->cell_h + sheet->gap);
}

int frames_sheet_add(RsCtx *ctx, FramesSheet *sheet, const RsImage *frame)
{
    if (!sheet->img || sheet->count >= sheet->capacity)
        return rs_fail(ctx, "contact sheet is full (%d frames)", sheet->count);
    int x, y;
    frames_sheet_cell(sheet, sheet->count, &x, &y);
    RsImage *cell = rs_image_view(ctx, sheet->img, x, y, sheet->cell_w, sheet->cell_h);
    if (!cell)
        return RS_ERR;
    frames_scale_box(frame, cell);
    rs_image_free(ctx, cell);
    sheet->count++;
    return rs_tick(ctx, (uint64_t)frame->w * frame->h);
}

void frames_sheet_free(RsCtx *ctx, FramesSheet *sheet)
{
    rs_image_free(ctx, sheet->img);
    sheet->img = NULL;
}
