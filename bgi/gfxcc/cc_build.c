/* cc_build: turning the student's file into a program, with nothing
 * edited in it. The build folder gets a generated header (forced in front
 * of the source with -include) and inc/, where every #include name that
 * does not exist as written (another case, DOS backslashes, a drive letter)
 * is a symbolic link to the file it means. */
#include "gfxcc.h"

#include "core/where.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* From the folder of an installed gfxcc to its headers and its library
 * (set by the build from the install layout). */
#ifndef GFXCC_REL_INCLUDE
#define GFXCC_REL_INCLUDE "../include/gfxlab"
#endif
#ifndef GFXCC_REL_LIB
#define GFXCC_REL_LIB "../lib/libgfxbgi.a"
#endif
#ifndef GFXCC_LINK_LIBS
#define GFXCC_LINK_LIBS "-lpng|-lz|-lgif|-ljpeg|-lfreetype"
#endif
#ifndef GFXCC_SAN_FLAGS
#define GFXCC_SAN_FLAGS ""
#endif

/* Names the C library declares that lab programs also declare themselves
 * (a global y1, their own round or getline): the program's copy is renamed
 * in the whole file, so both exist. */
static const char *const libc_clashes[] = {
    "y0", "y1", "yn", "j0", "j1", "jn", "round", "trunc", "lround", "rint", "gamma", "lgamma",
    "exp2", "log2", "remainder", "drem", "scalb", "significand", "finite", "index", "rindex",
    "abs", "labs", "div", "time", "clock", "getline", "dprintf", "random", "remove", "rename",
    "signal", "distance", NULL};

/* The prelude's Turbo C extras, left out where the program has its own. */
static const char *const tc_extras[] = {
    "random", "randomize", "max", "min", "itoa", "ltoa", "ultoa", "strupr", "strlwr", "strrev",
    "stricmp", "strcmpi", "strnicmp", "gets", "getch", "getche", "kbhit", "clrscr", "gotoxy",
    "delay", "textcolor", "textbackground", "cprintf", "cputs", "putch", "system", NULL};

/* snprintf that says whether everything fitted (paths that do not fit are
 * not used). */
static bool fmt(char *buf, size_t cap, const char *f, ...) __attribute__((format(printf, 3, 4)));
static bool fmt(char *buf, size_t cap, const char *f, ...)
{
    va_list ap;
    va_start(ap, f);
    int n = vsnprintf(buf, cap, f, ap);
    va_end(ap);
    return n >= 0 && (size_t)n < cap;
}

static bool exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

/* {====== Paths ======} */

/* The headers under inc_dir/inc_rel (graphics.h among them) and the
 * library lib_dir/lib_rel, if both are there. */
static bool layout(CcPaths *p, const char *inc_dir, const char *inc_rel, const char *lib_dir,
                   const char *lib_rel)
{
    char probe[4200];
    return rs_find_under(inc_dir, inc_rel, true, p->include, sizeof p->include) &&
           fmt(probe, sizeof probe, "%s/graphics.h", p->include) && exists(probe) &&
           rs_find_under(lib_dir, lib_rel, false, p->lib, sizeof p->lib);
}

bool cc_find_paths(CcPaths *p)
{
    char exe[PATH_MAX], src[PATH_MAX];
    memset(p, 0, sizeof *p);
    if (!rs_exe_dir(exe, sizeof exe))
        return false;
    /* a build tree: the headers in its source tree, the library it built */
    if (rs_source_dir(src, sizeof src))
        return layout(p, src, "bgi/include", exe, "lib/libgfxbgi.a");
    return layout(p, exe, GFXCC_REL_INCLUDE, exe, GFXCC_REL_LIB);
}

bool cc_is_cxx(const CcOptions *o)
{
    if (o->cxx_forced || o->c_forced)
        return o->cxx_forced;
    const char *dot = strrchr(o->source, '.');
    if (!dot)
        return false;
    return strcasecmp(dot, ".cpp") == 0 || strcasecmp(dot, ".cxx") == 0 ||
           strcmp(dot, ".cc") == 0 || strcmp(dot, ".c++") == 0;
}

/* {====== Running a command ======} */

/* The first diagnostic that says why the build failed. */
static void take_error(const char *line, CcError *e)
{
    if (e->message[0])
        return;
    const char *err = strstr(line, ": error: ");
    const char *fatal = strstr(line, ": fatal error: ");
    const char *undef = strstr(line, "undefined reference to");
    if (fatal)
        err = fatal;
    if (err) {
        fmt(e->message, sizeof e->message, "%s", strstr(err, "error: ") + 7);
        char file[1024];
        int l, c;
        if (sscanf(line, "%1023[^:]:%d:%d:", file, &l, &c) == 3) {
            fmt(e->file, sizeof e->file, "%s", file);
            e->line = l;
            e->column = c;
        }
    } else if (undef || strstr(line, "ld returned")) {
        fmt(e->message, sizeof e->message, "link error: %s", undef ? undef : line);
        char file[1024];
        int l;
        if (undef && sscanf(line, "%1023[^:]:%d: undefined", file, &l) == 2) {
            fmt(e->file, sizeof e->file, "%s", file);
            e->line = l;
            e->column = 1;
        }
    }
    char *nl = strchr(e->message, '\n');
    if (nl)
        *nl = 0;
}

/* Run argv, keeping its stderr in *diag (the caller frees it) and noting
 * the first error. Returns its exit status (127: it could not run). */
static int run_compiler(char *const argv[], CcError *e, bool verbose, char **diag)
{
    if (verbose) {
        for (int i = 0; argv[i]; i++)
            fprintf(stderr, "%s%s", i ? " " : "", argv[i]);
        fputc('\n', stderr);
    }
    *diag = NULL;
    int fds[2];
    if (pipe(fds) != 0)
        return 127;
    pid_t pid = fork();
    if (pid < 0)
        return 127;
    if (pid == 0) {
        dup2(fds[1], 2);
        close(fds[0]);
        close(fds[1]);
        execvp(argv[0], argv);
        fprintf(stderr, "gfxcc: cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    close(fds[1]);
    FILE *f = fdopen(fds[0], "r");
    size_t n = 0;
    char line[4096];
    while (f && fgets(line, sizeof line, f)) {
        take_error(line, e);
        size_t k = strlen(line);
        char *d = realloc(*diag, n + k + 1);
        if (!d)
            continue;
        memcpy(d + n, line, k + 1);
        n += k;
        *diag = d;
    }
    if (f)
        fclose(f);
    int st;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

/* {====== Includes in any case ======} */

/* The compiler's own include folders (gcc -E -v), NULL-terminated. */
static int system_dirs(bool cxx, char dirs[][1024], int max)
{
    char cmd[256];
    fmt(cmd, sizeof cmd, "%s -x%s -E -Wp,-v /dev/null 2>&1 >/dev/null", cxx ? "g++" : "gcc",
             cxx ? "c++" : "c");
    FILE *f = popen(cmd, "r");
    int n = 0;
    char line[1100];
    while (f && fgets(line, sizeof line, f))
        if (line[0] == ' ' && line[1] == '/' && n < max) {
            line[strcspn(line, "\n")] = 0;
            fmt(dirs[n++], sizeof dirs[0], "%s", line + 1);
        }
    if (f)
        pclose(f);
    return n;
}

/* Find rel (components separated by '/') under dir, each component in any
 * case; the real path into out. */
static bool find_nocase(const char *dir, const char *rel, char *out, size_t cap)
{
    char cur[4096];
    fmt(cur, sizeof cur, "%s", dir);
    while (*rel) {
        size_t n = strcspn(rel, "/");
        char part[256];
        if (n == 0 || n >= sizeof part) {
            rel += n + (rel[n] == '/');
            continue;
        }
        memcpy(part, rel, n);
        part[n] = 0;
        rel += n + (rel[n] == '/');
        DIR *d = opendir(cur);
        if (!d)
            return false;
        struct dirent *de;
        bool found = false;
        while ((de = readdir(d)) != NULL)
            if (strcasecmp(de->d_name, part) == 0) {
                size_t len = strlen(cur);
                fmt(cur + len, sizeof cur - len, "/%s", de->d_name);
                found = true;
                break;
            }
        closedir(d);
        if (!found)
            return false;
    }
    fmt(out, cap, "%s", cur);
    return exists(out);
}

/* The name as a relative path: backslashes become slashes, a drive letter
 * and any folders before a known header's own name are dropped. */
static void dos_relative(const char *name, char *out, size_t cap)
{
    fmt(out, cap, "%s", name);
    for (char *c = out; *c; c++)
        if (*c == '\\')
            *c = '/';
    if (isalpha((unsigned char)out[0]) && out[1] == ':') {
        const char *base = strrchr(out, '/');
        memmove(out, base ? base + 1 : out + 2, strlen(base ? base + 1 : out + 2) + 1);
    }
}

/* Make inc/NAME point at the file an #include NAME means, when NAME as
 * written is not found in dirs. The file meant goes to real ("" if none). */
static void map_include(const char *inc, const char *name, char dirs[][1024], int ndirs,
                        char *real, size_t cap)
{
    char rel[1024], path[4096];
    real[0] = 0;
    for (int i = 0; i < ndirs; i++) {
        fmt(path, sizeof path, "%s/%s", dirs[i], name);
        if (exists(path)) {
            fmt(real, cap, "%s", path);
            return;
        }
    }
    dos_relative(name, rel, sizeof rel);
    const char *base = strrchr(rel, '/');
    for (int pass = 0; pass < (base ? 2 : 1); pass++)
        for (int i = 0; i < ndirs; i++) {
            /* last resort: just the file's own name */
            if (!find_nocase(dirs[i], pass ? base + 1 : rel, real, cap))
                continue;
            fmt(path, sizeof path, "%s/%s", inc, name);
            for (char *c = path + strlen(inc) + 1; (c = strchr(c, '/')) != NULL; c++) {
                *c = 0;
                mkdir(path, 0700);
                *c = '/';
            }
            if (symlink(real, path) != 0 && errno != EEXIST)
                cc_warn("cannot map #include \"%s\": %s", name, strerror(errno));
            return;
        }
    real[0] = 0;
}

/* Every #include of the source, and of its own headers (found beside it). */
static void map_includes(const char *src, const CcScan *sc, const char *inc, const CcPaths *p,
                         bool cxx, int depth)
{
    char dirs[24][1024];
    int n = 0;
    const char *slash = strrchr(src, '/');
    fmt(dirs[n++], sizeof dirs[0], "%.*s", slash ? (int)(slash - src) : 1,
             slash ? src : ".");
    fmt(dirs[n++], sizeof dirs[0], "%s", p->include);
    n += system_dirs(cxx, dirs + n, 22);
    for (int i = 0; i < sc->nincludes; i++) {
        char real[4096];
        map_include(inc, sc->includes[i], dirs, n, real, sizeof real);
        size_t dl = strlen(dirs[0]);
        if (depth >= 4 || !real[0] || strncmp(real, dirs[0], dl) != 0 || real[dl] != '/')
            continue;
        CcScan sub;
        char err[256];
        if (cc_scan_file(real, &sub, err, sizeof err) == 0) {
            map_includes(real, &sub, inc, p, cxx, depth + 1);
            cc_scan_free(&sub);
        }
    }
}

/* {====== The generated header ======} */

static int write_header(const char *path, const CcScan *sc)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs("/* Generated by gfxcc for one build: what this program declares itself. */\n", f);
    for (int i = 0; tc_extras[i]; i++)
        if (cc_scan_declares(sc, tc_extras[i]))
            fprintf(f, "#define GFX_TC_USER_%s 1\n", tc_extras[i]);
    fputs("#include \"gfx_tc_prelude.h\"\n", f);
    for (int i = 0; libc_clashes[i]; i++)
        if (cc_scan_declares(sc, libc_clashes[i]))
            fprintf(f, "#define %s gfx_tc_user_%s\n", libc_clashes[i], libc_clashes[i]);
    if (sc->keyword_far)
        fputs("#define far\n#define near\n#define huge\n#define _far\n#define _near\n"
              "#define _huge\n#define __far\n#define __near\n#define __huge\n#define cdecl\n"
              "#define _cdecl\n#define pascal\n#define _pascal\n#define __pascal\n", f);
    fputs("#define main gfx_tc_user_main\n", f);
    if (sc->void_main)
        fputs("GFX_TC_C const int gfx_tc_main_void = 1;\n", f);
    return fclose(f) == 0 ? 0 : -1;
}

/* {====== The compiler command ======} */

static void push(char **argv, int *n, const char *s)
{
    argv[(*n)++] = (char *)s;
}

/* The compiler's diagnostics, with the program's main called main again. */
static void print_diagnostics(const char *d)
{
    static const char renamed[] = "gfx_tc_user_main";
    const char *p;
    while ((p = strstr(d, renamed)) != NULL) {
        fwrite(d, 1, (size_t)(p - d), stderr);
        fputs("main", stderr);
        d = p + sizeof renamed - 1;
    }
    fputs(d, stderr);
}

/* Borland C++ kept a for loop's variable alive after the loop. When g++
 * says a name is not declared, try again with such declarations hoisted
 * before their loops (cc_hoist_for); keep whichever build worked, and the
 * first one's diagnostics if neither did. */
static int retry_old_for_scope(const CcOptions *o, const char *dir, char **argv, int src_at,
                               CcError *e, char **diag, int r)
{
    char *text = cc_hoist_for(o->source);
    if (!text)
        return r;
    char copy[4200], quote[4200];
    fmt(copy, sizeof copy, "%s/old-for-scope.cpp", dir);
    const char *slash = strrchr(o->source, '/');
    fmt(quote, sizeof quote, "-iquote%.*s", slash ? (int)(slash - o->source) : 1,
        slash ? o->source : ".");
    FILE *f = fopen(copy, "w");
    bool ok = f && fputs(text, f) >= 0;
    if (f && fclose(f) != 0)
        ok = false;
    free(text);
    if (!ok)
        return r;
    /* the source's folder is searched first for "..." includes, as before */
    char *args[170];
    int n = 0;
    for (int i = 0; argv[i]; i++) {
        if (i == src_at)
            args[n++] = quote;
        args[n++] = i == src_at ? copy : argv[i];
    }
    args[n] = NULL;
    CcError e2;
    memset(&e2, 0, sizeof e2);
    char *diag2;
    int r2 = run_compiler(args, &e2, o->verbose, &diag2);
    if (r2 == 0) {
        free(*diag);
        *diag = diag2;
        memset(e, 0, sizeof *e);
        return 0;
    }
    free(diag2);
    return r;
}

/* After a failed step: the message when the compiler gave none. */
static int failed(char *const argv[], int r, CcError *e)
{
    if (r == 127) { /* no compiler here: the machine's problem, not the program's */
        fmt(e->message, sizeof e->message, "cannot run the compiler %s (install it: "
            "apt-get install %s)", argv[0], strcmp(argv[0], "g++") == 0 ? "g++" : "gcc");
        return CC_IO;
    }
    if (!e->message[0])
        fmt(e->message, sizeof e->message, "%s failed", argv[0]);
    return CC_COMPILE;
}

/* Compile the source alone (never instrumented, even when the library
 * is built with sanitizers) into obj. */
static int compile_step(const CcOptions *o, const CcPaths *p, const char *inc,
                        const char *header, const char *obj, CcError *e)
{
    bool cxx = cc_is_cxx(o);
    char *argv[160];
    int n = 0;
    push(argv, &n, cxx ? "g++" : "gcc");
    push(argv, &n, "-x");
    push(argv, &n, cxx ? "c++" : "c");
    push(argv, &n, cxx ? "-std=gnu++14" : "-std=gnu17");
    if (cxx)
        push(argv, &n, "-fpermissive"); /* old for-scope, old casts */
    push(argv, &n, "-w");
    push(argv, &n, "-fcommon");
    push(argv, &n, "-g");
    push(argv, &n, "-U_FORTIFY_SOURCE");
    push(argv, &n, "-I");
    push(argv, &n, inc);
    push(argv, &n, "-I");
    push(argv, &n, p->include);
    push(argv, &n, "-include");
    push(argv, &n, header);
    for (int i = 0; i < o->ncc_args && n < 120; i++)
        push(argv, &n, o->cc_args[i]);
    push(argv, &n, "-c");
    int src_at = n;
    push(argv, &n, o->source);
    push(argv, &n, "-o");
    push(argv, &n, obj);
    argv[n] = NULL;
    char *diag;
    int r = run_compiler(argv, e, o->verbose, &diag);
    if (r != 0 && r != 127 && cxx && diag && strstr(diag, "was not declared in this scope")) {
        char dir[4200];
        fmt(dir, sizeof dir, "%s", obj);
        *strrchr(dir, '/') = 0;
        r = retry_old_for_scope(o, dir, argv, src_at, e, &diag, r);
    }
    if (diag)
        print_diagnostics(diag);
    free(diag);
    return r == 0 ? CC_OK : failed(argv, r, e);
}

/* Link obj with gfxbgi, the runtime and their libraries (and the
 * sanitizer runtimes the library was built with). */
static int link_step(const CcOptions *o, const CcPaths *p, const char *obj, const char *exe,
                     CcError *e)
{
    char *argv[160], links[4096], san[256];
    int n = 0;
    push(argv, &n, cc_is_cxx(o) ? "g++" : "gcc");
    push(argv, &n, obj);
    for (int i = 0; i < o->ncc_args && n < 100; i++)
        push(argv, &n, o->cc_args[i]);
    push(argv, &n, p->lib);
    fmt(links, sizeof links, "%s", GFXCC_LINK_LIBS);
    for (char *t = strtok(links, "|"); t && n < 150; t = strtok(NULL, "|"))
        push(argv, &n, t);
    push(argv, &n, "-lm");
    fmt(san, sizeof san, "%s", GFXCC_SAN_FLAGS);
    for (char *t = strtok(san, "|"); t && n < 155; t = strtok(NULL, "|"))
        push(argv, &n, t);
    push(argv, &n, "-o");
    push(argv, &n, exe);
    argv[n] = NULL;
    char *diag;
    int r = run_compiler(argv, e, o->verbose, &diag);
    if (diag)
        print_diagnostics(diag);
    free(diag);
    return r == 0 ? CC_OK : failed(argv, r, e);
}

int cc_build(const CcOptions *o, const CcPaths *p, const char *dir, const char *exe, CcError *e)
{
    memset(e, 0, sizeof *e);
    if (!p->include[0] || !p->lib[0]) {
        fmt(e->message, sizeof e->message,
            "graphics.h or libgfxbgi.a is missing: they belong in %s and %s beside gfxcc's "
            "folder", GFXCC_REL_INCLUDE, GFXCC_REL_LIB);
        return CC_IO;
    }
    bool cxx = cc_is_cxx(o);
    CcScan sc;
    if (cc_scan_file(o->source, &sc, e->message, sizeof e->message) != 0)
        return CC_IO;
    char inc[4200], header[4200];
    fmt(inc, sizeof inc, "%s/inc", dir);
    fmt(header, sizeof header, "%s/gfx_tc_build.h", dir);
    mkdir(inc, 0700);
    map_includes(o->source, &sc, inc, p, cxx, 0);
    int hr = write_header(header, &sc);
    cc_scan_free(&sc);
    if (hr != 0) {
        fmt(e->message, sizeof e->message, "cannot write '%s': %s", header, strerror(errno));
        return CC_IO;
    }
    char obj[4200];
    fmt(obj, sizeof obj, "%s/program.o", dir);
    int r = compile_step(o, p, inc, header, obj, e);
    return r == CC_OK ? link_step(o, p, obj, exe, e) : r;
}
