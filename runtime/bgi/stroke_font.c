/* stroke_font: Borland's stroked fonts as Hershey strokes (the table comes
 * from tools/hershey2c at build time; see stroke_font.h). */
#include "stroke_font.h"

#include <math.h>
#include <stddef.h>

/* The generated table: font 1..10 at row font - 1, glyph ASCII 32 + g; a
 * NULL entry means the font's file was not there at build time. */
extern const char *const bgi_stroke_glyphs[10][95];

/* Hershey glyph geometry: capital tops at y = -12, descenders reach +16. */
enum { CAP_Y = -12, BOX_UNITS = 28 };

/* Borland's charsize factors num/den for charsize 1..10. */
static const int size_num[10] = {3, 2, 3, 1, 4, 5, 2, 5, 3, 4};
static const int size_den[10] = {5, 3, 4, 1, 3, 3, 1, 2, 1, 1};

/* textheight at charsize 4: Borland's TRIPLEX is 31, SMALL 9. */
static int native_height(int font)
{
    return font == BGI_SMALL_FONT ? 9 : 31;
}

bool bgi_stroke_available(int font)
{
    return font >= 1 && font <= 10 && bgi_stroke_glyphs[font - 1][0] != NULL;
}

/* The size ratio across (x) and down (y) as num/den pairs. */
static void ratios(const BgiTextStyle *ts, long long *xn, long long *xd, long long *yn,
                   long long *yd)
{
    if (ts->charsize >= 1 && ts->charsize <= 10) {
        *xn = *yn = size_num[ts->charsize - 1];
        *xd = *yd = size_den[ts->charsize - 1];
    } else {
        *xn = ts->mx, *xd = ts->dx > 0 ? ts->dx : 1;
        *yn = ts->my, *yd = ts->dy > 0 ? ts->dy : 1;
    }
}

int bgi_stroke_height(const BgiTextStyle *ts)
{
    long long xn, xd, yn, yd;
    ratios(ts, &xn, &xd, &yn, &yd);
    long long h = native_height(ts->font) * yn / yd;
    return h > 2147483647 ? 2147483647 : (int)h;
}

static const char *glyph(int font, unsigned char ch)
{
    return bgi_stroke_glyphs[font - 1][ch >= 32 && ch <= 126 ? ch - 32 : 0];
}

/* The advance of one glyph in pixels (its width scaled, truncated). */
static long long advance(const BgiTextStyle *ts, const char *g, long long xn, long long xd)
{
    long long units = (g[1] - 'R') - (g[0] - 'R');
    return units * native_height(ts->font) * xn / (BOX_UNITS * xd);
}

long long bgi_stroke_width(const BgiTextStyle *ts, const char *s)
{
    long long xn, xd, yn, yd, w = 0;
    ratios(ts, &xn, &xd, &yn, &yd);
    for (; *s; s++)
        w += advance(ts, glyph(ts->font, (unsigned char)*s), xn, xd);
    return w;
}

/* The segments of one glyph with its left edge at u = pen; copies > 1
 * repeats each one pixel further along (BOLD). */
static void glyph_strokes(const char *g, double pen, double sx, double sy, int copies,
                          BgiStrokeFn fn, void *ud)
{
    int left = g[0] - 'R';
    double pu = 0, pv = 0;
    int down = 0;
    for (const char *p = g + 2; p[0] && p[1]; p += 2) {
        if (p[0] == ' ' && p[1] == 'R') {
            down = 0;
            continue;
        }
        double u = pen + (p[0] - 'R' - left) * sx, v = (p[1] - 'R' - CAP_Y) * sy;
        for (int k = 0; down && k < copies; k++)
            fn(ud, pu + k, pv, u + k, v);
        pu = u, pv = v, down = 1;
    }
}

void bgi_stroke_text(const BgiTextStyle *ts, const char *s, BgiStrokeFn fn, void *ud)
{
    long long xn, xd, yn, yd;
    ratios(ts, &xn, &xd, &yn, &yd);
    double unit = (double)native_height(ts->font) / BOX_UNITS;
    double sx = unit * (double)xn / (double)xd, sy = unit * (double)yn / (double)yd;
    int copies = ts->font == BGI_BOLD_FONT ? (int)fmax(1.0, floor(sx + 0.5)) + 1 : 1;
    long long pen = 0;
    for (; *s; s++) {
        const char *g = glyph(ts->font, (unsigned char)*s);
        glyph_strokes(g, (double)pen, sx, sy, copies, fn, ud);
        pen += advance(ts, g, xn, xd);
    }
}
