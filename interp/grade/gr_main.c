/* gr_main: `gfxlab grade`: the options, the reference run, a class graded
 * in parallel (children of this process, N at a time), shards and merging,
 * the progress line and the result files (see grade.h and gr.h). */
#include "gr.h"

#include "codec/png_io.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static const char grade_usage[] =
    "usage: gfxlab grade SPEC SUBMISSION... [options]\n"
    "       gfxlab grade --merge RESULTS... --out DIR [options]\n"
    "Runs each submission (a script, a folder holding one, or a folder of such\n"
    "folders: a class) in a sandboxed child process and scores it against the spec,\n"
    "a gfxlab script that names the reference, the limits and the tests.\n"
    "\n"
    "options:\n"
    "  -j, --jobs N          grade N submissions at once (default 1)\n"
    "  --out DIR             one results folder per submission, and the summaries\n"
    "  --format NAME[=FILE]  gradescope, tap, junit, json, csv or html (repeatable);\n"
    "                        without FILE: the default file in --out, or standard\n"
    "                        output; tap=fd:N writes to descriptor N\n"
    "  --shard K/N           grade only share K of N (submissions sorted by name)\n"
    "  --merge               join the results folders of shards into --out\n"
    "  --work DIR            where the runs' folders are made (default: $TMPDIR)\n"
    "  --keep                keep the runs' folders\n"
    "  -q, --quiet           no progress line, no summary\n"
    "\n"
    "exit status: 0 graded (whatever the scores), 64 usage error, 65 the spec is\n"
    "wrong, 70 the reference failed, 74 input/output error (a submission named\n"
    "cannot be read, or a result cannot be written: the rest is still graded).\n";

static const char *const format_names[GF_NFORMATS] = {"gradescope", "tap", "junit",
                                                       "json", "csv", "html"};
static const char *const format_files[GF_NFORMATS] = {"results.json", "results.tap",
                                                       "junit.xml", "grade.json",
                                                       "summary.csv", "index.html"};

/* {====== Memory ======} */

_Noreturn void gr_oom(Grader *G)
{
    longjmp(G->oom, 1);
}

void *gr_alloc(Grader *G, size_t n)
{
    void *p = calloc(1, n ? n : 1);
    if (!p)
        gr_oom(G);
    return p;
}

void *gr_realloc(Grader *G, void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q)
        gr_oom(G);
    return q;
}

char *gr_strdup(Grader *G, const char *s)
{
    if (!s)
        return NULL;
    char *d = strdup(s);
    if (!d)
        gr_oom(G);
    return d;
}

char *gr_strndup(Grader *G, const char *s, size_t n)
{
    char *d = strndup(s, n);
    if (!d)
        gr_oom(G);
    return d;
}

char *gr_printf(Grader *G, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        gr_oom(G);
    char *s = gr_alloc(G, (size_t)n + 1);
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return s;
}

FILE *gr_memstream(Grader *G, char **buf, size_t *n)
{
    FILE *m = open_memstream(buf, n);
    if (!m)
        gr_oom(G);
    return m;
}

char *gr_read_file(Grader *G, const char *path, size_t max, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t n = 0, cap = 1 << 14;
    char *buf = gr_alloc(G, cap + 1);
    for (;;) {
        size_t want = (cap < max ? cap : max) - n;
        size_t got = want ? fread(buf + n, 1, want, f) : 0;
        n += got;
        if (got < want || want == 0 || n >= max)
            break;
        if (n == cap)
            buf = gr_realloc(G, buf, (cap *= 2) + 1);
    }
    fclose(f);
    buf[n] = 0;
    if (len)
        *len = n;
    return buf;
}

/* {====== Options ======} */

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "gfxlab grade: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(try 'gfxlab grade --help')\n");
    return 64;
}

static int parse_format(Grader *G, const char *v)
{
    size_t n = strcspn(v, "=");
    for (int k = 0; k < GF_NFORMATS; k++) {
        if (strlen(format_names[k]) != n || strncmp(v, format_names[k], n) != 0)
            continue;
        const char *file = v[n] ? v + n + 1 : "";
        if (k == GF_TAP && strncmp(file, "fd:", 3) == 0) {
            char *end;
            long fd = strtol(file + 3, &end, 10);
            if (end == file + 3 || *end || fd < 0 || fd > 1 << 20 || fcntl((int)fd, F_GETFD) < 0)
                return usage_error("tap=fd:N needs an open descriptor, got '%s'", file);
            G->tap_fd = (int)fd;
        }
        G->formats[k] = file;
        return 0;
    }
    return usage_error("unknown format '%s' (gradescope, tap, junit, json, csv, html)", v);
}

static int parse_shard(Grader *G, const char *v)
{
    int k, n;
    char c;
    if (!v || sscanf(v, "%d/%d%c", &k, &n, &c) != 2 || n < 1 || k < 1 || k > n)
        return usage_error("--shard needs K/N with 1 <= K <= N, got '%s'", v ? v : "");
    G->shard_k = k, G->shard_n = n;
    return 0;
}

static int value_option(Grader *G, const char *a, const char *v)
{
    if (!v)
        return usage_error("option %s needs a value", a);
    if (strcmp(a, "-j") == 0 || strcmp(a, "--jobs") == 0) {
        char *end;
        long j = strtol(v, &end, 10);
        if (end == v || *end || j < 1 || j > 256)
            return usage_error("-j needs a number of jobs from 1 to 256, got '%s'", v);
        G->jobs = (int)j;
    } else if (strcmp(a, "--out") == 0 || strcmp(a, "-o") == 0) {
        G->out_dir = v;
    } else if (strcmp(a, "--format") == 0) {
        return parse_format(G, v);
    } else if (strcmp(a, "--shard") == 0) {
        return parse_shard(G, v);
    } else if (strcmp(a, "--work") == 0) {
        G->work_root = v;
    }
    return 0;
}

static bool is_value_option(const char *a)
{
    static const char *const opts[] = {"-j", "--jobs", "--out", "-o", "--format", "--shard",
                                       "--work", NULL};
    for (int i = 0; opts[i]; i++)
        if (strcmp(a, opts[i]) == 0)
            return true;
    return false;
}

static int parse_args(Grader *G, int argc, char **argv)
{
    G->jobs = 1;
    G->tap_fd = -1;
    G->subs_in = calloc((size_t)argc, sizeof *G->subs_in);
    if (!G->subs_in)
        gr_oom(G);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (is_value_option(a)) {
            int rc = value_option(G, a, i + 1 < argc ? argv[i + 1] : NULL);
            if (rc)
                return rc;
            i++;
        } else if (strncmp(a, "-j", 2) == 0 && a[2]) {
            int rc = value_option(G, "-j", a + 2);
            if (rc)
                return rc;
        } else if (strcmp(a, "--merge") == 0) {
            G->merge = true;
        } else if (strcmp(a, "--keep") == 0) {
            G->keep = true;
        } else if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
            G->quiet = true;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!G->spec_path && !G->merge) {
            G->spec_path = a;
        } else {
            G->subs_in[G->nsubs_in++] = a;
        }
    }
    if (G->merge && G->spec_path) {
        G->subs_in[G->nsubs_in++] = G->spec_path;
        G->spec_path = NULL;
    }
    if (G->merge && (!G->out_dir || G->nsubs_in == 0))
        return usage_error("--merge needs the shards' results folders and --out DIR%s", "");
    if (!G->merge && (!G->spec_path || G->nsubs_in == 0))
        return usage_error("give a spec and at least one submission%s", "");
    int to_stdout = 0;
    for (int k = 0; k < GF_NFORMATS; k++)
        to_stdout += G->formats[k] && !G->out_dir &&
                     (!G->formats[k][0] || strcmp(G->formats[k], "-") == 0) && k != GF_HTML;
    if (to_stdout > 1)
        return usage_error("only one format can go to standard output; give the others a "
                           "file (NAME=FILE)%s", "");
    return 0;
}

/* {====== Set-up ======} */

/* No descriptor of this process is handed to a child except the three
 * standard ones (which get /dev/null and pipes): TAP written to fd:N stays
 * out of reach. */
static void close_on_exec_all(void)
{
    DIR *d = opendir("/proc/self/fd");
    struct dirent *e;
    while (d && (e = readdir(d))) {
        int fd = atoi(e->d_name);
        if (fd > 2)
            fcntl(fd, F_SETFD, FD_CLOEXEC);
    }
    if (d)
        closedir(d);
}

static char *self_path(Grader *G, const char *argv0)
{
    char buf[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n > 0) {
        buf[n] = 0;
        return gr_strdup(G, buf);
    }
    return gr_strdup(G, argv0);
}

/* gfxcc beside this program, else on PATH; NULL when there is none. */
static char *find_gfxcc(Grader *G)
{
    char *dir = gr_strdup(G, G->self), *slash = strrchr(dir, '/');
    if (slash)
        *slash = 0;
    char *p = gr_printf(G, "%s/gfxcc", slash ? dir : ".");
    free(dir);
    if (access(p, X_OK) == 0)
        return p;
    free(p);
    const char *path = getenv("PATH");
    for (const char *s = path; s && *s;) {
        size_t n = strcspn(s, ":");
        char *c = gr_printf(G, "%.*s/gfxcc", (int)n, s);
        if (n && access(c, X_OK) == 0)
            return c;
        free(c);
        s += n + (s[n] == ':');
    }
    return NULL;
}

static int make_work(Grader *G)
{
    const char *root = G->work_root ? G->work_root : getenv("TMPDIR");
    char *t = gr_printf(G, "%s/gfxlab-grade-XXXXXX", root && root[0] ? root : "/tmp");
    if (!mkdtemp(t)) {
        fprintf(stderr, "gfxlab grade: cannot make a work folder in '%s': %s\n",
                root ? root : "/tmp", strerror(errno));
        free(t);
        return 74;
    }
    G->work = t;
    char *so = gr_printf(G, "%s/spec-out", t);
    mkdir(so, 0700);
    free(so);
    return 0;
}

static int make_dirs(const char *dir)
{
    char *p = strdup(dir);
    if (!p)
        return -1;
    for (char *s = p + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            mkdir(p, 0777);
            *s = '/';
        }
    int rc = mkdir(p, 0777) == 0 || errno == EEXIST ? 0 : -1;
    free(p);
    return rc;
}

/* {====== Submissions ======} */

static bool is_script(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot && (strcmp(dot, ".gfx") == 0 || strcmp(dot, ".c") == 0 ||
                   strcmp(dot, ".cpp") == 0 || strcmp(dot, ".cc") == 0);
}

static bool is_c(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot && strcmp(dot, ".gfx") != 0;
}

static char *base_name(Grader *G, const char *path)
{
    char *p = gr_strdup(G, path);
    size_t n = strlen(p);
    while (n > 1 && p[n - 1] == '/')
        p[--n] = 0;
    const char *slash = strrchr(p, '/');
    char *b = gr_strdup(G, slash ? slash + 1 : p);
    free(p);
    return b;
}

/* The script a folder holds: the spec's submission() name, else its only
 * script. NULL with why in G->msg. */
static char *folder_script(Grader *G, const char *dir, int *nscripts, bool *subdirs)
{
    *nscripts = 0;
    *subdirs = false;
    DIR *d = opendir(dir);
    if (!d) {
        snprintf(G->msg, sizeof G->msg, "cannot read '%s': %s", dir, strerror(errno));
        return NULL;
    }
    char *found = NULL, list[300] = "";
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char *p = gr_printf(G, "%s/%s", dir, e->d_name);
        struct stat st;
        bool reg = lstat(p, &st) == 0 && S_ISREG(st.st_mode);
        *subdirs = *subdirs || (lstat(p, &st) == 0 && S_ISDIR(st.st_mode));
        free(p);
        if (!reg)
            continue;
        bool wanted = G->spec.main_name ? strcmp(e->d_name, G->spec.main_name) == 0
                                        : is_script(e->d_name);
        if (!wanted)
            continue;
        ++*nscripts;
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", list[0] ? ", " : "",
                 e->d_name);
        if (!found || strcmp(e->d_name, found) < 0) {
            free(found);
            found = gr_strdup(G, e->d_name);
        }
    }
    closedir(d);
    if (*nscripts == 1)
        return found;
    free(found);
    if (*nscripts == 0)
        snprintf(G->msg, sizeof G->msg, "the folder holds no %s",
                 G->spec.main_name ? G->spec.main_name : "script (.gfx, .c or .cpp)");
    else
        snprintf(G->msg, sizeof G->msg, "the folder holds several scripts (%s); the spec can "
                 "name the one to run with submission(\"NAME\")", list);
    return NULL;
}

static void add_sub(Grader *G, const char *path, const char *name, char *script, const char *note)
{
    G->subs = gr_realloc(G, G->subs, sizeof *G->subs * (size_t)(G->nsubs + 1));
    GrSub *s = &G->subs[G->nsubs++];
    memset(s, 0, sizeof *s);
    s->path = gr_strdup(G, path);
    s->name = gr_strdup(G, name);
    s->script = script;
    s->run.fd_out = s->run.fd_err = -1;
    s->run.pid = -1;
    if (note) {
        s->infra_error = true;
        s->note = gr_strdup(G, note);
    }
}

static void collect_one(Grader *G, const char *path, bool in_class)
{
    struct stat st;
    char *name = base_name(G, path);
    if (stat(path, &st) != 0) {
        /* graded as 0 with the reason, and the grading exits 74 */
        snprintf(G->msg, sizeof G->msg, "cannot read '%s': %s", path, strerror(errno));
        fprintf(stderr, "gfxlab grade: %s\n", G->msg);
        G->failed_io = true;
        add_sub(G, path, name, NULL, G->msg);
    } else if (S_ISDIR(st.st_mode)) {
        int n;
        bool subdirs;
        char *script = folder_script(G, path, &n, &subdirs);
        if (!script && n == 0 && subdirs && !in_class) {
            /* a class: every folder inside is a submission */
            DIR *d = opendir(path);
            struct dirent *e;
            while (d && (e = readdir(d))) {
                char *p = gr_printf(G, "%s/%s", path, e->d_name);
                struct stat s2;
                if (e->d_name[0] != '.' && lstat(p, &s2) == 0 && S_ISDIR(s2.st_mode))
                    collect_one(G, p, true);
                free(p);
            }
            if (d)
                closedir(d);
        } else {
            add_sub(G, path, name, script, script ? NULL : G->msg);
        }
    } else {
        char *stem = gr_strdup(G, name), *dot = strrchr(stem, '.');
        if (dot && dot != stem)
            *dot = 0;
        add_sub(G, path, stem, gr_strdup(G, name), is_script(name) ? NULL
                : "not a script (.gfx, .c or .cpp)");
        free(stem);
    }
    free(name);
}

static int by_name(const void *a, const void *b)
{
    const GrSub *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    return c ? c : strcmp(x->path, y->path);
}

/* A folder name for each submission's results: its name made safe, unique. */
static void name_dirs(Grader *G)
{
    for (int i = 0; i < G->nsubs; i++) {
        char *d = gr_strdup(G, G->subs[i].name);
        for (char *p = d; *p; p++)
            if (!isalnum((unsigned char)*p) && *p != '-' && *p != '_' && *p != '.')
                *p = '_';
        if (!d[0] || d[0] == '.' || strcmp(d, "reference") == 0) {
            char *e = gr_printf(G, "sub-%s", d);
            free(d);
            d = e;
        }
        for (int k = 2, clash = 1; clash; k++) {
            clash = 0;
            for (int j = 0; j < i; j++)
                clash |= strcmp(G->subs[j].dirname, d) == 0;
            if (clash) {
                char *e = gr_printf(G, "%s-%d", G->subs[i].name, k);
                free(d);
                d = e;
            }
        }
        G->subs[i].dirname = d;
    }
}

static void collect(Grader *G)
{
    for (int i = 0; i < G->nsubs_in; i++)
        collect_one(G, G->subs_in[i], false);
    qsort(G->subs, (size_t)G->nsubs, sizeof *G->subs, by_name);
    if (G->shard_n > 1) {
        int k = 0;
        for (int i = 0; i < G->nsubs; i++)
            if (i % G->shard_n == G->shard_k - 1)
                G->subs[k++] = G->subs[i];
            else
                free(G->subs[i].name), free(G->subs[i].path), free(G->subs[i].script),
                    free(G->subs[i].note);
        G->nsubs = k;
    }
    name_dirs(G);
}

char *gr_sub_dir(Grader *G, const GrSub *s)
{
    if (!G->out_dir)
        return NULL;
    return gr_printf(G, "%s/%s", G->out_dir, s->dirname);
}

/* {====== The reference ======} */

/* The reference's images in RESULTS/reference/, for the HTML report. */
static void keep_reference(Grader *G)
{
    if (!G->out_dir)
        return;
    char *dir = gr_printf(G, "%s/reference", G->out_dir);
    mkdir(dir, 0777);
    for (int i = 0; i < G->spec.ntests; i++) {
        const GrCheck *c = &G->spec.tests[i].c;
        if (c->kind != GK_MATCHES)
            continue;
        const char *name = c->ref_name ? c->ref_name : c->name;
        char *src = G->ref_pinned ? NULL : gr_run_out_path(G, &G->ref, name);
        for (int k = 0; G->ref_pinned && k < G->spec.nref_images; k++) {
            const char *p = G->spec.ref_images[k], *sl = strrchr(p, '/');
            if (strcmp(sl ? sl + 1 : p, name) == 0)
                src = gr_strdup(G, p);
        }
        char *flat = gr_strdup(G, name);
        for (char *p = flat; *p; p++)
            if (*p == '/')
                *p = '_';
        char *dst = gr_printf(G, "%s/%s", dir, flat);
        if (src)
            gr_copy_file(src, dst);
        free(src);
        free(dst);
        free(flat);
    }
    free(dir);
}

static int run_reference(Grader *G)
{
    const GrSpec *sp = &G->spec;
    if (!sp->ref_script) {
        G->ref_pinned = true;
        G->ref.out_text = sp->ref_stdout ? gr_read_file(G, sp->ref_stdout, 16 << 20, &G->ref.out_len)
                                         : NULL;
        if (!G->ref.out_text)
            G->ref.out_text = gr_strdup(G, "");
        G->ref.status = gr_strdup(G, "ok");
        keep_reference(G);
        return 0;
    }
    GrRun *r = &G->ref;
    r->dir = gr_printf(G, "%s/ref", G->work);
    char *script = base_name(G, sp->ref_script);
    r->is_c = is_c(script);
    if (gr_run_prepare(G, r, sp->ref_script, script) != 0) {
        fprintf(stderr, "gfxlab grade: the reference: %s\n", G->msg);
        free(script);
        return 74;
    }
    free(script);
    if (r->is_c && !G->gfxcc) {
        fprintf(stderr, "gfxlab grade: the reference is a C program, and gfxcc is not "
                        "installed\n");
        return 70;
    }
    gr_run_sync(G, r);
    if (strcmp(r->status, "ok") != 0) {
        fprintf(stderr, "gfxlab grade: the reference %s failed: %s", sp->ref_script, r->status);
        if (r->err_file && r->err_line > 0)
            fprintf(stderr, " at %s:%d:%d", r->err_file, r->err_line, r->err_col);
        fprintf(stderr, ": %s\n", r->err_msg ? r->err_msg : "");
        return 70;
    }
    keep_reference(G);
    return 0;
}

/* {====== Grading ======} */

static void write_text_file(Grader *G, const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    bool ok = f && fwrite(text, 1, n, f) == n;
    if (f && fclose(f) != 0)
        ok = false;
    if (!ok) {
        fprintf(stderr, "gfxlab grade: cannot write '%s': %s\n", path, strerror(errno));
        G->failed_io = true;
    }
}

typedef void (*SubWriter)(FILE *f, const GrSub *s);

static void write_sub_file(Grader *G, const GrSub *s, const char *name, SubWriter w)
{
    char *dir = gr_sub_dir(G, s), *path = gr_printf(G, "%s/%s", dir, name);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char *tmp;
    FILE *f = rs_atomic_open(&ctx, path, &tmp);
    if (f)
        w(f, s);
    if (!f || rs_atomic_close(&ctx, f, tmp, path, !ferror(f)) != RS_OK) {
        fprintf(stderr, "gfxlab grade: %s\n", ctx.err);
        G->failed_io = true;
    }
    free(dir);
    free(path);
}

static void sub_json_line(FILE *f, const GrSub *s)
{
    gr_write_sub_json(f, s);
    fputc('\n', f);
}

/* A submission's own files: written as soon as it is graded. */
static void write_sub(Grader *G, GrSub *s)
{
    char *dir = gr_sub_dir(G, s);
    if (!dir)
        return;
    char *p = gr_printf(G, "%s/stdout.txt", dir);
    write_text_file(G, p, s->run.out_text ? s->run.out_text : "", s->run.out_len);
    free(p);
    free(dir);
    write_sub_file(G, s, "result.json", sub_json_line);
    write_sub_file(G, s, "results.json", gr_write_gradescope);
}

static void start_sub(Grader *G, GrSub *s, int index)
{
    char *dir = gr_sub_dir(G, s);
    if (dir && make_dirs(dir) != 0) {
        /* its results cannot be written: said when they are */
        if (!s->infra_error)
            s->note = gr_printf(G, "cannot make the results folder '%s'", dir);
        s->infra_error = true;
    }
    free(dir);
    if (s->infra_error)
        return;
    s->run.dir = gr_printf(G, "%s/%04d", G->work, index);
    s->run.is_c = is_c(s->script);
    const char *why = NULL;
    if (s->run.is_c && !G->gfxcc)
        why = "a C program needs gfxcc, which is not installed";
    else if (gr_run_prepare(G, &s->run, s->path, s->script) != 0 || gr_run_start(G, &s->run) != 0)
        why = G->msg;
    if (why) {
        s->infra_error = true;
        s->note = gr_strdup(G, why);
    }
}

static void finish_sub(Grader *G, GrSub *s)
{
    if (!s->infra_error)
        gr_run_finish(G, &s->run);
    gr_check_sub(G, s);
    write_sub(G, s);
    gr_clip_stdout(&s->run);   /* a class of chatty scripts must not fill the memory */
    if (s->run.dir && !G->keep)
        gr_rmtree(s->run.dir);
}

static void progress(Grader *G, int done, int full)
{
    if (!G->progress)
        return;
    fprintf(stderr, "\rgraded %d/%d, %d with full marks", done, G->nsubs, full);
    if (done == G->nsubs)
        fputc('\n', stderr);
    fflush(stderr);
}

/* Whether a started run is over: its pipes are closed and it has ended. */
static bool run_over(GrRun *r)
{
    if (r->fd_out >= 0 || r->fd_err >= 0)
        return false;
    if (r->reaped || r->pid <= 0)
        return true;
    pid_t p = waitpid(r->pid, &r->wait_status, WNOHANG);
    if (p == r->pid)
        r->reaped = true;
    return r->reaped;
}

static void grade_all(Grader *G)
{
    int next = 0, done = 0, full = 0, nactive = 0;
    int *active = gr_alloc(G, sizeof *active * (size_t)G->jobs);
    struct pollfd *pf = gr_alloc(G, sizeof *pf * (size_t)G->jobs * 2);
    while (done < G->nsubs) {
        while (nactive < G->jobs && next < G->nsubs) {
            GrSub *s = &G->subs[next];
            start_sub(G, s, next + 1);
            if (s->infra_error) {
                finish_sub(G, s);
                full += s->score >= s->max;
                progress(G, ++done, full);
            } else {
                active[nactive++] = next;
            }
            next++;
        }
        if (nactive == 0)
            continue;
        int n = 0, wait_ms = 100;
        for (int i = 0; i < nactive; i++) {
            GrRun *r = &G->subs[active[i]].run;
            pf[n++] = (struct pollfd){r->fd_out, POLLIN, 0};
            pf[n++] = (struct pollfd){r->fd_err, POLLIN, 0};
            if (r->fd_out < 0 && r->fd_err < 0)
                wait_ms = 2;   /* its pipes are closed: it is about to end */
        }
        poll(pf, (nfds_t)n, wait_ms);
        for (int i = 0; i < nactive; i++) {
            GrSub *s = &G->subs[active[i]];
            gr_run_pump(G, &s->run);
            if (!run_over(&s->run))
                continue;
            finish_sub(G, s);
            full += s->score >= s->max;
            progress(G, ++done, full);
            active[i--] = active[--nactive];
        }
    }
    free(active);
    free(pf);
}

/* {====== Results ======} */

typedef void (*ClassWriter)(FILE *f, Grader *G);

static void gradescope_one(FILE *f, Grader *G)
{
    gr_write_gradescope(f, &G->subs[0]);
}

static const ClassWriter writers[GF_NFORMATS] = {gradescope_one, gr_write_tap, gr_write_junit,
                                                 gr_write_json, gr_write_csv, NULL};

static int write_format(Grader *G, int k, const char *dest, bool asked)
{
    if (k == GF_GRADESCOPE && G->nsubs != 1) {
        if (asked && G->formats[k][0]) {
            fprintf(stderr, "gfxlab grade: gradescope results are per submission: with "
                            "several, use --out (each folder holds its results.json)\n");
            return 64;
        }
        return 0;   /* in --out: every submission has its own */
    }
    if (k == GF_TAP && G->tap_fd >= 0) {
        FILE *f = fdopen(dup(G->tap_fd), "w");
        if (!f)
            return 74;
        gr_write_tap(f, G);
        return fclose(f) == 0 ? 0 : 74;
    }
    if (!dest || strcmp(dest, "-") == 0) {
        if (k == GF_HTML)
            gr_write_html(G, NULL);
        else
            writers[k](stdout, G);
        return 0;
    }
    if (k == GF_HTML)
        return gr_write_html(G, dest) == 0 ? 0 : 74;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char *tmp;
    FILE *f = rs_atomic_open(&ctx, dest, &tmp);
    if (!f) {
        fprintf(stderr, "gfxlab grade: %s\n", ctx.err);
        return 74;
    }
    writers[k](f, G);
    return rs_atomic_close(&ctx, f, tmp, dest, !ferror(f)) == RS_OK ? 0 : 74;
}

static void print_summary(Grader *G)
{
    for (int i = 0; i < G->nsubs; i++) {
        const GrSub *s = &G->subs[i];
        printf("%s: %g / %g%s%s\n", s->name, floor(s->score * 1e4 + 0.5) / 1e4, s->max,
               s->infra_error ? ": " : "", s->infra_error ? s->note : "");
        for (int k = 0; k < s->ntests; k++) {
            const GrTest *t = &s->tests[k];
            static const char *const w[] = {"ok    ", "FAILED", "ERROR ", "skip  "};
            printf("  %s %s. %s (%g/%g): %s\n", w[t->status], t->number, t->name,
                   floor(t->score * 1e4 + 0.5) / 1e4, t->max, t->output ? t->output : "");
        }
    }
}

static int write_results(Grader *G)
{
    bool chosen = false;
    for (int k = 0; k < GF_NFORMATS; k++)
        chosen = chosen || G->formats[k];
    if (!chosen && !G->out_dir) {
        if (!G->quiet)
            print_summary(G);
        return G->failed_io ? 74 : 0;
    }
    int rc = 0;
    for (int k = 0; k < GF_NFORMATS; k++) {
        const char *dest = G->formats[k];
        if (chosen && !dest)
            continue;
        char *path = NULL;
        if ((!dest || !dest[0]) && G->out_dir)
            path = gr_printf(G, "%s/%s", G->out_dir, format_files[k]);
        else if (dest && dest[0])
            path = gr_strdup(G, dest);
        if (path || G->tap_fd < 0 || k == GF_TAP) {
            int r = write_format(G, k, path, chosen);
            rc = rc ? rc : r;
        }
        free(path);
    }
    return rc ? rc : G->failed_io ? 74 : 0;
}

/* {====== Merging shards ======} */

static void copy_tree_plain(Grader *G, const char *from, const char *to)
{
    make_dirs(to);
    DIR *d = opendir(from);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char *a = gr_printf(G, "%s/%s", from, e->d_name), *b = gr_printf(G, "%s/%s", to, e->d_name);
        struct stat st;
        if (lstat(a, &st) == 0 && S_ISREG(st.st_mode))
            gr_copy_file(a, b);
        free(a);
        free(b);
    }
    if (d)
        closedir(d);
}

static bool same_dir(const char *a, const char *b)
{
    struct stat x, y;
    return stat(a, &x) == 0 && stat(b, &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

static int merge_one(Grader *G, const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "gfxlab grade: cannot read '%s': %s\n", dir, strerror(errno));
        return 74;
    }
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char *sub = gr_printf(G, "%s/%s", dir, e->d_name);
        char *rj = gr_printf(G, "%s/result.json", sub);
        char *to = gr_printf(G, "%s/%s", G->out_dir, e->d_name);
        if (strcmp(e->d_name, "reference") == 0 && !same_dir(sub, to)) {
            copy_tree_plain(G, sub, to);
        } else if (access(rj, R_OK) == 0) {
            G->subs = gr_realloc(G, G->subs, sizeof *G->subs * (size_t)(G->nsubs + 1));
            GrSub *s = &G->subs[G->nsubs];
            if (gr_read_sub_json(G, rj, s)) {
                s->dirname = gr_strdup(G, e->d_name);
                G->nsubs++;
                if (!same_dir(sub, to))
                    copy_tree_plain(G, sub, to);
            } else {
                fprintf(stderr, "gfxlab grade: %s\n", G->msg);
            }
        }
        free(sub);
        free(rj);
        free(to);
    }
    closedir(d);
    char *cj = gr_printf(G, "%s/grade.json", dir), err[200];
    GjDoc *doc = gj_parse_file(cj, 1 << 30, err, sizeof err);
    const char *t = gj_str(gj_get(gj_root(doc), "spec"), NULL);
    if (t && !G->title) {
        snprintf(G->title_buf, sizeof G->title_buf, "%s", t);
        G->title = G->title_buf;
    }
    gj_free(doc);
    free(cj);
    return 0;
}

static int merge(Grader *G)
{
    if (make_dirs(G->out_dir) != 0) {
        fprintf(stderr, "gfxlab grade: cannot make '%s': %s\n", G->out_dir, strerror(errno));
        return 74;
    }
    for (int i = 0; i < G->nsubs_in; i++) {
        int rc = merge_one(G, G->subs_in[i]);
        if (rc)
            return rc;
    }
    if (G->nsubs == 0) {
        fprintf(stderr, "gfxlab grade: no graded submission in the folders given\n");
        return 74;
    }
    qsort(G->subs, (size_t)G->nsubs, sizeof *G->subs, by_name);
    if (!G->title)
        G->title = "grades";
    /* the tests' names, for the tables, from the first submission */
    const GrSub *s0 = &G->subs[0];
    G->spec.tests = gr_alloc(G, sizeof *G->spec.tests * (size_t)(s0->ntests + 1));
    G->spec.ntests = s0->ntests;
    for (int k = 0; k < s0->ntests; k++)
        G->spec.tests[k].name = gr_strdup(G, s0->tests[k].name);
    return write_results(G);
}

/* {====== Entry ======} */

static void free_sub(GrSub *s)
{
    for (int k = 0; k < s->ntests; k++) {
        GrTest *t = &s->tests[k];
        free(t->name);
        free(t->output);
        free(t->visibility);
        free(t->figures);
        free(t->sub_file);
        free(t->ref_file);
        free(t->diff_file);
        free(t->text_diff);
    }
    free(s->tests);
    gr_run_free(&s->run);
    free(s->name);
    free(s->dirname);
    free(s->path);
    free(s->script);
    free(s->source_line);
    free(s->note);
}

static void grader_free(Grader *G)
{
    for (int i = 0; i < G->nsubs; i++)
        free_sub(&G->subs[i]);
    free(G->subs);
    gr_cache_free(&G->ref_images);
    if (G->work && !G->keep)
        gr_rmtree(G->work);
    if (G->work && G->keep)
        fprintf(stderr, "gfxlab grade: the runs' folders are kept in %s\n", G->work);
    free(G->work);
    gr_run_free(&G->ref);
    if (G->merge) {
        for (int k = 0; k < G->spec.ntests; k++)
            free(G->spec.tests[k].name);
        free(G->spec.tests);
    } else {
        gr_spec_free(G);
    }
    free(G->subs_in);
    free((char *)G->self);
    free((char *)G->gfxcc);
}

static int grade(Grader *G, const char *argv0)
{
    G->self = self_path(G, argv0);
    if (G->merge)
        return merge(G);
    G->gfxcc = find_gfxcc(G);
    int rc = make_work(G);
    if (rc)
        return rc;
    if ((rc = gr_spec_load(G, G->spec_path)) != 0)
        return rc;
    const char *slash = strrchr(G->spec_path, '/');
    G->title = slash ? slash + 1 : G->spec_path;
    const char *html = G->formats[GF_HTML];
    if (!G->out_dir && html && html[0] && strcmp(html, "-") != 0) {
        /* the report's pictures go beside it */
        const char *sl = strrchr(html, '/');
        snprintf(G->html_dir, sizeof G->html_dir, "%.*s", sl ? (int)(sl - html) : 1,
                 sl ? html : ".");
        G->out_dir = G->html_dir;
    }
    if (G->out_dir && make_dirs(G->out_dir) != 0) {
        fprintf(stderr, "gfxlab grade: cannot make '%s': %s\n", G->out_dir, strerror(errno));
        return 74;
    }
    if ((rc = run_reference(G)) != 0)
        return rc;
    collect(G);
    if (G->nsubs == 0) {
        fprintf(stderr, "gfxlab grade: no submission to grade%s\n",
                G->shard_n > 1 ? " in this shard" : "");
        return write_results(G);
    }
    G->progress = !G->quiet && isatty(2);
    grade_all(G);
    return write_results(G);
}

int gr_grade_main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(grade_usage, stdout);
            return 0;
        }
    Grader *G = calloc(1, sizeof *G);
    if (!G) {
        fprintf(stderr, "gfxlab grade: out of memory\n");
        return 70;
    }
    close_on_exec_all();
    signal(SIGPIPE, SIG_IGN);
    int rc;
    if (setjmp(G->oom) == 0) {
        rc = parse_args(G, argc, argv);
        if (rc == 0)
            rc = grade(G, argv[0]);
    } else {
        fprintf(stderr, "gfxlab grade: out of memory\n");
        rc = 70;
    }
    grader_free(G);
    free(G);
    return rc;
}
