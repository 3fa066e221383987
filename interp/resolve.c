/* resolve: bind names to slots before evaluation (see resolve.h). */
#include "resolve.h"

#include "builtins.h"

#include <string.h>

enum { RV_MAX_DEPTH = 200 };

/* A local variable: visible from its declaration to the end of its block.
 * Every visible binding of every enclosing frame is on one stack (Rv.binds,
 * innermost last) and in a chained hash by name, so a lookup costs the same
 * however many variables a script declares. */
typedef struct Binding {
    const char *name;
    const struct FnScope *fs; /* the frame it is a slot of */
    uint32_t hash;            /* of name */
    int slot;
    int next;                 /* the older binding in the same bucket, or -1 */
} Binding;

/* The scope of one frame: a function body or the chunk's own code. */
typedef struct FnScope {
    struct FnScope *outer;
    int nslots;         /* frame size so far */
    int loops;          /* enclosing loops (and block calls) */
    bool is_fn;         /* a function body: return is allowed */
    int blocks;         /* nesting of blocks; 0 = chunk top level */
} FnScope;

typedef struct Rv {
    Interp *I;
    FnScope *fs;
    int depth;          /* expression / statement nesting */
    Binding *binds;     /* visible locals of every enclosing frame, innermost last */
    int nbinds, cap;
    int *bucket;        /* newest binding of each hash bucket, or -1 */
    int nbucket;        /* a power of two */
    unsigned work;      /* nodes resolved since the last step was counted */
} Rv;

static void resolve_stmt(Rv *r, Ast *n);
static void resolve_expr(Rv *r, Ast *n);
static void resolve_block(Rv *r, Ast *block);

_Noreturn static void rv_error(Rv *r, const Ast *at, const char *fmt, const char *name)
{
    interp_raise(r->I, 65, at, fmt, name);
}

/* Resolving costs one step per 64 nodes, so the step and time limits hold
 * before the script runs too (a script of 100,000 lets is 400,000 nodes). */
static void rv_tick(Rv *r)
{
    if (++r->work == 64) {
        r->work = 0;
        interp_steps(r->I, 1);
    }
}

static uint32_t name_hash(const char *s)
{
    return val_hash(s, strlen(s));
}

/* {====== Globals ======}
 * I->global_index is an open-addressing table of global numbers + 1 (0 is
 * empty), at most half full. */

static int *global_slot(Interp *I, const char *name, uint32_t h)
{
    uint32_t mask = (uint32_t)I->global_index_cap - 1;
    for (uint32_t i = h & mask;; i = (i + 1) & mask) {
        int *e = &I->global_index[i];
        if (*e == 0 || strcmp(I->globals[*e - 1].name, name) == 0)
            return e;
    }
}

static void grow_global_index(Interp *I)
{
    int ncap = I->global_index_cap ? I->global_index_cap * 2 : 256;
    int *old = I->global_index, ocap = I->global_index_cap;
    I->global_index = gfx_alloc(I, sizeof(int) * (size_t)ncap);
    memset(I->global_index, 0, sizeof(int) * (size_t)ncap);
    I->global_index_cap = ncap;
    for (int i = 0; i < I->nglobals; i++)
        *global_slot(I, I->globals[i].name, name_hash(I->globals[i].name)) = i + 1;
    gfx_free(I, old, sizeof(int) * (size_t)ocap);
}

static int find_global(Interp *I, const char *name)
{
    if (!I->global_index_cap)
        return -1;
    return *global_slot(I, name, name_hash(name)) - 1;
}

int rv_global(Interp *I, const char *name)
{
    int g = find_global(I, name);
    if (g >= 0)
        return g;
    if (2 * (I->nglobals + 1) > I->global_index_cap)
        grow_global_index(I);
    if (I->nglobals == I->cap_globals) {
        int ncap = I->cap_globals ? I->cap_globals * 2 : 64;
        I->globals = gfx_realloc(I, I->globals, sizeof(Global) * (size_t)I->cap_globals,
                                 sizeof(Global) * (size_t)ncap);
        I->cap_globals = ncap;
    }
    Global *gl = &I->globals[I->nglobals];
    gl->name = name;
    gl->value = val_undef();
    gl->from_cli = false;
    *global_slot(I, name, name_hash(name)) = I->nglobals + 1;
    return I->nglobals++;
}

/* {====== Locals ======} */

static void *rv_alloc(Rv *r, size_t n)
{
    void *p = ast_alloc(r->I->cur_src->arena, n);
    if (!p)
        interp_raise(r->I, 70, NULL, "out of memory");
    return p;
}

/* Twice as many buckets, the chains rebuilt oldest first. */
static void rehash(Rv *r)
{
    int n = r->nbucket ? r->nbucket * 2 : 64;
    r->bucket = rv_alloc(r, sizeof(int) * (size_t)n);
    r->nbucket = n;
    memset(r->bucket, 0xff, sizeof(int) * (size_t)n); /* all -1 */
    for (int i = 0; i < r->nbinds; i++) {
        int *head = &r->bucket[r->binds[i].hash & (uint32_t)(n - 1)];
        r->binds[i].next = *head;
        *head = i;
    }
}

/* The innermost visible binding of name, in any enclosing frame, or NULL. */
static const Binding *lookup(const Rv *r, const char *name)
{
    if (!r->nbucket)
        return NULL;
    uint32_t h = name_hash(name);
    for (int i = r->bucket[h & (uint32_t)(r->nbucket - 1)]; i >= 0; i = r->binds[i].next)
        if (r->binds[i].hash == h && strcmp(r->binds[i].name, name) == 0)
            return &r->binds[i];
    return NULL;
}

/* The slot of name in the current frame, or -1. */
static int find_local(const Rv *r, const char *name)
{
    const Binding *b = lookup(r, name);
    return b && b->fs == r->fs ? b->slot : -1;
}

/* A new local slot bound to name (the binding is visible until its block ends). */
static int bind_local(Rv *r, const char *name)
{
    if (r->nbinds == r->cap) {
        int ncap = r->cap ? r->cap * 2 : 64;
        Binding *nb = rv_alloc(r, sizeof(Binding) * (size_t)ncap);
        if (r->nbinds)
            memcpy(nb, r->binds, sizeof(Binding) * (size_t)r->nbinds);
        r->binds = nb;
        r->cap = ncap;
    }
    if (r->nbinds >= r->nbucket)
        rehash(r);
    Binding *b = &r->binds[r->nbinds];
    b->name = name;
    b->fs = r->fs;
    b->hash = name_hash(name);
    b->slot = r->fs->nslots++;
    int *head = &r->bucket[b->hash & (uint32_t)(r->nbucket - 1)];
    b->next = *head;
    *head = r->nbinds++;
    return b->slot;
}

/* End the bindings made since mark (a block or a function ends). The newest
 * binding heads its bucket, so unlinking from the top is exact. */
static void unbind_to(Rv *r, int mark)
{
    while (r->nbinds > mark) {
        const Binding *b = &r->binds[--r->nbinds];
        r->bucket[b->hash & (uint32_t)(r->nbucket - 1)] = b->next;
    }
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
    for (int i = 0; i < r->nbinds; i++)
        consider(&s, r->binds[i].name);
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
    const Binding *b = lookup(r, n->str);
    if (b && b->fs == r->fs) {
        n->scope = SC_LOCAL;
        n->slot = b->slot;
        return;
    }
    if (b)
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
    const Builtin *bi = bi_lookup(r->I, n->str);
    if (bi) {
        n->scope = SC_BUILTIN;
        n->ref = (void *)bi;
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

/* Names of parameters or named arguments by hash: slots hold an item's
 * index + 1 (0 is empty); at most half full. */
typedef struct NameIndex {
    uint32_t mask;
    int slot[];
} NameIndex;

/* The slot of name in ix: the item that has it, or the empty slot for it. */
static int *name_slot(const NameIndex *ix, Ast *const *items, const char *name)
{
    uint32_t k = name_hash(name) & ix->mask;
    while (ix->slot[k] && strcmp(items[ix->slot[k] - 1]->str, name) != 0)
        k = (k + 1) & ix->mask;
    return (int *)&ix->slot[k];
}

/* Index the names of items (only the AST_NAMED ones when only_named); *twice
 * receives the index of the first item whose name an earlier one already
 * has, or -1. Linear time: a function or a call may have any number. */
static NameIndex *index_names(Rv *r, Ast **items, int n, bool only_named, int *twice)
{
    uint32_t cap = 16;
    while (cap < 2 * (uint32_t)n)
        cap *= 2;
    NameIndex *ix = rv_alloc(r, sizeof(NameIndex) + sizeof(int) * cap);
    ix->mask = cap - 1;
    *twice = -1;
    for (int i = 0; i < n; i++) {
        if (only_named && items[i]->kind != AST_NAMED)
            continue;
        int *e = name_slot(ix, items, items[i]->str);
        if (*e && *twice < 0)
            *twice = i;
        if (!*e)
            *e = i + 1;
    }
    return ix;
}

int rv_param_index(const Ast *fn, const char *name)
{
    if (!fn->ref) {
        for (int i = 0; i < fn->nitems; i++)
            if (strcmp(fn->items[i]->str, name) == 0)
                return i;
        return -1;
    }
    return *name_slot(fn->ref, fn->items, name) - 1;
}

static int count_named(const Ast *call)
{
    int k = 0;
    for (int i = 0; i < call->nitems; i++)
        k += call->items[i]->kind == AST_NAMED;
    return k;
}

static void resolve_call(Rv *r, Ast *n)
{
    if (n->a->kind == AST_IDENT)
        resolve_name(r, n->a, "function");
    else
        resolve_expr(r, n->a);
    int twice = -1;
    if (count_named(n) > 1)
        index_names(r, n->items, n->nitems, true, &twice);
    for (int i = 0; i < n->nitems; i++) {
        Ast *arg = n->items[i];
        resolve_expr(r, arg->kind == AST_NAMED ? arg->a : arg);
        if (i == twice)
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
    rv_tick(r);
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
    if (declare_if_new && find_local(r, t->str) < 0 && find_global(r->I, t->str) < 0 &&
        !bi_lookup_const(r->I, t->str)) {
        t->scope = SC_LOCAL; /* C-style for (i = 0; ...) declares i */
        t->slot = bind_local(r, t->str);
        return;
    }
    int slot = find_local(r, t->str);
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
    int mark = r->nbinds;
    int twice = -1;
    n->ref = n->nitems > 1 ? index_names(r, n->items, n->nitems, false, &twice) : NULL;
    for (int i = 0; i < n->nitems; i++) {
        Ast *p = n->items[i];
        if (i == twice)
            rv_error(r, p, "parameter '%s' declared twice", p->str);
        if (p->a)
            resolve_expr(r, p->a);
        else if (i > 0 && n->items[i - 1]->a)
            rv_error(r, p, "parameter '%s' without a default follows one with a default", p->str);
        p->slot = bind_local(r, p->str);
    }
    resolve_block(r, n->a);
    unbind_to(r, mark);
    n->nslots = fs.nslots;
    r->fs = fs.outer;
}

static void resolve_for_in(Rv *r, Ast *n)
{
    resolve_expr(r, n->a);
    if (n->c)
        resolve_expr(r, n->c);
    int mark = r->nbinds;
    r->fs->blocks++;
    n->nslots = hidden_slot(r); /* keeps the iterable alive */
    n->slot = bind_local(r, n->str);
    r->fs->loops++;
    resolve_block(r, n->b);
    r->fs->loops--;
    r->fs->blocks--;
    unbind_to(r, mark);
}

static void resolve_for_c(Rv *r, Ast *n)
{
    int mark = r->nbinds;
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
    unbind_to(r, mark);
}

static void resolve_block(Rv *r, Ast *block)
{
    int mark = r->nbinds;
    r->fs->blocks++;
    for (int i = 0; i < block->nitems; i++)
        resolve_stmt(r, block->items[i]);
    r->fs->blocks--;
    unbind_to(r, mark);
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
    rv_tick(r);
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
    case AST_IF: /* an else-if chain in a loop: it is as long as it is deep */
        for (Ast *c = n; c; c = c->c && c->c->kind == AST_IF ? c->c : NULL) {
            rv_tick(r);
            resolve_expr(r, c->a);
            resolve_block(r, c->b);
            if (c->c && c->c->kind != AST_IF)
                resolve_block(r, c->c);
        }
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
    Rv r = {.I = I, .fs = &fs};
    for (int i = 0; i < root->nitems; i++) {
        I->cur_stmt = root->items[i]; /* where a limit reached while resolving points */
        resolve_stmt(&r, root->items[i]);
    }
    root->nslots = fs.nslots;
}
