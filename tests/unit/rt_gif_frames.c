/* Unit tests of runtime/frames: the PNG sequence writer and the contact
 * sheet (layout, box-filter scaling, failures). */
#include "check.h"
#include "testpng.h"
#include "anim/frames.h"

#include <png.h>
#include <stdlib.h>
#include <unistd.h>


static void test_sequence(RsCtx *ctx)
{
    FramesSeq seq = {.dir = ".", .stem = "rt_frames"};
    char path[256];
    CHECK_INT(frames_seq_path(ctx, &seq, 7, path, sizeof path), RS_OK);
    CHECK_STR(path, "./rt_frames_0007.png");
    FramesSeq plain = {0};
    CHECK_INT(frames_seq_path(ctx, &plain, 12, path, sizeof path), RS_OK);
    CHECK_STR(path, "frame_0012.png");
    plain.digits = 2;
    CHECK_INT(frames_seq_path(ctx, &plain, 123, path, sizeof path), RS_OK);
    CHECK_STR(path, "frame_123.png");
    CHECK_INT(frames_seq_path(ctx, &plain, 1, path, 8), RS_ERR);
    CHECK_STR(ctx->err, "frame path too long");
    RsImage *f = rs_image_new(ctx, 3, 2, NULL);
    for (int i = 0; i < 3; i++) {
        uint8_t c[4] = {(uint8_t)(40 * i), 7, 200, 255};
        rs_image_fill(f, c);
        CHECK_INT(frames_seq_add(ctx, &seq, f), RS_OK);
    }
    CHECK_INT(seq.next, 3);
    for (int i = 0; i < 3; i++) {
        frames_seq_path(ctx, &seq, i, path, sizeof path);
        int w, h;
        uint8_t *px = test_read_png(path, &w, &h, NULL);
        CHECK(px && w == 3 && h == 2 && px[0] == 40 * i && px[2] == 200 && px[23] == 255);
        free(px);
        unlink(path);
    }
    FramesSeq bad = {.dir = "no-such-dir"};
    CHECK_INT(frames_seq_add(ctx, &bad, f), RS_ERR);
    CHECK_STR(ctx->err, "cannot write 'no-such-dir/frame_0000.png': No such file or directory");
    CHECK_INT(bad.next, 0);
    rs_image_free(ctx, f);
}

/* Five 8x6 frames at scale 0.5 in 3 columns, gap 2: cells 4x3, the sheet
 * 3*(4+2)+2 = 20 wide and 2*(3+2)+2 = 12 high. */
static void test_sheet_layout(RsCtx *ctx)
{
    FramesSheet s;
    const uint8_t bg[4] = {1, 2, 3, 255};
    CHECK_INT(frames_sheet_init(ctx, &s, 8, 6, 5, 3, 0.5, 2, bg), RS_OK);
    CHECK(s.img && s.img->w == 20 && s.img->h == 12);
    CHECK(s.cols == 3 && s.rows == 2 && s.cell_w == 4 && s.cell_h == 3);
    RsImage *f = rs_image_new(ctx, 8, 6, NULL);
    for (int i = 0; i < 5; i++) {
        uint8_t c[4] = {(uint8_t)(50 * i + 10), 0, 0, 255};
        rs_image_fill(f, c);
        CHECK_INT(frames_sheet_add(ctx, &s, f), RS_OK);
    }
    CHECK_INT(frames_sheet_add(ctx, &s, f), RS_ERR);
    CHECK_STR(ctx->err, "contact sheet is full (5 frames)");
    int x, y;
    frames_sheet_cell(&s, 4, &x, &y);
    CHECK(x == 8 && y == 7); /* column 1, row 1 */
    for (int i = 0; i < 6; i++) {
        frames_sheet_cell(&s, i, &x, &y);
        for (int v = y; v < y + 3; v++)
            for (int u = x; u < x + 4; u++) {
                const uint8_t *p = rs_px(s.img, u, v);
                if (i < 5)
                    CHECK(p[0] == 50 * i + 10 && p[3] == 255);
                else
                    CHECK(p[0] == 1 && p[1] == 2 && p[2] == 3); /* the empty cell */
            }
    }
    CHECK(rs_px(s.img, 0, 0)[0] == 1 && rs_px(s.img, 6, 4)[0] == 1); /* border, gap */
    frames_sheet_free(ctx, &s);
    CHECK(s.img == NULL);
    /* cols 0: the smallest square grid; 10 frames -> 4 columns, 3 rows */
    CHECK_INT(frames_sheet_init(ctx, &s, 10, 10, 10, 0, 1.0, 0, NULL), RS_OK);
    CHECK(s.cols == 4 && s.rows == 3 && s.img->w == 40 && s.img->h == 30);
    frames_sheet_free(ctx, &s);
    CHECK_INT(frames_sheet_init(ctx, &s, 10, 10, 0, 0, 1.0, 0, NULL), RS_ERR);
    CHECK_STR(ctx->err, "contact sheet needs at least one frame of at least 1x1");
    CHECK_INT(frames_sheet_init(ctx, &s, 10, 10, 3, 0, 0.0, 0, NULL), RS_ERR);
    CHECK_INT(frames_sheet_init(ctx, &s, 1000, 1000, 400, 20, 1.0, 0, NULL), RS_ERR);
    CHECK_STR(ctx->err, "contact sheet 20000x20000 exceeds the limit of 16384 pixels per side");
    CHECK(s.img == NULL);
    rs_image_free(ctx, f);
}

/* Box filter: a black/white checkerboard halves to 127.5 -> 128 gray; a
 * 3 -> 2 shrink weights the middle pixel half and half; transparent pixels
 * do not darken their neighbours (premultiplied averaging). */
static void test_scale(RsCtx *ctx)
{
    RsImage *src = rs_image_new(ctx, 4, 4, NULL), *dst = rs_image_new(ctx, 2, 2, NULL);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            uint8_t v = (x + y) % 2 ? 255 : 0, c[4] = {v, v, v, 255};
            memcpy(rs_px(src, x, y), c, 4);
        }
    frames_scale_box(src, dst);
    for (int i = 0; i < 4; i++)
        CHECK(rs_px(dst, i % 2, i / 2)[0] == 128 && rs_px(dst, i % 2, i / 2)[3] == 255);
    RsImage *row = rs_image_new(ctx, 3, 1, NULL), *half = rs_image_new(ctx, 2, 1, NULL);
    const uint8_t a[4] = {0, 0, 0, 255}, b[4] = {90, 0, 0, 255}, c[4] = {200, 0, 0, 255};
    memcpy(rs_px(row, 0, 0), a, 4);
    memcpy(rs_px(row, 1, 0), b, 4);
    memcpy(rs_px(row, 2, 0), c, 4);
    frames_scale_box(row, half);
    /* left covers [0, 1.5): (0 * 1 + 90 * 0.5) / 1.5 = 30; right (90 * 0.5 + 200) / 1.5 = 163.33 */
    CHECK_INT(rs_px(half, 0, 0)[0], 30);
    CHECK_INT(rs_px(half, 1, 0)[0], 163);
    const uint8_t clear[4] = {0, 0, 0, 0};
    memcpy(rs_px(row, 0, 0), clear, 4);
    memcpy(rs_px(row, 1, 0), c, 4);
    RsImage *one = rs_image_new(ctx, 1, 1, NULL);
    RsImage *two = rs_image_view(ctx, row, 0, 0, 2, 1);
    frames_scale_box(two, one);
    CHECK(rs_px(one, 0, 0)[0] == 200 && rs_px(one, 0, 0)[3] == 128); /* alpha 127.5 -> 128 */
    rs_image_free(ctx, two);
    rs_image_free(ctx, one);
    rs_image_free(ctx, src);
    rs_image_free(ctx, dst);
    rs_image_free(ctx, row);
    rs_image_free(ctx, half);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_sequence(&ctx);
    test_sheet_layout(&ctx);
    test_scale(&ctx);
    return check_done("rt_gif_frames");
}
