/* bi_anim_clip: movie clips, Flash's reusable animated symbols. A clip is a
 * drawing function with a length in frames and a loop setting; place()
 * draws it at its own local time — the timeline's frame minus the clip's
 * start, times its speed — with the placement's transform composed onto the
 * current one. While the function runs, the globals t, frame and frames
 * are the clip's own (so a clip reads like a timeline body), and a clip
 * placed inside a clip runs on its parent's local time. */
#include "bi_anim.h"

#include "eval.h"
#include "xmath.h"

#include <math.h>
#include <string.h>

typedef struct Clip {
    Value draw;       /* the drawing function */
    int duration;     /* frames per play */
    int plays;        /* plays before it holds its last frame; 0 = forever */
    int start;        /* timeline frame where local time 0 falls */
} Clip;

static void clip_free(Interp *I, void *p)
{
    rs_free(&I->rs, p);
}

static void clip_mark(Interp *I, void *p)
{
    interp_mark(I, ((Clip *)p)->draw);
}

static const NativeKind clip_kind = {"clip", clip_free, clip_mark};

/* Plays of a loop: argument: true / 0 forever, false one play, N plays. */
static int plays_of(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    if (v.type == VAL_BOOL)
        return v.as.b ? 0 : 1;
    double n = v.as.num;
    if (!(n >= 0 && n <= 65536 && n == floor(n)))
        bi_arg_error(I, a, i, "loop must be true, false or a whole number of plays from 1 to "
                     "65536 (0 also means forever), got %g", n);
    return (int)n;
}

Value bi_anim_clip(Interp *I, BiArgs *a)
{
    int d = bi_int(I, a, 1), start = bi_int(I, a, 3);
    if (d < 1 || d > ANIM_MAX_FRAMES)
        bi_arg_error(I, a, 1, "duration must be from 1 to %d frames, got %d", ANIM_MAX_FRAMES, d);
    int plays = plays_of(I, a, 2);
    Clip *c = rs_calloc(&I->rs, 1, sizeof *c);
    if (!c)
        interp_rs_fail(I, RS_ERR);
    c->draw = a->v[0];
    c->duration = d;
    c->plays = plays;
    c->start = start;
    interp_hold(I, c, clip_free);
    Value v = val_native(I, &clip_kind, c, 0);
    interp_release(I);
    return v;
}

/* {====== Placing ======} */

typedef struct Placing {
    Clip *clip;
    double t, frame, local;  /* the clip's local time, frame, and frame number for children */
    const Ast *at;
    int gmark;               /* graphics-state stack height before the placement */
    double old_now;
    bool old_has_now;
    size_t base;             /* stack slots of the saved t, frame, frames */
} Placing;

/* The clip's local time at the current frame; false if it has not started. */
static bool local_time(Interp *I, BiArgs *a, const Clip *c, Placing *p)
{
    BiAnim *A = bi_anim(I);
    double d = c->duration;
    if (a->given[6]) {
        double t = bi_num(a, 6);
        if (!isfinite(t))
            bi_arg_error(I, a, 6, "time must be a finite number from 0 to 1, got %g", t);
        p->t = t < 0 ? 0 : t > 1 ? 1 : t;
        p->frame = p->t >= 1 ? d - 1 : floor(p->t * d);
        p->local = p->t * d;
        return true;
    }
    double speed = bi_num(a, 5);
    if (!(speed > 0 && isfinite(speed)))
        bi_arg_error(I, a, 5, "speed must be a finite number above 0, got %g", speed);
    double start = a->given[4] ? bi_num(a, 4) : c->start;
    double lf = ((A->has_now ? A->now : 0) - start) * speed;
    if (lf < 0)
        return false; /* not on stage yet */
    if (c->plays && lf >= (double)c->plays * d) {
        p->t = 1, p->frame = d - 1; /* finished: holds its last pose */
    } else {
        double f = fmod(lf, d);
        p->t = f / d, p->frame = floor(f);
    }
    p->local = lf;
    return true;
}

/* current transform *= translate(at) * rotate(r) * scale(s) */
static void placement_xform(Interp *I, BiArgs *a)
{
    double x = 0, y = 0, r = 0, sx = 1, sy = 1;
    if (a->given[1])
        bi_point(a, 1, &x, &y);
    if (a->given[2])
        r = bi_num(a, 2);
    if (a->given[3]) {
        if (a->v[3].type == VAL_NUM)
            sx = sy = bi_num(a, 3);
        else
            bi_point(a, 3, &sx, &sy);
    }
    if (!isfinite(x) || !isfinite(y) || !isfinite(r) || !isfinite(sx) || !isfinite(sy))
        bi_error(I, "the placement (at, rotate, scale) must be finite");
    double c = xm_cosd(r), s = xm_sind(r);
    double m[9] = {c * sx, -s * sy, x, s * sx, c * sy, y, 0, 0, 1}, out[9];
    ev_mat_mul(3, I->gs.xf, m, out);
    memcpy(I->gs.xf, out, sizeof out);
    if (a->given[1] || a->given[2] || a->given[3])
        I->gs.xf2_at = a->call; /* a 2D placement: solids in the clip refuse it */
}

static void call_clip(Interp *I, void *ud)
{
    Placing *p = ud;
    Value args[2] = {val_num(p->t), val_num(p->frame)};
    int nargs = 0;
    if (val_is(p->clip->draw, OBJ_FN)) {
        int np = AS_FN(p->clip->draw)->decl->nitems;
        nargs = np < 2 ? np : 2;
    }
    ev_call_value(I, p->clip->draw, args, nargs, p->at);
}

/* Put the caller's time and graphics state back. */
static void end_placing(Interp *I, void *ud)
{
    Placing *p = ud;
    BiAnim *A = bi_anim(I);
    anim_set_time(I, 0, 0, I->stack[p->base + 2]);
    I->globals[A->g_t].value = I->stack[p->base];
    I->globals[A->g_frame].value = I->stack[p->base + 1];
    I->sp = p->base;
    A->now = p->old_now;
    A->has_now = p->old_has_now;
    if (I->ngstack > p->gmark) {
        I->gs = I->gstack[p->gmark];
        I->ngstack = p->gmark;
    }
}

Value bi_anim_place(Interp *I, BiArgs *a)
{
    Clip *c = val_native_data(a->v[0], &clip_kind);
    if (!c)
        bi_arg_error(I, a, 0, "clip expected, got %s", val_type_name(a->v[0]));
    Placing p = {.clip = c, .at = a->call};
    if (!local_time(I, a, c, &p))
        return val_nil();
    BiAnim *A = bi_anim(I);
    p.gmark = I->ngstack;
    ev_gpush(I);
    placement_xform(I, a);
    p.base = I->sp;
    interp_push(I, I->globals[A->g_t].value);
    interp_push(I, I->globals[A->g_frame].value);
    interp_push(I, I->globals[A->g_frames].value);
    p.old_now = A->now;
    p.old_has_now = A->has_now;
    A->now = p.local;
    A->has_now = true;
    anim_set_time(I, p.t, p.frame, val_num(c->duration));
    anim_protected(I, call_clip, end_placing, &p);
    end_placing(I, &p);
    return val_nil();
}
