/*
 * lang_runner: runs one language test script and compares what gfxlab
 * printed with the expectations written in the script itself:
 *
 *   print(1 + 2)            // expect: 3
 *   // expect: another line of standard output
 *   // expect error 65:
 *   // t.gfx:4:1: error: unexpected ...
 *   //     4 | ...
 *   //       | ^
 *   // args: -D n=5 --max-steps 1000
 *
 * Every `// expect:` is one line of standard output, in order; the lines
 * after `// expect error N:` (each starting with "// ", up to the first line
 * that does not) are standard error, exactly; N is the exit status (0 when
 * there is no error block). The script runs from its own directory as
 * `gfxlab [args] -o OUTDIR NAME.gfx`, so diagnostics show the bare name.
 *
 * usage: lang_runner GFXLAB SCRIPT OUTDIR
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct Text {
    char *s;
    size_t len, cap;
} Text;

static void text_add(Text *t, const char *s, size_t n)
{
    if (t->len + n + 1 > t->cap) {
        t->cap = (t->len + n + 1) * 2;
        t->s = realloc(t->s, t->cap);
        if (!t->s) {
            perror("lang_runner");
            exit(2);
        }
    }
    memcpy(t->s + t->len, s, n);
    t->len += n;
    t->s[t->len] = 0;
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    Text t = {0};
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        text_add(&t, buf, n);
    fclose(f);
    if (!t.s)
        text_add(&t, "", 0);
    *len = t.len;
    return t.s;
}

typedef struct Expect {
    Text out, err;
    int status;
    char *args[32];
    int nargs;
} Expect;

static void parse_args_line(Expect *e, char *s)
{
    char *save;
    for (char *tok = strtok_r(s, " \t", &save); tok && e->nargs < 31;
         tok = strtok_r(NULL, " \t", &save))
        e->args[e->nargs++] = strdup(tok);
}

/* Read the expectations out of the script's comments. */
static void parse_expectations(Expect *e, char *src)
{
    int in_err = 0;
    char *save;
    for (char *line = strtok_r(src, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char *c = strstr(line, "// expect: ");
        if (in_err) {
            if (strncmp(line, "// ", 3) == 0 || strcmp(line, "//") == 0) {
                const char *body = line[2] ? line + 3 : "";
                text_add(&e->err, body, strlen(body));
                text_add(&e->err, "\n", 1);
                continue;
            }
            in_err = 0;
        }
        if (c) {
            text_add(&e->out, c + 11, strlen(c + 11));
            text_add(&e->out, "\n", 1);
        } else if (strncmp(line, "// expect error ", 16) == 0) {
            e->status = atoi(line + 16);
            in_err = 1;
        } else if (strncmp(line, "// args: ", 9) == 0) {
            parse_args_line(e, line + 9);
        }
    }
}

static int run(const char *gfxlab, const char *dir, const char *name, const char *outdir,
               Expect *e, const char *out_path, const char *err_path)
{
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        if (chdir(dir) != 0)
            _exit(127);
        int fo = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int fe = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int fi = open("/dev/null", O_RDONLY);
        if (fo < 0 || fe < 0 || fi < 0)
            _exit(127);
        dup2(fi, 0);
        dup2(fo, 1);
        dup2(fe, 2);
        char *argv[40];
        int k = 0;
        argv[k++] = (char *)gfxlab;
        argv[k++] = "-q";
        for (int i = 0; i < e->nargs; i++)
            argv[k++] = e->args[i];
        argv[k++] = "-o";
        argv[k++] = (char *)outdir;
        argv[k++] = (char *)name;
        argv[k] = NULL;
        execv(gfxlab, argv);
        _exit(127);
    }
    int st;
    if (waitpid(pid, &st, 0) < 0)
        return -1;
    if (WIFSIGNALED(st))
        return 128 + WTERMSIG(st);
    return WEXITSTATUS(st);
}

static void report(const char *what, const char *want, const char *got)
{
    fprintf(stderr, "--- expected %s:\n%s--- got:\n%s---\n", what, want, got);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: lang_runner GFXLAB SCRIPT OUTDIR\n");
        return 2;
    }
    char gfxlab[4096];
    if (!realpath(argv[1], gfxlab)) {
        perror(argv[1]);
        return 2;
    }
    const char *script = argv[2];
    mkdir(argv[3], 0777);
    char outdir[4096];
    if (!realpath(argv[3], outdir)) {
        perror(argv[3]);
        return 2;
    }
    size_t len;
    char *src = slurp(script, &len);
    if (!src) {
        perror(script);
        return 2;
    }
    Expect e = {0};
    text_add(&e.out, "", 0);
    text_add(&e.err, "", 0);
    parse_expectations(&e, src);
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", script);
    char *slash = strrchr(dir, '/');
    const char *name = slash ? slash + 1 : script;
    if (slash)
        *slash = 0;
    else
        snprintf(dir, sizeof dir, ".");
    char out_path[4200], err_path[4200];
    snprintf(out_path, sizeof out_path, "%s/%s.stdout", outdir, name);
    snprintf(err_path, sizeof err_path, "%s/%s.stderr", outdir, name);
    int status = run(gfxlab, dir, script + (slash ? (size_t)(slash - dir) + 1 : 0), outdir, &e,
                     out_path, err_path);
    size_t n1, n2;
    char *out = slurp(out_path, &n1), *err = slurp(err_path, &n2);
    int ok = 1;
    if (!out || strcmp(out, e.out.s) != 0) {
        report("standard output", e.out.s, out ? out : "(none)\n");
        ok = 0;
    }
    if (!err || strcmp(err, e.err.s) != 0) {
        report("standard error", e.err.s, err ? err : "(none)\n");
        ok = 0;
    }
    if (status != e.status) {
        fprintf(stderr, "expected exit status %d, got %d\n", e.status, status);
        ok = 0;
    }
    printf("%s: %s\n", script, ok ? "ok" : "FAILED");
    free(out);
    free(err);
    free(src);
    free(e.out.s);
    free(e.err.s);
    for (int i = 0; i < e.nargs; i++)
        free(e.args[i]);
    return ok ? 0 : 1;
}
