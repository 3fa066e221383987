/* load: PNG, GIF and JPEG input with header-checked limits. */
#include "load.h"

#include "core/confine.h"

#include <errno.h>
#include <gif_lib.h>
#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <jerror.h>
#include <jpeglib.h>

/* {====== Limits and errors ======} */

/* Effective limits: opts with defaults filled in and ceilings applied. */
typedef struct Lim {
    int side;       /* pixels per side */
    size_t bytes;   /* RGBA bytes per image */
    size_t file;    /* file bytes */
    int frames;     /* GIF frames */
    size_t total;   /* RGBA bytes over all frames */
    bool gamma;     /* apply PNG gAMA */
    bool orient;    /* apply EXIF orientation */
} Lim;

static void lim_from(const ImgLoadOpts *o, Lim *l)
{
    ImgLoadOpts z = {0};
    if (!o)
        o = &z;
    l->side = o->max_side > 0 && o->max_side < RS_MAX_SIDE ? o->max_side : RS_MAX_SIDE;
    l->bytes = o->max_bytes > 0 && o->max_bytes < RS_MAX_BYTES ? o->max_bytes : RS_MAX_BYTES;
    l->file = o->max_file > 0 && o->max_file < IMG_LOAD_MAX_FILE ? o->max_file : IMG_LOAD_MAX_FILE;
    l->frames = o->max_frames > 0 && o->max_frames < IMG_LOAD_MAX_FRAMES ? o->max_frames
                                                                          : IMG_LOAD_MAX_FRAMES;
    l->total = o->max_total > 0 && o->max_total < RS_MAX_BYTES ? o->max_total : RS_MAX_BYTES;
    l->gamma = o->apply_gamma;
    l->orient = o->exif_orient;
}

/* "cannot load 'NAME': REASON" into ctx->err; returns RS_ERR. */
static int lfail(RsCtx *ctx, const char *name, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int lfail(RsCtx *ctx, const char *name, const char *fmt, ...)
{
    char reason[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(reason, sizeof reason, fmt, ap);
    va_end(ap);
    return rs_fail(ctx, "cannot load '%s': %s", name, reason);
}

/* A byte count for messages: "N MiB" when whole, else "N bytes". */
static void size_text(char *buf, size_t n, size_t bytes)
{
    if (bytes >= ((size_t)1 << 20) && bytes % ((size_t)1 << 20) == 0)
        snprintf(buf, n, "%zu MiB", bytes >> 20);
    else
        snprintf(buf, n, "%zu bytes", bytes);
}

/* Refuse a w x h image (sizes from a header) that breaks the limits. */
static int check_dims(RsCtx *ctx, const char *name, unsigned long w, unsigned long h,
                      const Lim *l)
{
    if (w < 1 || h < 1)
        return lfail(ctx, name, "image is %lux%lu, which is empty", w, h);
    if (w > (unsigned long)l->side || h > (unsigned long)l->side)
        return lfail(ctx, name, "image is %lux%lu, larger than the limit of %d pixels per side",
                     w, h, l->side);
    size_t bytes;
    if (!rs_mul3(w, h, 4, &bytes) || bytes > l->bytes) {
        char t[40];
        size_text(t, sizeof t, l->bytes);
        return lfail(ctx, name, "image is %lux%lu, larger than the limit of %s of pixels", w, h,
                     t);
    }
    return RS_OK;
}

ImgFormat img_detect(const void *data, size_t n)
{
    static const uint8_t png_sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    const uint8_t *p = data;
    if (n >= 8 && memcmp(p, png_sig, 8) == 0)
        return IMG_FORMAT_PNG;
    if (n >= 6 && (memcmp(p, "GIF87a", 6) == 0 || memcmp(p, "GIF89a", 6) == 0))
        return IMG_FORMAT_GIF;
    if (n >= 3 && p[0] == 0xFF && p[1] == 0xD8 && p[2] == 0xFF)
        return IMG_FORMAT_JPEG;
    return IMG_FORMAT_UNKNOWN;
}

const char *img_format_name(ImgFormat f)
{
    switch (f) {
    case IMG_FORMAT_PNG: return "PNG";
    case IMG_FORMAT_GIF: return "GIF";
    case IMG_FORMAT_JPEG: return "JPEG";
    default: return "unknown";
    }
}

/* Read a whole file into an owned buffer, refusing files over l->file. */
static uint8_t *read_file(RsCtx *ctx, const char *path, const Lim *l, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        lfail(ctx, path, "%s", strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
        lfail(ctx, path, "not a regular file");
        fclose(f);
        return NULL;
    }
    if ((uintmax_t)st.st_size > l->file) {
        char t[40];
        size_text(t, sizeof t, l->file);
        lfail(ctx, path, "file is %jd bytes, larger than the limit of %s", (intmax_t)st.st_size,
              t);
        fclose(f);
        return NULL;
    }
    size_t size = (size_t)st.st_size;
    uint8_t *buf = rs_malloc(ctx, size ? size : 1);
    if (!buf) {
        lfail(ctx, path, "out of memory");
        fclose(f);
        return NULL;
    }
    if (fread(buf, 1, size, f) != size) {
        lfail(ctx, path, "read error: %s", strerror(errno));
        rs_free(ctx, buf);
        fclose(f);
        return NULL;
    }
    fclose(f);
    *n = size;
    return buf;
}

/* {====== PNG ======} */

/* libpng's view of the input, plus the reason of a failure. */
typedef struct PngSrc {
    RsCtx *ctx;
    const uint8_t *p;  /* the bytes in memory: all of them, or the file's buffer */
    size_t n, pos;     /* bytes at p, of which pos are used */
    int fd;            /* the file p is refilled from, or -1 (all in memory) */
    uint8_t *buf;      /* the file's buffer (PL_BUF bytes), owned by the caller */
    size_t left;       /* file bytes not read yet (of the size it had when opened) */
    char reason[200];  /* set by us (own=1) or copied from libpng's message */
    int own;           /* reason already final */
} PngSrc;

#define PL_BUF ((size_t)64 << 10) /* bytes of a file read at a time */

static void pl_fail_own(png_structp png, PngSrc *s, const char *reason);

/* want bytes of fd into buf; false, with the reason in *why, when reading
 * fails or the file ends first (it changed while being read). */
static bool read_exactly(int fd, uint8_t *buf, size_t want, const char **why)
{
    for (size_t n = 0; n < want;) {
        ssize_t r = read(fd, buf + n, want - n);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            *why = r < 0 ? strerror(errno) : "the file changed while being read";
            return false;
        }
        n += (size_t)r;
    }
    return true;
}

/* The next bytes of a file into the buffer. */
static void pl_refill(png_structp png, PngSrc *s)
{
    size_t want = s->left < PL_BUF ? s->left : PL_BUF;
    const char *why;
    if (!read_exactly(s->fd, s->buf, want, &why))
        pl_fail_own(png, s, why);
    s->p = s->buf;
    s->n = want;
    s->pos = 0;
    s->left -= want;
}

/* libpng's reads; the bytes read count as work, so that a file of many
 * chunks is stopped by a limit while its chunks are parsed. */
static void pl_read_cb(png_structp png, png_bytep out, size_t len)
{
    PngSrc *s = png_get_io_ptr(png);
    if (len > s->n - s->pos + (s->fd >= 0 ? s->left : 0)) {
        snprintf(s->reason, sizeof s->reason, "truncated PNG file");
        s->own = 1;
        png_error(png, "truncated");
    }
    for (size_t got = 0; got < len;) {
        if (s->pos == s->n)
            pl_refill(png, s);
        size_t k = s->n - s->pos < len - got ? s->n - s->pos : len - got;
        memcpy(out + got, s->p + s->pos, k);
        s->pos += k;
        got += k;
    }
    if (rs_tick(s->ctx, len) != RS_OK)
        pl_fail_own(png, s, "stopped");
}

static void pl_error_cb(png_structp png, png_const_charp msg)
{
    PngSrc *s = png_get_error_ptr(png);
    if (!s->own) {
        if (strstr(msg, "memory") || strstr(msg, "Out of"))
            snprintf(s->reason, sizeof s->reason, "out of memory");
        else
            snprintf(s->reason, sizeof s->reason, "corrupt PNG file (%s)", msg);
        s->own = 1;
    }
    png_longjmp(png, 1);
}

static void pl_warn_cb(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static png_voidp pl_malloc_cb(png_structp png, png_alloc_size_t n)
{
    PngSrc *s = png_get_mem_ptr(png);
    return rs_malloc(s->ctx, n);
}

static void pl_free_cb(png_structp png, png_voidp p)
{
    PngSrc *s = png_get_mem_ptr(png);
    rs_free(s->ctx, p);
}

/* Stop libpng with a reason of ours. */
static void pl_fail_own(png_structp png, PngSrc *s, const char *reason)
{
    snprintf(s->reason, sizeof s->reason, "%s", reason);
    s->own = 1;
    png_error(png, reason);
}

/* Ancillary chunks the loader never uses, skipped unread (5 bytes a name).
 * Text chunks above all: each zTXt or iTXt may inflate to megabytes, and
 * libpng keeps a thousand of them (a 7 MB file of 1000 zTXt chunks took
 * four minutes and 2 GB). gAMA, sRGB and iCCP are still read (the gamma
 * option looks at them), tRNS and the critical chunks always. */
static const png_byte pl_skipped[] = "tEXt\0zTXt\0iTXt\0sPLT\0eXIf\0tIME\0hIST\0pCAL\0"
                                     "sCAL\0sTER\0oFFs\0pHYs\0bKGD\0cHRM\0sBIT\0";

/* Check the IHDR straight from the bytes, before libpng allocates anything. */
static int pl_precheck(RsCtx *ctx, const char *name, const uint8_t *p, size_t n, const Lim *l)
{
    if (n < 33)
        return lfail(ctx, name, "truncated PNG file");
    if (memcmp(p + 12, "IHDR", 4) != 0)
        return lfail(ctx, name, "corrupt PNG file (IHDR is not the first chunk)");
    unsigned long w = ((unsigned long)p[16] << 24) | ((unsigned long)p[17] << 16) |
                      ((unsigned long)p[18] << 8) | p[19];
    unsigned long h = ((unsigned long)p[20] << 24) | ((unsigned long)p[21] << 16) |
                      ((unsigned long)p[22] << 8) | p[23];
    return check_dims(ctx, name, w, h, l);
}

/* Transforms that make every non-palette type come out as RGBA8. */
static void pl_setup_direct(png_structp png)
{
    png_set_expand(png);      /* gray < 8 bits -> 8, tRNS -> alpha */
    png_set_scale_16(png);    /* 16 -> 8 bits, rounded */
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
}

/* Read every row (all passes when interlaced), counting work. */
static void pl_read_rows(png_structp png, PngSrc *s, RsImage *im, int passes)
{
    for (int pass = 0; pass < passes; pass++)
        for (int y = 0; y < im->h; y++) {
            png_read_row(png, rs_px(im, 0, y), NULL);
            if (rs_tick(s->ctx, (uint64_t)im->w) != RS_OK)
                pl_fail_own(png, s, "stopped");
        }
}

/* Palette rows were read as one index byte per pixel at the start of each
 * RGBA row; check the indices and expand right to left, in place. */
static void pl_expand_palette(png_structp png, png_infop info, PngSrc *s, RsImage *im)
{
    png_colorp pal = NULL;
    int npal = 0, ntrans = 0;
    png_bytep trans = NULL;
    if (!png_get_PLTE(png, info, &pal, &npal) || npal < 1)
        pl_fail_own(png, s, "corrupt PNG file (palette image without PLTE)");
    if (!png_get_tRNS(png, info, &trans, &ntrans, NULL))
        ntrans = 0;
    for (int y = 0; y < im->h; y++) {
        if (rs_tick(s->ctx, (uint64_t)im->w) != RS_OK)
            pl_fail_own(png, s, "stopped");
        uint8_t *row = rs_px(im, 0, y);
        for (int x = im->w - 1; x >= 0; x--) {
            int i = row[x];
            if (i >= npal) {
                char msg[80];
                snprintf(msg, sizeof msg, "pixel index %d is outside the %d-colour palette", i,
                         npal);
                pl_fail_own(png, s, msg);
            }
            uint8_t *o = row + 4 * x;
            o[3] = i < ntrans ? trans[i] : 255;
            o[0] = pal[i].red;
            o[1] = pal[i].green;
            o[2] = pal[i].blue;
        }
    }
}

/* Convert the file's gamma (gAMA) to sRGB's nominal 2.2 with an 8-bit LUT. */
static void pl_apply_gamma(png_structp png, png_infop info, RsImage *im)
{
    double g;
    if (!png_get_gAMA(png, info, &g) || g <= 0)
        return;
    if (png_get_valid(png, info, PNG_INFO_sRGB | PNG_INFO_iCCP))
        return;
    double e = 1.0 / (g * 2.2);
    if (fabs(e - 1.0) < 1e-3)
        return;
    uint8_t lut[256];
    for (int v = 0; v < 256; v++)
        lut[v] = (uint8_t)floor(255.0 * pow(v / 255.0, e) + 0.5);
    for (int y = 0; y < im->h; y++) {
        uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++, p += 4) {
            p[0] = lut[p[0]];
            p[1] = lut[p[1]];
            p[2] = lut[p[2]];
        }
    }
}

/* After png_read_info: transforms to RGBA8 (or index bytes for palettes).
 * Returns 1 for a palette image; *passes gets the interlace pass count. */
static int pl_setup(png_structp png, png_infop info, PngSrc *s, int *passes)
{
    png_uint_32 w = png_get_image_width(png, info);
    int palette = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE;
    if (palette)
        png_set_packing(png);
    else
        pl_setup_direct(png);
    *passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != (size_t)w * (palette ? 1 : 4))
        pl_fail_own(png, s, "unsupported PNG pixel format");
    return palette;
}

/* The libpng part, inside one setjmp. */
static RsImage *pl_decode(RsCtx *ctx, PngSrc *s, const char *name, const Lim *l)
{
    png_structp png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, s, pl_error_cb,
                                               pl_warn_cb, s, pl_malloc_cb, pl_free_cb);
    if (!png) {
        lfail(ctx, name, "out of memory");
        return NULL;
    }
    png_infop info = png_create_info_struct(png);
    RsImage *volatile im = NULL;
    if (!info || setjmp(png_jmpbuf(png))) {
        rs_image_free(ctx, im);
        png_destroy_read_struct(&png, &info, NULL);
        if (!ctx->stopped) /* a stop keeps the reason rs_tick gave */
            lfail(ctx, name, "%s", s->own ? s->reason : "out of memory");
        return NULL;
    }
    png_set_user_limits(png, (png_uint_32)l->side, (png_uint_32)l->side);
    png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, NULL, 0);
    png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, pl_skipped,
                                (int)(sizeof pl_skipped - 1) / 5);
    png_set_read_fn(png, s, pl_read_cb);
    png_read_info(png, info);
    int passes, palette = pl_setup(png, info, s, &passes);
    im = rs_image_new(ctx, (int)png_get_image_width(png, info),
                      (int)png_get_image_height(png, info), NULL);
    if (!im)
        pl_fail_own(png, s, "out of memory");
    pl_read_rows(png, s, im, passes);
    png_read_end(png, NULL);
    if (palette)
        pl_expand_palette(png, info, s, im);
    if (l->gamma)
        pl_apply_gamma(png, info, im);
    png_destroy_read_struct(&png, &info, NULL);
    return im;
}

static RsImage *pl_load(RsCtx *ctx, const uint8_t *p, size_t n, const char *name,
                         const Lim *l)
{
    if (pl_precheck(ctx, name, p, n, l) != RS_OK)
        return NULL;
    PngSrc s = {ctx, p, n, 0, -1, NULL, 0, "", 0};
    return pl_decode(ctx, &s, name, l);
}

/* {====== JPEG ======} */

/* Scans one JPEG may have. Encoders write about ten for a progressive file;
 * a file repeating one scan thousands of times only makes the decoder work
 * (every scan of a progressive file is decoded before the first row). */
#define JPG_MAX_SCANS 500

typedef struct JpgErr {
    struct jpeg_error_mgr pub;      /* libjpeg's part; must be first */
    struct jpeg_progress_mgr prog;  /* jpg_progress: work and the scan limit */
    RsCtx *ctx;                     /* where work is counted */
    int scan;                       /* input scan and iMCU row seen at the last call */
    unsigned row;
    int stopped;                    /* rs_tick asked to stop (ctx->err says why) */
    jmp_buf jb;
    char msg[JMSG_LENGTH_MAX];      /* the reason, final */
} JpgErr;

static void jpg_error_exit(j_common_ptr c)
{
    JpgErr *e = (JpgErr *)c->err;
    char m[JMSG_LENGTH_MAX];
    c->err->format_message(c, m);
    if (c->err->msg_code == JERR_OUT_OF_MEMORY)
        snprintf(e->msg, sizeof e->msg, "out of memory");
    else
        snprintf(e->msg, sizeof e->msg, "corrupt JPEG file (%.150s)", m);
    longjmp(e->jb, 1);
}

/* Warnings: a premature end of data is fatal (truncated file); others are
 * ignored, as viewers do. */
static void jpg_emit(j_common_ptr c, int level)
{
    JpgErr *e = (JpgErr *)c->err;
    if (level < 0 && c->err->msg_code == JWRN_JPEG_EOF) {
        snprintf(e->msg, sizeof e->msg, "truncated JPEG file");
        longjmp(e->jb, 1);
    }
}

static void jpg_output(j_common_ptr c)
{
    (void)c;
}

/* Fail from inside the decoder with a reason of ours. */
static _Noreturn void jpg_fail(JpgErr *e, const char *reason)
{
    snprintf(e->msg, sizeof e->msg, "%s", reason);
    longjmp(e->jb, 1);
}

/* Count work; a stop request jumps out, keeping rs_tick's reason. */
static void jpg_tick(JpgErr *e, uint64_t work)
{
    if (rs_tick(e->ctx, work) != RS_OK) {
        e->stopped = 1;
        longjmp(e->jb, 1);
    }
}

/* libjpeg's progress monitor: called before each iMCU row it reads (in
 * jpeg_start_decompress for a progressive or multi-scan file, which reads
 * every scan there) and before each call of jpeg_read_scanlines. Counts the
 * pixels of the input rows read since the last call as work, and refuses a
 * file with more than JPG_MAX_SCANS scans. An AC refinement scan visits
 * every coefficient of its band in every block, even where the data says
 * nothing: measured, it costs about five times another scan per pixel, and
 * counts as 1 + band/16 times. */
static void jpg_progress(j_common_ptr c)
{
    JpgErr *e = (JpgErr *)c->err;
    struct jpeg_decompress_struct *d = (struct jpeg_decompress_struct *)c;
    int scan = d->input_scan_number;
    unsigned row = d->input_iMCU_row;
    if (scan > JPG_MAX_SCANS) {
        snprintf(e->msg, sizeof e->msg, "JPEG has more than %d scans, the limit", JPG_MAX_SCANS);
        longjmp(e->jb, 1);
    }
    uint64_t rows = 0; /* iMCU rows read since the last call */
    if (scan != e->scan)
        rows = (e->scan > 0 && e->row < d->total_iMCU_rows ? d->total_iMCU_rows - e->row : 0) + row;
    else if (row > e->row)
        rows = row - e->row;
    e->scan = scan;
    e->row = row;
    uint64_t weight = d->Ah > 0 && d->Ss > 0 ? 1 + (uint64_t)(d->Se - d->Ss + 1) / 16 : 1;
    if (rows)
        jpg_tick(e, rows * (uint64_t)d->max_v_samp_factor * DCTSIZE * d->image_width * weight);
}

/* Read a 16/32-bit TIFF integer in the given byte order. */
static unsigned tiff_u16(const uint8_t *p, int le)
{
    return le ? (unsigned)(p[0] | p[1] << 8) : (unsigned)(p[0] << 8 | p[1]);
}

static unsigned long tiff_u32(const uint8_t *p, int le)
{
    return le ? (unsigned long)p[0] | (unsigned long)p[1] << 8 | (unsigned long)p[2] << 16 |
                    (unsigned long)p[3] << 24
              : (unsigned long)p[0] << 24 | (unsigned long)p[1] << 16 |
                    (unsigned long)p[2] << 8 | (unsigned long)p[3];
}

/* The EXIF orientation (1..8) in an APP1 payload, or 1. */
static int exif_orientation(const uint8_t *d, size_t n)
{
    if (n < 14 || memcmp(d, "Exif\0\0", 6) != 0)
        return 1;
    const uint8_t *t = d + 6;
    size_t tn = n - 6;
    int le = t[0] == 'I' && t[1] == 'I';
    if (!le && !(t[0] == 'M' && t[1] == 'M'))
        return 1;
    unsigned long ifd = tiff_u32(t + 4, le);
    if (ifd > tn - 2)
        return 1;
    unsigned count = tiff_u16(t + ifd, le);
    for (unsigned i = 0; i < count; i++) {
        size_t e = ifd + 2 + (size_t)i * 12;
        if (e + 12 > tn)
            break;
        if (tiff_u16(t + e, le) == 0x0112) {
            unsigned v = tiff_u16(t + e + 8, le);
            return v >= 1 && v <= 8 ? (int)v : 1;
        }
    }
    return 1;
}

/* Where source pixel (x, y) of a w x h image goes under orientation o. */
static void orient_map(int o, int w, int h, int x, int y, int *ox, int *oy)
{
    switch (o) {
    case 2: *ox = w - 1 - x; *oy = y; break;
    case 3: *ox = w - 1 - x; *oy = h - 1 - y; break;
    case 4: *ox = x; *oy = h - 1 - y; break;
    case 5: *ox = y; *oy = x; break;
    case 6: *ox = h - 1 - y; *oy = x; break;
    case 7: *ox = h - 1 - y; *oy = w - 1 - x; break;
    case 8: *ox = y; *oy = w - 1 - x; break;
    default: *ox = x; *oy = y; break;
    }
}

/* A new image: im turned as EXIF orientation o says (im is freed). */
static RsImage *orient_apply(RsCtx *ctx, RsImage *im, int o)
{
    if (o <= 1)
        return im;
    int sw = o >= 5 ? im->h : im->w, sh = o >= 5 ? im->w : im->h;
    RsImage *out = rs_image_new(ctx, sw, sh, NULL);
    if (out)
        for (int y = 0; y < im->h; y++)
            for (int x = 0; x < im->w; x++) {
                int ox, oy;
                orient_map(o, im->w, im->h, x, y, &ox, &oy);
                memcpy(rs_px(out, ox, oy), rs_px(im, x, y), 4);
            }
    rs_image_free(ctx, im);
    return out;
}

/* CMYK row (as libjpeg gives it) to RGBA in place. Adobe files store the
 * inks inverted (255 = no ink), which is what libjpeg hands back for them. */
static void jpg_cmyk_row(uint8_t *p, int w, int adobe)
{
    for (int x = 0; x < w; x++, p += 4) {
        int c = p[0], m = p[1], y = p[2], k = p[3];
        if (!adobe) {
            c = 255 - c;
            m = 255 - m;
            y = 255 - y;
            k = 255 - k;
        }
        p[0] = (uint8_t)((c * k + 127) / 255);
        p[1] = (uint8_t)((m * k + 127) / 255);
        p[2] = (uint8_t)((y * k + 127) / 255);
        p[3] = 255;
    }
}

/* Choose the output colour space; returns 1 if rows come out as CMYK. */
static int jpg_setup_color(struct jpeg_decompress_struct *c)
{
    if (c->jpeg_color_space == JCS_CMYK || c->jpeg_color_space == JCS_YCCK) {
        c->out_color_space = JCS_CMYK;
        return 1;
    }
    c->out_color_space = JCS_EXT_RGBA;
    return 0;
}

/* The orientation from saved APP1 markers. */
static int jpg_orientation(struct jpeg_decompress_struct *c)
{
    for (jpeg_saved_marker_ptr m = c->marker_list; m; m = m->next)
        if (m->marker == JPEG_APP0 + 1) {
            int o = exif_orientation(m->data, m->data_length);
            if (o != 1)
                return o;
        }
    return 1;
}

/* Decode rows into im; a stop request jumps out through the error path. */
static void jpg_rows(struct jpeg_decompress_struct *c, JpgErr *e, RsImage *im, int cmyk)
{
    while (c->output_scanline < c->output_height) {
        JSAMPROW row = rs_px(im, 0, (int)c->output_scanline);
        if (jpeg_read_scanlines(c, &row, 1) != 1)
            jpg_fail(e, "truncated JPEG file");
        if (cmyk)
            jpg_cmyk_row(row, im->w, c->saw_Adobe_marker);
        jpg_tick(e, (uint64_t)im->w);
    }
}

/* Set up libjpeg's error manager (errors and truncation jump to e->jb)
 * and progress monitor. */
static void jpg_init_err(RsCtx *ctx, struct jpeg_decompress_struct *c, JpgErr *e)
{
    memset(c, 0, sizeof *c);
    c->err = jpeg_std_error(&e->pub);
    e->pub.error_exit = jpg_error_exit;
    e->pub.emit_message = jpg_emit;
    e->pub.output_message = jpg_output;
    memset(&e->prog, 0, sizeof e->prog);
    e->prog.progress_monitor = jpg_progress;
    e->ctx = ctx;
    e->scan = 0;
    e->row = 0;
    e->stopped = 0;
    e->msg[0] = 0;
}

static RsImage *jpg_load(RsCtx *ctx, const uint8_t *p, size_t n, const char *name,
                         const Lim *l)
{
    struct jpeg_decompress_struct c;
    JpgErr e;
    RsImage *volatile im = NULL;
    jpg_init_err(ctx, &c, &e);
    if (setjmp(e.jb)) {
        jpeg_destroy_decompress(&c);
        rs_image_free(ctx, im);
        if (!e.stopped && strcmp(e.msg, "limit") != 0) /* a stop keeps rs_tick's reason */
            lfail(ctx, name, "%s", e.msg[0] ? e.msg : "corrupt JPEG file");
        return NULL;
    }
    jpeg_create_decompress(&c);
    c.progress = &e.prog;
    jpeg_mem_src(&c, p, (unsigned long)n);
    if (l->orient)
        jpeg_save_markers(&c, JPEG_APP0 + 1, 0xFFFF);
    jpeg_read_header(&c, TRUE);
    if (check_dims(ctx, name, c.image_width, c.image_height, l) != RS_OK)
        jpg_fail(&e, "limit"); /* ctx->err already says why */
    c.mem->max_memory_to_use = (long)(2 * l->bytes);
    int cmyk = jpg_setup_color(&c);
    jpeg_start_decompress(&c);
    if (c.output_components != 4)
        jpg_fail(&e, "unsupported JPEG colour space");
    if (!(im = rs_image_new(ctx, (int)c.output_width, (int)c.output_height, NULL)))
        jpg_fail(&e, "out of memory");
    jpg_rows(&c, &e, im, cmyk);
    int orient = l->orient ? jpg_orientation(&c) : 1;
    jpeg_finish_decompress(&c);
    jpeg_destroy_decompress(&c);
    RsImage *out = orient_apply(ctx, im, orient);
    if (!out)
        lfail(ctx, name, "out of memory");
    return out;
}

/* {====== GIF ======} */

struct ImgGifReader {
    GifFileType *gif;     /* giflib's decoder (its own small allocations) */
    const uint8_t *data;  /* borrowed input */
    size_t n, pos;
    char *name;           /* owned copy, for messages */
    Lim lim;
    RsImage *screen;      /* the composited screen */
    RsImage *saved;       /* screen copy for disposal 3, or NULL */
    uint8_t *line;        /* one frame row of indices */
    int disp, dx, dy, dw, dh;  /* pending disposal of the last frame, and its rect */
    int frames;           /* frames decoded so far */
    int loop;             /* NETSCAPE2.0 loop count, -1 if none */
    int done;             /* 1 after the trailer, -1 after an error */
};

/* The frame's Graphic Control Block values. */
typedef struct GifCtl {
    int delay;   /* 1/100 s */
    int transp;  /* transparent index or -1 */
    int disp;    /* disposal 0..3 */
} GifCtl;

static int gif_read_cb(GifFileType *g, GifByteType *buf, int len)
{
    ImgGifReader *r = g->UserData;
    size_t left = r->n - r->pos;
    size_t k = len > 0 && (size_t)len < left ? (size_t)len : left;
    if (len <= 0)
        return 0;
    memcpy(buf, r->data + r->pos, k);
    r->pos += k;
    return (int)k;
}

/* Turn a giflib error code into our reason. */
static int gif_fail(RsCtx *ctx, ImgGifReader *r, int code)
{
    r->done = -1;
    switch (code) {
    case D_GIF_ERR_READ_FAILED:
    case D_GIF_ERR_EOF_TOO_SOON:
        return lfail(ctx, r->name, "truncated GIF file");
    case D_GIF_ERR_NOT_ENOUGH_MEM:
        return lfail(ctx, r->name, "out of memory");
    case D_GIF_ERR_IMAGE_DEFECT:
        return lfail(ctx, r->name, "corrupt GIF image data");
    default: {
        const char *s = code ? GifErrorString(code) : NULL;
        return lfail(ctx, r->name, "corrupt GIF file%s%s%s", s ? " (" : "", s ? s : "",
                     s ? ")" : "");
    }
    }
}

/* Open giflib on the buffer, check the screen size, allocate the screen. */
static int gif_start(RsCtx *ctx, ImgGifReader *r)
{
    int err = 0;
    if (img_detect(r->data, r->n) != IMG_FORMAT_GIF)
        return lfail(ctx, r->name, "not a GIF file");
    if (r->n < 13)
        return lfail(ctx, r->name, "truncated GIF file");
    if (!(r->gif = DGifOpen(r, gif_read_cb, &err)))
        return gif_fail(ctx, r, err);
    int w = r->gif->SWidth, h = r->gif->SHeight;
    if (check_dims(ctx, r->name, (unsigned long)w, (unsigned long)h, &r->lim) != RS_OK)
        return RS_ERR;
    if (!(r->screen = rs_image_new(ctx, w, h, NULL)) || !(r->line = rs_malloc(ctx, (size_t)w)))
        return lfail(ctx, r->name, "out of memory");
    return RS_OK;
}

ImgGifReader *img_gif_open(RsCtx *ctx, const void *data, size_t n, const char *name,
                           const ImgLoadOpts *opts)
{
    ImgGifReader *r = rs_calloc(ctx, 1, sizeof *r);
    if (!r || !(r->name = rs_strdup(ctx, name))) {
        rs_free(ctx, r);
        lfail(ctx, name, "out of memory");
        return NULL;
    }
    lim_from(opts, &r->lim);
    r->data = data;
    r->n = n;
    r->loop = -1;
    if (gif_start(ctx, r) == RS_OK)
        return r;
    img_gif_close(ctx, r);
    return NULL;
}

void img_gif_close(RsCtx *ctx, ImgGifReader *r)
{
    if (!r)
        return;
    if (r->gif) {
        int err;
        DGifCloseFile(r->gif, &err);
    }
    rs_image_free(ctx, r->screen);
    rs_image_free(ctx, r->saved);
    rs_free(ctx, r->line);
    rs_free(ctx, r->name);
    rs_free(ctx, r);
}

void img_gif_info(const ImgGifReader *r, int *w, int *h, int *loop)
{
    if (w)
        *w = r->screen->w;
    if (h)
        *h = r->screen->h;
    if (loop)
        *loop = r->loop;
}

/* Undo the last frame as its disposal method says, before the next one. */
static void gif_dispose(ImgGifReader *r)
{
    if (r->disp == 2) {
        for (int y = r->dy; y < r->dy + r->dh; y++)
            memset(rs_px(r->screen, r->dx, y), 0, (size_t)r->dw * 4);
    } else if (r->disp == 3 && r->saved) {
        for (int y = r->dy; y < r->dy + r->dh; y++)
            memcpy(rs_px(r->screen, r->dx, y), rs_px(r->saved, r->dx, y), (size_t)r->dw * 4);
    }
    r->disp = 0;
}

/* Read one extension record: GCB values and the NETSCAPE loop count. */
static int gif_extension(RsCtx *ctx, ImgGifReader *r, GifCtl *ctl)
{
    int code;
    GifByteType *ext;
    if (DGifGetExtension(r->gif, &code, &ext) == GIF_ERROR)
        return gif_fail(ctx, r, r->gif->Error);
    int netscape = 0;
    if (code == GRAPHICS_EXT_FUNC_CODE && ext && ext[0] >= 4) {
        ctl->disp = (ext[1] >> 2) & 7;
        ctl->delay = ext[2] | ext[3] << 8;
        ctl->transp = (ext[1] & 1) ? ext[4] : -1;
    } else if (code == APPLICATION_EXT_FUNC_CODE && ext && ext[0] == 11 &&
               memcmp(ext + 1, "NETSCAPE2.0", 11) == 0) {
        netscape = 1;
    }
    while (ext) {
        int rc = rs_tick(ctx, (uint64_t)ext[0] + 1); /* bytes of extension data as work */
        if (rc != RS_OK)
            return rc;
        if (DGifGetExtensionNext(r->gif, &ext) == GIF_ERROR)
            return gif_fail(ctx, r, r->gif->Error);
        if (netscape && ext && ext[0] >= 3 && ext[1] == 1) {
            r->loop = ext[2] | ext[3] << 8;
            netscape = 0;
        }
    }
    return RS_OK;
}

/* Row order of a GIF frame: interlaced frames come in four passes. */
static int gif_row(int i, int h, int interlaced)
{
    if (!interlaced)
        return i;
    static const int start[4] = {0, 4, 2, 1}, step[4] = {8, 8, 4, 2};
    for (int p = 0; p < 4; p++) {
        int cnt = h > start[p] ? (h - start[p] + step[p] - 1) / step[p] : 0;
        if (i < cnt)
            return start[p] + i * step[p];
        i -= cnt;
    }
    return 0;
}

/* Check the frame rectangle and colour table; save for disposal 3. */
static int gif_frame_check(RsCtx *ctx, ImgGifReader *r, const GifCtl *ctl)
{
    const GifImageDesc *d = &r->gif->Image;
    int sw = r->screen->w, sh = r->screen->h;
    if (d->Width < 1 || d->Height < 1)
        return lfail(ctx, r->name, "frame %d is %dx%d, which is empty", r->frames + 1, d->Width,
                     d->Height);
    if (d->Left < 0 || d->Top < 0 || d->Left + d->Width > sw || d->Top + d->Height > sh)
        return lfail(ctx, r->name, "frame %d (%dx%d at %d,%d) lies outside the %dx%d screen",
                     r->frames + 1, d->Width, d->Height, d->Left, d->Top, sw, sh);
    if (!d->ColorMap && !r->gif->SColorMap)
        return lfail(ctx, r->name, "frame %d has no colour table", r->frames + 1);
    if (ctl->disp == 3) {
        if (!r->saved && !(r->saved = rs_image_new(ctx, sw, sh, NULL)))
            return lfail(ctx, r->name, "out of memory");
        for (int y = d->Top; y < d->Top + d->Height; y++)
            memcpy(rs_px(r->saved, d->Left, y), rs_px(r->screen, d->Left, y),
                   (size_t)d->Width * 4);
    }
    return RS_OK;
}

/* Decode the frame's rows onto the screen. */
static int gif_frame_rows(RsCtx *ctx, ImgGifReader *r, const GifCtl *ctl)
{
    const GifImageDesc *d = &r->gif->Image;
    const ColorMapObject *cm = d->ColorMap ? d->ColorMap : r->gif->SColorMap;
    for (int i = 0; i < d->Height; i++) {
        if (DGifGetLine(r->gif, r->line, d->Width) == GIF_ERROR)
            return gif_fail(ctx, r, r->gif->Error);
        uint8_t *o = rs_px(r->screen, d->Left, d->Top + gif_row(i, d->Height, d->Interlace));
        for (int x = 0; x < d->Width; x++, o += 4) {
            int v = r->line[x];
            if (v == ctl->transp)
                continue;
            if (v >= cm->ColorCount)
                return lfail(ctx, r->name, "frame %d: pixel index %d is outside the %d-colour palette",
                             r->frames + 1, v, cm->ColorCount);
            o[0] = cm->Colors[v].Red;
            o[1] = cm->Colors[v].Green;
            o[2] = cm->Colors[v].Blue;
            o[3] = 255;
        }
        int rc = rs_tick(ctx, (uint64_t)d->Width);
        if (rc != RS_OK)
            return rc;
    }
    return RS_OK;
}

/* One image record: check, draw, remember its disposal. */
static int gif_image(RsCtx *ctx, ImgGifReader *r, GifCtl *ctl, int *delay_cs)
{
    if (r->frames >= r->lim.frames)
        return lfail(ctx, r->name, "GIF has more than %d frames, the limit", r->lim.frames);
    if (DGifGetImageDesc(r->gif) == GIF_ERROR)
        return gif_fail(ctx, r, r->gif->Error);
    int rc = gif_frame_check(ctx, r, ctl);
    if (rc == RS_OK)
        rc = gif_frame_rows(ctx, r, ctl);
    if (rc != RS_OK)
        return rc;
    const GifImageDesc *d = &r->gif->Image;
    r->disp = ctl->disp;
    r->dx = d->Left;
    r->dy = d->Top;
    r->dw = d->Width;
    r->dh = d->Height;
    r->frames++;
    if (delay_cs)
        *delay_cs = ctl->delay;
    return 1;
}

int img_gif_next(RsCtx *ctx, ImgGifReader *r, const RsImage **screen, int *delay_cs)
{
    if (r->done < 0)
        return rs_fail(ctx, "GIF reader used after an error");
    if (r->done)
        return 0;
    gif_dispose(r);
    GifCtl ctl = {0, -1, 0};
    for (;;) {
        GifRecordType type;
        if (DGifGetRecordType(r->gif, &type) == GIF_ERROR)
            return gif_fail(ctx, r, r->gif->Error);
        int rc = RS_OK;
        if (type == EXTENSION_RECORD_TYPE) {
            rc = gif_extension(ctx, r, &ctl);
        } else if (type == IMAGE_DESC_RECORD_TYPE) {
            rc = gif_image(ctx, r, &ctl, delay_cs);
            if (rc == 1) {
                *screen = r->screen;
                return 1;
            }
        } else if (type == TERMINATE_RECORD_TYPE) {
            r->done = 1;
            if (r->frames == 0)
                return lfail(ctx, r->name, "GIF file has no frames");
            return 0;
        }
        if (rc != RS_OK) {
            r->done = -1;
            return rc;
        }
    }
}

/* Frame k of a GIF buffer, cloned. */
static RsImage *gif_frame(RsCtx *ctx, const uint8_t *p, size_t n, const char *name, int k,
                          int *delay_cs, const ImgLoadOpts *opts)
{
    ImgGifReader *r = img_gif_open(ctx, p, n, name, opts);
    if (!r)
        return NULL;
    const RsImage *scr = NULL;
    int rc = 0;
    for (int i = 0; i <= k; i++) {
        rc = img_gif_next(ctx, r, &scr, delay_cs);
        if (rc != 1)
            break;
    }
    RsImage *out = NULL;
    if (rc == 1 && !(out = rs_image_clone(ctx, scr)))
        lfail(ctx, name, "out of memory");
    if (rc == 0)
        lfail(ctx, name, "frame %d requested but the GIF has only %d frame%s", k, r->frames,
              r->frames == 1 ? "" : "s");
    img_gif_close(ctx, r);
    return out;
}

/* {====== Entry points ======} */

/* Dispatch one image (frame k) by magic bytes. */
static RsImage *load_any(RsCtx *ctx, const uint8_t *p, size_t n, const char *name, int k,
                         int *delay_cs, const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    if (delay_cs)
        *delay_cs = 0;
    ImgFormat f = img_detect(p, n);
    if (f == IMG_FORMAT_UNKNOWN) {
        lfail(ctx, name, n == 0 ? "empty file" : "not a PNG, GIF or JPEG file");
        return NULL;
    }
    if (n > l.file) {
        char t[40];
        size_text(t, sizeof t, l.file);
        lfail(ctx, name, "file is %zu bytes, larger than the limit of %s", n, t);
        return NULL;
    }
    if (k < 0 || (k > 0 && f != IMG_FORMAT_GIF)) {
        lfail(ctx, name, "frame %d requested but the %s has only 1 frame", k,
              img_format_name(f));
        return NULL;
    }
    if (f == IMG_FORMAT_GIF)
        return gif_frame(ctx, p, n, name, k, delay_cs, opts);
    return f == IMG_FORMAT_PNG ? pl_load(ctx, p, n, name, &l) : jpg_load(ctx, p, n, name, &l);
}

RsImage *img_load_mem(RsCtx *ctx, const void *data, size_t n, const char *name,
                      const ImgLoadOpts *opts)
{
    return load_any(ctx, data, n, name, 0, NULL, opts);
}

RsImage *img_load_frame_mem(RsCtx *ctx, const void *data, size_t n, const char *name, int k,
                            int *delay_cs, const ImgLoadOpts *opts)
{
    return load_any(ctx, data, n, name, k, delay_cs, opts);
}

RsImage *img_load_frame_file(RsCtx *ctx, const char *path, int k, int *delay_cs,
                             const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    size_t n;
    uint8_t *buf = read_file(ctx, path, &l, &n);
    if (!buf)
        return NULL;
    RsImage *im = load_any(ctx, buf, n, path, k, delay_cs, opts);
    rs_free(ctx, buf);
    return im;
}

/* The rest of a file whose first n bytes are in head: all of it in one
 * buffer (size bytes) for the decoders that take memory. */
static uint8_t *read_rest(RsCtx *ctx, int fd, const char *path, const uint8_t *head, size_t n,
                          size_t size)
{
    uint8_t *all = rs_malloc(ctx, size ? size : 1);
    if (!all) {
        lfail(ctx, path, "out of memory");
        return NULL;
    }
    memcpy(all, head, n);
    const char *why;
    if (!read_exactly(fd, all + n, size - n, &why)) {
        lfail(ctx, path, "%s", why);
        rs_free(ctx, all);
        return NULL;
    }
    return all;
}

/* The opened file: a PNG streamed from buf (its first n bytes read), the
 * others whole. */
static RsImage *load_opened(RsCtx *ctx, int fd, const char *path, uint8_t *buf, size_t n,
                            size_t size, int k, int *delay_cs, const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    if (k == 0 && img_detect(buf, n) == IMG_FORMAT_PNG) {
        if (delay_cs)
            *delay_cs = 0;
        if (pl_precheck(ctx, path, buf, n, &l) != RS_OK)
            return NULL;
        PngSrc s = {ctx, buf, n, 0, fd, buf, size - n, "", 0};
        return pl_decode(ctx, &s, path, &l);
    }
    uint8_t *all = read_rest(ctx, fd, path, buf, n, size);
    RsImage *im = all ? load_any(ctx, all, size, path, k, delay_cs, opts) : NULL;
    rs_free(ctx, all);
    return im;
}

RsImage *img_load_path(RsCtx *ctx, const char *path, int k, int *delay_cs,
                       const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    int fd = rs_open_read(ctx, path, "load", NULL);
    if (fd < 0)
        return NULL;
    struct stat st;
    uint8_t *buf = NULL;
    RsImage *im = NULL;
    if (fstat(fd, &st) != 0) {
        lfail(ctx, path, "%s", strerror(errno));
    } else if ((uintmax_t)st.st_size > l.file) {
        char t[40];
        size_text(t, sizeof t, l.file);
        lfail(ctx, path, "file is %jd bytes, larger than the limit of %s", (intmax_t)st.st_size,
              t);
    } else if (!(buf = rs_malloc(ctx, PL_BUF))) {
        lfail(ctx, path, "out of memory");
    } else {
        size_t size = (size_t)st.st_size, n = size < PL_BUF ? size : PL_BUF;
        const char *why;
        if (!read_exactly(fd, buf, n, &why))
            lfail(ctx, path, "%s", why);
        else
            im = load_opened(ctx, fd, path, buf, n, size, k, delay_cs, opts);
    }
    rs_free(ctx, buf);
    close(fd);
    return im;
}

RsImage *img_load_file(RsCtx *ctx, const char *path, const ImgLoadOpts *opts)
{
    return img_load_frame_file(ctx, path, 0, NULL, opts);
}

void img_anim_free(RsCtx *ctx, ImgAnim *a)
{
    if (!a)
        return;
    for (int i = 0; i < a->nframes; i++)
        rs_image_free(ctx, a->frames[i]);
    rs_free(ctx, a->frames);
    rs_free(ctx, a->delays);
    rs_free(ctx, a);
}

/* Append a frame (owned) to an animation, growing its arrays. */
static int anim_push(RsCtx *ctx, ImgAnim *a, RsImage *im, int delay)
{
    int cap = a->nframes + 1;
    RsImage **f = rs_realloc(ctx, a->frames, (size_t)cap * sizeof *f);
    if (!f)
        return RS_ERR;
    a->frames = f;
    int *d = rs_realloc(ctx, a->delays, (size_t)cap * sizeof *d);
    if (!d)
        return RS_ERR;
    a->delays = d;
    a->frames[a->nframes] = im;
    a->delays[a->nframes] = delay;
    a->nframes++;
    return RS_OK;
}

/* Every frame of a GIF, each cloned from the reader's screen. */
static int anim_gif(RsCtx *ctx, ImgAnim *a, const uint8_t *p, size_t n, const char *name,
                    const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    ImgGifReader *r = img_gif_open(ctx, p, n, name, opts);
    if (!r)
        return RS_ERR;
    img_gif_info(r, &a->w, &a->h, NULL);
    size_t each = (size_t)a->w * (size_t)a->h * 4, total = 0;
    const RsImage *scr;
    int delay, rc;
    while ((rc = img_gif_next(ctx, r, &scr, &delay)) == 1) {
        char t[40];
        size_text(t, sizeof t, l.total);
        total += each;
        if (total > l.total) {
            rc = lfail(ctx, name, "the frames together are larger than the limit of %s", t);
            break;
        }
        RsImage *c = rs_image_clone(ctx, scr);
        if (!c || anim_push(ctx, a, c, delay) != RS_OK) {
            rs_image_free(ctx, c);
            rc = lfail(ctx, name, "out of memory");
            break;
        }
    }
    img_gif_info(r, NULL, NULL, &a->loop);
    img_gif_close(ctx, r);
    return rc == 0 ? RS_OK : rc;
}

ImgAnim *img_load_anim_mem(RsCtx *ctx, const void *data, size_t n, const char *name,
                           const ImgLoadOpts *opts)
{
    ImgAnim *a = rs_calloc(ctx, 1, sizeof *a);
    if (!a) {
        lfail(ctx, name, "out of memory");
        return NULL;
    }
    a->loop = -1;
    int rc;
    if (img_detect(data, n) == IMG_FORMAT_GIF) {
        rc = anim_gif(ctx, a, data, n, name, opts);
    } else {
        RsImage *im = img_load_mem(ctx, data, n, name, opts);
        rc = im ? anim_push(ctx, a, im, 0) : RS_ERR;
        if (im && rc != RS_OK) {
            rs_image_free(ctx, im);
            lfail(ctx, name, "out of memory");
        }
        if (im) {
            a->w = im->w;
            a->h = im->h;
        }
    }
    if (rc != RS_OK) {
        img_anim_free(ctx, a);
        return NULL;
    }
    return a;
}

ImgAnim *img_load_anim_file(RsCtx *ctx, const char *path, const ImgLoadOpts *opts)
{
    Lim l;
    lim_from(opts, &l);
    size_t n;
    uint8_t *buf = read_file(ctx, path, &l, &n);
    if (!buf)
        return NULL;
    ImgAnim *a = img_load_anim_mem(ctx, buf, n, path, opts);
    rs_free(ctx, buf);
    return a;
}
