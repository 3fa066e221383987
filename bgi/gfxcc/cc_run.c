#define _GNU_SOURCE /* sigabbrev_np */
/* cc_run: running a compiled program the way the grader needs. It runs in
 * the output folder with its limits set by setrlimit (CPU, memory, file
 * size, processes, core files) and, under --sandbox, isolated by bubblewrap
 * where it is installed (no network, no other processes, the system
 * read-only, only the output folder writable). Its stdout is copied through
 * and kept for the report; the library tells, on descriptor 3, which files
 * it wrote and which limit stopped the program. */
#include "gfxcc.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifndef GFXCC_SANITIZED
#define GFXCC_SANITIZED 0
#endif

#define STATUS_FD 3
#define MAX_SNAP 4096

/* {====== Files before the run ======} */

typedef struct Snap {
    char name[256];
    struct timespec mtime;
    off_t size;
} Snap;

static int snapshot(const char *dir, Snap *snap, int max)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL && n < max) {
        char path[4400];
        struct stat sb;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        if (stat(path, &sb) != 0 || !S_ISREG(sb.st_mode) || strlen(de->d_name) >= 256)
            continue;
        snprintf(snap[n].name, sizeof snap[n].name, "%s", de->d_name);
        snap[n].mtime = sb.st_mtim;
        snap[n++].size = sb.st_size;
    }
    if (d)
        closedir(d);
    return n;
}

static bool unchanged(const Snap *snap, int n, const char *name, const struct stat *sb)
{
    for (int i = 0; i < n; i++)
        if (strcmp(snap[i].name, name) == 0)
            return snap[i].size == sb->st_size && snap[i].mtime.tv_sec == sb->st_mtim.tv_sec &&
                   snap[i].mtime.tv_nsec == sb->st_mtim.tv_nsec;
    return false;
}

/* {====== The child ======} */

static void set_limit(int what, rlim_t soft, rlim_t hard)
{
    struct rlimit rl = {soft, hard};
    setrlimit(what, &rl);
}

static void child_limits(const CcLimits *l)
{
    if (l->cpu_seconds > 0) {
        rlim_t s = (rlim_t)(l->cpu_seconds + 0.999);
        set_limit(RLIMIT_CPU, s, s + 2);
    }
    if (l->memory_bytes > 0 && !GFXCC_SANITIZED)
        set_limit(RLIMIT_AS, (rlim_t)l->memory_bytes, (rlim_t)l->memory_bytes);
    if (l->output_bytes > 0)
        set_limit(RLIMIT_FSIZE, (rlim_t)l->output_bytes, (rlim_t)l->output_bytes);
    set_limit(RLIMIT_CORE, 0, 0);
    set_limit(RLIMIT_NPROC, 64, 64);
    /* deep recursion (students' own flood fills) gets a large stack */
    rlim_t stack = 256u << 20;
    if (l->memory_bytes > 0 && (rlim_t)l->memory_bytes / 2 < stack)
        stack = (rlim_t)l->memory_bytes / 2;
    set_limit(RLIMIT_STACK, stack, stack);
}

static void env_num(const char *name, double v)
{
    char b[64];
    snprintf(b, sizeof b, "%.17g", v);
    setenv(name, b, 1);
}

static void child_env(const CcOptions *o, const char *out_dir, const char *keys)
{
    char name[256];
    const char *src = strrchr(o->source, '/');
    snprintf(name, sizeof name, "%s", o->name ? o->name : src ? src + 1 : o->source);
    char *dot = strrchr(name, '.');
    if (!o->name && dot && dot != name)
        *dot = 0;
    setenv("GFX_TC_OUT", out_dir, 1);
    setenv("GFX_TC_NAME", name, 1);
    setenv("GFX_TC_KEYS", keys ? keys : "", 1);
    unsetenv("GFX_TC_KEYS_FILE");
    unsetenv("GFX_BGI_OUT");
    setenv("GFX_TC_REALTIME", o->real_time ? "1" : "0", 1);
    env_num("GFX_TC_STATUS_FD", STATUS_FD);
    if (o->key_idle_ms >= 0)
        env_num("GFX_TC_KEY_IDLE", (double)o->key_idle_ms);
    if (o->lim.frames > 0)
        env_num("GFX_TC_MAX_FRAMES", (double)o->lim.frames);
    if (o->lim.virtual_seconds > 0)
        env_num("GFX_TC_MAX_VTIME", o->lim.virtual_seconds);
    if (o->lim.output_files > 0)
        env_num("GFX_TC_MAX_FILES", (double)o->lim.output_files);
    if (o->lim.cpu_seconds > 0)
        env_num("GFX_TC_MAX_CPU", o->lim.cpu_seconds);
    /* a sanitized library (a test build) links the student's program with
     * the sanitizer runtimes; what the program itself leaks is its own
     * business */
    if (GFXCC_SANITIZED)
        setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
}

/* Where bubblewrap is, if it is there and works here. */
static const char *bwrap_path(void)
{
    static const char *const where[] = {"/usr/bin/bwrap", "/bin/bwrap", "/usr/local/bin/bwrap"};
    for (size_t i = 0; i < sizeof where / sizeof where[0]; i++) {
        if (access(where[i], X_OK) != 0)
            continue;
        char cmd[256];
        snprintf(cmd, sizeof cmd,
                 "%s --unshare-all --ro-bind / / --dev /dev /bin/true >/dev/null 2>&1", where[i]);
        if (system(cmd) == 0)
            return where[i];
    }
    return NULL;
}

static void arg(char **argv, int *n, const char *s)
{
    argv[(*n)++] = (char *)s;
}

/* bwrap's arguments: the system read-only, the program's folder read-only,
 * the output folder writable, nothing else (no /tmp, no home); no network,
 * no other processes, no capabilities. */
static int bwrap_args(char **argv, const char *bw, const char *exe_dir, const char *out_dir)
{
    static const char *const sys[] = {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"};
    static char links[6][PATH_MAX];
    int n = 0;
    arg(argv, &n, bw);
    const char *head[] = {"--unshare-all", "--die-with-parent", "--new-session", "--cap-drop",
                          "ALL", "--ro-bind", "/usr", "/usr", "--ro-bind-try",
                          "/etc/ld.so.cache", "/etc/ld.so.cache", "--ro-bind-try",
                          "/etc/localtime", "/etc/localtime", "--proc", "/proc", "--dev",
                          "/dev"};
    for (size_t i = 0; i < sizeof head / sizeof head[0]; i++)
        arg(argv, &n, head[i]);
    for (size_t i = 0; i < sizeof sys / sizeof sys[0]; i++) {
        struct stat sb;
        if (lstat(sys[i], &sb) != 0)
            continue;
        ssize_t k = S_ISLNK(sb.st_mode) ? readlink(sys[i], links[i], PATH_MAX - 1) : -1;
        if (k > 0) {
            links[i][k] = 0;
            arg(argv, &n, "--symlink");
            arg(argv, &n, links[i]);
        } else
            arg(argv, &n, "--ro-bind");
        arg(argv, &n, sys[i]);
        if (k <= 0)
            arg(argv, &n, sys[i]);
    }
    arg(argv, &n, "--ro-bind");
    arg(argv, &n, exe_dir);
    arg(argv, &n, exe_dir);
    arg(argv, &n, "--bind");
    arg(argv, &n, out_dir);
    arg(argv, &n, out_dir);
    arg(argv, &n, "--remount-ro"); /* everything else is read-only, even the new root */
    arg(argv, &n, "/");
    arg(argv, &n, "--chdir");
    arg(argv, &n, out_dir);
    arg(argv, &n, "--");
    return n;
}

static void exec_child(const CcOptions *o, const char *exe, const char *out_dir,
                       const char *bw, int out_fd, int status_fd, const char *keys)
{
    child_env(o, out_dir, keys);
    child_limits(&o->lim);
    dup2(out_fd, 1);
    dup2(status_fd, STATUS_FD);
    if (out_fd != 1 && out_fd != STATUS_FD)
        close(out_fd);
    if (status_fd != STATUS_FD)
        close(status_fd);
    if (chdir(out_dir) != 0)
        _exit(127);
    char *argv[200];
    int n = 0;
    char exe_dir[PATH_MAX];
    snprintf(exe_dir, sizeof exe_dir, "%s", exe);
    *strrchr(exe_dir, '/') = 0;
    if (bw)
        n = bwrap_args(argv, bw, exe_dir, out_dir);
    arg(argv, &n, exe);
    for (int i = 0; i < o->nprog_args && n < 198; i++)
        arg(argv, &n, o->prog_args[i]);
    argv[n] = NULL;
    execv(argv[0], argv);
    fprintf(stderr, "gfxcc: cannot run %s: %s\n", argv[0], strerror(errno));
    _exit(127);
}

/* {====== The parent ======} */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

typedef struct Pump {
    CcResult *r;
    long long keep;        /* stdout bytes to keep */
    char status[65536];    /* the status channel's lines */
    size_t nstatus;
} Pump;

static void take_stdout(Pump *p, const char *b, size_t n)
{
    CcResult *r = p->r;
    size_t off = 0;
    while (off < n) {
        ssize_t w = write(1, b + off, n - off);
        if (w <= 0 && errno != EINTR)
            break;
        if (w > 0)
            off += (size_t)w;
    }
    r->out_total += (long long)n;
    if ((long long)r->out_kept < p->keep) {
        size_t room = (size_t)(p->keep - (long long)r->out_kept), k = n < room ? n : room;
        char *t = realloc(r->out_text, r->out_kept + k + 1);
        if (t) {
            memcpy(t + r->out_kept, b, k);
            r->out_kept += k;
            t[r->out_kept] = 0;
            r->out_text = t;
        }
    }
}

/* Copy the child's stdout and status until both close or time runs out;
 * returns true if the wall-time limit was reached. */
static bool pump(Pump *p, int out_fd, int st_fd, double deadline)
{
    struct pollfd fds[2] = {{out_fd, POLLIN, 0}, {st_fd, POLLIN, 0}};
    char buf[65536];
    while (fds[0].fd >= 0 || fds[1].fd >= 0) {
        int ms = -1;
        if (deadline > 0) {
            double left = deadline - now_s();
            if (left <= 0)
                return true;
            ms = (int)(left * 1000) + 1;
        }
        int k = poll(fds, 2, ms);
        if (k < 0 && errno == EINTR)
            continue;
        for (int i = 0; i < 2; i++) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            ssize_t n = read(fds[i].fd, buf, sizeof buf);
            if (n <= 0) {
                close(fds[i].fd);
                fds[i].fd = -1;
            } else if (i == 0)
                take_stdout(p, buf, (size_t)n);
            else if (p->nstatus + (size_t)n < sizeof p->status) {
                memcpy(p->status + p->nstatus, buf, (size_t)n);
                p->nstatus += (size_t)n;
            }
        }
    }
    return false;
}

static bool noted(const char *status, const char *file)
{
    char want[1100];
    snprintf(want, sizeof want, "output\t%s\n", file);
    return strstr(status, want) != NULL;
}

static void collect_outputs(const char *out_dir, const Snap *snap, int nsnap, Pump *p)
{
    CcResult *r = p->r;
    DIR *d = opendir(out_dir);
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL) {
        char path[4400];
        struct stat sb;
        snprintf(path, sizeof path, "%s/%s", out_dir, de->d_name);
        if (lstat(path, &sb) != 0 || !S_ISREG(sb.st_mode) || unchanged(snap, nsnap, de->d_name, &sb))
            continue;
        CcOutput *no = realloc(r->outputs, (size_t)(r->noutputs + 1) * sizeof *no);
        if (!no)
            break;
        r->outputs = no;
        snprintf(no[r->noutputs].path, sizeof no[0].path, "%s", de->d_name);
        no[r->noutputs].implicit = noted(p->status, de->d_name);
        r->noutputs++;
    }
    if (d)
        closedir(d);
}

/* The limit line the library wrote, if any: "limit\tNAME\tVALUE\tMESSAGE". */
static bool status_limit(const char *status, CcResult *r)
{
    const char *l = strstr(status, "limit\t");
    while (l && l != status && l[-1] != '\n')
        l = strstr(l + 1, "limit\t");
    if (!l)
        return false;
    char name[64] = "", msg[1024] = "";
    double v = 0;
    if (sscanf(l, "limit\t%63[^\t]\t%lf\t%1023[^\n]", name, &v, msg) < 2)
        return false;
    snprintf(r->limit_name, sizeof r->limit_name, "%s", name);
    r->limit_value = v;
    snprintf(r->error.message, sizeof r->error.message, "%s", msg);
    return true;
}

/* The signal that killed the program inside bwrap (which exits 128 + sig
 * then), as the program's runtime said on the status channel; 0 if none. */
static int status_signal(const char *status, int st)
{
    if (!WIFEXITED(st) || WEXITSTATUS(st) <= 128)
        return 0;
    int sig = WEXITSTATUS(st) - 128;
    for (const char *l = status; (l = strstr(l, "signal\t")) != NULL; l++)
        if ((l == status || l[-1] == '\n') && atoi(l + 7) == sig)
            return sig;
    return 0;
}

static void set_limit_result(CcResult *r, const char *name, double v, const char *msg)
{
    r->status = "limit";
    r->exit_code = CC_RUNTIME;
    snprintf(r->limit_name, sizeof r->limit_name, "%s", name);
    r->limit_value = v;
    snprintf(r->error.message, sizeof r->error.message, "%s", msg);
    cc_warn("%s", msg);
}

/* What the wait status, the rusage and the status channel say. */
static void judge(const CcOptions *o, int st, bool timed_out, Pump *p)
{
    CcResult *r = p->r;
    char msg[256];
    p->status[p->nstatus] = 0;
    if (timed_out) {
        snprintf(msg, sizeof msg, "wall time limit reached (%g s)", o->lim.wall_seconds);
        set_limit_result(r, "wall_time", o->lim.wall_seconds, msg);
    } else if (status_limit(p->status, r)) {
        r->status = "limit";
        r->exit_code = CC_RUNTIME;
    } else if (WIFSIGNALED(st) || status_signal(p->status, st) > 0) {
        int sig = WIFSIGNALED(st) ? WTERMSIG(st) : status_signal(p->status, st);
        if ((sig == SIGKILL || sig == SIGXCPU) && o->lim.cpu_seconds > 0 &&
            r->cpu_seconds >= o->lim.cpu_seconds) {
            snprintf(msg, sizeof msg, "CPU time limit reached (%g s)", o->lim.cpu_seconds);
            set_limit_result(r, "cpu_time", o->lim.cpu_seconds, msg);
            return;
        }
        r->status = "signal";
        r->signal = sig;
        r->exit_code = CC_RUNTIME;
        snprintf(r->error.message, sizeof r->error.message, "the program was killed by %s (%s)",
                 sigabbrev_np(sig) ? sigabbrev_np(sig) : "a signal", strsignal(sig));
        cc_warn("%s", r->error.message);
    } else {
        r->program_status = WEXITSTATUS(st);
        if (r->program_status == 0) {
            r->status = "ok";
            r->exit_code = CC_OK;
        } else if (r->program_status == CC_USAGE && strstr(p->status, "usage\t")) {
            r->status = "usage_error";
            r->exit_code = CC_USAGE;
        } else {
            r->status = "runtime_error";
            r->exit_code = CC_RUNTIME;
            snprintf(r->error.message, sizeof r->error.message,
                     "the program exited with status %d", r->program_status);
        }
    }
}

static void output_total_limit(const CcOptions *o, const char *out_dir, CcResult *r)
{
    long long total = 0;
    for (int i = 0; i < r->noutputs; i++) {
        char path[4400];
        struct stat sb;
        snprintf(path, sizeof path, "%s/%s", out_dir, r->outputs[i].path);
        if (stat(path, &sb) == 0)
            total += sb.st_size;
    }
    if (o->lim.output_bytes > 0 && total > o->lim.output_bytes && strcmp(r->status, "ok") == 0) {
        char msg[256];
        snprintf(msg, sizeof msg, "output size limit reached (%g MiB)",
                 (double)o->lim.output_bytes / 1048576.0);
        set_limit_result(r, "output_bytes", (double)o->lim.output_bytes, msg);
    }
}

void cc_run(const CcOptions *o, const char *exe, const char *out_dir, CcResult *r)
{
    Snap *snap = calloc(MAX_SNAP, sizeof *snap);
    Pump *p = calloc(1, sizeof *p);
    int nsnap = snap ? snapshot(out_dir, snap, MAX_SNAP) : 0;
    const char *bw = o->sandbox ? bwrap_path() : NULL;
    if (o->sandbox && !bw)
        cc_warn("warning: bubblewrap (bwrap) is not installed or cannot run here: the program "
                "runs with its resource limits but is not isolated (apt-get install bubblewrap)");
    r->sandboxed = o->sandbox;
    r->isolation = bw ? "bubblewrap" : "none";
    r->program_status = -1;
    int outp[2], stp[2];
    if (!p || pipe(outp) != 0 || pipe(stp) != 0) {
        r->status = "io_error";
        r->exit_code = CC_IO;
        snprintf(r->error.message, sizeof r->error.message, "cannot start the program: %s",
                 strerror(errno));
        free(snap);
        free(p);
        return;
    }
    p->r = r;
    p->keep = o->lim.stdout_bytes > 0 ? o->lim.stdout_bytes : 1 << 20;
    fflush(stdout);
    double t0 = now_s();
    pid_t pid = fork();
    if (pid == 0) {
        close(outp[0]);
        close(stp[0]);
        exec_child(o, exe, out_dir, bw, outp[1], stp[1], o->keys);
    }
    close(outp[1]);
    close(stp[1]);
    bool timed_out = pid > 0 && pump(p, outp[0], stp[0],
                                     o->lim.wall_seconds > 0 ? t0 + o->lim.wall_seconds : 0);
    if (timed_out)
        kill(pid, SIGKILL);
    int st = 0;
    struct rusage ru;
    memset(&ru, 0, sizeof ru);
    while (pid > 0 && wait4(pid, &st, 0, &ru) < 0 && errno == EINTR) {
    }
    if (timed_out) /* drain what is left */
        pump(p, outp[0], stp[0], now_s() + 1);
    r->seconds = now_s() - t0;
    r->cpu_seconds = (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec / 1e6 +
                     (double)ru.ru_stime.tv_sec + (double)ru.ru_stime.tv_usec / 1e6;
    r->peak_memory = (long long)ru.ru_maxrss * 1024;
    /* under bubblewrap the program is not our child: it reports its own use */
    p->status[p->nstatus] = 0;
    const char *ru_line = strstr(p->status, "rusage\t");
    double cpu;
    long rss;
    if (ru_line && sscanf(ru_line, "rusage\t%lf\t%ld", &cpu, &rss) == 2) {
        if (cpu > r->cpu_seconds)
            r->cpu_seconds = cpu;
        if (rss * 1024ll > r->peak_memory)
            r->peak_memory = rss * 1024ll;
    }
    judge(o, st, timed_out, p);
    collect_outputs(out_dir, snap, nsnap, p);
    output_total_limit(o, out_dir, r);
    free(snap);
    free(p);
}

void cc_result_free(CcResult *r)
{
    free(r->outputs);
    free(r->out_text);
    memset(r, 0, sizeof *r);
}
