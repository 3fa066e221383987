#ifndef GFX_RESOLVE_H
#define GFX_RESOLVE_H
/*
 * resolve: the pass between parsing and evaluation. It binds every name to
 * a frame slot, a global, a constant or a builtin (so the evaluator never
 * looks names up), sizes frames, checks break/continue/return placement and
 * assignment targets, and limits nesting depth. Errors are raised through
 * the interpreter (class 65, like syntax errors) with the node's span.
 *
 * It writes only the resolver fields of the AST (slot, scope, nslots, ref).
 */
#include "interp.h"

/* Where a name lives (Ast.scope). */
enum {
    SC_LOCAL = 1,   /* slot in the current frame */
    SC_GLOBAL = 2,  /* slot in I->globals */
    SC_CONST = 3,   /* ref = const BiConst * */
    SC_BUILTIN = 4  /* ref = const Builtin * */
};

/* Resolve a chunk's root block. Top-level lets and fns become globals
 * (declared before anything runs, so functions may be called before their
 * definition); root->nslots is the size of the chunk's own frame. */
void rv_resolve_chunk(Interp *I, Ast *root);

/* Index of the global called name, declaring it (as undefined) if new. */
int rv_global(Interp *I, const char *name);

/* The position of the parameter called name of a resolved AST_FN, or -1
 * (constant time: the resolver indexed the names in fn->ref). */
int rv_param_index(const Ast *fn, const char *name);

#endif
