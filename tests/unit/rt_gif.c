/* Unit tests of runtime/gif_enc: round trips decoded with giflib's DGif API
 * and composed here following each frame's disposal, loop counts, palette
 * strategies, cropping, transparency, disposal choices, failure paths. */
#include "check.h"
#include "codec/gif_enc.h"

#include <dirent.h>
#include <gif_lib.h>
#include <stdlib.h>
#include <unistd.h>

/* {====== A reference decoder (test-side oracle) ======} */

#define MAXF 64

typedef struct Dec {
    int w, h, n;           /* screen size, frames */
    int loop;              /* NETSCAPE2.0 count, -1 if absent */
    bool global;           /* a global colour table */
    int bg;                /* background index */
    char version[7];       /* "GIF89a" */
    int delay[MAXF], disposal[MAXF], trans[MAXF], local[MAXF];
    int rx[MAXF], ry[MAXF], rw[MAXF], rh[MAXF]; /* frame rectangles */
    uint8_t *frame[MAXF];  /* composed RGBA after each frame */
} Dec;

static void dec_free(Dec *d)
{
    for (int i = 0; i < d->n && i < MAXF; i++)
        free(d->frame[i]);
    d->n = 0;
}

static void dec_ext(GifFileType *g, Dec *d, GraphicsControlBlock *gcb)
{
    int code;
    GifByteType *ext;
    if (DGifGetExtension(g, &code, &ext) == GIF_ERROR)
        return;
    bool netscape = code == APPLICATION_EXT_FUNC_CODE && ext && ext[0] == 11 &&
                    memcmp(ext + 1, "NETSCAPE2.0", 11) == 0;
    if (code == GRAPHICS_EXT_FUNC_CODE && ext)
        DGifExtensionToGCB(ext[0], ext + 1, gcb);
    while (ext) {
        if (DGifGetExtensionNext(g, &ext) == GIF_ERROR)
            return;
        if (netscape && ext && ext[0] == 3 && ext[1] == 1)
            d->loop = ext[2] | ext[3] << 8;
    }
}

/* Draw one image onto screen (RGBA), following the GIF89a rules; then
 * record the composed frame and apply the disposal. */
static int dec_image(GifFileType *g, Dec *d, uint8_t *screen, const GraphicsControlBlock *gcb)
{
    if (DGifGetImageDesc(g) == GIF_ERROR)
        return -1;
    GifImageDesc *im = &g->Image;
    ColorMapObject *map = im->ColorMap ? im->ColorMap : g->SColorMap;
    size_t sz = (size_t)d->w * d->h * 4;
    uint8_t *saved = malloc(sz), *row = malloc((size_t)im->Width);
    memcpy(saved, screen, sz);
    for (int y = 0; y < im->Height; y++) {
        if (DGifGetLine(g, row, im->Width) == GIF_ERROR)
            return free(saved), free(row), -1;
        for (int x = 0; x < im->Width; x++) {
            if (row[x] == gcb->TransparentColor)
                continue;
            uint8_t *p = screen + ((size_t)(im->Top + y) * d->w + im->Left + x) * 4;
            GifColorType c = map->Colors[row[x]];
            p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue, p[3] = 255;
        }
    }
    int k = d->n++;
    if (k >= MAXF) { /* counted, not kept */
        free(saved);
        free(row);
        return 0;
    }
    d->frame[k] = malloc(sz);
    memcpy(d->frame[k], screen, sz);
    d->delay[k] = gcb->DelayTime;
    d->disposal[k] = gcb->DisposalMode;
    d->trans[k] = gcb->TransparentColor;
    d->local[k] = im->ColorMap != NULL;
    d->rx[k] = im->Left, d->ry[k] = im->Top, d->rw[k] = im->Width, d->rh[k] = im->Height;
    if (gcb->DisposalMode == DISPOSE_BACKGROUND)
        for (int y = 0; y < im->Height; y++)
            memset(screen + ((size_t)(im->Top + y) * d->w + im->Left) * 4, 0,
                   (size_t)im->Width * 4);
    else if (gcb->DisposalMode == DISPOSE_PREVIOUS)
        memcpy(screen, saved, sz);
    free(saved);
    free(row);
    return 0;
}

static int decode(const char *path, Dec *d)
{
    memset(d, 0, sizeof *d);
    d->loop = -1;
    FILE *f = fopen(path, "rb");
    if (!f || fread(d->version, 1, 6, f) != 6)
        return f ? fclose(f), -1 : -1;
    fclose(f);
    int err;
    GifFileType *g = DGifOpenFileName(path, &err);
    if (!g)
        return -1;
    d->w = g->SWidth, d->h = g->SHeight, d->global = g->SColorMap != NULL;
    d->bg = g->SBackGroundColor;
    uint8_t *screen = calloc((size_t)d->w * d->h, 4);
    GraphicsControlBlock gcb = {0, false, 0, NO_TRANSPARENT_COLOR};
    GifRecordType t;
    int rc = 0;
    do {
        if (DGifGetRecordType(g, &t) == GIF_ERROR) {
            rc = -1;
            break;
        }
        if (t == EXTENSION_RECORD_TYPE)
            dec_ext(g, d, &gcb);
        else if (t == IMAGE_DESC_RECORD_TYPE) {
            if (dec_image(g, d, screen, &gcb) != 0) {
                rc = -1;
                break;
            }
            gcb = (GraphicsControlBlock){0, false, 0, NO_TRANSPARENT_COLOR};
        }
    } while (t != TERMINATE_RECORD_TYPE);
    free(screen);
    DGifCloseFile(g, &err);
    return rc;
}

/* {====== Helpers ======} */

static void put(RsImage *im, int x, int y, uint32_t rgb, int a)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = (uint8_t)(rgb >> 16), p[1] = (uint8_t)(rgb >> 8), p[2] = (uint8_t)rgb;
    p[3] = (uint8_t)a;
}

static void fill_rect(RsImage *im, int x0, int y0, int w, int h, uint32_t rgb, int a)
{
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++)
            if (x >= 0 && y >= 0 && x < im->w && y < im->h)
                put(im, x, y, rgb, a);
}

/* A frame as the GIF must show it: alpha < 128 -> transparent (0,0,0,0). */
static bool same_as_decoded(const RsImage *im, const uint8_t *dec)
{
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            const uint8_t *p = rs_px(im, x, y), *q = dec + ((size_t)y * im->w + x) * 4;
            if (p[3] < 128 ? q[3] != 0 : (q[3] != 255 || memcmp(p, q, 3) != 0))
                return false;
        }
    return true;
}

/* A deterministic "busy" background: many colours, no runs. */
static void busy(RsImage *im, int ncol, uint32_t seed)
{
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            seed = seed * 1103515245u + 12345u;
            uint32_t k = (seed >> 16) % (uint32_t)ncol;
            put(im, x, y, (k * 37u) << 16 | (k * 91u & 255u) << 8 | (k * 53u & 255u), 255);
        }
}

static long fsize(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

/* No file named prefix* is left in the current directory. */
static bool no_leftovers(const char *prefix)
{
    DIR *d = opendir(".");
    struct dirent *de;
    bool ok = true;
    while (d && (de = readdir(d)))
        if (strncmp(de->d_name, prefix, strlen(prefix)) == 0)
            ok = false;
    if (d)
        closedir(d);
    return ok;
}

/* Encode frames[0..n) with opts and decode the result into d. */
static int roundtrip(RsCtx *ctx, const char *path, RsImage **frames, int n, const int *delays,
                     GifEncOpts *o, Dec *d)
{
    GifEnc *e = gif_enc_open(ctx, path, frames[0]->w, frames[0]->h, o);
    if (!e)
        return -1;
    for (int i = 0; i < n; i++)
        if (gif_enc_add_frame(e, frames[i], delays ? delays[i] : 5) != RS_OK) {
            gif_enc_abort(e);
            return -1;
        }
    if (gif_enc_close(e) != RS_OK)
        return -1;
    return decode(path, d);
}

/* {====== Tests ======} */

/* A few flat colours, a moving box: global exact palette, every frame
 * pixel-exact, the changed rectangle exactly the union of old and new box. */
static void test_exact_global(RsCtx *ctx)
{
    RsImage *f[4];
    int delays[4] = {10, 20, 0, 65535};
    for (int i = 0; i < 4; i++) {
        f[i] = rs_image_new(ctx, 24, 16, NULL);
        fill_rect(f[i], 0, 0, 24, 16, 0x204080, 255);
        fill_rect(f[i], 0, 12, 24, 4, 0x30C030, 255);
        fill_rect(f[i], 2 + 3 * i, 3, 4, 4, 0xFF0000, 255);
    }
    GifEncStats st;
    GifEncOpts o = {.loop = 0, .stats = &st};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_a.gif", f, 4, delays, &o, &d), 0);
    CHECK_STR(d.version, "GIF89a");
    CHECK_INT(d.n, 4);
    CHECK_INT(d.loop, 0);
    CHECK(d.global);
    for (int i = 0; i < d.n && i < 4; i++) {
        CHECK(same_as_decoded(f[i], d.frame[i]));
        CHECK_INT(d.delay[i], delays[i]);
        CHECK_INT(d.local[i], 0);
        CHECK_INT(d.disposal[i], DISPOSE_DO_NOT);
    }
    /* frame 0 is the whole screen; frame i covers the old and new box:
     * x from 2+3(i-1) to 2+3i+3, y 3..6 */
    CHECK(d.rx[0] == 0 && d.ry[0] == 0 && d.rw[0] == 24 && d.rh[0] == 16);
    for (int i = 1; i < d.n && i < 4; i++) {
        CHECK_INT(d.rx[i], 2 + 3 * (i - 1));
        CHECK_INT(d.ry[i], 3);
        CHECK_INT(d.rw[i], 7);
        CHECK_INT(d.rh[i], 4);
    }
    CHECK_INT(st.frames, 4);
    CHECK(st.global_palette && !st.quantized);
    CHECK_INT(st.bytes, fsize("rt_gif_a.gif"));
    dec_free(&d);
    for (int i = 0; i < 4; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_a.gif");
}

/* Loop extension: 0 forever, N plays -> N-1 repeats, 1 and -1 -> none. */
static void test_loop(RsCtx *ctx)
{
    RsImage *f[2] = {rs_image_new(ctx, 4, 4, (const uint8_t[4]){1, 2, 3, 255}),
                     rs_image_new(ctx, 4, 4, (const uint8_t[4]){9, 8, 7, 255})};
    int cases[][2] = {{0, 0}, {3, 2}, {1, -1}, {-1, -1}, {65536, 65535}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        GifEncOpts o = {.loop = cases[c][0]};
        Dec d;
        CHECK_INT(roundtrip(ctx, "rt_gif_l.gif", f, 2, NULL, &o, &d), 0);
        CHECK_INT(d.loop, cases[c][1]);
        CHECK_INT(d.n, 2);
        dec_free(&d);
    }
    GifEncOpts bad = {.loop = -2};
    CHECK(gif_enc_open(ctx, "rt_gif_l.gif", 4, 4, &bad) == NULL);
    CHECK_STR(ctx->err, "loop must be 0 (forever), 1..65536 plays or -1, got -2");
    rs_image_free(ctx, f[0]);
    rs_image_free(ctx, f[1]);
    unlink("rt_gif_l.gif");
}

/* Each frame has <= 255 colours but all together more than 256: local
 * tables, still pixel-exact. */
static void test_local_exact(RsCtx *ctx)
{
    RsImage *f[3];
    for (int i = 0; i < 3; i++) {
        f[i] = rs_image_new(ctx, 20, 10, NULL);
        for (int k = 0; k < 200; k++)
            put(f[i], k % 20, k / 20, (uint32_t)(i * 200 + k) * 0x010203u, 255);
    }
    GifEncStats st;
    GifEncOpts o = {.stats = &st};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_b.gif", f, 3, NULL, &o, &d), 0);
    CHECK_INT(d.n, 3);
    CHECK(!d.global);
    for (int i = 0; i < d.n; i++) {
        CHECK(same_as_decoded(f[i], d.frame[i]));
        CHECK_INT(d.local[i], 1);
    }
    CHECK_INT(st.local_palettes, 3);
    CHECK(!st.quantized);
    dec_free(&d);
    for (int i = 0; i < 3; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_b.gif");
}

/* Two changed pixels at opposite corners of a busy 64x64 picture: the
 * rectangle is the whole picture, and writing its unchanged interior as the
 * transparent index is far smaller than repeating it. */
static void test_transparency(RsCtx *ctx)
{
    RsImage *f[2] = {rs_image_new(ctx, 64, 64, NULL), NULL};
    busy(f[0], 200, 7);
    f[1] = rs_image_clone(ctx, f[0]);
    put(f[1], 1, 1, 0xFFFFFF, 255);
    put(f[1], 62, 62, 0xFFFFFF, 255);
    GifEncStats st;
    GifEncOpts o = {.stats = &st};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_t.gif", f, 2, NULL, &o, &d), 0);
    CHECK_INT(d.n, 2);
    CHECK(d.n == 2 && same_as_decoded(f[0], d.frame[0]) && same_as_decoded(f[1], d.frame[1]));
    CHECK(d.rx[1] == 1 && d.ry[1] == 1 && d.rw[1] == 62 && d.rh[1] == 62);
    CHECK(d.trans[1] >= 0);
    CHECK_INT(st.transparent, 1);
    /* frame 1 (62x62, all but two pixels transparent) adds under 10% to the
     * size of frame 0 alone */
    CHECK_INT(gif_write_single(ctx, "rt_gif_t1.gif", f[0], NULL), RS_OK);
    CHECK(fsize("rt_gif_t.gif") < fsize("rt_gif_t1.gif") * 11 / 10);
    unlink("rt_gif_t1.gif");
    dec_free(&d);
    rs_image_free(ctx, f[0]);
    rs_image_free(ctx, f[1]);
    unlink("rt_gif_t.gif");
}

/* A sprite moving over a transparent background: each frame must clear the
 * old sprite, which only "restore to background" can do. */
static void test_dispose_background(RsCtx *ctx)
{
    RsImage *f[4];
    for (int i = 0; i < 4; i++) {
        f[i] = rs_image_new(ctx, 32, 12, NULL);
        fill_rect(f[i], 2 + 7 * i, 4, 4, 4, 0xE01010, 255);
    }
    GifEncStats st;
    GifEncOpts o = {.stats = &st};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_d.gif", f, 4, NULL, &o, &d), 0);
    CHECK_INT(d.n, 4);
    for (int i = 0; i < d.n; i++)
        CHECK(same_as_decoded(f[i], d.frame[i]));
    for (int i = 0; i < 3; i++)
        CHECK_INT(d.disposal[i], DISPOSE_BACKGROUND);
    CHECK_INT(d.disposal[3], DISPOSE_DO_NOT);
    CHECK_INT(st.disposal[DISPOSE_BACKGROUND], 3);
    /* the background colour index is the transparent one */
    CHECK(d.global && d.trans[0] >= 0 && d.bg == d.trans[0]);
    dec_free(&d);
    for (int i = 0; i < 4; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_d.gif");
}

/* A flat overlay shown for one frame over a busy picture: "restore to
 * previous" makes the frame after it empty. */
static void test_dispose_previous(RsCtx *ctx)
{
    RsImage *f[3] = {rs_image_new(ctx, 48, 48, NULL), NULL, NULL};
    busy(f[0], 150, 3);
    f[1] = rs_image_clone(ctx, f[0]);
    fill_rect(f[1], 4, 4, 40, 40, 0x00FF00, 255);
    f[2] = rs_image_clone(ctx, f[0]);
    GifEncOpts o = {0};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_p.gif", f, 3, NULL, &o, &d), 0);
    CHECK_INT(d.n, 3);
    for (int i = 0; i < d.n; i++)
        CHECK(same_as_decoded(f[i], d.frame[i]));
    CHECK_INT(d.disposal[1], DISPOSE_PREVIOUS);
    CHECK(d.n == 3 && d.rw[2] == 1 && d.rh[2] == 1); /* nothing left to draw */
    dec_free(&d);
    for (int i = 0; i < 3; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_p.gif");
}

/* Sprite A stays still for a frame while B moves, then A vanishes: the
 * frame before must be grown to cover A and disposed to background. */
static void test_dispose_grow(RsCtx *ctx)
{
    RsImage *f[3];
    for (int i = 0; i < 3; i++) {
        f[i] = rs_image_new(ctx, 40, 20, NULL);
        if (i < 2)
            fill_rect(f[i], 2, 2, 5, 5, 0x1010F0, 255); /* A */
        fill_rect(f[i], 20 + 4 * i, 10, 6, 6, 0xF0F010, 255); /* B */
    }
    GifEncOpts o = {0};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_g.gif", f, 3, NULL, &o, &d), 0);
    CHECK_INT(d.n, 3);
    for (int i = 0; i < d.n; i++)
        CHECK(same_as_decoded(f[i], d.frame[i]));
    CHECK_INT(d.disposal[1], DISPOSE_BACKGROUND);
    /* frame 1 spans from A (x=2, y=2) to B's right edge (x=29) */
    CHECK(d.n == 3 && d.rx[1] == 2 && d.ry[1] == 2 && d.rx[1] + d.rw[1] == 30);
    dec_free(&d);
    for (int i = 0; i < 3; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_g.gif");
}

/* A 3072-colour gradient with a small moving box: one palette quantized from
 * all frames; whatever the dither, pixels unchanged in the source keep their
 * decoded colour from frame to frame. */
static void test_quantized(RsCtx *ctx)
{
    RsImage *f[3];
    for (int i = 0; i < 3; i++) {
        f[i] = rs_image_new(ctx, 64, 48, NULL);
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 64; x++)
                put(f[i], x, y, (uint32_t)(x * 4) << 16 | (uint32_t)(y * 5) << 8 | 128, 255);
        fill_rect(f[i], 10 + 8 * i, 20, 6, 6, 0xFFFFFF, 255);
    }
    for (int dith = QZ_DITHER_NONE; dith <= QZ_DITHER_FS; dith++) {
        for (int mode = GIF_PAL_AUTO; mode <= GIF_PAL_LOCAL; mode++) {
            GifEncStats st;
            GifEncOpts o = {.dither = (QzDither)dith, .palette = (GifPalMode)mode, .stats = &st};
            Dec d;
            CHECK_INT(roundtrip(ctx, "rt_gif_q.gif", f, 3, NULL, &o, &d), 0);
            CHECK_INT(d.n, 3);
            CHECK(st.quantized);
            CHECK_INT(st.local_palettes, mode == GIF_PAL_LOCAL ? 3 : 0);
            for (int i = 0; i < d.n; i++) {
                RsImage dv = {64, 48, 256, d.frame[i], false};
                CHECK(qz_psnr(f[i], &dv) > 30.0);
            }
            int diff = 0; /* pixels outside both boxes that changed in the decoding */
            for (int i = 1; i < d.n; i++)
                for (int y = 0; y < 48; y++)
                    for (int x = 0; x < 64; x++) {
                        bool box = y >= 20 && y < 26 && x >= 10 + 8 * (i - 1) && x < 16 + 8 * i;
                        size_t k = ((size_t)y * 64 + x) * 4;
                        diff += !box && memcmp(d.frame[i] + k, d.frame[i - 1] + k, 4) != 0;
                    }
            CHECK_INT(diff, 0);
            dec_free(&d);
        }
    }
    for (int i = 0; i < 3; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_q.gif");
}

/* The caller's palette: every decoded colour is one of its entries. */
static void test_shared(RsCtx *ctx)
{
    QzPalette p = {.n = 3, .transparent = -1,
                   .rgba = {{0, 0, 0, 255}, {255, 255, 255, 255}, {255, 0, 0, 255}}};
    RsImage *f[2];
    for (int i = 0; i < 2; i++) {
        f[i] = rs_image_new(ctx, 16, 8, NULL);
        fill_rect(f[i], 0, 0, 16, 8, 0x101010, 255);  /* -> black */
        fill_rect(f[i], 4 * i, 2, 4, 4, 0xF01008, 255); /* -> red */
        fill_rect(f[i], 12, 0, 4, 2, 0xE0E0F0, 255);  /* -> white */
    }
    GifEncStats st;
    GifEncOpts o = {.palette = GIF_PAL_SHARED, .shared = &p, .stats = &st};
    Dec d;
    CHECK_INT(roundtrip(ctx, "rt_gif_s.gif", f, 2, NULL, &o, &d), 0);
    CHECK_INT(d.n, 2);
    CHECK(d.global);
    RsImage *want = rs_image_new(ctx, 16, 8, NULL);
    for (int i = 0; i < d.n; i++) {
        fill_rect(want, 0, 0, 16, 8, 0x000000, 255);
        fill_rect(want, 4 * i, 2, 4, 4, 0xFF0000, 255);
        fill_rect(want, 12, 0, 4, 2, 0xFFFFFF, 255);
        CHECK(same_as_decoded(want, d.frame[i]));
    }
    dec_free(&d);
    rs_image_free(ctx, want);
    for (int i = 0; i < 2; i++)
        rs_image_free(ctx, f[i]);
    unlink("rt_gif_s.gif");
}

/* {====== Memory, failures, determinism ======} */

typedef struct Mem {
    size_t cur, peak; /* bytes live now, at most */
    long fail_at;     /* allocation number that fails (-1: none) */
    long count;       /* allocations so far */
} Mem;

static void *mem_alloc(void *ud, void *p, size_t os, size_t ns)
{
    Mem *m = ud;
    if (ns == 0) {
        m->cur -= os;
        free(p);
        return NULL;
    }
    if (m->fail_at >= 0 && m->count++ == m->fail_at)
        return NULL;
    void *q = realloc(p, ns);
    if (q) {
        m->cur += ns - os;
        m->peak = m->cur > m->peak ? m->cur : m->peak;
    }
    return q;
}

/* Peak RsCtx bytes while encoding n frames of a bouncing square. */
static size_t peak_for(int n, GifPalMode mode, bool *ok)
{
    Mem m = {0, 0, -1, 0};
    RsCtx c;
    rs_ctx_init(&c);
    c.alloc = mem_alloc;
    c.alloc_ud = &m;
    GifEncOpts o = {.palette = mode};
    GifEnc *e = gif_enc_open(&c, "rt_gif_m.gif", 64, 48, &o);
    RsImage *f = rs_image_new(&c, 64, 48, NULL);
    *ok = e && f;
    for (int i = 0; *ok && i < n; i++) {
        fill_rect(f, 0, 0, 64, 48, 0x203040, 255);
        int x = i % 100 < 50 ? i % 50 : 50 - i % 50, y = (i * 3) % 40;
        fill_rect(f, x, y, 8, 8, 0xFFC000 + (uint32_t)(i % 7) * 5, 255);
        *ok = gif_enc_add_frame(e, f, 4) == RS_OK;
    }
    *ok = *ok && gif_enc_close(e) == RS_OK;
    rs_image_free(&c, f);
    Dec d;
    *ok = *ok && m.cur == 0 && decode("rt_gif_m.gif", &d) == 0 && d.n == n;
    dec_free(&d);
    unlink("rt_gif_m.gif");
    return m.peak;
}

/* Memory does not grow with the frame count (frames are spilled or
 * streamed, never kept). */
static void test_memory(void)
{
    for (int mode = GIF_PAL_AUTO; mode <= GIF_PAL_LOCAL; mode++) {
        bool ok1, ok2;
        size_t p50 = peak_for(50, (GifPalMode)mode, &ok1);
        size_t p1000 = peak_for(1000, (GifPalMode)mode, &ok2);
        CHECK(ok1 && ok2);
        printf("mode %d: peak %zu bytes (50 frames), %zu bytes (1000 frames)\n", mode, p50, p1000);
        CHECK(p1000 == p50);
        CHECK(p1000 < 512 * 1024); /* 64x48 buffers, the histogram, the LZW table */
    }
}

/* Bad arguments, unwritable paths, failures part way: a reason, no file. */
static void test_failures(RsCtx *ctx)
{
    CHECK(gif_enc_open(ctx, "no-such-dir/x.gif", 8, 8, NULL) == NULL);
    CHECK_STR(ctx->err, "cannot write 'no-such-dir/x.gif': No such file or directory");
    CHECK(gif_enc_open(ctx, "rt_gif_f.gif", 0, 8, NULL) == NULL);
    CHECK_STR(ctx->err, "GIF size 0x8 is out of range (1..65535 per side)");
    GifEncOpts c1 = {.colors = 1};
    CHECK(gif_enc_open(ctx, "rt_gif_f.gif", 8, 8, &c1) == NULL);
    CHECK_STR(ctx->err, "colors must be between 2 and 256 for a GIF, got 1");
    GifEncOpts sh = {.palette = GIF_PAL_SHARED};
    CHECK(gif_enc_open(ctx, "rt_gif_f.gif", 8, 8, &sh) == NULL);
    CHECK_STR(ctx->err, "a shared GIF palette needs 1..256 colours");
    GifEnc *e = gif_enc_open(ctx, "rt_gif_f.gif", 8, 8, NULL);
    RsImage *small = rs_image_new(ctx, 4, 8, NULL), *ok = rs_image_new(ctx, 8, 8, NULL);
    CHECK_INT(gif_enc_add_frame(e, small, 5), RS_ERR);
    CHECK_STR(ctx->err, "frame size 4x8 does not match the animation's 8x8");
    CHECK_INT(gif_enc_add_frame(e, ok, 70000), RS_ERR);
    CHECK_STR(ctx->err, "frame delay must be 0..65535 hundredths of a second, got 70000");
    CHECK_INT(gif_enc_close(e), RS_ERR); /* no frame */
    CHECK_STR(ctx->err, "cannot write 'rt_gif_f.gif': no frames");
    CHECK(no_leftovers("rt_gif_f.gif"));
    e = gif_enc_open(ctx, "rt_gif_f.gif", 8, 8, NULL);
    CHECK_INT(gif_enc_add_frame(e, ok, 5), RS_OK);
    gif_enc_abort(e); /* abandoned part way: nothing left */
    CHECK(no_leftovers("rt_gif_f.gif"));
    rs_image_free(ctx, small);
    rs_image_free(ctx, ok);
}

/* Out of memory at every allocation in turn: a clean failure, no leak, no
 * file; with enough memory, success. */
static void test_oom(void)
{
    bool done = false;
    for (long n = 0; n < 400 && !done; n++) {
        for (int mode = GIF_PAL_AUTO; mode <= GIF_PAL_LOCAL; mode++) {
            Mem m = {0, 0, n, 0};
            RsCtx c;
            rs_ctx_init(&c);
            c.alloc = mem_alloc;
            c.alloc_ud = &m;
            RsImage *f = rs_image_new(&c, 20, 20, NULL);
            int rc = RS_ERR;
            if (f) {
                busy(f, 300, 11);
                GifEncOpts o = {.palette = (GifPalMode)mode};
                GifEnc *e = gif_enc_open(&c, "rt_gif_o.gif", 20, 20, &o);
                rc = e ? gif_enc_add_frame(e, f, 3) : RS_ERR;
                if (rc == RS_OK) {
                    put(f, 3, 3, 0xFFFFFF, 255);
                    rc = gif_enc_add_frame(e, f, 3);
                }
                if (rc == RS_OK)
                    rc = gif_enc_close(e);
                else
                    gif_enc_abort(e);
            }
            rs_image_free(&c, f);
            CHECK_INT(m.cur, 0);
            if (rc != RS_OK) {
                CHECK_STR(c.err, "out of memory");
                CHECK(no_leftovers("rt_gif_o.gif"));
            } else if (mode == GIF_PAL_LOCAL) {
                done = true; /* every mode got through */
            }
            unlink("rt_gif_o.gif");
        }
    }
    CHECK(done);
}

static int stop_after(void *ud, uint64_t work)
{
    uint64_t *left = ud;
    if (*left <= work)
        return 1;
    *left -= work;
    return 0;
}

/* A step limit reached part way: RS_STOP, "stopped", and no file. */
static void test_stop(void)
{
    for (int mode = GIF_PAL_AUTO; mode <= GIF_PAL_LOCAL; mode++) {
        RsCtx c;
        rs_ctx_init(&c);
        uint64_t left = 200000;
        c.tick = stop_after;
        c.tick_ud = &left;
        GifEncOpts o = {.palette = (GifPalMode)mode};
        GifEnc *e = gif_enc_open(&c, "rt_gif_stop.gif", 100, 100, &o);
        RsImage *f = rs_image_new(&c, 100, 100, NULL);
        int rc = RS_OK;
        for (int i = 0; i < 50 && rc == RS_OK; i++) {
            busy(f, 400, (uint32_t)i);
            rc = gif_enc_add_frame(e, f, 2);
        }
        if (rc == RS_OK)
            rc = gif_enc_close(e);
        else
            CHECK_INT(gif_enc_close(e), RS_STOP); /* closing after a stop: still stopped */
        CHECK_INT(rc, RS_STOP);
        CHECK_STR(c.err, "stopped");
        CHECK(no_leftovers("rt_gif_stop.gif"));
        rs_image_free(&c, f);
    }
}

static void test_deterministic_and_single(RsCtx *ctx)
{
    RsImage *f[2] = {rs_image_new(ctx, 40, 30, NULL), NULL};
    busy(f[0], 1000, 5); /* quantized */
    f[1] = rs_image_clone(ctx, f[0]);
    fill_rect(f[1], 5, 5, 10, 10, 0x00FF00, 255);
    uint64_t h[2];
    for (int r = 0; r < 2; r++) {
        GifEncOpts o = {.dither = QZ_DITHER_FS};
        Dec d;
        CHECK_INT(roundtrip(ctx, "rt_gif_r.gif", f, 2, NULL, &o, &d), 0);
        dec_free(&d);
        FILE *fp = fopen("rt_gif_r.gif", "rb");
        uint8_t buf[65536];
        size_t n = fp ? fread(buf, 1, sizeof buf, fp) : 0;
        if (fp)
            fclose(fp);
        h[r] = check_fnv(buf, n, 0);
    }
    CHECK(h[0] == h[1]);
    /* a still image: one frame, no loop extension, no transparency */
    Dec d;
    CHECK_INT(gif_write_single(ctx, "rt_gif_1.gif", f[1], NULL), RS_OK);
    CHECK_INT(decode("rt_gif_1.gif", &d), 0);
    CHECK_INT(d.n, 1);
    CHECK_INT(d.loop, -1);
    CHECK_INT(d.trans[0], -1);
    RsImage dv = {40, 30, 160, d.n ? d.frame[0] : NULL, false};
    CHECK(d.n == 1 && qz_psnr(f[1], &dv) > 30.0);
    dec_free(&d);
    CHECK_INT(gif_write_single(ctx, "no-such-dir/x.gif", f[1], NULL), RS_ERR);
    rs_image_free(ctx, f[0]);
    rs_image_free(ctx, f[1]);
    unlink("rt_gif_r.gif");
    unlink("rt_gif_1.gif");
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_exact_global(&ctx);
    test_loop(&ctx);
    test_local_exact(&ctx);
    test_transparency(&ctx);
    test_dispose_background(&ctx);
    test_dispose_previous(&ctx);
    test_dispose_grow(&ctx);
    test_quantized(&ctx);
    test_shared(&ctx);
    test_memory();
    test_failures(&ctx);
    test_oom();
    test_stop();
    test_deterministic_and_single(&ctx);
    return check_done("rt_gif");
}
