/*
 * fuzz_font: libFuzzer target for font loading and use through runtime/text
 * (FreeType): the input is written to a file that txt_font opens as a font
 * path, as font("x.ttf") does; if it loads, a string with ASCII, accents,
 * a character most fonts lack and a newline is measured and drawn into a
 * small canvas (plain, then outlined, shadowed and rotated), which makes
 * FreeType read the cmap, metrics, kerning and glyph outlines.
 *
 * Each input gets a fresh TxtFonts (faces are cached by path).
 */
#include "fuzz_rs.h"
#include "text/text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { WORK_BUDGET = 20000000 };
#define MEM_CAP ((size_t)128 << 20)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char font_file[64];

static void remove_path(void)
{
    unlink(font_file);
}

/* The file the inputs go to: one per process (fuzzing jobs run side by
 * side), removed when libFuzzer exits. */
static const char *font_path(void)
{
    if (!font_file[0]) {
        snprintf(font_file, sizeof font_file, "/tmp/gfx-fuzz-font-%ld.ttf", (long)getpid());
        atexit(remove_path);
    }
    return font_file;
}

static int write_input(const char *path, const uint8_t *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    int ok = fwrite(data, 1, size, f) == size;
    return fclose(f) == 0 && ok;
}

static void draw(FuzzRs *f, TxtFace *face, size_t size)
{
    static const uint8_t ink[4] = {255, 255, 255, 255};
    static const char s[] = "Hg AV\xc3\xa9\xe2\x86\x92\xf0\x9f\x98\x80\nfi \t!";
    RsImage *im = rs_image_new(&f->ctx, 48, 32, NULL);
    if (!im)
        return;
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, im, NULL, 0, &pal);
    TxtStyle st;
    txt_style_init(&st, face, 6 + (double)(size % 20), rs_paint_rgba(ink, RS_OP_OVER));
    TxtMetrics m;
    if (txt_measure(&f->ctx, s, &st, &m) == RS_OK && txt_draw(&f->ctx, &c, 2, 20, s, &st) == RS_OK) {
        st.outline = 1.5;
        st.shadow = true;
        st.shadow_blur = 1;
        st.angle = 30;
        st.antialias = size & 1;
        txt_draw(&f->ctx, &c, 10, 20, s, &st);
    }
    rs_image_free(&f->ctx, im);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = font_path();
    if (!write_input(path, data, size))
        return 0;
    FuzzRs f;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    TxtFonts *fonts = txt_fonts_new(&f.ctx, NULL);
    if (fonts) {
        TxtFace *face = txt_font(&f.ctx, fonts, path);
        if (face)
            draw(&f, face, size);
        else
            fuzz_rs_reason(&f);
        txt_fonts_free(&f.ctx, fonts);
    }
    fuzz_rs_done(&f);
    return 0;
}
