/* runtime/d2: seed fills of the largest canvas the limits allow
 * (8192 x 8192 = 256 MiB of RGBA) without recursion, with rs_tick. */
#include "check.h"
#include "raster2d/d2.h"
#include "image/doc.h"

static int ticks(void *ud, uint64_t work)
{
    *(uint64_t *)ud += work;
    return 0;
}

int main(void)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    uint64_t work = 0;
    ctx.tick = ticks;
    ctx.tick_ud = &work;
    ImgDoc *d = img_doc_new(&ctx, 8192, 8192);
    CHECK(d != NULL);
    if (!d)
        return check_done("rt_d2_flood");
    RsCanvas c;
    img_doc_canvas(d, &c);
    RsPaint white = rs_paint_index(&d->pal, 15, RS_OP_COPY), red = rs_paint_index(&d->pal, 4,
                                                                                  RS_OP_COPY);
    /* a comb of walls open at alternate ends: one long snake-shaped region */
    for (int x = 64; x < 8192; x += 64)
        d2_line_bresenham(&c, x, (x / 64) % 2 ? 0 : 100, x, (x / 64) % 2 ? 8091 : 8191, &white);
    D2Fill f = d2_fill_solid(&red);
    CHECK_INT(d2_boundary_fill(&ctx, &c, 10, 10, &white, &f, 4), RS_OK);
    const ImgLayer *l = d->layers[0];
    size_t reds = 0, whites = 0;
    for (size_t i = 0; i < (size_t)8192 * 8192; i++) {
        reds += l->index[i] == 4;
        whites += l->index[i] == 15;
    }
    CHECK_INT(reds + whites, (size_t)8192 * 8192);
    CHECK(work >= (size_t)8192 * 8192);
    /* flood fill the red region back to black: 4-connected, same size */
    RsPaint black = rs_paint_index(&d->pal, 0, RS_OP_COPY);
    D2Fill fb = d2_fill_solid(&black);
    CHECK_INT(d2_flood_fill(&ctx, &c, 8001, 8000, &fb, 4), RS_OK);
    CHECK_INT(l->index[(size_t)8191 * 8192 + 8191], 0);
    CHECK_INT(l->index[5], 0);
    img_doc_free(&ctx, d);
    return check_done("rt_d2_flood");
}
