/* parser.y: the gfxlab grammar (pure, reentrant, with locations).
 *
 * Actions only build AST nodes, stamped with @$. Statements end with an
 * explicit token (newline or ';'); compound statements end at their '}'.
 * There are no error-recovery rules: the first syntax error is reported
 * (with what was expected) and the parse stops, so a student sees one clear
 * message and the REPL can tell "incomplete" (the error is at end of input)
 * from "wrong".
 *
 * All nodes belong to the parse's AstArena, which frees them whatever
 * happens; the %destructor below states that nothing is owned by the stack.
 */
%code requires {
#include "ast.h"
typedef struct ParseCtx ParseCtx;
#ifndef YY_TYPEDEF_YY_SCANNER_T
#define YY_TYPEDEF_YY_SCANNER_T
typedef void *yyscan_t;
#endif
#define YYLTYPE SrcLoc
#define YYLTYPE_IS_DECLARED 1
#define YYLTYPE_IS_TRIVIAL 1
}

%code provides {
int yylex(YYSTYPE *lval, YYLTYPE *lloc, yyscan_t scanner, ParseCtx *ctx);
}

%code {
#include "parse_impl.h"
/* Build a node or give up with "out of memory". */
#define MK(dst, kind, loc)                                  \
    do {                                                    \
        if (!((dst) = ast_new(ctx->ar, (kind), (loc))))     \
            NOMEM();                                        \
    } while (0)
#define PUSH(n, child)                                      \
    do {                                                    \
        if (!ast_push(ctx->ar, (n), (child)))               \
            NOMEM();                                        \
    } while (0)
/* Out of memory in an action (bison's own stack running out is the other
 * way to "memory exhausted": see yyerror). */
#define NOMEM()                                             \
    do {                                                    \
        ctx->out_of_memory = true;                          \
        YYNOMEM;                                            \
    } while (0)
static void yyerror(YYLTYPE *loc, yyscan_t scanner, ParseCtx *ctx, const char *msg);
}

%define api.pure full
%define api.token.prefix {TOK_}
%define api.value.type union
%define parse.error custom
%define parse.lac full
%locations
%param {yyscan_t scanner} {ParseCtx *ctx}
%initial-action { @$ = (SrcLoc){1, 1, 1, 1}; }
%expect 0

%token <double> NUMBER "number"
%token <Ast *> STRING "string"
%token <char *> IDENT "name"
%token <char *> COLOR "colour literal"
%token NEWLINE "newline"
%token LET "'let'" FN "'fn'" IF "'if'" ELSE "'else'" WHILE "'while'" FOR "'for'"
%token IN "'in'" STEP "'step'" BREAK "'break'" CONTINUE "'continue'" RETURN "'return'"
%token WITH "'with'" TRUE "'true'" FALSE "'false'" NIL "'nil'" CTYPE "type name"
%token EQ "'=='" NE "'!='" LE "'<='" GE "'>='" ANDAND "'&&'" OROR "'||'" NOT "'!'"
%token POW "'**'" DOTDOT "'..'" INC "'++'" DEC "'--'"
%token ADD_ASSIGN "'+='" SUB_ASSIGN "'-='" MUL_ASSIGN "'*='" DIV_ASSIGN "'/='"
%token MOD_ASSIGN "'%='"

%type <Ast *> stmts block simple compound if_stmt if_chain for_stmt for_init for_update
%type <Ast *> opt_expr decls decl params param_list param with_items expr postfix primary
%type <Ast *> args arg_list arg elems
%type <int> assign_op

%destructor { (void)$$; /* arena-owned */ } <Ast *> <char *>

%left OROR
%left ANDAND
%nonassoc EQ NE
%nonassoc '<' LE '>' GE
%nonassoc DOTDOT
%left '+' '-'
%left '*' '/' '%'
%precedence UMINUS
%right POW

%%

program
    : stmts                         { ctx->result = $1; }
    ;

stmts
    : %empty                        { MK($$, AST_BLOCK, @$); }
    | stmts term                    { $$ = $1; }
    | stmts simple term             { $$ = $1; PUSH($$, $2); }
    | stmts compound                { $$ = $1; PUSH($$, $2); }
    ;

term
    : NEWLINE
    | ';'
    ;

block
    : '{' stmts '}'                 { $$ = $2; $$->loc = @$; }
    | '{' stmts simple '}'          { $$ = $2; PUSH($$, $3); $$->loc = @$; }
    ;

simple
    : LET IDENT '=' expr            { MK($$, AST_LET, @$); $$->str = $2; $$->a = $4; }
    | LET IDENT                     { MK($$, AST_LET, @$); $$->str = $2; }
    | ctypes decls                  { $$ = $2; $$->loc = @$; }
    | postfix '=' expr              { MK($$, AST_ASSIGN, @$); $$->a = $1; $$->b = $3; $$->op = '='; }
    | postfix assign_op expr        { MK($$, AST_ASSIGN, @$); $$->a = $1; $$->b = $3; $$->op = $2; }
    | postfix INC                   { MK($$, AST_INCDEC, @$); $$->a = $1; $$->op = '+'; }
    | postfix DEC                   { MK($$, AST_INCDEC, @$); $$->a = $1; $$->op = '-'; }
    | INC postfix                   { MK($$, AST_INCDEC, @$); $$->a = $2; $$->op = '+'; }
    | DEC postfix                   { MK($$, AST_INCDEC, @$); $$->a = $2; $$->op = '-'; }
    | expr                          { MK($$, AST_EXPR, @$); $$->a = $1; }
    | BREAK                         { MK($$, AST_BREAK, @$); }
    | CONTINUE                      { MK($$, AST_CONTINUE, @$); }
    | RETURN                        { MK($$, AST_RETURN, @$); }
    | RETURN expr                   { MK($$, AST_RETURN, @$); $$->a = $2; }
    ;

ctypes
    : CTYPE
    | ctypes CTYPE
    ;

/* C declarations (int a = 1, b;) become a chain of lets. */
decls
    : decl                          { $$ = $1; }
    | decls ',' decl                { $$ = $1; PUSH($$, $3); }
    ;

decl
    : IDENT                         { MK($$, AST_LET, @$); $$->str = $1; }
    | IDENT '=' expr                { MK($$, AST_LET, @$); $$->str = $1; $$->a = $3; }
    ;

assign_op
    : ADD_ASSIGN                    { $$ = OP_ADD_ASSIGN; }
    | SUB_ASSIGN                    { $$ = OP_SUB_ASSIGN; }
    | MUL_ASSIGN                    { $$ = OP_MUL_ASSIGN; }
    | DIV_ASSIGN                    { $$ = OP_DIV_ASSIGN; }
    | MOD_ASSIGN                    { $$ = OP_MOD_ASSIGN; }
    ;

compound
    : if_stmt                       { $$ = $1; }
    | WHILE expr block              { MK($$, AST_WHILE, @$); $$->a = $2; $$->b = $3; }
    | for_stmt                      { $$ = $1; }
    | FN IDENT '(' params ')' block { MK($$, AST_FN, @$); $$->str = $2; $$->items = $4->items;
                                      $$->nitems = $4->nitems; $$->cap = $4->cap; $$->a = $6; }
    | WITH with_items block         { $$ = $2; $$->loc = @$; $$->a = $3; }
    | postfix '(' args ')' block    { MK($$, AST_EXPR, @$); $3->kind = AST_CALL; $3->loc = ast_span(@1, @4);
                                      $3->a = $1; $3->b = $5; $$->a = $3; }
    | block                         { $$ = $1; }
    ;

/* An else-if chain is built left to right, so a long chain needs no more
 * parser stack than a short one; while it grows, the head's d points at
 * the last 'if' of the chain (and is cleared when the chain is done). */
if_stmt
    : if_chain                      { $$ = $1; $$->d = NULL; }
    | if_chain ELSE block           { $$ = $1; $$->d->c = $3; $$->d = NULL; $$->loc = @$; }
    ;

if_chain
    : IF expr block                 { MK($$, AST_IF, @$); $$->a = $2; $$->b = $3; $$->d = $$; }
    | if_chain ELSE IF expr block   { Ast *n;
                                      MK(n, AST_IF, ast_span(@3, @5)); n->a = $4; n->b = $5;
                                      $$ = $1; $$->d->c = n; $$->d = n; $$->loc = @$; }
    ;

for_stmt
    : FOR IDENT IN expr block       { MK($$, AST_FOR_IN, @$); $$->str = $2; $$->a = $4; $$->b = $5; }
    | FOR IDENT IN expr STEP expr block
                                    { MK($$, AST_FOR_IN, @$); $$->str = $2; $$->a = $4; $$->c = $6;
                                      $$->b = $7; }
    | FOR '(' IDENT IN expr ')' block
                                    { MK($$, AST_FOR_IN, @$); $$->str = $3; $$->a = $5; $$->b = $7; }
    | FOR '(' IDENT IN expr STEP expr ')' block
                                    { MK($$, AST_FOR_IN, @$); $$->str = $3; $$->a = $5; $$->c = $7;
                                      $$->b = $9; }
    | FOR '(' for_init ';' opt_expr ';' for_update ')' block
                                    { MK($$, AST_FOR_C, @$); $$->a = $3; $$->b = $5; $$->c = $7;
                                      $$->d = $9; }
    ;

for_init
    : %empty                        { $$ = NULL; }
    | LET IDENT '=' expr            { MK($$, AST_LET, @$); $$->str = $2; $$->a = $4; }
    | ctypes decls                  { $$ = $2; }
    | postfix '=' expr              { MK($$, AST_ASSIGN, @$); $$->a = $1; $$->b = $3; $$->op = '='; }
    ;

for_update
    : %empty                        { $$ = NULL; }
    | postfix INC                   { MK($$, AST_INCDEC, @$); $$->a = $1; $$->op = '+'; }
    | postfix DEC                   { MK($$, AST_INCDEC, @$); $$->a = $1; $$->op = '-'; }
    | INC postfix                   { MK($$, AST_INCDEC, @$); $$->a = $2; $$->op = '+'; }
    | DEC postfix                   { MK($$, AST_INCDEC, @$); $$->a = $2; $$->op = '-'; }
    | postfix '=' expr              { MK($$, AST_ASSIGN, @$); $$->a = $1; $$->b = $3; $$->op = '='; }
    | postfix assign_op expr        { MK($$, AST_ASSIGN, @$); $$->a = $1; $$->b = $3; $$->op = $2; }
    ;

opt_expr
    : %empty                        { $$ = NULL; }
    | expr                          { $$ = $1; }
    ;

params
    : %empty                        { MK($$, AST_BLOCK, @$); }
    | param_list                    { $$ = $1; }
    ;

param_list
    : param                         { MK($$, AST_BLOCK, @$); PUSH($$, $1); }
    | param_list ',' param          { $$ = $1; PUSH($$, $3); }
    ;

param
    : IDENT                         { MK($$, AST_PARAM, @$); $$->str = $1; }
    | IDENT '=' expr                { MK($$, AST_PARAM, @$); $$->str = $1; $$->a = $3; }
    ;

with_items
    : expr                          { MK($$, AST_WITH, @$); PUSH($$, $1); }
    | with_items ',' expr           { $$ = $1; PUSH($$, $3); }
    ;

expr
    : expr OROR expr                { MK($$, AST_BINARY, @$); $$->op = OP_OR; $$->a = $1; $$->b = $3; }
    | expr ANDAND expr              { MK($$, AST_BINARY, @$); $$->op = OP_AND; $$->a = $1; $$->b = $3; }
    | NOT expr %prec UMINUS         { MK($$, AST_UNARY, @$); $$->op = OP_NOT; $$->a = $2; }
    | expr EQ expr                  { MK($$, AST_BINARY, @$); $$->op = OP_EQ; $$->a = $1; $$->b = $3; }
    | expr NE expr                  { MK($$, AST_BINARY, @$); $$->op = OP_NE; $$->a = $1; $$->b = $3; }
    | expr '<' expr                 { MK($$, AST_BINARY, @$); $$->op = '<'; $$->a = $1; $$->b = $3; }
    | expr LE expr                  { MK($$, AST_BINARY, @$); $$->op = OP_LE; $$->a = $1; $$->b = $3; }
    | expr '>' expr                 { MK($$, AST_BINARY, @$); $$->op = '>'; $$->a = $1; $$->b = $3; }
    | expr GE expr                  { MK($$, AST_BINARY, @$); $$->op = OP_GE; $$->a = $1; $$->b = $3; }
    | expr DOTDOT expr              { MK($$, AST_RANGE, @$); $$->a = $1; $$->b = $3; }
    | expr '+' expr                 { MK($$, AST_BINARY, @$); $$->op = '+'; $$->a = $1; $$->b = $3; }
    | expr '-' expr                 { MK($$, AST_BINARY, @$); $$->op = '-'; $$->a = $1; $$->b = $3; }
    | expr '*' expr                 { MK($$, AST_BINARY, @$); $$->op = '*'; $$->a = $1; $$->b = $3; }
    | expr '/' expr                 { MK($$, AST_BINARY, @$); $$->op = '/'; $$->a = $1; $$->b = $3; }
    | expr '%' expr                 { MK($$, AST_BINARY, @$); $$->op = '%'; $$->a = $1; $$->b = $3; }
    | expr POW expr                 { MK($$, AST_BINARY, @$); $$->op = OP_POW; $$->a = $1; $$->b = $3; }
    | '-' expr %prec UMINUS         { MK($$, AST_UNARY, @$); $$->op = '-'; $$->a = $2; }
    | '+' expr %prec UMINUS         { MK($$, AST_UNARY, @$); $$->op = '+'; $$->a = $2; }
    | '&' expr %prec UMINUS         { MK($$, AST_ADDR, @$); $$->a = $2; }
    | postfix                       { $$ = $1; }
    ;

postfix
    : primary                       { $$ = $1; }
    | postfix '(' args ')'          { $$ = $3; $$->kind = AST_CALL; $$->loc = @$; $$->a = $1; }
    | postfix '[' expr ']'          { MK($$, AST_INDEX, @$); $$->a = $1; $$->b = $3; }
    | postfix '.' IDENT             { MK($$, AST_FIELD, @$); $$->a = $1; $$->str = $3; }
    ;

primary
    : NUMBER                        { MK($$, AST_NUM, @$); $$->num = $1; }
    | STRING                        { $$ = $1; }
    | COLOR                         { MK($$, AST_COLOR, @$); $$->str = $1; }
    | IDENT                         { MK($$, AST_IDENT, @$); $$->str = $1; }
    | TRUE                          { MK($$, AST_BOOL, @$); $$->num = 1; }
    | FALSE                         { MK($$, AST_BOOL, @$); $$->num = 0; }
    | NIL                           { MK($$, AST_NIL, @$); }
    | '(' expr ')'                  { $$ = $2; }
    | '(' expr ',' elems ')'        { $$ = $4; $$->kind = AST_TUPLE; $$->loc = @$;
                                      if (!ast_push(ctx->ar, $$, NULL)) NOMEM();
                                      memmove($$->items + 1, $$->items,
                                              sizeof *$$->items * (size_t)($$->nitems - 1));
                                      $$->items[0] = $2; }
    | '[' ']'                       { MK($$, AST_LIST, @$); }
    | '[' elems ']'                 { $$ = $2; $$->loc = @$; }
    | '[' elems ',' ']'             { $$ = $2; $$->loc = @$; }
    ;

elems
    : expr                          { MK($$, AST_LIST, @$); PUSH($$, $1); }
    | elems ',' expr                { $$ = $1; PUSH($$, $3); }
    ;

args
    : %empty                        { MK($$, AST_CALL, @$); }
    | arg_list                      { $$ = $1; }
    | arg_list ','                  { $$ = $1; }
    ;

arg_list
    : arg                           { MK($$, AST_CALL, @$); PUSH($$, $1); }
    | arg_list ',' arg              { $$ = $1; PUSH($$, $3); }
    ;

arg
    : expr                          { $$ = $1; }
    | IDENT ':' expr                { MK($$, AST_NAMED, @$); $$->str = $1; $$->a = $3; }
    ;

%%

/* Bison calls this only when memory runs out: either an action could not
 * allocate a node, or its stack reached YYMAXDEPTH. The stack grows only
 * with constructs still open on the left (prefix operators, right-nested
 * '**'), and every open construct is a node of the tree, so a full stack
 * means an expression far deeper than the 200 levels the language allows
 * (docs/language.md, "Limits"): say so rather than bison's wording. */
static void yyerror(YYLTYPE *loc, yyscan_t scanner, ParseCtx *ctx, const char *msg)
{
    (void)scanner;
    (void)msg;
    parse_error_at(ctx, loc, ctx->out_of_memory ? "out of memory" : "expression nested too deeply",
                   0);
}

/* One message per syntax error: "unexpected X, expected A, B or C". */
static int yyreport_syntax_error(const yypcontext_t *yyctx, yyscan_t scanner, ParseCtx *ctx)
{
    (void)scanner;
    enum { MAX_EXPECTED = 128, SHOWN = 6 };
    yysymbol_kind_t expected[MAX_EXPECTED];
    const char *all[MAX_EXPECTED], *names[SHOWN];
    int n = yypcontext_expected_tokens(yyctx, expected, MAX_EXPECTED);
    for (int i = 0; i < n; i++)
        all[i] = yysymbol_name(expected[i]);
    int k = parse_pick_expected(all, n, names, SHOWN);
    yysymbol_kind_t got = yypcontext_token(yyctx);
    parse_syntax_error(ctx, yypcontext_location(yyctx), yysymbol_name(got), got == YYSYMBOL_YYEOF,
                       names, k);
    return 0;
}
