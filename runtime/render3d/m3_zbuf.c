/* m3_zbuf: the depth-buffer (z-buffer) method, an image-space method: every
 * polygon is scan converted in submission order and each pixel is written
 * only where the polygon's depth there is nearer than the depth already
 * stored for that pixel (Catmull 1974). Depth is the window depth, which is
 * an affine function of screen x and y over a planar polygon, so linear
 * interpolation in screen space is exact (m3_depth_at). Ties keep the
 * earlier polygon (strict <). Its pixel writer is m3_span (m3_raster.c),
 * with the test. */
#include "m3_int.h"

int m3_zbuffer(M3R *r)
{
    /* the fills happened as the polygons were projected (M3_ZTEST), into a
     * buffer cleared to +inf; what is left in the list has edges, drawn
     * last against the finished depth buffer */
    for (int i = 0; i < r->np; i++)
        m3_draw_edges(r, &r->polys[i], true);
    return RS_OK;
}
