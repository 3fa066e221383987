#ifndef GFX_FLT_PRIV_H
#define GFX_FLT_PRIV_H
/*
 * flt_priv: helpers shared by the adjust*.c, filter*.c, effects.c and
 * distort.c files (prefix fltp_). INTERNAL: not part of the public API; only
 * those files include it. Owned by the filters module (adjust.h, filter.h).
 */
#include "filter.h"
#include "core/image.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stdint.h>

/* Check img and sel for operation `op`: img non-NULL; sel NULL or the same
 * size. RS_OK or RS_ERR ("op: selection is 10x10 but the image is 8x8"). */
int fltp_check(RsCtx *ctx, const char *op, const RsImage *img, const RsImage *sel);

/* RS_OK if lo <= v <= hi (NaN fails), else RS_ERR with
 * "op: what must be between lo and hi, got v". */
int fltp_range(RsCtx *ctx, const char *op, const char *what, double v, double lo, double hi);
int fltp_irange(RsCtx *ctx, const char *op, const char *what, long v, long lo, long hi);
/* RS_ERR with "op: edge mode N is not one of clamp, wrap, mirror" if bad. */
int fltp_edge_ok(RsCtx *ctx, const char *op, FltEdge e);

/* A row operation: transform n RGBA pixels of row y in place. */
typedef void (*FltpRowFn)(const void *p, uint8_t *row, int n, int y);

/* Run fn over every row of img (rs_tick once per row). With sel, each row is
 * saved first and the result is mixed back by the selection amounts. */
int fltp_rows(RsCtx *ctx, RsImage *img, const RsImage *sel, FltpRowFn fn, const void *p);

/* dst = mix(orig, dst, a) per channel with a = the R of each sel pixel:
 * (orig*(255-a) + dst*a + 127)/255. n pixels. */
void fltp_mix_row(uint8_t *dst, const uint8_t *orig, const uint8_t *selrow, int n);

/* Neighbourhood filters with a selection: fltp_sel_save clones img into
 * *orig when sel is given (else *orig = NULL); fltp_sel_apply then mixes
 * img with *orig by sel when rc is RS_OK, frees orig and returns rc. */
int fltp_sel_save(RsCtx *ctx, const RsImage *img, const RsImage *sel, RsImage **orig);
int fltp_sel_apply(RsCtx *ctx, RsImage *img, RsImage *orig, const RsImage *sel, int rc);

/* {====== Row cache ======}
 * Padded copies of the ORIGINAL rows of an image that is being overwritten
 * in place, one output row at a time from the top: output row y may read
 * rows y-R..y+R (any index; mapped through the edge mode) and is written
 * after they were fetched. Rows near the top and bottom (those that edge
 * reflections or wraps read again later) are copied at init; the others are
 * copied into a ring of 2R+1 slots when first asked for. A padded row holds
 * pixels -px..w-1+px, `elem` bytes each, made by `fill` (default: RGBA8). */
typedef struct FltpRows FltpRows;
typedef void (*FltpFillFn)(const FltpRows *rc, const uint8_t *src, void *dst);
struct FltpRows {
    const RsImage *img; /* the image being read */
    FltEdge edge;       /* how rows and columns outside are read */
    int R, px;          /* vertical radius, horizontal padding in pixels */
    size_t elem;        /* bytes per padded pixel */
    size_t rowbytes;    /* bytes per padded row: (w + 2px)*elem */
    FltpFillFn fill;    /* converts a source row into a padded row */
    const void *job;    /* for fill */
    int lo, hi;         /* rows [0, lo) and [hi, h) are cached at init */
    uint8_t *cache;     /* those rows */
    uint8_t *ring;      /* 2R+1 slots for the others */
    int *tag;           /* source row held by each slot, -1 = none */
};
/* Set up rc (fill NULL = padded RGBA8 copies, elem 4). RS_OK or RS_ERR. */
int fltp_rows_init(RsCtx *ctx, FltpRows *rc, const RsImage *img, int R, int px, FltEdge edge,
                   size_t elem, FltpFillFn fill, const void *job);
/* Padded row of source row j (any index); pixel x is at byte (x + px)*elem. */
const void *fltp_rows_get(FltpRows *rc, int j);
void fltp_rows_free(RsCtx *ctx, FltpRows *rc);
/* The default fill: RGBA8 pixels -px..w-1+px through the edge mode. */
void fltp_fill_rgba(const FltpRows *rc, const uint8_t *src, void *dst);

/* Bilinear sample of img at the continuous point (sx, sy) (pixel centres at
 * x + 0.5), premultiplied: out = (R*A, G*A, B*A, A)/255 in 0..255 units. */
void fltp_sample(const RsImage *img, double sx, double sy, FltEdge edge, double out[4]);
/* Store a premultiplied sample (0..255 units) as a straight RGBA8 pixel. */
void fltp_store_premul(const double v[4], uint8_t *px);

/* Canny edges of img in place (filter_rank.c; flt_edges checks arguments). */
int fltp_canny(RsCtx *ctx, RsImage *img, FltEdge edge);

/* True if every alpha byte is 255. */
bool fltp_opaque(const RsImage *img);

/* An allocation of count*size bytes (overflow-checked; ctx->err on failure). */
void *fltp_alloc(RsCtx *ctx, size_t count, size_t size);

/* Round v to the nearest integer and clamp it to 0..255. */
static inline uint8_t fltp_u8(double v)
{
    if (!(v > 0.0))
        return 0;
    if (v >= 255.0)
        return 255;
    return (uint8_t)(int)(v + 0.5);
}

/* Clamp an int to 0..255. */
static inline uint8_t fltp_clampi(int v)
{
    return (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
}

/* Clamp a double to 0..1 (NaN gives 0). */
static inline double fltp_clamp01(double v)
{
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

/* sRGB decode/encode of one value in 0..1 (IEC 61966-2-1). */
double fltp_srgb_to_linear(double c);
double fltp_linear_to_srgb(double l);

/* HSL <-> RGB, all components in 0..1, hue in 0..1 (a whole turn). */
void fltp_rgb_to_hsl(double r, double g, double b, double *h, double *s, double *l);
void fltp_hsl_to_rgb(double h, double s, double l, double *r, double *g, double *b);

#endif
