/* Mutation test of runtime/load: valid PNG, GIF and JPEG files with a few
 * bytes changed (deterministic pseudo-random positions and values) must
 * load or fail with "cannot load '...': ..." -- never crash, hang or leak
 * (this test is meant to run under ASan/UBSan too). PNG files are also
 * mutated with their CRCs fixed up, so that the damage reaches the decoder
 * instead of stopping at the CRC check. */
#include "check.h"
#include "codec/load.h"
#include "codec/png_opt.h"

#include <gif_lib.h>
#include <stdlib.h>
#include <zlib.h>

#include <jpeglib.h>

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1103515245u + 12345u;
    return *s >> 8;
}

/* A 24x20 RGBA test picture with a gradient, a shape and translucency. */
static RsImage *picture(RsCtx *ctx, int ncolors_small)
{
    RsImage *im = rs_image_new(ctx, 24, 20, NULL);
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 24; x++) {
            uint8_t *p = rs_px(im, x, y);
            int in = (x - 12) * (x - 12) + (y - 10) * (y - 10) < 40;
            p[0] = (uint8_t)(ncolors_small ? (in ? 200 : 10) : x * 10);
            p[1] = (uint8_t)(ncolors_small ? 50 : y * 12);
            p[2] = (uint8_t)(in ? 255 : 0);
            p[3] = (uint8_t)(x < 3 ? 0 : 255);
        }
    return im;
}

/* Recompute every chunk CRC of a (mutated) PNG. */
static void fix_crcs(uint8_t *d, size_t n)
{
    size_t p = 8;
    while (p + 12 <= n) {
        uint32_t len = (uint32_t)d[p] << 24 | (uint32_t)d[p + 1] << 16 | (uint32_t)d[p + 2] << 8 |
                       d[p + 3];
        if (len > n - p - 12)
            return;
        uint32_t c = (uint32_t)crc32(0, d + p + 4, len + 4);
        uint8_t *q = d + p + 8 + len;
        q[0] = (uint8_t)(c >> 24), q[1] = (uint8_t)(c >> 16), q[2] = (uint8_t)(c >> 8);
        q[3] = (uint8_t)c;
        p += 12 + len;
    }
}

typedef struct Buf {
    uint8_t *p;
    size_t n, cap;
} Buf;

static int gif_out(GifFileType *g, const GifByteType *d, int n)
{
    Buf *b = g->UserData;
    if (b->n + (size_t)n > b->cap) {
        b->cap = (b->n + (size_t)n) * 2;
        b->p = realloc(b->p, b->cap);
    }
    memcpy(b->p + b->n, d, (size_t)n);
    b->n += (size_t)n;
    return n;
}

/* Two 16-colour frames, the second a sub-rectangle, interlaced, transparent. */
static Buf make_gif(void)
{
    Buf b = {0};
    int err;
    GifColorType cols[16];
    for (int i = 0; i < 16; i++)
        cols[i] = (GifColorType){(GifByteType)(i * 16), (GifByteType)(255 - i * 16), 7};
    GifFileType *g = EGifOpen(&b, gif_out, &err);
    EGifSetGifVersion(g, true);
    ColorMapObject *m = GifMakeMapObject(16, cols);
    EGifPutScreenDesc(g, 20, 16, 4, 0, m);
    GifFreeMapObject(m);
    GifPixelType line[20];
    for (int f = 0; f < 2; f++) {
        GraphicsControlBlock gcb = {f ? 2 : 1, false, 5, f ? 3 : -1};
        GifByteType ext[4];
        EGifGCBToExtension(&gcb, ext);
        EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, ext);
        int w = f ? 10 : 20, h = f ? 8 : 16;
        EGifPutImageDesc(g, f ? 5 : 0, f ? 4 : 0, w, h, f, NULL);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++)
                line[x] = (GifPixelType)((x * 3 + y + f) & 15);
            EGifPutLine(g, line, w);
        }
    }
    EGifCloseFile(g, &err);
    return b;
}

static Buf make_jpeg(int progressive)
{
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr e;
    c.err = jpeg_std_error(&e);
    jpeg_create_compress(&c);
    unsigned char *out = NULL;
    unsigned long len = 0;
    jpeg_mem_dest(&c, &out, &len);
    c.image_width = 24;
    c.image_height = 20;
    c.input_components = 3;
    c.in_color_space = JCS_RGB;
    jpeg_set_defaults(&c);
    if (progressive)
        jpeg_simple_progression(&c);
    jpeg_start_compress(&c, TRUE);
    uint8_t row[24 * 3];
    while (c.next_scanline < c.image_height) {
        for (int x = 0; x < 24; x++) {
            row[3 * x] = (uint8_t)(x * 10);
            row[3 * x + 1] = (uint8_t)(c.next_scanline * 12);
            row[3 * x + 2] = 99;
        }
        JSAMPROW r = row;
        jpeg_write_scanlines(&c, &r, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    Buf b = {out, len, len};
    return b;
}

/* Mutate `rounds` copies of d; every load must succeed or fail cleanly. */
static void mutate(RsCtx *ctx, const uint8_t *d, size_t n, const char *name, int rounds,
                   int png_crc, uint32_t seed)
{
    uint8_t *m = malloc(n);
    int bad = 0, loaded = 0;
    char prefix[64];
    snprintf(prefix, sizeof prefix, "cannot load '%s': ", name);
    for (int r = 0; r < rounds; r++) {
        memcpy(m, d, n);
        int k = 1 + (int)(lcg(&seed) % 4);
        for (int i = 0; i < k; i++) {
            size_t at = lcg(&seed) % n;
            m[at] = (uint8_t)(lcg(&seed) & 1 ? lcg(&seed) : m[at] ^ (1u << (lcg(&seed) % 8)));
        }
        if (png_crc)
            fix_crcs(m, n);
        ImgLoadOpts lim = {0};
        lim.max_side = 256; /* a mutated header may claim anything: keep it quick */
        ImgAnim *a = img_load_anim_mem(ctx, m, n, name, &lim);
        if (a)
            loaded++;
        else if (strncmp(ctx->err, prefix, strlen(prefix)) != 0) {
            bad++;
            fprintf(stderr, "  round %d: unexpected error \"%s\"\n", r, ctx->err);
        }
        img_anim_free(ctx, a);
    }
    CHECK_INT(bad, 0);
    CHECK(loaded < rounds); /* the mutations did reach the error paths */
    free(m);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    for (int small = 0; small < 2; small++) {
        RsImage *im = picture(&ctx, small);
        uint8_t *png;
        size_t n;
        PngOptOpts o = {0};
        CHECK_INT(png_opt_encode(&ctx, im, &o, &png, &n, NULL), RS_OK);
        mutate(&ctx, png, n, "m.png", 1500, 0, 11 + (uint32_t)small);
        mutate(&ctx, png, n, "m.png", 6000, 1, 21 + (uint32_t)small);
        rs_free(&ctx, png);
        rs_image_free(&ctx, im);
    }
    Buf g = make_gif();
    mutate(&ctx, g.p, g.n, "m.gif", 12000, 0, 5);
    free(g.p);
    for (int prog = 0; prog < 2; prog++) {
        Buf j = make_jpeg(prog);
        mutate(&ctx, j.p, j.n, "m.jpg", 6000, 0, 9 + (uint32_t)prog);
        free(j.p);
    }
    return check_done("rt_load_fuzz");
}
