/* diag: file:line:col diagnostics with the source line and a caret. */
#include "diag.h"

#include <stdarg.h>
#include <string.h>

/* Find line `line` (1-based) of a source; returns its start and length. */
static const char *find_line(const Source *src, int line, size_t *n)
{
    const char *p = src->text, *end = src->text + src->len;
    if (src->line_start) {
        if (line < 1 || line > src->nlines)
            return NULL;
        p += src->line_start[line - 1];
        line = 1;
    }
    for (int l = 1; l < line && p < end; l++) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        if (!nl)
            return NULL;
        p = nl + 1;
    }
    if (p > end)
        return NULL;
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    *n = (size_t)((nl ? nl : end) - p);
    if (*n && p[*n - 1] == '\r')
        (*n)--;
    return p;
}

/* The source line and a caret line under columns first..last. Very long
 * lines are shown as a window around the span, marked with "...". */
static void print_excerpt(FILE *f, const Source *src, SrcLoc loc)
{
    size_t n;
    const char *line = find_line(src, loc.first_line, &n);
    if (!line)
        return;
    int first = loc.first_column < 1 ? 1 : loc.first_column;
    int last = loc.last_line == loc.first_line ? loc.last_column : (int)n;
    if (last < first)
        last = first;
    int skip = n > 160 && first > 60 ? first - 41 : 0; /* bytes left out at the start */
    const char *shown = line + skip;
    size_t len = n - (size_t)skip > 120 ? 120 : n - (size_t)skip;
    const char *pre = skip ? "..." : "";
    fprintf(f, "%5d | %s%.*s\n", loc.first_line, pre, (int)len, shown);
    fprintf(f, "      | %*s", skip ? 3 : 0, "");
    for (int c = skip + 1; c < first; c++)
        fputc(line[c - 1] == '\t' ? '\t' : ' ', f);
    fputc('^', f);
    for (int c = first + 1; c <= last && c - skip <= (int)len; c++)
        fputc('~', f);
    fputc('\n', f);
}

void diag_print(FILE *f, const ErrorInfo *e)
{
    if (e->src && e->loc.first_line > 0) {
        fprintf(f, "%s:%d:%d: error: %s\n", e->src->name, e->loc.first_line,
                e->loc.first_column, e->msg);
        print_excerpt(f, e->src, e->loc);
    } else {
        fprintf(f, "gfxlab: error: %s\n", e->msg);
    }
    for (int i = 0; i < e->ntrace; i++) {
        const TraceFrame *t = &e->trace[i];
        if (t->src && t->loc.first_line > 0)
            fprintf(f, "  in %s(), called at %s:%d:%d", t->fn, t->src->name,
                    t->loc.first_line, t->loc.first_column);
        else
            fprintf(f, "  in %s()", t->fn);
        if (t->repeat > 1)
            fprintf(f, " (%d times)", t->repeat);
        fputc('\n', f);
    }
    if (e->trace_total > 0)
        fprintf(f, "  ... and %d more calls\n", e->trace_total);
}

void diag_warning(FILE *f, const Source *src, SrcLoc loc, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(f, "%s:%d:%d: warning: %s\n", src->name, loc.first_line, loc.first_column, msg);
    print_excerpt(f, src, loc);
}

void diag_plain(FILE *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("gfxlab: error: ", f);
    vfprintf(f, fmt, ap);
    fputc('\n', f);
    va_end(ap);
}
