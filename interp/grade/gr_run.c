/* gr_run: one run of a script (the reference or a submission) as a child
 * process: a fresh folder holding only its files, `gfxlab --sandbox` (or
 * `gfxcc --run --sandbox` for C) with the spec's limits, its printed output
 * captured through a pipe, and afterwards what its report and its output
 * folder say (see gr.h). Nothing the child prints is ever read as a report. */
#define _XOPEN_SOURCE 700   /* nftw */
#include "gr.h"

#include "core/sha256.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { COPY_MAX_FILES = 2000, COPY_MAX_DEPTH = 16, ERR_KEEP = 64 << 10, OUTPUTS_MAX = 200 };
#define COPY_MAX_BYTES ((int64_t)64 << 20)

double gr_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* {====== Folders ======} */

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    if (flag == FTW_DP)
        rmdir(path);
    else
        unlink(path);
    return 0;
}

void gr_rmtree(const char *path)
{
    nftw(path, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

typedef struct Copy {
    Grader *G;
    int files;
    int64_t bytes;
} Copy;

static int copy_file(Copy *c, const char *from, const char *to, int64_t size)
{
    if (++c->files > COPY_MAX_FILES || (c->bytes += size) > COPY_MAX_BYTES) {
        snprintf(c->G->msg, sizeof c->G->msg,
                 "the submission holds more than %d files or %lld MiB", COPY_MAX_FILES,
                 (long long)(COPY_MAX_BYTES >> 20));
        return -1;
    }
    int in = open(from, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    int out = in < 0 ? -1 : open(to, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    char buf[1 << 16];
    ssize_t n = 0;
    while (out >= 0 && (n = read(in, buf, sizeof buf)) > 0)
        if (write(out, buf, (size_t)n) != n) {
            n = -1;
            break;
        }
    int err = errno;
    if (in >= 0)
        close(in);
    if (out >= 0 && close(out) != 0)
        n = -1;
    if (in < 0 || out < 0 || n < 0) {
        snprintf(c->G->msg, sizeof c->G->msg, "cannot copy '%s': %s", from, strerror(err));
        return -1;
    }
    return 0;
}

/* Copy the regular files and folders under from into to (links, devices
 * and pipes are skipped: they could lead outside). */
static int copy_tree(Copy *c, const char *from, const char *to, int depth)
{
    DIR *d = opendir(from);
    if (!d) {
        snprintf(c->G->msg, sizeof c->G->msg, "cannot read '%s': %s", from, strerror(errno));
        return -1;
    }
    int rc = 0;
    struct dirent *e;
    while (rc == 0 && (e = readdir(d))) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        char *src = gr_printf(c->G, "%s/%s", from, e->d_name);
        char *dst = gr_printf(c->G, "%s/%s", to, e->d_name);
        struct stat st;
        if (lstat(src, &st) == 0 && S_ISREG(st.st_mode))
            rc = copy_file(c, src, dst, st.st_size);
        else if (lstat(src, &st) == 0 && S_ISDIR(st.st_mode) && depth < COPY_MAX_DEPTH)
            rc = mkdir(dst, 0755) == 0 ? copy_tree(c, src, dst, depth + 1) : -1;
        free(src);
        free(dst);
    }
    closedir(d);
    return rc;
}

/* Make the folders of a relative path under root. */
static void make_parents(Grader *G, const char *root, const char *rel)
{
    char *p = gr_printf(G, "%s/%s", root, rel);
    for (char *s = p + strlen(root) + 1; *s; s++)
        if (*s == '/') {
            *s = 0;
            mkdir(p, 0755);
            *s = '/';
        }
    free(p);
}

static int copy_inputs(Grader *G, Copy *c, const char *in)
{
    for (int i = 0; i < G->spec.ninputs; i++) {
        const char *rel = G->spec.inputs[i];
        char *src = gr_printf(G, "%s%s%s", G->spec.dir, G->spec.dir[0] ? "/" : "", rel);
        char *dst = gr_printf(G, "%s/%s", in, rel);
        make_parents(G, in, rel);
        struct stat st;
        unlink(dst);   /* the spec's input wins over a submission's file of that name */
        int rc = stat(src, &st) == 0 ? copy_file(c, src, dst, st.st_size) : -1;
        if (rc)
            snprintf(G->msg, sizeof G->msg, "cannot copy the input '%s'", rel);
        free(src);
        free(dst);
        if (rc)
            return -1;
    }
    return 0;
}

int gr_run_prepare(Grader *G, GrRun *r, const char *src, const char *script)
{
    r->pid = -1;
    r->fd_out = r->fd_err = -1;
    r->script = gr_strdup(G, script);
    char *in = gr_printf(G, "%s/in", r->dir), *out = gr_printf(G, "%s/out", r->dir);
    int rc = -1;
    Copy c = {G, 0, 0};
    struct stat st;
    if (mkdir(r->dir, 0700) != 0 || mkdir(in, 0755) != 0 || mkdir(out, 0755) != 0) {
        snprintf(G->msg, sizeof G->msg, "cannot make the folder '%s': %s", r->dir,
                 strerror(errno));
    } else if (stat(src, &st) != 0) {
        snprintf(G->msg, sizeof G->msg, "cannot read '%s': %s", src, strerror(errno));
    } else if (S_ISDIR(st.st_mode)) {
        rc = copy_tree(&c, src, in, 0);
    } else {
        char *dst = gr_printf(G, "%s/%s", in, script);
        rc = copy_file(&c, src, dst, st.st_size);
        free(dst);
    }
    if (rc == 0)
        rc = copy_inputs(G, &c, in);
    free(in);
    free(out);
    return rc;
}

bool gr_copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
    char buf[1 << 15];
    size_t n;
    bool ok = out != NULL;
    while (ok && (n = fread(buf, 1, sizeof buf, in)) > 0)
        ok = fwrite(buf, 1, n, out) == n;
    if (in)
        fclose(in);
    if (out && fclose(out) != 0)
        ok = false;
    return ok;
}

const ImgAnim *gr_cache_get(Grader *G, GrAnimCache *c, const char *name, const char *path,
                            RsCtx *ctx)
{
    for (int i = 0; i < c->n; i++)
        if (strcmp(c->names[i], name) == 0)
            return c->anims[i];
    ImgAnim *a = img_load_anim_file(ctx, path, NULL);
    if (!a)
        return NULL;
    c->anims = gr_realloc(G, c->anims, sizeof *c->anims * (size_t)(c->n + 1));
    c->names = gr_realloc(G, c->names, sizeof *c->names * (size_t)(c->n + 1));
    c->anims[c->n] = a;
    c->names[c->n++] = gr_strdup(G, name);
    return a;
}

void gr_cache_free(GrAnimCache *c)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    for (int i = 0; i < c->n; i++) {
        img_anim_free(&ctx, c->anims[i]);
        free(c->names[i]);
    }
    free(c->anims);
    free(c->names);
    memset(c, 0, sizeof *c);
}

/* {====== Starting ======} */

typedef struct Argv {
    const char *v[96];
    char *owned[48];
    int n, nowned;
} Argv;

static void arg(Argv *a, const char *s)
{
    if (a->n < 95)
        a->v[a->n++] = s;
    a->v[a->n] = NULL;
}

static void argf(Grader *G, Argv *a, const char *opt, double x)
{
    if (a->nowned >= 48)
        return;
    char *s = gr_printf(G, "%.17g", x);
    a->owned[a->nowned++] = s;
    arg(a, opt);
    arg(a, s);
}

/* Seconds of wall time after which a child is stopped: a safety net for a
 * child stuck waiting, far beyond what its CPU limit allows it to compute. */
static double wall_net(const GrLimits *l)
{
    return l->cpu * 10 > 60 ? l->cpu * 10 : 60;
}

static void child_args(Grader *G, GrRun *r, Argv *a)
{
    const GrLimits *l = &G->spec.lim;
    char *report = gr_printf(G, "%s/report.json", r->dir);
    char *out = gr_printf(G, "%s/out", r->dir);
    a->owned[a->nowned++] = report;
    a->owned[a->nowned++] = out;
    if (r->is_c) {
        arg(a, G->gfxcc);
        arg(a, "--run");
    } else {
        arg(a, G->self);
    }
    arg(a, "--sandbox");
    arg(a, "--report");
    arg(a, report);
    arg(a, "-o");
    arg(a, out);
    argf(G, a, "--max-steps", l->steps);
    argf(G, a, "--max-memory", l->memory_mib);
    argf(G, a, "--max-depth", l->depth);
    if (l->side > 0)
        argf(G, a, "--max-side", l->side);
    if (l->pixels_mib > 0)
        argf(G, a, "--max-pixels", l->pixels_mib);
    argf(G, a, "--max-time", wall_net(l));
    argf(G, a, "--max-cpu", l->cpu);
    argf(G, a, "--max-stdout", l->stdout_bytes);
    argf(G, a, "--max-files", l->files);
    argf(G, a, "--max-file-mib", l->file_mib);
    if (G->spec.nprobes && !r->is_c) {
        for (int i = 0; i < G->spec.nprobes; i++) {
            arg(a, "--probe");
            arg(a, G->spec.probes[i]);
        }
        char *probe = gr_printf(G, "%s/probe.json", r->dir);
        a->owned[a->nowned++] = probe;
        arg(a, "--probe-out");
        arg(a, probe);
    }
    arg(a, r->script);
}

static void set_limit(int res, rlim_t soft, rlim_t hard)
{
    struct rlimit rl = {soft, hard};
    setrlimit(res, &rl);
}

/* In the child, between vfork and exec: it shares the grader's memory, so
 * only system calls that write no memory of it (everything it uses was
 * prepared before). */
typedef struct ChildLimits {
    rlim_t cpu, fsize;
} ChildLimits;

_Noreturn static void exec_child(const char *in, const int *po, const int *pe, Argv *a,
                                 const ChildLimits *l)
{
    setpgid(0, 0);
    int null = open("/dev/null", O_RDONLY);
    if (null < 0 || dup2(null, 0) < 0 || dup2(po[1], 1) < 0 || dup2(pe[1], 2) < 0 ||
        chdir(in) != 0)
        _exit(127);
    /* backstops behind the child's own checks */
    set_limit(RLIMIT_CPU, l->cpu, l->cpu + 1);
    set_limit(RLIMIT_CORE, 0, 0);
    set_limit(RLIMIT_FSIZE, l->fsize, l->fsize);
    signal(SIGPIPE, SIG_DFL);
    execv(a->v[0], (char *const *)a->v);
    static const char msg[] = "gfxlab grade: cannot start the run\n";
    if (write(2, msg, sizeof msg - 1) < 0)
        _exit(127);
    _exit(127);
}

/* A pipe whose ends no other child inherits. */
static int pipe_cloexec(int p[2])
{
    if (pipe(p) != 0)
        return -1;
    fcntl(p[0], F_SETFD, FD_CLOEXEC);
    fcntl(p[1], F_SETFD, FD_CLOEXEC);
    return 0;
}

int gr_run_start(Grader *G, GrRun *r)
{
    Argv a = {.n = 0};
    child_args(G, r, &a);
    char *in = gr_printf(G, "%s/in", r->dir);
    int po[2], pe[2];
    if (pipe_cloexec(po) != 0 || pipe_cloexec(pe) != 0) {
        snprintf(G->msg, sizeof G->msg, "cannot make a pipe: %s", strerror(errno));
        free(in);
        return -1;
    }
    const GrLimits *l = &G->spec.lim;
    /* backstops: past the child's own checks (and its supervisor's) */
    ChildLimits cl = {(rlim_t)ceil(l->cpu * 1.2) + 2,
                      (rlim_t)(l->file_mib * 1048576.0) + ((rlim_t)256 << 20)};
    fflush(NULL);
    r->started = gr_now();
    /* vfork: no copy of the grader's page tables, no copy-on-write faults
     * afterwards; the child only sets itself up and execs */
    pid_t pid = vfork();
    if (pid == 0)
        exec_child(in, po, pe, &a, &cl);
    free(in);
    for (int i = 0; i < a.nowned; i++)
        free(a.owned[i]);
    close(po[1]);
    close(pe[1]);
    if (pid < 0) {
        snprintf(G->msg, sizeof G->msg, "cannot start a process: %s", strerror(errno));
        close(po[0]);
        close(pe[0]);
        return -1;
    }
    setpgid(pid, pid);
    r->pid = pid;
    r->fd_out = po[0];
    r->fd_err = pe[0];
    fcntl(r->fd_out, F_SETFL, O_NONBLOCK);
    fcntl(r->fd_err, F_SETFL, O_NONBLOCK);
    return 0;
}

/* {====== While it runs ======} */

static void kill_run(GrRun *r, const char *limit)
{
    if (r->pid > 0 && !r->killed) {
        kill(-r->pid, SIGKILL);
        kill(r->pid, SIGKILL);
        r->killed = true;
        r->kill_limit = limit;
    }
}

/* Read what is there; returns false once the pipe is closed. */
static bool drain(Grader *G, int *fd, char **text, size_t *len, size_t keep, size_t *total)
{
    char buf[1 << 16];
    for (;;) {
        ssize_t n = read(*fd, buf, sizeof buf);
        if (n > 0) {
            size_t room = *len < keep ? keep - *len : 0, take = (size_t)n < room ? (size_t)n : room;
            if (take) {
                *text = gr_realloc(G, *text, *len + take + 1);
                memcpy(*text + *len, buf, take);
                *len += take;
                (*text)[*len] = 0;
            }
            if (total)
                *total += (size_t)n;
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EINTR))
            return true;
        close(*fd);
        *fd = -1;
        return false;
    }
}

/* Printed bytes past which a run is stopped: 64 times what is kept, at
 * least 64 MiB. */
static double stdout_hard(const GrLimits *l)
{
    return l->stdout_bytes * 64.0 > 64.0 * 1048576 ? l->stdout_bytes * 64.0 : 64.0 * 1048576;
}

bool gr_run_pump(Grader *G, GrRun *r)
{
    size_t keep = (size_t)G->spec.lim.stdout_bytes;
    if (r->fd_out >= 0)
        drain(G, &r->fd_out, &r->out_text, &r->out_len, keep, &r->out_total);
    if (r->fd_err >= 0)
        drain(G, &r->fd_err, &r->err_text, &r->err_len, ERR_KEEP, NULL);
    /* printing far past what is kept only wastes the machine: stop it */
    if ((double)r->out_total > stdout_hard(&G->spec.lim))
        kill_run(r, "stdout_bytes");
    if (gr_now() - r->started > wall_net(&G->spec.lim) + 5)
        kill_run(r, "wall_time");
    return r->fd_out >= 0 || r->fd_err >= 0;
}

/* {====== Reading what it left ======} */

static const char *signal_name(int s)
{
    switch (s) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGXCPU: return "SIGXCPU";
    case SIGXFSZ: return "SIGXFSZ";
    case SIGFPE: return "SIGFPE";
    case SIGBUS: return "SIGBUS";
    case SIGILL: return "SIGILL";
    case SIGTERM: return "SIGTERM";
    case SIGPIPE: return "SIGPIPE";
    default: return "signal";
    }
}

static void set_status(Grader *G, GrRun *r, const char *status, int code, const char *msg)
{
    free(r->status);
    r->status = gr_strdup(G, status);
    r->exit_code = code;
    if (msg) {
        free(r->err_msg);
        r->err_msg = gr_strdup(G, msg);
        free(r->err_file);
        r->err_file = NULL;
        r->err_line = r->err_col = 0;
    }
}

static void set_limit_hit(Grader *G, GrRun *r, const char *name, double value, const char *msg)
{
    set_status(G, r, "limit", 70, msg);
    free(r->limit_name);
    r->limit_name = gr_strdup(G, name);
    r->limit_value = value;
}

static void read_error(Grader *G, GrRun *r, const GjVal *e)
{
    if (gj_is_null(e))
        return;
    r->err_msg = gr_strdup(G, gj_str(gj_get(e, "message"), ""));
    r->err_file = gr_strdup(G, gj_str(gj_get(e, "file"), NULL));
    r->err_line = (int)gj_num(gj_get(e, "line"), 0);
    r->err_col = (int)gj_num(gj_get(e, "column"), 0);
}

static const char *kind_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot && strlen(dot + 1) < 8 ? dot + 1 : "file";
}

static void add_output(Grader *G, GrRun *r, const char *rel)
{
    for (int i = 0; i < r->noutputs; i++)
        if (strcmp(r->outputs[i].path, rel) == 0)
            return;
    if (r->noutputs >= OUTPUTS_MAX)
        return;
    r->outputs = gr_realloc(G, r->outputs, sizeof *r->outputs * (size_t)(r->noutputs + 1));
    GrOutput *o = &r->outputs[r->noutputs++];
    memset(o, 0, sizeof *o);
    o->path = gr_strdup(G, rel);
    snprintf(o->kind, sizeof o->kind, "%s", kind_of(rel));
}

/* A path the report gives, relative to the output folder. */
static const char *relative_out(const char *p, const char *out)
{
    size_t n = strlen(out);
    if (strncmp(p, out, n) == 0 && p[n] == '/')
        return p + n + 1;
    return p;
}

static void read_outputs(Grader *G, GrRun *r, const GjVal *outs, const char *out)
{
    for (int i = 0; i < gj_len(outs); i++) {
        const GjVal *o = gj_at(outs, i);
        const char *p = o->type == GJ_STR ? o->str : gj_str(gj_get(o, "path"), NULL);
        if (!p)
            continue;
        add_output(G, r, relative_out(p, out));
        GrOutput *g = &r->outputs[r->noutputs - 1];
        if (o->type != GJ_OBJ)
            continue;
        g->implicit = gj_bool(gj_get(o, "implicit"), false);
        g->w = (int)gj_num(gj_get(o, "width"), 0);
        g->h = (int)gj_num(gj_get(o, "height"), 0);
        g->frames = (int)gj_num(gj_get(o, "frames"), 0);
        snprintf(g->sha256, sizeof g->sha256, "%s", gj_str(gj_get(o, "sha256"), ""));
    }
}

static bool read_report(Grader *G, GrRun *r)
{
    char *path = gr_printf(G, "%s/report.json", r->dir), err[200];
    char *out = gr_printf(G, "%s/out", r->dir);
    GjDoc *d = gj_parse_file(path, 64 << 20, err, sizeof err);
    const GjVal *j = gj_root(d);
    if (j && j->type == GJ_OBJ) {
        set_status(G, r, gj_str(gj_get(j, "status"), "runtime_error"),
                   (int)gj_num(gj_get(j, "exit_code"), 70), NULL);
        read_error(G, r, gj_get(j, "error"));
        const GjVal *lim = gj_get(j, "limit");
        if (!gj_is_null(lim)) {
            r->limit_name = gr_strdup(G, gj_str(gj_get(lim, "name"), "?"));
            r->limit_value = gj_num(gj_get(lim, "value"), 0);
        }
        const GjVal *sg = gj_get(j, "signal");
        if (!gj_is_null(sg))
            r->sig = (int)gj_num(gj_get(sg, "number"), 0);
        read_outputs(G, r, gj_get(j, "outputs"), out);
        r->steps = gj_num(gj_get(j, "steps"), 0);
        r->peak_memory = gj_num(gj_get(j, "peak_memory_bytes"), 0);
        r->cpu_seconds = gj_num(gj_get(j, "cpu_seconds"), 0);
        const GjVal *so = gj_get(j, "stdout");
        if (gj_bool(gj_get(so, "truncated"), false))
            r->out_truncated = true;
    }
    bool ok = j && j->type == GJ_OBJ;
    gj_free(d);
    free(path);
    free(out);
    return ok;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Size, dimensions and digest of an output the report described less fully. */
static void describe(Grader *G, GrRun *r, GrOutput *o)
{
    char *full = gr_run_out_path(G, r, o->path);
    struct stat st;
    if (stat(full, &st) == 0)
        o->bytes = st.st_size;
    if (o->w == 0) {
        unsigned char h[32];
        FILE *f = fopen(full, "rb");
        size_t n = f ? fread(h, 1, sizeof h, f) : 0;
        if (f)
            fclose(f);
        if (n >= 24 && memcmp(h, "\x89PNG", 4) == 0)
            o->w = (int)be32(h + 16), o->h = (int)be32(h + 20);
        else if (n >= 10 && memcmp(h, "GIF8", 4) == 0)
            o->w = h[6] | h[7] << 8, o->h = h[8] | h[9] << 8;
    }
    if (!o->sha256[0] && rs_sha256_file(full, o->sha256) != 0)
        o->sha256[0] = 0;
    free(full);
}

/* Count what the run wrote (for the file limits) and list what the report
 * did not. */
static void scan_out(Grader *G, GrRun *r, const char *dir, const char *rel, int depth,
                     int *files, int64_t *bytes)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d))) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        char *p = gr_printf(G, "%s/%s", dir, e->d_name);
        char *q = rel[0] ? gr_printf(G, "%s/%s", rel, e->d_name) : gr_strdup(G, e->d_name);
        struct stat st;
        if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode) && depth < 8) {
            scan_out(G, r, p, q, depth + 1, files, bytes);
        } else if (lstat(p, &st) == 0) {
            ++*files;
            *bytes += st.st_size;
            if (S_ISREG(st.st_mode) && !strstr(e->d_name, ".tmp"))
                add_output(G, r, q);
        }
        free(p);
        free(q);
    }
    if (d)
        closedir(d);
}

static void check_files(Grader *G, GrRun *r)
{
    int files = 0;
    int64_t bytes = 0;
    char *out = gr_printf(G, "%s/out", r->dir);
    scan_out(G, r, out, "", 0, &files, &bytes);
    free(out);
    const GrLimits *l = &G->spec.lim;
    if (strcmp(r->status, "ok") != 0)
        return;
    char msg[160];
    if (files > l->files) {
        snprintf(msg, sizeof msg, "output file limit reached (%d files; at most %d)", files,
                 l->files);
        set_limit_hit(G, r, "output_files", l->files, msg);
    } else if ((double)bytes > l->file_mib * 1048576.0) {
        snprintf(msg, sizeof msg, "output size limit reached (%.1f MiB; at most %g MiB)",
                 (double)bytes / 1048576.0, l->file_mib);
        set_limit_hit(G, r, "output_bytes", l->file_mib, msg);
    }
}

/* What the wait status says when the report cannot be trusted or is missing. */
static void from_wait(Grader *G, GrRun *r, bool have_report)
{
    int ws = r->wait_status;
    char msg[200];
    if (r->killed) {
        if (strcmp(r->kill_limit, "stdout_bytes") == 0)
            r->out_total = (size_t)stdout_hard(&G->spec.lim) + 1;   /* not when it was seen */
        if (strcmp(r->kill_limit, "stdout_bytes") == 0)
            snprintf(msg, sizeof msg, "printed more than %.0f bytes; stopped",
                     stdout_hard(&G->spec.lim));
        else
            snprintf(msg, sizeof msg, "still running after %g seconds; stopped",
                     wall_net(&G->spec.lim) + 5);
        set_limit_hit(G, r, r->kill_limit,
                      strcmp(r->kill_limit, "wall_time") == 0 ? wall_net(&G->spec.lim)
                                                             : G->spec.lim.stdout_bytes,
                      msg);
    } else if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGXCPU) {
        snprintf(msg, sizeof msg, "CPU time limit reached (%g s)", G->spec.lim.cpu);
        set_limit_hit(G, r, "cpu_time", G->spec.lim.cpu, msg);
    } else if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGXFSZ) {
        snprintf(msg, sizeof msg, "output size limit reached (%g MiB)", G->spec.lim.file_mib);
        set_limit_hit(G, r, "output_bytes", G->spec.lim.file_mib, msg);
    } else if (WIFSIGNALED(ws)) {
        r->sig = WTERMSIG(ws);
        snprintf(msg, sizeof msg, "killed by signal %d (%s)", r->sig, signal_name(r->sig));
        set_status(G, r, "signal", 128 + r->sig, msg);
    } else if (!have_report) {
        int code = WIFEXITED(ws) ? WEXITSTATUS(ws) : 70;
        const char *st = code == 0 ? "ok" : code == 64 ? "usage_error" : code == 65 ? "syntax_error"
                       : code == 74 ? "io_error" : "runtime_error";
        const char *first = r->err_text ? r->err_text : "the run left no report";
        const char *nl = strchr(first, '\n');
        char *line = gr_strndup(G, first, nl ? (size_t)(nl - first) : strlen(first));
        set_status(G, r, code == 0 ? "runtime_error" : st, code ? code : 70,
                   code == 0 ? "the run left no report" : line);
        free(line);
    }
}

void gr_run_finish(Grader *G, GrRun *r)
{
    while (r->fd_out >= 0 || r->fd_err >= 0) {
        struct pollfd p[2] = {{r->fd_out, POLLIN, 0}, {r->fd_err, POLLIN, 0}};
        poll(p, 2, 200);
        gr_run_pump(G, r);
    }
    if (r->pid > 0) {
        while (!r->reaped && waitpid(r->pid, &r->wait_status, 0) < 0 && errno == EINTR)
            ;
        kill(-r->pid, SIGKILL);   /* anything it left behind */
        r->pid = -1;
    }
    r->seconds = gr_now() - r->started;
    bool have = read_report(G, r);
    from_wait(G, r, have);
    if (!r->status)
        r->status = gr_strdup(G, "runtime_error");
    check_files(G, r);
    for (int i = 0; i < r->noutputs; i++)
        describe(G, r, &r->outputs[i]);
    if (!r->out_text)
        r->out_text = gr_strdup(G, "");
    /* a child that keeps only what the limit allows sends exactly that much
     * when it printed more */
    if (r->out_total > r->out_len || (double)r->out_total >= G->spec.lim.stdout_bytes)
        r->out_truncated = true;
    char *pp = gr_printf(G, "%s/probe.json", r->dir), err[200];
    if (strcmp(r->status, "ok") == 0 && access(pp, R_OK) == 0)
        r->probe = gj_parse_file(pp, 16 << 20, err, sizeof err);
    free(pp);
}

void gr_run_sync(Grader *G, GrRun *r)
{
    if (gr_run_start(G, r) != 0) {
        set_status(G, r, "io_error", 74, G->msg);
        r->out_text = gr_strdup(G, "");
        return;
    }
    gr_run_finish(G, r);
}

const GrOutput *gr_run_output(const GrRun *r, const char *name)
{
    for (int i = 0; i < r->noutputs; i++)
        if (strcmp(r->outputs[i].path, name) == 0)
            return &r->outputs[i];
    return NULL;
}

char *gr_run_out_path(Grader *G, const GrRun *r, const char *name)
{
    return gr_printf(G, "%s/out/%s", r->dir, name);
}

void gr_run_free(GrRun *r)
{
    if (r->fd_out >= 0)
        close(r->fd_out);
    if (r->fd_err >= 0)
        close(r->fd_err);
    for (int i = 0; i < r->noutputs; i++)
        free(r->outputs[i].path);
    free(r->outputs);
    free(r->dir);
    free(r->script);
    free(r->out_text);
    free(r->err_text);
    free(r->status);
    free(r->err_msg);
    free(r->err_file);
    free(r->limit_name);
    gj_free(r->probe);
    memset(r, 0, sizeof *r);
    r->fd_out = r->fd_err = -1;
}
