/* term_blocks: pictures as 24-bit colour half-block characters (see
 * term_enc.h). Two pixel rows make one line of cells; an SGR colour is sent
 * only when it differs from the cell before, so flat areas cost 3 bytes a
 * cell. */
#include "term_enc.h"

#include <string.h>

/* The opaque colour of pixel p over bg. */
static void over(const uint8_t *p, const uint8_t bg[3], uint8_t out[3])
{
    for (int c = 0; c < 3; c++)
        out[c] = (uint8_t)((p[c] * p[3] + bg[c] * (255 - p[3]) + 127) / 255);
}

typedef struct Pen {
    int fg[3], bg[3];   /* the SGR colours in force, -1 = the terminal's default */
} Pen;

static int set_colour(RsCtx *ctx, TermBuf *b, int sgr, int cur[3], const uint8_t want[3])
{
    if (cur[0] == want[0] && cur[1] == want[1] && cur[2] == want[2])
        return RS_OK;
    for (int c = 0; c < 3; c++)
        cur[c] = want[c];
    return term_buf_fmt(ctx, b, "\033[%d;2;%d;%d;%dm", sgr, want[0], want[1], want[2]);
}

/* One line of cells from pixel rows y and y + 1 (y + 1 may be past the end). */
static int cell_row(RsCtx *ctx, TermBuf *b, const RsImage *im, int y, const uint8_t bg[3])
{
    static const char upper_half[] = "\xe2\x96\x80"; /* U+2580 in UTF-8 */
    Pen pen = {{-1, -1, -1}, {-1, -1, -1}};
    bool half = y + 1 >= im->h;
    if (half && term_buf_str(ctx, b, "\033[49m") != RS_OK)
        return RS_ERR;
    for (int x = 0; x < im->w; x++) {
        uint8_t top[3], bottom[3];
        over(rs_px(im, x, y), bg, top);
        if (set_colour(ctx, b, 38, pen.fg, top) != RS_OK)
            return RS_ERR;
        if (!half) {
            over(rs_px(im, x, y + 1), bg, bottom);
            if (set_colour(ctx, b, 48, pen.bg, bottom) != RS_OK)
                return RS_ERR;
        }
        if (term_buf_add(ctx, b, upper_half, 3) != RS_OK)
            return RS_ERR;
    }
    return term_buf_str(ctx, b, "\033[0m");
}

int term_blocks(RsCtx *ctx, TermBuf *b, const RsImage *im, const uint8_t bg[3], int erase_eol)
{
    for (int y = 0; y < im->h; y += 2) {
        if (cell_row(ctx, b, im, y, bg) != RS_OK)
            return RS_ERR;
        if (term_buf_str(ctx, b, erase_eol ? "\033[K\n" : "\n") != RS_OK)
            return RS_ERR;
    }
    return RS_OK;
}
