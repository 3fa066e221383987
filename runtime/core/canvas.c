/* canvas: pixel writes with BGI palette indices, write ops and clipping. */
#include "canvas.h"

#include <string.h>

static const uint8_t default_ega[16] = {0, 1, 2, 3, 4, 5, 20, 7, 56, 57, 58, 59, 60, 61, 62, 63};

void rs_ega_rgb(int ega, uint8_t rgb[3])
{
    /* EGA rgbRGB: bits 2,1,0 = R,G,B at 2/3; bits 5,4,3 = R,G,B at 1/3 */
    int r = ((ega >> 2) & 1) * 0xAA + ((ega >> 5) & 1) * 0x55;
    int g = ((ega >> 1) & 1) * 0xAA + ((ega >> 4) & 1) * 0x55;
    int b = (ega & 1) * 0xAA + ((ega >> 3) & 1) * 0x55;
    rgb[0] = (uint8_t)r;
    rgb[1] = (uint8_t)g;
    rgb[2] = (uint8_t)b;
}

void rs_default_rgb(int index, uint8_t rgb[3])
{
    rs_ega_rgb(default_ega[index & 15], rgb);
}

void rs_palette_default(RsPalette *pal)
{
    for (int i = 0; i < 16; i++) {
        pal->ega[i] = (int8_t)default_ega[i];
        rs_default_rgb(i, pal->rgb[i]);
    }
}

void rs_canvas_init(RsCanvas *c, RsImage *img, uint8_t *index, size_t index_stride,
                    const RsPalette *pal)
{
    c->img = img;
    c->index = index;
    c->index_stride = index_stride;
    c->pal = pal;
    c->cx0 = 0;
    c->cy0 = 0;
    c->cx1 = img->w - 1;
    c->cy1 = img->h - 1;
    c->work = NULL;
    c->index_home = NULL;
    c->index_fill = RS_NOINDEX;
}

void rs_canvas_lazy_index(RsCanvas *c, uint8_t **home, uint8_t fill)
{
    c->index = *home;
    c->index_stride = (size_t)c->img->w;
    c->index_home = home;
    c->index_fill = fill;
}

uint8_t *rs_canvas_index_make(RsCanvas *c)
{
    size_t n = (size_t)c->img->w * (size_t)c->img->h;
    uint8_t *p = c->work ? rs_malloc(c->work, n) : NULL;
    if (!p) {
        if (c->work)
            rs_stop(c->work, RS_LIMIT_NONE, "out of memory");
        c->index_home = NULL; /* drop indices rather than try again per pixel */
        return NULL;
    }
    memset(p, c->index_fill, n);
    *c->index_home = p;
    c->index = p;
    c->index_stride = (size_t)c->img->w;
    return p;
}

/* c->index, or the plane another canvas on the same home has made since c
 * was set up. */
static uint8_t *current_index(RsCanvas *c)
{
    if (!c->index && c->index_home && *c->index_home)
        c->index = *c->index_home;
    return c->index;
}

uint8_t *rs_canvas_index_for(RsCanvas *c, const RsPaint *p)
{
    if (current_index(c) || !c->index_home)
        return c->index;
    if (p->op == RS_OP_COPY || p->op == RS_OP_OVER)
        return rs_canvas_index_put(c, p->op == RS_OP_COPY ? p->index : RS_NOINDEX);
    /* NOT and the bit ops of a direct colour on pixels without an index
     * leave none; any other combination may leave one */
    if (p->index == RS_NOINDEX && c->index_fill == RS_NOINDEX)
        return NULL;
    return rs_canvas_index_make(c);
}

/* Count n pixels about to be written; false when the run has stopped. */
static inline int counted(RsCanvas *c, uint64_t n)
{
    return !c->work || rs_tick(c->work, n) == RS_OK;
}

void rs_canvas_clip(RsCanvas *c, int x0, int y0, int x1, int y1)
{
    if (x0 > c->cx0)
        c->cx0 = x0;
    if (y0 > c->cy0)
        c->cy0 = y0;
    if (x1 < c->cx1)
        c->cx1 = x1;
    if (y1 < c->cy1)
        c->cy1 = y1;
}

/* Source-over of colour s (alpha sa 0..255) onto pixel d, straight alpha. */
static void blend_over(uint8_t *d, const uint8_t *s, int sa)
{
    if (sa >= 255) {
        memcpy(d, s, 3);
        d[3] = 255;
        return;
    }
    int da = d[3];
    /* out_a = sa + da*(1-sa); out_c = (s*sa + d*da*(1-sa)) / out_a, in 0..255 fixed point */
    int oa255 = sa * 255 + da * (255 - sa); /* out_a scaled by 255 */
    if (oa255 == 0) {
        memset(d, 0, 4);
        return;
    }
    for (int k = 0; k < 3; k++) {
        int num = s[k] * sa * 255 + d[k] * da * (255 - sa);
        d[k] = (uint8_t)((num + oa255 / 2) / oa255);
    }
    d[3] = (uint8_t)((oa255 + 127) / 255);
}

/* Combine a palette index or RGB channels with a bit op. */
static int bitop(int op, int d, int s)
{
    switch (op) {
    case RS_OP_XOR: return d ^ s;
    case RS_OP_OR: return d | s;
    case RS_OP_AND: return d & s;
    default: return s;
    }
}

static void write_px(RsCanvas *c, uint8_t *d, uint8_t *di, const RsPaint *p)
{
    switch (p->op) {
    case RS_OP_COPY:
        memcpy(d, p->rgba, 4);
        if (di)
            *di = p->index;
        return;
    case RS_OP_OVER:
        blend_over(d, p->rgba, p->rgba[3]);
        if (di)
            *di = RS_NOINDEX;
        return;
    case RS_OP_NOT:
        if (p->index != RS_NOINDEX && di) {
            int ni = (~p->index) & 15;
            memcpy(d, c->pal->rgb[ni], 3);
            d[3] = 255;
            *di = (uint8_t)ni;
        } else {
            for (int k = 0; k < 3; k++)
                d[k] = (uint8_t)(255 - p->rgba[k]);
            d[3] = 255;
            if (di)
                *di = RS_NOINDEX;
        }
        return;
    default:
        break;
    }
    /* XOR / OR / AND: on indices when both sides are palette pixels */
    if (di && p->index != RS_NOINDEX && *di != RS_NOINDEX) {
        int ni = bitop(p->op, *di, p->index) & 15;
        memcpy(d, c->pal->rgb[ni], 3);
        d[3] = 255;
        *di = (uint8_t)ni;
        return;
    }
    for (int k = 0; k < 3; k++)
        d[k] = (uint8_t)bitop(p->op, d[k], p->rgba[k]);
    d[3] = 255;
    if (di)
        *di = RS_NOINDEX;
}

void rs_plot(RsCanvas *c, int x, int y, const RsPaint *p)
{
    if (x < c->cx0 || x > c->cx1 || y < c->cy0 || y > c->cy1 || !counted(c, 1))
        return;
    uint8_t *ix = rs_canvas_index_for(c, p);
    uint8_t *di = ix ? ix + (size_t)y * c->index_stride + x : NULL;
    write_px(c, rs_px(c->img, x, y), di, p);
}

void rs_span(RsCanvas *c, int x0, int x1, int y, const RsPaint *p)
{
    if (x0 > x1) {
        int t = x0;
        x0 = x1;
        x1 = t;
    }
    if (y < c->cy0 || y > c->cy1 || x1 < c->cx0 || x0 > c->cx1)
        return;
    if (x0 < c->cx0)
        x0 = c->cx0;
    if (x1 > c->cx1)
        x1 = c->cx1;
    if (!counted(c, (uint64_t)(x1 - x0 + 1)))
        return;
    uint8_t *d = rs_px(c->img, x0, y);
    uint8_t *ix = rs_canvas_index_for(c, p);
    uint8_t *di = ix ? ix + (size_t)y * c->index_stride + x0 : NULL;
    if (p->op == RS_OP_COPY) {
        /* the common case: a plain fill of the run */
        uint32_t v;
        memcpy(&v, p->rgba, 4);
        for (int x = x0; x <= x1; x++, d += 4)
            memcpy(d, &v, 4);
        if (di)
            memset(di, p->index, (size_t)(x1 - x0 + 1));
        return;
    }
    for (int x = x0; x <= x1; x++, d += 4)
        write_px(c, d, di ? di++ : NULL, p);
}

void rs_plot_cov(RsCanvas *c, int x, int y, const RsPaint *p, int coverage)
{
    if (coverage <= 0 || x < c->cx0 || x > c->cx1 || y < c->cy0 || y > c->cy1)
        return;
    if (coverage >= 255 && p->op == RS_OP_COPY) {
        rs_plot(c, x, y, p);
        return;
    }
    if (!counted(c, 1))
        return;
    uint8_t *d = rs_px(c->img, x, y);
    int a = p->rgba[3] * (coverage > 255 ? 255 : coverage);
    blend_over(d, p->rgba, (a + 127) / 255);
    uint8_t *ix = rs_canvas_index_put(c, RS_NOINDEX);
    if (ix)
        ix[(size_t)y * c->index_stride + x] = RS_NOINDEX;
}

int rs_read(const RsCanvas *c, int x, int y, uint8_t rgba[4], uint8_t *index)
{
    if (x < 0 || y < 0 || x >= c->img->w || y >= c->img->h)
        return 0;
    memcpy(rgba, rs_px(c->img, x, y), 4);
    const uint8_t *ix = rs_canvas_plane(c);
    *index = ix ? ix[(size_t)y * c->index_stride + x] : c->index_fill;
    return 1;
}

void rs_recolor_index(RsImage *img, const uint8_t *index, size_t index_stride, uint8_t fill,
                      const RsPalette *pal, int i)
{
    if (!index && fill != i)
        return;
    for (int y = 0; y < img->h; y++) {
        const uint8_t *ir = index ? index + (size_t)y * index_stride : NULL;
        uint8_t *d = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++)
            if (!ir || ir[x] == i)
                memcpy(d + 4 * x, pal->rgb[i], 3);
    }
}
