/* term_sixel: pictures as DEC sixel graphics (see term_enc.h). The picture
 * is composited onto the background, quantized to at most 256 colours,
 * and sent in bands of six pixel rows: for each colour used in a band, one
 * line of sixel characters (63 + the six bits, top row = bit 0) whose
 * pixels are that colour, runs compressed as !count. */
#include "term_enc.h"

#include "quantize.h"

#include <string.h>

/* im composited onto bg: a new opaque image. */
static RsImage *flatten(RsCtx *ctx, const RsImage *im, const uint8_t bg[3])
{
    RsImage *out = rs_image_new(ctx, im->w, im->h, NULL);
    for (int y = 0; out && y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        uint8_t *q = rs_px(out, 0, y);
        for (int x = 0; x < im->w; x++, p += 4, q += 4) {
            for (int c = 0; c < 3; c++)
                q[c] = (uint8_t)((p[c] * p[3] + bg[c] * (255 - p[3]) + 127) / 255);
            q[3] = 255;
        }
    }
    return out;
}

/* Emit n copies of sixel ch (run-length coded from four up). */
static int put_run(RsCtx *ctx, TermBuf *b, char ch, int n)
{
    if (n >= 4)
        return term_buf_fmt(ctx, b, "!%d%c", n, ch);
    char s[3] = {ch, ch, ch};
    return term_buf_add(ctx, b, s, (size_t)n);
}

/* One colour's line of a band: bits[x] are its six pixels at column x. */
static int colour_line(RsCtx *ctx, TermBuf *b, int colour, const uint8_t *bits, int w)
{
    int end = w;
    while (end > 0 && bits[end - 1] == 0)
        end--; /* trailing empty sixels need not be sent */
    if (term_buf_fmt(ctx, b, "#%d", colour) != RS_OK)
        return RS_ERR;
    for (int x = 0; x < end;) {
        int run = 1;
        while (x + run < end && bits[x + run] == bits[x])
            run++;
        if (put_run(ctx, b, (char)(63 + bits[x]), run) != RS_OK)
            return RS_ERR;
        x += run;
    }
    return term_buf_str(ctx, b, "$");
}

/* The band of rows y0 .. y0 + 5: bits is 256 lines of w bytes, zeroed. */
static int band(RsCtx *ctx, TermBuf *b, const RsIndexed *ix, int y0, uint8_t *bits)
{
    bool used[256] = {false};
    int w = ix->w;
    for (int r = 0; r < 6 && y0 + r < ix->h; r++) {
        const uint8_t *row = ix->px + (size_t)(y0 + r) * (size_t)w;
        for (int x = 0; x < w; x++) {
            bits[(size_t)row[x] * (size_t)w + (size_t)x] |= (uint8_t)(1 << r);
            used[row[x]] = true;
        }
    }
    for (int c = 0; c < ix->ncolors; c++) {
        if (!used[c])
            continue;
        uint8_t *line = bits + (size_t)c * (size_t)w;
        int rc = colour_line(ctx, b, c, line, w);
        memset(line, 0, (size_t)w);
        if (rc != RS_OK)
            return RS_ERR;
    }
    return term_buf_str(ctx, b, "-");
}

static int header(RsCtx *ctx, TermBuf *b, const RsIndexed *ix)
{
    if (term_buf_fmt(ctx, b, "\033P0;1;0q\"1;1;%d;%d", ix->w, ix->h) != RS_OK)
        return RS_ERR;
    for (int c = 0; c < ix->ncolors; c++) {
        const uint8_t *p = ix->pal[c];
        if (term_buf_fmt(ctx, b, "#%d;2;%d;%d;%d", c, (p[0] * 100 + 127) / 255,
                         (p[1] * 100 + 127) / 255, (p[2] * 100 + 127) / 255) != RS_OK)
            return RS_ERR;
    }
    return RS_OK;
}

int term_sixel(RsCtx *ctx, TermBuf *b, const RsImage *im, const uint8_t bg[3])
{
    RsImage *flat = flatten(ctx, im, bg);
    RsIndexed *ix = flat ? qz_quantize(ctx, flat, 256, QZ_DITHER_FS) : NULL;
    rs_image_free(ctx, flat);
    uint8_t *bits = ix ? rs_calloc(ctx, 256, (size_t)ix->w) : NULL;
    int rc = bits ? header(ctx, b, ix) : RS_ERR;
    for (int y = 0; rc == RS_OK && y < ix->h; y += 6)
        rc = band(ctx, b, ix, y, bits);
    if (rc == RS_OK)
        rc = term_buf_str(ctx, b, "\033\\");
    rs_free(ctx, bits);
    rs_indexed_free(ctx, ix);
    return rc;
}
