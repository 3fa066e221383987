/* doc: the layer stack, palette recolouring, masks, layer styles, adjustment
 * layers, merging, flattening, colour modes and the composite. */
#include "doc.h"

#include "select.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* {====== Layers ======} */

static void layer_free(RsCtx *ctx, ImgLayer *l)
{
    if (!l)
        return;
    rs_free(ctx, l->name);
    rs_image_free(ctx, l->img);
    rs_free(ctx, l->index);
    rs_image_free(ctx, l->mask);
    rs_free(ctx, l->adjust_params);
    rs_free(ctx, l);
}

/* A layer struct with its name and default settings, no pixels yet. */
static ImgLayer *layer_alloc(RsCtx *ctx, const char *name)
{
    ImgLayer *l = rs_calloc(ctx, 1, sizeof *l);
    if (!l)
        return NULL;
    l->name = rs_strdup(ctx, name);
    if (!l->name) {
        rs_free(ctx, l);
        return NULL;
    }
    l->index_fill = RS_NOINDEX;
    l->opacity = 1.0f;
    l->blend = IMG_BLEND_NORMAL;
    l->visible = true;
    l->mask_linked = true;
    l->mask_fill = 255;
    return l;
}

/* A transparent pixel layer; no pixel has a palette index (so no plane yet). */
static ImgLayer *layer_new(RsCtx *ctx, int w, int h, const char *name)
{
    ImgLayer *l = layer_alloc(ctx, name);
    if (!l)
        return NULL;
    l->img = rs_image_new(ctx, w, h, NULL);
    if (!l->img) {
        layer_free(ctx, l);
        return NULL;
    }
    return l;
}

/* May some pixel of l carry a palette index? */
static bool may_have_index(const ImgLayer *l)
{
    return l->img && (l->index || l->index_fill != RS_NOINDEX);
}

int img_layer_index(RsCtx *ctx, const ImgDoc *d, ImgLayer *l)
{
    if (l->index || !l->img)
        return RS_OK;
    size_t n = (size_t)d->w * (size_t)d->h;
    if (!(l->index = rs_malloc(ctx, n)))
        return RS_ERR;
    memset(l->index, l->index_fill, n);
    return RS_OK;
}

/* The plane of l made if some pixel has an index other than none. */
static int index_if_needed(RsCtx *ctx, const ImgDoc *d, ImgLayer *l)
{
    return l->index_fill == RS_NOINDEX ? RS_OK : img_layer_index(ctx, d, l);
}

/* Put l at stack position at (0..nlayers), growing the array. */
static int insert_at(RsCtx *ctx, ImgDoc *d, ImgLayer *l, int at)
{
    if (d->nlayers == d->cap) {
        int ncap = d->cap ? d->cap * 2 : 4;
        ImgLayer **nl = rs_realloc(ctx, d->layers, sizeof *nl * (size_t)ncap);
        if (!nl)
            return RS_ERR;
        d->layers = nl;
        d->cap = ncap;
    }
    memmove(d->layers + at + 1, d->layers + at, sizeof *d->layers * (size_t)(d->nlayers - at));
    d->layers[at] = l;
    d->nlayers++;
    return RS_OK;
}

/* A new layer needs room under IMG_MAX_LAYERS and a name that is
 * non-empty and not taken. */
static int check_new_name(RsCtx *ctx, const ImgDoc *d, const char *name)
{
    if (d->nlayers >= IMG_MAX_LAYERS)
        return rs_fail_limit(ctx, RS_LIMIT_LAYERS, "the document has %d layers, the most it may "
                             "have", IMG_MAX_LAYERS);
    if (!name || !*name)
        return rs_fail(ctx, "a layer name must not be empty");
    if (img_doc_find(d, name) >= 0)
        return rs_fail(ctx, "a layer named '%s' already exists", name);
    return RS_OK;
}

static int check_index(RsCtx *ctx, const ImgDoc *d, int i, const char *what)
{
    if (i < 0 || i >= d->nlayers)
        return rs_fail(ctx, "%s: no layer %d (the document has %d)", what, i, d->nlayers);
    return RS_OK;
}

/* Copy n bytes of p into a new block (NULL when n is 0 or p is NULL). */
static int copy_blob(RsCtx *ctx, const void *p, size_t n, void **out)
{
    *out = NULL;
    if (n == 0 || !p)
        return RS_OK;
    *out = rs_malloc(ctx, n);
    if (!*out)
        return RS_ERR;
    memcpy(*out, p, n);
    return RS_OK;
}

/* A w x h document whose background is img (taken over) or, img NULL,
 * palette entry 0. */
static ImgDoc *doc_new(RsCtx *ctx, int w, int h, RsImage *img)
{
    if (rs_image_check_size(ctx, w, h, 0, 0) != RS_OK)
        return NULL;
    ImgDoc *d = rs_calloc(ctx, 1, sizeof *d);
    if (!d)
        return NULL;
    d->w = w;
    d->h = h;
    d->ctx = ctx;
    rs_palette_default(&d->pal);
    cs_mode_defaults(&d->mode, CS_MODE_RGB);
    ImgLayer *bg = img ? layer_alloc(ctx, "background") : layer_new(ctx, w, h, "background");
    if (!bg || insert_at(ctx, d, bg, 0) != RS_OK) {
        layer_free(ctx, bg);
        img_doc_free(ctx, d);
        return NULL;
    }
    if (img) {
        bg->img = img; /* no index: as if the opaque img were drawn over entry 0 */
        return d;
    }
    RsPaint p = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    img_layer_fill(d, bg, &p);
    return d;
}

ImgDoc *img_doc_new(RsCtx *ctx, int w, int h)
{
    return doc_new(ctx, w, h, NULL);
}

ImgDoc *img_doc_adopt(RsCtx *ctx, RsImage *img)
{
    if (!img->owns || img->stride != (size_t)img->w * 4)
        return NULL;
    return doc_new(ctx, img->w, img->h, img);
}

void img_layer_adopt(RsCtx *ctx, ImgDoc *d, ImgLayer *l, RsImage *img)
{
    (void)d;
    rs_image_free(ctx, l->img);
    rs_free(ctx, l->index);
    l->img = img;
    l->index = NULL;
    l->index_fill = RS_NOINDEX;
}

void img_doc_free(RsCtx *ctx, ImgDoc *d)
{
    if (!d)
        return;
    for (int i = 0; i < d->nlayers; i++)
        layer_free(ctx, d->layers[i]);
    rs_free(ctx, d->layers);
    rs_free(ctx, d);
}

int img_doc_find(const ImgDoc *d, const char *name)
{
    for (int i = 0; i < d->nlayers; i++)
        if (strcmp(d->layers[i]->name, name) == 0)
            return i;
    return -1;
}

ImgLayer *img_doc_insert_layer(RsCtx *ctx, ImgDoc *d, const char *name, int at)
{
    if (at < 0 || at > d->nlayers) {
        rs_fail(ctx, "layer: position %d is outside 0..%d", at, d->nlayers);
        return NULL;
    }
    if (check_new_name(ctx, d, name) != RS_OK)
        return NULL;
    ImgLayer *l = layer_new(ctx, d->w, d->h, name);
    if (!l)
        return NULL;
    if (insert_at(ctx, d, l, at) != RS_OK) {
        layer_free(ctx, l);
        return NULL;
    }
    d->current = at;
    return l;
}

ImgLayer *img_doc_add_layer(RsCtx *ctx, ImgDoc *d, const char *name)
{
    return img_doc_insert_layer(ctx, d, name, d->nlayers);
}

ImgLayer *img_doc_add_adjustment(RsCtx *ctx, ImgDoc *d, const char *name, ImgAdjustFn fn,
                                 const void *params, size_t size)
{
    if (!fn) {
        rs_fail(ctx, "adjustment layer '%s': no adjustment given", name ? name : "");
        return NULL;
    }
    if (check_new_name(ctx, d, name) != RS_OK)
        return NULL;
    ImgLayer *l = layer_alloc(ctx, name);
    if (!l)
        return NULL;
    l->adjust = fn;
    l->mask = img_sel_new(ctx, d->w, d->h, 255);
    if (!l->mask || copy_blob(ctx, params, size, &l->adjust_params) != RS_OK ||
        insert_at(ctx, d, l, d->nlayers) != RS_OK) {
        layer_free(ctx, l);
        return NULL;
    }
    l->adjust_size = size;
    d->current = d->nlayers - 1;
    return l;
}

int img_layer_set_adjustment(RsCtx *ctx, ImgLayer *l, ImgAdjustFn fn, const void *params,
                             size_t size)
{
    if (!l->adjust)
        return rs_fail(ctx, "adjustment: '%s' is not an adjustment layer", l->name);
    if (!fn)
        return rs_fail(ctx, "adjustment layer '%s': no adjustment given", l->name);
    void *copy;
    if (copy_blob(ctx, params, size, &copy) != RS_OK)
        return RS_ERR;
    rs_free(ctx, l->adjust_params);
    l->adjust = fn;
    l->adjust_params = copy;
    l->adjust_size = size;
    return RS_OK;
}

int img_doc_set_current(RsCtx *ctx, ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "current layer") != RS_OK)
        return RS_ERR;
    d->current = i;
    return RS_OK;
}

void img_doc_mask_canvas(ImgDoc *d, ImgLayer *l, RsCanvas *c)
{
    rs_canvas_init(c, l->mask, NULL, 0, &d->pal);
}

void img_doc_canvas(ImgDoc *d, RsCanvas *c)
{
    ImgLayer *l = d->layers[d->current];
    if (!l->img)
        img_doc_mask_canvas(d, l, c);
    else
        rs_canvas_init(c, l->img, l->index, (size_t)d->w, &d->pal);
    c->work = d->ctx;
    if (l->img)
        rs_canvas_lazy_index(c, &l->index, l->index_fill);
}

void img_doc_set_palette_rgb(ImgDoc *d, int i, const uint8_t rgb[3])
{
    i &= 15;
    memcpy(d->pal.rgb[i], rgb, 3);
    for (int k = 0; k < d->nlayers; k++)
        if (d->layers[k]->img)
            rs_recolor_index(d->layers[k]->img, d->layers[k]->index, (size_t)d->w,
                             d->layers[k]->index_fill, &d->pal, i);
}

void img_layer_fill(ImgDoc *d, ImgLayer *l, const RsPaint *p)
{
    if (l->img && p->op == RS_OP_COPY) { /* every pixel the same: no plane needed */
        rs_image_fill(l->img, p->rgba);
        rs_free(d->ctx, l->index);
        l->index = NULL;
        l->index_fill = p->index;
        return;
    }
    RsCanvas c;
    if (l->img) {
        rs_canvas_init(&c, l->img, l->index, (size_t)d->w, &d->pal);
        c.work = d->ctx; /* the plane may have to be made */
        rs_canvas_lazy_index(&c, &l->index, l->index_fill);
    } else {
        img_doc_mask_canvas(d, l, &c);
    }
    for (int y = 0; y < d->h; y++)
        rs_span(&c, 0, d->w - 1, y, p);
}

/* {====== Reordering ======} */

/* Take layer i out of the stack (not freed); fix the current index. */
static void unlink_at(ImgDoc *d, int i)
{
    memmove(d->layers + i, d->layers + i + 1, sizeof *d->layers * (size_t)(d->nlayers - i - 1));
    d->nlayers--;
    if (d->current > i || (d->current == i && i > 0))
        d->current--; /* the layer below a removed current layer becomes current */
}

int img_doc_remove(RsCtx *ctx, ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "remove") != RS_OK)
        return RS_ERR;
    if (d->nlayers == 1)
        return rs_fail(ctx, "remove: '%s' is the only layer", d->layers[i]->name);
    ImgLayer *l = d->layers[i];
    unlink_at(d, i);
    layer_free(ctx, l);
    return RS_OK;
}

int img_doc_rename(RsCtx *ctx, ImgDoc *d, int i, const char *name)
{
    if (check_index(ctx, d, i, "rename") != RS_OK)
        return RS_ERR;
    ImgLayer *l = d->layers[i];
    if (name && strcmp(l->name, name) == 0)
        return RS_OK;
    if (check_new_name(ctx, d, name) != RS_OK)
        return RS_ERR;
    char *n = rs_strdup(ctx, name);
    if (!n)
        return RS_ERR;
    rs_free(ctx, l->name);
    l->name = n;
    return RS_OK;
}

int img_doc_move(RsCtx *ctx, ImgDoc *d, int from, int to)
{
    if (check_index(ctx, d, from, "move layer") != RS_OK ||
        check_index(ctx, d, to, "move layer") != RS_OK)
        return RS_ERR;
    ImgLayer *cur = d->layers[d->current], *l = d->layers[from];
    if (from < to)
        memmove(d->layers + from, d->layers + from + 1, sizeof *d->layers * (size_t)(to - from));
    else
        memmove(d->layers + to + 1, d->layers + to, sizeof *d->layers * (size_t)(from - to));
    d->layers[to] = l;
    for (int k = 0; k < d->nlayers; k++)
        if (d->layers[k] == cur)
            d->current = k;
    return RS_OK;
}

int img_doc_raise(RsCtx *ctx, ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "raise") != RS_OK)
        return RS_ERR;
    return i == d->nlayers - 1 ? RS_OK : img_doc_move(ctx, d, i, i + 1);
}

int img_doc_lower(RsCtx *ctx, ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "lower") != RS_OK)
        return RS_ERR;
    return i == 0 ? RS_OK : img_doc_move(ctx, d, i, i - 1);
}

/* Shared checks of move_above / move_below. */
static int check_pair(RsCtx *ctx, const ImgDoc *d, int i, int j, const char *what)
{
    if (check_index(ctx, d, i, what) != RS_OK || check_index(ctx, d, j, what) != RS_OK)
        return RS_ERR;
    if (i == j)
        return rs_fail(ctx, "%s: cannot move '%s' relative to itself", what, d->layers[i]->name);
    return RS_OK;
}

int img_doc_move_above(RsCtx *ctx, ImgDoc *d, int i, int j)
{
    if (check_pair(ctx, d, i, j, "move above") != RS_OK)
        return RS_ERR;
    return img_doc_move(ctx, d, i, j > i ? j : j + 1);
}

int img_doc_move_below(RsCtx *ctx, ImgDoc *d, int i, int j)
{
    if (check_pair(ctx, d, i, j, "move below") != RS_OK)
        return RS_ERR;
    return img_doc_move(ctx, d, i, j > i ? j - 1 : j);
}

/* "<base> copy", "<base> copy 2", ...: the first name not taken (owned). */
static char *copy_name(RsCtx *ctx, const ImgDoc *d, const char *base)
{
    size_t n = strlen(base) + 32;
    char *s = rs_malloc(ctx, n);
    if (!s)
        return NULL;
    snprintf(s, n, "%s copy", base);
    for (int k = 2; img_doc_find(d, s) >= 0; k++)
        snprintf(s, n, "%s copy %d", base, k);
    return s;
}

/* Deep copy of a layer under a new name. */
static ImgLayer *layer_clone(RsCtx *ctx, const ImgDoc *d, const ImgLayer *src, const char *name)
{
    ImgLayer *l = layer_alloc(ctx, name);
    if (!l)
        return NULL;
    char *keep = l->name;
    *l = *src;
    l->name = keep;
    l->img = NULL;
    l->index = NULL;
    l->mask = NULL;
    l->adjust_params = NULL;
    bool ok = true;
    if (src->img) {
        ok = (l->img = rs_image_clone(ctx, src->img)) != NULL &&
             copy_blob(ctx, src->index, (size_t)d->w * (size_t)d->h, (void **)&l->index) == RS_OK;
    }
    if (ok && src->mask)
        ok = (l->mask = rs_image_clone(ctx, src->mask)) != NULL;
    if (ok)
        ok = copy_blob(ctx, src->adjust_params, src->adjust_size, &l->adjust_params) == RS_OK;
    if (!ok) {
        layer_free(ctx, l);
        return NULL;
    }
    return l;
}

ImgLayer *img_doc_duplicate(RsCtx *ctx, ImgDoc *d, int i, const char *name)
{
    if (check_index(ctx, d, i, "duplicate") != RS_OK)
        return NULL;
    char *auto_name = NULL;
    if (!name && !(name = auto_name = copy_name(ctx, d, d->layers[i]->name)))
        return NULL;
    ImgLayer *l = NULL;
    if (check_new_name(ctx, d, name) == RS_OK)
        l = layer_clone(ctx, d, d->layers[i], name);
    rs_free(ctx, auto_name);
    if (!l)
        return NULL;
    if (insert_at(ctx, d, l, i + 1) != RS_OK) {
        layer_free(ctx, l);
        return NULL;
    }
    d->current = i + 1;
    return l;
}

/* {====== Masks and moving ======} */

static int check_mask_size(RsCtx *ctx, const ImgDoc *d, const RsImage *m)
{
    if (m->w != d->w || m->h != d->h)
        return rs_fail(ctx, "mask: image is %dx%d, the document is %dx%d", m->w, m->h, d->w,
                       d->h);
    return RS_OK;
}

int img_layer_add_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, uint8_t value)
{
    RsImage *m = img_sel_new(ctx, d->w, d->h, value);
    if (!m)
        return RS_ERR;
    rs_image_free(ctx, l->mask);
    l->mask = m;
    l->mask_fill = value;
    l->mask_off = false;
    return RS_OK;
}

int img_layer_set_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, const RsImage *src)
{
    if (check_mask_size(ctx, d, src) != RS_OK)
        return RS_ERR;
    RsImage *m = img_sel_new(ctx, d->w, d->h, 0);
    if (!m)
        return RS_ERR;
    if (img_sel_combine(ctx, m, src, IMG_SEL_REPLACE) != RS_OK) {
        rs_image_free(ctx, m);
        return RS_ERR;
    }
    rs_image_free(ctx, l->mask);
    l->mask = m;
    l->mask_fill = 0;
    l->mask_off = false;
    return RS_OK;
}

void img_layer_remove_mask(RsCtx *ctx, ImgLayer *l)
{
    if (l->adjust && l->mask) {
        img_sel_fill(l->mask, 255);
        l->mask_fill = 255;
        return;
    }
    rs_image_free(ctx, l->mask);
    l->mask = NULL;
}

int img_layer_apply_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l)
{
    if (!l->img)
        return rs_fail(ctx, "apply mask: '%s' is an adjustment layer", l->name);
    if (!l->mask)
        return RS_OK;
    if (index_if_needed(ctx, d, l) != RS_OK)
        return RS_ERR;
    for (int y = 0; y < d->h; y++) {
        uint8_t *p = rs_px(l->img, 0, y), *ix = l->index ? l->index + (size_t)y * (size_t)d->w : NULL;
        const uint8_t *m = rs_px(l->mask, 0, y);
        for (int x = 0; x < d->w; x++, p += 4, m += 4) {
            int a = (p[3] * m[0] + 127) / 255;
            if (a != p[3] && ix)
                ix[x] = RS_NOINDEX;
            p[3] = (uint8_t)a;
        }
    }
    img_layer_remove_mask(ctx, l);
    return RS_OK;
}

/* Shift a plane of bpp-byte samples by (dx, dy) in place; uncovered samples
 * become fill. */
static void shift_plane(uint8_t *px, int w, int h, size_t stride, size_t bpp, int dx, int dy,
                        const uint8_t *fill)
{
    if (dx >= w || dx <= -w || dy >= h || dy <= -h)
        dx = w, dy = 0; /* everything moves off: fill all */
    for (int k = 0; k < h; k++) {
        int y = dy > 0 ? h - 1 - k : k, sy = y - dy;
        uint8_t *row = px + (size_t)y * stride;
        int keep = w - (dx < 0 ? -dx : dx);
        if (sy >= 0 && sy < h && keep > 0)
            memmove(row + (size_t)(dx > 0 ? dx : 0) * bpp,
                    px + (size_t)sy * stride + (size_t)(dx < 0 ? -dx : 0) * bpp,
                    (size_t)keep * bpp);
        for (int x = 0; x < w; x++) {
            bool uncovered = sy < 0 || sy >= h || (dx > 0 ? x < dx : x >= w + dx);
            if (uncovered)
                memcpy(row + (size_t)x * bpp, fill, bpp);
        }
    }
}

static void shift_mask(const ImgDoc *d, ImgLayer *l, int dx, int dy)
{
    const uint8_t f[4] = {l->mask_fill, l->mask_fill, l->mask_fill, 255};
    shift_plane(l->mask->px, d->w, d->h, l->mask->stride, 4, dx, dy, f);
}

/* Clamp a move to what can matter (avoids overflow on huge offsets). */
static int clamp_move(int v, int side)
{
    return v > side ? side : v < -side ? -side : v;
}

int img_layer_translate(RsCtx *ctx, ImgDoc *d, ImgLayer *l, int dx, int dy)
{
    dx = clamp_move(dx, d->w);
    dy = clamp_move(dy, d->h);
    if (l->img) {
        static const uint8_t clear[4] = {0, 0, 0, 0};
        const uint8_t none = RS_NOINDEX;
        if ((dx || dy) && index_if_needed(ctx, d, l) != RS_OK)
            return RS_ERR;
        shift_plane(l->img->px, d->w, d->h, l->img->stride, 4, dx, dy, clear);
        if (l->index)
            shift_plane(l->index, d->w, d->h, (size_t)d->w, 1, dx, dy, &none);
    }
    if (l->mask && (l->mask_linked || !l->img))
        shift_mask(d, l, dx, dy);
    return RS_OK;
}

int img_layer_translate_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, int dx, int dy)
{
    if (!l->mask)
        return rs_fail(ctx, "move mask: '%s' has no mask", l->name);
    shift_mask(d, l, clamp_move(dx, d->w), clamp_move(dy, d->h));
    return RS_OK;
}

/* {====== Layer styles ======} */

void img_style_defaults(ImgStyle *s, ImgStyleKind k)
{
    memset(s, 0, sizeof *s);
    s->on = true;
    s->opacity = 0.75;
    s->size = 3;
    s->pos = IMG_STROKE_OUTSIDE;
    switch (k) {
    case IMG_STYLE_DROP_SHADOW:
        s->blend = IMG_BLEND_MULTIPLY;
        s->dx = s->dy = 5;
        s->blur = 3.0;
        break;
    case IMG_STYLE_OUTER_GLOW:
        s->blend = IMG_BLEND_SCREEN;
        s->rgb[0] = s->rgb[1] = 255;
        s->rgb[2] = 190;
        s->blur = 4.0;
        break;
    case IMG_STYLE_INNER_SHADOW:
        s->blend = IMG_BLEND_MULTIPLY;
        s->dx = s->dy = 3;
        s->blur = 2.0;
        break;
    default: /* stroke */
        s->blend = IMG_BLEND_NORMAL;
        s->opacity = 1.0;
        break;
    }
}

static int check_style(RsCtx *ctx, ImgStyleKind k, const ImgStyle *s)
{
    static const char *const what[IMG_STYLE_COUNT] = {"drop shadow", "outer glow",
                                                      "inner shadow", "stroke"};
    const char *w = what[k];
    if (!(s->opacity >= 0.0 && s->opacity <= 1.0))
        return rs_fail(ctx, "%s: opacity must be between 0 and 1, got %g", w, s->opacity);
    if ((unsigned)s->blend >= IMG_BLEND_COUNT)
        return rs_fail(ctx, "%s: unknown blend mode %d", w, (int)s->blend);
    if (s->dx < -4096 || s->dx > 4096 || s->dy < -4096 || s->dy > 4096)
        return rs_fail(ctx, "%s: offset must be within -4096..4096, got (%d, %d)", w, s->dx,
                       s->dy);
    if (!(s->blur >= 0.0 && s->blur <= 1000.0))
        return rs_fail(ctx, "%s: blur must be 0..1000, got %g", w, s->blur);
    if (s->spread < 0 || s->spread > 1000)
        return rs_fail(ctx, "%s: spread must be 0..1000, got %d", w, s->spread);
    if (k == IMG_STYLE_STROKE && (s->size < 1 || s->size > 1000))
        return rs_fail(ctx, "%s: size must be 1..1000, got %d", w, s->size);
    if ((unsigned)s->pos > IMG_STROKE_CENTER)
        return rs_fail(ctx, "%s: unknown position %d", w, (int)s->pos);
    return RS_OK;
}

int img_layer_set_style(RsCtx *ctx, ImgLayer *l, ImgStyleKind k, const ImgStyle *s)
{
    if ((unsigned)k >= IMG_STYLE_COUNT)
        return rs_fail(ctx, "style: unknown effect %d", (int)k);
    if (!l->img)
        return rs_fail(ctx, "style: '%s' is an adjustment layer", l->name);
    if (check_style(ctx, k, s) != RS_OK)
        return RS_ERR;
    l->styles[k] = *s;
    return RS_OK;
}

void img_layer_clear_style(ImgLayer *l, ImgStyleKind k)
{
    for (int i = 0; i < IMG_STYLE_COUNT; i++)
        if (k == IMG_STYLE_COUNT || (int)k == i)
            l->styles[i].on = false;
}

/* name equal to want after lower-casing and '_' / ' ' -> '-'. */
static bool name_is(const char *name, const char *want)
{
    for (; *name && *want; name++, want++) {
        char c = *name;
        c = (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : (c == '_' || c == ' ') ? '-' : c;
        if (c != *want)
            return false;
    }
    return *name == *want;
}

int img_style_from_name(const char *name)
{
    static const char *const names[IMG_STYLE_COUNT] = {"drop-shadow", "outer-glow",
                                                       "inner-shadow", "stroke"};
    for (int i = 0; name && i < IMG_STYLE_COUNT; i++)
        if (name_is(name, names[i]))
            return i;
    return -1;
}

int img_stroke_pos_from_name(const char *name)
{
    if (!name)
        return -1;
    if (name_is(name, "outside"))
        return IMG_STROKE_OUTSIDE;
    if (name_is(name, "inside"))
        return IMG_STROKE_INSIDE;
    if (name_is(name, "center") || name_is(name, "centre"))
        return IMG_STROKE_CENTER;
    return -1;
}

/* {====== The composite ======} */

/* What one composite step draws onto: the backdrop and, optionally, the
 * palette-index plane that goes with it (flatten, merge down). */
typedef struct Comp {
    RsCtx *ctx;
    const ImgDoc *d;
    RsImage *out;     /* backdrop, document-sized */
    uint8_t *index;   /* its index plane (w bytes per row) or NULL */
    uint8_t *scratch; /* 4 * w bytes, for index tracking */
} Comp;

static double layer_opacity(const ImgLayer *l)
{
    double o = l->opacity;
    return !(o > 0.0) ? 0.0 : o > 1.0 ? 1.0 : o;
}

static const RsImage *layer_mask(const ImgLayer *l)
{
    return l->mask && !l->mask_off ? l->mask : NULL;
}

static bool has_styles(const ImgLayer *l)
{
    for (int k = 0; k < IMG_STYLE_COUNT; k++)
        if (l->styles[k].on)
            return true;
    return false;
}

/* After a row changed from c->scratch (its old bytes) to dst: a pixel that
 * did not change keeps its index; one that became exactly the source pixel
 * takes the source's index; any other gets none. */
static void track_index(uint8_t *idx, const uint8_t *old, const uint8_t *dst,
                        const uint8_t *src, const uint8_t *src_idx, int w)
{
    for (int x = 0; x < w; x++, old += 4, dst += 4, src += 4) {
        if (memcmp(old, dst, 4) == 0)
            continue;
        idx[x] = src_idx && memcmp(dst, src, 4) == 0 ? src_idx[x] : RS_NOINDEX;
    }
}

/* Source-over src (with its index plane, or NULL) onto the backdrop with
 * mode m, opacity op and an optional mask image. */
static int blend_onto(Comp *c, const RsImage *src, const uint8_t *src_idx, ImgBlend m,
                      double op, const RsImage *mask)
{
    int w = c->d->w;
    for (int y = 0; y < c->d->h; y++) {
        uint8_t *dst = rs_px(c->out, 0, y);
        const uint8_t *s = rs_px(src, 0, y), *mrow = mask ? rs_px(mask, 0, y) : NULL;
        if (c->index)
            memcpy(c->scratch, dst, (size_t)w * 4);
        img_blend_row(dst, s, w, m, op, mrow, 4);
        if (c->index)
            track_index(c->index + (size_t)y * (size_t)w, c->scratch, dst, s,
                        src_idx ? src_idx + (size_t)y * (size_t)w : NULL, w);
        if (rs_tick(c->ctx, (uint64_t)w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* An adjustment layer: adjust a copy of the backdrop, then mix it in. */
static int apply_adjustment(Comp *c, const ImgLayer *l)
{
    RsImage *adj = rs_image_clone(c->ctx, c->out);
    if (!adj)
        return RS_ERR;
    int rc = l->adjust(c->ctx, adj, NULL, l->adjust_params), w = c->d->w;
    const RsImage *mask = layer_mask(l);
    for (int y = 0; rc == RS_OK && y < c->d->h; y++) {
        uint8_t *dst = rs_px(c->out, 0, y);
        const uint8_t *s = rs_px(adj, 0, y);
        if (c->index)
            memcpy(c->scratch, dst, (size_t)w * 4);
        img_blend_mix_row(dst, s, w, l->blend, layer_opacity(l), mask ? rs_px(mask, 0, y) : NULL,
                          4);
        if (c->index)
            track_index(c->index + (size_t)y * (size_t)w, c->scratch, dst, s, NULL, w);
        if (rs_tick(c->ctx, (uint64_t)w) != RS_OK)
            rc = RS_STOP;
    }
    rs_image_free(c->ctx, adj);
    return rc;
}

/* The layer's pixels with their alpha scaled by the mask. */
static RsImage *masked_content(RsCtx *ctx, const ImgLayer *l)
{
    RsImage *b = rs_image_clone(ctx, l->img);
    const RsImage *mask = layer_mask(l);
    if (!b || !mask)
        return b;
    for (int y = 0; y < b->h; y++) {
        uint8_t *p = rs_px(b, 0, y);
        const uint8_t *m = rs_px(mask, 0, y);
        for (int x = 0; x < b->w; x++, p += 4, m += 4)
            p[3] = (uint8_t)((p[3] * m[0] + 127) / 255);
    }
    return b;
}

/* An image of colour rgb whose alpha is body's alpha moved by (dx, dy)
 * (zero where nothing moves in). */
static RsImage *alpha_image(RsCtx *ctx, const RsImage *body, const uint8_t rgb[3], int dx,
                            int dy)
{
    const uint8_t px[4] = {rgb[0], rgb[1], rgb[2], 0};
    RsImage *e = rs_image_new(ctx, body->w, body->h, px);
    if (!e)
        return NULL;
    for (int y = 0; y < e->h; y++) {
        int sy = y - dy;
        if (sy < 0 || sy >= e->h)
            continue;
        for (int x = 0; x < e->w; x++) {
            int sx = x - dx;
            if (sx >= 0 && sx < e->w)
                rs_px(e, x, y)[3] = rs_px(body, sx, sy)[3];
        }
    }
    return e;
}

/* Drop shadow or outer glow: the body's alpha offset, spread and blurred, in
 * the effect's colour, blended onto the backdrop with its own mode. */
static int under_effect(Comp *c, const RsImage *body, const ImgStyle *s, bool offset, double op)
{
    RsImage *e = alpha_image(c->ctx, body, s->rgb, offset ? s->dx : 0, offset ? s->dy : 0);
    if (!e)
        return RS_ERR;
    ImgPlane p = img_plane_of(e, 3);
    int rc = img_plane_dilate(c->ctx, &p, s->spread, 0);
    if (rc == RS_OK)
        rc = img_plane_blur(c->ctx, &p, s->blur, false);
    if (rc == RS_OK)
        rc = blend_onto(c, e, NULL, s->blend, s->opacity * op, NULL);
    rs_image_free(c->ctx, e);
    return rc;
}

/* Inner shadow: the inverse of the offset, choked and blurred alpha, mixed
 * into the body with the effect's mode; the body's alpha is kept (the shadow
 * is clipped to the content). */
static int inner_shadow(RsCtx *ctx, RsImage *body, const ImgStyle *s)
{
    RsImage *e = alpha_image(ctx, body, s->rgb, s->dx, s->dy);
    uint8_t *cov = e ? rs_malloc(ctx, (size_t)body->w) : NULL;
    ImgPlane p = e ? img_plane_of(e, 3) : (ImgPlane){0};
    int rc = cov ? img_plane_erode(ctx, &p, s->spread, 0) : RS_ERR;
    if (rc == RS_OK)
        rc = img_plane_blur(ctx, &p, s->blur, false);
    for (int y = 0; rc == RS_OK && y < body->h; y++) {
        uint8_t *ep = rs_px(e, 0, y), *bp = rs_px(body, 0, y);
        for (int x = 0; x < body->w; x++) {
            cov[x] = (uint8_t)(255 - ep[4 * x + 3]);
            ep[4 * x + 3] = bp[4 * x + 3];
        }
        img_blend_mix_row(bp, ep, body->w, s->blend, s->opacity, cov, 1);
    }
    rs_free(ctx, cov);
    rs_image_free(ctx, e);
    return rc;
}

/* Stroke: outside = the alpha grown by size, under the content; inside =
 * the alpha minus the alpha shrunk by size, over it; center = grown by
 * ceil(size/2) minus shrunk by floor(size/2), over it. */
static int stroke(RsCtx *ctx, RsImage *body, const ImgStyle *s)
{
    int w = body->w, h = body->h;
    int grow = s->pos == IMG_STROKE_OUTSIDE ? s->size
               : s->pos == IMG_STROKE_CENTER ? (s->size + 1) / 2 : 0;
    int shrink = s->pos == IMG_STROKE_OUTSIDE ? -1 : s->size - grow;
    RsImage *st = alpha_image(ctx, body, s->rgb, 0, 0);
    uint8_t *inner = st && shrink >= 0 ? rs_malloc(ctx, (size_t)w * (size_t)h) : NULL;
    int rc = st && (shrink < 0 || inner) ? RS_OK : RS_ERR;
    ImgPlane sp = st ? img_plane_of(st, 3) : (ImgPlane){0}, ip = {inner, w, h, 1, (size_t)w};
    for (int y = 0; rc == RS_OK && inner && y < h; y++)
        for (int x = 0; x < w; x++)
            inner[(size_t)y * (size_t)w + (size_t)x] = rs_px(body, x, y)[3];
    if (rc == RS_OK && inner)
        rc = img_plane_erode(ctx, &ip, shrink, 0);
    if (rc == RS_OK)
        rc = img_plane_dilate(ctx, &sp, grow, 0);
    for (int y = 0; rc == RS_OK && y < h; y++) /* ring alpha; outside: times opacity */
        for (int x = 0; x < w; x++) {
            uint8_t *a = &rs_px(st, x, y)[3];
            int v = inner ? *a - inner[(size_t)y * (size_t)w + (size_t)x] : *a;
            *a = (uint8_t)(v < 0 ? 0 : inner ? v : (int)(v * s->opacity + 0.5));
        }
    if (rc == RS_OK && !inner) { /* content over the stroke, then back into body */
        rc = img_blend_image(ctx, st, body, IMG_BLEND_NORMAL, 1.0, NULL);
        for (int y = 0; rc == RS_OK && y < h; y++)
            memcpy(rs_px(body, 0, y), rs_px(st, 0, y), (size_t)w * 4);
    } else if (rc == RS_OK) {
        rc = img_blend_image(ctx, body, st, s->blend, s->opacity, NULL);
    }
    rs_free(ctx, inner);
    rs_image_free(ctx, st);
    return rc;
}

/* One pixel layer onto the backdrop: effects below, the content (with inner
 * effects) with the layer's mode and opacity. */
static int composite_pixel_layer(Comp *c, const ImgLayer *l)
{
    double op = layer_opacity(l);
    if (!has_styles(l))
        return blend_onto(c, l->img, l->index, l->blend, op, layer_mask(l));
    RsImage *body = masked_content(c->ctx, l);
    if (!body)
        return RS_ERR;
    const ImgStyle *st = l->styles;
    int rc = RS_OK;
    if (st[IMG_STYLE_DROP_SHADOW].on)
        rc = under_effect(c, body, &st[IMG_STYLE_DROP_SHADOW], true, op);
    if (rc == RS_OK && st[IMG_STYLE_OUTER_GLOW].on)
        rc = under_effect(c, body, &st[IMG_STYLE_OUTER_GLOW], false, op);
    if (rc == RS_OK && st[IMG_STYLE_INNER_SHADOW].on)
        rc = inner_shadow(c->ctx, body, &st[IMG_STYLE_INNER_SHADOW]);
    if (rc == RS_OK && st[IMG_STYLE_STROKE].on)
        rc = stroke(c->ctx, body, &st[IMG_STYLE_STROKE]);
    if (rc == RS_OK)
        rc = blend_onto(c, body, NULL, l->blend, op, NULL);
    rs_image_free(c->ctx, body);
    return rc;
}

static int composite_one(Comp *c, const ImgLayer *l)
{
    return l->adjust ? apply_adjustment(c, l) : composite_pixel_layer(c, l);
}

/* Set up a composite onto out (index plane optional). */
static int comp_begin(Comp *c, RsCtx *ctx, const ImgDoc *d, RsImage *out, uint8_t *index)
{
    *c = (Comp){ctx, d, out, index, NULL};
    if (index && !(c->scratch = rs_malloc(ctx, (size_t)d->w * 4)))
        return RS_ERR;
    return RS_OK;
}

/* Every visible layer, bottom to top, onto c's backdrop. */
static int composite_all(Comp *c)
{
    int rc = RS_OK;
    for (int i = 0; rc == RS_OK && i < c->d->nlayers; i++) {
        const ImgLayer *l = c->d->layers[i];
        if (l->visible && layer_opacity(l) > 0.0)
            rc = composite_one(c, l);
    }
    rs_free(c->ctx, c->scratch);
    c->scratch = NULL;
    return rc;
}

RsImage *img_doc_composite(RsCtx *ctx, const ImgDoc *d)
{
    RsImage *out = rs_image_new(ctx, d->w, d->h, NULL);
    if (!out)
        return NULL;
    Comp c;
    int rc = comp_begin(&c, ctx, d, out, NULL);
    if (rc == RS_OK)
        rc = composite_all(&c);
    if (rc == RS_OK)
        rc = cs_apply_mode(ctx, out, &d->mode);
    if (rc != RS_OK) {
        rs_image_free(ctx, out);
        return NULL;
    }
    return out;
}

/* Every pixel of im is opaque or entirely zero (which is how source-over
 * onto transparency leaves it). */
static bool opaque_or_clear(const RsImage *im)
{
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++, p += 4)
            if (p[3] != 255 && (p[0] | p[1] | p[2] | p[3]))
                return false;
    }
    return true;
}

const RsImage *img_doc_composite_view(const ImgDoc *d)
{
    if (d->mode.kind != CS_MODE_RGB)
        return NULL;
    const ImgLayer *only = NULL;
    for (int i = 0; i < d->nlayers; i++) {
        const ImgLayer *l = d->layers[i];
        if (!l->visible || !(layer_opacity(l) > 0.0))
            continue;
        if (only || !l->img)
            return NULL;
        only = l;
    }
    if (!only || layer_opacity(only) < 1.0 || only->blend != IMG_BLEND_NORMAL ||
        layer_mask(only) || has_styles(only) || !opaque_or_clear(only->img))
        return NULL;
    return only->img;
}

RsImage *img_doc_render_layer(RsCtx *ctx, const ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "render layer") != RS_OK)
        return NULL;
    const ImgLayer *l = d->layers[i];
    if (!l->img) {
        rs_fail(ctx, "render layer: '%s' is an adjustment layer (it has no pixels of its own)",
                l->name);
        return NULL;
    }
    RsImage *out = rs_image_new(ctx, d->w, d->h, NULL);
    if (!out)
        return NULL;
    Comp c;
    int rc = comp_begin(&c, ctx, d, out, NULL);
    if (rc == RS_OK && layer_opacity(l) > 0.0)
        rc = composite_pixel_layer(&c, l);
    if (rc == RS_OK)
        rc = cs_apply_mode(ctx, out, &d->mode);
    if (rc != RS_OK) {
        rs_image_free(ctx, out);
        return NULL;
    }
    return out;
}

/* {====== Merging, flattening, modes ======} */

static int check_merge(RsCtx *ctx, const ImgDoc *d, int i)
{
    if (check_index(ctx, d, i, "merge down") != RS_OK)
        return RS_ERR;
    const ImgLayer *up = d->layers[i], *lo = i > 0 ? d->layers[i - 1] : NULL;
    if (!lo)
        return rs_fail(ctx, "merge down: '%s' is the bottom layer", up->name);
    if (!up->visible || !lo->visible)
        return rs_fail(ctx, "merge down: '%s' is hidden", up->visible ? lo->name : up->name);
    if (!lo->img)
        return rs_fail(ctx, "merge down: cannot merge into adjustment layer '%s'", lo->name);
    return RS_OK;
}

int img_doc_merge_down(RsCtx *ctx, ImgDoc *d, int i)
{
    if (check_merge(ctx, d, i) != RS_OK)
        return RS_ERR;
    ImgLayer *up = d->layers[i], *lo = d->layers[i - 1];
    /* indices are tracked if either layer may have some */
    if ((may_have_index(up) || may_have_index(lo)) &&
        (img_layer_index(ctx, d, up) != RS_OK || img_layer_index(ctx, d, lo) != RS_OK))
        return RS_ERR;
    /* work on copies so that a failure leaves the document as it was */
    RsImage *img = rs_image_clone(ctx, lo->img);
    void *idx = NULL;
    int rc = img ? copy_blob(ctx, lo->index, (size_t)d->w * (size_t)d->h, &idx) : RS_ERR;
    Comp c;
    if (rc == RS_OK)
        rc = comp_begin(&c, ctx, d, img, idx);
    if (rc == RS_OK) {
        rc = layer_opacity(up) > 0.0 ? composite_one(&c, up) : RS_OK;
        rs_free(ctx, c.scratch);
    }
    if (rc != RS_OK) {
        rs_image_free(ctx, img);
        rs_free(ctx, idx);
        return rc;
    }
    rs_image_free(ctx, lo->img);
    rs_free(ctx, lo->index);
    lo->img = img;
    lo->index = idx;
    unlink_at(d, i);
    layer_free(ctx, up);
    d->current = i - 1;
    return RS_OK;
}

int img_doc_flatten(RsCtx *ctx, ImgDoc *d)
{
    bool track = false; /* indices are tracked if some layer may have them */
    for (int k = 0; k < d->nlayers; k++)
        track = track || (d->layers[k]->visible && may_have_index(d->layers[k]));
    for (int k = 0; track && k < d->nlayers; k++)
        if (img_layer_index(ctx, d, d->layers[k]) != RS_OK)
            return RS_ERR;
    ImgLayer *flat = layer_new(ctx, d->w, d->h, "background");
    if (!flat || (track && img_layer_index(ctx, d, flat) != RS_OK)) {
        layer_free(ctx, flat);
        return RS_ERR;
    }
    Comp c;
    int rc = comp_begin(&c, ctx, d, flat->img, flat->index);
    if (rc == RS_OK)
        rc = composite_all(&c);
    if (rc != RS_OK) {
        layer_free(ctx, flat);
        return rc;
    }
    for (int k = 0; k < d->nlayers; k++)
        layer_free(ctx, d->layers[k]);
    d->layers[0] = flat;
    d->nlayers = 1;
    d->current = 0;
    return RS_OK;
}

/* After pixels of l changed colour, an index whose palette colour the pixel
 * no longer shows is dropped. */
static void drop_stale_indices(const ImgDoc *d, ImgLayer *l)
{
    for (int y = 0; y < d->h; y++) {
        uint8_t *ix = l->index + (size_t)y * (size_t)d->w;
        for (int x = 0; x < d->w; x++)
            if (ix[x] != RS_NOINDEX && memcmp(rs_px(l->img, x, y), d->pal.rgb[ix[x] & 15], 3))
                ix[x] = RS_NOINDEX;
    }
}

int img_doc_set_mode(RsCtx *ctx, ImgDoc *d, const CsMode *m)
{
    if (cs_mode_check(ctx, m) != RS_OK)
        return RS_ERR;
    /* layers hold what the mode edits in: gray for gray, bitmap and duotone */
    bool to_gray = m->kind == CS_MODE_GRAY || m->kind == CS_MODE_BITMAP ||
                   m->kind == CS_MODE_DUOTONE;
    CsMode gray;
    cs_mode_defaults(&gray, CS_MODE_GRAY);
    gray.gray = m->gray;
    for (int i = 0; to_gray && i < d->nlayers; i++) {
        ImgLayer *l = d->layers[i];
        if (!l->img)
            continue;
        int rc = cs_apply_mode(ctx, l->img, &gray);
        if (rc != RS_OK)
            return rc;
        if (index_if_needed(ctx, d, l) != RS_OK)
            return RS_ERR;
        if (l->index)
            drop_stale_indices(d, l);
    }
    d->mode = *m;
    return RS_OK;
}
