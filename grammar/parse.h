#ifndef GFX_PARSE_H
#define GFX_PARSE_H
/*
 * parse: the grammar's one public entry point. Turns source text into an
 * AST (a block of statements) or one located diagnostic.
 *
 * Ownership: the AST lives in the arena the caller passes; free the arena
 * (ast_arena_free) when the AST is no longer needed. The source text must
 * stay alive only for the duration of the call.
 */
#include "ast.h"

#include <stdbool.h>
#include <stddef.h>

/* A syntax error: where, and what went wrong. */
typedef struct ParseDiag {
    SrcLoc loc;        /* the offending token (at end of input for EOF) */
    char msg[320];     /* "unexpected ')', expected name or number" */
} ParseDiag;

typedef struct ParseResult {
    Ast *root;         /* AST_BLOCK of the program, or NULL on error */
    bool failed;       /* a syntax error (or out of memory) stopped the parse */
    bool incomplete;   /* the error is only that input ended early (REPL: read more) */
    ParseDiag diag;    /* the error, if failed */
} ParseResult;

/* Parse src (len bytes; need not be NUL-terminated) into ar. */
void gfx_parse(AstArena *ar, const char *src, size_t len, ParseResult *out);

#endif
