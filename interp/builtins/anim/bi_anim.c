/* bi_anim: timelines. frames(n) { ... } runs its block once per frame with
 * the globals t, frame and frames set, and records each finished frame (see
 * bi_anim.h for the recording); frame_delay() and onion() adjust it; the
 * --frame N mode renders one frame for authoring. Also the domain's state,
 * its GC hooks and its table. The other builtins are in bi_anim_*.c. */
#include "bi_anim.h"

#include "eval.h"
#include "codec/png_io.h"
#include "resolve.h"

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>

/* {====== State ======} */

BiAnim *bi_anim(Interp *I)
{
    return I->anim;
}

int bi_anim_init(Interp *I)
{
    BiAnim *A = rs_calloc(&I->rs, 1, sizeof *A);
    if (!A)
        return 1;
    I->anim = A;
    A->only_frame = -1;
    A->onion.tint = true;
    A->frames_fn = val_nil();
    const Builtin *b = bi_lookup(I, "frames");
    if (!b)
        return 1;
    /* the global 'frames' is the builtin outside timelines (so frames(36)
     * { } still calls it) and the frame count inside them */
    ObjBuiltin *o = (ObjBuiltin *)gfx_new_obj(I, OBJ_BUILTIN, sizeof(ObjBuiltin));
    o->bi = b;
    A->frames_fn = val_obj(&o->obj);
    A->g_t = rv_global(I, "t");
    A->g_frame = rv_global(I, "frame");
    A->g_frames = rv_global(I, "frames");
    anim_set_time(I, 0, 0, A->frames_fn);
    return 0;
}

static void free_ghosts(Interp *I, BiAnim *A)
{
    rs_image_free(&I->rs, A->target);
    A->target = NULL;
    for (int i = 0; i < ANIM_MAX_ONION; i++) {
        rs_image_free(&I->rs, A->ghost_before[i]);
        rs_image_free(&I->rs, A->ghost_after[i]);
        A->ghost_before[i] = A->ghost_after[i] = NULL;
    }
}

/* Drop the recording (spill file and last frame). */
static void rec_reset(Interp *I, AnimRec *r)
{
    if (r->spill)
        fclose(r->spill);
    rs_image_free(&I->rs, r->prev);
    memset(r, 0, sizeof *r);
}

void bi_anim_free(Interp *I)
{
    BiAnim *A = I->anim;
    if (!A)
        return;
    rec_reset(I, &A->rec);
    free_ghosts(I, A);
    rs_free(&I->rs, A);
    I->anim = NULL;
}

void bi_anim_mark(Interp *I)
{
    if (I->anim)
        interp_mark(I, I->anim->frames_fn);
}

void anim_set_time(Interp *I, double t, double frame, Value frames)
{
    BiAnim *A = I->anim;
    I->globals[A->g_t].value = val_num(t);
    I->globals[A->g_frame].value = val_num(frame);
    I->globals[A->g_frames].value = frames;
}

void anim_protected(Interp *I, void (*fn)(Interp *, void *), void (*cleanup)(Interp *, void *),
                    void *ud)
{
    if (interp_pcall(I, fn, ud) == 0)
        return;
    cleanup(I, ud);
    longjmp(I->jmp->buf, 1); /* on to the enclosing boundary; I->err is untouched */
}

/* {====== Entry points for the CLI ======} */

void bi_anim_set_frame(Interp *I, long frame)
{
    BiAnim *A = I->anim;
    A->only_frame = frame < 0 ? -1 : frame;
    A->seen = 0;
    A->frame_done = false;
    free_ghosts(I, A);
}

void bi_anim_set_progress(Interp *I, BiAnimProgress fn, void *ud)
{
    I->anim->progress = fn;
    I->anim->progress_ud = ud;
}

int bi_anim_unsaved_frames(Interp *I)
{
    AnimRec *r = &I->anim->rec;
    return r->saved ? 0 : r->count;
}

int bi_anim_save_frame(Interp *I, const char *path)
{
    BiAnim *A = I->anim;
    if (A->only_frame < 0)
        return rs_fail(&I->rs, "not rendering a single frame (--frame N)");
    if (!A->target) {
        if (A->seen == 0)
            return rs_fail(&I->rs, "--frame %ld: the script has no frames() timeline",
                           A->only_frame);
        return rs_fail(&I->rs, "--frame %ld: the animation has %ld frame%s (0 to %ld)",
                       A->only_frame, A->seen, A->seen == 1 ? "" : "s", A->seen - 1);
    }
    int nb = 0, na = 0, nall = 0;
    while (nall < ANIM_MAX_ONION && A->ghost_before[nall])
        nall++;
    nb = nall < A->target_onion.before ? nall : A->target_onion.before;
    while (na < A->target_onion.after && A->ghost_after[na])
        na++;
    RsImage *im = anim_onion_compose(&I->rs, A->target, A->ghost_before, nb, nall,
                                     A->ghost_after, na, A->target_onion.tint);
    if (!im)
        return RS_ERR;
    int rc = png_save(&I->rs, path, im, NULL);
    rs_image_free(&I->rs, im);
    return rc;
}

/* {====== The recording ======}
 * A record: five int32 (x, y, w, h of the changed rectangle, delay), then
 * w*h RGBA pixels, row by row. w = 0: the frame equals the previous one. */

enum { REC_HEADER = 5 };

/* The bounding box of the pixels where a and b differ; false if none. */
static bool changed_rect(const RsImage *a, const RsImage *b, int r[4])
{
    int x0 = a->w, x1 = -1, y0 = -1, y1 = -1;
    size_t row = (size_t)a->w * 4;
    for (int y = 0; y < a->h; y++) {
        const uint8_t *pa = rs_px(a, 0, y), *pb = rs_px(b, 0, y);
        if (memcmp(pa, pb, row) == 0)
            continue;
        if (y0 < 0)
            y0 = y;
        y1 = y;
        int l = 0, h = a->w - 1;
        while (memcmp(pa + 4 * (size_t)l, pb + 4 * (size_t)l, 4) == 0)
            l++;
        while (memcmp(pa + 4 * (size_t)h, pb + 4 * (size_t)h, 4) == 0)
            h--;
        x0 = l < x0 ? l : x0;
        x1 = h > x1 ? h : x1;
    }
    if (y0 < 0)
        return false;
    r[0] = x0, r[1] = y0, r[2] = x1 - x0 + 1, r[3] = y1 - y0 + 1;
    return true;
}

static int spill_fail(RsCtx *ctx)
{
    return rs_fail(ctx, "cannot write the temporary frame file: %s",
                   errno ? strerror(errno) : "write failed");
}

/* Append frame im (ownership passes to the recording, also on failure). */
static int rec_add(RsCtx *ctx, AnimRec *r, RsImage *im, int delay)
{
    errno = 0;
    if (!r->spill && !(r->spill = tmpfile())) {
        rs_image_free(ctx, im);
        return rs_fail(ctx, "cannot create a temporary file for the frames: %s", strerror(errno));
    }
    int32_t hd[REC_HEADER] = {0, 0, im->w, im->h, delay};
    int rect[4];
    if (r->prev) {
        bool any = changed_rect(r->prev, im, rect);
        hd[0] = any ? rect[0] : 0, hd[1] = any ? rect[1] : 0;
        hd[2] = any ? rect[2] : 0, hd[3] = any ? rect[3] : 0;
    }
    bool ok = fseek(r->spill, 0, SEEK_END) == 0 && fwrite(hd, sizeof hd, 1, r->spill) == 1;
    for (int y = 0; ok && y < hd[3]; y++)
        ok = fwrite(rs_px(im, hd[0], hd[1] + y), 4, (size_t)hd[2], r->spill) == (size_t)hd[2];
    rs_image_free(ctx, r->prev);
    r->prev = im;
    if (!ok)
        return spill_fail(ctx);
    r->count++;
    return RS_OK;
}

int anim_replay_begin(RsCtx *ctx, AnimRec *r, AnimReplay *p)
{
    memset(p, 0, sizeof *p);
    p->rec = r;
    if (!r->spill || r->count == 0)
        return rs_fail(ctx, "no frames have been recorded");
    p->cur = rs_image_new(ctx, r->w, r->h, NULL);
    if (!p->cur)
        return RS_ERR;
    if (fseek(r->spill, 0, SEEK_SET) != 0) {
        anim_replay_end(ctx, p);
        return spill_fail(ctx);
    }
    return RS_OK;
}

int anim_replay_next(RsCtx *ctx, AnimReplay *p)
{
    int32_t hd[REC_HEADER];
    FILE *f = p->rec->spill;
    errno = 0;
    if (p->k >= p->rec->count || fread(hd, sizeof hd, 1, f) != 1)
        return rs_fail(ctx, "cannot read the temporary frame file");
    RsImage *c = p->cur;
    if (hd[0] < 0 || hd[1] < 0 || hd[2] < 0 || hd[3] < 0 || hd[0] + hd[2] > c->w ||
        hd[1] + hd[3] > c->h)
        return rs_fail(ctx, "the temporary frame file is damaged");
    for (int y = 0; y < hd[3]; y++)
        if (fread(rs_px(c, hd[0], hd[1] + y), 4, (size_t)hd[2], f) != (size_t)hd[2])
            return rs_fail(ctx, "cannot read the temporary frame file");
    p->x = hd[0], p->y = hd[1], p->w = hd[2], p->h = hd[3];
    p->delay = hd[4];
    p->k++;
    return RS_OK;
}

void anim_replay_end(RsCtx *ctx, AnimReplay *p)
{
    rs_image_free(ctx, p->cur);
    p->cur = NULL;
}

/* {====== Timelines ======} */

typedef struct Timeline {
    BiArgs *a;
    int n;                /* frames */
    int delay;            /* fixed delay (cs), or -1 when fps gives it */
    double fps;
    bool inclusive;       /* t reaches 1 on the last frame */
    int st;               /* the block's exit status */
    GState gs;            /* graphics state at the start: every frame starts from it */
    int ngstack;
    size_t base;          /* value stack slot of the saved t and frame */
} Timeline;

/* Delay of frame k: fixed, or from fps with the rounding spread so the
 * total time is right (fps 30: 3, 4, 3, 3, 4, 3, ...). */
static int frame_delay_of(const Timeline *tl, int k)
{
    if (tl->delay >= 0)
        return tl->delay;
    double d = floor(100.0 * (k + 1) / tl->fps + 0.5) - floor(100.0 * k / tl->fps + 0.5);
    return d < 1 ? 1 : d > 65535 ? 65535 : (int)d; /* fps was checked: only rounding is left */
}

/* Put back what a timeline changed (also when its block raised). */
static void end_timeline(Interp *I, void *ud)
{
    Timeline *tl = ud;
    BiAnim *A = I->anim;
    anim_set_time(I, 0, 0, A->frames_fn);
    I->globals[A->g_t].value = I->stack[tl->base];
    I->globals[A->g_frame].value = I->stack[tl->base + 1];
    I->sp = tl->base;
    I->gs = tl->gs;
    I->ngstack = tl->ngstack;
    A->running = 0;
    A->has_now = false;
    if (A->progress && tl->n >= 100)
        A->progress(A->progress_ud, -1, tl->n);
}

static void check_timing(Interp *I, BiArgs *a, Timeline *tl)
{
    tl->delay = 4;
    if (a->given[1] && a->given[2])
        bi_error(I, "give either delay: or fps:, not both");
    if (a->given[1]) {
        double d = bi_num(a, 1);
        if (!(d >= 0 && d <= 65535 && d == floor(d)))
            bi_arg_error(I, a, 1, "delay must be a whole number of hundredths of a second from "
                         "0 to 65535, got %g", d);
        tl->delay = (int)d;
    }
    if (a->given[2]) {
        double f = bi_num(a, 2);
        /* a GIF frame lasts 1 to 65535 hundredths of a second */
        if (!(f >= 100.0 / 65535 && f <= 100))
            bi_arg_error(I, a, 2, "fps must be from 0.001526 to 100 (a GIF frame lasts 0.01 to "
                         "655.35 seconds), got %g", f);
        tl->fps = f;
        tl->delay = -1;
    }
}

/* Make the recording ready for frames of the current canvas size. */
static void rec_prepare(Interp *I, AnimRec *r, const ImgDoc *d)
{
    if (r->saved || r->count == 0) {
        rec_reset(I, r);
        r->w = d->w, r->h = d->h;
    } else if (r->w != d->w || r->h != d->h) {
        bi_error(I, "the canvas is %dx%d but the earlier scenes of this animation are %dx%d "
                 "(save the animation before changing the canvas size)", d->w, d->h, r->w, r->h);
    }
}

/* The composite of the current frame (a new image). */
static RsImage *frame_image(Interp *I)
{
    RsImage *im = img_doc_composite(&I->rs, interp_doc(I));
    if (!im)
        interp_rs_fail(I, RS_ERR);
    return im;
}

/* --frame N: keep frame N and the onion frames around it. */
static void capture_authoring(Interp *I, BiAnim *A)
{
    long n = A->only_frame, g = A->seen++;
    if (g == n)
        A->target_onion = A->onion;
    /* with onion skin on, a few more earlier frames help tell the
     * background from what moves (see anim_onion_compose) */
    int keep = A->onion.before + A->onion.after == 0 ? 0
               : A->onion.before > ANIM_ESTIMATE ? A->onion.before : ANIM_ESTIMATE;
    if (g + keep < n)
        return;
    RsImage *im = frame_image(I);
    if (g < n) {
        rs_image_free(&I->rs, A->ghost_before[ANIM_MAX_ONION - 1]);
        memmove(A->ghost_before + 1, A->ghost_before, sizeof(RsImage *) * (ANIM_MAX_ONION - 1));
        A->ghost_before[0] = im;
    } else if (g == n) {
        A->target = im;
    } else {
        A->ghost_after[g - n - 1] = im;
    }
    if (g >= n + A->target_onion.after)
        A->frame_done = true;
}

/* Record the finished frame. */
static void capture(Interp *I, BiAnim *A)
{
    if (A->only_frame >= 0) {
        capture_authoring(I, A);
        return;
    }
    RsImage *im = frame_image(I);
    AnimRec *r = &A->rec;
    if (im->w != r->w || im->h != r->h) {
        int w = im->w, h = im->h;
        rs_image_free(&I->rs, im);
        bi_error(I, "the canvas changed size during the timeline (from %dx%d to %dx%d)", r->w,
                 r->h, w, h);
    }
    int rc = rec_add(&I->rs, r, im, A->delay);
    if (rc != RS_OK)
        interp_raise(I, 74, NULL, "frames: %s", I->rs.err);
}

/* One frame, protected by run_frame: the block, then (if it ended
 * normally) the recording of the frame. */
static void run_body(Interp *I, void *ud)
{
    Timeline *tl = ud;
    tl->st = bi_run_block(I, tl->a);
    if (tl->st == EV_NORMAL)
        capture(I, I->anim);
}

/* Run frame k; false when the timeline ends here (break, return). */
static bool run_frame(Interp *I, BiAnim *A, Timeline *tl, int k)
{
    double t = tl->inclusive ? (tl->n > 1 ? (double)k / (tl->n - 1) : 0) : (double)k / tl->n;
    anim_set_time(I, t, k, val_num(tl->n));
    I->gs = tl->gs;
    I->ngstack = tl->ngstack;
    A->now = k;
    A->has_now = true;
    A->delay = frame_delay_of(tl, k);
    anim_protected(I, run_body, end_timeline, tl);
    if (tl->st == EV_CONTINUE)
        return true; /* the frame is skipped */
    if (tl->st != EV_NORMAL)
        return false;
    if (A->progress && tl->n >= 100)
        A->progress(A->progress_ud, k + 1, tl->n);
    return !A->frame_done;
}

static void begin_timeline(Interp *I, BiAnim *A, Timeline *tl)
{
    ImgDoc *d = interp_doc(I);
    if (A->only_frame < 0)
        rec_prepare(I, &A->rec, d);
    tl->gs = I->gs;
    tl->ngstack = I->ngstack;
    tl->base = I->sp;
    interp_push(I, I->globals[A->g_t].value);      /* kept for the end, safe from the GC */
    interp_push(I, I->globals[A->g_frame].value);
    A->running = 1;
}

static Value bi_frames(Interp *I, BiArgs *a)
{
    BiAnim *A = I->anim;
    if (A->running)
        bi_error(I, "timelines do not nest (frames() { } inside another frames() { })");
    int n = bi_int(I, a, 0);
    if (n < 0)
        bi_arg_error(I, a, 0, "frame count must not be negative, got %d", n);
    int have = A->rec.saved ? 0 : A->rec.count;
    if (n > ANIM_MAX_FRAMES - have && !have)
        interp_limit(I, RS_LIMIT_FRAMES, a->node[0], "frames: %d frames are more than the limit "
                     "of %d frames per animation", n, ANIM_MAX_FRAMES);
    if (n > ANIM_MAX_FRAMES - have)
        interp_limit(I, RS_LIMIT_FRAMES, a->node[0], "frames: %d more frames would make the "
                     "animation %d frames long, past the limit of %d frames", n, have + n,
                     ANIM_MAX_FRAMES);
    Timeline tl = {.a = a, .n = n, .inclusive = bi_bool(a, 3)};
    check_timing(I, a, &tl);
    if (A->frame_done || n == 0)
        return val_nil(); /* --frame N already has its frame; nothing to run */
    begin_timeline(I, A, &tl);
    for (int k = 0; k < n && run_frame(I, A, &tl, k); k++)
        ;
    int st = tl.st;
    end_timeline(I, &tl);
    if (st == EV_RETURN)
        I->pending = st;
    return val_nil();
}

static Value bi_frame_delay(Interp *I, BiArgs *a)
{
    BiAnim *A = I->anim;
    if (!A->running)
        bi_error(I, "only inside frames() { }: it sets the delay of the frame being drawn");
    double d = bi_num(a, 0);
    if (!(d >= 0 && d <= 65535 && d == floor(d)))
        bi_arg_error(I, a, 0, "delay must be a whole number of hundredths of a second from 0 "
                     "to 65535, got %g", d);
    A->delay = (int)d;
    return val_nil();
}

static Value bi_onion(Interp *I, BiArgs *a)
{
    for (int i = 0; i < 2; i++) {
        int v = bi_int(I, a, i);
        if (v < 0 || v > ANIM_MAX_ONION)
            bi_arg_error(I, a, i, "onion-skin frames must be from 0 to %d, got %d",
                         ANIM_MAX_ONION, v);
    }
    BiAnim *A = I->anim;
    A->onion.before = bi_int(I, a, 0);
    A->onion.after = bi_int(I, a, 1);
    A->onion.tint = bi_bool(a, 2);
    return val_nil();
}

static Value bi_recorded_frames(Interp *I, BiArgs *a)
{
    (void)a;
    AnimRec *r = &I->anim->rec;
    return val_num(r->count);
}

/* {====== Table ======} */

const Builtin bi_anim_table[] = {
    {"frames", bi_frames, "n:int, delay:num?, fps:num?, inclusive:bool=false, {}",
     "Timeline: run the block once per frame with t (0 to 1), frame (0-based) and frames set; "
     "each frame is recorded for save(\"x.gif\"). delay: hundredths of a second (default 4), "
     "or fps:; inclusive: true makes t reach 1 on the last frame."},
    {"frame_delay", bi_frame_delay, "cs:num",
     "Inside frames(): show the frame being drawn for cs hundredths of a second."},
    {"recorded_frames", bi_recorded_frames, "",
     "How many frames the animation being recorded holds so far."},
    {"onion", bi_onion, "before:int=2, after:int=2, tint:bool=true",
     "Onion skin while authoring (gfxlab --frame N): show the frames before and after faintly "
     "(earlier red, later blue when tint); never in saved files."},
    {"ease", bi_anim_ease, "t:num, curve:any=\"linear\"",
     "Eased progress of t (0..1) along a curve: \"quad-in\", \"bounce-out\", ..., a cubic-bezier "
     "(x1, y1, x2, y2) or a function."},
    {"tween", bi_anim_tween, "a:any, b:any, t:num, ease:any=\"linear\"",
     "Value between a and b at t (0..1): numbers, points, colours, transforms, lists of these."},
    {"keys", bi_anim_keys, "t:num, keys:list, ease:any=\"linear\"",
     "Keyframes: the value at t of [(t0, v0), (t1, v1, \"ease\"), ...] (held outside the keys)."},
    {"motion_path", bi_anim_motion_path, "points:list, bezier:bool=false",
     "A path to move along: a polyline, or cubic Bezier segments p0 c1 c2 p1 c1 c2 p2 ..."},
    {"path_point", bi_anim_path_point, "path:any, t:num",
     "The point at fraction t of a path's length (equal steps of t are equal distances)."},
    {"path_angle", bi_anim_path_angle, "path:any, t:num",
     "Direction of travel at t, in degrees for rotate() (clockwise on screen from +x)."},
    {"path_length", bi_anim_path_length, "path:any", "Length of a path in pixels."},
    {"along", bi_anim_along, "path:any, t:num, orient:bool=false",
     "Transform that moves the origin to the path's point at t (and turns +x along the path "
     "when orient): with along(p, t, orient: true) { ... }."},
    {"clip", bi_anim_clip, "draw:fn, duration:int, loop:bool|int=true, start:int=0",
     "A movie clip: a reusable animated symbol drawn by a function (it sees its own t, frame "
     "and frames), duration frames long, looping (true, false or a count of plays)."},
    {"place", bi_anim_place,
     "clip:any, at:point?, rotate:num?, scale:num|point?, start:int?, speed:num=1, time:num?",
     "Draw a clip at its own local time (the timeline's frame minus start, times speed; or "
     "time: 0..1), moved, rotated (degrees, clockwise on screen as rotate()) and scaled."},
    {"save_frames", bi_anim_save_frames, "dir:str, stem:str=\"frame\", digits:int=4",
     "Write the animation as PNGs dir/frame_0000.png, ... (dir is created)."},
    {"contact_sheet", bi_anim_contact_sheet,
     "path:str, cols:int=0, scale:num?, gap:int=4, background:color=WHITE, labels:bool=true, "
     "every:int=1",
     "Write a grid of the animation's frames (every k-th) as one PNG, numbered when labels."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_anim_consts[] = {
    {NULL, {0}, NULL},
};
