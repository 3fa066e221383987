/* bi_img_adjust: the adjustments (levels, curves, hue/saturation, ...), the
 * colour <-> gray conversions and histograms (runtime/image/adjust.h). Each
 * builtin turns its arguments, in the units of Photoshop's dialogs
 * (percentages -100..100 or 0..100, levels 0..255, degrees), into an AdjOp
 * and hands it to img_adjust: applied to the current layer inside the
 * selection, or recorded by an adjustment() block. */
#include "bi_img.h"

#include "image/colorspace.h"

#include <math.h>
#include <string.h>

/* A fresh op of kind k (all fields zero). */
static AdjOp op_new(AdjKind k)
{
    AdjOp op;
    memset(&op, 0, sizeof op);
    op.kind = k;
    return op;
}

/* A percentage argument in [lo, hi] as a fraction. */
static double pct(Interp *I, BiArgs *a, int i, double lo, double hi)
{
    return img_num_in(I, a, i, lo, hi) / 100;
}

/* The channel slot of argument i: "rgb" (the master), "red", "green", "blue". */
static int channel_slot(Interp *I, BiArgs *a, int i)
{
    static const char *const names[] = {"rgb", "red", "green", "blue"};
    const char *s = bi_str(a, i);
    if (strcmp(s, "r") == 0)
        return ADJ_RED;
    if (strcmp(s, "g") == 0)
        return ADJ_GREEN;
    if (strcmp(s, "b") == 0)
        return ADJ_BLUE;
    return img_choice(I, a, i, "channel", names, 4);
}

Value img_bi_brightness_contrast(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_BRIGHTNESS_CONTRAST);
    op.u.bc.brightness = pct(I, a, 0, -100, 100);
    op.u.bc.contrast = pct(I, a, 1, -100, 100);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_levels(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_LEVELS);
    adj_levels_defaults(&op.u.levels);
    AdjLevelsChan *c = &op.u.levels.chan[channel_slot(I, a, 5)];
    c->in_black = img_num_in(I, a, 0, 0, 255);
    c->in_white = img_num_in(I, a, 1, 0, 255);
    if (!(c->in_white > c->in_black))
        bi_arg_error(I, a, 1, "white point must be above the black point (%g), got %g",
                     c->in_black, c->in_white);
    c->gamma = img_num_in(I, a, 2, 0.1, 10);
    c->out_black = img_num_in(I, a, 3, 0, 255);
    c->out_white = img_num_in(I, a, 4, 0, 255);
    img_adjust(I, &op);
    return val_nil();
}

/* Control points of curves(): a list of (x, y) or a flat [x1, y1, ...]. */
static void curve_points(Interp *I, BiArgs *a, int i, AdjCurve *c)
{
    int n;
    double *xy = bi_points(I, a, i, &n);
    if (n < 2 || n > ADJ_CURVE_MAX)
        bi_arg_error(I, a, i, "a curve needs 2..%d points, got %d", ADJ_CURVE_MAX, n);
    for (int k = 0; k < n; k++) {
        double x = xy[2 * k], y = xy[2 * k + 1];
        if (!(x >= 0 && x <= 255 && y >= 0 && y <= 255))
            bi_arg_error(I, a, i, "point %d (%g, %g) is outside 0..255", k + 1, x, y);
        if (k > 0 && !(x > c->x[k - 1]))
            bi_arg_error(I, a, i, "the points' inputs must increase (point %d: %g after %g)",
                         k + 1, x, c->x[k - 1]);
        c->x[k] = x;
        c->y[k] = y;
    }
    c->n = n;
}

Value img_bi_curves(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_CURVES);
    adj_curves_defaults(&op.u.curves);
    curve_points(I, a, 0, &op.u.curves.chan[channel_slot(I, a, 1)]);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_exposure(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_EXPOSURE);
    op.u.exposure.exposure = img_num_in(I, a, 0, -10, 10);
    op.u.exposure.offset = img_num_in(I, a, 1, -0.5, 0.5);
    op.u.exposure.gamma = img_num_in(I, a, 2, 0.1, 10);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_negate(Interp *I, BiArgs *a)
{
    (void)a;
    AdjOp op = op_new(ADJ_OP_INVERT);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_posterize(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_POSTERIZE);
    op.u.posterize = img_int_in(I, a, 0, 2, 255);
    img_adjust(I, &op);
    return val_nil();
}

/* A gray formula name (argument i). */
static AdjGray gray_method(Interp *I, BiArgs *a, int i)
{
    int m = adj_gray_parse(bi_str(a, i));
    if (m < 0)
        bi_arg_error(I, a, i, "unknown gray method \"%s\" (use \"rec601\", \"rec709\", "
                              "\"linear\", \"average\", \"lightness\", \"desaturate\", \"max\", "
                              "\"red\", \"green\" or \"blue\")", bi_str(a, i));
    return (AdjGray)m;
}

Value img_bi_threshold(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_THRESHOLD);
    op.u.threshold.level = img_int_in(I, a, 0, 0, 256);
    op.u.threshold.method = gray_method(I, a, 1);
    img_adjust(I, &op);
    return val_nil();
}

/* A (cyan-red, magenta-green, yellow-blue) triple in -100..100. */
static void shift3(Interp *I, BiArgs *a, int i, double out[3])
{
    if (!a->given[i])
        return;
    const Value *it = AS_TUPLE(a->v[i])->items;
    for (int k = 0; k < 3; k++) {
        double v = it[k].as.num;
        if (!(v >= -100 && v <= 100))
            bi_arg_error(I, a, i, "each shift must be between -100 and 100, got %g", v);
        out[k] = v / 100;
    }
}

Value img_bi_color_balance(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_COLOR_BALANCE);
    adj_color_balance_defaults(&op.u.color_balance);
    shift3(I, a, 0, op.u.color_balance.shadows);
    shift3(I, a, 1, op.u.color_balance.midtones);
    shift3(I, a, 2, op.u.color_balance.highlights);
    op.u.color_balance.preserve_luminosity = bi_bool(a, 3);
    img_adjust(I, &op);
    return val_nil();
}

static Value dodge_burn(Interp *I, BiArgs *a, bool burn)
{
    static const char *const ranges[] = {"shadows", "midtones", "highlights"};
    AdjOp op = op_new(ADJ_OP_DODGE_BURN);
    op.u.dodge_burn.burn = burn;
    op.u.dodge_burn.exposure = pct(I, a, 0, 0, 100);
    op.u.dodge_burn.range = (AdjTone)img_choice(I, a, 1, "range", ranges, 3);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_dodge(Interp *I, BiArgs *a)
{
    return dodge_burn(I, a, false);
}

Value img_bi_burn(Interp *I, BiArgs *a)
{
    return dodge_burn(I, a, true);
}

Value img_bi_hue_saturation(Interp *I, BiArgs *a)
{
    static const char *const ranges[] = {"reds", "yellows", "greens", "cyans", "blues", "magentas"};
    AdjOp op = op_new(ADJ_OP_HUE_SAT);
    AdjHueSat *h = &op.u.hue_sat;
    adj_hue_sat_defaults(h);
    double light = pct(I, a, 2, -100, 100);
    if (bi_bool(a, 3)) { /* colorize: absolute hue and saturation */
        if (a->given[4])
            bi_arg_error(I, a, 4, "range: cannot be combined with colorize: true");
        h->colorize = true;
        h->colorize_hue = img_num_in(I, a, 0, 0, 360);
        h->colorize_sat = a->given[1] ? pct(I, a, 1, 0, 100) : 0.25;
        h->lightness = light;
    } else if (a->given[4]) {
        int r = img_choice(I, a, 4, "range", ranges, 6);
        h->range_hue[r] = img_num_in(I, a, 0, -180, 180);
        h->range_sat[r] = pct(I, a, 1, -100, 100);
        h->range_light[r] = light;
    } else {
        h->hue = img_num_in(I, a, 0, -180, 180);
        h->saturation = pct(I, a, 1, -100, 100);
        h->lightness = light;
    }
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_vibrance(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_VIBRANCE);
    op.u.vibrance.vibrance = pct(I, a, 0, -100, 100);
    op.u.vibrance.saturation = pct(I, a, 1, -100, 100);
    img_adjust(I, &op);
    return val_nil();
}

/* One output row of the channel mixer: [r%, g%, b%] or [r%, g%, b%, const%]. */
static void mixer_row(Interp *I, BiArgs *a, int i, double row[4])
{
    if (!a->given[i])
        return;
    if (!val_is(a->v[i], OBJ_LIST))
        bi_arg_error(I, a, i, "list expected, got %s", val_type_name(a->v[i]));
    ObjList *l = AS_LIST(a->v[i]);
    if (l->len != 3 && l->len != 4)
        bi_arg_error(I, a, i, "a row is [red%%, green%%, blue%%] or with a constant%%, got %d "
                              "numbers", l->len);
    for (int k = 0; k < l->len; k++) {
        double lim = k == 3 ? 100 : 200;
        if (l->items[k].type != VAL_NUM || !(fabs(l->items[k].as.num) <= lim))
            bi_arg_error(I, a, i, "item %d must be a number between %g and %g", k + 1, -lim, lim);
        row[k] = l->items[k].as.num / 100;
    }
    if (l->len == 3)
        row[3] = 0;
}

Value img_bi_channel_mixer(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_CHANNEL_MIXER);
    adj_channel_mixer_defaults(&op.u.mixer);
    for (int r = 0; r < 3; r++)
        mixer_row(I, a, r, op.u.mixer.m[r]);
    op.u.mixer.monochrome = bi_bool(a, 3);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_photo_filter(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_PHOTO_FILTER);
    adj_photo_filter_defaults(&op.u.photo);
    if (a->given[0])
        img_rgb(I, a, 0, op.u.photo.rgb);
    op.u.photo.density = pct(I, a, 1, 0, 100);
    op.u.photo.preserve_luminosity = bi_bool(a, 2);
    img_adjust(I, &op);
    return val_nil();
}

/* Hue (degrees) and HSL saturation of a colour. */
static void hue_sat_of(const uint8_t rgb[3], double *h, double *s)
{
    double c[3] = {rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0}, hsl[3];
    cs_rgb_to_hsl(c, hsl);
    *h = hsl[0];
    *s = hsl[1];
}

Value img_bi_black_white(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_BLACK_WHITE);
    adj_black_white_defaults(&op.u.bw);
    for (int k = 0; k < 6; k++)
        op.u.bw.weight[k] = pct(I, a, k, -200, 300);
    if (a->given[6]) {
        uint8_t rgb[3];
        img_rgb(I, a, 6, rgb);
        op.u.bw.tint = true;
        hue_sat_of(rgb, &op.u.bw.tint_hue, &op.u.bw.tint_sat);
    }
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_grayscale(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_GRAYSCALE);
    op.u.gray = gray_method(I, a, 0);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_desaturate(Interp *I, BiArgs *a)
{
    (void)a;
    AdjOp op = op_new(ADJ_OP_GRAYSCALE);
    op.u.gray = ADJ_GRAY_DESATURATE;
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_sepia(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_SEPIA);
    op.u.sepia = pct(I, a, 0, 0, 100);
    img_adjust(I, &op);
    return val_nil();
}

/* The stops of gradient_map(): [c1, c2, ...] evenly spaced, or
 * [(pos, c), ...] with pos 0..1 non-decreasing. */
static void gradient_stops(Interp *I, BiArgs *a, int i, AdjGradient *g)
{
    ObjList *l = AS_LIST(a->v[i]);
    if (l->len < 2 || l->len > ADJ_GRADIENT_MAX)
        bi_arg_error(I, a, i, "a gradient needs 2..%d colours, got %d", ADJ_GRADIENT_MAX, l->len);
    g->n = l->len;
    for (int k = 0; k < l->len; k++) {
        Value v = l->items[k];
        double pos = (double)k / (l->len - 1);
        if (val_is(v, OBJ_TUPLE) && AS_TUPLE(v)->len == 2) {
            Value p = AS_TUPLE(v)->items[0];
            v = AS_TUPLE(v)->items[1];
            if (p.type != VAL_NUM || !(p.as.num >= 0 && p.as.num <= 1))
                bi_arg_error(I, a, i, "stop %d: the position must be a number 0..1", k + 1);
            pos = p.as.num;
        }
        if (v.type != VAL_COLOR)
            bi_arg_error(I, a, i, "stop %d: colour expected, got %s", k + 1, val_type_name(v));
        if (k > 0 && pos < g->stop[k - 1].pos)
            bi_arg_error(I, a, i, "stop %d: positions must not decrease", k + 1);
        g->stop[k].pos = pos;
        img_color_rgb(I, v.as.color, g->stop[k].rgb);
    }
}

Value img_bi_gradient_map(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_GRADIENT_MAP);
    gradient_stops(I, a, 0, &op.u.gradient);
    img_adjust(I, &op);
    return val_nil();
}

/* duotone(shadows, highlights, midtones:): a 2- or 3-stop gradient map. */
Value img_bi_duotone(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_GRADIENT_MAP);
    AdjGradient *g = &op.u.gradient;
    int ink[3] = {0, 2, 1}, n = a->given[2] ? 3 : 2;
    g->n = n;
    for (int k = 0; k < n; k++) {
        g->stop[k].pos = (double)k / (n - 1);
        img_rgb(I, a, n == 3 ? ink[k] : k, g->stop[k].rgb);
    }
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_false_color(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_FALSE_COLOR);
    AdjPalette *p = &op.u.palette;
    if (val_is(a->v[0], OBJ_LIST)) {
        ObjList *l = AS_LIST(a->v[0]);
        if (l->len < 1 || l->len > 256)
            bi_arg_error(I, a, 0, "a palette has 1..256 colours, got %d", l->len);
        if (a->given[1])
            bi_arg_error(I, a, 1, "colors: goes with a named palette, not a list");
        for (int k = 0; k < l->len; k++) {
            if (l->items[k].type != VAL_COLOR)
                bi_arg_error(I, a, 0, "item %d: colour expected, got %s", k + 1,
                             val_type_name(l->items[k]));
            img_color_rgb(I, l->items[k].as.color, p->rgb[k]);
        }
        p->n = l->len;
    } else {
        int n = img_int_in(I, a, 1, 1, 256);
        if (adj_palette_named(&I->rs, bi_str(a, 0), n, p) != RS_OK)
            bi_arg_error(I, a, 0, "unknown palette \"%s\" (use \"gray\", \"hot\", \"jet\", "
                                  "\"rainbow\" or a list of colours)", bi_str(a, 0));
    }
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_tint(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_TINT);
    img_rgb(I, a, 0, op.u.tint.rgb);
    op.u.tint.amount = pct(I, a, 1, 0, 100);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_colorize(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_HUE_SAT);
    AdjHueSat *h = &op.u.hue_sat;
    adj_hue_sat_defaults(h);
    h->colorize = true;
    h->colorize_hue = img_num_in(I, a, 0, 0, 360);
    h->colorize_sat = pct(I, a, 1, 0, 100);
    h->lightness = pct(I, a, 2, -100, 100);
    img_adjust(I, &op);
    return val_nil();
}

static Value auto_range(Interp *I, BiArgs *a, AdjKind k)
{
    AdjOp op = op_new(k);
    op.u.autolevels.clip_low = op.u.autolevels.clip_high = img_num_in(I, a, 0, 0, 50);
    img_adjust(I, &op);
    return val_nil();
}

Value img_bi_auto_levels(Interp *I, BiArgs *a)
{
    return auto_range(I, a, ADJ_OP_AUTO_LEVELS);
}

Value img_bi_auto_contrast(Interp *I, BiArgs *a)
{
    return auto_range(I, a, ADJ_OP_AUTO_CONTRAST);
}

Value img_bi_equalize(Interp *I, BiArgs *a)
{
    AdjOp op = op_new(ADJ_OP_EQUALIZE);
    op.u.joint = bi_bool(a, 0);
    img_adjust(I, &op);
    return val_nil();
}

/* {====== Histograms ======} */

/* 256 counts as a list of numbers. */
static Value bins_list(Interp *I, const uint64_t *bins)
{
    Value l = val_list(I, 256);
    for (int i = 0; i < 256; i++)
        val_list_push(I, AS_LIST(l), val_num((double)bins[i]));
    return l;
}

/* histogram(img, plot:, w:, h:, log:, channels:): counts, or a plot image.
 * Without an image: the current layer, inside the selection. */
Value img_bi_histogram(Interp *I, BiArgs *a)
{
    static const char *const which[] = {"all", "rgb", "luma"};
    AdjPlotOpts o;
    adj_plot_defaults(&o);
    o.w = img_int_in(I, a, 2, 64, 4096), o.h = img_int_in(I, a, 3, 32, 4096);
    o.log = bi_bool(a, 4);
    int k = img_choice(I, a, 5, "channels", which, 3);
    o.rgb = k != 2, o.luma = k != 1;
    const RsImage *src = a->given[0] ? img_arg(I, a, 0) : img_target(I)->img;
    const RsImage *sel = a->given[0] ? NULL : img_selection(I);
    AdjHistogram h; /* 10 KiB */
    int rc = adj_histogram(&I->rs, src, sel, &h);
    if (rc != RS_OK)
        img_fail(I, rc);
    if (bi_bool(a, 1)) {
        RsImage *im = adj_histogram_plot(&I->rs, &h, &o);
        if (!im)
            img_fail(I, RS_ERR);
        return img_value(I, im);
    }
    static const char *const names[] = {"r", "g", "b", "a", "luma", "count"};
    Value v[6];
    for (int c = 0; c < ADJ_HIST_N; c++)
        v[c] = bins_list(I, h.bin[c]);
    v[5] = val_num((double)h.count);
    return val_record(I, 6, names, v);
}
