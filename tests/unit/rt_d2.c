/* Unit tests of runtime/d2: exact pixel sets of the course's algorithms
 * (derived by hand in the comments), styles, patterns, clipping, fills,
 * the clipping algorithms and bad input. */
#include "check.h"
#include "raster2d/d2.h"
#include "raster2d/d2_span.h"
#include "image/doc.h"
#include "codec/png_io.h"

#include <stdlib.h>

/* The pixels of the current layer as rows of '.' (index 0) and 'X' (any
 * other index or colour), for comparison with a hand-drawn picture. */
static int matches(ImgDoc *d, const char *const *rows, const char *what)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    int ok = 1;
    for (int y = 0; y < d->h; y++)
        for (int x = 0; x < d->w; x++) {
            uint8_t rgba[4], idx;
            rs_read(&c, x, y, rgba, &idx);
            char got = idx == 0 ? '.' : 'X';
            if (rows[y][x] != got)
                ok = 0;
        }
    if (!ok) {
        fprintf(stderr, "%s: got\n", what);
        for (int y = 0; y < d->h; y++) {
            fputs("  ", stderr);
            for (int x = 0; x < d->w; x++) {
                uint8_t rgba[4], idx;
                rs_read(&c, x, y, rgba, &idx);
                fputc(idx == 0 ? '.' : 'X', stderr);
            }
            fputc('\n', stderr);
        }
    }
    return ok;
}

/* A fresh w x h document (palette index 0 everywhere) and its canvas. */
static ImgDoc *fresh(RsCtx *ctx, int w, int h, RsCanvas *c)
{
    ImgDoc *d = img_doc_new(ctx, w, h);
    img_doc_canvas(d, c);
    return d;
}

static int count_index(ImgDoc *d, int want)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    int n = 0;
    for (int y = 0; y < d->h; y++)
        for (int x = 0; x < d->w; x++) {
            uint8_t rgba[4], idx;
            rs_read(&c, x, y, rgba, &idx);
            n += idx == want;
        }
    return n;
}

static int index_at(ImgDoc *d, int x, int y)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    uint8_t rgba[4], idx;
    if (!rs_read(&c, x, y, rgba, &idx))
        return -1;
    return idx;
}

static void test_lines(RsCtx *ctx)
{
    RsCanvas c;
    ImgDoc *d = fresh(ctx, 6, 3, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    /* (0,0)-(5,2): k(i) = ceil(0.4 i - 0.5) = 0,0,1,1,2,2 */
    static const char *b52[] = {"XX....", "..XX..", "....XX"};
    d2_line_bresenham(&c, 0, 0, 5, 2, &w);
    CHECK(matches(d, b52, "bresenham (0,0)-(5,2)"));
    img_doc_free(ctx, d);

    /* (0,0)-(4,2): a tie at every odd step. Bresenham rounds ties towards
     * the start: k = ceil(0.5 i - 0.5) = 0,0,1,1,2. DDA rounds half up:
     * floor(0.5 i + 0.5) = 0,1,1,2,2. */
    static const char *b42[] = {"XX...", "..XX.", "....X"};
    static const char *dda42[] = {"X....", ".XX..", "...XX"};
    d = fresh(ctx, 5, 3, &c);
    d2_line_bresenham(&c, 0, 0, 4, 2, &w);
    CHECK(matches(d, b42, "bresenham (0,0)-(4,2)"));
    img_doc_free(ctx, d);
    d = fresh(ctx, 5, 3, &c);
    d2_line_bresenham(&c, 4, 2, 0, 0, &w); /* reversed: same pixels */
    CHECK(matches(d, b42, "bresenham (4,2)-(0,0)"));
    img_doc_free(ctx, d);
    d = fresh(ctx, 5, 3, &c);
    d2_line_dda(&c, 0, 0, 4, 2, &w);
    CHECK(matches(d, dda42, "dda (0,0)-(4,2)"));
    img_doc_free(ctx, d);

    /* steep line (1,0)-(2,4): y-major, k = ceil(0.25 i - 0.5) = 0,0,0,1,1 */
    static const char *steep[] = {".X.", ".X.", ".X.", "..X", "..X"};
    d = fresh(ctx, 3, 5, &c);
    d2_line_bresenham(&c, 1, 0, 2, 4, &w);
    CHECK(matches(d, steep, "steep"));
    img_doc_free(ctx, d);

    /* zero-length line: one pixel */
    static const char *dot[] = {"...", ".X.", "..."};
    d = fresh(ctx, 3, 3, &c);
    d2_line_bresenham(&c, 1, 1, 1, 1, &w);
    CHECK(matches(d, dot, "zero length"));
    img_doc_free(ctx, d);
    d = fresh(ctx, 3, 3, &c);
    d2_line_dda(&c, 1, 1, 1, 1, &w);
    CHECK(matches(d, dot, "zero length dda"));
    img_doc_free(ctx, d);
}

static void test_styles(RsCtx *ctx)
{
    RsCanvas c;
    static const struct {
        unsigned pat;
        const char *row;
    } st[] = {
        {D2_STYLE_SOLID, "XXXXXXXXXXXXXXXXXXXX"},
        {D2_STYLE_DOTTED, "XX..XX..XX..XX..XX.."},   /* CCCC */
        {D2_STYLE_CENTER, "XXXXXX...XXXX...XXXX"},   /* FC78 */
        {D2_STYLE_DASHED, "XXXXX...XXXXX...XXXX"},   /* F8F8 */
        {0x8001, "X..............XX..."},             /* user pattern */
    };
    for (int i = 0; i < 5; i++) {
        ImgDoc *d = fresh(ctx, 20, 1, &c);
        RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
        D2Pen pen = d2_pen(&w);
        pen.pattern = (uint16_t)st[i].pat;
        d2_line(&c, 0, 0, 19, 0, &pen);
        const char *rows[] = {st[i].row};
        CHECK(matches(d, rows, "line style"));
        img_doc_free(ctx, d);
        /* the pattern starts at the first endpoint, also when drawn right to left */
        d = fresh(ctx, 20, 1, &c);
        d2_line(&c, 19, 0, 0, 0, &pen);
        char rev[21];
        for (int k = 0; k < 20; k++)
            rev[k] = st[i].row[19 - k];
        rev[20] = 0;
        const char *rrows[] = {rev};
        CHECK(matches(d, rrows, "line style reversed"));
        img_doc_free(ctx, d);
    }
    /* thickness 3 adds a pixel each side across the minor axis */
    static const char *thick[] = {"......", ".XXXX.", ".XXXX.", ".XXXX.", "......"};
    ImgDoc *d = fresh(ctx, 6, 5, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    D2Pen pen = d2_pen(&w);
    pen.thickness = 3;
    d2_line(&c, 1, 2, 4, 2, &pen);
    CHECK(matches(d, thick, "thick horizontal"));
    img_doc_free(ctx, d);
    static const char *thickd[] = {".X...", ".XX..", ".XXX.", "..XXX", "...XX", "....X"};
    d = fresh(ctx, 5, 6, &c);
    d2_line(&c, 1, 1, 4, 4, &pen); /* 45 degrees counts as x-major: y-1..y+1 */
    CHECK(matches(d, thickd, "thick diagonal"));
    img_doc_free(ctx, d);
    /* thickness 2: offsets 0..1 */
    static const char *t2[] = {"....", "XXXX", "XXXX", "...."};
    d = fresh(ctx, 4, 4, &c);
    pen.thickness = 2;
    d2_line(&c, 0, 1, 3, 1, &pen);
    CHECK(matches(d, t2, "thickness 2"));
    img_doc_free(ctx, d);
}

static void test_curves(RsCtx *ctx)
{
    RsCanvas c;
    /* midpoint circle r=3: d=-2 -> E (1,3), d=1 -> SE (2,2); octant
     * points (0,3) (1,3) (2,2), mirrored 8 ways: 16 pixels */
    static const char *c3[] = {"..XXX..", ".X...X.", "X.....X", "X.....X",
                               "X.....X", ".X...X.", "..XXX.."};
    ImgDoc *d = fresh(ctx, 7, 7, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    CHECK_INT(d2_circle(ctx, &c, 3, 3, 3, &w), RS_OK);
    CHECK(matches(d, c3, "circle r=3"));
    CHECK_INT(count_index(d, 15), 16);
    img_doc_free(ctx, d);
    /* written once per pixel: XOR twice gives back the background */
    d = fresh(ctx, 7, 7, &c);
    RsPaint x = rs_paint_index(&d->pal, 15, RS_OP_XOR);
    d2_circle(ctx, &c, 3, 3, 3, &x);
    CHECK_INT(count_index(d, 15), 16);
    d2_circle(ctx, &c, 3, 3, 3, &x);
    CHECK_INT(count_index(d, 0), 49);
    img_doc_free(ctx, d);

    /* midpoint ellipse rx=4, ry=2 (4p: -24 -> (1,2) -12 -> (2,2) 8 -> (3,1)
     * 4 -> (4,0)), 4-way symmetric: 16 pixels */
    static const char *e42[] = {"..XXXXX..", ".X.....X.", "X.......X", ".X.....X.",
                                "..XXXXX.."};
    d = fresh(ctx, 9, 5, &c);
    CHECK_INT(d2_ellipse(ctx, &c, 4, 2, 4, 2, &w), RS_OK);
    CHECK(matches(d, e42, "ellipse 4x2"));
    CHECK_INT(count_index(d, 15), 16);
    img_doc_free(ctx, d);

    /* radius 0: the centre; negative: an error */
    d = fresh(ctx, 3, 3, &c);
    CHECK_INT(d2_circle(ctx, &c, 1, 1, 0, &w), RS_OK);
    CHECK_INT(count_index(d, 15), 1);
    CHECK_INT(d2_circle(ctx, &c, 1, 1, -2, &w), RS_ERR);
    CHECK_STR(ctx->err, "radius must not be negative (got -2)");
    CHECK_INT(d2_ellipse(ctx, &c, 1, 1, 3, -1, &w), RS_ERR);
    CHECK_INT(d2_arc(ctx, &c, 1, 1, -1, -1, 0, 90, 1, &w), RS_ERR);
    img_doc_free(ctx, d);

    /* arc r=3 from 0 to 90: the pixels of the circle with angle in
     * [0, 90]: (3,0) (3,1) (2,2) (1,3) (0,3) in the upper right */
    static const char *a90[] = {"...XX..", ".....X.", "......X", "......X",
                                ".......", ".......", "......."};
    d = fresh(ctx, 7, 7, &c);
    CHECK_INT(d2_arc(ctx, &c, 3, 3, 3, 3, 0, 90, 1, &w), RS_OK);
    CHECK(matches(d, a90, "arc 0..90"));
    img_doc_free(ctx, d);
    /* wrap rule: 270 -> 0 becomes 270 -> 360 (the lower right quarter) */
    static const char *a270[] = {".......", ".......", ".......", "......X",
                                 "......X", ".....X.", "...XX.."};
    d = fresh(ctx, 7, 7, &c);
    CHECK_INT(d2_arc(ctx, &c, 3, 3, 3, 3, 270, 0, 1, &w), RS_OK);
    CHECK(matches(d, a270, "arc 270..0"));
    img_doc_free(ctx, d);
    int st = 450; /* end 0 is raised by 720 to reach 450: span 270 from 90 */
    CHECK_INT(d2_arc_span(&st, 0), 270);
    CHECK_INT(st, 90);
    st = 90;
    CHECK_INT(d2_arc_span(&st, 0), 270);
    CHECK_INT(st, 90);
    st = -90;
    CHECK_INT(d2_arc_span(&st, 400), 360);
    CHECK_INT(st, 270);
    int px, py;
    d2_arc_point(10, 10, 5, 3, 90, &px, &py);
    CHECK_INT(px, 10);
    CHECK_INT(py, 7);
    d2_arc_point(10, 10, 5, 3, 45, &px, &py); /* 5 cos 45 = 3.54 -> 4, 3 sin 45 = 2.12 -> 2 */
    CHECK_INT(px, 14);
    CHECK_INT(py, 8);
}

static void test_thick_and_fill_curves(RsCtx *ctx)
{
    RsCanvas c;
    /* thickness 3 ring around r=3: rows of the filled r=4 circle minus the
     * filled r=1 circle (the 5-pixel plus) */
    ImgDoc *d = fresh(ctx, 9, 9, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    CHECK_INT(d2_arc(ctx, &c, 4, 4, 3, 3, 0, 360, 3, &w), RS_OK);
    static const char *ring[] = {"...XXX...", ".XXXXXXX.", ".XXXXXXX.", "XXXX.XXXX",
                                 "XXX...XXX", "XXXX.XXXX", ".XXXXXXX.", ".XXXXXXX.",
                                 "...XXX..."};
    CHECK(matches(d, ring, "thick ring"));
    img_doc_free(ctx, d);
    /* filled circle r=3: each row between its outline's outermost pixels */
    static const char *fc[] = {"..XXX..", ".XXXXX.", "XXXXXXX", "XXXXXXX",
                               "XXXXXXX", ".XXXXX.", "..XXX.."};
    d = fresh(ctx, 7, 7, &c);
    D2Fill f = d2_fill_solid(&w);
    CHECK_INT(d2_fill_ellipse(ctx, &c, 3, 3, 3, 3, &f), RS_OK);
    CHECK(matches(d, fc, "filled circle"));
    img_doc_free(ctx, d);
    /* pie 0..90 of r=3: the centre and the upper-right quarter */
    static const char *pie[] = {"...XX..", "...XXX.", "...XXXX", "...XXXX",
                                ".......", ".......", "......."};
    d = fresh(ctx, 7, 7, &c);
    CHECK_INT(d2_fill_pie(ctx, &c, 3, 3, 3, 3, 0, 90, &f), RS_OK);
    CHECK(matches(d, pie, "pie 0..90"));
    img_doc_free(ctx, d);
}

static void test_patterns(RsCtx *ctx)
{
    RsCanvas c;
    /* anchored to the canvas: pixel (x, y) shows bit 7 - x%8 of row y%8 */
    ImgDoc *d = fresh(ctx, 20, 12, &c);
    RsPaint fg = rs_paint_index(&d->pal, 14, RS_OP_COPY);
    RsPaint bg = rs_paint_index(&d->pal, 1, RS_OP_COPY);
    D2Fill f = {fg, bg, {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81}};
    d2_fill_rect(&c, 13, 10, 3, 5, &f);
    int bad = 0;
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 20; x++) {
            int in = x >= 3 && x <= 13 && y >= 5 && y <= 10;
            int want = !in ? 0 : ((f.pat[y & 7] >> (7 - (x & 7))) & 1) ? 14 : 1;
            bad += index_at(d, x, y) != want;
        }
    CHECK_INT(bad, 0);
    img_doc_free(ctx, d);
}

static void test_clip_algorithms(void)
{
    D2Window w = {0, 0, 10, 10};
    CHECK_INT(d2_outcode(&w, -1, 5), D2_LEFT);
    CHECK_INT(d2_outcode(&w, 11, -1), D2_RIGHT | D2_TOP);
    CHECK_INT(d2_outcode(&w, 5, 12), D2_BOTTOM);
    /* horizontal through: (-5,5)-(15,5) -> (0,5)-(10,5), two iterations */
    double x0 = -5, y0 = 5, x1 = 15, y1 = 5;
    int it;
    CHECK_INT(d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, &it), 1);
    CHECK_NEAR(x0, 0, 0);
    CHECK_NEAR(y0, 5, 0);
    CHECK_NEAR(x1, 10, 0);
    CHECK_INT(it, 2);
    /* (2,-3)-(8,13): x = 2 + 6 (y + 3) / 16: y=0 -> 3.125, y=10 -> 6.875 */
    x0 = 2, y0 = -3, x1 = 8, y1 = 13;
    CHECK_INT(d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, NULL), 1);
    CHECK_NEAR(x0, 3.125, 1e-12);
    CHECK_NEAR(y0, 0, 0);
    CHECK_NEAR(x1, 6.875, 1e-12);
    CHECK_NEAR(y1, 10, 0);
    double t0, t1;
    x0 = 2, y0 = -3, x1 = 8, y1 = 13;
    CHECK_INT(d2_clip_liang_barsky(&w, &x0, &y0, &x1, &y1, &t0, &t1), 1);
    CHECK_NEAR(t0, 3.0 / 16, 1e-15);
    CHECK_NEAR(t1, 13.0 / 16, 1e-15);
    CHECK_NEAR(x0, 3.125, 1e-12);
    CHECK_NEAR(x1, 6.875, 1e-12);
    /* trivially rejected, and a corner-cutting miss that needs iterations */
    x0 = 11, y0 = 0, x1 = 20, y1 = 5;
    CHECK_INT(d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, &it), 0);
    CHECK_INT(it, 0);
    x0 = -2, y0 = 3, x1 = 3, y1 = -2; /* x + y = 1 cuts the corner at (0,1)-(1,0) */
    CHECK_INT(d2_clip_liang_barsky(&w, &x0, &y0, &x1, &y1, NULL, NULL), 1);
    CHECK_NEAR(x0, 0, 1e-12);
    CHECK_NEAR(y0, 1, 1e-12);
    CHECK_NEAR(x1, 1, 1e-12);
    CHECK_NEAR(y1, 0, 1e-12);
    x0 = -5, y0 = 3, x1 = 3, y1 = -5; /* x + y = -2: misses the corner */
    CHECK_INT(d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, &it), 0);
    CHECK_INT(it, 1);
    x0 = -5, y0 = 3, x1 = 3, y1 = -5;
    CHECK_INT(d2_clip_liang_barsky(&w, &x0, &y0, &x1, &y1, NULL, NULL), 0);
    /* NaN is rejected, not propagated */
    x0 = NAN;
    CHECK_INT(d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, NULL), 0);
    CHECK_INT(d2_clip_liang_barsky(&w, &x0, &y0, &x1, &y1, NULL, NULL), 0);
}

static void test_sutherland_hodgman(RsCtx *ctx)
{
    /* the diamond |x-5| + |y-5| <= 7 clipped to [0,10]^2 is the octagon
     * (0,3) (3,0) (7,0) (10,3) (10,7) (7,10) (3,10) (0,7) */
    D2Window w = {0, 0, 10, 10};
    double dia[] = {-2, 5, 5, -2, 12, 5, 5, 12};
    double *out;
    int n;
    CHECK_INT(d2_clip_sutherland_hodgman(ctx, &w, dia, 4, &out, &n), RS_OK);
    static const double oct[] = {0, 3, 3, 0, 7, 0, 10, 3, 10, 7, 7, 10, 3, 10, 0, 7};
    CHECK_INT(n, 8);
    if (n == 8) {
        int start = -1;
        for (int i = 0; i < 8; i++)
            if (out[2 * i] == 0 && out[2 * i + 1] == 3)
                start = i;
        CHECK(start >= 0);
        double err = 0;
        for (int i = 0; i < 8 && start >= 0; i++) {
            int j = (start + i) % 8;
            err += fabs(out[2 * j] - oct[2 * i]) + fabs(out[2 * j + 1] - oct[2 * i + 1]);
        }
        CHECK_NEAR(err, 0, 1e-9);
    }
    rs_free(ctx, out);
    /* entirely outside: nothing; a NaN vertex: an error */
    double far[] = {20, 20, 30, 20, 25, 30};
    CHECK_INT(d2_clip_sutherland_hodgman(ctx, &w, far, 3, &out, &n), RS_OK);
    CHECK_INT(n, 0);
    CHECK(out == NULL);
    far[3] = NAN;
    CHECK_INT(d2_clip_sutherland_hodgman(ctx, &w, far, 3, &out, &n), RS_ERR);
    CHECK_STR(ctx->err, "non-finite coordinate");
}

static void test_polygons(RsCtx *ctx)
{
    RsCanvas c;
    /* centres inside [1,5) x [1,4): columns 1..4, rows 1..3 */
    ImgDoc *d = fresh(ctx, 6, 5, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    D2Fill f = d2_fill_solid(&w);
    double rect[] = {1, 1, 5, 1, 5, 4, 1, 4};
    CHECK_INT(d2_fill_poly(ctx, &c, rect, 4, D2_EVENODD, &f), RS_OK);
    static const char *r[] = {"......", ".XXXX.", ".XXXX.", ".XXXX.", "......"};
    CHECK(matches(d, r, "rectangle polygon"));
    img_doc_free(ctx, d);
    /* a pentagram: even-odd leaves the centre empty, non-zero fills it */
    double star[10];
    for (int k = 0; k < 5; k++) {
        double a = (90 + 144 * k) * 3.14159265358979323846 / 180;
        star[2 * k] = 20 + 18 * cos(a);
        star[2 * k + 1] = 20 - 18 * sin(a);
    }
    d = fresh(ctx, 40, 40, &c);
    CHECK_INT(d2_fill_poly(ctx, &c, star, 5, D2_EVENODD, &f), RS_OK);
    CHECK_INT(index_at(d, 20, 20), 0);
    CHECK_INT(index_at(d, 20, 5), 15);
    img_doc_free(ctx, d);
    d = fresh(ctx, 40, 40, &c);
    CHECK_INT(d2_fill_poly(ctx, &c, star, 5, D2_NONZERO, &f), RS_OK);
    CHECK_INT(index_at(d, 20, 20), 15);
    img_doc_free(ctx, d);
    /* two triangles sharing an edge do not overlap: XOR twice is never 0 */
    d = fresh(ctx, 10, 10, &c);
    RsPaint x = rs_paint_index(&d->pal, 15, RS_OP_XOR);
    D2Fill fx = d2_fill_solid(&x);
    double t1[] = {0.3, 0.2, 9.7, 0.5, 4.1, 9.6}, t2[] = {9.7, 0.5, 9.9, 9.9, 4.1, 9.6};
    d2_fill_poly(ctx, &c, t1, 3, D2_EVENODD, &fx);
    d2_fill_poly(ctx, &c, t2, 3, D2_EVENODD, &fx);
    int n1 = count_index(d, 15);
    d2_fill_poly(ctx, &c, (double[]){0.3, 0.2, 9.7, 0.5, 9.9, 9.9, 4.1, 9.6}, 4, D2_EVENODD,
                 &fx);
    CHECK_INT(count_index(d, 15), 0); /* the union XORed away exactly */
    CHECK(n1 > 40);
    img_doc_free(ctx, d);
    /* bad input */
    d = fresh(ctx, 10, 10, &c);
    CHECK_INT(d2_fill_poly(ctx, &c, rect, 2, D2_EVENODD, &f), RS_ERR);
    CHECK_STR(ctx->err, "a polygon needs at least 3 points (got 2)");
    double nan_poly[] = {0, 0, NAN, 1, 5, 5};
    CHECK_INT(d2_fill_poly(ctx, &c, nan_poly, 3, D2_EVENODD, &f), RS_ERR);
    CHECK_STR(ctx->err, "non-finite coordinate");
    double inf_poly[] = {0, 0, INFINITY, 1, 5, 5};
    CHECK_INT(d2_fill_poly(ctx, &c, inf_poly, 3, D2_EVENODD, &f), RS_ERR);
    /* 1e9 vertices: only the visible rows are scanned */
    double huge[] = {-1e9, -1e9, 1e9, -1e9, 1e9, 1e9, -1e9, 1e9};
    CHECK_INT(d2_fill_poly(ctx, &c, huge, 4, D2_NONZERO, &f), RS_OK);
    CHECK_INT(count_index(d, 15), 100);
    img_doc_free(ctx, d);
}

/* Reference rule for (px, py): winding number (nonzero) or parity of the
 * edges crossing the row at or left of px (half-open in y). *near is set
 * when a crossing lies within 1e-6 of px (rounding may go either way). */
static int ref_inside(const double *v, int n, double px, double py, D2Rule rule, int *near)
{
    int wind = 0, par = 0;
    for (int i = 0; i < n; i++) {
        const double *a = v + 2 * i, *b = v + 2 * ((i + 1) % n);
        int down = b[1] > a[1];
        const double *t = down ? a : b, *u = down ? b : a;
        if (a[1] == b[1] || py < t[1] || py >= u[1])
            continue;
        double x = t[0] + (py - t[1]) * (u[0] - t[0]) / (u[1] - t[1]);
        if (fabs(x - px) < 1e-6)
            *near = 1;
        if (x <= px) {
            par ^= 1;
            wind += down ? 1 : -1;
        }
    }
    return rule == D2_EVENODD ? par : wind != 0;
}

/* The scan-line fill agrees with the per-pixel rule on random polygons,
 * including edges that start and end between two rows (a regression: such
 * an edge was once counted on the next row). */
static void test_poly_reference(RsCtx *ctx)
{
    RsCanvas c;
    ImgDoc *d = fresh(ctx, 64, 64, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY), z = rs_paint_index(&d->pal, 0,
                                                                            RS_OP_COPY);
    D2Fill f = d2_fill_solid(&w), fz = d2_fill_solid(&z);
    uint64_t seed = 7;
    int bad = 0;
    for (int k = 0; k < 400; k++) {
        double v[16];
        int n = 3 + k % 6;
        for (int i = 0; i < 2 * n; i++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            v[i] = (double)(seed >> 40) / (1 << 24) * 70 - 3;
        }
        if (k == 0) { /* the regression: edge (50.03,2.39)-(40.91,2.66) between rows 2 and 3 */
            double r[] = {10.71, 1.66, 40.62, 45.51, 50.03, 2.39, 40.91, 2.66, 60.59, 4.23,
                          61.48, 0.72, 11.2, 53.73};
            memcpy(v, r, sizeof r);
            n = 7;
        }
        D2Rule rule = k & 1 ? D2_NONZERO : D2_EVENODD;
        d2_fill_rect(&c, 0, 0, 63, 63, &fz);
        d2_fill_poly(ctx, &c, v, n, rule, &f);
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) {
                int near = 0, want = ref_inside(v, n, x, y, rule, &near);
                if (!near && want != (index_at(d, x, y) == 15))
                    bad++;
            }
    }
    CHECK_INT(bad, 0);
    img_doc_free(ctx, d);
}

/* The span stores pick their stores by length: every length 1..100 at
 * every start 0..7 writes exactly pixels x0..x1 (RGBA and index), nothing
 * either side. */
static void test_span_stores(RsCtx *ctx)
{
    RsImage *img = rs_image_new(ctx, 120, 1, NULL);
    uint8_t index[120];
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, img, index, 120, &pal);
    RsPaint p = rs_paint_index(&pal, 9, RS_OP_COPY);
    static const uint8_t bg[4] = {1, 2, 3, 4};
    int bad = 0;
    for (int x0 = 0; x0 < 8; x0++)
        for (int n = 1; n <= 100; n++) {
            rs_image_fill(img, bg);
            memset(index, 0x77, sizeof index);
            d2_span_solid(&c, x0, x0 + n - 1, 0, &p);
            for (int x = 0; x < 120; x++) {
                int in = x >= x0 && x < x0 + n;
                bad += memcmp(rs_px(img, x, 0), in ? p.rgba : bg, 4) != 0;
                bad += index[x] != (in ? 9 : 0x77);
            }
        }
    CHECK_INT(bad, 0);
    rs_image_free(ctx, img);
}

/* Two canvases of 96x80 over their own RGBA and (with_index) index plane,
 * clipped alike, for drawing the same shapes two ways. */
typedef struct Twin {
    RsImage *img[2];
    uint8_t index[2][96 * 80];
    RsCanvas c[2];
} Twin;

static void twin_init(RsCtx *ctx, Twin *t, int with_index, const RsPalette *pal)
{
    for (int k = 0; k < 2; k++) {
        t->img[k] = rs_image_new(ctx, 96, 80, NULL);
        rs_image_fill(t->img[k], (const uint8_t[4]){0, 0, 0, 255});
        memset(t->index[k], 0, sizeof t->index[k]);
        rs_canvas_init(&t->c[k], t->img[k], with_index ? t->index[k] : NULL, 96, pal);
        rs_canvas_clip(&t->c[k], 5, 3, 87, 70);
    }
}

/* Do both canvases hold the same pixels and indices? Frees them. */
static int twin_same(RsCtx *ctx, Twin *t)
{
    int same = memcmp(t->index[0], t->index[1], sizeof t->index[0]) == 0;
    for (int y = 0; y < 80; y++)
        same = same && memcmp(rs_px(t->img[0], 0, y), rs_px(t->img[1], 0, y), 96 * 4) == 0;
    rs_image_free(ctx, t->img[0]);
    rs_image_free(ctx, t->img[1]);
    return same;
}

/* Solid fills take fast paths (polygons: even-odd spans written inline;
 * ellipses: both mirrored rows from one clipped extent). They must cover
 * exactly the pixels of the general path, which a pattern fill whose two
 * paints are the same colour takes: random polygons (some vertices far
 * outside, so edges are recomputed instead of stepped) and ellipses, half
 * of them crossing the clip rectangle, on canvases with and without the
 * index plane, in a palette colour and an RGB one. */
static void test_solid_fast_paths(RsCtx *ctx)
{
    RsPalette pal;
    rs_palette_default(&pal);
    uint64_t seed = 11;
    int bad = 0;
    for (int k = 0; k < 240; k++) {
        Twin t;
        twin_init(ctx, &t, k & 1, &pal);
        RsPaint p = k & 2 ? rs_paint_index(&pal, 1 + k % 15, RS_OP_COPY)
                          : rs_paint_rgba((const uint8_t[4]){200, (uint8_t)k, 30, 255},
                                          RS_OP_COPY);
        D2Fill solid = d2_fill_solid(&p), general = solid;
        memset(general.pat, 0x5A, sizeof general.pat);
        double v[16];
        int n = 3 + k % 6;
        for (int i = 0; i < 2 * n; i++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            v[i] = (double)(seed >> 40) / (1 << 24) * 110 - 10;
        }
        if (k % 8 == 5)
            v[0] = -3e9; /* beyond 32.32 stepping */
        for (int s = 0; s < 2; s++) {
            const D2Fill *f = s ? &general : &solid;
            d2_fill_poly(ctx, &t.c[s], v, n, k & 4 ? D2_NONZERO : D2_EVENODD, f);
            d2_fill_ellipse(ctx, &t.c[s], (int)v[2], (int)v[3], k % 37, (k * 7) % 29, f);
            d2_fill_ellipse(ctx, &t.c[s], (int)v[4], (int)v[5], k % 23, k % 23, f);
        }
        bad += !twin_same(ctx, &t);
    }
    CHECK_INT(bad, 0);
}

static void test_seed_fills(RsCtx *ctx)
{
    RsCanvas c;
    /* a diagonal border (i, 7-i): 4-connected stays in the 28-pixel upper
     * triangle x + y < 7; 8-connected leaks through the diagonal steps */
    for (int conn = 4; conn <= 8; conn += 4) {
        ImgDoc *d = fresh(ctx, 8, 8, &c);
        RsPaint b = rs_paint_index(&d->pal, 15, RS_OP_COPY);
        RsPaint r = rs_paint_index(&d->pal, 4, RS_OP_COPY);
        D2Fill f = d2_fill_solid(&r);
        d2_line_bresenham(&c, 0, 7, 7, 0, &b);
        CHECK_INT(d2_boundary_fill(ctx, &c, 0, 0, &b, &f, conn), RS_OK);
        CHECK_INT(count_index(d, 4), conn == 4 ? 28 : 56);
        CHECK_INT(count_index(d, 15), 8);
        img_doc_free(ctx, d);
    }
    /* flood fill replaces the seed's colour only; same colour terminates */
    ImgDoc *d = fresh(ctx, 8, 8, &c);
    RsPaint g = rs_paint_index(&d->pal, 2, RS_OP_COPY), z = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    D2Fill fg = d2_fill_solid(&g), fz = d2_fill_solid(&z);
    d2_fill_rect(&c, 2, 2, 5, 5, &fg);
    CHECK_INT(d2_flood_fill(ctx, &c, 3, 3, &fz, 4), RS_OK);
    CHECK_INT(count_index(d, 0), 64);
    CHECK_INT(d2_flood_fill(ctx, &c, 3, 3, &fz, 4), RS_OK);
    /* a pattern fill whose 1 bits are the border colour still terminates */
    RsPaint b = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    D2Fill pf = {b, z, {0xAA, 0x55, 0xAA, 0x55, 0xAA, 0x55, 0xAA, 0x55}};
    CHECK_INT(d2_boundary_fill(ctx, &c, 0, 0, &b, &pf, 4), RS_OK);
    CHECK_INT(count_index(d, 15), 32);
    /* seed on the border, outside the clip, bad connectivity */
    CHECK_INT(d2_boundary_fill(ctx, &c, 0, 0, &b, &fg, 4), RS_OK);
    CHECK_INT(count_index(d, 2), 0);
    CHECK_INT(d2_boundary_fill(ctx, &c, -1, 99, &b, &fg, 4), RS_OK);
    CHECK_INT(d2_boundary_fill(ctx, &c, 1, 0, &b, &fg, 6), RS_ERR);
    CHECK_STR(ctx->err, "connectivity must be 4 or 8 (got 6)");
    img_doc_free(ctx, d);
}

static void test_clip_rect_and_huge(RsCtx *ctx)
{
    RsCanvas c;
    ImgDoc *d = fresh(ctx, 10, 10, &c);
    RsPaint w = rs_paint_index(&d->pal, 15, RS_OP_COPY);
    rs_canvas_clip(&c, 2, 2, 6, 6);
    d2_line_bresenham(&c, -100, 4, 100, 4, &w);
    CHECK_INT(count_index(d, 15), 5);
    CHECK_INT(index_at(d, 1, 4), 0);
    CHECK_INT(index_at(d, 2, 4), 15);
    CHECK_INT(index_at(d, 6, 4), 15);
    CHECK_INT(index_at(d, 7, 4), 0);
    /* a clipped line has the pixels of the unclipped one */
    img_doc_free(ctx, d);
    d = fresh(ctx, 40, 40, &c);
    d2_line_bresenham(&c, -37, -11, 91, 53, &w);
    ImgDoc *d2 = fresh(ctx, 40, 40, &c);
    rs_canvas_clip(&c, 5, 7, 30, 31);
    d2_line_bresenham(&c, -37, -11, 91, 53, &w);
    int bad = 0;
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 40; x++) {
            int in = x >= 5 && x <= 30 && y >= 7 && y <= 31;
            bad += index_at(d2, x, y) != (in ? index_at(d, x, y) : 0);
        }
    CHECK_INT(bad, 0);
    img_doc_free(ctx, d);
    img_doc_free(ctx, d2);
    /* coordinates near INT_MAX and 1e9 neither hang nor overflow */
    d = fresh(ctx, 16, 16, &c);
    d2_line_bresenham(&c, -1000000000, -1000000000, 1000000000, 1000000000, &w);
    CHECK_INT(index_at(d, 5, 5), 15);
    CHECK_INT(count_index(d, 15), 16);
    D2Pen pen = d2_pen(&w);
    pen.thickness = 3;
    d2_line(&c, 2147483647, -2147483647 - 1, -2147483647 - 1, 2147483647, &pen);
    d2_line_dda(&c, 2147483647, 0, -2147483647 - 1, 0, &w);
    CHECK_INT(index_at(d, 9, 0), 15);
    CHECK_INT(d2_circle(ctx, &c, 8, 8, 1000000000, &w), RS_OK);
    CHECK_INT(d2_circle(ctx, &c, 2147483647, 8, 5, &w), RS_OK);
    CHECK_INT(d2_arc(ctx, &c, 8, 8, 2000000000, 30, 10, 200, 3, &w), RS_OK);
    D2Fill f = d2_fill_solid(&w);
    CHECK_INT(d2_fill_ellipse(ctx, &c, 8, 1000000008, 1000000000, 1000000000, &f), RS_OK);
    CHECK_INT(index_at(d, 8, 15), 15); /* the top of a huge circle covers the bottom rows */
    CHECK_INT(d2_line_f(ctx, &c, NAN, 0, 1, 1, &pen), RS_ERR);
    CHECK_INT(d2_line_wu(ctx, &c, 0, 0, INFINITY, 1, &w), RS_ERR);
    CHECK_INT(d2_line_wu(ctx, &c, -1e9, 3, 1e9, 3.5, &w), RS_OK);
    img_doc_free(ctx, d);
}

static void test_aa(RsCtx *ctx)
{
    RsCanvas c;
    ImgDoc *d = fresh(ctx, 12, 6, &c);
    uint8_t white[4] = {255, 255, 255, 255};
    RsPaint w = rs_paint_rgba(white, RS_OP_COPY);
    /* a horizontal Wu line on pixel centres covers its row fully */
    CHECK_INT(d2_line_wu(ctx, &c, 1, 2, 10, 2, &w), RS_OK);
    uint8_t px[4], idx;
    rs_read(&c, 5, 2, px, &idx);
    CHECK_INT(px[0], 255);
    rs_read(&c, 5, 3, px, &idx);
    CHECK_INT(px[0], 0);
    /* half a pixel lower: two rows at half coverage */
    CHECK_INT(d2_line_wu(ctx, &c, 1, 4.5, 10, 4.5, &w), RS_OK);
    rs_read(&c, 5, 4, px, &idx);
    CHECK_NEAR(px[0], 128, 1);
    rs_read(&c, 5, 5, px, &idx);
    CHECK_NEAR(px[0], 128, 1);
    img_doc_free(ctx, d);
    /* anti-aliased square from 0.5 to 4.5 covers pixels 1..4 fully, and a
     * half-pixel shifted one gives half coverage on its edges */
    d = fresh(ctx, 8, 8, &c);
    double sq[] = {0.5, 0.5, 4.5, 0.5, 4.5, 4.5, 0.5, 4.5};
    int four = 4;
    CHECK_INT(d2_fill_polys_aa(ctx, &c, sq, &four, 1, D2_NONZERO, &w), RS_OK);
    rs_read(&c, 1, 1, px, &idx);
    CHECK_INT(px[0], 255);
    rs_read(&c, 4, 4, px, &idx);
    CHECK_INT(px[0], 255);
    rs_read(&c, 5, 4, px, &idx);
    CHECK_INT(px[0], 0);
    double sq2[] = {5, 0.5, 7, 0.5, 7, 2.5, 5, 2.5};
    CHECK_INT(d2_fill_polys_aa(ctx, &c, sq2, &four, 1, D2_NONZERO, &w), RS_OK);
    rs_read(&c, 5, 1, px, &idx);
    CHECK_NEAR(px[0], 128, 1);
    rs_read(&c, 6, 1, px, &idx);
    CHECK_INT(px[0], 255);
    img_doc_free(ctx, d);
    /* a stroke's overlapping pieces are not blended twice */
    d = fresh(ctx, 20, 20, &c);
    uint8_t half[4] = {255, 255, 255, 128};
    RsPaint h = rs_paint_rgba(half, RS_OP_COPY);
    double pl[] = {3, 10, 10, 10, 10, 3};
    CHECK_INT(d2_stroke_aa(ctx, &c, pl, 3, false, 3, &h), RS_OK);
    rs_read(&c, 10, 10, px, &idx);
    CHECK_NEAR(px[0], 128, 1);
    rs_read(&c, 6, 10, px, &idx);
    CHECK_NEAR(px[0], 128, 1);
    img_doc_free(ctx, d);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_lines(&ctx);
    test_styles(&ctx);
    test_curves(&ctx);
    test_thick_and_fill_curves(&ctx);
    test_patterns(&ctx);
    test_clip_algorithms();
    test_sutherland_hodgman(&ctx);
    test_polygons(&ctx);
    test_poly_reference(&ctx);
    test_span_stores(&ctx);
    test_solid_fast_paths(&ctx);
    test_seed_fills(&ctx);
    test_clip_rect_and_huge(&ctx);
    test_aa(&ctx);
    return check_done("rt_d2");
}
