/*
 * pair: run whole commands side by side, alternating, and report the median
 * of the per-round ratios. Every bench under bench/ that times processes
 * goes through it, so each figure is measured the same way.
 *
 *   pair [-n ROUNDS] [-w WARMUP] [-C DIR] [-T TAG] NAME=COMMAND NAME=COMMAND ...
 *
 * The first side is "ours"; every other side is an anchor. One round runs
 * every side once, in the order given (A B C A B C ...), so a change in the
 * machine's load hits all sides of a round alike. For each side the median
 * wall time, the median CPU time (user + system) and the largest peak
 * resident set (from wait4) are printed; for each anchor the median over
 * rounds of ours/anchor wall time (and CPU time). The load average is
 * printed at the start and the end.
 *
 * COMMAND is split at spaces; '...' groups words (no other quoting). stdout
 * and stderr of the commands are discarded; a command that fails is run
 * once more with stderr shown, and pair exits 1.
 *
 * With -T TAG, one machine-readable line per side is also printed:
 *   @ TAG NAME wall_ms cpu_ms rss_kib ratio_wall ratio_cpu
 * (ratios 1 for ours), for run.sh scripts to collect.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { MAX_SIDES = 8, MAX_ARGS = 64, MAX_ROUNDS = 1000 };

typedef struct Side {
    const char *name;
    char *argv[MAX_ARGS + 1];
    double wall[MAX_ROUNDS], cpu[MAX_ROUNDS];
    long rss_kb;
} Side;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* Split cmd in place into argv (spaces separate, '...' groups). */
static int split(char *cmd, char **argv)
{
    int n = 0;
    char *p = cmd;
    while (*p) {
        while (*p == ' ')
            p++;
        if (!*p)
            break;
        if (n == MAX_ARGS)
            return -1;
        char *w = p, *o = p;
        while (*p && *p != ' ') {
            if (*p == '\'') {
                p++;
                while (*p && *p != '\'')
                    *o++ = *p++;
                if (*p)
                    p++;
            } else {
                *o++ = *p++;
            }
        }
        if (*p)
            p++;
        *o = 0;
        argv[n++] = w;
    }
    argv[n] = NULL;
    return n;
}

/* Run argv once; 0 on success. show: let stderr through. */
static int run(char *const *argv, int show, double *wall, double *cpu, long *rss)
{
    double t0 = now_ms();
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        dup2(fd, 1);
        if (!show)
            dup2(fd, 2);
        execvp(argv[0], argv);
        _exit(127);
    }
    int st;
    struct rusage ru;
    while (wait4(pid, &st, 0, &ru) < 0)
        if (errno != EINTR)
            return -1;
    *wall = now_ms() - t0;
    *cpu = (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
           (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
    *rss = ru.ru_maxrss;
    return WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 0 : 1;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(const double *v, int n)
{
    double *t = malloc(sizeof *t * (size_t)n);
    memcpy(t, v, sizeof *t * (size_t)n);
    qsort(t, (size_t)n, sizeof *t, cmp);
    double m = n % 2 ? t[n / 2] : (t[n / 2 - 1] + t[n / 2]) / 2;
    free(t);
    return m;
}

static void loadavg(char *buf, size_t n)
{
    FILE *f = fopen("/proc/loadavg", "r");
    buf[0] = 0;
    if (f) {
        if (fgets(buf, (int)n, f)) {
            char *s = buf;
            for (int k = 0; k < 3 && s; k++)
                s = strchr(s + 1, ' ');
            if (s)
                *s = 0;
        }
        fclose(f);
    }
}

static void usage(void)
{
    fprintf(stderr, "usage: pair [-n ROUNDS] [-w WARMUP] [-C DIR] [-T TAG] NAME=CMD NAME=CMD...\n");
    exit(2);
}

int main(int argc, char **argv)
{
    int rounds = 9, warm = 1, opt;
    const char *tag = NULL;
    while ((opt = getopt(argc, argv, "n:w:C:T:")) != -1) {
        if (opt == 'n')
            rounds = atoi(optarg);
        else if (opt == 'w')
            warm = atoi(optarg);
        else if (opt == 'C' && chdir(optarg) != 0)
            return perror(optarg), 2;
        else if (opt == 'T')
            tag = optarg;
        else if (opt != 'C')
            usage();
    }
    int ns = argc - optind;
    if (ns < 1 || ns > MAX_SIDES || rounds < 1 || rounds > MAX_ROUNDS)
        usage();
    static Side sides[MAX_SIDES];
    for (int s = 0; s < ns; s++) {
        char *eq = strchr(argv[optind + s], '=');
        if (!eq)
            usage();
        *eq = 0;
        sides[s].name = argv[optind + s];
        if (split(eq + 1, sides[s].argv) < 1)
            usage();
    }
    char la0[64], la1[64];
    loadavg(la0, sizeof la0);
    double w, c;
    long rss;
    for (int r = -warm; r < rounds; r++)
        for (int s = 0; s < ns; s++) {
            if (run(sides[s].argv, 0, &w, &c, &rss) != 0) {
                fprintf(stderr, "pair: '%s' failed; again with its messages:\n", sides[s].name);
                run(sides[s].argv, 1, &w, &c, &rss);
                return 1;
            }
            if (r < 0)
                continue;
            sides[s].wall[r] = w;
            sides[s].cpu[r] = c;
            if (rss > sides[s].rss_kb)
                sides[s].rss_kb = rss;
        }
    loadavg(la1, sizeof la1);
    printf("%d rounds (+%d warm-up), sides alternating; load average %s at the start, %s at "
           "the end\n", rounds, warm, la0, la1);
    printf("  %-26s %10s %10s %9s %12s %11s\n", "side", "wall ms", "cpu ms", "peak MiB",
           "ours/it wall", "ours/it cpu");
    for (int pass = 0; pass < (tag ? 2 : 1); pass++)
    for (int s = 0; s < ns; s++) {
        double rw[MAX_ROUNDS], rc[MAX_ROUNDS];
        for (int r = 0; r < rounds; r++) {
            rw[r] = sides[0].wall[r] / sides[s].wall[r];
            rc[r] = sides[s].cpu[r] > 0 ? sides[0].cpu[r] / sides[s].cpu[r] : 0;
        }
        double mw = median(sides[s].wall, rounds), mc = median(sides[s].cpu, rounds);
        double qw = median(rw, rounds), qc = median(rc, rounds);
        if (pass == 0)
            printf("  %-26s %10.1f %10.1f %9.1f %12.3f %11.3f\n", sides[s].name, mw, mc,
                   (double)sides[s].rss_kb / 1024.0, qw, qc);
        else
            printf("@ %s %s %.3f %.3f %.1f %.4f %.4f\n", tag, sides[s].name, mw, mc,
                   (double)sides[s].rss_kb / 1024.0, qw, qc);
    }
    return 0;
}
