/* bi_canvas: the canvas, pixels, colour state and saving. */
#include "bi_image.h"
#include "builtins.h"
#include "builtins/image/bi_img.h"
#include "eval.h"
#include "codec/png_io.h"
#include "codec/png_opt.h"
#include "image/select.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* {====== Paths ======}
 * A builtin hands the file name as the script wrote it to the runtime,
 * whose file policy (core/confine.h, set up by the CLI) looks reads up in
 * the output folder, the script's folder and the sample images, puts
 * writes in the output folder and applies the sandbox's rules. Here the
 * name itself is checked, so a bad one is an error at its argument. */

const char *bi_name_flaw(const ObjStr *s)
{
    if (strlen(s->chars) != s->len)
        return "a file name cannot hold a NUL byte";
    for (size_t k = 0; k < s->len; k++)
        if ((unsigned char)s->chars[k] < 0x20 || s->chars[k] == 0x7f)
            return "a file name cannot hold control characters such as a newline";
    return NULL;
}

const char *bi_path_arg(Interp *I, BiArgs *a, int i, const char *verb)
{
    const ObjStr *s = AS_STR(a->v[i]);
    if (!s->len)
        bi_arg_error(I, a, i, "file name must not be empty");
    const char *flaw = bi_name_flaw(s);
    if (flaw)
        bi_arg_error(I, a, i, "%s", flaw);
    if (rs_check_name(&I->rs, s->chars, verb) != RS_OK)
        interp_raise(I, 74, a->node[i], "%s: %s", I->cur_bi ? I->cur_bi->name : verb,
                     I->rs.err);
    return s->chars;
}

unsigned char *bi_read_arg(Interp *I, BiArgs *a, int i, size_t max, const char *verb,
                           size_t *n)
{
    const char *path = bi_path_arg(I, a, i, verb);
    unsigned char *data = rs_read_file(&I->rs, path, max, verb, n);
    if (!data)
        bi_io_fail(I, a->call);
    return data;
}

void bi_io_fail(Interp *I, const Ast *at)
{
    if (I->rs.stopped)
        interp_rs_fail(I, RS_STOP);
    if (strstr(I->rs.err, "out of memory"))
        interp_rs_fail(I, RS_ERR); /* a runtime error (70), not the file's fault */
    interp_raise(I, 74, at, "%s: %s", I->cur_bi ? I->cur_bi->name : "file", I->rs.err);
}

/* {====== Natives and fields ======} */

void bi_format_native(StrBuf *b, Value v)
{
    BgiImage *im = bi_image_of(v);
    if (im)
        sb_printf(b, "<image %dx%d>", im->w, im->h);
    else
        sb_printf(b, "<%s>", AS_NATIVE(v)->kind->name);
}

static Value tuple_field(Interp *I, Value v, const char *name, const Ast *at)
{
    ObjTuple *t = AS_TUPLE(v);
    int k = strcmp(name, "x") == 0 ? 0 : strcmp(name, "y") == 0 ? 1 : strcmp(name, "z") == 0 ? 2 : -1;
    if (k < 0)
        interp_raise(I, 70, at, "a point has no field '%s' (use .x, .y or .z)", name);
    if (k >= t->len)
        interp_raise(I, 70, at, "a point of %d values has no .%s", t->len, name);
    return t->items[k];
}

static Value color_field(Interp *I, Color c, const char *name, const Ast *at)
{
    if (strcmp(name, "r") == 0)
        return val_num(c.r);
    if (strcmp(name, "g") == 0)
        return val_num(c.g);
    if (strcmp(name, "b") == 0)
        return val_num(c.b);
    if (strcmp(name, "a") == 0)
        return val_num(c.a);
    if (strcmp(name, "index") == 0)
        return c.index == COLOR_RGB ? val_nil() : val_num(c.index);
    interp_raise(I, 70, at, "a color has no field '%s' (use .r, .g, .b, .a or .index)", name);
}

Value bi_field(Interp *I, Value v, const char *name, const Ast *at)
{
    if (val_is(v, OBJ_TUPLE))
        return tuple_field(I, v, name, at);
    if (v.type == VAL_COLOR)
        return color_field(I, v.as.color, name, at);
    Value f;
    if (val_record_get(v, name, &f) || bi_image_field(v, name, &f))
        return f;
    interp_raise(I, 70, at, "%s has no field '%s'", val_type_name(v), name);
}

/* {====== Canvas ======} */

static Value bi_canvas(Interp *I, BiArgs *a)
{
    int w = bi_int(I, a, 0), h = bi_int(I, a, 1);
    if (w < 1 || h < 1)
        bi_error(I, "size %dx%d is empty (each side must be at least 1)", w, h);
    if (w > I->lim.max_side || h > I->lim.max_side)
        interp_limit(I, RS_LIMIT_SIDE, NULL, "canvas: size %dx%d exceeds the limit of %d "
                     "pixels per side", w, h, I->lim.max_side);
    if ((double)w * h * 4 > (double)I->lim.max_pixel_bytes)
        interp_limit(I, RS_LIMIT_PIXELS, NULL, "canvas: size %dx%d exceeds the limit of %zu MiB "
                     "of pixels", w, h, I->lim.max_pixel_bytes >> 20);
    img_doc_free(&I->rs, I->doc);
    I->doc = NULL;
    /* made later, but refused here when its pixels cannot fit the memory
     * limit: the error belongs to this call, not to the first drawing */
    if ((double)w * h * 4 > (double)(I->lim.max_memory - I->mem_used))
        interp_memory_limit(I);
    I->doc_w = w;
    I->doc_h = h;
    I->canvas_made = true;
    I->touched = true;
    /* the document is made on first use: image(load(...)) of a photo the
     * canvas's size then makes it from the photo's own pixels (bi_img.c) */
    const ImgDoc size = {.w = w, .h = h};
    /* the viewport and current position follow the new screen */
    bgi_setviewport(&I->rs, &I->gs.bgi, &size, 0, 0, w - 1, h - 1, 1);
    return val_nil();
}

/* Inside a selection: img becomes rgba where selected (an ImgOpFn). */
static int fill_selected(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud)
{
    RsImage *before = rs_image_clone(ctx, img);
    if (!before)
        return RS_ERR;
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++)
            memcpy(rs_px(img, x, y), ud, 4);
    int rc = img_apply_masked(img, before, sel);
    rs_image_free(ctx, before);
    return rc;
}

/* Fill the current layer with c, replacing what is there (also alpha);
 * with a selection only the selected pixels (Photoshop's Edit > Fill). */
static void fill_layer(Interp *I, Color c)
{
    if (img_selection(I)) {
        uint8_t rgba[4];
        img_color_rgb(I, c, rgba);
        rgba[3] = c.a;
        img_run(I, fill_selected, rgba);
        return;
    }
    ImgDoc *d = interp_doc(I);
    RsPaint p = bgi_paint(d, bi_to_bgi(c), RS_OP_COPY);
    if (p.op == RS_OP_OVER)
        p.op = RS_OP_COPY; /* a translucent background replaces, not blends */
    img_layer_fill(d, d->layers[d->current], &p);
}

static Value bi_background(Interp *I, BiArgs *a)
{
    fill_layer(I, bi_color_arg(I, a, 0));
    return val_nil();
}

static Value bi_clear(Interp *I, BiArgs *a)
{
    (void)a;
    fill_layer(I, (Color){0, 0, 0, 0, COLOR_RGB});
    return val_nil();
}

static Value bi_getmaxx(Interp *I, BiArgs *a)
{
    (void)a;
    return val_num(I->doc ? I->doc->w - 1 : I->doc_w - 1);
}

static Value bi_getmaxy(Interp *I, BiArgs *a)
{
    (void)a;
    return val_num(I->doc ? I->doc->h - 1 : I->doc_h - 1);
}

/* canvas_hash(): FNV-1a (64 bit) of the composite's RGBA bytes, as 16 hex
 * digits — a golden value for tests and graders. */
static Value bi_canvas_hash(Interp *I, BiArgs *a)
{
    (void)a;
    RsImage *im = img_doc_composite(&I->rs, interp_doc(I));
    if (!im)
        interp_rs_fail(I, RS_ERR);
    uint64_t h = 1469598103934665603ULL;
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (size_t k = 0; k < (size_t)im->w * 4; k++) {
            h ^= p[k];
            h *= 1099511628211ULL;
        }
    }
    rs_image_free(&I->rs, im);
    return val_strf(I, "%016llx", (unsigned long long)h);
}

/* {====== Saving ======} */

static const char *extension(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    return dot && (!slash || dot > slash) ? dot : "";
}

/* Write the composite of the document to path (a name for the file policy). */
int bi_save_png(Interp *I, const char *path)
{
    const RsImage *view = img_doc_composite_view(interp_doc(I));
    RsImage *im = view ? NULL : img_doc_composite(&I->rs, interp_doc(I));
    if (!view && !im)
        interp_rs_fail(I, RS_ERR);
    /* the same writer and effort as a plain save("x.png") (bi_io.c) */
    PngOptOpts po = {0};
    int rc = png_opt_save(&I->rs, path, view ? view : im, &po, NULL);
    rs_image_free(&I->rs, im);
    return rc;
}

/* save(path, ...): PNG (bi_io.c: colour type, optimize, colors, max_kb,
 * one layer) or GIF (bi_anim.c: the timeline's frames, or the canvas). */
static Value bi_save(Interp *I, BiArgs *a)
{
    const char *path = bi_path_arg(I, a, 0, "write");
    const char *ext = extension(path);
    bool png = strcasecmp(ext, ".png") == 0, gif = strcasecmp(ext, ".gif") == 0;
    if (!png && !gif)
        bi_arg_error(I, a, 0, "cannot save '%s': unsupported file type '%s' (use .png or .gif)",
                     path, ext[0] ? ext : "(none)");
    if (gif && a->given[8])
        bi_arg_error(I, a, 8, "compression: is for PNG files; '%s' is a GIF", path);
    if (png)
        bi_io_save_png(I, a, path);
    else
        bi_anim_save_gif(I, a, path);
    I->saved = true;
    I->nsaved++;
    return val_nil();
}

const Builtin bi_canvas_table[] = {
    {"canvas", bi_canvas, "w:int=640, h:int=480",
     "Start a new black canvas of w x h pixels (the default canvas is 640x480)."},
    {"background", bi_background, "c:color|num, g:num?, b:num?, a:num?",
     "Fill the current layer with a colour: background(BLUE), background(0, 0, 80) (red, green, "
     "blue 0..255, as in p5.js), background(TRANSPARENT) (the same as clear()); with a "
     "selection, only the selected pixels."},
    {"clear", bi_clear, "",
     "Clear the current layer to transparent (p5.js's clear()); with a selection, only the "
     "selected pixels."},
    {"canvas_hash", bi_canvas_hash, "",
     "A 64-bit FNV-1a hash of the canvas pixels as 16 hex digits (golden values in tests)."},
    {"getmaxx", bi_getmaxx, "", "The largest x coordinate (width - 1)."},
    {"getmaxy", bi_getmaxy, "", "The largest y coordinate (height - 1)."},
    {"save", bi_save,
     "path:str, colors:int?, dither:any?, optimize:bool=false, max_kb:num?, layer:str?, "
     "loop:bool|int?, delay:num?, compression:int?",
     "Write a PNG (the composite, or one layer; colors: N quantizes, optimize: true finds the "
     "smallest lossless file, max_kb: the best quality that fits, compression: 0 (none) to 9 "
     "(smallest), default 6) or a GIF (the timeline's frames, loop: true forever or a count). "
     "Relative paths go to the output directory."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_canvas_consts[] = {
    {NULL, {0}, NULL},
};
