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
 * Relative paths read from the script's directory (the input folder) and
 * write to the output directory. In the sandbox (--sandbox, for graders)
 * a path must be relative, without "..", and must resolve — through any
 * symbolic links — inside its folder. */

static void join_path(Interp *I, const char *dir, const char *path, char *buf, size_t cap)
{
    int n = path[0] == '/' || !dir[0] ? snprintf(buf, cap, "%s", path)
                                      : snprintf(buf, cap, "%s/%s", dir, path);
    if (n < 0 || (size_t)n >= cap)
        bi_error(I, "path too long: '%.60s...'", path);
}

static bool has_dotdot(const char *p)
{
    for (const char *s = p; (s = strstr(s, "..")); s += 2)
        if ((s == p || s[-1] == '/') && (s[2] == 0 || s[2] == '/'))
            return true;
    return false;
}

/* Is the existing path `real` inside the folder dir? */
static bool inside(const char *dir, const char *real)
{
    char rd[4096];
    if (!realpath(dir[0] ? dir : ".", rd))
        return false;
    size_t n = strlen(rd);
    return strncmp(real, rd, n) == 0 && (real[n] == '/' || real[n] == 0 || (n == 1 && rd[0] == '/'));
}

static void sandbox_check(Interp *I, const char *dir, const char *path, const char *full, bool write)
{
    if (!I->sandbox)
        return;
    if (path[0] == '/' || has_dotdot(path))
        bi_error(I, "'%s' is outside the %s folder (the sandbox allows relative paths without '..')",
                 path, write ? "output" : "input");
    char real[4096], parent[4096];
    snprintf(parent, sizeof parent, "%s", full);
    char *slash = strrchr(parent, '/');
    const char *probe = full;
    if (write) { /* the file may not exist yet: check its directory */
        if (slash)
            *slash = 0;
        else
            snprintf(parent, sizeof parent, ".");
        probe = parent;
    }
    if (realpath(probe, real) && !inside(dir, real))
        bi_error(I, "'%s' leads outside the %s folder (through a link)", path,
                 write ? "output" : "input");
}

void bi_path_in(Interp *I, const char *path, char *buf, size_t cap)
{
    join_path(I, I->script_dir, path, buf, cap);
    sandbox_check(I, I->script_dir, path, buf, false);
}

void bi_path_out(Interp *I, const char *path, char *buf, size_t cap)
{
    join_path(I, I->out_dir, path, buf, cap);
    sandbox_check(I, I->out_dir, path, buf, true);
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
        bi_error(I, "size %dx%d exceeds the limit of %d pixels per side", w, h, I->lim.max_side);
    if ((double)w * h * 4 > (double)I->lim.max_pixel_bytes)
        bi_error(I, "size %dx%d exceeds the limit of %zu MiB of pixels", w, h,
                 I->lim.max_pixel_bytes >> 20);
    img_doc_free(&I->rs, I->doc);
    I->doc = NULL;
    I->doc_w = w;
    I->doc_h = h;
    ImgDoc *d = interp_doc(I);
    /* the viewport and current position follow the new screen */
    bgi_setviewport(&I->rs, &I->gs.bgi, d, 0, 0, w - 1, h - 1, 1);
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

/* Write the composite of the document to path (already resolved). */
int bi_save_png(Interp *I, const char *path)
{
    RsImage *im = img_doc_composite(&I->rs, interp_doc(I));
    if (!im)
        interp_rs_fail(I, RS_ERR);
    /* the same writer and effort as a plain save("x.png") (bi_io.c) */
    PngOptOpts po = {0};
    int rc = png_opt_save(&I->rs, path, im, &po, NULL);
    rs_image_free(&I->rs, im);
    return rc;
}

/* save(path, ...): PNG (bi_io.c: colour type, optimize, colors, max_kb,
 * one layer) or GIF (bi_anim.c: the timeline's frames, or the canvas). */
static Value bi_save(Interp *I, BiArgs *a)
{
    const char *path = bi_str(a, 0);
    if (!path[0])
        bi_arg_error(I, a, 0, "file name must not be empty");
    const char *ext = extension(path);
    bool png = strcasecmp(ext, ".png") == 0, gif = strcasecmp(ext, ".gif") == 0;
    if (!png && !gif)
        bi_arg_error(I, a, 0, "cannot save '%s': unsupported file type '%s' (use .png or .gif)",
                     path, ext[0] ? ext : "(none)");
    char full[4096];
    bi_path_out(I, path, full, sizeof full);
    if (png)
        bi_io_save_png(I, a, full);
    else
        bi_anim_save_gif(I, a, full);
    interp_note_output(I, full);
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
     "loop:bool|int?, delay:num?",
     "Write a PNG (the composite, or one layer; colors: N quantizes, optimize: true finds the "
     "smallest lossless file, max_kb: the best quality that fits) or a GIF (the timeline's "
     "frames, loop: true forever or a count). Relative paths go to the output directory."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_canvas_consts[] = {
    {NULL, {0}, NULL},
};
