#ifndef GFX_ADJUST_H
#define GFX_ADJUST_H
/*
 * adjust: colour adjustments, colour <-> gray conversions and histograms on
 * straight-alpha RGBA8 images (prefix adj_).
 *
 * Every operation works IN PLACE on `img`, inside an optional selection:
 *   - `sel` is NULL (the whole image) or an image of the same size whose R
 *     channel is the amount 0..255; a partial amount a blends the result with
 *     the original: out = (orig*(255-a) + res*a + 127) / 255 per channel, so
 *     pixels where a == 0 are left exactly as they were;
 *   - alpha is preserved (no adjustment here is about alpha);
 *   - the result is RS_OK, RS_ERR (a bad parameter; ctx->err reads like
 *     "levels: white point must be greater than black point") or RS_STOP
 *     (rs_tick asked to stop; the image is then partly processed).
 * Parameters are checked before any pixel is touched, so RS_ERR leaves the
 * image unchanged. NaN is out of every range.
 *
 * Operations with parameters take a small struct; adj_xxx_defaults(&p)
 * fills it with the documented defaults (the identity where there is one).
 * Formulas are given on each function and in docs/filters.md; values are in
 * 0..1 (v = byte/255) unless a field says otherwise. Per-channel operations
 * are computed once into 256-entry tables (LUTs), rounded to nearest.
 *
 * Files: adjust.c (tone: LUT adjustments), adjust_color.c (colour, gray
 * conversions, gray to colour), adjust_hist.c (histogram, auto levels,
 * equalize, plot). Ownership: nothing here keeps a pointer to its arguments;
 * adj_histogram_plot returns a new image the caller frees.
 */
#include "core/image.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stdint.h>

/* Channel slots of per-channel parameter arrays: the master (all of R, G, B)
 * and the single channels. Per-channel settings are applied first, then the
 * master (GIMP's order for levels and curves). */
enum { ADJ_MASTER = 0, ADJ_RED = 1, ADJ_GREEN = 2, ADJ_BLUE = 3, ADJ_NCHAN = 4 };

/* {====== Generic LUT application ======} */

/* Map R, G and B of every selected pixel through lut[0], lut[1], lut[2].
 * `op` names the caller in error messages (e.g. "levels"). */
int adj_apply_lut(RsCtx *ctx, RsImage *img, const RsImage *sel, const uint8_t lut[3][256],
                  const char *op);

/* {====== Tone adjustments (adjust.c) ======} */

/* Brightness/contrast, after GIMP's brightness-contrast operation:
 *   brightness b: v = b < 0 ? v*(1+b) : v + (1-v)*b
 *   contrast c:   v = (v - 0.5)*tan((c+1)*pi/4) + 0.5, clamped to 0..1 */
typedef struct AdjBrightnessContrast {
    double brightness; /* -1..1, default 0 */
    double contrast;   /* -1..1, default 0 (1 is a threshold at 0.5) */
} AdjBrightnessContrast;
void adj_brightness_contrast_defaults(AdjBrightnessContrast *p);
int adj_brightness_contrast(RsCtx *ctx, RsImage *img, const RsImage *sel,
                            const AdjBrightnessContrast *p);

/* One channel of levels, after GIMP's levels operation:
 *   v = clamp((x - in_black)/(in_white - in_black), 0, 1)
 *   v = v^(1/gamma)
 *   out = out_black + v*(out_white - out_black)   (out_white < out_black inverts) */
typedef struct AdjLevelsChan {
    double in_black;  /* input black point 0..255, default 0 */
    double in_white;  /* input white point 0..255, > in_black, default 255 */
    double gamma;     /* 0.1..10, default 1; > 1 brightens the midtones */
    double out_black; /* output for in_black, 0..255, default 0 */
    double out_white; /* output for in_white, 0..255, default 255 */
} AdjLevelsChan;

typedef struct AdjLevels {
    AdjLevelsChan chan[ADJ_NCHAN]; /* [ADJ_MASTER] then R, G, B; all identity by default */
} AdjLevels;
void adj_levels_defaults(AdjLevels *p);
int adj_levels(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjLevels *p);
/* The composed LUTs of adj_levels (channel then master), for tests and callers
 * that want the table. */
int adj_levels_lut(RsCtx *ctx, const AdjLevels *p, uint8_t lut[3][256]);

/* Curves: a monotone cubic (Fritsch-Carlson 1980) through control points in
 * 0..255 with strictly increasing x; flat outside the first and last point.
 * n == 0 is the identity; otherwise 2 <= n <= ADJ_CURVE_MAX. */
#define ADJ_CURVE_MAX 32
typedef struct AdjCurve {
    int n;                   /* number of points, 0 (identity) or 2..ADJ_CURVE_MAX */
    double x[ADJ_CURVE_MAX]; /* input values 0..255, strictly increasing */
    double y[ADJ_CURVE_MAX]; /* output values 0..255 */
} AdjCurve;

typedef struct AdjCurves {
    AdjCurve chan[ADJ_NCHAN]; /* [ADJ_MASTER] then R, G, B; identity by default */
} AdjCurves;
void adj_curves_defaults(AdjCurves *p);
int adj_curves(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjCurves *p);
/* Evaluate one curve at x = 0..255 into out (unrounded, 0..255). */
int adj_curve_table(RsCtx *ctx, const AdjCurve *c, double out[256]);

/* Exposure, after Photoshop's Exposure dialog, on linear light: decode sRGB,
 * L = L*2^exposure + offset, L = L^(1/gamma), encode sRGB. */
typedef struct AdjExposure {
    double exposure; /* stops, -10..10, default 0 */
    double offset;   /* added in linear light, -0.5..0.5, default 0 */
    double gamma;    /* 0.1..10, default 1 */
} AdjExposure;
void adj_exposure_defaults(AdjExposure *p);
int adj_exposure(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjExposure *p);

/* Invert: v = 1 - v on R, G, B. */
int adj_invert(RsCtx *ctx, RsImage *img, const RsImage *sel);

/* Posterize to `levels` (2..255) levels per channel:
 * out = round(round(v*(levels-1)) * 255/(levels-1)). */
int adj_posterize(RsCtx *ctx, RsImage *img, const RsImage *sel, int levels);

/* Colour balance (our own definition, modelled on GIMP's tone weights; GIMP's
 * exact algorithm was not read): for each channel value v, with
 *   ws = clamp((0.333 - v)/0.25 + 0.5)*0.7          (shadows)
 *   wh = clamp((v - 0.667)/0.25 + 0.5)*0.7          (highlights)
 *   wm = clamp((v - 0.333)/0.25 + 0.5)*clamp((0.667 - v)/0.25 + 0.5)*0.7
 *   v' = clamp(v + ws*s + wm*m + wh*h)
 * where s, m, h are the channel's shifts (R: cyan-red, G: magenta-green,
 * B: yellow-blue). With preserve_luminosity the HSL lightness of the result
 * is set back to that of the original pixel. */
typedef struct AdjColorBalance {
    double shadows[3];        /* R, G, B shifts for shadows, -1..1, default 0 */
    double midtones[3];       /* same for midtones */
    double highlights[3];     /* same for highlights */
    bool preserve_luminosity; /* default true */
} AdjColorBalance;
void adj_color_balance_defaults(AdjColorBalance *p);
int adj_color_balance(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjColorBalance *p);

/* Dodge (lighten) or burn (darken) one tonal range, per channel (our own
 * monotone definitions, e = exposure):
 *   dodge: shadows v + e/2*(1-v)^2, midtones v^(1/(1+e)), highlights v*(1+e*v/2)
 *   burn:  shadows v*(1-e*(1-v)),   midtones v^(1+e),     highlights v*(1-e*v/2)
 * The region is the selection `sel` (NULL = everywhere). */
typedef enum AdjTone { ADJ_SHADOWS = 0, ADJ_MIDTONES, ADJ_HIGHLIGHTS } AdjTone;
typedef struct AdjDodgeBurn {
    bool burn;      /* false = dodge (default), true = burn */
    AdjTone range;  /* default ADJ_MIDTONES */
    double exposure;/* strength 0..1, default 0.5 */
} AdjDodgeBurn;
void adj_dodge_burn_defaults(AdjDodgeBurn *p);
int adj_dodge_burn(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjDodgeBurn *p);

/* {====== Colour adjustments (adjust_color.c) ======} */

/* Hue/saturation/lightness in HSL, after GIMP's hue-saturation operation:
 *   h += hue (degrees) + the per-range hue;
 *   s = clamp(s*(1 + saturation + range saturation));
 *   l: t = clamp(lightness + range lightness, -1, 1); l = t < 0 ? l*(1+t) : l + t*(1-l)
 * (GIMP halves t; ours reaches black/white at -1/+1 as Photoshop does).
 * Ranges: six 60-degree sectors centred on red 0, yellow 60, green 120,
 * cyan 180, blue 240, magenta 300; with overlap o the weight of a sector
 * falls linearly from 1 to 0 over 30*(1-o)..30*(1+o) degrees from its centre,
 * and neighbouring weights sum to 1.
 * Neutral pixels (s = 0) belong to no range. Colorize: every pixel gets hue
 * colorize_hue and saturation colorize_sat, keeps its HSL lightness, then the
 * lightness adjustment applies. */
typedef struct AdjHueSat {
    double hue;             /* -180..180 degrees, default 0 */
    double saturation;      /* -1..1, default 0 */
    double lightness;       /* -1..1, default 0 */
    double range_hue[6];    /* per-range extras (R, Y, G, C, B, M), same ranges, default 0 */
    double range_sat[6];
    double range_light[6];
    double overlap;         /* 0..1, default 0 */
    bool colorize;          /* default false */
    double colorize_hue;    /* 0..360 degrees, default 0 */
    double colorize_sat;    /* 0..1, default 0.25 */
} AdjHueSat;
void adj_hue_sat_defaults(AdjHueSat *p);
int adj_hue_sat(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjHueSat *p);

/* Vibrance (our own definition): with Y the Rec.709 luma and
 * c = max - min (chroma) of the pixel, k = (1 + vibrance*(1 - c)) *
 * (1 + saturation) and C' = clamp(Y + (C - Y)*k): vibrance boosts dull colours
 * more than saturated ones. */
typedef struct AdjVibrance {
    double vibrance;   /* -1..1, default 0 */
    double saturation; /* -1..1, default 0 */
} AdjVibrance;
void adj_vibrance_defaults(AdjVibrance *p);
int adj_vibrance(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjVibrance *p);

/* Channel mixer (Photoshop's): out_o = sum_i m[o][i]*in_i + m[o][3]*255,
 * or with monochrome every output channel is row 0. */
typedef struct AdjChannelMixer {
    double m[3][4];  /* rows R, G, B out; columns R, G, B in (-2..2) and constant (-1..1);
                        default identity */
    bool monochrome; /* default false */
} AdjChannelMixer;
void adj_channel_mixer_defaults(AdjChannelMixer *p);
int adj_channel_mixer(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjChannelMixer *p);

/* Photo filter (our own definition after Photoshop's): C' = lerp(C, C*F,
 * density); with preserve_luminosity the luminosity of the original
 * (Lum = 0.3 R + 0.59 G + 0.11 B) is put back with the W3C SetLum/ClipColor
 * formulas (Compositing and Blending 1, non-separable modes). */
typedef struct AdjPhotoFilter {
    uint8_t rgb[3];           /* filter colour F, default warming (236,138,0) */
    double density;           /* 0..1, default 0.25 */
    bool preserve_luminosity; /* default true */
} AdjPhotoFilter;
void adj_photo_filter_defaults(AdjPhotoFilter *p);
int adj_photo_filter(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjPhotoFilter *p);

/* Black & white with per-hue weights (a common reconstruction of Photoshop's):
 * with the channels sorted max >= mid >= min, the primary P the hue of the max
 * channel (red, green or blue) and the secondary S the pair of max and mid
 * (yellow = R+G, cyan = G+B, magenta = R+B):
 *   gray = min + (mid - min)*w[S] + (max - mid)*w[P]
 * Gray pixels stay as they are. With tint, the gray is colorized with
 * tint_hue/tint_sat keeping its HSL lightness. */
typedef struct AdjBlackWhite {
    double weight[6]; /* reds, yellows, greens, cyans, blues, magentas, -2..3;
                         default 0.4, 0.6, 0.4, 0.6, 0.2, 0.8 (Photoshop's default) */
    bool tint;        /* default false */
    double tint_hue;  /* 0..360, default 42 */
    double tint_sat;  /* 0..1, default 0.25 */
} AdjBlackWhite;
void adj_black_white_defaults(AdjBlackWhite *p);
int adj_black_white(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjBlackWhite *p);

/* Threshold: gray (by `method`) >= level gives white, else black. */
typedef enum AdjGray {
    ADJ_GRAY_REC601 = 0, /* 0.299 R + 0.587 G + 0.114 B on sRGB values */
    ADJ_GRAY_REC709,     /* 0.2126 R + 0.7152 G + 0.0722 B on sRGB values */
    ADJ_GRAY_LINEAR,     /* Rec.709/sRGB luminance on linear light, re-encoded to sRGB */
    ADJ_GRAY_AVERAGE,    /* (R + G + B)/3 */
    ADJ_GRAY_LIGHTNESS,  /* CIE L* (D65) scaled to 0..255: L*·255/100 */
    ADJ_GRAY_DESATURATE, /* HSL lightness (max + min)/2, Photoshop's Desaturate */
    ADJ_GRAY_MAX,        /* HSV value max(R, G, B) */
    ADJ_GRAY_RED,        /* one channel */
    ADJ_GRAY_GREEN,
    ADJ_GRAY_BLUE,
    ADJ_GRAY_COUNT
} AdjGray;
int adj_threshold(RsCtx *ctx, RsImage *img, const RsImage *sel, int level, AdjGray method);

/* {====== Colour to gray and back (adjust_color.c) ======} */

/* Gray value of one sRGB pixel by `method`. Rec.601/709 use 16-bit integer
 * weights that sum to 65536 (601: 19595, 38470, 7471; 709: 13933, 46871,
 * 4732), rounded to nearest. */
uint8_t adj_gray_value(AdjGray method, const uint8_t rgb[3]);

/* Replace R, G, B by the gray value. Name <-> enum: adj_gray_name/_parse. */
int adj_grayscale(RsCtx *ctx, RsImage *img, const RsImage *sel, AdjGray method);
const char *adj_gray_name(AdjGray method); /* "rec601", "rec709", "linear", ... */
int adj_gray_parse(const char *name);      /* enum value, or -1 if unknown */

/* Sepia, the CSS Filter Effects 1 sepia(amount) matrix, amount 0..1. */
int adj_sepia(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount);

/* Gradient map: the Rec.709 luma of each pixel (0..1) picks a colour on a
 * piecewise-linear gradient through the stops (sorted by pos, flat beyond
 * the first and last). Duotone/tritone are 2/3-stop gradients. */
#define ADJ_GRADIENT_MAX 16
typedef struct AdjStop {
    double pos;     /* 0..1, non-decreasing along the array */
    uint8_t rgb[3]; /* colour at pos */
} AdjStop;
typedef struct AdjGradient {
    int n;                          /* 2..ADJ_GRADIENT_MAX stops */
    AdjStop stop[ADJ_GRADIENT_MAX]; /* default black at 0, white at 1 */
} AdjGradient;
void adj_gradient_defaults(AdjGradient *p);
int adj_gradient_map(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjGradient *p);

/* Duotone (n = 2: shadow ink, highlight ink) or tritone (n = 3: shadow,
 * midtone, highlight), inks evenly spaced along the gray range. */
int adj_duotone(RsCtx *ctx, RsImage *img, const RsImage *sel, int n, const uint8_t ink[][3]);

/* False colour: gray g (Rec.709) picks palette entry floor(g*n/256) of
 * n = 1..256 colours. adj_palette_named fills a built-in palette ("gray",
 * "hot", "jet", "rainbow", all defined by formulas) and returns RS_ERR with
 * a message for an unknown name. */
typedef struct AdjPalette {
    int n;              /* 1..256 */
    uint8_t rgb[256][3];
} AdjPalette;
int adj_palette_named(RsCtx *ctx, const char *name, int n, AdjPalette *out);
int adj_false_color(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjPalette *p);

/* Tint (our own, after ImageMagick's -tint, which affects midtones most):
 * per channel v' = clamp(v + amount*4*Y*(1-Y)*(t - 0.5)), Y the Rec.709
 * luma and t the tint channel (0..1): a gray ramp goes black -> tint colour
 * at mid gray -> white. amount 0..1. */
int adj_tint(RsCtx *ctx, RsImage *img, const RsImage *sel, const uint8_t rgb[3], double amount);

/* Colorize (gray to colour): adj_hue_sat with colorize set, hue 0..360,
 * sat 0..1, lightness -1..1. */
int adj_colorize(RsCtx *ctx, RsImage *img, const RsImage *sel, double hue, double sat,
                 double lightness);

/* {====== Histograms (adjust_hist.c) ======} */

/* Histogram of R, G, B, A and Rec.709 luma, 256 bins each, over the pixels
 * whose alpha is > 0 and (with sel) whose selection amount is > 0. */
enum { ADJ_HIST_R = 0, ADJ_HIST_G, ADJ_HIST_B, ADJ_HIST_A, ADJ_HIST_LUMA, ADJ_HIST_N };
typedef struct AdjHistogram {
    uint64_t bin[ADJ_HIST_N][256]; /* counts */
    uint64_t count;                /* pixels counted */
} AdjHistogram;
int adj_histogram(RsCtx *ctx, const RsImage *img, const RsImage *sel, AdjHistogram *out);

/* A new w x h plot of h: white background, a bar per bin scaled so the
 * largest bin of the plotted channels fills the height (log: log(1+count));
 * each R, G, B bar multiplies the white by its filter colour (255,115,115)
 * etc., so overlaps darken; the top of the luma bar is a black line. Column x
 * shows bin x*256/w. w 64..4096, h 32..4096; o NULL = defaults. Returns NULL
 * with ctx->err on failure. */
typedef struct AdjPlotOpts {
    int w, h;     /* default 256 x 128 */
    bool rgb;     /* plot R, G, B (default true) */
    bool luma;    /* plot luma (default true) */
    bool log;     /* logarithmic heights (default false) */
} AdjPlotOpts;
void adj_plot_defaults(AdjPlotOpts *o);
RsImage *adj_histogram_plot(RsCtx *ctx, const AdjHistogram *h, const AdjPlotOpts *o);

/* Auto levels: for each channel separately, stretch the range between the
 * clip_low and clip_high percentiles (percent, 0..50, defaults 0.1) of its
 * histogram to 0..255 (Photoshop's "Enhance per channel contrast").
 * Auto contrast: the same, with one range from the combined R, G, B
 * histogram, so colours keep their balance. A flat channel is left alone. */
int adj_auto_levels(RsCtx *ctx, RsImage *img, const RsImage *sel, double clip_low,
                    double clip_high);
int adj_auto_contrast(RsCtx *ctx, RsImage *img, const RsImage *sel, double clip_low,
                      double clip_high);

/* Histogram equalization, per channel (joint = false) or with one table from
 * the combined R, G, B histogram (joint = true):
 *   lut[v] = round((cdf(v) - cdf_min)/(N - cdf_min)*255) */
int adj_equalize(RsCtx *ctx, RsImage *img, const RsImage *sel, bool joint);

/* {====== One adjustment as a value (adjustment layers, builtins) ======}
 * AdjOp is a flat tagged union (no pointers, safe to copy as bytes), and
 * adj_apply has the shape of doc.h's ImgAdjustFn, so an adjustment layer can
 * store an AdjOp as its parameter blob and call adj_apply at composite time. */
typedef enum AdjKind {
    ADJ_OP_BRIGHTNESS_CONTRAST = 0, ADJ_OP_LEVELS, ADJ_OP_CURVES, ADJ_OP_EXPOSURE,
    ADJ_OP_INVERT, ADJ_OP_POSTERIZE, ADJ_OP_THRESHOLD, ADJ_OP_COLOR_BALANCE, ADJ_OP_DODGE_BURN,
    ADJ_OP_HUE_SAT, ADJ_OP_VIBRANCE, ADJ_OP_CHANNEL_MIXER, ADJ_OP_PHOTO_FILTER,
    ADJ_OP_BLACK_WHITE, ADJ_OP_GRAYSCALE, ADJ_OP_SEPIA, ADJ_OP_GRADIENT_MAP, ADJ_OP_FALSE_COLOR,
    ADJ_OP_TINT, ADJ_OP_AUTO_LEVELS, ADJ_OP_AUTO_CONTRAST, ADJ_OP_EQUALIZE, ADJ_OP_COUNT
} AdjKind;

typedef struct AdjOp {
    AdjKind kind; /* selects the member of u */
    union {
        AdjBrightnessContrast bc;  /* BRIGHTNESS_CONTRAST */
        AdjLevels levels;          /* LEVELS */
        AdjCurves curves;          /* CURVES */
        AdjExposure exposure;      /* EXPOSURE */
        int posterize;             /* POSTERIZE: levels */
        struct {
            int level;
            AdjGray method;
        } threshold;               /* THRESHOLD */
        AdjColorBalance color_balance; /* COLOR_BALANCE */
        AdjDodgeBurn dodge_burn;   /* DODGE_BURN */
        AdjHueSat hue_sat;         /* HUE_SAT (colorize is a flag in it) */
        AdjVibrance vibrance;      /* VIBRANCE */
        AdjChannelMixer mixer;     /* CHANNEL_MIXER */
        AdjPhotoFilter photo;      /* PHOTO_FILTER */
        AdjBlackWhite bw;          /* BLACK_WHITE */
        AdjGray gray;              /* GRAYSCALE: method */
        double sepia;              /* SEPIA: amount */
        AdjGradient gradient;      /* GRADIENT_MAP (and duotone/tritone) */
        AdjPalette palette;        /* FALSE_COLOR */
        struct {
            uint8_t rgb[3];
            double amount;
        } tint;                    /* TINT */
        struct {
            double clip_low, clip_high;
        } autolevels;              /* AUTO_LEVELS, AUTO_CONTRAST */
        bool joint;                /* EQUALIZE */
    } u;
} AdjOp;

/* Apply *(const AdjOp *)op to img inside sel (the ImgAdjustFn shape).
 * RS_ERR "adjust: unknown adjustment 99" for a bad kind. */
int adj_apply(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *op);
/* "levels", "hue_saturation", ... (the op names used in error messages). */
const char *adj_kind_name(AdjKind k);

#endif
