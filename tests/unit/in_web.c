/* Unit tests of the web domain (interp/builtins/io/bi_io*.c) for what scripts cannot
 * see: the PNG files save() writes decode to exactly the composite (plain
 * and optimize: true), colors: and max_kb: keep their promises, layer: is
 * the layer rendered alone, the document geometry builtins move every layer,
 * index plane and mask together, and an allocation failure anywhere in them
 * is a clean error (ASan checks that nothing leaks). */
#include "builtins/io/bi_io_priv.h"
#include "builtins.h"
#include "check.h"
#include "interp.h"
#include "codec/load.h"
#include "codec/quantize.h"
#include "image/resample.h"

#include <gif_lib.h>
#include <jpeglib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int run(Interp *I, const char *src)
{
    int rc = interp_run(I, "web.gfx", src, strlen(src), false);
    if (rc != 0)
        fprintf(stderr, "script failed: %s\n", I->err.msg);
    return rc;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Does the PNG at path decode to exactly want? */
static bool decodes_to(const char *path, const RsImage *want)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *got = img_load_file(&ctx, path, NULL);
    bool same = got && rs_image_equal(got, want);
    if (!same)
        fprintf(stderr, "%s: %s\n", path, got ? "pixels differ" : ctx.err);
    rs_image_free(&ctx, got);
    return same;
}

static int distinct_colors(const RsImage *im)
{
    int n = 0;
    static uint32_t seen[4096];
    int k = 0;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            const uint8_t *p = rs_px(im, x, y);
            uint32_t v = (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
            int i = 0;
            while (i < k && seen[i] != v)
                i++;
            if (i == k && k < 4096)
                seen[k++] = v, n++;
        }
    return n;
}

/* Plain and optimized saves are lossless, for a drawing of a few BGI
 * colours (a palette file), a photo-like picture (RGB) and transparency. */
static void test_lossless(void)
{
    Interp *I = interp_new(NULL);
    const char *src =
        "canvas(50, 40)\n"
        "for x in 0..50 { for y in 0..40 { putpixel(x, y, rgb(x * 5, y * 6, random(256))) } }\n"
        "save(\"in_web_rgb.png\"); save(\"in_web_rgb_opt.png\", optimize: true)\n";
    CHECK_INT(run(I, src), 0);
    RsImage *comp = img_doc_composite(&I->rs, I->doc);
    CHECK(comp && decodes_to("in_web_rgb.png", comp) && decodes_to("in_web_rgb_opt.png", comp));
    CHECK(file_size("in_web_rgb_opt.png") <= file_size("in_web_rgb.png"));
    rs_image_free(&I->rs, comp);
    const char *draw = "canvas(50, 40)\nsetcolor(YELLOW); circle(25, 20, 15)\n"
                       "setfillstyle(SOLID_FILL, RED); bar(1, 1, 8, 8)\n"
                       "save(\"in_web_pal.png\"); save(\"in_web_pal_opt.png\", optimize: true)\n"
                       "save_image(extent(getimage(0, 0, 49, 39), 60, 40), \"in_web_alpha.png\")\n";
    CHECK_INT(run(I, draw), 0);
    comp = img_doc_composite(&I->rs, I->doc);
    CHECK(comp && decodes_to("in_web_pal.png", comp) && decodes_to("in_web_pal_opt.png", comp));
    RsImage *ext = comp ? img_canvas_size(&I->rs, comp, 60, 40, IMG_ANCHOR_CENTER, NULL) : NULL;
    CHECK(ext && decodes_to("in_web_alpha.png", ext));
    rs_image_free(&I->rs, ext);
    rs_image_free(&I->rs, comp);
    interp_free(I);
}

/* colors: N has at most N colours (those quantize() picks); max_kb: fits
 * and is better than fewer colours. */
static void test_lossy(void)
{
    Interp *I = interp_new(NULL);
    const char *src =
        "canvas(64, 48)\n"
        "for x in 0..64 { for y in 0..48 { putpixel(x, y, rgb(x * 4, y * 5, 128 + random(20))) } }\n"
        "save(\"in_web_q8.png\", colors: 8)\nsave(\"in_web_kb.png\", max_kb: 2)\n";
    CHECK_INT(run(I, src), 0);
    RsImage *comp = img_doc_composite(&I->rs, I->doc);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *q = img_load_file(&ctx, "in_web_q8.png", NULL);
    CHECK(q && distinct_colors(q) <= 8);
    /* the file holds exactly what quantize() makes of the picture */
    RsIndexed *ix = comp ? qz_quantize(&ctx, comp, 8, QZ_DITHER_NONE) : NULL;
    RsImage *want = ix ? qz_expand(&ctx, ix) : NULL;
    CHECK(q && want && rs_image_equal(q, want));
    CHECK(q && comp && qz_psnr(comp, q) > 20);
    rs_image_free(&ctx, want);
    rs_indexed_free(&ctx, ix);
    CHECK(file_size("in_web_kb.png") > 0 && file_size("in_web_kb.png") <= 2048);
    RsImage *k = img_load_file(&ctx, "in_web_kb.png", NULL);
    CHECK(k && q && comp && qz_psnr(comp, k) > qz_psnr(comp, q)); /* more than 8 colours fit */
    rs_image_free(&ctx, k);
    rs_image_free(&ctx, q);
    rs_image_free(&I->rs, comp);
    interp_free(I);
}

/* save(layer: name) writes that layer as it composites over transparency. */
static void test_layer(void)
{
    Interp *I = interp_new(NULL);
    CHECK_INT(run(I, "canvas(20, 10)\nbackground(BLUE)\n"), 0);
    ImgLayer *top = img_doc_add_layer(&I->rs, I->doc, "top");
    CHECK(top != NULL);
    if (!top) {
        interp_free(I);
        return;
    }
    memcpy(rs_px(top->img, 3, 4), (uint8_t[4]){255, 128, 0, 255}, 4);
    top->opacity = 0.5f;
    CHECK_INT(run(I, "save(\"in_web_top.png\", layer: \"top\")\n"
                     "save(\"in_web_bg.png\", layer: \"background\")\n"),
              0);
    RsImage *want = img_doc_render_layer(&I->rs, I->doc, 1);
    CHECK(want && decodes_to("in_web_top.png", want));
    CHECK(want && rs_px(want, 3, 4)[3] == 128 && rs_px(want, 0, 0)[3] == 0);
    rs_image_free(&I->rs, want);
    want = img_doc_render_layer(&I->rs, I->doc, 0);
    CHECK(want && decodes_to("in_web_bg.png", want));
    rs_image_free(&I->rs, want);
    interp_free(I);
}

/* canvas_size / crop_canvas / image_size change every layer, index plane
 * and mask together, keeping them aligned. */
static void test_doc_layers(void)
{
    Interp *I = interp_new(NULL);
    CHECK_INT(run(I, "canvas(10, 8)\nputpixel(2, 3, RED)\n"), 0);
    ImgLayer *top = img_doc_add_layer(&I->rs, I->doc, "top");
    CHECK(top && img_layer_add_mask(&I->rs, I->doc, top, 255) == RS_OK);
    if (!top || !top->mask) {
        interp_free(I);
        return;
    }
    memcpy(rs_px(top->img, 5, 5), (uint8_t[4]){0, 255, 0, 255}, 4);
    memset(rs_px(top->mask, 5, 5), 0, 3); /* the mask hides that pixel */
    CHECK_INT(run(I, "canvas_size(14, 10, anchor: \"bottom-right\")\n"), 0);
    ImgDoc *d = I->doc;
    CHECK(d->w == 14 && d->h == 10 && I->doc_w == 14 && I->doc_h == 10);
    for (int i = 0; i < d->nlayers; i++)
        CHECK(d->layers[i]->img->w == 14 && d->layers[i]->img->h == 10);
    CHECK(top->mask->w == 14 && top->mask->h == 10);
    /* everything moved by (4, 2); the new area of the mask shows (255) */
    CHECK(d->layers[0]->index[5 * 14 + 6] == 4);        /* RED's palette index */
    CHECK(rs_px(top->img, 9, 7)[1] == 255);              /* the green pixel */
    CHECK(rs_px(top->mask, 9, 7)[0] == 0 && rs_px(top->mask, 0, 0)[0] == 255);
    CHECK(rs_px(top->img, 0, 0)[3] == 0);                /* new area: transparent */
    CHECK(d->layers[0]->index[0] == 0 && rs_px(d->layers[0]->img, 0, 0)[3] == 255);
    CHECK_INT(run(I, "crop_canvas(6, 5, 4, 3)\n"), 0);
    CHECK(d->w == 4 && d->h == 3 && top->mask->w == 4 && top->mask->h == 3);
    CHECK(d->layers[0]->index[0] == 4);                  /* RED at (6, 5) -> (0, 0) */
    CHECK(rs_px(top->img, 3, 2)[1] == 255 && rs_px(top->mask, 3, 2)[0] == 0);
    CHECK_INT(run(I, "image_size(8, 6, filter: \"nearest\")\n"), 0);
    CHECK(d->w == 8 && d->h == 6 && top->img->w == 8 && top->mask->h == 6);
    CHECK(d->layers[0]->index[0] == RS_NOINDEX);         /* resampled: no palette pixels */
    CHECK(rs_px(top->img, 7, 5)[1] == 255 && rs_px(top->mask, 7, 5)[0] == 0);
    interp_free(I);
}

/* A w x h one-colour GIF written with giflib. */
static bool write_gif(const char *path, int w, int h)
{
    int err;
    GifFileType *g = EGifOpenFileName(path, false, &err);
    if (!g)
        return false;
    GifColorType cols[2] = {{0, 0, 0}, {255, 255, 255}};
    ColorMapObject *map = GifMakeMapObject(2, cols);
    bool ok = map && EGifPutScreenDesc(g, w, h, 1, 0, map) == GIF_OK &&
              EGifPutImageDesc(g, 0, 0, w, h, false, NULL) == GIF_OK;
    GifPixelType row[64] = {0};
    for (int y = 0; y < h && ok; y++)
        ok = EGifPutLine(g, row, w) == GIF_OK;
    GifFreeMapObject(map);
    return EGifCloseFile(g, &err) == GIF_OK && ok;
}

/* A w x h gray JPEG written with libjpeg. */
static bool write_jpeg(const char *path, int w, int h)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return false;
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr err;
    c.err = jpeg_std_error(&err);
    jpeg_create_compress(&c);
    jpeg_stdio_dest(&c, f);
    c.image_width = (JDIMENSION)w;
    c.image_height = (JDIMENSION)h;
    c.input_components = 1;
    c.in_color_space = JCS_GRAYSCALE;
    jpeg_set_defaults(&c);
    jpeg_start_compress(&c, TRUE);
    JSAMPLE row[64] = {0};
    JSAMPROW rows[1] = {row};
    while (c.next_scanline < c.image_height)
        jpeg_write_scanlines(&c, rows, 1);
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    fclose(f);
    return true;
}

/* identify() reads the sizes of GIF and JPEG files too, and refuses others. */
static void test_identify(void)
{
    Interp *I = interp_new(NULL);
    CHECK(write_gif("in_web.gif", 3, 2));
    IoInfo in;
    CHECK(io_identify(I, "in_web.gif", &in) == RS_OK);
    CHECK(in.format == IMG_FORMAT_GIF && in.w == 3 && in.h == 2 && in.bytes == file_size("in_web.gif"));
    CHECK(write_jpeg("in_web.jpg", 40, 17));
    CHECK(io_identify(I, "in_web.jpg", &in) == RS_OK);
    CHECK(in.format == IMG_FORMAT_JPEG && in.w == 40 && in.h == 17 && in.color_type == -1);
    FILE *f = fopen("in_web.txt", "wb");
    if (f) {
        fputs("hello", f);
        fclose(f);
    }
    CHECK(io_identify(I, "in_web.txt", &in) == RS_ERR);
    CHECK(strstr(I->rs.err, "not a PNG, GIF or JPEG file") != NULL);
    CHECK(io_identify(I, "in_web_missing.png", &in) == RS_ERR);
    CHECK(strstr(I->rs.err, "No such file") != NULL);
    /* a PNG cut after its signature */
    f = fopen("in_web_cut.png", "wb");
    if (f) {
        fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
        fclose(f);
    }
    CHECK(io_identify(I, "in_web_cut.png", &in) == RS_ERR);
    CHECK(strstr(I->rs.err, "truncated PNG file") != NULL);
    interp_free(I);
}

/* Fail allocation N for every N until the script succeeds: each failure is
 * a clean error ("out of memory", class 70) and nothing leaks. */
static void oom_loop(const char *src, int min_ok)
{
    int ok_at = 0, failures = 0;
    for (uint64_t n = 1; n < 5000 && !ok_at; n++) {
        Interp *I = interp_new(NULL);
        FILE *devnull = fopen("/dev/null", "w");
        I->out = devnull;
        I->fail_at = I->alloc_count + n;
        int rc = interp_run(I, "oom.gfx", src, strlen(src), false);
        if (rc == 0) {
            ok_at = (int)n;
        } else {
            failures++;
            CHECK_INT(rc, 70);
            if (!strstr(I->err.msg, "out of memory"))
                fprintf(stderr, "allocation %d: %s\n", (int)n, I->err.msg);
            CHECK(strstr(I->err.msg, "out of memory") != NULL);
        }
        fclose(devnull);
        interp_free(I);
    }
    CHECK(ok_at > min_ok);
    CHECK_INT(failures, ok_at - 1);
}

static void test_oom(void)
{
    oom_loop("canvas(12, 10)\nsetcolor(WHITE); circle(6, 5, 4)\nlet i = getimage(0, 0, 11, 9)\n"
             "let r = resize(i, 7, 5)\nlet q = quantize([i, r], colors: 3)\n"
             "print(fit(i, 5, 5, mode: \"cover\"), trim(i), color_count(q[1]))\n"
             "save(\"in_web_oom.png\", colors: 4)\nsave(\"in_web_oom2.png\", optimize: true)\n",
             20);
    oom_loop("canvas(12, 10)\nsetcolor(WHITE); circle(6, 5, 4)\n"
             "canvas_size(16, 12)\nimage_size(8, 6)\ncrop_canvas(1, 1, 5, 4)\ntrim_canvas()\n"
             "save_image(getimage(0, 0, 4, 3), \"in_web_oom3.png\", max_kb: 1)\n"
             "print(identify(\"in_web_oom3.png\"))\n",
             20);
}

int main(void)
{
    test_lossless();
    test_lossy();
    test_layer();
    test_identify();
    test_doc_layers();
    test_oom();
    return check_done("in_web");
}
