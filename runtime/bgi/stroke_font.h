#ifndef GFX_STROKE_FONT_H
#define GFX_STROKE_FONT_H
/*
 * stroke_font: Borland's stroked fonts (TRIPLEX_FONT .. BOLD_FONT) drawn as
 * strokes, from the public-domain Hershey vector fonts of the same families
 * (Debian's hershey-fonts-data, turned into a C table at build time by
 * tools/hershey2c; without the package the table is empty and
 * bgi_stroke_available says so):
 *
 *   TRIPLEX rowmant, SMALL futural, SANS_SERIF futuram, GOTHIC gothiceng,
 *   SCRIPT scripts, SIMPLEX rowmans, TRIPLEX_SCR timesib, COMPLEX timesr,
 *   EUROPEAN rowmand, BOLD timesrb (each stroke drawn twice, one pixel apart).
 *
 * Sizes are Borland's: at charsize 4 (the fonts' own size) textheight is 31
 * (SMALL_FONT 9); charsize n scales that by 3/5, 2/3, 3/4, 1, 4/3, 5/3, 2,
 * 5/2, 3, 4 (textheight truncated, as Borland's integer maths does);
 * charsize 0 by setusercharsize's mx/dx across and my/dy down. Each
 * character advances by its width scaled and truncated, so textwidth is the
 * sum of those advances.
 *
 * Coordinates are those of the unrotated text box: u along the text from
 * its start, v down from the top of the box (capital height above the
 * baseline, descender below). Nothing here allocates or keeps state.
 */
#include "bgi.h"

#include <stdbool.h>

/* Is font 1..10 drawn with strokes (its table was built in)? */
bool bgi_stroke_available(int font);

/* textheight and textwidth of s in the style's font and size. */
int bgi_stroke_height(const BgiTextStyle *ts);
long long bgi_stroke_width(const BgiTextStyle *ts, const char *s);

/* One stroke segment in text-box coordinates (pixels, unrounded). */
typedef void (*BgiStrokeFn)(void *ud, double u0, double v0, double u1, double v1);

/* Call fn for every segment of s. */
void bgi_stroke_text(const BgiTextStyle *ts, const char *s, BgiStrokeFn fn, void *ud);

#endif
