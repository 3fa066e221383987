#ifndef GFX_PREVIEW_H
#define GFX_PREVIEW_H
/*
 * preview: pictures in the terminal. Chooses the best protocol the
 * terminal has, fits a picture to the terminal's size and sends it (the
 * bytes come from the encoders of runtime/codec/term_enc.h).
 *
 * The protocol, in this order:
 *   1. GFXLAB_PREVIEW=kitty|iterm|sixel|blocks|none in the environment;
 *   2. the terminal's own variables, unless inside tmux or screen (which
 *      pass none of these protocols through): KITTY_WINDOW_ID, TERM
 *      xterm-kitty or xterm-ghostty, TERM_PROGRAM ghostty: kitty;
 *      TERM_PROGRAM iTerm.app or WezTerm, LC_TERMINAL iTerm2: iTerm2;
 *   3. asking the terminal on /dev/tty: a kitty graphics query, the cell
 *      size (CSI 16 t) and the primary device attributes (CSI c), which
 *      every terminal answers; a kitty reply means kitty, attribute 4 in
 *      the answer means sixel. The answer is awaited at most
 *      PV_QUERY_MS milliseconds, so a terminal that does not answer costs
 *      that once and nothing hangs;
 *   4. otherwise 24-bit colour half-blocks.
 * TERM=dumb, or an output that is not a terminal, gets no pictures.
 *
 * Fitting: a picture larger than the space given (the terminal's columns
 * by its rows less the lines the caller keeps) is scaled down to fit,
 * keeping its aspect ratio; with the pixel protocols a small one is
 * enlarged by the largest whole factor that keeps it within the space and
 * within PV_ENLARGE_TO pixels on its longer side. Half-blocks show one
 * pixel per half cell, never enlarged.
 *
 * Ownership: a PvTerm is a plain struct that pv_open fills; it keeps no
 * resources open (/dev/tty is opened only while asking).
 */
#include "codec/term_enc.h"
#include "core/image.h"

#include <stdbool.h>

enum { PV_QUERY_MS = 400, PV_ENLARGE_TO = 320 };

typedef enum PvProto { PV_NONE = 0, PV_BLOCKS, PV_SIXEL, PV_KITTY, PV_ITERM } PvProto;

typedef struct PvTerm {
    int out;               /* the terminal's file descriptor (pictures go here) */
    PvProto proto;
    const char *how;       /* how it was chosen: "GFXLAB_PREVIEW", "environment", ... */
    int cols, rows;        /* size in character cells */
    int cell_w, cell_h;    /* pixels per cell (from the terminal, else 8 x 16) */
    unsigned next_id;      /* kitty image numbers */
} PvTerm;

/* Choose the protocol for terminal fd out (see above) and read its size. */
void pv_open(PvTerm *t, int out);

/* Read the terminal's size again (after SIGWINCH). */
void pv_resize(PvTerm *t);

/* "kitty", "iterm", "sixel", "blocks", "none". */
const char *pv_proto_name(PvProto p);

/* The size w x h gets in a space of cols x rows cells (see Fitting). */
void pv_fit(const PvTerm *t, int w, int h, int cols, int rows, int *fw, int *fh);

/* The terminal lines a picture of fw x fh pixels (already fitted) takes. */
int pv_lines(const PvTerm *t, int fh);

/* Append to out the bytes that show im, fitted to cols x rows cells, at the
 * cursor; the cursor ends where it started. id: the kitty image number (a
 * picture of the same number is replaced; 0: a new number each time).
 * erase_eol: half-block lines clear the rest of their line. *lines
 * receives the lines taken. RS_OK or RS_ERR. */
int pv_encode(RsCtx *ctx, PvTerm *t, const RsImage *im, int cols, int rows, unsigned id,
              bool erase_eol, TermBuf *out, int *lines);

/* Write n bytes to fd, all of them (retrying after signals). */
void pv_write(int fd, const void *p, size_t n);

/* Show im below the cursor in the terminal (the REPL): fitted to the
 * terminal less `reserve` lines, the cursor left on the line below it. */
void pv_show(RsCtx *ctx, PvTerm *t, const RsImage *im, int reserve);

/* Play frames[0..n) in place at their delays (hundredths of a second;
 * under 2 counts as 10, as browsers do), at most PV_PLAY_SECONDS, and
 * leave the last one shown with the cursor below it. A line typed while
 * it plays stops it (the line is kept for the prompt). */
enum { PV_PLAY_SECONDS = 30 };
void pv_play(RsCtx *ctx, PvTerm *t, RsImage *const *frames, const int *delays, int n,
             int reserve);

/* A frame's delay in milliseconds as pv_play and the window use it. */
int pv_delay_ms(int delay_cs);

#endif
