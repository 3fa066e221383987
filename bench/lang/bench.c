/*
 * bench/lang: start-up time and a 10-million-iteration arithmetic loop,
 * gfxlab against Lua 5.4 and Python 3, all in one run, as ratios.
 *
 * Each command runs RUNS times (default 5 for the loop, 50 for start-up);
 * the median wall time and the largest peak RSS (from wait4) are reported.
 * usage: bench GFXLAB [RUNS]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <fcntl.h>

/* Debian's python3, not a version-manager shim that adds its own start-up */
#define PY (access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3")

typedef struct Result {
    double median_ms;
    long max_rss_kb;
    int ok;
} Result;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static Result measure(char *const argv[], int runs)
{
    Result r = {0, 0, 1};
    double *t = calloc((size_t)runs, sizeof *t);
    for (int i = 0; i < runs; i++) {
        double t0 = now_ms();
        pid_t pid = fork();
        if (pid == 0) {
            int fd = open("/dev/null", O_WRONLY);
            dup2(fd, 1);
            execvp(argv[0], argv);
            _exit(127);
        }
        int st;
        struct rusage ru;
        wait4(pid, &st, 0, &ru);
        t[i] = now_ms() - t0;
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
            r.ok = 0;
        if (ru.ru_maxrss > r.max_rss_kb)
            r.max_rss_kb = ru.ru_maxrss;
    }
    qsort(t, (size_t)runs, sizeof *t, cmp_double);
    r.median_ms = t[runs / 2];
    free(t);
    return r;
}

static void row(const char *what, Result r, Result anchor)
{
    printf("  %-34s %9.2f ms  %8.1f MiB  ratio %.2f%s\n", what, r.median_ms,
           r.max_rss_kb / 1024.0, r.median_ms / anchor.median_ms, r.ok ? "" : "  (FAILED)");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench GFXLAB [RUNS]\n");
        return 2;
    }
    int runs = argc > 2 ? atoi(argv[2]) : 5;
    char *gfx = argv[1];

    char *g0[] = {gfx, "-e", "", NULL};
    char *l0[] = {"lua5.4", "-e", "", NULL};
    char *p0[] = {PY, "-c", "", NULL};
    Result rg = measure(g0, runs * 10), rl = measure(l0, runs * 10), rp = measure(p0, runs * 10);
    printf("start-up (median of %d runs; ratio = time / Lua's time)\n", runs * 10);
    row("gfxlab -e ''", rg, rl);
    row("lua5.4 -e ''", rl, rl);
    row("python3 -c ''", rp, rl);

    char *g1[] = {gfx, "-e",
                  "let s = 0\nfor i in 0..10000000 { s = s + i * 2 % 7 }\nprint(s)", NULL};
    char *l1[] = {"lua5.4", "-e",
                  "local s = 0 for i = 0, 9999999 do s = s + i * 2 % 7 end print(s)", NULL};
    char *p1[] = {PY, "-c",
                  "s = 0\nfor i in range(10000000):\n    s = s + i * 2 % 7\nprint(s)", NULL};
    rg = measure(g1, runs);
    rl = measure(l1, runs);
    rp = measure(p1, runs);
    printf("10-million-iteration loop s = s + i * 2 %% 7 (median of %d runs)\n", runs);
    row("gfxlab", rg, rl);
    row("lua5.4", rl, rl);
    row("python3", rp, rl);
    printf("gfxlab / lua = %.2f (target <= 3), gfxlab / python = %.2f (target < 1), "
           "gfxlab peak RSS %.1f MiB (target <= 10)\n",
           rg.median_ms / rl.median_ms, rg.median_ms / rp.median_ms, rg.max_rss_kb / 1024.0);
    return 0;
}
