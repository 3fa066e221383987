/* select: selection masks (rectangle, ellipse, polygon, magic wand), their
 * combination, feathering, growing, applying a filter inside a selection, and
 * gray-plane blur / dilation / erosion. */
#include "select.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SUB = 16 }; /* sub-scanlines per pixel row for ellipses and polygons */

RsImage *img_sel_new(RsCtx *ctx, int w, int h, uint8_t value)
{
    const uint8_t px[4] = {value, value, value, 255};
    return rs_image_new(ctx, w, h, px);
}

void img_sel_fill(RsImage *sel, uint8_t value)
{
    const uint8_t px[4] = {value, value, value, 255};
    rs_image_fill(sel, px);
}

/* {====== Combining ======} */

static uint8_t combine(uint8_t m, uint8_t s, ImgSelOp op)
{
    switch (op) {
    case IMG_SEL_ADD: return m > s ? m : s;
    case IMG_SEL_SUBTRACT: return m < 255 - s ? m : (uint8_t)(255 - s);
    case IMG_SEL_INTERSECT: return m < s ? m : s;
    default: return s;
    }
}

/* Combine coverage bytes cov[x * step] into row y of sel. */
static void put_row(RsImage *sel, int y, const uint8_t *cov, int step, ImgSelOp op)
{
    uint8_t *p = rs_px(sel, 0, y);
    for (int x = 0; x < sel->w; x++, p += 4) {
        uint8_t v = combine(p[0], cov[(size_t)x * (size_t)step], op);
        p[0] = p[1] = p[2] = v;
        p[3] = 255;
    }
}

static int check_op(RsCtx *ctx, const char *what, ImgSelOp op)
{
    if ((unsigned)op > IMG_SEL_INTERSECT)
        return rs_fail(ctx, "%s: unknown selection operation %d", what, (int)op);
    return RS_OK;
}

int img_sel_combine(RsCtx *ctx, RsImage *sel, const RsImage *shape, ImgSelOp op)
{
    if (check_op(ctx, "select", op) != RS_OK)
        return RS_ERR;
    if (shape->w != sel->w || shape->h != sel->h)
        return rs_fail(ctx, "select: mask is %dx%d, selection is %dx%d", shape->w, shape->h,
                       sel->w, sel->h);
    for (int y = 0; y < sel->h; y++) {
        put_row(sel, y, rs_px(shape, 0, y), 4, op);
        if (rs_tick(ctx, (uint64_t)sel->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

void img_sel_invert(RsImage *sel)
{
    for (int y = 0; y < sel->h; y++) {
        uint8_t *p = rs_px(sel, 0, y);
        for (int x = 0; x < sel->w; x++, p += 4) {
            p[0] = p[1] = p[2] = (uint8_t)(255 - p[0]);
            p[3] = 255;
        }
    }
}

/* {====== Shapes: coverage row by row ======} */

/* Fills acc[0..w-1] (zeroed by the caller) with the coverage of row y. */
typedef void (*RowFn)(void *ud, int y, double *acc, int w);

/* Add weight * (overlap of [xa, xb) with each pixel [i, i+1)) to acc. */
static void add_span(double *acc, int w, double xa, double xb, double weight)
{
    xa = xa < 0.0 ? 0.0 : xa;
    xb = xb > (double)w ? (double)w : xb;
    if (!(xb > xa))
        return;
    int ia = (int)floor(xa), ib = (int)ceil(xb) - 1;
    for (int i = ia; i <= ib && i < w; i++) {
        double lo = xa > i ? xa : i, hi = xb < i + 1 ? xb : i + 1;
        acc[i] += (hi - lo) * weight;
    }
}

/* Rasterize a shape whose rows lie in [ymin, ymax) into sel with op. */
static int fill_shape(RsCtx *ctx, RsImage *sel, ImgSelOp op, double ymin, double ymax,
                      RowFn fn, void *ud)
{
    int w = sel->w;
    double *acc = rs_malloc(ctx, sizeof *acc * (size_t)w);
    uint8_t *cov = rs_malloc(ctx, (size_t)w);
    if (!acc || !cov) {
        rs_free(ctx, acc);
        rs_free(ctx, cov);
        return RS_ERR;
    }
    int y0 = ymin > 0.0 ? (int)fmin(floor(ymin), (double)sel->h) : 0;
    int y1 = ymax < (double)sel->h ? (int)fmax(ceil(ymax), 0.0) : sel->h;
    int rc = RS_OK;
    for (int y = 0; y < sel->h && rc == RS_OK; y++) {
        bool inside = y >= y0 && y < y1;
        if (!inside && (op == IMG_SEL_ADD || op == IMG_SEL_SUBTRACT))
            continue; /* zero coverage changes nothing */
        memset(acc, 0, sizeof *acc * (size_t)w);
        if (inside)
            fn(ud, y, acc, w);
        for (int x = 0; x < w; x++) {
            double v = acc[x] * 255.0 + 0.5;
            cov[x] = (uint8_t)(v < 0.0 ? 0.0 : v > 255.0 ? 255.0 : v);
        }
        put_row(sel, y, cov, 1, op);
        if (rs_tick(ctx, (uint64_t)w) != RS_OK)
            rc = RS_STOP;
    }
    rs_free(ctx, acc);
    rs_free(ctx, cov);
    return rc;
}

typedef struct RectShape {
    double x0, y0, x1, y1;
} RectShape;

static void rect_row(void *ud, int y, double *acc, int w)
{
    const RectShape *r = ud;
    double lo = r->y0 > y ? r->y0 : y, hi = r->y1 < y + 1 ? r->y1 : y + 1;
    if (hi > lo)
        add_span(acc, w, r->x0, r->x1, hi - lo);
}

int img_sel_rect(RsCtx *ctx, RsImage *sel, double x, double y, double w, double h,
                 ImgSelOp op)
{
    if (check_op(ctx, "select rect", op) != RS_OK)
        return RS_ERR;
    if (!isfinite(x) || !isfinite(y) || !isfinite(w) || !isfinite(h))
        return rs_fail(ctx, "select rect: coordinates must be finite numbers");
    if (w < 0.0 || h < 0.0)
        return rs_fail(ctx, "select rect: size must not be negative, got %gx%g", w, h);
    RectShape r = {x, y, x + w, y + h};
    return fill_shape(ctx, sel, op, r.y0, r.y1, rect_row, &r);
}

typedef struct EllipseShape {
    double cx, cy, rx, ry;
} EllipseShape;

static void ellipse_row(void *ud, int y, double *acc, int w)
{
    const EllipseShape *e = ud;
    for (int j = 0; j < SUB; j++) {
        double dy = (y + (j + 0.5) / SUB - e->cy) / e->ry;
        if (dy * dy >= 1.0)
            continue;
        double half = e->rx * sqrt(1.0 - dy * dy);
        add_span(acc, w, e->cx - half, e->cx + half, 1.0 / SUB);
    }
}

int img_sel_ellipse(RsCtx *ctx, RsImage *sel, double cx, double cy, double rx, double ry,
                    ImgSelOp op)
{
    if (check_op(ctx, "select ellipse", op) != RS_OK)
        return RS_ERR;
    if (!isfinite(cx) || !isfinite(cy) || !isfinite(rx) || !isfinite(ry))
        return rs_fail(ctx, "select ellipse: coordinates must be finite numbers");
    if (rx < 0.0 || ry < 0.0)
        return rs_fail(ctx, "select ellipse: radii must not be negative, got %g, %g", rx, ry);
    EllipseShape e = {cx, cy, rx, ry};
    if (rx == 0.0 || ry == 0.0) /* empty: only clears for replace / intersect */
        return fill_shape(ctx, sel, op, 0.0, 0.0, ellipse_row, &e);
    return fill_shape(ctx, sel, op, cy - ry, cy + ry, ellipse_row, &e);
}

typedef struct Crossing {
    double x;
    int dir; /* +1 edge going down, -1 up */
} Crossing;

typedef struct PolyShape {
    const double *xy;
    int n;
    Crossing *cr; /* n slots */
} PolyShape;

/* Crossings of sub-scanline ys with the polygon's edges, sorted by x. */
static int poly_crossings(const PolyShape *p, double ys)
{
    int nc = 0;
    for (int i = 0; i < p->n; i++) {
        int k = (i + 1) % p->n;
        double x0 = p->xy[2 * i], y0 = p->xy[2 * i + 1];
        double x1 = p->xy[2 * k], y1 = p->xy[2 * k + 1];
        if (!((y0 <= ys && ys < y1) || (y1 <= ys && ys < y0)))
            continue; /* half-open in y: a vertex is counted once */
        Crossing c = {x0 + (ys - y0) * (x1 - x0) / (y1 - y0), y1 > y0 ? 1 : -1};
        int j = nc++;
        for (; j > 0 && p->cr[j - 1].x > c.x; j--)
            p->cr[j] = p->cr[j - 1];
        p->cr[j] = c;
    }
    return nc;
}

static void poly_row(void *ud, int y, double *acc, int w)
{
    const PolyShape *p = ud;
    for (int j = 0; j < SUB; j++) {
        int nc = poly_crossings(p, y + (j + 0.5) / SUB), wind = 0;
        double start = 0.0;
        for (int i = 0; i < nc; i++) {
            int before = wind;
            wind += p->cr[i].dir;
            if (before == 0 && wind != 0)
                start = p->cr[i].x;
            else if (before != 0 && wind == 0)
                add_span(acc, w, start, p->cr[i].x, 1.0 / SUB);
        }
    }
}

int img_sel_polygon(RsCtx *ctx, RsImage *sel, const double *xy, int n, ImgSelOp op)
{
    if (check_op(ctx, "select polygon", op) != RS_OK)
        return RS_ERR;
    if (n < 3)
        return rs_fail(ctx, "select polygon: needs at least 3 points, got %d", n);
    double ymin = HUGE_VAL, ymax = -HUGE_VAL;
    for (int i = 0; i < 2 * n; i++) {
        if (!isfinite(xy[i]))
            return rs_fail(ctx, "select polygon: coordinates must be finite numbers");
        if (i & 1) {
            ymin = fmin(ymin, xy[i]);
            ymax = fmax(ymax, xy[i]);
        }
    }
    PolyShape p = {xy, n, rs_malloc(ctx, sizeof(Crossing) * (size_t)n)};
    if (!p.cr)
        return RS_ERR;
    int rc = fill_shape(ctx, sel, op, ymin, ymax, poly_row, &p);
    rs_free(ctx, p.cr);
    return rc;
}

/* {====== Magic wand ======} */

typedef struct Wand {
    const RsImage *img;
    uint8_t seed[4];
    int tol;
    uint8_t *shape; /* w*h bytes, 255 = selected */
} Wand;

static bool wand_match(const Wand *wd, int x, int y)
{
    const uint8_t *p = rs_px(wd->img, x, y);
    for (int k = 0; k < 4; k++)
        if (abs(p[k] - wd->seed[k]) > wd->tol)
            return false;
    return true;
}

/* A pixel the fill may still take: matching and not taken yet. */
static bool wand_open(const Wand *wd, int x, int y)
{
    return !wd->shape[(size_t)y * (size_t)wd->img->w + (size_t)x] && wand_match(wd, x, y);
}

typedef struct SeedStack {
    int *xy; /* pairs */
    size_t n, cap;
} SeedStack;

static int push_seed(RsCtx *ctx, SeedStack *s, int x, int y)
{
    if (s->n == s->cap) {
        size_t ncap = s->cap ? s->cap * 2 : 256;
        int *nxy = rs_realloc(ctx, s->xy, sizeof *nxy * 2 * ncap);
        if (!nxy)
            return RS_ERR;
        s->xy = nxy;
        s->cap = ncap;
    }
    s->xy[2 * s->n] = x;
    s->xy[2 * s->n + 1] = y;
    s->n++;
    return RS_OK;
}

/* Push the start of every open run of row ny within [xl, xr]. */
static int push_runs(RsCtx *ctx, const Wand *wd, SeedStack *s, int xl, int xr, int ny)
{
    if (ny < 0 || ny >= wd->img->h)
        return RS_OK;
    for (int x = xl; x <= xr; x++) {
        if (!wand_open(wd, x, ny))
            continue;
        if (push_seed(ctx, s, x, ny) != RS_OK)
            return RS_ERR;
        while (x < xr && wand_open(wd, x + 1, ny))
            x++;
    }
    return RS_OK;
}

/* Scanline flood fill from (x, y), 4-connected. */
static int wand_flood(RsCtx *ctx, Wand *wd, int x, int y)
{
    SeedStack s = {NULL, 0, 0};
    int rc = push_seed(ctx, &s, x, y), w = wd->img->w;
    while (rc == RS_OK && s.n > 0) {
        s.n--;
        int sx = s.xy[2 * s.n], sy = s.xy[2 * s.n + 1];
        if (!wand_open(wd, sx, sy))
            continue;
        int xl = sx, xr = sx;
        while (xl > 0 && wand_open(wd, xl - 1, sy))
            xl--;
        while (xr < w - 1 && wand_open(wd, xr + 1, sy))
            xr++;
        memset(wd->shape + (size_t)sy * (size_t)w + (size_t)xl, 255, (size_t)(xr - xl + 1));
        rc = push_runs(ctx, wd, &s, xl, xr, sy - 1);
        if (rc == RS_OK)
            rc = push_runs(ctx, wd, &s, xl, xr, sy + 1);
        if (rc == RS_OK && rs_tick(ctx, (uint64_t)(xr - xl + 1)) != RS_OK)
            rc = RS_STOP;
    }
    rs_free(ctx, s.xy);
    return rc;
}

int img_sel_color(RsCtx *ctx, RsImage *sel, const RsImage *img, int x, int y, int tolerance,
                  bool contiguous, ImgSelOp op)
{
    if (check_op(ctx, "magic wand", op) != RS_OK)
        return RS_ERR;
    if (img->w != sel->w || img->h != sel->h)
        return rs_fail(ctx, "magic wand: image is %dx%d, selection is %dx%d", img->w, img->h,
                       sel->w, sel->h);
    if (x < 0 || y < 0 || x >= img->w || y >= img->h)
        return rs_fail(ctx, "magic wand: point (%d, %d) is outside the %dx%d image", x, y,
                       img->w, img->h);
    if (tolerance < 0 || tolerance > 255)
        return rs_fail(ctx, "magic wand: tolerance must be 0..255, got %d", tolerance);
    Wand wd = {img, {0}, tolerance, rs_calloc(ctx, (size_t)img->w, (size_t)img->h)};
    if (!wd.shape)
        return RS_ERR;
    memcpy(wd.seed, rs_px(img, x, y), 4);
    int rc = RS_OK;
    if (contiguous)
        rc = wand_flood(ctx, &wd, x, y);
    else
        for (int j = 0; j < img->h && rc == RS_OK; j++) {
            for (int i = 0; i < img->w; i++)
                wd.shape[(size_t)j * (size_t)img->w + (size_t)i] = wand_match(&wd, i, j) ? 255 : 0;
            if (rs_tick(ctx, (uint64_t)img->w) != RS_OK)
                rc = RS_STOP;
        }
    for (int j = 0; rc == RS_OK && j < sel->h; j++)
        put_row(sel, j, wd.shape + (size_t)j * (size_t)img->w, 1, op);
    rs_free(ctx, wd.shape);
    return rc;
}

/* {====== Feather, grow, bounds, apply ======} */

/* G = B = R, A = 255 after an operation on the R plane. */
static void sync_gray(RsImage *sel)
{
    for (int y = 0; y < sel->h; y++) {
        uint8_t *p = rs_px(sel, 0, y);
        for (int x = 0; x < sel->w; x++, p += 4) {
            p[1] = p[2] = p[0];
            p[3] = 255;
        }
    }
}

int img_sel_feather(RsCtx *ctx, RsImage *sel, double radius)
{
    if (!(radius >= 0.0 && radius <= 1000.0))
        return rs_fail(ctx, "feather: radius must be 0..1000, got %g", radius);
    ImgPlane p = img_plane_of(sel, 0);
    int rc = img_plane_blur(ctx, &p, radius, true);
    if (rc == RS_OK)
        sync_gray(sel);
    return rc;
}

int img_sel_grow(RsCtx *ctx, RsImage *sel, int r)
{
    if (r < -1000 || r > 1000)
        return rs_fail(ctx, "grow: radius must be -1000..1000, got %d", r);
    ImgPlane p = img_plane_of(sel, 0);
    int rc = r >= 0 ? img_plane_dilate(ctx, &p, r, 0) : img_plane_erode(ctx, &p, -r, 255);
    if (rc == RS_OK)
        sync_gray(sel);
    return rc;
}

bool img_sel_bounds(const RsImage *sel, int *x0, int *y0, int *x1, int *y1)
{
    int bx0 = sel->w, by0 = sel->h, bx1 = -1, by1 = -1;
    for (int y = 0; y < sel->h; y++)
        for (int x = 0; x < sel->w; x++)
            if (rs_px(sel, x, y)[0]) {
                bx0 = x < bx0 ? x : bx0;
                bx1 = x > bx1 ? x : bx1;
                by0 = y < by0 ? y : by0;
                by1 = y;
            }
    if (bx1 < 0)
        return false;
    *x0 = bx0;
    *y0 = by0;
    *x1 = bx1;
    *y1 = by1;
    return true;
}

int img_apply_masked(RsImage *dst, const RsImage *before, const RsImage *sel)
{
    if (before->w != dst->w || before->h != dst->h)
        return RS_ERR;
    if (!sel)
        return RS_OK;
    if (sel->w != dst->w || sel->h != dst->h)
        return RS_ERR;
    for (int y = 0; y < dst->h; y++) {
        uint8_t *d = rs_px(dst, 0, y);
        const uint8_t *b = rs_px(before, 0, y), *s = rs_px(sel, 0, y);
        for (int x = 0; x < dst->w; x++, d += 4, b += 4, s += 4) {
            int t = s[0];
            for (int k = 0; k < 4; k++)
                d[k] = (uint8_t)((b[k] * (255 - t) + d[k] * t + 127) / 255);
        }
    }
    return RS_OK;
}

/* {====== Gray planes ======} */

ImgPlane img_plane_of(RsImage *im, int c)
{
    ImgPlane p = {im->px + (c & 3), im->w, im->h, 4, im->stride};
    return p;
}

static uint8_t *plane_at(const ImgPlane *p, int x, int y)
{
    return p->px + (size_t)y * p->stride + (size_t)x * (size_t)p->step;
}

/* Box widths for three passes approximating a Gaussian of sigma (Kovesi,
 * "Fast almost-Gaussian filtering", 2010): odd widths wl and wl + 2, m of
 * them wl, so that the summed variance is closest to sigma^2. */
static void box_sizes(double sigma, int sizes[3])
{
    double wi = sqrt(12.0 * sigma * sigma / 3.0 + 1.0);
    int wl = (int)floor(wi);
    if (wl % 2 == 0)
        wl--;
    double mi = (12.0 * sigma * sigma - 3.0 * wl * wl - 12.0 * wl - 9.0) / (-4.0 * wl - 4.0);
    int m = (int)floor(mi + 0.5);
    for (int i = 0; i < 3; i++)
        sizes[i] = i < m ? wl : wl + 2;
}

/* Sample i of a line of n values (copied in tmp) with the edge rule. */
static int32_t line_get(const int32_t *tmp, int n, int i, bool extend)
{
    if (i < 0)
        return extend ? tmp[0] : 0;
    if (i >= n)
        return extend ? tmp[n - 1] : 0;
    return tmp[i];
}

/* Box blur of radius r along a line of n samples line[i * step], with
 * rounding to nearest; tmp holds n values. */
static void box_line(int32_t *line, size_t step, int n, int r, bool extend, int32_t *tmp)
{
    for (int i = 0; i < n; i++)
        tmp[i] = line[(size_t)i * step];
    int64_t sum = 0, width = 2 * r + 1;
    for (int k = -r; k <= r; k++)
        sum += line_get(tmp, n, k, extend);
    for (int i = 0; i < n; i++) {
        line[(size_t)i * step] = (int32_t)((sum + r) / width);
        sum += line_get(tmp, n, i + r + 1, extend) - line_get(tmp, n, i - r, extend);
    }
}

/* The three box passes along rows then along columns of buf (w x h). */
static int box_passes(RsCtx *ctx, int32_t *buf, int w, int h, const int sizes[3], bool extend,
                      int32_t *tmp)
{
    for (int pass = 0; pass < 3; pass++) {
        int r = (sizes[pass] - 1) / 2;
        if (r <= 0)
            continue;
        for (int y = 0; y < h; y++) {
            box_line(buf + (size_t)y * (size_t)w, 1, w, r, extend, tmp);
            if (rs_tick(ctx, (uint64_t)w) != RS_OK)
                return RS_STOP;
        }
        for (int x = 0; x < w; x++) {
            box_line(buf + x, (size_t)w, h, r, extend, tmp);
            if (rs_tick(ctx, (uint64_t)h) != RS_OK)
                return RS_STOP;
        }
    }
    return RS_OK;
}

int img_plane_blur(RsCtx *ctx, const ImgPlane *p, double sigma, bool extend)
{
    if (!(sigma >= 0.0 && sigma <= 1000.0))
        return rs_fail(ctx, "blur: sigma must be 0..1000, got %g", sigma);
    int sizes[3];
    box_sizes(sigma, sizes);
    if (sizes[0] <= 1 && sizes[1] <= 1 && sizes[2] <= 1)
        return RS_OK;
    size_t n;
    if (!rs_mul3((size_t)p->w, (size_t)p->h, sizeof(int32_t), &n))
        return rs_fail(ctx, "out of memory");
    int32_t *buf = rs_malloc(ctx, n);
    int32_t *tmp = rs_malloc(ctx, sizeof *tmp * (size_t)(p->w > p->h ? p->w : p->h));
    int rc = buf && tmp ? RS_OK : RS_ERR;
    for (int y = 0; rc == RS_OK && y < p->h; y++)
        for (int x = 0; x < p->w; x++)
            buf[(size_t)y * (size_t)p->w + (size_t)x] = (int32_t)*plane_at(p, x, y) << 8;
    if (rc == RS_OK)
        rc = box_passes(ctx, buf, p->w, p->h, sizes, extend, tmp);
    for (int y = 0; rc == RS_OK && y < p->h; y++)
        for (int x = 0; x < p->w; x++) {
            int32_t v = (buf[(size_t)y * (size_t)p->w + (size_t)x] + 128) >> 8;
            *plane_at(p, x, y) = (uint8_t)(v > 255 ? 255 : v);
        }
    rs_free(ctx, buf);
    rs_free(ctx, tmp);
    return rc;
}

/* Running max of windows [x - hw, x + hw] of a row (van Herk / Gil-Werman:
 * block prefix and suffix maxima, O(1) per sample). pad, g, s hold
 * w + 2 hw bytes; samples outside the row are `outside`. */
static void window_max(const uint8_t *row, int w, int hw, uint8_t outside, uint8_t *pad,
                       uint8_t *g, uint8_t *s, uint8_t *out)
{
    int n = w + 2 * hw, k = 2 * hw + 1;
    for (int i = 0; i < n; i++)
        pad[i] = (i >= hw && i < hw + w) ? row[i - hw] : outside;
    for (int i = 0; i < n; i++)
        g[i] = (i % k == 0 || pad[i] > g[i - 1]) ? pad[i] : g[i - 1];
    for (int i = n - 1; i >= 0; i--)
        s[i] = (i % k == k - 1 || i == n - 1 || pad[i] > s[i + 1]) ? pad[i] : s[i + 1];
    for (int x = 0; x < w; x++) {
        uint8_t a = s[x], b = g[x + k - 1];
        uint8_t m = a > b ? a : b;
        if (m > out[x])
            out[x] = m;
    }
}

/* Work space of a dilation: a packed copy of the plane and row buffers. */
typedef struct Morph {
    uint8_t *src, *pad, *g, *s, *out;
    int *hw; /* half-width of the disc's row at |dy| = 0..r */
} Morph;

static void morph_free(RsCtx *ctx, Morph *m)
{
    rs_free(ctx, m->src);
    rs_free(ctx, m->pad);
    rs_free(ctx, m->hw);
}

static int morph_alloc(RsCtx *ctx, Morph *m, const ImgPlane *p, int r, bool invert)
{
    size_t n = (size_t)p->w + 2 * (size_t)r;
    m->src = rs_malloc(ctx, (size_t)p->w * (size_t)p->h);
    m->pad = rs_malloc(ctx, 3 * n + (size_t)p->w);
    m->hw = rs_malloc(ctx, sizeof *m->hw * ((size_t)r + 1));
    if (!m->src || !m->pad || !m->hw) {
        morph_free(ctx, m);
        return RS_ERR;
    }
    m->g = m->pad + n;
    m->s = m->g + n;
    m->out = m->s + n;
    for (int y = 0; y < p->h; y++)
        for (int x = 0; x < p->w; x++) {
            uint8_t v = *plane_at(p, x, y);
            m->src[(size_t)y * (size_t)p->w + (size_t)x] = invert ? (uint8_t)(255 - v) : v;
        }
    for (int dy = 0, dx = r; dy <= r; dy++) { /* largest dx with dx^2 + dy^2 <= r^2 */
        while (dx > 0 && dx * dx + dy * dy > r * r)
            dx--;
        m->hw[dy] = dx;
    }
    return RS_OK;
}

/* Dilation by the disc of radius r; erosion is the dilation of 255 - v. */
static int morph(RsCtx *ctx, const ImgPlane *p, int r, uint8_t outside, bool invert)
{
    if (r < 0 || r > 1000)
        return rs_fail(ctx, "%s: radius must be 0..1000, got %d", invert ? "erode" : "dilate",
                       r);
    if (r == 0)
        return RS_OK;
    Morph m;
    if (morph_alloc(ctx, &m, p, r, invert) != RS_OK)
        return RS_ERR;
    uint8_t e = invert ? (uint8_t)(255 - outside) : outside;
    int rc = RS_OK;
    for (int y = 0; y < p->h && rc == RS_OK; y++) {
        memset(m.out, 0, (size_t)p->w);
        for (int dy = -r; dy <= r; dy++) {
            int sy = y + dy;
            if (sy < 0 || sy >= p->h) {
                for (int x = 0; x < p->w; x++)
                    m.out[x] = m.out[x] > e ? m.out[x] : e;
                continue;
            }
            window_max(m.src + (size_t)sy * (size_t)p->w, p->w, m.hw[abs(dy)], e, m.pad, m.g,
                       m.s, m.out);
        }
        for (int x = 0; x < p->w; x++)
            *plane_at(p, x, y) = invert ? (uint8_t)(255 - m.out[x]) : m.out[x];
        if (rs_tick(ctx, (uint64_t)p->w * (uint64_t)(2 * r + 1)) != RS_OK)
            rc = RS_STOP;
    }
    morph_free(ctx, &m);
    return rc;
}

int img_plane_dilate(RsCtx *ctx, const ImgPlane *p, int r, uint8_t outside)
{
    return morph(ctx, p, r, outside, false);
}

int img_plane_erode(RsCtx *ctx, const ImgPlane *p, int r, uint8_t outside)
{
    return morph(ctx, p, r, outside, true);
}
