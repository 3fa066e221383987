/* Unit tests of runtime/text rendering: exact pixel properties (two-colour
 * 1-bit text, full-coverage interiors, palette indices, clipping, region
 * independence), golden hashes of renders that were looked at as PNGs
 * (set GFX_TEST_PNG=1 to write them into the working directory), and the
 * BGI stroked-font adapter. Golden hashes hold for FreeType 2.12 (Debian 12)
 * with fonts-dejavu-core 2.37. */
#include "check.h"
#include "codec/png_io.h"
#include "text/text.h"

#include <stdlib.h>

static const uint8_t white[4] = {255, 255, 255, 255};
static const uint8_t black[4] = {0, 0, 0, 255};

/* A canvas over a new image filled with bg, with an index plane. */
typedef struct Pic {
    RsImage *im;
    uint8_t *index;
    RsPalette pal;
    RsCanvas c;
} Pic;

static void pic_new(RsCtx *ctx, Pic *p, int w, int h, const uint8_t bg[4], uint8_t bg_index)
{
    p->im = rs_image_new(ctx, w, h, bg);
    p->index = calloc((size_t)w * h, 1);
    memset(p->index, bg_index, (size_t)w * h);
    rs_palette_default(&p->pal);
    rs_canvas_init(&p->c, p->im, p->index, (size_t)w, &p->pal);
}

static void pic_free(RsCtx *ctx, Pic *p)
{
    rs_image_free(ctx, p->im);
    free(p->index);
}

static uint64_t pic_hash(const Pic *p)
{
    return check_fnv(p->im->px, (size_t)p->im->w * p->im->h * 4, 0);
}

/* Save when GFX_TEST_PNG is set, to look at the picture. */
static void pic_show(RsCtx *ctx, const Pic *p, const char *name)
{
    if (getenv("GFX_TEST_PNG"))
        png_save(ctx, name, p->im, NULL);
}

/* Golden hash check that prints the hash it got. */
static void check_hash(const Pic *p, uint64_t want, const char *name)
{
    uint64_t h = pic_hash(p);
    CHECK(h == want);
    if (h != want)
        fprintf(stderr, "  %s: hash 0x%016llxULL\n", name, (unsigned long long)h);
}

static int same_px(const uint8_t *a, const uint8_t *b)
{
    return memcmp(a, b, 4) == 0;
}

/* Count pixels equal to rgba. */
static long count_px(const Pic *p, const uint8_t rgba[4])
{
    long n = 0;
    for (int y = 0; y < p->im->h; y++)
        for (int x = 0; x < p->im->w; x++)
            n += same_px(rs_px(p->im, x, y), rgba);
    return n;
}

/* Bounding box of pixels that differ from bg; returns the count. */
static long changed_box(const Pic *p, const uint8_t bg[4], int box[4])
{
    long n = 0;
    box[0] = box[1] = 1 << 30;
    box[2] = box[3] = -1;
    for (int y = 0; y < p->im->h; y++)
        for (int x = 0; x < p->im->w; x++)
            if (!same_px(rs_px(p->im, x, y), bg)) {
                n++;
                box[0] = x < box[0] ? x : box[0];
                box[1] = y < box[1] ? y : box[1];
                box[2] = x > box[2] ? x : box[2];
                box[3] = y > box[3] ? y : box[3];
            }
    return n;
}

static void test_hello(RsCtx *ctx, TxtFonts *f)
{
    Pic p;
    pic_new(ctx, &p, 80, 30, black, 0);
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "sans"), 20, rs_paint_rgba(white, RS_OP_COPY));
    CHECK_INT(txt_draw(ctx, &p.c, 10, 21, "Hello", &st), RS_OK);
    pic_show(ctx, &p, "rt_text_hello.png");
    check_hash(&p, 0x7639adf0fc8142beULL, "hello");
    /* ink stays within the measured box (+1 px for coverage of edge pixels) */
    TxtMetrics m;
    txt_measure(ctx, "Hello", &st, &m);
    int box[4];
    CHECK(changed_box(&p, black, box) > 100);
    CHECK(box[0] >= (int)floor(10 + m.x0) && box[2] <= (int)ceil(10 + m.x1));
    CHECK(box[1] >= (int)floor(21 + m.y0) && box[3] <= (int)ceil(21 + m.y1));
    /* the same call again gives the same pixels */
    Pic q;
    pic_new(ctx, &q, 80, 30, black, 0);
    txt_draw(ctx, &q.c, 10, 21, "Hello", &st);
    CHECK(rs_image_equal(p.im, q.im));
    pic_free(ctx, &q);
    pic_free(ctx, &p);
}

/* 1-bit text: only the two colours, and every ink pixel keeps the index. */
static void test_one_bit(RsCtx *ctx, TxtFonts *f)
{
    Pic p;
    pic_new(ctx, &p, 150, 50, black, 0);
    RsPaint yellow = rs_paint_index(&p.pal, 14, RS_OP_COPY);
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "serif"), 24, yellow);
    st.antialias = false;
    st.angle = 10;
    CHECK_INT(txt_draw(ctx, &p.c, 5, 42, "Gothic Qy", &st), RS_OK);
    pic_show(ctx, &p, "rt_text_1bit.png");
    long ink = count_px(&p, yellow.rgba), bg = count_px(&p, black);
    CHECK(ink > 200);
    CHECK_INT(ink + bg, 150 * 50);
    long idx14 = 0, idx0 = 0;
    for (int i = 0; i < 150 * 50; i++) {
        idx14 += p.index[i] == 14;
        idx0 += p.index[i] == 0;
    }
    CHECK_INT(idx14, ink);
    CHECK_INT(idx0, bg);
    check_hash(&p, 0x77b44e340367eefbULL, "1bit");
    pic_free(ctx, &p);
}

/* U+2588 FULL BLOCK: pixels well inside its box have full coverage (exactly
 * the paint, index kept), pixels outside are untouched, the edge pixels in
 * between are blends without an index. */
static void test_full_block(RsCtx *ctx, TxtFonts *f)
{
    Pic p;
    pic_new(ctx, &p, 80, 100, black, 0);
    RsPaint red = rs_paint_index(&p.pal, 4, RS_OP_COPY);
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "sans"), 64, red);
    TxtMetrics m;
    CHECK_INT(txt_measure(ctx, "\xe2\x96\x88", &st, &m), RS_OK);
    CHECK(m.x1 - m.x0 > 30 && m.y1 - m.y0 > 60);
    double ax = 10.3, ay = 75.6;
    CHECK_INT(txt_draw(ctx, &p.c, ax, ay, "\xe2\x96\x88", &st), RS_OK);
    pic_show(ctx, &p, "rt_text_block.png");
    double x0 = ax + m.x0, x1 = ax + m.x1, y0 = ay + m.y0, y1 = ay + m.y1;
    int inside = 0, outside = 0, edge = 0, wrong = 0;
    for (int y = 0; y < 100; y++)
        for (int x = 0; x < 80; x++) {
            const uint8_t *px = rs_px(p.im, x, y);
            uint8_t ix = p.index[y * 80 + x];
            if (x >= x0 && x + 1 <= x1 && y >= y0 && y + 1 <= y1) {
                inside++;
                wrong += !(same_px(px, red.rgba) && ix == 4);
            } else if (x + 1 <= x0 || x >= x1 || y + 1 <= y0 || y >= y1) {
                outside++;
                wrong += !(same_px(px, black) && ix == 0);
            } else {
                edge++;
                wrong += ix != RS_NOINDEX || px[1] != 0 || px[0] == 0 || px[0] >= red.rgba[0];
            }
        }
    CHECK(inside > 1500 && outside > 1500 && edge > 50);
    CHECK_INT(wrong, 0);
    /* a half-transparent paint over black gives exactly half grey inside */
    uint8_t half[4] = {255, 255, 255, 128}, grey[4] = {128, 128, 128, 255};
    st.paint = rs_paint_rgba(half, RS_OP_COPY);
    rs_image_fill(p.im, black);
    txt_draw(ctx, &p.c, ax, ay, "\xe2\x96\x88", &st);
    CHECK(same_px(rs_px(p.im, 30, 40), grey));
    pic_free(ctx, &p);
}

/* Clipping: nothing outside the clip rectangle changes, and inside it the
 * pixels are those of an unclipped render (the mask region does not matter). */
static void test_clip(RsCtx *ctx, TxtFonts *f)
{
    uint8_t bg[4] = {20, 30, 40, 255}, gold[4] = {250, 200, 40, 255}, red[4] = {200, 0, 0, 255};
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "sans-bold"), 36, rs_paint_rgba(gold, RS_OP_COPY));
    st.outline = 2;
    st.outline_paint = rs_paint_rgba(red, RS_OP_COPY);
    st.shadow = true;
    st.shadow_dx = 5;
    st.shadow_dy = 4;
    st.shadow_blur = 3;
    Pic full, clip;
    pic_new(ctx, &full, 200, 60, bg, 0);
    pic_new(ctx, &clip, 200, 60, bg, 0);
    rs_canvas_clip(&clip.c, 37, 12, 121, 47);
    CHECK_INT(txt_draw(ctx, &full.c, 8, 44, "Clipped!", &st), RS_OK);
    CHECK_INT(txt_draw(ctx, &clip.c, 8, 44, "Clipped!", &st), RS_OK);
    pic_show(ctx, &full, "rt_text_effects.png");
    pic_show(ctx, &clip, "rt_text_clip.png");
    int wrong = 0, changed = 0;
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 200; x++) {
            const uint8_t *a = rs_px(full.im, x, y), *b = rs_px(clip.im, x, y);
            if (x >= 37 && x <= 121 && y >= 12 && y <= 47) {
                wrong += !same_px(a, b);
                changed += !same_px(b, bg);
            } else {
                wrong += !same_px(b, bg);
            }
        }
    CHECK_INT(wrong, 0);
    CHECK(changed > 500);
    CHECK(count_px(&full, gold) > 300 && count_px(&full, red) > 100);
    check_hash(&full, 0xae27b32a1827b33cULL, "effects");
    pic_free(ctx, &full);
    pic_free(ctx, &clip);
}

static void test_rotated(RsCtx *ctx, TxtFonts *f)
{
    Pic p;
    pic_new(ctx, &p, 160, 160, white, 15);
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "serif-italic"), 18, rs_paint_rgba(black, RS_OP_COPY));
    st.halign = TXT_CENTER;
    st.valign = TXT_MIDDLE;
    st.angle = 30;
    st.spacing = 1;
    CHECK_INT(txt_draw(ctx, &p.c, 80, 80, "Rotated 30\ncentred lines\n3rd", &st), RS_OK);
    st.angle = 90;
    st.halign = TXT_LEFT;
    st.valign = TXT_BASELINE;
    st.face = txt_font(ctx, f, "mono");
    CHECK_INT(txt_draw(ctx, &p.c, 150, 150, "upwards", &st), RS_OK);
    pic_show(ctx, &p, "rt_text_rotated.png");
    /* the vertical string occupies a tall strip left of x = 150 */
    int box[4];
    Pic strip;
    pic_new(ctx, &strip, 160, 160, white, 15);
    txt_draw(ctx, &strip.c, 150, 150, "upwards", &st);
    changed_box(&strip, white, box);
    CHECK(box[2] <= 150 + 5 && box[3] <= 150 && box[3] - box[1] > 3 * (box[2] - box[0]));
    pic_free(ctx, &strip);
    check_hash(&p, 0x321b4aef6ed58ab2ULL, "rotated");
    pic_free(ctx, &p);
}

/* Huge glyphs partly on a small canvas, and a damaged font: no trouble. */
static void test_extremes(RsCtx *ctx, TxtFonts *f)
{
    Pic p;
    pic_new(ctx, &p, 64, 64, black, 0);
    TxtStyle st;
    txt_style_init(&st, txt_font(ctx, f, "sans"), TXT_MAX_SIZE, rs_paint_rgba(white, RS_OP_COPY));
    CHECK_INT(txt_draw(ctx, &p.c, -1000, 3000, "\xe2\x96\x88", &st), RS_OK);
    CHECK_INT(count_px(&p, white), 64 * 64); /* inside a 4096 px full block */
    st.xscale = 16;
    st.outline = 256;
    st.angle = 33;
    CHECK_INT(txt_draw(ctx, &p.c, -30000, 20000, "MW", &st), RS_OK);
    st.xscale = 1;
    st.outline = 0;
    st.angle = 0;
    st.size = 0.01; /* far below a pixel: draws at most faint dots */
    CHECK_INT(txt_draw(ctx, &p.c, 10, 10, "tiny", &st), RS_OK);
    st.size = 8;
    st.spacing = -4096;
    CHECK_INT(txt_draw(ctx, &p.c, 10, 10, "backwards", &st), RS_OK);
    pic_free(ctx, &p);
    /* overwrite the middle of a real font with junk: loads fail or draw junk */
    FILE *fp = fopen("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "rb");
    static unsigned char buf[1 << 20];
    size_t n = fp ? fread(buf, 1, sizeof buf, fp) : 0;
    if (fp)
        fclose(fp);
    uint32_t seed = 7;
    for (size_t i = n / 3; i < n; i += 97) {
        seed = seed * 1664525u + 1013904223u;
        buf[i] = (unsigned char)(seed >> 24);
    }
    fp = fopen("rt_text_junk.ttf", "wb");
    fwrite(buf, 1, n, fp);
    fclose(fp);
    TxtFace *junk = txt_font(ctx, f, "rt_text_junk.ttf");
    if (junk) {
        pic_new(ctx, &p, 200, 40, black, 0);
        txt_style_init(&st, junk, 20, rs_paint_rgba(white, RS_OP_COPY));
        st.outline = 1;
        char s[96];
        for (int i = 0; i < 95; i++)
            s[i] = (char)(32 + i);
        s[95] = 0;
        int rc = txt_draw(ctx, &p.c, 0, 30, s, &st);
        CHECK(rc == RS_OK || rc == RS_ERR);
        pic_free(ctx, &p);
    }
    remove("rt_text_junk.ttf");
}

/* {====== BGI stroked fonts ======} */

static TxtBgiText bgi(int font, int dir, int charsize, int horiz, int vert)
{
    TxtBgiText t = {font, dir, charsize, 1, 1, 1, 1, horiz, vert, false};
    return t;
}

static void test_bgi_sizes(RsCtx *ctx, TxtFonts *f)
{
    static const int triplex[10] = {18, 20, 23, 31, 41, 51, 62, 77, 93, 124};
    static const int small[10] = {5, 6, 6, 9, 12, 15, 18, 22, 27, 36};
    for (int n = 1; n <= 10; n++) {
        TxtBgiText t = bgi(1, 0, n, 0, 2);
        CHECK_INT(txt_bgi_height(ctx, f, "x", &t), triplex[n - 1]);
        t.font = 2;
        CHECK_INT(txt_bgi_height(ctx, f, "x", &t), small[n - 1]);
        t.font = 4;
        CHECK_INT(txt_bgi_height(ctx, f, "", &t), triplex[n - 1]);
    }
    TxtBgiText u = bgi(1, 0, 0, 0, 2);
    u.my = 2; /* user size: charsize 4 times my/dy */
    CHECK_INT(txt_bgi_height(ctx, f, "x", &u), 62);
    u.my = 1, u.dy = 2;
    CHECK_INT(txt_bgi_height(ctx, f, "x", &u), 16); /* 15.5 rounds up */
    u.font = 2, u.my = 2, u.dy = 1;
    CHECK_INT(txt_bgi_height(ctx, f, "x", &u), 18);
    u.my = 0; /* a zero ratio counts as 1 */
    CHECK_INT(txt_bgi_height(ctx, f, "x", &u), 9);
    /* widths: empty is 0, scale with charsize and with mx/dx */
    TxtBgiText t4 = bgi(1, 0, 4, 0, 2), t8 = bgi(1, 0, 8, 0, 2);
    CHECK_INT(txt_bgi_width(ctx, f, "", &t4), 0);
    int w4 = txt_bgi_width(ctx, f, "Hello, BGI", &t4);
    int w8 = txt_bgi_width(ctx, f, "Hello, BGI", &t8);
    CHECK(w4 > 100);
    CHECK_NEAR(w8, w4 * 77.0 / 31.0, 2.0); /* both rounded */
    TxtBgiText wide = bgi(1, 0, 0, 0, 2);
    wide.mx = 2;
    CHECK_NEAR(txt_bgi_width(ctx, f, "Hello, BGI", &wide), 2.0 * w4, 1.5);
    CHECK_INT(txt_bgi_height(ctx, f, "x", &wide), 31);
    /* errors */
    TxtBgiText bad = bgi(0, 0, 4, 0, 2);
    CHECK_INT(txt_bgi_width(ctx, f, "x", &bad), RS_ERR);
    CHECK_STR(ctx->err, "BGI font 0 has no outline font (1..10 are the stroked fonts)");
    bad = bgi(1, 2, 4, 0, 2);
    CHECK_INT(txt_bgi_height(ctx, f, "x", &bad), RS_ERR);
    CHECK_STR(ctx->err, "BGI text direction 2 is neither HORIZ_DIR nor VERT_DIR");
    bad = bgi(1, 0, 11, 0, 2);
    CHECK_INT(txt_bgi_height(ctx, f, "x", &bad), RS_ERR);
    CHECK_STR(ctx->err, "BGI charsize 11 is out of range 0..10");
    bad = bgi(1, 0, 4, 3, 0);
    CHECK_INT(txt_bgi_width(ctx, f, "x", &bad), RS_ERR);
    CHECK_STR(ctx->err, "BGI text justification (3, 0) is out of range 0..2");
    bad = bgi(1, 0, 0, 0, 2);
    bad.my = 1000; /* 31000 px tall */
    CHECK_INT(txt_bgi_width(ctx, f, "x", &bad), RS_ERR);
}

/* Draw s in BGI text t at (x, y) on a fresh canvas; box of the ink. */
static long bgi_box(RsCtx *ctx, TxtFonts *f, TxtBgiText t, int x, int y, const char *s, int box[4])
{
    Pic p;
    pic_new(ctx, &p, 320, 240, black, 0);
    RsPaint yellow = rs_paint_index(&p.pal, 14, RS_OP_COPY);
    CHECK_INT(txt_bgi_draw(ctx, f, &p.c, x, y, s, &t, &yellow), RS_OK);
    long n = changed_box(&p, black, box);
    long idx = 0;
    for (int i = 0; i < 320 * 240; i++)
        idx += p.index[i] == 14;
    CHECK_INT(idx, n); /* 1-bit BGI text keeps the palette index on every pixel */
    CHECK_INT(count_px(&p, yellow.rgba), n);
    pic_free(ctx, &p);
    return n;
}

static void test_bgi_place(RsCtx *ctx, TxtFonts *f)
{
    int b[4];
    const char *s = "HHH"; /* no descenders: the ink ends on the baseline */
    /* ink height of "Hg" is close to textheight for every charsize */
    static const int triplex[10] = {18, 20, 23, 31, 41, 51, 62, 77, 93, 124};
    for (int n = 1; n <= 8; n++) {
        bgi_box(ctx, f, bgi(1, 0, n, 0, 2), 4, 4, "Hg", b);
        int ink = b[3] - b[1] + 1, h = triplex[n - 1];
        CHECK(abs(ink - h) <= (h / 20 > 2 ? h / 20 : 2));
    }
    /* LEFT, TOP at (20, 10): baseline at 10 + 31, the left edge near 20 */
    CHECK(bgi_box(ctx, f, bgi(1, 0, 4, 0, 2), 20, 10, s, b) > 100);
    CHECK_INT(b[3], 10 + 31 - 1);
    CHECK(b[0] >= 20 && b[0] <= 24);
    /* BOTTOM: baseline at y; CENTER: at y + 31/2 */
    bgi_box(ctx, f, bgi(1, 0, 4, 0, 0), 20, 100, s, b);
    CHECK_INT(b[3], 100 - 1);
    bgi_box(ctx, f, bgi(1, 0, 4, 0, 1), 20, 100, s, b);
    CHECK_INT(b[3], 100 + 15 - 1);
    /* RIGHT and CENTER horizontally */
    TxtBgiText t = bgi(1, 0, 4, 2, 0);
    int w = txt_bgi_width(ctx, f, s, &t);
    bgi_box(ctx, f, t, 300, 100, s, b);
    CHECK(b[2] < 300 && b[2] >= 300 - 5);
    t.horiz = 1;
    bgi_box(ctx, f, t, 160, 100, s, b);
    CHECK(b[0] >= 160 - w / 2 && b[0] <= 160 - w / 2 + 4);
    /* VERT_DIR, LEFT/BOTTOM at (40, 200): runs up from y, baseline at x + 31 */
    bgi_box(ctx, f, bgi(3, 1, 4, 0, 0), 40, 200, s, b);
    CHECK_INT(b[2], 40 + 31 - 1);
    CHECK(b[3] <= 200 && b[3] >= 200 - 4);
    CHECK(b[3] - b[1] > 2 * (b[2] - b[0]));
    /* VERT_DIR, RIGHT/TOP: baseline at x, the string ends at y */
    bgi_box(ctx, f, bgi(3, 1, 4, 2, 2), 100, 150, s, b);
    CHECK_INT(b[2], 100 - 1);
    CHECK(b[1] >= 150 && b[1] <= 150 + 4);
}

/* All ten stroked fonts, each in its own style, as a picture to look at. */
static void test_bgi_sheet(RsCtx *ctx, TxtFonts *f)
{
    static const char *const names[11] = {"",        "TRIPLEX", "SMALL",       "SANS_SERIF",
                                          "GOTHIC",  "SCRIPT",  "SIMPLEX",     "TRIPLEX_SCR",
                                          "COMPLEX", "EUROPEAN", "BOLD"};
    Pic p;
    pic_new(ctx, &p, 640, 480, black, 0);
    int y = 4;
    for (int n = 1; n <= 10; n++) {
        TxtBgiText t = bgi(n, 0, n == 2 ? 7 : 2, 0, 2);
        RsPaint col = rs_paint_index(&p.pal, 9 + n % 7, RS_OP_COPY);
        char line[64];
        snprintf(line, sizeof line, "%d %s: The quick brown fox 0123", n, names[n]);
        CHECK_INT(txt_bgi_draw(ctx, f, &p.c, 8, y, line, &t, &col), RS_OK);
        y += txt_bgi_height(ctx, f, line, &t) + 6;
    }
    TxtBgiText v = bgi(1, 1, 4, 0, 0), aa = bgi(3, 0, 4, 0, 2);
    RsPaint w = rs_paint_index(&p.pal, 15, RS_OP_COPY);
    CHECK_INT(txt_bgi_draw(ctx, f, &p.c, 590, 470, "VERT_DIR", &v, &w), RS_OK);
    aa.antialias = true;
    CHECK_INT(txt_bgi_draw(ctx, f, &p.c, 300, 300, "anti-aliased", &aa, &w), RS_OK);
    pic_show(ctx, &p, "rt_text_bgi.png");
    check_hash(&p, 0xcb704fb9d80eef06ULL, "bgi");
    pic_free(ctx, &p);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    TxtFonts *f = txt_fonts_new(&ctx, NULL);
    if (!f || !txt_font(&ctx, f, "sans")) {
        fprintf(stderr, "rt_text_render: no DejaVu fonts (%s)\n", ctx.err);
        return 1;
    }
    test_hello(&ctx, f);
    test_one_bit(&ctx, f);
    test_full_block(&ctx, f);
    test_clip(&ctx, f);
    test_rotated(&ctx, f);
    test_extremes(&ctx, f);
    test_bgi_sizes(&ctx, f);
    test_bgi_place(&ctx, f);
    test_bgi_sheet(&ctx, f);
    txt_fonts_free(&ctx, f);
    return check_done("rt_text_render");
}
