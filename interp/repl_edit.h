#ifndef GFX_REPL_EDIT_H
#define GFX_REPL_EDIT_H
/*
 * repl_edit: reading the REPL's lines. On a terminal (and with libedit in
 * the build): line editing, a history kept in $HOME/.gfxlab_history (the
 * last 1000 lines, written after every line, so it survives a crash and
 * the next session starts with it; no file when HOME is unset), and tab
 * completion of keywords, builtins, constants, the session's variables and
 * functions, the named arguments of the call being typed (`circle(x: 1, r`
 * offers `r:`), the commands after ':' and file names after :load, :save
 * and :save-script. Elsewhere plain lines from standard input.
 *
 * Ownership: edit_open / edit_close pair. Lines returned by edit_read are
 * the caller's to free.
 */
#include "interp.h"

#include <stdbool.h>

typedef struct ReplEdit ReplEdit;

/* Start reading lines (NULL only when out of memory: then lines are read
 * plainly). */
ReplEdit *edit_open(Interp *I);

/* The interpreter whose names completion offers (after :reset or :undo). */
void edit_bind(ReplEdit *e, Interp *I);

/* The next line without its newline, or NULL at the end of input. Ctrl-C
 * while typing sets *cancelled and returns an empty line (the statement
 * being typed is to be dropped); while code runs it ends gfxlab as usual. */
char *edit_read(ReplEdit *e, const char *prompt, bool *cancelled);

void edit_close(ReplEdit *e);

#endif
