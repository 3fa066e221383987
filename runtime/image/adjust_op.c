/* adjust_op: one adjustment as a value (AdjOp) and its dispatcher adj_apply,
 * the ImgAdjustFn used by adjustment layers (see adjust.h). */
#include "adjust.h"

static const char *const kind_names[ADJ_OP_COUNT] = {
    "brightness_contrast", "levels",        "curves",       "exposure",      "invert",
    "posterize",           "threshold",     "color_balance", "dodge_burn",   "hue_saturation",
    "vibrance",            "channel_mixer", "photo_filter", "black_white",   "grayscale",
    "sepia",               "gradient_map",  "false_color",  "tint",          "auto_levels",
    "auto_contrast",       "equalize",
};

const char *adj_kind_name(AdjKind k)
{
    return (int)k >= 0 && k < ADJ_OP_COUNT ? kind_names[k] : "?";
}

/* The tone adjustments of adjust.c. */
static int apply_tone(RsCtx *ctx, RsImage *img, const RsImage *sel, const AdjOp *o)
{
    switch (o->kind) {
    case ADJ_OP_BRIGHTNESS_CONTRAST: return adj_brightness_contrast(ctx, img, sel, &o->u.bc);
    case ADJ_OP_LEVELS: return adj_levels(ctx, img, sel, &o->u.levels);
    case ADJ_OP_CURVES: return adj_curves(ctx, img, sel, &o->u.curves);
    case ADJ_OP_EXPOSURE: return adj_exposure(ctx, img, sel, &o->u.exposure);
    case ADJ_OP_INVERT: return adj_invert(ctx, img, sel);
    case ADJ_OP_POSTERIZE: return adj_posterize(ctx, img, sel, o->u.posterize);
    case ADJ_OP_COLOR_BALANCE: return adj_color_balance(ctx, img, sel, &o->u.color_balance);
    case ADJ_OP_DODGE_BURN: return adj_dodge_burn(ctx, img, sel, &o->u.dodge_burn);
    case ADJ_OP_AUTO_LEVELS:
        return adj_auto_levels(ctx, img, sel, o->u.autolevels.clip_low, o->u.autolevels.clip_high);
    case ADJ_OP_AUTO_CONTRAST:
        return adj_auto_contrast(ctx, img, sel, o->u.autolevels.clip_low,
                                 o->u.autolevels.clip_high);
    case ADJ_OP_EQUALIZE: return adj_equalize(ctx, img, sel, o->u.joint);
    default: return rs_fail(ctx, "adjust: unknown adjustment %d", (int)o->kind);
    }
}

int adj_apply(RsCtx *ctx, RsImage *img, const RsImage *sel, const void *op)
{
    const AdjOp *o = op;
    if (!o)
        return rs_fail(ctx, "adjust: no adjustment given");
    switch (o->kind) {
    case ADJ_OP_THRESHOLD:
        return adj_threshold(ctx, img, sel, o->u.threshold.level, o->u.threshold.method);
    case ADJ_OP_HUE_SAT: return adj_hue_sat(ctx, img, sel, &o->u.hue_sat);
    case ADJ_OP_VIBRANCE: return adj_vibrance(ctx, img, sel, &o->u.vibrance);
    case ADJ_OP_CHANNEL_MIXER: return adj_channel_mixer(ctx, img, sel, &o->u.mixer);
    case ADJ_OP_PHOTO_FILTER: return adj_photo_filter(ctx, img, sel, &o->u.photo);
    case ADJ_OP_BLACK_WHITE: return adj_black_white(ctx, img, sel, &o->u.bw);
    case ADJ_OP_GRAYSCALE: return adj_grayscale(ctx, img, sel, o->u.gray);
    case ADJ_OP_SEPIA: return adj_sepia(ctx, img, sel, o->u.sepia);
    case ADJ_OP_GRADIENT_MAP: return adj_gradient_map(ctx, img, sel, &o->u.gradient);
    case ADJ_OP_FALSE_COLOR: return adj_false_color(ctx, img, sel, &o->u.palette);
    case ADJ_OP_TINT: return adj_tint(ctx, img, sel, o->u.tint.rgb, o->u.tint.amount);
    default: return apply_tone(ctx, img, sel, o);
    }
}
