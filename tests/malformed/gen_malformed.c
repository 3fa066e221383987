/*
 * gen_malformed: writes the hostile files of tests/malformed.
 *
 *   gen_malformed small DIR   the small files committed in tests/malformed
 *                             (run by hand after a change, then commit them)
 *   gen_malformed big DIR     the big ones, written at test time into the
 *                             build tree (never committed)
 *
 * Every file is described in README.md beside this file, with the error
 * a script gets when it loads it (checked by malformed.sh from the table in
 * expected.txt). The files are built from their format's rules with zlib,
 * giflib and libjpeg, so each one breaks exactly one thing.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gif_lib.h>
#include <jpeglib.h>
#include <zlib.h>

/* {====== Output ======} */

typedef struct Buf {
    uint8_t *p;
    size_t n, cap;
} Buf;

static void put(Buf *b, const void *d, size_t n)
{
    if (n == 0)
        return;
    if (b->n + n > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->n + n)
            cap *= 2;
        uint8_t *p = realloc(b->p, cap);
        if (!p) {
            fprintf(stderr, "gen_malformed: out of memory\n");
            exit(1);
        }
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->n, d, n);
    b->n += n;
}

static void put8(Buf *b, unsigned v)
{
    uint8_t c = (uint8_t)v;
    put(b, &c, 1);
}

static void put16le(Buf *b, unsigned v)
{
    put8(b, v & 0xFF);
    put8(b, v >> 8);
}

static void put32be(Buf *b, uint32_t v)
{
    put8(b, v >> 24);
    put8(b, (v >> 16) & 0xFF);
    put8(b, (v >> 8) & 0xFF);
    put8(b, v & 0xFF);
}

static const char *out_dir;

/* Write n bytes of d to DIR/name. */
static void save(const char *name, const void *d, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", out_dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(d, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "gen_malformed: cannot write %s\n", path);
        exit(1);
    }
}

static void save_text(const char *name, const char *s)
{
    save(name, s, strlen(s));
}

/* {====== PNG ======} */

/* One chunk: length, type, data, CRC of type and data (crc_xor flips bits). */
static void png_chunk(Buf *b, const char *type, const void *d, size_t n, uint32_t crc_xor)
{
    put32be(b, (uint32_t)n);
    put(b, type, 4);
    put(b, d, n);
    uLong c = crc32(0, (const Bytef *)type, 4);
    if (n > 0) /* crc32 with a NULL buffer returns its initial value */
        c = crc32(c, d, (uInt)n);
    put32be(b, (uint32_t)c ^ crc_xor);
}

static void png_ihdr(Buf *b, uint32_t w, uint32_t h, int depth, int ctype)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    put(b, sig, 8);
    Buf d = {0};
    put32be(&d, w);
    put32be(&d, h);
    put8(&d, (unsigned)depth);
    put8(&d, (unsigned)ctype);
    put8(&d, 0);
    put8(&d, 0);
    put8(&d, 0);
    png_chunk(b, "IHDR", d.p, d.n, 0);
    free(d.p);
}

/* IDAT holding raw (filter bytes included), deflated in one go. */
static void png_idat(Buf *b, const uint8_t *raw, size_t n, uint32_t crc_xor)
{
    uLongf zn = compressBound((uLong)n);
    uint8_t *z = malloc(zn);
    if (!z || compress2(z, &zn, raw, (uLong)n, 9) != Z_OK) {
        fprintf(stderr, "gen_malformed: deflate failed\n");
        exit(1);
    }
    png_chunk(b, "IDAT", z, zn, crc_xor);
    free(z);
}

static void png_iend(Buf *b)
{
    png_chunk(b, "IEND", NULL, 0, 0);
}

/* An 8x4 RGB image (filter 0 rows) as a PNG; crc_xor damages the IDAT CRC. */
static void png_rgb_8x4(Buf *b, uint32_t crc_xor)
{
    uint8_t raw[4 * (1 + 8 * 3)];
    for (int y = 0; y < 4; y++) {
        uint8_t *r = raw + y * (1 + 8 * 3);
        r[0] = 0;
        for (int x = 0; x < 8 * 3; x++)
            r[1 + x] = (uint8_t)(x * 10 + y * 40);
    }
    png_ihdr(b, 8, 4, 8, 2);
    png_idat(b, raw, sizeof raw, crc_xor);
    png_iend(b);
}

static void small_png(void)
{
    Buf b = {0};
    png_rgb_8x4(&b, 0);
    save("png_truncated.png", b.p, 60); /* inside the IDAT */
    b.n = 0;
    png_rgb_8x4(&b, 0x1);
    save("png_bad_crc.png", b.p, b.n);

    b.n = 0;
    png_ihdr(&b, 1000000, 1000000, 8, 6);
    png_iend(&b);
    save("png_huge_dims.png", b.p, b.n);

    b.n = 0;
    png_ihdr(&b, 0, 4, 8, 2);
    png_iend(&b);
    save("png_zero_width.png", b.p, b.n);

    /* 4x1 palette image of 2 entries whose pixels use index 5 */
    b.n = 0;
    png_ihdr(&b, 4, 1, 8, 3);
    static const uint8_t pal[6] = {255, 0, 0, 0, 0, 255};
    png_chunk(&b, "PLTE", pal, sizeof pal, 0);
    static const uint8_t prow[5] = {0, 0, 1, 5, 1};
    png_idat(&b, prow, sizeof prow, 0);
    png_iend(&b);
    save("png_palette_index.png", b.p, b.n);

    /* a palette image without PLTE */
    b.n = 0;
    png_ihdr(&b, 4, 1, 8, 3);
    png_idat(&b, prow, sizeof prow, 0);
    png_iend(&b);
    save("png_no_plte.png", b.p, b.n);

    /* IDAT that is not a deflate stream (its CRC is right) */
    b.n = 0;
    png_ihdr(&b, 8, 4, 8, 2);
    static const uint8_t junk[16] = {0x78, 0x9c, 0xff, 0xff, 0xff, 0xff, 0xde, 0xad,
                                     0xbe, 0xef, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55};
    png_chunk(&b, "IDAT", junk, sizeof junk, 0);
    png_iend(&b);
    save("png_bad_zlib.png", b.p, b.n);

    /* IDAT with 2 of the 4 rows */
    b.n = 0;
    png_ihdr(&b, 8, 4, 8, 2);
    uint8_t half[2 * 25] = {0};
    png_idat(&b, half, sizeof half, 0);
    png_iend(&b);
    save("png_short_idat.png", b.p, b.n);

    /* an unknown filter type on the first row */
    b.n = 0;
    png_ihdr(&b, 2, 1, 8, 0);
    static const uint8_t frow[3] = {9, 1, 2};
    png_idat(&b, frow, sizeof frow, 0);
    png_iend(&b);
    save("png_bad_filter.png", b.p, b.n);
    free(b.p);
}

/* {====== GIF ======} */

/* LZW bit writer: codes least significant bit first, in sub-blocks. */
typedef struct Lzw {
    Buf data;      /* packed bytes, before sub-blocking */
    uint32_t acc;  /* pending bits */
    int nacc;
} Lzw;

static void lzw_code(Lzw *z, unsigned code, int bits)
{
    z->acc |= (uint32_t)code << z->nacc;
    z->nacc += bits;
    while (z->nacc >= 8) {
        put8(&z->data, z->acc & 0xFF);
        z->acc >>= 8;
        z->nacc -= 8;
    }
}

/* Minimum code size, then the bytes in sub-blocks of at most 255, then 0. */
static void lzw_flush(Buf *b, Lzw *z, int min_size)
{
    if (z->nacc > 0)
        lzw_code(z, 0, 8 - z->nacc);
    put8(b, (unsigned)min_size);
    for (size_t i = 0; i < z->data.n; i += 255) {
        size_t k = z->data.n - i < 255 ? z->data.n - i : 255;
        put8(b, (unsigned)k);
        put(b, z->data.p + i, k);
    }
    put8(b, 0);
    free(z->data.p);
}

/* Pixels as LZW with minimum code size 2 (codes of 3 bits) and a clear code
 * before every second pixel, so the code table never grows: any index 0..3
 * can be written, whatever the colour table holds. */
static void gif_pixels(Buf *b, const uint8_t *px, int n)
{
    Lzw z = {0};
    for (int i = 0; i < n; i++) {
        if (i % 2 == 0)
            lzw_code(&z, 4, 3); /* clear */
        lzw_code(&z, px[i], 3);
    }
    lzw_code(&z, 5, 3); /* end of information */
    lzw_flush(b, &z, 2);
}

/* Header and logical screen with a global table of 2^(gct_bits) colours
 * (gct_bits 0: none). */
static void gif_screen(Buf *b, unsigned w, unsigned h, int gct_bits)
{
    put(b, "GIF89a", 6);
    put16le(b, w);
    put16le(b, h);
    put8(b, gct_bits ? 0x80u | (unsigned)(gct_bits - 1) : 0);
    put8(b, 0);
    put8(b, 0);
    for (int i = 0; i < (gct_bits ? 1 << gct_bits : 0); i++) {
        put8(b, i & 1 ? 255 : 0);
        put8(b, i & 2 ? 255 : 0);
        put8(b, 128);
    }
}

static void gif_frame_desc(Buf *b, unsigned x, unsigned y, unsigned w, unsigned h)
{
    put8(b, 0x2C);
    put16le(b, x);
    put16le(b, y);
    put16le(b, w);
    put16le(b, h);
    put8(b, 0);
}

/* A GIF of one frame: a sw x sh screen with a table of 2^gct colours (0:
 * none), a w x h frame at (x, y) holding the first npx pixels of px; only
 * its first `cut` bytes are written when cut > 0. */
static void gif_one(const char *name, unsigned sw, unsigned sh, int gct, unsigned x, unsigned y,
                    unsigned w, unsigned h, int npx, size_t cut)
{
    static const uint8_t px[16] = {0, 1, 0, 1, 1, 0, 1, 0, 0, 1, 0, 1, 1, 0, 1, 3};
    Buf b = {0};
    gif_screen(&b, sw, sh, gct);
    if (npx >= 0) {
        gif_frame_desc(&b, x, y, w, h);
        gif_pixels(&b, px, npx);
    }
    put8(&b, 0x3B);
    save(name, b.p, cut ? cut : b.n);
    free(b.p);
}

static void small_gif(void)
{
    /* a 2-colour table; the last pixel uses index 3 */
    gif_one("gif_palette_index.gif", 4, 4, 1, 0, 0, 4, 4, 16, 0);
    gif_one("gif_truncated.gif", 4, 4, 1, 0, 0, 4, 4, 16, 30);
    gif_one("gif_zero_height.gif", 4, 4, 1, 0, 0, 4, 0, 0, 0);
    gif_one("gif_outside_screen.gif", 4, 4, 1, 3, 2, 4, 4, 16, 0);
    gif_one("gif_no_colour_table.gif", 4, 4, 0, 0, 0, 4, 4, 15, 0);
    gif_one("gif_huge_screen.gif", 65535, 65535, 1, 0, 0, 0, 0, -1, 0);
    gif_one("gif_no_frames.gif", 4, 4, 1, 0, 0, 0, 0, -1, 0);

    /* codes that name table entries that do not exist yet */
    Buf b = {0};
    gif_screen(&b, 4, 4, 1);
    gif_frame_desc(&b, 0, 0, 4, 4);
    Lzw z = {0};
    lzw_code(&z, 4, 3);
    for (int i = 0; i < 12; i++)
        lzw_code(&z, 7, 3);
    lzw_code(&z, 5, 3);
    lzw_flush(&b, &z, 2);
    put8(&b, 0x3B);
    save("gif_lzw_garbage.gif", b.p, b.n);
    free(b.p);
}

/* {====== JPEG ======} */

/* A w x h JPEG of one gray level (baseline or progressive) in memory. */
static void jpeg_gray(Buf *b, int w, int h, int progressive)
{
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr err;
    c.err = jpeg_std_error(&err);
    jpeg_create_compress(&c);
    unsigned char *mem = NULL;
    unsigned long n = 0;
    jpeg_mem_dest(&c, &mem, &n);
    c.image_width = (JDIMENSION)w;
    c.image_height = (JDIMENSION)h;
    c.input_components = 1;
    c.in_color_space = JCS_GRAYSCALE;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 90, TRUE);
    if (progressive)
        jpeg_simple_progression(&c);
    jpeg_start_compress(&c, TRUE);
    JSAMPLE *row = malloc((size_t)w);
    memset(row, 128, (size_t)w);
    while (c.next_scanline < c.image_height)
        jpeg_write_scanlines(&c, &row, 1);
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    free(row);
    b->n = 0;
    put(b, mem, n);
    free(mem);
}

/* Where the marker at or after *pos is (0xFF then a byte that is neither 0,
 * 0xFF nor a restart marker); returns its offset, or n. */
static size_t next_marker(const Buf *b, size_t pos)
{
    for (size_t i = pos; i + 1 < b->n; i++)
        if (b->p[i] == 0xFF && b->p[i + 1] != 0 && b->p[i + 1] != 0xFF &&
            (b->p[i + 1] < 0xD0 || b->p[i + 1] > 0xD7))
            return i;
    return b->n;
}

/* Copy the JPEG with scan number k (0-based: its SOS segment and entropy
 * data) written `times` times in a row. */
static void jpeg_repeat_scan(const Buf *in, int k, int times, Buf *out)
{
    size_t pos = 2, start = 0, end = 0;
    int scan = -1;
    while (pos < in->n) {
        size_t m = next_marker(in, pos);
        if (m + 3 >= in->n)
            break;
        size_t len = (size_t)in->p[m + 2] << 8 | in->p[m + 3];
        if (in->p[m + 1] == 0xDA && ++scan == k) {
            start = m;
            end = next_marker(in, m + 2 + len);
            break;
        }
        pos = m + 2 + len;
    }
    if (!end) {
        fprintf(stderr, "gen_malformed: the JPEG has no scan %d\n", k);
        exit(1);
    }
    out->n = 0;
    put(out, in->p, start);
    for (int i = 0; i < times; i++)
        put(out, in->p + start, end - start);
    put(out, in->p + end, in->n - end);
}

static void small_jpeg(void)
{
    Buf b = {0};
    jpeg_gray(&b, 16, 16, 0);
    save("jpeg_truncated.jpg", b.p, b.n - 40);
    /* the frame header says 0 x 16 */
    Buf z = {0};
    put(&z, b.p, b.n);
    for (size_t i = 2; i + 8 < z.n; i++)
        if (z.p[i] == 0xFF && z.p[i + 1] == 0xC0) {
            z.p[i + 7] = 0;
            z.p[i + 8] = 0;
            break;
        }
    save("jpeg_zero_width.jpg", z.p, z.n);
    for (size_t i = 2; i + 8 < z.n; i++)
        if (z.p[i] == 0xFF && z.p[i + 1] == 0xC0) {
            z.p[i + 5] = 0xFF; /* height 65500 */
            z.p[i + 6] = 0xDC;
            z.p[i + 7] = 0xFF; /* width 65500 */
            z.p[i + 8] = 0xDC;
            break;
        }
    save("jpeg_huge_dims.jpg", z.p, z.n);
    /* the quantisation tables removed: a scan that names a missing table */
    z.n = 0;
    for (size_t i = 0; i < b.n;) {
        if (i + 3 < b.n && b.p[i] == 0xFF && b.p[i + 1] == 0xDB) {
            i += 2 + ((size_t)b.p[i + 2] << 8 | b.p[i + 3]);
            continue;
        }
        put8(&z, b.p[i++]);
    }
    save("jpeg_no_tables.jpg", z.p, z.n);
    free(z.p);
    free(b.p);
}

/* {====== OBJ and fonts ======} */

static void small_obj_font(void)
{
    save_text("obj_bad_index.obj", "# a face naming vertex 9 of 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    save_text("obj_negative_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
    save_text("obj_zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
    save_text("obj_nan_vertex.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    save_text("obj_inf_vertex.obj", "v 0 0 0\nv 1 1e999 0\nv 0 1 0\nf 1 2 3\n");
    save_text("obj_huge_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
    save_text("obj_bad_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
    save_text("obj_two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
    save("obj_nul_byte.obj", "v 0 0 0\nv 1\0 0 0\n", 17);
    save_text("font_text.ttf", "this is not a font\n");
    save("font_empty.ttf", "", 0);
    /* an sfnt header that promises 9 tables and has none */
    static const uint8_t sfnt[12] = {0, 1, 0, 0, 0, 9, 0, 0x80, 0, 3, 0, 0x10};
    save("font_no_tables.ttf", sfnt, sizeof sfnt);
}

/* {====== Big files, written at test time ======} */

/* A progressive gray JPEG of w x h whose scan k is written `times` times.
 * In libjpeg's simple progression of a gray image scan 0 is the first DC
 * scan (quick to decode) and scan 5 the last AC refinement (the slowest
 * kind: every coefficient of every block is visited). */
static void big_jpeg(const char *name, int w, int h, int k, int times)
{
    Buf b = {0}, z = {0};
    jpeg_gray(&b, w, h, 1);
    jpeg_repeat_scan(&b, k, times, &z);
    save(name, z.p, z.n);
    free(b.p);
    free(z.p);
}

/* An 8-bit gray PNG of w x h, every row zero: a few KB that decode to w*h*4. */
static void big_png(const char *name, uint32_t w, uint32_t h)
{
    Buf b = {0};
    png_ihdr(&b, w, h, 8, 0);
    z_stream zs;
    memset(&zs, 0, sizeof zs);
    if (deflateInit(&zs, 9) != Z_OK)
        exit(1);
    uint8_t *row = calloc(1, (size_t)w + 1);
    Buf z = {0};
    uint8_t out[65536];
    for (uint32_t y = 0; y <= h; y++) {
        zs.next_in = row;
        zs.avail_in = y < h ? w + 1 : 0;
        int flush = y < h ? Z_NO_FLUSH : Z_FINISH;
        do {
            zs.next_out = out;
            zs.avail_out = sizeof out;
            deflate(&zs, flush);
            put(&z, out, sizeof out - zs.avail_out);
        } while (zs.avail_out == 0);
    }
    deflateEnd(&zs);
    png_chunk(&b, "IDAT", z.p, z.n, 0);
    png_iend(&b);
    save(name, b.p, b.n);
    free(row);
    free(z.p);
    free(b.p);
}

/* A w x h RGB PNG of noise (so it stays far larger than the loader's 64 KiB
 * reads): cut after `cut` bytes (0 = whole), or with its IDAT's CRC wrong. */
static void big_png_noise(const char *name, uint32_t w, uint32_t h, size_t cut,
                          uint32_t crc_xor)
{
    size_t n = ((size_t)w * 3 + 1) * h;
    uint8_t *raw = malloc(n);
    if (!raw)
        exit(1);
    uint32_t s = 12345;
    for (size_t i = 0; i < n; i++) {
        s = s * 1103515245u + 12345u;
        raw[i] = i % ((size_t)w * 3 + 1) == 0 ? 0 : (uint8_t)(s >> 24);
    }
    Buf b = {0};
    png_ihdr(&b, w, h, 8, 2);
    png_idat(&b, raw, n, crc_xor);
    png_iend(&b);
    save(name, b.p, cut && cut < b.n ? cut : b.n);
    free(raw);
    free(b.p);
}

static int gif_write_cb(GifFileType *g, const GifByteType *d, int n)
{
    put(g->UserData, d, (size_t)n);
    return n;
}

/* A GIF of `frames` full-screen w x h frames of one colour: giflib
 * compresses one frame, whose record is then written `frames` times. */
static void big_gif(const char *name, int w, int h, int frames)
{
    Buf b = {0};
    int err;
    GifFileType *g = EGifOpen(&b, gif_write_cb, &err);
    GifColorType cols[2] = {{255, 0, 0}, {0, 0, 255}};
    ColorMapObject *cm = GifMakeMapObject(2, cols);
    EGifSetGifVersion(g, true);
    EGifPutScreenDesc(g, w, h, 1, 0, cm);
    size_t start = b.n;
    EGifPutImageDesc(g, 0, 0, w, h, false, NULL);
    GifPixelType *row = calloc(1, (size_t)w);
    for (int y = 0; y < h; y++)
        EGifPutLine(g, row, w);
    size_t end = b.n;
    EGifCloseFile(g, &err);
    GifFreeMapObject(cm);
    Buf out = {0};
    put(&out, b.p, end);
    for (int i = 1; i < frames; i++)
        put(&out, b.p + start, end - start);
    put8(&out, 0x3B);
    save(name, out.p, out.n);
    free(row);
    free(b.p);
    free(out.p);
}

/* faces triangles over 3 vertices: "f 1 2 3" lines. */
static void big_obj(const char *name, long faces)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", out_dir, name);
    FILE *f = fopen(path, "w");
    if (!f)
        exit(1);
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\n", f);
    for (long i = 0; i < faces; i++)
        fputs("f 1 2 3\n", f);
    if (fclose(f) != 0)
        exit(1);
}

static void big(void)
{
    big_jpeg("big_jpeg_2000_scans.jpg", 64, 64, 0, 2000);
    big_jpeg("big_jpeg_slow_scans.jpg", 4096, 4096, 5, 499);
    big_png("big_png_8192.png", 8192, 8192);
    big_png_noise("big_png_cut.png", 300, 300, 150000, 0);
    big_png_noise("big_png_crc.png", 300, 300, 0, 1);
    big_gif("big_gif_frames.gif", 2048, 2048, 300);
    big_obj("big_obj_faces.obj", 4000001);
}

int main(int argc, char **argv)
{
    if (argc != 3 || (strcmp(argv[1], "small") != 0 && strcmp(argv[1], "big") != 0)) {
        fprintf(stderr, "usage: gen_malformed small|big DIR\n");
        return 64;
    }
    out_dir = argv[2];
    if (strcmp(argv[1], "small") == 0) {
        small_png();
        small_gif();
        small_jpeg();
        small_obj_font();
    } else {
        big();
    }
    return 0;
}
