/* lexer.l: the gfxlab scanner (reentrant, bison bridge with locations).
 *
 * It returns raw tokens; newline significance (ignored inside ( and [,
 * after an operator, before else) is decided by the filter in parse.c,
 * which is the yylex bison calls. Lexical errors are reported once through
 * parse_error() and returned as YYerror, so the parser prints nothing more.
 *
 * No rule uses trailing context, REJECT or yymore: flex then keeps no state
 * buffer, whose size (16 KiB) would bound the length of a token. Tokens of
 * any length (a long comment, string, number or run of spaces) are fine.
 */
%option reentrant bison-bridge bison-locations
%option noyywrap nounput noinput nodefault warn
%option extra-type="ParseCtx *"

%top{
#include "parse_impl.h"
}

%{
#define YY_DECL int gfx_rawlex(YYSTYPE *yylval_param, YYLTYPE *yylloc_param, yyscan_t yyscanner)
/* Track 1-based line and byte column: first_* is where the token starts,
 * last_* the column of its last byte. */
#define YY_USER_ACTION lex_advance(yylloc, yytext, yyleng);
static void lex_advance(YYLTYPE *l, const char *s, size_t n)
{
    l->first_line = l->last_line;
    l->first_column = l->last_column + 1;
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '\n' && i + 1 < n) {
            l->last_line++;
            l->last_column = 0;
        } else {
            l->last_column++;
        }
    }
}
/* After a token that ends with a newline, start the next line. */
#define NEXT_LINE() (yylloc->last_line++, yylloc->last_column = 0)
%}

DIGIT   [0-9]
ID      [A-Za-z_][A-Za-z_0-9]*
EXP     [eE][+-]?{DIGIT}+
HEX     [0-9a-fA-F]

%x COMMENT

%%

[ \t\r\f\v]+            { /* spaces */ }
"//"[^\n]*              { /* line comment */ }
"/*"                    { yyextra->comment_start = *yylloc; BEGIN(COMMENT); }
<COMMENT>"*/"           { BEGIN(INITIAL); }
<COMMENT>\n             { NEXT_LINE(); }
<COMMENT>[^*\n]+        { }
<COMMENT>"*"            { }
<COMMENT><<EOF>>        { BEGIN(INITIAL);
                          parse_lex_error(yyextra, &yyextra->comment_start,
                                          "unterminated comment", 1);
                          return TOK_YYerror; }
\n                      { int t = TOK_NEWLINE; NEXT_LINE(); return t; }

"let"                   { return TOK_LET; }
"fn"                    { return TOK_FN; }
"if"                    { return TOK_IF; }
"else"                  { return TOK_ELSE; }
"while"                 { return TOK_WHILE; }
"for"                   { return TOK_FOR; }
"in"                    { return TOK_IN; }
"step"                  { return TOK_STEP; }
"break"                 { return TOK_BREAK; }
"continue"              { return TOK_CONTINUE; }
"return"                { return TOK_RETURN; }
"with"                  { return TOK_WITH; }
"true"                  { return TOK_TRUE; }
"false"                 { return TOK_FALSE; }
"nil"                   { return TOK_NIL; }
"and"                   { return TOK_ANDAND; }
"or"                    { return TOK_OROR; }
"not"                   { return TOK_NOT; }
"int"|"float"|"double"|"long"|"short"|"unsigned"|"char"|"var" {
                          /* int x = 1 declares; int(x) is a call: the token
                           * filter turns a type name before '(' into a name */
                          yylval->TOK_IDENT = parse_strdup(yyextra, yytext, yyleng);
                          return TOK_CTYPE; }

{DIGIT}+("."{DIGIT}+)?{EXP}?  |
"."{DIGIT}+{EXP}?       { yylval->TOK_NUMBER = strtod(yytext, NULL); return TOK_NUMBER; }
"0"[xX]{HEX}+           { yylval->TOK_NUMBER = (double)strtoull(yytext + 2, NULL, 16);
                          return TOK_NUMBER; }
{DIGIT}+{ID}            { parse_lex_error(yyextra, yylloc, "malformed number", 0);
                          return TOK_YYerror; }

"#"{HEX}+               { size_t n = yyleng - 1;
                          if (n != 3 && n != 4 && n != 6 && n != 8) {
                              parse_lex_error(yyextra, yylloc,
                                  "bad colour literal (expected #rgb, #rgba, #rrggbb or #rrggbbaa)", 0);
                              return TOK_YYerror;
                          }
                          yylval->TOK_COLOR = parse_strdup(yyextra, yytext + 1, n);
                          return TOK_COLOR; }
"#"                     { parse_lex_error(yyextra, yylloc,
                              "stray '#' (colour literals look like #ff8800)", 0);
                          return TOK_YYerror; }

\"([^"\\\n]|\\.)*\"     { Ast *s = parse_string_literal(yyextra, yytext, yyleng, yylloc);
                          if (!s) return TOK_YYerror;
                          yylval->TOK_STRING = s; return TOK_STRING; }
\"([^"\\\n]|\\.)*\\?    { parse_lex_error(yyextra, yylloc, "unterminated string", 0);
                          return TOK_YYerror; }

{ID}                    { yylval->TOK_IDENT = parse_strdup(yyextra, yytext, yyleng);
                          return TOK_IDENT; }

"=="                    { return TOK_EQ; }
"!="                    { return TOK_NE; }
"<="                    { return TOK_LE; }
">="                    { return TOK_GE; }
"&&"                    { return TOK_ANDAND; }
"||"                    { return TOK_OROR; }
"**"                    { return TOK_POW; }
".."                    { return TOK_DOTDOT; }
"+="                    { return TOK_ADD_ASSIGN; }
"-="                    { return TOK_SUB_ASSIGN; }
"*="                    { return TOK_MUL_ASSIGN; }
"/="                    { return TOK_DIV_ASSIGN; }
"%="                    { return TOK_MOD_ASSIGN; }
"++"                    { return TOK_INC; }
"--"                    { return TOK_DEC; }
"!"                     { return TOK_NOT; }
[-+*/%<>=(){}\[\],;:.&] { return yytext[0]; }

.                       { parse_bad_char(yyextra, yylloc, yytext[0]);
                          return TOK_YYerror; }

%%
