/* gr_out: the result writers, all fed the same GrSub records — Gradescope's
 * results.json, TAP version 14, JUnit XML, JSON, a CSV summary — and
 * reading a submission's JSON back, so shards can be merged (see gr.h). */
#include "gr.h"

#include "core/json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef GFX_VERSION
#define GFX_VERSION "0.0"
#endif

static const char *status_word(GrStatus s)
{
    switch (s) {
    case GR_PASS: return "passed";
    case GR_FAIL: return "failed";
    case GR_ERROR: return "error";
    case GR_SKIP: return "skipped";
    }
    return "failed";
}

static void jstr(FILE *f, const char *s)
{
    if (s)
        json_write_str(f, s);
    else
        fputs("null", f);
}

static void jnum(FILE *f, double x)
{
    gj_write_num(f, x, true);
}

/* Scores print as numbers with at most 4 decimals. */
static double round_score(double x)
{
    return floor(x * 10000 + 0.5) / 10000;
}

/* {====== Gradescope ======} */

/* The fields a test has in every JSON form (Gradescope's names). */
static void test_fields(FILE *f, const GrTest *t, const char *status)
{
    fputs("\"name\": ", f);
    jstr(f, t->name);
    fputs(", \"number\": ", f);
    jstr(f, t->number);
    fputs(", \"score\": ", f);
    jnum(f, round_score(t->score));
    fputs(", \"max_score\": ", f);
    jnum(f, t->max);
    fprintf(f, ", \"status\": \"%s\", \"output\": ", status);
    jstr(f, t->output);
    fputs(", \"visibility\": ", f);
    jstr(f, t->visibility);
}

static char *summary_text(const GrSub *s, char *buf, size_t cap)
{
    int passed = 0;
    for (int i = 0; i < s->ntests; i++)
        passed += s->tests[i].status == GR_PASS;
    const GrRun *r = &s->run;
    if (s->infra_error)
        snprintf(buf, cap, "%s: %g / %g: %s", s->name, round_score(s->score), s->max, s->note);
    else if (r->err_file && r->err_line > 0)
        snprintf(buf, cap, "%s: %g / %g (%d of %d tests passed)\nthe run: %s at %s:%d:%d: %s",
                 s->name, round_score(s->score), s->max, passed, s->ntests, r->status,
                 r->err_file, r->err_line, r->err_col, r->err_msg ? r->err_msg : "");
    else
        snprintf(buf, cap, "%s: %g / %g (%d of %d tests passed)\nthe run: %s%s%s", s->name,
                 round_score(s->score), s->max, passed, s->ntests, r->status,
                 r->err_msg ? ": " : "", r->err_msg ? r->err_msg : "");
    return buf;
}

void gr_write_gradescope(FILE *f, const GrSub *s)
{
    char text[1200];
    fputs("{\n  \"score\": ", f);
    jnum(f, round_score(s->score));
    fputs(",\n  \"execution_time\": ", f);
    gj_write_num(f, s->run.seconds, false);
    fputs(",\n  \"output\": ", f);
    jstr(f, summary_text(s, text, sizeof text));
    fputs(",\n  \"tests\": [", f);
    for (int i = 0; i < s->ntests; i++) {
        const GrTest *t = &s->tests[i];
        fputs(i ? ",\n    {" : "\n    {", f);
        test_fields(f, t, t->status == GR_PASS ? "passed" : "failed");
        if (t->figures)
            fprintf(f, ", \"extra_data\": {\"figures\": %s}", t->figures);
        fputc('}', f);
    }
    fputs("\n  ]\n}\n", f);
}

/* {====== TAP version 14 ======} */

/* A description: one line, '#' and '\' escaped. */
static void tap_desc(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '#' || *s == '\\')
            fputc('\\', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
}

static void tap_test(FILE *f, const char *ind, int k, const GrTest *t)
{
    bool ok = t->status == GR_PASS;
    fprintf(f, "%s%s %d - ", ind, ok ? "ok" : "not ok", k);
    tap_desc(f, t->name);
    if (t->status == GR_SKIP)
        fputs(" # SKIP a gate failed", f);
    fputc('\n', f);
    fprintf(f, "%s  ---\n%s  message: ", ind, ind);
    jstr(f, t->output);
    fprintf(f, "\n%s  severity: %s\n", ind, ok ? "comment" : t->status == GR_ERROR ? "error" : "fail");
    fprintf(f, "%s  score: ", ind);
    jnum(f, round_score(t->score));
    fprintf(f, "\n%s  max_score: ", ind);
    jnum(f, t->max);
    if (t->figures)
        fprintf(f, "\n%s  figures: %s", ind, t->figures);
    fprintf(f, "\n%s  ...\n", ind);
}

static void tap_sub(FILE *f, const char *ind, const GrSub *s)
{
    fprintf(f, "%s1..%d\n", ind, s->ntests);
    for (int i = 0; i < s->ntests; i++)
        tap_test(f, ind, i + 1, &s->tests[i]);
}

void gr_write_tap(FILE *f, Grader *G)
{
    fputs("TAP version 14\n", f);
    if (G->nsubs == 1) {
        tap_sub(f, "", &G->subs[0]);
        return;
    }
    fprintf(f, "1..%d\n", G->nsubs);
    for (int i = 0; i < G->nsubs; i++) {
        const GrSub *s = &G->subs[i];
        fputs("# Subtest: ", f);
        tap_desc(f, s->name);
        fputc('\n', f);
        tap_sub(f, "    ", s);
        fprintf(f, "%s %d - ", s->score >= s->max ? "ok" : "not ok", i + 1);
        tap_desc(f, s->name);
        fputs("\n  ---\n  score: ", f);
        jnum(f, round_score(s->score));
        fputs("\n  max_score: ", f);
        jnum(f, s->max);
        fputs("\n  ...\n", f);
    }
}

/* {====== JUnit XML ======} */

/* Text as XML: markup escaped, invalid UTF-8 and characters XML 1.0 cannot
 * hold replaced by U+FFFD. */
static void xml(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)(s ? s : "");
    while (*p) {
        size_t n = json_utf8_len(p, strlen((const char *)p));
        unsigned c = *p;
        if (n == 0 || (c < 0x20 && c != '\n' && c != '\t' && c != '\r')) {
            fputs("\xEF\xBF\xBD", f);
            p += n ? n : 1;
            continue;
        }
        if (c == '&') fputs("&amp;", f);
        else if (c == '<') fputs("&lt;", f);
        else if (c == '>') fputs("&gt;", f);
        else if (c == '"') fputs("&quot;", f);
        else fwrite(p, 1, n, f);
        p += n;
    }
}

static void counts(const GrSub *s, int *fail, int *err, int *skip)
{
    *fail = *err = *skip = 0;
    for (int i = 0; i < s->ntests; i++) {
        *fail += s->tests[i].status == GR_FAIL;
        *err += s->tests[i].status == GR_ERROR;
        *skip += s->tests[i].status == GR_SKIP;
    }
}

static void junit_case(FILE *f, Grader *G, const GrSub *s, const GrTest *t)
{
    fputs("    <testcase classname=\"", f);
    xml(f, G->title);
    fputc('.', f);
    xml(f, s->name);
    fputs("\" name=\"", f);
    xml(f, t->number);
    fputs(". ", f);
    xml(f, t->name);
    fputs("\" time=\"0\">\n", f);
    fprintf(f, "      <properties><property name=\"score\" value=\"%g\"/>"
               "<property name=\"max_score\" value=\"%g\"/></properties>\n",
            round_score(t->score), t->max);
    static const char *const tags[] = {NULL, "failure", "error", "skipped"};
    const char *tag = tags[t->status];
    if (tag) {
        fprintf(f, "      <%s message=\"", tag);
        xml(f, t->output);
        fprintf(f, "\"%s>", t->status == GR_SKIP ? "/" : "");
        if (t->status != GR_SKIP) {
            xml(f, t->output);
            fprintf(f, "</%s>", tag);
        }
        fputc('\n', f);
    }
    if (t->diff_file) {
        fputs("      <system-out>[[ATTACHMENT|", f);
        xml(f, s->name);
        fputc('/', f);
        xml(f, t->diff_file);
        fputs("]]</system-out>\n", f);
    }
    fputs("    </testcase>\n", f);
}

void gr_write_junit(FILE *f, Grader *G)
{
    int tests = 0, fails = 0, errs = 0, skips = 0;
    for (int i = 0; i < G->nsubs; i++) {
        int a, b, c;
        counts(&G->subs[i], &a, &b, &c);
        tests += G->subs[i].ntests, fails += a, errs += b, skips += c;
    }
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"", f);
    xml(f, G->title);
    fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"%d\" skipped=\"%d\" time=\"0\">\n",
            tests, fails, errs, skips);
    for (int i = 0; i < G->nsubs; i++) {
        const GrSub *s = &G->subs[i];
        int a, b, c;
        counts(s, &a, &b, &c);
        fputs("  <testsuite name=\"", f);
        xml(f, s->name);
        fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"%d\" skipped=\"%d\" time=\"0\">\n",
                s->ntests, a, b, c);
        fprintf(f, "    <properties><property name=\"score\" value=\"%g\"/>"
                   "<property name=\"max_score\" value=\"%g\"/></properties>\n",
                round_score(s->score), s->max);
        for (int k = 0; k < s->ntests; k++)
            junit_case(f, G, s, &s->tests[k]);
        fputs("  </testsuite>\n", f);
    }
    fputs("</testsuites>\n", f);
}

/* {====== CSV ======} */

static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

void gr_write_csv(FILE *f, Grader *G)
{
    fputs("submission,score,max_score,run", f);
    for (int k = 0; k < G->spec.ntests; k++) {
        fputc(',', f);
        csv_field(f, G->spec.tests[k].name);
    }
    fputc('\n', f);
    for (int i = 0; i < G->nsubs; i++) {
        const GrSub *s = &G->subs[i];
        csv_field(f, s->name);
        fprintf(f, ",%g,%g,", round_score(s->score), s->max);
        csv_field(f, s->infra_error ? "not_run" : s->run.status);
        for (int k = 0; k < s->ntests; k++)
            fprintf(f, ",%g", round_score(s->tests[k].score));
        fputc('\n', f);
    }
}

/* {====== JSON ======} */

static void run_json(FILE *f, const GrRun *r)
{
    fputs("{\"status\": ", f);
    jstr(f, r->status);
    fprintf(f, ", \"exit_code\": %d, \"error\": ", r->exit_code);
    if (r->err_msg) {
        fputs("{\"message\": ", f);
        jstr(f, r->err_msg);
        if (r->err_file && r->err_line > 0) {
            fputs(", \"file\": ", f);
            jstr(f, r->err_file);
            fprintf(f, ", \"line\": %d, \"column\": %d", r->err_line, r->err_col);
        }
        fputc('}', f);
    } else {
        fputs("null", f);
    }
    fputs(", \"limit\": ", f);
    if (r->limit_name) {
        fputs("{\"name\": ", f);
        jstr(f, r->limit_name);
        fputs(", \"value\": ", f);
        jnum(f, r->limit_value);
        fputc('}', f);
    } else {
        fputs("null", f);
    }
    fprintf(f, ", \"signal\": %d, \"steps\": ", r->sig);
    jnum(f, r->steps);
    fputs(", \"peak_memory_bytes\": ", f);
    jnum(f, r->peak_memory);
    fputs(", \"cpu_seconds\": ", f);
    gj_write_num(f, r->cpu_seconds, false);
    fputs(", \"seconds\": ", f);
    gj_write_num(f, r->seconds, false);
    fprintf(f, ", \"stdout\": {\"bytes\": %zu, \"kept\": %zu, \"truncated\": %s, \"text\": ",
            r->out_total, r->out_len, r->out_truncated ? "true" : "false");
    if (r->out_text)
        json_write_strn(f, r->out_text, r->out_len);
    else
        fputs("\"\"", f);
    fputs("}, \"outputs\": [", f);
    for (int i = 0; i < r->noutputs; i++) {
        const GrOutput *o = &r->outputs[i];
        fputs(i ? ", {\"path\": " : "{\"path\": ", f);
        jstr(f, o->path);
        fprintf(f, ", \"kind\": \"%s\", \"bytes\": %lld, \"width\": %d, \"height\": %d, "
                   "\"sha256\": \"%s\", \"implicit\": %s}",
                o->kind, (long long)o->bytes, o->w, o->h, o->sha256, o->implicit ? "true" : "false");
    }
    fputs("]}", f);
}

static void test_json(FILE *f, const GrTest *t)
{
    fputc('{', f);
    test_fields(f, t, status_word(t->status));
    fprintf(f, ", \"figures\": %s, \"files\": {\"submission\": ", t->figures ? t->figures : "null");
    jstr(f, t->sub_file);
    fputs(", \"reference\": ", f);
    jstr(f, t->ref_file);
    fputs(", \"diff\": ", f);
    jstr(f, t->diff_file);
    fputs("}, \"text_diff\": ", f);
    jstr(f, t->text_diff);
    fputc('}', f);
}

void gr_write_sub_json(FILE *f, const GrSub *s)
{
    fputs("{\"name\": ", f);
    jstr(f, s->name);
    fputs(", \"path\": ", f);
    jstr(f, s->path);
    fputs(", \"script\": ", f);
    jstr(f, s->script);
    fputs(", \"score\": ", f);
    jnum(f, round_score(s->score));
    fputs(", \"max_score\": ", f);
    jnum(f, s->max);
    fputs(", \"note\": ", f);
    jstr(f, s->infra_error ? s->note : NULL);
    fputs(", \"source_line\": ", f);
    jstr(f, s->source_line);
    fputs(",\n  \"run\": ", f);
    run_json(f, &s->run);
    fputs(",\n  \"tests\": [", f);
    for (int i = 0; i < s->ntests; i++) {
        fputs(i ? ",\n    " : "\n    ", f);
        test_json(f, &s->tests[i]);
    }
    fputs("]}", f);
}

void gr_write_json(FILE *f, Grader *G)
{
    double sum = 0;
    for (int i = 0; i < G->nsubs; i++)
        sum += G->subs[i].score;
    fputs("{\"gfxlab\": \"" GFX_VERSION "\", \"spec\": ", f);
    jstr(f, G->title);
    fprintf(f, ", \"count\": %d, \"mean_score\": ", G->nsubs);
    jnum(f, G->nsubs ? round_score(sum / G->nsubs) : 0);
    fputs(", \"submissions\": [", f);
    for (int i = 0; i < G->nsubs; i++) {
        fputs(i ? ",\n " : "\n ", f);
        gr_write_sub_json(f, &G->subs[i]);
    }
    fputs("]}\n", f);
}

void gr_clip_stdout(GrRun *r)
{
    if (r->out_text && r->out_len > GR_CLASS_STDOUT) {
        r->out_len = GR_CLASS_STDOUT;
        r->out_text[r->out_len] = 0;
    }
}

/* {====== Reading a submission back ======} */

static char *get_str(Grader *G, const GjVal *o, const char *k)
{
    return gr_strdup(G, gj_str(gj_get(o, k), NULL));
}

static GrStatus status_of(const char *s)
{
    return strcmp(s, "passed") == 0 ? GR_PASS : strcmp(s, "error") == 0 ? GR_ERROR
         : strcmp(s, "skipped") == 0 ? GR_SKIP : GR_FAIL;
}

static char *raw_json(Grader *G, const GjVal *v)
{
    if (gj_is_null(v))
        return NULL;
    char *buf = NULL;
    size_t n = 0;
    FILE *m = gr_memstream(G, &buf, &n);
    gj_write(m, v);
    fclose(m);
    return buf;
}

static void read_run(Grader *G, const GjVal *j, GrRun *r)
{
    r->status = gr_strdup(G, gj_str(gj_get(j, "status"), "runtime_error"));
    r->exit_code = (int)gj_num(gj_get(j, "exit_code"), 0);
    const GjVal *e = gj_get(j, "error");
    r->err_msg = get_str(G, e, "message");
    r->err_file = get_str(G, e, "file");
    r->err_line = (int)gj_num(gj_get(e, "line"), 0);
    r->err_col = (int)gj_num(gj_get(e, "column"), 0);
    const GjVal *l = gj_get(j, "limit");
    r->limit_name = get_str(G, l, "name");
    r->limit_value = gj_num(gj_get(l, "value"), 0);
    r->sig = (int)gj_num(gj_get(j, "signal"), 0);
    r->steps = gj_num(gj_get(j, "steps"), 0);
    r->peak_memory = gj_num(gj_get(j, "peak_memory_bytes"), 0);
    r->cpu_seconds = gj_num(gj_get(j, "cpu_seconds"), 0);
    r->seconds = gj_num(gj_get(j, "seconds"), 0);
    const GjVal *so = gj_get(j, "stdout"), *text = gj_get(so, "text");
    r->out_total = (size_t)gj_num(gj_get(so, "bytes"), 0);
    r->out_truncated = gj_bool(gj_get(so, "truncated"), false);
    r->out_text = gr_strndup(G, text && text->type == GJ_STR ? text->str : "",
                             text && text->type == GJ_STR ? text->len : 0);
    r->out_len = text && text->type == GJ_STR ? text->len : 0;
    gr_clip_stdout(r);
    const GjVal *outs = gj_get(j, "outputs");
    r->noutputs = gj_len(outs);
    r->outputs = gr_alloc(G, sizeof *r->outputs * (size_t)(r->noutputs + 1));
    for (int i = 0; i < r->noutputs; i++) {
        const GjVal *o = gj_at(outs, i);
        GrOutput *g = &r->outputs[i];
        g->path = get_str(G, o, "path");
        snprintf(g->kind, sizeof g->kind, "%s", gj_str(gj_get(o, "kind"), "file"));
        g->bytes = (int64_t)gj_num(gj_get(o, "bytes"), 0);
        g->w = (int)gj_num(gj_get(o, "width"), 0);
        g->h = (int)gj_num(gj_get(o, "height"), 0);
        snprintf(g->sha256, sizeof g->sha256, "%s", gj_str(gj_get(o, "sha256"), ""));
        g->implicit = gj_bool(gj_get(o, "implicit"), false);
    }
    r->fd_out = r->fd_err = -1;
}

bool gr_read_sub_json(Grader *G, const char *path, GrSub *s)
{
    char err[200];
    GjDoc *d = gj_parse_file(path, 256 << 20, err, sizeof err);
    const GjVal *j = gj_root(d);
    if (!j || j->type != GJ_OBJ || !gj_get(j, "tests")) {
        snprintf(G->msg, sizeof G->msg, "%s: %s", path, d ? "not a submission's results" : err);
        gj_free(d);
        return false;
    }
    memset(s, 0, sizeof *s);
    s->name = get_str(G, j, "name");
    s->path = get_str(G, j, "path");
    s->script = get_str(G, j, "script");
    s->score = gj_num(gj_get(j, "score"), 0);
    s->max = gj_num(gj_get(j, "max_score"), 0);
    s->note = get_str(G, j, "note");
    s->infra_error = s->note != NULL;
    s->source_line = get_str(G, j, "source_line");
    read_run(G, gj_get(j, "run"), &s->run);
    const GjVal *ts = gj_get(j, "tests");
    s->ntests = gj_len(ts);
    s->tests = gr_alloc(G, sizeof *s->tests * (size_t)(s->ntests + 1));
    for (int i = 0; i < s->ntests; i++) {
        const GjVal *t = gj_at(ts, i);
        GrTest *g = &s->tests[i];
        snprintf(g->number, sizeof g->number, "%s", gj_str(gj_get(t, "number"), ""));
        g->name = get_str(G, t, "name");
        g->score = gj_num(gj_get(t, "score"), 0);
        g->max = gj_num(gj_get(t, "max_score"), 0);
        g->status = status_of(gj_str(gj_get(t, "status"), "failed"));
        g->output = get_str(G, t, "output");
        g->visibility = get_str(G, t, "visibility");
        g->figures = raw_json(G, gj_get(t, "figures"));
        const GjVal *files = gj_get(t, "files");
        g->sub_file = get_str(G, files, "submission");
        g->ref_file = get_str(G, files, "reference");
        g->diff_file = get_str(G, files, "diff");
        g->text_diff = get_str(G, t, "text_diff");
    }
    gj_free(d);
    return true;
}
