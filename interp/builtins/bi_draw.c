/* bi_draw: the BGI calls of Turbo C's graphics.h with Borland's names and
 * arguments, the course's raster algorithms by name, and a few shapes
 * beyond BGI (polygon, star). The semantics live in runtime/bgi/bgi*.c; this
 * file converts values and raises errors. */
#include "builtins/anim/bi_anim.h"
#include "bi_image.h"
#include "builtins.h"
#include "diag.h"
#include "raster2d/d2.h"
#include "eval.h"

#include <math.h>
#include <string.h>

/* {====== Conversions ======} */

/* The BGI state with the current 2D transform copied in. */
static BgiState *bgs_raw(Interp *I)
{
    BgiState *st = &I->gs.bgi;
    const double *m = I->gs.xf;
    st->m[0] = m[0], st->m[1] = m[3], st->m[2] = m[1];
    st->m[3] = m[4], st->m[4] = m[2], st->m[5] = m[5];
    return st;
}

/* The same for a call that draws: a 3D transform in effect is an error
 * (it has no meaning on the 2D screen). Calls that only read pixels or move
 * the current position use bgs_raw. */
static BgiState *bgs(Interp *I)
{
    bi_need_2d(I);
    return bgs_raw(I);
}

static void check(Interp *I, int rc)
{
    if (rc != RS_OK)
        interp_rs_fail(I, rc);
}

Value bi_from_bgi(Interp *I, BgiColor c)
{
    if (c.index >= 0) {
        const uint8_t *rgb = interp_doc(I)->pal.rgb[c.index & 15];
        Color v = {rgb[0], rgb[1], rgb[2], 255, (uint8_t)(c.index & 15)};
        return val_color(v);
    }
    Color v = {c.rgba[0], c.rgba[1], c.rgba[2], c.rgba[3], COLOR_RGB};
    return val_color(v);
}

static BgiColor col(BiArgs *a, int i)
{
    return bi_to_bgi(bi_color(a, i));
}

#define INT(i) bi_int(I, a, i)

static int radius(Interp *I, BiArgs *a, int i)
{
    int r = INT(i);
    if (r < 0)
        bi_arg_error(I, a, i, "radius must not be negative, got %d", r);
    return r;
}

/* Points from a flat list [x1, y1, x2, y2, ...] or a list of (x, y). Into a
 * buffer owned by a native value, so an error cannot leak it. */
static int *int_points(Interp *I, BiArgs *a, int i, int *n)
{
    double *xy = bi_points(I, a, i, n);
    int *pts = bi_scratch_ints(I, 2 * (size_t)*n + 2); /* room to close the polygon */
    for (int k = 0; k < 2 * *n; k++) {
        double v = bi_to_int(xy[k]);
        if (!(v >= -1e9 && v <= 1e9))
            bi_arg_error(I, a, i, "coordinate out of range (%g)", xy[k]);
        pts[k] = (int)v;
    }
    return pts;
}

/* drawpoly(n, pts) as in C, or drawpoly(pts). */
static int *poly_args(Interp *I, BiArgs *a, int *n)
{
    if (a->v[0].type == VAL_NUM) {
        if (!a->given[1])
            bi_arg_error(I, a, 1, "list of points expected, got no value");
        int want = INT(0), have;
        int *pts = int_points(I, a, 1, &have);
        if (want < 0 || want > have)
            bi_arg_error(I, a, 0, "%d points asked for, but the list has %d", want, have);
        *n = want;
        return pts;
    }
    if (a->given[1])
        bi_arg_error(I, a, 1, "give drawpoly(n, points) or drawpoly(points)");
    return int_points(I, a, 0, n);
}

/* {====== Screen, viewport, current position ======} */

static Value bi_initgraph(Interp *I, BiArgs *a)
{
    (void)a;
    if (!I->doc || I->doc->w != 640 || I->doc->h != 480) {
        img_doc_free(&I->rs, I->doc);
        I->doc = NULL;
        I->doc_w = 640;
        I->doc_h = 480;
    }
    bgi_initgraph(bgs_raw(I), interp_doc(I));
    return val_nil();
}

static Value bi_initwindow(Interp *I, BiArgs *a)
{
    int w = INT(0), h = INT(1);
    if (w < 1 || h < 1 || w > I->lim.max_side || h > I->lim.max_side ||
        (double)w * h * 4 > (double)I->lim.max_pixel_bytes)
        bi_error(I, "window size %dx%d is outside the canvas limits", w, h);
    img_doc_free(&I->rs, I->doc);
    I->doc = NULL;
    I->doc_w = w;
    I->doc_h = h;
    bgi_state_init(&I->gs.bgi, w, h);
    bgi_initgraph(bgs_raw(I), interp_doc(I));
    return val_num(0);
}

static Value bi_nothing(Interp *I, BiArgs *a)
{
    (void)I;
    (void)a;
    return val_nil();
}

/* getch() and kbhit() do not wait (nothing can be typed into a script):
 * getch() is Esc at once, and kbhit() is 0 for its first 100 calls, then 1,
 * so the C loops `while (!kbhit()) { ... }` and `if (getch() == 27) break`
 * end (the same as the C API in bgi/). */
static Value bi_getch(Interp *I, BiArgs *a)
{
    (void)I;
    (void)a;
    return val_num(27);
}

/* delay() waits for nothing: a script makes pictures, not a live screen.
 * Outside a timeline the C animation loop (draw, delay, clear) would make
 * one still picture without a word, so the first such call says how to
 * animate. */
static Value bi_delay(Interp *I, BiArgs *a)
{
    (void)a;
    if (!I->delay_warned && !(I->anim && I->anim->running) && I->cur_call) {
        I->delay_warned = true;
        diag_warning(stderr, I->cur_src, I->cur_call->loc,
                     "delay() waits for nothing: a script draws one picture, and a loop of "
                     "drawing and delay() shows only its end; for an animation write "
                     "frames(n) { ... } (frame counts the frames, t runs from 0 to 1)");
    }
    return val_nil();
}

static Value bi_kbhit(Interp *I, BiArgs *a)
{
    (void)a;
    if (I->kbhits <= 100)
        I->kbhits++;
    return val_num(I->kbhits > 100);
}

static Value bi_graphresult(Interp *I, BiArgs *a)
{
    (void)a;
    return val_num(bgi_graphresult(&I->gs.bgi));
}

static Value bi_grapherrormsg(Interp *I, BiArgs *a)
{
    return val_cstr(I, bgi_grapherrormsg(INT(0)));
}

static Value bi_graphdefaults(Interp *I, BiArgs *a)
{
    (void)a;
    bgi_graphdefaults(bgs_raw(I), interp_doc(I));
    return val_nil();
}

static Value bi_cleardevice(Interp *I, BiArgs *a)
{
    (void)a;
    bgi_cleardevice(bgs_raw(I), interp_doc(I));
    return val_nil();
}

static Value bi_clearviewport(Interp *I, BiArgs *a)
{
    (void)a;
    bgi_clearviewport(bgs_raw(I), interp_doc(I));
    return val_nil();
}

static Value bi_setviewport(Interp *I, BiArgs *a)
{
    ImgDoc *d = interp_doc(I);
    check(I, bgi_setviewport(&I->rs, bgs_raw(I), d, INT(0), INT(1), INT(2), INT(3), INT(4)));
    return val_nil();
}

static Value bi_getviewsettings(Interp *I, BiArgs *a)
{
    (void)a;
    interp_doc(I);
    BgiViewport vp;
    bgi_getviewsettings(&I->gs.bgi, &vp);
    static const char *const names[] = {"left", "top", "right", "bottom", "clip"};
    Value v[5] = {val_num(vp.left), val_num(vp.top), val_num(vp.right), val_num(vp.bottom),
                  val_num(vp.clip)};
    return val_record(I, 5, names, v);
}

static Value bi_moveto(Interp *I, BiArgs *a)
{
    bgi_moveto(bgs_raw(I), INT(0), INT(1));
    return val_nil();
}

static Value bi_moverel(Interp *I, BiArgs *a)
{
    bgi_moverel(bgs_raw(I), INT(0), INT(1));
    return val_nil();
}

static Value bi_getx(Interp *I, BiArgs *a)
{
    (void)a;
    return val_num(bgi_getx(&I->gs.bgi));
}

static Value bi_gety(Interp *I, BiArgs *a)
{
    (void)a;
    return val_num(bgi_gety(&I->gs.bgi));
}

static Value bi_getmaxcolor(Interp *I, BiArgs *a)
{
    (void)I;
    (void)a;
    return val_num(bgi_getmaxcolor());
}

static Value bi_getaspectratio(Interp *I, BiArgs *a)
{
    (void)a;
    int x, y;
    bgi_getaspectratio(&I->gs.bgi, &x, &y);
    return val_point(I, x, y);
}

static Value bi_setaspectratio(Interp *I, BiArgs *a)
{
    check(I, bgi_setaspectratio(&I->rs, &I->gs.bgi, INT(0), INT(1)));
    return val_nil();
}

/* {====== Colours and palette ======} */

static Value bi_setcolor(Interp *I, BiArgs *a)
{
    bgi_setcolor(&I->gs.bgi, col(a, 0));
    return val_nil();
}

static Value bi_getcolor(Interp *I, BiArgs *a)
{
    (void)a;
    return bi_from_bgi(I, bgi_getcolor(&I->gs.bgi));
}

static Value bi_setbkcolor(Interp *I, BiArgs *a)
{
    bgi_setbkcolor(&I->gs.bgi, interp_doc(I), col(a, 0));
    return val_nil();
}

static Value bi_getbkcolor(Interp *I, BiArgs *a)
{
    (void)a;
    return bi_from_bgi(I, bgi_getbkcolor(&I->gs.bgi));
}

static Value bi_setfillstyle(Interp *I, BiArgs *a)
{
    int p = INT(0);
    if (p < 0 || p > BGI_USER_FILL)
        bi_arg_error(I, a, 0, "fill pattern must be 0..12 (EMPTY_FILL..USER_FILL), got %d", p);
    check(I, bgi_setfillstyle(&I->rs, &I->gs.bgi, p, col(a, 1)));
    return val_nil();
}

static Value bi_setfillpattern(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    if (l->len != 8)
        bi_arg_error(I, a, 0, "the pattern is 8 numbers (one byte per row), got %d", l->len);
    uint8_t pat[8];
    for (int k = 0; k < 8; k++) {
        Value v = l->items[k];
        if (v.type != VAL_NUM || v.as.num < 0 || v.as.num > 255 || v.as.num != floor(v.as.num))
            bi_arg_error(I, a, 0, "pattern row %d must be a byte 0..255", k + 1);
        pat[k] = (uint8_t)v.as.num;
    }
    bgi_setfillpattern(&I->gs.bgi, pat, col(a, 1));
    return val_nil();
}

static Value bi_getfillsettings(Interp *I, BiArgs *a)
{
    (void)a;
    int p;
    BgiColor c;
    bgi_getfillsettings(&I->gs.bgi, &p, &c);
    static const char *const names[] = {"pattern", "color"};
    Value v[2] = {val_num(p), bi_from_bgi(I, c)};
    return val_record(I, 2, names, v);
}

static Value bi_getfillpattern(Interp *I, BiArgs *a)
{
    (void)a;
    uint8_t pat[8];
    bgi_getfillpattern(&I->gs.bgi, pat);
    Value l = val_list(I, 8);
    for (int k = 0; k < 8; k++)
        AS_LIST(l)->items[k] = val_num(pat[k]);
    AS_LIST(l)->len = 8;
    return l;
}

static Value bi_setlinestyle(Interp *I, BiArgs *a)
{
    int style = INT(0), th = INT(2);
    if (style < 0 || style > BGI_USERBIT_LINE)
        bi_arg_error(I, a, 0, "line style must be 0..4 (SOLID_LINE..USERBIT_LINE), got %d", style);
    if (th < 1 || th > D2_MAX_THICKNESS)
        bi_arg_error(I, a, 2, "thickness must be 1..%d, got %d", D2_MAX_THICKNESS, th);
    double up = bi_num(a, 1);
    if (!(up >= 0 && up <= 65535))
        bi_arg_error(I, a, 1, "the pattern is a 16-bit number 0..65535, got %g", up);
    check(I, bgi_setlinestyle(&I->rs, &I->gs.bgi, style, (unsigned)up, th));
    return val_nil();
}

static Value bi_getlinesettings(Interp *I, BiArgs *a)
{
    (void)a;
    int style, th;
    unsigned up;
    bgi_getlinesettings(&I->gs.bgi, &style, &up, &th);
    static const char *const names[] = {"linestyle", "upattern", "thickness"};
    Value v[3] = {val_num(style), val_num(up), val_num(th)};
    return val_record(I, 3, names, v);
}

static Value bi_setwritemode(Interp *I, BiArgs *a)
{
    int m = INT(0);
    if (m < 0 || m > BGI_NOT_PUT)
        bi_arg_error(I, a, 0, "write mode must be COPY_PUT (0) .. NOT_PUT (4), got %d", m);
    check(I, bgi_setwritemode(&I->rs, &I->gs.bgi, m));
    return val_nil();
}

static Value bi_setpalette(Interp *I, BiArgs *a)
{
    int i = INT(0), c = INT(1);
    if (i < 0 || i > 15)
        bi_arg_error(I, a, 0, "palette entry must be 0..15, got %d", i);
    if (c < 0 || c > 63)
        bi_arg_error(I, a, 1, "EGA colour must be 0..63, got %d", c);
    check(I, bgi_setpalette(&I->rs, &I->gs.bgi, interp_doc(I), i, c));
    return val_nil();
}

static Value bi_setallpalette(Interp *I, BiArgs *a)
{
    Value v = a->v[0], colors = v;
    val_record_get(v, "colors", &colors); /* a getpalette() record works too */
    if (!val_is(colors, OBJ_LIST) || AS_LIST(colors)->len != 16)
        bi_arg_error(I, a, 0, "a list of 16 EGA colours (or -1 to keep an entry) expected");
    BgiPalette p = {16, {0}};
    for (int k = 0; k < 16; k++) {
        Value c = AS_LIST(colors)->items[k];
        if (c.type != VAL_NUM || c.as.num < -1 || c.as.num > 63 || c.as.num != floor(c.as.num))
            bi_arg_error(I, a, 0, "entry %d must be an EGA colour 0..63 or -1", k);
        p.colors[k] = (int)c.as.num;
    }
    check(I, bgi_setallpalette(&I->rs, &I->gs.bgi, interp_doc(I), &p));
    return val_nil();
}

static Value bi_setrgbpalette(Interp *I, BiArgs *a)
{
    int i = INT(0);
    for (int k = 1; k <= 3; k++)
        if (INT(k) < 0 || INT(k) > 255)
            bi_arg_error(I, a, k, "colour component must be 0..255, got %d", INT(k));
    if (i < 0 || i > 63)
        bi_arg_error(I, a, 0, "colour number must be 0..63, got %d", i);
    check(I, bgi_setrgbpalette(&I->rs, &I->gs.bgi, interp_doc(I), i, INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value palette_value(Interp *I, const BgiPalette *p)
{
    Value l = val_list(I, 16);
    for (int k = 0; k < 16; k++)
        AS_LIST(l)->items[k] = val_num(p->colors[k]);
    AS_LIST(l)->len = 16;
    interp_push(I, l);
    static const char *const names[] = {"size", "colors"};
    Value v[2] = {val_num(p->size), l};
    Value r = val_record(I, 2, names, v);
    interp_popn(I, 1);
    return r;
}

static Value bi_getpalette(Interp *I, BiArgs *a)
{
    (void)a;
    BgiPalette p;
    bgi_getpalette(interp_doc(I), &p);
    return palette_value(I, &p);
}

static Value bi_getdefaultpalette(Interp *I, BiArgs *a)
{
    (void)a;
    BgiPalette p;
    bgi_getdefaultpalette(&p);
    return palette_value(I, &p);
}

static Value bi_getpalettesize(Interp *I, BiArgs *a)
{
    (void)I;
    (void)a;
    return val_num(bgi_getpalettesize());
}

/* color(c) / fill(c): the state calls of the design (and with-items). */
static Value bi_color_set(Interp *I, BiArgs *a)
{
    bgi_setcolor(&I->gs.bgi, bi_to_bgi(bi_color_arg(I, a, 0)));
    return val_nil();
}

static Value bi_fill_set(Interp *I, BiArgs *a)
{
    Color c = bi_color_arg(I, a, 0);
    check(I, bgi_setfillstyle(&I->rs, &I->gs.bgi, BGI_SOLID_FILL, bi_to_bgi(c)));
    I->gs.solid_fill = c;
    I->gs.solid_fill_set = true;
    return val_nil();
}

static Value bi_antialias(Interp *I, BiArgs *a)
{
    I->gs.bgi.aa = bi_bool(a, 0);
    return val_nil();
}

static Value bi_linewidth(Interp *I, BiArgs *a)
{
    int th = INT(0);
    if (th < 1 || th > D2_MAX_THICKNESS)
        bi_arg_error(I, a, 0, "thickness must be 1..%d, got %d", D2_MAX_THICKNESS, th);
    BgiState *st = &I->gs.bgi;
    check(I, bgi_setlinestyle(&I->rs, st, st->line_style, st->line_user, th));
    return val_nil();
}

/* {====== Pixels, lines, shapes ======} */

static Value bi_putpixel(Interp *I, BiArgs *a)
{
    BgiColor c = a->given[2] ? col(a, 2) : I->gs.bgi.color;
    check(I, bgi_putpixel(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), c));
    return val_nil();
}

/* putpixel's quick form (builtins.h): whole coordinates that bi_int takes
 * as they are, the colour given as a colour or left out, a document to draw
 * on, no 3D transform in effect, and a pixel that cannot reach a limit
 * (bi_putpixel's path raises the limit at the call). */
static Value quick_putpixel(Interp *I, const Value *args, int nargs)
{
    const ImgDoc *d = I->doc;
    if (nargs < 2 || nargs > 3 || !d || I->gs.xf3_at || args[0].type != VAL_NUM || args[1].type != VAL_NUM ||
        (nargs == 3 && args[2].type != VAL_COLOR))
        return val_undef();
    double x = args[0].as.num, y = args[1].as.num;
    if (!(x >= -1e9 && x <= 1e9 && y >= -1e9 && y <= 1e9) || x != (double)(int)x ||
        y != (double)(int)y)
        return val_undef();
    if (d->ctx && (d->ctx->stopped || d->ctx->pending + 1 >= RS_TICK_QUANTUM))
        return val_undef();
    BgiColor c = nargs == 3 ? bi_to_bgi(args[2].as.color) : I->gs.bgi.color;
    I->touched = true; /* as interp_doc does */
    if (bgi_putpixel(&I->rs, bgs_raw(I), I->doc, (int)x, (int)y, c) != RS_OK)
        return val_undef(); /* the plane could not be made: the full path says why */
    return val_nil();
}

static Value bi_getpixel(Interp *I, BiArgs *a)
{
    ImgDoc *d = interp_doc(I);
    BgiState *st = bgs_raw(I);
    double dx, dy;
    bgi_to_device(st, INT(0), INT(1), &dx, &dy);
    dx += st->vp_left;
    dy += st->vp_top;
    if (!(dx >= 0 && dy >= 0 && dx < d->w && dy < d->h))
        return val_nil();
    return bi_from_bgi(I, bgi_getpixel(st, d, INT(0), INT(1)));
}

static Value bi_line(Interp *I, BiArgs *a)
{
    check(I, bgi_line(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_lineto(Interp *I, BiArgs *a)
{
    check(I, bgi_lineto(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1)));
    return val_nil();
}

static Value bi_linerel(Interp *I, BiArgs *a)
{
    check(I, bgi_linerel(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1)));
    return val_nil();
}

static Value bi_rectangle(Interp *I, BiArgs *a)
{
    check(I, bgi_rectangle(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_bar(Interp *I, BiArgs *a)
{
    check(I, bgi_bar(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_bar3d(Interp *I, BiArgs *a)
{
    int depth = INT(4);
    if (depth < 0)
        bi_arg_error(I, a, 4, "depth must not be negative, got %d", depth);
    check(I, bgi_bar3d(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3), depth,
                       bi_bool(a, 5)));
    return val_nil();
}

static Value bi_circle(Interp *I, BiArgs *a)
{
    check(I, bgi_circle(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), radius(I, a, 2)));
    return val_nil();
}

static Value bi_arc(Interp *I, BiArgs *a)
{
    check(I, bgi_arc(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3),
                     radius(I, a, 4)));
    return val_nil();
}

static Value bi_ellipse(Interp *I, BiArgs *a)
{
    if (!a->given[4] || !a->given[5])
        bi_error(I, "BGI's ellipse is ellipse(x, y, start, end, rx, ry), an arc from start to "
                    "end degrees; p5's ellipse(x, y, w, h) is ellipse(x, y, 0, 360, w / 2, h / 2) "
                    "here, or fillellipse(x, y, w / 2, h / 2) filled");
    check(I, bgi_ellipse(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3),
                         radius(I, a, 4), radius(I, a, 5)));
    return val_nil();
}

static Value bi_fillellipse(Interp *I, BiArgs *a)
{
    check(I, bgi_fillellipse(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), radius(I, a, 2),
                             radius(I, a, 3)));
    return val_nil();
}

static Value bi_pieslice(Interp *I, BiArgs *a)
{
    check(I, bgi_pieslice(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3),
                          radius(I, a, 4)));
    return val_nil();
}

static Value bi_sector(Interp *I, BiArgs *a)
{
    check(I, bgi_sector(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3),
                        radius(I, a, 4), radius(I, a, 5)));
    return val_nil();
}

static Value bi_drawpoly(Interp *I, BiArgs *a)
{
    int n;
    int *pts = poly_args(I, a, &n);
    if (n < 1)
        bi_error(I, "needs at least 1 point, got %d", n);
    check(I, bgi_drawpoly(&I->rs, bgs(I), interp_doc(I), n, pts));
    return val_nil();
}

static Value bi_fillpoly(Interp *I, BiArgs *a)
{
    int n;
    int *pts = poly_args(I, a, &n);
    if (n < 3)
        bi_error(I, "a polygon needs at least 3 points, got %d", n);
    check(I, bgi_fillpoly(&I->rs, bgs(I), interp_doc(I), n, pts));
    return val_nil();
}

/* polygon(points): the closed outline; with fill: true filled and outlined. */
static Value bi_polygon(Interp *I, BiArgs *a)
{
    int n;
    int *pts = int_points(I, a, 0, &n);
    if (n < 3)
        bi_arg_error(I, a, 0, "a polygon needs at least 3 points, got %d", n);
    if (bi_bool(a, 1)) {
        check(I, bgi_fillpoly(&I->rs, bgs(I), interp_doc(I), n, pts));
        return val_nil();
    }
    pts[2 * n] = pts[0]; /* int_points left room for the closing point */
    pts[2 * n + 1] = pts[1];
    check(I, bgi_drawpoly(&I->rs, bgs(I), interp_doc(I), n + 1, pts));
    return val_nil();
}

/* star(x, y, r, points: 5, inner: 0.5): a filled, outlined star polygon. */
static Value bi_star(Interp *I, BiArgs *a)
{
    int k = INT(3);
    double r = bi_num(a, 2), inner = bi_num(a, 4);
    if (k < 2 || k > 1000)
        bi_arg_error(I, a, 3, "a star has 2..1000 points, got %d", k);
    if (!(r >= 0) || !isfinite(r))
        bi_arg_error(I, a, 2, "radius must not be negative, got %g", r);
    if (!(inner >= 0 && inner <= 1))
        bi_arg_error(I, a, 4, "inner radius is a fraction 0..1 of the radius, got %g", inner);
    int *pts = bi_scratch_ints(I, 4 * k);
    for (int i = 0; i < 2 * k; i++) {
        double ang = 90 + 180.0 * i / k, rr = i % 2 ? r * inner : r; /* first point up */
        pts[2 * i] = (int)lround(bi_num(a, 0) + rr * cos(ang * M_PI / 180));
        pts[2 * i + 1] = (int)lround(bi_num(a, 1) - rr * sin(ang * M_PI / 180));
    }
    check(I, bgi_fillpoly(&I->rs, bgs(I), interp_doc(I), 2 * k, pts));
    return val_nil();
}

static Value bi_floodfill(Interp *I, BiArgs *a)
{
    check(I, bgi_floodfill(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), col(a, 2)));
    return val_nil();
}

static Value bi_getarccoords(Interp *I, BiArgs *a)
{
    (void)a;
    BgiArcCoords c;
    bgi_getarccoords(&I->gs.bgi, &c);
    static const char *const names[] = {"x", "y", "xstart", "ystart", "xend", "yend"};
    Value v[6] = {val_num(c.x), val_num(c.y), val_num(c.xstart), val_num(c.ystart),
                  val_num(c.xend), val_num(c.yend)};
    return val_record(I, 6, names, v);
}

/* {====== The course's algorithms by name ======} */

static Value bi_line_dda(Interp *I, BiArgs *a)
{
    check(I, bgi_line_dda(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_line_bresenham(Interp *I, BiArgs *a)
{
    check(I, bgi_line_bresenham(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_circle_midpoint(Interp *I, BiArgs *a)
{
    check(I, bgi_circle_midpoint(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), radius(I, a, 2)));
    return val_nil();
}

static Value bi_ellipse_midpoint(Interp *I, BiArgs *a)
{
    check(I, bgi_ellipse_midpoint(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), radius(I, a, 2),
                                  radius(I, a, 3)));
    return val_nil();
}

static D2Rule fill_rule(Interp *I, BiArgs *a, int i)
{
    const char *r = bi_str(a, i);
    if (strcmp(r, "evenodd") == 0 || strcmp(r, "even-odd") == 0)
        return D2_EVENODD;
    if (strcmp(r, "nonzero") == 0 || strcmp(r, "non-zero") == 0)
        return D2_NONZERO;
    bi_arg_error(I, a, i, "fill rule must be \"evenodd\" or \"nonzero\", got \"%s\"", r);
}

static Value bi_scanfill(Interp *I, BiArgs *a)
{
    int n;
    double *xy = bi_points(I, a, 0, &n);
    if (n < 3)
        bi_arg_error(I, a, 0, "a polygon needs at least 3 points, got %d", n);
    check(I, bgi_scanfill(&I->rs, bgs(I), interp_doc(I), xy, n, fill_rule(I, a, 1)));
    return val_nil();
}

static int connectivity(Interp *I, BiArgs *a, int i)
{
    int c = INT(i);
    if (c != 4 && c != 8)
        bi_arg_error(I, a, i, "connectivity must be 4 or 8, got %d", c);
    return c;
}

static Value bi_boundary_fill(Interp *I, BiArgs *a)
{
    check(I, bgi_boundary_fill(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), col(a, 2),
                               connectivity(I, a, 3)));
    return val_nil();
}

static Value bi_flood_fill(Interp *I, BiArgs *a)
{
    check(I, bgi_flood_fill(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1),
                            connectivity(I, a, 2)));
    return val_nil();
}

/* The clip window from four numbers xmin, ymin, xmax, ymax at args i..i+3. */
static D2Window window_args(Interp *I, BiArgs *a, int i)
{
    D2Window w = {bi_num(a, i), bi_num(a, i + 1), bi_num(a, i + 2), bi_num(a, i + 3)};
    if (!(w.x0 <= w.x1) || !(w.y0 <= w.y1))
        bi_error(I, "the window needs xmin <= xmax and ymin <= ymax");
    return w;
}

static Value segment(Interp *I, double x0, double y0, double x1, double y1)
{
    Value l = val_list(I, 2);
    interp_push(I, l);
    AS_LIST(l)->items[0] = val_point(I, x0, y0);
    AS_LIST(l)->len = 1;
    AS_LIST(l)->items[1] = val_point(I, x1, y1);
    AS_LIST(l)->len = 2;
    interp_popn(I, 1);
    return l;
}

static void finite_args(Interp *I, BiArgs *a, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(bi_num(a, i)))
            bi_arg_error(I, a, i, "finite number expected");
}

static Value bi_cohen_sutherland(Interp *I, BiArgs *a)
{
    finite_args(I, a, 8);
    D2Window w = window_args(I, a, 4);
    double x0 = bi_num(a, 0), y0 = bi_num(a, 1), x1 = bi_num(a, 2), y1 = bi_num(a, 3);
    if (!d2_clip_cohen_sutherland(&w, &x0, &y0, &x1, &y1, NULL))
        return val_nil();
    return segment(I, x0, y0, x1, y1);
}

static Value bi_liang_barsky(Interp *I, BiArgs *a)
{
    finite_args(I, a, 8);
    D2Window w = window_args(I, a, 4);
    double x0 = bi_num(a, 0), y0 = bi_num(a, 1), x1 = bi_num(a, 2), y1 = bi_num(a, 3);
    if (!d2_clip_liang_barsky(&w, &x0, &y0, &x1, &y1, NULL, NULL))
        return val_nil();
    return segment(I, x0, y0, x1, y1);
}

static Value bi_outcode(Interp *I, BiArgs *a)
{
    finite_args(I, a, 6);
    D2Window w = window_args(I, a, 2);
    return val_num(d2_outcode(&w, bi_num(a, 0), bi_num(a, 1)));
}

static Value bi_sutherland_hodgman(Interp *I, BiArgs *a)
{
    finite_args(I, a, 5);
    int n;
    double *xy = bi_points(I, a, 0, &n);
    D2Window w = window_args(I, a, 1);
    double *out;
    int nout;
    check(I, d2_clip_sutherland_hodgman(&I->rs, &w, xy, n, &out, &nout));
    /* copy out of the runtime's buffer before anything can raise */
    double *pts = bi_points_buffer(I, (size_t)nout);
    if (nout)
        memcpy(pts, out, sizeof(double) * 2 * (size_t)nout);
    rs_free(&I->rs, out);
    out = pts;
    Value l = val_list(I, nout);
    interp_push(I, l);
    for (int k = 0; k < nout; k++) {
        AS_LIST(l)->items[k] = val_point(I, out[2 * k] + 0.0, out[2 * k + 1] + 0.0);
        AS_LIST(l)->len = k + 1;
    }
    interp_popn(I, 1);
    return l;
}

/* {====== Text ======} */

/* Stroked fonts are drawn with FreeType: load the fonts on first use. */
static void need_outline_fonts(Interp *I)
{
    if (I->gs.bgi.outline)
        return;
    bi_fonts(I);
    txt_bgi_hook_init(&I->bgi_hook, &I->rs, I->fonts);
    I->gs.bgi.outline = &I->bgi_hook.hook;
}

static Value bi_settextstyle(Interp *I, BiArgs *a)
{
    int f = INT(0), dir = INT(1), size = INT(2);
    if (f < 0 || f > BGI_BOLD_FONT)
        bi_arg_error(I, a, 0, "font must be DEFAULT_FONT (0) .. BOLD_FONT (10), got %d", f);
    if (dir != BGI_HORIZ_DIR && dir != BGI_VERT_DIR)
        bi_arg_error(I, a, 1, "direction must be HORIZ_DIR (0) or VERT_DIR (1), got %d", dir);
    if (size < 0 || size > 10)
        bi_arg_error(I, a, 2, "character size must be 0..10, got %d", size);
    if (f != BGI_DEFAULT_FONT)
        need_outline_fonts(I);
    check(I, bgi_settextstyle(&I->rs, &I->gs.bgi, f, dir, size));
    return val_nil();
}

static Value bi_settextjustify(Interp *I, BiArgs *a)
{
    int h = INT(0), v = INT(1);
    if (h < 0 || h > 2)
        bi_arg_error(I, a, 0, "horizontal justification must be LEFT_TEXT, CENTER_TEXT or RIGHT_TEXT");
    if (v < 0 || v > 2)
        bi_arg_error(I, a, 1, "vertical justification must be BOTTOM_TEXT, CENTER_TEXT or TOP_TEXT");
    check(I, bgi_settextjustify(&I->rs, &I->gs.bgi, h, v));
    return val_nil();
}

static Value bi_setusercharsize(Interp *I, BiArgs *a)
{
    for (int k = 0; k < 4; k++)
        if (INT(k) < 1 || INT(k) > 1000)
            bi_arg_error(I, a, k, "must be 1..1000, got %d", INT(k));
    check(I, bgi_setusercharsize(&I->rs, &I->gs.bgi, INT(0), INT(1), INT(2), INT(3)));
    return val_nil();
}

static Value bi_gettextsettings(Interp *I, BiArgs *a)
{
    (void)a;
    BgiTextStyle t;
    bgi_gettextsettings(&I->gs.bgi, &t);
    static const char *const names[] = {"font", "direction", "charsize", "horiz", "vert"};
    Value v[5] = {val_num(t.font), val_num(t.direction), val_num(t.charsize), val_num(t.horiz),
                  val_num(t.vert)};
    return val_record(I, 5, names, v);
}

static Value bi_textwidth(Interp *I, BiArgs *a)
{
    return val_num(bgi_textwidth(&I->gs.bgi, bi_str(a, 0)));
}

static Value bi_textheight(Interp *I, BiArgs *a)
{
    return val_num(bgi_textheight(&I->gs.bgi, bi_str(a, 0)));
}

static Value bi_outtextxy(Interp *I, BiArgs *a)
{
    check(I, bgi_outtextxy(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), bi_str(a, 2)));
    return val_nil();
}

static Value bi_outtext(Interp *I, BiArgs *a)
{
    check(I, bgi_outtext(&I->rs, bgs(I), interp_doc(I), bi_str(a, 0)));
    return val_nil();
}

/* {====== Images ======} */

static Value bi_getimage(Interp *I, BiArgs *a)
{
    BgiImage *im = bgi_getimage(&I->rs, bgs_raw(I), interp_doc(I), INT(0), INT(1), INT(2), INT(3));
    if (!im)
        interp_rs_fail(I, RS_ERR);
    return bi_image_value(I, im);
}

static Value bi_putimage(Interp *I, BiArgs *a)
{
    int op = INT(3);
    if (op < 0 || op > BGI_NOT_PUT)
        bi_arg_error(I, a, 3, "operation must be COPY_PUT, XOR_PUT, OR_PUT, AND_PUT or NOT_PUT");
    BgiImage *im = bi_image_arg(I, a, 2);
    check(I, bgi_putimage(&I->rs, bgs(I), interp_doc(I), INT(0), INT(1), im, op));
    return val_nil();
}

static Value bi_imagesize(Interp *I, BiArgs *a)
{
    return val_num((double)bgi_imagesize(INT(0), INT(1), INT(2), INT(3)));
}

/* {====== Tables ======} */

const BiQuick bi_draw_quick[] = {
    {bi_putpixel, quick_putpixel},
    {NULL, NULL},
};

const Builtin bi_draw_table[] = {
    {"initgraph", bi_initgraph, "driver:any?, mode:any?, path:str?",
     "Enter graphics mode: a 640x480 canvas with BGI defaults (the arguments are accepted and ignored)."},
    {"initwindow", bi_initwindow, "w:int, h:int, title:str?",
     "A w x h canvas with BGI defaults (WinBGIm's initwindow)."},
    {"closegraph", bi_nothing, "", "Accepted for compatibility; does nothing."},
    {"detectgraph", bi_nothing, "driver:any?, mode:any?", "Accepted for compatibility (always VGA)."},
    {"graphresult", bi_graphresult, "", "The last BGI error code (then reset to grOk)."},
    {"grapherrormsg", bi_grapherrormsg, "code:int", "The message for a BGI error code."},
    {"graphdefaults", bi_graphdefaults, "", "Reset colour, fill, line, text, viewport and palette to BGI defaults."},
    {"getmaxcolor", bi_getmaxcolor, "", "The largest colour number (15)."},
    {"delay", bi_delay, "ms:num?",
     "Waits for nothing (timelines control timing); outside frames(n) { } it warns once that a "
     "drawing loop with delay() is not an animation."},
    {"getch", bi_getch, "", "Returns 27 (Esc) at once: nothing can be typed into a script."},
    {"kbhit", bi_kbhit, "", "0 for its first 100 calls, then 1, so `while (!kbhit()) { ... }` ends."},
    {"cleardevice", bi_cleardevice, "", "Clear the whole screen to the background colour; CP to (0, 0)."},
    {"clearviewport", bi_clearviewport, "", "Clear the viewport to the background colour; CP to (0, 0)."},
    {"setviewport", bi_setviewport, "left:int, top:int, right:int, bottom:int, clip:int=1",
     "Set the viewport (absolute corners); coordinates become relative to it."},
    {"getviewsettings", bi_getviewsettings, "", "The viewport as {left, top, right, bottom, clip}."},
    {"moveto", bi_moveto, "x:int, y:int", "Move the current position."},
    {"moverel", bi_moverel, "dx:int, dy:int", "Move the current position by (dx, dy)."},
    {"getx", bi_getx, "", "x of the current position."},
    {"gety", bi_gety, "", "y of the current position."},
    {"getaspectratio", bi_getaspectratio, "", "(xasp, yasp), 10000 each on the square-pixel canvas."},
    {"setaspectratio", bi_setaspectratio, "xasp:int, yasp:int", "Set the aspect ratio used by circle."},
    {"setcolor", bi_setcolor, "c:color", "Set the drawing colour (a palette number 0..15 or any colour)."},
    {"getcolor", bi_getcolor, "", "The drawing colour."},
    {"setbkcolor", bi_setbkcolor, "c:color",
     "Set the background colour: palette entry 0 changes, so every background pixel changes."},
    {"getbkcolor", bi_getbkcolor, "", "The background colour."},
    {"setfillstyle", bi_setfillstyle, "pattern:int, c:color", "Fill pattern (EMPTY_FILL .. USER_FILL) and colour."},
    {"setfillpattern", bi_setfillpattern, "pattern:list, c:color", "A user 8x8 fill pattern (8 bytes, MSB left) and colour."},
    {"getfillsettings", bi_getfillsettings, "", "The fill as {pattern, color}."},
    {"getfillpattern", bi_getfillpattern, "", "The user fill pattern (8 bytes)."},
    {"setlinestyle", bi_setlinestyle, "style:int, pattern:num=0, thickness:int=1",
     "Line style (SOLID_LINE .. USERBIT_LINE), 16-bit user pattern, thickness (any 1..n)."},
    {"getlinesettings", bi_getlinesettings, "", "The line style as {linestyle, upattern, thickness}."},
    {"setwritemode", bi_setwritemode, "mode:int", "COPY_PUT or XOR_PUT (also OR/AND/NOT) for line-type calls."},
    {"setpalette", bi_setpalette, "entry:int, ega:int", "Palette entry 0..15 := EGA colour 0..63 (recolours the screen)."},
    {"setallpalette", bi_setallpalette, "palette:any", "Set all 16 entries (a list, or a getpalette() record); -1 keeps one."},
    {"setrgbpalette", bi_setrgbpalette, "entry:int, r:int, g:int, b:int", "Palette entry (or VGA DAC register) := RGB."},
    {"getpalette", bi_getpalette, "", "The palette as {size, colors} (EGA numbers, -1 for RGB entries)."},
    {"getdefaultpalette", bi_getdefaultpalette, "", "The default palette as {size, colors}."},
    {"getpalettesize", bi_getpalettesize, "", "The number of palette entries (16)."},
    {"color", bi_color_set, "c:color|num, g:num?, b:num?, a:num?",
     "Set the drawing colour: color(RED), color(255, 128, 0) (as a with-item, only inside the "
     "block)."},
    {"fill", bi_fill_set, "c:color|num, g:num?, b:num?, a:num?",
     "Set a solid fill colour for the filled shapes (bar, fillellipse, fillpoly, polygon(fill: "
     "true), ...) and 3D solids: fill(RED), fill(255, 0, 0) as in p5.js. Outlines (circle, "
     "rectangle) stay outlines."},
    {"antialias", bi_antialias, "on:bool", "Anti-aliased lines, polygons and curves (off: exact BGI pixels)."},
    {"linewidth", bi_linewidth, "thickness:int", "Line thickness in pixels (keeps the line style)."},
    {"putpixel", bi_putpixel, "x:int, y:int, color:color?", "Set one pixel (default: the drawing colour)."},
    {"getpixel", bi_getpixel, "x:int, y:int",
     "A pixel's colour (a palette colour if drawn with one), nil outside the canvas."},
    {"line", bi_line, "x1:int, y1:int, x2:int, y2:int", "A line in the current colour, style, thickness and write mode."},
    {"lineto", bi_lineto, "x:int, y:int", "A line from the current position to (x, y), which becomes current."},
    {"linerel", bi_linerel, "dx:int, dy:int", "A line from the current position by (dx, dy)."},
    {"rectangle", bi_rectangle, "left:int, top:int, right:int, bottom:int", "A rectangle outline."},
    {"bar", bi_bar, "left:int, top:int, right:int, bottom:int", "A filled rectangle without outline."},
    {"bar3d", bi_bar3d, "left:int, top:int, right:int, bottom:int, depth:int, top_flag:int=1",
     "A filled bar with outline and 45-degree depth edges (top when top_flag is nonzero)."},
    {"circle", bi_circle, "x:int, y:int, r:int", "A circle outline (thickness, not style)."},
    {"arc", bi_arc, "x:int, y:int, start:int, end:int, r:int",
     "A circular arc, degrees counter-clockwise from 3 o'clock."},
    {"ellipse", bi_ellipse, "x:int, y:int, start:int, end:int, rx:int?, ry:int?",
     "An elliptical arc from start to end degrees, counter-clockwise from 3 o'clock (BGI's six "
     "arguments; ellipse(x, y, 0, 360, rx, ry) is the whole ellipse)."},
    {"fillellipse", bi_fillellipse, "x:int, y:int, rx:int, ry:int", "A filled, outlined ellipse."},
    {"pieslice", bi_pieslice, "x:int, y:int, start:int, end:int, r:int", "A filled, outlined circular sector, start to end degrees counter-clockwise from 3 o'clock."},
    {"sector", bi_sector, "x:int, y:int, start:int, end:int, rx:int, ry:int", "A filled, outlined elliptical sector, degrees counter-clockwise from 3 o'clock."},
    {"drawpoly", bi_drawpoly, "n:int|list, points:list?",
     "drawpoly(n, [x1, y1, ...]) as in C (not closed), or drawpoly(points)."},
    {"fillpoly", bi_fillpoly, "n:int|list, points:list?", "A filled polygon, closed automatically, outlined."},
    {"polygon", bi_polygon, "points:list, fill:bool=false",
     "A closed polygon outline from a list of points (fill: true fills and outlines it)."},
    {"star", bi_star, "x:num, y:num, r:num, points:int=5, inner:num=0.5",
     "A filled, outlined star with its first point up."},
    {"floodfill", bi_floodfill, "x:int, y:int, border:color",
     "Fill the region around (x, y) up to the border colour (4-connected, inside the viewport)."},
    {"getarccoords", bi_getarccoords, "", "The last arc's {x, y, xstart, ystart, xend, yend}."},
    {"line_dda", bi_line_dda, "x1:int, y1:int, x2:int, y2:int", "A line by the DDA algorithm."},
    {"line_bresenham", bi_line_bresenham, "x1:int, y1:int, x2:int, y2:int", "A line by Bresenham's algorithm."},
    {"circle_midpoint", bi_circle_midpoint, "x:int, y:int, r:int", "A circle by the midpoint algorithm."},
    {"ellipse_midpoint", bi_ellipse_midpoint, "x:int, y:int, rx:int, ry:int", "An ellipse by the midpoint algorithm."},
    {"scanfill", bi_scanfill, "points:list, rule:str=\"evenodd\"",
     "Scan-line polygon fill (\"evenodd\" or \"nonzero\") in the fill style, no outline."},
    {"boundary_fill", bi_boundary_fill, "x:int, y:int, border:color, connect:int=4",
     "Boundary fill up to the border colour, 4- or 8-connected (iterative)."},
    {"flood_fill", bi_flood_fill, "x:int, y:int, connect:int=4",
     "Flood fill of the region of the seed's colour, 4- or 8-connected (iterative)."},
    {"cohen_sutherland", bi_cohen_sutherland,
     "x1:num, y1:num, x2:num, y2:num, xmin:num, ymin:num, xmax:num, ymax:num",
     "Clip a line to a window (Cohen-Sutherland): [(x1, y1), (x2, y2)], or nil if outside."},
    {"liang_barsky", bi_liang_barsky,
     "x1:num, y1:num, x2:num, y2:num, xmin:num, ymin:num, xmax:num, ymax:num",
     "Clip a line to a window (Liang-Barsky): [(x1, y1), (x2, y2)], or nil if outside."},
    {"outcode", bi_outcode, "x:num, y:num, xmin:num, ymin:num, xmax:num, ymax:num",
     "The Cohen-Sutherland outcode of a point (LEFT 1, RIGHT 2, BOTTOM 4, TOP 8)."},
    {"sutherland_hodgman", bi_sutherland_hodgman, "points:list, xmin:num, ymin:num, xmax:num, ymax:num",
     "Clip a polygon to a window (Sutherland-Hodgman): the clipped points."},
    {"settextstyle", bi_settextstyle, "font:int, direction:int, charsize:int",
     "Font (DEFAULT_FONT 8x8, TRIPLEX_FONT ...), HORIZ_DIR or VERT_DIR (turned 90 degrees "
     "counter-clockwise, reading upwards), size 1..10 (0: user size)."},
    {"settextjustify", bi_settextjustify, "horiz:int, vert:int", "Text justification around the point."},
    {"setusercharsize", bi_setusercharsize, "mx:int, dx:int, my:int, dy:int", "Character size mx/dx by my/dy (charsize 0)."},
    {"gettextsettings", bi_gettextsettings, "", "The text settings {font, direction, charsize, horiz, vert}."},
    {"textwidth", bi_textwidth, "s:str", "Width of s in pixels in the current text style."},
    {"textheight", bi_textheight, "s:str", "Height of s in pixels in the current text style."},
    {"outtextxy", bi_outtextxy, "x:int, y:int, s:str", "Draw text at (x, y); the current position stays."},
    {"outtext", bi_outtext, "s:str", "Draw text at the current position (which moves for LEFT_TEXT, HORIZ_DIR)."},
    {"getimage", bi_getimage, "left:int, top:int, right:int, bottom:int", "Copy a rectangle of the screen as an image."},
    {"putimage", bi_putimage, "x:int, y:int, image:image, op:int=0",
     "Put an image with COPY_PUT, XOR_PUT, OR_PUT, AND_PUT or NOT_PUT (on palette indices)."},
    {"imagesize", bi_imagesize, "left:int, top:int, right:int, bottom:int", "Bytes getimage needs in C for the rectangle."},
    {NULL, NULL, NULL, NULL},
};
