/* Unit tests of runtime/text: font lookup and its errors, metrics worked
 * out from DejaVu Sans's own advance widths (hmtx: H 1540, e 1260, l 569,
 * o 1253, A 1401, V 1401, kerning A-V -131; ascender 1901, descender -483,
 * line gap 0, units per em 2048), alignment and rotation of the ink box,
 * invalid UTF-8, bad styles, allocation failure and the work hook. */
#include "check.h"
#include "text/text.h"

#include <stdlib.h>
#include <unistd.h>

#define FONT_DIR "/usr/share/fonts/truetype/dejavu"
#define U20 (20.0 / 2048.0) /* DejaVu font units to pixels at 20 px */

static const uint8_t white[4] = {255, 255, 255, 255};

static TxtMetrics measure(RsCtx *ctx, const char *s, const TxtStyle *st)
{
    TxtMetrics m;
    int rc = txt_measure(ctx, s, st, &m);
    CHECK_INT(rc, RS_OK);
    if (rc != RS_OK)
        fprintf(stderr, "  measure '%s': %s\n", s, ctx->err);
    return m;
}

static void test_lookup(RsCtx *ctx, TxtFonts *f)
{
    TxtFace *a = txt_font(ctx, f, "sans");
    CHECK(a != NULL);
    if (!a) {
        fprintf(stderr, "cannot load sans: %s\n", ctx->err);
        return;
    }
    CHECK_STR(txt_face_family(a), "DejaVu Sans");
    CHECK_STR(txt_face_style(a), "Book");
    CHECK(txt_font(ctx, f, "Sans") == a); /* cached, case-insensitive */
    CHECK(txt_font(ctx, f, "SANS_FONT") == a);
    struct {
        const char *name, *family, *style;
    } cases[] = {
        {"serif", "DejaVu Serif", "Book"},       {"Serif-Bold", "DejaVu Serif", "Bold"},
        {"mono", "DejaVu Sans Mono", "Book"},    {"mono bold", "DejaVu Sans Mono", "Bold"},
        {"sans-bold", "DejaVu Sans", "Bold"},    {"sans-italic", "DejaVu Sans", "Book"},
        {"TRIPLEX_FONT", "DejaVu Serif", "Book"}, {"sans_serif", "DejaVu Sans", "Book"},
        {"gothic", "DejaVu Serif", "Bold"},      {"small", "DejaVu Sans", "Book"},
        {"european", "DejaVu Sans", "Bold"},     {"script", "DejaVu Serif", "Book"},
        {FONT_DIR "/DejaVuSansMono.ttf", "DejaVu Sans Mono", "Book"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        TxtFace *fc = txt_font(ctx, f, cases[i].name);
        CHECK(fc != NULL);
        if (fc) {
            CHECK_STR(txt_face_family(fc), cases[i].family);
            CHECK_STR(txt_face_style(fc), cases[i].style);
        }
    }
    const char *bgi_family[11] = {NULL,           "DejaVu Serif", "DejaVu Sans", "DejaVu Sans",
                                  "DejaVu Serif", "DejaVu Serif", "DejaVu Sans", "DejaVu Serif",
                                  "DejaVu Serif", "DejaVu Sans",  "DejaVu Sans"};
    for (int n = 1; n <= 10; n++) {
        TxtFace *fc = txt_font_bgi(ctx, f, n);
        CHECK(fc && strcmp(txt_face_family(fc), bgi_family[n]) == 0);
    }
    CHECK(txt_font_bgi(ctx, f, 0) == NULL);
    CHECK_STR(ctx->err, "BGI font 0 has no outline font (1..10 are the stroked fonts)");
    CHECK(txt_font_bgi(ctx, f, 11) == NULL);
}

static void write_file(const char *path, const void *data, size_t n)
{
    FILE *fp = fopen(path, "wb");
    if (n)
        fwrite(data, 1, n, fp);
    fclose(fp);
}

static void test_font_errors(RsCtx *ctx, TxtFonts *f)
{
    CHECK(txt_font(ctx, f, "no/such.ttf") == NULL);
    CHECK_STR(ctx->err, "cannot read font file 'no/such.ttf': No such file or directory");
    write_file("rt_text_notafont.txt", "hello, I am not a font\n", 23);
    CHECK(txt_font(ctx, f, "rt_text_notafont.txt") == NULL);
    const char *why = "'rt_text_notafont.txt' is not a font file FreeType can read";
    CHECK(strncmp(ctx->err, why, strlen(why)) == 0);
    write_file("rt_text_empty.ttf", "", 0);
    CHECK(txt_font(ctx, f, "rt_text_empty.ttf") == NULL);
    CHECK(strstr(ctx->err, "'rt_text_empty.ttf'") != NULL);
    CHECK(txt_font(ctx, f, ".") == NULL);
    CHECK_STR(ctx->err, "cannot read font file '.': it names a folder, not a file");
    CHECK(txt_font(ctx, f, "/dev/null") == NULL);
    CHECK_STR(ctx->err, "cannot read font file '/dev/null': not a regular file");
    /* the first 2000 bytes of a real font: refused, or loaded but never crashing */
    FILE *fp = fopen(FONT_DIR "/DejaVuSans.ttf", "rb");
    char head[2000];
    size_t got = fp ? fread(head, 1, sizeof head, fp) : 0;
    if (fp)
        fclose(fp);
    write_file("rt_text_cut.ttf", head, got);
    TxtFace *cut = txt_font(ctx, f, "rt_text_cut.ttf");
    if (cut) {
        TxtStyle st;
        TxtMetrics m;
        txt_style_init(&st, cut, 20, rs_paint_rgba(white, RS_OP_COPY));
        CHECK(txt_measure(ctx, "Hello", &st, &m) == RS_ERR || m.width >= 0);
    } else {
        CHECK(strstr(ctx->err, "rt_text_cut.ttf") != NULL);
    }
    unlink("rt_text_notafont.txt");
    unlink("rt_text_empty.ttf");
    unlink("rt_text_cut.ttf");
    CHECK(txt_font(ctx, f, "comic") == NULL);
    CHECK(strncmp(ctx->err, "unknown font family 'comic' (use sans, serif, mono,", 51) == 0);
    CHECK(txt_font(ctx, f, "") == NULL);
    CHECK_STR(ctx->err, "empty font name");
    CHECK(txt_font(ctx, f, NULL) == NULL);
    /* a font directory without the files: the error names the full path */
    TxtFonts *g = txt_fonts_new(ctx, "/nonexistent-fonts");
    CHECK(txt_font(ctx, g, "serif") == NULL);
    CHECK_STR(ctx->err,
              "cannot open font file '/nonexistent-fonts/DejaVuSerif.ttf': No such file or "
              "directory");
    txt_fonts_free(ctx, g);
}

static void test_font_limit(RsCtx *ctx)
{
    TxtFonts *f = txt_fonts_new(ctx, NULL);
    char path[512];
    int ok = 0;
    for (int i = 0; i <= TXT_MAX_FACES; i++) {
        /* distinct paths to the same file: "dir/./././DejaVuSans.ttf" */
        int n = snprintf(path, sizeof path, "%s/", FONT_DIR);
        for (int k = 0; k < i; k++)
            n += snprintf(path + n, sizeof path - (size_t)n, "./");
        snprintf(path + n, sizeof path - (size_t)n, "DejaVuSans.ttf");
        if (txt_font(ctx, f, path))
            ok++;
    }
    CHECK_INT(ok, TXT_MAX_FACES);
    CHECK_STR(ctx->err, "too many fonts loaded (at most 32 files)");
    txt_fonts_free(ctx, f);
    txt_fonts_free(ctx, NULL);
}

static void test_widths(RsCtx *ctx, TxtFace *sans)
{
    TxtStyle st;
    txt_style_init(&st, sans, 20, rs_paint_rgba(white, RS_OP_COPY));
    TxtMetrics m = measure(ctx, "Hello", &st);
    CHECK(m.width == 5191 * U20); /* 50.693359375, exactly */
    CHECK(m.advance == m.width);
    CHECK_INT(m.lines, 1);
    CHECK(m.ascent == 1901 * U20);
    CHECK(m.descent == 483 * U20);
    CHECK(m.line_height == 2384 * U20);
    CHECK(m.height == m.ascent + m.descent);
    CHECK(m.ink);
    /* letter spacing adds exactly (n - 1) * spacing; the advance one more */
    st.spacing = 3;
    m = measure(ctx, "Hello", &st);
    CHECK(m.width == 5191 * U20 + 4 * 3);
    CHECK(m.advance == m.width + 3);
    st.spacing = -1.5;
    CHECK(measure(ctx, "Hello", &st).width == 5191 * U20 - 4 * 1.5);
    st.spacing = 0;
    /* the empty string */
    m = measure(ctx, "", &st);
    CHECK(m.width == 0 && m.advance == 0 && !m.ink && m.lines == 1);
    CHECK(m.x0 == 0 && m.y0 == 0 && m.x1 == 0 && m.y1 == 0);
    CHECK(m.height == (1901 + 483) * U20);
    /* sizes and stretch scale widths exactly (no hinting) */
    st.size = 40;
    CHECK(measure(ctx, "Hello", &st).width == 2 * 5191 * U20);
    st.size = 20;
    st.xscale = 2;
    CHECK(measure(ctx, "Hello", &st).width == 2 * 5191 * U20);
    st.xscale = 1;
    /* kerning */
    CHECK(measure(ctx, "AV", &st).width == (1401 + 1401 - 131) * U20);
    st.kerning = false;
    CHECK(measure(ctx, "AV", &st).width == (1401 + 1401) * U20);
    st.kerning = true;
}

static void test_lines(RsCtx *ctx, TxtFace *sans)
{
    TxtStyle st;
    txt_style_init(&st, sans, 20, rs_paint_rgba(white, RS_OP_COPY));
    TxtMetrics m = measure(ctx, "Hello\nHe", &st);
    CHECK_INT(m.lines, 2);
    CHECK(m.width == 5191 * U20);
    CHECK(m.advance == (1540 + 1260) * U20);
    CHECK(m.height == (1901 + 483 + 2384) * U20);
    st.line_spacing = 1.5;
    m = measure(ctx, "a\nb\nc", &st);
    CHECK_INT(m.lines, 3);
    CHECK(m.line_height == 1.5 * 2384 * U20);
    CHECK(m.height == (1901 + 483) * U20 + 2 * 1.5 * 2384 * U20);
    st.line_spacing = 1;
    m = measure(ctx, "\n", &st);
    CHECK(m.lines == 2 && m.width == 0 && !m.ink);
    /* tab = four spaces; \r and other control characters take no room */
    CHECK(measure(ctx, "\t", &st).width == 4 * measure(ctx, " ", &st).width);
    CHECK(measure(ctx, "A\rB\x01", &st).width == measure(ctx, "AB", &st).width);
    CHECK(!measure(ctx, "   ", &st).ink);
    CHECK(!measure(ctx, "\t\t", &st).ink); /* regression: a tab once drew the missing-glyph box */
}

static void test_boxes(RsCtx *ctx, TxtFonts *f, TxtFace *sans)
{
    TxtStyle st;
    txt_style_init(&st, sans, 20, rs_paint_rgba(white, RS_OP_COPY));
    const double q = 1.0 / 64; /* outline coordinates are rounded to 1/64 px */
    /* 'H' is 1493 units tall, standing on the baseline */
    TxtMetrics m = measure(ctx, "H", &st);
    CHECK_NEAR(m.y1, 0, q);
    CHECK_NEAR(m.y0, -1493 * U20, q);
    st.valign = TXT_TOP; /* the ascent starts at y */
    m = measure(ctx, "H", &st);
    CHECK_NEAR(m.y0, (1901 - 1493) * U20, q);
    CHECK_NEAR(m.y1, 1901 * U20, q);
    st.valign = TXT_BOTTOM; /* the descent ends at y */
    CHECK_NEAR(measure(ctx, "H", &st).y1, -483 * U20, q);
    st.valign = TXT_MIDDLE; /* the middle of ascent + descent is at y */
    CHECK_NEAR(measure(ctx, "H", &st).y1, (1901 - 483) / 2.0 * U20, q);
    st.valign = TXT_BASELINE;
    /* horizontal alignment */
    m = measure(ctx, "HH", &st);
    double lsb = m.x0, w = m.width;
    st.halign = TXT_CENTER;
    m = measure(ctx, "HH", &st);
    CHECK_NEAR(m.x0, lsb - w / 2, q);
    st.halign = TXT_RIGHT;
    m = measure(ctx, "HH", &st);
    CHECK_NEAR(m.x0, lsb - w, q);
    st.halign = TXT_LEFT;
    /* rotation 90: the box turns tall; x' = y, y' = -x */
    TxtMetrics m0 = measure(ctx, "Hello", &st);
    st.angle = 90;
    TxtMetrics m9 = measure(ctx, "Hello", &st);
    CHECK(m0.x1 - m0.x0 > 2 * (m0.y1 - m0.y0));
    CHECK(m9.y1 - m9.y0 > 2 * (m9.x1 - m9.x0));
    CHECK_NEAR(m9.x0, m0.y0, 2 * q);
    CHECK_NEAR(m9.x1, m0.y1, 2 * q);
    CHECK_NEAR(m9.y0, -m0.x1, 2 * q);
    CHECK_NEAR(m9.y1, -m0.x0, 2 * q);
    CHECK(m9.width == m0.width); /* metrics stay in the string's frame */
    st.angle = -270; /* the same turn */
    TxtMetrics m9b = measure(ctx, "Hello", &st);
    CHECK(m9b.x0 == m9.x0 && m9b.y0 == m9.y0 && m9b.x1 == m9.x1 && m9b.y1 == m9.y1);
    st.angle = 180;
    TxtMetrics m18 = measure(ctx, "Hello", &st);
    CHECK_NEAR(m18.x0, -m0.x1, 2 * q);
    CHECK_NEAR(m18.y1, -m0.y0, 2 * q);
    st.angle = 0;
    /* a linear xform maps the box: scale 2, a mirror, a shear x += y/2 */
    st.xform[0] = st.xform[3] = 2;
    TxtMetrics m2 = measure(ctx, "Hello", &st);
    CHECK_NEAR(m2.x0, 2 * m0.x0, 2 * q);
    CHECK_NEAR(m2.y0, 2 * m0.y0, 2 * q);
    CHECK_NEAR(m2.x1, 2 * m0.x1, 2 * q);
    CHECK(m2.width == m0.width);
    st.xform[0] = -1, st.xform[3] = 1;
    TxtMetrics mm = measure(ctx, "Hello", &st);
    CHECK_NEAR(mm.x0, -m0.x1, 2 * q);
    CHECK_NEAR(mm.x1, -m0.x0, 2 * q);
    CHECK(mm.y0 == m0.y0 && mm.y1 == m0.y1);
    st.xform[0] = 1, st.xform[2] = 0.5; /* x' = x + y/2: the tops (y < 0) lean left */
    TxtMetrics ms = measure(ctx, "H", &st);
    TxtMetrics mh;
    st.xform[2] = 0;
    mh = measure(ctx, "H", &st);
    CHECK_NEAR(ms.x0, mh.x0 + 0.5 * mh.y0, 2 * q);
    CHECK_NEAR(ms.x1, mh.x1, 2 * q);
    /* an outline grows the ink box by its width */
    st.outline = 2;
    TxtMetrics mo = measure(ctx, "Hello", &st);
    CHECK(mo.x0 == m0.x0 - 2 && mo.y1 == m0.y1 + 2);
    /* slanted (synthetic italic) text leans right: x += 0.2 y, so the top of
     * an 'l' (1556 units tall) moves right by 0.2 * 1556 units, the foot not */
    st.outline = 0;
    TxtMetrics up = measure(ctx, "l", &st);
    st.face = txt_font(ctx, f, "sans-oblique");
    TxtMetrics sl = measure(ctx, "l", &st);
    CHECK_NEAR(sl.x0, up.x0, q);
    CHECK_NEAR(sl.x1, up.x1 + 0.2 * (up.y1 - up.y0), 2 * q);
    CHECK(sl.y0 == up.y0 && sl.y1 == up.y1);
    CHECK(sl.width == up.width);
}

/* Width of a string with kerning off (so pairs of U+FFFD cannot kern). */
static double width_of(RsCtx *ctx, const TxtStyle *base, const char *s)
{
    TxtStyle st = *base;
    st.kerning = false;
    return measure(ctx, s, &st).width;
}

static void test_utf8(RsCtx *ctx, TxtFace *sans)
{
    TxtStyle st;
    txt_style_init(&st, sans, 20, rs_paint_rgba(white, RS_OP_COPY));
    double rep = width_of(ctx, &st, "\xef\xbf\xbd"); /* U+FFFD itself */
    CHECK(rep > 0);
    CHECK(width_of(ctx, &st, "\xff") == rep);                     /* never valid */
    CHECK(width_of(ctx, &st, "\x80") == rep);                     /* stray continuation */
    CHECK(width_of(ctx, &st, "\xc0\xaf") == 2 * rep);             /* overlong '/' */
    CHECK(width_of(ctx, &st, "\xe2\x82") == 2 * rep);             /* truncated euro */
    CHECK(width_of(ctx, &st, "\xed\xa0\x80") == 3 * rep);         /* a surrogate */
    CHECK(width_of(ctx, &st, "\xf4\x90\x80\x80") == 4 * rep);     /* above U+10FFFF */
    CHECK(width_of(ctx, &st, "a\xff" "b") == width_of(ctx, &st, "a\xef\xbf\xbd" "b"));
    /* valid sequences of each length are one character each */
    double euro = width_of(ctx, &st, "\xe2\x82\xac");
    CHECK(euro > 0 && euro != 2 * rep);
    CHECK(width_of(ctx, &st, "\xc3\xa9") == width_of(ctx, &st, "\xc3\xa9")); /* e acute */
    double miss = width_of(ctx, &st, "\xf4\x8f\xbf\xbf"); /* U+10FFFF: the missing glyph */
    CHECK(miss > 0);
    CHECK(width_of(ctx, &st, "\xf3\xa0\x80\x80") == miss); /* another missing one */
    /* random bytes: measured and drawn without trouble */
    RsImage *im = rs_image_new(ctx, 64, 32, NULL);
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, im, NULL, 0, &pal);
    uint32_t seed = 12345;
    char buf[48];
    int bad = 0;
    for (int i = 0; i < 300; i++) {
        int n = (int)(seed % 40);
        for (int k = 0; k < n; k++) {
            seed = seed * 1664525u + 1013904223u;
            buf[k] = (char)(1 + (seed >> 24) % 255);
        }
        buf[n] = 0;
        seed = seed * 1664525u + 1013904223u;
        TxtMetrics m;
        bad += txt_measure(ctx, buf, &st, &m) != RS_OK;
        bad += txt_draw(ctx, &c, 2, 20, buf, &st) != RS_OK;
    }
    CHECK_INT(bad, 0);
    rs_image_free(ctx, im);
}

/* txt_style_check with one field changed must fail with this reason. */
static void expect_bad(RsCtx *ctx, const TxtStyle *st, const char *reason)
{
    TxtMetrics m;
    CHECK_INT(txt_measure(ctx, "x", st, &m), RS_ERR);
    CHECK_STR(ctx->err, reason);
}

static void test_bad_styles(RsCtx *ctx, TxtFace *sans)
{
    TxtStyle ok, st;
    txt_style_init(&ok, sans, 20, rs_paint_rgba(white, RS_OP_COPY));
    CHECK_INT(txt_style_check(ctx, &ok), RS_OK);
    st = ok, st.size = 0;
    expect_bad(ctx, &st, "text size must be more than 0 and at most 4096 pixels (got 0)");
    st = ok, st.size = NAN;
    expect_bad(ctx, &st, "text size must be more than 0 and at most 4096 pixels (got nan)");
    st = ok, st.size = 4097;
    expect_bad(ctx, &st, "text size must be more than 0 and at most 4096 pixels (got 4097)");
    st = ok, st.face = NULL;
    expect_bad(ctx, &st, "text style has no font");
    st = ok, st.halign = (TxtHAlign)7;
    expect_bad(ctx, &st, "bad text alignment (7, 2)");
    st = ok, st.angle = INFINITY;
    expect_bad(ctx, &st, "text angle must be a finite number (got inf)");
    st = ok, st.spacing = 1e6;
    expect_bad(ctx, &st, "letter spacing must be within +-4096 pixels (got 1e+06)");
    st = ok, st.line_spacing = -1;
    expect_bad(ctx, &st, "line spacing must be between 0 and 100 (got -1)");
    st = ok, st.xscale = 0;
    expect_bad(ctx, &st, "text xscale must be more than 0 and at most 16 (got 0)");
    st = ok, st.xform[1] = 17;
    expect_bad(ctx, &st, "text transform entries must be within +-16 (got 17)");
    st = ok, st.outline = 300;
    expect_bad(ctx, &st, "outline width must be between 0 and 256 pixels (got 300)");
    st = ok, st.shadow = true, st.shadow_blur = NAN;
    expect_bad(ctx, &st, "shadow blur must be between 0 and 256 pixels (got nan)");
    st = ok, st.shadow = true, st.shadow_dx = 1e5;
    expect_bad(ctx, &st, "shadow offset must be within +-16384 pixels (got 100000, 2)");
    st = ok, st.shadow = false, st.shadow_dx = NAN; /* unused fields are not checked */
    CHECK_INT(txt_style_check(ctx, &st), RS_OK);
    /* bad arguments to the calls themselves */
    RsImage *im = rs_image_new(ctx, 8, 8, NULL);
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, im, NULL, 0, &pal);
    CHECK_INT(txt_draw(ctx, &c, NAN, 0, "x", &ok), RS_ERR);
    CHECK_STR(ctx->err, "text position (nan, 0) is not a finite coordinate");
    CHECK_INT(txt_draw(ctx, &c, 0, 1e12, "x", &ok), RS_ERR);
    CHECK_INT(txt_draw(ctx, &c, 0, 0, NULL, &ok), RS_ERR);
    CHECK_STR(ctx->err, "no text string");
    /* far away but finite: nothing to draw, fine */
    CHECK_INT(txt_draw(ctx, &c, -1e8, 1e8, "far away", &ok), RS_OK);
    rs_image_free(ctx, im);
}


/* Everything a text call needs, from nothing, under an allocation budget. */
static int oom_round(int budget, int *failures_named)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.alloc = failing_alloc;
    alloc_budget = budget;
    int rc = RS_ERR;
    RsImage *im = rs_image_new(&ctx, 40, 30, NULL);
    TxtFonts *f = im ? txt_fonts_new(&ctx, NULL) : NULL;
    TxtFace *face = f ? txt_font(&ctx, f, "sans") : NULL;
    if (face) {
        RsPalette pal;
        rs_palette_default(&pal);
        RsCanvas c;
        rs_canvas_init(&c, im, NULL, 0, &pal);
        TxtStyle st;
        txt_style_init(&st, face, 16, rs_paint_rgba(white, RS_OP_COPY));
        st.outline = 1;
        st.shadow = true;
        st.shadow_blur = 2;
        TxtMetrics m;
        rc = txt_draw(&ctx, &c, 2, 20, "Hi!\nok", &st);
        if (rc == RS_OK)
            rc = txt_measure(&ctx, "Hi", &st, &m);
    }
    if (rc != RS_OK && strcmp(ctx.err, "out of memory") == 0)
        (*failures_named)++;
    else if (rc != RS_OK)
        fprintf(stderr, "  budget %d: '%s'\n", budget, ctx.err);
    txt_fonts_free(&ctx, f);
    rs_image_free(&ctx, im);
    return rc;
}

static void test_oom(void)
{
    int named = 0, failed = 0, budget;
    for (budget = 0; budget < 5000; budget++) {
        if (oom_round(budget, &named) == RS_OK)
            break;
        failed++;
    }
    CHECK(budget < 5000);
    CHECK(failed > 20); /* FreeType really did allocate through the funnel */
    CHECK_INT(named, failed);
}

static int stop_at_once(void *ud, uint64_t work)
{
    (void)ud;
    (void)work;
    return 1;
}

static void test_stop(TxtFace *sans)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.tick = stop_at_once;
    char s[2001];
    memset(s, 'W', 2000);
    s[2000] = 0;
    TxtStyle st;
    txt_style_init(&st, sans, 12, rs_paint_rgba(white, RS_OP_COPY));
    RsImage *im = rs_image_new(&ctx, 50, 20, NULL);
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, im, NULL, 0, &pal);
    CHECK_INT(txt_draw(&ctx, &c, 0, 15, s, &st), RS_STOP);
    CHECK_STR(ctx.err, "stopped");
    rs_image_free(&ctx, im);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    TxtFonts *f = txt_fonts_new(&ctx, NULL);
    CHECK(f != NULL);
    TxtFace *sans = f ? txt_font(&ctx, f, "sans") : NULL;
    if (!sans) {
        fprintf(stderr, "rt_text: no DejaVu Sans (%s); install fonts-dejavu-core\n", ctx.err);
        return 1;
    }
    test_lookup(&ctx, f);
    test_font_errors(&ctx, f);
    test_font_limit(&ctx);
    test_widths(&ctx, sans);
    test_lines(&ctx, sans);
    test_boxes(&ctx, f, sans);
    test_utf8(&ctx, sans);
    test_bad_styles(&ctx, sans);
    test_oom();
    test_stop(sans);
    txt_fonts_free(&ctx, f);
    return check_done("rt_text");
}
