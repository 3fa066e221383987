#ifndef GFX_BGI_H
#define GFX_BGI_H
/*
 * bgi: the Borland Graphics Interface (Turbo C graphics.h) as a state
 * machine over an ImgDoc, with Borland's semantics (docs/bgi.md):
 *
 *   - coordinates are relative to the viewport, y down; the current
 *     position (CP) moves only with moveto/moverel/lineto/linerel and outtext
 *     (LEFT_TEXT + HORIZ_DIR); integer angles counter-clockwise from 3 o'clock;
 *   - colours are palette indices 0..15 (BgiColor.index), drawn pixels
 *     remember them, so setbkcolor (which reprograms palette entry 0),
 *     setpalette and setrgbpalette recolour what is already on screen; a
 *     BgiColor may instead be a direct RGBA colour (index -1);
 *   - the write mode applies to line, lineto, linerel, rectangle and
 *     drawpoly only; fills, curves, text and putpixel always copy;
 *   - every primitive is clipped to the viewport when its clip flag is set
 *     (floodfill always stays inside the viewport);
 *   - beyond BGI: a 2D affine transform m (user -> viewport coordinates,
 *     x' = m0 x + m2 y + m4, y' = m1 x + m3 y + m5). With the identity or an
 *     integer translation the output is pixel-exact BGI; otherwise shapes
 *     become float polygons and polylines (a circle a transformed ellipse, a
 *     rectangle a 4-gon, text a set of transformed pixel quads). Pen
 *     thickness is in device pixels and is not scaled. The anti-alias flag
 *     draws lines, polygons, curves and solid fills with coverage.
 *
 * BgiState is a plain value: copy it to save and restore everything (the
 * interpreter's with/push/pop). The palette is not in it: it belongs to the
 * ImgDoc, like the screen's DAC, so restoring a state never recolours.
 * Drawing goes to the document's current layer.
 *
 * Errors: functions that can fail return RS_OK, RS_ERR (ctx->err says why,
 * st->result holds the BGI code, e.g. BGI_grError) or RS_STOP; invalid
 * settings leave the state unchanged, as Borland does. Nothing is printed.
 * Ownership: bgi_getimage returns an image the caller frees with
 * bgi_image_free; BgiState borrows its outline-font hook.
 */
#include "raster2d/d2.h"
#include "image/doc.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* {====== Constants (values as in Borland's GRAPHICS.H) ======} */

enum { BGI_BLACK, BGI_BLUE, BGI_GREEN, BGI_CYAN, BGI_RED, BGI_MAGENTA, BGI_BROWN,
       BGI_LIGHTGRAY, BGI_DARKGRAY, BGI_LIGHTBLUE, BGI_LIGHTGREEN, BGI_LIGHTCYAN,
       BGI_LIGHTRED, BGI_LIGHTMAGENTA, BGI_YELLOW, BGI_WHITE };
enum { BGI_EMPTY_FILL, BGI_SOLID_FILL, BGI_LINE_FILL, BGI_LTSLASH_FILL, BGI_SLASH_FILL,
       BGI_BKSLASH_FILL, BGI_LTBKSLASH_FILL, BGI_HATCH_FILL, BGI_XHATCH_FILL,
       BGI_INTERLEAVE_FILL, BGI_WIDE_DOT_FILL, BGI_CLOSE_DOT_FILL, BGI_USER_FILL };
enum { BGI_SOLID_LINE, BGI_DOTTED_LINE, BGI_CENTER_LINE, BGI_DASHED_LINE, BGI_USERBIT_LINE };
enum { BGI_NORM_WIDTH = 1, BGI_THICK_WIDTH = 3 };
enum { BGI_COPY_PUT, BGI_XOR_PUT, BGI_OR_PUT, BGI_AND_PUT, BGI_NOT_PUT };
enum { BGI_DEFAULT_FONT, BGI_TRIPLEX_FONT, BGI_SMALL_FONT, BGI_SANS_SERIF_FONT,
       BGI_GOTHIC_FONT, BGI_SCRIPT_FONT, BGI_SIMPLEX_FONT, BGI_TRIPLEX_SCR_FONT,
       BGI_COMPLEX_FONT, BGI_EUROPEAN_FONT, BGI_BOLD_FONT };
enum { BGI_HORIZ_DIR, BGI_VERT_DIR };
enum { BGI_LEFT_TEXT = 0, BGI_CENTER_TEXT = 1, BGI_RIGHT_TEXT = 2, BGI_BOTTOM_TEXT = 0,
       BGI_TOP_TEXT = 2 };
enum { BGI_USER_CHAR_SIZE = 0, BGI_MAXCOLORS = 15 };
enum { BGI_grOk = 0, BGI_grNoInitGraph = -1, BGI_grNotDetected = -2, BGI_grFileNotFound = -3,
       BGI_grInvalidDriver = -4, BGI_grNoLoadMem = -5, BGI_grNoScanMem = -6,
       BGI_grNoFloodMem = -7, BGI_grFontNotFound = -8, BGI_grNoFontMem = -9,
       BGI_grInvalidMode = -10, BGI_grError = -11, BGI_grIOerror = -12,
       BGI_grInvalidFont = -13, BGI_grInvalidFontNum = -14, BGI_grInvalidDeviceNum = -15,
       BGI_grInvalidVersion = -18 };
enum { BGI_DETECT = 0, BGI_CGA, BGI_MCGA, BGI_EGA, BGI_EGA64, BGI_EGAMONO, BGI_IBM8514,
       BGI_HERCMONO, BGI_ATT400, BGI_VGA, BGI_PC3270, BGI_CURRENT_DRIVER = -1 };
enum { BGI_VGALO = 0, BGI_VGAMED = 1, BGI_VGAHI = 2 };

/* One named constant, for binding every BGI name in a language. */
typedef struct BgiConst {
    const char *name;  /* Borland's spelling, e.g. "SOLID_FILL" */
    int value;
} BgiConst;

/* Every BGI constant by name (colours, EGA_ colours, fills, lines, widths,
 * write ops, fonts, directions, justification, drivers, modes, errors),
 * terminated by {NULL, 0}. */
extern const BgiConst bgi_constants[];

/* {====== Types ======} */

/* A drawing colour: a palette index 0..15, or a direct colour. */
typedef struct BgiColor {
    int index;         /* 0..15, or -1 for the direct colour rgba */
    uint8_t rgba[4];   /* used when index is -1 (alpha < 255 blends) */
} BgiColor;

/* Text settings (settextstyle, settextjustify, setusercharsize). */
typedef struct BgiTextStyle {
    int font;          /* BGI_DEFAULT_FONT .. BGI_BOLD_FONT */
    int direction;     /* BGI_HORIZ_DIR or BGI_VERT_DIR */
    int charsize;      /* 1..10, or 0 = user size mx/dx, my/dy */
    int horiz, vert;   /* justification: LEFT/CENTER/RIGHT, BOTTOM/CENTER/TOP */
    int mx, dx, my, dy;/* user character size ratios (dx, dy > 0) */
} BgiTextStyle;

/* Centre, start and end of the last arc (getarccoords), viewport-relative. */
typedef struct BgiArcCoords {
    int x, y;
    int xstart, ystart;
    int xend, yend;
} BgiArcCoords;

/* The viewport in absolute screen coordinates (getviewsettings). */
typedef struct BgiViewport {
    int left, top, right, bottom;
    int clip;          /* nonzero: drawing is clipped to the viewport */
} BgiViewport;

/* palettetype: EGA colour numbers of the 16 entries, -1 = unchanged (set)
 * or set by RGB (get). */
typedef struct BgiPalette {
    int size;          /* 16 */
    int colors[16];
} BgiPalette;

/* A scalable renderer for the stroked fonts (TRIPLEX_FONT ..), supplied by
 * another module (FreeType-based). The stroked fonts are drawn as strokes
 * (stroke_font.h) where their table was built in; otherwise with this hook
 * if one is installed in BgiState, else with the 8x8 font scaled to
 * Borland's heights. */
typedef struct BgiOutlineFont {
    /* Draw s with justification point (x, y) in user coordinates; m maps
     * user to canvas pixels (viewport and transform included). aa asks for
     * anti-aliasing. Returns RS_OK or RS_ERR with ctx->err set. */
    int (*draw)(void *ud, RsCtx *ctx, RsCanvas *c, const RsPaint *p, const BgiTextStyle *ts,
                const double m[6], double x, double y, const char *s, bool aa);
    /* textwidth (along the text) and textheight of s in pixels. */
    void (*measure)(void *ud, const BgiTextStyle *ts, const char *s, int *w, int *h);
    void *ud;          /* passed back to both */
} BgiOutlineFont;

/* The whole graphics state. Fields may be read directly; change them with
 * the setters so that invalid values are refused. */
typedef struct BgiState {
    BgiColor color;            /* setcolor: outlines, lines, text */
    BgiColor bkcolor;          /* setbkcolor (palette entry 0 shows it) */
    int fill_style;            /* BGI_EMPTY_FILL .. BGI_USER_FILL */
    BgiColor fill_color;       /* colour of the pattern's 1 bits */
    uint8_t fill_user[8];      /* setfillpattern's pattern (USER_FILL) */
    int line_style;            /* BGI_SOLID_LINE .. BGI_USERBIT_LINE */
    unsigned line_user;        /* the USERBIT_LINE pattern (16 bits) */
    int thickness;             /* 1..D2_MAX_THICKNESS (BGI: 1 or 3) */
    int write_mode;            /* BGI_COPY_PUT .. BGI_NOT_PUT, for line-type calls */
    int vp_left, vp_top, vp_right, vp_bottom; /* viewport, absolute, inclusive */
    bool vp_clip;              /* clip drawing to the viewport */
    int cpx, cpy;              /* current position, viewport-relative user coords */
    BgiTextStyle text;         /* font, direction, size, justification */
    BgiArcCoords arc;          /* last arc's points */
    int aspect_x, aspect_y;    /* getaspectratio (10000/10000) */
    int result;                /* last error code, read and reset by bgi_graphresult */
    double m[6];               /* user -> viewport transform (identity by default) */
    bool aa;                   /* anti-aliased lines, curves and polygons */
    const BgiOutlineFont *outline; /* stroked-font renderer or NULL (borrowed); used
                                      when the font's strokes are not built in */
    bool outline_first;        /* use outline even where strokes are built in */
} BgiState;

/* getimage's result: pixels with their palette indices. */
typedef struct BgiImage {
    int w, h;                  /* size, >= 1 */
    RsImage *rgba;             /* owned pixels */
    uint8_t *index;            /* owned, w*h palette indices (RS_NOINDEX = none) */
} BgiImage;

/* {====== State, system and errors (bgi.c) ======} */

/* A state with Borland's defaults for a w x h screen (graphdefaults) and
 * no outline font. */
void bgi_state_init(BgiState *st, int w, int h);

/* graphdefaults: reset the state (except the aspect ratio, the last arc and
 * the outline font; the transform and anti-aliasing are reset too) and the
 * document's palette to the default, recolouring the screen. */
void bgi_graphdefaults(BgiState *st, ImgDoc *d);

/* initgraph on an existing document: graphdefaults, clear the screen,
 * graphresult = grOk. */
void bgi_initgraph(BgiState *st, ImgDoc *d);

/* graphresult: the last error code, then reset to grOk. */
int bgi_graphresult(BgiState *st);

/* grapherrormsg: a message for an error code (never NULL). */
const char *bgi_grapherrormsg(int code);

/* getmaxx/getmaxy (the largest coordinate: size - 1), getmaxcolor (15). */
int bgi_getmaxx(const ImgDoc *d);
int bgi_getmaxy(const ImgDoc *d);
int bgi_getmaxcolor(void);

/* Colour helpers. An integer colour uses its low 4 bits (c & 15: 16 is
 * BLACK, -1 is WHITE), as the 4 EGA/VGA bit planes do. */
static inline BgiColor bgi_color_index(int c)
{
    BgiColor k = {c & 15, {0, 0, 0, 255}};
    return k;
}
BgiColor bgi_color_rgba(int r, int g, int b, int a);

/* The RsPaint of a colour with a write op (palette RGB from d). */
static inline RsPaint bgi_paint(const ImgDoc *d, BgiColor col, RsOp op)
{
    if (col.index >= 0)
        return rs_paint_index(&d->pal, col.index, op);
    return rs_paint_rgba(col.rgba, op);
}

/* A canvas on d's current layer, clipped to the viewport if clip is on. */
void bgi_canvas(const BgiState *st, ImgDoc *d, RsCanvas *c);

/* Map a user point to canvas pixels (transform, then viewport origin).
 * Inline: putpixel and getpixel map one point per call. */
static inline void bgi_to_device(const BgiState *st, double x, double y, double *dx,
                                 double *dy)
{
    const double *m = st->m;
    *dx = m[0] * x + m[2] * y + m[4] + st->vp_left;
    *dy = m[1] * x + m[3] * y + m[5] + st->vp_top;
}

/* {====== Settings (bgi.c) ======} */

void bgi_setcolor(BgiState *st, BgiColor c);
BgiColor bgi_getcolor(const BgiState *st);
/* setbkcolor: palette entry 0 := the default RGB of colour c (or c's RGB),
 * recolouring every background pixel. */
void bgi_setbkcolor(BgiState *st, ImgDoc *d, BgiColor c);
BgiColor bgi_getbkcolor(const BgiState *st);
/* setfillstyle: pattern 0..11 (USER_FILL is accepted too and selects the
 * user pattern). RS_ERR + grError otherwise. */
int bgi_setfillstyle(RsCtx *ctx, BgiState *st, int pattern, BgiColor c);
void bgi_setfillpattern(BgiState *st, const uint8_t pat[8], BgiColor c);
void bgi_getfillsettings(const BgiState *st, int *pattern, BgiColor *c);
void bgi_getfillpattern(const BgiState *st, uint8_t pat[8]);
/* The 8x8 tile of a fill style 0..12 (USER_FILL: the state's). */
void bgi_fill_tile(const BgiState *st, int style, uint8_t pat[8]);
/* setlinestyle: style 0..4, thickness 1..D2_MAX_THICKNESS (BGI uses 1 and
 * 3); upattern matters only for USERBIT_LINE. */
int bgi_setlinestyle(RsCtx *ctx, BgiState *st, int style, unsigned upattern, int thickness);
/* setlinestyle as Turbo C checks it: thickness NORM_WIDTH or THICK_WIDTH
 * only, anything else is grError and no change. */
int bgi_setlinestyle_borland(RsCtx *ctx, BgiState *st, int style, unsigned upattern,
                             int thickness);
void bgi_getlinesettings(const BgiState *st, int *style, unsigned *upattern, int *thickness);
/* The 16-bit pattern lines are drawn with (bit 15 first). */
unsigned bgi_line_pattern(const BgiState *st);
/* setwritemode: COPY_PUT .. NOT_PUT (Borland documents COPY and XOR). */
int bgi_setwritemode(RsCtx *ctx, BgiState *st, int mode);
/* setviewport: absolute corners on the screen, l <= r, t <= b; CP := (0,0). */
int bgi_setviewport(RsCtx *ctx, BgiState *st, const ImgDoc *d, int l, int t, int r, int b,
                    int clip);
void bgi_getviewsettings(const BgiState *st, BgiViewport *vp);
void bgi_moveto(BgiState *st, int x, int y);
void bgi_moverel(BgiState *st, int dx, int dy);
int bgi_getx(const BgiState *st);
int bgi_gety(const BgiState *st);
void bgi_getarccoords(const BgiState *st, BgiArcCoords *a);
void bgi_getaspectratio(const BgiState *st, int *xasp, int *yasp);
int bgi_setaspectratio(RsCtx *ctx, BgiState *st, int xasp, int yasp);

/* {====== Palette (bgi.c): changes show at once on every layer ======} */

/* setpalette: entry 0..15 := EGA colour 0..63. */
int bgi_setpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, int colornum, int color);
/* setallpalette: every entry whose value is not -1 (all validated first). */
int bgi_setallpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, const BgiPalette *p);
/* setrgbpalette: colornum 0..15 is a palette entry; 16..63 is the VGA DAC
 * register of that EGA colour (every entry showing it changes), so
 * Borland's setrgbpalette(pal.colors[i], ...) idiom works. r, g, b are on
 * the DAC's 0..63 scale (their low 6 bits; 63 is full intensity). */
int bgi_setrgbpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, int colornum, int r, int g, int b);
void bgi_getpalette(const ImgDoc *d, BgiPalette *p);
void bgi_getdefaultpalette(BgiPalette *p);
int bgi_getpalettesize(void);

/* {====== Drawing (bgi_draw.c) ======} */

/* cleardevice: the whole current layer := background (index 0), CP := 0,0. */
void bgi_cleardevice(BgiState *st, ImgDoc *d);
/* clearviewport: the viewport := background, CP := 0,0. */
void bgi_clearviewport(BgiState *st, ImgDoc *d);
/* putpixel (always COPY, clipped when clip is on) and getpixel (the palette
 * index, or the RGBA as a direct colour for pixels without one; index 0
 * outside the screen). */
int bgi_putpixel(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor c);
BgiColor bgi_getpixel(const BgiState *st, ImgDoc *d, int x, int y);
/* Lines with the current colour, style, thickness and write mode. */
int bgi_line(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1);
int bgi_lineto(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y);
int bgi_linerel(RsCtx *ctx, BgiState *st, ImgDoc *d, int dx, int dy);
/* rectangle: four edges, corners drawn once (XOR keeps them). */
int bgi_rectangle(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b);
/* drawpoly: n points pts[2n], n-1 segments (not closed); n >= 1. */
int bgi_drawpoly(RsCtx *ctx, BgiState *st, ImgDoc *d, int n, const int *pts);
/* Curves: colour and thickness, never the line style or write mode. The
 * circle's y radius is r * xasp / yasp. st/end follow d2's wrap rule. */
int bgi_circle(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int r);
int bgi_arc(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int r);
int bgi_ellipse(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int rx,
                int ry);
/* Filled shapes: fill pattern and colour, outline in the current colour. */
int bgi_bar(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b);
/* bar3d: bar, its rectangle, and the depth edges at 45 degrees (x + depth,
 * y - depth); the top face only when top is nonzero. */
int bgi_bar3d(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b, int depth,
              int top);
int bgi_fillellipse(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int rx, int ry);
int bgi_pieslice(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int r);
int bgi_sector(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int st_a, int end_a, int rx,
               int ry);
/* fillpoly: closes the polygon (n >= 3), fills it even-odd, outlines it. */
int bgi_fillpoly(RsCtx *ctx, BgiState *st, ImgDoc *d, int n, const int *pts);
/* floodfill: 4-connected boundary fill up to `border`, inside the viewport;
 * a seed on the border does nothing. */
int bgi_floodfill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor border);

/* The course's algorithms by name, in the current colour, at viewport-
 * relative device pixels (the transform is not applied: their point is the
 * exact pixel pattern). */
int bgi_line_dda(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1);
int bgi_line_bresenham(RsCtx *ctx, BgiState *st, ImgDoc *d, int x0, int y0, int x1, int y1);
int bgi_circle_midpoint(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int r);
int bgi_ellipse_midpoint(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int rx, int ry);
/* Scan-line fill of float vertices (transformed) with a rule, in the fill
 * style, without outline. */
int bgi_scanfill(RsCtx *ctx, BgiState *st, ImgDoc *d, const double *xy, int n, D2Rule rule);
int bgi_boundary_fill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, BgiColor border,
                      int conn);
int bgi_flood_fill(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, int conn);

/* {====== Text (bgi_text.c) ======} */

int bgi_settextstyle(RsCtx *ctx, BgiState *st, int font, int direction, int charsize);
int bgi_settextjustify(RsCtx *ctx, BgiState *st, int horiz, int vert);
int bgi_setusercharsize(RsCtx *ctx, BgiState *st, int mx, int dx, int my, int dy);
void bgi_gettextsettings(const BgiState *st, BgiTextStyle *ts);
/* textwidth/textheight: 8 * charsize * strlen and 8 * charsize for the
 * default font; see docs/bgi.md for the stroked fonts. */
int bgi_textwidth(const BgiState *st, const char *s);
int bgi_textheight(const BgiState *st, const char *s);
/* outtextxy: draw at (x, y) by the justification; CP unchanged. */
int bgi_outtextxy(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, const char *s);
/* outtext: draw at the CP; moves it by textwidth with LEFT_TEXT + HORIZ_DIR. */
int bgi_outtext(RsCtx *ctx, BgiState *st, ImgDoc *d, const char *s);

/* {====== Images (bgi_image.c) ======} */

/* getimage: copy the rectangle (viewport-relative, corners in any order; the
 * transform is not applied). Pixels off the screen read as background. */
BgiImage *bgi_getimage(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b);
void bgi_image_free(RsCtx *ctx, BgiImage *im);
/* putimage at (x, y) with COPY/XOR/OR/AND/NOT: on palette indices where
 * both pixels have one, else on RGB; clipped to the viewport when clip is
 * on, always to the screen. */
int bgi_putimage(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, const BgiImage *im, int op);
/* imagesize: bytes of graphics.h's getimage buffer for the rectangle,
 * 4 + 5 * w * h (a 4-byte header, w*h indices, w*h RGBA), or 0 when w or h
 * exceeds the image limits. */
size_t bgi_imagesize(int l, int t, int r, int b);

#endif
