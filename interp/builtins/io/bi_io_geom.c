/* bi_io_geom: image geometry and colour reduction (runtime/image/resample.h,
 * runtime/codec/quantize.h) in two forms:
 *   - on image values, returning new images: resize, crop, trim, extent,
 *     fit, quantize (the image given is never changed);
 *   - on the document, changing it in place like an image editor's Image
 *     menu: image_size, canvas_size, crop_canvas, trim_canvas (every layer,
 *     its index plane and its mask together; all or nothing). */
#include "builtins/bi_image.h"
#include "bi_io_priv.h"
#include "bgi/bgi.h"

#include <math.h>
#include <string.h>

/* {====== Sizes ======} */

/* A side from a double, kept inside +-1e9 so it prints and compares. */
static long side_of(double v)
{
    if (!(v < 1e9))
        return 1000000000L;
    return v < 0 ? 0 : (long)floor(v + 0.5);
}

/* The new size of an sw x sh picture from arguments w (iw), h (ih) and
 * scale (is): both sides, one side (the other keeps the aspect ratio) or a
 * factor. Raises when nothing or too much is given or the size is bad. */
static void new_size(Interp *I, BiArgs *a, int iw, int ih, int is, int sw, int sh, long *w,
                     long *h)
{
    bool gw = a->v[iw].type != VAL_NIL, gh = a->v[ih].type != VAL_NIL;
    if (a->v[is].type != VAL_NIL) {
        if (gw || gh)
            bi_arg_error(I, a, is, "give either the size or scale:, not both");
        double k = bi_num(a, is);
        if (!(k > 0) || !isfinite(k))
            bi_arg_error(I, a, is, "scale must be above 0, got %g", k);
        *w = side_of(sw * k);
        *h = side_of(sh * k);
        *w = *w < 1 ? 1 : *w;
        *h = *h < 1 ? 1 : *h;
        io_check_size(I, a, is, *w, *h);
        return;
    }
    if (!gw && !gh)
        bi_error(I, "give the new size: w and h, one of them, or scale:");
    *w = gw ? bi_int(I, a, iw) : 0;
    *h = gh ? bi_int(I, a, ih) : 0;
    if (gw != gh && (gw ? *w : *h) < 1)
        bi_arg_error(I, a, gw ? iw : ih, "%s must be at least 1, got %ld",
                     gw ? "width" : "height", gw ? *w : *h);
    if (!gw && *h >= 1)
        *w = side_of((double)*h * sw / sh) < 1 ? 1 : side_of((double)*h * sw / sh);
    if (!gh && *w >= 1)
        *h = side_of((double)*w * sh / sw) < 1 ? 1 : side_of((double)*w * sh / sw);
    bool w_bad = *w < 1 || *w > I->lim.max_side;
    io_check_size(I, a, (w_bad && gw) || !gh ? iw : ih, *w, *h);
}

/* {====== Image values ======} */

/* The result of a runtime call that returns a new image, as a value. */
static Value result(Interp *I, RsImage *im)
{
    if (!im)
        interp_rs_fail(I, RS_ERR);
    return bi_image_from_rgba(I, im);
}

static void rgba_of(Color c, uint8_t out[4])
{
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
    out[3] = c.a;
}

/* resize(img, w, h, filter:, scale:) */
Value bi_resize(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    int f = io_filter_arg(I, a, 3);
    long w, h;
    new_size(I, a, 1, 2, 4, im->w, im->h, &w, &h);
    return result(I, img_resize(&I->rs, im->rgba, (int)w, (int)h, (ImgResample)f));
}

/* The rectangle (x, y, w, h) of arguments i..i+3 clipped to a sw x sh
 * picture (`what`: "image" or "canvas"); raises if it is empty or misses. */
static ImgRect clip_arg(Interp *I, BiArgs *a, int i, int sw, int sh, const char *what)
{
    int x = bi_int(I, a, i), y = bi_int(I, a, i + 1), w = bi_int(I, a, i + 2),
        h = bi_int(I, a, i + 3);
    if (w < 1 || h < 1)
        bi_arg_error(I, a, w < 1 ? i + 2 : i + 3, "size %dx%d: each side must be at least 1", w,
                     h);
    long x0 = x > 0 ? x : 0, y0 = y > 0 ? y : 0;
    long x1 = (long)x + w < sw ? (long)x + w : sw, y1 = (long)y + h < sh ? (long)y + h : sh;
    if (x1 <= x0 || y1 <= y0)
        bi_error(I, "the rectangle %dx%d at (%d, %d) lies outside the %dx%d %s", w, h, x, y, sw,
                 sh, what);
    return (ImgRect){(int)x0, (int)y0, (int)(x1 - x0), (int)(y1 - y0)};
}

/* crop(img, x, y, w, h) */
Value bi_crop(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    ImgRect r = clip_arg(I, a, 1, im->w, im->h, "image");
    return result(I, img_crop(&I->rs, im->rgba, r.x, r.y, r.w, r.h));
}

static int tolerance_arg(Interp *I, BiArgs *a, int i)
{
    int t = bi_int(I, a, i);
    if (t < 0 || t > 255)
        bi_arg_error(I, a, i, "tolerance must be 0..255, got %d", t);
    return t;
}

/* trim(img, tolerance:) */
Value bi_trim(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    return result(I, img_trim(&I->rs, im->rgba, tolerance_arg(I, a, 1)));
}

/* extent(img, w, h, anchor:, fill:) */
Value bi_extent(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    int w = bi_int(I, a, 1), h = bi_int(I, a, 2);
    io_check_size(I, a, w < 1 || w > I->lim.max_side ? 1 : 2, w, h);
    int anchor = io_anchor_arg(I, a, 3);
    uint8_t fill[4];
    rgba_of(bi_color(a, 4), fill);
    return result(I, img_canvas_size(&I->rs, im->rgba, w, h, (ImgAnchor)anchor, fill));
}

/* Resize src to r's size, then cut the box (0, 0, bw, bh) out of the
 * result placed at (r.x, r.y) (cover) or pad it (contain with background). */
static RsImage *fit_image(Interp *I, const RsImage *src, ImgRect r, int bw, int bh, ImgFit fit,
                          int anchor, int f, const uint8_t *bg)
{
    RsImage *sized = img_resize(&I->rs, src, r.w, r.h, (ImgResample)f);
    if (!sized || fit == IMG_FIT_FILL || (fit == IMG_FIT_CONTAIN && !bg))
        return sized;
    RsImage *out = fit == IMG_FIT_COVER ? img_crop(&I->rs, sized, -r.x, -r.y, bw, bh)
                                        : img_canvas_size(&I->rs, sized, bw, bh,
                                                          (ImgAnchor)anchor, bg);
    rs_image_free(&I->rs, sized);
    return out;
}

/* fit(img, w, h, mode:, anchor:, filter:, background:) */
Value bi_fit(Interp *I, BiArgs *a)
{
    BgiImage *im = bi_image_arg(I, a, 0);
    int w = bi_int(I, a, 1), h = bi_int(I, a, 2);
    io_check_size(I, a, w < 1 || w > I->lim.max_side ? 1 : 2, w, h);
    int fit = img_fit_parse(bi_str(a, 3));
    if (fit < 0)
        bi_arg_error(I, a, 3, "unknown mode '%s' (use \"contain\", \"cover\" or \"fill\")",
                     bi_str(a, 3));
    int anchor = io_anchor_arg(I, a, 4), f = io_filter_arg(I, a, 5);
    ImgRect r;
    if (img_fit_rect(&I->rs, im->w, im->h, w, h, (ImgFit)fit, (ImgAnchor)anchor, &r) != RS_OK)
        interp_rs_fail(I, RS_ERR);
    io_check_size(I, a, 1, r.w, r.h); /* cover of a very thin image: a huge intermediate */
    uint8_t bg[4];
    if (a->given[6])
        rgba_of(bi_color(a, 6), bg);
    return result(I, fit_image(I, im->rgba, r, w, h, (ImgFit)fit, anchor, f,
                               a->given[6] ? bg : NULL));
}

/* One image quantized to its own palette. */
static Value quantize_one(Interp *I, const RsImage *src, int colors, QzDither d)
{
    RsIndexed *ix = qz_quantize(&I->rs, src, colors, d);
    if (!ix)
        interp_rs_fail(I, I->rs.stopped ? RS_STOP : RS_ERR);
    RsImage *out = qz_expand(&I->rs, ix);
    rs_indexed_free(&I->rs, ix);
    return result(I, out);
}

/* The palette of every image in the list l together. */
static int shared_palette(Interp *I, ObjList *l, int colors, QzPalette *pal)
{
    QzHist *h = qz_hist_new(&I->rs);
    int rc = h ? RS_OK : RS_ERR;
    for (int i = 0; i < l->len && rc == RS_OK; i++)
        rc = qz_hist_add(&I->rs, h, bi_image_of(l->items[i])->rgba);
    if (rc == RS_OK)
        rc = qz_palette(&I->rs, h, colors, pal);
    qz_hist_free(&I->rs, h);
    return rc;
}

/* A list of images remapped to one palette. */
static Value quantize_list(Interp *I, BiArgs *a, ObjList *l, int colors, QzDither d)
{
    if (l->len == 0)
        bi_arg_error(I, a, 0, "the list of images is empty");
    for (int i = 0; i < l->len; i++)
        if (!bi_image_of(l->items[i]))
            bi_arg_error(I, a, 0, "item %d: an image expected, got %s", i + 1,
                         val_type_name(l->items[i]));
    QzPalette pal;
    int rc = shared_palette(I, l, colors, &pal);
    if (rc != RS_OK)
        interp_rs_fail(I, rc);
    Value out = val_list(I, l->len);
    for (int i = 0; i < l->len; i++) {
        RsIndexed *ix = qz_remap(&I->rs, bi_image_of(l->items[i])->rgba, &pal, d);
        RsImage *im = ix ? qz_expand(&I->rs, ix) : NULL;
        rs_indexed_free(&I->rs, ix);
        val_list_push(I, AS_LIST(out), result(I, im));
    }
    return out;
}

/* quantize(img or [imgs], colors:, dither:) */
Value bi_quantize(Interp *I, BiArgs *a)
{
    int colors = bi_int(I, a, 1);
    if (qz_check_colors(&I->rs, colors) != RS_OK)
        bi_arg_error(I, a, 1, "%s", I->rs.err);
    QzDither d = io_dither_arg(I, a, 2);
    if (val_is(a->v[0], OBJ_LIST))
        return quantize_list(I, a, AS_LIST(a->v[0]), colors, d);
    return quantize_one(I, bi_image_arg(I, a, 0)->rgba, colors, d);
}

/* {====== The document ======} */

/* New planes for every layer, made before anything changes. */
typedef struct Planes {
    int n;
    RsImage **img;   /* per layer: new pixels (NULL for adjustment layers) */
    uint8_t **index; /* new index planes */
    RsImage **mask;  /* new masks (NULL where the layer has none) */
} Planes;

static void planes_free(Interp *I, Planes *p)
{
    for (int i = 0; i < p->n; i++) {
        if (p->img)
            rs_image_free(&I->rs, p->img[i]);
        if (p->index)
            rs_free(&I->rs, p->index[i]);
        if (p->mask)
            rs_image_free(&I->rs, p->mask[i]);
    }
    rs_free(&I->rs, p->img);
    rs_free(&I->rs, p->index);
    rs_free(&I->rs, p->mask);
}

/* Allocate the three arrays for d's layers; raises when out of memory. */
static void planes_init(Interp *I, Planes *p, const ImgDoc *d)
{
    p->n = d->nlayers;
    p->img = rs_calloc(&I->rs, (size_t)p->n, sizeof *p->img);
    p->index = rs_calloc(&I->rs, (size_t)p->n, sizeof *p->index);
    p->mask = rs_calloc(&I->rs, (size_t)p->n, sizeof *p->mask);
    if (!p->img || !p->index || !p->mask) {
        planes_free(I, p);
        interp_rs_fail(I, RS_ERR);
    }
}

/* Put the new planes in place (freeing the old), give the document its new
 * size and reset the viewport to the whole new screen. */
static void planes_commit(Interp *I, Planes *p, ImgDoc *d, int w, int h)
{
    for (int i = 0; i < p->n; i++) {
        ImgLayer *l = d->layers[i];
        if (l->img) {
            rs_image_free(&I->rs, l->img);
            rs_free(&I->rs, l->index);
            l->img = p->img[i];
            l->index = p->index[i];
        }
        if (l->mask) {
            rs_image_free(&I->rs, l->mask);
            l->mask = p->mask[i];
        }
    }
    rs_free(&I->rs, p->img);
    rs_free(&I->rs, p->index);
    rs_free(&I->rs, p->mask);
    d->w = I->doc_w = w;
    d->h = I->doc_h = h;
    bgi_setviewport(&I->rs, &I->gs.bgi, d, 0, 0, w - 1, h - 1, 1);
}

/* A w x h copy of a plane of bpp bytes per pixel (rows `stride` apart)
 * whose pixel (0, 0) goes to (ox, oy); the rest is fill. */
static void reframe_rows(uint8_t *dst, size_t dstride, int w, int h, const uint8_t *src,
                         size_t sstride, int sw, int sh, int ox, int oy, size_t bpp)
{
    long x0 = ox > 0 ? ox : 0, y0 = oy > 0 ? oy : 0;
    long x1 = (long)ox + sw < w ? (long)ox + sw : w, y1 = (long)oy + sh < h ? (long)oy + sh : h;
    for (long y = y0; y < y1 && x1 > x0; y++)
        memcpy(dst + (size_t)y * dstride + (size_t)x0 * bpp,
               src + (size_t)(y - oy) * sstride + (size_t)(x0 - ox) * bpp,
               (size_t)(x1 - x0) * bpp);
}

static RsImage *reframe_image(Interp *I, const RsImage *src, int w, int h, int ox, int oy,
                              const uint8_t *fill)
{
    RsImage *out = rs_image_new(&I->rs, w, h, fill);
    if (out)
        reframe_rows(out->px, out->stride, w, h, src->px, src->stride, src->w, src->h, ox, oy, 4);
    return out;
}

static uint8_t *reframe_index(Interp *I, const uint8_t *src, int sw, int sh, int w, int h,
                              int ox, int oy, uint8_t fill)
{
    uint8_t *out = rs_malloc(&I->rs, (size_t)w * (size_t)h);
    if (out) {
        memset(out, fill, (size_t)w * (size_t)h);
        reframe_rows(out, (size_t)w, w, h, src, (size_t)sw, sw, sh, ox, oy, 1);
    }
    return out;
}

/* The document's layers placed on a w x h canvas at (ox, oy): the bottom
 * layer's new area gets fill (with palette index fill_index), the others
 * stay transparent, masks are extended with what they were made with. */
static void doc_reframe(Interp *I, int w, int h, int ox, int oy, const uint8_t *fill,
                        uint8_t fill_index)
{
    ImgDoc *d = interp_doc(I);
    Planes p;
    planes_init(I, &p, d);
    bool ok = true;
    for (int i = 0; i < d->nlayers && ok; i++) {
        ImgLayer *l = d->layers[i];
        if (l->img && img_layer_index(&I->rs, d, l) != RS_OK) {
            ok = false;
            break;
        }
        if (l->img) {
            p.img[i] = reframe_image(I, l->img, w, h, ox, oy, i == 0 ? fill : NULL);
            p.index[i] = reframe_index(I, l->index, d->w, d->h, w, h, ox, oy,
                                       i == 0 ? fill_index : RS_NOINDEX);
            ok = p.img[i] && p.index[i];
        }
        if (l->mask && ok) {
            uint8_t v = l->mask_fill, mf[4] = {v, v, v, 255};
            ok = (p.mask[i] = reframe_image(I, l->mask, w, h, ox, oy, mf)) != NULL;
        }
    }
    if (!ok) {
        planes_free(I, &p);
        interp_rs_fail(I, RS_ERR);
    }
    planes_commit(I, &p, d, w, h);
}

/* Every layer and mask of the document resampled to w x h; the index
 * planes are cleared (resampled pixels are no palette colours). */
static void doc_resample(Interp *I, int w, int h, ImgResample f)
{
    ImgDoc *d = interp_doc(I);
    Planes p;
    planes_init(I, &p, d);
    int rc = RS_OK;
    for (int i = 0; i < d->nlayers && rc == RS_OK; i++) {
        const ImgLayer *l = d->layers[i];
        if (l->img) {
            p.img[i] = img_resize(&I->rs, l->img, w, h, f);
            p.index[i] = rs_malloc(&I->rs, (size_t)w * (size_t)h);
            rc = p.img[i] && p.index[i] ? RS_OK : RS_ERR;
            if (p.index[i])
                memset(p.index[i], RS_NOINDEX, (size_t)w * (size_t)h);
        }
        if (l->mask && rc == RS_OK)
            rc = (p.mask[i] = img_resize(&I->rs, l->mask, w, h, f)) ? RS_OK : RS_ERR;
    }
    if (rc != RS_OK) {
        planes_free(I, &p);
        interp_rs_fail(I, I->rs.stopped ? RS_STOP : RS_ERR);
    }
    planes_commit(I, &p, d, w, h);
}

/* image_size(w, h, filter:, scale:) */
Value bi_image_size(Interp *I, BiArgs *a)
{
    ImgDoc *d = interp_doc(I);
    int f = io_filter_arg(I, a, 2);
    long w, h;
    new_size(I, a, 0, 1, 3, d->w, d->h, &w, &h);
    doc_resample(I, (int)w, (int)h, (ImgResample)f);
    return val_nil();
}

/* Offset of an inner side in an outer one for anchor position pos (0 start,
 * 1 centre, 2 end), as img_canvas_size places it. */
static int anchor_offset(int outer, int inner, int pos)
{
    int slack = outer - inner;
    if (pos == 0)
        return 0;
    if (pos == 2)
        return slack;
    return slack >= 0 ? slack / 2 : -((-slack + 1) / 2);
}

/* canvas_size(w, h, anchor:, fill:) */
Value bi_canvas_size(Interp *I, BiArgs *a)
{
    int w = bi_int(I, a, 0), h = bi_int(I, a, 1);
    io_check_size(I, a, w < 1 || w > I->lim.max_side ? 0 : 1, w, h);
    int anchor = io_anchor_arg(I, a, 2);
    ImgDoc *d = interp_doc(I);
    uint8_t fill[4] = {d->pal.rgb[0][0], d->pal.rgb[0][1], d->pal.rgb[0][2], 255};
    uint8_t index = 0; /* the BGI background colour, which setbkcolor changes */
    if (a->given[3]) {
        Color c = bi_color(a, 3);
        index = c.index == COLOR_RGB ? RS_NOINDEX : c.index;
        if (c.index == COLOR_RGB)
            rgba_of(c, fill);
        else
            memcpy(fill, d->pal.rgb[c.index], 3);
    }
    doc_reframe(I, w, h, anchor_offset(w, d->w, anchor % 3), anchor_offset(h, d->h, anchor / 3),
                fill, index);
    return val_nil();
}

/* crop_canvas(x, y, w, h) */
Value bi_crop_canvas(Interp *I, BiArgs *a)
{
    ImgDoc *d = interp_doc(I);
    ImgRect r = clip_arg(I, a, 0, d->w, d->h, "canvas");
    doc_reframe(I, r.w, r.h, -r.x, -r.y, NULL, RS_NOINDEX);
    return val_nil();
}

/* trim_canvas(tolerance:) */
Value bi_trim_canvas(Interp *I, BiArgs *a)
{
    int tol = tolerance_arg(I, a, 0);
    ImgDoc *d = interp_doc(I);
    RsImage *comp = img_doc_composite(&I->rs, d);
    if (!comp)
        interp_rs_fail(I, I->rs.stopped ? RS_STOP : RS_ERR);
    ImgRect r = img_trim_rect(comp, tol);
    rs_image_free(&I->rs, comp);
    if (r.w != d->w || r.h != d->h)
        doc_reframe(I, r.w, r.h, -r.x, -r.y, NULL, RS_NOINDEX);
    return val_nil();
}
