/*
 * fuzz_compare: libFuzzer target for the image comparison of
 * runtime/image/compare (cmp_images, the animation totals, cmp_mems and
 * cmp_passes).
 *
 * An input is a 16-byte header of options and sizes, then pixel bytes:
 *
 *   0      flags: 1 include_aa, 2 region, 4 mask, 8 colour, 16 ssim,
 *          32 difference image, 64 "files" (below), 128 views (A and B are
 *          sub-rectangles of larger images, so rows have a wider stride)
 *   1      threshold (n / 255; 255 also tries a value out of range)
 *   2      shift (n % 20: a few values past CMP_MAX_SHIFT, which must fail)
 *   3..6   the region x, y (signed), w, h
 *   7..10  the colour RGBA
 *   11..14 A's and B's sizes, 1..48 each (same as A's when bit 0 of byte 15)
 *   15     bit 0: B the size of A; bits 1..7: the palette's seed
 *
 * A is decoded from the bytes that follow, one byte a pixel: a palette
 * colour (four flat colours, as drawings have) or a blend of two of them
 * (anti-aliased edges). B starts as a copy of A where the sizes agree and
 * takes the next bytes as edits (0 keeps A's pixel), so most pairs are
 * nearly alike, as graded pictures are. The mask follows the same way.
 *
 * With the "files" flag the rest of the input instead holds two image files
 * (a 2-byte length, the first file, then the second), compared frame by
 * frame through cmp_mems as `gfxlab compare` does.
 *
 * Every figure must be consistent: counts within the compared pixels, the
 * bounding box inside the image, PSNR infinite exactly when nothing
 * changed, SSIM within -1..1, the difference image the size of A, and an
 * image compared with itself exact. Memory is capped and checked for leaks,
 * work is budgeted (fuzz_rs).
 */
#include "fuzz_rs.h"
#include "image/compare.h"

#include <math.h>
#include <string.h>

enum { HEADER = 16, MAX_SIDE = 48, WORK_BUDGET = 50000000 };
#define MEM_CAP ((size_t)64 << 20)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct Bytes {
    const uint8_t *p;
    size_t n, at;
} Bytes;

static uint8_t next_byte(Bytes *b)
{
    if (b->at >= b->n)
        return 0;
    return b->p[b->at++];
}

static void check(bool ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz: %s\n", what);
        abort();
    }
}

/* One pixel from one byte: 0x80.. a palette colour, below a blend of two. */
static void decode_px(uint8_t v, const uint8_t pal[4][4], uint8_t *out)
{
    if (v & 0x80) {
        memcpy(out, pal[v & 3], 4);
        return;
    }
    const uint8_t *p = pal[v & 3], *q = pal[(v >> 2) & 3];
    int t = (v >> 4) & 7; /* 0..7 of 8 */
    for (int c = 0; c < 4; c++)
        out[c] = (uint8_t)((p[c] * (8 - t) + q[c] * t) / 8);
}

/* A w x h image, a view into a larger one when `view` (parent in *parent). */
static RsImage *make_image(FuzzRs *f, int w, int h, bool view, RsImage **parent)
{
    *parent = NULL;
    if (!view)
        return rs_image_new(&f->ctx, w, h, NULL);
    *parent = rs_image_new(&f->ctx, w + 3, h + 2, (const uint8_t[4]){9, 8, 7, 6});
    if (!*parent)
        return NULL;
    return rs_image_view(&f->ctx, *parent, 2, 1, w, h);
}

static void check_result(const RsImage *a, const CmpOpts *o, const CmpResult *r)
{
    if (!r->same_size)
        return;
    check(r->pixels >= 0 && r->pixels <= (int64_t)a->w * a->h, "compared pixels out of range");
    check(r->changed >= 0 && r->changed <= r->pixels, "changed pixels out of range");
    check(r->differing >= 0 && r->antialiased >= 0 && r->shifted >= 0, "negative counts");
    if (!o->has_color)
        check(r->differing + r->antialiased + r->shifted <= r->changed,
              "more differing pixels than changed ones");
    check(r->exact == (r->changed == 0), "exact disagrees with the changed count");
    if (r->changed == 0)
        check(r->differing == 0 && r->diff == NULL && isinf(r->psnr) && r->mse == 0,
              "identical pixels with differences");
    else
        check(isfinite(r->psnr) || r->mse == 0, "PSNR not finite for changed pixels");
    for (int c = 0; c < 4; c++)
        check(r->mae[c] >= 0 && r->mae[c] <= 255, "MAE out of range");
    check(r->max_delta >= 0 && r->max_delta <= 255, "max_delta out of range");
    check(!(r->ssim < -1.0000001 || r->ssim > 1.0000001) && !isnan(r->ssim), "SSIM out of range");
    check(!(r->ssim_min < -1.0000001 || r->ssim_min > r->ssim + 1e-9) && !isnan(r->ssim_min),
          "SSIM minimum out of range");
    if (r->bw > 0)
        check(r->bx >= 0 && r->by >= 0 && r->bh > 0 && r->bx + r->bw <= a->w &&
                  r->by + r->bh <= a->h,
              "bounding box outside the image");
    else
        check(r->differing == 0 || o->include_aa, "differing pixels without a bounding box");
    if (r->diff)
        check(r->diff->w == a->w && r->diff->h == a->h, "difference image of another size");
    check(!o->want_diff || r->changed == 0 || r->diff, "no difference image");
}

static void compare_files(const uint8_t *d, size_t n, const CmpOpts *o)
{
    if (n < 2)
        return;
    size_t la = (size_t)d[0] << 8 | d[1];
    d += 2, n -= 2;
    if (la > n)
        la = n;
    FuzzRs f;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    CmpAnim an;
    int rc = cmp_mems(&f.ctx, d, la, "a", d + la, n - la, "b", o, &an);
    if (rc == RS_OK) {
        check(an.frames_a >= 1 && an.frames_b >= 1, "an animation without frames");
        check(an.first_bad < (an.frames_a > an.frames_b ? an.frames_a : an.frames_b),
              "first bad frame out of range");
        CmpLimits l;
        cmp_limits_init(&l);
        char why[200];
        if (!cmp_passes(&an, &l, why, sizeof why))
            check(why[0] != 0, "a failed comparison without a reason");
        cmp_anim_free(&f.ctx, &an);
    } else if (rc == RS_ERR) {
        fuzz_rs_reason(&f);
    }
    fuzz_rs_done(&f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < HEADER)
        return 0;
    uint8_t fl = data[0];
    CmpOpts o;
    cmp_opts_init(&o);
    o.threshold = data[1] == 255 ? 1.5 : data[1] / 255.0;
    o.shift = data[2] % 20;
    o.include_aa = fl & 1;
    o.has_region = fl & 2;
    o.rx = (int8_t)data[3], o.ry = (int8_t)data[4], o.rw = data[5] % 64, o.rh = data[6] % 64;
    o.has_color = fl & 8;
    memcpy(o.color, data + 7, 4);
    o.want_ssim = fl & 16;
    o.want_diff = fl & 32;
    if (fl & 64) {
        compare_files(data + HEADER, size - HEADER, &o);
        return 0;
    }
    bool view = fl & 128;
    int wa = 1 + data[11] % MAX_SIDE, ha = 1 + data[12] % MAX_SIDE;
    int wb = 1 + data[13] % MAX_SIDE, hb = 1 + data[14] % MAX_SIDE;
    if (data[15] & 1)
        wb = wa, hb = ha;
    uint8_t pal[4][4];
    uint32_t seed = data[15] >> 1;
    for (int i = 0; i < 4; i++)
        for (int c = 0; c < 4; c++) {
            seed = seed * 1103515245u + 12345u;
            pal[i][c] = c == 3 ? (i == 0 || (seed >> 20) & 3 ? 255 : (uint8_t)(seed >> 24))
                               : (uint8_t)(seed >> 16);
        }

    FuzzRs f;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    Bytes in = {data + HEADER, size - HEADER, 0};
    RsImage *pa, *pb;
    RsImage *a = make_image(&f, wa, ha, view, &pa), *b = make_image(&f, wb, hb, view, &pb);
    RsImage *mask = NULL;
    check(a && b, "cannot make the images");
    for (int y = 0; y < ha; y++)
        for (int x = 0; x < wa; x++)
            decode_px(next_byte(&in), pal, rs_px(a, x, y));
    for (int y = 0; y < hb; y++)
        for (int x = 0; x < wb; x++) {
            uint8_t v = next_byte(&in);
            if (v == 0 && x < wa && y < ha)
                memcpy(rs_px(b, x, y), rs_px(a, x, y), 4);
            else
                decode_px(v, pal, rs_px(b, x, y));
        }
    if (fl & 4) {
        /* a mask of A's size, or now and then of another size (must fail) */
        bool wrong = in.at < in.n && (in.p[in.at] & 0x7f) == 0x7f;
        mask = rs_image_new(&f.ctx, wa + wrong, ha, NULL);
        check(mask != NULL, "cannot make the mask");
        for (int y = 0; y < mask->h; y++)
            for (int x = 0; x < mask->w; x++)
                decode_px(next_byte(&in), pal, rs_px(mask, x, y));
        o.mask = mask;
    }

    CmpResult r;
    int rc = cmp_images(&f.ctx, a, b, &o, &r);
    if (rc == RS_OK) {
        check_result(a, &o, &r);
        rs_image_free(&f.ctx, r.diff);
    } else if (rc == RS_ERR) {
        fuzz_rs_reason(&f);
    }

    /* an image compared with itself is exact, whatever the options */
    if (rc == RS_OK && r.same_size) {
        f.work = 0;
        rc = cmp_images(&f.ctx, a, a, &o, &r);
        check(rc != RS_ERR, "options accepted once and refused the second time");
        if (rc == RS_OK) {
            check(r.exact && r.changed == 0 && r.differing == 0 && r.diff == NULL &&
                      (!o.want_ssim || r.ssim == 1),
                  "an image differs from itself");
            check_result(a, &o, &r);
        }
    }

    /* the same pair as a two-frame animation with one delay changed */
    CmpAnim an;
    cmp_anim_init(&an);
    f.work = 0;
    rc = cmp_anim_frame(&f.ctx, &an, a, 10, b, 10, &o);
    if (rc == RS_OK)
        rc = cmp_anim_frame(&f.ctx, &an, b, 10, size & 1 ? a : NULL, 20, &o);
    if (rc == RS_ERR)
        fuzz_rs_reason(&f);
    if (rc == RS_OK) {
        cmp_anim_end(&an);
        check(an.frames_a == 2 && an.frames_b == 1 + (int)(size & 1), "frames miscounted");
        check(an.total.psnr >= 0 || isinf(an.total.psnr) || an.total.mse > 0, "bad total PSNR");
        CmpLimits l;
        cmp_limits_init(&l);
        l.max_diff_ratio = 0.5, l.min_psnr = 20, l.min_ssim = 0.5, l.max_mae = 10;
        char why[200];
        check(!cmp_passes(&an, &l, why, sizeof why) && why[0], "differing delays passed");
    }
    cmp_anim_free(&f.ctx, &an);

    rs_image_free(&f.ctx, mask);
    rs_image_free(&f.ctx, a);
    rs_image_free(&f.ctx, b);
    rs_image_free(&f.ctx, pa);
    rs_image_free(&f.ctx, pb);
    fuzz_rs_done(&f);
    return 0;
}
