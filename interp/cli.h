#ifndef GFX_CLI_H
#define GFX_CLI_H
/*
 * cli: the gfxlab command line — options, running a script or -e code, the
 * implicit output file — and what its parts share: the REPL (repl.c), the
 * supervised run that --report asks for (supervise.c) and the JSON report
 * for graders (report.c).
 *
 * gfx_main returns the exit status: 0 ok, 64 usage, 65 syntax error,
 * 70 runtime error or limit, 74 I/O.
 */
#include "interp.h"

#include <stdbool.h>
#include <stdio.h>
#include <sys/resource.h>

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
    Limits lim;             /* as given; cli_resolve_limits fills in the defaults */
    bool list_builtins, markdown, repl, quiet, check_only, sandbox;
    const char *report;     /* --report FILE: a JSON summary of the run */
    long frame;             /* --frame N, -1 = all */
    const char *probes[16]; /* --probe EXPR: evaluated after the run (for graders) */
    int nprobes;
    const char *probe_out;  /* --probe-out FILE: where their values go */
    bool watch;             /* --watch: run the script again whenever it is saved */
    bool window;            /* --window: the picture in a window (SDL2) */
    bool no_preview;        /* --no-preview: no pictures in the terminal */
    const char *preview;    /* --preview FILE: rewrite this PNG instead */
    char usage[300];        /* the message of a usage error */
    int result_fd;          /* the supervised child's pipe to its parent, or -1 */
    uint64_t fail_alloc;    /* --fail-alloc N: allocation N fails (testing), 0 = none */
} Options;

/* The program: parse argv, run, return the exit status. */
int gfx_main(int argc, char **argv);

/* {====== Shared by the parts of the CLI ======} */

/* The defaults of the limits not given (--sandbox lowers them for grading). */
void cli_resolve_limits(Options *o);

/* Run what the options ask for in this process (on a thread with a C stack
 * deep enough for the depth limit); returns the exit status. */
int cli_run(Options *o);

/* Write the canvas to path inside the error boundary. path is a name in
 * the output folder, or the path cli_out_path gave for one. Returns 0, or
 * an exit code after printing why. */
int cli_save_canvas(Interp *I, const char *path);

/* The output directory's path for a file name (for messages). */
void cli_out_path(Interp *I, const char *file, char *buf, size_t cap);

/* Apply the options to a new interpreter (output folder, sandbox, -D, the
 * --frame mode). Returns 0, or an exit code after printing why. */
int cli_setup(Interp *I, const Options *o);

/* Run o's -e code or script file (or standard input) as gfxlab FILE does:
 * the diagnostics on stderr, the implicit NAME.png / NAME.gif, and
 * NAME.error.png with the picture so far when the script fails. Returns
 * the exit status. */
int cli_run_script(Interp *I, const Options *o);

/* The interactive prompt (repl.c): reads statements until end of input.
 * :reset and :undo replace the interpreter, so it takes its address. */
int cli_repl(Interp **I, const Options *o);

/* --watch (watch.c): run the script, and again whenever it is saved,
 * showing each result; until Ctrl-C (or the window is closed). */
int cli_watch(const Options *o);

/* --window for a plain run (watch.c): run, show the result in the window
 * and wait until it is closed. */
int cli_run_window(Interp *I, const Options *o);

/* {====== The supervised run (supervise.c, report.c) ======}
 * With --report, gfxlab forks: the child runs the script with its stdout
 * on a pipe and its results (every file written, then the error and the
 * counters) on another; the parent relays stdout up to the stdout limit,
 * waits for the child's exit status or signal, and writes the report. */

/* The child's account of its run, as the parent read it. */
typedef struct RunResult {
    bool finished;          /* the final record arrived */
    int code;               /* exit status the child gave */
    ErrorInfo err;          /* its error (msg, code, limit; loc, file below) */
    char err_file[512];     /* the error's file name ("" when not located) */
    bool located;
    uint64_t steps, peak_memory, stdout_total;
    RsOutput *out;          /* files written (paths owned) */
    int nout, cap_out;
} RunResult;

/* What the parent saw of the child. */
typedef struct Supervised {
    RunResult res;
    int status;             /* waitpid status */
    bool killed_wall;       /* the parent killed it at the wall-time backstop */
    struct rusage ru;       /* the child's resource use */
    double seconds;         /* wall time of the run */
    uint64_t stdout_seen;   /* bytes read from the child's stdout */
    char *kept;             /* the stdout kept (owned), kept_len bytes */
    size_t kept_len;
} Supervised;

/* Fork, run the options' job in the child and write the report in the
 * parent. Returns the exit status. */
int cli_supervise(Options *o);

/* The child's side (report.c): send a file written (or removed) ... */
void cli_result_output(void *fd, const RsOutput *o, bool removed);
/* ... and, at the end, the error and the counters of the run. */
void cli_result_finish(const Options *o, Interp *I, int rc, uint64_t stdout_total);

/* The parent's side (report.c): read the child's records (data, n bytes)
 * into r; a partial last line waits in *pending for more. */
void cli_result_read(RunResult *r, char **pending, size_t *npending, const char *data,
                     size_t n);
void cli_result_free(RunResult *r);

/* Write the report (atomically) of a supervised run with exit status rc;
 * returns 0, or -1 when the report could not be written (after saying why). */
int cli_write_report(const Options *o, const Supervised *s, int rc);

/* A report for a run that never started (a usage error): status, exit
 * code, message. Returns 0 or -1. */
int cli_write_usage_report(const Options *o, int rc);

#endif
