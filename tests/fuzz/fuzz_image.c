/*
 * fuzz_image: libFuzzer target for the image loaders of runtime/codec/load
 * (PNG through libpng, GIF through giflib, JPEG through libjpeg-turbo).
 * Built three times, as fuzz_png, fuzz_gif and fuzz_jpeg, with FUZZ_FORMAT
 * naming the one format that target feeds (inputs of another format are
 * skipped, so the corpus of each stays on its format).
 *
 * PNG inputs get their chunk CRCs recomputed before loading, so mutations
 * reach the chunk parsers and the decompressor instead of stopping at the
 * CRC check (bad CRCs are covered by tests/malformed). GIF inputs are
 * loaded as a whole animation and as one frame; JPEG inputs with the EXIF
 * orientation applied. The limits are small so that huge headers are
 * refused quickly; a result must respect them.
 */
#include "codec/load.h"
#include "fuzz_rs.h"

#include <string.h>
#include <zlib.h>

#ifndef FUZZ_FORMAT
#error "FUZZ_FORMAT must be IMG_FORMAT_PNG, IMG_FORMAT_GIF or IMG_FORMAT_JPEG"
#endif

enum { MAX_SIDE = 2048, WORK_BUDGET = 20000000 };
#define MAX_BYTES ((size_t)8 << 20)
#define MEM_CAP ((size_t)96 << 20)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static volatile unsigned fuzz_sink;

/* Recompute every chunk CRC of a PNG in place. */
static void fix_crcs(uint8_t *d, size_t n)
{
    size_t p = 8;
    while (p + 12 <= n) {
        uint32_t len = (uint32_t)d[p] << 24 | (uint32_t)d[p + 1] << 16 |
                       (uint32_t)d[p + 2] << 8 | d[p + 3];
        if (len > n - p - 12)
            return;
        uint32_t c = (uint32_t)crc32(0, d + p + 4, len + 4);
        uint8_t *q = d + p + 8 + len;
        q[0] = (uint8_t)(c >> 24);
        q[1] = (uint8_t)(c >> 16);
        q[2] = (uint8_t)(c >> 8);
        q[3] = (uint8_t)c;
        p += 12 + (size_t)len;
    }
}

static void check_image(const FuzzRs *f, const RsImage *im)
{
    if (!im) {
        fuzz_rs_reason(f);
        return;
    }
    if (im->w < 1 || im->h < 1 || im->w > MAX_SIDE || im->h > MAX_SIDE ||
        (size_t)im->w * (size_t)im->h * 4 > MAX_BYTES)
        abort();
    /* touch every pixel: a wrong size or a freed row shows */
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            fuzz_sink += rs_px(im, x, y)[0] ^ rs_px(im, x, y)[3];
}

/* Each load in a fresh context, checked for leaks. */
static void load_all(const uint8_t *d, size_t n, const ImgLoadOpts *o)
{
    FuzzRs f;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    RsImage *im = img_load_mem(&f.ctx, d, n, "fuzz", o);
    check_image(&f, im);
    rs_image_free(&f.ctx, im);
    fuzz_rs_done(&f);
    if (FUZZ_FORMAT != IMG_FORMAT_GIF)
        return;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    ImgAnim *a = img_load_anim_mem(&f.ctx, d, n, "fuzz", o);
    if (a)
        for (int i = 0; i < a->nframes; i++)
            check_image(&f, a->frames[i]);
    else
        fuzz_rs_reason(&f);
    img_anim_free(&f.ctx, a);
    fuzz_rs_done(&f);
    int delay = 0;
    fuzz_rs_init(&f, MEM_CAP, WORK_BUDGET);
    im = img_load_frame_mem(&f.ctx, d, n, "fuzz", 1, &delay, o);
    check_image(&f, im);
    rs_image_free(&f.ctx, im);
    fuzz_rs_done(&f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (img_detect(data, size) != FUZZ_FORMAT)
        return 0;
    uint8_t *copy = malloc(size ? size : 1);
    if (!copy)
        return 0;
    memcpy(copy, data, size);
    if (FUZZ_FORMAT == IMG_FORMAT_PNG)
        fix_crcs(copy, size);
    ImgLoadOpts o = {0};
    o.max_side = MAX_SIDE;
    o.max_bytes = MAX_BYTES;
    o.max_total = 4 * MAX_BYTES;
    o.max_frames = 64;
    o.apply_gamma = size & 1;
    o.exif_orient = true;
    load_all(copy, size, &o);
    free(copy);
    return 0;
}
