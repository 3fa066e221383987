/* Unit tests of runtime/ rs, image, canvas, doc and png_io. */
#include "core/canvas.h"
#include "check.h"
#include "testpng.h"
#include "image/doc.h"
#include "codec/png_io.h"

#include <png.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>


static void test_sizes(RsCtx *ctx)
{
    CHECK_INT(rs_image_check_size(ctx, 16384, 4096, 0, 0), RS_OK);
    CHECK_INT(rs_image_check_size(ctx, 16385, 1, 0, 0), RS_ERR);
    CHECK_STR(ctx->err, "image size 16385x1 exceeds the limit of 16384 pixels per side");
    CHECK_INT(rs_image_check_size(ctx, 8192, 8192, 0, 0), RS_OK);
    CHECK_INT(rs_image_check_size(ctx, 8192, 8193, 0, 0), RS_ERR);
    CHECK_STR(ctx->err, "image size 8192x8193 exceeds the limit of 256 MiB of pixels");
    CHECK_INT(rs_image_check_size(ctx, 0, 5, 0, 0), RS_ERR);
    size_t out;
    CHECK_INT(rs_mul3(SIZE_MAX / 2, 3, 1, &out), 0);
}

static void test_palette(void)
{
    RsPalette pal;
    rs_palette_default(&pal);
    /* BROWN is EGA 20 = AA5500, LIGHTMAGENTA EGA 61 = FF55FF */
    CHECK_INT(pal.rgb[6][0], 0xAA);
    CHECK_INT(pal.rgb[6][1], 0x55);
    CHECK_INT(pal.rgb[6][2], 0x00);
    CHECK_INT(pal.rgb[13][0], 0xFF);
    CHECK_INT(pal.rgb[13][1], 0x55);
    CHECK_INT(pal.rgb[13][2], 0xFF);
    CHECK_INT(pal.rgb[8][0], 0x55);
}

static void test_plot_and_ops(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 8, 4);
    CHECK(d != NULL);
    RsCanvas c;
    img_doc_canvas(d, &c);
    RsPaint red = rs_paint_index(&d->pal, 4, RS_OP_COPY);
    rs_span(&c, 6, 1, 2, &red);
    uint8_t rgba[4], idx;
    CHECK(rs_read(&c, 1, 2, rgba, &idx));
    CHECK_INT(idx, 4);
    CHECK_INT(rgba[0], 0xAA);
    CHECK(rs_read(&c, 0, 2, rgba, &idx));
    CHECK_INT(idx, 0);
    /* XOR on indices: 4 ^ 15 = 11 (LIGHTCYAN) */
    RsPaint x = rs_paint_index(&d->pal, 15, RS_OP_XOR);
    rs_plot(&c, 3, 2, &x);
    rs_read(&c, 3, 2, rgba, &idx);
    CHECK_INT(idx, 11);
    CHECK_INT(rgba[0], 0x55);
    CHECK_INT(rgba[1], 0xFF);
    /* clipping */
    rs_canvas_clip(&c, 2, 0, 4, 3);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    rs_span(&c, -100, 100, 0, &w);
    rs_read(&c, 1, 0, rgba, &idx);
    CHECK_INT(idx, 0);
    rs_read(&c, 4, 0, rgba, &idx);
    CHECK_INT(idx, 15);
    rs_read(&c, 5, 0, rgba, &idx);
    CHECK_INT(idx, 0);
    /* palette change recolours index 0 pixels only */
    uint8_t blue[3] = {0, 0, 0xAA};
    img_doc_set_palette_rgb(d, 0, blue);
    rs_read(&c, 0, 0, rgba, &idx);
    CHECK_INT(rgba[2], 0xAA);
    rs_read(&c, 4, 0, rgba, &idx);
    CHECK_INT(rgba[2], 0xFF);
    /* a translucent RGB paint blends and forgets the index */
    uint8_t half[4] = {255, 255, 255, 128};
    RsPaint h = rs_paint_rgba(half, RS_OP_COPY);
    CHECK_INT(h.op, RS_OP_OVER);
    rs_plot(&c, 2, 3, &h);
    rs_read(&c, 2, 3, rgba, &idx);
    CHECK_INT(idx, RS_NOINDEX);
    CHECK_INT(rgba[0], 128);
    CHECK_INT(rgba[2], (255 * 128 + 0xAA * 127 + 127) / 255);
    img_doc_free(ctx, d);
}

static void test_png_roundtrip(RsCtx *ctx)
{
    RsImage *im = rs_image_new(ctx, 5, 3, NULL);
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 5; x++) {
            uint8_t *p = rs_px(im, x, y);
            p[0] = (uint8_t)(x * 50);
            p[1] = (uint8_t)(y * 100);
            p[2] = 7;
            p[3] = (uint8_t)(x == 4 ? 0 : 255);
        }
    CHECK_INT(png_auto_color(im), PNG_RGBA);
    CHECK_INT(png_save(ctx, "rt_canvas.png", im, NULL), RS_OK);
    int w, h, fmt;
    uint8_t *buf = test_read_png("rt_canvas.png", &w, &h, &fmt);
    CHECK(buf != NULL);
    if (buf) {
        CHECK_INT(w, 5);
        CHECK_INT(h, 3);
        CHECK_INT(fmt, PNG_FORMAT_RGBA);
        CHECK(memcmp(buf, im->px, 5 * 3 * 4) == 0);
        free(buf);
    }
    /* opaque gray content is written as 8-bit gray */
    uint8_t g[4] = {9, 9, 9, 255};
    rs_image_fill(im, g);
    CHECK_INT(png_save(ctx, "rt_canvas.png", im, NULL), RS_OK);
    buf = test_read_png("rt_canvas.png", &w, &h, &fmt);
    CHECK(buf && fmt == PNG_FORMAT_GRAY && buf[0] == 9 && buf[3] == 255);
    free(buf);
    /* a failed save names the file and leaves nothing behind */
    CHECK_INT(png_save(ctx, "no-such-dir/x.png", im, NULL), RS_ERR);
    CHECK_STR(ctx->err, "cannot write 'no-such-dir/x.png': No such file or directory");
    rs_image_free(ctx, im);
    unlink("rt_canvas.png");
}


static void test_oom(void)
{
    for (int n = 0; n < 12; n++) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        ctx.alloc = failing_alloc;
        alloc_budget = n;
        ImgDoc *d = img_doc_new(&ctx, 4, 4);
        if (!d)
            CHECK_STR(ctx.err, "out of memory");
        else
            CHECK(img_doc_add_layer(&ctx, d, "a") != NULL || strcmp(ctx.err, "out of memory") == 0);
        img_doc_free(&ctx, d);
    }
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_sizes(&ctx);
    test_palette();
    test_plot_and_ops(&ctx);
    test_png_roundtrip(&ctx);
    test_oom();
    return check_done("rt_canvas");
}
