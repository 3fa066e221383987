/* cli: the gfxlab command line: options, running, the implicit output file
 * (see cli.h; the REPL is in repl.c, the JSON report in report.c). */
#include "cli.h"

#include "builtins/anim/bi_anim.h"
#include "builtins.h"
#include "diag.h"
#include "grade/grade.h"
#include "interp.h"
#include "codec/png_io.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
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
    "  -o, --out DIR       write output files to DIR (created if missing; default: .)\n"
    "  -D NAME=VALUE       define NAME for the script; a top-level 'let NAME = ...'\n"
    "                      keeps this value (VALUE: number, true/false, #colour or text)\n"
    "  --check             parse and resolve only; report the first error\n"
    "  -i, --repl          the interactive prompt even when input is not a terminal\n"
    "  --sandbox           for graders: files are read only inside the script's folder\n"
    "                      and written only inside the output folder (relative paths,\n"
    "                      no '..', no links out); default time limit 10 s\n"
    "  --report FILE       write a JSON summary of the run (status, error, outputs)\n"
    "  --frame N           render only frame N of a timeline, as a PNG\n"
    "  --probe EXPR        after the run, evaluate EXPR (repeatable; for graders)\n"
    "  --probe-out FILE    write the probes' values there as JSON\n"
    "  --max-steps N       stop after N steps (default 100000000)\n"
    "  --max-depth N       at most N nested calls (default 1000, at most 100000)\n"
    "  --max-time SECONDS  stop after this much wall time (default: no limit)\n"
    "  --max-memory MIB    memory limit (default 2048)\n"
    "  --max-side N        largest canvas or image side (default and maximum 16384)\n"
    "  --max-pixels MIB    largest canvas or image in MiB of RGBA (default and maximum 256)\n"
    "  --list-builtins     list every builtin function (--markdown for docs/builtins.md)\n"
    "  -q, --quiet         no notes on standard error\n"
    "  -h, --help          this help\n"
    "  --version           print the version\n"
    "\n"
    "exit status: 0 ok, 64 usage error, 65 syntax error, 70 runtime error or limit,\n"
    "74 input/output error.\n"
    "A script that saves nothing but draws leaves NAME.png (NAME: the script's file\n"
    "name, 'out' for -e and standard input) in the output directory.\n";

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

static int bad_usage(const char *fmt, const char *arg)
{
    fprintf(stderr, "gfxlab: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(try 'gfxlab --help')\n");
    return EXIT_USAGE;
}

/* Options that take a numeric limit. Returns 0, or an exit code. */
static int parse_limit(Options *o, const char *opt, const char *val)
{
    double d;
    if (!val)
        return bad_usage("option %s needs a value", opt);
    if (strcmp(opt, "--max-steps") == 0 && parse_number(val, 1, 1e18, &d))
        o->lim.max_steps = (uint64_t)d;
    else if (strcmp(opt, "--max-depth") == 0 && parse_number(val, 1, GFX_MAX_DEPTH, &d))
        o->lim.max_depth = (int)d;
    else if (strcmp(opt, "--max-time") == 0 && parse_number(val, 0.001, 1e9, &d))
        o->lim.max_seconds = d;
    else if (strcmp(opt, "--max-memory") == 0 && parse_number(val, 1, 1 << 20, &d))
        o->lim.max_memory = (size_t)d << 20;
    else if (strcmp(opt, "--max-side") == 0 && parse_number(val, 1, RS_MAX_SIDE, &d))
        o->lim.max_side = (int)d;
    else if (strcmp(opt, "--max-pixels") == 0 && parse_number(val, 1, 256, &d))
        o->lim.max_pixel_bytes = (size_t)d << 20;
    else if (strcmp(opt, "--frame") == 0 && parse_number(val, 0, 1e9, &d))
        o->frame = (long)d;
    else
        return bad_usage("bad value for option: %s", opt);
    return 0;
}

static int parse_define(Options *o, const char *arg)
{
    const char *eq = arg ? strchr(arg, '=') : NULL;
    if (!arg || !eq || eq == arg)
        return bad_usage("-D needs NAME=VALUE, got '%s'", arg ? arg : "");
    if (o->ndefs == 64)
        return bad_usage("too many -D options%s", "");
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
            return bad_usage("option %s needs code", a);
        o->code = next;
    } else if (strcmp(a, "-o") == 0 || strcmp(a, "--out") == 0) {
        if (!next)
            return bad_usage("option %s needs a directory", a);
        o->out_dir = next;
    } else if (strcmp(a, "--report") == 0) {
        if (!next)
            return bad_usage("option %s needs a file name", a);
        o->report = next;
    } else if (strcmp(a, "--probe") == 0 || strcmp(a, "--probe-out") == 0) {
        if (!next || (a[7] == 0 && o->nprobes == 16))
            return bad_usage("option %s needs a value (at most 16 probes)", a);
        if (a[7] == 0)
            o->probes[o->nprobes++] = next;
        else
            o->probe_out = next;
    } else if (strcmp(a, "-D") == 0) {
        int rc = parse_define(o, next);
        if (rc)
            return rc;
    } else if (strncmp(a, "-D", 2) == 0) {
        return parse_define(o, a + 2);
    } else if (strncmp(a, "--max-", 6) == 0 || strcmp(a, "--frame") == 0) {
        int rc = parse_limit(o, a, next);
        if (rc)
            return rc;
    } else {
        return bad_usage("unknown option '%s'", a);
    }
    (*i)++;
    return 0;
}

static int parse_flag(Options *o, const char *a, bool *handled)
{
    *handled = true;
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
    else
        *handled = false;
    return 0;
}

static int parse_args(Options *o, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->frame = -1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        bool handled;
        parse_flag(o, a, &handled);
        if (handled)
            continue;
        if (a[0] == '-' && a[1] != 0) {
            int rc = parse_option(o, argc, argv, &i);
            if (rc)
                return rc;
        } else if (!o->script) {
            o->script = a;
        } else {
            return bad_usage("more than one script given ('%s')", a);
        }
    }
    if (o->script && o->code)
        return bad_usage("give either a script file or -e CODE, not both%s", "");
    return 0;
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

static void apply_defines(Interp *I, const Options *o)
{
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
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode) ? 0 : -1;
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

typedef struct SaveJob {
    const char *path;
    int rc;
} SaveJob;

static void save_protected(Interp *I, void *ud)
{
    SaveJob *j = ud;
    j->rc = bi_save_png(I, j->path);
}

/* Write the canvas to path, inside the error boundary (composing the
 * layers may run out of memory). Returns 0, or an exit code after
 * printing why. */
int cli_save_canvas(Interp *I, const char *path)
{
    SaveJob j = {path, RS_OK};
    int rc = interp_pcall(I, save_protected, &j);
    if (rc) {
        diag_print(stderr, &I->err);
        return rc;
    }
    if (j.rc != RS_OK) {
        diag_plain(stderr, "%s", I->rs.err);
        return EXIT_IO;
    }
    interp_note_output(I, path);
    return EXIT_OK;
}

/* The output directory's path for a file name. */
void cli_out_path(Interp *I, const char *file, char *buf, size_t cap)
{
    if (I->out_dir[0])
        snprintf(buf, cap, "%s/%s", I->out_dir, file);
    else
        snprintf(buf, cap, "%s", file);
}

/* --frame N: frame N of the animation (with its onion skin) is NAME.png. */
static int frame_save(Interp *I, const Options *o, const char *stem)
{
    char file[300], full[4400];
    snprintf(file, sizeof file, "%s.png", stem);
    cli_out_path(I, file, full, sizeof full);
    if (bi_anim_save_frame(I, full) != RS_OK) {
        diag_plain(stderr, "%s", I->rs.err);
        return EXIT_USAGE;
    }
    interp_note_output(I, full);
    if (!o->quiet)
        fprintf(stderr, "gfxlab: wrote %s\n", full);
    return EXIT_OK;
}

/* A script that drew but saved nothing leaves NAME.png; one that recorded
 * timeline frames and saved nothing leaves NAME.gif. */
static int implicit_save(Interp *I, const Options *o, const char *name)
{
    char stem[256], file[300], full[4400];
    stem_of(name, stem, sizeof stem);
    if (o->frame >= 0)
        return frame_save(I, o, stem);
    bool anim = bi_anim_unsaved_frames(I) > 0;
    if ((!I->touched && !anim) || I->saved)
        return EXIT_OK;
    snprintf(file, sizeof file, anim ? "%s.gif" : "%s.png", stem);
    cli_out_path(I, file, full, sizeof full);
    int rc = EXIT_OK;
    if (anim && bi_anim_save_implicit(I, full) != RS_OK) {
        diag_plain(stderr, "%s", I->rs.err);
        rc = EXIT_IO;
    } else if (anim) {
        interp_note_output(I, full);
    } else {
        rc = cli_save_canvas(I, full);
    }
    if (rc == EXIT_OK && !o->quiet)
        fprintf(stderr, "gfxlab: wrote %s\n", full);
    return rc;
}

static int run_source(Interp *I, const Options *o, const char *name, char *text, size_t len)
{
    int rc = interp_run(I, name, text, len, false);
    fflush(I->out);
    if (rc) {
        diag_print(stderr, &I->err);
        return rc;
    }
    return implicit_save(I, o, o->script && strcmp(o->script, "-") != 0 ? o->script : "out");
}

static int run_file(Interp *I, const Options *o)
{
    bool std_in = strcmp(o->script, "-") == 0;
    FILE *f = std_in ? stdin : fopen(o->script, "rb");
    if (!f) {
        diag_plain(stderr, "cannot open '%s': %s", o->script, strerror(errno));
        return EXIT_IO;
    }
    size_t len = 0;
    char *text = read_all(f, &len);
    int err = errno;
    if (!std_in)
        fclose(f);
    if (!text) {
        diag_plain(stderr, "cannot read '%s': %s", o->script, strerror(err));
        return EXIT_IO;
    }
    if (!std_in) {
        free(I->script_dir);
        I->script_dir = dir_of(o->script);
    }
    int rc = run_source(I, o, std_in ? "<stdin>" : o->script, text, len);
    free(text);
    return rc;
}

/* {====== Entry ======} */

typedef struct Job {
    Options *o;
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

static int setup(Interp *I, const Options *o)
{
    if (o->out_dir) {
        if (make_dir(o->out_dir) != 0) {
            diag_plain(stderr, "cannot create output directory '%s': %s", o->out_dir,
                       strerror(errno));
            return EXIT_IO;
        }
        free(I->out_dir);
        I->out_dir = strdup(o->out_dir);
    }
    I->sandbox = o->sandbox;
    bi_anim_set_frame(I, o->frame);
    if (!o->quiet && isatty(2))
        bi_anim_set_progress(I, anim_progress, NULL);
    apply_defines(I, o);
    return 0;
}

static int check_only(Interp *I, const Options *o)
{
    bool std_in = strcmp(o->script, "-") == 0;
    FILE *f = std_in ? stdin : fopen(o->script, "rb");
    if (!f) {
        diag_plain(stderr, "cannot open '%s': %s", o->script, strerror(errno));
        return EXIT_IO;
    }
    size_t len = 0;
    char *text = read_all(f, &len);
    if (!std_in)
        fclose(f);
    if (!text) {
        diag_plain(stderr, "cannot read '%s'", o->script);
        return EXIT_IO;
    }
    int rc = interp_check(I, std_in ? "<stdin>" : o->script, text, len);
    if (rc)
        diag_print(stderr, &I->err);
    free(text);
    return rc;
}

static int run_job(Options *o)
{
    double t0 = interp_now();
    if (o->sandbox && o->lim.max_seconds <= 0)
        o->lim.max_seconds = 10;
    Interp *I = interp_new(&o->lim);
    if (!I) {
        diag_plain(stderr, "out of memory");
        return EXIT_RUNTIME;
    }
    int rc = setup(I, o);
    if (rc) {
        interp_free(I);
        return rc;
    }
    if (o->list_builtins)
        bi_write_reference(I, stdout, o->markdown);
    else if (o->code)
        rc = run_source(I, o, "<-e>", (char *)o->code, strlen(o->code));
    else if (o->script && o->check_only)
        rc = check_only(I, o);
    else if (o->script)
        rc = run_file(I, o);
    else if (o->repl || isatty(0))
        rc = cli_repl(I, o);
    else {
        o->script = "-";
        rc = run_file(I, o);
    }
    if (o->probe_out && rc == EXIT_OK && o->script && gr_probe_write(I, o->probes, o->nprobes,
                                                                      o->probe_out) != 0)
        diag_plain(stderr, "cannot write '%s'", o->probe_out);
    if (o->report)
        cli_write_report(o, I, rc, interp_now() - t0);
    interp_free(I);
    return rc;
}

static void *job_thread(void *ud)
{
    Job *j = ud;
    j->rc = run_job(j->o);
    return NULL;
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
            printf("gfxlab %s\n", GFX_VERSION);
            return EXIT_OK;
        }
    }
    int rc = parse_args(&o, argc, argv);
    if (rc)
        return rc;
    /* Deep recursion needs a deep C stack: run on a thread sized for the
     * depth limit (the memory is reserved, and used only if needed). */
    int depth = o.lim.max_depth ? o.lim.max_depth : GFX_DEFAULT_DEPTH;
    size_t stack = ((size_t)64 << 20) + (size_t)depth * 16384;
    Job job = {&o, 0};
    pthread_attr_t attr;
    pthread_t th;
    if (pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, stack) == 0 &&
        pthread_create(&th, &attr, job_thread, &job) == 0) {
        pthread_join(th, NULL);
        pthread_attr_destroy(&attr);
        return job.rc;
    }
    return run_job(&o);
}
