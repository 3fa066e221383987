#ifndef GFX_EVAL_H
#define GFX_EVAL_H
/*
 * eval: the tree-walking evaluator. Statements return an exit status
 * (normal, break, continue, return); expressions return a Value. Names are
 * already bound by resolve.c, so variables are frame or global slots.
 *
 * GC discipline: collection happens only at safe points (loop iterations,
 * function entry). Any object value the evaluator holds in a C variable
 * while evaluating something that may reach a safe point is pushed on the
 * value stack first.
 */
#include "interp.h"

enum { EV_NORMAL = 0, EV_BREAK, EV_CONTINUE, EV_RETURN };

/* Evaluate an expression. */
Value ev_eval(Interp *I, const Ast *n);

/* Run a statement / a block in the current frame. */
int ev_exec(Interp *I, const Ast *n);
int ev_exec_block(Interp *I, const Ast *block);

/* Choose every node's handler (after resolving, before running). */
void ev_prepare(Ast *n);

/* Run a resolved chunk in a new top-level frame; repl echoes the values of
 * top-level expression statements. */
void ev_run_chunk(Interp *I, const Ast *root, bool repl);

/* Call a function value (user fn or builtin) with positional arguments,
 * from C; at is the node blamed for errors. */
Value ev_call_value(Interp *I, Value fn, const Value *args, int nargs, const Ast *at);

/* Apply a with-item (transform, colour, nil) to the graphics state. */
void ev_apply_state(Interp *I, Value v, const Ast *at);

/* Save / restore the graphics state (push/pop and with). */
void ev_gpush(Interp *I);
void ev_gpop(Interp *I, const Ast *at);

/* a op b with every operator rule (numbers, strings, points, transforms);
 * at is blamed for errors. */
Value ev_binop(Interp *I, const Ast *at, int op, Value a, Value b);

/* The 4x4 form of a 2D uniform scale (for combining with 3D transforms). */
void ev_uniform3(double k, double m[16]);

/* 3x3 / 4x4 row-major matrix product out = a * b (out may alias neither). */
void ev_mat_mul(int n, const double *a, const double *b, double *out);

#endif
