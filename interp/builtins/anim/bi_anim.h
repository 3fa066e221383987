#ifndef GFX_BI_ANIM_H
#define GFX_BI_ANIM_H
/*
 * bi_anim: the animation domain — timelines (frames), per-frame delays,
 * tweens, keyframes, easing, motion paths, clips, onion skin, and the ways
 * out: animated GIF (save), PNG sequences and contact sheets.
 *
 * The domain is split into files that share the state below:
 *   bi_anim.c        state, the timeline, the recording, --frame, the tables
 *   bi_anim_tween.c  ease, tween, keys, motion paths (runtime/anim/anim.h)
 *   bi_anim_clip.c   clip and place: symbols with their own local time
 *   bi_anim_out.c    GIF, PNG sequence, contact sheet, onion compositing
 *
 * The recording. Each finished frame of a timeline is composited and
 * appended to a temporary spill file (tmpfile(): only the rectangle that
 * changed since the previous frame, raw RGBA, with its delay), so memory
 * does not grow with the frame count. save("x.gif") replays the spill
 * through the streaming GIF encoder with the options only known then (loop,
 * colours, dither, delay); a PNG sequence or a contact sheet replays it the
 * same way. Consecutive timelines are scenes of one recording; the first
 * timeline after one of these saves starts a new recording.
 *
 * Ownership: I->anim is created by bi_anim_init and freed by bi_anim_free,
 * with the spill file and every image it holds.
 */
#include "builtins.h"
#include "core/image.h"

#include <stdbool.h>
#include <stdio.h>

/* {====== Entry points for the command line (cli.c) ======} */

/* Progress hook: called after each frame of a timeline of 100 frames or
 * more with (k, n), k = 1..n, and once with (-1, n) when that timeline ends
 * (normally, by break or by an error), so the caller can end its line. */
typedef void (*BiAnimProgress)(void *ud, int done, int total);

/* --frame N (N >= 0; -1 switches it off): run timelines only up to frame N
 * of the whole animation (frames counted across scenes), encode nothing,
 * keep frame N (and the onion-skin frames around it) for bi_anim_save_frame.
 * GIF saves, save_frames and contact_sheet write nothing in this mode. */
void bi_anim_set_frame(Interp *I, long frame);

/* Report progress through fn (NULL: none). */
void bi_anim_set_progress(Interp *I, BiAnimProgress fn, void *ud);

/* Frames recorded by timelines and not yet saved as an animation (for the
 * implicit output: NAME.gif instead of NAME.png). */
int bi_anim_unsaved_frames(Interp *I);

/* Write the recording as a GIF with the defaults of save() (loop forever,
 * exact colours when they fit). RS_OK, or RS_ERR/RS_STOP with the reason in
 * I->rs.err. Raises nothing (callable outside interp_pcall). */
int bi_anim_save_implicit(Interp *I, const char *path);

/* --frame N: write frame N (with the onion skin the script asked for) as a
 * PNG. RS_OK, or RS_ERR with the reason in I->rs.err ("--frame 40: the
 * animation has 36 frames (0 to 35)"). Raises nothing. */
int bi_anim_save_frame(Interp *I, const char *path);

/* {====== Shared inside the domain ======} */

enum { ANIM_MAX_ONION = 10, ANIM_ESTIMATE = 4, ANIM_MAX_FRAMES = GFX_MAX_FRAMES };

/* The frames recorded since the last save of an animation. */
typedef struct AnimRec {
    FILE *spill;        /* one record per frame (see bi_anim.c), NULL before the first */
    int w, h;           /* frame size */
    int count;          /* frames recorded */
    RsImage *prev;      /* the last frame recorded (owned), for the changed rectangle */
    bool saved;         /* written out: the next timeline starts a new recording */
} AnimRec;

/* A pass over a recording, frame by frame (bi_anim.c). */
typedef struct AnimReplay {
    AnimRec *rec;
    RsImage *cur;       /* the frame just read (owned by the replay) */
    int k;              /* frames read so far */
    int x, y, w, h;     /* the rectangle that changed in cur (w = 0: nothing) */
    int delay;          /* its delay in hundredths of a second */
} AnimReplay;

/* Onion-skin frames kept in --frame mode. */
typedef struct AnimOnion {
    int before, after;  /* frames each side (0..ANIM_MAX_ONION) */
    bool tint;          /* tint ghosts: earlier red, later blue */
} AnimOnion;

typedef struct BiAnim {
    AnimRec rec;
    /* the timeline being run */
    int running;          /* timelines running (0 or 1) */
    int g_t, g_frame, g_frames;   /* slots of the globals t, frame, frames */
    Value frames_fn;      /* the builtin frames as a value (for the global outside timelines) */
    double now;           /* the current frame for clips: the timeline's, or a clip's own */
    bool has_now;         /* inside a timeline or a placed clip */
    int delay;            /* delay of the frame being rendered (frame_delay changes it) */
    /* authoring */
    AnimOnion onion;      /* set by onion() */
    long only_frame;      /* --frame N, or -1 */
    long seen;            /* frames run so far in --frame mode, across scenes */
    bool frame_done;      /* --frame mode: frame N and its onion frames are in */
    RsImage *target;      /* frame N */
    RsImage *ghost_before[ANIM_MAX_ONION]; /* the frames before N, nearest first (up to
                                              max(before, ANIM_ESTIMATE) of them) */
    RsImage *ghost_after[ANIM_MAX_ONION];  /* the frames after N, nearest first */
    AnimOnion target_onion;               /* the onion setting when frame N was run */
    /* progress */
    BiAnimProgress progress;
    void *progress_ud;
} BiAnim;

/* The domain state (created by bi_anim_init). */
BiAnim *bi_anim(Interp *I);

/* Replay: begin (rewinds the spill), next frame (RS_OK, or RS_ERR at a read
 * failure), end (frees cur). Raises nothing. */
int anim_replay_begin(RsCtx *ctx, AnimRec *rec, AnimReplay *r);
int anim_replay_next(RsCtx *ctx, AnimReplay *r);
void anim_replay_end(RsCtx *ctx, AnimReplay *r);

/* Run fn(I, ud) protected; if it raises, call cleanup(I, ud) and raise the
 * same error again (trace and all). Used where state must be put back even
 * when a block or a function fails (timelines, clips). */
void anim_protected(Interp *I, void (*fn)(Interp *, void *), void (*cleanup)(Interp *, void *),
                    void *ud);

/* Set the globals t, frame and frames. */
void anim_set_time(Interp *I, double t, double frame, Value frames);

/* The onion-skin view of frame cur (a new image), or NULL with ctx->err:
 * before[0..nb) and after[0..na) (nearest first) are drawn faintly where
 * cur shows its background; before[0..nall) (nall >= nb) and the after
 * frames are used to tell the background from what moves. */
RsImage *anim_onion_compose(RsCtx *ctx, const RsImage *cur, RsImage *const *before, int nb,
                            int nall, RsImage *const *after, int na, bool tint);

/* Builtins defined in the other files (rows in bi_anim_table). */
Value bi_anim_ease(Interp *I, BiArgs *a);
Value bi_anim_tween(Interp *I, BiArgs *a);
Value bi_anim_keys(Interp *I, BiArgs *a);
Value bi_anim_motion_path(Interp *I, BiArgs *a);
Value bi_anim_path_point(Interp *I, BiArgs *a);
Value bi_anim_path_angle(Interp *I, BiArgs *a);
Value bi_anim_path_length(Interp *I, BiArgs *a);
Value bi_anim_along(Interp *I, BiArgs *a);
Value bi_anim_clip(Interp *I, BiArgs *a);
Value bi_anim_place(Interp *I, BiArgs *a);
Value bi_anim_save_frames(Interp *I, BiArgs *a);
Value bi_anim_contact_sheet(Interp *I, BiArgs *a);

#endif
