#ifndef GFX_TEXT_H
#define GFX_TEXT_H
/*
 * text: scalable text with FreeType — fonts by family name or file path,
 * UTF-8 strings drawn into an RsCanvas with size, colour, alignment,
 * rotation, letter spacing, kerning, outline and shadow; metrics for layout;
 * and the adapter that draws Borland's stroked BGI fonts (TRIPLEX, SMALL,
 * SANS_SERIF, GOTHIC, ...) with DejaVu outlines of a similar look.
 *
 * Rendering: glyph outlines are loaded unscaled and unhinted (FT_LOAD_NO_SCALE)
 * and scaled, slanted, stretched and rotated here in double precision, then
 * rasterised by FreeType's anti-aliasing rasterizer into a coverage mask
 * that is written with rs_plot_cov. No hinting is used at all, so widths
 * scale exactly with the size, rotation does not change letter shapes, and
 * output does not depend on FreeType's hinting settings. The library is
 * created without reading FREETYPE_PROPERTIES from the environment. With
 * antialias off, coverage is thresholded at 50% (1-bit, BGI look).
 *
 * Coordinates: pixels, y down. Angles are degrees counter-clockwise as seen
 * on the screen (angle 90 makes text run upwards, like BGI's VERT_DIR).
 *
 * Ownership: the caller owns a TxtFonts (txt_fonts_new / txt_fonts_free). It
 * owns the FreeType library and every font file it has loaded; a TxtFace
 * handle from txt_font stays valid until txt_fonts_free. All FreeType memory
 * goes through the RsCtx allocator of the call in progress, so every call on
 * one TxtFonts must use contexts with the same allocator hook. Not
 * thread-safe: one TxtFonts per interpreter.
 *
 * Family names (case, '_' and ' ' are the same as '-'; a trailing "-font"
 * is ignored; see docs/text.md), all from fonts-dejavu-core:
 *   sans, sans-serif, default     DejaVuSans.ttf
 *   sans-bold, bold               DejaVuSans-Bold.ttf
 *   serif                         DejaVuSerif.ttf
 *   serif-bold                    DejaVuSerif-Bold.ttf
 *   mono, monospace               DejaVuSansMono.ttf
 *   mono-bold                     DejaVuSansMono-Bold.ttf
 *   sans-italic, serif-italic, mono-italic, *-bold-italic (also "oblique"):
 *                                 the upright file slanted by 0.2 (synthetic)
 *   BGI stroked fonts: triplex -> serif, small -> sans, sans-serif -> sans,
 *   gothic -> serif-bold, script -> serif slanted 0.3, simplex -> sans,
 *   triplex-scr -> serif slanted 0.2, complex -> serif, european -> sans-bold,
 *   bold -> sans-bold.
 * A name containing '/' or '.' is a font file path (TrueType, OpenType, or
 * anything FreeType reads; face 0 of a collection), opened through the
 * context's file policy (core/confine.h) like every file a run reads.
 */
#include "core/canvas.h"
#include "core/rs.h"

#include <stdbool.h>

typedef struct TxtFonts TxtFonts; /* opaque: FreeType library and loaded fonts */
typedef struct TxtFace TxtFace;   /* opaque: one font (file + synthetic slant) */

/* Limits on what a style may ask for. */
#define TXT_MAX_SIZE 4096.0        /* pixel size */
#define TXT_MAX_FACES 32           /* font files loaded per TxtFonts */
#define TXT_MAX_NAMES 128          /* distinct names (families, paths) per TxtFonts */
#define TXT_MAX_FILE (64L << 20)   /* bytes in one font file */

/* Horizontal alignment of each line about x. */
typedef enum TxtHAlign { TXT_LEFT = 0, TXT_CENTER = 1, TXT_RIGHT = 2 } TxtHAlign;

/* Vertical alignment of the block of lines about y: the top of the first
 * line's ascent, the middle of the block, the first line's baseline, or the
 * bottom of the last line's descent. */
typedef enum TxtVAlign {
    TXT_TOP = 0,
    TXT_MIDDLE = 1,
    TXT_BASELINE = 2,
    TXT_BOTTOM = 3
} TxtVAlign;

/* How to draw a string. Start from txt_style_init and change fields. */
typedef struct TxtStyle {
    TxtFace *face;         /* font (from txt_font), required */
    double size;           /* pixel size: the em height, 0 < size <= TXT_MAX_SIZE */
    RsPaint paint;         /* fill colour (palette paints keep their index where the
                              coverage is full) */
    TxtHAlign halign;      /* default TXT_LEFT */
    TxtVAlign valign;      /* default TXT_BASELINE */
    double angle;          /* rotation about (x, y), degrees CCW on screen; default 0 */
    double spacing;        /* extra pixels after every character but the last of a line
                              (may be negative); default 0 */
    double line_spacing;   /* baseline distance as a multiple of the font's line height
                              (0..100); default 1 */
    double xscale;         /* horizontal stretch of the glyphs and advances (0 < xscale
                              <= 16); default 1 */
    double xform[4];       /* linear map {a, b, c, d} applied about (x, y) after the
                              rotation: x' = a x + c y, y' = b x + d y (the 2x2 part of an
                              SVG matrix(a, b, c, d, e, f)); entries within +-16; default
                              identity {1, 0, 0, 1} */
    bool kerning;          /* apply the font's kerning pairs; default true */
    bool antialias;        /* false: 1-bit coverage (threshold 50%); default true */
    double outline;        /* outline width in pixels outside the glyph edge (a round-
                              joined stroke of radius `outline` centred on the edge,
                              drawn under the fill); 0 = none; at most 256 */
    RsPaint outline_paint; /* outline colour */
    bool shadow;           /* draw a shadow under the text; default false */
    double shadow_dx, shadow_dy; /* shadow offset in pixels (|.| <= 16384), default 2, 2 */
    double shadow_blur;    /* shadow blur (Gaussian sigma in pixels, 0..256; 0 = hard) */
    RsPaint shadow_paint;  /* shadow colour, default opaque black */
} TxtStyle;

/* What a string measures, in pixels. width/height/advance are in the
 * string's own frame (before rotation and xform, after xscale); the ink box
 * is on screen, relative to the anchor (x, y), after alignment, rotation and
 * xform. */
typedef struct TxtMetrics {
    double width;       /* advance width of the widest line (letter spacing included
                           between characters, not after the last); 0 for "" */
    double height;      /* ascent + descent + (lines - 1) * line_height */
    double ascent;      /* font ascent above the baseline (positive) */
    double descent;     /* font descent below the baseline (positive) */
    double line_height; /* baseline-to-baseline distance */
    double advance;     /* pen advance of the last line: where a following string
                           would start (its width plus one letter spacing if it has
                           characters) */
    int lines;          /* number of lines (1 + number of '\n') */
    bool ink;           /* false if nothing visible (empty or only spaces) */
    double x0, y0, x1, y1; /* ink bounding box (glyph outlines, plus the outline width
                              when outline > 0; no shadow); all 0 when !ink */
} TxtMetrics;

/* {====== Fonts ======} */

/* New font cache. font_dir is where family names are looked up (copied);
 * NULL means GFX_DEFAULT_FONT_DIR (/usr/share/fonts/truetype/dejavu). No font
 * is opened yet. NULL on failure. */
TxtFonts *txt_fonts_new(RsCtx *ctx, const char *font_dir);

/* Free the cache, every face in it and the FreeType library; NULL allowed. */
void txt_fonts_free(RsCtx *ctx, TxtFonts *fonts);

/* The face for a family name or a file path, loaded on first use and cached.
 * NULL on failure with a reason: "unknown font family 'x' (...)",
 * "cannot open font file 'f.ttf': No such file or directory",
 * "'f.txt' is not a font file FreeType can read", "too many fonts ...". */
TxtFace *txt_font(RsCtx *ctx, TxtFonts *fonts, const char *name);

/* Face of BGI stroked font number 1..10 (TRIPLEX_FONT .. BOLD_FONT) by the
 * mapping above; NULL with a reason for other numbers (0 is the bitmap font,
 * which is not drawn here). */
TxtFace *txt_font_bgi(RsCtx *ctx, TxtFonts *fonts, int bgi_font);

/* Family and style names of a face as FreeType reports them ("DejaVu Sans",
 * "Book"), for messages and tests. */
const char *txt_face_family(const TxtFace *face);
const char *txt_face_style(const TxtFace *face);

/* {====== Drawing and measuring ======} */

/* Defaults: the given face, size and paint; left/baseline, angle 0, spacing 0,
 * line spacing 1, xscale 1, kerning and anti-aliasing on, no outline (black),
 * no shadow (black, offset 2, 2, no blur). */
void txt_style_init(TxtStyle *st, TxtFace *face, double size, RsPaint paint);

/* Check a style's fields (finite and within the documented ranges); RS_OK or
 * RS_ERR with a reason naming the field ("text size must be ..."). */
int txt_style_check(RsCtx *ctx, const TxtStyle *st);

/* Draw UTF-8 text s anchored at (x, y). '\n' starts a new line, '\t' advances
 * by four spaces, '\r' and other control characters draw nothing; invalid
 * UTF-8 draws U+FFFD per bad byte; characters the font lacks draw its
 * missing-glyph box. Order: shadow, then outline, then fill. Clipped to the
 * canvas clip rectangle. RS_OK, RS_ERR (bad style or coordinates, broken
 * font, out of memory) or RS_STOP (work hook). */
int txt_draw(RsCtx *ctx, RsCanvas *c, double x, double y, const char *s, const TxtStyle *st);

/* Measure s as txt_draw would draw it. RS_OK or RS_ERR/RS_STOP. */
int txt_measure(RsCtx *ctx, const char *s, const TxtStyle *st, TxtMetrics *m);

/* {====== BGI stroked fonts ======}
 * The shape of bgi's outline-text hook: draw string s at (x, y) in BGI font
 * f 1..10 at charsize 1..10 (0 = user size: height * my/dy, width * mx/dx
 * relative to charsize 4), HORIZ_DIR or VERT_DIR, with BGI justification.
 * Sizes: textheight at charsize 1..10 is 18, 20, 23, 31, 41, 51, 62, 77, 93,
 * 124 (SMALL: 5, 6, 6, 9, 12, 15, 18, 22, 27, 36), the heights SDL_bgi
 * measures for Borland's TRIPLEX and SMALL; the DejaVu pixel size is chosen
 * so that its cap height plus descent fills textheight. Justification follows
 * the TP7-compatible Graph unit: the baseline is at y (BOTTOM_TEXT), y +
 * textheight/2 (CENTER_TEXT) or y + textheight (TOP_TEXT); x is the left end,
 * middle or right end. With VERT_DIR the text runs upwards from y (BOTTOM),
 * is centred on y, or ends at y (TOP), with the baseline at x + textheight
 * (LEFT), x + textheight/2 (CENTER) or x (RIGHT). */

typedef struct TxtBgiText {
    int font;          /* 1..10: TRIPLEX_FONT .. BOLD_FONT */
    int direction;     /* 0 HORIZ_DIR (left to right), 1 VERT_DIR (bottom to top) */
    int charsize;      /* 1..10, or 0 for the user size below */
    int mx, dx, my, dy; /* setusercharsize ratios (used when charsize is 0; a zero or
                           negative pair counts as 1/1) */
    int horiz;         /* 0 LEFT_TEXT, 1 CENTER_TEXT, 2 RIGHT_TEXT */
    int vert;          /* 0 BOTTOM_TEXT, 1 CENTER_TEXT, 2 TOP_TEXT */
    bool antialias;    /* false (default, BGI look): 1-bit coverage */
} TxtBgiText;

/* Draw s with paint p (COPY mode in BGI) at integer viewport-resolved
 * canvas coordinates (x, y). RS_OK, RS_ERR (bad font number/settings, out of
 * memory) or RS_STOP. */
int txt_bgi_draw(RsCtx *ctx, TxtFonts *fonts, RsCanvas *c, int x, int y, const char *s,
                 const TxtBgiText *t, const RsPaint *p);

/* The same with (x, y) in user coordinates mapped to canvas pixels by the
 * affine m = {a, b, c, d, e, f}: x' = a x + c y + e, y' = b x + d y + f (as
 * bgi's transform; NULL = identity). The justification offsets are applied
 * in user coordinates and the glyphs are transformed by m's linear part, so
 * a scaled or sheared BGI state scales or shears its text. */
int txt_bgi_draw_m(RsCtx *ctx, TxtFonts *fonts, RsCanvas *c, const double m[6], double x,
                   double y, const char *s, const TxtBgiText *t, const RsPaint *p);

/* textwidth: the string's advance width rounded to whole pixels (along the
 * text direction), >= 0; or RS_ERR with a reason. */
int txt_bgi_width(RsCtx *ctx, TxtFonts *fonts, const char *s, const TxtBgiText *t);

/* textheight: the table height for the charsize (or 31*my/dy, 9*my/dy for
 * SMALL, rounded, at least 1), whatever s is; or RS_ERR for bad settings. */
int txt_bgi_height(RsCtx *ctx, TxtFonts *fonts, const char *s, const TxtBgiText *t);

#endif
