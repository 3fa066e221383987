/* bgi_text: settextstyle & co, textwidth/textheight and outtext with the
 * 8x8 font (or the outline-font hook for stroked fonts). */
#include "bgi.h"
#include "font8x8.h"
#include "stroke_font.h"

#include <math.h>
#include <string.h>

/* Heights standing in for the stroked fonts at charsize 1..10 while no
 * outline font is installed (SDL_bgi's measured TRIPLEX and SMALL heights). */
static const int stroke_h[10] = {18, 20, 23, 31, 41, 51, 62, 77, 93, 124};
static const int small_h[10] = {5, 6, 6, 9, 12, 15, 18, 22, 27, 36};

/* Cell of the 8x8 font for a text style: 8n x 8n for DEFAULT_FONT at
 * charsize n; the stand-in height for stroked fonts; the user ratios
 * applied to size 1 (default font) or 4 (stroked) when charsize is 0. */
static void cell_size(const BgiTextStyle *ts, int *cw, int *ch)
{
    const int *tab = ts->font == BGI_SMALL_FONT ? small_h : stroke_h;
    if (ts->charsize >= 1) {
        *cw = *ch = ts->font == BGI_DEFAULT_FONT ? 8 * ts->charsize : tab[ts->charsize - 1];
        return;
    }
    double base = ts->font == BGI_DEFAULT_FONT ? 8 : tab[3];
    double w = floor(base * ts->mx / ts->dx + 0.5), h = floor(base * ts->my / ts->dy + 0.5);
    *cw = w > FONT8X8_MAX_CELL ? FONT8X8_MAX_CELL : (int)w;
    *ch = h > FONT8X8_MAX_CELL ? FONT8X8_MAX_CELL : (int)h;
}

/* Stroked fonts are drawn with strokes when their table was built in;
 * otherwise with the outline-font hook if one is installed. */
static int use_strokes(const BgiState *st)
{
    return st->text.font != BGI_DEFAULT_FONT && bgi_stroke_available(st->text.font) &&
           !(st->outline_first && st->outline);
}

static int use_hook(const BgiState *st)
{
    return st->text.font != BGI_DEFAULT_FONT && !use_strokes(st) && st->outline != NULL;
}

/* Width along the text and height of s, as 64-bit values. */
static void measure(const BgiState *st, const char *s, long long *w, long long *h)
{
    if (use_strokes(st)) {
        *w = bgi_stroke_width(&st->text, s);
        *h = bgi_stroke_height(&st->text);
        return;
    }
    if (use_hook(st) && st->outline->measure) {
        int iw = 0, ih = 0;
        st->outline->measure(st->outline->ud, &st->text, s, &iw, &ih);
        *w = iw;
        *h = ih;
        return;
    }
    int cw, ch;
    cell_size(&st->text, &cw, &ch);
    *w = (long long)cw * (long long)strlen(s);
    *h = ch;
}

static int clamp_int(long long v)
{
    return v > 2147483647 ? 2147483647 : v < -2147483647 - 1 ? -2147483647 - 1 : (int)v;
}

int bgi_textwidth(const BgiState *st, const char *s)
{
    long long w, h;
    measure(st, s, &w, &h);
    return clamp_int(w);
}

int bgi_textheight(const BgiState *st, const char *s)
{
    long long w, h;
    measure(st, s, &w, &h);
    return clamp_int(h);
}

int bgi_settextstyle(RsCtx *ctx, BgiState *st, int font, int direction, int charsize)
{
    if (font < BGI_DEFAULT_FONT || font > BGI_BOLD_FONT) {
        st->result = BGI_grInvalidFontNum;
        return rs_fail(ctx, "font must be 0..10 (got %d)", font);
    }
    if (direction != BGI_HORIZ_DIR && direction != BGI_VERT_DIR) {
        st->result = BGI_grError;
        return rs_fail(ctx, "text direction must be HORIZ_DIR or VERT_DIR (got %d)", direction);
    }
    if (charsize < 0) {
        st->result = BGI_grError;
        return rs_fail(ctx, "character size must be 0..10 (got %d)", charsize);
    }
    st->text.font = font;
    st->text.direction = direction;
    st->text.charsize = charsize > 10 ? 10 : charsize;
    return RS_OK;
}

int bgi_settextjustify(RsCtx *ctx, BgiState *st, int horiz, int vert)
{
    if (horiz < 0 || horiz > 2 || vert < 0 || vert > 2) {
        st->result = BGI_grError;
        return rs_fail(ctx, "text justification must be 0..2 (got %d, %d)", horiz, vert);
    }
    st->text.horiz = horiz;
    st->text.vert = vert;
    return RS_OK;
}

int bgi_setusercharsize(RsCtx *ctx, BgiState *st, int mx, int dx, int my, int dy)
{
    if (mx < 0 || my < 0 || dx <= 0 || dy <= 0) {
        st->result = BGI_grError;
        return rs_fail(ctx, "user character size needs mx, my >= 0 and dx, dy > 0");
    }
    st->text.mx = mx;
    st->text.dx = dx;
    st->text.my = my;
    st->text.dy = dy;
    return RS_OK;
}

void bgi_gettextsettings(const BgiState *st, BgiTextStyle *ts)
{
    *ts = st->text;
}

/* What a transformed run of glyph pixels needs. */
typedef struct TextRuns {
    RsCtx *ctx;
    const BgiState *st;
    RsCanvas *c;
    RsPaint p;
    double bx, by;       /* text box top-left, user coordinates */
    long long len;       /* box length along the text (vertical mapping) */
    int vertical;
    int status;          /* first failure */
} TextRuns;

/* Map unrotated text point (u, v) (pixel-centre coordinates) to the device. */
static void run_map(const TextRuns *t, double u, double v, double *o)
{
    if (t->vertical)
        bgi_to_device(t->st, t->bx + v, t->by + (double)t->len - 1 - u, &o[0], &o[1]);
    else
        bgi_to_device(t->st, t->bx + u, t->by + v, &o[0], &o[1]);
}

static void run_quad(void *ud, long long x0, long long y0, long long x1, long long y1)
{
    TextRuns *t = ud;
    if (t->status != RS_OK)
        return;
    double q[8], u0 = x0 - 0.5, u1 = x1 - 0.5, v0 = y0 - 0.5, v1 = y1 - 0.5;
    run_map(t, u0, v0, q);
    run_map(t, u1, v0, q + 2);
    run_map(t, u1, v1, q + 4);
    run_map(t, u0, v1, q + 6);
    int four = 4;
    D2Fill f = d2_fill_solid(&t->p);
    t->status = t->st->aa ? d2_fill_polys_aa(t->ctx, t->c, q, &four, 1, D2_NONZERO, &t->p)
                          : d2_fill_polys(t->ctx, t->c, q, &four, 1, D2_NONZERO, &f);
}

/* Is the transform an integer translation (and no anti-aliasing)? */
static int exact_box(const BgiState *st, double bx, double by, long long *X, long long *Y)
{
    const double *m = st->m;
    if (st->aa || m[0] != 1 || m[1] != 0 || m[2] != 0 || m[3] != 1 || m[4] != floor(m[4]) ||
        m[5] != floor(m[5]) || fabs(m[4]) > 1e15 || fabs(m[5]) > 1e15)
        return 0;
    double dx, dy;
    bgi_to_device(st, bx, by, &dx, &dy);
    *X = (long long)dx;
    *Y = (long long)dy;
    return 1;
}

/* One stroke segment of the text box at (t->bx, t->by), to the device. */
static void stroke_seg(void *ud, double u0, double v0, double u1, double v1)
{
    TextRuns *t = ud;
    if (t->status != RS_OK)
        return;
    double a[2], b[2];
    if (t->vertical) {
        bgi_to_device(t->st, t->bx + v0, t->by + (double)t->len - u0, &a[0], &a[1]);
        bgi_to_device(t->st, t->bx + v1, t->by + (double)t->len - u1, &b[0], &b[1]);
    } else {
        bgi_to_device(t->st, t->bx + u0, t->by + v0, &a[0], &a[1]);
        bgi_to_device(t->st, t->bx + u1, t->by + v1, &b[0], &b[1]);
    }
    D2Pen pen = d2_pen(&t->p);
    t->status = t->st->aa ? d2_line_wu(t->ctx, t->c, a[0], a[1], b[0], b[1], &t->p)
                          : d2_line_f(t->ctx, t->c, a[0], a[1], b[0], b[1], &pen);
}

int bgi_outtextxy(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, const char *s)
{
    RsCanvas c;
    bgi_canvas(st, d, &c);
    RsPaint p = bgi_paint(d, st->color, RS_OP_COPY);
    if (use_hook(st) && st->outline->draw) {
        double m[6];
        memcpy(m, st->m, sizeof m);
        m[4] += st->vp_left;
        m[5] += st->vp_top;
        return st->outline->draw(st->outline->ud, ctx, &c, &p, &st->text, m, x, y, s, st->aa);
    }
    long long w, h;
    measure(st, s, &w, &h);
    int vert = st->text.direction == BGI_VERT_DIR;
    long long bw = vert ? h : w, bh = vert ? w : h; /* the box on the screen */
    long long bx = x - (st->text.horiz == BGI_CENTER_TEXT ? bw / 2 :
                        st->text.horiz == BGI_RIGHT_TEXT ? bw : 0);
    long long by = y - (st->text.vert == BGI_CENTER_TEXT ? bh / 2 :
                        st->text.vert == BGI_BOTTOM_TEXT ? bh : 0);
    if (use_strokes(st)) {
        TextRuns t = {ctx, st, &c, p, (double)bx, (double)by, w, vert, RS_OK};
        bgi_stroke_text(&st->text, s, stroke_seg, &t);
        return t.status;
    }
    int cw, ch;
    cell_size(&st->text, &cw, &ch);
    long long X, Y;
    if (exact_box(st, (double)bx, (double)by, &X, &Y)) {
        font8x8_draw(&c, &p, X, Y, s, cw, ch, vert);
        return RS_OK;
    }
    TextRuns t = {ctx, st, &c, p, (double)bx, (double)by, w, vert, RS_OK};
    font8x8_runs(s, cw, ch, run_quad, &t);
    return t.status;
}

int bgi_outtext(RsCtx *ctx, BgiState *st, ImgDoc *d, const char *s)
{
    int r = bgi_outtextxy(ctx, st, d, st->cpx, st->cpy, s);
    if (st->text.horiz == BGI_LEFT_TEXT && st->text.direction == BGI_HORIZ_DIR)
        st->cpx = clamp_int((long long)st->cpx + bgi_textwidth(st, s));
    return r;
}
