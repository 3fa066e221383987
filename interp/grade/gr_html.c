/* gr_html: the HTML report of a class: a summary table, then per
 * submission its score per test, the error with its source line and caret,
 * the reference, submission and difference images side by side, and the
 * diff of printed output (see gr.h). One page, no script, images by
 * relative path. */
#include "gr.h"

#include "codec/png_io.h"
#include "core/json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Text as HTML (invalid UTF-8 repaired). */
static void h(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)(s ? s : "");
    while (*p) {
        size_t n = json_utf8_len(p, strlen((const char *)p));
        if (n == 0) {
            fputs("\xEF\xBF\xBD", f);
            p++;
            continue;
        }
        switch (*p) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fwrite(p, 1, n, f);
        }
        p += n;
    }
}

static const char style[] =
    "body{font-family:sans-serif;margin:2em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0}"
    "td,th{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left;vertical-align:top}"
    "th{background:#f0f0f0}td.num{text-align:right}"
    ".passed{color:#176b1c}.failed,.error{color:#a01818}.skipped{color:#777}"
    "pre{background:#f6f6f6;padding:0.6em;overflow:auto}"
    "pre.err{background:#fdeeee}"
    ".ins{color:#176b1c}.del{color:#a01818}"
    ".pics{display:flex;gap:1em;flex-wrap:wrap}.pics figure{margin:0}"
    ".pics img{max-width:640px;border:1px solid #ccc;image-rendering:pixelated}"
    "section{border-top:2px solid #ddd;margin-top:2em}";

static const char *word(GrStatus s)
{
    static const char *const w[] = {"passed", "failed", "error", "skipped"};
    return w[s];
}

/* A submission's file seen from the report's folder. */
static void file_ref(FILE *f, const GrSub *s, const char *file)
{
    if (strncmp(file, "../", 3) == 0) {
        h(f, file + 3);
        return;
    }
    h(f, s->dirname);
    fputc('/', f);
    h(f, file);
}

static void summary(FILE *f, Grader *G)
{
    fputs("<table>\n<tr><th>submission</th><th>score</th><th>run</th>", f);
    for (int k = 0; k < G->spec.ntests; k++) {
        fputs("<th>", f);
        h(f, G->spec.tests[k].name);
        fputs("</th>", f);
    }
    fputs("</tr>\n", f);
    for (int i = 0; i < G->nsubs; i++) {
        const GrSub *s = &G->subs[i];
        fprintf(f, "<tr><td><a href=\"#s%d\">", i + 1);
        h(f, s->name);
        fprintf(f, "</a></td><td class=\"num\">%g / %g</td><td>", floor(s->score * 1e4 + 0.5) / 1e4,
                s->max);
        h(f, s->infra_error ? "not run" : s->run.status);
        fputs("</td>", f);
        for (int k = 0; k < s->ntests; k++)
            fprintf(f, "<td class=\"%s num\">%g</td>", word(s->tests[k].status),
                    floor(s->tests[k].score * 1e4 + 0.5) / 1e4);
        fputs("</tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void error_block(FILE *f, const GrSub *s)
{
    const GrRun *r = &s->run;
    if (s->infra_error) {
        fputs("<pre class=\"err\">", f);
        h(f, s->note);
        fputs("</pre>\n", f);
        return;
    }
    if (strcmp(r->status, "ok") == 0 || !r->err_msg)
        return;
    fputs("<pre class=\"err\">", f);
    if (r->err_file && r->err_line > 0)
        fprintf(f, "%s:%d:%d: ", r->err_file, r->err_line, r->err_col);
    fputs("error: ", f);
    h(f, r->err_msg);
    if (s->source_line) {
        fprintf(f, "\n%5d | ", r->err_line);
        h(f, s->source_line);
        fputs("\n      | ", f);
        for (int c = 1; c < r->err_col && c < 400; c++)
            fputc(s->source_line[c - 1] == '\t' ? '\t' : ' ', f);
        fputc('^', f);
    }
    fputs("</pre>\n", f);
}

static void picture(FILE *f, const GrSub *s, const char *file, const char *caption)
{
    fputs("<figure><img src=\"", f);
    file_ref(f, s, file);
    fputs("\" alt=\"", f);
    h(f, caption);
    fputs("\"><figcaption>", f);
    h(f, caption);
    fputs("</figcaption></figure>", f);
}

static void test_details(FILE *f, const GrSub *s, const GrTest *t)
{
    if (t->sub_file) {
        fputs("<div class=\"pics\">", f);
        if (t->ref_file)
            picture(f, s, t->ref_file, "reference");
        picture(f, s, t->sub_file, "submission");
        if (t->diff_file)
            picture(f, s, t->diff_file, "difference");
        else
            fputs("<figure><figcaption>identical</figcaption></figure>", f);
        fputs("</div>\n", f);
    }
    if (t->text_diff) {
        fputs("<pre class=\"diff\">", f);
        for (const char *p = t->text_diff; *p;) {
            const char *e = strchr(p, '\n');
            size_t n = e ? (size_t)(e - p) : strlen(p);
            char *line = strndup(p, n);
            const char *cls = line && line[0] == '+' ? "ins" : line && line[0] == '-' ? "del" : NULL;
            if (cls)
                fprintf(f, "<span class=\"%s\">", cls);
            h(f, line);
            fputs(cls ? "</span>\n" : "\n", f);
            free(line);
            p += n + (e ? 1 : 0);
        }
        fputs("</pre>\n", f);
    }
}

static void submission(FILE *f, int i, const GrSub *s)
{
    fprintf(f, "<section id=\"s%d\">\n<h2>", i + 1);
    h(f, s->name);
    fprintf(f, ": %g / %g</h2>\n<p>", floor(s->score * 1e4 + 0.5) / 1e4, s->max);
    h(f, s->script);
    fputs(": ", f);
    h(f, s->infra_error ? "not run" : s->run.status);
    fprintf(f, ", %.0f steps</p>\n", s->run.steps);
    error_block(f, s);
    fputs("<table>\n<tr><th>#</th><th>test</th><th>score</th><th>result</th></tr>\n", f);
    for (int k = 0; k < s->ntests; k++) {
        const GrTest *t = &s->tests[k];
        fputs("<tr><td>", f);
        h(f, t->number);
        fputs("</td><td>", f);
        h(f, t->name);
        fprintf(f, "</td><td class=\"num\">%g / %g</td><td class=\"%s\">",
                floor(t->score * 1e4 + 0.5) / 1e4, t->max, word(t->status));
        h(f, t->output);
        fputs("</td></tr>\n", f);
        if (t->sub_file || t->text_diff) {
            fputs("<tr><td></td><td colspan=\"3\">", f);
            test_details(f, s, t);
            fputs("</td></tr>\n", f);
        }
    }
    fputs("</table>\n</section>\n", f);
}

int gr_write_html(Grader *G, const char *path)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char *tmp;
    FILE *f = path ? rs_atomic_open(&ctx, path, &tmp) : stdout;
    if (!f) {
        snprintf(G->msg, sizeof G->msg, "%s", ctx.err);
        return -1;
    }
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>", f);
    h(f, G->title);
    fputs(": grades</title>\n<style>", f);
    fputs(style, f);
    fputs("</style>\n</head>\n<body>\n<h1>", f);
    h(f, G->title);
    fprintf(f, "</h1>\n<p>%d submission%s</p>\n", G->nsubs, G->nsubs == 1 ? "" : "s");
    summary(f, G);
    for (int i = 0; i < G->nsubs; i++)
        submission(f, i, &G->subs[i]);
    fputs("</body>\n</html>\n", f);
    if (!path)
        return 0;
    return rs_atomic_close(&ctx, f, tmp, path, true) == RS_OK ? 0 : -1;
}
