/* view: the "picture changed" hook and where pictures go (see view.h). */
#include "view.h"

#include "builtins/anim/bi_anim.h"
#include "codec/png_io.h"
#include "window.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* More frames than this many bytes of RGBA are not kept for playing: only
 * the last picture is shown. */
#define VIEW_MAX_FRAME_BYTES ((size_t)512 << 20)

void view_init(View *v, bool terminal, const char *file, const char *name, const char *save_dir)
{
    memset(v, 0, sizeof *v);
    rs_ctx_init(&v->ctx);
    v->file = file;
    const char *slash = strrchr(name, '/');
    snprintf(v->name, sizeof v->name, "%s", slash ? slash + 1 : name);
    char *dot = strrchr(v->name, '.');
    if (dot && dot != v->name)
        *dot = 0;
    v->save_dir = save_dir;
    v->reserve = 2;
    if (terminal)
        pv_open(&v->term, 1);
    else
        v->term.how = file ? "--preview" : "--no-preview";
}

void view_free(View *v)
{
    win_free(v->win);
    v->win = NULL;
    rs_image_free(&v->ctx, v->shown);
    v->shown = NULL;
}

void view_forget(View *v)
{
    rs_image_free(&v->ctx, v->shown);
    v->shown = NULL;
}

bool view_window(View *v, bool close, char *err, size_t cap)
{
    if (v->win && win_is_open(v->win) && close) {
        win_free(v->win);
        v->win = NULL;
        return true;
    }
    win_free(v->win);
    v->win = win_open(v->name, v->save_dir, err, cap);
    if (v->win && v->shown) {
        RsImage *copy = rs_image_clone(&v->ctx, v->shown);
        int zero = 0;
        if (copy)
            win_show(v->win, &copy, &zero, 1);
    }
    return v->win != NULL;
}

bool view_window_open(View *v)
{
    return v->win && win_is_open(v->win);
}

void view_window_wait(View *v)
{
    if (v->win)
        win_wait(v->win);
}

/* {====== What changed ======} */

ViewMark view_mark(Interp *I)
{
    ViewMark m = {0, false};
    if (I->anim) {
        m.count = I->anim->rec.count;
        m.saved = I->anim->rec.saved;
    }
    return m;
}

/* The first frame of the recording that is new since mark, or -1 if none. */
static int first_new_frame(Interp *I, const ViewMark *m)
{
    if (!I->anim || !I->anim->rec.spill)
        return -1;
    const AnimRec *r = &I->anim->rec;
    int start;
    if (!m->saved && !r->saved)
        start = r->count >= m->count ? m->count : 0;
    else if (m->saved && !r->saved)
        start = 0;
    else if (!m->saved)
        start = m->count; /* the frames were saved by the code that recorded them */
    else
        start = r->count != m->count ? 0 : r->count;
    return start < r->count ? start : -1;
}

static bool pic_alloc(View *v, ViewPic *p, int n)
{
    p->n = 0;
    p->frames = rs_calloc(&v->ctx, (size_t)n, sizeof *p->frames);
    p->delays = rs_calloc(&v->ctx, (size_t)n, sizeof *p->delays);
    if (!p->frames || !p->delays) {
        view_pic_free(v, p);
        return false;
    }
    return true;
}

void view_pic_free(View *v, ViewPic *p)
{
    for (int i = 0; p->frames && i < p->n; i++)
        rs_image_free(&v->ctx, p->frames[i]);
    rs_free(&v->ctx, p->frames);
    rs_free(&v->ctx, p->delays);
    memset(p, 0, sizeof *p);
}

/* The frames from start on, replayed from the recording. */
static bool collect_frames(View *v, Interp *I, int start, ViewPic *p)
{
    AnimRec *r = &I->anim->rec;
    size_t bytes;
    if (!rs_mul3((size_t)r->w * r->h, 4, (size_t)(r->count - start), &bytes) ||
        bytes > VIEW_MAX_FRAME_BYTES || !pic_alloc(v, p, r->count - start))
        return false;
    AnimReplay rp;
    if (anim_replay_begin(&v->ctx, r, &rp) != RS_OK) {
        view_pic_free(v, p);
        return false;
    }
    bool ok = true;
    for (int k = 0; ok && k < r->count; k++) {
        ok = anim_replay_next(&v->ctx, &rp) == RS_OK;
        if (ok && k >= start) {
            p->frames[p->n] = rs_image_clone(&v->ctx, rp.cur);
            p->delays[p->n] = rp.delay;
            ok = p->frames[p->n++] != NULL;
        }
    }
    anim_replay_end(&v->ctx, &rp);
    if (!ok)
        view_pic_free(v, p);
    return ok;
}

bool view_collect(View *v, Interp *I, const ViewMark *mark, ViewPic *pic)
{
    memset(pic, 0, sizeof *pic);
    int start = first_new_frame(I, mark);
    if (!interp_doc_peek(I) || (start < 0 && v->shown && !I->touched))
        return false; /* the canvas was not even looked at */
    RsImage *now = img_doc_composite(&v->ctx, I->doc);
    if (!now)
        return false;
    bool same = v->shown && rs_image_equal(v->shown, now);
    if (start < 0 && same) {
        rs_image_free(&v->ctx, now);
        return false;
    }
    if (start >= 0 && collect_frames(v, I, start, pic)) {
        rs_image_free(&v->ctx, v->shown);
        v->shown = now;
        return true;
    }
    RsImage *copy = rs_image_clone(&v->ctx, now);
    if (!copy || !pic_alloc(v, pic, 1)) {
        rs_image_free(&v->ctx, copy);
        rs_image_free(&v->ctx, now);
        return false;
    }
    pic->frames[0] = copy;
    pic->n = 1;
    rs_image_free(&v->ctx, v->shown);
    v->shown = now;
    return true;
}

/* {====== Where pictures go ======} */

void view_publish(View *v, const ViewPic *pic)
{
    if (pic->n == 0)
        return;
    if (v->file && png_save(&v->ctx, v->file, pic->frames[pic->n - 1], NULL) != RS_OK) {
        fprintf(stderr, "gfxlab: --preview: %s (no more tries)\n", v->ctx.err);
        v->file = NULL;
    }
    if (!view_window_open(v))
        return;
    RsImage **copies = rs_calloc(&v->ctx, (size_t)pic->n, sizeof *copies);
    int k = 0;
    while (copies && k < pic->n && (copies[k] = rs_image_clone(&v->ctx, pic->frames[k])))
        k++;
    if (copies && k == pic->n)
        win_show(v->win, copies, pic->delays, pic->n);
    else
        while (copies && k > 0)
            rs_image_free(&v->ctx, copies[--k]);
    rs_free(&v->ctx, copies);
}

bool view_changed(View *v, Interp *I, const ViewMark *mark)
{
    ViewPic pic;
    bool changed = view_collect(v, I, mark, &pic);
    I->touched = false;
    if (!changed)
        return false;
    if (pic.n > 1)
        pv_play(&v->ctx, &v->term, pic.frames, pic.delays, pic.n, v->reserve);
    else
        pv_show(&v->ctx, &v->term, pic.frames[0], v->reserve);
    view_publish(v, &pic);
    view_pic_free(v, &pic);
    return true;
}

int view_save_png(Interp *I, const char *name, char *err, size_t cap)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.files = I->files; /* the run's file policy: its output folder and list */
    RsImage *im = interp_doc_peek(I) ? img_doc_composite(&ctx, I->doc) : NULL;
    int rc = im ? png_save(&ctx, name, im, NULL) : RS_ERR;
    if (rc != RS_OK)
        snprintf(err, cap, "%s", I->doc ? ctx.err : "nothing was drawn");
    rs_image_free(&ctx, im);
    return rc;
}
