/* rt_term: the terminal preview encoders (runtime/codec/term_enc.h). The
 * half-blocks are checked byte for byte; the sixel, kitty and iTerm2 forms
 * are decoded here (a small sixel reader, base64 + zlib, the PNG loader)
 * and compared with the image they came from. Every encoder is also run
 * with each allocation failing in turn. */
#include "check.h"
#include "codec/load.h"
#include "codec/term_enc.h"

#include <zlib.h>

static const uint8_t black[3] = {0, 0, 0};

static void set_px(RsImage *im, int x, int y, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
{
    uint8_t *p = rs_px(im, x, y);
    p[0] = r, p[1] = g, p[2] = b, p[3] = a;
}

/* {====== base64 ======} */

static void test_base64(void)
{
    static const char *const plain[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
    static const char *const coded[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=",
                                        "Zm9vYmFy"}; /* RFC 4648, section 10 */
    RsCtx ctx;
    rs_ctx_init(&ctx);
    for (int i = 0; i < 7; i++) {
        TermBuf b = {0};
        CHECK_INT(term_base64(&ctx, &b, (const uint8_t *)plain[i], strlen(plain[i])), RS_OK);
        CHECK_STR(b.len ? b.s : "", coded[i]);
        term_buf_free(&ctx, &b);
    }
}

/* The inverse, for the checks below: decoded bytes (malloc'd), *n their count. */
static uint8_t *unbase64(const char *s, size_t len, size_t *n)
{
    uint8_t *out = malloc(len / 4 * 3 + 3);
    uint32_t acc = 0;
    int bits = 0;
    *n = 0;
    for (size_t i = 0; i < len && s[i] != '='; i++) {
        const char *digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char *d = strchr(digits, s[i]);
        if (!d)
            continue;
        acc = acc << 6 | (uint32_t)(d - digits);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out[(*n)++] = (uint8_t)(acc >> bits);
        }
    }
    return out;
}

/* {====== half-blocks ======} */

static void test_blocks(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *im = rs_image_new(&ctx, 2, 3, NULL);
    set_px(im, 0, 0, 255, 0, 0, 255);
    set_px(im, 1, 0, 0, 255, 0, 255);
    set_px(im, 0, 1, 0, 0, 255, 255);
    set_px(im, 1, 1, 9, 9, 9, 0);       /* transparent: the background shows */
    set_px(im, 0, 2, 255, 255, 255, 255);
    set_px(im, 1, 2, 255, 255, 255, 128); /* half over black: 128 */
    TermBuf b = {0};
    CHECK_INT(term_blocks(&ctx, &b, im, black, 0), RS_OK);
    CHECK_STR(b.s, "\033[38;2;255;0;0m\033[48;2;0;0;255m\xe2\x96\x80"
                   "\033[38;2;0;255;0m\033[48;2;0;0;0m\xe2\x96\x80\033[0m\n"
                   "\033[49m\033[38;2;255;255;255m\xe2\x96\x80"
                   "\033[38;2;128;128;128m\xe2\x96\x80\033[0m\n");
    term_buf_free(&ctx, &b);
    /* a run of one colour sends it once; erase_eol clears each line's end */
    RsImage *flat = rs_image_new(&ctx, 3, 2, (const uint8_t[]){10, 20, 30, 255});
    CHECK_INT(term_blocks(&ctx, &b, flat, black, 1), RS_OK);
    CHECK_STR(b.s, "\033[38;2;10;20;30m\033[48;2;10;20;30m\xe2\x96\x80\xe2\x96\x80\xe2\x96\x80"
                   "\033[0m\033[K\n");
    term_buf_free(&ctx, &b);
    rs_image_free(&ctx, flat);
    rs_image_free(&ctx, im);
}

/* {====== sixel ======} */

/* Read a sixel image back (the subset term_sixel writes): raster size,
 * palette, bands, !runs, $ and -. NULL if malformed. */
static RsImage *read_sixel(RsCtx *ctx, const char *s)
{
    int w, h, pos;
    const char *p = strstr(s, "\033P0;1;0q\"1;1;");
    if (!p || sscanf(p + 13, "%d;%d%n", &w, &h, &pos) != 2)
        return NULL;
    p += 13 + pos;
    RsImage *im = rs_image_new(ctx, w, h, NULL);
    uint8_t pal[256][3] = {{0}};
    int colour = 0, x = 0, band = 0;
    while (*p && strncmp(p, "\033\\", 2) != 0) {
        int c, r, g, bl, n, count = 1;
        if (sscanf(p, "#%d;2;%d;%d;%d%n", &c, &r, &g, &bl, &n) == 4) {
            pal[c][0] = (uint8_t)((r * 255 + 50) / 100);
            pal[c][1] = (uint8_t)((g * 255 + 50) / 100);
            pal[c][2] = (uint8_t)((bl * 255 + 50) / 100);
            p += n;
            continue;
        }
        if (sscanf(p, "#%d%n", &colour, &n) == 1) {
            p += n;
            continue;
        }
        if (*p == '$' || *p == '-') {
            band += *p == '-';
            x = 0;
            p++;
            continue;
        }
        if (*p == '!' && sscanf(p, "!%d%n", &count, &n) == 1)
            p += n;
        if (*p < 63 || *p > 126) {
            rs_image_free(ctx, im);
            return NULL;
        }
        for (int k = 0; k < count; k++, x++)
            for (int bit = 0; bit < 6; bit++)
                if (((*p - 63) >> bit & 1) && x < w && band * 6 + bit < h)
                    set_px(im, x, band * 6 + bit, pal[colour][0], pal[colour][1],
                           pal[colour][2], 255);
        p++;
    }
    return im;
}

static void test_sixel(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    /* 13 x 8: two bands, a run of 13, a few colours, one pixel half transparent */
    RsImage *im = rs_image_new(&ctx, 13, 8, (const uint8_t[]){255, 0, 0, 255});
    for (int x = 0; x < 13; x++)
        set_px(im, x, 7, 0, 0, 255, 255);
    set_px(im, 3, 2, 0, 255, 0, 255);
    set_px(im, 12, 6, 255, 255, 255, 128);
    TermBuf b = {0};
    CHECK_INT(term_sixel(&ctx, &b, im, black), RS_OK);
    const char *head = "\033P0;1;0q\"1;1;13;8#";
    CHECK(strncmp(b.s, head, strlen(head)) == 0);
    CHECK(strstr(b.s, "!12~") || strstr(b.s, "!13")); /* runs are compressed */
    CHECK(b.len > 2 && strcmp(b.s + b.len - 2, "\033\\") == 0);
    RsImage *back = read_sixel(&ctx, b.s);
    CHECK(back != NULL);
    int worst = 0;
    for (int y = 0; back && y < 8; y++)
        for (int x = 0; x < 13; x++)
            for (int c = 0; c < 3; c++) {
                const uint8_t *p = rs_px(im, x, y);
                int want = (p[c] * p[3] + 127) / 255; /* over black */
                int d = abs(rs_px(back, x, y)[c] - want);
                worst = d > worst ? d : worst;
            }
    CHECK(worst <= 2); /* the palette is in percent: 255 / 100 per step */
    rs_image_free(&ctx, back);
    term_buf_free(&ctx, &b);
    rs_image_free(&ctx, im);
}

/* {====== kitty ======} */

static void test_kitty(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *im = rs_image_new(&ctx, 100, 70, NULL);
    uint32_t seed = 12345;
    for (int y = 0; y < 70; y++)
        for (int x = 0; x < 400; x++) {
            seed = seed * 1103515245u + 12345u;
            rs_px(im, 0, y)[x] = (uint8_t)(seed >> 16); /* noise: many chunks */
        }
    TermBuf b = {0};
    CHECK_INT(term_kitty(&ctx, &b, im, 7, 5, 3), RS_OK);
    const char *first = "\033_Ga=T,f=32,o=z,q=2,C=1,s=100,v=70,c=5,r=3,i=7,m=1;";
    CHECK(strncmp(b.s, first, strlen(first)) == 0);
    /* gather the payload of every chunk, checking the chunk framing */
    char *payload = malloc(b.len);
    size_t plen = 0;
    int chunks = 0, last_m = -1;
    for (const char *p = b.s; (p = strstr(p, "\033_G"));) {
        const char *semi = strchr(p, ';'), *end = strstr(p, "\033\\");
        const char *m = strstr(p, "m=");
        CHECK(semi && end && m && m < semi);
        CHECK(end - semi - 1 <= 4096);
        last_m = m[2] - '0';
        memcpy(payload + plen, semi + 1, (size_t)(end - semi - 1));
        plen += (size_t)(end - semi - 1);
        chunks++;
        p = end + 2;
    }
    CHECK(chunks > 2);
    CHECK_INT(last_m, 0);
    size_t zn;
    uint8_t *z = unbase64(payload, plen, &zn);
    uLongf n = 100 * 70 * 4;
    uint8_t *px = malloc(n);
    CHECK_INT(uncompress(px, &n, z, zn), Z_OK);
    CHECK_INT(n, 100 * 70 * 4);
    CHECK(memcmp(px, im->px, n) == 0);
    free(px);
    free(z);
    free(payload);
    term_buf_free(&ctx, &b);
    /* unnamed and at its own size: no i=, no c=/r= */
    CHECK_INT(term_kitty(&ctx, &b, im, 0, 0, 0), RS_OK);
    const char *plain_keys = "\033_Ga=T,f=32,o=z,q=2,C=1,s=100,v=70,m=1;";
    CHECK(strncmp(b.s, plain_keys, strlen(plain_keys)) == 0);
    term_buf_free(&ctx, &b);
    rs_image_free(&ctx, im);
}

/* {====== iTerm2 ======} */

static void test_iterm(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *im = rs_image_new(&ctx, 5, 4, (const uint8_t[]){0, 0, 0, 255});
    set_px(im, 1, 1, 200, 100, 50, 255);
    set_px(im, 4, 3, 1, 2, 3, 40);
    TermBuf b = {0};
    CHECK_INT(term_iterm(&ctx, &b, im, 0, 0), RS_OK);
    size_t size;
    int n;
    CHECK(sscanf(b.s, "\033]1337;File=inline=1;size=%zu;width=5px;height=4px;"
                 "preserveAspectRatio=1:%n", &size, &n) == 1);
    const char *data = strstr(b.s, ":") + 1;
    CHECK(b.s[b.len - 1] == '\a');
    size_t got;
    uint8_t *png = unbase64(data, b.len - 1 - (size_t)(data - b.s), &got);
    CHECK_INT(got, size);
    RsImage *back = img_load_mem(&ctx, png, got, "iterm", NULL);
    CHECK(back && rs_image_equal(back, im));
    rs_image_free(&ctx, back);
    free(png);
    term_buf_free(&ctx, &b);
    CHECK_INT(term_iterm(&ctx, &b, im, 12, 5), RS_OK);
    CHECK(strstr(b.s, ";width=12;height=5;preserveAspectRatio=1:") != NULL);
    term_buf_free(&ctx, &b);
    rs_image_free(&ctx, im);
}

/* {====== Out of memory ======} */

static int encode(int which, RsCtx *ctx, TermBuf *b, const RsImage *im)
{
    switch (which) {
    case 0: return term_blocks(ctx, b, im, black, 1);
    case 1: return term_sixel(ctx, b, im, black);
    case 2: return term_kitty(ctx, b, im, 3, 2, 2);
    default: return term_iterm(ctx, b, im, 0, 0);
    }
}

static void test_out_of_memory(void)
{
    RsCtx plain;
    rs_ctx_init(&plain);
    RsImage *im = rs_image_new(&plain, 9, 7, (const uint8_t[]){30, 60, 90, 255});
    set_px(im, 2, 2, 255, 0, 0, 255);
    for (int which = 0; which < 4; which++) {
        bool succeeded = false;
        for (int budget = 0; budget < 400 && !succeeded; budget++) {
            RsCtx ctx;
            rs_ctx_init(&ctx);
            ctx.alloc = failing_alloc;
            alloc_budget = budget;
            TermBuf b = {0};
            int rc = encode(which, &ctx, &b, im);
            succeeded = rc == RS_OK;
            CHECK(rc == RS_OK || ctx.err[0]); /* a failure always says why */
            term_buf_free(&ctx, &b);
        }
        CHECK(succeeded);
    }
    rs_image_free(&plain, im);
}

int main(void)
{
    test_base64();
    test_blocks();
    test_sixel();
    test_kitty();
    test_iterm();
    test_out_of_memory();
    return check_done("rt_term");
}
