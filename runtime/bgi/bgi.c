/* bgi: BGI state, settings, palette, errors and the constant table. */
#include "bgi.h"

#include <string.h>

/* {====== Constants ======} */

#define C(n) {#n, BGI_##n}
const BgiConst bgi_constants[] = {
    C(BLACK), C(BLUE), C(GREEN), C(CYAN), C(RED), C(MAGENTA), C(BROWN), C(LIGHTGRAY),
    C(DARKGRAY), C(LIGHTBLUE), C(LIGHTGREEN), C(LIGHTCYAN), C(LIGHTRED), C(LIGHTMAGENTA),
    C(YELLOW), C(WHITE),
    {"EGA_BLACK", 0}, {"EGA_BLUE", 1}, {"EGA_GREEN", 2}, {"EGA_CYAN", 3}, {"EGA_RED", 4},
    {"EGA_MAGENTA", 5}, {"EGA_LIGHTGRAY", 7}, {"EGA_BROWN", 20}, {"EGA_DARKGRAY", 56},
    {"EGA_LIGHTBLUE", 57}, {"EGA_LIGHTGREEN", 58}, {"EGA_LIGHTCYAN", 59},
    {"EGA_LIGHTRED", 60}, {"EGA_LIGHTMAGENTA", 61}, {"EGA_YELLOW", 62}, {"EGA_WHITE", 63},
    {"CGA_LIGHTGREEN", 1}, {"CGA_LIGHTRED", 2}, {"CGA_YELLOW", 3}, {"CGA_LIGHTCYAN", 1},
    {"CGA_LIGHTMAGENTA", 2}, {"CGA_WHITE", 3}, {"CGA_GREEN", 1}, {"CGA_RED", 2},
    {"CGA_BROWN", 3}, {"CGA_CYAN", 1}, {"CGA_MAGENTA", 2}, {"CGA_LIGHTGRAY", 3},
    C(EMPTY_FILL), C(SOLID_FILL), C(LINE_FILL), C(LTSLASH_FILL), C(SLASH_FILL),
    C(BKSLASH_FILL), C(LTBKSLASH_FILL), C(HATCH_FILL), C(XHATCH_FILL), C(INTERLEAVE_FILL),
    C(WIDE_DOT_FILL), C(CLOSE_DOT_FILL), C(USER_FILL),
    C(SOLID_LINE), C(DOTTED_LINE), C(CENTER_LINE), C(DASHED_LINE), C(USERBIT_LINE),
    C(NORM_WIDTH), C(THICK_WIDTH),
    C(COPY_PUT), C(XOR_PUT), C(OR_PUT), C(AND_PUT), C(NOT_PUT),
    C(DEFAULT_FONT), C(TRIPLEX_FONT), C(SMALL_FONT), C(SANS_SERIF_FONT), C(GOTHIC_FONT),
    C(SCRIPT_FONT), C(SIMPLEX_FONT), C(TRIPLEX_SCR_FONT), C(COMPLEX_FONT),
    C(EUROPEAN_FONT), C(BOLD_FONT),
    C(HORIZ_DIR), C(VERT_DIR), C(LEFT_TEXT), C(CENTER_TEXT), C(RIGHT_TEXT),
    C(BOTTOM_TEXT), C(TOP_TEXT), C(USER_CHAR_SIZE), C(MAXCOLORS),
    C(grOk), C(grNoInitGraph), C(grNotDetected), C(grFileNotFound), C(grInvalidDriver),
    C(grNoLoadMem), C(grNoScanMem), C(grNoFloodMem), C(grFontNotFound), C(grNoFontMem),
    C(grInvalidMode), C(grError), C(grIOerror), C(grInvalidFont), C(grInvalidFontNum),
    C(grInvalidDeviceNum), C(grInvalidVersion),
    C(DETECT), C(CGA), C(MCGA), C(EGA), C(EGA64), C(EGAMONO), C(IBM8514), C(HERCMONO),
    C(ATT400), C(VGA), C(PC3270), C(CURRENT_DRIVER),
    {"CGAC0", 0}, {"CGAC1", 1}, {"CGAC2", 2}, {"CGAC3", 3}, {"CGAHI", 4},
    {"MCGAC0", 0}, {"MCGAC1", 1}, {"MCGAC2", 2}, {"MCGAC3", 3}, {"MCGAMED", 4},
    {"MCGAHI", 5}, {"EGALO", 0}, {"EGAHI", 1}, {"EGA64LO", 0}, {"EGA64HI", 1},
    {"EGAMONOHI", 3}, {"HERCMONOHI", 0}, {"ATT400C0", 0}, {"ATT400C1", 1},
    {"ATT400C2", 2}, {"ATT400C3", 3}, {"ATT400MED", 4}, {"ATT400HI", 5},
    C(VGALO), C(VGAMED), C(VGAHI), {"PC3270HI", 0}, {"IBM8514LO", 0}, {"IBM8514HI", 1},
    {NULL, 0},
};
#undef C

/* The 12 predefined fill patterns (RIPscrip 1.54 table, MSB = left). */
static const uint8_t fill_tiles[12][8] = {
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, /* EMPTY */
    {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}, /* SOLID */
    {0xFF, 0xFF, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00}, /* LINE */
    {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80}, /* LTSLASH */
    {0xE0, 0xC1, 0x83, 0x07, 0x0E, 0x1C, 0x38, 0x70}, /* SLASH */
    {0xF0, 0x78, 0x3C, 0x1E, 0x0F, 0x87, 0xC3, 0xE1}, /* BKSLASH */
    {0xA5, 0xD2, 0x69, 0xB4, 0x5A, 0x2D, 0x96, 0x4B}, /* LTBKSLASH */
    {0xFF, 0x88, 0x88, 0x88, 0xFF, 0x88, 0x88, 0x88}, /* HATCH */
    {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81}, /* XHATCH */
    {0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33}, /* INTERLEAVE */
    {0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00}, /* WIDE_DOT */
    {0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00}, /* CLOSE_DOT */
};

static const unsigned line_patterns[4] = {D2_STYLE_SOLID, D2_STYLE_DOTTED, D2_STYLE_CENTER,
                                          D2_STYLE_DASHED};

/* {====== State and system ======} */

void bgi_state_init(BgiState *st, int w, int h)
{
    memset(st, 0, sizeof *st);
    st->color = bgi_color_index(BGI_WHITE);
    st->bkcolor = bgi_color_index(BGI_BLACK);
    st->fill_style = BGI_SOLID_FILL;
    st->fill_color = bgi_color_index(BGI_WHITE);
    memset(st->fill_user, 0xFF, sizeof st->fill_user);
    st->line_style = BGI_SOLID_LINE;
    st->line_user = 0xFFFF;
    st->thickness = BGI_NORM_WIDTH;
    st->write_mode = BGI_COPY_PUT;
    st->vp_right = w - 1;
    st->vp_bottom = h - 1;
    st->vp_clip = true;
    st->text = (BgiTextStyle){BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 1, BGI_LEFT_TEXT, BGI_TOP_TEXT,
                              1, 1, 1, 1};
    st->aspect_x = st->aspect_y = 10000;
    st->m[0] = st->m[3] = 1.0;
}

void bgi_graphdefaults(BgiState *st, ImgDoc *d)
{
    BgiArcCoords arc = st->arc;
    int ax = st->aspect_x, ay = st->aspect_y;
    const BgiOutlineFont *of = st->outline;
    bool of_first = st->outline_first;
    bgi_state_init(st, d->w, d->h);
    st->outline_first = of_first;
    st->arc = arc;
    st->aspect_x = ax;
    st->aspect_y = ay;
    st->outline = of;
    RsPalette def;
    rs_palette_default(&def);
    for (int i = 0; i < 16; i++) {
        d->pal.ega[i] = def.ega[i];
        if (memcmp(d->pal.rgb[i], def.rgb[i], 3) != 0)
            img_doc_set_palette_rgb(d, i, def.rgb[i]);
    }
    d->bkcolor = 0;
}

int bgi_graphresult(BgiState *st)
{
    int r = st->result;
    st->result = BGI_grOk;
    return r;
}

const char *bgi_grapherrormsg(int code)
{
    switch (code) {
    case BGI_grOk: return "No error";
    case BGI_grNoInitGraph: return "(BGI) graphics not installed (use initgraph)";
    case BGI_grNotDetected: return "Graphics hardware not detected";
    case BGI_grFileNotFound: return "Device driver file not found";
    case BGI_grInvalidDriver: return "Invalid device driver file";
    case BGI_grNoLoadMem: return "Not enough memory to load driver";
    case BGI_grNoScanMem: return "Out of memory in scan fill";
    case BGI_grNoFloodMem: return "Out of memory in flood fill";
    case BGI_grFontNotFound: return "Font file not found";
    case BGI_grNoFontMem: return "Not enough memory to load font";
    case BGI_grInvalidMode: return "Invalid graphics mode for selected driver";
    case BGI_grError: return "Graphics error";
    case BGI_grIOerror: return "Graphics I/O error";
    case BGI_grInvalidFont: return "Invalid font file";
    case BGI_grInvalidFontNum: return "Invalid font number";
    case BGI_grInvalidDeviceNum: return "Invalid device number";
    case BGI_grInvalidVersion: return "Invalid version number";
    default: return "Unknown graphics error";
    }
}

int bgi_getmaxx(const ImgDoc *d)
{
    return d->w - 1;
}

int bgi_getmaxy(const ImgDoc *d)
{
    return d->h - 1;
}

int bgi_getmaxcolor(void)
{
    return 15;
}

static uint8_t clamp_byte(int v)
{
    return (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
}

BgiColor bgi_color_rgba(int r, int g, int b, int a)
{
    BgiColor k = {-1, {clamp_byte(r), clamp_byte(g), clamp_byte(b), clamp_byte(a)}};
    return k;
}

void bgi_canvas(const BgiState *st, ImgDoc *d, RsCanvas *c)
{
    img_doc_canvas(d, c);
    if (st->vp_clip)
        rs_canvas_clip(c, st->vp_left, st->vp_top, st->vp_right, st->vp_bottom);
}

/* {====== Settings ======} */

/* Record a BGI error code and a reason; returns RS_ERR. */
static int bad(RsCtx *ctx, BgiState *st, int code, const char *what)
{
    st->result = code;
    return rs_fail(ctx, "%s", what);
}

void bgi_setcolor(BgiState *st, BgiColor c)
{
    st->color = c;
}

BgiColor bgi_getcolor(const BgiState *st)
{
    return st->color;
}

void bgi_setbkcolor(BgiState *st, ImgDoc *d, BgiColor c)
{
    RsPalette def;
    rs_palette_default(&def);
    st->bkcolor = c;
    d->bkcolor = c.index;
    d->pal.ega[0] = (int8_t)(c.index >= 0 ? def.ega[c.index] : -1);
    img_doc_set_palette_rgb(d, 0, c.index >= 0 ? def.rgb[c.index] : c.rgba);
}

BgiColor bgi_getbkcolor(const BgiState *st)
{
    return st->bkcolor;
}

int bgi_setfillstyle(RsCtx *ctx, BgiState *st, int pattern, BgiColor c)
{
    if (pattern < BGI_EMPTY_FILL || pattern > BGI_USER_FILL)
        return bad(ctx, st, BGI_grError, "fill pattern must be 0..12");
    st->fill_style = pattern;
    st->fill_color = c;
    return RS_OK;
}

void bgi_setfillpattern(BgiState *st, const uint8_t pat[8], BgiColor c)
{
    memcpy(st->fill_user, pat, 8);
    st->fill_style = BGI_USER_FILL;
    st->fill_color = c;
}

void bgi_getfillsettings(const BgiState *st, int *pattern, BgiColor *c)
{
    *pattern = st->fill_style;
    *c = st->fill_color;
}

void bgi_getfillpattern(const BgiState *st, uint8_t pat[8])
{
    memcpy(pat, st->fill_user, 8);
}

void bgi_fill_tile(const BgiState *st, int style, uint8_t pat[8])
{
    if (style >= 0 && style < 12)
        memcpy(pat, fill_tiles[style], 8);
    else
        memcpy(pat, st->fill_user, 8);
}

int bgi_setlinestyle(RsCtx *ctx, BgiState *st, int style, unsigned upattern, int thickness)
{
    if (style < BGI_SOLID_LINE || style > BGI_USERBIT_LINE)
        return bad(ctx, st, BGI_grError, "line style must be 0..4");
    if (thickness < 1 || thickness > D2_MAX_THICKNESS)
        return bad(ctx, st, BGI_grError, "line thickness must be 1..1024");
    st->line_style = style;
    if (style == BGI_USERBIT_LINE)
        st->line_user = upattern & 0xFFFF;
    st->thickness = thickness;
    return RS_OK;
}

int bgi_setlinestyle_borland(RsCtx *ctx, BgiState *st, int style, unsigned upattern,
                             int thickness)
{
    if (thickness != BGI_NORM_WIDTH && thickness != BGI_THICK_WIDTH)
        return bad(ctx, st, BGI_grError, "line thickness must be NORM_WIDTH (1) or THICK_WIDTH (3)");
    return bgi_setlinestyle(ctx, st, style, upattern, thickness);
}

void bgi_getlinesettings(const BgiState *st, int *style, unsigned *upattern, int *thickness)
{
    *style = st->line_style;
    *upattern = st->line_user;
    *thickness = st->thickness;
}

unsigned bgi_line_pattern(const BgiState *st)
{
    return st->line_style == BGI_USERBIT_LINE ? st->line_user : line_patterns[st->line_style];
}

int bgi_setwritemode(RsCtx *ctx, BgiState *st, int mode)
{
    if (mode < BGI_COPY_PUT || mode > BGI_NOT_PUT)
        return bad(ctx, st, BGI_grError, "write mode must be 0..4 (COPY_PUT .. NOT_PUT)");
    st->write_mode = mode;
    return RS_OK;
}

int bgi_setviewport(RsCtx *ctx, BgiState *st, const ImgDoc *d, int l, int t, int r, int b,
                    int clip)
{
    if (l < 0 || t < 0 || r >= d->w || b >= d->h || l > r || t > b) {
        st->result = BGI_grError;
        return rs_fail(ctx, "invalid viewport (%d,%d)-(%d,%d) for a %dx%d screen", l, t, r, b,
                       d->w, d->h);
    }
    st->vp_left = l;
    st->vp_top = t;
    st->vp_right = r;
    st->vp_bottom = b;
    st->vp_clip = clip != 0;
    st->cpx = st->cpy = 0;
    return RS_OK;
}

void bgi_getviewsettings(const BgiState *st, BgiViewport *vp)
{
    vp->left = st->vp_left;
    vp->top = st->vp_top;
    vp->right = st->vp_right;
    vp->bottom = st->vp_bottom;
    vp->clip = st->vp_clip;
}

void bgi_moveto(BgiState *st, int x, int y)
{
    st->cpx = x;
    st->cpy = y;
}

void bgi_moverel(BgiState *st, int dx, int dy)
{
    st->cpx = (int)((unsigned)st->cpx + (unsigned)dx);
    st->cpy = (int)((unsigned)st->cpy + (unsigned)dy);
}

int bgi_getx(const BgiState *st)
{
    return st->cpx;
}

int bgi_gety(const BgiState *st)
{
    return st->cpy;
}

void bgi_getarccoords(const BgiState *st, BgiArcCoords *a)
{
    *a = st->arc;
}

void bgi_getaspectratio(const BgiState *st, int *xasp, int *yasp)
{
    *xasp = st->aspect_x;
    *yasp = st->aspect_y;
}

int bgi_setaspectratio(RsCtx *ctx, BgiState *st, int xasp, int yasp)
{
    if (xasp <= 0 || yasp <= 0)
        return bad(ctx, st, BGI_grError, "aspect ratio values must be positive");
    st->aspect_x = xasp;
    st->aspect_y = yasp;
    return RS_OK;
}

/* {====== Palette ======} */

int bgi_setpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, int colornum, int color)
{
    if (colornum < 0 || colornum > 15)
        return bad(ctx, st, BGI_grError, "palette entry must be 0..15");
    if (color < 0 || color > 63)
        return bad(ctx, st, BGI_grError, "EGA colour must be 0..63");
    uint8_t rgb[3];
    rs_ega_rgb(color, rgb);
    d->pal.ega[colornum] = (int8_t)color;
    img_doc_set_palette_rgb(d, colornum, rgb);
    return RS_OK;
}

int bgi_setallpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, const BgiPalette *p)
{
    int n = p->size < 0 ? 0 : p->size > 16 ? 16 : p->size;
    for (int i = 0; i < n; i++)
        if (p->colors[i] < -1 || p->colors[i] > 63)
            return bad(ctx, st, BGI_grError, "EGA colour must be 0..63 (or -1 to keep)");
    for (int i = 0; i < n; i++)
        if (p->colors[i] >= 0)
            bgi_setpalette(ctx, st, d, i, p->colors[i]);
    return RS_OK;
}

/* A VGA DAC component: the register keeps the low 6 bits (0..63), shown
 * as 0..255 (63 -> 255, 42 -> 170 = 0xAA, 21 -> 85 = 0x55). */
static uint8_t dac_level(int v)
{
    return (uint8_t)(((v & 63) * 255 + 31) / 63);
}

int bgi_setrgbpalette(RsCtx *ctx, BgiState *st, ImgDoc *d, int colornum, int r, int g, int b)
{
    if (colornum < 0 || colornum > 63)
        return bad(ctx, st, BGI_grError, "palette entry must be 0..15 (or a DAC number 16..63)");
    uint8_t rgb[3] = {dac_level(r), dac_level(g), dac_level(b)};
    int hits[16], n = 0;
    if (colornum < 16) {
        hits[n++] = colornum;
    } else {
        for (int i = 0; i < 16; i++)
            if (d->pal.ega[i] == colornum)
                hits[n++] = i;
    }
    for (int k = 0; k < n; k++) {
        d->pal.ega[hits[k]] = -1;
        img_doc_set_palette_rgb(d, hits[k], rgb);
    }
    return RS_OK;
}

void bgi_getpalette(const ImgDoc *d, BgiPalette *p)
{
    p->size = 16;
    for (int i = 0; i < 16; i++)
        p->colors[i] = d->pal.ega[i];
}

void bgi_getdefaultpalette(BgiPalette *p)
{
    RsPalette def;
    rs_palette_default(&def);
    p->size = 16;
    for (int i = 0; i < 16; i++)
        p->colors[i] = def.ega[i];
}

int bgi_getpalettesize(void)
{
    return 16;
}
