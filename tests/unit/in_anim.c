/* Unit tests of the animation builtins (interp/builtins/anim/bi_anim*.c) for what scripts
 * cannot check themselves: the GIFs they write, decoded with giflib (frame
 * count, delays, loop count, composed pixels); --frame N with onion skin
 * (through the entry points the CLI calls); the progress hook; the
 * implicit NAME.gif; state put back after an error inside a timeline (the
 * REPL goes on); memory that does not grow with the frame count; and a
 * golden hash of an animated text frame that was looked at as a PNG. */
#include "builtins/anim/bi_anim.h"
#include "check.h"
#include "testpng.h"
#include "interp.h"

#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

/* {====== Helpers ======} */

static Interp *new_interp(size_t max_memory)
{
    Limits lim = {0};
    lim.max_memory = max_memory;
    Interp *I = interp_new(&lim);
    CHECK(I != NULL);
    return I;
}

static int run(Interp *I, const char *src)
{
    int rc = interp_run(I, "<test>", src, strlen(src), false);
    if (rc)
        fprintf(stderr, "script failed: %s\n", I->err.msg);
    return rc;
}

static Value global(Interp *I, const char *name)
{
    for (int i = 0; i < I->nglobals; i++)
        if (strcmp(I->globals[i].name, name) == 0)
            return I->globals[i].value;
    return val_undef();
}

/* A decoded GIF: every frame composed onto the screen as a decoder shows
 * it (disposal methods honoured), RGBA. */
typedef struct Gif {
    int w, h, n;
    int loop;           /* NETSCAPE2.0 count, -1 if there is none */
    int delay[64];
    uint8_t *frame[64]; /* w*h*4 each */
} Gif;

static void gif_free(Gif *g)
{
    for (int i = 0; i < g->n; i++)
        free(g->frame[i]);
}

static void gif_loop(const SavedImage *s, int *loop)
{
    for (int e = 0; e + 1 < s->ExtensionBlockCount; e++) {
        const ExtensionBlock *b = &s->ExtensionBlocks[e];
        if (b->Function == APPLICATION_EXT_FUNC_CODE && b->ByteCount == 11 &&
            memcmp(b->Bytes, "NETSCAPE2.0", 11) == 0 && s->ExtensionBlocks[e + 1].ByteCount >= 3)
            *loop = s->ExtensionBlocks[e + 1].Bytes[1] | s->ExtensionBlocks[e + 1].Bytes[2] << 8;
    }
}

/* Draw image k of f onto screen (transparent index skipped). */
static void gif_paint(const GifFileType *f, int k, const GraphicsControlBlock *gcb,
                      uint8_t *screen)
{
    const SavedImage *s = &f->SavedImages[k];
    const ColorMapObject *map = s->ImageDesc.ColorMap ? s->ImageDesc.ColorMap : f->SColorMap;
    const GifImageDesc *d = &s->ImageDesc;
    for (int y = 0; y < d->Height; y++)
        for (int x = 0; x < d->Width; x++) {
            int idx = s->RasterBits[y * d->Width + x];
            if (idx == gcb->TransparentColor)
                continue;
            uint8_t *p = screen + 4 * ((size_t)(d->Top + y) * f->SWidth + d->Left + x);
            p[0] = map->Colors[idx].Red, p[1] = map->Colors[idx].Green;
            p[2] = map->Colors[idx].Blue, p[3] = 255;
        }
}

static bool gif_read(const char *path, Gif *g)
{
    memset(g, 0, sizeof *g);
    int err;
    GifFileType *f = DGifOpenFileName(path, &err);
    if (!f || DGifSlurp(f) != GIF_OK || f->ImageCount > 64) {
        if (f)
            DGifCloseFile(f, &err);
        return false;
    }
    g->w = f->SWidth, g->h = f->SHeight, g->n = f->ImageCount, g->loop = -1;
    size_t bytes = (size_t)g->w * g->h * 4;
    uint8_t *screen = calloc(1, bytes), *saved = calloc(1, bytes);
    for (int k = 0; k < f->ImageCount; k++) {
        GraphicsControlBlock gcb = {0, false, 0, NO_TRANSPARENT_COLOR};
        DGifSavedExtensionToGCB(f, k, &gcb);
        gif_loop(&f->SavedImages[k], &g->loop);
        g->delay[k] = gcb.DelayTime;
        memcpy(saved, screen, bytes);
        gif_paint(f, k, &gcb, screen);
        g->frame[k] = malloc(bytes);
        memcpy(g->frame[k], screen, bytes);
        const GifImageDesc *d = &f->SavedImages[k].ImageDesc;
        if (gcb.DisposalMode == DISPOSE_BACKGROUND)
            for (int y = d->Top; y < d->Top + d->Height; y++)
                memset(screen + 4 * ((size_t)y * g->w + d->Left), 0, (size_t)d->Width * 4);
        else if (gcb.DisposalMode == DISPOSE_PREVIOUS)
            memcpy(screen, saved, bytes);
    }
    free(screen);
    free(saved);
    DGifCloseFile(f, &err);
    return true;
}

static const uint8_t *gpx(const Gif *g, int k, int x, int y)
{
    return g->frame[k] + 4 * ((size_t)y * g->w + x);
}

static bool rgb_is(const uint8_t *p, int r, int gr, int b)
{
    return p[0] == r && p[1] == gr && p[2] == b;
}

/* {====== GIF output ======} */

/* A red 5x5 square moving right on black; frame 3 held for half a second. */
static const char *moving_square =
    "canvas(40, 30)\n"
    "frames(6, delay: 7) {\n"
    "  background(BLACK)\n"
    "  setfillstyle(SOLID_FILL, RED)\n"
    "  bar(frame * 5, 10, frame * 5 + 4, 14)\n"
    "  if frame == 3 { frame_delay(50) }\n"
    "}\n";

static void test_gif_roundtrip(void)
{
    Interp *I = new_interp(0);
    char src[1024];
    snprintf(src, sizeof src, "%ssave(\"square.gif\", loop: 2)\nsave(\"once.gif\", loop: false, "
             "delay: 3)\nsave(\"forever.gif\")\n", moving_square);
    CHECK_INT(run(I, src), 0);
    Gif g;
    CHECK(gif_read("square.gif", &g));
    CHECK_INT(g.w, 40);
    CHECK_INT(g.h, 30);
    CHECK_INT(g.n, 6);
    CHECK_INT(g.loop, 1); /* two plays: one repeat */
    int want_delay[6] = {7, 7, 7, 50, 7, 7};
    for (int k = 0; k < g.n && k < 6; k++) {
        CHECK_INT(g.delay[k], want_delay[k]);
        CHECK(rgb_is(gpx(&g, k, k * 5 + 2, 12), 0xAA, 0, 0));  /* the square */
        CHECK(rgb_is(gpx(&g, k, k * 5 + 4, 14), 0xAA, 0, 0));
        CHECK(rgb_is(gpx(&g, k, k * 5 + 5, 12), 0, 0, 0));     /* right of it */
        CHECK(rgb_is(gpx(&g, k, 2, 20), 0, 0, 0));
        if (k > 0)
            CHECK(rgb_is(gpx(&g, k, k * 5 - 1, 12), 0, 0, 0)); /* where it was */
    }
    gif_free(&g);
    CHECK(gif_read("once.gif", &g));
    CHECK_INT(g.n, 6);
    CHECK_INT(g.loop, -1); /* no loop extension: one play */
    for (int k = 0; k < g.n; k++)
        CHECK_INT(g.delay[k], 3);
    gif_free(&g);
    CHECK(gif_read("forever.gif", &g));
    CHECK_INT(g.loop, 0);
    gif_free(&g);
    interp_free(I);
}

/* Two scenes make one animation; a timeline after the save starts anew. */
static void test_scenes(void)
{
    Interp *I = new_interp(0);
    CHECK_INT(run(I, "canvas(8, 8)\n"
                     "frames(3) { background(RED) }\n"
                     "frames(2, delay: 9) { background(BLUE) }\n"
                     "save(\"scenes.gif\")\n"
                     "save(\"scenes2.gif\", colors: 4)\n"
                     "frames(4) { background(GREEN) }\n"
                     "save(\"next.gif\")\n"),
              0);
    Gif g;
    CHECK(gif_read("scenes.gif", &g));
    CHECK_INT(g.n, 5);
    CHECK_INT(g.delay[2], 4);
    CHECK_INT(g.delay[3], 9);
    CHECK(rgb_is(gpx(&g, 2, 4, 4), 0xAA, 0, 0));
    CHECK(rgb_is(gpx(&g, 3, 4, 4), 0, 0, 0xAA));
    gif_free(&g);
    CHECK(gif_read("scenes2.gif", &g)); /* the same animation saved again */
    CHECK_INT(g.n, 5);
    gif_free(&g);
    CHECK(gif_read("next.gif", &g));
    CHECK_INT(g.n, 4);
    CHECK(rgb_is(gpx(&g, 0, 4, 4), 0, 0xAA, 0));
    gif_free(&g);
    interp_free(I);
}

/* {====== --frame N and onion skin ======} */

static void test_frame_mode(void)
{
    Interp *I = new_interp(0);
    bi_anim_set_frame(I, 4);
    /* pixels carry over: frame 4 shows the dots of frames 0..4 */
    CHECK_INT(run(I, "canvas(12, 2)\nlet ran = 0\n"
                     "frames(10) { putpixel(frame, 0, WHITE); ran += 1 }\n"
                     "save(\"never.gif\", loop: 2)\n"),
              0);
    CHECK_INT((int)global(I, "ran").as.num, 5); /* frames after N did not run */
    BiAnim *A = bi_anim(I);
    CHECK(A->target != NULL);
    for (int x = 0; A->target && x < 12; x++)
        CHECK_INT(rs_px(A->target, x, 0)[0], x <= 4 ? 255 : 0);
    CHECK(fopen("never.gif", "rb") == NULL); /* GIF saves write nothing */
    CHECK_INT(bi_anim_unsaved_frames(I), 0);
    CHECK_INT(bi_anim_save_frame(I, "frame4.png"), RS_OK);
    FILE *f = fopen("frame4.png", "rb");
    CHECK(f != NULL);
    if (f)
        fclose(f);
    interp_free(I);

    I = new_interp(0);
    bi_anim_set_frame(I, 12);
    CHECK_INT(run(I, "canvas(4, 4)\nframes(5) { }\nframes(3) { }\n"), 0);
    CHECK_INT(bi_anim_save_frame(I, "none.png"), RS_ERR);
    CHECK_STR(I->rs.err, "--frame 12: the animation has 8 frames (0 to 7)");
    interp_free(I);

    I = new_interp(0);
    bi_anim_set_frame(I, 0);
    CHECK_INT(run(I, "canvas(4, 4)\n"), 0);
    CHECK_INT(bi_anim_save_frame(I, "none.png"), RS_ERR);
    CHECK_STR(I->rs.err, "--frame 0: the script has no frames() timeline");
    interp_free(I);
}

/* A white dot moving 4 pixels a frame on black, frame 3 with onion skin. */
static RsImage *onion_view(Interp *I, const char *onion)
{
    char src[512];
    snprintf(src, sizeof src, "canvas(40, 2)\n%s\n"
             "frames(8) { background(BLACK); putpixel(frame * 4, 0, WHITE) }\n", onion);
    bi_anim_set_frame(I, 3);
    CHECK_INT(run(I, src), 0);
    BiAnim *A = bi_anim(I);
    int nall = 0;
    while (nall < ANIM_MAX_ONION && A->ghost_before[nall])
        nall++;
    return anim_onion_compose(&I->rs, A->target, A->ghost_before, A->target_onion.before, nall,
                              A->ghost_after, A->target_onion.after, A->target_onion.tint);
}

static void test_onion(void)
{
    Interp *I = new_interp(0);
    RsImage *v = onion_view(I, "onion(2, 1, tint: false)");
    CHECK(v != NULL);
    if (v) {
        CHECK_INT(rs_px(v, 12, 0)[0], 255); /* frame 3 itself */
        CHECK_INT(rs_px(v, 8, 0)[0], 128);  /* frame 2: weight 1/2 */
        CHECK_INT(rs_px(v, 4, 0)[0], 64);   /* frame 1: weight 1/4 */
        CHECK_INT(rs_px(v, 0, 0)[0], 0);    /* frame 0: out of range */
        CHECK_INT(rs_px(v, 16, 0)[0], 128); /* frame 4 */
        CHECK_INT(rs_px(v, 20, 0)[0], 0);   /* frame 5: out of range */
        CHECK_INT(rs_px(v, 12, 1)[0], 0);
    }
    rs_image_free(&I->rs, v);
    CHECK_INT(bi_anim_save_frame(I, "onion.png"), RS_OK);
    interp_free(I);

    I = new_interp(0);
    v = onion_view(I, "onion(1, 1)"); /* tinted: earlier red, later blue */
    if (v) {
        const uint8_t *b = rs_px(v, 8, 0), *a = rs_px(v, 16, 0);
        CHECK(b[0] > b[2] && b[0] == 128);
        CHECK(a[2] > a[0] && a[2] == 128);
    }
    rs_image_free(&I->rs, v);
    interp_free(I);

    /* over a gradient (no single background colour) the background of each
     * pixel is what most frames show there */
    I = new_interp(0);
    v = onion_view(I, "onion(1, 0, tint: false)\n"
                      "fn background(c) { for x in 0..40 { setcolor(rgb(x * 5, 0, 100)); "
                      "line(x, 0, x, 1) } }");
    if (v) {
        CHECK_INT(rs_px(v, 8, 0)[0], (40 + 255 + 1) / 2); /* frame 2's dot, half strength */
        CHECK_INT(rs_px(v, 8, 0)[2], (100 + 255 + 1) / 2);
        CHECK_INT(rs_px(v, 12, 0)[0], 255);                /* frame 3's own dot */
        CHECK_INT(rs_px(v, 4, 0)[0], 20);                  /* frame 1: not shown */
        CHECK_INT(rs_px(v, 20, 1)[0], 100);
    }
    rs_image_free(&I->rs, v);
    interp_free(I);

    I = new_interp(0);
    v = onion_view(I, "onion(0, 0)"); /* off: the frame as it is */
    if (v) {
        CHECK_INT(rs_px(v, 8, 0)[0], 0);
        CHECK_INT(rs_px(v, 12, 0)[0], 255);
    }
    rs_image_free(&I->rs, v);
    interp_free(I);
}

/* {====== Progress, implicit output, errors ======} */

typedef struct Progress {
    int calls, last, ended, total;
} Progress;

static void on_progress(void *ud, int done, int total)
{
    Progress *p = ud;
    if (done < 0) {
        p->ended++;
        return;
    }
    p->calls++;
    CHECK_INT(done, p->last + 1);
    p->last = done;
    p->total = total;
}

static void test_progress(void)
{
    Interp *I = new_interp(0);
    Progress p = {0};
    bi_anim_set_progress(I, on_progress, &p);
    CHECK_INT(run(I, "canvas(4, 4)\nframes(99) { }\n"), 0);
    CHECK_INT(p.calls, 0); /* under 100 frames: quiet */
    CHECK_INT(run(I, "frames(120) { }\n"), 0);
    CHECK_INT(p.calls, 120);
    CHECK_INT(p.total, 120);
    CHECK_INT(p.ended, 1);
    p = (Progress){0};
    CHECK(run(I, "frames(150) { if frame == 10 { error(\"stop\") } }\n") != 0);
    CHECK_INT(p.calls, 10);
    CHECK_INT(p.ended, 1); /* the line is ended also when the timeline fails */
    interp_free(I);
}

static void test_implicit(void)
{
    Interp *I = new_interp(0);
    CHECK_INT(run(I, moving_square), 0);
    CHECK_INT(bi_anim_unsaved_frames(I), 6);
    CHECK_INT(bi_anim_save_implicit(I, "implicit.gif"), RS_OK);
    CHECK_INT(bi_anim_unsaved_frames(I), 0);
    Gif g;
    CHECK(gif_read("implicit.gif", &g));
    CHECK_INT(g.n, 6);
    CHECK_INT(g.loop, 0);
    CHECK_INT(g.delay[3], 50);
    gif_free(&g);
    interp_free(I);
}

/* After an error inside a timeline or a clip, t, frame and frames are back
 * (frames is the builtin again), so the next line at the REPL works. */
static void test_error_restores(void)
{
    Interp *I = new_interp(0);
    CHECK(run(I, "let kept = 1\nframes(5) { if frame == 2 { error(\"boom\") } }\n") == 70);
    CHECK(strstr(I->err.msg, "boom") != NULL);
    CHECK(val_is(global(I, "frames"), OBJ_BUILTIN));
    CHECK(global(I, "t").type == VAL_NUM && global(I, "t").as.num == 0);
    CHECK_INT(run(I, "frames(2) { }\nprint(frames == nil)\n"), 0);
    /* also when recording the frame fails (regression: the size check ran
     * outside the protected part and left the timeline "running") */
    CHECK(run(I, "frames(3) { canvas(10 + frame, 10) }\n") == 70);
    CHECK(strstr(I->err.msg, "changed size") != NULL);
    CHECK(val_is(global(I, "frames"), OBJ_BUILTIN) && !bi_anim(I)->running);
    CHECK_INT(run(I, "save(\"recovered.gif\")\ncanvas(20, 20)\nframes(2) { }\n"), 0);
    CHECK(run(I, "fn bad() { error(\"in clip\") }\nframes(3) { place(clip(bad, duration: 2)) }\n")
          == 70);
    CHECK(val_is(global(I, "frames"), OBJ_BUILTIN));
    CHECK(!bi_anim(I)->running && !bi_anim(I)->has_now);
    CHECK(run(I, "place(clip(bad, duration: 2), time: 0.5)\n") == 70);
    CHECK(global(I, "t").as.num == 0 && val_is(global(I, "frames"), OBJ_BUILTIN));
    CHECK_INT(I->ngstack, 0);
    interp_free(I);
}

/* {====== Memory and a golden frame ======} */

/* Peak memory of an n-frame 320x240 animation encoded to a GIF. */
static size_t peak_for(int n, size_t limit)
{
    Interp *I = new_interp(limit);
    char src[512];
    snprintf(src, sizeof src, "canvas(320, 240)\nframes(%d, delay: 2) {\n"
             "  background(BLACK)\n  setfillstyle(SOLID_FILL, YELLOW)\n"
             "  bar(frame %% 300, 100, frame %% 300 + 19, 139)\n}\n"
             "save(\"long.gif\")\n", n);
    CHECK_INT(run(I, src), 0);
    size_t peak = I->mem_peak;
    interp_free(I);
    return peak;
}

static void test_memory(void)
{
    /* 1000 frames of 320x240 would be 307 MB kept; 24 MiB is enough */
    size_t p100 = peak_for(100, (size_t)24 << 20);
    size_t p1000 = peak_for(1000, (size_t)24 << 20);
    CHECK(p1000 < ((size_t)24 << 20));
    CHECK(p1000 <= p100 + ((size_t)64 << 10)); /* does not grow with the frame count */
    Gif g;
    CHECK(!gif_read("long.gif", &g)); /* more frames than the reader here takes */
    int err;
    GifFileType *f = DGifOpenFileName("long.gif", &err);
    CHECK(f && DGifSlurp(f) == GIF_OK && f->ImageCount == 1000);
    if (f)
        DGifCloseFile(f, &err);
}

/* Frame 9 of a lab-15 style timeline: a turning star and its caption in
 * DejaVu Sans, looked at as a PNG (written as golden_frame9.png). */
static void test_golden_text(void)
{
    Interp *I = new_interp(0);
    bi_anim_set_frame(I, 9);
    CHECK_INT(run(I, "canvas(160, 120)\n"
                     "frames(36, delay: 4) {\n"
                     "  background(BLACK)\n"
                     "  with rotate(360 * t, around: (80, 55)), color(YELLOW), fill(YELLOW) {\n"
                     "    star(80, 55, 40, points: 5)\n"
                     "  }\n"
                     "  text(80, 112, \"frame \" + frame, size: 14, align: \"center\")\n"
                     "  outtextxy(2, 2, \"t=\" + t)\n"
                     "}\n"),
              0);
    BiAnim *A = bi_anim(I);
    CHECK(A->target != NULL);
    if (A->target) {
        uint64_t h = test_image_hash(A->target);
        if (h != 0x51115d9a2b3badcdULL)
            fprintf(stderr, "golden frame 9: hash 0x%016llxULL\n", (unsigned long long)h);
        CHECK(h == 0x51115d9a2b3badcdULL);
        CHECK_INT(bi_anim_save_frame(I, "golden_frame9.png"), RS_OK);
    }
    interp_free(I);
}

int main(void)
{
    test_gif_roundtrip();
    test_scenes();
    test_frame_mode();
    test_onion();
    test_progress();
    test_implicit();
    test_error_restores();
    test_memory();
    test_golden_text();
    return check_done("in_anim");
}
