/* interp: state, error boundary, allocation funnel, GC and limits. */
#include "interp.h"

#include "builtins.h"
#include "eval.h"
#include "lint.h"
#include "parse.h"
#include "resolve.h"
#include "xmath.h"
#include "core/where.h"

#include <limits.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

/* {====== Memory ======} */

void *interp_alloc(Interp *I, void *p, size_t osize, size_t nsize)
{
    if (nsize == 0) {
        free(p);
        I->mem_used -= osize;
        return NULL;
    }
    I->alloc_count++;
    if (I->fail_at && I->alloc_count == I->fail_at)
        return NULL;
    if (nsize > osize && nsize - osize > I->lim.max_memory - I->mem_used) {
        I->mem_refused = true;
        return NULL;
    }
    void *q = realloc(p, nsize);
    if (!q)
        return NULL;
    I->mem_used = I->mem_used - osize + nsize;
    if (I->mem_used > I->mem_peak)
        I->mem_peak = I->mem_used;
    return q;
}

_Noreturn void interp_memory_limit(Interp *I)
{
    interp_limit(I, RS_LIMIT_MEMORY, NULL, "out of memory: the script needs more than the %zu "
                 "MiB limit (raise it with --max-memory)", I->lim.max_memory >> 20);
}

_Noreturn static void out_of_memory(Interp *I, size_t n)
{
    if (I->mem_used + n > I->lim.max_memory)
        interp_memory_limit(I);
    interp_raise(I, 70, NULL, "out of memory");
}

void *gfx_realloc(Interp *I, void *p, size_t osize, size_t nsize)
{
    void *q = interp_alloc(I, p, osize, nsize);
    if (!q && nsize)
        out_of_memory(I, nsize);
    return q;
}

void *gfx_alloc(Interp *I, size_t n)
{
    return gfx_realloc(I, NULL, 0, n ? n : 1);
}

void gfx_free(Interp *I, void *p, size_t n)
{
    if (p)
        interp_alloc(I, p, n, 0);
}

Obj *gfx_new_obj(Interp *I, ObjType t, size_t n)
{
    Obj *o = gfx_alloc(I, n);
    o->type = (uint8_t)t;
    o->marked = 0;
    o->walk = 0;
    o->size = n;
    o->next = I->objects;
    I->objects = o;
    I->gc_bytes += n;
    return o;
}

/* The runtime's allocator hook: the same funnel and limit. */
static void *rs_alloc_hook(void *ud, void *p, size_t osize, size_t nsize)
{
    return interp_alloc(ud, p, osize, nsize);
}

/* {====== GC ======}
 * Marking is iterative: a marked object whose children are still to be
 * marked waits on the gray stack, so a list nested millions deep marks
 * without growing the C stack. The gray stack grows through the funnel but
 * never raises: when it cannot grow, the object stays marked but unscanned,
 * and the heap is scanned again for such objects until none is left. A
 * collection therefore never fails. */

static bool has_children(const Obj *o)
{
    return o->type == OBJ_LIST || o->type == OBJ_TUPLE || o->type == OBJ_NATIVE;
}

static void mark_obj(Interp *I, Obj *o)
{
    if (o->marked)
        return;
    o->marked = 1;
    if (!has_children(o))
        return;
    if (I->ngray == I->cap_gray) {
        size_t ncap = I->cap_gray ? I->cap_gray * 2 : 1024;
        Obj **g = interp_alloc(I, I->gray, sizeof(Obj *) * I->cap_gray, sizeof(Obj *) * ncap);
        if (!g) {
            I->gray_overflow = true;
            return;
        }
        I->gray = g;
        I->cap_gray = ncap;
    }
    I->gray[I->ngray++] = o;
}

static void mark_value(Interp *I, Value v)
{
    if (v.type == VAL_OBJ)
        mark_obj(I, v.as.obj);
}

static void mark_values(Interp *I, const Value *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        mark_value(I, v[i]);
}

/* Mark the children of a marked object. */
static void scan_obj(Interp *I, Obj *o)
{
    switch (o->type) {
    case OBJ_LIST: mark_values(I, ((ObjList *)o)->items, (size_t)((ObjList *)o)->len); break;
    case OBJ_TUPLE: mark_values(I, ((ObjTuple *)o)->items, (size_t)((ObjTuple *)o)->len); break;
    case OBJ_NATIVE:
        if (((ObjNative *)o)->kind->mark)
            ((ObjNative *)o)->kind->mark(I, ((ObjNative *)o)->data);
        break;
    default: break;
    }
}

static void drain_gray(Interp *I)
{
    while (I->ngray)
        scan_obj(I, I->gray[--I->ngray]);
}

/* Mark everything reachable from the roots already marked. */
static void propagate_marks(Interp *I)
{
    drain_gray(I);
    while (I->gray_overflow) {
        I->gray_overflow = false;
        for (Obj *o = I->objects; o; o = o->next)
            if (o->marked && has_children(o)) {
                scan_obj(I, o);
                drain_gray(I);
            }
    }
}

/* Let native kinds mark the values they hold. */
void interp_mark(Interp *I, Value v)
{
    mark_value(I, v);
}

static void free_obj(Interp *I, Obj *o)
{
    if (o->type == OBJ_LIST)
        gfx_free(I, ((ObjList *)o)->items, sizeof(Value) * (size_t)((ObjList *)o)->cap);
    if (o->type == OBJ_NATIVE && ((ObjNative *)o)->kind->free)
        ((ObjNative *)o)->kind->free(I, ((ObjNative *)o)->data);
    size_t size = o->type == OBJ_NATIVE ? sizeof(ObjNative) : o->size;
    gfx_free(I, o, size);
}

void interp_gc(Interp *I)
{
    mark_values(I, I->stack, I->sp);
    for (int i = 0; i < I->nglobals; i++)
        mark_value(I, I->globals[i].value);
    mark_value(I, I->ret);
    bi_domains_mark(I);
    propagate_marks(I);
    size_t live = 0;
    Obj **link = &I->objects;
    while (*link) {
        Obj *o = *link;
        if (o->marked) {
            o->marked = 0;
            live += o->size;
            link = &o->next;
        } else {
            *link = o->next;
            free_obj(I, o);
        }
    }
    I->gc_bytes = 0;
    I->gc_threshold = live * 2 > ((size_t)4 << 20) ? live * 2 : ((size_t)4 << 20);
}

/* {====== Value stack ======} */

void interp_reserve(Interp *I, size_t n)
{
    if (I->sp + n <= I->cap)
        return;
    size_t ncap = I->cap ? I->cap : 256;
    while (ncap < I->sp + n)
        ncap *= 2;
    if (ncap > ((size_t)1 << 24))
        interp_raise(I, 70, NULL, "stack overflow: too many values on the stack");
    I->stack = gfx_realloc(I, I->stack, sizeof(Value) * I->cap, sizeof(Value) * ncap);
    I->cap = ncap;
}

void interp_push(Interp *I, Value v)
{
    if (I->sp == I->cap)
        interp_reserve(I, 1);
    I->stack[I->sp++] = v;
}

/* {====== Errors ======} */

int interp_pcall(Interp *I, void (*fn)(Interp *, void *), void *ud)
{
    ErrJmp j;
    j.prev = I->jmp;
    size_t sp = I->sp, fp = I->fp;
    int depth = I->depth, ngstack = I->ngstack;
    CallFrame *calls = I->calls;
    const Source *src = I->cur_src;
    struct EvXfScope *xf_scope = I->xf_scope;
    I->jmp = &j;
    if (setjmp(j.buf) == 0) {
        fn(I, ud);
        I->jmp = j.prev;
        return 0;
    }
    I->jmp = j.prev;
    val_walk_abort(I);
    if (I->held) {
        I->held_free(I, I->held);
        I->held = NULL;
    }
    I->sp = sp;
    I->fp = fp;
    I->depth = depth;
    I->calls = calls;
    I->cur_src = src;
    I->xf_scope = xf_scope;
    I->cur_call = NULL;
    I->cur_bi = NULL;
    I->pending = 0;
    if (I->ngstack > ngstack) {
        I->gs = I->gstack[ngstack];
        I->ngstack = ngstack;
    }
    I->rs.stopped = 0;
    I->rs.limit = RS_LIMIT_NONE;
    I->mem_refused = false;
    return I->err.code ? I->err.code : 70;
}

static bool same_frame(const TraceFrame *a, const TraceFrame *b)
{
    return a->fn == b->fn && a->src == b->src && a->loc.first_line == b->loc.first_line &&
           a->loc.first_column == b->loc.first_column;
}

/* Innermost frames first; runs of identical frames (deep recursion) are
 * folded into one entry with a repeat count. */
static void capture_trace(Interp *I)
{
    ErrorInfo *e = &I->err;
    e->ntrace = 0;
    e->trace_total = 0;
    int covered = 0, total = 0;
    for (const CallFrame *c = I->calls; c; c = c->prev, total++) {
        TraceFrame f = {c->fn, c->src, c->call ? c->call->loc : (SrcLoc){0, 0, 0, 0}, 1};
        TraceFrame *last = e->ntrace ? &e->trace[e->ntrace - 1] : NULL;
        if (last && same_frame(last, &f)) {
            last->repeat++;
            covered++;
        } else if (e->ntrace < 8) {
            e->trace[e->ntrace++] = f;
            covered++;
        }
    }
    e->trace_total = total - covered;
}

_Noreturn static void raise_full(Interp *I, int code, const Source *src, SrcLoc loc,
                                 const char *msg, RsLimit limit)
{
    I->err.code = code;
    I->err.src = src;
    I->err.loc = loc;
    snprintf(I->err.msg, sizeof I->err.msg, "%s", msg);
    capture_trace(I);
    I->err.limit = limit;
    I->err.limit_value = interp_limit_value(I, limit);
    if (!I->jmp)
        abort(); /* a raise outside interp_pcall is a bug in the interpreter */
    longjmp(I->jmp->buf, 1);
}

void interp_raise_loc(Interp *I, int code, const Source *src, SrcLoc loc, const char *msg)
{
    raise_full(I, code, src, loc, msg, RS_LIMIT_NONE);
}

_Noreturn static void raise_v(Interp *I, int code, const Ast *at, RsLimit limit,
                              const char *fmt, va_list ap)
{
    char msg[512];
    vsnprintf(msg, sizeof msg, fmt, ap);
    if (!at)
        at = I->cur_call ? I->cur_call : I->cur_stmt;
    SrcLoc loc = at ? at->loc : (SrcLoc){0, 0, 0, 0};
    raise_full(I, code, at ? I->cur_src : NULL, loc, msg, limit);
}

void interp_raise(Interp *I, int code, const Ast *at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    raise_v(I, code, at, RS_LIMIT_NONE, fmt, ap);
}

void interp_limit(Interp *I, RsLimit which, const Ast *at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    raise_v(I, 70, at, which, fmt, ap);
}

/* {====== Limits ======} */

double interp_now(void)
{
    return rs_clock_wall();
}

double interp_limit_value(const Interp *I, RsLimit which)
{
    const Limits *l = &I->lim;
    switch (which) {
    case RS_LIMIT_CPU: return l->max_cpu;
    case RS_LIMIT_WALL: return l->max_seconds;
    case RS_LIMIT_STEPS: return (double)l->max_steps;
    case RS_LIMIT_MEMORY: return (double)l->max_memory;
    case RS_LIMIT_DEPTH: return l->max_depth;
    case RS_LIMIT_SIDE: return l->max_side;
    case RS_LIMIT_PIXELS: return (double)l->max_pixel_bytes;
    case RS_LIMIT_STDOUT: return (double)l->max_stdout;
    case RS_LIMIT_FILES: return (double)l->max_files;
    case RS_LIMIT_BYTES: return (double)l->max_file_bytes;
    case RS_LIMIT_STRING: return (double)l->max_string;
    case RS_LIMIT_LIST: return l->max_list;
    case RS_LIMIT_LAYERS: return GFX_MAX_LAYERS;
    case RS_LIMIT_FRAMES: return GFX_MAX_FRAMES;
    default: return 0;
    }
}

/* The runtime stopped the run: raise the limit it reached, worded with the
 * option that raises it. */
_Noreturn static void raise_stop(Interp *I)
{
    const RsCtx *c = &I->rs;
    switch (c->limit) {
    case RS_LIMIT_STEPS:
        interp_limit(I, c->limit, NULL, "step limit of %llu reached (raise it with --max-steps)",
                     (unsigned long long)I->lim.max_steps);
    case RS_LIMIT_WALL:
        interp_limit(I, c->limit, NULL, "wall time limit of %g second%s reached (raise it with "
                     "--max-time)", I->lim.max_seconds, I->lim.max_seconds == 1 ? "" : "s");
    case RS_LIMIT_CPU:
        interp_limit(I, c->limit, NULL, "CPU time limit of %g second%s reached (raise it with "
                     "--max-cpu)", I->lim.max_cpu, I->lim.max_cpu == 1 ? "" : "s");
    case RS_LIMIT_NONE: /* stopped by the hook, or out of memory part way (a canvas) */
        if (I->mem_refused && strstr(c->err, "out of memory"))
            interp_memory_limit(I);
        interp_raise(I, 70, NULL, "%s", c->err[0] ? c->err : "stopped");
    default: /* a limit the runtime words itself (output files, ...) */
        interp_limit(I, c->limit, NULL, "%s%s%s", I->cur_bi ? I->cur_bi->name : "",
                     I->cur_bi ? ": " : "", c->err);
    }
}

void interp_rs_fail(Interp *I, int rc)
{
    if (rc == RS_STOP || I->rs.stopped)
        raise_stop(I);
    if (I->rs.limit) /* a fixed limit (layers, ...): the run could go on, the script not */
        interp_limit(I, I->rs.limit, NULL, "%s%s%s", I->cur_bi ? I->cur_bi->name : "",
                     I->cur_bi ? ": " : "", I->rs.err);
    if (I->mem_refused && strstr(I->rs.err, "out of memory"))
        interp_memory_limit(I);
    if (I->cur_bi)
        interp_raise(I, 70, NULL, "%s: %s", I->cur_bi->name, I->rs.err);
    interp_raise(I, 70, NULL, "%s", I->rs.err);
}

void interp_steps(Interp *I, uint64_t n)
{
    I->steps += n;
    if (rs_check(&I->rs) != RS_OK)
        raise_stop(I);
    uint64_t next = I->steps + 65536;
    I->next_check = next < I->lim.max_steps ? next : I->lim.max_steps;
}

void interp_poll(Interp *I)
{
    if (rs_poll(&I->rs) != RS_OK)
        raise_stop(I);
}

/* {====== Life cycle ======} */

void interp_limits_in_force(const Limits *given, Limits *out)
{
    Limits l = given ? *given : (Limits){0};
    if (!l.max_steps)
        l.max_steps = GFX_DEFAULT_STEPS;
    if (l.max_depth <= 0)
        l.max_depth = GFX_DEFAULT_DEPTH;
    if (l.max_depth > GFX_MAX_DEPTH)
        l.max_depth = GFX_MAX_DEPTH;
    if (!l.max_memory)
        l.max_memory = GFX_DEFAULT_MEMORY;
    if (l.max_side <= 0 || l.max_side > RS_MAX_SIDE)
        l.max_side = RS_MAX_SIDE;
    if (!l.max_pixel_bytes || l.max_pixel_bytes > RS_MAX_BYTES)
        l.max_pixel_bytes = RS_MAX_BYTES;
    if (!l.max_string || l.max_string > GFX_MAX_STRING)
        l.max_string = GFX_MAX_STRING;
    if (l.max_list <= 0 || l.max_list > GFX_MAX_LIST)
        l.max_list = GFX_MAX_LIST;
    *out = l;
}

static void set_limits(Interp *I, const Limits *lim)
{
    Limits l;
    interp_limits_in_force(lim, &l);
    I->lim = l;
    I->next_check = 65536 < l.max_steps ? 65536 : l.max_steps;
    I->rs.steps = &I->steps;
    I->rs.max_steps = l.max_steps;
    I->rs.max_wall = l.max_seconds > 0 ? l.max_seconds : 0;
    I->rs.max_cpu = l.max_cpu > 0 ? l.max_cpu : 0;
    I->rs.wall_start = rs_clock_wall();
}

static void identity(double *m, int n)
{
    for (int i = 0; i < n * n; i++)
        m[i] = (i % (n + 1)) == 0 ? 1 : 0;
}

static void gstate_init(GState *gs, int w, int h)
{
    memset(gs, 0, sizeof *gs);
    bgi_state_init(&gs->bgi, w, h);
    identity(gs->xf, 3);
    identity(gs->xf3, 4);
    Color white = {255, 255, 255, 255, 15};
    gs->solid_fill = white;
    gs->solid_edge = white;
    gs->font_name = "sans";
    static const uint8_t white4[4] = {255, 255, 255, 255};
    txt_style_init(&gs->text, NULL, 16, rs_paint_rgba(white4, RS_OP_COPY));
}

void interp_reset_state(Interp *I)
{
    gstate_init(&I->gs, I->doc_w, I->doc_h);
    I->ngstack = 0;
}

Interp *interp_new(const Limits *lim)
{
    Interp *I = calloc(1, sizeof *I);
    if (!I)
        return NULL;
    rs_ctx_init(&I->rs);
    set_limits(I, lim);
    I->gc_threshold = (size_t)4 << 20;
    I->out = stdout;
    I->out_dir = strdup("");
    I->script_dir = strdup("");
    I->rs.alloc = rs_alloc_hook;
    I->rs.alloc_ud = I;
    I->doc_w = 640;
    I->doc_h = 480;
    xm_seed(I->rng, 0);
    gstate_init(&I->gs, I->doc_w, I->doc_h);
    I->ret = val_nil();
    /* a stack from the start: &I->stack[sp] is then always a valid address */
    I->stack = interp_alloc(I, NULL, 0, sizeof(Value) * 256);
    I->cap = I->stack ? 256 : 0;
    bi_registry_init(I);
    if (!I->stack || !I->out_dir || !I->script_dir || interp_set_files(I, "", "", false) != 0 ||
        !I->reg || bi_domains_init(I) != 0) {
        interp_free(I);
        return NULL;
    }
    return I;
}

void interp_free(Interp *I)
{
    if (!I)
        return;
    I->sp = 0;
    I->nglobals = 0;
    I->ret = val_nil();
    bi_domains_free(I);
    interp_gc(I); /* frees every object */
    img_doc_free(&I->rs, I->doc);
    txt_fonts_free(&I->rs, I->fonts);
    bi_registry_free(I);
    for (Source *s = I->sources; s;) {
        Source *next = s->next;
        ast_arena_free(s->arena);
        free(s->name);
        free(s->text);
        free(s->line_start);
        free(s);
        s = next;
    }
    gfx_free(I, I->stack, sizeof(Value) * I->cap);
    gfx_free(I, I->globals, sizeof(Global) * (size_t)I->cap_globals);
    gfx_free(I, I->global_index, sizeof(int) * (size_t)I->global_index_cap);
    gfx_free(I, I->gstack, sizeof(GState) * (size_t)I->cap_gstack);
    sb_free(&I->scratch);
    rs_files_free(&I->rs, I->files);
    gfx_free(I, I->scratch_d, sizeof(double) * I->cap_scratch_d);
    gfx_free(I, I->scratch_i, sizeof(int) * I->cap_scratch_i);
    gfx_free(I, I->gray, sizeof(Obj *) * I->cap_gray);
    val_walk_free(I);
    free(I->out_dir);
    free(I->script_dir);
    free(I);
}

void interp_new_budget(Interp *I)
{
    RsCtx *c = &I->rs;
    I->steps = 0;
    I->next_check = 65536 < I->lim.max_steps ? 65536 : I->lim.max_steps;
    c->wall_start = rs_clock_wall();
    if (I->lim.max_cpu > 0) /* the CPU limit counts the process's time: move it on */
        c->max_cpu = rs_clock_cpu() + I->lim.max_cpu;
    c->pending = 0;
    c->step_rem = 0;
    c->stopped = 0;
    c->limit = RS_LIMIT_NONE;
    c->next_poll = 0;
    I->mem_refused = false;
    interp_gc(I);
}

/* From an installed gfxlab's folder to the sample images, and where the
 * build meant to install them (both set by the build). */
#ifndef GFX_SAMPLES_REL
#define GFX_SAMPLES_REL "../share/gfxlab/samples"
#endif
#ifndef GFX_SAMPLES_DIR
#define GFX_SAMPLES_DIR ""
#endif

/* Where the program's own copy of the samples is depends only on where the
 * program is: found once per process (a run sets its file policy more than
 * once, and the search costs a dozen system calls). */
static char samples_found[PATH_MAX];
static bool samples_ok;
static pthread_once_t samples_once = PTHREAD_ONCE_INIT;

static void find_samples(void)
{
    char dir[PATH_MAX], *buf = samples_found;
    size_t cap = sizeof samples_found;
    if (rs_source_dir(dir, sizeof dir)) /* a build tree: the source tree's copy */
        samples_ok = rs_find_under(dir, "examples/data", true, buf, cap);
    else if (rs_exe_dir(dir, sizeof dir) && rs_find_under(dir, GFX_SAMPLES_REL, true, buf, cap))
        samples_ok = true; /* beside the installed program, wherever the tree was copied */
    else
        samples_ok = GFX_SAMPLES_DIR[0] && rs_find_under(GFX_SAMPLES_DIR, ".", true, buf, cap);
}

bool interp_samples_dir(char *buf, size_t cap)
{
    const char *env = getenv("GFX_SAMPLES");
    if (env && env[0]) {
        int n = snprintf(buf, cap, "%s", env);
        return n > 0 && (size_t)n < cap;
    }
    pthread_once(&samples_once, find_samples);
    int n = samples_ok ? snprintf(buf, cap, "%s", samples_found) : -1;
    return n > 0 && (size_t)n < cap;
}

int interp_set_files(Interp *I, const char *out_dir, const char *script_dir, bool sandbox)
{
    char samples[PATH_MAX];
    bool have_samples = interp_samples_dir(samples, sizeof samples);
    RsFiles *f = rs_files_new(&I->rs, out_dir, script_dir, have_samples ? samples : NULL, sandbox);
    if (!f)
        return -1;
    if (I->files) { /* keep what the old policy recorded and its limits */
        f->max_files = I->files->max_files;
        f->max_bytes = I->files->max_bytes;
        rs_files_free(&I->rs, I->files);
    } else {
        f->max_files = I->lim.max_files;
        f->max_bytes = I->lim.max_file_bytes;
    }
    I->files = f;
    I->rs.files = f;
    return 0;
}

void interp_hold(Interp *I, void *p, void (*fn)(Interp *I, void *p))
{
    I->held = p;
    I->held_free = fn;
}

StrBuf *interp_scratch(Interp *I)
{
    I->scratch.len = 0;
    if (I->scratch.s)
        I->scratch.s[0] = 0;
    return &I->scratch;
}

ImgDoc *interp_doc(Interp *I)
{
    if (!I->doc) {
        I->doc = img_doc_new(&I->rs, I->doc_w, I->doc_h);
        if (!I->doc)
            interp_rs_fail(I, RS_ERR);
        /* its fill counts as steps now, not at a later check whose time
         * depends on the clock: the steps of a run stay the same run to run */
        if (rs_check(&I->rs) != RS_OK)
            interp_rs_fail(I, RS_STOP);
    }
    I->touched = true;
    return I->doc;
}

void interp_doc_size(const Interp *I, int *w, int *h)
{
    *w = I->doc ? I->doc->w : I->doc_w;
    *h = I->doc ? I->doc->h : I->doc_h;
}

ImgDoc *interp_doc_peek(Interp *I)
{
    if (!I->doc && I->canvas_made)
        I->doc = img_doc_new(&I->rs, I->doc_w, I->doc_h);
    return I->doc;
}

void interp_canvas(Interp *I, RsCanvas *c)
{
    img_doc_canvas(interp_doc(I), c);
}

/* {====== Running code ======} */

/* Where each line of s starts, so that every diagnostic and warning finds
 * its line at once (scanning from the top for each of many warnings made
 * the lint quadratic). Without memory for it, lines are found by scanning. */
static void index_lines(Source *s)
{
    size_t n = 1;
    for (size_t i = 0; i < s->len; i++)
        n += s->text[i] == '\n';
    s->line_start = n <= INT_MAX ? malloc(sizeof(size_t) * n) : NULL;
    if (!s->line_start)
        return;
    s->nlines = 0;
    s->line_start[s->nlines++] = 0;
    for (size_t i = 0; i < s->len; i++)
        if (s->text[i] == '\n')
            s->line_start[s->nlines++] = i + 1;
}

static Source *add_source(Interp *I, const char *name, const char *src, size_t len)
{
    Source *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->name = strdup(name);
    s->text = malloc(len + 1);
    s->arena = ast_arena_new();
    if (!s->name || !s->text || !s->arena) {
        free(s->name);
        free(s->text);
        ast_arena_free(s->arena);
        free(s);
        return NULL;
    }
    memcpy(s->text, src, len);
    s->text[len] = 0;
    s->len = len;
    index_lines(s);
    s->next = I->sources;
    I->sources = s;
    return s;
}

typedef struct RunArgs {
    Ast *root;
    bool repl;
    bool run;
} RunArgs;

static void run_protected(Interp *I, void *ud)
{
    RunArgs *ra = ud;
    rv_resolve_chunk(I, ra->root);
    if (!ra->repl)
        lint_chunk(I, ra->root);
    ev_prepare(ra->root);
    if (ra->run) {
        ev_run_chunk(I, ra->root, ra->repl);
        if (!ra->repl)
            bi_3d_warn_unrendered(I);
    }
}

static int run_chunk(Interp *I, const char *name, const char *src, size_t len, bool repl,
                     bool run)
{
    Source *s = add_source(I, name, src, len);
    if (!s) {
        I->err = (ErrorInfo){.code = 70};
        snprintf(I->err.msg, sizeof I->err.msg, "out of memory");
        return 70;
    }
    ParseResult pr;
    gfx_parse(s->arena, s->text, s->len, &pr);
    if (pr.failed) {
        I->err = (ErrorInfo){.code = 65, .src = s, .loc = pr.diag.loc};
        snprintf(I->err.msg, sizeof I->err.msg, "%s", pr.diag.msg);
        return 65;
    }
    I->cur_src = s;
    RunArgs ra = {pr.root, repl, run};
    return interp_pcall(I, run_protected, &ra);
}

int interp_run(Interp *I, const char *name, const char *src, size_t len, bool repl)
{
    return run_chunk(I, name, src, len, repl, true);
}

int interp_check(Interp *I, const char *name, const char *src, size_t len)
{
    return run_chunk(I, name, src, len, false, false);
}

int interp_check_complete(Interp *I, const char *src, size_t len)
{
    AstArena *ar = ast_arena_new();
    if (!ar)
        return 0;
    ParseResult pr;
    gfx_parse(ar, src, len, &pr);
    ast_arena_free(ar);
    if (!pr.failed)
        return 0;
    if (pr.incomplete)
        return -1;
    (void)I;
    return 65;
}

void interp_define(Interp *I, const char *name, Value v)
{
    /* the name must outlive the interpreter's globals: keep it in a source */
    Source *s = add_source(I, "<-D>", name, strlen(name));
    if (!s)
        interp_raise(I, 70, NULL, "out of memory");
    int g = rv_global(I, s->text);
    I->globals[g].value = v;
    I->globals[g].from_cli = true;
}
