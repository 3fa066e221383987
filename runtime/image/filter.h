#ifndef GFX_FILTER_H
#define GFX_FILTER_H
/*
 * filter: spatial filters, special effects and distortions on straight-alpha
 * RGBA8 images (prefix flt_).
 *
 * The conventions are those of adjust.h: every operation works IN PLACE on
 * `img`; `sel` is NULL (everywhere) or a same-size image whose R channel is
 * the amount 0..255 (the filtered result is blended with the original by that
 * amount, so unselected pixels stay exactly as they were; a filter still
 * reads unselected neighbours); parameters are range-checked first (RS_ERR
 * with a message such as "gaussian: sigma must be between 0 and 500, got
 * -1", image unchanged); RS_STOP when rs_tick says stop.
 *
 * Alpha: smoothing filters (box, gaussian, motion blur, pixelate, the
 * distortions, and flt_convolve with FLT_ALPHA_PREMUL) work on premultiplied
 * colour and filter alpha too, so transparent pixels do not bleed their
 * colour; the others (sharpen, unsharp, emboss, edges, rank filters, noise,
 * effects) filter straight R, G, B and keep alpha.
 *
 * Files: filter.c (convolution, blurs, sharpening, edges), filter_rank.c
 * (median, minimum/maximum, noise reduction), effects.c (noise, pixelate,
 * oil paint, vignette, solarize, halftone), distort.c (wave, ripple, twirl,
 * pinch, spherize). Nothing keeps a pointer to its arguments.
 */
#include "core/image.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stdint.h>

/* How a filter reads pixels outside the image. For a row 0..n-1:
 *   CLAMP  index -1 reads 0, n reads n-1 (edge pixels extend);
 *   WRAP   index -1 reads n-1, n reads 0 (the image tiles);
 *   MIRROR index -1 reads 1, n reads n-2 (reflection about the edge pixel,
 *          without repeating it; period 2n-2; a 1-pixel side reads 0). */
typedef enum FltEdge { FLT_EDGE_CLAMP = 0, FLT_EDGE_WRAP, FLT_EDGE_MIRROR, FLT_EDGE_COUNT } FltEdge;
const char *flt_edge_name(FltEdge e);   /* "clamp", "wrap", "mirror" */
int flt_edge_parse(const char *name);   /* the enum value, or -1 */
/* Map index i (any int) into 0..n-1 by edge mode e; n >= 1. */
int flt_edge_index(int i, int n, FltEdge e);

/* {====== Convolution and blurs (filter.c) ======} */

/* Alpha handling of a convolution. */
typedef enum FltAlpha {
    FLT_ALPHA_KEEP = 0, /* convolve straight R, G, B; keep alpha */
    FLT_ALPHA_PREMUL    /* convolve premultiplied R, G, B and alpha */
} FltAlpha;

#define FLT_KERNEL_MAX 63 /* largest kernel side */

/* A convolution kernel: out = sum(k * in)/divisor + bias, rounded to
 * nearest and clamped, computed in double precision. */
typedef struct FltKernel {
    int w, h;          /* odd, 1..FLT_KERNEL_MAX */
    const double *k;   /* w*h weights, row-major from the top-left; k[(h/2)*w + w/2] is the centre */
    double divisor;    /* 0 = the sum of the weights, or 1 if that sum is 0; else nonzero */
    double bias;       /* added to every result, in 0..255 units, -255..255; default 0 */
    FltAlpha alpha;    /* default FLT_ALPHA_KEEP */
} FltKernel;
/* A kernel of w x h weights (not copied) with divisor 0, bias 0, KEEP. */
void flt_kernel_init(FltKernel *k, int w, int h, const double *weights);
int flt_convolve(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltKernel *k, FltEdge edge);

/* Box blur: the mean over a (2*radius+1)^2 square, radius 0..2000 (0 = no
 * change), separable running sums (cost per pixel independent of radius),
 * premultiplied, with a Q7 (1/128 level) intermediate, rounded to nearest. */
int flt_box_blur(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge);

/* Gaussian blur, sigma 0..500 (0 = no change), separable, premultiplied.
 * sigma <= FLT_GAUSS_EXACT_MAX: the sampled kernel exp(-x^2/(2 sigma^2)) for
 * |x| <= ceil(3 sigma), normalised to sum exactly 1 in Q14 fixed point, with
 * a Q7 intermediate (within 1 level of a double-precision gaussian); cost
 * grows with sigma. Above: three successive box blurs per axis (Wells 1986)
 * with widths after Kovesi 2010 (variance within about 1 % of sigma^2),
 * constant cost per pixel, within 3 levels (mean under 1) of the
 * double-precision gaussian on the hard-edged test card of
 * tests/unit/rt_filter.c. The switch is set where the boxes become that
 * accurate (between sigma 5 and 9 they are 4-5 levels off); at the switch
 * the exact kernel costs about 1.8x the boxes. */
#define FLT_GAUSS_EXACT_MAX 10.0
int flt_gaussian(RsCtx *ctx, RsImage *img, const RsImage *sel, double sigma, FltEdge edge);

/* Motion blur: the mean of samples every 1 px along a segment of length
 * `distance` (0..1000 px, 0 = no change) centred on the pixel, in direction
 * `angle` (degrees, counter-clockwise from +x, y up on screen), bilinear,
 * premultiplied. */
int flt_motion_blur(RsCtx *ctx, RsImage *img, const RsImage *sel, double angle, double distance,
                    FltEdge edge);

/* Sharpen with the 3x3 kernel [0 -a 0; -a 1+4a -a; 0 -a 0], amount a 0..10
 * (a = 1 is the classic [0 -1 0; -1 5 -1; 0 -1 0]). Straight R, G, B, integer
 * exact, alpha kept. */
int flt_sharpen(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, FltEdge edge);

/* Unsharp mask: b = gaussian(in, radius); where |in - b| > threshold (per
 * channel, 0..255 units), out = in + amount*(in - b). Straight R, G, B. */
typedef struct FltUnsharp {
    double amount;    /* 0..10, default 1 (100 %) */
    double radius;    /* the blur's sigma, 0.1..250, default 1 */
    int threshold;    /* 0..255, default 0 */
} FltUnsharp;
void flt_unsharp_defaults(FltUnsharp *p);
int flt_unsharp(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltUnsharp *p, FltEdge edge);

/* Emboss with the kernel [-2 -1 0; -1 1 1; 0 1 2] (divisor 1, bias 0). */
int flt_emboss(RsCtx *ctx, RsImage *img, const RsImage *sel, FltEdge edge);

/* Edge detection, per channel R, G, B (alpha kept):
 *   SOBEL    Gx = [-1 0 1; -2 0 2; -1 0 1], Gy its transpose, out = sqrt(Gx^2+Gy^2)
 *   PREWITT  Gx = [-1 0 1; -1 0 1; -1 0 1], likewise
 *   LAPLACE4 |[0 1 0; 1 -4 1; 0 1 0]|,   LAPLACE8 |[1 1 1; 1 -8 1; 1 1 1]|
 * all clamped to 255 (no scaling). CANNY: on the Rec.709 gray, gaussian
 * sigma 1.4, Sobel, non-maximum suppression, hysteresis with thresholds
 * low/high = 40/100 on the Sobel magnitude; white edges on black. */
typedef enum FltEdgeOp { FLT_SOBEL = 0, FLT_PREWITT, FLT_LAPLACE4, FLT_LAPLACE8, FLT_CANNY } FltEdgeOp;
int flt_edges(RsCtx *ctx, RsImage *img, const RsImage *sel, FltEdgeOp op, FltEdge edge);
/* "sobel", "prewitt", "laplace4" (or "laplace"), "laplace8", "canny": the
 * enum value, or -1. */
int flt_edge_op_parse(const char *name);

/* {====== Rank filters (filter_rank.c) ======} */

/* Median over a (2r+1)^2 square, r 1..100, per channel R, G, B, alpha kept;
 * sliding histograms (Huang 1979), O(r) per pixel. */
int flt_median(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge);

/* Minimum (erode) / maximum (dilate) over a (2r+1)^2 square, r 1..1000, per
 * channel R, G, B; separable van Herk/Gil-Werman, O(1) per pixel. */
int flt_minimum(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge);
int flt_maximum(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, FltEdge edge);

/* Noise reduction, a "bilateral-lite" filter: each channel becomes the
 * weighted mean over a (2r+1)^2 square with weight exp(-d^2/(2 s^2)), d the
 * difference from the centre value (no spatial weight). r 1..10, s 1..255. */
typedef struct FltDenoise {
    int radius;        /* default 2 */
    double strength;   /* the range sigma s, default 25 */
} FltDenoise;
void flt_denoise_defaults(FltDenoise *p);
int flt_denoise(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltDenoise *p, FltEdge edge);

/* {====== Effects (effects.c) ======} */

/* Seeded noise: each value is a pure function of (seed, x, y, channel)
 * (splitmix64), so the result does not depend on the selection or on the
 * order of work. GAUSSIAN adds N(0, amount^2) (Box-Muller); UNIFORM adds
 * U(-amount, amount); SALT_PEPPER sets a fraction amount/255 of the pixels to
 * black or white (half each). mono adds the same value to R, G and B. */
typedef enum FltNoiseKind { FLT_NOISE_GAUSSIAN = 0, FLT_NOISE_UNIFORM, FLT_NOISE_SALT_PEPPER } FltNoiseKind;
/* "gaussian", "uniform", "salt_pepper" (or "salt-pepper"): the enum value, or -1. */
int flt_noise_parse(const char *name);
typedef struct FltNoise {
    FltNoiseKind kind; /* default GAUSSIAN */
    double amount;     /* 0..255 (sigma, half range, or 255*fraction), default 16 */
    bool mono;         /* default false */
    uint64_t seed;     /* default 1 */
} FltNoise;
void flt_noise_defaults(FltNoise *p);
int flt_noise(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltNoise *p);

/* Pixelate/mosaic: every cell x cell block (aligned to the top-left) becomes
 * its premultiplied mean. cell 1..4096. */
int flt_pixelate(RsCtx *ctx, RsImage *img, const RsImage *sel, int cell);

/* Oil paint, the intensity-bin method: in the (2r+1)^2 window each pixel's
 * Rec.709 gray picks one of `levels` bins; the output is the mean colour of
 * the most populated bin (ties: the darker bin). r 1..20, levels 2..256. */
int flt_oil_paint(RsCtx *ctx, RsImage *img, const RsImage *sel, int radius, int levels);

/* Vignette: d = distance from (cx, cy) divided by the distance from there to
 * the farthest corner (0..1); t = smoothstep(radius, radius + softness, d);
 * C' = lerp(C, colour, amount*t). */
typedef struct FltVignette {
    double cx, cy;     /* centre as a fraction of width/height, 0..1, default 0.5 */
    double radius;     /* where darkening starts, 0..1, default 0.5 */
    double softness;   /* width of the transition, 0.01..2, default 0.5 */
    double amount;     /* 0..1, default 0.8 */
    uint8_t rgb[3];    /* default black */
} FltVignette;
void flt_vignette_defaults(FltVignette *p);
int flt_vignette(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltVignette *p);

/* Solarize (Sabattier): each channel x > threshold becomes 255 - x.
 * threshold 0..255 (128 is usual). */
int flt_solarize(RsCtx *ctx, RsImage *img, const RsImage *sel, int threshold);

/* Halftone, an amplitude-modulated round-dot screen: the plane is rotated by
 * angle and cut into cell x cell squares; ink is the pixel's darkness
 * 1 - gray (Rec.709). For ink <= 1/2 a pixel at distance r (in cells) from
 * its cell centre is inked with coverage clamp((rho - r)*cell + 0.5),
 * rho = sqrt(ink/pi) (a black dot of area ink); above 1/2 the cell is black
 * with a white dot of area 1 - ink centred on the cell corner. Gray: black
 * ink on white. color: C, M, Y screens (1 - R, 1 - G, 1 - B) at angle + 15,
 * angle + 75 and angle + 0 degrees. */
typedef struct FltHalftone {
    double cell;   /* cell size in px, 2..256, default 8 */
    double angle;  /* screen angle in degrees, default 45 */
    bool color;    /* default false */
} FltHalftone;
void flt_halftone_defaults(FltHalftone *p);
int flt_halftone(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltHalftone *p);

/* {====== Distortions (distort.c) ======}
 * Each maps every output pixel centre p to a source point s(p) and samples
 * the original bilinearly (premultiplied), reading outside through `edge`.
 * The image keeps its size; the centre maps to itself. Coordinates are pixel
 * centres (x + 0.5, y + 0.5); c is the centre, R the effect radius as a
 * fraction of half the smaller side. */

/* Wave: s = p - (0, A*sin(2*pi*x/L + phase)) (columns shift vertically), or
 * with vertical the rows shift horizontally. */
typedef struct FltWave {
    double amplitude;  /* A in px, 0..1000, default 10 */
    double wavelength; /* L in px, 1..100000, default 60 */
    double phase;      /* degrees, default 0 */
    bool vertical;     /* default false */
} FltWave;
void flt_wave_defaults(FltWave *p);
int flt_wave(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltWave *p, FltEdge edge);

/* Ripple: concentric waves: s = p + u*A*sin(2*pi*r/L + phase), r = |p - c|,
 * u = (p - c)/r; the displacement fades linearly to 0 at the centre over
 * one wavelength so the centre stays fixed. */
typedef struct FltRipple {
    double amplitude;  /* px, 0..1000, default 4 */
    double wavelength; /* px, 1..100000, default 20 */
    double phase;      /* degrees, default 0 */
} FltRipple;
void flt_ripple_defaults(FltRipple *p);
int flt_ripple(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltRipple *p, FltEdge edge);

/* Twirl: inside radius R, s is p rotated about c by angle*(1 - r/R)^2
 * (degrees -3600..3600, default 90); R 0.01..4, default 1. */
int flt_twirl(RsCtx *ctx, RsImage *img, const RsImage *sel, double angle, double radius,
              FltEdge edge);

/* Pinch (after GIMP's whirl-pinch): inside R, with d = r/R,
 * s = c + (p - c)*sin(pi*d/2)^(-amount); amount -1..1: > 0 pinches towards
 * the centre, < 0 bulges. R 0.01..4, default 1. */
int flt_pinch(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, double radius,
              FltEdge edge);

/* Spherize: inside R, the source distance d_s for d = r/R is
 * lerp(d, (2/pi)*asin(d), amount) for amount > 0 (a bulge, as through a
 * glass sphere) and lerp(d, sin(pi*d/2), -amount) for amount < 0 (a hollow).
 * amount -1..1, R 0.01..4, default 1. */
int flt_spherize(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, double radius,
                 FltEdge edge);

#endif
