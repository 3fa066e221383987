/* bi_io_web: webpage(path, title:, images: [...]) — a valid HTML5 page that
 * lays out images optimized for the web.
 *
 * For every entry (a file name, an image value, or [source, alt, width]) it
 * writes two PNG files beside the page: the 1x file at the display width
 * and the 2x file at twice that (never larger than the original), both
 * resized with Lanczos-3 and optimized (lossless, or quantized with
 * colors:). The page shows each image with width, height, alt text and a
 * srcset of both files, then a table of original vs optimized size and
 * format. Everything is checked and computed before the first file is
 * written; if a write fails, the files this call already wrote are removed
 * again. The work in progress lives in I->io, so an error raised half-way
 * (a limit, a bad file) leaks nothing: the next call or bi_io_free frees it. */
#include "builtins/bi_image.h"
#include "bi_io_priv.h"
#include "codec/png_io.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

enum { W_PATH, W_TITLE, W_IMAGES, W_WIDTH, W_COLORS, W_DITHER, W_OPTIMIZE, W_INTRO };

/* One image of the page. */
typedef struct WebItem {
    Value entry;          /* the list item (kept alive by the argument list) */
    const char *source;   /* the file name given, or NULL for an image value */
    char path[4096];      /* the source's name (files only) */
    const char *alt;      /* alt text (a string value's chars, or the stem) */
    int width;            /* display width asked for, 0 = default */
    const RsImage *orig;  /* the original pixels (owned_orig or the value's) */
    RsImage *owned_orig;  /* loaded from the file, owned */
    IoInfo orig_info;     /* what the source file is */
    RsImage *v[2];        /* 1x and 2x pixels, owned (v[1] NULL: the original itself) */
    int w[2], h[2];       /* their sizes; w[1] == 0: no 2x file */
    char stem[64];        /* file stem for the outputs */
    char file[2][96];     /* output names, relative to the page */
    PngOptInfo info[2];   /* what the optimizer wrote */
} WebItem;

/* The call in progress (in I->io). */
typedef struct WebJob {
    WebItem *items;
    int n;
    char (*written)[4096]; /* files written by this call, for removal on failure */
    int nwritten;
    StrBuf html;
    RsCtx *ctx;            /* the interpreter's (for removing files) */
} WebJob;

struct BiIO {
    WebJob *job;
};

void io_web_release(Interp *I)
{
    if (!I->io || !I->io->job)
        return;
    WebJob *j = I->io->job;
    for (int i = 0; i < j->n; i++) {
        rs_image_free(&I->rs, j->items[i].owned_orig);
        rs_image_free(&I->rs, j->items[i].v[0]);
        rs_image_free(&I->rs, j->items[i].v[1]);
    }
    rs_free(&I->rs, j->items);
    rs_free(&I->rs, j->written);
    sb_free(&j->html);
    rs_free(&I->rs, j);
    I->io->job = NULL;
}

void io_web_free(Interp *I)
{
    io_web_release(I);
    rs_free(&I->rs, I->io);
    I->io = NULL;
}

/* A new empty job for n images in I->io (freeing a failed call's first). */
static WebJob *job_new(Interp *I, int n)
{
    if (!I->io) {
        I->io = rs_calloc(&I->rs, 1, sizeof *I->io);
        if (!I->io)
            interp_rs_fail(I, RS_ERR);
    }
    io_web_release(I);
    WebJob *j = rs_calloc(&I->rs, 1, sizeof *j);
    if (!j)
        interp_rs_fail(I, RS_ERR);
    I->io->job = j;
    j->ctx = &I->rs;
    j->items = rs_calloc(&I->rs, (size_t)n, sizeof *j->items);
    j->written = rs_calloc(&I->rs, (size_t)n * 2 + 1, sizeof *j->written);
    if (!j->items || !j->written)
        interp_rs_fail(I, RS_ERR);
    j->n = n;
    sb_init(&j->html);
    return j;
}

/* {====== Entries ======} */

/* The stem of a file name: its base name without the extension, in lower
 * case, with runs of anything but letters, digits, '-' and '_' turned into
 * one '-' (so it is safe in a URL as it is). */
static void make_stem(const char *name, char *out, size_t cap)
{
    const char *base = strrchr(name, '/');
    base = base ? base + 1 : name;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot > base ? (size_t)(dot - base) : strlen(base), k = 0;
    for (size_t i = 0; i < n && k + 1 < cap; i++) {
        unsigned char c = (unsigned char)base[i];
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '-' || c == '_';
        if (ok || (k > 0 && out[k - 1] != '-'))
            out[k++] = ok ? (char)(c >= 'A' && c <= 'Z' ? c + 32 : c) : '-';
    }
    while (k > 0 && out[k - 1] == '-')
        k--;
    out[k] = 0;
    /* long names (an alt text) are cut after the last word that fits */
    if (k > 24) {
        char *cut = out + 24;
        while (cut > out + 8 && *cut != '-')
            cut--;
        *cut = 0;
    }
}

/* Raise "bad argument 'images' ... (item k: ...)". */
static _Noreturn void item_error(Interp *I, BiArgs *a, int k, const char *what, Value got)
{
    bi_arg_error(I, a, W_IMAGES, "item %d: %s, got %s", k + 1, what, val_type_name(got));
}

/* Read entry k: "file.png", an image, or [source, alt, width]. */
static void read_entry(Interp *I, BiArgs *a, int k, Value e, WebItem *it)
{
    const char *shape = "a file name, an image or a list [source, alt, width] expected";
    Value src = e, alt = val_nil(), width = val_nil();
    if (val_is(e, OBJ_LIST)) {
        ObjList *l = AS_LIST(e);
        if (l->len < 1 || l->len > 3)
            bi_arg_error(I, a, W_IMAGES, "item %d: a list [source, alt, width] of 1 to 3 values "
                                         "expected, got %d values", k + 1, l->len);
        src = l->items[0];
        alt = l->len > 1 ? l->items[1] : val_nil();
        width = l->len > 2 ? l->items[2] : val_nil();
    }
    if (!val_is(src, OBJ_STR) && !bi_image_of(src))
        item_error(I, a, k, shape, src);
    if (alt.type != VAL_NIL && !val_is(alt, OBJ_STR))
        item_error(I, a, k, "the alt text must be a string", alt);
    if (width.type != VAL_NIL) {
        if (width.type != VAL_NUM)
            item_error(I, a, k, "the width must be a number", width);
        double w = bi_to_int(width.as.num);
        if (!(w >= 1 && w <= I->lim.max_side))
            bi_arg_error(I, a, W_IMAGES, "item %d: width must be 1..%d, got %g", k + 1,
                         I->lim.max_side, width.as.num);
        it->width = (int)w;
    }
    it->entry = e;
    it->source = val_is(src, OBJ_STR) ? AS_STR(src)->chars : NULL;
    if (it->source && !it->source[0])
        bi_arg_error(I, a, W_IMAGES, "item %d: the file name is empty", k + 1);
    const char *flaw = it->source ? bi_name_flaw(AS_STR(src)) : NULL;
    if (flaw)
        bi_arg_error(I, a, W_IMAGES, "item %d: %s", k + 1, flaw);
    it->orig = it->source ? NULL : bi_image_of(src)->rgba;
    it->alt = alt.type != VAL_NIL ? AS_STR(alt)->chars : NULL;
    make_stem(it->source ? it->source : it->alt ? it->alt : "", it->stem, sizeof it->stem);
    if (!it->stem[0])
        snprintf(it->stem, sizeof it->stem, "image-%d", k + 1);
    if (!it->alt)
        it->alt = it->stem;
}

/* Load a file entry with the interpreter's limits. */
static void load_source(Interp *I, BiArgs *a, WebItem *it)
{
    snprintf(it->path, sizeof it->path, "%s", it->source);
    if (rs_check_name(&I->rs, it->path, "read") != RS_OK ||
        io_identify(I, it->path, &it->orig_info) != RS_OK)
        bi_io_fail(I, a->node[W_IMAGES]);
    ImgLoadOpts lo = {.max_side = I->lim.max_side, .max_bytes = I->lim.max_pixel_bytes};
    size_t n;
    unsigned char *data = rs_read_file(&I->rs, it->path, IMG_LOAD_MAX_FILE, "load", &n);
    if (!data)
        bi_io_fail(I, a->node[W_IMAGES]);
    it->owned_orig = img_load_mem(&I->rs, data, n, it->path, &lo);
    rs_free(&I->rs, data);
    if (!it->owned_orig)
        bi_io_fail(I, a->node[W_IMAGES]);
    it->orig = it->owned_orig;
}

/* {====== Sizes and files ======} */

/* The 1x size (display width, never wider than the original) and the 2x
 * size (twice that, at most the original), heights keeping the aspect. */
static void plan_sizes(WebItem *it, int page_width)
{
    int ow = it->orig->w, oh = it->orig->h;
    int w = it->width ? it->width : page_width ? page_width : (ow + 1) / 2;
    w = w > ow ? ow : w;
    int w2 = 2 * w > ow ? ow : 2 * w;
    it->w[0] = w;
    it->h[0] = (int)((2LL * w * oh + ow) / (2LL * ow));
    it->h[0] = it->h[0] < 1 ? 1 : it->h[0];
    it->w[1] = w2 > w ? w2 : 0;
    it->h[1] = w2 == ow ? oh : (int)((2LL * w2 * oh + ow) / (2LL * ow));
}

/* Is name already taken by an earlier item's file? */
static bool name_taken(const WebJob *j, int upto, const char *name)
{
    for (int i = 0; i < upto; i++)
        for (int k = 0; k < 2; k++)
            if (strcmp(j->items[i].file[k], name) == 0)
                return true;
    return false;
}

/* Output names "stem-W.png", made unique with "-2", "-3", ... */
static void plan_names(WebJob *j, int i)
{
    WebItem *it = &j->items[i];
    char stem[80];
    snprintf(stem, sizeof stem, "%s", it->stem);
    for (int n = 2;; n++) {
        snprintf(it->file[0], sizeof it->file[0], "%s-%d.png", stem, it->w[0]);
        if (it->w[1])
            snprintf(it->file[1], sizeof it->file[1], "%s-%d.png", stem, it->w[1]);
        if (!name_taken(j, i, it->file[0]) && (!it->w[1] || !name_taken(j, i, it->file[1])))
            return;
        snprintf(stem, sizeof stem, "%s-%d", it->stem, n);
    }
}

/* The directory part of the page's path ("" for none), with its slash. */
static void dir_of(const char *path, char *out, size_t cap)
{
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path) + 1 : 0;
    snprintf(out, cap, "%.*s", (int)n, path);
}

/* Resize the variants of every item. RS_OK or an error. */
static int make_variants(Interp *I, WebJob *j)
{
    for (int i = 0; i < j->n; i++) {
        WebItem *it = &j->items[i];
        for (int k = 0; k < 2; k++) {
            if (!it->w[k] || (it->w[k] == it->orig->w && it->h[k] == it->orig->h))
                continue; /* no file, or the original's pixels as they are */
            it->v[k] = img_resize(&I->rs, it->orig, it->w[k], it->h[k], IMG_RS_LANCZOS3);
            if (!it->v[k])
                return I->rs.stopped ? RS_STOP : RS_ERR;
        }
    }
    return RS_OK;
}

/* Remove the files this call wrote (after a failure). */
static void unwrite(WebJob *j)
{
    char err[sizeof j->ctx->err];
    memcpy(err, j->ctx->err, sizeof err); /* removing is not the failure to report */
    for (int i = 0; i < j->nwritten; i++)
        rs_remove_output(j->ctx, j->written[i]);
    memcpy(j->ctx->err, err, sizeof err);
    j->nwritten = 0;
}

/* Write every variant; on failure remove what was written. */
static int write_variants(Interp *I, WebJob *j, const char *dir, const IoPng *o)
{
    for (int i = 0; i < j->n; i++) {
        WebItem *it = &j->items[i];
        for (int k = 0; k < 2; k++) {
            if (!it->w[k])
                continue;
            char *path = j->written[j->nwritten];
            int len = snprintf(path, sizeof j->written[0], "%s%s", dir, it->file[k]);
            if (len < 0 || (size_t)len >= sizeof j->written[0]) {
                unwrite(j);
                return rs_fail(&I->rs, "cannot write '%s%s': the path is too long", dir,
                               it->file[k]);
            }
            if (strcmp(path, it->path) == 0) {
                unwrite(j);
                return rs_fail(&I->rs, "'%s' would overwrite its own source; rename the source",
                               path);
            }
            const RsImage *px = it->v[k] ? it->v[k] : it->orig;
            int rc = io_png_write(I, path, px, o, &it->info[k], NULL);
            if (rc != RS_OK) {
                unwrite(j);
                return rc;
            }
            j->nwritten++;
        }
    }
    return RS_OK;
}

/* {====== HTML ======} */

/* Text with &, <, >, " and ' escaped. */
static void html_text(StrBuf *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': sb_puts(b, "&amp;"); break;
        case '<': sb_puts(b, "&lt;"); break;
        case '>': sb_puts(b, "&gt;"); break;
        case '"': sb_puts(b, "&quot;"); break;
        case '\'': sb_puts(b, "&#39;"); break;
        default: sb_add(b, s, 1);
        }
    }
}

/* 441345 -> "441,345". */
static void with_commas(char *buf, size_t cap, long v)
{
    char digits[32];
    int n = snprintf(digits, sizeof digits, "%ld", v < 0 ? 0 : v), k = 0;
    for (int i = 0; i < n && k + 2 < (int)cap; i++) {
        if (i > 0 && (n - i) % 3 == 0)
            buf[k++] = ',';
        buf[k++] = digits[i];
    }
    buf[k] = 0;
}

static void html_bytes(StrBuf *b, long v)
{
    char s[40];
    with_commas(s, sizeof s, v);
    sb_printf(b, "<td class=\"num\">%s B</td>", s);
}

/* The format label of what the optimizer wrote. */
static void written_label(const PngOptInfo *pi, char *buf, size_t cap)
{
    IoInfo in = {.format = IMG_FORMAT_PNG, .color_type = pi->color_type,
                 .bit_depth = pi->bit_depth, .palette = pi->ncolors, .trns = pi->trns};
    io_format_label(&in, buf, cap);
}

static const char *const page_css =
    "body{font-family:system-ui,sans-serif;margin:2rem auto;max-width:72rem;padding:0 1rem;"
    "color:#222;background:#f6f6f4}\n"
    ".gallery{display:flex;flex-wrap:wrap;gap:1.5rem;align-items:flex-start}\n"
    "figure{margin:0;padding:.6rem;background:#fff;border:1px solid #ddd;max-width:100%}\n"
    "figure img{display:block;max-width:100%;height:auto}\n"
    "figcaption{margin-top:.4rem;font-size:.9rem;color:#555}\n"
    ".scroll{overflow-x:auto}\n"
    "table{border-collapse:collapse;margin-top:1rem;background:#fff;font-size:.9rem}\n"
    "th,td{border:1px solid #ccc;padding:.3rem .6rem;text-align:left;vertical-align:top}\n"
    "td.num{text-align:right;white-space:nowrap;font-variant-numeric:tabular-nums}\n";

static void html_head(StrBuf *b, const char *title)
{
    sb_puts(b, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
               "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
               "<title>");
    html_text(b, title);
    sb_puts(b, "</title>\n<style>\n");
    sb_puts(b, page_css);
    sb_puts(b, "</style>\n</head>\n<body>\n<h1>");
    html_text(b, title);
    sb_puts(b, "</h1>\n");
}

/* A 2x descriptor: "2x", or the true density when the original is smaller. */
static void density(char *buf, size_t cap, int w2, int w1)
{
    if (w2 == 2 * w1)
        snprintf(buf, cap, "2x");
    else
        snprintf(buf, cap, "%.3gx", floor((double)w2 / w1 * 100) / 100);
}

static void html_figure(StrBuf *b, const WebItem *it)
{
    sb_printf(b, "<figure>\n<img src=\"%s\"", it->file[0]);
    if (it->w[1]) {
        char d[16];
        density(d, sizeof d, it->w[1], it->w[0]);
        sb_printf(b, " srcset=\"%s 1x, %s %s\"", it->file[0], it->file[1], d);
    }
    sb_printf(b, " width=\"%d\" height=\"%d\" alt=\"", it->w[0], it->h[0]);
    html_text(b, it->alt);
    sb_puts(b, "\">\n<figcaption>");
    html_text(b, it->alt);
    sb_puts(b, "</figcaption>\n</figure>\n");
}

/* The original's bytes and label: the file, or raw RGBA for an image value. */
static long orig_bytes(const WebItem *it, char *label, size_t cap)
{
    if (it->source) {
        io_format_label(&it->orig_info, label, cap);
        return it->orig_info.bytes;
    }
    snprintf(label, cap, "image value (raw RGBA)");
    return (long)it->orig->w * it->orig->h * 4;
}

/* One cell of a file: "600&times;400 PNG RGB 8-bit" (format on its own line). */
static void html_file_cell(StrBuf *b, int w, int h, const char *label)
{
    sb_printf(b, "<td>%d&times;%d<br>", w, h);
    html_text(b, label);
    sb_puts(b, "</td>");
}

static void html_row(StrBuf *b, const WebItem *it, long *tot)
{
    char label[96];
    long ob = orig_bytes(it, label, sizeof label);
    sb_puts(b, "<tr><th scope=\"row\">");
    html_text(b, it->source ? it->source : it->alt);
    sb_puts(b, "</th>");
    html_file_cell(b, it->orig->w, it->orig->h, label);
    html_bytes(b, ob);
    tot[0] += ob;
    for (int k = 0; k < 2; k++) {
        if (!it->w[k]) {
            sb_puts(b, "<td>none (the 1x file is the original size)</td><td class=\"num\"></td>");
            continue;
        }
        written_label(&it->info[k], label, sizeof label);
        html_file_cell(b, it->w[k], it->h[k], label);
        html_bytes(b, (long)it->info[k].bytes);
        tot[1 + k] += (long)it->info[k].bytes;
    }
    long big = (long)it->info[it->w[1] ? 1 : 0].bytes;
    sb_printf(b, "<td class=\"num\">%.1f%%</td></tr>\n", ob > 0 ? 100.0 * big / ob : 0.0);
}

static void html_table(StrBuf *b, const WebJob *j)
{
    sb_puts(b, "<h2>Original and optimized files</h2>\n<div class=\"scroll\">\n<table>\n"
               "<thead><tr><th scope=\"col\">Image</th><th scope=\"col\">Original</th>"
               "<th scope=\"col\">Bytes</th><th scope=\"col\">Optimized 1x</th>"
               "<th scope=\"col\">Bytes</th><th scope=\"col\">Optimized 2x</th>"
               "<th scope=\"col\">Bytes</th><th scope=\"col\">2x vs original</th>"
               "</tr></thead>\n<tbody>\n");
    long tot[3] = {0, 0, 0};
    for (int i = 0; i < j->n; i++)
        html_row(b, &j->items[i], tot);
    sb_puts(b, "</tbody>\n<tfoot><tr><th scope=\"row\">Total</th><td></td>");
    html_bytes(b, tot[0]);
    sb_puts(b, "<td></td>");
    html_bytes(b, tot[1]);
    sb_puts(b, "<td></td>");
    html_bytes(b, tot[2]);
    sb_puts(b, "<td></td></tr></tfoot>\n</table>\n</div>\n");
}

static void html_page(StrBuf *b, const WebJob *j, const char *title, const char *intro)
{
    html_head(b, title);
    sb_puts(b, "<main>\n");
    if (intro) {
        sb_puts(b, "<p>");
        html_text(b, intro);
        sb_puts(b, "</p>\n");
    }
    sb_puts(b, "<section class=\"gallery\">\n");
    for (int i = 0; i < j->n; i++)
        html_figure(b, &j->items[i]);
    sb_puts(b, "</section>\n");
    html_table(b, j);
    sb_puts(b, "</main>\n</body>\n</html>\n");
}

/* Write the page text atomically. */
static int write_page(Interp *I, const char *path, const StrBuf *b)
{
    char *tmp;
    FILE *f = rs_atomic_open(&I->rs, path, &tmp);
    if (!f)
        return RS_ERR;
    bool ok = fwrite(b->s, 1, b->len, f) == b->len;
    return rs_atomic_close(&I->rs, f, tmp, path, ok);
}

/* {====== The builtin ======} */

/* One record per image: its files, sizes and bytes. */
static Value result_list(Interp *I, const WebJob *j)
{
    static const char *const names[] = {"src", "src2x", "width", "height", "bytes", "bytes2x",
                                        "original", "original_bytes", "format"};
    Value out = val_list(I, j->n);
    for (int i = 0; i < j->n; i++) {
        const WebItem *it = &j->items[i];
        char label[96];
        long ob = orig_bytes(it, label, sizeof label);
        char fmt[96];
        written_label(&it->info[0], fmt, sizeof fmt);
        Value v[9] = {val_cstr(I, it->file[0]), it->w[1] ? val_cstr(I, it->file[1]) : val_nil(),
                      val_num(it->w[0]), val_num(it->h[0]), val_num((double)it->info[0].bytes),
                      it->w[1] ? val_num((double)it->info[1].bytes) : val_nil(),
                      val_cstr(I, label), val_num((double)ob), val_cstr(I, fmt)};
        val_list_push(I, AS_LIST(out), val_record(I, 9, names, v));
    }
    return out;
}

/* Check the page's own arguments (before anything is read or written). */
static void check_page_args(Interp *I, BiArgs *a, IoPng *o)
{
    const char *path = bi_path_arg(I, a, W_PATH, "write");
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    if (!path[0])
        bi_arg_error(I, a, W_PATH, "file name must not be empty");
    if (!dot || (slash && dot < slash) || (strcasecmp(dot, ".html") && strcasecmp(dot, ".htm")))
        bi_arg_error(I, a, W_PATH, "the page must be an .html file, got '%s'", path);
    if (a->given[W_WIDTH] && (bi_int(I, a, W_WIDTH) < 1 ||
                              bi_int(I, a, W_WIDTH) > I->lim.max_side))
        bi_arg_error(I, a, W_WIDTH, "width must be 1..%d, got %d", I->lim.max_side,
                     bi_int(I, a, W_WIDTH));
    memset(o, 0, sizeof *o);
    if (a->given[W_COLORS]) {
        o->colors = bi_int(I, a, W_COLORS);
        if (qz_check_colors(&I->rs, o->colors) != RS_OK)
            bi_arg_error(I, a, W_COLORS, "%s", I->rs.err);
    }
    o->optimize = bi_bool(a, W_OPTIMIZE);
    if (a->given[W_DITHER]) {
        o->dither = io_dither_arg(I, a, W_DITHER);
        if (!o->colors)
            bi_arg_error(I, a, W_DITHER, "dither: needs colors: (a lossless PNG is not dithered)");
    }
    if (AS_LIST(a->v[W_IMAGES])->len == 0)
        bi_arg_error(I, a, W_IMAGES, "the list of images is empty");
}

/* webpage(path, title:, images:, width:, colors:, dither:, optimize:, intro:) */
Value bi_webpage(Interp *I, BiArgs *a)
{
    IoPng o;
    check_page_args(I, a, &o);
    ObjList *l = AS_LIST(a->v[W_IMAGES]);
    WebItem probe;
    for (int k = 0; k < l->len; k++) { /* every entry's shape, before any work */
        memset(&probe, 0, sizeof probe);
        read_entry(I, a, k, l->items[k], &probe);
    }
    char page[4096], dir[4096];
    snprintf(page, sizeof page, "%s", bi_str(a, W_PATH));
    dir_of(page, dir, sizeof dir);
    WebJob *j = job_new(I, l->len);
    int width = a->given[W_WIDTH] ? bi_int(I, a, W_WIDTH) : 0;
    for (int k = 0; k < j->n; k++) {
        WebItem *it = &j->items[k];
        read_entry(I, a, k, l->items[k], it);
        if (it->source)
            load_source(I, a, it);
        plan_sizes(it, width);
        plan_names(j, k);
    }
    int rc = make_variants(I, j);
    if (rc == RS_OK)
        rc = write_variants(I, j, dir, &o);
    if (rc != RS_OK)
        io_write_fail(I, a, W_PATH, -1, rc);
    html_page(&j->html, j, bi_str(a, W_TITLE)[0] ? bi_str(a, W_TITLE) : "Images",
              a->given[W_INTRO] ? bi_str(a, W_INTRO) : NULL);
    if (write_page(I, page, &j->html) != RS_OK) {
        unwrite(j);
        io_write_fail(I, a, W_PATH, -1, RS_ERR);
    }
    Value out = result_list(I, j);
    io_web_release(I);
    I->nsaved += 1;
    return out;
}
