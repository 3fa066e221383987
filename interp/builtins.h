#ifndef GFX_BUILTINS_H
#define GFX_BUILTINS_H
/*
 * builtins: builtin functions and constants, declared in tables.
 *
 * A builtin is one C function and one table row:
 *     {"circle", bi_circle, "x:num, y:num, r:num", "Draw a circle outline."}
 * The signature string is the single source of truth for arity, argument
 * types, names (for named arguments: `camera(eye: (4,3,6))`), defaults
 * (`color:color=WHITE`) and trailing blocks (`{}` required, `{}?` optional),
 * for the argument checks, for `gfxlab --list-builtins` and for
 * docs/builtins.md. Types: num, int (a number converted as C converts to
 * int), str, bool, color, point, point3, list, seq (list or point), xform,
 * fn, image, any, and unions such as num|point; `...` at the end takes any
 * number of further arguments of any type.
 *
 * Each domain (core, draw, 3d, image, anim, io) registers one table of
 * functions and one of constants from its bi_*.c file.
 */
#include "interp.h"
#include "value.h"

#include <stdbool.h>

enum { BI_MAXPARAMS = 24 };

/* Parameter types (a bit set). */
enum {
    T_NUM = 1 << 0, T_INT = 1 << 1, T_STR = 1 << 2, T_BOOL = 1 << 3, T_COLOR = 1 << 4,
    T_LIST = 1 << 5, T_POINT = 1 << 6, T_POINT3 = 1 << 7, T_XFORM = 1 << 8, T_FN = 1 << 9,
    T_IMAGE = 1 << 10, T_NIL = 1 << 11, T_SEQ = 1 << 12, T_NATIVE = 1 << 13,
    T_ANY = 0xFFFFF
};

/* The checked arguments of one call, in parameter order. */
typedef struct BiArgs {
    int n;                            /* parameters in the signature */
    Value v[BI_MAXPARAMS];            /* argument or default (nil if optional, no default) */
    bool given[BI_MAXPARAMS];         /* passed by the caller */
    const Ast *node[BI_MAXPARAMS];    /* the argument's expression (for error spans) */
    Value *rest;                      /* extra arguments of a `...` signature */
    const Ast **rest_node;
    int nrest;
    const Ast *block;                 /* trailing { block } or NULL */
    const Ast *call;                  /* the whole call */
} BiArgs;

typedef Value (*BiFn)(Interp *I, BiArgs *a);

typedef struct Builtin {
    const char *name;
    BiFn fn;
    const char *sig;                  /* "x:num, y:num, r:num=10, ..." */
    const char *doc;                  /* one line */
} Builtin;

typedef struct BiConst {
    const char *name;
    Value value;
    const char *doc;                  /* group name shown in the docs */
} BiConst;

/* {====== Domains ======}
 * Each domain file may keep state in Interp (I->d3, I->img, I->anim, I->io):
 * bi_domains_init runs each domain's init at interp_new (nonzero = failure;
 * no language errors may be raised there), bi_domains_free its free at
 * interp_free (before the objects are collected), bi_domains_mark its mark
 * during every collection (mark the Values the state holds). */
int bi_domains_init(Interp *I);
void bi_domains_free(Interp *I);
void bi_domains_mark(Interp *I);

int bi_3d_init(Interp *I);
void bi_3d_free(Interp *I);
void bi_3d_mark(Interp *I);
int bi_img_init(Interp *I);
void bi_img_free(Interp *I);
void bi_img_mark(Interp *I);
int bi_anim_init(Interp *I);
void bi_anim_free(Interp *I);
void bi_anim_mark(Interp *I);
int bi_io_init(Interp *I);
void bi_io_free(Interp *I);
void bi_io_mark(Interp *I);

/* show("depth") of the image domain's show() draws the depth buffer (bi_3d.c). */
Value bi_3d_show_depth(Interp *I, BiArgs *a);

/* At the end of a script: warn when solids were added that no render()
 * drew, since they would be thrown away without a word (bi_3d.c). */
void bi_3d_warn_unrendered(Interp *I);

/* save(path, ...) dispatches on the extension to these (bi_io.c, bi_anim.c):
 * a is save()'s arguments (see its signature in bi_canvas.c), full the path
 * already resolved against the output directory. They raise on error. */
void bi_io_save_png(Interp *I, BiArgs *a, const char *path);
void bi_anim_save_gif(Interp *I, BiArgs *a, const char *path);

/* {====== Registry ======} */

/* Build the name tables (called by interp_new). */
void bi_registry_init(Interp *I);
void bi_registry_free(Interp *I);

/* The builtin or constant called name, or NULL. */
const Builtin *bi_lookup(Interp *I, const char *name);
const BiConst *bi_lookup_const(Interp *I, const char *name);

/* Call a builtin with evaluated arguments (args[i] from nodes[i]; named
 * arguments are AST_NAMED nodes whose value is args[i]). */
Value bi_call(Interp *I, const Builtin *bi, const Ast *call, Value *args, const Ast **nodes,
              int nargs, const Ast *block);

/* Domain i of the reference (0, 1, ... in documentation order): returns its
 * heading and sets its functions, its constants and extra constants (the
 * BGI names, for the drawing domain; else an empty list), all terminated by
 * a NULL name; NULL past the last domain. */
const char *bi_domain(Interp *I, int i, const Builtin **fns, const BiConst **consts,
                      const BiConst **extra);

/* Print the reference (markdown when md is true) to f. */
void bi_write_reference(Interp *I, FILE *f, bool md);

/* Every table, NULL-terminated lists (defined by each bi_*.c). */
extern const Builtin bi_core_table[];
extern const BiConst bi_core_consts[];
extern const Builtin bi_canvas_table[];
extern const BiConst bi_canvas_consts[];
extern const Builtin bi_xform_table[];
extern const Builtin bi_draw_table[];
extern const Builtin bi_text_table[];
extern const Builtin bi_3d_table[];
extern const BiConst bi_3d_consts[];
extern const Builtin bi_3d_draw_table[];
extern const Builtin bi_img_table[];
extern const BiConst bi_img_consts[];
extern const Builtin bi_io_table[];
extern const BiConst bi_io_consts[];
extern const Builtin bi_anim_table[];
extern const BiConst bi_anim_consts[];
extern const Builtin bi_grade_table[];   /* grade/gr_spec.c */
extern const Builtin bi_color_table[];
extern const BiConst bi_color_consts[];

/* {====== Quick calls ======}
 * A builtin may have a quick form for its common case. The evaluator tries
 * it for a call with positional arguments only and no block: it gets the
 * evaluated arguments and either does the whole call and returns its
 * value, or returns val_undef() (no builtin returns it) having changed
 * nothing, and the call goes through bi_call. A quick form raises no error, runs no script
 * code, allocates nothing and has exactly the effects of the full call,
 * the work it counts included. It runs without the call record and without
 * bi_call's poll of the time limits, so it must be short and bounded (one
 * pixel, not a fill); limits are still reached through the work it counts
 * and the evaluator's steps. */
typedef Value (*BiQuickFn)(Interp *I, const Value *args, int nargs);
typedef struct BiQuick {
    BiFn fn;               /* the builtin's full form (its table row's fn) */
    BiQuickFn quick;
} BiQuick;

/* The quick form of b, or NULL (the tables are in each bi_*.c). */
const BiQuick *bi_quick_of(const Builtin *b);
extern const BiQuick bi_draw_quick[];

/* {====== Transforms in effect (bi_xform.c) ======} */

/* Does builtin b make a transform (translate, rotate, ...), so that a call
 * written as a statement applies it? */
bool bi_makes_xform(const Builtin *b);

/* Raise the error for 2D drawing under a 3D transform (solid false) or a
 * solid under a 2D transform (solid true). */
_Noreturn void bi_mixed_dims(Interp *I, bool solid);

/* Call before 2D drawing / before adding 3D geometry: a transform of the
 * other dimension in effect is an error, never ignored. */
static inline void bi_need_2d(Interp *I)
{
    if (I->gs.xf3_at)
        bi_mixed_dims(I, false);
}
static inline void bi_need_3d(Interp *I)
{
    if (I->gs.xf2_at)
        bi_mixed_dims(I, true);
}

/* What an undefined name from p5.js, Processing or C is called in gfxlab
 * ("p5's rect(x, y, w, h) is rectangle(...) here"), or NULL (bi_habits.c). */
const char *bi_habit_hint(const char *name);

/* {====== Colours (bi_color.c) ======} */

/* The colour called name: a BGI or CSS name in any case ("orange",
 * "LightGray"), or "#rrggbb" and the other hex forms. False if none. */
bool bi_color_name(Interp *I, const char *name, Color *out);

/* The message for a number x used as a colour outside the palette's 0..15,
 * saying how to write gray(x) or rgb(x, x, x). */
void bi_color_number_hint(char *buf, size_t cap, double x);

/* The colour of a state call's arguments i..i+3 (signature "c:color|num,
 * g:num?, b:num?, a:num?"): a colour, a palette number 0..15, or red,
 * green, blue (and alpha) 0..255 as p5.js writes them. Raises otherwise. */
Color bi_color_arg(Interp *I, BiArgs *a, int i);

/* {====== Helpers for builtin bodies ======} */

/* Raise "bad argument #i to 'name' (msg)" at argument i (0-based). */
_Noreturn void bi_arg_error(Interp *I, BiArgs *a, int i, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Raise "name: msg" at the call. */
_Noreturn void bi_error(Interp *I, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Accessors for checked arguments. */
double bi_num(BiArgs *a, int i);
int bi_int(Interp *I, BiArgs *a, int i);          /* range-checked to +-1e9 */
const char *bi_str(BiArgs *a, int i);
bool bi_bool(BiArgs *a, int i);
Color bi_color(BiArgs *a, int i);
void bi_point(BiArgs *a, int i, double *x, double *y);

/* C's double -> int conversion (toward zero) after snapping values within
 * 1e-9 of an integer, so 49.99999999999999 counts as 50. */
double bi_to_int(double x);

/* Points of argument i — a flat list [x1, y1, x2, y2, ...] or a list of
 * (x, y) — as 2n doubles in the interpreter's scratch buffer (valid until
 * the next call); *n receives the count. Non-finite values are an error. */
double *bi_points(Interp *I, BiArgs *a, int i, int *n);

/* The scratch coordinate buffer with room for n points. */
double *bi_points_buffer(Interp *I, size_t n);

/* A scratch array of n ints (valid until the next call). */
int *bi_scratch_ints(Interp *I, size_t n);

/* The font cache, loaded on first use. */
TxtFonts *bi_fonts(Interp *I);

/* BGI colours <-> colour values. */
static inline BgiColor bi_to_bgi(Color c)
{
    if (c.index != COLOR_RGB)
        return bgi_color_index(c.index);
    return bgi_color_rgba(c.r, c.g, c.b, c.a);
}
Value bi_from_bgi(Interp *I, BgiColor c);

/* Run the call's trailing block in the caller's scope. Returns the exit
 * status (EV_NORMAL, EV_BREAK, EV_CONTINUE, EV_RETURN). */
int bi_run_block(Interp *I, BiArgs *a);

/* Write the composite of the document as PNG (path: a name for the file
 * policy of I->rs). */
int bi_save_png(Interp *I, const char *path);

/* Field access v.name (points, colours, natives). */
Value bi_field(Interp *I, Value v, const char *name, const Ast *at);

/* Offer every builtin and constant name to fn (for "did you mean"). */
void bi_suggest_names(Interp *I, void (*fn)(void *, const char *), void *ud);

/* Readable form of a native value (images etc.). */
void bi_format_native(StrBuf *b, Value v);

/* The file name in argument i (a string), checked: not empty, no NUL or
 * control characters, and in the sandbox relative and without "..".
 * Raises otherwise (verb words the I/O error: "read", "write", ...). The
 * name goes to the runtime as it is: its file policy (core/confine.h)
 * finds a file to read in the output folder, the script's folder or the
 * sample images, and puts a file written in the output folder. */
const char *bi_path_arg(Interp *I, BiArgs *a, int i, const char *verb);

/* Why a string cannot be a file name (it holds a NUL or a control
 * character), or NULL. */
const char *bi_name_flaw(const ObjStr *s);

/* The whole file named by argument i (at most max bytes), rs_malloc'd
 * (free it with rs_free(&I->rs, p) before raising anything); *n gets its
 * size. Raises a located I/O error (74) naming the builtin. */
unsigned char *bi_read_arg(Interp *I, BiArgs *a, int i, size_t max, const char *verb,
                           size_t *n);

/* Raise the runtime's failure to read or write a file (I->rs.err) at `at`:
 * a reached limit as the limit, out of memory as 70, anything else as an
 * I/O error (74) prefixed with the builtin's name. */
_Noreturn void bi_io_fail(Interp *I, const Ast *at);

#endif
