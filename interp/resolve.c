/* resolve: bind names to slots before evaluation (see resolve.h). */
#include "resolve.h"

#include "builtins.h"

#include <string.h>

enum { RV_MAX_DEPTH = 200 };

typedef struct Binding {
    const char *name;
    int slot;
} Binding;

/* The scope of one frame: a function body or the chunk's own code. */
typedef struct FnScope {
    struct FnScope *outer;
    Binding *binds;     /* visible locals, innermost last */
    int nbinds, cap;
    int nslots;         /* frame size so far */
    int loops;          /* enclosing loops (and block calls) */
    bool is_fn;         /* a function body: return is allowed */
    int blocks;         /* nesting of blocks; 0 = chunk top level */
} FnScope;

typedef struct Rv {
    Interp *I;
    FnScope *fs;
    int depth;          /* expression / statement nesting */
} Rv;

static void resolve_stmt(Rv *r, Ast *n);
static void resolve_expr(Rv *r, Ast *n);
static void resolve_block(Rv *r, Ast *block);

_Noreturn static void rv_error(Rv *r, const Ast *at, const char *fmt, const char *name)
{
    interp_raise(r->I, 65, at, fmt, name);
}

/* {====== Names ======} */

int rv_global(Interp *I, const char *name)
{
    for (int i = 0; i < I->nglobals; i++)
        if (strcmp(I->globals[i].name, name) == 0)
            return i;
    if (I->nglobals == I->cap_globals) {
        int ncap = I->cap_globals ? I->cap_globals * 2 : 64;
        I->globals = gfx_realloc(I, I->globals, sizeof(Global) * (size_t)I->cap_globals,
                                 sizeof(Global) * (size_t)ncap);
        I->cap_globals = ncap;
    }
    Global *g = &I->globals[I->nglobals];
    g->name = name;
    g->value = val_undef();
    g->from_cli = false;
    return I->nglobals++;
}

static int find_global(Interp *I, const char *name)
{
    for (int i = 0; i < I->nglobals; i++)
        if (strcmp(I->globals[i].name, name) == 0)
            return i;
    return -1;
}

static int find_local(FnScope *fs, const char *name)
{
    for (int i = fs->nbinds - 1; i >= 0; i--)
        if (strcmp(fs->binds[i].name, name) == 0)
            return fs->binds[i].slot;
    return -1;
}

/* A new local slot bound to name (the binding is visible until its block ends). */
static int bind_local(Rv *r, const char *name)
{
    FnScope *fs = r->fs;
    if (fs->nbinds == fs->cap) {
        int ncap = fs->cap ? fs->cap * 2 : 16;
        Binding *nb = ast_alloc(r->I->cur_src->arena, sizeof(Binding) * (size_t)ncap);
        if (!nb)
            interp_raise(r->I, 70, NULL, "out of memory");
        if (fs->nbinds)
            memcpy(nb, fs->binds, sizeof(Binding) * (size_t)fs->nbinds);
        fs->binds = nb;
        fs->cap = ncap;
    }
    int slot = fs->nslots++;
    fs->binds[fs->nbinds].name = name;
    fs->binds[fs->nbinds].slot = slot;
    fs->nbinds++;
    return slot;
}

static int hidden_slot(Rv *r)
{
    return r->fs->nslots++;
}

/* Levenshtein distance, capped (for "did you mean"). */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 30 || lb > 30)
        return 99;
    int d[32], prev;
    for (int j = 0; j <= lb; j++)
        d[j] = j;
    for (int i = 1; i <= la; i++) {
        prev = d[0];
        d[0] = i;
        for (int j = 1; j <= lb; j++) {
            int cur = d[j];
            int sub = prev + (a[i - 1] != b[j - 1]);
            int best = d[j] + 1 < d[j - 1] + 1 ? d[j] + 1 : d[j - 1] + 1;
            d[j] = sub < best ? sub : best;
            prev = cur;
        }
    }
    return d[lb];
}

typedef struct Suggest {
    const char *target;
    const char *best;
    int dist;
} Suggest;

static void consider(Suggest *s, const char *name)
{
    int d = edit_distance(s->target, name);
    if (d < s->dist) {
        s->dist = d;
        s->best = name;
    }
}

static void consider_cb(void *ud, const char *name)
{
    consider(ud, name);
}

/* Raise "undefined variable 'x'", with a close name as a hint. */
_Noreturn static void undefined(Rv *r, const Ast *n, const char *what)
{
    const char *habit = bi_habit_hint(n->str);
    if (habit)
        interp_raise(r->I, 65, n, "undefined %s '%s' (%s)", what, n->str, habit);
    Suggest s = {n->str, NULL, 3};
    for (FnScope *fs = r->fs; fs; fs = fs->outer)
        for (int i = 0; i < fs->nbinds; i++)
            consider(&s, fs->binds[i].name);
    for (int i = 0; i < r->I->nglobals; i++)
        consider(&s, r->I->globals[i].name);
    bi_suggest_names(r->I, consider_cb, &s);
    size_t len = strlen(n->str);
    if (s.best && (size_t)s.dist * 3 <= len + 1)
        interp_raise(r->I, 65, n, "undefined %s '%s' (did you mean '%s'?)", what, n->str, s.best);
    interp_raise(r->I, 65, n, "undefined %s '%s'", what, n->str);
}

/* Bind an identifier use to where it lives. */
static void resolve_name(Rv *r, Ast *n, const char *what)
{
    int slot = find_local(r->fs, n->str);
    if (slot >= 0) {
        n->scope = SC_LOCAL;
        n->slot = slot;
        return;
    }
    for (FnScope *fs = r->fs->outer; fs; fs = fs->outer)
        if (find_local(fs, n->str) >= 0)
            rv_error(r, n,
                     "'%s' is a local variable of an enclosing block; functions can only use "
                     "their own variables and globals",
                     n->str);
    int g = find_global(r->I, n->str);
    if (g >= 0) {
        n->scope = SC_GLOBAL;
        n->slot = g;
        return;
    }
    const BiConst *c = bi_lookup_const(r->I, n->str);
    if (c) {
        n->scope = SC_CONST;
        n->ref = (void *)c;
        return;
    }
    const Builtin *b = bi_lookup(r->I, n->str);
    if (b) {
        n->scope = SC_BUILTIN;
        n->ref = (void *)b;
        return;
    }
    undefined(r, n, what);
}

/* {====== Expressions ======} */

static void resolve_items(Rv *r, Ast *n)
{
    for (int i = 0; i < n->nitems; i++)
        resolve_expr(r, n->items[i]);
}

static void resolve_call(Rv *r, Ast *n)
{
    if (n->a->kind == AST_IDENT)
        resolve_name(r, n->a, "function");
    else
        resolve_expr(r, n->a);
    for (int i = 0; i < n->nitems; i++) {
        Ast *arg = n->items[i];
        resolve_expr(r, arg->kind == AST_NAMED ? arg->a : arg);
        for (int j = 0; arg->kind == AST_NAMED && j < i; j++)
            if (n->items[j]->kind == AST_NAMED && strcmp(n->items[j]->str, arg->str) == 0)
                rv_error(r, arg, "argument '%s' given twice", arg->str);
        if (arg->kind != AST_NAMED && i > 0 && n->items[i - 1]->kind == AST_NAMED)
            rv_error(r, arg, "positional argument after named argument%s", "");
    }
    if (n->b) {
        /* a trailing block runs in the caller's scope and may break/continue */
        r->fs->loops++;
        resolve_block(r, n->b);
        r->fs->loops--;
    }
}

static void resolve_expr(Rv *r, Ast *n)
{
    if (++r->depth > RV_MAX_DEPTH)
        rv_error(r, n, "expression nested too deeply%s", "");
    switch (n->kind) {
    case AST_IDENT: resolve_name(r, n, "variable"); break;
    case AST_LIST:
    case AST_TUPLE: resolve_items(r, n); break;
    case AST_RANGE:
    case AST_BINARY:
    case AST_INDEX:
        resolve_expr(r, n->a);
        resolve_expr(r, n->b);
        break;
    case AST_UNARY:
    case AST_FIELD:
    case AST_ADDR: resolve_expr(r, n->a); break;
    case AST_CALL: resolve_call(r, n); break;
    case AST_NAMED:
        rv_error(r, n, "named argument '%s' outside a call", n->str);
    default: break; /* literals */
    }
    r->depth--;
}

/* {====== Statements ======} */

static void resolve_target(Rv *r, Ast *t, bool declare_if_new)
{
    if (t->kind == AST_INDEX) {
        resolve_expr(r, t);
        return;
    }
    if (t->kind != AST_IDENT)
        rv_error(r, t, "cannot assign to this expression%s", "");
    if (declare_if_new && find_local(r->fs, t->str) < 0 && find_global(r->I, t->str) < 0 &&
        !bi_lookup_const(r->I, t->str)) {
        t->scope = SC_LOCAL; /* C-style for (i = 0; ...) declares i */
        t->slot = bind_local(r, t->str);
        return;
    }
    int slot = find_local(r->fs, t->str);
    if (slot < 0 && find_global(r->I, t->str) < 0) {
        if (bi_lookup_const(r->I, t->str))
            rv_error(r, t, "cannot assign to the constant '%s'", t->str);
        if (bi_lookup(r->I, t->str))
            rv_error(r, t, "cannot assign to the builtin '%s' (declare a variable with let)",
                     t->str);
        rv_error(r, t, "assignment to undeclared variable '%s' (declare it with 'let')", t->str);
    }
    resolve_name(r, t, "variable");
}

/* let at the chunk's top level makes a global; anywhere else a local. */
static void resolve_let(Rv *r, Ast *n)
{
    for (Ast *d = n; d; d = NULL) {
        if (d->a)
            resolve_expr(r, d->a);
        if (!r->fs->is_fn && r->fs->blocks == 0) {
            d->scope = SC_GLOBAL;
            d->slot = rv_global(r->I, d->str);
        } else {
            d->scope = SC_LOCAL;
            d->slot = bind_local(r, d->str);
        }
    }
    for (int i = 0; i < n->nitems; i++)
        resolve_let(r, n->items[i]);
}

static void resolve_fn(Rv *r, Ast *n)
{
    if (r->fs->is_fn || r->fs->blocks > 0) {
        n->scope = SC_LOCAL;
        n->slot = bind_local(r, n->str);
    } else {
        n->scope = SC_GLOBAL;
        n->slot = rv_global(r->I, n->str);
    }
    FnScope fs = {.outer = r->fs, .is_fn = true, .blocks = 1};
    r->fs = &fs;
    for (int i = 0; i < n->nitems; i++) {
        Ast *p = n->items[i];
        for (int j = 0; j < i; j++)
            if (strcmp(n->items[j]->str, p->str) == 0)
                rv_error(r, p, "parameter '%s' declared twice", p->str);
        if (p->a)
            resolve_expr(r, p->a);
        else if (i > 0 && n->items[i - 1]->a)
            rv_error(r, p, "parameter '%s' without a default follows one with a default", p->str);
        p->slot = bind_local(r, p->str);
    }
    resolve_block(r, n->a);
    n->nslots = fs.nslots;
    r->fs = fs.outer;
}

static void resolve_for_in(Rv *r, Ast *n)
{
    resolve_expr(r, n->a);
    if (n->c)
        resolve_expr(r, n->c);
    int mark = r->fs->nbinds;
    r->fs->blocks++;
    n->nslots = hidden_slot(r); /* keeps the iterable alive */
    n->slot = bind_local(r, n->str);
    r->fs->loops++;
    resolve_block(r, n->b);
    r->fs->loops--;
    r->fs->blocks--;
    r->fs->nbinds = mark;
}

static void resolve_for_c(Rv *r, Ast *n)
{
    int mark = r->fs->nbinds;
    r->fs->blocks++;
    if (n->a) {
        if (n->a->kind == AST_LET)
            resolve_let(r, n->a);
        else {
            resolve_expr(r, n->a->b);
            resolve_target(r, n->a->a, true);
        }
    }
    if (n->b)
        resolve_expr(r, n->b);
    r->fs->loops++;
    resolve_block(r, n->d);
    if (n->c)
        resolve_stmt(r, n->c);
    r->fs->loops--;
    r->fs->blocks--;
    r->fs->nbinds = mark;
}

static void resolve_block(Rv *r, Ast *block)
{
    int mark = r->fs->nbinds;
    r->fs->blocks++;
    for (int i = 0; i < block->nitems; i++)
        resolve_stmt(r, block->items[i]);
    r->fs->blocks--;
    r->fs->nbinds = mark;
}

static void resolve_jump(Rv *r, Ast *n)
{
    if (n->kind == AST_RETURN) {
        if (!r->fs->is_fn)
            rv_error(r, n, "'return' outside a function%s", "");
        if (n->a)
            resolve_expr(r, n->a);
    } else if (r->fs->loops == 0) {
        rv_error(r, n, "'%s' outside a loop", n->kind == AST_BREAK ? "break" : "continue");
    }
}

static void resolve_stmt(Rv *r, Ast *n)
{
    if (++r->depth > RV_MAX_DEPTH)
        rv_error(r, n, "statements nested too deeply%s", "");
    switch (n->kind) {
    case AST_LET: resolve_let(r, n); break;
    case AST_ASSIGN:
        resolve_expr(r, n->b);
        resolve_target(r, n->a, false);
        break;
    case AST_INCDEC: resolve_target(r, n->a, false); break;
    case AST_EXPR: resolve_expr(r, n->a); break;
    case AST_IF:
        resolve_expr(r, n->a);
        resolve_block(r, n->b);
        if (n->c)
            n->c->kind == AST_IF ? resolve_stmt(r, n->c) : resolve_block(r, n->c);
        break;
    case AST_WHILE:
        resolve_expr(r, n->a);
        r->fs->loops++;
        resolve_block(r, n->b);
        r->fs->loops--;
        break;
    case AST_FOR_IN: resolve_for_in(r, n); break;
    case AST_FOR_C: resolve_for_c(r, n); break;
    case AST_BREAK:
    case AST_CONTINUE:
    case AST_RETURN: resolve_jump(r, n); break;
    case AST_FN: resolve_fn(r, n); break;
    case AST_WITH:
        resolve_items(r, n);
        resolve_block(r, n->a);
        break;
    case AST_BLOCK: resolve_block(r, n); break;
    default: rv_error(r, n, "unexpected %s statement", ast_kind_name(n->kind));
    }
    r->depth--;
}

/* Declare the chunk's top-level lets and fns first, so functions can use
 * globals and each other whatever the order of definition. */
static void hoist(Interp *I, Ast *root)
{
    for (int i = 0; i < root->nitems; i++) {
        Ast *s = root->items[i];
        if (s->kind == AST_FN)
            rv_global(I, s->str);
        for (Ast *d = s->kind == AST_LET ? s : NULL; d; d = NULL) {
            rv_global(I, d->str);
            for (int k = 0; k < d->nitems; k++)
                rv_global(I, d->items[k]->str);
        }
    }
}

void rv_resolve_chunk(Interp *I, Ast *root)
{
    hoist(I, root);
    FnScope fs = {0};
    Rv r = {I, &fs, 0};
    for (int i = 0; i < root->nitems; i++)
        resolve_stmt(&r, root->items[i]);
    root->nslots = fs.nslots;
}
