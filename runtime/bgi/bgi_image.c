/* bgi_image: getimage/putimage/imagesize on palette indices and RGBA. */
#include "bgi.h"

#include <string.h>

/* Rectangle corners in order and its size (0 when over the limits). */
static long long rect_size(int *l, int *t, int *r, int *b, long long *w, long long *h)
{
    if (*l > *r) {
        int k = *l;
        *l = *r, *r = k;
    }
    if (*t > *b) {
        int k = *t;
        *t = *b, *b = k;
    }
    *w = (long long)*r - *l + 1;
    *h = (long long)*b - *t + 1;
    if (*w > RS_MAX_SIDE || *h > RS_MAX_SIDE || *w * *h * 4 > (long long)RS_MAX_BYTES)
        return 0;
    return *w * *h;
}

size_t bgi_imagesize(int l, int t, int r, int b)
{
    long long w, h, n = rect_size(&l, &t, &r, &b, &w, &h);
    return n ? (size_t)(4 + 5 * n) : 0;
}

void bgi_image_free(RsCtx *ctx, BgiImage *im)
{
    if (!im)
        return;
    rs_image_free(ctx, im->rgba);
    rs_free(ctx, im->index);
    rs_free(ctx, im);
}

BgiImage *bgi_getimage(RsCtx *ctx, BgiState *st, ImgDoc *d, int l, int t, int r, int b)
{
    long long w, h;
    if (!rect_size(&l, &t, &r, &b, &w, &h)) {
        st->result = BGI_grError;
        rs_fail(ctx, "getimage rectangle %lldx%lld exceeds the image limits", w, h);
        return NULL;
    }
    BgiImage *im = rs_calloc(ctx, 1, sizeof *im);
    if (!im)
        return NULL;
    im->w = (int)w;
    im->h = (int)h;
    im->rgba = rs_image_new(ctx, im->w, im->h, NULL);
    im->index = rs_malloc(ctx, (size_t)(w * h));
    if (!im->rgba || !im->index) {
        bgi_image_free(ctx, im);
        return NULL;
    }
    RsCanvas c;
    img_doc_canvas(d, &c);
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++) {
            long long sx = (long long)l + x + st->vp_left, sy = (long long)t + y + st->vp_top;
            uint8_t *px = rs_px(im->rgba, x, y), *ix = im->index + (size_t)y * im->w + x;
            if (sx < 0 || sy < 0 || sx >= d->w || sy >= d->h ||
                !rs_read(&c, (int)sx, (int)sy, px, ix)) {
                memcpy(px, d->pal.rgb[0], 3);
                px[3] = 255;
                *ix = 0;
            }
        }
    return im;
}

/* Write source pixel (rgba, idx) to canvas pixel (x, y) with op. */
static void put_px(RsCanvas *c, int x, int y, const uint8_t *rgba, uint8_t idx, RsOp op)
{
    if (idx != RS_NOINDEX) {
        RsPaint p = rs_paint_index(c->pal, idx, op);
        rs_plot(c, x, y, &p);
        return;
    }
    if (op == RS_OP_COPY) {
        memcpy(rs_px(c->img, x, y), rgba, 4);
        uint8_t *ix = rs_canvas_index_put(c, RS_NOINDEX);
        if (ix)
            ix[(size_t)y * c->index_stride + x] = RS_NOINDEX;
        return;
    }
    RsPaint p;
    memcpy(p.rgba, rgba, 4);
    p.index = RS_NOINDEX;
    p.op = (uint8_t)op;
    rs_plot(c, x, y, &p);
}

int bgi_putimage(RsCtx *ctx, BgiState *st, ImgDoc *d, int x, int y, const BgiImage *im, int op)
{
    if (op < BGI_COPY_PUT || op > BGI_NOT_PUT) {
        st->result = BGI_grError;
        return rs_fail(ctx, "putimage operation must be 0..4 (COPY_PUT .. NOT_PUT)");
    }
    RsCanvas c;
    bgi_canvas(st, d, &c);
    long long ox = (long long)x + st->vp_left, oy = (long long)y + st->vp_top;
    for (int j = 0; j < im->h; j++) {
        long long dy = oy + j;
        if (dy < c.cy0 || dy > c.cy1)
            continue;
        for (int i = 0; i < im->w; i++) {
            long long dx = ox + i;
            if (dx < c.cx0 || dx > c.cx1)
                continue;
            /* images made from RGBA (load, resize, ...) have no index plane */
            uint8_t idx = im->index ? im->index[(size_t)j * im->w + i] : RS_NOINDEX;
            put_px(&c, (int)dx, (int)dy, rs_px(im->rgba, i, j), idx, (RsOp)op);
        }
    }
    return rs_tick(ctx, (uint64_t)im->w * (uint64_t)im->h);
}
