/* resample: separable resizing with widened kernels on premultiplied alpha;
 * crop, trim, canvas size, fit and draw. */
#include "resample.h"

#include <math.h>
#include <string.h>

/* {====== Names ======} */

static const char *const rs_names[IMG_RS_COUNT] = {"nearest", "bilinear", "bicubic", "lanczos"};

int img_resample_parse(const char *name)
{
    for (int i = 0; i < IMG_RS_COUNT; i++)
        if (strcmp(name, rs_names[i]) == 0)
            return i;
    return strcmp(name, "lanczos3") == 0 ? IMG_RS_LANCZOS3 : -1;
}

const char *img_resample_name(ImgResample f)
{
    return f >= 0 && f < IMG_RS_COUNT ? rs_names[f] : "unknown";
}

int img_fit_parse(const char *name)
{
    static const char *const n[IMG_FIT_COUNT] = {"contain", "cover", "fill"};
    for (int i = 0; i < IMG_FIT_COUNT; i++)
        if (strcmp(name, n[i]) == 0)
            return i;
    return -1;
}

int img_anchor_parse(const char *name)
{
    static const char *const a[IMG_ANCHOR_COUNT] = {"nw", "n", "ne", "w", "center",
                                                    "e",  "sw", "s", "se"};
    static const char *const b[IMG_ANCHOR_COUNT] = {"top-left", "top",  "top-right",
                                                    "left",     "c",    "right",
                                                    "bottom-left", "bottom", "bottom-right"};
    for (int i = 0; i < IMG_ANCHOR_COUNT; i++)
        if (strcmp(name, a[i]) == 0 || strcmp(name, b[i]) == 0)
            return i;
    return -1;
}

/* {====== Kernels ======} */

/* Kernel value at distance x (in kernel units) and its support radius. */
static double kernel(ImgResample f, double x)
{
    x = fabs(x);
    switch (f) {
    case IMG_RS_BILINEAR:
        return x < 1 ? 1 - x : 0;
    case IMG_RS_BICUBIC: /* Keys 1981, a = -0.5 */
        if (x < 1)
            return (1.5 * x - 2.5) * x * x + 1;
        return x < 2 ? ((-0.5 * x + 2.5) * x - 4) * x + 2 : 0;
    case IMG_RS_LANCZOS3:
        if (x < 1e-9)
            return 1;
        if (x >= 3)
            return 0;
        return 3 * sin(M_PI * x) * sin(M_PI * x / 3) / (M_PI * M_PI * x * x);
    default:
        return 0;
    }
}

static double support(ImgResample f)
{
    return f == IMG_RS_BILINEAR ? 1 : f == IMG_RS_BICUBIC ? 2 : 3;
}

/* Taps of one axis for outputs j0..j1-1 of an n -> m resize: output j uses
 * source pixels first[j]..first[j]+count[j]-1 with weights w[j*max ...]. */
typedef struct Taps {
    int *first, *count;
    float *w;
    int max;
} Taps;

static void taps_free(RsCtx *ctx, Taps *t)
{
    rs_free(ctx, t->first);
    rs_free(ctx, t->count);
    rs_free(ctx, t->w);
}

/* Weights of output k (sampling the source at center), normalised over the
 * taps inside the source. */
static void taps_one(Taps *t, int k, int n, double center, double scale, ImgResample f)
{
    double s = support(f) / scale, sum = 0;
    int lo = (int)floor(center - s - 0.5), hi = (int)ceil(center + s - 0.5);
    lo = lo < 0 ? 0 : lo;
    hi = hi > n - 1 ? n - 1 : hi;
    int c = hi - lo + 1 < t->max ? hi - lo + 1 : t->max;
    float *w = t->w + (size_t)k * (size_t)t->max;
    for (int i = 0; i < c; i++)
        sum += kernel(f, (lo + i + 0.5 - center) * scale);
    for (int i = 0; i < c; i++)
        w[i] = (float)(kernel(f, (lo + i + 0.5 - center) * scale) / sum);
    t->first[k] = lo;
    t->count[k] = c;
}

/* Build the taps for outputs j0..j1-1 of an n -> m resize. */
static int taps_build(RsCtx *ctx, Taps *t, int n, long m, long j0, long j1, ImgResample f)
{
    double ratio = (double)n / (double)m, scale = ratio > 1 ? 1 / ratio : 1;
    double s = support(f) / scale;
    double max = ceil(2 * s) + 2;
    t->max = max > n ? n : (int)max;
    size_t k = (size_t)(j1 - j0), nw;
    if (!rs_mul2(k, (size_t)t->max, &nw))
        return rs_fail(ctx, "out of memory");
    t->first = rs_malloc(ctx, k * sizeof(int));
    t->count = rs_malloc(ctx, k * sizeof(int));
    t->w = rs_calloc(ctx, nw, sizeof(float));
    if (!t->first || !t->count || !t->w)
        return RS_ERR;
    for (long j = j0; j < j1; j++)
        taps_one(t, (int)(j - j0), n, ((double)j + 0.5) * ratio, scale, f);
    return RS_OK;
}

/* {====== The two passes ======}
 * Enlarging gathers: a ring of horizontally filtered source rows, each
 * output row summing its taps. Shrinking scatters: each filtered source row
 * is added into the few output rows it contributes to. Both add the same
 * terms in the same order (increasing source row), so they give identical
 * results; the choice only bounds memory to a few rows either way. */

/* Four floats, one pixel's channels, added and scaled lane by lane (the
 * same operations in the same order as four scalar sums, so results do not
 * depend on vectorization). */
typedef float V4 __attribute__((vector_size(16)));

typedef struct Job {
    const RsImage *src;
    RsImage *out;
    Taps h, v;      /* horizontal and vertical taps */
    bool premul;    /* src has alpha < 255: filter premultiplied */
    float *rows;    /* ring of nrows rows of out->w * 4 floats */
    int nrows;
    float *line;    /* one row of out->w * 4 floats */
    V4 *pix;        /* one source row as (premultiplied) float pixels */
} Job;

static float *job_row(const Job *jb, long i)
{
    return jb->rows + (size_t)(i % jb->nrows) * (size_t)jb->out->w * 4;
}

/* Source row y as float pixels, colour premultiplied by alpha/255 when the
 * image has transparency (so transparent pixels add no colour). */
static void load_row(const Job *jb, int y)
{
    const uint8_t *p = rs_px(jb->src, 0, y);
    V4 *d = jb->pix;
    for (int x = 0; x < jb->src->w; x++, p += 4) {
        V4 v = {(float)p[0], (float)p[1], (float)p[2], (float)p[3]};
        if (jb->premul) {
            float k = (float)p[3] * (1.0f / 255);
            V4 m = {k, k, k, 1.0f};
            v *= m;
        }
        d[x] = v;
    }
}

/* Filter source row y horizontally into o (out->w RGBA floats). */
static void hpass(const Job *jb, int y, float *o)
{
    load_row(jb, y);
    for (int j = 0; j < jb->out->w; j++, o += 4) {
        const float *w = jb->h.w + (size_t)j * (size_t)jb->h.max;
        const V4 *p = jb->pix + jb->h.first[j];
        V4 acc = {0, 0, 0, 0};
        for (int i = 0; i < jb->h.count[j]; i++)
            acc += w[i] * p[i];
        memcpy(o, &acc, sizeof acc);
    }
}

/* acc += w * src over a row of n floats (n a multiple of 4). */
static void row_add(float *acc, const float *src, float w, int n)
{
    for (int i = 0; i < n; i += 4) {
        V4 a, s;
        memcpy(&a, acc + i, sizeof a);
        memcpy(&s, src + i, sizeof s);
        a += w * s;
        memcpy(acc + i, &a, sizeof a);
    }
}

static uint8_t clamp8(float v)
{
    return v <= 0 ? 0 : v >= 255 ? 255 : (uint8_t)(v + 0.5f);
}

/* Output row k from its summed row: un-premultiply, round, clamp. */
static void finish_row(const Job *jb, int k, const float *acc)
{
    uint8_t *o = rs_px(jb->out, 0, k);
    for (int j = 0; j < jb->out->w; j++, o += 4, acc += 4) {
        uint8_t a8 = clamp8(acc[3]);
        if (jb->premul && a8 == 0) {
            memset(o, 0, 4);
            continue;
        }
        float un = jb->premul ? 255.0f / (acc[3] > 255 ? 255 : acc[3]) : 1;
        o[0] = clamp8(acc[0] * un), o[1] = clamp8(acc[1] * un), o[2] = clamp8(acc[2] * un);
        o[3] = a8;
    }
}

/* Most output rows that any one source row contributes to (scatter ring). */
static int active_rows(const Taps *v, int oh)
{
    int most = 1, done = 0, start = 0;
    for (int y = v->first[0]; y < v->first[oh - 1] + v->count[oh - 1]; y++) {
        while (start < oh && v->first[start] <= y)
            start++;
        while (done < start && v->first[done] + v->count[done] <= y)
            done++;
        most = start - done > most ? start - done : most;
    }
    return most;
}

/* Gather: ring of the last v.max source rows. */
static int run_gather(RsCtx *ctx, Job *jb)
{
    int w4 = jb->out->w * 4, next = jb->v.first[0];
    for (int k = 0; k < jb->out->h; k++) {
        int f = jb->v.first[k], n = jb->v.count[k];
        next = next < f ? f : next;
        for (; next < f + n; next++)
            hpass(jb, next, job_row(jb, next));
        memset(jb->line, 0, (size_t)w4 * sizeof(float));
        const float *w = jb->v.w + (size_t)k * (size_t)jb->v.max;
        for (int i = 0; i < n; i++)
            row_add(jb->line, job_row(jb, f + i), w[i], w4);
        finish_row(jb, k, jb->line);
        int rc = rs_tick(ctx, (uint64_t)jb->out->w * (uint64_t)(n + 1));
        if (rc != RS_OK)
            return rc;
    }
    return RS_OK;
}

/* Scatter: each source row into the output rows it belongs to. */
static int run_scatter(RsCtx *ctx, Job *jb)
{
    int w4 = jb->out->w * 4, oh = jb->out->h, start = 0, done = 0;
    int end = jb->v.first[oh - 1] + jb->v.count[oh - 1];
    for (int y = jb->v.first[0]; y < end; y++) {
        hpass(jb, y, jb->line);
        for (; start < oh && jb->v.first[start] <= y; start++)
            memset(job_row(jb, start), 0, (size_t)w4 * sizeof(float));
        for (int k = done; k < start; k++) {
            int i = y - jb->v.first[k];
            if (i < jb->v.count[k])
                row_add(job_row(jb, k), jb->line, jb->v.w[(size_t)k * (size_t)jb->v.max + (size_t)i], w4);
        }
        for (; done < start && jb->v.first[done] + jb->v.count[done] <= y + 1; done++)
            finish_row(jb, done, job_row(jb, done));
        int rc = rs_tick(ctx, (uint64_t)jb->out->w * (uint64_t)(start - done + 1));
        if (rc != RS_OK)
            return rc;
    }
    return RS_OK;
}

/* Run both passes with whichever ring is smaller. */
static int job_run(RsCtx *ctx, Job *jb)
{
    int gather = jb->v.max + 1, scatter = active_rows(&jb->v, jb->out->h);
    jb->nrows = gather <= scatter ? gather : scatter;
    size_t n;
    if (!rs_mul3((size_t)jb->nrows + 1, (size_t)jb->out->w, 4 * sizeof(float), &n))
        return rs_fail(ctx, "out of memory");
    jb->rows = rs_malloc(ctx, n);
    if (!jb->rows)
        return RS_ERR;
    jb->line = jb->rows + (size_t)jb->nrows * (size_t)jb->out->w * 4;
    jb->pix = rs_malloc(ctx, (size_t)jb->src->w * sizeof(V4));
    if (!jb->pix)
        return RS_ERR;
    return gather <= scatter ? run_gather(ctx, jb) : run_scatter(ctx, jb);
}

/* Nearest: the source pixel containing each sample point, exactly. */
static int nearest_run(RsCtx *ctx, const RsImage *src, RsImage *out, long dw, long dh,
                       long j0, long k0)
{
    for (int k = 0; k < out->h; k++) {
        long sy = (long)(((2 * (int64_t)(k + k0) + 1) * src->h) / (2 * (int64_t)dh));
        const uint8_t *row = rs_px(src, 0, (int)sy);
        uint8_t *o = rs_px(out, 0, k);
        for (int j = 0; j < out->w; j++) {
            long sx = (long)(((2 * (int64_t)(j + j0) + 1) * src->w) / (2 * (int64_t)dw));
            memcpy(o + 4 * j, row + 4 * sx, 4);
        }
        int rc = rs_tick(ctx, (uint64_t)out->w);
        if (rc != RS_OK)
            return rc;
    }
    return RS_OK;
}

/* Resample src as if to dw x dh, producing only the outputs with column
 * j0.. and row k0.. that fit in out. */
static int resample_into(RsCtx *ctx, const RsImage *src, long dw, long dh, long j0, long k0,
                         RsImage *out, ImgResample f)
{
    if (f == IMG_RS_NEAREST)
        return nearest_run(ctx, src, out, dw, dh, j0, k0);
    Job jb;
    memset(&jb, 0, sizeof jb);
    jb.src = src;
    jb.out = out;
    jb.premul = !rs_image_opaque(src);
    int rc = taps_build(ctx, &jb.h, src->w, dw, j0, j0 + out->w, f);
    if (rc == RS_OK)
        rc = taps_build(ctx, &jb.v, src->h, dh, k0, k0 + out->h, f);
    if (rc == RS_OK)
        rc = job_run(ctx, &jb);
    taps_free(ctx, &jb.h);
    taps_free(ctx, &jb.v);
    rs_free(ctx, jb.rows);
    rs_free(ctx, jb.pix);
    return rc;
}

/* {====== Resizing ======} */

/* Check a requested size; the reason starts with what ("resize to WxH"). */
static int size_check(RsCtx *ctx, const char *what, long w, long h)
{
    if (w < 1 || h < 1)
        return rs_fail(ctx, "%s to %ldx%ld: each side must be at least 1", what, w, h);
    if (w > RS_MAX_SIDE || h > RS_MAX_SIDE)
        return rs_fail(ctx, "%s to %ldx%ld: larger than the limit of %d pixels per side", what,
                       w, h, RS_MAX_SIDE);
    if ((size_t)w * (size_t)h * 4 > RS_MAX_BYTES)
        return rs_fail(ctx, "%s to %ldx%ld: larger than the limit of %zu MiB of pixels", what,
                       w, h, RS_MAX_BYTES >> 20);
    return RS_OK;
}

RsImage *img_resize(RsCtx *ctx, const RsImage *src, int w, int h, ImgResample f)
{
    if (size_check(ctx, "resize", w, h) != RS_OK)
        return NULL;
    if (f < 0 || f >= IMG_RS_COUNT) {
        rs_fail(ctx, "resize: unknown filter %d", (int)f);
        return NULL;
    }
    RsImage *out = rs_image_new(ctx, w, h, NULL);
    if (!out)
        return NULL;
    if (resample_into(ctx, src, w, h, 0, 0, out, f) != RS_OK) {
        rs_image_free(ctx, out);
        return NULL;
    }
    return out;
}

/* {====== Crop, trim, canvas ======} */

/* Intersection of two rectangles (w or h 0 when empty). */
static ImgRect rect_clip(ImgRect a, ImgRect b)
{
    int x0 = a.x > b.x ? a.x : b.x, y0 = a.y > b.y ? a.y : b.y;
    long ax1 = (long)a.x + a.w, bx1 = (long)b.x + b.w, ay1 = (long)a.y + a.h,
         by1 = (long)b.y + b.h;
    long x1 = ax1 < bx1 ? ax1 : bx1, y1 = ay1 < by1 ? ay1 : by1;
    ImgRect r = {x0, y0, x1 > x0 ? (int)(x1 - x0) : 0, y1 > y0 ? (int)(y1 - y0) : 0};
    if (!r.w || !r.h)
        r.w = r.h = 0;
    return r;
}

/* Copy the rectangle r (inside src) to a new image. */
static RsImage *copy_rect(RsCtx *ctx, const RsImage *src, ImgRect r)
{
    RsImage *out = rs_image_new(ctx, r.w, r.h, NULL);
    if (!out)
        return NULL;
    for (int y = 0; y < r.h; y++)
        memcpy(rs_px(out, 0, y), rs_px(src, r.x, r.y + y), (size_t)r.w * 4);
    return out;
}

RsImage *img_crop(RsCtx *ctx, const RsImage *src, int x, int y, int w, int h)
{
    if (w < 1 || h < 1) {
        rs_fail(ctx, "crop %dx%d: each side must be at least 1", w, h);
        return NULL;
    }
    ImgRect r = rect_clip((ImgRect){x, y, w, h}, (ImgRect){0, 0, src->w, src->h});
    if (!r.w) {
        rs_fail(ctx, "crop %dx%d at %d,%d lies outside the %dx%d image", w, h, x, y, src->w,
                src->h);
        return NULL;
    }
    return copy_rect(ctx, src, r);
}

/* Pixel p differs from the reference by more than tol in some channel. */
static bool differs(const uint8_t *p, const uint8_t *ref, int tol)
{
    for (int c = 0; c < 4; c++) {
        int d = p[c] - ref[c];
        if (d > tol || -d > tol)
            return true;
    }
    return false;
}

ImgRect img_trim_rect(const RsImage *src, int tolerance)
{
    uint8_t ref[4];
    memcpy(ref, rs_px(src, 0, 0), 4);
    int x0 = src->w, y0 = src->h, x1 = -1, y1 = -1;
    for (int y = 0; y < src->h; y++) {
        const uint8_t *p = rs_px(src, 0, y);
        for (int x = 0; x < src->w; x++, p += 4)
            if (differs(p, ref, tolerance)) {
                x0 = x < x0 ? x : x0;
                x1 = x > x1 ? x : x1;
                y0 = y < y0 ? y : y0;
                y1 = y;
            }
    }
    if (x1 < 0)
        return (ImgRect){0, 0, src->w, src->h};
    return (ImgRect){x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

RsImage *img_trim(RsCtx *ctx, const RsImage *src, int tolerance)
{
    return copy_rect(ctx, src, img_trim_rect(src, tolerance));
}

/* Offset of an inner length in an outer one for anchor column/row 0, 1, 2
 * (floor division so negative slack centres consistently). */
static long anchor_off(long outer, long inner, int pos)
{
    long slack = outer - inner;
    if (pos == 0)
        return 0;
    if (pos == 2)
        return slack;
    return slack >= 0 ? slack / 2 : -((-slack + 1) / 2);
}

RsImage *img_canvas_size(RsCtx *ctx, const RsImage *src, int w, int h, ImgAnchor a,
                         const uint8_t *fill)
{
    if (size_check(ctx, "canvas size", w, h) != RS_OK)
        return NULL;
    if (a < 0 || a >= IMG_ANCHOR_COUNT)
        a = IMG_ANCHOR_CENTER;
    RsImage *out = rs_image_new(ctx, w, h, fill);
    if (!out)
        return NULL;
    int ox = (int)anchor_off(w, src->w, a % 3), oy = (int)anchor_off(h, src->h, a / 3);
    ImgRect r = rect_clip((ImgRect){ox, oy, src->w, src->h}, (ImgRect){0, 0, w, h});
    for (int y = 0; y < r.h; y++)
        memcpy(rs_px(out, r.x, r.y + y), rs_px(src, r.x - ox, r.y - oy + y), (size_t)r.w * 4);
    return out;
}

/* {====== Fit and draw ======} */

int img_fit_rect(RsCtx *ctx, int sw, int sh, int bw, int bh, ImgFit fit, ImgAnchor a,
                 ImgRect *out)
{
    if (sw < 1 || sh < 1 || bw < 1 || bh < 1)
        return rs_fail(ctx, "fit %dx%d into %dx%d: each side must be at least 1", sw, sh, bw,
                       bh);
    if (a < 0 || a >= IMG_ANCHOR_COUNT)
        a = IMG_ANCHOR_CENTER;
    long w = bw, h = bh;
    if (fit != IMG_FIT_FILL) {
        /* compare bw/sw with bh/sh exactly in integers */
        bool width_limits = (int64_t)bw * sh <= (int64_t)bh * sw;
        if (width_limits == (fit == IMG_FIT_CONTAIN)) {
            w = bw;
            h = (long)(((int64_t)sh * bw * 2 + sw) / ((int64_t)sw * 2));
        } else {
            h = bh;
            w = (long)(((int64_t)sw * bh * 2 + sh) / ((int64_t)sh * 2));
        }
        w = w < 1 ? 1 : w;
        h = h < 1 ? 1 : h;
    }
    if (w > 1L << 28 || h > 1L << 28)
        return rs_fail(ctx, "fit %dx%d into %dx%d: the result is too large", sw, sh, bw, bh);
    out->w = (int)w;
    out->h = (int)h;
    out->x = (int)anchor_off(bw, w, a % 3);
    out->y = (int)anchor_off(bh, h, a / 3);
    return RS_OK;
}

/* Source-over the w x h pixels of part at (sx, sy) onto the canvas at (x0,
 * y0), which the caller has clipped: runs of opaque pixels are copied whole
 * (their palette index becomes none), the others are blended one by one. */
static void draw_part(RsCanvas *dst, const RsImage *part, int sx, int sy, int w, int h, int x0,
                      int y0)
{
    for (int y = 0; y < h; y++) {
        const uint8_t *p = rs_px(part, sx, sy + y);
        uint8_t *d = rs_px(dst->img, x0, y0 + y);
        uint8_t *ix = rs_canvas_index_put(dst, RS_NOINDEX);
        uint8_t *di = ix ? ix + (size_t)(y0 + y) * dst->index_stride + x0 : NULL;
        for (int x = 0; x < w;) {
            int run = x;
            while (run < w && p[4 * run + 3] == 255)
                run++;
            if (run > x) {
                memcpy(d + 4 * x, p + 4 * x, (size_t)(run - x) * 4);
                if (di)
                    memset(di + x, RS_NOINDEX, (size_t)(run - x));
                x = run;
                continue;
            }
            if (p[4 * x + 3] != 0) {
                RsPaint paint = rs_paint_rgba(p + 4 * x, RS_OP_COPY);
                rs_plot(dst, x0 + x, y0 + y, &paint);
            }
            x++;
        }
    }
}

int img_draw(RsCtx *ctx, RsCanvas *dst, const RsImage *src, ImgRect place, ImgResample f)
{
    if (place.w < 1 || place.h < 1)
        return rs_fail(ctx, "draw image at %dx%d: each side must be at least 1", place.w,
                       place.h);
    if (place.w > 1 << 28 || place.h > 1 << 28)
        return rs_fail(ctx, "draw image at %dx%d: too large", place.w, place.h);
    if (f < 0 || f >= IMG_RS_COUNT)
        f = IMG_RS_BILINEAR;
    ImgRect clip = {dst->cx0, dst->cy0, dst->cx1 - dst->cx0 + 1, dst->cy1 - dst->cy0 + 1};
    ImgRect vis = rect_clip(place, clip);
    if (!vis.w)
        return RS_OK;
    if (place.w == src->w && place.h == src->h) { /* natural size: no resampling */
        draw_part(dst, src, vis.x - place.x, vis.y - place.y, vis.w, vis.h, vis.x, vis.y);
        return RS_OK;
    }
    RsImage *part = rs_image_new(ctx, vis.w, vis.h, NULL);
    if (!part)
        return RS_ERR;
    int rc = resample_into(ctx, src, place.w, place.h, vis.x - place.x, vis.y - place.y, part, f);
    if (rc == RS_OK)
        draw_part(dst, part, 0, 0, vis.w, vis.h, vis.x, vis.y);
    rs_image_free(ctx, part);
    return rc;
}
