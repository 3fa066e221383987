#ifndef GFX_COMPARE_H
#define GFX_COMPARE_H
/*
 * compare: how alike two images (or two animations) are, for tests and
 * graders. Nothing here knows why the images are compared.
 *
 * One call computes every figure over the compared pixels:
 *   - changed: pixels whose RGBA differs at all;
 *   - differing: pixels that differ by more than the colour threshold
 *     (pixelmatch's YIQ distance, Kotsarenko and Ramos 2010: a pixel pair
 *     differs when delta > 35215 * threshold^2; threshold 0..1, default 0.1;
 *     pixels with alpha are first composited over white), that no pixel
 *     within `shift` of it in the other image matches (tested both ways: a
 *     pixel of A needs a match in B's window and the pixel of B at the same
 *     place one in A's window), and that are not anti-aliasing;
 *   - antialiased: differing pixels excused as anti-aliased edges (the
 *     detector of Vysniauskas 2009, as pixelmatch uses it: a pixel with at
 *     most two equal neighbours among its eight, both darker and brighter
 *     neighbours, and whose darkest or brightest neighbour has three or more
 *     equal neighbours in both images); counted apart, never as differing
 *     unless include_aa asks to;
 *   - shifted: pixels beyond the threshold at their own place that the
 *     shift tolerance excused;
 *   - mae: mean absolute error per channel R, G, B, A (0..255), and mae_rgb
 *     their mean over R, G, B; max_delta: the largest channel difference;
 *   - psnr: 10 log10(255^2 / MSE) in dB, MSE over R, G, B (and A when either
 *     image has transparency); infinite when the pixels are identical;
 *   - ssim: the mean structural similarity of Wang, Bovik, Sheikh and
 *     Simoncelli (2004) over 11x11 gaussian windows (sigma 1.5, K1 0.01, K2
 *     0.03, L 255) on luma (0.299 R + 0.587 G + 0.114 B) of windows lying
 *     wholly inside the compared rectangle, and ssim_min the smallest window
 *     value (images smaller than 11 pixels get the largest window that fits);
 *   - bbox: the bounding box of the differing pixels.
 *
 * Confining the comparison: a region (only pixels inside it are compared),
 * a mask image (only pixels where the mask is neither transparent nor black)
 * or one colour (the shapes drawn in that colour are compared as shapes: a
 * pixel counts when either image has the colour there, within the
 * threshold, and differs when one image has it and the other has not, at
 * the place or within `shift`). The three combine.
 *
 * The difference image (optional) is the size of A: differing pixels red,
 * anti-aliased ones yellow, every other pixel a faded gray copy of A. It is
 * made only when some pixel changed (identical images have none).
 *
 * Speed: pixels equal in both images are settled by one word compare; the
 * colour maths, the shift search, the anti-aliasing test and SSIM run only
 * near pixels that changed (a window over equal pixels scores exactly 1),
 * so comparing a nearly right picture costs about a memcmp.
 *
 * Ownership: the caller owns both images, the mask and CmpResult.diff (an
 * image made here when opts->want_diff; free it with rs_image_free).
 */
#include "core/image.h"

#include <stdbool.h>
#include <stdint.h>

typedef struct CmpOpts {
    double threshold;      /* YIQ colour distance 0..1 (default 0.1; 0 = exact colours) */
    int shift;             /* pixels of shift forgiven, 0..CMP_MAX_SHIFT */
    bool include_aa;       /* count anti-aliased pixels as differing */
    bool has_region;       /* compare only inside the region */
    int rx, ry, rw, rh;    /* the region (clipped to the image) */
    const RsImage *mask;   /* NULL, or an image of A's size: compare where not black/transparent */
    bool has_color;        /* compare only the shapes of this colour */
    uint8_t color[4];      /* RGBA */
    bool want_ssim;        /* compute ssim and ssim_min (else they are left at 1) */
    bool want_diff;        /* make the difference image (when something changed) */
} CmpOpts;

#define CMP_MAX_SHIFT 16

typedef struct CmpResult {
    bool same_size;        /* false: nothing else was computed */
    bool exact;            /* every compared pixel is identical */
    int64_t pixels;        /* compared pixels */
    int64_t changed;       /* compared pixels whose RGBA differs at all */
    int64_t differing;     /* differing under threshold, shift and AA (see above) */
    int64_t antialiased;   /* beyond the threshold but excused as anti-aliasing */
    int64_t shifted;       /* beyond the threshold but matched within the shift */
    double mae[4];         /* mean absolute error of R, G, B, A (0..255) */
    double mae_rgb;        /* mean of mae[0..2] */
    int max_delta;         /* largest channel difference, 0..255 */
    double mse;            /* mean squared error behind psnr */
    double psnr;           /* dB; INFINITY when identical */
    double ssim, ssim_min; /* 1 when identical or not asked for */
    int bx, by, bw, bh;    /* bounding box of differing pixels; bw = 0 when none */
    RsImage *diff;         /* the difference image, or NULL */
} CmpResult;

/* Default options: threshold 0.1, everything else off. */
void cmp_opts_init(CmpOpts *o);

/* Compare a and b. Images of different sizes give RS_OK with
 * res->same_size false. RS_ERR (bad options: a mask of another size, a shift
 * out of range, out of memory) or RS_STOP (the context's tick asked to
 * stop). res->diff is set only on RS_OK. */
int cmp_images(RsCtx *ctx, const RsImage *a, const RsImage *b, const CmpOpts *opts,
               CmpResult *res);

/* The YIQ distance of two RGBA pixels as pixelmatch defines it (0 ..
 * 35215), negative when the second is brighter. */
double cmp_yiq_delta(const uint8_t *p, const uint8_t *q);

/* {====== Animations ======}
 * Two frame sequences compared frame by frame: the frame counts, each
 * frame's delay and each frame's pixels. Feed pairs of frames in order with
 * cmp_anim_frame (a frame present in one sequence only is fed with NULL for
 * the other), then read the totals. */

typedef struct CmpAnim {
    int frames_a, frames_b;   /* frames seen in each */
    int wa, ha, wb, hb;       /* the size of each (of its first frame) */
    int delays_differ;        /* frame pairs whose delays differ */
    int frames_differ;        /* frame pairs with differing pixels (or unpaired) */
    int first_bad;            /* first frame that differs in pixels or delay, -1 if none */
    int worst;                /* frame with the most differing pixels, -1 if none */
    bool same_size;           /* every pair had the same size */
    CmpResult total;          /* pixel counts summed, mae and psnr over all pairs,
                                 ssim the mean of the frames', ssim_min the least,
                                 bbox the union; diff: the worst frame's */
    /* internal running sums */
    double abs_sum[4], sse, ssim_sum;
    int64_t mse_n, worst_count;
    int paired;
} CmpAnim;

void cmp_anim_init(CmpAnim *an);

/* One pair of frames (either may be NULL when one sequence is longer) with
 * their delays in 1/100 s. RS_OK, RS_ERR or RS_STOP as cmp_images. */
int cmp_anim_frame(RsCtx *ctx, CmpAnim *an, const RsImage *a, int delay_a,
                   const RsImage *b, int delay_b, const CmpOpts *opts);

/* Finish the totals (mae, psnr, ssim, exact). */
void cmp_anim_end(CmpAnim *an);

/* Free what an animation comparison holds (the worst frame's diff). */
void cmp_anim_free(RsCtx *ctx, CmpAnim *an);

/* Two image files (PNG, GIF, JPEG), GIFs frame by frame; a still image is
 * an animation of one frame with delay 0. RS_ERR when a file cannot be read
 * (ctx->err says which and why). */
int cmp_files(RsCtx *ctx, const char *path_a, const char *path_b, const CmpOpts *opts,
              CmpAnim *an);

/* The same from file bytes in memory (borrowed; the names are for
 * errors). */
int cmp_mems(RsCtx *ctx, const void *a, size_t na, const char *name_a, const void *b,
             size_t nb, const char *name_b, const CmpOpts *opts, CmpAnim *an);

/* The same with the first already decoded (a reference compared with many
 * files), and with both in memory. */
struct ImgAnim;
int cmp_anim_file(RsCtx *ctx, const struct ImgAnim *a, const char *path_b, const CmpOpts *opts,
                  CmpAnim *an);
int cmp_anims(RsCtx *ctx, const struct ImgAnim *a, const struct ImgAnim *b, const CmpOpts *opts,
              CmpAnim *an);

/* {====== Verdicts ======} */

/* Limits on the figures; a negative value (or false) means "no limit". */
typedef struct CmpLimits {
    bool exact;            /* every pixel identical */
    int64_t max_diff;      /* differing pixels allowed (default 0) */
    double max_diff_ratio; /* differing / compared allowed */
    double max_mae;        /* mae_rgb */
    double min_psnr;       /* dB */
    double min_ssim;       /* mean SSIM */
    bool delays;           /* animations: delays must agree (default true) */
} CmpLimits;

/* Default limits: no differing pixel, delays agree, nothing else. */
void cmp_limits_init(CmpLimits *l);

/* Whether a comparison passes the limits (sizes and frame counts must
 * agree). When it does not, why (a short phrase such as "412 differing
 * pixels (at most 0 allowed)") is written to why (may be NULL). */
bool cmp_passes(const CmpAnim *an, const CmpLimits *l, char *why, size_t cap);

#endif
