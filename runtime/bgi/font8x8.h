#ifndef GFX_FONT8X8_H
#define GFX_FONT8X8_H
/*
 * font8x8: the built-in 8x8 bitmap font (BGI DEFAULT_FONT) and drawing it
 * at any integer cell size, horizontally or rotated 90 degrees
 * counter-clockwise (BGI VERT_DIR: the text reads bottom to top).
 *
 * The glyphs are this project's own design in the style of a PC ROM font:
 * 2-pixel vertical stems, capitals 7 pixels tall on rows 0..6, column 7
 * blank as letter spacing, descenders on row 7 (g, j, p, q, y use rows 2..7).
 * Bytes 32..126 have glyphs; every other byte draws a box.
 *
 * A glyph pixel (gx, gy) of a cell cw x ch pixels wide covers the pixels
 * [gx*cw/8, (gx+1)*cw/8) x [gy*ch/8, (gy+1)*ch/8) of the cell (integer
 * division), so cw = ch = 8n is exactly BGI's n x n magnification.
 *
 * Nothing here allocates; the font table is constant.
 */
#include "core/canvas.h"

#include <stdbool.h>
#include <stdint.h>

#define FONT8X8_MAX_CELL 131072 /* cells larger than this are clamped */

/* The 8 rows of the glyph of byte ch, row 0 first, MSB = leftmost pixel. */
const uint8_t *font8x8_glyph(unsigned char ch);

/* Draw s with its text box's top-left pixel at (x, y), cells cw x ch.
 * Horizontal: the box is cw*len wide, ch tall. Vertical: rotated 90 degrees
 * counter-clockwise, the box is ch wide and cw*len tall, the first
 * character at its bottom; glyph pixel (u, v) of the unrotated text goes
 * to (x + v, y + cw*len - 1 - u). Clipped to the canvas clip rectangle;
 * characters outside it cost only a bounds test. */
void font8x8_draw(RsCanvas *c, const RsPaint *p, long long x, long long y, const char *s,
                  int cw, int ch, bool vertical);

/* Callback for font8x8_runs: one filled rectangle [x0, x1) x [y0, y1) of
 * the unrotated text, relative to its box's top-left. */
typedef void (*Font8x8RunFn)(void *ud, long long x0, long long y0, long long x1, long long y1);

/* Report every horizontal run of set glyph bits of s (cells cw x ch) as a
 * rectangle, for drawing text through a transform. */
void font8x8_runs(const char *s, int cw, int ch, Font8x8RunFn fn, void *ud);

#endif
