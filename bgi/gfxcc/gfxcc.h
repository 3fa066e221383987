#ifndef GFX_GFXCC_H
#define GFX_GFXCC_H
/*
 * gfxcc: compile a Turbo C / Borland C++ program unchanged against gfxbgi
 * with gcc or g++, and (--run) run it under supervision, writing the same
 * JSON report as gfxlab --report (docs/turboc.md).
 *
 *   gfxcc.c      options, usage, the two modes;
 *   cc_scan.c    what the source needs: the names it declares at file
 *                scope, void main, its include names, its use of far/near;
 *   cc_build.c   the build folder, the generated header, includes found
 *                whatever their case, the compiler command;
 *   cc_run.c     running the program: a fresh output folder, setrlimit,
 *                bubblewrap, its stdout, the status channel, the limits;
 *   cc_report.c  the report.
 *
 * Exit statuses are gfxlab's: 0 ok, 64 usage, 65 the program does not
 * compile, 70 it failed or reached a limit, 74 input/output.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum { CC_OK = 0, CC_USAGE = 64, CC_COMPILE = 65, CC_RUNTIME = 70, CC_IO = 74 };

/* Limits in force; 0 = none. */
typedef struct CcLimits {
    double cpu_seconds, wall_seconds, virtual_seconds;
    long long memory_bytes, stdout_bytes, output_files, output_bytes;
    long long steps, depth, max_side, max_pixel_bytes, frames;
} CcLimits;

/* The command line. Strings point into argv. */
typedef struct CcOptions {
    const char *source;        /* the program */
    const char *out;           /* -o: the executable (compile) or the output folder (--run) */
    const char *report;        /* --report FILE */
    const char *keys;          /* --keys TEXT */
    const char *keys_file;     /* --keys-file FILE */
    const char *name;          /* --name: base name of the screens (default: the source's) */
    bool run, sandbox, real_time, verbose, cxx_forced, c_forced;
    long key_idle_ms;          /* --key-idle, -1 = default */
    CcLimits lim;
    const char *cc_args[64];   /* extra compiler arguments (-O2, -lm, -DX, ...) */
    int ncc_args;
    char **prog_args;          /* after "--": the program's own arguments */
    int nprog_args;
} CcOptions;

/* {====== cc_scan.c ======} */

/* What the source file says about itself. */
typedef struct CcScan {
    char **names;              /* identifiers declared at file scope (owned) */
    int nnames;
    char **includes;           /* the names in its #include lines, as written (owned) */
    int nincludes;
    bool void_main;            /* "void main(" at file scope */
    bool keyword_far;          /* far/near/huge only ever used as Turbo C keywords */
} CcScan;

/* Scan a source file; 0, or -1 with a message in err. */
int cc_scan_file(const char *path, CcScan *sc, char *err, size_t cap);
void cc_scan_free(CcScan *sc);
bool cc_scan_declares(const CcScan *sc, const char *name);
/* Borland C++'s old for-scope: the source with each "for (int i = 0; ..."
 * turned into "int i; for (i = 0; ..." on the same line (a #line keeps the
 * file's name), so i lives on after the loop. NULL when nothing changed or
 * the file cannot be read; the caller frees it. */
char *cc_hoist_for(const char *path);

/* {====== cc_build.c ======} */

/* Where gfxcc's headers and library are: beside an installed gfxcc, at
 * fixed paths relative to its folder (so a copied tree works too), or for
 * a gfxcc in a build tree, the source tree's bgi/include and the build's
 * lib/libgfxbgi.a. */
typedef struct CcPaths {
    char include[4096];        /* graphics.h, conio.h, ... */
    char lib[4096];            /* libgfxbgi.a with the runtime in it */
} CcPaths;

/* false if they are not there (both fields are then ""). */
bool cc_find_paths(CcPaths *p);

/* Is the source C++ (.cpp, .CPP, .cxx, .cc; upper-case .C is DOS's C)? */
bool cc_is_cxx(const CcOptions *o);

/* Build the program into exe inside the build folder dir (made by the
 * caller). Compiler diagnostics go to stderr; on failure the first error is
 * copied into err (and its file, line and column). Returns CC_OK,
 * CC_COMPILE, or CC_IO/CC_USAGE with err set. */
typedef struct CcError {
    char message[1024];
    char file[1024];
    int line, column;          /* 0 when not located */
} CcError;
int cc_build(const CcOptions *o, const CcPaths *p, const char *dir, const char *exe, CcError *e);

/* {====== cc_run.c ======} */

/* What a run produced, for the report. */
typedef struct CcOutput {
    char path[1024];           /* relative to the output folder */
    bool implicit;             /* written by the library (screens, GIF, text) */
} CcOutput;

typedef struct CcResult {
    int exit_code;             /* gfxcc's exit status */
    const char *status;        /* "ok", "runtime_error", "limit", "signal", ... */
    CcError error;             /* message[0] == 0: none */
    char limit_name[64];       /* status "limit" */
    double limit_value;
    int signal;                /* status "signal" */
    int program_status;        /* the program's own exit status, -1 if none */
    CcOutput *outputs;
    int noutputs;
    char *out_text;            /* kept stdout (owned) */
    size_t out_kept;
    long long out_total;
    bool sandboxed;
    const char *isolation;     /* "bubblewrap" or "none" */
    double cpu_seconds, seconds;
    long long peak_memory;
} CcResult;

/* Run exe with the options; fills r. The output folder is made if needed. */
void cc_run(const CcOptions *o, const char *exe, const char *out_dir, CcResult *r);
void cc_result_free(CcResult *r);

/* {====== cc_report.c ======} */

/* Write the JSON report atomically; 0, or -1 (a message on stderr). */
int cc_write_report(const CcOptions *o, const char *out_dir, const CcResult *r);

/* {====== gfxcc.c ======} */

/* Print "gfxcc: message" on stderr. */
void cc_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#endif
