/* bi_anim_out: the ways an animation leaves the program — the GIF side of
 * save() (the recording replayed through the streaming encoder, or the
 * canvas as a still GIF), PNG sequences, contact sheets, the implicit
 * NAME.gif — and the onion-skin view of one frame for --frame N. */
#include "bi_anim.h"

#include "bgi/font8x8.h"
#include "anim/frames.h"
#include "codec/gif_enc.h"
#include "codec/png_io.h"
#include "codec/quantize.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* {====== Frame sources ======} */

/* Frames to encode: the recording, or one still image. */
typedef struct FrameSrc {
    AnimRec *rec;           /* NULL for a still */
    const RsImage *still;
    AnimReplay rp;
    int w, h, count;
} FrameSrc;

static void src_init(FrameSrc *s, AnimRec *rec, const RsImage *still)
{
    memset(s, 0, sizeof *s);
    s->rec = rec;
    s->still = still;
    s->w = rec ? rec->w : still->w;
    s->h = rec ? rec->h : still->h;
    s->count = rec ? rec->count : 1;
}

static int src_begin(RsCtx *ctx, FrameSrc *s)
{
    return s->rec ? anim_replay_begin(ctx, s->rec, &s->rp) : RS_OK;
}

/* Frame k: its pixels, delay and changed rectangle (r: x, y, w, h). */
static int src_next(RsCtx *ctx, FrameSrc *s, int k, const RsImage **im, int *delay, int r[4])
{
    if (!s->rec) {
        *im = s->still, *delay = 0;
        r[0] = r[1] = 0, r[2] = s->w, r[3] = s->h;
        return RS_OK;
    }
    (void)k;
    int rc = anim_replay_next(ctx, &s->rp);
    *im = s->rp.cur, *delay = s->rp.delay;
    r[0] = s->rp.x, r[1] = s->rp.y, r[2] = s->rp.w, r[3] = s->rp.h;
    return rc;
}

static void src_end(RsCtx *ctx, FrameSrc *s)
{
    if (s->rec)
        anim_replay_end(ctx, &s->rp);
}

/* {====== GIF ======} */

typedef struct GifOut {
    int loop;        /* gif_enc: 0 forever, N >= 1 plays, -1 no loop extension */
    int colors;      /* 2..256: reduce to this many (transparent entry included); 0: exact
                        when every colour fits */
    QzDither dither;
    int delay;       /* every frame's delay in cs, or -1: as recorded */
} GifOut;

/* A palette of o->colors entries for every frame of s (each frame counted
 * where it changed, the first one whole). */
static int palette_for(RsCtx *ctx, FrameSrc *s, int colors, QzPalette *pal)
{
    QzHist *h = qz_hist_new(ctx);
    if (!h)
        return RS_ERR;
    int rc = src_begin(ctx, s);
    for (int k = 0; rc == RS_OK && k < s->count; k++) {
        const RsImage *im;
        int delay, r[4];
        rc = src_next(ctx, s, k, &im, &delay, r);
        if (rc != RS_OK || r[2] == 0)
            continue;
        RsImage *v = rs_image_view(ctx, im, r[0], r[1], r[2], r[3]);
        rc = v ? qz_hist_add(ctx, h, v) : RS_ERR;
        rs_image_free(ctx, v);
    }
    src_end(ctx, s);
    if (rc == RS_OK)
        rc = qz_palette_reserve(ctx, h, colors, pal);
    qz_hist_free(ctx, h);
    return rc;
}

/* Encode every frame of s to path; *bytes gets the file's size. */
static int write_gif(RsCtx *ctx, FrameSrc *s, const char *path, const GifOut *o, long *bytes)
{
    GifEncStats st;
    QzPalette pal;
    GifEncOpts opts = {.loop = o->loop, .dither = o->dither, .stats = &st};
    if (o->colors) {
        int rc = palette_for(ctx, s, o->colors, &pal);
        if (rc != RS_OK)
            return rc;
        opts.palette = GIF_PAL_SHARED;
        opts.shared = &pal;
        opts.colors = o->colors;
    }
    GifEnc *e = gif_enc_open(ctx, path, s->w, s->h, &opts);
    if (!e)
        return RS_ERR;
    int rc = src_begin(ctx, s);
    for (int k = 0; rc == RS_OK && k < s->count; k++) {
        const RsImage *im;
        int delay, r[4];
        rc = src_next(ctx, s, k, &im, &delay, r);
        if (rc == RS_OK)
            rc = gif_enc_add_frame(e, im, o->delay >= 0 ? o->delay : delay);
    }
    src_end(ctx, s);
    if (rc != RS_OK) {
        gif_enc_abort(e);
        return rc;
    }
    rc = gif_enc_close(e);
    *bytes = st.bytes;
    return rc;
}

/* One max_kb try with c colours (0: as asked, exact when the colours fit):
 * encoded without keeping the file, to learn its size. *fits says whether
 * it is within limit. */
static int try_colors(RsCtx *ctx, FrameSrc *s, const char *path, GifOut *o, int c,
                      double limit, bool *fits, long *bytes)
{
    bool keep = ctx->files->discard;
    ctx->files->discard = true;
    o->colors = c;
    int rc = write_gif(ctx, s, path, o, bytes);
    ctx->files->discard = keep;
    *fits = rc == RS_OK && *bytes <= limit;
    return rc;
}

/* max_kb: the most colours whose GIF fits — first as asked, then halving
 * the count until it fits, then narrowing the gap (to 1/8) — and then that
 * one written. Needs the context's file policy (ctx->files). */
static int write_gif_max(RsCtx *ctx, FrameSrc *s, const char *path, GifOut *o, double max_kb,
                         long *bytes)
{
    double limit = max_kb * 1024;
    bool fits;
    long b;
    int asked = o->colors, fail = o->colors ? o->colors : 256, fit = -1;
    int rc = try_colors(ctx, s, path, o, asked, limit, &fits, &b);
    if (rc == RS_OK && fits)
        fit = asked;
    for (int c = fail / 2; rc == RS_OK && fit < 0 && c >= 2; c /= 2) {
        rc = try_colors(ctx, s, path, o, c, limit, &fits, &b);
        if (fits)
            fit = c;
        else
            fail = c;
    }
    while (rc == RS_OK && fit > 0 && fail - fit > 1 + fit / 8) {
        int c = (fit + fail) / 2;
        rc = try_colors(ctx, s, path, o, c, limit, &fits, &b);
        if (fits)
            fit = c;
        else
            fail = c;
    }
    if (rc == RS_OK && fit < 0)
        return rs_fail(ctx, "cannot write '%s' within max_kb %g: even 2 colours make it larger",
                       path, max_kb);
    if (rc == RS_OK) {
        o->colors = fit;
        rc = write_gif(ctx, s, path, o, bytes);
    }
    return rc;
}

static QzDither dither_arg(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    if (v.type == VAL_NIL || v.type == VAL_BOOL)
        return val_truthy(v) ? QZ_DITHER_FS : QZ_DITHER_NONE;
    QzDither d = QZ_DITHER_NONE;
    if (!val_is(v, OBJ_STR))
        bi_arg_error(I, a, i, "dither must be true, false or a name (\"fs\", \"ordered\", "
                     "\"none\"), got %s", val_type_name(v));
    if (qz_dither_parse(&I->rs, AS_STR(v)->chars, &d) != RS_OK)
        bi_arg_error(I, a, i, "%s", I->rs.err);
    return d;
}

static int loop_arg(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    if (v.type == VAL_NIL)
        return 0;
    if (v.type == VAL_BOOL)
        return v.as.b ? 0 : -1;
    double n = v.as.num;
    if (!(n >= 0 && n <= 65536 && n == floor(n)))
        bi_arg_error(I, a, i, "loop must be true (forever), false (once) or a number of plays "
                     "from 1 to 65536 (0 also means forever), got %g", n);
    return n == 1 ? -1 : (int)n;
}

/* save()'s options for a GIF (arguments 1..7 of save). */
static void gif_options(Interp *I, BiArgs *a, GifOut *o, double *max_kb)
{
    memset(o, 0, sizeof *o);
    o->delay = -1;
    if (a->given[1]) {
        int c = bi_int(I, a, 1);
        if (c < 2 || c > 256)
            bi_arg_error(I, a, 1, "colors must be from 2 to 256 for a GIF, got %d", c);
        o->colors = c;
    }
    o->dither = dither_arg(I, a, 2);
    *max_kb = 0;
    if (a->given[4]) {
        *max_kb = bi_num(a, 4);
        if (!(*max_kb > 0 && isfinite(*max_kb)))
            bi_arg_error(I, a, 4, "max_kb must be a size in KB above 0, got %g", *max_kb);
    }
    o->loop = loop_arg(I, a, 6);
    if (a->given[7]) {
        double d = bi_num(a, 7);
        if (!(d >= 0 && d <= 65535 && d == floor(d)))
            bi_arg_error(I, a, 7, "delay must be a whole number of hundredths of a second from "
                         "0 to 65535, got %g", d);
        o->delay = (int)d;
    }
}

_Noreturn static void out_fail(Interp *I, const Ast *at, const char *what, int rc)
{
    if (rc == RS_STOP || I->rs.stopped)
        interp_rs_fail(I, RS_STOP);
    interp_raise(I, 74, at, "%s: %s", what, I->rs.err);
}

/* The canvas (or one layer of it) as a still image, for a GIF without a
 * timeline. */
static RsImage *still_image(Interp *I, BiArgs *a)
{
    ImgDoc *d = interp_doc(I);
    RsImage *im;
    if (a->given[5]) {
        int i = img_doc_find(d, bi_str(a, 5));
        if (i < 0)
            bi_arg_error(I, a, 5, "no layer called '%s'", bi_str(a, 5));
        im = img_doc_render_layer(&I->rs, d, i);
    } else {
        im = img_doc_composite(&I->rs, d);
    }
    if (!im)
        interp_rs_fail(I, RS_ERR);
    return im;
}

static void still_free(Interp *I, void *p)
{
    rs_image_free(&I->rs, p);
}

/* The animation save() writes: frames not saved yet; or, once saved, the
 * same animation again while the canvas still shows its last frame (so
 * variants can be saved one after another); else NULL (a still GIF). */
static AnimRec *animation_to_save(Interp *I, AnimRec *r)
{
    if (r->count == 0)
        return NULL;
    if (!r->saved)
        return r;
    if (!interp_doc_peek(I) || I->doc->w != r->w || I->doc->h != r->h || !r->prev)
        return NULL;
    RsImage *im = img_doc_composite(&I->rs, I->doc);
    if (!im)
        interp_rs_fail(I, RS_ERR);
    bool same = rs_image_equal(im, r->prev);
    rs_image_free(&I->rs, im);
    return same ? r : NULL;
}

void bi_anim_save_gif(Interp *I, BiArgs *a, const char *path)
{
    BiAnim *A = bi_anim(I);
    if (A->running)
        bi_error(I, "a GIF cannot be saved inside frames() { } while its frames are being "
                 "recorded; save it after the timeline");
    GifOut o;
    double max_kb;
    gif_options(I, a, &o, &max_kb);
    if (A->only_frame >= 0)
        return; /* --frame N: the one frame is the output */
    AnimRec *rec = animation_to_save(I, &A->rec);
    if (rec && a->given[5])
        bi_arg_error(I, a, 5, "an animation is saved whole; layer: works for a still image");
    if (!rec && (a->given[6] || a->given[7]))
        bi_arg_error(I, a, a->given[6] ? 6 : 7, "loop and delay need an animation, and no "
                     "frames() timeline has run");
    RsImage *still = rec ? NULL : still_image(I, a);
    if (still)
        interp_hold(I, still, still_free);
    FrameSrc s;
    src_init(&s, rec, still);
    long bytes = 0;
    int rc = max_kb > 0 ? write_gif_max(&I->rs, &s, path, &o, max_kb, &bytes)
                        : write_gif(&I->rs, &s, path, &o, &bytes);
    if (still) {
        interp_release(I);
        rs_image_free(&I->rs, still);
    }
    if (rc != RS_OK)
        out_fail(I, a->node[0], "save", rc);
    if (rec)
        rec->saved = true;
}

int bi_anim_save_implicit(Interp *I, const char *path)
{
    AnimRec *rec = &bi_anim(I)->rec;
    if (rec->count == 0)
        return rs_fail(&I->rs, "no frames have been recorded");
    GifOut o = {.loop = 0, .delay = -1};
    FrameSrc s;
    src_init(&s, rec, NULL);
    long bytes;
    int rc = write_gif(&I->rs, &s, path, &o, &bytes);
    if (rc == RS_OK)
        rec->saved = true;
    return rc;
}

/* {====== PNG sequence and contact sheet ======} */

/* The recording, for the builtins that write it; NULL in --frame mode. */
static AnimRec *recording_for(Interp *I)
{
    BiAnim *A = bi_anim(I);
    if (A->running)
        bi_error(I, "the animation is still being recorded: call this after frames() { }");
    if (A->only_frame >= 0)
        return NULL;
    if (A->rec.count == 0)
        bi_error(I, "no frames have been recorded (run a frames() { } timeline first)");
    return &A->rec;
}

static int write_sequence(RsCtx *ctx, AnimRec *rec, FramesSeq *seq)
{
    AnimReplay rp;
    int rc = anim_replay_begin(ctx, rec, &rp);
    for (int k = 0; rc == RS_OK && k < rec->count; k++) {
        rc = anim_replay_next(ctx, &rp);
        if (rc == RS_OK)
            rc = frames_seq_add(ctx, seq, rp.cur);
    }
    anim_replay_end(ctx, &rp);
    return rc;
}

Value bi_anim_save_frames(Interp *I, BiArgs *a)
{
    const char *dir = bi_str(a, 0), *stem = bi_str(a, 1);
    int digits = bi_int(I, a, 2);
    if (!dir[0])
        bi_arg_error(I, a, 0, "directory name must not be empty");
    bi_path_arg(I, a, 0, "create folder");
    if (!stem[0] || strchr(stem, '/'))
        bi_arg_error(I, a, 1, "stem must be a file name without '/', got \"%s\"", stem);
    if (digits < 1 || digits > 9)
        bi_arg_error(I, a, 2, "digits must be from 1 to 9, got %d", digits);
    AnimRec *rec = recording_for(I);
    if (!rec)
        return val_num(0);
    FramesSeq seq = {.dir = dir, .stem = stem, .digits = digits};
    int rc = rs_make_dirs(&I->rs, dir);
    if (rc == RS_OK)
        rc = write_sequence(&I->rs, rec, &seq);
    if (rc != RS_OK)
        out_fail(I, a->node[0], "save_frames", rc);
    rec->saved = true;
    I->saved = true;
    I->nsaved += seq.next;
    return val_num(seq.next);
}

/* Frame number k in white on a black box at the cell's top-left corner. */
static void sheet_label(FramesSheet *sh, int cell, int k)
{
    int x, y;
    frames_sheet_cell(sh, cell, &x, &y);
    char num[16];
    int len = snprintf(num, sizeof num, "%d", k);
    if (sh->cell_w < 8 * len + 4 || sh->cell_h < 12)
        return;
    RsPalette pal;
    rs_palette_default(&pal);
    RsCanvas c;
    rs_canvas_init(&c, sh->img, NULL, 0, &pal);
    static const uint8_t black[4] = {0, 0, 0, 255}, white[4] = {255, 255, 255, 255};
    RsPaint bg = rs_paint_rgba(black, RS_OP_COPY), fg = rs_paint_rgba(white, RS_OP_COPY);
    for (int v = 0; v < 12; v++)
        rs_span(&c, x, x + 8 * len + 3, y + v, &bg);
    font8x8_draw(&c, &fg, x + 2, y + 2, num, 8, 8, false);
}

typedef struct SheetOpts {
    int cols, gap, every;
    double scale;
    uint8_t bg[4];
    bool labels;
} SheetOpts;

static int write_sheet(RsCtx *ctx, AnimRec *rec, const char *path, const SheetOpts *o)
{
    FramesSheet sh;
    int n = (rec->count + o->every - 1) / o->every;
    int rc = frames_sheet_init(ctx, &sh, rec->w, rec->h, n, o->cols, o->scale, o->gap, o->bg);
    if (rc != RS_OK)
        return rc;
    AnimReplay rp;
    rc = anim_replay_begin(ctx, rec, &rp);
    for (int k = 0; rc == RS_OK && k < rec->count; k++) {
        rc = anim_replay_next(ctx, &rp);
        if (rc != RS_OK || k % o->every)
            continue;
        rc = frames_sheet_add(ctx, &sh, rp.cur);
        if (rc == RS_OK && o->labels)
            sheet_label(&sh, sh.count - 1, k);
    }
    anim_replay_end(ctx, &rp);
    if (rc == RS_OK)
        rc = png_save(ctx, path, sh.img, NULL);
    frames_sheet_free(ctx, &sh);
    return rc;
}

static void sheet_options(Interp *I, BiArgs *a, const AnimRec *rec, SheetOpts *o)
{
    o->cols = bi_int(I, a, 1);
    o->gap = bi_int(I, a, 3);
    o->every = bi_int(I, a, 6);
    o->labels = bi_bool(a, 5);
    if (o->cols < 0 || o->cols > 1000)
        bi_arg_error(I, a, 1, "cols must be from 0 (a square grid) to 1000, got %d", o->cols);
    if (o->gap < 0 || o->gap > 1000)
        bi_arg_error(I, a, 3, "gap must be from 0 to 1000 pixels, got %d", o->gap);
    if (o->every < 1)
        bi_arg_error(I, a, 6, "every must be at least 1, got %d", o->every);
    Color c = bi_color(a, 4);
    o->bg[0] = c.r, o->bg[1] = c.g, o->bg[2] = c.b, o->bg[3] = c.a;
    if (a->given[2]) {
        o->scale = bi_num(a, 2);
        if (!(o->scale > 0 && o->scale <= 16))
            bi_arg_error(I, a, 2, "scale must be above 0 and at most 16, got %g", o->scale);
        return;
    }
    /* by default the sheet is at most about 1600 pixels wide, never enlarged */
    int n = rec ? (rec->count + o->every - 1) / o->every : 1, cols = o->cols;
    if (cols == 0)
        while ((long)cols * cols < n)
            cols++;
    cols = cols > n ? n : cols;
    double w = rec ? rec->w : 1;
    o->scale = fmin(1.0, 1600.0 / (cols * w));
}

Value bi_anim_contact_sheet(Interp *I, BiArgs *a)
{
    const char *path = bi_path_arg(I, a, 0, "write");
    size_t len = strlen(path);
    if (len < 5 || strcasecmp(path + len - 4, ".png") != 0)
        bi_arg_error(I, a, 0, "a contact sheet is a PNG: the name must end in .png, got \"%s\"",
                     path);
    AnimRec *rec = recording_for(I);
    SheetOpts o;
    sheet_options(I, a, rec, &o);
    if (!rec)
        return val_nil();
    int rc = write_sheet(&I->rs, rec, path, &o);
    if (rc != RS_OK)
        out_fail(I, a->node[0], "contact_sheet", rc);
    rec->saved = true;
    I->saved = true;
    I->nsaved++;
    return val_nil();
}

/* {====== Onion skin ======} */

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

/* The colour im shows most (as a 32-bit RGBA word). */
static int mode_color(RsCtx *ctx, const RsImage *im, uint32_t *out)
{
    size_t n = (size_t)im->w * im->h;
    uint32_t *px = rs_malloc(ctx, n * 4);
    if (!px)
        return RS_ERR;
    for (int y = 0; y < im->h; y++)
        memcpy(px + (size_t)y * im->w, rs_px(im, 0, y), (size_t)im->w * 4);
    qsort(px, n, 4, cmp_u32);
    size_t best = 0, run = 0;
    *out = px[0];
    for (size_t i = 0; i < n; i++) {
        run = i && px[i] == px[i - 1] ? run + 1 : 1;
        if (run > best)
            best = run, *out = px[i];
    }
    rs_free(ctx, px);
    return RS_OK;
}

static uint32_t word_at(const RsImage *im, int x, int y)
{
    uint32_t w;
    memcpy(&w, rs_px(im, x, y), 4);
    return w;
}

/* The background at (x, y): the value most of the frames have there (a
 * moving drawing covers a pixel in few frames: temporal background
 * estimation); without a single most common value, the frame's own most
 * common colour. */
static uint32_t pixel_background(const RsImage *const *win, int n, int x, int y, uint32_t mode)
{
    uint32_t best = mode;
    int top = 1;
    bool tie = false;
    for (int i = 0; i < n; i++) {
        uint32_t v = word_at(win[i], x, y);
        int c = 0;
        for (int j = 0; j < n; j++)
            c += word_at(win[j], x, y) == v;
        if (c > top)
            top = c, best = v, tie = false;
        else if (c == top && v != best)
            tie = true;
    }
    return tie || top == 1 ? mode : best;
}

/* out = mix(out, tinted ghost, w) where the ghost is not background. */
static void blend_pixel(uint8_t *o, const uint8_t *g, double w, const uint8_t *tint)
{
    for (int i = 0; i < 4; i++) {
        double gv = tint && i < 3 ? (g[i] + tint[i]) / 2.0 : g[i];
        o[i] = (uint8_t)floor(o[i] + (gv - o[i]) * w + 0.5);
    }
}

typedef struct Onion {
    const RsImage *win[2 * ANIM_MAX_ONION + 1]; /* every frame that votes */
    int nwin;
    const RsImage *ghost[2 * ANIM_MAX_ONION];  /* drawn, farthest first */
    double weight[2 * ANIM_MAX_ONION];
    const uint8_t *tint[2 * ANIM_MAX_ONION];
    int nghost;
} Onion;

static void onion_plan(Onion *on, const RsImage *cur, RsImage *const *before, int nb, int nall,
                       RsImage *const *after, int na, bool tint)
{
    static const uint8_t red[3] = {255, 48, 48}, blue[3] = {48, 96, 255};
    memset(on, 0, sizeof *on);
    on->win[on->nwin++] = cur;
    for (int i = 0; i < nall; i++)
        if (before[i]->w == cur->w && before[i]->h == cur->h)
            on->win[on->nwin++] = before[i];
    for (int i = 0; i < na; i++)
        if (after[i]->w == cur->w && after[i]->h == cur->h)
            on->win[on->nwin++] = after[i];
    int far = nb > na ? nb : na;
    for (int d = far; d >= 1; d--) { /* farthest first: the nearest lie on top */
        const RsImage *g[2] = {d <= nb ? before[d - 1] : NULL, d <= na ? after[d - 1] : NULL};
        int side[2] = {nb, na};
        for (int s = 0; s < 2; s++) {
            if (!g[s] || g[s]->w != cur->w || g[s]->h != cur->h)
                continue;
            on->ghost[on->nghost] = g[s];
            on->weight[on->nghost] = 0.5 * (side[s] - d + 1) / side[s];
            on->tint[on->nghost++] = tint ? (s == 0 ? red : blue) : NULL;
        }
    }
}

RsImage *anim_onion_compose(RsCtx *ctx, const RsImage *cur, RsImage *const *before, int nb,
                            int nall, RsImage *const *after, int na, bool tint)
{
    RsImage *out = rs_image_clone(ctx, cur);
    if (!out || nb + na == 0)
        return out;
    uint32_t mode;
    if (mode_color(ctx, cur, &mode) != RS_OK) {
        rs_image_free(ctx, out);
        return NULL;
    }
    Onion on;
    onion_plan(&on, cur, before, nb, nall < nb ? nb : nall, after, na, tint);
    for (int y = 0; y < cur->h; y++)
        for (int x = 0; x < cur->w; x++) {
            uint32_t bg = pixel_background(on.win, on.nwin, x, y, mode);
            if (word_at(cur, x, y) != bg)
                continue; /* the current frame's own drawing */
            for (int k = 0; k < on.nghost; k++)
                if (word_at(on.ghost[k], x, y) != bg)
                    blend_pixel(rs_px(out, x, y), rs_px(on.ghost[k], x, y), on.weight[k],
                                on.tint[k]);
        }
    return out;
}
