/* Unit tests of png_io's PngZ (one zlib stream made of libdeflate pieces)
 * and of how often the PNG writers report work: every level's stream
 * inflates (with zlib, the oracle) to exactly its input, for one piece,
 * several pieces, a piece boundary hit exactly, incompressible and empty
 * data, packed data (the zlib path); the joins are byte-aligned empty stored
 * blocks; the same input gives the same bytes; a stop request ends a stream
 * and a save between two pieces, with no file left; and the work reported
 * between two calls of the tick hook stays small during plain and optimized
 * saves, which is what lets a limit stop a save in time. */
#include "check.h"
#include "codec/png_io.h"
#include "codec/png_opt.h"

#include <unistd.h>
#include <zlib.h>

/* {====== Helpers ======} */

typedef struct Buf {
    uint8_t *d;
    size_t n, cap;
    int calls;
} Buf;

static int buf_put(void *ud, const uint8_t *d, size_t n)
{
    Buf *b = ud;
    if (b->n + n > b->cap) {
        b->cap = (b->n + n) * 2;
        b->d = realloc(b->d, b->cap);
    }
    memcpy(b->d + b->n, d, n);
    b->n += n;
    b->calls++;
    return RS_OK;
}

static uint64_t rng_state = 7;
static uint32_t rng(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(rng_state >> 33);
}

/* n bytes like filtered photo rows (small noisy residuals) or, smooth, like
 * a blurred image (long stretches of near-constant runs). */
static uint8_t *data_of(size_t n, int kind)
{
    uint8_t *d = malloc(n ? n : 1);
    for (size_t i = 0; i < n; i++) {
        if (kind == 0)
            d[i] = (uint8_t)((int)(rng() % 9) - 4);
        else if (kind == 1)
            d[i] = (uint8_t)((i / 997) % 3 + (i % 13 == 0));
        else
            d[i] = (uint8_t)rng();
    }
    return d;
}

/* Compress d at level (packed or not) in puts of `step` bytes; inflate the
 * result and compare. Returns the compressed size, 0 on a mismatch. */
static size_t z_roundtrip(RsCtx *ctx, const uint8_t *d, size_t n, int level, bool packed,
                          size_t step, Buf *out)
{
    out->n = 0;
    out->calls = 0;
    PngZ *z = png_z_new(ctx, level, packed, buf_put, out);
    CHECK(z != NULL);
    if (!z)
        return 0;
    int rc = RS_OK;
    for (size_t i = 0; i < n && rc == RS_OK; i += step)
        rc = png_z_put(z, d + i, n - i < step ? n - i : step);
    if (rc == RS_OK)
        rc = png_z_finish(z);
    png_z_free(z);
    CHECK_INT(rc, RS_OK);
    uLongf got = (uLongf)n + 16;
    uint8_t *back = malloc(got);
    int zr = uncompress(back, &got, out->d, (uLong)out->n);
    CHECK_INT(zr, Z_OK);
    bool same = zr == Z_OK && got == n && memcmp(back, d, n) == 0;
    CHECK(same);
    free(back);
    return same ? out->n : 0;
}

/* {====== Streams ======} */

static void test_levels(RsCtx *ctx)
{
    size_t n = 3 * (1u << 20) / 2; /* one and a half pieces (six at level 9) */
    uint8_t *photo = data_of(n, 0), *smooth = data_of(n, 1);
    Buf b = {0};
    size_t prev = SIZE_MAX;
    static const int levels[] = {0, 1, 4, 6, 8, 9};
    for (size_t k = 0; k < sizeof levels / sizeof *levels; k++) {
        int lv = levels[k];
        size_t a = z_roundtrip(ctx, photo, n, lv, false, 12001, &b);
        size_t s = z_roundtrip(ctx, smooth, n, lv, false, 4096, &b);
        CHECK(a > 0 && s > 0);
        if (lv == 0)
            CHECK(a > n); /* stored */
        else
            CHECK(a < n / 2 && s < n / 20);
        if (lv == 1 || lv == 9) {
            CHECK(a <= prev);
            prev = a;
        }
    }
    /* packed samples: zlib at level 9 from level 6 */
    CHECK(z_roundtrip(ctx, smooth, n, 6, true, 777, &b) > 0);
    CHECK(z_roundtrip(ctx, photo, n, 9, true, 1u << 20, &b) > 0);
    free(photo);
    free(smooth);
    free(b.d);
}

static void test_edges(RsCtx *ctx)
{
    Buf b = {0};
    uint8_t *rnd = data_of(3u << 20, 2);
    /* exactly one and exactly two pieces; random bytes (stored blocks) */
    CHECK(z_roundtrip(ctx, rnd, 1u << 20, 6, false, 1u << 20, &b) > 0);
    CHECK(z_roundtrip(ctx, rnd, 2u << 20, 6, false, 1u << 16, &b) > 0);
    CHECK(z_roundtrip(ctx, rnd, (2u << 20) + 1, 3, false, 1u << 16, &b) > 0);
    /* one byte; no bytes at all */
    CHECK(z_roundtrip(ctx, rnd, 1, 6, false, 1, &b) > 0);
    b.n = 0;
    PngZ *z = png_z_new(ctx, 6, false, buf_put, &b);
    CHECK_INT(png_z_finish(z), RS_OK);
    png_z_free(z);
    uLongf got = 16;
    uint8_t back[16];
    CHECK_INT(uncompress(back, &got, b.d, (uLong)b.n), Z_OK);
    CHECK_INT(got, 0);
    free(rnd);
    free(b.d);
}

/* Every piece but the last ends with an empty stored block (00 00 ff ff)
 * and the same data give the same bytes. */
static void test_joins(RsCtx *ctx)
{
    size_t n = 3u << 20;
    uint8_t *photo = data_of(n, 0);
    Buf a = {0}, c = {0};
    CHECK(z_roundtrip(ctx, photo, n, 6, false, 65536, &a) > 0);
    CHECK(z_roundtrip(ctx, photo, n, 6, false, 1u << 20, &c) > 0);
    CHECK(a.n == c.n && memcmp(a.d, c.d, a.n) == 0);
    int joins = 0;
    for (size_t i = 0; i + 4 <= a.n; i++)
        if (memcmp(a.d + i, "\0\0\xff\xff", 4) == 0)
            joins++;
    CHECK(joins >= 2);
    free(photo);
    free(a.d);
    free(c.d);
}

/* {====== Stops and tick spacing ======} */

typedef struct Ticks {
    uint64_t calls, max_gap, total, stop_after;
} Ticks;

static int count_tick(void *ud, uint64_t work)
{
    Ticks *t = ud;
    t->calls++;
    t->total += work;
    if (work > t->max_gap)
        t->max_gap = work;
    return t->stop_after && t->total >= t->stop_after;
}

static RsImage *noisy_image(RsCtx *ctx, int w, int h)
{
    RsImage *im = rs_image_new(ctx, w, h, NULL);
    for (int y = 0; y < h; y++) {
        uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < w; x++, p += 4) {
            p[0] = (uint8_t)(x / 8 + rng() % 7);
            p[1] = (uint8_t)(y / 8 + rng() % 7);
            p[2] = (uint8_t)((x + y) / 16 + rng() % 5);
            p[3] = 255;
        }
    }
    return im;
}

static void test_stop_stream(void)
{
    RsCtx c;
    rs_ctx_init(&c);
    Ticks t = {0, 0, 0, 1};
    c.tick = count_tick;
    c.tick_ud = &t;
    size_t n = 3u << 20;
    uint8_t *photo = data_of(n, 0);
    Buf b = {0};
    PngZ *z = png_z_new(&c, 6, false, buf_put, &b);
    int rc = png_z_put(z, photo, n);
    CHECK_INT(rc, RS_STOP);
    CHECK_STR(c.err, "stopped");
    CHECK(b.n < 3); /* at most the zlib header: stopped before the first piece */
    png_z_free(z);
    free(photo);
    free(b.d);
}

/* A plain save of a 1500x1000 photo-like image and an optimized save of a
 * 400x300 one report their work in steps of at most about one piece (1
 * MiB), so a limit stops them within one piece's time; a stop leaves no
 * file. */
static void test_tick_spacing(RsCtx *ctx)
{
    for (int effort = 0; effort <= 2; effort += 2) {
        RsImage *im = effort ? noisy_image(ctx, 400, 300) : noisy_image(ctx, 1500, 1000);
        RsCtx c;
        rs_ctx_init(&c);
        Ticks t = {0};
        c.tick = count_tick;
        c.tick_ud = &t;
        PngOptOpts o = {.effort = effort};
        CHECK_INT(png_opt_save(&c, "rt_pngz_gap.png", im, &o, NULL), RS_OK);
        CHECK(t.calls >= 10u);
        CHECK(t.max_gap <= (1u << 20) + 65536);
        unlink("rt_pngz_gap.png");
        /* stopped half way: no file, and not a byte of it left behind */
        Ticks half = {0, 0, 0, t.total / 2};
        c = (RsCtx){0};
        rs_ctx_init(&c);
        c.tick = count_tick;
        c.tick_ud = &half;
        CHECK_INT(png_opt_save(&c, "rt_pngz_stop.png", im, &o, NULL), RS_STOP);
        CHECK(access("rt_pngz_stop.png", F_OK) != 0);
        CHECK(half.total < t.total / 2 + (1u << 20) + 65536);
        rs_image_free(ctx, im);
    }
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_levels(&ctx);
    test_edges(&ctx);
    test_joins(&ctx);
    test_stop_stream();
    test_tick_spacing(&ctx);
    return check_done("rt_pngz");
}
