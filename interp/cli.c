/* cli: the gfxlab command line: options, running, the implicit output file
 * (see cli.h; the REPL is in repl.c, the JSON report in report.c). */
#define _GNU_SOURCE /* fopencookie */
#include "cli.h"

#include "builtins/anim/bi_anim.h"
#include "builtins.h"
#include "diag.h"
#include "grade/grade.h"
#include "interp.h"
#include "version.h"
#include "codec/png_io.h"
#include "view.h"
#include "window.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef GFX_VERSION
#define GFX_VERSION "0.0"
#endif

static const char usage_text[] =
    "usage: gfxlab [options] FILE      run a script (FILE - reads standard input)\n"
    "       gfxlab [options] -e CODE   run CODE\n"
    "       gfxlab                     interactive prompt (REPL)\n"
    "       gfxlab compare A B [...]   how alike two images are (gfxlab compare --help)\n"
    "       gfxlab grade SPEC SUB...   grade submissions (gfxlab grade --help)\n"
    "\n"
    "options:\n"
    "  -e CODE             run CODE instead of a script file\n"
    "  -o, --out DIR       write output files to DIR (created if missing; default: .)\n"
    "  -D NAME=VALUE       define NAME for the script; a top-level 'let NAME = ...'\n"
    "                      keeps this value (VALUE: number, true/false, #colour or text)\n"
    "  --check             parse and resolve only; report the first error\n"
    "  -i, --repl          the interactive prompt even when input is not a terminal\n"
    "  --sandbox           for graders: files are read only inside the output folder,\n"
    "                      the script's folder and the sample images, and written only\n"
    "                      inside the output folder (relative names, no '..', no links);\n"
    "                      lower default limits (marked [sandbox] below)\n"
    "  --report FILE       run supervised and write a JSON report of the run (status,\n"
    "                      error, limits, every file written, stdout), whatever happens\n"
    "  --frame N           render only frame N of a timeline, as a PNG (the script's own\n"
    "                      saves write nothing)\n"
    "  --probe EXPR        after the run, evaluate EXPR (repeatable; for graders)\n"
    "  --probe-out FILE    write the probes' values there as JSON\n"
    "  --watch             run FILE again whenever it is saved; show each picture or error\n"
    "  --window            show the picture in a window (with a script, the REPL or --watch)\n"
    "  --preview FILE      REPL and --watch: rewrite the PNG FILE after each change\n"
    "                      instead of showing the picture in the terminal\n"
    "  --no-preview        REPL and --watch: no pictures in the terminal\n"
    "limits (a run that reaches one stops with exit status 70):\n"
    "  --max-cpu SECONDS   CPU time of the run (default: none; [sandbox] 10)\n"
    "  --max-time SECONDS  wall time (default: none; [sandbox] 10 times the CPU limit)\n"
    "  --max-steps N       steps (default 100000000)\n"
    "  --max-depth N       nested calls (default 1000, at most 100000)\n"
    "  --max-memory MIB    memory (default 2048; [sandbox] 256)\n"
    "  --max-side N        largest canvas or image side (default and maximum 16384)\n"
    "  --max-pixels MIB    largest canvas or image in MiB of RGBA (default and maximum 256)\n"
    "  --max-stdout BYTES  printed output kept; more is dropped, not an error\n"
    "                      (default: all; [sandbox] and --report: 1048576)\n"
    "  --max-files N       files the run may write (default: any; [sandbox] 256)\n"
    "  --max-file-mib MIB  their total size (default: any; [sandbox] 64)\n"
    "  --max-string MIB    longest string, in MiB (default and maximum 1024)\n"
    "  --max-list N        most items in a list (default and maximum 268435456)\n"
    "other:\n"
    "  --list-builtins     list every builtin function (--markdown for docs/builtins.md)\n"
    "  -q, --quiet         no notes on standard error\n"
    "  -h, --help          this help\n"
    "  --version           print the version and the libraries it was built with\n"
    "  --fail-alloc N      for testing: make allocation N of the run fail (out of memory)\n"
    "\n"
    "exit status: 0 ok, 64 usage error, 65 syntax error, 70 runtime error or limit,\n"
    "74 input/output error.\n"
    "A script that saves nothing but draws leaves NAME.png (NAME: the script's file\n"
    "name, 'out' for -e and standard input) in the output directory; one that fails\n"
    "after drawing leaves NAME.error.png, the picture as far as it got.\n";

/* {====== Option parsing ======} */

static bool parse_number(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double d = strtod(s, &end);
    if (end == s || *end || errno || !(d >= lo && d <= hi))
        return false;
    *out = d;
    return true;
}

/* Say what is wrong with the command line (kept for the report). */
static int bad_usage(Options *o, const char *fmt, const char *arg)
{
    snprintf(o->usage, sizeof o->usage, fmt, arg);
    fprintf(stderr, "gfxlab: %s\n(try 'gfxlab --help')\n", o->usage);
    return EXIT_USAGE;
}

/* Options that take a numeric limit. Returns 0, or an exit code. */
static int parse_limit(Options *o, const char *opt, const char *val)
{
    double d;
    Limits *l = &o->lim;
    if (!val)
        return bad_usage(o, "option %s needs a value", opt);
    if (strcmp(opt, "--max-steps") == 0 && parse_number(val, 1, 1e18, &d))
        l->max_steps = (uint64_t)d;
    else if (strcmp(opt, "--max-depth") == 0 && parse_number(val, 1, GFX_MAX_DEPTH, &d))
        l->max_depth = (int)d;
    else if (strcmp(opt, "--max-time") == 0 && parse_number(val, 0.001, 1e9, &d))
        l->max_seconds = d;
    else if (strcmp(opt, "--max-cpu") == 0 && parse_number(val, 0.001, 1e9, &d))
        l->max_cpu = d;
    else if (strcmp(opt, "--max-memory") == 0 && parse_number(val, 1, 1 << 20, &d))
        l->max_memory = (size_t)d << 20;
    else if (strcmp(opt, "--max-side") == 0 && parse_number(val, 1, RS_MAX_SIDE, &d))
        l->max_side = (int)d;
    else if (strcmp(opt, "--max-pixels") == 0 && parse_number(val, 1, 256, &d))
        l->max_pixel_bytes = (size_t)d << 20;
    else if (strcmp(opt, "--max-stdout") == 0 && parse_number(val, 1, 1e18, &d))
        l->max_stdout = (uint64_t)d;
    else if (strcmp(opt, "--max-files") == 0 && parse_number(val, 1, 1e9, &d))
        l->max_files = (long)d;
    else if (strcmp(opt, "--max-file-mib") == 0 && parse_number(val, 1.0 / (1 << 20), 1 << 24, &d))
        l->max_file_bytes = (uint64_t)(d * (1 << 20) + 0.5);
    else if (strcmp(opt, "--max-string") == 0 && parse_number(val, 1.0 / (1 << 20), 1024, &d))
        l->max_string = (size_t)(d * (1 << 20));
    else if (strcmp(opt, "--max-list") == 0 && parse_number(val, 1, GFX_MAX_LIST, &d))
        l->max_list = (int)d;
    else if (strcmp(opt, "--frame") == 0 && parse_number(val, 0, 1e9, &d))
        o->frame = (long)d;
    else if (strcmp(opt, "--fail-alloc") == 0 && parse_number(val, 1, 1e18, &d))
        o->fail_alloc = (uint64_t)d;
    else
        return bad_usage(o, "bad value for option: %s", opt);
    return 0;
}

static int parse_define(Options *o, const char *arg)
{
    const char *eq = arg ? strchr(arg, '=') : NULL;
    if (!arg || !eq || eq == arg)
        return bad_usage(o, "-D needs NAME=VALUE, got '%s'", arg ? arg : "");
    if (o->ndefs == 64)
        return bad_usage(o, "too many -D options%s", "");
    o->defs[o->ndefs].name = arg;
    o->defs[o->ndefs].value = eq + 1;
    o->ndefs++;
    return 0;
}

static int parse_option(Options *o, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    const char *next = *i + 1 < argc ? argv[*i + 1] : NULL;
    if (strcmp(a, "-e") == 0) {
        if (!next)
            return bad_usage(o, "option %s needs code", a);
        o->code = next;
    } else if (strcmp(a, "-o") == 0 || strcmp(a, "--out") == 0) {
        if (!next)
            return bad_usage(o, "option %s needs a directory", a);
        o->out_dir = next;
    } else if (strcmp(a, "--report") == 0) {
        if (!next)
            return bad_usage(o, "option %s needs a file name", a);
        o->report = next;
    } else if (strcmp(a, "--probe") == 0 || strcmp(a, "--probe-out") == 0) {
        if (!next || (a[7] == 0 && o->nprobes == 16))
            return bad_usage(o, "option %s needs a value (at most 16 probes)", a);
        if (a[7] == 0)
            o->probes[o->nprobes++] = next;
        else
            o->probe_out = next;
    } else if (strcmp(a, "--preview") == 0) {
        if (!next)
            return bad_usage(o, "option %s needs a file name", a);
        o->preview = next;
    } else if (strcmp(a, "-D") == 0) {
        int rc = parse_define(o, next);
        if (rc)
            return rc;
    } else if (strncmp(a, "-D", 2) == 0) {
        return parse_define(o, a + 2);
    } else if (strncmp(a, "--max-", 6) == 0 || strcmp(a, "--frame") == 0 ||
               strcmp(a, "--fail-alloc") == 0) {
        int rc = parse_limit(o, a, next);
        if (rc)
            return rc;
    } else {
        return bad_usage(o, "unknown option '%s'", a);
    }
    (*i)++;
    return 0;
}

static bool parse_flag(Options *o, const char *a)
{
    if (strcmp(a, "--list-builtins") == 0)
        o->list_builtins = true;
    else if (strcmp(a, "--markdown") == 0)
        o->markdown = true;
    else if (strcmp(a, "--check") == 0)
        o->check_only = true;
    else if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0)
        o->quiet = true;
    else if (strcmp(a, "-i") == 0 || strcmp(a, "--repl") == 0)
        o->repl = true;
    else if (strcmp(a, "--sandbox") == 0)
        o->sandbox = true;
    else if (strcmp(a, "--watch") == 0)
        o->watch = true;
    else if (strcmp(a, "--window") == 0)
        o->window = true;
    else if (strcmp(a, "--no-preview") == 0)
        o->no_preview = true;
    else
        return false;
    return true;
}

/* The report's file name, looked for before parsing, so that a usage error
 * later on the command line still gets its report. */
static const char *find_report(int argc, char **argv)
{
    const char *r = NULL;
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--report") == 0)
            r = argv[++i];
        else if (strcmp(argv[i], "-e") == 0 || strcmp(argv[i], "-o") == 0 ||
                 strcmp(argv[i], "--out") == 0 || strcmp(argv[i], "-D") == 0)
            i++; /* their values are not options */
    return r;
}

/* --watch, --window: what they need and what they do not go with. */
static int check_live_options(Options *o)
{
    if (o->watch && (!o->script || strcmp(o->script, "-") == 0))
        return bad_usage(o, "--watch needs a script file to watch%s", "");
    if ((o->watch || o->window) && o->sandbox)
        return bad_usage(o, "%s is for working at your desk, not with --sandbox",
                         o->watch ? "--watch" : "--window");
    if (o->watch && (o->report || o->frame >= 0 || o->check_only))
        return bad_usage(o, "--watch does not go with %s",
                         o->report ? "--report" : o->frame >= 0 ? "--frame" : "--check");
    if (o->window && !win_supported())
        return bad_usage(o, "--window: this gfxlab was built without SDL2 (install libsdl2-dev "
                         "and build again)%s", "");
    return 0;
}

static int parse_args(Options *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->frame = -1;
    o->result_fd = -1;
    o->report = find_report(argc, argv);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (parse_flag(o, a))
            continue;
        if (a[0] == '-' && a[1] != 0) {
            int rc = parse_option(o, argc, argv, &i);
            if (rc)
                return rc;
        } else if (!o->script) {
            o->script = a;
        } else {
            return bad_usage(o, "more than one script given ('%s')", a);
        }
    }
    if (o->script && o->code)
        return bad_usage(o, "give either a script file or -e CODE, not both%s", "");
    return check_live_options(o);
}

void cli_resolve_limits(Options *o)
{
    Limits *l = &o->lim;
    if (o->sandbox) {
        if (l->max_cpu <= 0)
            l->max_cpu = 10;
        if (l->max_seconds <= 0)
            l->max_seconds = 10 * l->max_cpu;
        if (!l->max_memory)
            l->max_memory = (size_t)256 << 20;
        if (!l->max_files)
            l->max_files = 256;
        if (!l->max_file_bytes)
            l->max_file_bytes = (uint64_t)64 << 20;
    }
    if (!l->max_stdout && (o->sandbox || o->report))
        l->max_stdout = 1048576;
}

/* {====== Running ======} */

static char *read_all(FILE *f, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) {
            if (ferror(f)) {
                free(buf);
                return NULL;
            }
            break;
        }
        if (cap >= ((size_t)64 << 20)) {
            free(buf);
            errno = EFBIG;
            return NULL;
        }
        char *nb = realloc(buf, cap * 2);
        if (!nb)
            free(buf);
        buf = nb;
        cap *= 2;
    }
    if (buf)
        *len = n;
    return buf;
}

/* An error outside the script (no location): printed, and kept as the
 * run's error for the report. Returns code. */
static int run_error(Interp *I, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int run_error(Interp *I, int code, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (I) {
        memset(&I->err, 0, sizeof I->err);
        I->err.code = code;
        snprintf(I->err.msg, sizeof I->err.msg, "%s", msg);
    }
    diag_plain(stderr, "%s", msg);
    return code;
}

/* The value of -D NAME=VALUE: a number, true/false/nil, a #colour or text. */
static Value define_value(Interp *I, const char *s)
{
    char *end;
    double d = strtod(s, &end);
    if (end != s && *end == 0)
        return val_num(d);
    if (strcmp(s, "true") == 0 || strcmp(s, "false") == 0)
        return val_bool(s[0] == 't');
    if (strcmp(s, "nil") == 0)
        return val_nil();
    const BiConst *c = bi_lookup_const(I, s);
    if (c)
        return c->value;
    return val_cstr(I, s);
}

/* -D definitions, run inside interp_pcall (they allocate). */
static void apply_defines(Interp *I, void *ud)
{
    const Options *o = ud;
    for (int i = 0; i < o->ndefs; i++) {
        char name[128];
        size_t n = (size_t)(o->defs[i].value - 1 - o->defs[i].name);
        snprintf(name, sizeof name, "%.*s", (int)(n < 127 ? n : 127), o->defs[i].name);
        interp_define(I, name, define_value(I, o->defs[i].value));
    }
}

static int make_dir(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s", dir);
    for (char *p = path + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = 0;
        if (mkdir(path, 0777) != 0 && errno != EEXIST)
            return -1;
        *p = '/';
    }
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
        return -1;
    struct stat st;
    if (stat(path, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

/* Directory part of a path ("" for a bare file name). */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return strdup("");
    if (slash == path)
        return strdup("/");
    return strndup(path, (size_t)(slash - path));
}

/* Base name without the .gfx extension. */
static void stem_of(const char *path, char *buf, size_t cap)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    snprintf(buf, cap, "%s", base);
    char *dot = strrchr(buf, '.');
    if (dot && dot != buf)
        *dot = 0;
}

/* {====== Saving outside the script ======} */

typedef struct SaveJob {
    const char *name;       /* in the output folder */
    bool frame;             /* --frame N: the one frame, else the canvas */
} SaveJob;

static void save_protected(Interp *I, void *ud)
{
    SaveJob *j = ud;
    int rc = j->frame ? bi_anim_save_frame(I, j->name) : bi_save_png(I, j->name);
    if (rc == RS_STOP || I->rs.stopped)
        interp_rs_fail(I, RS_STOP); /* a limit reached while saving is that limit */
    if (rc != RS_OK && strstr(I->rs.err, "out of memory"))
        interp_rs_fail(I, RS_ERR);
    if (rc != RS_OK)
        interp_raise(I, j->frame ? EXIT_USAGE : EXIT_IO, NULL, "%s", I->rs.err);
}

/* The name in the output folder of a path made by cli_out_path. */
static const char *out_name(Interp *I, const char *path)
{
    size_t n = strlen(I->out_dir);
    if (n && strncmp(path, I->out_dir, n) == 0 && path[n] == '/')
        return path + n + 1;
    return path;
}

static int save_job(Interp *I, SaveJob *j)
{
    int rc = interp_pcall(I, save_protected, j);
    if (rc)
        diag_print(stderr, &I->err);
    return rc;
}

int cli_save_canvas(Interp *I, const char *path)
{
    SaveJob j = {out_name(I, path), false};
    return save_job(I, &j);
}

/* The output directory's path for a file name. */
void cli_out_path(Interp *I, const char *file, char *buf, size_t cap)
{
    if (I->out_dir[0])
        snprintf(buf, cap, "%s/%s", I->out_dir, file);
    else
        snprintf(buf, cap, "%s", file);
}

/* Did the script draw anything? A canvas it made counts; a document that
 * only measuring or reading created (one black layer, nothing else) not. */
static bool drew(Interp *I)
{
    if (!I->touched)
        return false;
    if (I->canvas_made || !I->doc)
        return I->canvas_made;
    const ImgDoc *d = I->doc;
    const ImgLayer *l = d->layers[0];
    if (d->nlayers != 1 || !l->img || l->mask || l->adjust)
        return true;
    for (int y = 0; y < d->h; y++) {
        const uint8_t *p = rs_px(l->img, 0, y);
        for (int x = 0; x < d->w; x++, p += 4)
            if (p[0] || p[1] || p[2] || p[3] != 255)
                return true;
    }
    return false;
}

/* --frame N: frame N of the animation (with its onion skin) is NAME.png. */
static int frame_save(Interp *I, const Options *o, const char *stem)
{
    char file[300], full[4400];
    snprintf(file, sizeof file, "%s.png", stem);
    cli_out_path(I, file, full, sizeof full);
    SaveJob j = {file, true};
    int rc = save_job(I, &j);
    if (rc == EXIT_OK && !o->quiet)
        fprintf(stderr, "gfxlab: wrote %s\n", full);
    return rc;
}

/* A script that drew but saved nothing leaves NAME.png; one that recorded
 * timeline frames and saved nothing leaves NAME.gif. */
static int implicit_save(Interp *I, const Options *o, const char *name)
{
    char stem[256], file[300], full[4400];
    stem_of(name, stem, sizeof stem);
    I->files->discard = false; /* --frame N: the one frame is written */
    I->files->implicit = true;
    if (o->frame >= 0)
        return frame_save(I, o, stem);
    bool anim = bi_anim_unsaved_frames(I) > 0;
    if ((!anim && !drew(I)) || I->saved)
        return EXIT_OK;
    snprintf(file, sizeof file, anim ? "%s.gif" : "%s.png", stem);
    cli_out_path(I, file, full, sizeof full);
    int rc = EXIT_OK;
    if (anim && bi_anim_save_implicit(I, file) != RS_OK) {
        if (I->rs.stopped) {
            SaveJob j = {file, false}; /* raise the limit it reached, for the report */
            I->rs.stopped = 0;
            rc = save_job(I, &j);
        } else {
            rc = run_error(I, EXIT_IO, "%s", I->rs.err);
        }
    } else if (!anim) {
        rc = cli_save_canvas(I, file);
    }
    if (rc == EXIT_OK && !o->quiet)
        fprintf(stderr, "gfxlab: wrote %s\n", full);
    return rc;
}

/* A script that failed after drawing leaves NAME.error.png: the picture as
 * far as it got (not under --sandbox, whose outputs are what the script
 * saved, nor for --frame, nor after a limit, past which a run writes
 * nothing). */
static void error_picture(Interp *I, const Options *o, const char *name)
{
    if (!drew(I) || !interp_doc_peek(I) || o->sandbox || o->frame >= 0 || I->err.limit != RS_LIMIT_NONE)
        return;
    char stem[256], file[300], full[4400], err[300];
    stem_of(name, stem, sizeof stem);
    snprintf(file, sizeof file, "%s.error.png", stem);
    cli_out_path(I, file, full, sizeof full);
    I->files->implicit = true;
    if (view_save_png(I, file, err, sizeof err) != RS_OK) {
        diag_plain(stderr, "%s", err);
        return;
    }
    if (!o->quiet)
        fprintf(stderr, "gfxlab: wrote %s (the picture as far as the script got)\n", full);
}

static int run_source(Interp *I, const Options *o, const char *name, char *text, size_t len)
{
    int rc = interp_run(I, name, text, len, false);
    fflush(I->out);
    const char *stem = o->script && strcmp(o->script, "-") != 0 ? o->script : "out";
    if (rc) {
        diag_print(stderr, &I->err);
        if (rc != EXIT_SYNTAX)
            error_picture(I, o, stem);
        return rc;
    }
    return implicit_save(I, o, stem);
}

/* The script's text (o->script, "-" for standard input). */
static char *read_script(Interp *I, const Options *o, size_t *len, int *rc)
{
    bool std_in = strcmp(o->script, "-") == 0;
    FILE *f = std_in ? stdin : fopen(o->script, "rb");
    if (!f) {
        *rc = run_error(I, EXIT_IO, "cannot open '%s': %s", o->script, strerror(errno));
        return NULL;
    }
    char *text = read_all(f, len);
    int err = errno;
    if (!std_in)
        fclose(f);
    if (!text)
        *rc = run_error(I, EXIT_IO, "cannot read '%s': %s", o->script, strerror(err));
    return text;
}

static int run_file(Interp *I, const Options *o)
{
    size_t len = 0;
    int rc = 0;
    char *text = read_script(I, o, &len, &rc);
    if (!text)
        return rc;
    bool std_in = strcmp(o->script, "-") == 0;
    rc = run_source(I, o, std_in ? "<stdin>" : o->script, text, len);
    free(text);
    return rc;
}

static int check_only(Interp *I, const Options *o)
{
    size_t len = 0;
    int rc = 0;
    char *text = read_script(I, o, &len, &rc);
    if (!text)
        return rc;
    rc = interp_check(I, strcmp(o->script, "-") == 0 ? "<stdin>" : o->script, text, len);
    if (rc)
        diag_print(stderr, &I->err);
    free(text);
    return rc;
}

/* {====== Printed output ======}
 * print() writes through a stream that counts every byte and keeps only the
 * first max_stdout of them (more is dropped, not an error). */

typedef struct OutCount {
    FILE *to;               /* the real stdout */
    uint64_t total, limit;  /* bytes printed; kept at most limit (0 = all) */
} OutCount;

static ssize_t out_write(void *cookie, const char *buf, size_t n)
{
    OutCount *c = cookie;
    uint64_t room = !c->limit ? n : c->total >= c->limit ? 0 : c->limit - c->total;
    size_t keep = room < n ? (size_t)room : n;
    c->total += n;
    if (keep && fwrite(buf, 1, keep, c->to) != keep)
        return -1;
    return (ssize_t)n;
}

static int out_close(void *cookie)
{
    return fflush(((OutCount *)cookie)->to);
}

/* {====== Entry ======} */

typedef struct Job {
    Options *o;
    size_t stack;           /* bytes of C stack the job runs on */
    int rc;
} Job;

/* "frame k/n" on one line of the terminal while a long timeline renders. */
static void anim_progress(void *ud, int done, int total)
{
    (void)ud;
    if (done < 0)
        fputc('\n', stderr);
    else
        fprintf(stderr, "\rframe %d/%d", done, total);
    fflush(stderr);
}

int cli_setup(Interp *I, const Options *o)
{
    if (o->out_dir) {
        if (make_dir(o->out_dir) != 0)
            return run_error(I, EXIT_IO, "cannot create output directory '%s': %s", o->out_dir,
                             strerror(errno));
        free(I->out_dir);
        I->out_dir = strdup(o->out_dir);
    }
    if (o->script && strcmp(o->script, "-") != 0) {
        free(I->script_dir);
        I->script_dir = dir_of(o->script);
    }
    if (!I->out_dir || !I->script_dir ||
        interp_set_files(I, I->out_dir, I->script_dir, o->sandbox) != 0)
        return run_error(I, EXIT_RUNTIME, "out of memory");
    I->sandbox = o->sandbox;
    I->files->discard = o->frame >= 0; /* --frame N writes only the frame */
    if (o->result_fd >= 0) {
        I->files->on_output = cli_result_output;
        I->files->on_output_ud = (void *)&o->result_fd;
    }
    bi_anim_set_frame(I, o->frame);
    if (!o->quiet && isatty(2))
        bi_anim_set_progress(I, anim_progress, NULL);
    if (interp_pcall(I, apply_defines, (void *)o) != 0) {
        diag_print(stderr, &I->err);
        return I->err.code;
    }
    return 0;
}

/* What the options ask for. The REPL may replace the interpreter (:reset,
 * :undo), so it goes by address. */
static int run_what(Interp **pI, Options *o)
{
    Interp *I = *pI;
    if (o->list_builtins) {
        bi_write_reference(I, stdout, o->markdown);
        return 0;
    }
    if (o->script && o->check_only)
        return check_only(I, o);
    if (!o->code && !o->script && (o->repl || isatty(0)))
        return cli_repl(pI, o);
    if (!o->code && !o->script)
        o->script = "-";
    return o->window ? cli_run_window(I, o) : cli_run_script(I, o);
}

int cli_run_script(Interp *I, const Options *o)
{
    if (o->code)
        return run_source(I, o, "<-e>", (char *)o->code, strlen(o->code));
    return run_file(I, o);
}

static int run_job(Options *o, size_t stack)
{
    if (o->watch)
        return cli_watch(o);
    Interp *I = interp_new(&o->lim);
    if (!I) {
        if (o->result_fd >= 0)
            cli_result_finish(o, NULL, EXIT_RUNTIME, 0);
        return run_error(NULL, EXIT_RUNTIME, "out of memory");
    }
    /* calls stop with an error while 8 MiB of the stack are left for the
     * deepest builtin (codecs, FreeType) rather than overflow it */
    I->stack_base = interp_stack_here();
    I->stack_room = stack > ((size_t)16 << 20) ? stack - ((size_t)8 << 20) : stack / 2;
    if (o->fail_alloc)
        I->fail_at = I->alloc_count + o->fail_alloc;
    OutCount oc = {stdout, 0, o->lim.max_stdout};
    cookie_io_functions_t io = {NULL, out_write, NULL, out_close};
    FILE *out = fopencookie(&oc, "w", io);
    if (out)
        I->out = out;
    int rc = cli_setup(I, o);
    if (!rc)
        rc = run_what(&I, o);
    if (o->probe_out && rc == EXIT_OK && o->script && gr_probe_write(I, o->probes, o->nprobes,
                                                                      o->probe_out) != 0)
        diag_plain(stderr, "cannot write '%s'", o->probe_out);
    fflush(I->out);
    if (oc.limit && oc.total > oc.limit && !o->quiet && o->result_fd < 0)
        fprintf(stderr, "gfxlab: printed output past %llu bytes was dropped (%llu bytes in all)\n",
                (unsigned long long)oc.limit, (unsigned long long)oc.total);
    if (o->result_fd >= 0)
        cli_result_finish(o, I, rc, oc.total);
    if (o->fail_alloc && I->alloc_count < I->fail_at) /* where a sweep ends (tests/oom) */
        fprintf(stderr, "gfxlab: --fail-alloc: the run made %llu allocations\n",
                (unsigned long long)(o->fail_alloc - (I->fail_at - I->alloc_count)));
    interp_free(I);
    if (out)
        fclose(out);
    return rc;
}

static void *job_thread(void *ud)
{
    Job *j = ud;
    j->rc = run_job(j->o, j->stack);
    return NULL;
}

/* The main thread's stack grows on demand up to RLIMIT_STACK, and Linux
 * leaves at least 128 MiB free below it when a program starts (the gap
 * before the first mapping). A stack that fits in that gap needs only the
 * soft limit raised: no thread to start and hand the run over to, which
 * on a busy machine costs a wait for a core. The old limit is put back for
 * the processes the run starts. */
enum { MAIN_STACK_MAX = 112 << 20 };

static bool main_stack_fits(size_t stack, struct rlimit *old)
{
    if (getrlimit(RLIMIT_STACK, old) != 0)
        return false;
    if (old->rlim_cur == RLIM_INFINITY || old->rlim_cur >= stack)
        return true;
    if (stack > MAIN_STACK_MAX || (old->rlim_max != RLIM_INFINITY && old->rlim_max < stack))
        return false;
    struct rlimit rl = {stack, old->rlim_max};
    return setrlimit(RLIMIT_STACK, &rl) == 0;
}

int cli_run(Options *o)
{
    /* Deep recursion needs a deep C stack: the main thread's where it fits,
     * else a thread sized for the depth limit (the memory is reserved, and
     * used only if needed). */
    int depth = o->lim.max_depth ? o->lim.max_depth : GFX_DEFAULT_DEPTH;
    size_t stack = ((size_t)64 << 20) + (size_t)depth * 16384;
    struct rlimit old;
    if (main_stack_fits(stack, &old)) {
        int rc = run_job(o, stack);
        setrlimit(RLIMIT_STACK, &old);
        return rc;
    }
    Job job = {o, stack, 0};
    pthread_attr_t attr;
    pthread_t th;
    if (pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, stack) == 0 &&
        pthread_create(&th, &attr, job_thread, &job) == 0) {
        pthread_join(th, NULL);
        pthread_attr_destroy(&attr);
        return job.rc;
    }
    struct rlimit rl; /* no thread: the main thread's stack */
    bool known = getrlimit(RLIMIT_STACK, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY;
    return run_job(o, known ? (size_t)rl.rlim_cur : ((size_t)8 << 20));
}

int gfx_main(int argc, char **argv)
{
    Options o;
    if (argc > 1 && strcmp(argv[1], "compare") == 0)
        return gr_compare_main(argc - 1, argv + 1);
    if (argc > 1 && strcmp(argv[1], "grade") == 0)
        return gr_grade_main(argc - 1, argv + 1);
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(usage_text, stdout);
            return EXIT_OK;
        }
        if (strcmp(argv[i], "--version") == 0) {
            gfx_write_version(stdout);
            return EXIT_OK;
        }
    }
    int rc = parse_args(&o, argc, argv);
    if (rc) {
        if (o.report)
            cli_write_usage_report(&o, rc);
        return rc;
    }
    cli_resolve_limits(&o);
    if (o.report)
        return cli_supervise(&o);
    return cli_run(&o);
}
