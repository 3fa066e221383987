/* bi_io: images for the web — the PNG side of save(), save_image() for image
 * values, identify() of a file, and the quality measures psnr() and
 * color_count(). The geometry and quantizing builtins are in bi_io_geom.c,
 * webpage() in bi_io_web.c; this file gathers their tables into
 * bi_io_table. docs/lang/web.md is the user's reference. */
#include "builtins/bi_image.h"
#include "bi_io_priv.h"
#include "bi_compare.h"
#include "codec/png_io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

/* {====== Domain state ======} */

int bi_io_init(Interp *I)
{
    I->io = NULL; /* created by webpage() on first use */
    return 0;
}

void bi_io_free(Interp *I)
{
    io_web_free(I);
}

void bi_io_mark(Interp *I)
{
    (void)I; /* the domain holds no values between calls */
}

/* {====== Options ======} */

QzDither io_dither_arg(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    if (v.type == VAL_NIL)
        return QZ_DITHER_NONE;
    if (v.type == VAL_BOOL)
        return v.as.b ? QZ_DITHER_FS : QZ_DITHER_NONE;
    if (!val_is(v, OBJ_STR))
        bi_arg_error(I, a, i,
                     "dither must be true, false, \"none\", \"ordered\" or \"floyd-steinberg\", "
                     "got %s", val_type_name(v));
    QzDither d;
    if (qz_dither_parse(&I->rs, AS_STR(v)->chars, &d) != RS_OK)
        bi_arg_error(I, a, i, "%s", I->rs.err);
    return d;
}

int io_filter_arg(Interp *I, BiArgs *a, int i)
{
    int f = img_resample_parse(bi_str(a, i));
    if (f < 0)
        bi_arg_error(I, a, i,
                     "unknown filter '%s' (use \"nearest\", \"bilinear\", \"bicubic\" or "
                     "\"lanczos\")", bi_str(a, i));
    return f;
}

int io_anchor_arg(Interp *I, BiArgs *a, int i)
{
    int k = img_anchor_parse(bi_str(a, i));
    if (k < 0)
        bi_arg_error(I, a, i,
                     "unknown anchor '%s' (use \"center\", \"top\", \"bottom\", \"left\", "
                     "\"right\", \"top-left\", ... or \"nw\", \"n\", \"ne\", ...)", bi_str(a, i));
    return k;
}

void io_check_size(Interp *I, BiArgs *a, int i, long w, long h)
{
    if (w < 1 || h < 1)
        bi_arg_error(I, a, i, "size %ldx%ld: each side must be at least 1", w, h);
    if (w > I->lim.max_side || h > I->lim.max_side)
        bi_arg_error(I, a, i, "size %ldx%ld is larger than the limit of %d pixels per side", w,
                     h, I->lim.max_side);
    if ((double)w * (double)h * 4 > (double)I->lim.max_pixel_bytes)
        bi_arg_error(I, a, i, "size %ldx%ld is larger than the limit of %zu MiB of pixels", w,
                     h, I->lim.max_pixel_bytes >> 20);
}

void io_png_args(Interp *I, BiArgs *a, int ic, int id, int io, int ik, IoPng *o)
{
    memset(o, 0, sizeof *o);
    if (a->given[ic]) {
        int c = bi_int(I, a, ic);
        if (qz_check_colors(&I->rs, c) != RS_OK)
            bi_arg_error(I, a, ic, "%s", I->rs.err);
        o->colors = c;
    }
    o->optimize = bi_bool(a, io);
    if (a->given[ik]) {
        double kb = bi_num(a, ik);
        if (!(kb > 0) || !isfinite(kb))
            bi_arg_error(I, a, ik, "max_kb must be above 0, got %g", kb);
        if (o->colors)
            bi_arg_error(I, a, ik, "max_kb: chooses the number of colours itself; leave out "
                                   "colors:");
        double bytes = floor(kb * 1024);
        o->max_bytes = bytes < 1 ? 1 : bytes > 1e15 ? (size_t)1e15 : (size_t)bytes;
    }
    if (a->given[id]) {
        o->dither = io_dither_arg(I, a, id);
        if (!o->colors && !o->max_bytes)
            bi_arg_error(I, a, id, "dither: needs colors: or max_kb: (a lossless PNG is not "
                                   "dithered)");
    }
}

/* {====== Writing ======} */

/* The quantizer png_opt calls for colors: and max_kb:. */
static RsIndexed *quantize_cb(RsCtx *ctx, void *ud, const RsImage *img, int ncolors)
{
    return qz_quantize(ctx, img, ncolors, *(const QzDither *)ud);
}

void io_png_level(Interp *I, BiArgs *a, int il, IoPng *o)
{
    if (!a->given[il])
        return;
    int l = bi_int(I, a, il);
    if (l < 0 || l > 9)
        bi_arg_error(I, a, il, "compression must be 0 (none) to 9 (smallest), got %d", l);
    if (o->optimize)
        bi_arg_error(I, a, il, "compression: is for a plain save; optimize: true searches the "
                               "compression settings itself");
    o->level_set = true;
    o->level = l;
}

/* Effort of the optimizer: one quick encoding unless optimize: true asks
 * for the thorough search. The quick one already picks gray, palette or RGB
 * and the bit depth by content and compresses at compression: (default 6);
 * the search also tries every filter strategy and zlib's and libdeflate's
 * slowest settings (docs/lang/web.md has the numbers). */
static int effort_of(const IoPng *o)
{
    return o->optimize ? PNG_OPT_DEFAULT : 0;
}

int io_png_write(Interp *I, const char *path, const RsImage *im, const IoPng *o,
                 PngOptInfo *info, int *ncolors_out)
{
    PngOptOpts po = {.effort = effort_of(o), .level_set = o->level_set, .level = o->level};
    PngOptInfo tmp;
    QzDither d = o->dither;
    if (!info)
        info = &tmp;
    int nc = 0, rc;
    if (o->max_bytes)
        rc = png_opt_save_max_bytes(&I->rs, path, im, o->max_bytes, quantize_cb, &d, &po, &nc,
                                    info);
    else if (o->colors)
        rc = png_opt_save_colors(&I->rs, path, im, o->colors, quantize_cb, &d, &po, info);
    else
        rc = png_opt_save(&I->rs, path, im, &po, info);
    if (o->colors && rc == RS_OK)
        nc = o->colors;
    if (ncolors_out)
        *ncolors_out = nc;
    return rc;
}

void io_write_fail(Interp *I, BiArgs *a, int ipath, int iother, int rc)
{
    if (rc == RS_STOP || I->rs.stopped)
        interp_rs_fail(I, RS_STOP);
    const char *name = I->cur_bi ? I->cur_bi->name : "save";
    /* png_opt words every failure "cannot write 'x': reason"; only a reason
     * other than memory is an I/O error */
    bool io = strncmp(I->rs.err, "cannot write", 12) == 0 && !strstr(I->rs.err, "out of memory");
    int i = io ? ipath : iother;
    const Ast *at = i >= 0 && a->node[i] ? a->node[i] : a->call;
    interp_raise(I, io ? 74 : 70, at, "%s: %s", name, I->rs.err);
}

void io_require_png(Interp *I, BiArgs *a, int i, const char *path)
{
    if (!path[0])
        bi_arg_error(I, a, i, "file name must not be empty");
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || strcasecmp(dot, ".png") != 0)
        bi_arg_error(I, a, i, "cannot save '%s': an image value is saved as PNG (name it .png)",
                     path);
}

/* "background, photo, title": the layer names, for messages. */
static void layer_names(const ImgDoc *d, char *buf, size_t cap)
{
    buf[0] = 0;
    for (int i = 0; i < d->nlayers; i++) {
        size_t n = strlen(buf);
        snprintf(buf + n, cap - n, "%s%s", i ? ", " : "", d->layers[i]->name);
    }
}

/* The picture save() writes: the composite, or one layer (argument il). */
static RsImage *picture_to_save(Interp *I, BiArgs *a, int il, bool *owned)
{
    ImgDoc *d = interp_doc(I);
    *owned = true;
    if (!a->given[il]) {
        const RsImage *view = img_doc_composite_view(d);
        if (view) { /* the one layer as it is: no copy */
            *owned = false;
            return (RsImage *)view;
        }
        RsImage *im = img_doc_composite(&I->rs, d);
        if (!im)
            interp_rs_fail(I, RS_ERR);
        return im;
    }
    const char *name = bi_str(a, il);
    int i = img_doc_find(d, name);
    if (i < 0) {
        char names[300];
        layer_names(d, names, sizeof names);
        bi_arg_error(I, a, il, "no layer called '%s' (the layers are: %s)", name, names);
    }
    RsImage *im = img_doc_render_layer(&I->rs, d, i);
    if (!im) {
        if (I->rs.stopped)
            interp_rs_fail(I, RS_STOP);
        bi_arg_error(I, a, il, "%s", I->rs.err);
    }
    return im;
}

enum { S_PATH, S_COLORS, S_DITHER, S_OPTIMIZE, S_MAXKB, S_LAYER, S_LOOP, S_DELAY, S_COMPRESSION };

void bi_io_save_png(Interp *I, BiArgs *a, const char *name)
{
    const char *path = bi_str(a, S_PATH);
    if (a->given[S_LOOP])
        bi_arg_error(I, a, S_LOOP, "loop: is for GIF files; '%s' is a PNG", path);
    if (a->given[S_DELAY])
        bi_arg_error(I, a, S_DELAY, "delay: is for GIF files; '%s' is a PNG", path);
    IoPng o;
    io_png_args(I, a, S_COLORS, S_DITHER, S_OPTIMIZE, S_MAXKB, &o);
    io_png_level(I, a, S_COMPRESSION, &o);
    bool owned;
    RsImage *im = picture_to_save(I, a, S_LAYER, &owned);
    int rc = io_png_write(I, name, im, &o, NULL, NULL);
    if (owned)
        rs_image_free(&I->rs, im);
    if (rc != RS_OK)
        io_write_fail(I, a, S_PATH, S_MAXKB, rc);
}

/* save_image(img, path, colors:, dither:, optimize:, max_kb:) */
static Value bi_save_image(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    const char *path = bi_path_arg(I, a, 1, "write");
    io_require_png(I, a, 1, path);
    IoPng o;
    io_png_args(I, a, 2, 3, 4, 5, &o);
    io_png_level(I, a, 6, &o);
    int rc = io_png_write(I, path, im->rgba, &o, NULL, NULL);
    if (rc != RS_OK)
        io_write_fail(I, a, 1, 5, rc);
    I->nsaved++;
    return val_nil();
}

/* {====== identify ======} */

const char *io_color_type_name(int ct)
{
    switch (ct) {
    case 0: return "gray";
    case 2: return "rgb";
    case 3: return "palette";
    case 4: return "gray+alpha";
    case 6: return "rgba";
    default: return "unknown";
    }
}

void io_format_label(const IoInfo *in, char *buf, size_t cap)
{
    if (in->format != IMG_FORMAT_PNG) {
        snprintf(buf, cap, "%s", img_format_name(in->format));
        return;
    }
    const char *ct = in->color_type == 3 ? "palette" : in->color_type == 0 ? "gray"
                   : in->color_type == 2 ? "RGB" : in->color_type == 4 ? "gray+alpha"
                   : in->color_type == 6 ? "RGBA" : "?";
    if (in->color_type == 3)
        snprintf(buf, cap, "PNG palette, %d colours%s", in->palette, in->trns ? " + alpha" : "");
    else
        snprintf(buf, cap, "PNG %s %d-bit%s", ct, in->bit_depth,
                 in->trns ? " + transparent key" : "");
}

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Walk the chunks of a PNG file (after its signature). */
static int png_chunks(Interp *I, FILE *f, const char *path, IoInfo *o)
{
    uint8_t h[8], ihdr[13];
    bool have_ihdr = false;
    while (fread(h, 1, 8, f) == 8) {
        uint32_t len = be32(h);
        if (len > 0x7fffffffu)
            return rs_fail(&I->rs, "cannot read '%s': corrupt PNG chunk", path);
        if (o->nchunks < 64) {
            memcpy(o->chunks[o->nchunks], h + 4, 4);
            o->chunks[o->nchunks++][4] = 0;
        }
        if (memcmp(h + 4, "IHDR", 4) == 0 && len == 13 && fread(ihdr, 1, 13, f) == 13) {
            o->w = (int)(be32(ihdr) & 0x7fffffff);
            o->h = (int)(be32(ihdr + 4) & 0x7fffffff);
            o->bit_depth = ihdr[8];
            o->color_type = ihdr[9];
            o->interlaced = ihdr[12] != 0;
            have_ihdr = true;
            len = 0;
        }
        if (memcmp(h + 4, "PLTE", 4) == 0)
            o->palette = (int)(len / 3);
        if (memcmp(h + 4, "tRNS", 4) == 0)
            o->trns = true;
        if (memcmp(h + 4, "IEND", 4) == 0)
            break;
        if (fseek(f, (long)len + 4, SEEK_CUR) != 0)
            break;
    }
    if (!have_ihdr)
        return rs_fail(&I->rs, "cannot read '%s': truncated PNG file (no IHDR)", path);
    return RS_OK;
}

/* The frame size of a JPEG from its first SOFn marker. */
static int jpeg_size(Interp *I, FILE *f, const char *path, IoInfo *o)
{
    int c;
    fseek(f, 2, SEEK_SET);
    while ((c = fgetc(f)) != EOF) {
        if (c != 0xFF)
            continue;
        int m = fgetc(f);
        while (m == 0xFF)
            m = fgetc(f);
        if (m == EOF || m == 0xD9)
            break;
        if (m == 0x01 || (m >= 0xD0 && m <= 0xD8))
            continue;
        uint8_t s[7];
        if (fread(s, 1, 2, f) != 2)
            break;
        long len = s[0] << 8 | s[1];
        bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
        if (sof && fread(s, 1, 5, f) == 5) {
            o->h = s[1] << 8 | s[2];
            o->w = s[3] << 8 | s[4];
            return RS_OK;
        }
        if (len < 2 || fseek(f, len - 2, SEEK_CUR) != 0)
            break;
    }
    return rs_fail(&I->rs, "cannot read '%s': no frame size in the JPEG file", path);
}

int io_identify(Interp *I, const char *path, IoInfo *o)
{
    memset(o, 0, sizeof *o);
    o->color_type = -1;
    o->bit_depth = 8;
    FILE *f = rs_fopen_read(&I->rs, path, "read");
    if (!f)
        return RS_ERR;
    uint8_t head[16];
    size_t n = fread(head, 1, sizeof head, f);
    fseek(f, 0, SEEK_END);
    o->bytes = ftell(f);
    o->format = img_detect(head, n);
    int rc = RS_OK;
    if (o->format == IMG_FORMAT_PNG) {
        fseek(f, 8, SEEK_SET);
        rc = png_chunks(I, f, path, o);
    } else if (o->format == IMG_FORMAT_GIF && n >= 10) {
        o->w = head[6] | head[7] << 8;
        o->h = head[8] | head[9] << 8;
    } else if (o->format == IMG_FORMAT_JPEG) {
        rc = jpeg_size(I, f, path, o);
    } else {
        rc = rs_fail(&I->rs, "cannot read '%s': not a PNG, GIF or JPEG file", path);
    }
    fclose(f);
    return rc;
}

/* identify(path): what a PNG, GIF or JPEG file holds (a record). */
static Value bi_identify(Interp *I, BiArgs *a)
{
    const char *path = bi_path_arg(I, a, 0, "read");
    IoInfo in;
    if (io_identify(I, path, &in) != RS_OK)
        bi_io_fail(I, a->node[0]);
    bool png = in.format == IMG_FORMAT_PNG;
    Value chunks = val_list(I, in.nchunks);
    interp_push(I, chunks);
    for (int i = 0; i < in.nchunks; i++)
        val_list_push(I, AS_LIST(chunks), val_cstr(I, in.chunks[i]));
    static const char *const names[] = {"format", "width", "height", "bytes", "color_type",
                                        "bit_depth", "colors", "transparency", "interlaced",
                                        "chunks"};
    Value vals[10] = {
        val_cstr(I, img_format_name(in.format)), val_num(in.w), val_num(in.h),
        val_num((double)in.bytes), png ? val_cstr(I, io_color_type_name(in.color_type)) : val_nil(),
        png ? val_num(in.bit_depth) : val_nil(),
        png && in.color_type == 3 ? val_num(in.palette) : val_nil(), val_bool(in.trns),
        val_bool(in.interlaced), chunks};
    Value r = val_record(I, 10, names, vals);
    interp_popn(I, 1);
    return r;
}

/* {====== Quality ======} */

/* psnr(a, b): peak signal-to-noise ratio in dB (inf when equal). */
static Value bi_psnr(Interp *I, BiArgs *a)
{
    BgiImage *x = bi_image_arg(I, a, 0), *y = bi_image_arg(I, a, 1);
    if (x->w != y->w || x->h != y->h)
        bi_arg_error(I, a, 1, "the images differ in size (%dx%d and %dx%d)", x->w, x->h, y->w,
                     y->h);
    interp_steps(I, (uint64_t)x->w * (uint64_t)x->h / 64);
    return val_num(qz_psnr(x->rgba, y->rgba));
}

static int cmp_u32(const void *p, const void *q)
{
    uint32_t a = *(const uint32_t *)p, b = *(const uint32_t *)q;
    return (a > b) - (a < b);
}

/* color_count(img): distinct RGBA values (as ImageMagick's %k). */
static Value bi_color_count(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    size_t n = (size_t)im->w * (size_t)im->h;
    interp_steps(I, n / 16);
    uint32_t *v = rs_malloc(&I->rs, n * sizeof *v);
    if (!v)
        interp_rs_fail(I, RS_ERR);
    for (int y = 0, k = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++, k++) {
            const uint8_t *p = rs_px(im->rgba, x, y);
            v[k] = (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
        }
    qsort(v, n, sizeof *v, cmp_u32);
    size_t count = n > 0;
    for (size_t i = 1; i < n; i++)
        count += v[i] != v[i - 1];
    rs_free(&I->rs, v);
    return val_num((double)count);
}

/* {====== Table ======} */

const Builtin bi_io_table[] = {
    /* bi_io_geom.c: image values */
    {"resize", bi_resize, "img:image, w:int?, h:int?, filter:str=\"lanczos\", scale:num?",
     "A copy of img resized to w x h (one side given: the other keeps the aspect ratio; or "
     "scale: k) with nearest, bilinear, bicubic or lanczos filtering."},
    {"crop", bi_crop, "img:image, x:int, y:int, w:int, h:int",
     "A copy of the part of img inside the rectangle (clipped to the image)."},
    {"trim", bi_trim, "img:image, tolerance:int=0",
     "A copy of img without the uniform border (pixels within tolerance of the top-left one)."},
    {"extent", bi_extent,
     "img:image, w:int, h:int, anchor:str=\"center\", fill:color=TRANSPARENT",
     "img placed on a w x h canvas at the anchor (cropped when larger, new area filled)."},
    {"fit", bi_fit,
     "img:image, w:int, h:int, mode:str=\"contain\", anchor:str=\"center\", "
     "filter:str=\"lanczos\", background:color?",
     "img scaled into a w x h box: contain (inside; padded with background: when given), "
     "cover (fills the box, cropped at the anchor) or fill (stretched)."},
    {"quantize", bi_quantize, "img:image|list, colors:int=256, dither:any?",
     "img reduced to at most colors colours (median cut refined by k-means; dither: none, "
     "ordered or floyd-steinberg); a list of images shares one palette."},
    /* bi_io_geom.c: the document */
    {"image_size", bi_image_size, "w:int?, h:int?, filter:str=\"lanczos\", scale:num?",
     "Resample the whole document (every layer and mask) to w x h, like Image > Image Size."},
    {"canvas_size", bi_canvas_size,
     "w:int, h:int, anchor:str=\"center\", fill:color?",
     "Change the document's size without scaling (Image > Canvas Size): layers are placed at "
     "the anchor; the background's new area takes fill: (default the background colour)."},
    {"crop_canvas", bi_crop_canvas, "x:int, y:int, w:int, h:int",
     "Crop the whole document (every layer and mask) to the rectangle."},
    {"trim_canvas", bi_trim_canvas, "tolerance:int=0",
     "Crop the document to the bounding box of what differs from its top-left pixel."},
    /* this file */
    {"save_image", bi_save_image,
     "img:image, path:str, colors:int?, dither:any?, optimize:bool=false, max_kb:num?, "
     "compression:int?",
     "Write an image value as PNG (options as save(): colors: N quantizes, optimize: true "
     "finds the smallest lossless file, max_kb: the best quality that fits)."},
    {"identify", bi_identify, "path:str",
     "What a PNG, GIF or JPEG file holds: a record of format, width, height, bytes, "
     "color_type, bit_depth, colors, transparency, interlaced, chunks (written files first)."},
    {"psnr", bi_psnr, "a:image, b:image",
     "Peak signal-to-noise ratio of two images of the same size in dB (inf when equal)."},
    {"color_count", bi_color_count, "img:image", "The number of distinct RGBA colours."},
    /* bi_io_compare.c */
    {"compare", bi_compare, "a:image|str, b:image|str, " BI_COMPARE_OPTS ", diff:bool=true",
     "How alike two images (or image files; GIFs frame by frame) are: a record of match, why, "
     "same_size, exact, frames, pixels, changed, differing (beyond the YIQ threshold 0..1, "
     "not matched within shift: pixels, not anti-aliasing), antialiased, shifted, ratio, mae, "
     "mae_rgb, max_delta, psnr, ssim, ssim_min, bbox and the difference image diff; region: "
     "[x, y, w, h], mask: or color: confine it; exact:, max_diff: (default 0), "
     "max_diff_ratio:, max_mae:, min_psnr: and min_ssim: decide match."},
    /* bi_io_web.c */
    {"webpage", bi_webpage,
     "path:str, title:str=\"Images\", images:list, width:int?, colors:int?, dither:any?, "
     "optimize:bool=true, intro:str?",
     "Write an HTML5 page showing the images optimized for the web (1x and 2x files with "
     "srcset, width, height and alt text) and a table of original vs optimized size."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_io_consts[] = {
    {NULL, {0}, NULL},
};
