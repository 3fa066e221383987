/* lint: warnings found in a resolved chunk before it runs (see lint.h). */
#include "lint.h"

#include "builtins.h"
#include "diag.h"
#include "resolve.h"

#include <math.h>
#include <string.h>

/* Builtins whose value is all they do. A call of one written as a
 * statement computes something and throws it away. */
static const char *const pure[] = {
    /* core */
    "str", "num", "type", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "abs",
    "floor", "ceil", "round", "trunc", "int", "pow", "exp", "log", "hypot", "sign", "radians",
    "degrees", "min", "max", "clamp", "lerp", "len", "upper", "lower", "substr", "find", "split",
    "join", "replace", "range", "contains", "rgb", "rgba", "hsv", "gray", "grey",
    /* transforms (the makers apply as statements; these only compute) */
    "identity", "inverse", "determinant", "apply", "transform", "rows",
    /* queries of the BGI state and the raster algorithms that return geometry */
    "getcolor", "getbkcolor", "getmaxcolor", "getx", "gety", "getpixel", "getviewsettings",
    "getfillsettings", "getfillpattern", "getlinesettings", "getpalette", "getdefaultpalette",
    "getpalettesize", "getaspectratio", "getarccoords", "gettextsettings", "textwidth",
    "textheight", "imagesize", "getmaxx", "getmaxy", "outcode", "cohen_sutherland",
    "liang_barsky", "sutherland_hodgman", "canvas_hash", "text_size", "text_metrics",
    /* 3D, animation, images */
    "stats", "mesh_info", "mesh", "depth_image", "project", "ease", "tween", "keys",
    "motion_path", "path_point", "path_angle", "path_length", "recorded_frames", "load",
    "load_frames", "pixel", "snapshot", "layer_image", "layers", "current_layer", "layer_info",
    "selection", "selection_bounds", "channels", "rgb_to_lab", "lab_to_rgb", "rgb_to_cmyk",
    "cmyk_to_rgb", "rgb_to_hsv", "rgb_to_hsl", "hsl_to_rgb", "resize", "crop", "trim", "extent",
    "fit", "quantize", "psnr", "color_count", NULL};

/* Builtins that return a new image, which students expect to change in place. */
static const char *const new_image[] = {"resize", "crop", "trim", "extent", "fit", "quantize",
                                        NULL};

static bool listed(const char *const *names, const char *name)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], name) == 0)
            return true;
    return false;
}

/* The builtin a call calls directly, or NULL. */
static const Builtin *callee(const Ast *e)
{
    if (e->kind != AST_CALL || e->a->kind != AST_IDENT || e->a->scope != SC_BUILTIN)
        return NULL;
    return e->a->ref;
}

static void warn_unused(Interp *I, const Ast *e)
{
    const Source *src = I->cur_src;
    if (e->kind == AST_CALL) {
        const Builtin *b = callee(e);
        if (!b || !listed(pure, b->name))
            return;
        if (listed(new_image, b->name))
            diag_warning(stderr, src, e->loc,
                         "the image %s() returns is not used (it makes a new image: keep it, as in "
                         "img = %s(img, ...))", b->name, b->name);
        else if (strcmp(b->name, "load") == 0)
            diag_warning(stderr, src, e->loc,
                         "the image load() returns is not used (draw it with image(load(...)))");
        else
            diag_warning(stderr, src, e->loc, "the value of %s() is not used", b->name);
        return;
    }
    if (e->kind == AST_BINARY && (e->op == OP_AND || e->op == OP_OR))
        return; /* ok && draw(): the right side runs for its effect */
    if (e->kind == AST_BINARY && e->op == OP_EQ)
        diag_warning(stderr, src, e->loc,
                     "the value of this comparison is not used (to assign, write '=')");
    else
        diag_warning(stderr, src, e->loc, "the value of this expression is not used");
}

/* A transform statement lasts until its block ends: as the last statement
 * of a block it changes nothing. */
static void warn_last_xform(Interp *I, const Ast *e)
{
    const Builtin *b = callee(e);
    if (b && bi_makes_xform(b))
        diag_warning(stderr, I->cur_src, e->loc,
                     "%s() as the last statement of a block has no effect (a transform "
                     "statement lasts until its block ends; return it from a function, or call "
                     "it where you draw)", b->name);
}

/* A lint of one chunk. */
typedef struct Lint {
    Interp *I;
    const Source *src;
} Lint;

/* The source text where loc starts, or NULL (the source indexes its lines:
 * a scan from the top per declaration made many declarations quadratic). */
static const char *text_at(const Lint *L, SrcLoc loc)
{
    const Source *src = L->src;
    const char *p = src->text, *end = src->text + src->len;
    if (src->line_start) {
        if (loc.first_line < 1 || loc.first_line > src->nlines)
            return NULL;
        p += src->line_start[loc.first_line - 1];
    } else {
        for (int line = 1; line < loc.first_line && p < end; p++)
            if (*p == '\n')
                line++;
    }
    return p + loc.first_column - 1 <= end ? p + loc.first_column - 1 : end;
}

/* Does the declaration start with one of C's integer type names? */
static bool c_integer_decl(Lint *L, const Ast *let)
{
    static const char *const names[] = {"int", "long", "short", "unsigned", "char", NULL};
    const char *t = text_at(L, let->loc);
    if (!t)
        return false;
    for (int i = 0; names[i]; i++) {
        size_t n = strlen(names[i]);
        if (strncmp(t, names[i], n) == 0 && (t[n] == ' ' || t[n] == '\t'))
            return true;
    }
    return false;
}

/* The first division in an expression, or NULL. */
static const Ast *division(const Ast *e)
{
    if (!e || e->kind == AST_STR || e->kind == AST_CALL)
        return NULL; /* int(a / b), floor(a / b): already chosen */
    if (e->kind == AST_BINARY && e->op == '/') {
        bool exact = e->a->kind == AST_NUM && e->b->kind == AST_NUM && e->b->num != 0 &&
                     e->a->num / e->b->num == floor(e->a->num / e->b->num);
        if (!exact) /* 640 / 2 is the same in C */
            return e;
    }
    const Ast *d = division(e->a);
    return d ? d : division(e->b);
}

/* int x = a / b: C divides integers and keeps a whole number; here / is
 * exact and int declares like let, so the value silently keeps its
 * fraction. */
static void warn_int_division(Lint *L, const Ast *let)
{
    bool any = false;
    for (int k = -1; k < let->nitems && !any; k++)
        any = division((k < 0 ? let : let->items[k])->a) != NULL;
    if (!any || !c_integer_decl(L, let))
        return;
    for (int k = -1; k < let->nitems; k++) {
        const Ast *d = k < 0 ? let : let->items[k];
        const Ast *div = division(d->a);
        if (div)
            diag_warning(stderr, L->src, div->loc,
                         "'/' divides exactly here, and a variable declared int keeps the "
                         "fraction (7 / 2 is 3.5); C's integer division is int(a / b)");
    }
}

static void walk(Lint *L, const Ast *n, bool top);

static void walk_block(Lint *L, const Ast *block, bool top)
{
    Interp *I = L->I;
    for (int i = 0; i < block->nitems; i++) {
        const Ast *s = block->items[i];
        if (s->kind == AST_EXPR) {
            warn_unused(I, s->a);
            if (!top && i == block->nitems - 1)
                warn_last_xform(I, s->a);
        }
        if (s->kind == AST_LET)
            warn_int_division(L, s);
        walk(L, s, false);
    }
}

static void walk(Lint *L, const Ast *n, bool top)
{
    for (; n && n->kind == AST_IF; n = n->c) { /* an else-if chain in a loop */
        walk(L, n->a, false);
        walk(L, n->b, false);
    }
    if (!n)
        return;
    if (n->kind == AST_BLOCK) {
        walk_block(L, n, top);
        return;
    }
    walk(L, n->a, false);
    walk(L, n->b, false);
    walk(L, n->c, false);
    walk(L, n->d, false);
    if (n->kind != AST_STR)
        for (int i = 0; i < n->nitems; i++)
            walk(L, n->items[i], false);
}

/* Is there a use of name (not its definition) anywhere under n? */
static bool mentions(const Ast *n, const char *name)
{
    for (; n && n->kind == AST_IF; n = n->c) /* an else-if chain in a loop */
        if (mentions(n->a, name) || mentions(n->b, name))
            return true;
    if (!n)
        return false;
    if (n->kind == AST_IDENT && strcmp(n->str, name) == 0)
        return true;
    if (n->kind == AST_STR)
        return false;
    if (mentions(n->a, name) || mentions(n->b, name) || mentions(n->c, name) ||
        mentions(n->d, name))
        return true;
    for (int i = 0; i < n->nitems; i++)
        if (mentions(n->items[i], name))
            return true;
    return false;
}

/* p5.js and Processing call setup() and draw() by themselves; a script
 * runs top to bottom, so functions of those names that nothing calls are
 * a sketch that draws nothing. */
static void warn_p5_entry_points(Interp *I, const Ast *root)
{
    static const char *const names[] = {"setup", "draw"};
    static const char *const how[] = {"call setup() before the drawing",
                                      "call draw(), or write frames(n) { draw() } for an "
                                      "animation of n frames"};
    int used[2] = {-1, -1}; /* whether the chunk mentions each name, found once */
    for (int i = 0; i < root->nitems; i++) {
        const Ast *f = root->items[i];
        for (int k = 0; k < 2 && f->kind == AST_FN; k++) {
            if (strcmp(f->str, names[k]) != 0)
                continue;
            if (used[k] < 0)
                used[k] = mentions(root, names[k]);
            if (!used[k])
                diag_warning(stderr, I->cur_src, f->loc,
                             "%s() is defined but never called: a script runs from top to "
                             "bottom, and nothing calls %s() for you as in p5.js; %s",
                             names[k], names[k], how[k]);
        }
    }
}

void lint_chunk(Interp *I, const Ast *root)
{
    Lint L = {I, I->cur_src};
    walk(&L, root, true);
    warn_p5_entry_points(I, root);
}
