/* Unit tests of the grammar: token filter, precedence, statement forms,
 * locations and diagnostics, incomplete-input detection. */
#include "check.h"
#include "parse.h"

#include <stdlib.h>

/* Parse src and return its dump (statements of the root block), or the
 * diagnostic as "ERR line:col msg" / "INCOMPLETE ...". */
static char *parse_dump(const char *src)
{
    static char buf[8192];
    AstArena *ar = ast_arena_new();
    ParseResult r;
    gfx_parse(ar, src, strlen(src), &r);
    if (r.failed) {
        snprintf(buf, sizeof buf, "%s %d:%d %s", r.incomplete ? "INCOMPLETE" : "ERR",
                 r.diag.loc.first_line, r.diag.loc.first_column, r.diag.msg);
    } else {
        FILE *f = fmemopen(buf, sizeof buf, "w");
        for (int i = 0; i < r.root->nitems; i++) {
            if (i)
                fputc(' ', f);
            ast_dump(f, r.root->items[i]);
        }
        fclose(f);
    }
    ast_arena_free(ar);
    return buf;
}

static void test_precedence(void)
{
    CHECK_STR(parse_dump("1 + 2 * 3"), "(expr (binary + (num 1) (binary * (num 2) (num 3))))");
    CHECK_STR(parse_dump("-2 ** 2"), "(expr (unary - (binary ** (num 2) (num 2))))");
    CHECK_STR(parse_dump("2 ** 3 ** 2"), "(expr (binary ** (num 2) (binary ** (num 3) (num 2))))");
    CHECK_STR(parse_dump("a || b && c"), "(expr (binary || (ident \"a\") (binary && (ident \"b\") (ident \"c\"))))");
    CHECK_STR(parse_dump("0..n + 1"), "(expr (range (num 0) (binary + (ident \"n\") (num 1))))");
    CHECK_STR(parse_dump("!a == b"), "(expr (binary == (unary ! (ident \"a\")) (ident \"b\")))");
    CHECK_STR(parse_dump("a.b[1](2)"),
              "(expr (call (index (field \"b\" (ident \"a\")) (num 1)) (num 2)))");
}

static void test_literals(void)
{
    CHECK_STR(parse_dump("(1, 2)"), "(expr (tuple (num 1) (num 2)))");
    CHECK_STR(parse_dump("(1)"), "(expr (num 1))");
    CHECK_STR(parse_dump("[1, 2,]"), "(expr (list (num 1) (num 2)))");
    CHECK_STR(parse_dump("#ff8800"), "(expr (color \"ff8800\"))");
    CHECK_STR(parse_dump("\"a\\tb\""), "(expr (str \"a\tb\"))");
    CHECK_STR(parse_dump("0x10 .5 1e3"), "ERR 1:6 unexpected number, expected newline or '='");
    CHECK_STR(parse_dump("true false nil"),
              "ERR 1:6 unexpected 'false', expected newline or '='");
}

static void test_statements(void)
{
    CHECK_STR(parse_dump("let x = 1; x += 2\nx++"),
              "(let \"x\" (num 1)) (assign += (ident \"x\") (num 2)) (incdec + (ident \"x\"))");
    CHECK_STR(parse_dump("if a { b() }\nelse { c() }"),
              "(if (ident \"a\") (block (expr (call (ident \"b\")))) (block (expr (call (ident \"c\")))))");
    CHECK_STR(parse_dump("for i in 0..3 step 2 { }"),
              "(for-in \"i\" (range (num 0) (num 3)) (block) (num 2))");
    CHECK_STR(parse_dump("for (i = 0; i < 2; i++) { }"),
              "(for (assign = (ident \"i\") (num 0)) (binary < (ident \"i\") (num 2)) (incdec + (ident \"i\")) (block))");
    CHECK_STR(parse_dump("fn f(a, b = 2) { return a }"),
              "(fn \"f\" (block (return (ident \"a\"))) (param \"a\") (param \"b\" (num 2)))");
    CHECK_STR(parse_dump("with m, color(RED) { }"),
              "(with (block) (ident \"m\") (call (ident \"color\") (ident \"RED\")))");
    CHECK_STR(parse_dump("layer(\"x\", opacity: 0.5) { }"),
              "(expr (call (ident \"layer\") (block) (str \"x\") (named \"opacity\" (num 0.5))))");
    CHECK_STR(parse_dump("int a = 1, b"), "(let \"a\" (num 1) (let \"b\"))");
    CHECK_STR(parse_dump("initgraph(&gd, &gm, \"\")"),
              "(expr (call (ident \"initgraph\") (addr (ident \"gd\")) (addr (ident \"gm\")) (str \"\")))");
}

static void test_newlines(void)
{
    /* newlines inside brackets and after operators do not end statements */
    CHECK_STR(parse_dump("f(1,\n2)"), "(expr (call (ident \"f\") (num 1) (num 2)))");
    CHECK_STR(parse_dump("let x = 1 +\n 2"), "(let \"x\" (binary + (num 1) (num 2)))");
    CHECK_STR(parse_dump("\n\n;\nprint(1)\n\n"), "(expr (call (ident \"print\") (num 1)))");
    CHECK_STR(parse_dump("a\nb"), "(expr (ident \"a\")) (expr (ident \"b\"))");
    CHECK_STR(parse_dump("{ a }"), "(block (expr (ident \"a\")))");
}

static void test_errors(void)
{
    CHECK_STR(parse_dump("let x = 1 +"), "INCOMPLETE 1:12 unexpected end of file, expected an expression");
    CHECK_STR(parse_dump("{ let b = 2;"),
              "INCOMPLETE 1:13 unexpected end of file: the '{' at line 1, column 1 is never closed");
    CHECK_STR(parse_dump("f(1,"), "INCOMPLETE 1:5 unexpected end of file: the '(' at line 1, column 2 is never closed");
    CHECK_STR(parse_dump("/* open"), "INCOMPLETE 1:1 unterminated comment");
    CHECK_STR(parse_dump("1 + ;"), "ERR 1:5 unexpected ';', expected an expression");
    CHECK_STR(parse_dump("\"abc"), "ERR 1:1 unterminated string");
    CHECK_STR(parse_dump("x = $"), "ERR 1:5 unexpected character '$'");
    CHECK_STR(parse_dump("if (a = 1) { }"),
              "ERR 1:7 unexpected '=', expected ',' or ')' (to compare, use '==')");
    CHECK_STR(parse_dump("let 3"), "ERR 1:5 unexpected number, expected name");
    CHECK_STR(parse_dump("#12345"),
              "ERR 1:1 bad colour literal (expected #rgb, #rgba, #rrggbb or #rrggbbaa)");
}

static void test_locations(void)
{
    AstArena *ar = ast_arena_new();
    ParseResult r;
    const char *src = "let a = 1\n  foo(a,\n      22)";
    gfx_parse(ar, src, strlen(src), &r);
    CHECK(!r.failed);
    const Ast *call = r.root->items[1]->a;
    CHECK_INT(call->loc.first_line, 2);
    CHECK_INT(call->loc.first_column, 3);
    CHECK_INT(call->loc.last_line, 3);
    CHECK_INT(call->loc.last_column, 9);
    CHECK_INT(call->items[1]->loc.first_column, 7);
    CHECK_INT(call->items[1]->loc.last_column, 8);
    ast_arena_free(ar);
}

int main(void)
{
    test_precedence();
    test_literals();
    test_statements();
    test_newlines();
    test_errors();
    test_locations();
    return check_done("in_parse");
}
