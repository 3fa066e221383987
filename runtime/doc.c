/* doc: the layer stack, palette recolouring and the composite. */
#include "doc.h"

#include <string.h>

static void layer_free(RsCtx *ctx, ImgLayer *l)
{
    if (!l)
        return;
    rs_free(ctx, l->name);
    rs_image_free(ctx, l->img);
    rs_free(ctx, l->index);
    rs_image_free(ctx, l->mask);
    rs_free(ctx, l);
}

static ImgLayer *layer_new(RsCtx *ctx, int w, int h, const char *name)
{
    ImgLayer *l = rs_calloc(ctx, 1, sizeof *l);
    if (!l)
        return NULL;
    l->name = rs_strdup(ctx, name);
    l->img = rs_image_new(ctx, w, h, NULL);
    l->index = rs_malloc(ctx, (size_t)w * (size_t)h);
    if (!l->name || !l->img || !l->index) {
        layer_free(ctx, l);
        return NULL;
    }
    memset(l->index, RS_NOINDEX, (size_t)w * (size_t)h);
    l->opacity = 1.0f;
    l->blend = IMG_BLEND_NORMAL;
    l->visible = true;
    return l;
}

static int push_layer(RsCtx *ctx, ImgDoc *d, ImgLayer *l)
{
    if (d->nlayers == d->cap) {
        int ncap = d->cap ? d->cap * 2 : 4;
        ImgLayer **nl = rs_realloc(ctx, d->layers, sizeof *nl * (size_t)ncap);
        if (!nl)
            return RS_ERR;
        d->layers = nl;
        d->cap = ncap;
    }
    d->layers[d->nlayers++] = l;
    return RS_OK;
}

ImgDoc *img_doc_new(RsCtx *ctx, int w, int h)
{
    if (rs_image_check_size(ctx, w, h, 0, 0) != RS_OK)
        return NULL;
    ImgDoc *d = rs_calloc(ctx, 1, sizeof *d);
    if (!d)
        return NULL;
    d->w = w;
    d->h = h;
    rs_palette_default(&d->pal);
    ImgLayer *bg = layer_new(ctx, w, h, "background");
    if (!bg || push_layer(ctx, d, bg) != RS_OK) {
        layer_free(ctx, bg);
        img_doc_free(ctx, d);
        return NULL;
    }
    RsPaint p = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    img_layer_fill(d, bg, &p);
    return d;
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

ImgLayer *img_doc_add_layer(RsCtx *ctx, ImgDoc *d, const char *name)
{
    if (img_doc_find(d, name) >= 0) {
        rs_fail(ctx, "a layer named '%s' already exists", name);
        return NULL;
    }
    ImgLayer *l = layer_new(ctx, d->w, d->h, name);
    if (!l)
        return NULL;
    if (push_layer(ctx, d, l) != RS_OK) {
        layer_free(ctx, l);
        return NULL;
    }
    d->current = d->nlayers - 1;
    return l;
}

void img_doc_canvas(ImgDoc *d, RsCanvas *c)
{
    ImgLayer *l = d->layers[d->current];
    rs_canvas_init(c, l->img, l->index, (size_t)d->w, &d->pal);
}

void img_doc_set_palette_rgb(ImgDoc *d, int i, const uint8_t rgb[3])
{
    i &= 15;
    memcpy(d->pal.rgb[i], rgb, 3);
    for (int k = 0; k < d->nlayers; k++)
        rs_recolor_index(d->layers[k]->img, d->layers[k]->index, (size_t)d->w, &d->pal, i);
}

void img_layer_fill(ImgDoc *d, ImgLayer *l, const RsPaint *p)
{
    RsCanvas c;
    rs_canvas_init(&c, l->img, l->index, (size_t)d->w, &d->pal);
    for (int y = 0; y < d->h; y++)
        rs_span(&c, 0, d->w - 1, y, p);
}

/* Normal source-over of one layer row onto the destination row, with the
 * layer's opacity and optional mask. Other blend modes live in blend.c. */
static void over_row(uint8_t *dst, const uint8_t *src, const uint8_t *mask, int w, int op256)
{
    for (int x = 0; x < w; x++, dst += 4, src += 4) {
        int sa = src[3] * op256 / 256;
        if (mask)
            sa = sa * mask[4 * x] / 255;
        if (sa == 0)
            continue;
        int da = dst[3];
        int oa = sa * 255 + da * (255 - sa);
        for (int k = 0; k < 3; k++)
            dst[k] = (uint8_t)((src[k] * sa * 255 + dst[k] * da * (255 - sa) + oa / 2) / oa);
        dst[3] = (uint8_t)((oa + 127) / 255);
    }
}

RsImage *img_doc_composite(RsCtx *ctx, const ImgDoc *d)
{
    RsImage *out = rs_image_new(ctx, d->w, d->h, NULL);
    if (!out)
        return NULL;
    for (int i = 0; i < d->nlayers; i++) {
        const ImgLayer *l = d->layers[i];
        if (!l->visible || l->opacity <= 0.0f)
            continue;
        int op256 = (int)(l->opacity * 256.0f + 0.5f);
        for (int y = 0; y < d->h; y++)
            over_row(rs_px(out, 0, y), rs_px(l->img, 0, y),
                     l->mask ? rs_px(l->mask, 0, y) : NULL, d->w, op256);
    }
    return out;
}
