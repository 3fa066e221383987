/* Unit tests of runtime/text_bgi: the BgiOutlineFont hook draws what
 * txt_bgi_draw draws, follows the user-to-canvas transform, and measures
 * like txt_bgi_width/height. */
#include "check.h"
#include "bgi/text_bgi.h"

#include <stdlib.h>

static const uint8_t black[4] = {0, 0, 0, 255};

static RsImage *blank(RsCtx *ctx, RsCanvas *c, RsPalette *pal)
{
    RsImage *im = rs_image_new(ctx, 200, 120, black);
    rs_palette_default(pal);
    rs_canvas_init(c, im, NULL, 0, pal);
    return im;
}

/* Bounding box of non-black pixels. */
static void ink_box(const RsImage *im, int b[4])
{
    b[0] = b[1] = 1 << 30;
    b[2] = b[3] = -1;
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            if (memcmp(rs_px(im, x, y), black, 4) != 0) {
                b[0] = x < b[0] ? x : b[0];
                b[1] = y < b[1] ? y : b[1];
                b[2] = x > b[2] ? x : b[2];
                b[3] = y > b[3] ? y : b[3];
            }
}

/* Through bgi itself: outtextxy with the hook installed draws exactly what
 * txt_bgi_draw draws, viewport offset included. */
static void test_outtextxy(RsCtx *ctx, TxtFonts *f, TxtBgiHook *h)
{
    ImgDoc *d = img_doc_new(ctx, 320, 200);
    BgiState st;
    bgi_state_init(&st, 320, 200);
    bgi_initgraph(&st, d);
    st.outline = &h->hook;
    st.outline_first = true;
    bgi_setcolor(&st, bgi_color_index(BGI_YELLOW));
    CHECK_INT(bgi_settextstyle(ctx, &st, BGI_GOTHIC_FONT, BGI_HORIZ_DIR, 4), RS_OK);
    CHECK_INT(bgi_setviewport(ctx, &st, d, 50, 40, 300, 190, 1), RS_OK);
    CHECK_INT(bgi_outtextxy(ctx, &st, d, 7, 9, "BGI text"), RS_OK);
    RsCanvas c;
    RsPalette pal;
    RsImage *ref = rs_image_new(ctx, 320, 200, black);
    rs_palette_default(&pal);
    rs_canvas_init(&c, ref, NULL, 0, &pal);
    TxtBgiText t = txt_bgi_from_style(&st.text, false);
    RsPaint yellow = rs_paint_index(&pal, BGI_YELLOW, RS_OP_COPY);
    CHECK_INT(txt_bgi_draw(ctx, f, &c, 57, 49, "BGI text", &t, &yellow), RS_OK);
    CHECK(rs_image_equal(d->layers[0]->img, ref));
    CHECK_INT(bgi_textwidth(&st, "BGI text"), txt_bgi_width(ctx, f, "BGI text", &t));
    rs_image_free(ctx, ref);
    img_doc_free(ctx, d);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    TxtFonts *f = txt_fonts_new(&ctx, NULL);
    TxtBgiHook h;
    txt_bgi_hook_init(&h, &ctx, f);
    CHECK(h.hook.ud == &h && h.hook.draw && h.hook.measure);
    BgiTextStyle ts = {BGI_TRIPLEX_FONT, BGI_HORIZ_DIR, 3, BGI_LEFT_TEXT, BGI_TOP_TEXT, 1, 1, 1, 1};
    TxtBgiText t = txt_bgi_from_style(&ts, false);
    CHECK(t.font == 1 && t.charsize == 3 && t.vert == 2 && !t.antialias);
    /* measure = txt_bgi_width / height */
    int w = -1, hh = -1;
    h.hook.measure(h.hook.ud, &ts, "Hook!", &w, &hh);
    CHECK_INT(w, txt_bgi_width(&ctx, f, "Hook!", &t));
    CHECK_INT(hh, 23);
    BgiTextStyle bad = ts;
    bad.font = 42;
    h.hook.measure(h.hook.ud, &bad, "x", &w, &hh);
    CHECK(w == 0 && hh == 0);
    /* identity: the same pixels as txt_bgi_draw; an integer translation
     * in m moves them exactly */
    RsCanvas c1, c2;
    RsPalette p1, p2;
    RsImage *a = blank(&ctx, &c1, &p1), *b = blank(&ctx, &c2, &p2);
    RsPaint yellow = rs_paint_index(&p1, BGI_YELLOW, RS_OP_COPY);
    const double id[6] = {1, 0, 0, 1, 0, 0}, shift[6] = {1, 0, 0, 1, 10, 5};
    CHECK_INT(h.hook.draw(h.hook.ud, &ctx, &c1, &yellow, &ts, id, 30, 20, "Hook!", false), RS_OK);
    CHECK_INT(txt_bgi_draw(&ctx, f, &c2, 30, 20, "Hook!", &t, &yellow), RS_OK);
    CHECK(rs_image_equal(a, b));
    rs_image_fill(a, black);
    rs_image_fill(b, black);
    h.hook.draw(h.hook.ud, &ctx, &c1, &yellow, &ts, shift, 30, 20, "Hook!", false);
    txt_bgi_draw(&ctx, f, &c2, 40, 25, "Hook!", &t, &yellow);
    CHECK(rs_image_equal(a, b));
    /* scaling by 2 about the origin doubles the ink box */
    int b1[4], b2[4];
    rs_image_fill(a, black);
    rs_image_fill(b, black);
    const double twice[6] = {2, 0, 0, 2, 0, 0};
    h.hook.draw(h.hook.ud, &ctx, &c1, &yellow, &ts, id, 20, 12, "Hook!", false);
    h.hook.draw(h.hook.ud, &ctx, &c2, &yellow, &ts, twice, 20, 12, "Hook!", false);
    ink_box(a, b1);
    ink_box(b, b2);
    for (int i = 0; i < 4; i++)
        CHECK_NEAR(b2[i], 2 * b1[i] + (i >= 2), 3);
    test_outtextxy(&ctx, f, &h);
    /* errors come back through the hook */
    CHECK_INT(h.hook.draw(h.hook.ud, &ctx, &c1, &yellow, &bad, id, 0, 0, "x", false), RS_ERR);
    CHECK_STR(ctx.err, "BGI font 42 has no outline font (1..10 are the stroked fonts)");
    rs_image_free(&ctx, a);
    rs_image_free(&ctx, b);
    txt_fonts_free(&ctx, f);
    return check_done("rt_text_bgi");
}
