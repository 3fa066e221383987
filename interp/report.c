/* report: the JSON report that --report writes for graders (its fields
 * are listed in docs/language.md, "Reports"), and the records a supervised
 * child sends its parent to build it: every file written, then the error
 * and the counters. Every string goes through json.h, so the report is
 * valid JSON whatever a script prints or names; it is written to a
 * temporary file and renamed into place. */
#include "cli.h"

#include "core/sha256.h"
#include "diag.h"
#include "core/json.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef GFX_VERSION
#define GFX_VERSION "0.0"
#endif

/* {====== The child's records ======}
 * One line per record, fields separated by tabs; a field escapes '\\', tab
 * and newline as \\ \t \n. "F op bytes implicit path" (op + written,
 * - removed), "E code limit value located line col file message",
 * "S steps peak_memory stdout_total exit". */

static void put_field(char *buf, size_t cap, size_t *k, const char *s)
{
    for (; *s && *k + 3 < cap; s++) {
        char c = *s;
        if (c == '\\' || c == '\t' || c == '\n') {
            buf[(*k)++] = '\\';
            c = c == '\t' ? 't' : c == '\n' ? 'n' : '\\';
        }
        buf[(*k)++] = c;
    }
    buf[*k] = 0;
}

static void send_line(int fd, const char *line, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, line, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return; /* the parent is gone: nothing left to tell */
        line += w;
        n -= (size_t)w;
    }
}

void cli_result_output(void *fd, const RsOutput *o, bool removed)
{
    char line[9000];
    size_t k = (size_t)snprintf(line, sizeof line, "F\t%c\t%llu\t%d\t", removed ? '-' : '+',
                                (unsigned long long)o->bytes, o->implicit);
    put_field(line, sizeof line - 1, &k, o->path);
    line[k++] = '\n';
    send_line(*(int *)fd, line, k);
}

void cli_result_finish(const Options *o, Interp *I, int rc, uint64_t stdout_total)
{
    char line[4000];
    size_t k;
    if (I && rc && I->err.msg[0]) {
        const ErrorInfo *e = &I->err;
        bool located = e->src && e->loc.first_line > 0;
        k = (size_t)snprintf(line, sizeof line, "E\t%d\t%d\t%.17g\t%d\t%d\t%d\t", e->code,
                             (int)e->limit, e->limit_value, located,
                             located ? e->loc.first_line : 0, located ? e->loc.first_column : 0);
        put_field(line, 1500, &k, located ? e->src->name : "");
        line[k++] = '\t';
        put_field(line, sizeof line - 1, &k, e->msg);
        line[k++] = '\n';
        send_line(o->result_fd, line, k);
    }
    k = (size_t)snprintf(line, sizeof line, "S\t%llu\t%zu\t%llu\t%d\n",
                         I ? (unsigned long long)I->steps : 0ull, I ? I->mem_peak : 0,
                         (unsigned long long)stdout_total, rc);
    send_line(o->result_fd, line, k);
}

/* Split a record into its fields (unescaped in place); returns the count. */
static int fields(char *line, char **f, int max)
{
    int n = 0;
    char *w = line;
    f[n++] = w;
    for (char *r = line; *r && n < max; r++) {
        if (*r == '\t') {
            *w++ = 0;
            f[n++] = w;
        } else if (*r == '\\' && r[1]) {
            r++;
            *w++ = *r == 't' ? '\t' : *r == 'n' ? '\n' : *r;
        } else {
            *w++ = *r;
        }
    }
    *w = 0;
    return n;
}

static void record_output(RunResult *r, char **f)
{
    int i = 0;
    while (i < r->nout && strcmp(r->out[i].path, f[4]) != 0)
        i++;
    if (f[1][0] == '-') {
        if (i < r->nout) {
            free(r->out[i].path);
            memmove(r->out + i, r->out + i + 1, sizeof *r->out * (size_t)(r->nout - i - 1));
            r->nout--;
        }
        return;
    }
    if (i == r->nout) {
        if (r->nout == r->cap_out) {
            int cap = r->cap_out ? 2 * r->cap_out : 16;
            RsOutput *no = realloc(r->out, sizeof *no * (size_t)cap);
            if (!no)
                return;
            r->out = no;
            r->cap_out = cap;
        }
        r->out[i].path = strdup(f[4]);
        if (!r->out[i].path)
            return;
        r->nout++;
    }
    r->out[i].bytes = strtoull(f[2], NULL, 10);
    r->out[i].implicit = f[3][0] == '1';
}

static void record(RunResult *r, char *line)
{
    char *f[10];
    int n = fields(line, f, 10);
    if (f[0][0] == 'F' && n == 5) {
        record_output(r, f);
    } else if (f[0][0] == 'E' && n == 9) {
        ErrorInfo *e = &r->err;
        e->code = atoi(f[1]);
        e->limit = (RsLimit)atoi(f[2]);
        e->limit_value = strtod(f[3], NULL);
        r->located = f[4][0] == '1';
        e->loc.first_line = atoi(f[5]);
        e->loc.first_column = atoi(f[6]);
        snprintf(r->err_file, sizeof r->err_file, "%s", f[7]);
        snprintf(e->msg, sizeof e->msg, "%s", f[8]);
    } else if (f[0][0] == 'S' && n == 5) {
        r->steps = strtoull(f[1], NULL, 10);
        r->peak_memory = strtoull(f[2], NULL, 10);
        r->stdout_total = strtoull(f[3], NULL, 10);
        r->code = atoi(f[4]);
        r->finished = true;
    }
}

void cli_result_read(RunResult *r, char **pending, size_t *npending, const char *data,
                     size_t n)
{
    char *p = realloc(*pending, *npending + n + 1);
    if (!p)
        return;
    memcpy(p + *npending, data, n);
    *npending += n;
    p[*npending] = 0;
    *pending = p;
    char *start = p, *nl;
    while ((nl = memchr(start, '\n', (size_t)(p + *npending - start)))) {
        *nl = 0;
        record(r, start);
        start = nl + 1;
    }
    *npending = (size_t)(p + *npending - start);
    memmove(p, start, *npending);
}

void cli_result_free(RunResult *r)
{
    for (int i = 0; i < r->nout; i++)
        free(r->out[i].path);
    free(r->out);
    r->out = NULL;
    r->nout = r->cap_out = 0;
}

/* {====== Output files ======} */

typedef struct FileFacts {
    bool read;              /* the file could be read */
    uint64_t bytes;
    char sha[65];
    long w, h, frames;      /* 0 when not an image */
    char kind[16];
} FileFacts;

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* The frames of a GIF: count the image descriptors, walking the blocks. */
static long gif_frames(const unsigned char *p, size_t n)
{
    size_t at = 13;
    if (n < 13)
        return 0;
    if (p[10] & 0x80)
        at += (size_t)3 << ((p[10] & 7) + 1);
    long frames = 0;
    while (at < n && p[at] != 0x3B) {
        if (p[at] == 0x2C) {
            if (at + 10 > n)
                break;
            frames++;
            unsigned flags = p[at + 9];
            at += 10 + ((flags & 0x80) ? (size_t)3 << ((flags & 7) + 1) : 0) + 1;
        } else if (p[at] == 0x21) {
            at += 2;
        } else {
            break;
        }
        while (at < n && p[at] != 0) /* the data sub-blocks */
            at += (size_t)p[at] + 1;
        at++;
    }
    return frames;
}

static void kind_of(const char *path, char *kind, size_t cap)
{
    const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
    if (!dot || (slash && dot < slash) || !dot[1]) {
        snprintf(kind, cap, "file");
        return;
    }
    size_t k = 0;
    for (const char *s = dot + 1; *s && k + 1 < cap; s++)
        kind[k++] = (char)(*s >= 'A' && *s <= 'Z' ? *s + 32 : *s);
    kind[k] = 0;
    if (strcmp(kind, "htm") == 0)
        snprintf(kind, cap, "html");
}

/* Read a file the run wrote (in out_dir unless absolute) and describe it. */
static void inspect(const char *out_dir, const char *path, FileFacts *ff)
{
    memset(ff, 0, sizeof *ff);
    kind_of(path, ff->kind, sizeof ff->kind);
    char full[8192];
    snprintf(full, sizeof full, "%s%s%s", path[0] == '/' || !out_dir[0] ? "" : out_dir,
             path[0] == '/' || !out_dir[0] ? "" : "/", path);
    int fd = open(full, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        if (fd >= 0)
            close(fd);
        return;
    }
    size_t n = (size_t)st.st_size, got = 0;
    unsigned char *p = malloc(n + 1);
    while (p && got < n) {
        ssize_t r = read(fd, p + got, n - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (p && got == n) {
        ff->read = true;
        ff->bytes = n;
        rs_sha256_hex(p, n, ff->sha);
        if (n >= 24 && memcmp(p, "\x89PNG\r\n\x1a\n", 8) == 0 && memcmp(p + 12, "IHDR", 4) == 0) {
            ff->w = (long)be32(p + 16);
            ff->h = (long)be32(p + 20);
        } else if (n >= 10 && memcmp(p, "GIF8", 4) == 0) {
            ff->w = p[6] | p[7] << 8;
            ff->h = p[8] | p[9] << 8;
            ff->frames = gif_frames(p, n);
        }
    }
    free(p);
}

/* {====== The report ======} */

static void put_str(FILE *f, const char *key, const char *s)
{
    fprintf(f, "\"%s\": ", key);
    if (s)
        json_write_str(f, s);
    else
        fputs("null", f);
}

/* A limit's value in force, or null for none. */
static void put_num(FILE *f, const char *key, double v, bool last)
{
    fprintf(f, "\"%s\": ", key);
    if (v > 0)
        fprintf(f, "%.17g", v);
    else
        fputs("null", f);
    fputs(last ? "" : ", ", f);
}

static void write_limits(FILE *f, const Options *o)
{
    Limits l;
    interp_limits_in_force(&o->lim, &l);
    fputs("\"limits\": {", f);
    put_num(f, "cpu_seconds", l.max_cpu, false);
    put_num(f, "wall_seconds", l.max_seconds, false);
    put_num(f, "steps", (double)l.max_steps, false);
    put_num(f, "memory_bytes", (double)l.max_memory, false);
    put_num(f, "depth", l.max_depth, false);
    put_num(f, "max_side", l.max_side, false);
    put_num(f, "max_pixel_bytes", (double)l.max_pixel_bytes, false);
    put_num(f, "stdout_bytes", (double)l.max_stdout, false);
    put_num(f, "output_files", (double)l.max_files, false);
    put_num(f, "output_bytes", (double)l.max_file_bytes, true);
    fputs("}", f);
}

static void write_outputs(FILE *f, const Options *o, const RunResult *r)
{
    fputs("\"outputs\": [", f);
    for (int i = 0; i < r->nout; i++) {
        FileFacts ff;
        inspect(o->out_dir ? o->out_dir : "", r->out[i].path, &ff);
        fputs(i ? ", {" : "{", f);
        put_str(f, "path", r->out[i].path);
        fputs(", ", f);
        put_str(f, "kind", ff.kind);
        fprintf(f, ", \"bytes\": %llu",
                (unsigned long long)(ff.read ? ff.bytes : r->out[i].bytes));
        if (ff.w)
            fprintf(f, ", \"width\": %ld, \"height\": %ld", ff.w, ff.h);
        if (strcmp(ff.kind, "gif") == 0 && ff.read)
            fprintf(f, ", \"frames\": %ld", ff.frames);
        fputs(", ", f);
        put_str(f, "sha256", ff.read ? ff.sha : NULL);
        fprintf(f, ", \"implicit\": %s}", r->out[i].implicit ? "true" : "false");
    }
    fputs("]", f);
}

static void write_stdout(FILE *f, const Options *o, const Supervised *s)
{
    uint64_t total = s->res.stdout_total > s->stdout_seen ? s->res.stdout_total : s->stdout_seen;
    char sha[65];
    rs_sha256_hex(s->kept ? s->kept : "", s->kept_len, sha);
    fprintf(f, "\"stdout\": {\"bytes\": %llu, \"kept\": %zu, \"truncated\": %s, \"sha256\": \"%s\", "
               "\"text\": ",
            (unsigned long long)total, s->kept_len, total > s->kept_len ? "true" : "false", sha);
    json_write_strn(f, s->kept ? s->kept : "", s->kept_len);
    fputs("}", f);
    (void)o;
}

static const char *signal_name(int sig)
{
    static const struct { int n; const char *name; } names[] = {
        {SIGHUP, "SIGHUP"},   {SIGINT, "SIGINT"},   {SIGQUIT, "SIGQUIT"}, {SIGILL, "SIGILL"},
        {SIGTRAP, "SIGTRAP"}, {SIGABRT, "SIGABRT"}, {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},
        {SIGKILL, "SIGKILL"}, {SIGSEGV, "SIGSEGV"}, {SIGPIPE, "SIGPIPE"}, {SIGALRM, "SIGALRM"},
        {SIGTERM, "SIGTERM"}, {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"}, {SIGSYS, "SIGSYS"},
        {SIGUSR1, "SIGUSR1"}, {SIGUSR2, "SIGUSR2"},
    };
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        if (names[i].n == sig)
            return names[i].name;
    return "unknown";
}

static double cpu_of(const struct rusage *ru)
{
    return (double)ru->ru_utime.tv_sec + (double)ru->ru_utime.tv_usec * 1e-6 +
           (double)ru->ru_stime.tv_sec + (double)ru->ru_stime.tv_usec * 1e-6;
}

/* How the run ended, as the report says it. */
typedef struct Ending {
    const char *status;
    RsLimit limit;
    double limit_value;
    int signal;             /* 0 if none */
    char msg[600];
    bool has_error, located;
} Ending;

static const char *status_of_code(int rc)
{
    switch (rc) {
    case EXIT_OK: return "ok";
    case EXIT_USAGE: return "usage_error";
    case EXIT_SYNTAX: return "syntax_error";
    case EXIT_IO: return "io_error";
    default: return "runtime_error";
    }
}

static void ending_of(const Options *o, const Supervised *s, int rc, Ending *e)
{
    memset(e, 0, sizeof *e);
    const RunResult *r = &s->res;
    if (WIFSIGNALED(s->status)) {
        int sig = WTERMSIG(s->status);
        double cpu = cpu_of(&s->ru);
        if (s->killed_wall) {
            e->limit = RS_LIMIT_WALL;
            e->limit_value = o->lim.max_seconds;
            snprintf(e->msg, sizeof e->msg, "wall time limit of %g second%s reached (the run "
                     "was stopped from outside; raise it with --max-time)", e->limit_value,
                     e->limit_value == 1 ? "" : "s");
        } else if (o->lim.max_cpu > 0 && (sig == SIGXCPU || (sig == SIGKILL &&
                                                             cpu >= o->lim.max_cpu))) {
            e->limit = RS_LIMIT_CPU;
            e->limit_value = o->lim.max_cpu;
            snprintf(e->msg, sizeof e->msg, "CPU time limit of %g second%s reached (the run was "
                     "stopped by the system; raise it with --max-cpu)", e->limit_value,
                     e->limit_value == 1 ? "" : "s");
        } else {
            e->signal = sig;
            e->status = "signal";
            snprintf(e->msg, sizeof e->msg, "the run was killed by signal %d (%s)", sig,
                     signal_name(sig));
        }
        e->status = e->limit ? "limit" : "signal";
        e->has_error = true;
        return;
    }
    e->status = status_of_code(rc);
    if (r->err.msg[0] && rc) {
        e->has_error = true;
        e->located = r->located;
        snprintf(e->msg, sizeof e->msg, "%s", r->err.msg);
        e->limit = r->err.limit;
        e->limit_value = r->err.limit_value;
        if (e->limit)
            e->status = "limit";
    } else if (rc) {
        e->has_error = true;
        snprintf(e->msg, sizeof e->msg, "the run ended with exit status %d", rc);
    }
}

static void write_ending(FILE *f, const Supervised *s, const Ending *e, int rc)
{
    fprintf(f, "\"status\": \"%s\", \"exit_code\": %d, \"error\": ", e->status, rc);
    if (e->has_error) {
        fputs("{", f);
        put_str(f, "message", e->msg);
        if (e->located) {
            fputs(", ", f);
            put_str(f, "file", s->res.err_file);
            fprintf(f, ", \"line\": %d, \"column\": %d", s->res.err.loc.first_line,
                    s->res.err.loc.first_column);
        }
        fputs("}", f);
    } else {
        fputs("null", f);
    }
    fputs(", \"limit\": ", f);
    if (e->limit)
        fprintf(f, "{\"name\": \"%s\", \"value\": %.17g}", rs_limit_name(e->limit),
                e->limit_value);
    else
        fputs("null", f);
    fputs(", \"signal\": ", f);
    if (e->signal)
        fprintf(f, "{\"number\": %d, \"name\": \"%s\"}", e->signal, signal_name(e->signal));
    else
        fputs("null", f);
}

static const char *script_name(const Options *o)
{
    return o->script ? o->script : o->code ? "<-e>" : "<repl>";
}

/* Open the report's temporary file; NULL after saying why. */
static FILE *report_open(const Options *o, RsCtx *ctx, char **tmp)
{
    rs_ctx_init(ctx);
    FILE *f = rs_atomic_open(ctx, o->report, tmp);
    if (!f)
        diag_plain(stderr, "cannot write the report: %s", ctx->err);
    return f;
}

static int report_close(const Options *o, RsCtx *ctx, FILE *f, char *tmp)
{
    fputs("}\n", f);
    if (rs_atomic_close(ctx, f, tmp, o->report, true) != RS_OK) {
        diag_plain(stderr, "cannot write the report: %s", ctx->err);
        return -1;
    }
    return 0;
}

static void write_head(FILE *f, const Options *o)
{
    fputs("{", f);
    put_str(f, "gfxlab", GFX_VERSION);
    fputs(", ", f);
    put_str(f, "script", script_name(o));
    fprintf(f, ", \"sandboxed\": %s, ", o->sandbox ? "true" : "false");
}

int cli_write_report(const Options *o, const Supervised *s, int rc)
{
    RsCtx ctx;
    char *tmp;
    FILE *f = report_open(o, &ctx, &tmp);
    if (!f)
        return -1;
    Ending e;
    ending_of(o, s, rc, &e);
    write_head(f, o);
    write_ending(f, s, &e, rc);
    fputs(", ", f);
    write_limits(f, o);
    fputs(", ", f);
    write_outputs(f, o, &s->res);
    fputs(", ", f);
    write_stdout(f, o, s);
    fprintf(f, ", \"steps\": %llu, \"peak_memory_bytes\": %llu, \"cpu_seconds\": %.3f, "
               "\"seconds\": %.3f",
            (unsigned long long)s->res.steps, (unsigned long long)s->res.peak_memory,
            cpu_of(&s->ru), s->seconds);
    return report_close(o, &ctx, f, tmp);
}

int cli_write_usage_report(const Options *o, int rc)
{
    RsCtx ctx;
    char *tmp;
    FILE *f = report_open(o, &ctx, &tmp);
    if (!f)
        return -1;
    write_head(f, o);
    fprintf(f, "\"status\": \"usage_error\", \"exit_code\": %d, \"error\": {", rc);
    put_str(f, "message", o->usage);
    fputs("}, \"limit\": null, \"signal\": null, ", f);
    write_limits(f, o);
    fputs(", \"outputs\": [], \"stdout\": {\"bytes\": 0, \"kept\": 0, \"truncated\": false, "
          "\"sha256\": \"e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855\", "
          "\"text\": \"\"}, \"steps\": 0, \"peak_memory_bytes\": 0, \"cpu_seconds\": 0, "
          "\"seconds\": 0", f);
    return report_close(o, &ctx, f, tmp);
}
