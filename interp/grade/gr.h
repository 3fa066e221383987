#ifndef GFX_GR_H
#define GFX_GR_H
/*
 * gr: what the parts of the grader share.
 *
 *   gr_spec.c   the grading builtins: evaluating a spec builds a GrSpec
 *   gr_run.c    running the reference and each submission as a sandboxed
 *               child process and reading what it left (GrRun)
 *   gr_check.c  scoring one run against the spec (GrSub, GrTest)
 *   gr_text.c   printed output: exact, by lines, by regular expression,
 *               numerically; the line diff
 *   gr_out.c    the result writers (Gradescope, TAP, JUnit, JSON, CSV) and
 *               reading a submission's JSON back (for --merge)
 *   gr_html.c   the HTML report
 *   gr_main.c   the command line, the class in parallel, shards, merging
 *
 * Memory: the driver allocates with gr_alloc and friends, which never
 * return NULL: running out of memory longjmps to the one boundary in
 * gr_grade_main (exit 70). Results are owned by the Grader and freed with it.
 */
#include "grade.h"
#include "gr_json.h"
#include "interp.h"
#include "image/compare.h"
#include "codec/load.h"

#include <setjmp.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>

typedef struct Grader Grader;

/* {====== Memory ======} */

void *gr_alloc(Grader *G, size_t n);                  /* zeroed */
void *gr_realloc(Grader *G, void *p, size_t n);
char *gr_strdup(Grader *G, const char *s);             /* NULL stays NULL */
char *gr_strndup(Grader *G, const char *s, size_t n);
char *gr_printf(Grader *G, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
_Noreturn void gr_oom(Grader *G);

/* A stream writing to memory (*buf, *n as open_memstream); fclose it, then
 * *buf is the text (malloc'ed). */
FILE *gr_memstream(Grader *G, char **buf, size_t *n);

/* A whole file as NUL-terminated text (at most max bytes; more is cut), or
 * NULL when it cannot be read. *len (may be NULL) gets its length. */
char *gr_read_file(Grader *G, const char *path, size_t max, size_t *len);

/* Copy a file as it is (results folders); false when it cannot be done. */
bool gr_copy_file(const char *from, const char *to);

/* Decoded images by name, each decoded once. */
typedef struct GrAnimCache {
    ImgAnim **anims;
    char **names;
    int n;
} GrAnimCache;

/* The image at path decoded (cached under name), or NULL with ctx->err. */
const ImgAnim *gr_cache_get(Grader *G, GrAnimCache *c, const char *name, const char *path,
                            RsCtx *ctx);
void gr_cache_free(GrAnimCache *c);

/* {====== The spec (gr_spec.c) ======} */

typedef enum GrKind {
    GK_RUNS,      /* the run ended well */
    GK_FAILS,     /* the run failed the expected way */
    GK_SAVES,     /* a named output was saved by the script itself */
    GK_MATCHES,   /* an image or GIF matches the reference's */
    GK_PRINTS,    /* printed output matches */
    GK_COMPUTES,  /* a value the submission computed */
    GK_FN         /* the spec's own function decides */
} GrKind;

typedef enum GrPrintMode { GP_EXACT, GP_LINES, GP_REGEX, GP_NUMBER } GrPrintMode;

/* One share of an image test's points: a region or a colour. */
typedef struct GrPart {
    bool is_color;
    int region[4];
    uint8_t color[4];
    char label[48];
} GrPart;

typedef struct GrCheck {
    GrKind kind;
    char *name;           /* output file (saves, matches), expression (computes) */
    char *ref_name;       /* matches: the reference's file (default: name) */
    bool implicit_ok;     /* saves, matches: the implicit NAME.png counts */
    CmpOpts o;            /* matches (o.mask points at mask) */
    CmpLimits l;
    RsImage *mask;        /* owned copy */
    GrPart *parts;        /* matches: partial credit per region or colour */
    int nparts;
    GrPrintMode mode;     /* prints */
    char *expect;         /* prints: the text or pattern (NULL: the reference's output);
                             computes: the expected value as JSON (NULL: the reference's) */
    double rel, abs;      /* prints (number mode), computes: tolerances */
    bool per_line;        /* prints: partial credit per line */
    char *status;         /* fails: the status expected */
    char *message;        /* fails: text the error message must contain */
    int line;             /* fails: the line it must be at (0: any) */
    Value fn;             /* GK_FN (kept reachable by the spec's global list) */
    CmpAnim *same;        /* matches: the reference against itself, for the whole picture
                             and each part (computed once: identical files reuse them) */
} GrCheck;

typedef struct GrTestSpec {
    char *name;
    double points;
    bool gate;
    char *visibility;     /* visible, hidden, after_due_date, after_published */
    GrCheck c;
} GrTestSpec;

/* Limits for the children; a run that reaches one fails. */
typedef struct GrLimits {
    double cpu;           /* seconds of CPU time */
    double steps;
    double memory_mib;
    int depth;
    int side;
    double pixels_mib;
    double stdout_bytes;  /* printed output kept */
    int files;            /* output files */
    double file_mib;      /* their total size */
} GrLimits;

typedef struct GrSpec {
    char *path, *dir;     /* the spec and its folder */
    char *ref_script;     /* path of the reference script, or NULL */
    char **ref_images;    /* pinned reference outputs (paths) */
    int nref_images;
    char *ref_stdout;     /* pinned printed output (path), or NULL */
    char **inputs;        /* files copied beside every run (paths) */
    int ninputs;
    char *main_name;      /* the submission's script name, or NULL: the only one */
    GrLimits lim;
    GrTestSpec *tests;
    int ntests;
    char **probes;        /* expressions of the computes tests */
    int nprobes;
    Grader *G;
} GrSpec;

/* Run the spec script in a fresh interpreter (kept in G->spec_interp for
 * the function checks). 0, or the exit status after printing the error. */
int gr_spec_load(Grader *G, const char *path);
void gr_spec_free(Grader *G);

/* {====== Runs (gr_run.c) ======} */

typedef struct GrOutput {
    char *path;           /* relative to the output folder */
    char kind[8];         /* png, gif, html, txt, ... */
    int64_t bytes;
    int w, h, frames;     /* images (0 when unknown) */
    char sha256[65];      /* "" when not computed */
    bool implicit;
} GrOutput;

typedef struct GrRun {
    /* set before the run */
    char *dir;            /* the run's folder: in/, out/, report.json */
    char *script;         /* the script's file name inside in/ */
    bool is_c;            /* a C program (gfxcc --run) */
    /* the child while it runs */
    pid_t pid;
    int fd_out, fd_err;   /* pipes, -1 when closed */
    double started;       /* monotonic */
    bool killed;          /* the grader stopped it */
    bool reaped;          /* wait_status holds its end already */
    const char *kill_limit;/* which limit the grader enforced ("stdout_bytes", "wall_time") */
    /* what it left */
    char *out_text;       /* printed output kept (NUL-terminated) */
    size_t out_len, out_total;
    bool out_truncated;
    char *err_text;       /* standard error kept */
    size_t err_len;
    int wait_status;
    char *status;         /* ok, syntax_error, runtime_error, io_error, usage_error, limit, signal */
    int exit_code;
    char *err_msg, *err_file;
    int err_line, err_col;
    char *limit_name;
    double limit_value;
    int sig;              /* signal number, 0 if none */
    GrOutput *outputs;
    int noutputs;
    double steps, peak_memory, cpu_seconds, seconds;
    GjDoc *probe;         /* what the probes computed (computes tests), or NULL */
} GrRun;

/* Make dir/in (a copy of the files at src: a script or a folder) and
 * dir/out; script is the name to run. 0, or -1 with why in G->msg. */
int gr_run_prepare(Grader *G, GrRun *r, const char *src, const char *script);

/* Start the child. 0, or -1 with why in G->msg. */
int gr_run_start(Grader *G, GrRun *r);

/* Read what the child printed (call when poll says its pipes are ready);
 * returns true while a pipe is still open. Enforces the stdout cap and the
 * wall-time safety net. */
bool gr_run_pump(Grader *G, GrRun *r);

/* Wait for the child, then read its report, outputs and probes. */
void gr_run_finish(Grader *G, GrRun *r);

/* Run to completion (the reference). */
void gr_run_sync(Grader *G, GrRun *r);

/* The output called name, or NULL. */
const GrOutput *gr_run_output(const GrRun *r, const char *name);

/* The full path of a file in the run's output folder. */
char *gr_run_out_path(Grader *G, const GrRun *r, const char *name);

void gr_run_free(GrRun *r);

/* Remove a folder and everything in it (never following links). */
void gr_rmtree(const char *path);

/* {====== Results (gr_check.c) ======} */

typedef enum GrStatus { GR_PASS, GR_FAIL, GR_ERROR, GR_SKIP } GrStatus;

typedef struct GrTest {
    char number[16];
    char *name;
    double score, max;
    GrStatus status;
    char *output;          /* what went wrong (or right), for people */
    char *visibility;
    char *figures;         /* an image test: its comparison as JSON (gr_cmp_json), else NULL */
    char *sub_file;        /* files in the submission's results folder, or NULL */
    char *ref_file;        /* in the reference folder */
    char *diff_file;
    char *text_diff;       /* prints: the diff of printed output, or NULL */
} GrTest;

typedef struct GrSub {
    char *name;            /* the submission's name (folder or file stem) */
    char *dirname;         /* its results folder's name (under --out) */
    char *path;            /* as given */
    char *script;          /* its script's file name */
    double score, max;
    GrRun run;             /* what the run left (outputs, status, ...) */
    char *source_line;     /* the line of its error, for the caret */
    GrTest *tests;
    int ntests;
    bool infra_error;      /* the submission could not be run at all (G->msg copied to output) */
    GrAnimCache decoded;   /* its images decoded once while it is checked */
    struct GrMemo *memo;   /* whole-picture comparisons done while it is checked */
    int nmemo;
    char *note;            /* why, when infra_error */
} GrSub;

/* Score a finished run (sets s->tests, score, max). The reference is G->ref. */
void gr_check_sub(Grader *G, GrSub *s);

/* {====== Printed output (gr_text.c) ======} */

/* How the submission's text compares with the expected: the fraction of
 * it that matches (1 or 0, or per line when per_line), and a message. For
 * GP_REGEX expect is the pattern (POSIX extended; ^ and $ match at line
 * ends); for the others the expected text. */
double gr_text_score(Grader *G, GrPrintMode mode, const char *expect, const char *got,
                     double rel, double abs, bool per_line, char **why);

/* Whether two number strings agree within the tolerance. */
bool gr_num_close(double a, double b, double rel, double abs);

/* A unified-style line diff of a and b ("-" expected, "+" got), at most
 * max_lines lines, or NULL when they are equal. */
char *gr_text_diff(Grader *G, const char *a, const char *b, int max_lines);

/* {====== Writing results (gr_out.c, gr_html.c) ======} */

/* Printed output the class-wide results keep of each submission (its own
 * results folder keeps all of it): the text is cut to this once the
 * submission's own files are written, and when results are read back. */
#define GR_CLASS_STDOUT (64u << 10)
void gr_clip_stdout(GrRun *r);

typedef enum GrFormat {
    GF_GRADESCOPE, GF_TAP, GF_JUNIT, GF_JSON, GF_CSV, GF_HTML, GF_NFORMATS
} GrFormat;

/* One submission's Gradescope results.json. */
void gr_write_gradescope(FILE *f, const GrSub *s);
/* The whole class. */
void gr_write_tap(FILE *f, Grader *G);
void gr_write_junit(FILE *f, Grader *G);
void gr_write_json(FILE *f, Grader *G);
void gr_write_csv(FILE *f, Grader *G);
/* One submission in full (the file --merge reads back). */
void gr_write_sub_json(FILE *f, const GrSub *s);
/* Read one back; false with why in G->msg. */
bool gr_read_sub_json(Grader *G, const char *path, GrSub *s);

/* The HTML report of the class at path (NULL: standard output); images are
 * referred to in the submissions' results folders beside it. */
int gr_write_html(Grader *G, const char *path);

/* {====== The grader ======} */

struct Grader {
    jmp_buf oom;           /* gr_oom lands here */
    char msg[1024];        /* the last problem, for people */
    /* options */
    const char *spec_path;
    const char **subs_in;  /* submissions as given */
    int nsubs_in;
    int jobs;
    const char *out_dir;   /* --out, or NULL */
    const char *formats[GF_NFORMATS];   /* --format NAME=FILE ("" = default place, "-" = stdout) */
    int tap_fd;            /* --format tap=fd:N, or -1 */
    int shard_k, shard_n;  /* 1-based; 0 = all */
    bool merge, quiet, keep, progress;
    bool failed_io;    /* a submission named could not be read, or a result not written */
    const char *work_root; /* --work, or NULL: $TMPDIR */
    const char *self;      /* this program, for the children */
    const char *gfxcc;     /* the C wrapper, or NULL when not found */
    /* state */
    char *work;            /* the temporary folder of all runs */
    GrSpec spec;
    Interp *spec_interp;
    GrRun ref;             /* the reference's run (or its pinned files) */
    bool ref_pinned;
    GrAnimCache ref_images;/* the reference's images, decoded when first compared */
    GrSub *subs;
    int nsubs;
    const char *title;     /* the spec's file name, for reports */
    char title_buf[256];
    char html_dir[4096];   /* the HTML report's folder when it holds the results */
};

/* The decoded reference image called name (cached), or NULL with why in
 * G->msg. */
const ImgAnim *gr_ref_image(Grader *G, const char *name);

/* The folder where a submission's results go (NULL without --out). */
char *gr_sub_dir(Grader *G, const GrSub *s);

/* Seconds on a monotonic clock. */
double gr_now(void);

#endif
