/* Unit tests of runtime/bgi: Borland semantics (palette, background,
 * patterns, styles, viewport, CP, write modes, fills, text, images), the
 * transform path by golden hash, and bad input. */
#include "bgi/bgi.h"
#include "bgi/stroke_font.h"
#include "check.h"
#include "testpng.h"
#include "bgi/font8x8.h"
#include "codec/png_io.h"

#include <stdlib.h>

typedef struct T {
    RsCtx ctx;
    ImgDoc *d;
    BgiState st;
} T;

static void t_open(T *t, int w, int h)
{
    rs_ctx_init(&t->ctx);
    t->d = img_doc_new(&t->ctx, w, h);
    bgi_state_init(&t->st, w, h);
    bgi_initgraph(&t->st, t->d);
}

static void t_close(T *t)
{
    img_doc_free(&t->ctx, t->d);
}

/* Palette index at a screen pixel (-1 outside, 255 for none). */
static int ix(T *t, int x, int y)
{
    RsCanvas c;
    img_doc_canvas(t->d, &c);
    uint8_t rgba[4], idx;
    if (!rs_read(&c, x, y, rgba, &idx))
        return -1;
    return idx;
}

static const uint8_t *rgb_at(T *t, int x, int y)
{
    return rs_px(t->d->layers[t->d->current]->img, x, y);
}

static int count(T *t, int want)
{
    int n = 0;
    for (int y = 0; y < t->d->h; y++)
        for (int x = 0; x < t->d->w; x++)
            n += ix(t, x, y) == want;
    return n;
}

/* Compare the screen to a picture: '.' index 0, digits/letters = hex index. */
static int picture(T *t, const char *const *rows)
{
    int ok = 1;
    for (int y = 0; y < t->d->h; y++)
        for (int x = 0; x < t->d->w; x++) {
            char ch = rows[y][x];
            int want = ch == '.' ? 0 : (ch >= '0' && ch <= '9') ? ch - '0' : ch - 'A' + 10;
            if (ix(t, x, y) != want)
                ok = 0;
        }
    if (!ok) {
        for (int y = 0; y < t->d->h; y++) {
            fputs("  ", stderr);
            for (int x = 0; x < t->d->w; x++) {
                int v = ix(t, x, y);
                fputc(v == 0 ? '.' : v < 10 ? '0' + v : v < 16 ? 'A' + v - 10 : '?', stderr);
            }
            fputc('\n', stderr);
        }
    }
    return ok;
}

static uint64_t screen_hash(T *t)
{
    RsImage *im = img_doc_composite(&t->ctx, t->d);
    uint64_t h = test_image_hash(im);
    rs_image_free(&t->ctx, im);
    return h;
}

static void save_png(T *t, const char *name)
{
    RsImage *im = img_doc_composite(&t->ctx, t->d);
    png_save(&t->ctx, name, im, NULL);
    rs_image_free(&t->ctx, im);
}

static void test_defaults(void)
{
    T t;
    t_open(&t, 640, 480);
    CHECK_INT(bgi_getmaxx(t.d), 639);
    CHECK_INT(bgi_getmaxy(t.d), 479);
    CHECK_INT(bgi_getmaxcolor(), 15);
    CHECK_INT(bgi_getcolor(&t.st).index, BGI_WHITE);
    CHECK_INT(bgi_getbkcolor(&t.st).index, BGI_BLACK);
    int pat, thick;
    unsigned up;
    BgiColor fc;
    bgi_getfillsettings(&t.st, &pat, &fc);
    CHECK_INT(pat, BGI_SOLID_FILL);
    CHECK_INT(fc.index, BGI_WHITE);
    bgi_getlinesettings(&t.st, &pat, &up, &thick);
    CHECK_INT(pat, BGI_SOLID_LINE);
    CHECK_INT(thick, 1);
    BgiViewport vp;
    bgi_getviewsettings(&t.st, &vp);
    CHECK(vp.left == 0 && vp.top == 0 && vp.right == 639 && vp.bottom == 479 && vp.clip);
    BgiTextStyle ts;
    bgi_gettextsettings(&t.st, &ts);
    CHECK(ts.font == 0 && ts.direction == 0 && ts.charsize == 1 && ts.horiz == BGI_LEFT_TEXT &&
          ts.vert == BGI_TOP_TEXT);
    int xa, ya;
    bgi_getaspectratio(&t.st, &xa, &ya);
    CHECK(xa == 10000 && ya == 10000);
    CHECK_INT(bgi_graphresult(&t.st), BGI_grOk);
    CHECK_STR(bgi_grapherrormsg(BGI_grNoFloodMem), "Out of memory in flood fill");
    /* every constant has a name; a few spot values */
    int n = 0, found = 0;
    for (const BgiConst *k = bgi_constants; k->name; k++, n++)
        if (strcmp(k->name, "EGA_BROWN") == 0 && k->value == 20)
            found++;
    CHECK(n > 120);
    CHECK_INT(found, 1);
    t_close(&t);
}

static void test_colors_and_palette(void)
{
    T t;
    t_open(&t, 8, 4);
    RsCtx *ctx = &t.ctx;
    bgi_line(ctx, &t.st, t.d, 0, 0, 7, 0);
    /* setbkcolor reprograms entry 0: the background turns blue, drawn pixels keep theirs */
    bgi_setbkcolor(&t.st, t.d, bgi_color_index(BGI_BLUE));
    CHECK_INT(rgb_at(&t, 3, 2)[2], 0xAA);
    CHECK_INT(rgb_at(&t, 3, 2)[0], 0);
    CHECK_INT(bgi_getpixel(&t.st, t.d, 3, 2).index, 0);
    CHECK_INT(rgb_at(&t, 3, 0)[0], 0xFF);
    CHECK_INT(bgi_getbkcolor(&t.st).index, BGI_BLUE);
    /* colour BLACK now draws in the background colour */
    bgi_setcolor(&t.st, bgi_color_index(BGI_BLACK));
    bgi_putpixel(ctx, &t.st, t.d, 1, 0, bgi_color_index(BGI_BLACK));
    CHECK_INT(rgb_at(&t, 1, 0)[2], 0xAA);
    /* setpalette recolours what is already drawn: WHITE -> EGA 4 (AA0000) */
    CHECK_INT(bgi_setpalette(ctx, &t.st, t.d, BGI_WHITE, 4), RS_OK);
    CHECK_INT(rgb_at(&t, 5, 0)[0], 0xAA);
    CHECK_INT(rgb_at(&t, 5, 0)[2], 0);
    CHECK_INT(bgi_setpalette(ctx, &t.st, t.d, 16, 4), RS_ERR);
    CHECK_INT(bgi_graphresult(&t.st), BGI_grError);
    CHECK_INT(bgi_graphresult(&t.st), BGI_grOk);
    /* setrgbpalette by DAC number: 20 is BROWN's, entry 6 */
    bgi_putpixel(ctx, &t.st, t.d, 2, 3, bgi_color_index(BGI_BROWN));
    CHECK_INT(bgi_setrgbpalette(ctx, &t.st, t.d, 20, 1, 2, 3), RS_OK);
    /* components on the 0..63 DAC scale: 1, 2, 3 show as 4, 8, 12; 63 as 255 */
    CHECK(memcmp(rgb_at(&t, 2, 3), "\x04\x08\x0c", 3) == 0);
    CHECK_INT(bgi_setrgbpalette(ctx, &t.st, t.d, BGI_BROWN, 63, 42, 21 + 64), RS_OK);
    CHECK(memcmp(rgb_at(&t, 2, 3), "\xff\xaa\x55", 3) == 0);
    BgiPalette pal;
    bgi_getpalette(t.d, &pal);
    CHECK_INT(pal.colors[6], -1);
    CHECK_INT(pal.colors[15], 4);
    /* out-of-range integer colours use the low 4 bits */
    CHECK_INT(bgi_color_index(17).index, 1);
    CHECK_INT(bgi_color_index(-1).index, 15);
    /* direct RGBA colours carry no index */
    bgi_putpixel(ctx, &t.st, t.d, 4, 3, bgi_color_rgba(10, 20, 30, 255));
    BgiColor g = bgi_getpixel(&t.st, t.d, 4, 3);
    CHECK(g.index == -1 && g.rgba[0] == 10 && g.rgba[2] == 30);
    /* graphdefaults restores the palette (and recolours) */
    bgi_graphdefaults(&t.st, t.d);
    CHECK_INT(rgb_at(&t, 5, 0)[2], 0xFF);
    CHECK_INT(rgb_at(&t, 3, 2)[2], 0);
    CHECK_INT(rgb_at(&t, 2, 3)[1], 0x55);
    t_close(&t);
}

static void test_fill_patterns(void)
{
    /* each pattern over a 16x16 bar: bit (7 - x%8) of row y%8, 1 bits in
     * the fill colour, 0 bits in the background (index 0) */
    static const uint8_t tiles[12][8] = {
        {0, 0, 0, 0, 0, 0, 0, 0},
        {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF},
        {0xFF, 0xFF, 0, 0, 0xFF, 0xFF, 0, 0},
        {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80},
        {0xE0, 0xC1, 0x83, 0x07, 0x0E, 0x1C, 0x38, 0x70},
        {0xF0, 0x78, 0x3C, 0x1E, 0x0F, 0x87, 0xC3, 0xE1},
        {0xA5, 0xD2, 0x69, 0xB4, 0x5A, 0x2D, 0x96, 0x4B},
        {0xFF, 0x88, 0x88, 0x88, 0xFF, 0x88, 0x88, 0x88},
        {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81},
        {0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33},
        {0x80, 0, 0x08, 0, 0x80, 0, 0x08, 0},
        {0x88, 0, 0x22, 0, 0x88, 0, 0x22, 0},
    };
    for (int p = 0; p <= BGI_USER_FILL; p++) {
        T t;
        t_open(&t, 24, 20);
        /* draw a white background first: 0 bits must repaint it */
        bgi_setfillstyle(&t.ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_WHITE));
        bgi_bar(&t.ctx, &t.st, t.d, 0, 0, 23, 19);
        uint8_t user[8] = {0x0F, 0xF0, 0x3C, 0xC3, 0x55, 0xAA, 0x00, 0xFF};
        if (p == BGI_USER_FILL)
            bgi_setfillpattern(&t.st, user, bgi_color_index(BGI_YELLOW));
        else
            CHECK_INT(bgi_setfillstyle(&t.ctx, &t.st, p, bgi_color_index(BGI_YELLOW)), RS_OK);
        bgi_bar(&t.ctx, &t.st, t.d, 3, 2, 18, 17);
        const uint8_t *tile = p == BGI_USER_FILL ? user : tiles[p];
        int bad = 0;
        for (int y = 0; y < 20; y++)
            for (int x = 0; x < 24; x++) {
                int in = x >= 3 && x <= 18 && y >= 2 && y <= 17;
                int want = !in ? 15 : ((tile[y & 7] >> (7 - (x & 7))) & 1) ? 14 : 0;
                bad += ix(&t, x, y) != want;
            }
        CHECK_INT(bad, 0);
        if (bad)
            fprintf(stderr, "  fill pattern %d\n", p);
        t_close(&t);
    }
    T t;
    t_open(&t, 4, 4);
    CHECK_INT(bgi_setfillstyle(&t.ctx, &t.st, 13, bgi_color_index(1)), RS_ERR);
    CHECK_INT(t.st.fill_style, BGI_SOLID_FILL);
    t_close(&t);
}

static void test_line_styles(void)
{
    static const struct {
        int style;
        unsigned up;
        const char *row;
    } ls[] = {
        {BGI_SOLID_LINE, 0, "FFFFFFFFFFFFFFFFFFFF"},
        {BGI_DOTTED_LINE, 0, "FF..FF..FF..FF..FF.."},
        {BGI_CENTER_LINE, 0, "FFFFFF...FFFF...FFFF"},
        {BGI_DASHED_LINE, 0, "FFFFF...FFFFF...FFFF"},
        {BGI_USERBIT_LINE, 0xA0A0, "F.F.....F.F.....F.F."},
    };
    for (int i = 0; i < 5; i++) {
        T t;
        t_open(&t, 20, 1);
        CHECK_INT(bgi_setlinestyle(&t.ctx, &t.st, ls[i].style, ls[i].up, 1), RS_OK);
        bgi_line(&t.ctx, &t.st, t.d, 0, 0, 19, 0);
        const char *rows[] = {ls[i].row};
        CHECK(picture(&t, rows));
        t_close(&t);
    }
    /* arcs and circles ignore the style but take the thickness */
    T t;
    t_open(&t, 9, 9);
    bgi_setlinestyle(&t.ctx, &t.st, BGI_DOTTED_LINE, 0, BGI_THICK_WIDTH);
    bgi_circle(&t.ctx, &t.st, t.d, 4, 4, 3);
    static const char *ring[] = {"...FFF...", ".FFFFFFF.", ".FFFFFFF.", "FFFF.FFFF",
                                 "FFF...FFF", "FFFF.FFFF", ".FFFFFFF.", ".FFFFFFF.",
                                 "...FFF..."};
    CHECK(picture(&t, ring));
    CHECK_INT(bgi_setlinestyle(&t.ctx, &t.st, 5, 0, 1), RS_ERR);
    CHECK_INT(bgi_setlinestyle(&t.ctx, &t.st, 0, 0, 0), RS_ERR);
    CHECK_INT(t.st.line_style, BGI_DOTTED_LINE);
    t_close(&t);
}

static void test_viewport_and_cp(void)
{
    T t;
    t_open(&t, 30, 30);
    RsCtx *ctx = &t.ctx;
    bgi_moveto(&t.st, 5, 5);
    CHECK_INT(bgi_setviewport(ctx, &t.st, t.d, 10, 10, 19, 19, 1), RS_OK);
    CHECK(bgi_getx(&t.st) == 0 && bgi_gety(&t.st) == 0);
    bgi_line(ctx, &t.st, t.d, -5, 0, 100, 0); /* clipped to x 10..19 on row 10 */
    CHECK_INT(count(&t, 15), 10);
    CHECK_INT(ix(&t, 9, 10), 0);
    CHECK_INT(ix(&t, 10, 10), 15);
    CHECK_INT(ix(&t, 19, 10), 15);
    CHECK_INT(ix(&t, 20, 10), 0);
    /* putpixel is relative and clipped too */
    bgi_putpixel(ctx, &t.st, t.d, 2, 3, bgi_color_index(4));
    CHECK_INT(ix(&t, 12, 13), 4);
    bgi_putpixel(ctx, &t.st, t.d, 12, 3, bgi_color_index(4));
    CHECK_INT(ix(&t, 22, 13), 0);
    /* clip off: drawing goes outside the viewport */
    bgi_setviewport(ctx, &t.st, t.d, 10, 10, 19, 19, 0);
    bgi_putpixel(ctx, &t.st, t.d, 12, 3, bgi_color_index(4));
    CHECK_INT(ix(&t, 22, 13), 4);
    /* lineto/linerel move the CP, line does not */
    bgi_moveto(&t.st, 1, 1);
    bgi_line(ctx, &t.st, t.d, 0, 0, 3, 3);
    CHECK(bgi_getx(&t.st) == 1 && bgi_gety(&t.st) == 1);
    bgi_lineto(ctx, &t.st, t.d, 4, 1);
    CHECK(bgi_getx(&t.st) == 4 && bgi_gety(&t.st) == 1);
    bgi_linerel(ctx, &t.st, t.d, 2, 3);
    CHECK(bgi_getx(&t.st) == 6 && bgi_gety(&t.st) == 4);
    bgi_moverel(&t.st, -1, -1);
    CHECK(bgi_getx(&t.st) == 5 && bgi_gety(&t.st) == 3);
    /* clearviewport clears only the viewport; cleardevice everything */
    bgi_clearviewport(&t.st, t.d);
    CHECK_INT(ix(&t, 12, 13), 0);
    CHECK_INT(ix(&t, 22, 13), 4);
    CHECK(bgi_getx(&t.st) == 0);
    bgi_cleardevice(&t.st, t.d);
    CHECK_INT(count(&t, 0), 900);
    /* invalid viewports are refused and change nothing */
    CHECK_INT(bgi_setviewport(ctx, &t.st, t.d, 5, 5, 4, 9, 1), RS_ERR);
    CHECK_STR(ctx->err, "invalid viewport (5,5)-(4,9) for a 30x30 screen");
    CHECK_INT(bgi_setviewport(ctx, &t.st, t.d, 0, 0, 30, 9, 1), RS_ERR);
    CHECK_INT(t.st.vp_left, 10);
    CHECK_INT(bgi_graphresult(&t.st), BGI_grError);
    t_close(&t);
}

static void test_shapes(void)
{
    T t;
    t_open(&t, 8, 6);
    RsCtx *ctx = &t.ctx;
    /* XOR rectangle: corners drawn once, so twice erases it completely */
    bgi_setwritemode(ctx, &t.st, BGI_XOR_PUT);
    bgi_rectangle(ctx, &t.st, t.d, 1, 1, 6, 4);
    CHECK_INT(count(&t, 15), 2 * (6 + 4) - 4);
    bgi_rectangle(ctx, &t.st, t.d, 6, 4, 1, 1);
    CHECK_INT(count(&t, 0), 48);
    /* XOR applies to lines but not to bar */
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_RED));
    bgi_bar(ctx, &t.st, t.d, 0, 0, 7, 5);
    bgi_bar(ctx, &t.st, t.d, 0, 0, 7, 5);
    CHECK_INT(count(&t, BGI_RED), 48);
    CHECK_INT(bgi_setwritemode(ctx, &t.st, 7), RS_ERR);
    t_close(&t);

    /* bar has no outline; bar3d = bar + rectangle + 45-degree depth edges */
    t_open(&t, 40, 45);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_RED));
    bgi_bar(ctx, &t.st, t.d, 2, 2, 8, 8);
    CHECK_INT(count(&t, 15), 0);
    CHECK_INT(count(&t, BGI_RED), 49);
    bgi_cleardevice(&t.st, t.d);
    bgi_bar3d(ctx, &t.st, t.d, 10, 20, 30, 40, 5, 1);
    CHECK_INT(ix(&t, 20, 30), BGI_RED);
    CHECK_INT(ix(&t, 10, 30), 15);  /* front rectangle */
    CHECK_INT(ix(&t, 12, 18), 15);  /* top-left depth edge (10,20)-(15,15) */
    CHECK_INT(ix(&t, 25, 15), 15);  /* back top edge */
    CHECK_INT(ix(&t, 35, 30), 15);  /* back right edge */
    CHECK_INT(ix(&t, 33, 37), 15);  /* bottom-right depth edge (30,40)-(35,35) */
    CHECK_INT(ix(&t, 33, 30), 0);   /* the side face is not filled */
    bgi_cleardevice(&t.st, t.d);
    bgi_bar3d(ctx, &t.st, t.d, 10, 20, 30, 40, 5, 0);
    CHECK_INT(ix(&t, 12, 18), 0);   /* no top */
    CHECK_INT(ix(&t, 25, 15), 0);
    CHECK_INT(ix(&t, 35, 30), 15);
    t_close(&t);

    /* fillpoly closes the polygon, drawpoly does not */
    int tri[] = {1, 1, 9, 1, 1, 9};
    t_open(&t, 11, 11);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_GREEN));
    CHECK_INT(bgi_drawpoly(ctx, &t.st, t.d, 3, tri), RS_OK);
    CHECK_INT(ix(&t, 1, 5), 0); /* the closing edge (1,9)-(1,1) is not drawn */
    CHECK_INT(ix(&t, 5, 5), 15);
    CHECK_INT(bgi_fillpoly(ctx, &t.st, t.d, 3, tri), RS_OK);
    CHECK_INT(ix(&t, 1, 5), 15); /* fillpoly outlines it */
    CHECK_INT(ix(&t, 3, 3), BGI_GREEN);
    CHECK_INT(bgi_fillpoly(ctx, &t.st, t.d, 2, tri), RS_ERR);
    CHECK_STR(ctx->err, "fillpoly needs 3..4194304 points (got 2)");
    CHECK_INT(bgi_drawpoly(ctx, &t.st, t.d, 0, tri), RS_ERR);
    t_close(&t);
}

static void test_curves_and_arccoords(void)
{
    T t;
    t_open(&t, 40, 40);
    RsCtx *ctx = &t.ctx;
    CHECK_INT(bgi_arc(ctx, &t.st, t.d, 20, 20, 0, 90, 10), RS_OK);
    BgiArcCoords a;
    bgi_getarccoords(&t.st, &a);
    CHECK(a.x == 20 && a.y == 20 && a.xstart == 30 && a.ystart == 20 && a.xend == 20 &&
          a.yend == 10);
    CHECK_INT(ix(&t, 30, 20), 15);
    CHECK_INT(ix(&t, 20, 10), 15);
    CHECK_INT(ix(&t, 10, 20), 0);
    /* pieslice: filled wedge, arc and two radii */
    bgi_cleardevice(&t.st, t.d);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_BLUE));
    CHECK_INT(bgi_pieslice(ctx, &t.st, t.d, 20, 20, 0, 90, 10), RS_OK);
    CHECK_INT(ix(&t, 24, 16), BGI_BLUE);
    CHECK_INT(ix(&t, 25, 20), 15); /* radius to 0 degrees */
    CHECK_INT(ix(&t, 20, 15), 15); /* radius to 90 degrees */
    CHECK_INT(ix(&t, 16, 24), 0);
    /* sector and fillellipse */
    bgi_cleardevice(&t.st, t.d);
    CHECK_INT(bgi_fillellipse(ctx, &t.st, t.d, 20, 20, 12, 6), RS_OK);
    CHECK_INT(ix(&t, 20, 20), BGI_BLUE);
    CHECK_INT(ix(&t, 8, 20), 15);
    CHECK_INT(ix(&t, 20, 14), 15);
    CHECK_INT(ix(&t, 20, 13), 0);
    CHECK_INT(bgi_sector(ctx, &t.st, t.d, 20, 20, 180, 270, 10, 5), RS_OK);
    bgi_getarccoords(&t.st, &a);
    CHECK(a.xstart == 10 && a.ystart == 20 && a.xend == 20 && a.yend == 25);
    /* radius 0 and negative */
    CHECK_INT(bgi_circle(ctx, &t.st, t.d, 2, 2, 0), RS_OK);
    CHECK_INT(ix(&t, 2, 2), 15);
    CHECK_INT(bgi_circle(ctx, &t.st, t.d, 2, 2, -1), RS_ERR);
    CHECK_STR(ctx->err, "radius must not be negative (got -1)");
    CHECK_INT(bgi_pieslice(ctx, &t.st, t.d, 2, 2, 0, 90, -3), RS_ERR);
    /* aspect ratio: circle's y radius = r * xasp / yasp */
    bgi_cleardevice(&t.st, t.d);
    bgi_setaspectratio(ctx, &t.st, 5000, 10000);
    bgi_circle(ctx, &t.st, t.d, 20, 20, 10);
    CHECK_INT(ix(&t, 20, 15), 15);
    CHECK_INT(ix(&t, 30, 20), 15);
    CHECK_INT(ix(&t, 20, 10), 0);
    t_close(&t);
}

static void test_floodfill(void)
{
    T t;
    t_open(&t, 20, 20);
    RsCtx *ctx = &t.ctx;
    bgi_rectangle(ctx, &t.st, t.d, 2, 2, 12, 12);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_CYAN));
    CHECK_INT(bgi_floodfill(ctx, &t.st, t.d, 5, 5, bgi_color_index(BGI_WHITE)), RS_OK);
    CHECK_INT(count(&t, BGI_CYAN), 81);
    CHECK_INT(ix(&t, 1, 1), 0);
    /* a seed on the border does nothing */
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_RED));
    CHECK_INT(bgi_floodfill(ctx, &t.st, t.d, 2, 5, bgi_color_index(BGI_WHITE)), RS_OK);
    CHECK_INT(count(&t, BGI_RED), 0);
    /* outside: fills up to the viewport edge and no further */
    bgi_setviewport(ctx, &t.st, t.d, 0, 0, 15, 15, 0);
    CHECK_INT(bgi_floodfill(ctx, &t.st, t.d, 0, 0, bgi_color_index(BGI_WHITE)), RS_OK);
    CHECK_INT(count(&t, BGI_RED), 16 * 16 - 11 * 11);
    CHECK_INT(ix(&t, 16, 16), 0);
    t_close(&t);
    /* 4-connected: a diagonal (Bresenham) border holds */
    t_open(&t, 10, 10);
    bgi_line(ctx, &t.st, t.d, 0, 9, 9, 0);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_RED));
    bgi_floodfill(ctx, &t.st, t.d, 0, 0, bgi_color_index(BGI_WHITE));
    CHECK_INT(count(&t, BGI_RED), 45);
    /* the course's 8-connected boundary fill leaks */
    bgi_cleardevice(&t.st, t.d);
    bgi_line(ctx, &t.st, t.d, 0, 9, 9, 0);
    bgi_boundary_fill(ctx, &t.st, t.d, 0, 0, bgi_color_index(BGI_WHITE), 8);
    CHECK_INT(count(&t, BGI_RED), 90);
    /* flood fill replaces one colour: 4-connected only the lower half,
     * 8-connected crosses the diagonal */
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_GREEN));
    bgi_flood_fill(ctx, &t.st, t.d, 9, 9, 4);
    CHECK_INT(count(&t, BGI_GREEN), 45);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_BROWN));
    bgi_flood_fill(ctx, &t.st, t.d, 9, 9, 8);
    CHECK_INT(count(&t, BGI_BROWN), 45);
    bgi_flood_fill(ctx, &t.st, t.d, 0, 0, 8);
    CHECK_INT(count(&t, BGI_BROWN), 90);
    CHECK_INT(count(&t, 15), 10);
    t_close(&t);
}

static void test_text(void)
{
    T t;
    t_open(&t, 64, 24);
    RsCtx *ctx = &t.ctx;
    CHECK_INT(bgi_textwidth(&t.st, "Hello"), 40);
    CHECK_INT(bgi_textheight(&t.st, "Hello"), 8);
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 3);
    CHECK_INT(bgi_textwidth(&t.st, "Hello"), 120);
    CHECK_INT(bgi_textheight(&t.st, "Hello"), 24);
    CHECK_INT(bgi_textwidth(&t.st, ""), 0);
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 0);
    bgi_setusercharsize(ctx, &t.st, 2, 1, 3, 1);
    CHECK_INT(bgi_textwidth(&t.st, "ab"), 32);
    CHECK_INT(bgi_textheight(&t.st, "ab"), 24);
    /* stroked fonts: Borland's heights (TRIPLEX charsize 4 = 31, SMALL
     * charsize 1 = 5), as strokes or, without the stroke table, the 8x8
     * font at those heights (rt_bgi_stroke.c tests the strokes) */
    bgi_settextstyle(ctx, &t.st, BGI_TRIPLEX_FONT, BGI_HORIZ_DIR, 4);
    CHECK_INT(bgi_textheight(&t.st, "x"), 31);
    if (!bgi_stroke_available(BGI_TRIPLEX_FONT))
        CHECK_INT(bgi_textwidth(&t.st, "xyz"), 93);
    bgi_settextstyle(ctx, &t.st, BGI_SMALL_FONT, BGI_HORIZ_DIR, 1);
    CHECK_INT(bgi_textheight(&t.st, "x"), 5);
    CHECK_INT(bgi_settextstyle(ctx, &t.st, 11, 0, 1), RS_ERR);
    CHECK_INT(bgi_graphresult(&t.st), BGI_grInvalidFontNum);
    CHECK_INT(bgi_settextjustify(ctx, &t.st, 3, 0), RS_ERR);
    CHECK_INT(bgi_setusercharsize(ctx, &t.st, 1, 0, 1, 1), RS_ERR);

    /* the glyph of 'A' at charsize 1 and as 2x2 blocks at charsize 2 */
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 1);
    bgi_outtextxy(ctx, &t.st, t.d, 3, 4, "A");
    const uint8_t *g = font8x8_glyph('A');
    int bad = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            bad += (ix(&t, 3 + x, 4 + y) == 15) != ((g[y] >> (7 - x)) & 1);
    CHECK_INT(bad, 0);
    bgi_cleardevice(&t.st, t.d);
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 2);
    bgi_outtextxy(ctx, &t.st, t.d, 0, 0, "A");
    bad = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            bad += (ix(&t, x, y) == 15) != ((g[y / 2] >> (7 - x / 2)) & 1);
    CHECK_INT(bad, 0);
    /* vertical: rotated 90 degrees counter-clockwise, glyph (u, v) at
     * (x + v, y + 8 - 1 - u) */
    bgi_cleardevice(&t.st, t.d);
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_VERT_DIR, 1);
    bgi_outtextxy(ctx, &t.st, t.d, 10, 2, "A");
    bad = 0;
    for (int v = 0; v < 8; v++)
        for (int u = 0; u < 8; u++)
            bad += (ix(&t, 10 + v, 2 + 7 - u) == 15) != ((g[v] >> (7 - u)) & 1);
    CHECK_INT(bad, 0);
    /* justification: centred both ways around (32, 12): box 16x8 at (24, 8) */
    bgi_cleardevice(&t.st, t.d);
    bgi_settextstyle(ctx, &t.st, BGI_DEFAULT_FONT, BGI_HORIZ_DIR, 1);
    bgi_settextjustify(ctx, &t.st, BGI_CENTER_TEXT, BGI_CENTER_TEXT);
    bgi_outtextxy(ctx, &t.st, t.d, 32, 12, "HH");
    int minx = 99, maxx = -1, miny = 99, maxy = -1;
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 64; x++)
            if (ix(&t, x, y) == 15) {
                minx = x < minx ? x : minx, maxx = x > maxx ? x : maxx;
                miny = y < miny ? y : miny, maxy = y > maxy ? y : maxy;
            }
    CHECK(minx == 24 && maxx == 38 && miny == 8 && maxy == 14); /* H: columns 0..6, rows 0..6 */
    /* outtext moves the CP only for LEFT_TEXT + HORIZ_DIR */
    bgi_moveto(&t.st, 0, 0);
    bgi_outtext(ctx, &t.st, t.d, "abc");
    CHECK_INT(bgi_getx(&t.st), 0);
    bgi_settextjustify(ctx, &t.st, BGI_LEFT_TEXT, BGI_TOP_TEXT);
    bgi_outtext(ctx, &t.st, t.d, "abc");
    CHECK_INT(bgi_getx(&t.st), 24);
    bgi_outtextxy(ctx, &t.st, t.d, 0, 0, "abc");
    CHECK_INT(bgi_getx(&t.st), 24);
    /* text is clipped at the viewport, pixel by pixel */
    bgi_cleardevice(&t.st, t.d);
    bgi_setviewport(ctx, &t.st, t.d, 0, 0, 5, 23, 1);
    bgi_outtextxy(ctx, &t.st, t.d, 0, 0, "HHHH");
    CHECK_INT(ix(&t, 6, 3), 0);
    CHECK_INT(ix(&t, 5, 3), 15);
    t_close(&t);
}

/* A stand-in outline renderer that records its calls. */
typedef struct FakeFont {
    int draws;
    double m4, m5, x, y;
} FakeFont;

static int fake_draw(void *ud, RsCtx *ctx, RsCanvas *c, const RsPaint *p, const BgiTextStyle *ts,
                     const double m[6], double x, double y, const char *s, bool aa)
{
    (void)ctx, (void)c, (void)p, (void)ts, (void)s, (void)aa;
    FakeFont *f = ud;
    f->draws++;
    f->m4 = m[4], f->m5 = m[5], f->x = x, f->y = y;
    return RS_OK;
}

static void fake_measure(void *ud, const BgiTextStyle *ts, const char *s, int *w, int *h)
{
    (void)ud;
    *w = (int)strlen(s) * 7 * ts->charsize;
    *h = 11 * ts->charsize;
}

static void test_outline_hook(void)
{
    T t;
    t_open(&t, 40, 40);
    FakeFont ff = {0, 0, 0, 0, 0};
    BgiOutlineFont of = {fake_draw, fake_measure, &ff};
    t.st.outline = &of;
    t.st.outline_first = true;
    bgi_setviewport(&t.ctx, &t.st, t.d, 5, 6, 39, 39, 1);
    /* the default font never uses the hook */
    bgi_outtextxy(&t.ctx, &t.st, t.d, 1, 2, "ab");
    CHECK_INT(ff.draws, 0);
    CHECK(count(&t, 15) > 0);
    CHECK_INT(bgi_textwidth(&t.st, "ab"), 16);
    bgi_clearviewport(&t.st, t.d);
    bgi_settextstyle(&t.ctx, &t.st, BGI_GOTHIC_FONT, BGI_HORIZ_DIR, 2);
    CHECK_INT(bgi_textwidth(&t.st, "ab"), 28);
    CHECK_INT(bgi_textheight(&t.st, "ab"), 22);
    bgi_outtextxy(&t.ctx, &t.st, t.d, 1, 2, "ab");
    CHECK_INT(ff.draws, 1);
    CHECK(ff.m4 == 5 && ff.m5 == 6 && ff.x == 1 && ff.y == 2);
    CHECK_INT(count(&t, 15), 0);
    /* outtext still moves the CP by the hook's width */
    bgi_outtext(&t.ctx, &t.st, t.d, "abc");
    CHECK_INT(bgi_getx(&t.st), 42);
    t_close(&t);
}

static void test_images(void)
{
    T t;
    t_open(&t, 16, 8);
    RsCtx *ctx = &t.ctx;
    CHECK_INT(bgi_imagesize(0, 0, 3, 1), 4 + 5 * 8);
    CHECK_INT(bgi_imagesize(3, 1, 0, 0), 4 + 5 * 8);
    CHECK_INT(bgi_imagesize(0, 0, 20000, 0), 0);
    bgi_putpixel(ctx, &t.st, t.d, 0, 0, bgi_color_index(5));
    bgi_putpixel(ctx, &t.st, t.d, 1, 0, bgi_color_index(12));
    bgi_putpixel(ctx, &t.st, t.d, 0, 1, bgi_color_index(3));
    BgiImage *im = bgi_getimage(ctx, &t.st, t.d, 0, 0, 1, 1);
    CHECK(im && im->w == 2 && im->h == 2);
    /* COPY, then OR / AND / XOR / NOT on the indices */
    bgi_putimage(ctx, &t.st, t.d, 4, 0, im, BGI_COPY_PUT);
    CHECK(ix(&t, 4, 0) == 5 && ix(&t, 5, 0) == 12 && ix(&t, 4, 1) == 3 && ix(&t, 5, 1) == 0);
    bgi_putimage(ctx, &t.st, t.d, 5, 0, im, BGI_OR_PUT); /* 12|5=13, 0|12, 0|3, 0|0 */
    CHECK(ix(&t, 5, 0) == 13 && ix(&t, 6, 0) == 12 && ix(&t, 5, 1) == 3);
    bgi_putimage(ctx, &t.st, t.d, 4, 0, im, BGI_AND_PUT); /* 5&5, 13&12, 3&3, 3&0 */
    CHECK(ix(&t, 4, 0) == 5 && ix(&t, 5, 0) == 12 && ix(&t, 4, 1) == 3 && ix(&t, 5, 1) == 0);
    bgi_putimage(ctx, &t.st, t.d, 4, 0, im, BGI_XOR_PUT); /* x ^ x = 0 */
    CHECK(ix(&t, 4, 0) == 0 && ix(&t, 5, 0) == 0 && ix(&t, 4, 1) == 0);
    bgi_putimage(ctx, &t.st, t.d, 8, 0, im, BGI_NOT_PUT); /* ~5 = 10, ~12 = 3, ~3 = 12, ~0 = 15 */
    CHECK(ix(&t, 8, 0) == 10 && ix(&t, 9, 0) == 3 && ix(&t, 8, 1) == 12 && ix(&t, 9, 1) == 15);
    /* clipped to the viewport and the screen */
    bgi_setviewport(ctx, &t.st, t.d, 0, 4, 14, 7, 1);
    bgi_putimage(ctx, &t.st, t.d, 14, 3, im, BGI_COPY_PUT);
    CHECK_INT(ix(&t, 14, 7), 5);
    CHECK_INT(ix(&t, 15, 7), 0);
    CHECK_INT(bgi_putimage(ctx, &t.st, t.d, 0, 0, im, 9), RS_ERR);
    bgi_image_free(ctx, im);
    /* off-screen parts read as background */
    im = bgi_getimage(ctx, &t.st, t.d, -3, -20, 0, -4);
    CHECK(im && im->index[0] == 0);
    bgi_image_free(ctx, im);
    CHECK(bgi_getimage(ctx, &t.st, t.d, 0, 0, 100000, 0) == NULL);
    t_close(&t);
}

static void test_transforms(void)
{
    /* an integer translation is exact: same pixels as drawing shifted */
    T a, b;
    t_open(&a, 40, 40);
    t_open(&b, 40, 40);
    a.st.m[4] = 7;
    a.st.m[5] = -3;
    bgi_circle(&a.ctx, &a.st, a.d, 10, 15, 8);
    bgi_rectangle(&a.ctx, &a.st, a.d, 2, 5, 20, 25);
    bgi_outtextxy(&a.ctx, &a.st, a.d, 3, 30, "Hi");
    bgi_circle(&b.ctx, &b.st, b.d, 17, 12, 8);
    bgi_rectangle(&b.ctx, &b.st, b.d, 9, 2, 27, 22);
    bgi_outtextxy(&b.ctx, &b.st, b.d, 10, 27, "Hi");
    CHECK(screen_hash(&a) == screen_hash(&b));
    t_close(&a);
    t_close(&b);

    /* rotation and shear: a rectangle becomes a 4-gon, a circle an ellipse */
    T t;
    t_open(&t, 160, 120);
    RsCtx *ctx = &t.ctx;
    double c30 = cos(30 * 3.14159265358979323846 / 180), s30 = sin(30 * 3.14159265358979323846 / 180);
    double rot[6] = {c30, -s30, s30, c30, 0, 0};
    memcpy(t.st.m, rot, sizeof rot);
    t.st.m[4] = 30;
    t.st.m[5] = 40;
    bgi_setfillstyle(ctx, &t.st, BGI_HATCH_FILL, bgi_color_index(BGI_LIGHTBLUE));
    bgi_bar(ctx, &t.st, t.d, 0, 0, 50, 30);
    bgi_rectangle(ctx, &t.st, t.d, 0, 0, 50, 30);
    double shear[6] = {1, 0, 0.6, 1, 40, 10};
    memcpy(t.st.m, shear, sizeof shear);
    bgi_setcolor(&t.st, bgi_color_index(BGI_YELLOW));
    bgi_circle(ctx, &t.st, t.d, 30, 50, 30);
    bgi_setfillstyle(ctx, &t.st, BGI_SOLID_FILL, bgi_color_index(BGI_RED));
    bgi_pieslice(ctx, &t.st, t.d, 30, 50, 30, 120, 20);
    bgi_outtextxy(ctx, &t.st, t.d, 5, 90, "Shear");
    save_png(&t, "rt_bgi_transform.png"); /* golden: viewed and checked by eye */
    CHECK(screen_hash(&t) == 0x02f1d5a7019e8761ULL);
    /* anti-aliased: partial coverage, no palette index on edge pixels */
    bgi_cleardevice(&t.st, t.d);
    t.st.aa = true;
    memcpy(t.st.m, rot, sizeof rot);
    t.st.m[4] = 80;
    t.st.m[5] = 60;
    bgi_setcolor(&t.st, bgi_color_index(BGI_WHITE));
    bgi_circle(ctx, &t.st, t.d, 0, 0, 40);
    bgi_line(ctx, &t.st, t.d, -70, -50, 70, 50);
    bgi_fillellipse(ctx, &t.st, t.d, 0, 0, 20, 10);
    save_png(&t, "rt_bgi_aa.png");
    CHECK(count(&t, RS_NOINDEX) > 100);
    CHECK(screen_hash(&t) == 0x48115c8e154228e4ULL);
    t_close(&t);
}


static int stop_tick(void *ud, uint64_t work)
{
    (void)work;
    return ++*(int *)ud > 2;
}

static void test_bad_input(void)
{
    T t;
    t_open(&t, 32, 32);
    RsCtx *ctx = &t.ctx;
    /* huge and extreme integer coordinates: no hang, no overflow */
    CHECK_INT(bgi_line(ctx, &t.st, t.d, -1000000000, -1000000000, 1000000000, 1000000000),
              RS_OK);
    CHECK_INT(ix(&t, 7, 7), 15);
    CHECK_INT(bgi_line(ctx, &t.st, t.d, 2147483647, 5, -2147483647 - 1, 5), RS_OK);
    CHECK_INT(ix(&t, 20, 5), 15);
    CHECK_INT(bgi_circle(ctx, &t.st, t.d, 16, 16, 2147483647), RS_OK);
    CHECK_INT(bgi_fillellipse(ctx, &t.st, t.d, 16, 16, 1000000000, 1000000000), RS_OK);
    CHECK_INT(bgi_pieslice(ctx, &t.st, t.d, 2147483647, -2147483647, 0, 45, 2147483647), RS_OK);
    CHECK_INT(bgi_bar(ctx, &t.st, t.d, -2147483647, -2147483647, 2147483647, 2147483647), RS_OK);
    CHECK_INT(bgi_outtextxy(ctx, &t.st, t.d, 2147483647, 2147483647, "overflow?"), RS_OK);
    bgi_setviewport(ctx, &t.st, t.d, 31, 31, 31, 31, 1);
    CHECK_INT(bgi_linerel(ctx, &t.st, t.d, 2147483647, 2147483647), RS_OK);
    CHECK_INT(bgi_floodfill(ctx, &t.st, t.d, 2147483647, 0, bgi_color_index(1)), RS_OK);
    bgi_setviewport(ctx, &t.st, t.d, 0, 0, 31, 31, 1);
    /* NaN and inf in the float entry point, transforms that blow up */
    double poly[] = {0, 0, NAN, 3, 5, 5};
    CHECK_INT(bgi_scanfill(ctx, &t.st, t.d, poly, 3, D2_EVENODD), RS_ERR);
    CHECK_STR(ctx->err, "non-finite coordinate");
    t.st.m[0] = 1e300;
    t.st.m[3] = 1e300;
    CHECK_INT(bgi_circle(ctx, &t.st, t.d, 3, 3, 1e9), RS_ERR);
    CHECK_INT(bgi_rectangle(ctx, &t.st, t.d, 3, 3, 1000, 1000), RS_ERR);
    t.st.m[0] = NAN;
    CHECK_INT(bgi_line(ctx, &t.st, t.d, 0, 0, 5, 5), RS_ERR);
    CHECK_INT(bgi_putpixel(ctx, &t.st, t.d, 0, 0, bgi_color_index(1)), RS_OK);
    CHECK_INT(bgi_getpixel(&t.st, t.d, 0, 0).index, 0);
    memcpy(t.st.m, (double[]){1, 0, 0, 1, 0, 0}, sizeof t.st.m);
    t_close(&t);

    /* out of memory: a clear error, the fills report grNoFloodMem/grNoScanMem */
    for (int n = 0; n < 6; n++) {
        t_open(&t, 64, 4000);
        CHECK_INT(img_layer_index(&t.ctx, t.d, t.d->layers[0]), RS_OK); /* not the fills' */
        t.ctx.alloc = failing_alloc;
        alloc_budget = n;
        int r = bgi_floodfill(&t.ctx, &t.st, t.d, 5, 5, bgi_color_index(BGI_WHITE));
        CHECK(r == RS_OK || (r == RS_ERR && strcmp(t.ctx.err, "out of memory") == 0 &&
                             bgi_graphresult(&t.st) == BGI_grNoFloodMem));
        alloc_budget = n;
        r = bgi_fillellipse(&t.ctx, &t.st, t.d, 30, 2000, 20, 1900);
        CHECK(r == RS_OK || (r == RS_ERR && bgi_graphresult(&t.st) == BGI_grNoScanMem));
        alloc_budget = n;
        int big[2 * 100];
        for (int i = 0; i < 100; i++)
            big[2 * i] = (i * 37) % 64, big[2 * i + 1] = (i * 91) % 4000;
        r = bgi_fillpoly(&t.ctx, &t.st, t.d, 100, big);
        CHECK(r == RS_OK || (r == RS_ERR && strcmp(t.ctx.err, "out of memory") == 0));
        alloc_budget = 1000;
        t.ctx.alloc = NULL;
        rs_ctx_init(&t.ctx);
        t_close(&t);
    }
    /* a tick hook that says stop ends a long fill with RS_STOP */
    t_open(&t, 512, 512);
    int calls = 0;
    t.ctx.tick = stop_tick;
    t.ctx.tick_ud = &calls;
    CHECK_INT(bgi_floodfill(&t.ctx, &t.st, t.d, 5, 5, bgi_color_index(BGI_WHITE)), RS_STOP);
    CHECK_STR(t.ctx.err, "stopped");
    t_close(&t);
}

int main(void)
{
    test_defaults();
    test_colors_and_palette();
    test_fill_patterns();
    test_line_styles();
    test_viewport_and_cp();
    test_shapes();
    test_curves_and_arccoords();
    test_floodfill();
    test_text();
    test_outline_hook();
    test_images();
    test_transforms();
    test_bad_input();
    return check_done("rt_bgi");
}
