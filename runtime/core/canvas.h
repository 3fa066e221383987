#ifndef GFX_CANVAS_H
#define GFX_CANVAS_H
/*
 * canvas: a drawing target, and how one pixel is written to it.
 *
 * An RsCanvas is what the 2D and 3D rasterizers draw into: an RGBA image,
 * optionally a palette-index plane beside it, the BGI palette, and a clip
 * rectangle. Every pixel drawn with a BGI palette colour also records its
 * index (0..15) in the plane, so changing a palette entry later recolours what
 * was drawn with it, as on VGA hardware; direct RGB colours, blended and
 * anti-aliased pixels record RS_NOINDEX.
 *
 * The plane may be made on demand (rs_canvas_lazy_index): while it is NULL
 * every pixel has the index `index_fill`, and the first write that would
 * leave another index makes the plane (filled with index_fill) and stores it
 * where the canvas was told to (a layer's field). Most pictures (a loaded
 * photo, a plot in RGB colours) never need one.
 *
 * Ownership: an RsCanvas borrows everything it points to; it is a plain
 * struct the caller fills (usually from an ImgDoc layer) and may live on the
 * stack.
 */
#include "image.h"
#include "rs.h"

#include <stdint.h>
#include <string.h>

#define RS_NOINDEX 0xFF /* index-plane value: not a palette pixel */

/* The 16-entry BGI palette: each entry is an EGA colour number 0..63 and
 * the RGB it shows as (or any RGB, after setrgbpalette). */
typedef struct RsPalette {
    uint8_t rgb[16][3]; /* what each entry looks like */
    int8_t ega[16];     /* EGA colour number per entry, -1 after setrgbpalette */
} RsPalette;

/* Write operations (the BGI putimage/setwritemode ops, plus blending). */
typedef enum RsOp {
    RS_OP_COPY = 0, /* replace the pixel */
    RS_OP_XOR = 1,  /* index ^ src (palette pixels) or RGB ^ src */
    RS_OP_OR = 2,
    RS_OP_AND = 3,
    RS_OP_NOT = 4,  /* replace with the inverse of the source */
    RS_OP_OVER = 5  /* source-over alpha blend (used for alpha < 255) */
} RsOp;

/* How to paint one pixel. Build it with rs_paint_index or rs_paint_rgba. */
typedef struct RsPaint {
    uint8_t rgba[4]; /* colour to write (for palette paints: the palette RGB) */
    uint8_t index;   /* palette index 0..15, or RS_NOINDEX */
    uint8_t op;      /* an RsOp */
} RsPaint;

typedef struct RsCanvas {
    RsImage *img;            /* RGBA target (borrowed) */
    uint8_t *index;          /* palette-index plane, or NULL (then indices are not kept) */
    size_t index_stride;     /* bytes per row of the index plane */
    const RsPalette *pal;    /* palette used by index ops (borrowed, not NULL) */
    int cx0, cy0, cx1, cy1;  /* clip rectangle, inclusive, in image pixels */
    RsCtx *work;             /* pixels written are counted here (rs_tick), or NULL; once
                                it has stopped, writes are skipped */
    uint8_t **index_home;    /* where a plane made on demand is stored (borrowed), or NULL:
                                then none is made and a NULL index keeps no indices */
    uint8_t index_fill;      /* the index of every pixel while index is NULL */
} RsCanvas;

/* The default BGI palette (EGA colours 0,1,2,3,4,5,20,7,56..63). */
void rs_palette_default(RsPalette *pal);
/* RGB of BGI colour index 0..15 (wrapping) in the default palette. */
void rs_default_rgb(int index, uint8_t rgb[3]);

/* RGB of an EGA colour number 0..63 (rgbRGB bits, 0x55/0xAA levels). */
void rs_ega_rgb(int ega, uint8_t rgb[3]);

/* Set up a canvas over img (index plane optional) clipped to the image,
 * counting no work. */
void rs_canvas_init(RsCanvas *c, RsImage *img, uint8_t *index, size_t index_stride,
                    const RsPalette *pal);

/* Let c make its index plane on demand (c->work must be set: the plane is
 * allocated there): *home is the plane or NULL, and while it is NULL every
 * pixel has index `fill` (RS_NOINDEX or 0..15). A plane made is w bytes a
 * row and stored in *home (the owner frees it). If it cannot be allocated,
 * c->work stops with "out of memory" (rs_stop) and writes are skipped. */
void rs_canvas_lazy_index(RsCanvas *c, uint8_t **home, uint8_t fill);

/* Make c's plane on demand now (every pixel gets the fill); NULL, with
 * c->work stopped, when it cannot be allocated. */
uint8_t *rs_canvas_index_make(RsCanvas *c);

/* The plane through which a write of index v must go: c->index, made first
 * if v differs from the fill; NULL when nothing needs writing (no plane is
 * kept, or v is what every pixel already has). Inline: fills ask once per
 * span. */
static inline uint8_t *rs_canvas_index_put(RsCanvas *c, uint8_t v)
{
    if (c->index || !c->index_home)
        return c->index;
    if (*c->index_home) /* made since by another canvas on the same home */
        return c->index = *c->index_home;
    return v == c->index_fill ? NULL : rs_canvas_index_make(c);
}

/* The same for a write with paint p (whatever its op leaves). */
uint8_t *rs_canvas_index_for(RsCanvas *c, const RsPaint *p);

/* The plane to read indices from now: c->index, or one that another canvas
 * on the same home has made since; NULL: every pixel has c->index_fill. */
static inline const uint8_t *rs_canvas_plane(const RsCanvas *c)
{
    return c->index ? c->index : c->index_home ? *c->index_home : NULL;
}

/* Narrow the clip rectangle (inclusive); it is intersected with the image. */
void rs_canvas_clip(RsCanvas *c, int x0, int y0, int x1, int y1);

/* Paint for palette entry `index` (0..15) with op. (Inline, as the next:
 * one-pixel calls build a paint per pixel.) */
static inline RsPaint rs_paint_index(const RsPalette *pal, int index, RsOp op)
{
    RsPaint p;
    index &= 15;
    memcpy(p.rgba, pal->rgb[index], 3);
    p.rgba[3] = 255;
    p.index = (uint8_t)index;
    p.op = (uint8_t)op;
    return p;
}

/* Paint for a direct colour; alpha < 255 turns COPY into OVER. */
static inline RsPaint rs_paint_rgba(const uint8_t rgba[4], RsOp op)
{
    RsPaint p;
    memcpy(p.rgba, rgba, 4);
    p.index = RS_NOINDEX;
    p.op = (uint8_t)(op == RS_OP_COPY && rgba[3] < 255 ? RS_OP_OVER : op);
    return p;
}

/* Write one pixel, clipped. */
void rs_plot(RsCanvas *c, int x, int y, const RsPaint *p);

/* Write pixels x0..x1 (inclusive, any order) of row y, clipped. */
void rs_span(RsCanvas *c, int x0, int x1, int y, const RsPaint *p);

/* Write one pixel with coverage 0..255 (anti-aliasing): blends the paint's
 * colour over the pixel with alpha scaled by coverage; the index becomes
 * RS_NOINDEX unless coverage is 255 and the paint is opaque COPY. */
void rs_plot_cov(RsCanvas *c, int x, int y, const RsPaint *p, int coverage);

/* Read a pixel (no clipping beyond the image): its RGBA and its index
 * (RS_NOINDEX if none). Returns 0 if (x, y) is outside the image. */
int rs_read(const RsCanvas *c, int x, int y, uint8_t rgba[4], uint8_t *index);

/* After palette entry i changed: recolour every pixel of img whose index is
 * i. index NULL means every pixel has index `fill`. */
void rs_recolor_index(RsImage *img, const uint8_t *index, size_t index_stride, uint8_t fill,
                      const RsPalette *pal, int i);

#endif
