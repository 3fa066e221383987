#ifndef GFX_DOC_H
#define GFX_DOC_H
/*
 * doc: the document — a size, an ordered stack of layers, the current layer,
 * and the BGI palette. Drawing goes to the current layer through an RsCanvas
 * (img_doc_canvas); output is the composite of the visible layers
 * (img_doc_composite).
 *
 * Ownership: img_doc_new returns an owned document; img_doc_free frees it and
 * every layer in it. Layers belong to their document; pointers to them stay
 * valid until the layer is removed or the document freed.
 */
#include "canvas.h"
#include "image.h"

#include <stdbool.h>

/* Blend modes for compositing a layer onto what is below it. */
typedef enum ImgBlend {
    IMG_BLEND_NORMAL = 0,
    IMG_BLEND_MULTIPLY,
    IMG_BLEND_SCREEN,
    IMG_BLEND_OVERLAY,
    IMG_BLEND_DARKEN,
    IMG_BLEND_LIGHTEN,
    IMG_BLEND_COLOR_DODGE,
    IMG_BLEND_COLOR_BURN,
    IMG_BLEND_HARD_LIGHT,
    IMG_BLEND_SOFT_LIGHT,
    IMG_BLEND_DIFFERENCE,
    IMG_BLEND_EXCLUSION,
    IMG_BLEND_HUE,
    IMG_BLEND_SATURATION,
    IMG_BLEND_COLOR,
    IMG_BLEND_LUMINOSITY,
    IMG_BLEND_ADD,          /* linear dodge */
    IMG_BLEND_LINEAR_BURN,
    IMG_BLEND_SUBTRACT,
    IMG_BLEND_DIVIDE,
    IMG_BLEND_COUNT
} ImgBlend;

typedef struct ImgLayer {
    char *name;       /* owned, unique within the document */
    RsImage *img;     /* owned RGBA pixels, document-sized */
    uint8_t *index;   /* owned palette-index plane (w bytes per row), RS_NOINDEX = none */
    RsImage *mask;    /* owned grey mask (R channel = visibility), or NULL */
    float opacity;    /* 0..1 */
    ImgBlend blend;   /* how it composites onto the layers below */
    bool visible;     /* hidden layers are left out of the composite */
} ImgLayer;

typedef struct ImgDoc {
    int w, h;           /* size of every layer */
    ImgLayer **layers;  /* bottom first */
    int nlayers;        /* number of layers, >= 1 */
    int cap;            /* allocated slots in layers */
    int current;        /* index of the layer drawing goes to */
    RsPalette pal;      /* the BGI palette */
    int bkcolor;        /* BGI background colour (the palette entry 0 shows it) */
} ImgDoc;

/* New w x h document with one opaque layer "background" filled with palette
 * entry 0 (black). NULL on failure. */
ImgDoc *img_doc_new(RsCtx *ctx, int w, int h);
void img_doc_free(RsCtx *ctx, ImgDoc *d);

/* Add a transparent layer named `name` on top and make it current.
 * Returns the layer or NULL (name taken, or out of memory). */
ImgLayer *img_doc_add_layer(RsCtx *ctx, ImgDoc *d, const char *name);

/* Index of the layer called name, or -1. */
int img_doc_find(const ImgDoc *d, const char *name);

/* A canvas that draws into the current layer, clipped to the document. */
void img_doc_canvas(ImgDoc *d, RsCanvas *c);

/* Palette entry i now shows rgb: update the palette and recolour every
 * pixel in every layer drawn with index i. */
void img_doc_set_palette_rgb(ImgDoc *d, int i, const uint8_t rgb[3]);

/* Fill layer l with a paint (palette index or RGBA; the index plane follows). */
void img_layer_fill(ImgDoc *d, ImgLayer *l, const RsPaint *p);

/* Composite every visible layer, bottom to top, into a new opaque-or-not
 * RGBA image of the document's size. NULL on failure. */
RsImage *img_doc_composite(RsCtx *ctx, const ImgDoc *d);

#endif
