/* Unit tests of runtime/bgi's stroked fonts: Borland's sizes, widths that
 * add up, strokes inside the text box for every justification and
 * direction, and the stand-in when the Hershey table was not built. */
#include "bgi/bgi.h"
#include "bgi/stroke_font.h"
#include "check.h"

#include <string.h>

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

/* The box around every pixel of index c; returns the number of them. */
static int bounds(T *t, int c, int b[4])
{
    int n = 0;
    b[0] = b[1] = 1 << 30;
    b[2] = b[3] = -1;
    const uint8_t *ix = t->d->layers[0]->index;
    for (int y = 0; y < t->d->h; y++)
        for (int x = 0; x < t->d->w; x++)
            if (ix[(size_t)y * t->d->w + x] == c) {
                n++;
                b[0] = x < b[0] ? x : b[0];
                b[1] = y < b[1] ? y : b[1];
                b[2] = x > b[2] ? x : b[2];
                b[3] = y > b[3] ? y : b[3];
            }
    return n;
}

/* Borland's heights: 31 at charsize 4 (SMALL 9), scaled 3/5 .. 4 and truncated. */
static void test_sizes(void)
{
    static const int trip[10] = {18, 20, 23, 31, 41, 51, 62, 77, 93, 124};
    static const int small[10] = {5, 6, 6, 9, 12, 15, 18, 22, 27, 36};
    BgiTextStyle ts = {BGI_TRIPLEX_FONT, BGI_HORIZ_DIR, 1, BGI_LEFT_TEXT, BGI_TOP_TEXT, 1, 1, 1, 1};
    for (int f = BGI_TRIPLEX_FONT; f <= BGI_BOLD_FONT; f++)
        for (int size = 1; size <= 10; size++) {
            ts.font = f;
            ts.charsize = size;
            CHECK_INT(bgi_stroke_height(&ts), f == BGI_SMALL_FONT ? small[size - 1] : trip[size - 1]);
        }
    /* charsize 0: setusercharsize's ratios */
    ts.font = BGI_TRIPLEX_FONT;
    ts.charsize = 0;
    ts.mx = 3, ts.dx = 1, ts.my = 1, ts.dy = 2;
    CHECK_INT(bgi_stroke_height(&ts), 15);
    BgiTextStyle wide = ts;
    wide.charsize = 4;
    if (bgi_stroke_available(BGI_TRIPLEX_FONT)) {
        /* widths add up, and scale with mx/dx */
        long long a = bgi_stroke_width(&wide, "A"), b = bgi_stroke_width(&wide, "B");
        CHECK(a > 10 && b > 10);
        CHECK_INT((int)bgi_stroke_width(&wide, "AB"), (int)(a + b));
        CHECK_INT((int)bgi_stroke_width(&wide, ""), 0);
        long long w3 = bgi_stroke_width(&ts, "A");
        CHECK(w3 >= 3 * a - 1 && w3 <= 3 * a + 1);
        /* bytes without a glyph advance like a space */
        CHECK_INT((int)bgi_stroke_width(&wide, "\x01"), (int)bgi_stroke_width(&wide, " "));
    }
}

/* Every font's strokes stay in (or within a pixel of) the text box, for
 * each justification and both directions. */
static void test_inside_box(void)
{
    if (!bgi_stroke_available(BGI_TRIPLEX_FONT)) {
        CHECK(!bgi_stroke_available(BGI_BOLD_FONT));
        return;
    }
    for (int f = BGI_TRIPLEX_FONT; f <= BGI_BOLD_FONT; f++)
        for (int dir = 0; dir <= 1; dir++)
            for (int just = 0; just <= 2; just++) {
                T t;
                t_open(&t, 400, 400);
                CHECK_INT(bgi_settextstyle(&t.ctx, &t.st, f, dir, 3), RS_OK);
                bgi_settextjustify(&t.ctx, &t.st, just, 2 - just);
                bgi_setcolor(&t.st, bgi_color_index(BGI_YELLOW));
                const char *s = "HITEM";
                int w = bgi_textwidth(&t.st, s), h = bgi_textheight(&t.st, s);
                CHECK_INT(bgi_outtextxy(&t.ctx, &t.st, t.d, 200, 200, s), RS_OK);
                int bw = dir ? h : w, bh = dir ? w : h, b[4];
                int x0 = 200 - (just == 1 ? bw / 2 : just == 2 ? bw : 0);
                int y0 = 200 - (2 - just == 1 ? bh / 2 : 2 - just == 0 ? bh : 0);
                CHECK(bounds(&t, BGI_YELLOW, b) > 20);
                CHECK(b[0] >= x0 - 1 && b[2] <= x0 + bw + (f == BGI_BOLD_FONT ? 3 : 1));
                CHECK(b[1] >= y0 - 1 && b[3] <= y0 + bh + 1);
                t_close(&t);
            }
}

/* The transform's integer translation moves the strokes exactly; the CP
 * advances by textwidth with LEFT_TEXT. */
static void test_translate_and_cp(void)
{
    T a, b;
    t_open(&a, 300, 100);
    t_open(&b, 300, 100);
    bgi_settextstyle(&a.ctx, &a.st, BGI_SANS_SERIF_FONT, BGI_HORIZ_DIR, 2);
    bgi_settextstyle(&b.ctx, &b.st, BGI_SANS_SERIF_FONT, BGI_HORIZ_DIR, 2);
    bgi_outtextxy(&a.ctx, &a.st, a.d, 17, 23, "Shift");
    b.st.m[4] = 7, b.st.m[5] = 3;
    bgi_outtextxy(&b.ctx, &b.st, b.d, 10, 20, "Shift");
    CHECK(memcmp(a.d->layers[0]->index, b.d->layers[0]->index, 300 * 100) == 0);
    bgi_moveto(&a.st, 5, 5);
    bgi_outtext(&a.ctx, &a.st, a.d, "ab");
    CHECK_INT(bgi_getx(&a.st), 5 + bgi_textwidth(&a.st, "ab"));
    t_close(&a);
    t_close(&b);
}

/* Scripts plug FreeType in as the hook; the strokes win unless asked. */
static int hook_draws;
static int fake_draw(void *ud, RsCtx *ctx, RsCanvas *c, const RsPaint *p, const BgiTextStyle *ts,
                     const double m[6], double x, double y, const char *s, bool aa)
{
    (void)ud, (void)ctx, (void)c, (void)p, (void)ts, (void)m, (void)x, (void)y, (void)s, (void)aa;
    hook_draws++;
    return RS_OK;
}

static void fake_measure(void *ud, const BgiTextStyle *ts, const char *s, int *w, int *h)
{
    (void)ud, (void)ts, (void)s;
    *w = 1000;
    *h = 500;
}

static void test_hook_order(void)
{
    T t;
    t_open(&t, 50, 50);
    BgiOutlineFont of = {fake_draw, fake_measure, NULL};
    t.st.outline = &of;
    bgi_settextstyle(&t.ctx, &t.st, BGI_TRIPLEX_FONT, BGI_HORIZ_DIR, 4);
    bgi_outtextxy(&t.ctx, &t.st, t.d, 0, 0, "x");
    bool strokes = bgi_stroke_available(BGI_TRIPLEX_FONT);
    CHECK_INT(hook_draws, strokes ? 0 : 1);
    CHECK_INT(bgi_textheight(&t.st, "x"), strokes ? 31 : 500);
    t.st.outline_first = true;
    bgi_outtextxy(&t.ctx, &t.st, t.d, 0, 0, "x");
    CHECK_INT(hook_draws, strokes ? 1 : 2);
    CHECK_INT(bgi_textheight(&t.st, "x"), 500);
    t_close(&t);
}

int main(void)
{
    test_sizes();
    test_inside_box();
    test_translate_and_cp();
    test_hook_order();
    return check_done("rt_bgi_stroke");
}
