#ifndef GFX_PARSE_IMPL_H
#define GFX_PARSE_IMPL_H
/*
 * parse_impl: what the scanner, the parser and parse.c share inside
 * grammar/. Nothing outside grammar/ includes this.
 */
#include "ast.h"
#include "parse.h"
#include "parser.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

enum { PARSE_MAX_NEST = 256 };

struct ParseCtx {
    AstArena *ar;           /* where nodes go */
    Ast *result;            /* set by the start rule */
    ParseResult *out;       /* diagnostics go here */
    SrcLoc comment_start;   /* where an open block comment began */
    YYLTYPE pos;            /* the scanner's position (end of the last token) */
    YYLTYPE prev;           /* the last token that was not a newline */
    /* token filter state (parse.c) */
    char nest[PARSE_MAX_NEST]; /* open brackets: '(' '[' '{' */
    YYLTYPE nest_loc[PARSE_MAX_NEST]; /* where each was opened */
    int depth;              /* entries used in nest */
    int last;               /* previous token returned to the parser */
    bool have_peek;         /* a token was read ahead */
    int peek;               /* the read-ahead token ... */
    YYSTYPE peek_val;       /* ... its value ... */
    YYLTYPE peek_loc;       /* ... and its location */
    bool eof_sent;          /* the implicit final newline was produced */
    bool out_of_memory;     /* an action could not allocate a node */
};

/* The raw flex scanner (lexer.l). */
int gfx_rawlex(YYSTYPE *lval, YYLTYPE *lloc, yyscan_t scanner);

/* Record a lexical error at loc (only the first error is kept).
 * incomplete: the error is that input ended inside a token or comment. */
void parse_lex_error(ParseCtx *ctx, const YYLTYPE *loc, const char *msg, int incomplete);
void parse_bad_char(ParseCtx *ctx, const YYLTYPE *loc, int c);
void parse_error_at(ParseCtx *ctx, const YYLTYPE *loc, const char *msg, int incomplete);

/* Format "unexpected GOT, expected A, B or C" (names may be empty). */
void parse_syntax_error(ParseCtx *ctx, const YYLTYPE *loc, const char *got, bool at_eof,
                        const char *const *names, int n);

/* Choose which expected-token names to show (all if few, else the
 * structural ones); returns how many were stored in out (at most max). */
int parse_pick_expected(const char *const *all, int n, const char **out, int max);

/* Arena string copy for the scanner. */
char *parse_strdup(ParseCtx *ctx, const char *s, size_t n);

/* Unescape a quoted literal (with its quotes) into an AST_STR node, or
 * report a bad escape and return NULL. */
Ast *parse_string_literal(ParseCtx *ctx, const char *text, size_t len, const YYLTYPE *loc);

#endif
