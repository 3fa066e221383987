/* tc_runner: runs one Turbo C lab program with gfxcc --run and checks what
 * it left against the expectations in the program's first comment, one per
 * line, "key: value":
 *
 *   gfxcc: ARGS         more arguments for gfxcc (words; "double quotes" group)
 *   stdin: TEXT         the program's standard input (\n is a newline)
 *   status: S [NAME]    the report's status (ok, limit, signal, syntax_error,
 *                       runtime_error, usage_error) and the limit or signal name
 *   message: TEXT       the report's error message contains TEXT
 *   files: A B ...      exactly these files are in the output folder
 *   txt: TEXT           NAME.txt is exactly TEXT (\n is a newline)
 *   pixel: F X Y RRGGBB the pixel of PNG F at (X, Y)
 *   count: F RRGGBB N   N pixels of PNG F have that colour
 *   frames: F N         the GIF F has N frames (from the report)
 *   same: F G           PNG F and PNG G have the same pixels
 *   differ: F G         they do not
 *   sha256: F HEX       the SHA-256 of F's pixels (RGBA, rows top first)
 *   report: TEXT        the report contains TEXT
 *   script: S F         run the gfxlab script S (beside the program; gfxlab
 *                       is $GFX_GFXLAB) with output folder OUTDIR/script
 *                       and check that it wrote F there
 *
 *   tc_runner GFXCC PROGRAM OUTDIR
 */
#include "core/sha256.h"
#include "testpng.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static int failures;
static const char *prog;

static void fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s: FAIL: ", prog);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    failures++;
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *b = malloc(1 << 22);
    size_t n = b ? fread(b, 1, (1 << 22) - 1, f) : 0;
    fclose(f);
    if (b)
        b[n] = 0;
    if (len)
        *len = n;
    return b;
}

/* "\n" in an expectation means a newline. */
static void unescape(char *s)
{
    char *o = s;
    for (char *p = s; *p; p++) {
        if (p[0] == '\\' && p[1] == 'n')
            *o++ = '\n', p++;
        else if (p[0] == '\\' && p[1] == '\\')
            *o++ = '\\', p++;
        else
            *o++ = *p;
    }
    *o = 0;
}

/* Split words, "double quotes" grouping; returns the count. */
static int words(char *s, char **out, int max)
{
    int n = 0;
    while (*s && n < max) {
        while (*s == ' ')
            s++;
        if (!*s)
            break;
        if (*s == '"') {
            out[n++] = ++s;
            while (*s && *s != '"')
                s++;
        } else {
            out[n++] = s;
            while (*s && *s != ' ')
                s++;
        }
        if (*s)
            *s++ = 0;
    }
    return n;
}

static int run_gfxcc(char **argv, const char *stdin_text)
{
    int fds[2];
    if (pipe(fds) != 0)
        return -1;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fds[0], 0);
        close(fds[0]);
        close(fds[1]);
        int null = open("/dev/null", O_WRONLY);
        dup2(null, 1); /* the program's stdout is in the report */
        execv(argv[0], argv);
        _exit(127);
    }
    close(fds[0]);
    if (stdin_text) {
        ssize_t w = write(fds[1], stdin_text, strlen(stdin_text));
        (void)w;
    }
    close(fds[1]);
    int st;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The same calls from a script, into dir/script. */
static void run_script(const char *dir, const char *script, const char *file)
{
    const char *gfxlab = getenv("GFX_GFXLAB");
    char path[8400], out[4200], cmd[17000];
    const char *slash = strrchr(prog, '/');
    snprintf(path, sizeof path, "%.*s/%s", slash ? (int)(slash - prog) : 1, slash ? prog : ".",
             script);
    snprintf(out, sizeof out, "%s/script", dir);
    snprintf(cmd, sizeof cmd, "'%s' '%s' -o '%s'", gfxlab ? gfxlab : "gfxlab", path, out);
    if (system(cmd) != 0)
        fail("%s failed", cmd);
    snprintf(path, sizeof path, "%s/%s", out, file);
    if (access(path, R_OK) != 0)
        fail("the script did not write %s", file);
}

typedef struct Png {
    uint8_t *px;
    int w, h;
} Png;

static int load(const char *dir, const char *file, Png *p)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    p->px = test_read_png(path, &p->w, &p->h, NULL);
    if (!p->px)
        fail("cannot read %s", file);
    return p->px ? 0 : -1;
}

static void check_files(const char *dir, char **want, int n)
{
    DIR *d = opendir(dir);
    struct dirent *de;
    int seen = 0;
    while (d && (de = readdir(d)) != NULL) {
        if (de->d_name[0] == '.')
            continue;
        bool ok = false;
        for (int i = 0; i < n; i++)
            ok |= strcmp(want[i], de->d_name) == 0;
        if (!ok)
            fail("unexpected file %s", de->d_name);
        seen += ok;
    }
    if (d)
        closedir(d);
    if (seen != n)
        fail("expected %d files, found %d of them", n, seen);
}

static unsigned long hexcol(const char *s)
{
    return strtoul(s, NULL, 16);
}

static bool is_col(const uint8_t *px, unsigned long c)
{
    return px[0] == (c >> 16 & 255) && px[1] == (c >> 8 & 255) && px[2] == (c & 255);
}

static void check_line(const char *dir, const char *report, char *key, char *val)
{
    char *w[16];
    Png a = {0}, b = {0};
    if (strcmp(key, "status") == 0) {
        int n = words(val, w, 16);
        char want[256];
        snprintf(want, sizeof want, "\"status\": \"%s\"", n ? w[0] : "");
        if (!strstr(report, want))
            fail("status is not %s", n ? w[0] : "");
        if (n > 1 && !strstr(report, w[1]))
            fail("the report does not name %s", w[1]);
    } else if (strcmp(key, "message") == 0 || strcmp(key, "report") == 0) {
        if (!strstr(report, val))
            fail("the report does not contain '%s'", val);
    } else if (strcmp(key, "files") == 0) {
        int n = words(val, w, 16);
        check_files(dir, w, n);
    } else if (strcmp(key, "txt") == 0) {
        unescape(val);
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", dir, "");
        DIR *d = opendir(dir);
        struct dirent *de;
        char *txt = NULL;
        while (d && (de = readdir(d)) != NULL)
            if (strstr(de->d_name, ".txt")) {
                snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
                txt = slurp(path, NULL);
            }
        if (d)
            closedir(d);
        if (!txt || strcmp(txt, val) != 0)
            fail("the text is '%s', expected '%s'", txt ? txt : "(none)", val);
        free(txt);
    } else if (strcmp(key, "pixel") == 0 && words(val, w, 16) == 4 && load(dir, w[0], &a) == 0) {
        int x = atoi(w[1]), y = atoi(w[2]);
        const uint8_t *px = a.px + ((size_t)y * a.w + x) * 4;
        if (x < 0 || y < 0 || x >= a.w || y >= a.h || !is_col(px, hexcol(w[3])))
            fail("pixel (%d, %d) of %s is %02x%02x%02x, expected %s", x, y, w[0], px[0], px[1],
                 px[2], w[3]);
    } else if (strcmp(key, "count") == 0 && words(val, w, 16) == 3 && load(dir, w[0], &a) == 0) {
        long n = 0;
        for (long i = 0; i < (long)a.w * a.h; i++)
            n += is_col(a.px + i * 4, hexcol(w[1]));
        if (n != atol(w[2]))
            fail("%s has %ld pixels of %s, expected %s", w[0], n, w[1], w[2]);
    } else if (strcmp(key, "frames") == 0 && words(val, w, 16) == 2) {
        char want[512];
        snprintf(want, sizeof want, "\"path\": \"%s\", \"kind\": \"gif\"", w[0]);
        const char *at = strstr(report, want), *fr = at ? strstr(at, "\"frames\": ") : NULL;
        if (!fr || atoi(fr + 10) != atoi(w[1]))
            fail("%s has %d frames, expected %s", w[0], fr ? atoi(fr + 10) : -1, w[1]);
    } else if ((strcmp(key, "same") == 0 || strcmp(key, "differ") == 0) &&
               words(val, w, 16) == 2 && load(dir, w[0], &a) == 0 && load(dir, w[1], &b) == 0) {
        bool same = a.w == b.w && a.h == b.h && memcmp(a.px, b.px, (size_t)a.w * a.h * 4) == 0;
        if (same != (key[0] == 's'))
            fail("%s and %s %s", w[0], w[1], same ? "are the same" : "differ");
    } else if (strcmp(key, "sha256") == 0 && words(val, w, 16) == 2 && load(dir, w[0], &a) == 0) {
        char hex[65];
        rs_sha256_hex(a.px, (size_t)a.w * a.h * 4, hex);
        if (strcmp(hex, w[1]) != 0)
            fail("%s pixels hash to %s, expected %s", w[0], hex, w[1]);
    } else if (strcmp(key, "script") == 0 && words(val, w, 16) == 2) {
        run_script(dir, w[0], w[1]);
    } else if (strcmp(key, "gfxcc") != 0 && strcmp(key, "stdin") != 0 && strcmp(key, "test") != 0) {
        fail("cannot check '%s: %s'", key, val);
    }
    free(a.px);
    free(b.px);
}

/* The expectation lines of the program's first comment. */
static int expectations(const char *src, char lines[][1024], int max)
{
    const char *start = strstr(src, "/*"), *end = start ? strstr(start, "*/") : NULL;
    int n = 0;
    for (const char *p = start; p && p < end && n < max;) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        const char *e = nl ? nl : end;
        while (p < e && (*p == ' ' || *p == '*' || *p == '/'))
            p++;
        if (e > p && memchr(p, ':', (size_t)(e - p)) && (size_t)(e - p) < 1023) {
            memcpy(lines[n], p, (size_t)(e - p));
            lines[n++][e - p] = 0;
        }
        p = nl ? nl + 1 : end;
    }
    return n;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: tc_runner GFXCC PROGRAM OUTDIR\n");
        return 2;
    }
    prog = argv[2];
    char *src = slurp(argv[2], NULL), lines[64][1024], report_path[4200];
    if (!src) {
        fprintf(stderr, "cannot read %s\n", argv[2]);
        return 2;
    }
    int n = expectations(src, lines, 64);
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", argv[3]);
    if (system(cmd) != 0)
        return 2;
    snprintf(report_path, sizeof report_path, "%s.json", argv[3]);
    char *args[40] = {argv[1], "--run", argv[2], "-o", argv[3], "--report", report_path};
    int na = 7;
    char *stdin_text = NULL, extra[1024] = "";
    for (int i = 0; i < n; i++) {
        char *colon = strchr(lines[i], ':');
        if (strncmp(lines[i], "gfxcc:", 6) == 0)
            snprintf(extra, sizeof extra, "%s", colon + 1);
        else if (strncmp(lines[i], "stdin:", 6) == 0) {
            stdin_text = colon + 2;
            unescape(stdin_text);
        }
    }
    na += words(extra, args + na, 30);
    args[na] = NULL;
    run_gfxcc(args, stdin_text);
    char *report = slurp(report_path, NULL);
    if (!report) {
        fail("no report");
        return 1;
    }
    for (int i = 0; i < n; i++) {
        char *colon = strchr(lines[i], ':');
        *colon = 0;
        char *val = colon + 1 + (colon[1] == ' ');
        check_line(argv[3], report, lines[i], val);
    }
    free(report);
    free(src);
    if (failures)
        return 1;
    printf("%s: ok (%d checks)\n", prog, n);
    return 0;
}
