/* png_io: deterministic, atomic PNG writing through libpng. */
#include "png_io.h"

#include <errno.h>
#include <libdeflate.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

/* {====== One zlib stream in bounded pieces ======} */

/* How each level compresses: the libdeflate level for smooth and for noisy
 * pieces of 8-bit samples, what packed samples (palette indices, gray of 1,
 * 2 or 4 bits) get (Z_ZLIB9: zlib at level 9, one stream), and the piece
 * size. */
#define Z_ZLIB9 (-9)

typedef struct ZLevel {
    int smooth, noisy, packed;
    size_t piece;
} ZLevel;

static const ZLevel z_levels[10] = {
    {0, 0, 0, 1u << 20},        {1, 1, 1, 1u << 20},       {2, 2, 2, 1u << 20},
    {3, 3, 3, 1u << 20},        {4, 4, 4, 1u << 20},       {5, 5, 5, 1u << 20},
    {7, 10, Z_ZLIB9, 1u << 20}, {8, 10, Z_ZLIB9, 1u << 20}, {9, 11, Z_ZLIB9, 1u << 20},
    {12, 12, 12, 1u << 18},
};

/* CPU seconds per input byte of a piece at each libdeflate level, a guess on
 * the slow side of a 2020s core (noise at level 10 runs at about 10 MB/s)
 * until a stream has measured its own: used only to stop before a piece
 * that would pass a time limit, never for the bytes. */
static const double z_guess_rate[13] = {2e-9, 5e-9, 5e-9, 5e-9, 1e-8, 1e-8, 2e-8,
                                        3e-8, 4e-8, 5e-8, 1e-7, 1.2e-7, 2e-7};

struct PngZ {
    RsCtx *ctx;
    PngSinkFn sink;
    void *ud;
    ZLevel lv;
    bool zlib;         /* one zlib stream (packed samples at Z_ZLIB9) */
    z_stream def;      /* that stream */
    bool def_ready;
    struct libdeflate_compressor *c[2]; /* smooth, noisy (NULL until needed) */
    double rate[2];    /* CPU seconds per input byte of each (z_guess_rate, then measured) */
    uint8_t *in;       /* the piece being filled */
    size_t nin;
    uint8_t *out;      /* its compressed form */
    size_t cap_out;
    uint8_t *scratch;  /* inflate's output while looking for the last block */
    z_stream inf;      /* raw inflate, to find where a piece's last block starts */
    bool inf_ready;
    bool header_sent;
    uint32_t adler;
};

static voidpf pz_alloc(voidpf op, uInt items, uInt size)
{
    return rs_calloc(op, items, size);
}

static void pz_free(voidpf op, voidpf p)
{
    rs_free(op, p);
}

PngZ *png_z_new(RsCtx *ctx, int level, bool packed, PngSinkFn sink, void *ud)
{
    PngZ *z = rs_calloc(ctx, 1, sizeof *z);
    if (!z)
        return NULL;
    z->ctx = ctx;
    z->sink = sink;
    z->ud = ud;
    z->lv = z_levels[level < 0 ? 0 : level > 9 ? 9 : level];
    if (packed)
        z->lv.smooth = z->lv.noisy = z->lv.packed;
    z->zlib = z->lv.smooth == Z_ZLIB9;
    if (!z->zlib) {
        z->rate[0] = z_guess_rate[z->lv.smooth];
        z->rate[1] = z_guess_rate[z->lv.noisy];
    }
    z->adler = 1;
    z->in = rs_malloc(ctx, z->lv.piece);
    z->cap_out = libdeflate_deflate_compress_bound(NULL, z->lv.piece) + 16;
    z->out = rs_malloc(ctx, z->cap_out);
    z->scratch = z->zlib ? NULL : rs_malloc(ctx, z->lv.piece);
    if (!z->in || !z->out || (!z->zlib && !z->scratch)) {
        png_z_free(z);
        return NULL;
    }
    if (z->zlib) {
        z->def.zalloc = pz_alloc;
        z->def.zfree = pz_free;
        z->def.opaque = ctx;
        if (deflateInit2(&z->def, 9, Z_DEFLATED, 15, 9, Z_DEFAULT_STRATEGY) != Z_OK) {
            rs_fail(ctx, "out of memory");
            png_z_free(z);
            return NULL;
        }
        z->def_ready = true;
    }
    return z;
}

void png_z_free(PngZ *z)
{
    if (!z)
        return;
    for (int i = 0; i < 2; i++)
        if (z->c[i])
            libdeflate_free_compressor(z->c[i]);
    if (z->inf_ready)
        inflateEnd(&z->inf);
    if (z->def_ready)
        deflateEnd(&z->def);
    rs_free(z->ctx, z->in);
    rs_free(z->ctx, z->out);
    rs_free(z->ctx, z->scratch);
    rs_free(z->ctx, z);
}

/* The zlib stream: compress the piece in steps of Z_STEP bytes (a tick
 * between steps), sending the output as it fills. */
#define Z_STEP ((size_t)1 << 16)

static int z_deflate(PngZ *z, bool last)
{
    size_t done = 0;
    for (;;) {
        size_t k = z->nin - done < Z_STEP ? z->nin - done : Z_STEP;
        bool end = last && done + k == z->nin;
        if (rs_tick(z->ctx, k) != RS_OK)
            return RS_STOP;
        z->def.next_in = z->in + done;
        z->def.avail_in = (uInt)k;
        done += k;
        int zr;
        do {
            z->def.next_out = z->out;
            z->def.avail_out = (uInt)z->cap_out;
            zr = deflate(&z->def, end ? Z_FINISH : Z_NO_FLUSH);
            size_t n = z->cap_out - z->def.avail_out;
            if (zr == Z_STREAM_ERROR)
                return rs_fail(z->ctx, "PNG encoding failed (zlib)");
            int rc = n ? z->sink(z->ud, z->out, n) : RS_OK;
            if (rc != RS_OK)
                return rc;
        } while (z->def.avail_out == 0 || (end && zr != Z_STREAM_END));
        if (done == z->nin)
            break;
    }
    z->nin = 0;
    return RS_OK;
}

/* log2(x) in 16.16 fixed point for x >= 1, integers only. */
static uint64_t z_log2(uint32_t x)
{
    int ip = 31;
    while (!(x >> ip))
        ip--;
    uint64_t v = (uint64_t)x << (30 - ip), r = (uint64_t)ip << 16;
    for (int i = 15; i >= 0; i--) {
        v = (v * v) >> 30;
        if (v >= (2ull << 30)) {
            v >>= 1;
            r |= 1ull << i;
        }
    }
    return r;
}

/* Does the piece look like noise: an order-0 entropy of 3 bits per byte or
 * more (n log n - sum c log c >= 3n)? */
static bool z_noisy(const uint8_t *d, size_t n)
{
    if (n == 0)
        return false;
    uint32_t h[4][256] = {{0}};
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        h[0][d[i]]++;
        h[1][d[i + 1]]++;
        h[2][d[i + 2]]++;
        h[3][d[i + 3]]++;
    }
    for (; i < n; i++)
        h[0][d[i]]++;
    uint64_t s = 0;
    for (int v = 0; v < 256; v++) {
        uint32_t c = h[0][v] + h[1][v] + h[2][v] + h[3][v];
        if (c > 1)
            s += c * z_log2(c);
    }
    return (uint64_t)n * z_log2((uint32_t)n) - s >= ((uint64_t)3 * n) << 16;
}

/* Bit positions in the raw deflate stream d[0..n) where its last block
 * starts and where it ends, found by inflating it block by block. */
static int z_last_block(PngZ *z, const uint8_t *d, size_t n, uint64_t *start, uint64_t *end)
{
    if (!z->inf_ready) {
        z->inf.zalloc = pz_alloc;
        z->inf.zfree = pz_free;
        z->inf.opaque = z->ctx;
        if (inflateInit2(&z->inf, -15) != Z_OK)
            return rs_fail(z->ctx, "out of memory");
        z->inf_ready = true;
    } else if (inflateReset(&z->inf) != Z_OK) {
        return rs_fail(z->ctx, "PNG encoding failed (inflate)");
    }
    z->inf.next_in = (Bytef *)d;
    z->inf.avail_in = (uInt)n;
    *start = 0;
    for (;;) {
        z->inf.next_out = z->scratch;
        z->inf.avail_out = (uInt)z->lv.piece;
        int rc = inflate(&z->inf, Z_BLOCK), dt = z->inf.data_type;
        uint64_t at = (uint64_t)z->inf.total_in * 8 - (uint64_t)(dt & 7);
        if (rc == Z_MEM_ERROR) /* its window, allocated on the first call */
            return rs_fail(z->ctx, "out of memory");
        if (rc != Z_OK)
            return rs_fail(z->ctx, "PNG encoding failed (a piece does not inflate)");
        if ((dt & 128) && (dt & 64)) { /* just after the last block's end code */
            *end = at;
            return RS_OK;
        }
        if (dt & 128) /* between two blocks */
            *start = at;
    }
}

/* Compress the filled piece and send it; a piece that is not the last gets
 * its final flag cleared and an empty stored block appended. */
static int z_flush(PngZ *z, bool last)
{
    if (z->zlib)
        return z_deflate(z, last);
    if (!z->header_sent) {
        int fl = z->lv.smooth <= 1 ? 0x01 : z->lv.smooth < 6 ? 0x5E : z->lv.smooth < 9 ? 0x9C : 0xDA;
        uint8_t hdr[2] = {0x78, (uint8_t)fl};
        int rc = z->sink(z->ud, hdr, 2);
        if (rc != RS_OK)
            return rc;
        z->header_sent = true;
    }
    int k = z->lv.noisy != z->lv.smooth && z_noisy(z->in, z->nin) ? 1 : 0;
    /* a piece cannot stop part way (a tenth of a second at the slow levels):
     * stop before one that would pass a time limit */
    rs_count(z->ctx, z->nin);
    if (rs_check_ahead(z->ctx, z->rate[k] * (double)z->nin) != RS_OK)
        return RS_STOP;
    if (!z->c[k] && !(z->c[k] = libdeflate_alloc_compressor(k ? z->lv.noisy : z->lv.smooth)))
        return rs_fail(z->ctx, "out of memory");
    z->adler = libdeflate_adler32(z->adler, z->in, z->nin);
    double t0 = z->ctx->max_cpu > 0 || z->ctx->max_wall > 0 ? rs_clock_cpu() : -1;
    size_t n = libdeflate_deflate_compress(z->c[k], z->in, z->nin, z->out, z->cap_out - 8);
    if (t0 >= 0 && z->nin >= 4096)
        z->rate[k] = (rs_clock_cpu() - t0) / (double)z->nin;
    if (n == 0)
        return rs_fail(z->ctx, "PNG encoding failed (deflate)");
    if (!last) {
        uint64_t start = 0, end = 0;
        int rc = z_last_block(z, z->out, n, &start, &end);
        if (rc != RS_OK)
            return rc;
        if (end > (uint64_t)n * 8 || (end + 7) / 8 != n)
            return rs_fail(z->ctx, "PNG encoding failed (a piece ends early)");
        z->out[start / 8] &= (uint8_t) ~(1u << (start % 8));
        if (end % 8)
            z->out[n - 1] &= (uint8_t)((1u << (end % 8)) - 1);
        /* the stored block's three header bits (all zero) fit after the
         * end-of-block code, or need one more byte */
        if (end % 8 == 0 || end % 8 > 5)
            z->out[n++] = 0;
        static const uint8_t stored[4] = {0x00, 0x00, 0xFF, 0xFF};
        memcpy(z->out + n, stored, 4);
        n += 4;
    }
    z->nin = 0;
    return z->sink(z->ud, z->out, n);
}

int png_z_put(PngZ *z, const void *data, size_t n)
{
    const uint8_t *p = data;
    while (n > 0) {
        if (z->nin == z->lv.piece) {
            int rc = z_flush(z, false);
            if (rc != RS_OK)
                return rc;
        }
        size_t k = z->lv.piece - z->nin < n ? z->lv.piece - z->nin : n;
        memcpy(z->in + z->nin, p, k);
        z->nin += k;
        p += k;
        n -= k;
    }
    return RS_OK;
}

int png_z_finish(PngZ *z)
{
    int rc = z_flush(z, true);
    if (rc != RS_OK || z->zlib)
        return rc;
    uint8_t t[4] = {(uint8_t)(z->adler >> 24), (uint8_t)(z->adler >> 16),
                    (uint8_t)(z->adler >> 8), (uint8_t)z->adler};
    return z->sink(z->ud, t, 4);
}

int png_put_chunk(PngSinkFn sink, void *ud, const char *type, const uint8_t *data, size_t n)
{
    uint8_t h[8] = {(uint8_t)(n >> 24), (uint8_t)(n >> 16), (uint8_t)(n >> 8), (uint8_t)n};
    memcpy(h + 4, type, 4);
    uint32_t crc = libdeflate_crc32(0, type, 4);
    if (n)
        crc = libdeflate_crc32(crc, data, n);
    uint8_t t[4] = {(uint8_t)(crc >> 24), (uint8_t)(crc >> 16), (uint8_t)(crc >> 8),
                    (uint8_t)crc};
    int rc = sink(ud, h, 8);
    if (rc == RS_OK && n)
        rc = sink(ud, data, n);
    return rc == RS_OK ? sink(ud, t, 4) : rc;
}

/* {====== Colour type choice ======} */

PngColor png_auto_color(const RsImage *im)
{
    bool gray = true, opaque = true;
    for (int y = 0; y < im->h && (gray || opaque); y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++, p += 4) {
            if (p[3] != 255)
                opaque = false;
            if (p[0] != p[1] || p[1] != p[2])
                gray = false;
        }
    }
    if (gray)
        return opaque ? PNG_GRAY : PNG_GRAY_ALPHA;
    return opaque ? PNG_RGB : PNG_RGBA;
}

/* {====== Writing ======} */

typedef struct PngErr {
    RsCtx *ctx;
    const char *path;
} PngErr;

static void on_error(png_structp png, png_const_charp msg)
{
    PngErr *e = png_get_error_ptr(png);
    rs_fail(e->ctx, "cannot write '%s': %s", e->path, msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* Pack one RGBA row into the chosen colour type. */
static void pack_row(uint8_t *out, const uint8_t *in, int w, PngColor color)
{
    for (int x = 0; x < w; x++, in += 4) {
        switch (color) {
        case PNG_GRAY: *out++ = in[0]; break;
        case PNG_GRAY_ALPHA: *out++ = in[0]; *out++ = in[3]; break;
        case PNG_RGB: memcpy(out, in, 3); out += 3; break;
        default: memcpy(out, in, 4); out += 4; break;
        }
    }
}

static int png_type(PngColor c)
{
    switch (c) {
    case PNG_GRAY: return PNG_COLOR_TYPE_GRAY;
    case PNG_GRAY_ALPHA: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case PNG_RGB: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGBA;
    }
}

/* The libpng part, isolated so setjmp only has to protect locals here. */
static int write_png(RsCtx *ctx, FILE *f, const char *path, const RsImage *im, PngColor color,
                     int level, uint8_t *row)
{
    PngErr e = {ctx, path};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e, on_error, on_warning);
    if (!png)
        return rs_fail(ctx, "cannot write '%s': out of memory", path);
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        if (!ctx->err[0])
            rs_fail(ctx, "cannot write '%s': out of memory", path);
        return RS_ERR;
    }
    png_init_io(png, f);
    png_set_compression_level(png, level);
    png_set_IHDR(png, info, (png_uint_32)im->w, (png_uint_32)im->h, 8, png_type(color),
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < im->h; y++) {
        if (rs_tick(ctx, (uint64_t)im->w * 4) != RS_OK) {
            png_destroy_write_struct(&png, &info);
            return RS_STOP;
        }
        pack_row(row, rs_px(im, 0, y), im->w, color);
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return RS_OK;
}

int png_save(RsCtx *ctx, const char *path, const RsImage *im, const PngSaveOpts *opts)
{
    PngColor color = opts ? opts->color : PNG_AUTO;
    int level = opts && opts->level >= 0 && opts->level <= 9 ? opts->level : 6;
    if (color == PNG_AUTO)
        color = png_auto_color(im);
    uint8_t *row = rs_malloc(ctx, (size_t)im->w * 4);
    if (!row)
        return RS_ERR;
    char *tmp;
    FILE *f = rs_atomic_open(ctx, path, &tmp);
    if (!f) {
        rs_free(ctx, row);
        return RS_ERR;
    }
    ctx->err[0] = 0;
    int rc = write_png(ctx, f, path, im, color, level, row);
    rs_free(ctx, row);
    int rc2 = rs_atomic_close(ctx, f, tmp, path, rc == RS_OK);
    return rc == RS_OK ? rc2 : rc;
}

int png_encode(RsCtx *ctx, const RsImage *im, const PngSaveOpts *opts, uint8_t **out, size_t *n)
{
    PngColor color = opts && opts->color != PNG_AUTO ? opts->color : png_auto_color(im);
    int level = opts && opts->level >= 0 && opts->level <= 9 ? opts->level : 6;
    char *mem = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&mem, &len);
    uint8_t *row = rs_malloc(ctx, (size_t)im->w * 4);
    if (!f || !row) {
        if (f)
            fclose(f);
        free(mem);
        rs_free(ctx, row);
        return row ? rs_fail(ctx, "cannot encode a PNG: out of memory") : RS_ERR;
    }
    ctx->err[0] = 0;
    int rc = write_png(ctx, f, "(memory)", im, color, level, row);
    rs_free(ctx, row);
    if (fclose(f) != 0 && rc == RS_OK)
        rc = rs_fail(ctx, "cannot encode a PNG: out of memory");
    *out = rc == RS_OK ? rs_malloc(ctx, len ? len : 1) : NULL;
    if (*out) {
        memcpy(*out, mem, len);
        *n = len;
    }
    free(mem);
    return *out ? RS_OK : RS_ERR;
}
