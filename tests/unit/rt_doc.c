/* Unit tests of runtime/doc: the layer stack, compositing with opacity,
 * blend modes and masks, reordering, duplicate, merge down, flatten,
 * adjustment layers, layer styles, moving layers and masks, colour modes,
 * rendering one layer, and failure paths. */
#include "check.h"
#include "testpng.h"
#include "image/doc.h"
#include "codec/png_io.h"
#include "image/select.h"

#include <stdlib.h>

static const uint8_t *px(const RsImage *im, int x, int y)
{
    return rs_px(im, x, y);
}

static bool is_rgba(const uint8_t *p, int r, int g, int b, int a)
{
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

#define CHECK_PX(p, r, g, b, a)                                                             \
    do {                                                                                    \
        const uint8_t *q_ = (p);                                                            \
        if (!is_rgba(q_, r, g, b, a))                                                       \
            fprintf(stderr, "%s:%d: pixel (%d,%d,%d,%d), expected (%d,%d,%d,%d)\n", __FILE__, \
                    __LINE__, q_[0], q_[1], q_[2], q_[3], r, g, b, a);                      \
        CHECK(is_rgba(q_, r, g, b, a));                                                     \
    } while (0)

/* Fill the rectangle [x0,x1] x [y0,y1] of layer l with an RGBA colour. */
static void rect(ImgDoc *d, ImgLayer *l, int x0, int y0, int x1, int y1, const uint8_t rgba[4])
{
    RsCanvas c;
    if (l->img) {
        rs_canvas_init(&c, l->img, l->index, (size_t)d->w, &d->pal);
        c.work = d->ctx;
        rs_canvas_lazy_index(&c, &l->index, l->index_fill);
    } else {
        img_doc_mask_canvas(d, l, &c);
    }
    RsPaint p = rs_paint_rgba(rgba, RS_OP_COPY);
    p.op = RS_OP_COPY;
    for (int y = y0; y <= y1; y++)
        rs_span(&c, x0, x1, y, &p);
}

static const uint8_t RED[4] = {255, 0, 0, 255}, BLUE[4] = {0, 0, 255, 255},
                     WHITE[4] = {255, 255, 255, 255}, GREEN[4] = {0, 255, 0, 255};

static void test_basics(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 4, 2);
    CHECK_INT(d->nlayers, 1);
    CHECK_STR(d->layers[0]->name, "background");
    CHECK_INT(d->mode.kind, CS_MODE_RGB);
    RsImage *out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 3, 1), 0, 0, 0, 255); /* opaque black */
    rs_image_free(ctx, out);
    ImgLayer *fg = img_doc_add_layer(ctx, d, "fg");
    CHECK(fg && d->current == 1);
    CHECK_PX(px(fg->img, 0, 0), 0, 0, 0, 0); /* transparent */
    CHECK(img_doc_add_layer(ctx, d, "fg") == NULL);
    CHECK_STR(ctx->err, "a layer named 'fg' already exists");
    CHECK(img_doc_add_layer(ctx, d, "") == NULL);
    CHECK_STR(ctx->err, "a layer name must not be empty");
    CHECK(img_doc_insert_layer(ctx, d, "x", 5) == NULL);
    CHECK_STR(ctx->err, "layer: position 5 is outside 0..2");
    /* opacity .4: red over black = .4 -> 102; blue layer hidden */
    rect(d, fg, 0, 0, 3, 1, RED);
    fg->opacity = 0.4f;
    ImgLayer *hid = img_doc_add_layer(ctx, d, "hidden");
    rect(d, hid, 0, 0, 3, 1, BLUE);
    hid->visible = false;
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 1, 1), 102, 0, 0, 255);
    rs_image_free(ctx, out);
    /* odd opacities are clamped: NaN is 0, 7 is 1 */
    fg->opacity = NAN;
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 1, 1), 0, 0, 0, 255);
    rs_image_free(ctx, out);
    fg->opacity = 7.0f;
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 1, 1), 255, 0, 0, 255);
    rs_image_free(ctx, out);
    CHECK_INT(img_doc_set_current(ctx, d, 3), RS_ERR);
    CHECK_STR(ctx->err, "current layer: no layer 3 (the document has 3)");
    CHECK_INT(img_doc_set_current(ctx, d, 0), RS_OK);
    img_doc_free(ctx, d);
}

static void test_blend_and_mask(RsCtx *ctx)
{
    /* background gray .4 (102); a layer .8 (204) in multiply: .4 * .8 = .32 -> 81.6 */
    ImgDoc *d = img_doc_new(ctx, 4, 2);
    const uint8_t g102[4] = {102, 102, 102, 255}, g204[4] = {204, 204, 204, 255};
    rect(d, d->layers[0], 0, 0, 3, 1, g102);
    ImgLayer *l = img_doc_add_layer(ctx, d, "m");
    rect(d, l, 0, 0, 3, 1, g204);
    l->blend = IMG_BLEND_MULTIPLY;
    /* mask: x 0..1 shown, x 2 at 102 (.4), x 3 hidden */
    CHECK_INT(img_layer_add_mask(ctx, d, l, 0), RS_OK);
    rect(d, l, 0, 0, 1, 1, WHITE); /* draws into the layer, not the mask */
    l->blend = IMG_BLEND_MULTIPLY;
    RsCanvas mc;
    img_doc_mask_canvas(d, l, &mc);
    RsPaint white = rs_paint_rgba(WHITE, RS_OP_COPY), gray = rs_paint_rgba(g102, RS_OP_COPY);
    rs_span(&mc, 0, 1, 0, &white);
    rs_span(&mc, 0, 1, 1, &white);
    rs_span(&mc, 2, 2, 0, &gray);
    rs_span(&mc, 2, 2, 1, &gray);
    RsImage *out = img_doc_composite(ctx, d);
    /* x 0: white layer pixel, multiply: .4 * 1 = .4 -> 102 */
    CHECK_PX(px(out, 0, 0), 102, 102, 102, 255);
    /* x 2: multiply .32 at t = .4: .4 + .4 (.32 - .4) = .368 -> 93.8 */
    CHECK_PX(px(out, 2, 0), 94, 94, 94, 255);
    CHECK_PX(px(out, 3, 0), 102, 102, 102, 255);
    rs_image_free(ctx, out);
    /* mask off: multiply everywhere except x 0..1 (white) */
    l->mask_off = true;
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 3, 1), 82, 82, 82, 255);
    rs_image_free(ctx, out);
    l->mask_off = false;
    /* apply mask bakes it into alpha: x 2 alpha 102, x 3 alpha 0 */
    CHECK_INT(img_layer_apply_mask(ctx, d, l), RS_OK);
    CHECK(l->mask == NULL);
    CHECK_INT(px(l->img, 2, 0)[3], 102);
    CHECK_INT(px(l->img, 3, 0)[3], 0);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 2, 0), 94, 94, 94, 255);
    rs_image_free(ctx, out);
    /* a mask from a selection */
    RsImage *sel = img_sel_new(ctx, 4, 2, 0);
    img_sel_rect(ctx, sel, 3, 0, 1, 2, IMG_SEL_REPLACE);
    CHECK_INT(img_layer_set_mask(ctx, d, l, sel), RS_OK);
    CHECK_INT(px(l->mask, 3, 1)[0], 255);
    CHECK_INT(px(l->mask, 0, 1)[0], 0);
    RsImage *bad = img_sel_new(ctx, 3, 2, 0);
    CHECK_INT(img_layer_set_mask(ctx, d, l, bad), RS_ERR);
    CHECK_STR(ctx->err, "mask: image is 3x2, the document is 4x2");
    img_layer_remove_mask(ctx, l);
    CHECK(l->mask == NULL);
    rs_image_free(ctx, bad);
    rs_image_free(ctx, sel);
    img_doc_free(ctx, d);
}

/* Names of the stack, bottom first, joined with spaces. */
static const char *order(const ImgDoc *d)
{
    static char buf[256];
    buf[0] = '\0';
    for (int i = 0; i < d->nlayers; i++) {
        if (i)
            strcat(buf, " ");
        strcat(buf, d->layers[i]->name);
    }
    return buf;
}

static void test_ordering(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 2, 2);
    img_doc_add_layer(ctx, d, "a");
    img_doc_add_layer(ctx, d, "b");
    img_doc_add_layer(ctx, d, "c");
    CHECK_STR(order(d), "background a b c");
    CHECK_INT(img_doc_set_current(ctx, d, 1), RS_OK); /* "a" */
    CHECK_INT(img_doc_raise(ctx, d, 1), RS_OK);
    CHECK_STR(order(d), "background b a c");
    CHECK_STR(d->layers[d->current]->name, "a"); /* current follows the layer */
    CHECK_INT(img_doc_raise(ctx, d, 3), RS_OK);  /* top: nothing */
    CHECK_STR(order(d), "background b a c");
    CHECK_INT(img_doc_lower(ctx, d, 0), RS_OK);
    CHECK_INT(img_doc_lower(ctx, d, 3), RS_OK);
    CHECK_STR(order(d), "background b c a");
    CHECK_INT(img_doc_move_above(ctx, d, 0, 3), RS_OK); /* background above a */
    CHECK_STR(order(d), "b c a background");
    CHECK_INT(img_doc_move_below(ctx, d, 3, 0), RS_OK); /* background below b */
    CHECK_STR(order(d), "background b c a");
    CHECK_INT(img_doc_move_above(ctx, d, 3, 1), RS_OK); /* a above b */
    CHECK_STR(order(d), "background b a c");
    CHECK_INT(img_doc_move_below(ctx, d, 1, 3), RS_OK); /* b below c */
    CHECK_STR(order(d), "background a b c");
    CHECK_INT(img_doc_move(ctx, d, 3, 0), RS_OK);
    CHECK_STR(order(d), "c background a b");
    CHECK_INT(img_doc_move(ctx, d, 0, 3), RS_OK);
    CHECK_STR(order(d), "background a b c");
    CHECK_INT(img_doc_move_above(ctx, d, 2, 2), RS_ERR);
    CHECK_STR(ctx->err, "move above: cannot move 'b' relative to itself");
    CHECK_INT(img_doc_move(ctx, d, 0, 4), RS_ERR);
    CHECK_STR(ctx->err, "move layer: no layer 4 (the document has 4)");
    /* rename */
    CHECK_INT(img_doc_rename(ctx, d, 1, "alpha"), RS_OK);
    CHECK_INT(img_doc_rename(ctx, d, 1, "alpha"), RS_OK);
    CHECK_INT(img_doc_rename(ctx, d, 1, "b"), RS_ERR);
    CHECK_STR(ctx->err, "a layer named 'b' already exists");
    CHECK_INT(img_doc_find(d, "alpha"), 1);
    /* duplicate */
    ImgLayer *c1 = img_doc_duplicate(ctx, d, 2, NULL);
    CHECK(c1 && strcmp(c1->name, "b copy") == 0 && d->current == 3);
    ImgLayer *c2 = img_doc_duplicate(ctx, d, 2, NULL);
    CHECK(c2 && strcmp(c2->name, "b copy 2") == 0);
    CHECK(img_doc_duplicate(ctx, d, 2, "c") == NULL);
    CHECK_STR(ctx->err, "a layer named 'c' already exists");
    CHECK_STR(order(d), "background alpha b b copy 2 b copy c");
    /* remove: the layer below becomes current */
    CHECK_INT(img_doc_set_current(ctx, d, 3), RS_OK);
    CHECK_INT(img_doc_remove(ctx, d, 3), RS_OK);
    CHECK_STR(d->layers[d->current]->name, "b");
    CHECK_INT(img_doc_remove(ctx, d, 0), RS_OK);
    CHECK_INT(img_doc_remove(ctx, d, 0), RS_OK);
    CHECK_INT(img_doc_remove(ctx, d, 0), RS_OK);
    CHECK_INT(img_doc_remove(ctx, d, 0), RS_OK);
    CHECK_STR(order(d), "c");
    CHECK_INT(img_doc_remove(ctx, d, 0), RS_ERR);
    CHECK_STR(ctx->err, "remove: 'c' is the only layer");
    img_doc_free(ctx, d);
}

/* Draw with BGI palette colours so that indices are recorded. */
static void pal_rect(ImgDoc *d, ImgLayer *l, int x0, int y0, int x1, int y1, int index)
{
    RsCanvas c;
    rs_canvas_init(&c, l->img, l->index, (size_t)d->w, &d->pal);
    c.work = d->ctx; /* the plane is made on the first palette pixel */
    rs_canvas_lazy_index(&c, &l->index, l->index_fill);
    RsPaint p = rs_paint_index(&d->pal, index, RS_OP_COPY);
    for (int y = y0; y <= y1; y++)
        rs_span(&c, x0, x1, y, &p);
}

static void test_merge_flatten(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 4, 1);
    ImgLayer *bg = d->layers[0];
    pal_rect(d, bg, 0, 0, 3, 0, 1); /* BLUE (0,0,AA) index 1 */
    ImgLayer *up = img_doc_add_layer(ctx, d, "up");
    pal_rect(d, up, 0, 0, 0, 0, 4); /* x 0: RED (AA,0,0) index 4, opaque */
    rect(d, up, 1, 0, 1, 0, WHITE); /* x 1: direct white */
    pal_rect(d, up, 2, 0, 2, 0, 2); /* x 2: GREEN index 2 at 40% via the mask */
    img_layer_add_mask(ctx, d, up, 255);
    memset(rs_px(up->mask, 2, 0), 102, 3);
    RsImage *before = img_doc_composite(ctx, d);
    CHECK_INT(img_doc_merge_down(ctx, d, 0), RS_ERR);
    CHECK_STR(ctx->err, "merge down: 'background' is the bottom layer");
    up->visible = false;
    CHECK_INT(img_doc_merge_down(ctx, d, 1), RS_ERR);
    CHECK_STR(ctx->err, "merge down: 'up' is hidden");
    up->visible = true;
    CHECK_INT(img_doc_merge_down(ctx, d, 1), RS_OK);
    CHECK_INT(d->nlayers, 1);
    CHECK_INT(d->current, 0);
    RsImage *after = img_doc_composite(ctx, d);
    CHECK(rs_image_equal(before, after));
    /* indices: x 0 took the upper index 4, x 1 none (direct colour), x 2 none
     * (blended), x 3 kept 1 */
    CHECK_INT(bg->index[0], 4);
    CHECK_INT(bg->index[1], RS_NOINDEX);
    CHECK_INT(bg->index[2], RS_NOINDEX);
    CHECK_INT(bg->index[3], 1);
    /* so setpalette recolours x 0 and x 3 only */
    const uint8_t yellow[3] = {255, 255, 0};
    img_doc_set_palette_rgb(d, 4, yellow);
    img_doc_set_palette_rgb(d, 1, yellow);
    CHECK_PX(px(bg->img, 0, 0), 255, 255, 0, 255);
    CHECK_PX(px(bg->img, 3, 0), 255, 255, 0, 255);
    CHECK_PX(px(bg->img, 1, 0), 255, 255, 255, 255);
    rs_image_free(ctx, before);
    rs_image_free(ctx, after);
    /* flatten: three layers with modes, one hidden, equals the composite */
    ImgLayer *a = img_doc_add_layer(ctx, d, "a");
    rect(d, a, 0, 0, 1, 0, RED);
    a->blend = IMG_BLEND_SCREEN;
    ImgLayer *b = img_doc_add_layer(ctx, d, "b");
    rect(d, b, 1, 0, 2, 0, GREEN);
    b->opacity = 0.4f;
    ImgLayer *h = img_doc_add_layer(ctx, d, "h");
    rect(d, h, 0, 0, 3, 0, BLUE);
    h->visible = false;
    before = img_doc_composite(ctx, d);
    CHECK_INT(img_doc_flatten(ctx, d), RS_OK);
    CHECK_INT(d->nlayers, 1);
    CHECK_STR(d->layers[0]->name, "background");
    after = img_doc_composite(ctx, d);
    CHECK(rs_image_equal(before, after));
    CHECK_INT(d->layers[0]->index[3], 1); /* untouched pixel keeps its index */
    CHECK_INT(d->layers[0]->index[1], RS_NOINDEX);
    rs_image_free(ctx, before);
    rs_image_free(ctx, after);
    img_doc_free(ctx, d);
}

/* Test adjustment: add a constant to R, G and B (clamped); params = {add}. */
typedef struct AddParams {
    int add;
} AddParams;

static int adj_add(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *params)
{
    (void)ctx;
    (void)sel;
    const AddParams *p = params;
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++)
            for (int k = 0; k < 3; k++) {
                int v = rs_px(img, x, y)[k] + p->add;
                rs_px(img, x, y)[k] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
            }
    return RS_OK;
}

static int adj_fail(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *params)
{
    (void)img;
    (void)sel;
    (void)params;
    return rs_fail(ctx, "levels: white point must be greater than black point");
}

static void test_adjustment(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 4, 1);
    const uint8_t g100[4] = {100, 100, 100, 255};
    rect(d, d->layers[0], 0, 0, 3, 0, g100);
    ImgLayer *top = img_doc_add_layer(ctx, d, "top");
    rect(d, top, 3, 0, 3, 0, BLUE); /* above the adjustment: not adjusted */
    RsImage *plain = img_doc_composite(ctx, d);
    AddParams p = {50};
    CHECK(img_doc_add_adjustment(ctx, d, "lighter", NULL, NULL, 0) == NULL);
    CHECK_STR(ctx->err, "adjustment layer 'lighter': no adjustment given");
    ImgLayer *adj = img_doc_add_adjustment(ctx, d, "lighter", adj_add, &p, sizeof p);
    CHECK(adj && adj->img == NULL && adj->mask != NULL && d->current == 2);
    p.add = -100; /* the layer keeps its own copy */
    CHECK_INT(img_doc_move_below(ctx, d, 2, 1), RS_OK);
    RsImage *out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 0, 0), 150, 150, 150, 255);
    CHECK_PX(px(out, 3, 0), 0, 0, 255, 255);
    rs_image_free(ctx, out);
    /* non-destructive: the background's pixels never changed; hiding it restores */
    CHECK_PX(px(d->layers[0]->img, 0, 0), 100, 100, 100, 255);
    adj->visible = false;
    out = img_doc_composite(ctx, d);
    CHECK(rs_image_equal(out, plain));
    rs_image_free(ctx, out);
    adj->visible = true;
    /* opacity .4 and a mask hiding x 1: x 0 = 100 + .4 * 50 = 120 */
    adj->opacity = 0.4f;
    d->current = 1;
    RsCanvas mc;
    img_doc_canvas(d, &mc); /* an adjustment layer's canvas is its mask */
    CHECK(mc.img == adj->mask && mc.index == NULL);
    RsPaint black = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    rs_plot(&mc, 1, 0, &black);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 0, 0), 120, 120, 120, 255);
    CHECK_PX(px(out, 1, 0), 100, 100, 100, 255);
    rs_image_free(ctx, out);
    /* removing an adjustment layer's mask makes it white */
    img_layer_remove_mask(ctx, adj);
    CHECK(adj->mask && px(adj->mask, 1, 0)[0] == 255);
    /* new parameters; styles and render are refused */
    p.add = 10;
    CHECK_INT(img_layer_set_adjustment(ctx, adj, adj_add, &p, sizeof p), RS_OK);
    CHECK_INT(img_layer_set_adjustment(ctx, top, adj_add, &p, sizeof p), RS_ERR);
    CHECK_STR(ctx->err, "adjustment: 'top' is not an adjustment layer");
    ImgStyle st;
    img_style_defaults(&st, IMG_STYLE_STROKE);
    CHECK_INT(img_layer_set_style(ctx, adj, IMG_STYLE_STROKE, &st), RS_ERR);
    CHECK_STR(ctx->err, "style: 'lighter' is an adjustment layer");
    CHECK(img_doc_render_layer(ctx, d, 1) == NULL);
    CHECK_STR(ctx->err,
              "render layer: 'lighter' is an adjustment layer (it has no pixels of its own)");
    /* a duplicate has its own parameters */
    ImgLayer *dup = img_doc_duplicate(ctx, d, 1, NULL);
    CHECK(dup && dup->adjust_params != adj->adjust_params &&
          ((AddParams *)dup->adjust_params)->add == 10);
    CHECK_INT(img_doc_remove(ctx, d, 2), RS_OK);
    /* merge an adjustment down: applied to that layer's pixels (t = .4: 100 + 4) */
    CHECK_INT(img_doc_merge_down(ctx, d, 1), RS_OK);
    CHECK_PX(px(d->layers[0]->img, 0, 0), 104, 104, 104, 255);
    CHECK_INT(img_doc_merge_down(ctx, d, 1), RS_OK); /* "top" onto background */
    CHECK_PX(px(d->layers[0]->img, 3, 0), 0, 0, 255, 255);
    /* an adjustment that fails makes the composite fail with its message */
    CHECK(img_doc_add_adjustment(ctx, d, "bad", adj_fail, NULL, 0) != NULL);
    CHECK(img_doc_composite(ctx, d) == NULL);
    CHECK_STR(ctx->err, "levels: white point must be greater than black point");
    img_doc_add_layer(ctx, d, "over");
    CHECK_INT(img_doc_merge_down(ctx, d, 2), RS_ERR);
    CHECK_STR(ctx->err, "merge down: cannot merge into adjustment layer 'bad'");
    rs_image_free(ctx, plain);
    img_doc_free(ctx, d);
}

static void test_translate(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 5, 3);
    ImgLayer *l = img_doc_add_layer(ctx, d, "l");
    pal_rect(d, l, 0, 0, 0, 0, 4);
    img_layer_add_mask(ctx, d, l, 0);
    memset(rs_px(l->mask, 0, 0), 255, 3);
    CHECK_INT(img_layer_translate(ctx, d, l, 2, 1), RS_OK);
    CHECK_PX(px(l->img, 2, 1), 0xAA, 0, 0, 255);
    CHECK_PX(px(l->img, 0, 0), 0, 0, 0, 0);
    CHECK_INT(l->index[1 * 5 + 2], 4);
    CHECK_INT(l->index[0], RS_NOINDEX);
    CHECK_INT(px(l->mask, 2, 1)[0], 255); /* linked: the mask moved too */
    CHECK_INT(px(l->mask, 0, 0)[0], 0);   /* uncovered mask area: its fill, 0 */
    /* unlinked: only the pixels move */
    l->mask_linked = false;
    CHECK_INT(img_layer_translate(ctx, d, l, -1, -1), RS_OK);
    CHECK_PX(px(l->img, 1, 0), 0xAA, 0, 0, 255);
    CHECK_INT(px(l->mask, 2, 1)[0], 255);
    RsImage *out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 1, 0), 0, 0, 0, 255); /* now masked out */
    rs_image_free(ctx, out);
    CHECK_INT(img_layer_translate_mask(ctx, d, l, -1, -1), RS_OK);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 1, 0), 0xAA, 0, 0, 255);
    rs_image_free(ctx, out);
    /* moving everything off (even by INT_MIN) clears */
    CHECK_INT(img_layer_translate(ctx, d, l, -2147483647 - 1, 0), RS_OK);
    CHECK_PX(px(l->img, 1, 0), 0, 0, 0, 0);
    ImgLayer *bg = d->layers[0];
    CHECK_INT(img_layer_translate_mask(ctx, d, bg, 1, 1), RS_ERR);
    CHECK_STR(ctx->err, "move mask: 'background' has no mask");
    img_doc_free(ctx, d);
}

/* A 10x10 document: white square x, y 3..6 on a layer above a background of
 * colour bg; one style on the layer. */
static ImgDoc *square_doc(RsCtx *ctx, const uint8_t bg[4], const uint8_t sq[4])
{
    ImgDoc *d = img_doc_new(ctx, 10, 10);
    rect(d, d->layers[0], 0, 0, 9, 9, bg);
    ImgLayer *l = img_doc_add_layer(ctx, d, "sq");
    rect(d, l, 3, 3, 6, 6, sq);
    return d;
}

static bool in_square(int x, int y)
{
    return x >= 3 && x <= 6 && y >= 3 && y <= 6;
}

static void test_styles_exact(RsCtx *ctx)
{
    const uint8_t BLACK[4] = {0, 0, 0, 255};
    /* stroke outside, size 1: the disc of radius 1 is a plus, so the ring is the
     * 4-neighbours of the square: red; its diagonal corners stay black */
    ImgDoc *d = square_doc(ctx, BLACK, WHITE);
    ImgLayer *l = d->layers[1];
    ImgStyle s;
    img_style_defaults(&s, IMG_STYLE_STROKE);
    s.rgb[0] = 255;
    s.size = 1;
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_STROKE, &s), RS_OK);
    RsImage *out = img_doc_composite(ctx, d);
    int bad = 0;
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 10; x++) {
            bool ring = !in_square(x, y) && (in_square(x - 1, y) || in_square(x + 1, y) ||
                                             in_square(x, y - 1) || in_square(x, y + 1));
            const uint8_t *p = px(out, x, y);
            bad += in_square(x, y) ? !is_rgba(p, 255, 255, 255, 255)
                   : ring          ? !is_rgba(p, 255, 0, 0, 255)
                                   : !is_rgba(p, 0, 0, 0, 255);
        }
    CHECK_INT(bad, 0);
    rs_image_free(ctx, out);
    /* inside, size 1: the square's border pixels red, its inner 2x2 white */
    s.pos = IMG_STROKE_INSIDE;
    img_layer_set_style(ctx, l, IMG_STYLE_STROKE, &s);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 3, 3), 255, 0, 0, 255);
    CHECK_PX(px(out, 6, 4), 255, 0, 0, 255);
    CHECK_PX(px(out, 4, 4), 255, 255, 255, 255);
    CHECK_PX(px(out, 5, 5), 255, 255, 255, 255);
    CHECK_PX(px(out, 2, 4), 0, 0, 0, 255);
    rs_image_free(ctx, out);
    /* center, size 2: one pixel out (plus ring) and one in */
    s.pos = IMG_STROKE_CENTER;
    s.size = 2;
    img_layer_set_style(ctx, l, IMG_STYLE_STROKE, &s);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 2, 4), 255, 0, 0, 255);
    CHECK_PX(px(out, 3, 4), 255, 0, 0, 255);
    CHECK_PX(px(out, 4, 4), 255, 255, 255, 255);
    CHECK_PX(px(out, 2, 2), 0, 0, 0, 255);
    rs_image_free(ctx, out);
    img_layer_clear_style(l, IMG_STYLE_COUNT);
    /* outer glow: yellow, spread 1, no blur, screen onto black = yellow on the ring */
    img_style_defaults(&s, IMG_STYLE_OUTER_GLOW);
    s.rgb[2] = 0;
    s.opacity = 1;
    s.spread = 1;
    s.blur = 0;
    img_layer_set_style(ctx, l, IMG_STYLE_OUTER_GLOW, &s);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 2, 4), 255, 255, 0, 255);
    CHECK_PX(px(out, 2, 2), 0, 0, 0, 255);
    CHECK_PX(px(out, 4, 4), 255, 255, 255, 255);
    rs_image_free(ctx, out);
    img_doc_free(ctx, d);
    /* drop shadow on white: black, opacity .6, multiply, offset (2, 2), no blur:
     * where the shadow is not covered, 1 * (1 - .6) = .4 -> 102 */
    d = square_doc(ctx, WHITE, BLUE);
    l = d->layers[1];
    img_style_defaults(&s, IMG_STYLE_DROP_SHADOW);
    s.opacity = 0.6;
    s.dx = s.dy = 2;
    s.blur = 0;
    img_layer_set_style(ctx, l, IMG_STYLE_DROP_SHADOW, &s);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 8, 8), 102, 102, 102, 255);
    CHECK_PX(px(out, 7, 5), 102, 102, 102, 255);
    CHECK_PX(px(out, 6, 6), 0, 0, 255, 255);
    CHECK_PX(px(out, 9, 9), 255, 255, 255, 255);
    CHECK_PX(px(out, 4, 8), 255, 255, 255, 255);
    rs_image_free(ctx, out);
    img_doc_free(ctx, d);
    /* inner shadow: black, opacity 1, multiply, offset (1, 1), no blur: the top row
     * and left column of the square go black, the rest stays white */
    d = square_doc(ctx, BLUE, WHITE);
    l = d->layers[1];
    img_style_defaults(&s, IMG_STYLE_INNER_SHADOW);
    s.opacity = 1;
    s.dx = s.dy = 1;
    s.blur = 0;
    img_layer_set_style(ctx, l, IMG_STYLE_INNER_SHADOW, &s);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 3, 3), 0, 0, 0, 255);
    CHECK_PX(px(out, 6, 3), 0, 0, 0, 255);
    CHECK_PX(px(out, 3, 6), 0, 0, 0, 255);
    CHECK_PX(px(out, 4, 4), 255, 255, 255, 255);
    CHECK_PX(px(out, 6, 6), 255, 255, 255, 255);
    CHECK_PX(px(out, 2, 2), 0, 0, 255, 255); /* clipped to the content */
    rs_image_free(ctx, out);
    /* style checks */
    s.opacity = 2;
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_INNER_SHADOW, &s), RS_ERR);
    CHECK_STR(ctx->err, "inner shadow: opacity must be between 0 and 1, got 2");
    img_style_defaults(&s, IMG_STYLE_STROKE);
    s.size = 0;
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_STROKE, &s), RS_ERR);
    CHECK_STR(ctx->err, "stroke: size must be 1..1000, got 0");
    img_style_defaults(&s, IMG_STYLE_DROP_SHADOW);
    s.blur = NAN;
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_DROP_SHADOW, &s), RS_ERR);
    CHECK_STR(ctx->err, "drop shadow: blur must be 0..1000, got nan");
    s.blur = 1;
    s.dx = 5000;
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_DROP_SHADOW, &s), RS_ERR);
    CHECK_STR(ctx->err, "drop shadow: offset must be within -4096..4096, got (5000, 5)");
    CHECK_INT(img_layer_set_style(ctx, l, IMG_STYLE_COUNT, &s), RS_ERR);
    CHECK_INT(img_style_from_name("Drop Shadow"), IMG_STYLE_DROP_SHADOW);
    CHECK_INT(img_style_from_name("inner_shadow"), IMG_STYLE_INNER_SHADOW);
    CHECK_INT(img_style_from_name("bevel"), -1);
    CHECK_INT(img_stroke_pos_from_name("centre"), IMG_STROKE_CENTER);
    CHECK_INT(img_stroke_pos_from_name("Inside"), IMG_STROKE_INSIDE);
    CHECK_INT(img_stroke_pos_from_name("middle"), -1);
    img_doc_free(ctx, d);
}

/* A scene with every style, blurred, a mask, blend modes and an adjustment
 * layer: looked at as a PNG, then pinned by hash. */
static ImgDoc *styled_scene(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 160, 100);
    const uint8_t sky[4] = {90, 140, 200, 255}, sun[4] = {250, 200, 60, 255};
    rect(d, d->layers[0], 0, 0, 159, 99, sky);
    ImgLayer *a = img_doc_add_layer(ctx, d, "card");
    rect(d, a, 20, 20, 70, 70, WHITE);
    ImgStyle s;
    img_style_defaults(&s, IMG_STYLE_DROP_SHADOW);
    img_layer_set_style(ctx, a, IMG_STYLE_DROP_SHADOW, &s);
    img_style_defaults(&s, IMG_STYLE_INNER_SHADOW);
    img_layer_set_style(ctx, a, IMG_STYLE_INNER_SHADOW, &s);
    ImgLayer *b = img_doc_add_layer(ctx, d, "sun");
    RsImage *disc = img_sel_new(ctx, 160, 100, 0);
    img_sel_ellipse(ctx, disc, 115, 45, 25, 25, IMG_SEL_REPLACE);
    for (int y = 0; y < 100; y++)
        for (int x = 0; x < 160; x++) {
            memcpy(rs_px(b->img, x, y), sun, 3);
            rs_px(b->img, x, y)[3] = rs_px(disc, x, y)[0];
        }
    img_style_defaults(&s, IMG_STYLE_OUTER_GLOW);
    s.blur = 6;
    s.spread = 2;
    img_layer_set_style(ctx, b, IMG_STYLE_OUTER_GLOW, &s);
    img_style_defaults(&s, IMG_STYLE_STROKE);
    s.rgb[0] = 200;
    s.size = 2;
    s.pos = IMG_STROKE_CENTER;
    img_layer_set_style(ctx, b, IMG_STYLE_STROKE, &s);
    ImgLayer *c = img_doc_add_layer(ctx, d, "band");
    rect(d, c, 0, 60, 159, 80, (const uint8_t[]){200, 60, 120, 255});
    c->blend = IMG_BLEND_MULTIPLY;
    img_layer_add_mask(ctx, d, c, 0);
    img_sel_rect(ctx, disc, 10, 0, 140, 100, IMG_SEL_REPLACE);
    img_sel_feather(ctx, disc, 8);
    img_layer_set_mask(ctx, d, c, disc);
    AddParams p = {-40};
    ImgLayer *adj = img_doc_add_adjustment(ctx, d, "darker", adj_add, &p, sizeof p);
    img_sel_ellipse(ctx, disc, 80, 50, 60, 40, IMG_SEL_REPLACE);
    img_sel_invert(disc);
    img_sel_feather(ctx, disc, 6);
    img_layer_set_mask(ctx, d, adj, disc);
    rs_image_free(ctx, disc);
    return d;
}

static void test_styles_golden(RsCtx *ctx)
{
    ImgDoc *d = styled_scene(ctx);
    RsImage *out = img_doc_composite(ctx, d);
    CHECK(out != NULL);
    uint64_t h = test_image_hash(out);
    RsImage *one = img_doc_render_layer(ctx, d, 2); /* the sun alone, glow and stroke */
    uint64_t h1 = test_image_hash(one);
    if (getenv("GFX_WRITE_PNG")) {
        png_save(ctx, "rt_doc_scene.png", out, NULL);
        png_save(ctx, "rt_doc_sun.png", one, NULL);
        printf("scene %016llx sun %016llx\n", (unsigned long long)h, (unsigned long long)h1);
    }
    /* viewed: a white card with a drop shadow down-right and an inner shadow at its
     * top-left; a yellow sun with a red centred stroke and a pale glow; a magenta
     * multiply band fading at both ends; the corners darkened by the adjustment */
    CHECK(h == 0x328ff440325f58a4ULL);
    CHECK(h1 == 0x237d0b82b7bba1d3ULL);
    /* the same scene twice gives the same bytes */
    RsImage *again = img_doc_composite(ctx, d);
    CHECK(rs_image_equal(out, again));
    rs_image_free(ctx, again);
    rs_image_free(ctx, one);
    rs_image_free(ctx, out);
    img_doc_free(ctx, d);
}

static void test_modes(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 8, 2);
    const uint8_t c[4] = {200, 100, 50, 255};
    rect(d, d->layers[0], 0, 0, 7, 1, c);
    pal_rect(d, d->layers[0], 7, 1, 7, 1, 15);
    CsMode m;
    cs_mode_defaults(&m, CS_MODE_GRAY);
    CHECK_INT(img_doc_set_mode(ctx, d, &m), RS_OK);
    CHECK_PX(px(d->layers[0]->img, 0, 0), 124, 124, 124, 255); /* Rec.601 */
    CHECK_INT(d->layers[0]->index[15], 15); /* white stays white: index kept */
    /* drawing red afterwards still comes out gray: .299 * 255 = 76.2 */
    ImgLayer *l = img_doc_add_layer(ctx, d, "red");
    rect(d, l, 0, 0, 0, 0, RED);
    RsImage *out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 0, 0), 76, 76, 76, 255);
    rs_image_free(ctx, out);
    /* back to rgb: the converted layer stays gray, the new red is red */
    cs_mode_defaults(&m, CS_MODE_RGB);
    CHECK_INT(img_doc_set_mode(ctx, d, &m), RS_OK);
    out = img_doc_composite(ctx, d);
    CHECK_PX(px(out, 0, 0), 255, 0, 0, 255);
    CHECK_PX(px(out, 1, 0), 124, 124, 124, 255);
    rs_image_free(ctx, out);
    /* bitmap: only black and white come out */
    cs_mode_defaults(&m, CS_MODE_BITMAP);
    m.bitmap = CS_BITMAP_FLOYD;
    CHECK_INT(img_doc_set_mode(ctx, d, &m), RS_OK);
    out = img_doc_composite(ctx, d);
    int other = 0;
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 8; x++)
            other += px(out, x, y)[0] != 0 && px(out, x, y)[0] != 255;
    CHECK_INT(other, 0);
    rs_image_free(ctx, out);
    m.threshold = -1;
    CHECK_INT(img_doc_set_mode(ctx, d, &m), RS_ERR);
    CHECK_STR(ctx->err, "mode bitmap: threshold must be 0..256, got -1");
    CHECK_INT(d->mode.kind, CS_MODE_BITMAP);
    img_doc_free(ctx, d);
}

/* Every allocation of composite, merge down, flatten and duplicate fails in
 * turn on the styled scene: each fails cleanly with "out of memory" and
 * leaves the document unchanged; with enough memory each succeeds. */
static void test_oom(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ImgDoc *d = styled_scene(&ctx);
    RsImage *want = img_doc_composite(&ctx, d);
    ctx.alloc = failing_alloc;
    int ok[4] = {0, 0, 0, 0};
    for (int budget = 0; budget < 40; budget++) {
        alloc_budget = budget;
        RsImage *out = img_doc_composite(&ctx, d);
        if (out) {
            ok[0]++;
            CHECK(rs_image_equal(out, want));
        } else {
            CHECK_STR(ctx.err, "out of memory");
        }
        rs_image_free(&ctx, out);
        alloc_budget = budget;
        ImgLayer *dup = img_doc_duplicate(&ctx, d, 1, NULL);
        if (dup) {
            ok[1]++;
            img_doc_remove(&ctx, d, 2);
        }
        CHECK_INT(d->nlayers, 5);
        alloc_budget = budget;
        if (img_doc_merge_down(&ctx, d, 2) == RS_OK) {
            ok[2]++;
            img_doc_free(&ctx, d);
            alloc_budget = 1 << 30;
            d = styled_scene(&ctx);
        }
        CHECK_INT(d->nlayers, 5);
    }
    alloc_budget = 1 << 30;
    for (int budget = 0; budget < 40; budget++) {
        alloc_budget = budget;
        if (img_doc_flatten(&ctx, d) == RS_OK) {
            ok[3]++;
            break;
        }
        CHECK_INT(d->nlayers, 5);
    }
    alloc_budget = 1 << 30;
    RsImage *flat = img_doc_composite(&ctx, d);
    CHECK(rs_image_equal(flat, want));
    CHECK(ok[0] > 0 && ok[1] > 0 && ok[2] > 0 && ok[3] > 0);
    rs_image_free(&ctx, flat);
    rs_image_free(&ctx, want);
    img_doc_free(&ctx, d);
    /* the original OOM sweep of document creation */
    for (int n = 0; n < 12; n++) {
        RsCtx c2;
        rs_ctx_init(&c2);
        c2.alloc = failing_alloc;
        alloc_budget = n;
        ImgDoc *e = img_doc_new(&c2, 4, 4);
        if (!e)
            CHECK_STR(c2.err, "out of memory");
        else
            CHECK(img_doc_add_adjustment(&c2, e, "a", adj_add, &(AddParams){1}, sizeof(AddParams)) !=
                      NULL ||
                  strcmp(c2.err, "out of memory") == 0);
        img_doc_free(&c2, e);
    }
}

static int stop_after(void *ud, uint64_t work)
{
    (void)work;
    int *n = ud;
    return --*n <= 0;
}

static void test_stop(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ImgDoc *d = img_doc_new(&ctx, 300, 300);
    img_doc_add_layer(&ctx, d, "a");
    int n = 1;
    ctx.tick = stop_after;
    ctx.tick_ud = &n;
    CHECK(img_doc_composite(&ctx, d) == NULL);
    CHECK_STR(ctx.err, "stopped");
    CHECK_INT(img_doc_flatten(&ctx, d), RS_STOP);
    CHECK_INT(d->nlayers, 2);
    img_doc_free(&ctx, d);
}

/* Index planes are made on demand: a fresh document keeps none (every
 * pixel is entry 0), nor does a new layer (none) or a direct colour on it;
 * the first palette pixel makes one with what every pixel had. A plane
 * that cannot be made stops the context with "out of memory". */
static void test_lazy_index(RsCtx *ctx)
{
    ImgDoc *d = img_doc_new(ctx, 5, 3);
    ImgLayer *bg = d->layers[0];
    CHECK(bg->index == NULL && bg->index_fill == 0);
    RsCanvas c;
    img_doc_canvas(d, &c);
    uint8_t rgba[4], ix;
    CHECK(rs_read(&c, 4, 2, rgba, &ix) && ix == 0);
    const uint8_t green[3] = {0, 255, 0};
    img_doc_set_palette_rgb(d, 0, green); /* recolours the whole untouched layer */
    CHECK_PX(px(bg->img, 4, 2), 0, 255, 0, 255);
    RsPaint black = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    rs_plot(&c, 1, 1, &black); /* the same index as every pixel: still no plane */
    CHECK(bg->index == NULL);
    RsPaint red = rs_paint_index(&d->pal, 4, RS_OP_COPY);
    rs_plot(&c, 2, 1, &red);
    CHECK(bg->index != NULL && c.index == bg->index);
    CHECK_INT(bg->index[1 * 5 + 2], 4);
    CHECK_INT(bg->index[0], 0);

    ImgLayer *top = img_doc_add_layer(ctx, d, "top");
    img_doc_canvas(d, &c);
    const uint8_t blue[4] = {0, 0, 255, 255};
    RsPaint direct = rs_paint_rgba(blue, RS_OP_COPY);
    rs_span(&c, 0, 4, 0, &direct);
    CHECK(top->index == NULL && top->index_fill == RS_NOINDEX);
    RsPaint xor_red = rs_paint_index(&d->pal, 4, RS_OP_XOR); /* on RGB pixels: RGB xor */
    rs_plot(&c, 0, 0, &xor_red);
    CHECK(top->index != NULL);
    CHECK_INT(top->index[0], RS_NOINDEX);
    CHECK_PX(px(top->img, 0, 0), 0xAA, 0, 255, 255);

    /* two canvases on one layer: the plane one makes is the other's too */
    RsCanvas c1, c2;
    img_layer_fill(d, top, &black); /* back to one index everywhere: no plane */
    CHECK(top->index == NULL);
    img_doc_canvas(d, &c1);
    img_doc_canvas(d, &c2);
    rs_plot(&c2, 3, 2, &red);
    CHECK(rs_read(&c1, 3, 2, rgba, &ix) && ix == 4);
    rs_plot(&c1, 3, 2, &black); /* entry 0 is the fill, but the plane exists now */
    CHECK(rs_read(&c2, 3, 2, rgba, &ix) && ix == 0);
    CHECK(c1.index == top->index && c2.index == top->index);

    /* a fill with a palette colour drops the plane again */
    img_layer_fill(d, top, &red);
    CHECK(top->index == NULL && top->index_fill == 4);
    CHECK_INT(img_layer_index(ctx, d, top), RS_OK);
    CHECK(top->index && top->index[14] == 4);
    img_doc_free(ctx, d);

    RsCtx fc;
    rs_ctx_init(&fc);
    d = img_doc_new(&fc, 5, 3);
    fc.alloc = failing_alloc;
    alloc_budget = 0;
    img_doc_canvas(d, &c);
    rs_plot(&c, 2, 1, &red);
    CHECK(fc.stopped && d->layers[0]->index == NULL);
    CHECK_STR(fc.err, "out of memory");
    rs_plot(&c, 3, 1, &red); /* skipped once stopped */
    CHECK_PX(px(d->layers[0]->img, 3, 1), 0, 0, 0, 255);
    alloc_budget = 1 << 30;
    img_doc_free(&fc, d);
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    test_basics(&ctx);
    test_blend_and_mask(&ctx);
    test_ordering(&ctx);
    test_merge_flatten(&ctx);
    test_adjustment(&ctx);
    test_translate(&ctx);
    test_styles_exact(&ctx);
    test_styles_golden(&ctx);
    test_modes(&ctx);
    test_oom();
    test_stop();
    test_lazy_index(&ctx);
    return check_done("rt_doc");
}
