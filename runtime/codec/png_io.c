/* png_io: deterministic, atomic PNG writing through libpng. */
#include "png_io.h"

#include <errno.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* {====== Colour type choice ======} */

PngColor png_auto_color(const RsImage *im)
{
    bool gray = true, opaque = true;
    for (int y = 0; y < im->h && (gray || opaque); y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++, p += 4) {
            if (p[3] != 255)
                opaque = false;
            if (p[0] != p[1] || p[1] != p[2])
                gray = false;
        }
    }
    if (gray)
        return opaque ? PNG_GRAY : PNG_GRAY_ALPHA;
    return opaque ? PNG_RGB : PNG_RGBA;
}

/* {====== Writing ======} */

typedef struct PngErr {
    RsCtx *ctx;
    const char *path;
} PngErr;

static void on_error(png_structp png, png_const_charp msg)
{
    PngErr *e = png_get_error_ptr(png);
    rs_fail(e->ctx, "cannot write '%s': %s", e->path, msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* Pack one RGBA row into the chosen colour type. */
static void pack_row(uint8_t *out, const uint8_t *in, int w, PngColor color)
{
    for (int x = 0; x < w; x++, in += 4) {
        switch (color) {
        case PNG_GRAY: *out++ = in[0]; break;
        case PNG_GRAY_ALPHA: *out++ = in[0]; *out++ = in[3]; break;
        case PNG_RGB: memcpy(out, in, 3); out += 3; break;
        default: memcpy(out, in, 4); out += 4; break;
        }
    }
}

static int png_type(PngColor c)
{
    switch (c) {
    case PNG_GRAY: return PNG_COLOR_TYPE_GRAY;
    case PNG_GRAY_ALPHA: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case PNG_RGB: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGBA;
    }
}

/* The libpng part, isolated so setjmp only has to protect locals here. */
static int write_png(RsCtx *ctx, FILE *f, const char *path, const RsImage *im, PngColor color,
                     int level, uint8_t *row)
{
    PngErr e = {ctx, path};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e, on_error, on_warning);
    if (!png)
        return rs_fail(ctx, "cannot write '%s': out of memory", path);
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        if (!ctx->err[0])
            rs_fail(ctx, "cannot write '%s': out of memory", path);
        return RS_ERR;
    }
    png_init_io(png, f);
    png_set_compression_level(png, level);
    png_set_IHDR(png, info, (png_uint_32)im->w, (png_uint_32)im->h, 8, png_type(color),
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < im->h; y++) {
        pack_row(row, rs_px(im, 0, y), im->w, color);
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return RS_OK;
}

int png_save(RsCtx *ctx, const char *path, const RsImage *im, const PngSaveOpts *opts)
{
    PngColor color = opts ? opts->color : PNG_AUTO;
    int level = opts && opts->level >= 0 && opts->level <= 9 ? opts->level : 6;
    if (color == PNG_AUTO)
        color = png_auto_color(im);
    uint8_t *row = rs_malloc(ctx, (size_t)im->w * 4);
    if (!row)
        return RS_ERR;
    char *tmp;
    FILE *f = rs_atomic_open(ctx, path, &tmp);
    if (!f) {
        rs_free(ctx, row);
        return RS_ERR;
    }
    ctx->err[0] = 0;
    int rc = write_png(ctx, f, path, im, color, level, row);
    rs_free(ctx, row);
    int rc2 = rs_atomic_close(ctx, f, tmp, path, rc == RS_OK);
    return rc == RS_OK ? rc2 : rc;
}

int png_encode(RsCtx *ctx, const RsImage *im, const PngSaveOpts *opts, uint8_t **out, size_t *n)
{
    PngColor color = opts && opts->color != PNG_AUTO ? opts->color : png_auto_color(im);
    int level = opts && opts->level >= 0 && opts->level <= 9 ? opts->level : 6;
    char *mem = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&mem, &len);
    uint8_t *row = rs_malloc(ctx, (size_t)im->w * 4);
    if (!f || !row) {
        if (f)
            fclose(f);
        free(mem);
        rs_free(ctx, row);
        return row ? rs_fail(ctx, "cannot encode a PNG: out of memory") : RS_ERR;
    }
    ctx->err[0] = 0;
    int rc = write_png(ctx, f, "(memory)", im, color, level, row);
    rs_free(ctx, row);
    if (fclose(f) != 0 && rc == RS_OK)
        rc = rs_fail(ctx, "cannot encode a PNG: out of memory");
    *out = rc == RS_OK ? rs_malloc(ctx, len ? len : 1) : NULL;
    if (*out) {
        memcpy(*out, mem, len);
        *n = len;
    }
    free(mem);
    return *out ? RS_OK : RS_ERR;
}
