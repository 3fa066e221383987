#ifndef GFX_DOC_H
#define GFX_DOC_H
/*
 * doc: the document, as in an image editor — a size, an ordered stack of
 * layers, the current layer, the BGI palette and the colour mode. Drawing goes
 * to the current layer through an RsCanvas (img_doc_canvas); output is the
 * composite of the visible layers (img_doc_composite), bottom to top.
 *
 * A layer is either a pixel layer (RGBA image plus a palette-index plane) or
 * an adjustment layer (an ImgAdjustFn with its parameters, no pixels of its
 * own, applied at composite time to everything below it, so it can be
 * switched off and on without loss). Every layer has an opacity, a blend mode
 * (blend.h), a visibility and optionally a mask: a gray image the document's
 * size whose R channel is the visibility 0..255. A linked mask moves with its
 * layer (img_layer_translate). Pixel layers may carry layer styles (drop
 * shadow, outer glow, inner shadow, stroke) computed at composite time from
 * the layer's alpha after its mask.
 *
 * How one pixel layer composites onto what is below (docs/layers.md):
 *   1. content = the layer's pixels with alpha scaled by the mask;
 *   2. drop shadow, then outer glow, blend onto the backdrop with their own
 *      modes and opacities (times the layer's opacity);
 *   3. inner shadow (clipped to the content) and stroke are composited onto
 *      the content;
 *   4. the result blends onto the backdrop with the layer's mode and opacity.
 * An adjustment layer: the backdrop is adjusted by its function, then the
 * backdrop goes towards B(backdrop, adjusted) by opacity * mask (the "mix" of
 * blend.h; alpha is kept unless the adjustment changes it).
 *
 * Modes: img_doc_set_mode converts the layers to what the mode edits in
 * (gray for the gray, bitmap and duotone modes; the others keep RGB) and the
 * composite is converted to the mode's output (cs_apply_mode: gray, 1-bit
 * dither, duotone inks, quantized palette; rgb/cmyk/lab/hsb unchanged), so
 * what is drawn after a mode change also comes out in that mode. Going back
 * to "rgb" does not bring colours back.
 *
 * Ownership: img_doc_new returns an owned document; img_doc_free frees it and
 * every layer in it. Layers belong to their document; pointers to them stay
 * valid until the layer is removed, merged or flattened or the document
 * freed. Adjustment parameters are copied into the layer (a flat blob: no
 * pointers inside). Images returned by the composite/render functions belong
 * to the caller.
 */
#include "blend.h"
#include "core/canvas.h"
#include "colorspace.h"
#include "core/image.h"

#include <stdbool.h>
#include <stddef.h>

/* An adjustment (adjust.h's adj_xxx family, through a small wrapper):
 * change img in place inside the selection sel (NULL = everywhere), with the
 * parameters blob. RS_OK, RS_ERR or RS_STOP. Adjustment layers call it with
 * sel NULL and apply their own mask and opacity. */
typedef int (*ImgAdjustFn)(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *params);

/* Layer styles (Photoshop's layer effects), one of each per layer. */
typedef enum ImgStyleKind {
    IMG_STYLE_DROP_SHADOW = 0, /* blurred offset copy of the alpha, below the layer */
    IMG_STYLE_OUTER_GLOW,      /* blurred spread of the alpha, below the layer */
    IMG_STYLE_INNER_SHADOW,    /* blurred offset inverse of the alpha, inside the layer */
    IMG_STYLE_STROKE,          /* an outline of the alpha's edge */
    IMG_STYLE_COUNT
} ImgStyleKind;

/* Where a stroke lies relative to the edge. */
typedef enum ImgStrokePos {
    IMG_STROKE_OUTSIDE = 0, /* the width entirely outside the shape */
    IMG_STROKE_INSIDE,      /* entirely inside */
    IMG_STROKE_CENTER       /* half and half (outside gets the larger half) */
} ImgStrokePos;

typedef struct ImgStyle {
    bool on;           /* the effect is applied */
    uint8_t rgb[3];    /* its colour */
    double opacity;    /* 0..1 */
    ImgBlend blend;    /* how it composites (multiply for shadows, screen for glow,
                          normal for stroke by default) */
    int dx, dy;        /* offset in pixels (drop and inner shadow), -4096..4096 */
    double blur;       /* Gaussian sigma in pixels, 0..1000 (shadows and glow) */
    int spread;        /* pixels the alpha grows (drop shadow, glow) or the inverse
                          grows, "choke" (inner shadow) before the blur, 0..1000 */
    int size;          /* stroke width in pixels, 1..1000 */
    ImgStrokePos pos;  /* stroke position */
} ImgStyle;

typedef struct ImgLayer {
    char *name;        /* owned, unique within the document */
    RsImage *img;      /* owned RGBA pixels, document-sized; NULL for adjustment layers */
    uint8_t *index;    /* owned palette-index plane (w bytes per row), RS_NOINDEX = none;
                          made on demand: NULL while every pixel has index_fill (always
                          NULL for adjustment layers) */
    uint8_t index_fill;/* the index of every pixel while index is NULL (RS_NOINDEX after
                          a transparent start or a photo, 0 after a fill with BGI colour 0) */
    RsImage *mask;     /* owned grey mask (R channel = visibility), or NULL; adjustment
                          layers always have one */
    float opacity;     /* 0..1 (values outside are clamped when compositing, NaN is 0) */
    ImgBlend blend;    /* how it composites onto the layers below */
    bool visible;      /* hidden layers are left out of the composite */
    bool mask_linked;  /* moving the layer moves its mask too (default true) */
    bool mask_off;     /* the mask is kept but ignored (default false) */
    uint8_t mask_fill; /* what the mask was created with: fills areas a move uncovers */
    ImgAdjustFn adjust;    /* non-NULL: an adjustment layer */
    void *adjust_params;   /* owned copy of its parameters, or NULL */
    size_t adjust_size;    /* bytes in adjust_params */
    ImgStyle styles[IMG_STYLE_COUNT]; /* layer effects, indexed by ImgStyleKind */
} ImgLayer;

/* The most layers a document may have (a fixed limit: past it, adding one
 * fails with ctx->limit RS_LIMIT_LAYERS). */
#define IMG_MAX_LAYERS 1000

typedef struct ImgDoc {
    int w, h;           /* size of every layer */
    ImgLayer **layers;  /* bottom first */
    int nlayers;        /* number of layers, >= 1 */
    int cap;            /* allocated slots in layers */
    int current;        /* index of the layer drawing goes to */
    RsPalette pal;      /* the BGI palette */
    int bkcolor;        /* BGI background colour (the palette entry 0 shows it) */
    CsMode mode;        /* colour mode (CS_MODE_RGB initially) */
    RsCtx *ctx;         /* the context it was made with (borrowed): canvases on it
                           count their pixels there as work */
} ImgDoc;

/* {====== Document and layers ======} */

/* New w x h document with one opaque layer "background" filled with palette
 * entry 0 (black). NULL on failure. */
ImgDoc *img_doc_new(RsCtx *ctx, int w, int h);

/* The document that img_doc_new at img's size followed by drawing the
 * opaque img over everything gives, without a second copy of the pixels:
 * its background layer takes img (owned, tightly packed; it belongs to the
 * document from then on, and stays the caller's when NULL is returned). No
 * pixel has a palette index. */
ImgDoc *img_doc_adopt(RsCtx *ctx, RsImage *img);
void img_doc_free(RsCtx *ctx, ImgDoc *d);

/* Add a transparent layer named `name` on top and make it current.
 * Returns the layer or NULL (name taken, or out of memory). */
ImgLayer *img_doc_add_layer(RsCtx *ctx, ImgDoc *d, const char *name);

/* The same at stack position at (0 = bottom .. nlayers = top). */
ImgLayer *img_doc_insert_layer(RsCtx *ctx, ImgDoc *d, const char *name, int at);

/* Add an adjustment layer on top and make it current: fn with a copy of
 * params (size bytes; params may be NULL when size is 0), a white mask.
 * NULL on failure (name taken, fn NULL, out of memory). */
ImgLayer *img_doc_add_adjustment(RsCtx *ctx, ImgDoc *d, const char *name, ImgAdjustFn fn,
                                 const void *params, size_t size);

/* Replace an adjustment layer's function and parameters (copied). */
int img_layer_set_adjustment(RsCtx *ctx, ImgLayer *l, ImgAdjustFn fn, const void *params,
                             size_t size);

/* Index of the layer called name, or -1. */
int img_doc_find(const ImgDoc *d, const char *name);

/* Make layer i current. RS_ERR if i is out of range. */
int img_doc_set_current(RsCtx *ctx, ImgDoc *d, int i);

/* A canvas that draws into the current layer, clipped to the document. For
 * an adjustment layer it draws into the layer's mask (as Photoshop does). */
void img_doc_canvas(ImgDoc *d, RsCanvas *c);

/* Make layer l's index plane if it has none yet (every pixel gets
 * l->index_fill), for code that reads or writes the plane directly. RS_OK
 * (also for an adjustment layer, which has none) or RS_ERR. */
int img_layer_index(RsCtx *ctx, const ImgDoc *d, ImgLayer *l);

/* Pixel layer l takes the opaque, document-sized, owned and tightly packed
 * img in place of its pixels (its own are freed): what drawing img over the
 * whole layer gives, without the copy. No palette index remains. */
void img_layer_adopt(RsCtx *ctx, ImgDoc *d, ImgLayer *l, RsImage *img);

/* Palette entry i now shows rgb: update the palette and recolour every
 * pixel in every layer drawn with index i. */
void img_doc_set_palette_rgb(ImgDoc *d, int i, const uint8_t rgb[3]);

/* Fill layer l with a paint (palette index or RGBA; the index plane follows).
 * An adjustment layer's mask is filled instead. */
void img_layer_fill(ImgDoc *d, ImgLayer *l, const RsPaint *p);

/* {====== Reordering and restructuring ======}
 * Indices count from the bottom (0). The current layer stays the same layer
 * unless it is removed. Errors name the layer: "merge down: 'fg' is the
 * bottom layer". */

/* Remove layer i (the last layer cannot be removed). The layer below becomes
 * current if the current one goes. */
int img_doc_remove(RsCtx *ctx, ImgDoc *d, int i);

/* Rename layer i (names are unique; "" is not allowed). */
int img_doc_rename(RsCtx *ctx, ImgDoc *d, int i, const char *name);

/* Move layer `from` to stack position `to` (both 0..nlayers-1). */
int img_doc_move(RsCtx *ctx, ImgDoc *d, int from, int to);

/* One step up / down; at the top / bottom nothing happens (RS_OK). */
int img_doc_raise(RsCtx *ctx, ImgDoc *d, int i);
int img_doc_lower(RsCtx *ctx, ImgDoc *d, int i);

/* Put layer i directly above / below layer j (i != j). */
int img_doc_move_above(RsCtx *ctx, ImgDoc *d, int i, int j);
int img_doc_move_below(RsCtx *ctx, ImgDoc *d, int i, int j);

/* Copy layer i (pixels, mask, styles, parameters, settings) directly above
 * it and make the copy current. name NULL gives "<name> copy", then
 * "<name> copy 2", ... NULL on failure. */
ImgLayer *img_doc_duplicate(RsCtx *ctx, ImgDoc *d, int i, const char *name);

/* Merge layer i into the layer below: i is composited (mode, opacity, mask,
 * styles; an adjustment layer is applied) onto the lower layer's pixels,
 * which keeps its own name, opacity, mode and mask; i is removed and the
 * lower layer becomes current. Both must be visible and the lower one a
 * pixel layer. Palette indices survive where a pixel did not change (or
 * became exactly an indexed pixel of the upper layer). */
int img_doc_merge_down(RsCtx *ctx, ImgDoc *d, int i);

/* Flatten: the composite (before the mode's output conversion) replaces all
 * layers as one opaque-or-not layer "background"; hidden layers are
 * discarded. */
int img_doc_flatten(RsCtx *ctx, ImgDoc *d);

/* {====== Masks and moving ======} */

/* Give layer l a new mask filled with value (255 reveals all, 0 hides all),
 * replacing any mask it has. */
int img_layer_add_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, uint8_t value);

/* Give layer l a mask copied from src (document-sized; its R channel; e.g. a
 * selection from select.h). */
int img_layer_set_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, const RsImage *src);

/* Drop the mask (an adjustment layer's mask becomes all white instead). */
void img_layer_remove_mask(RsCtx *ctx, ImgLayer *l);

/* Bake the mask into the alpha of a pixel layer and drop it. */
int img_layer_apply_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l);

/* A canvas onto l's mask (which must exist): draw gray to show or hide. */
void img_doc_mask_canvas(ImgDoc *d, ImgLayer *l, RsCanvas *c);

/* Move a layer's pixels (and its mask if linked) by (dx, dy); what moves off
 * the document is cut, what is uncovered is transparent (mask: mask_fill).
 * Adjustment layers move their mask. */
int img_layer_translate(RsCtx *ctx, ImgDoc *d, ImgLayer *l, int dx, int dy);

/* Move only the mask by (dx, dy). */
int img_layer_translate_mask(RsCtx *ctx, ImgDoc *d, ImgLayer *l, int dx, int dy);

/* {====== Layer styles ======} */

/* Photoshop-like defaults for effect k, switched on: drop shadow black 75%
 * multiply, offset (5, 5), blur 3; outer glow (255,255,190) 75% screen, blur
 * 4; inner shadow black 75% multiply, offset (3, 3), blur 2; stroke black
 * 100% normal, size 3, outside. */
void img_style_defaults(ImgStyle *s, ImgStyleKind k);

/* Set (copy, after range checks) effect k of a pixel layer. */
int img_layer_set_style(RsCtx *ctx, ImgLayer *l, ImgStyleKind k, const ImgStyle *s);

/* Switch effect k off (k = IMG_STYLE_COUNT: all of them). */
void img_layer_clear_style(ImgLayer *l, ImgStyleKind k);

/* Effect for a name ("drop-shadow", "outer-glow", "inner-shadow", "stroke";
 * '_' or ' ' for '-', case ignored) or -1; stroke position likewise
 * ("outside", "inside", "center"/"centre") or -1. */
int img_style_from_name(const char *name);
int img_stroke_pos_from_name(const char *name);

/* {====== Output ======} */

/* Composite every visible layer, bottom to top, into a new opaque-or-not
 * RGBA image of the document's size, converted to the document's mode.
 * NULL on failure (ctx->err says why; "stopped" when the work limit hit). */
RsImage *img_doc_composite(RsCtx *ctx, const ImgDoc *d);

/* The composite without making it, when it equals one layer's pixels: one
 * visible pixel layer at full opacity, normal mode, no mask or styles, every
 * pixel opaque (or zero), RGB mode. The image is the layer's (borrowed,
 * valid until the document changes); NULL when a real composite is needed. */
const RsImage *img_doc_composite_view(const ImgDoc *d);

/* Layer i alone as it would composite over transparency (mask, opacity,
 * styles; its blend mode has no effect on transparency), converted to the
 * document's mode: "save one layer". NULL on failure, e.g. for an adjustment
 * layer, which has no pixels of its own. */
RsImage *img_doc_render_layer(RsCtx *ctx, const ImgDoc *d, int i);

/* Change the document's colour mode (checked with cs_mode_check): convert
 * every pixel layer for the new mode and keep m for later composites. */
int img_doc_set_mode(RsCtx *ctx, ImgDoc *d, const CsMode *m);

#endif
