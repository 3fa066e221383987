/* gr_check: scoring one finished run against the spec's tests: gates,
 * partial credit, the figures and files each test leaves for the reports
 * (see gr.h). */
#include "gr.h"

#include "builtins.h"
#include "builtins/io/bi_compare.h"
#include "codec/png_io.h"
#include "eval.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* {====== The reference ======} */

static char *ref_path(Grader *G, const char *name)
{
    if (!G->ref_pinned)
        return gr_run_out_path(G, &G->ref, name);
    for (int i = 0; i < G->spec.nref_images; i++) {
        const char *p = G->spec.ref_images[i], *slash = strrchr(p, '/');
        if (strcmp(slash ? slash + 1 : p, name) == 0)
            return gr_strdup(G, p);
    }
    return NULL;
}

const ImgAnim *gr_ref_image(Grader *G, const char *name)
{
    char *path = ref_path(G, name);
    if (!path || access(path, R_OK) != 0) {
        snprintf(G->msg, sizeof G->msg, "the reference has no output '%s'", name);
        free(path);
        return NULL;
    }
    RsCtx ctx;
    rs_ctx_init(&ctx);
    const ImgAnim *a = gr_cache_get(G, &G->ref_images, name, path, &ctx);
    free(path);
    if (!a)
        snprintf(G->msg, sizeof G->msg, "the reference's %s: %s", name, ctx.err);
    return a;
}

/* The reference's digest of an output, "" when unknown. */
static const char *ref_sha(Grader *G, const char *name)
{
    const GrOutput *o = G->ref_pinned ? NULL : gr_run_output(&G->ref, name);
    return o ? o->sha256 : "";
}

static const char *ref_stdout(Grader *G)
{
    return G->ref.out_text ? G->ref.out_text : "";
}

/* {====== Helpers ======} */

static bool run_ok(const GrSub *s)
{
    return strcmp(s->run.status, "ok") == 0;
}

/* How the run ended, in a phrase. */
static char *run_phrase(Grader *G, const GrRun *r)
{
    if (strcmp(r->status, "ok") == 0)
        return gr_printf(G, "the run ended well (%.0f steps)", r->steps);
    const char *msg = r->err_msg ? r->err_msg : "";
    if (r->err_file && r->err_line > 0)
        return gr_printf(G, "%s: %s:%d:%d: %s", r->status, r->err_file, r->err_line,
                         r->err_col, msg);
    return gr_printf(G, "%s: %s", r->status, msg);
}

/* A file name safe in a results folder: the output's path with '/' as '_'. */
static char *flat_name(Grader *G, const char *prefix, const char *name)
{
    char *s = gr_printf(G, "%s%s", prefix, name);
    for (char *p = s; *p; p++)
        if (*p == '/')
            *p = '_';
    return s;
}

/* {====== The kinds of test ======} */

static void t_runs(Grader *G, GrSub *s, GrTest *t)
{
    t->status = run_ok(s) ? GR_PASS : GR_FAIL;
    t->output = run_phrase(G, &s->run);
}

static void t_fails(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    const GrRun *r = &s->run;
    bool ok = strcmp(r->status, c->status) == 0;
    char *why = NULL;
    if (ok && c->message && !(r->err_msg && strstr(r->err_msg, c->message))) {
        ok = false;
        why = gr_printf(G, "the message does not say \"%s\"", c->message);
    }
    if (ok && c->line > 0 && r->err_line != c->line) {
        ok = false;
        why = gr_printf(G, "the error is at line %d, not line %d", r->err_line, c->line);
    }
    char *how = run_phrase(G, r);
    if (ok)
        t->output = gr_printf(G, "failed as expected: %s", how);
    else if (why)
        t->output = gr_printf(G, "%s; %s", how, why);
    else
        t->output = gr_printf(G, "expected %s, got %s", c->status, how);
    free(why);
    free(how);
    t->status = ok ? GR_PASS : GR_FAIL;
}

/* The submission's output a test names, honouring implicit_ok; NULL with
 * the reason in *why. */
static const GrOutput *named_output(Grader *G, GrSub *s, const GrCheck *c, char **why)
{
    const GrOutput *o = gr_run_output(&s->run, c->name);
    if (o && (!o->implicit || c->implicit_ok))
        return o;
    if (o)
        *why = gr_printf(G, "%s was not saved by the script: it is the picture gfxlab left "
                            "because the script saved nothing (call save(\"%s\"))",
                         c->name, c->name);
    else if (!run_ok(s))
        *why = gr_printf(G, "no %s: the run did not end well", c->name);
    else if (s->run.noutputs == 0)
        *why = gr_printf(G, "no %s: the run saved nothing", c->name);
    else {
        char list[400] = "";
        for (int i = 0; i < s->run.noutputs && i < 8; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "",
                     s->run.outputs[i].path);
        *why = gr_printf(G, "no %s; the run saved %s%s", c->name, list,
                         s->run.noutputs > 8 ? ", ..." : "");
    }
    return NULL;
}

static void t_saves(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    char *why = NULL;
    const GrOutput *o = named_output(G, s, c, &why);
    t->status = o ? GR_PASS : GR_FAIL;
    if (o && o->w)
        t->output = gr_printf(G, "saved %s (%dx%d, %lld bytes)", o->path, o->w, o->h,
                              (long long)o->bytes);
    else
        t->output = o ? gr_printf(G, "saved %s (%lld bytes)", o->path, (long long)o->bytes)
                      : why;
}

/* Compare the submission's file with the decoded reference. A file
 * identical to the reference's (same digest) is not decoded: its figures are
 * the reference's against itself, computed once per test and part (slot).
 * RS_OK or RS_ERR with why in G->msg. */
static int compare_file(Grader *G, GrSub *sub, const GrCheck *cc, int slot, const ImgAnim *ref,
                        const GrOutput *o, const char *path, const char *rsha,
                        const CmpOpts *opts, CmpAnim *an)
{
    GrCheck *c = (GrCheck *)cc;   /* the cache only */
    RsCtx ctx;
    rs_ctx_init(&ctx);
    bool same = o->sha256[0] && strcmp(o->sha256, rsha) == 0;
    if (same && c->same && c->same[slot].frames_a > 0) {
        *an = c->same[slot];
        return RS_OK;
    }
    const ImgAnim *b = same ? ref : gr_cache_get(G, &sub->decoded, path, path, &ctx);
    int rc = b ? cmp_anims(&ctx, ref, b, opts, an) : RS_ERR;
    if (rc != RS_OK) {
        snprintf(G->msg, sizeof G->msg, "%s", ctx.err);
        return rc;
    }
    if (same) {
        if (!c->same)
            c->same = gr_alloc(G, sizeof *c->same * (size_t)(c->nparts + 1));
        c->same[slot] = *an;
        c->same[slot].total.diff = NULL;
    }
    return RS_OK;
}

/* Partial credit: the share of parts that pass. */
static double score_parts(Grader *G, GrSub *sub, const GrCheck *c, const ImgAnim *ref,
                          const GrOutput *o, const char *path, const char *rsha, char **detail)
{
    int good = 0;
    RsCtx ctx0;
    rs_ctx_init(&ctx0);
    char *acc = gr_strdup(G, "");
    for (int i = 0; i < c->nparts; i++) {
        const GrPart *p = &c->parts[i];
        CmpOpts po = c->o;
        po.want_diff = false;
        po.want_ssim = c->l.min_ssim >= 0;
        if (p->is_color) {
            po.has_color = true;
            memcpy(po.color, p->color, 4);
        } else {
            po.has_region = true;
            po.rx = p->region[0], po.ry = p->region[1], po.rw = p->region[2], po.rh = p->region[3];
        }
        CmpAnim an;
        char why[160] = "ok";
        bool ok = compare_file(G, sub, c, i + 1, ref, o, path, rsha, &po, &an) == RS_OK &&
                  cmp_passes(&an, &c->l, why, sizeof why);
        if (!ok && why[0] == 0)
            snprintf(why, sizeof why, "%.150s", G->msg);
        cmp_anim_free(&ctx0, &an);
        good += ok;
        char *next = gr_printf(G, "%s%s%s: %s", acc, i ? "; " : "", p->label, ok ? "ok" : why);
        free(acc);
        acc = next;
    }
    *detail = gr_printf(G, "%d of %d parts right: %s", good, c->nparts, acc);
    free(acc);
    return (double)good / c->nparts;
}

/* Keep the files an image test shows: the submission's output and the
 * difference image, in the submission's results folder. */
static void keep_files(Grader *G, GrSub *s, GrTest *t, const GrCheck *c, const char *path,
                       CmpAnim *an, const char *diff_done)
{
    char *dir = gr_sub_dir(G, s);
    if (!dir)
        return;
    t->sub_file = flat_name(G, "", c->name);
    char *to = gr_printf(G, "%s/%s", dir, t->sub_file);
    if (access(to, F_OK) != 0 && !gr_copy_file(path, to))
        snprintf(G->msg, sizeof G->msg, "cannot write '%s'", to);
    free(to);
    char *flat = flat_name(G, "", c->ref_name ? c->ref_name : c->name);
    t->ref_file = gr_printf(G, "../reference/%s", flat);
    free(flat);
    if (diff_done) {
        t->diff_file = gr_strdup(G, diff_done);
        free(dir);
        return;
    }
    if (an->total.diff && !an->total.exact) {
        char *prefix = gr_printf(G, "diff%s-", t->number);
        t->diff_file = flat_name(G, prefix, c->name);
        free(prefix);
        char *dot = strrchr(t->diff_file, '.');
        if (dot && strcmp(dot, ".png") != 0) {
            char *png = gr_printf(G, "%.*s.png", (int)(dot - t->diff_file), t->diff_file);
            free(t->diff_file);
            t->diff_file = png;
        }
        char *dp = gr_printf(G, "%s/%s", dir, t->diff_file);
        RsCtx ctx;
        rs_ctx_init(&ctx);
        PngSaveOpts po = {PNG_AUTO, 1};
        if (png_save(&ctx, dp, an->total.diff, &po) != RS_OK) {
            free(t->diff_file);
            t->diff_file = NULL;
        }
        free(dp);
    }
    free(dir);
}

static char *figures_json(Grader *G, const CmpAnim *an, const CmpLimits *l)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *m = gr_memstream(G, &buf, &n);
    gr_cmp_json(m, an, l);
    fclose(m);
    return buf;
}

/* A whole-picture comparison already done for this submission: tests that
 * compare the same output under the same options share it (and its files). */
typedef struct GrMemo {
    char *path, *rname;
    CmpOpts o;
    CmpAnim an;            /* without its difference image */
    char *diff_file;
} GrMemo;

static GrMemo *memo_find(GrSub *s, const char *path, const char *rname, const CmpOpts *o)
{
    for (int i = 0; i < s->nmemo; i++) {
        GrMemo *m = &s->memo[i];
        if (strcmp(m->path, path) == 0 && strcmp(m->rname, rname) == 0 &&
            memcmp(&m->o, o, sizeof *o) == 0)
            return m;
    }
    return NULL;
}

static void memo_add(Grader *G, GrSub *s, const char *path, const char *rname, const CmpOpts *o,
                     const CmpAnim *an, const char *diff_file)
{
    s->memo = gr_realloc(G, s->memo, sizeof *s->memo * (size_t)(s->nmemo + 1));
    GrMemo *m = &s->memo[s->nmemo++];
    m->path = gr_strdup(G, path);
    m->rname = gr_strdup(G, rname);
    m->o = *o;
    m->an = *an;
    m->an.total.diff = NULL;
    m->diff_file = gr_strdup(G, diff_file);
}

static void memo_free(GrSub *s)
{
    for (int i = 0; i < s->nmemo; i++) {
        free(s->memo[i].path);
        free(s->memo[i].rname);
        free(s->memo[i].diff_file);
    }
    free(s->memo);
    s->memo = NULL;
    s->nmemo = 0;
}

/* The whole-picture comparison of a test: shared with earlier tests of the
 * same file under the same options. RS_OK, or RS_ERR with why in G->msg. */
static CmpOpts whole_opts(Grader *G, const GrCheck *c)
{
    CmpOpts opts = c->o;
    opts.want_ssim = true;
    opts.want_diff = G->out_dir != NULL;
    return opts;
}

static int whole_picture(Grader *G, GrSub *s, const GrCheck *c, const ImgAnim *ref,
                         const GrOutput *o, const char *path, CmpAnim *an, GrMemo **memo)
{
    const char *rname = c->ref_name ? c->ref_name : c->name;
    CmpOpts opts = whole_opts(G, c);
    *memo = memo_find(s, path, rname, &opts);
    if (*memo) {
        *an = (*memo)->an;
        return RS_OK;
    }
    return compare_file(G, s, c, 0, ref, o, path, ref_sha(G, rname), &opts, an);
}

static void t_matches(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    char *why = NULL;
    const GrOutput *o = named_output(G, s, c, &why);
    const char *rname = c->ref_name ? c->ref_name : c->name;
    const ImgAnim *ref = o ? gr_ref_image(G, rname) : NULL;
    if (!o || !ref) {
        t->status = !o && run_ok(s) ? GR_FAIL : GR_ERROR;
        t->output = o ? gr_strdup(G, G->msg) : why;
        return;
    }
    char *path = gr_run_out_path(G, &s->run, o->path);
    CmpAnim an;
    GrMemo *memo;
    if (whole_picture(G, s, c, ref, o, path, &an, &memo) != RS_OK) {
        t->status = GR_FAIL;
        t->output = gr_printf(G, "cannot compare %s: %s", c->name, G->msg);
        free(path);
        return;
    }
    t->figures = figures_json(G, &an, &c->l);
    char line[512], verdict[160], *detail = NULL;
    gr_cmp_summary(line, sizeof line, &an);
    double frac = c->nparts ? score_parts(G, s, c, ref, o, path, ref_sha(G, rname), &detail)
                            : cmp_passes(&an, &c->l, verdict, sizeof verdict);
    if (c->nparts)
        t->output = gr_printf(G, "%s (%s)", detail, line);
    else
        t->output = frac ? gr_printf(G, "matches: %s", line) : gr_printf(G, "%s: %s", verdict, line);
    free(detail);
    t->score = t->max * frac;
    t->status = frac >= 1 ? GR_PASS : GR_FAIL;
    keep_files(G, s, t, c, path, &an, memo ? memo->diff_file : NULL);
    if (!memo) {
        CmpOpts opts = whole_opts(G, c);
        memo_add(G, s, path, rname, &opts, &an, t->diff_file);
    }
    RsCtx ctx0;
    rs_ctx_init(&ctx0);
    cmp_anim_free(&ctx0, &an);
    free(path);
}

static void t_prints(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    const char *want = c->expect ? c->expect : ref_stdout(G);
    const char *got = s->run.out_text ? s->run.out_text : "";
    char *why = NULL;
    double frac = gr_text_score(G, c->mode, want, got, c->rel, c->abs, c->per_line, &why);
    t->score = t->max * frac;
    t->status = frac >= 1 ? GR_PASS : run_ok(s) ? GR_FAIL : GR_ERROR;
    if (s->run.out_truncated)
        t->output = gr_printf(G, "%s (the output was cut at %zu bytes)", why, s->run.out_len);
    else
        t->output = gr_strdup(G, why);
    free(why);
    if (frac < 1 && c->mode != GP_REGEX)
        t->text_diff = gr_text_diff(G, want, got, 200);
}

/* {====== computes() ======} */

static const GjVal *probe_entry(const GrRun *r, const char *expr)
{
    const GjVal *res = gj_get(gj_root(r->probe), "results");
    for (int i = 0; i < gj_len(res); i++)
        if (strcmp(gj_str(gj_get(gj_at(res, i), "expr"), ""), expr) == 0)
            return gj_at(res, i);
    return NULL;
}

static bool json_close(const GjVal *a, const GjVal *b, double rel, double abs)
{
    if (!a || !b || a->type != b->type)
        return a && b && a->type == GJ_NULL && b->type == GJ_NULL;
    switch (a->type) {
    case GJ_NULL: return true;
    case GJ_BOOL: return a->b == b->b;
    case GJ_NUM: return gr_num_close(a->num, b->num, rel, abs);
    case GJ_STR: return a->len == b->len && memcmp(a->str, b->str, a->len) == 0;
    case GJ_ARR:
    case GJ_OBJ:
        if (a->n != b->n)
            return false;
        for (int i = 0; i < a->n; i++)
            if ((a->type == GJ_OBJ && strcmp(a->keys[i], b->keys[i]) != 0) ||
                !json_close(&a->items[i], &b->items[i], rel, abs))
                return false;
        return true;
    }
    return false;
}

/* A value as text for people (its JSON, shortened). */
static char *shown(Grader *G, const GjVal *v)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *m = gr_memstream(G, &buf, &n);
    gj_write(m, v);
    fclose(m);
    if (n > 120)
        strcpy(buf + 110, "...");
    return buf;
}

static void t_computes(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    if (!run_ok(s)) {
        t->status = GR_ERROR;
        t->output = gr_printf(G, "not evaluated: %s", s->run.err_msg ? s->run.err_msg
                                                                    : "the run did not end well");
        return;
    }
    const GjVal *got = probe_entry(&s->run, c->name);
    GjDoc *exp_doc = c->expect ? gj_parse(c->expect, strlen(c->expect), NULL, 0) : NULL;
    const GjVal *want = c->expect ? gj_root(exp_doc) : gj_get(probe_entry(&G->ref, c->name), "value");
    if (!got || !gj_get(got, "value")) {
        t->status = GR_FAIL;
        t->output = gr_printf(G, "%s: %s", c->name,
                              got ? gj_str(gj_get(got, "error"), "no value") : "not evaluated");
    } else if (!want) {
        t->status = GR_ERROR;
        t->output = gr_printf(G, "%s: the reference gives no value", c->name);
    } else {
        bool ok = json_close(gj_get(got, "value"), want, c->rel, c->abs);
        char *g = shown(G, gj_get(got, "value")), *w = shown(G, want);
        t->status = ok ? GR_PASS : GR_FAIL;
        t->output = ok ? gr_printf(G, "%s = %s as expected", c->name, g)
                       : gr_printf(G, "%s gives %s, expected %s", c->name, g, w);
        free(g);
        free(w);
    }
    gj_free(exp_doc);
    if (t->status == GR_PASS)
        t->score = t->max;
}

/* {====== The spec's own function ======} */

typedef struct FnCall {
    Grader *G;
    GrSub *s;
    const GrCheck *c;
    Value result;
} FnCall;

static Value run_record(Interp *I, Grader *G, GrSub *s)
{
    const GrRun *r = &s->run;
    Value outs = val_list(I, r->noutputs);
    for (int i = 0; i < r->noutputs; i++)
        val_list_push(I, AS_LIST(outs), val_cstr(I, r->outputs[i].path));
    char *dir = gr_printf(G, "%s/out", r->dir);
    char *rdir = G->ref_pinned ? gr_strdup(G, G->spec.dir) : gr_printf(G, "%s/out", G->ref.dir);
    static const char *const names[] = {"name", "status", "error", "line", "stdout", "outputs",
                                        "steps", "dir", "ref_dir", "ref_stdout"};
    Value vals[10] = {val_cstr(I, s->name), val_cstr(I, r->status),
                      r->err_msg ? val_cstr(I, r->err_msg) : val_nil(), val_num(r->err_line),
                      val_str(I, r->out_text ? r->out_text : "", r->out_len), outs,
                      val_num(r->steps), val_cstr(I, dir), val_cstr(I, rdir),
                      val_cstr(I, ref_stdout(G))};
    free(dir);
    free(rdir);
    return val_record(I, 10, names, vals);
}

static void call_fn(Interp *I, void *ud)
{
    FnCall *f = ud;
    Value rec = run_record(I, f->G, f->s);
    interp_push(I, rec);
    f->result = ev_call_value(I, f->c->fn, &rec, 1, NULL);
    interp_popn(I, 1);
}

static void t_fn(Grader *G, GrSub *s, GrTest *t, const GrCheck *c)
{
    Interp *I = G->spec_interp;
    FnCall f = {G, s, c, val_nil()};
    I->steps = 0;
    I->next_check = 0;
    if (interp_pcall(I, call_fn, &f) != 0) {
        t->status = GR_ERROR;
        t->output = gr_printf(G, "the spec's check failed: %s", I->err.msg);
        return;
    }
    Value v = f.result;
    double frac = -1;
    char *msg = NULL;
    if (v.type == VAL_BOOL)
        frac = v.as.b;
    else if (v.type == VAL_NUM && v.as.num >= 0 && v.as.num <= 1)
        frac = v.as.num;
    else if (val_is(v, OBJ_LIST) && AS_LIST(v)->len == 2 && AS_LIST(v)->items[0].type == VAL_NUM &&
             val_is(AS_LIST(v)->items[1], OBJ_STR)) {
        frac = AS_LIST(v)->items[0].as.num;
        msg = gr_strdup(G, AS_STR(AS_LIST(v)->items[1])->chars);
        if (!(frac >= 0 && frac <= 1))
            frac = -1;
    }
    if (frac < 0) {
        t->status = GR_ERROR;
        t->output = gr_printf(G, "the spec's check returned %s, not true/false, a number 0..1 "
                                 "or [fraction, message]", val_type_name(v));
        free(msg);
        return;
    }
    t->score = t->max * frac;
    t->status = frac >= 1 ? GR_PASS : GR_FAIL;
    t->output = msg ? msg : gr_printf(G, frac >= 1 ? "passed" : "%.0f%% of the points", frac * 100);
}

/* {====== A submission ======} */

static void source_line(Grader *G, GrSub *s)
{
    const GrRun *r = &s->run;
    if (!r->err_file || r->err_line <= 0 || strchr(r->err_file, '<'))
        return;
    char *p = r->err_file[0] == '/' ? gr_strdup(G, r->err_file)
                                    : gr_printf(G, "%s/in/%s", r->dir, r->err_file);
    FILE *f = fopen(p, "rb");
    free(p);
    if (!f)
        return;
    char buf[1024];
    for (int n = 1; fgets(buf, sizeof buf, f); n++)
        if (n == r->err_line) {
            buf[strcspn(buf, "\r\n")] = 0;
            s->source_line = gr_strdup(G, buf);
            break;
        }
    fclose(f);
}

static void run_test(Grader *G, GrSub *s, GrTest *t, const GrTestSpec *ts)
{
    const GrCheck *c = &ts->c;
    switch (c->kind) {
    case GK_RUNS: t_runs(G, s, t); break;
    case GK_FAILS: t_fails(G, s, t, c); break;
    case GK_SAVES: t_saves(G, s, t, c); break;
    case GK_MATCHES: t_matches(G, s, t, c); return;
    case GK_PRINTS: t_prints(G, s, t, c); return;
    case GK_COMPUTES: t_computes(G, s, t, c); return;
    case GK_FN: t_fn(G, s, t, c); return;
    }
    t->score = t->status == GR_PASS ? t->max : 0;
}

void gr_check_sub(Grader *G, GrSub *s)
{
    const GrSpec *sp = &G->spec;
    s->tests = gr_alloc(G, sizeof *s->tests * (size_t)sp->ntests);
    s->ntests = sp->ntests;
    const char *gate = NULL;
    s->score = s->max = 0;
    for (int i = 0; i < sp->ntests; i++) {
        const GrTestSpec *ts = &sp->tests[i];
        GrTest *t = &s->tests[i];
        snprintf(t->number, sizeof t->number, "%d", i + 1);
        t->name = gr_strdup(G, ts->name);
        t->max = ts->points;
        t->visibility = gr_strdup(G, ts->visibility);
        if (s->infra_error) {
            t->status = GR_ERROR;
            t->output = gr_printf(G, "not run: %s", s->note);
        } else if (gate) {
            t->status = GR_SKIP;
            t->output = gr_printf(G, "not scored: the test '%s' failed", gate);
        } else {
            run_test(G, s, t, ts);
            if (ts->gate && t->status != GR_PASS)
                gate = ts->name;
        }
        s->score += t->score;
        s->max += t->max;
    }
    if (!s->infra_error)
        source_line(G, s);
    gr_cache_free(&s->decoded);
    memo_free(s);
}
