/* m3_zbuf: the depth-buffer (z-buffer) method, an image-space method: every
 * polygon is scan converted in submission order and each pixel is written
 * only where the polygon's depth there is nearer than the depth already
 * stored for that pixel (Catmull 1974). Depth is the window depth, which is
 * an affine function of screen x and y over a planar polygon, so linear
 * interpolation in screen space is exact (m3_depth_at). Ties keep the
 * earlier polygon (strict <). m3_span is also the pixel writer of the other
 * methods, which call it without the test. */
#include "m3_int.h"

#include <string.h>

/* Depth-tested span: count every compare, write the nearer pixels. The
 * depth is m3_depth_at's expression, with x + 0.5 stepped exactly. */
static void span_ztest(M3R *r, const M3Poly *p, int y, int x0, int x1, uint8_t *px,
                       uint8_t *ix, float *zb)
{
    const double zrow = m3_zrow(p, y), za = p->za;
    const uint8_t index = p->paint.index;
    uint32_t c;
    memcpy(&c, p->paint.rgba, 4);
    long long written = 0;
    double xc = (double)x0 + 0.5;
    for (int x = x0; x < x1; x++, xc += 1.0) {
        float z = (float)(zrow + za * xc);
        if (z < zb[x]) {
            zb[x] = z;
            memcpy(px + 4 * (size_t)x, &c, 4);
            if (ix)
                ix[x] = index;
            written++;
        }
    }
    r->st->depth_tests += x1 - x0;
    r->st->pixels_written += written;
}

/* Plain span: paint every pixel and record its depth in the depth image. */
static void span_paint(M3R *r, const M3Poly *p, int y, int x0, int x1, uint8_t *px,
                       uint8_t *ix, float *zb)
{
    const double zrow = m3_zrow(p, y), za = p->za;
    uint32_t c;
    memcpy(&c, p->paint.rgba, 4);
    double xc = (double)x0 + 0.5;
    for (int x = x0; x < x1; x++, xc += 1.0) {
        zb[x] = (float)(zrow + za * xc);
        memcpy(px + 4 * (size_t)x, &c, 4);
    }
    if (ix)
        memset(ix + x0, p->paint.index, (size_t)(x1 - x0));
    r->st->pixels_written += x1 - x0;
}

void m3_span(M3R *r, const M3Poly *p, int y, int x0, int x1, bool ztest)
{
    if (y < r->ry0 || y > r->ry1)
        return;
    if (x0 < r->rx0)
        x0 = r->rx0;
    if (x1 > r->rx1 + 1)
        x1 = r->rx1 + 1;
    if (x0 >= x1)
        return;
    uint8_t *px = rs_px(r->cv->img, 0, y);
    uint8_t *ix = r->cv->index ? r->cv->index + (size_t)y * r->cv->index_stride : NULL;
    float *zb = r->depth + (size_t)y * r->dstride;
    r->st->spans++;
    if (ztest)
        span_ztest(r, p, y, x0, x1, px, ix, zb);
    else
        span_paint(r, p, y, x0, x1, px, ix, zb);
}

int m3_zbuffer(M3R *r)
{
    /* the fills happened as the polygons were projected (M3_ZTEST), into a
     * buffer cleared to +inf; what is left in the list has edges, drawn
     * last against the finished depth buffer */
    for (int i = 0; i < r->np; i++)
        m3_draw_edges(r, &r->polys[i], true);
    return RS_OK;
}
