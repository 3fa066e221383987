/* supervise: the run that --report asks for. gfxlab forks; the child runs
 * the script with system limits as a backstop (CPU time, file size, no
 * core file) and sends its results up a pipe; the parent relays the
 * child's stdout up to the stdout limit, waits for its exit status or
 * signal, and writes the report (report.c) — whatever became of the child.
 * A script can reach neither the report nor the parent's own streams. */
#include "cli.h"

#include "diag.h"

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

/* The child being supervised, for the signal handlers (the only global:
 * a handler has no other way to reach it). */
static volatile sig_atomic_t supervised_pid;

/* Pass a signal meant for gfxlab on to the child: it then ends the way the
 * signal says, and the parent still writes the report. */
static void forward_signal(int sig)
{
    if (supervised_pid > 0)
        kill((pid_t)supervised_pid, sig);
}

/* The system's limits on the child: a backstop past gfxlab's own checks. */
static void child_rlimits(const Limits *l)
{
    struct rlimit r = {0, 0};
    setrlimit(RLIMIT_CORE, &r);
    if (l->max_cpu > 0) {
        /* gfxlab stops itself at the limit; the system only past 10% more */
        r.rlim_cur = (rlim_t)ceil(l->max_cpu * 1.1) + 1;
        r.rlim_max = r.rlim_cur + 1;
        setrlimit(RLIMIT_CPU, &r);
    }
    if (l->max_file_bytes) {
        /* any one file; the total is kept by the file funnel */
        r.rlim_cur = r.rlim_max = (rlim_t)(l->max_file_bytes + ((uint64_t)256 << 20));
        setrlimit(RLIMIT_FSIZE, &r);
        signal(SIGXFSZ, SIG_IGN); /* a write past it fails instead */
    }
}

static int run_child(Options *o, int out_w, int res_w)
{
    dup2(out_w, STDOUT_FILENO);
    close(out_w);
    o->result_fd = res_w;
    child_rlimits(&o->lim);
    int rc = cli_run(o);
    fflush(stdout);
    close(res_w);
    return rc;
}

/* Keep (and relay) the first bytes of the child's stdout, count the rest. */
static void take_stdout(Supervised *s, const Limits *l, const char *buf, size_t n, bool *relay)
{
    uint64_t limit = l->max_stdout;
    size_t keep = n;
    if (limit && s->stdout_seen + n > limit)
        keep = s->stdout_seen >= limit ? 0 : (size_t)(limit - s->stdout_seen);
    s->stdout_seen += n;
    if (!keep)
        return;
    char *k = realloc(s->kept, s->kept_len + keep + 1);
    if (k) {
        memcpy(k + s->kept_len, buf, keep);
        s->kept = k;
        s->kept_len += keep;
    }
    if (*relay && fwrite(buf, 1, keep, stdout) != keep)
        *relay = false; /* our reader went away: keep collecting for the report */
    fflush(stdout);
}

/* Read both pipes until the child closes them; kill it at the wall-time
 * backstop (10% past the limit). */
static void collect(Supervised *s, const Options *o, pid_t pid, int out_r, int res_r)
{
    char buf[65536], *pending = NULL;
    size_t npending = 0;
    bool relay = true;
    double t0 = interp_now();
    double stop = o->lim.max_seconds > 0 ? t0 + o->lim.max_seconds * 1.1 + 1 : 0;
    struct pollfd p[2] = {{out_r, POLLIN, 0}, {res_r, POLLIN, 0}};
    while (p[0].fd >= 0 || p[1].fd >= 0) {
        int wait_ms = stop ? (int)fmax(0, (stop - interp_now()) * 1000) + 1 : -1;
        int n = poll(p, 2, wait_ms);
        if (n < 0 && errno == EINTR)
            continue;
        if (stop && interp_now() >= stop && !s->killed_wall) {
            kill(pid, SIGKILL);
            s->killed_wall = true;
        }
        for (int i = 0; i < 2 && n > 0; i++) {
            if (p[i].fd < 0 || !p[i].revents)
                continue;
            ssize_t got = read(p[i].fd, buf, sizeof buf);
            if (got < 0 && errno == EINTR)
                continue;
            if (got <= 0) {
                close(p[i].fd);
                p[i].fd = -1;
            } else if (i == 0) {
                take_stdout(s, &o->lim, buf, (size_t)got, &relay);
            } else {
                cli_result_read(&s->res, &pending, &npending, buf, (size_t)got);
            }
        }
    }
    free(pending);
}

/* Ignore what would kill the parent before its report is written. */
static void parent_signals(pid_t pid)
{
    supervised_pid = (sig_atomic_t)pid;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = forward_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
}

int cli_supervise(Options *o)
{
    int outp[2], resp[2];
    if (pipe(outp) != 0 || pipe(resp) != 0) {
        diag_plain(stderr, "cannot start the run: %s", strerror(errno));
        return EXIT_IO;
    }
    fflush(NULL);
    double t0 = interp_now();
    pid_t pid = fork();
    if (pid < 0) {
        diag_plain(stderr, "cannot start the run: %s", strerror(errno));
        return EXIT_IO;
    }
    if (pid == 0) {
        close(outp[0]);
        close(resp[0]);
        return run_child(o, outp[1], resp[1]);
    }
    close(outp[1]);
    close(resp[1]);
    parent_signals(pid);
    Supervised s;
    memset(&s, 0, sizeof s);
    collect(&s, o, pid, outp[0], resp[0]);
    while (wait4(pid, &s.status, 0, &s.ru) < 0 && errno == EINTR)
        ;
    supervised_pid = 0;
    s.seconds = interp_now() - t0;
    int rc = WIFEXITED(s.status) ? WEXITSTATUS(s.status) : EXIT_RUNTIME;
    if (cli_write_report(o, &s, rc) != 0 && rc == EXIT_OK)
        rc = EXIT_IO;
    cli_result_free(&s.res);
    free(s.kept);
    return rc;
}
