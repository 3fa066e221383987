#ifndef GFX_GRAPHICS_H
#define GFX_GRAPHICS_H
/*
 * graphics.h: Borland Turbo C / Borland C++ BGI graphics, compatible at the
 * source level, rendering headless into memory with gfxlab's runtime
 * (runtime/bgi/bgi.h, semantics in docs/bgi.md).
 *
 * initgraph gives a 640x480 16-colour screen (DETECT = VGA/VGAHI; the VGA,
 * EGA and CGA modes get their own sizes); initwindow(w, h) any size
 * (WinBGIm's title and position arguments are accepted and ignored).
 * Every screen the program shows is kept (NAME-1.png, ..., NAME.png, and
 * NAME.gif when it animates; docs/turboc.md): when it waits for a key,
 * clears the screen, closes the graphics or ends. Colours are palette
 * indices 0..15 (other ints use their low 4 bits), or COLOR(r, g, b) for a
 * direct colour. getch, kbhit and delay run on a virtual clock with
 * scripted keys (conio.h, dos.h).
 *
 * As Turbo C programs expect, this header also brings in stdio.h, stdlib.h
 * and math.h (with M_PI). The state is global, as in Turbo C; the library
 * is not thread-safe.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#ifdef __cplusplus
extern "C" {
#endif

enum graphics_drivers { DETECT, CGA, MCGA, EGA, EGA64, EGAMONO, IBM8514, HERCMONO, ATT400,
                        VGA, PC3270, CURRENT_DRIVER = -1 };
enum graphics_modes { CGAC0 = 0, CGAC1 = 1, CGAC2 = 2, CGAC3 = 3, CGAHI = 4,
                      MCGAC0 = 0, MCGAC1 = 1, MCGAC2 = 2, MCGAC3 = 3, MCGAMED = 4, MCGAHI = 5,
                      EGALO = 0, EGAHI = 1, EGA64LO = 0, EGA64HI = 1, EGAMONOHI = 3,
                      HERCMONOHI = 0, ATT400C0 = 0, ATT400C1 = 1, ATT400C2 = 2, ATT400C3 = 3,
                      ATT400MED = 4, ATT400HI = 5, VGALO = 0, VGAMED = 1, VGAHI = 2,
                      PC3270HI = 0, IBM8514LO = 0, IBM8514HI = 1 };
enum graphics_errors { grOk = 0, grNoInitGraph = -1, grNotDetected = -2, grFileNotFound = -3,
                       grInvalidDriver = -4, grNoLoadMem = -5, grNoScanMem = -6,
                       grNoFloodMem = -7, grFontNotFound = -8, grNoFontMem = -9,
                       grInvalidMode = -10, grError = -11, grIOerror = -12, grInvalidFont = -13,
                       grInvalidFontNum = -14, grInvalidDeviceNum = -15,
                       grInvalidVersion = -18 };
#ifndef GFX_TC_COLORS
#define GFX_TC_COLORS /* conio.h has the same enum */
enum COLORS { BLACK, BLUE, GREEN, CYAN, RED, MAGENTA, BROWN, LIGHTGRAY, DARKGRAY, LIGHTBLUE,
              LIGHTGREEN, LIGHTCYAN, LIGHTRED, LIGHTMAGENTA, YELLOW, WHITE };
#endif
enum CGA_COLORS { CGA_LIGHTGREEN = 1, CGA_LIGHTRED = 2, CGA_YELLOW = 3, CGA_LIGHTCYAN = 1,
                  CGA_LIGHTMAGENTA = 2, CGA_WHITE = 3, CGA_GREEN = 1, CGA_RED = 2,
                  CGA_BROWN = 3, CGA_CYAN = 1, CGA_MAGENTA = 2, CGA_LIGHTGRAY = 3 };
enum EGA_COLORS { EGA_BLACK = 0, EGA_BLUE = 1, EGA_GREEN = 2, EGA_CYAN = 3, EGA_RED = 4,
                  EGA_MAGENTA = 5, EGA_LIGHTGRAY = 7, EGA_BROWN = 20, EGA_DARKGRAY = 56,
                  EGA_LIGHTBLUE = 57, EGA_LIGHTGREEN = 58, EGA_LIGHTCYAN = 59,
                  EGA_LIGHTRED = 60, EGA_LIGHTMAGENTA = 61, EGA_YELLOW = 62, EGA_WHITE = 63 };
enum line_styles { SOLID_LINE, DOTTED_LINE, CENTER_LINE, DASHED_LINE, USERBIT_LINE };
enum line_widths { NORM_WIDTH = 1, THICK_WIDTH = 3 };
enum putimage_ops { COPY_PUT, XOR_PUT, OR_PUT, AND_PUT, NOT_PUT };
enum fill_patterns { EMPTY_FILL, SOLID_FILL, LINE_FILL, LTSLASH_FILL, SLASH_FILL, BKSLASH_FILL,
                     LTBKSLASH_FILL, HATCH_FILL, XHATCH_FILL, INTERLEAVE_FILL, WIDE_DOT_FILL,
                     CLOSE_DOT_FILL, USER_FILL };
enum text_just { LEFT_TEXT = 0, CENTER_TEXT = 1, RIGHT_TEXT = 2, BOTTOM_TEXT = 0,
                 TOP_TEXT = 2 };
enum font_names { DEFAULT_FONT, TRIPLEX_FONT, SMALL_FONT, SANS_SERIF_FONT, GOTHIC_FONT,
                  SCRIPT_FONT, SIMPLEX_FONT, TRIPLEX_SCR_FONT, COMPLEX_FONT, EUROPEAN_FONT,
                  BOLD_FONT };
#define HORIZ_DIR 0
#define VERT_DIR 1
#define USER_CHAR_SIZE 0
#define MAXCOLORS 15

/* A direct colour (not a palette index), accepted wherever a colour is. */
#define COLOR(r, g, b) (0x04000000 | (((r) & 255) << 16) | (((g) & 255) << 8) | ((b) & 255))

struct palettetype { unsigned char size; signed char colors[MAXCOLORS + 1]; };
struct linesettingstype { int linestyle; unsigned upattern; int thickness; };
struct textsettingstype { int font, direction, charsize, horiz, vert; };
struct fillsettingstype { int pattern, color; };
struct pointtype { int x, y; };
struct viewporttype { int left, top, right, bottom, clip; };
struct arccoordstype { int x, y, xstart, ystart, xend, yend; };

/* System */
void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver);
int initwindow(int width, int height, ...);
void closegraph(void);
void detectgraph(int *graphdriver, int *graphmode);
int graphresult(void);
char *grapherrormsg(int errorcode);
void graphdefaults(void);
int getgraphmode(void);
void setgraphmode(int mode);
void restorecrtmode(void);
int getmaxmode(void);
char *getmodename(int mode_number);
void getmoderange(int graphdriver, int *lomode, int *himode);
char *getdrivername(void);
void setactivepage(int page);
void setvisualpage(int page);
unsigned setgraphbufsize(unsigned bufsize);
int installuserdriver(const char *name, int (*detect)(void));
int installuserfont(const char *name);
int registerbgidriver(void (*driver)(void));
int registerbgifont(void (*font)(void));
void *_graphgetmem(unsigned size);
void _graphfreemem(void *ptr, unsigned size);

/* Screen, viewport, current position */
int getmaxx(void);
int getmaxy(void);
void setviewport(int left, int top, int right, int bottom, int clip);
void getviewsettings(struct viewporttype *viewport);
void cleardevice(void);
void clearviewport(void);
void moveto(int x, int y);
void moverel(int dx, int dy);
int getx(void);
int gety(void);

/* Colours and palette */
void setcolor(int color);
int getcolor(void);
void setbkcolor(int color);
int getbkcolor(void);
int getmaxcolor(void);
void setpalette(int colornum, int color);
void setallpalette(const struct palettetype *palette);
void setrgbpalette(int colornum, int red, int green, int blue);
void getpalette(struct palettetype *palette);
struct palettetype *getdefaultpalette(void);
int getpalettesize(void);

/* Line and fill state */
void setlinestyle(int linestyle, unsigned upattern, int thickness);
void getlinesettings(struct linesettingstype *lineinfo);
void setwritemode(int mode);
void setfillstyle(int pattern, int color);
void setfillpattern(const char *upattern, int color);
void getfillpattern(char *pattern);
void getfillsettings(struct fillsettingstype *fillinfo);
void getaspectratio(int *xasp, int *yasp);
void setaspectratio(int xasp, int yasp);
void getarccoords(struct arccoordstype *arccoords);

/* Drawing */
void putpixel(int x, int y, int color);
unsigned getpixel(int x, int y);
void line(int x1, int y1, int x2, int y2);
void lineto(int x, int y);
void linerel(int dx, int dy);
void rectangle(int left, int top, int right, int bottom);
void bar(int left, int top, int right, int bottom);
void bar3d(int left, int top, int right, int bottom, int depth, int topflag);
void circle(int x, int y, int radius);
void arc(int x, int y, int stangle, int endangle, int radius);
void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius);
void fillellipse(int x, int y, int xradius, int yradius);
void pieslice(int x, int y, int stangle, int endangle, int radius);
void sector(int x, int y, int stangle, int endangle, int xradius, int yradius);
void drawpoly(int numpoints, const int *polypoints);
void fillpoly(int numpoints, const int *polypoints);
void floodfill(int x, int y, int border);

/* Images: the buffer holds 16-bit width and height, then w*h palette
 * indices, then w*h RGBA pixels; imagesize(...) = 4 + 5*w*h bytes. */
unsigned imagesize(int left, int top, int right, int bottom);
void getimage(int left, int top, int right, int bottom, void *bitmap);
void putimage(int left, int top, const void *bitmap, int op);

/* Text */
void outtext(const char *textstring);
void outtextxy(int x, int y, const char *textstring);
void settextstyle(int font, int direction, int charsize);
void settextjustify(int horiz, int vert);
void setusercharsize(int multx, int divx, int multy, int divy);
void gettextsettings(struct textsettingstype *texttypeinfo);
int textheight(const char *textstring);
int textwidth(const char *textstring);

/* conio.h / dos.h companions that lab programs use with graphics.h */
int getch(void);
int kbhit(void);
void delay(unsigned milliseconds);

#ifdef __cplusplus
}
#endif
#endif
