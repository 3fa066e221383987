/* parse: the token filter between flex and bison, diagnostics, and the
 * public gfx_parse entry point. */
#include "parse_impl.h"
/* lexer.h declares the scanner as yylex unless told its real name */
#define YY_DECL int gfx_rawlex(YYSTYPE *yylval_param, YYLTYPE *yylloc_param, yyscan_t yyscanner)
#include "lexer.h"

#include <stdio.h>

/* {====== Diagnostics ======} */

void parse_error_at(ParseCtx *ctx, const YYLTYPE *loc, const char *msg, int incomplete)
{
    ParseResult *out = ctx->out;
    if (out->failed)
        return; /* keep only the first error */
    out->failed = true;
    out->incomplete = incomplete != 0;
    out->diag.loc = *loc;
    snprintf(out->diag.msg, sizeof out->diag.msg, "%s", msg);
}

void parse_lex_error(ParseCtx *ctx, const YYLTYPE *loc, const char *msg, int incomplete)
{
    parse_error_at(ctx, loc, msg, incomplete);
}

void parse_bad_char(ParseCtx *ctx, const YYLTYPE *loc, int c)
{
    char msg[120];
    unsigned char u = (unsigned char)c;
    if (u == '^' || u == '|' || u == '~')
        snprintf(msg, sizeof msg, "unexpected character '%c' (%s)", u,
                 u == '^' ? "a power is x ** y; there are no bit operators" :
                 u == '|' ? "'or' is || or the word or; there are no bit operators" :
                            "'not' is ! or the word not; there are no bit operators");
    else if (u >= 0x20 && u < 0x7f)
        snprintf(msg, sizeof msg, "unexpected character '%c'", u);
    else
        snprintf(msg, sizeof msg, "unexpected byte 0x%02x", u);
    parse_error_at(ctx, loc, msg, 0);
}

/* Tokens that tell a reader what structure was expected, listed first when
 * the full expected set is too long to be useful. */
static bool structural(const char *name)
{
    static const char *const keep[] = {"')'", "']'", "'}'", "'{'", "newline", "','",
                                       "':'", "'='", "'in'", "name", NULL};
    for (int i = 0; keep[i]; i++)
        if (strcmp(name, keep[i]) == 0)
            return true;
    return false;
}

static void append(char *buf, size_t cap, const char *s)
{
    size_t n = strlen(buf);
    if (n < cap)
        snprintf(buf + n, cap - n, "%s", s);
}

static bool expects(const char *const *names, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], name) == 0)
            return true;
    return false;
}

/* A hint for C written where gfxlab differs: arrays (int a[] = {1, 2})
 * are lists, and functions are declared with fn. */
static const char *c_habit_hint(const char *got, const char *const *names, int n)
{
    bool after_decl = expects(names, n, "'='"); /* let a, int a, a parameter */
    if (strcmp(got, "'['") == 0 && after_decl)
        return " (arrays are lists here: write int a = [1, 2, 3]; a list grows with push(a, x))";
    if (strcmp(got, "'('") == 0 && after_decl)
        return " (functions are declared with fn: fn main() { ... })";
    if (strcmp(got, "'{'") == 0 && n > 0 && strcmp(names[0], "an expression") == 0)
        return " (a list is written [1, 2, 3], a point (x, y))";
    return "";
}

void parse_syntax_error(ParseCtx *ctx, const YYLTYPE *loc, const char *got, bool at_eof,
                        const char *const *names, int n)
{
    char msg[320];
    if (at_eof && ctx->depth > 0) {
        const YYLTYPE *open = &ctx->nest_loc[ctx->depth - 1];
        snprintf(msg, sizeof msg, "unexpected end of file: the '%c' at line %d, column %d is never closed",
                 ctx->nest[ctx->depth - 1], open->first_line, open->first_column);
        parse_error_at(ctx, loc, msg, 1);
        return;
    }
    snprintf(msg, sizeof msg, "unexpected %s", got);
    for (int i = 0; i < n; i++) {
        append(msg, sizeof msg, i == 0 ? ", expected " : i == n - 1 ? " or " : ", ");
        append(msg, sizeof msg, names[i]);
    }
    bool in_condition = false;
    for (int i = 0; i < n; i++)
        in_condition |= strcmp(names[i], "'{'") == 0 || strcmp(names[i], "')'") == 0;
    append(msg, sizeof msg, c_habit_hint(got, names, n));
    if (strcmp(got, "'='") == 0 && in_condition)
        append(msg, sizeof msg, " (to compare, use '==')");
    static const char *const cmp[] = {"'<'", "'>'", "'<='", "'>='", "'=='", "'!='", NULL};
    for (int i = 0; cmp[i]; i++)
        if (strcmp(got, cmp[i]) == 0)
            append(msg, sizeof msg, " (comparisons cannot be chained: write a < b && b < c)");
    parse_error_at(ctx, loc, msg, at_eof);
}

static bool starts_expression(const char *name)
{
    static const char *const starts[] = {"number", "string", "name", "colour literal", "'('",
                                         "'['", "'-'", "'+'", "'!'", "'&'", "'true'",
                                         "'false'", "'nil'", NULL};
    for (int i = 0; starts[i]; i++)
        if (strcmp(name, starts[i]) == 0)
            return true;
    return false;
}

/* Reduce a long expected list to what helps: "an expression" for the
 * tokens that start one, then the structural entries. */
int parse_pick_expected(const char *const *all, int n, const char **out, int max)
{
    bool expr = false;
    for (int i = 0; i < n; i++)
        if (strcmp(all[i], "number") == 0)
            expr = true;
    int k = 0;
    if (expr && k < max)
        out[k++] = "an expression";
    for (int i = 0; i < n && k < max; i++) {
        if (expr && starts_expression(all[i]))
            continue;
        if (n - (expr ? 12 : 0) <= 4 || structural(all[i]))
            out[k++] = all[i];
    }
    return k;
}

/* {====== Scanner helpers ======} */

char *parse_strdup(ParseCtx *ctx, const char *s, size_t n)
{
    return ast_strndup(ctx->ar, s, n);
}

static int hexval(int c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/* Append code point cp as UTF-8. */
static size_t put_utf8(char *d, unsigned cp)
{
    if (cp < 0x80) {
        d[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        d[0] = (char)(0xC0 | (cp >> 6));
        d[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    if (cp < 0x10000) {
        d[0] = (char)(0xE0 | (cp >> 12));
        d[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        d[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    d[0] = (char)(0xF0 | (cp >> 18));
    d[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    d[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    d[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

/* Decode one escape at s[0] == '\\'; returns bytes consumed, 0 if bad. */
static size_t unescape_one(const char *s, size_t avail, char *d, size_t *dn)
{
    static const char from[] = "nrt0\\\"'ab";
    static const char to[] = "\n\r\t\0\\\"'\a\b";
    const char *p = avail > 1 ? memchr(from, s[1], sizeof from - 1) : NULL;
    if (p) {
        d[(*dn)++] = to[p - from];
        return 2;
    }
    if (avail > 3 && s[1] == 'x' && hexval(s[2]) >= 0 && hexval(s[3]) >= 0) {
        d[(*dn)++] = (char)(hexval(s[2]) * 16 + hexval(s[3]));
        return 4;
    }
    if (avail > 3 && s[1] == 'u' && s[2] == '{') {
        unsigned cp = 0;
        size_t i = 3;
        for (; i < avail && hexval(s[i]) >= 0 && i < 9; i++)
            cp = cp * 16 + (unsigned)hexval(s[i]);
        if (i > 3 && i < avail && s[i] == '}' && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF)) {
            *dn += put_utf8(d + *dn, cp);
            return i + 1;
        }
    }
    return 0;
}

Ast *parse_string_literal(ParseCtx *ctx, const char *text, size_t len, const YYLTYPE *loc)
{
    Ast *n = ast_new(ctx->ar, AST_STR, *loc);
    char *d = n ? ast_alloc(ctx->ar, len + 1) : NULL;
    if (!d) {
        parse_error_at(ctx, loc, "out of memory", 0);
        return NULL;
    }
    size_t dn = 0;
    for (size_t i = 1; i + 1 < len;) {
        if (text[i] != '\\') {
            d[dn++] = text[i++];
            continue;
        }
        size_t used = unescape_one(text + i, len - 1 - i, d, &dn);
        if (!used) {
            YYLTYPE at = *loc;
            at.first_column += (int)i;
            at.last_column = at.first_column + 1;
            at.last_line = at.first_line;
            parse_error_at(ctx, &at, "bad escape sequence in string", 0);
            return NULL;
        }
        i += used;
    }
    d[dn] = 0;
    n->str = d;
    n->nitems = (int)dn;
    return n;
}

/* {====== Token filter ======}
 * Newlines end statements, except: inside ( or [, after a token that
 * cannot end a statement (an operator, a comma, an opening bracket), in
 * runs (only the first counts), and before 'else'. Input always ends with a
 * newline, so the last statement needs no terminator. */

static bool continues_line(int last)
{
    switch (last) {
    case 0: case TOK_NEWLINE: case ';': case ',': case '=': case '+': case '-': case '*':
    case '/': case '%': case '<': case '>': case '(': case '[': case '{': case '&': case ':':
    case TOK_POW: case TOK_EQ: case TOK_NE: case TOK_LE: case TOK_GE: case TOK_ANDAND:
    case TOK_OROR: case TOK_NOT: case TOK_DOTDOT: case TOK_ADD_ASSIGN: case TOK_SUB_ASSIGN:
    case TOK_MUL_ASSIGN: case TOK_DIV_ASSIGN: case TOK_MOD_ASSIGN:
        return true;
    default:
        return false;
    }
}

static int raw_next(ParseCtx *ctx, YYSTYPE *lval, YYLTYPE *lloc, yyscan_t scanner)
{
    if (ctx->have_peek) {
        ctx->have_peek = false;
        *lval = ctx->peek_val;
        *lloc = ctx->peek_loc;
        return ctx->peek;
    }
    int t = gfx_rawlex(lval, &ctx->pos, scanner);
    *lloc = ctx->pos;
    if (t == TOK_YYEOF) {
        /* end of input: point just past the last token */
        lloc->first_line = lloc->last_line = ctx->prev.last_line;
        lloc->first_column = lloc->last_column = ctx->prev.last_column + 1;
    } else if (t != TOK_NEWLINE) {
        ctx->prev = *lloc;
    }
    return t;
}

static void unread(ParseCtx *ctx, int t, const YYSTYPE *lval, const YYLTYPE *lloc)
{
    ctx->have_peek = true;
    ctx->peek = t;
    ctx->peek_val = *lval;
    ctx->peek_loc = *lloc;
}

/* Keep the bracket stack; returns false if nesting is too deep. */
static bool track_brackets(ParseCtx *ctx, int t, const YYLTYPE *loc)
{
    if (t == '(' || t == '[' || t == '{') {
        if (ctx->depth == PARSE_MAX_NEST)
            return false;
        ctx->nest_loc[ctx->depth] = *loc;
        ctx->nest[ctx->depth++] = (char)t;
    } else if ((t == ')' || t == ']' || t == '}') && ctx->depth > 0) {
        ctx->depth--;
    }
    return true;
}

/* A newline was read: decide whether the parser sees it. */
static int filter_newline(ParseCtx *ctx, YYSTYPE *lval, YYLTYPE *lloc, yyscan_t scanner)
{
    YYLTYPE nl = *lloc;
    YYSTYPE v;
    YYLTYPE l;
    int t;
    do
        t = raw_next(ctx, &v, &l, scanner);
    while (t == TOK_NEWLINE);
    if (t == TOK_ELSE) {
        *lval = v;
        *lloc = l;
        return t; /* "}\nelse" continues the if */
    }
    unread(ctx, t, &v, &l);
    *lloc = nl;
    return TOK_NEWLINE;
}

/* A C type name followed by '(' is a call (int(2.7)); otherwise it
 * declares (int x = 1). The scanner leaves the choice to this look-ahead,
 * so no scanner rule needs trailing context. */
static int type_or_call(ParseCtx *ctx, const YYSTYPE *lval, yyscan_t scanner)
{
    YYSTYPE v;
    YYLTYPE l;
    int next = raw_next(ctx, &v, &l, scanner);
    unread(ctx, next, &v, &l);
    return next == '(' && strcmp(lval->TOK_IDENT, "var") != 0 ? TOK_IDENT : TOK_CTYPE;
}

int yylex(YYSTYPE *lval, YYLTYPE *lloc, yyscan_t scanner, ParseCtx *ctx)
{
    for (;;) {
        int t = raw_next(ctx, lval, lloc, scanner);
        if (t == TOK_CTYPE)
            t = type_or_call(ctx, lval, scanner);
        bool in_parens = ctx->depth > 0 && ctx->nest[ctx->depth - 1] != '{';
        if (t == TOK_NEWLINE) {
            if (in_parens || continues_line(ctx->last))
                continue;
            t = filter_newline(ctx, lval, lloc, scanner);
        } else if (t == TOK_YYEOF && !ctx->eof_sent) {
            ctx->eof_sent = true;
            if (!continues_line(ctx->last) && !in_parens) {
                unread(ctx, t, lval, lloc);
                t = TOK_NEWLINE;
            }
        }
        if (!track_brackets(ctx, t, lloc)) {
            parse_error_at(ctx, lloc, "brackets nested too deeply", 0);
            return TOK_YYerror;
        }
        ctx->last = t;
        return t;
    }
}

/* {====== Entry point ======} */

void gfx_parse(AstArena *ar, const char *src, size_t len, ParseResult *out)
{
    memset(out, 0, sizeof *out);
    ParseCtx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.ar = ar;
    ctx.out = out;
    ctx.pos = (YYLTYPE){1, 1, 1, 0};
    ctx.prev = ctx.pos;
    yyscan_t scanner;
    if (yylex_init_extra(&ctx, &scanner) != 0) {
        out->failed = true;
        snprintf(out->diag.msg, sizeof out->diag.msg, "out of memory");
        return;
    }
    YY_BUFFER_STATE buf = yy_scan_bytes(src, (int)len, scanner);
    int rc = buf ? yyparse(scanner, &ctx) : 2;
    if (buf)
        yy_delete_buffer(buf, scanner);
    yylex_destroy(scanner);
    if (rc == 2 && !out->failed) {
        out->failed = true;
        snprintf(out->diag.msg, sizeof out->diag.msg, "out of memory");
    }
    if (rc != 0 || out->failed) {
        out->failed = true;
        out->root = NULL;
        return;
    }
    out->root = ctx.result;
}
