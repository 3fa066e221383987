/* graphics.c: Borland's graphics.h API over runtime/bgi, with the one
 * global state Turbo C's API implies (a screen, its BGI state, a context).
 * Every call that changes the screen tells the session (tc.h), which keeps
 * the screens the program shows. */
#include "graphics.h"
#include "tc.h"

#include "bgi/bgi.h"
#include "image/doc.h"
#include "codec/png_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RGB_FLAG 0x04000000

static struct {
    RsCtx ctx;         /* allocation and errors of every call */
    ImgDoc *doc;       /* the screen, NULL before initgraph */
    BgiState st;       /* the graphics state */
    int mode;          /* graphics mode of initgraph */
    bool textmode;     /* restorecrtmode: the screen is hidden until setgraphmode */
    struct palettetype defpal; /* getdefaultpalette's result */
} g;

/* {====== Helpers ======} */

ImgDoc *tc_screen(void)
{
    return g.textmode ? NULL : g.doc;
}

RsCtx *tc_ctx(void)
{
    return &g.ctx;
}

static BgiColor to_color(int c)
{
    if (c & RGB_FLAG)
        return bgi_color_rgba((c >> 16) & 255, (c >> 8) & 255, c & 255, 255);
    return bgi_color_index(c);
}

static int from_color(BgiColor c)
{
    return c.index >= 0 ? c.index : COLOR(c.rgba[0], c.rgba[1], c.rgba[2]);
}

/* Is there a screen? Otherwise graphresult says grNoInitGraph. */
static int ready(void)
{
    if (g.doc)
        return 1;
    g.st.result = grNoInitGraph;
    return 0;
}

/* After a bgi call: failures without a BGI code count as grError. */
static void check(int r)
{
    if (r != RS_OK && g.st.result == grOk)
        g.st.result = grError;
}

static void open_screen(int w, int h)
{
    tc_session_start(NULL);
    if (g.doc) {
        tc_screen_closing();
        img_doc_free(&g.ctx, g.doc);
    }
    g.textmode = false;
    rs_ctx_init(&g.ctx);
    g.doc = img_doc_new(&g.ctx, w, h);
    bgi_state_init(&g.st, w, h);
    if (!g.doc) {
        g.st.result = grNoLoadMem;
        return;
    }
    bgi_initgraph(&g.st, g.doc);
    tc_screen_opened();
    tc_console_gotoxy(1, 1);
}

/* Screen size of a driver and mode (unknown pairs get 640x480). */
static void mode_size(int drv, int mode, int *w, int *h)
{
    *w = 640;
    *h = 480;
    if ((drv == VGA && mode == VGALO) || ((drv == EGA || drv == EGA64) && mode == EGALO))
        *h = 200;
    else if ((drv == VGA && mode == VGAMED) || ((drv == EGA || drv == EGA64) && mode == EGAHI))
        *h = 350;
    else if (drv == CGA && mode >= CGAC0 && mode <= CGAC3)
        *w = 320, *h = 200;
    else if (drv == CGA && mode == CGAHI)
        *h = 200;
}

/* {====== System ======} */

void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver)
{
    (void)pathtodriver;
    int drv = graphdriver ? *graphdriver : DETECT, mode = graphmode ? *graphmode : VGAHI;
    if (drv == DETECT) {
        drv = VGA;
        mode = VGAHI;
        if (graphdriver)
            *graphdriver = drv;
        if (graphmode)
            *graphmode = mode;
    }
    int w, h;
    mode_size(drv, mode, &w, &h);
    open_screen(w, h);
    g.mode = mode;
}

int initwindow(int width, int height, ...)
{
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        g.st.result = grError;
        return -1;
    }
    open_screen(width, height);
    g.mode = VGAHI;
    return g.doc ? 0 : -1;
}

void closegraph(void)
{
    if (!g.doc)
        return;
    if (tc_screen_closing() != 0)
        g.st.result = grIOerror;
    img_doc_free(&g.ctx, g.doc);
    g.doc = NULL;
    g.textmode = false;
}

void detectgraph(int *graphdriver, int *graphmode)
{
    *graphdriver = VGA;
    *graphmode = VGAHI;
}

int graphresult(void)
{
    return bgi_graphresult(&g.st);
}

char *grapherrormsg(int errorcode)
{
    return (char *)bgi_grapherrormsg(errorcode);
}

void graphdefaults(void)
{
    if (ready()) {
        bgi_graphdefaults(&g.st, g.doc);
        tc_touch();
    }
}

int getgraphmode(void)
{
    return g.mode;
}

void setgraphmode(int mode)
{
    if (!ready())
        return;
    if (mode < VGALO || mode > VGAHI) {
        g.st.result = grInvalidMode;
        return;
    }
    if (!g.textmode)
        tc_clearing();
    g.textmode = false;
    bgi_initgraph(&g.st, g.doc);
    tc_screen_opened();
    tc_console_gotoxy(1, 1);
    g.mode = mode;
}

/* Back to text mode: the screen is kept and hidden until setgraphmode. */
void restorecrtmode(void)
{
    if (!g.doc || g.textmode)
        return;
    tc_screen_closing();
    g.textmode = true;
    tc_console_gotoxy(1, 1);
}

int getmaxmode(void)
{
    return VGAHI;
}

char *getmodename(int mode_number)
{
    static const char *names[] = {"640 x 200 VGA", "640 x 350 VGA", "640 x 480 VGA"};
    return (char *)(mode_number >= 0 && mode_number <= 2 ? names[mode_number] : "Invalid mode");
}

void getmoderange(int graphdriver, int *lomode, int *himode)
{
    int ok = graphdriver == VGA || graphdriver == CURRENT_DRIVER;
    *lomode = ok ? VGALO : -1;
    *himode = ok ? VGAHI : -1;
}

char *getdrivername(void)
{
    return (char *)"EGAVGA";
}

void setactivepage(int page)
{
    (void)page;
}

void setvisualpage(int page)
{
    (void)page;
}

unsigned setgraphbufsize(unsigned bufsize)
{
    (void)bufsize;
    return 4096;
}

int installuserdriver(const char *name, int (*detect)(void))
{
    (void)name;
    (void)detect;
    return grError;
}

int installuserfont(const char *name)
{
    (void)name;
    g.st.result = grFontNotFound;
    return DEFAULT_FONT;
}

int registerbgidriver(void (*driver)(void))
{
    (void)driver;
    return VGA;
}

int registerbgifont(void (*font)(void))
{
    (void)font;
    return DEFAULT_FONT;
}

void *_graphgetmem(unsigned size)
{
    return malloc(size);
}

void _graphfreemem(void *ptr, unsigned size)
{
    (void)size;
    free(ptr);
}

/* {====== Screen, viewport, current position ======} */

int getmaxx(void)
{
    return g.doc ? bgi_getmaxx(g.doc) : 639;
}

int getmaxy(void)
{
    return g.doc ? bgi_getmaxy(g.doc) : 479;
}

void setviewport(int left, int top, int right, int bottom, int clip)
{
    if (ready())
        check(bgi_setviewport(&g.ctx, &g.st, g.doc, left, top, right, bottom, clip));
}

void getviewsettings(struct viewporttype *viewport)
{
    BgiViewport v;
    bgi_getviewsettings(&g.st, &v);
    viewport->left = v.left;
    viewport->top = v.top;
    viewport->right = v.right;
    viewport->bottom = v.bottom;
    viewport->clip = v.clip;
}

void cleardevice(void)
{
    if (!ready())
        return;
    tc_clearing();
    bgi_cleardevice(&g.st, g.doc);
}

void clearviewport(void)
{
    if (!ready())
        return;
    if (g.st.vp_left == 0 && g.st.vp_top == 0 && g.st.vp_right == g.doc->w - 1 &&
        g.st.vp_bottom == g.doc->h - 1)
        tc_clearing();
    else
        tc_touch();
    bgi_clearviewport(&g.st, g.doc);
}

void moveto(int x, int y)
{
    bgi_moveto(&g.st, x, y);
}

void moverel(int dx, int dy)
{
    bgi_moverel(&g.st, dx, dy);
}

int getx(void)
{
    return bgi_getx(&g.st);
}

int gety(void)
{
    return bgi_gety(&g.st);
}

/* {====== Colours and palette ======} */

void setcolor(int color)
{
    bgi_setcolor(&g.st, to_color(color));
}

int getcolor(void)
{
    return from_color(bgi_getcolor(&g.st));
}

void setbkcolor(int color)
{
    if (ready()) {
        bgi_setbkcolor(&g.st, g.doc, to_color(color));
        tc_touch();
    }
}

int getbkcolor(void)
{
    return from_color(bgi_getbkcolor(&g.st));
}

int getmaxcolor(void)
{
    return bgi_getmaxcolor();
}

void setpalette(int colornum, int color)
{
    if (ready()) {
        check(bgi_setpalette(&g.ctx, &g.st, g.doc, colornum, color));
        tc_touch();
    }
}

void setallpalette(const struct palettetype *palette)
{
    if (!ready())
        return;
    BgiPalette p;
    p.size = palette->size;
    for (int i = 0; i < 16; i++)
        p.colors[i] = palette->colors[i];
    check(bgi_setallpalette(&g.ctx, &g.st, g.doc, &p));
    tc_touch();
}

void setrgbpalette(int colornum, int red, int green, int blue)
{
    if (ready()) {
        check(bgi_setrgbpalette(&g.ctx, &g.st, g.doc, colornum, red, green, blue));
        tc_touch();
    }
}

void getpalette(struct palettetype *palette)
{
    BgiPalette p;
    if (g.doc)
        bgi_getpalette(g.doc, &p);
    else
        bgi_getdefaultpalette(&p);
    palette->size = (unsigned char)p.size;
    for (int i = 0; i < 16; i++)
        palette->colors[i] = (signed char)p.colors[i];
}

struct palettetype *getdefaultpalette(void)
{
    BgiPalette p;
    bgi_getdefaultpalette(&p);
    g.defpal.size = (unsigned char)p.size;
    for (int i = 0; i < 16; i++)
        g.defpal.colors[i] = (signed char)p.colors[i];
    return &g.defpal;
}

int getpalettesize(void)
{
    return bgi_getpalettesize();
}

/* {====== Line and fill state ======} */

void setlinestyle(int linestyle, unsigned upattern, int thickness)
{
    check(bgi_setlinestyle_borland(&g.ctx, &g.st, linestyle, upattern, thickness));
}

void getlinesettings(struct linesettingstype *lineinfo)
{
    bgi_getlinesettings(&g.st, &lineinfo->linestyle, &lineinfo->upattern, &lineinfo->thickness);
}

void setwritemode(int mode)
{
    check(bgi_setwritemode(&g.ctx, &g.st, mode));
}

void setfillstyle(int pattern, int color)
{
    check(bgi_setfillstyle(&g.ctx, &g.st, pattern, to_color(color)));
}

void setfillpattern(const char *upattern, int color)
{
    bgi_setfillpattern(&g.st, (const uint8_t *)upattern, to_color(color));
}

void getfillpattern(char *pattern)
{
    bgi_getfillpattern(&g.st, (uint8_t *)pattern);
}

void getfillsettings(struct fillsettingstype *fillinfo)
{
    BgiColor c;
    bgi_getfillsettings(&g.st, &fillinfo->pattern, &c);
    fillinfo->color = from_color(c);
}

void getaspectratio(int *xasp, int *yasp)
{
    bgi_getaspectratio(&g.st, xasp, yasp);
}

void setaspectratio(int xasp, int yasp)
{
    check(bgi_setaspectratio(&g.ctx, &g.st, xasp, yasp));
}

void getarccoords(struct arccoordstype *arccoords)
{
    BgiArcCoords a;
    bgi_getarccoords(&g.st, &a);
    arccoords->x = a.x;
    arccoords->y = a.y;
    arccoords->xstart = a.xstart;
    arccoords->ystart = a.ystart;
    arccoords->xend = a.xend;
    arccoords->yend = a.yend;
}

/* {====== Drawing ======} */

void putpixel(int x, int y, int color)
{
    if (ready()) {
        check(bgi_putpixel(&g.ctx, &g.st, g.doc, x, y, to_color(color)));
        tc_touch();
    }
}

unsigned getpixel(int x, int y)
{
    return ready() ? (unsigned)from_color(bgi_getpixel(&g.st, g.doc, x, y)) : 0;
}

/* Call a drawing function with the global state when there is a screen. */
#define DRAW(call)                                                                       \
    do {                                                                                 \
        if (ready()) {                                                                   \
            check(call);                                                                 \
            tc_touch();                                                                  \
        }                                                                                \
    } while (0)

void line(int x1, int y1, int x2, int y2)
{
    DRAW(bgi_line(&g.ctx, &g.st, g.doc, x1, y1, x2, y2));
}

void lineto(int x, int y)
{
    DRAW(bgi_lineto(&g.ctx, &g.st, g.doc, x, y));
}

void linerel(int dx, int dy)
{
    DRAW(bgi_linerel(&g.ctx, &g.st, g.doc, dx, dy));
}

void rectangle(int left, int top, int right, int bottom)
{
    DRAW(bgi_rectangle(&g.ctx, &g.st, g.doc, left, top, right, bottom));
}

void bar(int left, int top, int right, int bottom)
{
    DRAW(bgi_bar(&g.ctx, &g.st, g.doc, left, top, right, bottom));
}

void bar3d(int left, int top, int right, int bottom, int depth, int topflag)
{
    DRAW(bgi_bar3d(&g.ctx, &g.st, g.doc, left, top, right, bottom, depth, topflag));
}

void circle(int x, int y, int radius)
{
    DRAW(bgi_circle(&g.ctx, &g.st, g.doc, x, y, radius));
}

void arc(int x, int y, int stangle, int endangle, int radius)
{
    DRAW(bgi_arc(&g.ctx, &g.st, g.doc, x, y, stangle, endangle, radius));
}

void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius)
{
    DRAW(bgi_ellipse(&g.ctx, &g.st, g.doc, x, y, stangle, endangle, xradius, yradius));
}

void fillellipse(int x, int y, int xradius, int yradius)
{
    DRAW(bgi_fillellipse(&g.ctx, &g.st, g.doc, x, y, xradius, yradius));
}

void pieslice(int x, int y, int stangle, int endangle, int radius)
{
    DRAW(bgi_pieslice(&g.ctx, &g.st, g.doc, x, y, stangle, endangle, radius));
}

void sector(int x, int y, int stangle, int endangle, int xradius, int yradius)
{
    DRAW(bgi_sector(&g.ctx, &g.st, g.doc, x, y, stangle, endangle, xradius, yradius));
}

void drawpoly(int numpoints, const int *polypoints)
{
    DRAW(bgi_drawpoly(&g.ctx, &g.st, g.doc, numpoints, polypoints));
}

void fillpoly(int numpoints, const int *polypoints)
{
    DRAW(bgi_fillpoly(&g.ctx, &g.st, g.doc, numpoints, polypoints));
}

void floodfill(int x, int y, int border)
{
    DRAW(bgi_floodfill(&g.ctx, &g.st, g.doc, x, y, to_color(border)));
}

/* {====== Images ======} */

unsigned imagesize(int left, int top, int right, int bottom)
{
    size_t n = bgi_imagesize(left, top, right, bottom);
    return n > 0xFFFFFFFFu ? 0xFFFFFFFFu : (unsigned)n;
}

void getimage(int left, int top, int right, int bottom, void *bitmap)
{
    if (!ready())
        return;
    BgiImage *im = bgi_getimage(&g.ctx, &g.st, g.doc, left, top, right, bottom);
    if (!im) {
        check(RS_ERR);
        return;
    }
    uint8_t *b = bitmap;
    size_t n = (size_t)im->w * (size_t)im->h;
    b[0] = (uint8_t)(im->w & 255), b[1] = (uint8_t)(im->w >> 8);
    b[2] = (uint8_t)(im->h & 255), b[3] = (uint8_t)(im->h >> 8);
    memcpy(b + 4, im->index, n);
    for (int y = 0; y < im->h; y++)
        memcpy(b + 4 + n + (size_t)y * im->w * 4, rs_px(im->rgba, 0, y), (size_t)im->w * 4);
    bgi_image_free(&g.ctx, im);
}

void putimage(int left, int top, const void *bitmap, int op)
{
    if (!ready())
        return;
    const uint8_t *b = bitmap;
    int w = b[0] | b[1] << 8, h = b[2] | b[3] << 8;
    if (w < 1 || h < 1) {
        g.st.result = grError;
        return;
    }
    size_t n = (size_t)w * (size_t)h;
    /* a view of the caller's buffer: no copy */
    RsImage px = {w, h, (size_t)w * 4, (uint8_t *)(b + 4 + n), false};
    BgiImage im = {w, h, &px, (uint8_t *)(b + 4)};
    check(bgi_putimage(&g.ctx, &g.st, g.doc, left, top, &im, op));
    tc_touch();
}

/* {====== Text ======} */

void outtext(const char *textstring)
{
    DRAW(bgi_outtext(&g.ctx, &g.st, g.doc, textstring));
}

void outtextxy(int x, int y, const char *textstring)
{
    DRAW(bgi_outtextxy(&g.ctx, &g.st, g.doc, x, y, textstring));
}

void settextstyle(int font, int direction, int charsize)
{
    check(bgi_settextstyle(&g.ctx, &g.st, font, direction, charsize));
}

void settextjustify(int horiz, int vert)
{
    check(bgi_settextjustify(&g.ctx, &g.st, horiz, vert));
}

void setusercharsize(int multx, int divx, int multy, int divy)
{
    check(bgi_setusercharsize(&g.ctx, &g.st, multx, divx, multy, divy));
}

void gettextsettings(struct textsettingstype *texttypeinfo)
{
    BgiTextStyle t;
    bgi_gettextsettings(&g.st, &t);
    texttypeinfo->font = t.font;
    texttypeinfo->direction = t.direction;
    texttypeinfo->charsize = t.charsize;
    texttypeinfo->horiz = t.horiz;
    texttypeinfo->vert = t.vert;
}

int textheight(const char *textstring)
{
    return bgi_textheight(&g.st, textstring);
}

int textwidth(const char *textstring)
{
    return bgi_textwidth(&g.st, textstring);
}
