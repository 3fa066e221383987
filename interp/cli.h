#ifndef GFX_CLI_H
#define GFX_CLI_H
/*
 * cli: the gfxlab command line — options, running a script or -e code, the
 * implicit output file — and what its parts share: the REPL (repl.c) and
 * the JSON report for graders (report.c).
 *
 * gfx_main returns the exit status: 0 ok, 64 usage, 65 syntax error,
 * 70 runtime error or limit, 74 I/O.
 */
#include "interp.h"

#include <stdbool.h>
#include <stdio.h>

enum { EXIT_OK = 0, EXIT_USAGE = 64, EXIT_SYNTAX = 65, EXIT_RUNTIME = 70, EXIT_IO = 74 };

typedef struct Define {
    const char *name;       /* "NAME=VALUE" as given */
    const char *value;      /* points after the '=' */
} Define;

/* The parsed command line. Strings point into argv. */
typedef struct Options {
    const char *script;     /* path, "-" for stdin, NULL for -e or the REPL */
    const char *code;       /* -e */
    const char *out_dir;    /* -o */
    Define defs[64];
    int ndefs;
    Limits lim;
    bool list_builtins, markdown, repl, quiet, check_only, sandbox;
    const char *report;     /* --report FILE: a JSON summary of the run */
    long frame;             /* --frame N, -1 = all */
    const char *probes[16]; /* --probe EXPR: evaluated after the run (for graders) */
    int nprobes;
    const char *probe_out;  /* --probe-out FILE: where their values go */
} Options;

/* The program: parse argv, run, return the exit status. */
int gfx_main(int argc, char **argv);

/* {====== Shared by the parts of the CLI ======} */

/* Write the canvas to path inside the error boundary. Returns 0, or an
 * exit code after printing why. */
int cli_save_canvas(Interp *I, const char *path);

/* The output directory's path for a file name. */
void cli_out_path(Interp *I, const char *file, char *buf, size_t cap);

/* The interactive prompt (repl.c): reads statements until end of input. */
int cli_repl(Interp *I, const Options *o);

/* Write the JSON report of a finished run to o->report (report.c). I may be
 * NULL when no interpreter could be made. */
void cli_write_report(const Options *o, Interp *I, int rc, double seconds);

#endif
