#ifndef GFX_BI_IMG_H
#define GFX_BI_IMG_H
/*
 * bi_img: the image-editing builtins (labs 10, 11, 13, 14), shared between
 * bi_img.c (state, loading, drawing images, layers, masks, styles,
 * selections, fade, the table), bi_img_adjust.c (adjustments, gray
 * conversions, histograms), bi_img_filter.c (filters, effects, distortions,
 * gradients) and bi_img_mode.c (colour modes, channels, colour conversions).
 *
 * Every operation acts on the document's current layer (interp_doc), inside
 * the selection when there is one. The state (struct BiImg, I->img) holds
 * only C data: the selection, the "before" snapshot for fade(), the blocks
 * being run (mask and adjustment blocks) and images waiting to be wrapped as
 * values. It holds no Values, so it needs no GC marking. Everything in it is
 * freed by bi_img_free, so an error raised in the middle of an operation
 * leaks nothing.
 */
#include "image/adjust.h"
#include "builtins/bi_image.h"
#include "builtins.h"
#include "image/doc.h"
#include "image/filter.h"

#include <stdbool.h>
#include <stdint.h>

/* Kinds of block scope (layer(), mask() and adjustment() blocks). */
enum { IMG_SCOPE_MASK = 1, IMG_SCOPE_ADJUST = 2, IMG_SCOPE_LAYER = 3 };

enum { IMG_MAX_SCOPES = 256, IMG_MAX_RECORD = 32 };

/* A layer(), mask() or adjustment() block being run. It is active while its marker
 * object is still at stack slot sp: an error unwinds the value stack, which
 * is how a scope left by an error is recognised (and cleaned up) later. */
typedef struct ImgScope {
    int kind;               /* IMG_SCOPE_* */
    size_t sp;              /* stack slot of the marker */
    const Obj *marker;      /* a fresh object pushed there */
    const ImgDoc *doc;      /* the document the block started on */
    ImgLayer *target;       /* mask: the layer whose mask is drawn; adjust: the layer */
    ImgLayer *temp;         /* mask: the hidden layer drawn on instead of the mask */
    ImgLayer *prev;         /* the layer to make current when the block ends */
    RsImage *start;         /* mask: the temporary layer's pixels when the block began */
    GState gs;              /* mask: the graphics state to restore */
} ImgScope;

typedef struct BiImg {
    RsImage *sel;           /* the selection (document-sized gray), NULL = everything */
    /* fade(): the layer before the last filter or adjustment */
    RsImage *fade_before;
    RsImage *fade_sel;      /* the selection it was applied in (NULL = everywhere) */
    const ImgDoc *fade_doc;
    const ImgLayer *fade_layer;
    uint64_t fade_hash;     /* FNV-1a of the layer right after the operation */
    /* blocks */
    ImgScope scope[IMG_MAX_SCOPES];
    int nscope;
    AdjOp rec[IMG_MAX_RECORD]; /* adjustments recorded by the innermost adjustment block */
    int nrec;
    /* runtime images not yet wrapped as values (freed on the next use or at the end) */
    RsImage **orphan;
    int norphan, caporphan;
} BiImg;

/* {====== Shared helpers (bi_img.c) ======} */

/* The domain state, created on first use. */
BiImg *img_state(Interp *I);

/* The document, after dropping scopes that an error left behind and a
 * selection of another size. */
ImgDoc *img_doc(Interp *I);

/* The current layer, which must be a pixel layer (raises otherwise). */
ImgLayer *img_target(Interp *I);

/* The current selection (document-sized) or NULL. */
const RsImage *img_selection(Interp *I);

/* A pixel operation (the ImgAdjustFn shape): change img in place inside sel. */
typedef int (*ImgOpFn)(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *ud);

/* Run op on the current layer inside the selection: keep the "before"
 * snapshot for fade(), drop the palette index of every changed pixel, raise
 * the runtime's error if it fails. */
void img_run(Interp *I, ImgOpFn op, const void *ud);

/* The same for operations whose geometry is the image's (distortions,
 * vignette, pixelate, halftone): with a selection they run on its bounding
 * box as if it were the whole image (as Photoshop's distort filters do). */
void img_run_boxed(Interp *I, ImgOpFn op, const void *ud);

/* Run an adjustment: recorded into the adjustment layer when called inside
 * an adjustment() block (after a check of its parameters), else applied to
 * the current layer like img_run. */
void img_adjust(Interp *I, const AdjOp *op);

/* Raise the runtime's failure (I->rs.err) for rc, without the runtime's own
 * "op: " prefix (the builtin's name takes its place). */
_Noreturn void img_fail(Interp *I, int rc);

/* Argument checks: a finite number within [lo, hi], an int within [lo, hi]. */
double img_num_in(Interp *I, BiArgs *a, int i, double lo, double hi);
int img_int_in(Interp *I, BiArgs *a, int i, int lo, int hi);

/* A colour argument as 3 RGB bytes (palette colours through the palette). */
void img_rgb(Interp *I, BiArgs *a, int i, uint8_t rgb[3]);
void img_color_rgb(Interp *I, Color c, uint8_t rgb[3]);

/* Parse a string argument against names[0..n-1]: the index, or raise
 * "what must be one of ...". */
int img_choice(Interp *I, BiArgs *a, int i, const char *what, const char *const *names, int n);

/* Wrap a runtime image as a value (ownership passes; freed on failure). */
Value img_value(Interp *I, RsImage *im);

/* Keep ims[0..n-1] until img_orphans_list wraps them, so that a raise
 * cannot leak them (they are freed if they cannot be kept). */
void img_orphans_push(Interp *I, RsImage **ims, int n);
/* Wrap the orphans, in order, into a new list value. */
Value img_orphans_list(Interp *I);

/* The RsImage of an image argument (its RGBA pixels). */
const RsImage *img_arg(Interp *I, BiArgs *a, int i);

/* A layer by name (argument i; the current layer if not given). */
ImgLayer *img_layer_arg(Interp *I, BiArgs *a, int i);

/* {====== Builtins of the other files ======} */

#define IMG_BUILTIN(name) Value name(Interp *I, BiArgs *a);
/* bi_img_adjust.c */
IMG_BUILTIN(img_bi_brightness_contrast)
IMG_BUILTIN(img_bi_levels)
IMG_BUILTIN(img_bi_curves)
IMG_BUILTIN(img_bi_exposure)
IMG_BUILTIN(img_bi_negate)
IMG_BUILTIN(img_bi_posterize)
IMG_BUILTIN(img_bi_threshold)
IMG_BUILTIN(img_bi_color_balance)
IMG_BUILTIN(img_bi_dodge)
IMG_BUILTIN(img_bi_burn)
IMG_BUILTIN(img_bi_hue_saturation)
IMG_BUILTIN(img_bi_vibrance)
IMG_BUILTIN(img_bi_channel_mixer)
IMG_BUILTIN(img_bi_photo_filter)
IMG_BUILTIN(img_bi_black_white)
IMG_BUILTIN(img_bi_grayscale)
IMG_BUILTIN(img_bi_desaturate)
IMG_BUILTIN(img_bi_sepia)
IMG_BUILTIN(img_bi_gradient_map)
IMG_BUILTIN(img_bi_duotone)
IMG_BUILTIN(img_bi_false_color)
IMG_BUILTIN(img_bi_tint)
IMG_BUILTIN(img_bi_colorize)
IMG_BUILTIN(img_bi_auto_levels)
IMG_BUILTIN(img_bi_auto_contrast)
IMG_BUILTIN(img_bi_equalize)
IMG_BUILTIN(img_bi_histogram)
/* bi_img_filter.c */
IMG_BUILTIN(img_bi_convolve)
IMG_BUILTIN(img_bi_box_blur)
IMG_BUILTIN(img_bi_gaussian_blur)
IMG_BUILTIN(img_bi_motion_blur)
IMG_BUILTIN(img_bi_sharpen)
IMG_BUILTIN(img_bi_unsharp_mask)
IMG_BUILTIN(img_bi_emboss)
IMG_BUILTIN(img_bi_edges)
IMG_BUILTIN(img_bi_median)
IMG_BUILTIN(img_bi_erode)
IMG_BUILTIN(img_bi_dilate)
IMG_BUILTIN(img_bi_add_noise)
IMG_BUILTIN(img_bi_denoise)
IMG_BUILTIN(img_bi_pixelate)
IMG_BUILTIN(img_bi_oil_paint)
IMG_BUILTIN(img_bi_vignette)
IMG_BUILTIN(img_bi_solarize)
IMG_BUILTIN(img_bi_halftone)
IMG_BUILTIN(img_bi_wave)
IMG_BUILTIN(img_bi_ripple)
IMG_BUILTIN(img_bi_twirl)
IMG_BUILTIN(img_bi_pinch)
IMG_BUILTIN(img_bi_spherize)
IMG_BUILTIN(img_bi_gradient)
/* bi_img_mode.c */
IMG_BUILTIN(img_bi_mode)
IMG_BUILTIN(img_bi_channels)
IMG_BUILTIN(img_bi_merge)
IMG_BUILTIN(img_bi_rgb_to_lab)
IMG_BUILTIN(img_bi_lab_to_rgb)
IMG_BUILTIN(img_bi_rgb_to_cmyk)
IMG_BUILTIN(img_bi_cmyk_to_rgb)
IMG_BUILTIN(img_bi_rgb_to_hsv)
IMG_BUILTIN(img_bi_rgb_to_hsl)
IMG_BUILTIN(img_bi_hsl_to_rgb)
#undef IMG_BUILTIN

/* {====== Hooks other domains call ======}
 * copy("photo") and invert() with no argument are image operations, but
 * the names belong to core's copy(list) and the transforms' invert(m),
 * which hand these calls over. These do the image side with the caller's BiArgs:
 * bi_img_copy reads the layer name from argument 0 (a string); bi_img_invert
 * uses no argument. */
Value bi_img_copy(Interp *I, BiArgs *a);
Value bi_img_invert(Interp *I, BiArgs *a);

#endif
