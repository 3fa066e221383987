#ifndef GFX_DIAG_H
#define GFX_DIAG_H
/*
 * diag: the one printer of diagnostics. Every syntax, runtime, limit and I/O
 * error goes through diag_print, and every warning through diag_warning,
 * which writes
 *     file:line:col: error: message
 *        12 | the source line
 *           |     ^~~~
 * and, for errors inside functions, one "in f(), called at file:line:col"
 * line per frame (innermost first, at most 8).
 */
#include "interp.h"

#include <stdio.h>

/* Print the interpreter's last error to f. */
void diag_print(FILE *f, const ErrorInfo *e);

/* Print "file:line:col: warning: message" with the source line and a caret
 * (warnings found before a script runs; the script still runs). */
void diag_warning(FILE *f, const Source *src, SrcLoc loc, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Print "gfxlab: error: message" for errors without a location (usage, I/O). */
void diag_plain(FILE *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
