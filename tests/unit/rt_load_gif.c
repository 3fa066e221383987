/* Unit tests of runtime/load for GIF: multi-frame compositing with every
 * disposal method, transparency, local colour tables, interlace, delays and
 * loop count (files written here with giflib); bad rectangles, bad indices,
 * empty frames, truncation and oversized screens (files crafted by hand). */
#include "check.h"
#include "codec/load.h"

#include <gif_lib.h>
#include <stdlib.h>

/* {====== Writing test GIFs with giflib ======} */

typedef struct Buf {
    uint8_t *p;
    size_t n, cap;
} Buf;

static void buf_put(Buf *b, const void *d, size_t n)
{
    if (b->n + n > b->cap) {
        b->cap = (b->n + n) * 2 + 64;
        b->p = realloc(b->p, b->cap);
    }
    memcpy(b->p + b->n, d, n);
    b->n += n;
}

static int gif_out(GifFileType *g, const GifByteType *d, int n)
{
    buf_put(g->UserData, d, (size_t)n);
    return n;
}

/* One frame to write: rectangle, pixels (w*h indices), GCB. */
typedef struct Fr {
    int x, y, w, h;
    const uint8_t *px;
    int disposal, transp, delay, interlace;
    const GifColorType *local; /* 4-entry local table or NULL */
} Fr;

/* Global palette: 0 black, 1 red, 2 green, 3 blue. */
static const GifColorType pal4[4] = {{0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}};

static void put_frame(GifFileType *g, const Fr *f)
{
    GraphicsControlBlock gcb = {f->disposal, false, f->delay, f->transp};
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, ext);
    ColorMapObject *lm = f->local ? GifMakeMapObject(4, f->local) : NULL;
    EGifPutImageDesc(g, f->x, f->y, f->w, f->h, f->interlace, lm);
    GifFreeMapObject(lm);
    static const int start[4] = {0, 4, 2, 1}, step[4] = {8, 8, 4, 2};
    if (!f->interlace) {
        for (int y = 0; y < f->h; y++)
            EGifPutLine(g, (GifPixelType *)f->px + y * f->w, f->w);
        return;
    }
    for (int p = 0; p < 4; p++)
        for (int y = start[p]; y < f->h; y += step[p])
            EGifPutLine(g, (GifPixelType *)f->px + y * f->w, f->w);
}

static Buf write_gif(int sw, int sh, const Fr *frames, int n, int loop)
{
    Buf b = {0};
    int err;
    GifFileType *g = EGifOpen(&b, gif_out, &err);
    EGifSetGifVersion(g, true);
    ColorMapObject *gm = GifMakeMapObject(4, pal4);
    EGifPutScreenDesc(g, sw, sh, 2, 0, gm);
    GifFreeMapObject(gm);
    if (loop >= 0) {
        GifByteType app[3] = {1, (GifByteType)(loop & 255), (GifByteType)(loop >> 8)};
        EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE);
        EGifPutExtensionBlock(g, 11, "NETSCAPE2.0");
        EGifPutExtensionBlock(g, 3, app);
        EGifPutExtensionTrailer(g);
    }
    for (int i = 0; i < n; i++)
        put_frame(g, &frames[i]);
    EGifCloseFile(g, &err);
    return b;
}

static int px_is(const RsImage *im, int x, int y, int r, int g, int b, int a)
{
    const uint8_t *p = rs_px(im, x, y);
    if (p[0] == r && p[1] == g && p[2] == b && p[3] == a)
        return 1;
    fprintf(stderr, "  pixel (%d,%d) is %d,%d,%d,%d, expected %d,%d,%d,%d\n", x, y, p[0], p[1],
            p[2], p[3], r, g, b, a);
    return 0;
}

/* {====== Compositing ======} */

/* A 4x4 screen.
 * f0: whole screen red, disposal 1 (keep).
 * f1: 2x2 green at (1,1), disposal 3 (restore previous), delay 7.
 * f2: 2x2 blue at (2,2) whose (0,0) is transparent, disposal 2 (clear).
 * f3: 1x1 local-table pixel at (0,0): local entry 1 = (10,20,30).
 * Expected screens (R red, G green, B blue, . transparent, L local):
 *   f0: RRRR/RRRR/RRRR/RRRR   f1: RRRR/RGGR/RGGR/RRRR
 *   f2: f1 restored, then blue with (2,2) showing red:
 *       RRRR/RRRR/RRRB/RRBB
 *   f3: f2's rect cleared to transparent, then L at (0,0):
 *       LRRR/RRRR/RR../RR.. */
static Buf four_frames(void)
{
    static uint8_t red[16], green[4], blue[4] = {0, 3, 3, 3}, one[1] = {1};
    static const GifColorType local[4] = {{0, 0, 0}, {10, 20, 30}, {0, 0, 0}, {0, 0, 0}};
    memset(red, 1, sizeof red);
    memset(green, 2, sizeof green);
    Fr f[4] = {{0, 0, 4, 4, red, 1, -1, 10, 0, NULL},
               {1, 1, 2, 2, green, 3, -1, 7, 0, NULL},
               {2, 2, 2, 2, blue, 2, 0, 0, 0, NULL},
               {0, 0, 1, 1, one, 0, -1, 5, 0, local}};
    return write_gif(4, 4, f, 4, 0);
}

static void check_rows(const RsImage *im, const char *rows)
{
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            char c = rows[y * (im->w + 1) + x];
            int r = 0, g = 0, b = 0, a = 255;
            if (c == 'R')
                r = 255;
            else if (c == 'G')
                g = 255;
            else if (c == 'B')
                b = 255;
            else if (c == 'L')
                r = 10, g = 20, b = 30;
            else
                a = 0;
            CHECK(px_is(im, x, y, r, g, b, a));
        }
}

static void test_disposal(RsCtx *ctx)
{
    Buf b = four_frames();
    ImgAnim *a = img_load_anim_mem(ctx, b.p, b.n, "a.gif", NULL);
    CHECK(a != NULL);
    if (a) {
        CHECK_INT(a->nframes, 4);
        CHECK_INT(a->w, 4);
        CHECK_INT(a->loop, 0);
        CHECK_INT(a->delays[0], 10);
        CHECK_INT(a->delays[1], 7);
        CHECK_INT(a->delays[2], 0);
        CHECK_INT(a->delays[3], 5);
        check_rows(a->frames[0], "RRRR/RRRR/RRRR/RRRR");
        check_rows(a->frames[1], "RRRR/RGGR/RGGR/RRRR");
        check_rows(a->frames[2], "RRRR/RRRR/RRRB/RRBB");
        check_rows(a->frames[3], "LRRR/RRRR/RR../RR..");
    }
    img_anim_free(ctx, a);
    /* frame k on its own gives the same screen */
    int delay = -1;
    RsImage *im = img_load_frame_mem(ctx, b.p, b.n, "a.gif", 2, &delay, NULL);
    CHECK(im != NULL);
    if (im)
        check_rows(im, "RRRR/RRRR/RRRB/RRBB");
    CHECK_INT(delay, 0);
    rs_image_free(ctx, im);
    im = img_load_mem(ctx, b.p, b.n, "a.gif", NULL);
    CHECK(im && px_is(im, 3, 3, 255, 0, 0, 255));
    rs_image_free(ctx, im);
    CHECK(img_load_frame_mem(ctx, b.p, b.n, "a.gif", 4, NULL, NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'a.gif': frame 4 requested but the GIF has only 4 frames");
    /* the streaming reader */
    ImgGifReader *r = img_gif_open(ctx, b.p, b.n, "a.gif", NULL);
    const RsImage *scr;
    int n = 0, w, h, loop;
    while (img_gif_next(ctx, r, &scr, NULL) == 1)
        n++;
    img_gif_info(r, &w, &h, &loop);
    CHECK(n == 4 && w == 4 && h == 4 && loop == 0);
    CHECK_INT(img_gif_next(ctx, r, &scr, NULL), 0);
    img_gif_close(ctx, r);
    /* frame limit */
    ImgLoadOpts o = {0};
    o.max_frames = 3;
    CHECK(img_load_anim_mem(ctx, b.p, b.n, "a.gif", &o) == NULL);
    CHECK_STR(ctx->err, "cannot load 'a.gif': GIF has more than 3 frames, the limit");
    o.max_frames = 0;
    o.max_total = 3 * 64;
    CHECK(img_load_anim_mem(ctx, b.p, b.n, "a.gif", &o) == NULL);
    CHECK_STR(ctx->err, "cannot load 'a.gif': the frames together are larger than the limit "
                        "of 192 bytes");
    free(b.p);
}

/* An interlaced 3x10 frame: rows come in 4 passes, each row y is colour y%4. */
static void test_interlace(RsCtx *ctx)
{
    uint8_t px[30];
    for (int y = 0; y < 10; y++)
        memset(px + 3 * y, y % 4, 3);
    Fr f = {0, 0, 3, 10, px, 0, -1, 0, 1, NULL};
    Buf b = write_gif(3, 10, &f, 1, -1);
    ImgAnim *a = img_load_anim_mem(ctx, b.p, b.n, "i.gif", NULL);
    CHECK(a && a->nframes == 1 && a->loop == -1);
    for (int y = 0; a && y < 10; y++) {
        const GifColorType *c = &pal4[y % 4];
        CHECK(px_is(a->frames[0], 1, y, c->Red, c->Green, c->Blue, 255));
    }
    img_anim_free(ctx, a);
    free(b.p);
}

/* {====== Hand-made bad GIFs ======} */

/* A GIF89a of screen sw x sh with a 2-entry global table (black, white) and
 * one frame (x, y, w, h) whose LZW data (min code size 3) holds `n` pixel
 * codes, each a literal; codes stay 4 bits wide because n <= 5. */
static Buf crafted(int sw, int sh, int x, int y, int w, int h, const uint8_t *pix, int n)
{
    Buf b = {0};
    uint8_t hd[13] = {'G', 'I', 'F', '8', '9', 'a', (uint8_t)sw, (uint8_t)(sw >> 8),
                      (uint8_t)sh, (uint8_t)(sh >> 8), 0x80, 0, 0};
    buf_put(&b, hd, 13);
    uint8_t gct[6] = {0, 0, 0, 255, 255, 255};
    buf_put(&b, gct, 6);
    uint8_t id[10] = {0x2C, (uint8_t)x, (uint8_t)(x >> 8), (uint8_t)y, (uint8_t)(y >> 8),
                      (uint8_t)w, (uint8_t)(w >> 8), (uint8_t)h, (uint8_t)(h >> 8), 0};
    buf_put(&b, id, 10);
    /* LZW: clear (8), the literals, end (9), 4 bits each, LSB first */
    uint8_t data[8] = {0};
    int codes[8], nc = 0, bit = 0;
    codes[nc++] = 8;
    for (int i = 0; i < n; i++)
        codes[nc++] = pix[i];
    codes[nc++] = 9;
    for (int i = 0; i < nc; i++, bit += 4)
        data[bit / 8] |= (uint8_t)(codes[i] << (bit % 8));
    uint8_t len = (uint8_t)((bit + 7) / 8);
    uint8_t mcs = 3;
    buf_put(&b, &mcs, 1);
    buf_put(&b, &len, 1);
    buf_put(&b, data, len);
    uint8_t end[2] = {0, 0x3B};
    buf_put(&b, end, 2);
    return b;
}

/* Counting allocator: the largest single request. */
static size_t biggest;
static void *counting_alloc(void *ud, void *p, size_t os, size_t ns)
{
    (void)ud;
    (void)os;
    if (ns == 0) {
        free(p);
        return NULL;
    }
    if (ns > biggest)
        biggest = ns;
    return realloc(p, ns);
}

static void test_crafted(RsCtx *ctx)
{
    uint8_t ok[4] = {0, 1, 1, 0};
    Buf b = crafted(2, 2, 0, 0, 2, 2, ok, 4);
    RsImage *im = img_load_mem(ctx, b.p, b.n, "c.gif", NULL);
    CHECK(im && px_is(im, 1, 0, 255, 255, 255, 255) && px_is(im, 1, 1, 0, 0, 0, 255));
    rs_image_free(ctx, im);
    free(b.p);
    /* index 5 with a 2-colour table */
    uint8_t bad[4] = {0, 1, 5, 0};
    b = crafted(2, 2, 0, 0, 2, 2, bad, 4);
    CHECK(img_load_mem(ctx, b.p, b.n, "c.gif", NULL) == NULL);
    CHECK_STR(ctx->err,
              "cannot load 'c.gif': frame 1: pixel index 5 is outside the 2-colour palette");
    free(b.p);
    /* frame rectangle sticking out of the screen */
    b = crafted(2, 2, 1, 0, 2, 2, ok, 4);
    CHECK(img_load_mem(ctx, b.p, b.n, "c.gif", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'c.gif': frame 1 (2x2 at 1,0) lies outside the 2x2 screen");
    free(b.p);
    /* zero-width frame */
    b = crafted(2, 2, 0, 0, 0, 2, ok, 0);
    CHECK(img_load_mem(ctx, b.p, b.n, "c.gif", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'c.gif': frame 1 is 0x2, which is empty");
    free(b.p);
    /* zero-size screen */
    b = crafted(0, 0, 0, 0, 1, 1, ok, 1);
    CHECK(img_load_mem(ctx, b.p, b.n, "c.gif", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'c.gif': image is 0x0, which is empty");
    free(b.p);
    /* 65535 x 65535 screen: refused from the header, before any screen buffer
     * (the largest request through the context stays tiny) */
    b = crafted(65535, 65535, 0, 0, 1, 1, ok, 1);
    RsCtx cc;
    rs_ctx_init(&cc);
    cc.alloc = counting_alloc;
    biggest = 0;
    CHECK(img_load_mem(&cc, b.p, b.n, "c.gif", NULL) == NULL);
    CHECK_STR(cc.err, "cannot load 'c.gif': image is 65535x65535, larger than the limit of "
                      "16384 pixels per side");
    CHECK(biggest < 4096);
    free(b.p);
    /* no frames at all: header, table, trailer */
    uint8_t none[20] = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0x80, 0, 0,
                        0, 0, 0, 255, 255, 255, 0x3B};
    CHECK(img_load_mem(ctx, none, 20, "n.gif", NULL) == NULL);
    CHECK_STR(ctx->err, "cannot load 'n.gif': GIF file has no frames");
}

/* Every truncation of a valid animation fails cleanly. */
static void test_truncated(RsCtx *ctx)
{
    Buf b = four_frames();
    int bad = 0, named = 0;
    for (size_t n = 0; n < b.n; n++) {
        ImgAnim *a = img_load_anim_mem(ctx, b.p, n, "cut.gif", NULL);
        if (a || strncmp(ctx->err, "cannot load 'cut.gif': ", 23) != 0)
            bad++;
        if (!a && strstr(ctx->err, "truncated GIF file"))
            named++;
        img_anim_free(ctx, a);
    }
    CHECK_INT(bad, 0);
    CHECK((size_t)named > b.n / 2);
    free(b.p);
}


static void test_oom(void)
{
    Buf b = four_frames();
    int ok = 0;
    for (int n = 0; n < 40 && !ok; n++) {
        RsCtx c;
        rs_ctx_init(&c);
        c.alloc = failing_alloc;
        alloc_budget = n;
        ImgAnim *a = img_load_anim_mem(&c, b.p, b.n, "m.gif", NULL);
        if (a)
            ok = 1;
        else
            CHECK_STR(c.err, "cannot load 'm.gif': out of memory");
        img_anim_free(&c, a);
    }
    CHECK(ok);
    free(b.p);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_disposal(&ctx);
    test_interlace(&ctx);
    test_crafted(&ctx);
    test_truncated(&ctx);
    test_oom();
    return check_done("rt_load_gif");
}
