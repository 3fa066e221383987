#ifndef GFX_INTERP_H
#define GFX_INTERP_H
/*
 * interp: the interpreter state, its limits, its one error boundary and its
 * one allocation funnel.
 *
 * Every entry point takes an Interp *; there are no globals, so the CLI, the
 * REPL and the tests can run several independent interpreters. Errors raised
 * anywhere inside evaluation (ev_error, bi_error, out of memory, a limit)
 * longjmp to the innermost interp_pcall; everything allocated before is
 * reachable from the Interp (objects list, sources, value stack), so nothing
 * leaks and the REPL can go on.
 *
 * Ownership: interp_new returns an owned interpreter; interp_free releases
 * it with every object, source and image it holds.
 */
#include "ast.h"
#include "bgi/bgi.h"
#include "core/canvas.h"
#include "image/doc.h"
#include "core/confine.h"
#include "core/rs.h"
#include "text/text.h"
#include "bgi/text_bgi.h"
#include "value.h"

#include <setjmp.h>
#include <stdbool.h>
#include <stdio.h>

/* Limits; 0 means "use the default" (for the time, stdout and file
 * limits: none). Graders lower them; docs/language.md lists them all. */
typedef struct Limits {
    uint64_t max_steps;    /* statements + loop iterations + builtin work units */
    int max_depth;         /* nested calls */
    double max_seconds;    /* wall time, 0 = none */
    double max_cpu;        /* CPU time of the process in seconds, 0 = none */
    size_t max_memory;     /* bytes of objects, images and buffers */
    int max_side;          /* canvas / image side in pixels (hard cap 16384) */
    size_t max_pixel_bytes;/* bytes of RGBA per canvas / image (hard cap 256 MiB) */
    uint64_t max_stdout;   /* bytes of printed output kept (more is dropped), 0 = all */
    long max_files;        /* files a run may write, 0 = no limit */
    uint64_t max_file_bytes; /* their total size in bytes, 0 = no limit */
    size_t max_string;     /* bytes in one string (hard cap GFX_MAX_STRING) */
    int max_list;          /* items in one list (hard cap GFX_MAX_LIST) */
} Limits;

#define GFX_DEFAULT_STEPS 100000000ull
#define GFX_DEFAULT_DEPTH 1000
#define GFX_MAX_DEPTH 100000
#define GFX_DEFAULT_MEMORY ((size_t)2048 << 20)
#define GFX_MAX_LAYERS 1000      /* layers of the document (a fixed limit) */
#define GFX_MAX_FRAMES 10000     /* frames of one animation (a fixed limit) */
#define GFX_MAX_STRING ((size_t)1 << 30) /* bytes in one string (the hard cap) */
#define GFX_MAX_LIST (1 << 28)           /* items in one list (the hard cap) */

/* A source text that was parsed (a script file, -e code, a REPL line). */
typedef struct Source {
    struct Source *next;
    char *name;            /* "lab1.gfx", "<-e>", "<stdin>", "<repl>" */
    char *text;            /* NUL-terminated copy */
    size_t len;
    AstArena *arena;       /* its AST */
    size_t *line_start;    /* where each line starts (line k + 1 at line_start[k]); NULL if
                              it could not be allocated: then lines are found by scanning */
    int nlines;
} Source;

/* One frame of the call trace (for "in 'f' called at ..."). */
typedef struct TraceFrame {
    const char *fn;        /* callee name */
    const Source *src;     /* where the call is */
    SrcLoc loc;
    int repeat;            /* in ErrorInfo: how many identical frames this stands for */
} TraceFrame;

/* One active call of a user function: it lives in the C frame of the call
 * (eval.c), linked innermost first; a raise turns the chain into a trace. */
typedef struct CallFrame {
    struct CallFrame *prev;
    const char *fn;        /* callee name */
    const struct Source *src; /* where the call is */
    const Ast *call;       /* the call node (NULL: called from C) */
} CallFrame;

/* The error being raised or last raised. */
typedef struct ErrorInfo {
    int code;              /* exit code class: 65 syntax, 70 runtime, 74 I/O */
    const Source *src;     /* where (NULL if no location) */
    SrcLoc loc;
    char msg[512];
    TraceFrame trace[8];   /* innermost first */
    int ntrace;            /* frames stored */
    int trace_total;       /* frames there were */
    RsLimit limit;         /* the limit reached, RS_LIMIT_NONE for any other error */
    double limit_value;    /* its value in force (seconds, bytes, steps, ...) */
} ErrorInfo;

/* A protected-call boundary. */
typedef struct ErrJmp {
    struct ErrJmp *prev;
    jmp_buf buf;
} ErrJmp;

/* 3D drawing styles for solids. */
typedef enum SolidStyle { SOLID_FILLED = 0, SOLID_WIREFRAME, SOLID_EDGES } SolidStyle;

/* The graphics state saved and restored by with / push / pop. */
typedef struct GState {
    BgiState bgi;          /* BGI: colour, fill, line, viewport, CP, text, write mode
                              (bgi.m is refreshed from xf before every call) */
    double xf[9];          /* current 2D transform, row-major 3x3 */
    double xf3[16];        /* current 3D model transform, row-major 4x4 */
    TxtStyle text;         /* scalable text (font(), text()); face NULL until first use */
    const char *font_name; /* the font() family or path (a string constant or source text) */
    Color solid_fill;      /* colour of 3D solids (fill() sets it too) */
    bool solid_fill_set;   /* fill() was called: solids use solid_fill, not their defaults */
    SolidStyle solid_style;/* filled, wireframe, or filled with edges */
    Color solid_edge;      /* edge colour for SOLID_EDGES and wireframes */
    const Ast *xf2_at;     /* the 2D transform in effect (solids refuse it), or NULL */
    const Ast *xf3_at;     /* the 3D transform in effect (2D drawing refuses it), or NULL */
} GState;

typedef struct Interp Interp;

typedef struct Global {
    const char *name;      /* interned in the interpreter's name table */
    Value value;           /* VAL_UNDEF until assigned */
    bool from_cli;         /* set by -D: a script's top-level let keeps it */
} Global;

struct Interp {
    /* memory */
    size_t mem_used;       /* bytes currently allocated through the funnel */
    size_t mem_peak;
    uint64_t alloc_count;  /* allocations so far (for fail-at-N tests) */
    uint64_t fail_at;      /* make allocation number fail_at fail (0 = never) */
    Obj *objects;          /* every live object */
    size_t gc_bytes;       /* object bytes allocated since the last collection */
    size_t gc_threshold;
    Obj **gray;            /* GC: marked objects whose children are still to mark */
    size_t ngray, cap_gray;
    bool gray_overflow;    /* GC: an object could not be queued (rescan the heap) */
    struct ValWalk *walk;  /* containers on the path of a value walk (value.c) */
    size_t nwalk, cap_walk;
    /* value stack: frames and temporaries, all GC roots */
    Value *stack;
    size_t sp, cap, fp;
    /* globals */
    Global *globals;
    int nglobals, cap_globals;
    int *global_index;     /* hash of globals by name (resolve.c) */
    int global_index_cap;
    /* limits and counters */
    Limits lim;
    uint64_t steps;
    uint64_t next_check;   /* steps value at which limits are checked next */
    int depth;
    bool mem_refused;      /* the allocator refused a block for the memory limit */
    uintptr_t stack_base;  /* address near the base of the C stack the script runs on */
    size_t stack_room;     /* bytes of it calls may use (0: unknown, not checked) */
    /* errors */
    ErrJmp *jmp;
    ErrorInfo err;
    const Source *cur_src; /* source of the code being run */
    CallFrame *calls;      /* active calls, innermost first (for traces) */
    const Ast *cur_call;   /* the builtin call being run */
    const Ast *cur_stmt;   /* the statement being run (default error span) */
    const struct Builtin *cur_bi;
    /* control flow */
    Value ret;             /* value of the last return */
    int pending;           /* exit status a block builtin did not consume */
    /* sources */
    Source *sources;
    /* runtime */
    RsCtx rs;              /* allocator and tick hooks into this interpreter */
    ImgDoc *doc;           /* the document (created on first drawing use) */
    TxtFonts *fonts;       /* FreeType font cache (created on first text use) */
    TxtBgiHook bgi_hook;   /* stroked BGI fonts drawn through fonts */
    int doc_w, doc_h;      /* size the document will get */
    GState gs;             /* current graphics state */
    GState *gstack;        /* push/pop and with stack */
    int ngstack, cap_gstack;
    /* output */
    FILE *out;             /* print() goes here */
    char *out_dir;         /* save() resolves relative paths here ("" = cwd) */
    char *script_dir;      /* load() resolves relative paths here */
    bool sandbox;          /* confine reads and writes to their folders (graders) */
    RsFiles *files;        /* where files are read and written (I->rs.files) */
    bool touched;          /* the canvas was created or drawn on */
    bool canvas_made;      /* canvas() was called (its document is made on first use: while
                              nothing used it, doc is NULL) */
    bool saved;            /* save() wrote the canvas at least once */
    int nsaved;            /* files written */
    uint64_t rng[2];       /* random() state */
    StrBuf scratch;        /* reusable text buffer (see interp_scratch) */
    void *held;            /* runtime data being wrapped in a value (see interp_hold) */
    void (*held_free)(Interp *I, void *p);
    double *scratch_d;     /* reusable coordinate buffer (bi_points) */
    size_t cap_scratch_d;
    int *scratch_i;        /* reusable integer buffer (bi_scratch_ints) */
    size_t cap_scratch_i;
    /* builtin registry (builtins.c) */
    struct BiRegistry *reg;
    /* per-domain state, owned by each domain's bi_*.c (NULL until used) */
    struct Bi3D *d3;       /* bi_3d.c: the scene, camera, last render's stats */
    struct BiImg *img;     /* bi_img.c: selection, fade snapshot, ... */
    struct BiAnim *anim;   /* bi_anim.c: timelines, clips, pending GIF */
    struct BiIO *io;       /* bi_io.c: web page and optimization state */
    struct GrSpec *grade;  /* grade/gr_spec.c: the grading spec being read, else NULL */
    /* habits from C and Processing */
    int kbhits;            /* kbhit() calls so far (bi_draw.c), counted up to 101 */
    bool delay_warned;     /* delay() outside a timeline has been warned about */
    struct EvXfScope *xf_scope; /* eval.c: the block that ends the transform statements run in it */
};

/* {====== Life cycle ======} */

Interp *interp_new(const Limits *lim);
void interp_free(Interp *I);

/* Parse and run src as a chunk named name. Returns 0 on success or the
 * error class (65, 70, 74); the error is in I->err. repl: echo the value of
 * a bare expression statement, keep going after errors. */
int interp_run(Interp *I, const char *name, const char *src, size_t len, bool repl);

/* Parse and resolve without running: 0 or 65 (error in I->err). */
int interp_check(Interp *I, const char *name, const char *src, size_t len);

/* Parse only: 0, 65 (error in I->err), or -1 if the input is incomplete. */
int interp_check_complete(Interp *I, const char *src, size_t len);

/* Define a global from -D name=value (value text parsed as a literal).
 * Call inside interp_pcall: it raises "out of memory". */
void interp_define(Interp *I, const char *name, Value v);

/* {====== Errors ======} */

/* Run fn(I, ud) protected: returns 0, or the error class if one was raised. */
int interp_pcall(Interp *I, void (*fn)(Interp *, void *), void *ud);

/* Raise an error at node `at` (NULL: no location) with class code. */
_Noreturn void interp_raise(Interp *I, int code, const Ast *at, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Raise the error of a reached limit (class 70): the message names the
 * limit and its value; the report names the limit. */
_Noreturn void interp_limit(Interp *I, RsLimit which, const Ast *at, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The memory limit reached: "out of memory: the script needs more than the
 * N MiB limit (raise it with --max-memory)", at the current call. */
_Noreturn void interp_memory_limit(Interp *I);

/* The limits a run gets from `given` (NULL: all defaults): the defaults
 * filled in and the hard maxima applied. */
void interp_limits_in_force(const Limits *given, Limits *out);

/* The value in force of a limit (what reports show), 0 if none. */
double interp_limit_value(const Interp *I, RsLimit which);

/* Raise at an explicit location. */
_Noreturn void interp_raise_loc(Interp *I, int code, const Source *src, SrcLoc loc,
                                const char *msg);

/* {====== Memory (the funnel) ======} */

void *interp_alloc(Interp *I, void *p, size_t osize, size_t nsize);

/* Allocate / resize / free raw memory; raise "out of memory" on failure. */
void *gfx_alloc(Interp *I, size_t n);
void *gfx_realloc(Interp *I, void *p, size_t osize, size_t nsize);
void gfx_free(Interp *I, void *p, size_t n);

/* New object of type t and total size n, linked for the GC. */
Obj *gfx_new_obj(Interp *I, ObjType t, size_t n);

/* Collect garbage if enough was allocated; call only at safe points where
 * every live value is on the stack, in a global or in the graphics state. */
void interp_gc(Interp *I);
static inline void interp_gc_maybe(Interp *I)
{
    if (I->gc_bytes > I->gc_threshold)
        interp_gc(I);
}

/* Mark a value reachable (for NativeKind.mark hooks). */
void interp_mark(Interp *I, Value v);

/* Push / pop the value stack (temporaries that must survive a GC). */
void interp_push(Interp *I, Value v);
static inline void interp_popn(Interp *I, size_t n) { I->sp -= n; }
void interp_reserve(Interp *I, size_t n);

/* Hold runtime data p while it is wrapped into a value: if an error is
 * raised before interp_release, the error boundary frees it with fn. */
void interp_hold(Interp *I, void *p, void (*fn)(Interp *I, void *p));
static inline void interp_release(Interp *I) { I->held = NULL; }

/* The interpreter's scratch text buffer, emptied. Use it instead of a
 * local StrBuf when an error may be raised before the text is consumed:
 * it belongs to the interpreter, so a longjmp cannot leak it. Not
 * reentrant: finish with it before evaluating anything. */
StrBuf *interp_scratch(Interp *I);

/* {====== Limits ======} */

/* Count n steps; raise when a step or time limit is reached. */
void interp_steps(Interp *I, uint64_t n);

/* Check the time limits if a few milliseconds have passed since the last
 * check (after each builtin call); raise when one is reached. */
void interp_poll(Interp *I);

/* Where the C stack is now (the frame of the caller): comparing it with
 * I->stack_base tells how much stack the calls above use. The frame address,
 * not a local's, since AddressSanitizer may move locals off the stack. */
#if defined(__GNUC__)
#define interp_stack_here() ((uintptr_t)__builtin_frame_address(0))
#else
#define interp_stack_here() ((uintptr_t)&(char){0})
#endif

/* Count n steps, checking the limits only every so often (cheap). */
static inline void interp_tick(Interp *I, uint64_t n)
{
    I->steps += n;
    if (I->steps >= I->next_check)
        interp_steps(I, 0);
}

/* A fresh budget for the next REPL line: steps and time count from now,
 * and the garbage an earlier line left (say, at a memory limit) is freed.
 * Call only between statements, outside interp_pcall. */
void interp_new_budget(Interp *I);

/* Seconds on a monotonic clock. */
double interp_now(void);

/* Raise the runtime's failure (ctx->err) as a builtin error; RS_STOP means
 * a limit, which is reported as such. */
_Noreturn void interp_rs_fail(Interp *I, int rc);

/* Where the run's files are read and written (core/confine.h): writes go
 * to out_dir, reads look in out_dir, script_dir and the sample images;
 * sandbox applies the sandbox's rules. 0, or -1 when out of memory. */
int interp_set_files(Interp *I, const char *out_dir, const char *script_dir, bool sandbox);

/* The folder of the sample images (coffee.png, astronaut.png) into buf:
 * $GFX_SAMPLES; else, for a gfxlab in a build tree, its source tree's
 * examples/data; else the installed folder beside the running program
 * (share/gfxlab/samples, wherever the installed tree is), else where the
 * build meant to install it. false if there is none. */
bool interp_samples_dir(char *buf, size_t cap);

/* Reset the graphics state to its defaults for the current canvas size. */
void interp_reset_state(Interp *I);

/* The document, created at the current canvas size on first use. */
ImgDoc *interp_doc(Interp *I);

/* The document if the script has one, for code outside builtins (the
 * picture at the end, previews): one that canvas() asked for and nothing
 * has used yet is made now, without raising. NULL when there is none (or no
 * memory for it). */
ImgDoc *interp_doc_peek(Interp *I);
/* The canvas's size: the document's, or the size it will be made at. */
void interp_doc_size(const Interp *I, int *w, int *h);

/* A canvas on the current layer. */
void interp_canvas(Interp *I, RsCanvas *c);

#endif
