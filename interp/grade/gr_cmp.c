/* gr_cmp: `gfxlab compare A B [options]` over runtime/image/compare, and the
 * figures as JSON and as a line of text (see grade.h). */
#include "grade.h"

#include "builtins.h"
#include "codec/load.h"
#include "codec/png_io.h"
#include "gr_json.h"
#include "core/json.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char compare_usage[] =
    "usage: gfxlab compare A B [options]\n"
    "Compares two images (PNG, GIF, JPEG; GIFs frame by frame, with their frame counts\n"
    "and delays). A is the expected picture, B the one to judge.\n"
    "\n"
    "what counts as different:\n"
    "  --threshold T      colour distance (pixelmatch's YIQ, 0..1) beyond which a pixel\n"
    "                     differs (default 0.1; 0: any change)\n"
    "  --shift N          a pixel matches when a pixel within N of it in the other\n"
    "                     image is within the threshold, both ways (default 0, at most 16)\n"
    "  --include-aa       count anti-aliased edge pixels as differing (default: apart)\n"
    "  --region X,Y,W,H   compare only inside this rectangle\n"
    "  --mask FILE        compare only where FILE is neither black nor transparent\n"
    "  --color COLOR      compare only the shapes of this colour (#rrggbb or a BGI name)\n"
    "when they match (all that are given must hold):\n"
    "  --exact            every pixel identical\n"
    "  --max-diff N       at most N differing pixels (default 0 when no other limit\n"
    "                     is given)\n"
    "  --max-diff-ratio R at most this fraction of the pixels differing\n"
    "  --max-mae X        mean absolute error over R, G, B (0..255) at most X\n"
    "  --min-psnr DB      PSNR at least DB\n"
    "  --min-ssim S       mean SSIM at least S\n"
    "  --no-delays        GIFs: frame delays may differ\n"
    "output:\n"
    "  --diff FILE        write the difference image (PNG): differing pixels red,\n"
    "                     anti-aliased ones yellow, the rest a faded copy of A\n"
    "  --json             every figure as JSON on standard output\n"
    "  -q, --quiet        print nothing\n"
    "\n"
    "exit status: 0 match, 1 differ, 2 a file cannot be read or the sizes differ,\n"
    "64 usage error.\n";

/* {====== Figures ======} */

static void key(FILE *f, const char *k, bool *first)
{
    fprintf(f, "%s\"%s\": ", *first ? "" : ", ", k);
    *first = false;
}

static void num_field(FILE *f, const char *k, double x, bool *first)
{
    key(f, k, first);
    gj_write_num(f, x, false);
}

void gr_cmp_json(FILE *f, const CmpAnim *an, const CmpLimits *l)
{
    const CmpResult *t = &an->total;
    bool first = true;
    fputc('{', f);
    if (l) {
        char why[160];
        bool ok = cmp_passes(an, l, why, sizeof why);
        key(f, "match", &first);
        fputs(ok ? "true" : "false", f);
        key(f, "why", &first);
        if (ok)
            fputs("null", f);
        else
            json_write_str(f, why);
    }
    key(f, "same_size", &first);
    fputs(an->same_size ? "true" : "false", f);
    key(f, "exact", &first);
    fputs(t->exact ? "true" : "false", f);
    fprintf(f, ", \"size_a\": [%d, %d], \"size_b\": [%d, %d]", an->wa, an->ha, an->wb, an->hb);
    num_field(f, "frames_a", an->frames_a, &first);
    num_field(f, "frames_b", an->frames_b, &first);
    num_field(f, "delays_differ", an->delays_differ, &first);
    num_field(f, "frames_differ", an->frames_differ, &first);
    num_field(f, "first_bad_frame", an->first_bad >= 0 ? an->first_bad : NAN, &first);
    num_field(f, "pixels", (double)t->pixels, &first);
    num_field(f, "changed", (double)t->changed, &first);
    num_field(f, "differing", (double)t->differing, &first);
    num_field(f, "antialiased", (double)t->antialiased, &first);
    num_field(f, "shifted", (double)t->shifted, &first);
    num_field(f, "ratio", t->pixels ? (double)t->differing / (double)t->pixels : 0, &first);
    fputs(", \"mae\": [", f);
    for (int k = 0; k < 4; k++) {
        fputs(k ? ", " : "", f);
        gj_write_num(f, t->mae[k], false);
    }
    fputc(']', f);
    num_field(f, "mae_rgb", t->mae_rgb, &first);
    num_field(f, "max_delta", t->max_delta, &first);
    num_field(f, "mse", t->mse, &first);
    num_field(f, "psnr", t->psnr, &first);
    num_field(f, "ssim", t->ssim, &first);
    num_field(f, "ssim_min", t->ssim_min, &first);
    key(f, "bbox", &first);
    if (t->bw > 0)
        fprintf(f, "{\"x\": %d, \"y\": %d, \"w\": %d, \"h\": %d}", t->bx, t->by, t->bw, t->bh);
    else
        fputs("null", f);
    fputc('}', f);
}

void gr_cmp_summary(char *buf, size_t cap, const CmpAnim *an)
{
    const CmpResult *t = &an->total;
    if (!an->same_size) {
        snprintf(buf, cap, "the size is %dx%d instead of %dx%d", an->wb, an->hb, an->wa, an->ha);
        return;
    }
    char frames[96] = "";
    if (an->frames_a > 1 || an->frames_b > 1)
        snprintf(frames, sizeof frames, "; %d frames (expected %d), %d delays differ",
                 an->frames_b, an->frames_a, an->delays_differ);
    if (t->exact) {
        snprintf(buf, cap, "identical (%lld pixels)%s", (long long)t->pixels, frames);
        return;
    }
    char bbox[64] = "";
    if (t->bw > 0)
        snprintf(bbox, sizeof bbox, " in %dx%d at (%d, %d)", t->bw, t->bh, t->bx, t->by);
    char psnr[32];
    if (isinf(t->psnr))
        snprintf(psnr, sizeof psnr, "inf");
    else
        snprintf(psnr, sizeof psnr, "%.2f dB", t->psnr);
    snprintf(buf, cap,
             "%lld of %lld pixels differ (%.3g%%)%s, %lld anti-aliased, %lld within the shift, "
             "%lld changed; MAE %.3g, PSNR %s, SSIM %.4f (least %.4f)%s",
             (long long)t->differing, (long long)t->pixels,
             t->pixels ? 100.0 * (double)t->differing / (double)t->pixels : 0.0, bbox,
             (long long)t->antialiased, (long long)t->shifted, (long long)t->changed, t->mae_rgb,
             psnr, t->ssim, t->ssim_min, frames);
}

/* {====== Options ======} */

typedef struct CmpCli {
    const char *a, *b, *mask_path, *diff_path;
    CmpOpts o;
    CmpLimits l;
    bool json, quiet;
} CmpCli;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "gfxlab compare: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(try 'gfxlab compare --help')\n");
    return 64;
}

static bool number(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double d = s ? strtod(s, &end) : NAN;
    if (!s || end == s || *end || errno || !(d >= lo && d <= hi))
        return false;
    *out = d;
    return true;
}

static int hexval(char c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
         : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

/* #rgb, #rrggbb, #rrggbbaa, or a colour constant's name (RED, YELLOW, ...). */
static bool parse_color(const char *s, uint8_t out[4])
{
    size_t n = strlen(s);
    if (s[0] == '#' && (n == 4 || n == 7 || n == 9)) {
        int d[8];
        for (size_t i = 1; i < n; i++)
            if ((d[i - 1] = hexval(s[i])) < 0)
                return false;
        if (n == 4) {
            for (int k = 0; k < 3; k++)
                out[k] = (uint8_t)(d[k] * 17);
            out[3] = 255;
        } else {
            for (int k = 0; k < 4; k++)
                out[k] = k < (int)(n - 1) / 2 ? (uint8_t)(d[2 * k] * 16 + d[2 * k + 1]) : 255;
        }
        return true;
    }
    Interp *I = interp_new(NULL);
    const BiConst *c = I ? bi_lookup_const(I, s) : NULL;
    bool ok = c && c->value.type == VAL_COLOR;
    if (ok) {
        Color col = c->value.as.color;
        out[0] = col.r, out[1] = col.g, out[2] = col.b, out[3] = col.a;
    }
    if (I)
        interp_free(I);
    return ok;
}

static bool parse_region(const char *s, CmpOpts *o)
{
    double v[4];
    char *end;
    const char *p = s;
    for (int k = 0; k < 4; k++) {
        v[k] = strtod(p, &end);
        if (end == p || (k < 3 && *end != ',') || (k == 3 && *end))
            return false;
        p = end + 1;
    }
    if (!(fabs(v[0]) < 1e9 && fabs(v[1]) < 1e9 && v[2] >= 1 && v[2] < 1e9 && v[3] >= 1 &&
          v[3] < 1e9))
        return false;
    o->has_region = true;
    o->rx = (int)v[0], o->ry = (int)v[1], o->rw = (int)v[2], o->rh = (int)v[3];
    return true;
}

/* An option with a value. Returns 0, or 64 after saying why. */
static int value_option(CmpCli *c, const char *opt, const char *v)
{
    double d;
    if (!v)
        return usage_error("option %s needs a value", opt);
    if (strcmp(opt, "--threshold") == 0 && number(v, 0, 1, &d))
        c->o.threshold = d;
    else if (strcmp(opt, "--shift") == 0 && number(v, 0, CMP_MAX_SHIFT, &d) && d == floor(d))
        c->o.shift = (int)d;
    else if (strcmp(opt, "--region") == 0 && parse_region(v, &c->o))
        ;
    else if (strcmp(opt, "--mask") == 0)
        c->mask_path = v;
    else if (strcmp(opt, "--color") == 0 && parse_color(v, c->o.color))
        c->o.has_color = true;
    else if (strcmp(opt, "--max-diff") == 0 && number(v, 0, 1e15, &d))
        c->l.max_diff = (int64_t)d;
    else if (strcmp(opt, "--max-diff-ratio") == 0 && number(v, 0, 1, &d))
        c->l.max_diff_ratio = d;
    else if (strcmp(opt, "--max-mae") == 0 && number(v, 0, 255, &d))
        c->l.max_mae = d;
    else if (strcmp(opt, "--min-psnr") == 0 && number(v, 0, 1e9, &d))
        c->l.min_psnr = d;
    else if (strcmp(opt, "--min-ssim") == 0 && number(v, -1, 1, &d))
        c->l.min_ssim = d;
    else if (strcmp(opt, "--diff") == 0)
        c->diff_path = v;
    else
        return usage_error(strncmp(opt, "--", 2) == 0 && strchr("tsrmcd", opt[2])
                               ? "bad value for option %s"
                               : "unknown option '%s'",
                           opt);
    return 0;
}

static int flag_option(CmpCli *c, const char *a, bool *handled)
{
    *handled = true;
    if (strcmp(a, "--include-aa") == 0)
        c->o.include_aa = true;
    else if (strcmp(a, "--exact") == 0)
        c->l.exact = true;
    else if (strcmp(a, "--no-delays") == 0)
        c->l.delays = false;
    else if (strcmp(a, "--json") == 0)
        c->json = true;
    else if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0)
        c->quiet = true;
    else
        *handled = false;
    return 0;
}

static const char *const value_options[] = {
    "--threshold", "--shift", "--region", "--mask", "--color", "--max-diff",
    "--max-diff-ratio", "--max-mae", "--min-psnr", "--min-ssim", "--diff", NULL};

static bool takes_value(const char *a)
{
    for (int i = 0; value_options[i]; i++)
        if (strcmp(a, value_options[i]) == 0)
            return true;
    return false;
}

static int parse_cli(CmpCli *c, int argc, char **argv)
{
    memset(c, 0, sizeof *c);
    cmp_opts_init(&c->o);
    cmp_limits_init(&c->l);
    bool max_diff_given = false;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        bool handled;
        flag_option(c, a, &handled);
        if (handled)
            continue;
        if (takes_value(a)) {
            max_diff_given = max_diff_given || strcmp(a, "--max-diff") == 0;
            int rc = value_option(c, a, i + 1 < argc ? argv[i + 1] : NULL);
            if (rc)
                return rc;
            i++;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!c->a) {
            c->a = a;
        } else if (!c->b) {
            c->b = a;
        } else {
            return usage_error("give two images, not more ('%s')", a);
        }
    }
    if (!c->b)
        return usage_error("give two images to compare%s", "");
    /* no differing pixel is the verdict only when no other limit is given */
    if (!max_diff_given && (c->l.exact || c->l.max_diff_ratio >= 0 || c->l.max_mae >= 0 ||
                            c->l.min_psnr >= 0 || c->l.min_ssim >= 0))
        c->l.max_diff = -1;
    return 0;
}

/* {====== Running ======} */

static int write_diff(RsCtx *ctx, const CmpCli *c, const CmpAnim *an)
{
    if (!c->diff_path || !an->total.diff)
        return 0;
    PngSaveOpts po = {PNG_AUTO, -1};
    if (png_save(ctx, c->diff_path, an->total.diff, &po) != RS_OK) {
        fprintf(stderr, "gfxlab compare: %s\n", ctx->err);
        return 74;
    }
    return 0;
}

static void report(const CmpCli *c, const CmpAnim *an, bool ok)
{
    if (c->json) {
        fputs("{\"a\": ", stdout);
        json_write_str(stdout, c->a);
        fputs(", \"b\": ", stdout);
        json_write_str(stdout, c->b);
        fputs(", \"figures\": ", stdout);
        gr_cmp_json(stdout, an, &c->l);
        fputs("}\n", stdout);
        return;
    }
    if (c->quiet)
        return;
    char line[512], why[160];
    gr_cmp_summary(line, sizeof line, an);
    if (ok) {
        printf("match: %s\n", line);
        return;
    }
    cmp_passes(an, &c->l, why, sizeof why);
    if (an->same_size)
        printf("differ: %s: %s\n", why, line);
    else
        printf("differ: %s\n", line);
}

int gr_compare_main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(compare_usage, stdout);
            return 0;
        }
    CmpCli c;
    int rc = parse_cli(&c, argc, argv);
    if (rc)
        return rc;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage *mask = NULL;
    if (c.mask_path && !(mask = img_load_file(&ctx, c.mask_path, NULL))) {
        fprintf(stderr, "gfxlab compare: %s\n", ctx.err);
        return 2;
    }
    c.o.mask = mask;
    c.o.want_ssim = true;
    c.o.want_diff = c.diff_path != NULL;
    CmpAnim an;
    rc = cmp_files(&ctx, c.a, c.b, &c.o, &an);
    rs_image_free(&ctx, mask);
    if (rc != RS_OK) {
        fprintf(stderr, "gfxlab compare: %s\n", ctx.err);
        return 2;
    }
    bool ok = cmp_passes(&an, &c.l, NULL, 0);
    report(&c, &an, ok);
    rc = write_diff(&ctx, &c, &an);
    cmp_anim_free(&ctx, &an);
    if (rc)
        return rc;
    return !an.same_size ? 2 : ok ? 0 : 1;
}
