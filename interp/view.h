#ifndef GFX_VIEW_H
#define GFX_VIEW_H
/*
 * view: the one "picture changed" hook of the live front ends. The REPL
 * (after each statement), --watch (after each run) and a plain run with
 * --window call it after code ran; it finds what changed — a new picture,
 * or the frames a timeline recorded — and hands it to every place that
 * shows pictures: the terminal (preview.h), a PNG file rewritten each time
 * (--preview FILE) and the window (window.h).
 *
 * Preview work runs on the view's own runtime context (plain malloc, no
 * limits): showing the picture of a script that hit its step or memory
 * limit must still work, and does not count against the script.
 *
 * Ownership: view_init / view_free pair; the view owns the window it
 * opened and its copy of the picture last shown. A ViewPic owns its
 * frames (view_pic_free).
 */
#include "interp.h"
#include "preview.h"

#include <stdbool.h>

struct GfxWindow;

/* Where the recording stood before code ran (to tell which frames are new). */
typedef struct ViewMark {
    int count;      /* frames recorded */
    bool saved;     /* and already saved as an animation */
} ViewMark;

/* What changed: one picture (n = 1), or the frames of a timeline. */
typedef struct ViewPic {
    RsImage **frames;  /* n images */
    int *delays;       /* their delays in hundredths of a second (a still: 0) */
    int n;
} ViewPic;

typedef struct View {
    RsCtx ctx;                  /* preview work (see above) */
    PvTerm term;                /* the terminal; term.proto PV_NONE: no pictures there */
    const char *file;           /* --preview FILE, or NULL */
    struct GfxWindow *win;      /* the window, or NULL */
    char name[256];             /* the stem the window's title and saved files are named by */
    const char *save_dir;       /* where the window's key saves pictures */
    RsImage *shown;             /* the picture last shown (owned), to skip unchanged ones */
    int reserve;                /* terminal lines the front end keeps for itself */
} View;

/* Set up: pictures in the terminal on fd 1 when `terminal` (and it is one),
 * in `file` when not NULL. The window is named by the stem of path
 * ("lab.gfx" and "dir/lab.gfx": "lab") and saves into save_dir. */
void view_init(View *v, bool terminal, const char *file, const char *name, const char *save_dir);
void view_free(View *v);

/* Open the window (false with a reason in err if it cannot be: no SDL2 in
 * this build, no display). Closes it when open already and close is true. */
bool view_window(View *v, bool close, char *err, size_t cap);

/* True while a window is open (the user has not closed it). */
bool view_window_open(View *v);

/* Wait until the user closes the window (a plain run with --window). */
void view_window_wait(View *v);

/* Forget the picture last shown (after :reset: the next one is new). */
void view_forget(View *v);

/* The recording's state now. */
ViewMark view_mark(Interp *I);

/* What changed in I since mark: false if nothing (no canvas; nothing used
 * the canvas since the last picture, I->touched being false; or the same
 * picture as last shown). The picture becomes the one last shown. */
bool view_collect(View *v, Interp *I, const ViewMark *mark, ViewPic *pic);
void view_pic_free(View *v, ViewPic *pic);

/* Hand pic to the PNG file and the window (not the terminal). */
void view_publish(View *v, const ViewPic *pic);

/* The hook: collect, then show in the terminal below the cursor (frames
 * play), the file and the window, and clear I->touched. Returns true if
 * something was shown. */
bool view_changed(View *v, Interp *I, const ViewMark *mark);

/* Write I's picture as the PNG file name through I's file policy (in its
 * output folder, listed among its outputs), on a context of its own with no
 * limits of the run (for the picture of a failed run). RS_OK, or RS_ERR with
 * the reason in err. */
int view_save_png(Interp *I, const char *name, char *err, size_t cap);

#endif
