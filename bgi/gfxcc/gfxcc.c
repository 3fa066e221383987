/* gfxcc: the command (see gfxcc.h and docs/turboc.md). */
#include "gfxcc.h"

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char usage[] =
    "usage: gfxcc [options] PROGRAM.c [-o EXECUTABLE] [compiler options]\n"
    "       gfxcc --run [options] PROGRAM.c [-o DIR] [-- program arguments]\n"
    "Compiles a Turbo C / Borland C++ program (.c, .C, .cpp, .CPP) unchanged with gcc or\n"
    "g++ against gfxlab's graphics.h; with --run, compiles and runs it: every screen it\n"
    "shows is kept in DIR as NAME-1.png, NAME-2.png, ..., NAME.png (the last one), NAME.gif\n"
    "when it animates with delay, and what it prints in NAME.txt.\n"
    "\n"
    "  -o FILE|DIR         the executable (default: PROGRAM without .c) or, with --run,\n"
    "                      the output folder the program runs in (default: .)\n"
    "  --run               compile into a temporary folder and run\n"
    "  --keys \"a b ESC\"    keys for getch/getche/kbhit: characters, key names (ESC, ENTER,\n"
    "                      SPACE, TAB, BACKSPACE, UP, DOWN, LEFT, RIGHT, HOME, END, PGUP,\n"
    "                      PGDN, INS, DEL, F1..F10) and pauses (500ms, 2s)\n"
    "  --keys-file FILE    the same, read from a file\n"
    "  --key-idle MS       virtual time a key read waits once the keys have run out, then\n"
    "                      it returns Esc (default 3000)\n"
    "  --real-time         delay really sleeps (default: the clock is virtual)\n"
    "  --name NAME         base name of the files the run writes (default: PROGRAM's)\n"
    "  --sandbox           for graders: lower default limits, and isolation with\n"
    "                      bubblewrap (no network, read-only system, only DIR writable)\n"
    "  --report FILE       write a JSON summary of the run (status, error, outputs)\n"
    "  --max-cpu SECONDS   CPU time (default: none; 10 under --sandbox)\n"
    "  --max-time SECONDS  wall time (default: none; 60 under --sandbox)\n"
    "  --max-vtime SECONDS virtual time: delays and key waits (default 600)\n"
    "  --max-frames N      animation frames (default 1000)\n"
    "  --max-memory MIB    address space (default: none; 256 under --sandbox)\n"
    "  --max-stdout BYTES  printed output kept for the report (default 1048576)\n"
    "  --max-files N       files the run may write (default 1000; 100 under --sandbox)\n"
    "  --max-file-mib MIB  size of the files it writes (default: none; 64 under --sandbox)\n"
    "  --max-steps N, --max-depth N, --max-side N, --max-pixels MIB\n"
    "                      accepted for gfxlab's sake; a C program is not counted in steps\n"
    "  --c, --c++          the language, whatever the file's extension\n"
    "  -v                  show the compiler command\n"
    "  compiler options    -O2, -DNAME, -Iinclude, -lfoo, -W...: passed to gcc/g++\n"
    "\n"
    "Exit status: 0 ok, 64 usage error, 65 the program does not compile, 70 it failed,\n"
    "crashed or reached a limit, 74 input/output error.\n";

void cc_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("gfxcc: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* {====== Options ======} */

static bool number(const char *s, double lo, double hi, double *v)
{
    char *end;
    if (!s || !*s)
        return false;
    errno = 0;
    *v = strtod(s, &end);
    return !*end && errno == 0 && *v >= lo && *v <= hi;
}

/* A --max-* option with its value into o->lim; false if it is not one or
 * the value is bad (err says which). */
static bool limit_option(const char *opt, const char *val, CcLimits *l, char *err, size_t cap)
{
    static const struct {
        const char *name;
        double lo, hi, scale;
        int field;
    } rows[] = {
        {"--max-cpu", 0.001, 1e7, 1, 0}, {"--max-time", 0.001, 1e7, 1, 1},
        {"--max-vtime", 0.001, 1e9, 1, 2}, {"--max-memory", 1, 1 << 20, 1048576, 3},
        {"--max-stdout", 0, 1e12, 1, 4}, {"--max-files", 1, 1e9, 1, 5},
        {"--max-file-mib", 1, 1 << 20, 1048576, 6}, {"--max-steps", 1, 1e18, 1, 7},
        {"--max-depth", 1, 1e9, 1, 8}, {"--max-side", 1, 16384, 1, 9},
        {"--max-pixels", 1, 256, 1048576, 10}, {"--max-frames", 1, 1e9, 1, 11},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        if (strcmp(opt, rows[i].name) != 0)
            continue;
        double v;
        if (!number(val, rows[i].lo, rows[i].hi, &v)) {
            snprintf(err, cap, "%s needs a number from %g to %g, got '%s'", opt, rows[i].lo,
                     rows[i].hi, val ? val : "");
            return false;
        }
        double s = v * rows[i].scale;
        switch (rows[i].field) {
        case 0: l->cpu_seconds = s; break;
        case 1: l->wall_seconds = s; break;
        case 2: l->virtual_seconds = s; break;
        case 3: l->memory_bytes = (long long)s; break;
        case 4: l->stdout_bytes = (long long)s; break;
        case 5: l->output_files = (long long)s; break;
        case 6: l->output_bytes = (long long)s; break;
        case 7: l->steps = (long long)s; break;
        case 8: l->depth = (long long)s; break;
        case 9: l->max_side = (long long)s; break;
        case 10: l->max_pixel_bytes = (long long)s; break;
        default: l->frames = (long long)s; break;
        }
        return true;
    }
    snprintf(err, cap, "unknown option '%s'", opt);
    return false;
}

/* Options that take a value, and whether a compiler option does. */
static const char *const valued[] = {"-o", "--report", "--keys", "--keys-file", "--name",
                                     "--key-idle", NULL};

static int parse_args(int argc, char **argv, CcOptions *o, char *err, size_t cap)
{
    memset(o, 0, sizeof *o);
    o->key_idle_ms = -1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        bool takes = false;
        for (int k = 0; valued[k]; k++)
            takes |= strcmp(a, valued[k]) == 0;
        if (takes && !val) {
            snprintf(err, cap, "%s needs a value", a);
            return -1;
        }
        if (strcmp(a, "--") == 0) {
            o->prog_args = argv + i + 1;
            o->nprog_args = argc - i - 1;
            break;
        } else if (strcmp(a, "-o") == 0)
            o->out = argv[++i];
        else if (strcmp(a, "--report") == 0)
            o->report = argv[++i];
        else if (strcmp(a, "--keys") == 0)
            o->keys = argv[++i];
        else if (strcmp(a, "--keys-file") == 0)
            o->keys_file = argv[++i];
        else if (strcmp(a, "--name") == 0)
            o->name = argv[++i];
        else if (strcmp(a, "--key-idle") == 0) {
            double v;
            if (!number(argv[++i], 0, 86400000, &v)) {
                snprintf(err, cap, "--key-idle needs milliseconds, got '%s'", argv[i]);
                return -1;
            }
            o->key_idle_ms = (long)v;
        } else if (strcmp(a, "--run") == 0)
            o->run = true;
        else if (strcmp(a, "--sandbox") == 0)
            o->sandbox = true;
        else if (strcmp(a, "--real-time") == 0)
            o->real_time = true;
        else if (strcmp(a, "-v") == 0 || strcmp(a, "--verbose") == 0)
            o->verbose = true;
        else if (strcmp(a, "--c++") == 0)
            o->cxx_forced = true;
        else if (strcmp(a, "--c") == 0)
            o->c_forced = true;
        else if (strncmp(a, "--max-", 6) == 0) {
            if (!limit_option(a, val, &o->lim, err, cap))
                return -1;
            i++;
        } else if (strncmp(a, "--", 2) == 0) {
            snprintf(err, cap, "unknown option '%s' (gfxcc --help lists them)", a);
            return -1;
        } else if (a[0] == '-' && a[1]) {
            if (o->ncc_args >= 60) {
                snprintf(err, cap, "too many compiler options");
                return -1;
            }
            o->cc_args[o->ncc_args++] = a;
        } else if (o->source) {
            snprintf(err, cap, "one program at a time ('%s' and '%s')", o->source, a);
            return -1;
        } else
            o->source = a;
    }
    if (!o->source) {
        snprintf(err, cap, "no program given");
        return -1;
    }
    return 0;
}

/* The limits in force where none was given (the report lists them). */
static void limit_defaults(CcOptions *o)
{
    CcLimits *l = &o->lim;
    if (l->frames <= 0)
        l->frames = 1000;
    if (l->virtual_seconds <= 0)
        l->virtual_seconds = 600;
    if (l->stdout_bytes <= 0)
        l->stdout_bytes = 1 << 20;
    if (l->output_files <= 0 && !o->sandbox)
        l->output_files = 1000;
    if (!o->sandbox)
        return;
    if (l->cpu_seconds <= 0)
        l->cpu_seconds = 10;
    if (l->wall_seconds <= 0)
        l->wall_seconds = 60;
    if (l->memory_bytes <= 0)
        l->memory_bytes = 256ll << 20;
    if (l->output_files <= 0)
        l->output_files = 100;
    if (l->output_bytes <= 0)
        l->output_bytes = 64ll << 20;
}

/* {====== The two modes ======} */

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = malloc(1 << 20);
    size_t n = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
    fclose(f);
    if (buf)
        buf[n] = 0;
    return buf;
}

static int compile_only(const CcOptions *o, const CcPaths *p)
{
    char exe[PATH_MAX], dir[] = "/tmp/gfxcc-XXXXXX";
    if (o->out)
        snprintf(exe, sizeof exe, "%s", o->out);
    else {
        const char *b = strrchr(o->source, '/');
        snprintf(exe, sizeof exe, "%s", b ? b + 1 : o->source);
        char *dot = strrchr(exe, '.');
        if (dot && dot != exe)
            *dot = 0;
        else
            snprintf(exe, sizeof exe, "a.out");
    }
    if (!mkdtemp(dir)) {
        cc_warn("cannot make a build folder: %s", strerror(errno));
        return CC_IO;
    }
    CcError e;
    int r = cc_build(o, p, dir, exe, &e);
    if (r == CC_IO || r == CC_USAGE)
        cc_warn("%s", e.message);
    char cmd[PATH_MAX + 32];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        cc_warn("cannot remove %s", dir);
    return r;
}

static int finish_run(const CcOptions *o, const char *out_dir, CcResult *r)
{
    int rc = r->exit_code;
    if (o->report && cc_write_report(o, out_dir, r) != 0 && rc == CC_OK)
        rc = CC_IO;
    cc_result_free(r);
    return rc;
}

/* The output folder, made if needed, as an absolute path. */
static int out_folder(const CcOptions *o, char *abs, size_t cap, CcResult *r)
{
    const char *dir = o->out ? o->out : ".";
    char tmp[PATH_MAX];
    snprintf(tmp, sizeof tmp, "%s", dir);
    for (char *s = tmp + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            mkdir(tmp, 0755);
            *s = '/';
        }
    if ((mkdir(dir, 0755) != 0 && errno != EEXIST) || !realpath(dir, abs)) {
        r->status = "io_error";
        r->exit_code = CC_IO;
        snprintf(r->error.message, sizeof r->error.message,
                 "cannot make the output folder '%s': %s", dir, strerror(errno));
        cc_warn("%s", r->error.message);
        return -1;
    }
    (void)cap;
    return 0;
}

static int compile_and_run(CcOptions *o, const CcPaths *p)
{
    CcResult r;
    memset(&r, 0, sizeof r);
    r.program_status = -1;
    r.isolation = "none";
    r.sandboxed = o->sandbox;
    char out_dir[PATH_MAX], dir[] = "/tmp/gfxcc-XXXXXX", exe[PATH_MAX];
    char *keys = NULL;
    if (out_folder(o, out_dir, sizeof out_dir, &r) != 0)
        return finish_run(o, o->out ? o->out : ".", &r);
    if (o->keys_file) {
        if (!(keys = read_file(o->keys_file))) {
            r.status = "usage_error";
            r.exit_code = CC_USAGE;
            snprintf(r.error.message, sizeof r.error.message, "cannot read the key file '%s': %s",
                     o->keys_file, strerror(errno));
            cc_warn("%s", r.error.message);
            return finish_run(o, out_dir, &r);
        }
        o->keys = keys;
    }
    if (!mkdtemp(dir)) {
        r.status = "io_error";
        r.exit_code = CC_IO;
        snprintf(r.error.message, sizeof r.error.message, "cannot make a build folder: %s",
                 strerror(errno));
        return finish_run(o, out_dir, &r);
    }
    snprintf(exe, sizeof exe, "%s/program", dir);
    int b = cc_build(o, p, dir, exe, &r.error);
    if (b != CC_OK) {
        r.status = b == CC_COMPILE ? "syntax_error" : "io_error";
        r.exit_code = b;
        if (b != CC_COMPILE)
            cc_warn("%s", r.error.message);
    } else {
        chmod(dir, 0755);
        cc_run(o, exe, out_dir, &r);
    }
    char cmd[PATH_MAX + 32];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        cc_warn("cannot remove %s", dir);
    int rc = finish_run(o, out_dir, &r);
    free(keys);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        fputs(usage, stdout);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("gfxcc %s\n", GFXCC_VERSION);
        return 0;
    }
    CcOptions o;
    char err[512];
    if (parse_args(argc, argv, &o, err, sizeof err) != 0) {
        cc_warn("%s", err);
        fputs("usage: gfxcc [options] PROGRAM.c [-o EXECUTABLE]; gfxcc --help lists the options\n",
              stderr);
        if (o.report) {
            CcResult r;
            memset(&r, 0, sizeof r);
            r.status = "usage_error";
            r.exit_code = CC_USAGE;
            r.program_status = -1;
            snprintf(r.error.message, sizeof r.error.message, "%s", err);
            if (!o.source)
                o.source = "";
            cc_write_report(&o, ".", &r);
        }
        return CC_USAGE;
    }
    limit_defaults(&o);
    CcPaths p;
    cc_find_paths(&p);
    return o.run ? compile_and_run(&o, &p) : compile_only(&o, &p);
}
