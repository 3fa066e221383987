#ifndef GFX_LINT_H
#define GFX_LINT_H
/*
 * lint: warnings about a resolved chunk, found before it runs and printed
 * through diag_warning on standard error; the chunk still runs. They point
 * at code that runs without an error but cannot mean what it says:
 *   - a value computed and never used at statement level (`x == 5`, a call
 *     of a builtin whose value is all it does, such as sin(30), resize(img)
 *     or load("a.png"));
 *   - a transform statement (translate(...), rotate(...)) as the last
 *     statement of a block, where it lasts until the block's end, at once;
 *   - p5.js's setup() or draw() defined and never called;
 *   - a division in the initial value of a variable declared with C's int
 *     (C would drop the fraction; here the variable keeps it).
 * Not for the REPL, which prints the value of a bare expression.
 */
#include "interp.h"

/* Warn about root, the chunk of I->cur_src (after resolving). */
void lint_chunk(Interp *I, const Ast *root);

#endif
