/* gr_spec: the grading builtins, and reading a spec (a gfxlab script run
 * once in the grader's own process) into a GrSpec (see gr.h). */
#include "gr.h"

#include "builtins.h"
#include "builtins/bi_image.h"
#include "builtins/io/bi_compare.h"
#include "diag.h"
#include "resolve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The spec being read, or raise: the grading builtins mean nothing elsewhere. */
static GrSpec *spec_of(Interp *I)
{
    if (!I->grade)
        bi_error(I, "only a grading spec can call this (run it with 'gfxlab grade SPEC "
                    "SUBMISSION...')");
    return I->grade;
}

/* {====== Check values ======} */

static void check_free_data(GrCheck *c)
{
    free(c->name);
    free(c->ref_name);
    free(c->expect);
    free(c->status);
    free(c->message);
    free(c->parts);
    free(c->same);
    if (c->mask) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        rs_image_free(&ctx, c->mask);
    }
}

static void check_free(Interp *I, void *data)
{
    (void)I;
    check_free_data(data);
    free(data);
}

static const NativeKind check_kind = {"check", check_free, NULL};

/* A new check value of kind k (its strings are filled in by the caller). */
static GrCheck *new_check(Interp *I, GrKind k, Value *out)
{
    GrCheck *c = calloc(1, sizeof *c);
    if (!c)
        bi_error(I, "out of memory");
    c->kind = k;
    cmp_opts_init(&c->o);
    cmp_limits_init(&c->l);
    c->rel = 1e-9;
    c->abs = 1e-12;
    interp_hold(I, c, check_free);
    *out = val_native(I, &check_kind, c, sizeof *c);
    interp_release(I);
    return c;
}

static void need_string(Interp *I, char *s)
{
    if (!s)
        bi_error(I, "out of memory");
}

/* runs(): the run ended well. */
static Value bi_runs(Interp *I, BiArgs *a)
{
    (void)a;
    spec_of(I);
    Value v;
    new_check(I, GK_RUNS, &v);
    return v;
}

static bool known_status(const char *s)
{
    static const char *const names[] = {"ok", "syntax_error", "runtime_error", "io_error",
                                        "usage_error", "limit", "signal", NULL};
    for (int i = 0; names[i]; i++)
        if (strcmp(s, names[i]) == 0)
            return true;
    return false;
}

/* fails(status, message:, line:): the run failed the expected way. */
static Value bi_fails(Interp *I, BiArgs *a)
{
    spec_of(I);
    const char *st = bi_str(a, 0);
    if (!known_status(st) || strcmp(st, "ok") == 0)
        bi_arg_error(I, a, 0, "'%s' is not a failing status (syntax_error, runtime_error, "
                              "io_error, usage_error, limit, signal)", st);
    Value v;
    GrCheck *c = new_check(I, GK_FAILS, &v);
    need_string(I, c->status = strdup(st));
    if (a->v[1].type != VAL_NIL)
        need_string(I, c->message = strdup(bi_str(a, 1)));
    c->line = a->v[2].type == VAL_NIL ? 0 : bi_int(I, a, 2);
    return v;
}

static void output_name(Interp *I, BiArgs *a, int i)
{
    const char *n = bi_str(a, i);
    if (!n[0] || n[0] == '/' || strstr(n, ".."))
        bi_arg_error(I, a, i, "an output name is a relative path inside the output folder, "
                              "got '%s'", n);
}

/* saves(name, implicit:): the script saved this file itself. */
static Value bi_saves(Interp *I, BiArgs *a)
{
    spec_of(I);
    output_name(I, a, 0);
    Value v;
    GrCheck *c = new_check(I, GK_SAVES, &v);
    need_string(I, c->name = strdup(bi_str(a, 0)));
    c->implicit_ok = bi_bool(a, 1);
    return v;
}

/* {====== matches() ======} */

/* The list of parts at argument i, with room for them in c. */
static ObjList *parts_list(Interp *I, BiArgs *a, int i, GrCheck *c, const char *what)
{
    ObjList *l = AS_LIST(a->v[i]);
    if (l->len < 1 || l->len > 64)
        bi_arg_error(I, a, i, "give 1 to 64 %s, got %d", what, l->len);
    c->parts = calloc((size_t)l->len, sizeof *c->parts);
    if (!c->parts)
        bi_error(I, "out of memory");
    return l;
}

static void parts_region(Interp *I, BiArgs *a, int i, GrCheck *c)
{
    ObjList *l = parts_list(I, a, i, c, "regions");
    for (int k = 0; k < l->len; k++) {
        Value r = l->items[k];
        ObjList *q = r.type == VAL_OBJ && r.as.obj->type == OBJ_LIST ? AS_LIST(r) : NULL;
        bool ok = q && q->len == 4;
        for (int j = 0; ok && j < 4; j++)
            ok = q->items[j].type == VAL_NUM && fabs(q->items[j].as.num) < 1e9 &&
                 (j < 2 || q->items[j].as.num >= 1);
        if (!ok)
            bi_arg_error(I, a, i, "region %d is not [x, y, w, h] with w and h >= 1", k + 1);
        GrPart *p = &c->parts[k];
        for (int j = 0; j < 4; j++)
            p->region[j] = (int)floor(q->items[j].as.num);
        snprintf(p->label, sizeof p->label, "region %dx%d at (%d, %d)", p->region[2],
                 p->region[3], p->region[0], p->region[1]);
    }
    c->nparts = l->len;
}

static void parts_color(Interp *I, BiArgs *a, int i, GrCheck *c)
{
    ObjList *l = parts_list(I, a, i, c, "colours");
    for (int k = 0; k < l->len; k++) {
        if (l->items[k].type != VAL_COLOR)
            bi_arg_error(I, a, i, "item %d is not a colour", k + 1);
        Color col = l->items[k].as.color;
        GrPart *p = &c->parts[k];
        p->is_color = true;
        p->color[0] = col.r, p->color[1] = col.g, p->color[2] = col.b, p->color[3] = col.a;
        StrBuf b;
        sb_init(&b);
        val_format_brief(I, &b, l->items[k], 200);
        snprintf(p->label, sizeof p->label, "colour %s", b.s ? b.s : "?");
        sb_free(&b);
    }
    c->nparts = l->len;
}

enum { M_NAME = 0, M_OPTS = 1, M_REF = M_OPTS + BI_COMPARE_NOPTS, M_REGIONS, M_COLORS, M_IMPLICIT };

/* matches(name, options..., ref:, regions:, colors:, implicit:): an image
 * or GIF output matches the reference's under compare()'s options. */
static Value bi_matches(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    output_name(I, a, M_NAME);
    if (!sp->ref_script && sp->nref_images == 0)
        bi_error(I, "name the reference first: reference(\"solution.gfx\") or "
                    "reference(images: [...])");
    Value v;
    GrCheck *c = new_check(I, GK_MATCHES, &v);
    bi_compare_args(I, a, M_OPTS, &c->o, &c->l);
    if (c->o.mask) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        if (!(c->mask = rs_image_clone(&ctx, c->o.mask)))
            bi_error(I, "out of memory");
        c->o.mask = c->mask;
    }
    need_string(I, c->name = strdup(bi_str(a, M_NAME)));
    if (a->v[M_REF].type != VAL_NIL)
        need_string(I, c->ref_name = strdup(bi_str(a, M_REF)));
    if (a->v[M_REGIONS].type != VAL_NIL && a->v[M_COLORS].type != VAL_NIL)
        bi_error(I, "give regions: or colors:, not both");
    if (a->v[M_REGIONS].type != VAL_NIL)
        parts_region(I, a, M_REGIONS, c);
    if (a->v[M_COLORS].type != VAL_NIL)
        parts_color(I, a, M_COLORS, c);
    c->implicit_ok = bi_bool(a, M_IMPLICIT);
    return v;
}

/* {====== prints() and computes() ======} */

static Value bi_prints(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    static const char *const modes[] = {"exact", "lines", "regex", "number", NULL};
    const char *m = bi_str(a, 1);
    int mode = -1;
    for (int i = 0; modes[i]; i++)
        if (strcmp(m, modes[i]) == 0)
            mode = i;
    if (mode < 0)
        bi_arg_error(I, a, 1, "mode must be exact, lines, regex or number, got '%s'", m);
    if (a->v[0].type == VAL_NIL && (mode == GP_REGEX || (!sp->ref_script && !sp->ref_stdout)))
        bi_arg_error(I, a, 0, mode == GP_REGEX ? "regex mode needs the pattern"
                                               : "give the expected text, or name a reference "
                                                 "first (reference(...))");
    double rel = bi_num(a, 2), ab = bi_num(a, 3);
    if (!(rel >= 0) || !(ab >= 0))
        bi_error(I, "tolerances must be >= 0");
    Value v;
    GrCheck *c = new_check(I, GK_PRINTS, &v);
    c->mode = (GrPrintMode)mode;
    if (a->v[0].type != VAL_NIL)
        need_string(I, c->expect = strdup(bi_str(a, 0)));
    c->rel = rel, c->abs = ab;
    c->per_line = bi_bool(a, 4);
    if (mode == GP_REGEX) {
        char *why = NULL;
        double ok = gr_text_score(sp->G, GP_REGEX, c->expect, "", 0, 0, false, &why);
        (void)ok;
        if (why && strncmp(why, "bad regular expression", 22) == 0) {
            char msg[300];
            snprintf(msg, sizeof msg, "%s", why);
            free(why);
            bi_arg_error(I, a, 0, "%s", msg);
        }
        free(why);
    }
    return v;
}

static Value bi_computes(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    const char *e = bi_str(a, 0);
    if (!e[0] || strchr(e, '\n'))
        bi_arg_error(I, a, 0, "the expression must be one line of code");
    if (!a->given[1] && !sp->ref_script)
        bi_error(I, "give the expected value, or name a reference script first");
    if (sp->nprobes >= 16)
        bi_error(I, "at most 16 computes() tests");
    Value v;
    GrCheck *c = new_check(I, GK_COMPUTES, &v);
    need_string(I, c->name = strdup(e));
    if (a->given[1]) {
        char *buf = NULL;
        size_t n = 0;
        FILE *m = gr_memstream(sp->G, &buf, &n);
        gr_value_json(I, m, a->v[1], 0);
        fclose(m);
        c->expect = buf;
    }
    c->rel = bi_num(a, 2), c->abs = bi_num(a, 3);
    if (!(c->rel >= 0) || !(c->abs >= 0))
        bi_error(I, "tolerances must be >= 0");
    return v;
}

/* {====== test() and the declarations ======} */

static void copy_check(GrSpec *sp, GrCheck *to, const GrCheck *c)
{
    Grader *G = sp->G;
    *to = *c;
    to->name = gr_strdup(G, c->name);
    to->ref_name = gr_strdup(G, c->ref_name);
    to->expect = gr_strdup(G, c->expect);
    to->status = gr_strdup(G, c->status);
    to->message = gr_strdup(G, c->message);
    to->same = NULL;
    if (c->nparts) {
        to->parts = gr_alloc(G, sizeof *to->parts * (size_t)c->nparts);
        memcpy(to->parts, c->parts, sizeof *to->parts * (size_t)c->nparts);
    }
    if (c->mask) {
        RsCtx ctx;
        rs_ctx_init(&ctx);
        if (!(to->mask = rs_image_clone(&ctx, c->mask)))
            gr_oom(G);
        to->o.mask = to->mask;
    }
}

static bool is_visibility(const char *s)
{
    return strcmp(s, "visible") == 0 || strcmp(s, "hidden") == 0 ||
           strcmp(s, "after_due_date") == 0 || strcmp(s, "after_published") == 0;
}

/* Keep a function check reachable for the collector: a global list. */
static void keep_value(Interp *I, Value fn)
{
    int g = rv_global(I, "__grade_checks");
    if (I->globals[g].value.type != VAL_OBJ)
        I->globals[g].value = val_list(I, 4);
    val_list_push(I, AS_LIST(I->globals[g].value), fn);
}

static Value bi_test(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    const char *name = bi_str(a, 0);
    double points = bi_num(a, 1);
    if (!name[0])
        bi_arg_error(I, a, 0, "a test needs a name");
    if (!(points >= 0 && points <= 1e6))
        bi_arg_error(I, a, 1, "points must be between 0 and 1000000, got %g", points);
    const char *vis = bi_str(a, 4);
    if (!is_visibility(vis))
        bi_arg_error(I, a, 4, "visibility must be visible, hidden, after_due_date or "
                              "after_published, got '%s'", vis);
    for (int i = 0; i < sp->ntests; i++)
        if (strcmp(sp->tests[i].name, name) == 0)
            bi_arg_error(I, a, 0, "there is a test called '%s' already", name);
    GrCheck fnc;
    const GrCheck *c = val_native_data(a->v[2], &check_kind);
    if (!c) {
        if (val_is(a->v[2], OBJ_NATIVE))
            bi_arg_error(I, a, 2, "a check (runs(), matches(...), ...) or a function expected, "
                                  "got %s", val_type_name(a->v[2]));
        memset(&fnc, 0, sizeof fnc);
        fnc.kind = GK_FN;
        fnc.fn = a->v[2];
        keep_value(I, a->v[2]);
        c = &fnc;
    }
    Grader *G = sp->G;
    sp->tests = gr_realloc(G, sp->tests, sizeof *sp->tests * (size_t)(sp->ntests + 1));
    GrTestSpec *t = &sp->tests[sp->ntests++];
    memset(t, 0, sizeof *t);
    t->name = gr_strdup(G, name);
    t->points = points;
    t->gate = bi_bool(a, 3);
    t->visibility = gr_strdup(G, vis);
    copy_check(sp, &t->c, c);
    if (c->kind == GK_COMPUTES) {
        sp->probes = gr_realloc(G, sp->probes, sizeof *sp->probes * (size_t)(sp->nprobes + 1));
        sp->probes[sp->nprobes++] = gr_strdup(G, c->name);
    }
    return val_nil();
}

/* A file named by the spec: relative to its folder, and it must exist. */
static char *spec_file(Interp *I, const char *p, const Ast *at)
{
    GrSpec *sp = spec_of(I);
    if (!p[0])
        interp_raise(I, 70, at, "%s: the file name is empty", I->cur_bi->name);
    char *full = p[0] == '/' ? gr_strdup(sp->G, p) : gr_printf(sp->G, "%s%s%s", sp->dir,
                                                                 sp->dir[0] ? "/" : "", p);
    FILE *f = fopen(full, "rb");
    if (!f) {
        free(full);
        interp_raise(I, 74, at, "%s: cannot open '%s' (paths are relative to the spec's folder)",
                     I->cur_bi->name, p);
    }
    fclose(f);
    return full;
}

static void add_image(Interp *I, BiArgs *a, GrSpec *sp, Value item)
{
    if (!val_is(item, OBJ_STR))
        bi_arg_error(I, a, 1, "a list of file names expected");
    sp->ref_images = gr_realloc(sp->G, sp->ref_images,
                                sizeof *sp->ref_images * (size_t)(sp->nref_images + 1));
    sp->ref_images[sp->nref_images++] = spec_file(I, AS_STR(item)->chars, a->node[1]);
}

/* reference(script, images:, stdout:): the model solution (a script run
 * like the submissions) or pinned outputs. */
static Value bi_reference(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    if (sp->ref_script || sp->nref_images || sp->ref_stdout)
        bi_error(I, "the reference is named already");
    if (a->v[0].type == VAL_NIL && a->v[1].type == VAL_NIL && a->v[2].type == VAL_NIL)
        bi_error(I, "give a script, or images: and stdout:");
    if (a->v[0].type != VAL_NIL && (a->v[1].type != VAL_NIL || a->v[2].type != VAL_NIL))
        bi_error(I, "give a script, or pinned images: and stdout:, not both");
    if (a->v[0].type != VAL_NIL)
        sp->ref_script = spec_file(I, bi_str(a, 0), a->node[0]);
    if (a->v[1].type != VAL_NIL) {
        ObjList *l = AS_LIST(a->v[1]);
        for (int i = 0; i < l->len; i++)
            add_image(I, a, sp, l->items[i]);
    }
    if (a->v[2].type != VAL_NIL)
        sp->ref_stdout = spec_file(I, bi_str(a, 2), a->node[2]);
    return val_nil();
}

static Value bi_submission(Interp *I, BiArgs *a)
{
    GrSpec *sp = spec_of(I);
    const char *n = bi_str(a, 0);
    if (!n[0] || strchr(n, '/'))
        bi_arg_error(I, a, 0, "a file name without folders expected, got '%s'", n);
    free(sp->main_name);
    sp->main_name = gr_strdup(sp->G, n);
    return val_nil();
}

static void add_input(Interp *I, BiArgs *a, int i, Value item)
{
    GrSpec *sp = spec_of(I);
    if (!val_is(item, OBJ_STR))
        bi_arg_error(I, a, i, "file names expected, got %s", val_type_name(item));
    const char *p = AS_STR(item)->chars;
    if (p[0] == '/' || strstr(p, ".."))
        bi_arg_error(I, a, i, "inputs are relative to the spec's folder, got '%s'", p);
    sp->inputs = gr_realloc(sp->G, sp->inputs, sizeof *sp->inputs * (size_t)(sp->ninputs + 1));
    free(spec_file(I, p, a->call));   /* it must exist */
    sp->inputs[sp->ninputs++] = gr_strdup(sp->G, p);
}

/* inputs(files...): files beside the spec copied into every run's folder. */
static Value bi_inputs(Interp *I, BiArgs *a)
{
    Value all[64];
    int n = 0;
    all[n++] = a->v[0];
    for (int i = 0; i < a->nrest && n < 64; i++)
        all[n++] = a->rest[i];
    for (int i = 0; i < n; i++) {
        if (val_is(all[i], OBJ_LIST)) {
            ObjList *l = AS_LIST(all[i]);
            for (int k = 0; k < l->len; k++)
                add_input(I, a, 0, l->items[k]);
        } else {
            add_input(I, a, 0, all[i]);
        }
    }
    return val_nil();
}

static double limit_value(Interp *I, BiArgs *a, int i, double lo, double hi, double cur)
{
    if (a->v[i].type == VAL_NIL)
        return cur;
    double d = bi_num(a, i);
    if (!(d >= lo && d <= hi))
        bi_arg_error(I, a, i, "must be between %g and %g, got %g", lo, hi, d);
    return d;
}

/* limits(cpu:, steps:, ...): what each run may use. */
static Value bi_limits(Interp *I, BiArgs *a)
{
    GrLimits *l = &spec_of(I)->lim;
    l->cpu = limit_value(I, a, 0, 0.01, 3600, l->cpu);
    l->steps = limit_value(I, a, 1, 1, 1e15, l->steps);
    l->memory_mib = limit_value(I, a, 2, 1, 1 << 20, l->memory_mib);
    l->depth = (int)limit_value(I, a, 3, 1, GFX_MAX_DEPTH, l->depth);
    l->side = (int)limit_value(I, a, 4, 1, RS_MAX_SIDE, l->side);
    l->pixels_mib = limit_value(I, a, 5, 1, 256, l->pixels_mib);
    l->stdout_bytes = limit_value(I, a, 6, 0, 1 << 30, l->stdout_bytes);
    l->files = (int)limit_value(I, a, 7, 0, 1000000, l->files);
    l->file_mib = limit_value(I, a, 8, 0.001, 1 << 20, l->file_mib);
    return val_nil();
}

const Builtin bi_grade_table[] = {
    {"reference", bi_reference, "script:str?, images:list?, stdout:str?",
     "Grading specs: the model solution, a script run like the submissions, or pinned "
     "reference files (images: and stdout:), relative to the spec's folder."},
    {"submission", bi_submission, "name:str",
     "Grading specs: the file name of the script a submission folder must hold (default: "
     "its only .gfx, .c or .cpp file)."},
    {"inputs", bi_inputs, "files:str|list, ...",
     "Grading specs: files beside the spec copied into the folder of every run."},
    {"limits", bi_limits,
     "cpu:num?, steps:num?, memory:num?, depth:int?, side:int?, pixels:num?, stdout:num?, "
     "files:int?, file_mib:num?",
     "Grading specs: what each run may use (CPU seconds, steps, MiB of memory, call depth, "
     "canvas side, MiB of pixels, bytes of printed output, output files, MiB of them)."},
    {"test", bi_test,
     "name:str, points:num, check:native|fn, gate:bool=false, visibility:str=\"visible\"",
     "Grading specs: a test worth points (a failed gate scores every later test 0); check "
     "is runs(), fails(), saves(), matches(), prints(), computes() or a function of the run."},
    {"runs", bi_runs, "", "Grading specs: the check that the run ended well."},
    {"fails", bi_fails, "status:str=\"runtime_error\", message:str?, line:int?",
     "Grading specs: the check that the run failed the expected way (status, text in the "
     "message, line)."},
    {"saves", bi_saves, "name:str, implicit:bool=false",
     "Grading specs: the check that the script saved this output itself (implicit: true lets "
     "the NAME.png of a script that saved nothing count)."},
    {"matches", bi_matches,
     "name:str, " BI_COMPARE_OPTS ", ref:str?, regions:list?, colors:list?, "
     "implicit:bool=false",
     "Grading specs: the check that an image or GIF output matches the reference's under "
     "compare()'s options; regions: or colors: share the points among parts."},
    {"prints", bi_prints,
     "expect:str?, mode:str=\"lines\", rel:num=1e-9, abs:num=1e-12, per_line:bool=false",
     "Grading specs: the check that printed output matches the reference's (or expect): "
     "exact, lines, regex, or number (within rel/abs); per_line: partial credit."},
    {"computes", bi_computes, "expr:str, expected:any?, rel:num=1e-9, abs:num=1e-12",
     "Grading specs: the check that evaluating expr after the submission ran gives the "
     "expected value (default: the reference's), numbers within rel/abs."},
    {NULL, NULL, NULL, NULL},
};

/* {====== Reading a spec ======} */

static void limits_init(GrLimits *l)
{
    l->cpu = 10;
    l->steps = 1e8;
    l->memory_mib = 256;
    l->depth = 1000;
    l->side = 0;
    l->pixels_mib = 0;
    l->stdout_bytes = 1 << 20;
    l->files = 100;
    l->file_mib = 64;
}

int gr_spec_load(Grader *G, const char *path)
{
    GrSpec *sp = &G->spec;
    memset(sp, 0, sizeof *sp);
    sp->G = G;
    limits_init(&sp->lim);
    sp->path = gr_strdup(G, path);
    const char *slash = strrchr(path, '/');
    sp->dir = slash == path ? gr_strdup(G, "/")
            : slash         ? gr_strndup(G, path, (size_t)(slash - path))
                            : gr_strdup(G, "");
    size_t len;
    char *text = gr_read_file(G, path, 16 << 20, &len);
    if (!text) {
        fprintf(stderr, "gfxlab grade: cannot read the spec '%s'\n", path);
        return 74;
    }
    Interp *I = interp_new(NULL);
    if (!I) {
        free(text);
        gr_oom(G);
    }
    G->spec_interp = I;
    free(I->script_dir);
    I->script_dir = gr_strdup(G, sp->dir);
    free(I->out_dir);
    I->out_dir = gr_printf(G, "%s/spec-out", G->work);
    if (interp_set_files(I, I->out_dir, I->script_dir, false) != 0) {
        free(text);
        gr_oom(G);
    }
    I->grade = sp;
    int rc = interp_run(I, path, text, len, false);
    free(text);
    fflush(I->out);
    if (rc) {
        diag_print(stderr, &I->err);
        return rc;
    }
    I->grade = NULL;
    if (sp->ntests == 0) {
        fprintf(stderr, "%s: error: the spec defines no test (test(\"name\", points, check))\n",
                path);
        return 65;
    }
    return 0;
}

void gr_spec_free(Grader *G)
{
    GrSpec *sp = &G->spec;
    for (int i = 0; i < sp->ntests; i++) {
        check_free_data(&sp->tests[i].c);
        free(sp->tests[i].name);
        free(sp->tests[i].visibility);
    }
    free(sp->tests);
    for (int i = 0; i < sp->nref_images; i++)
        free(sp->ref_images[i]);
    free(sp->ref_images);
    for (int i = 0; i < sp->ninputs; i++)
        free(sp->inputs[i]);
    free(sp->inputs);
    for (int i = 0; i < sp->nprobes; i++)
        free(sp->probes[i]);
    free(sp->probes);
    free(sp->ref_script);
    free(sp->ref_stdout);
    free(sp->main_name);
    free(sp->path);
    free(sp->dir);
    if (G->spec_interp)
        interp_free(G->spec_interp);
    G->spec_interp = NULL;
}
