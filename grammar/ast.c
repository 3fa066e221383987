/* ast: arena-allocated syntax tree nodes. */
#include "ast.h"

#include <stdlib.h>
#include <string.h>

/* Arena blocks are chained; big requests get a block of their own. */
typedef struct ArenaBlock {
    struct ArenaBlock *next;
    size_t used, size;
    max_align_t data[];
} ArenaBlock;

struct AstArena {
    ArenaBlock *head;
};

enum { ARENA_BLOCK = 16384 };

AstArena *ast_arena_new(void)
{
    return calloc(1, sizeof(AstArena));
}

void ast_arena_free(AstArena *ar)
{
    if (!ar)
        return;
    ArenaBlock *b = ar->head;
    while (b) {
        ArenaBlock *next = b->next;
        free(b);
        b = next;
    }
    free(ar);
}

void *ast_alloc(AstArena *ar, size_t n)
{
    n = (n + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
    ArenaBlock *b = ar->head;
    if (!b || b->size - b->used < n) {
        size_t size = n > ARENA_BLOCK ? n : ARENA_BLOCK;
        b = malloc(sizeof(ArenaBlock) + size);
        if (!b)
            return NULL;
        b->size = size;
        b->used = 0;
        b->next = ar->head;
        ar->head = b;
    }
    void *p = (char *)b->data + b->used;
    b->used += n;
    memset(p, 0, n);
    return p;
}

char *ast_strndup(AstArena *ar, const char *s, size_t n)
{
    char *d = ast_alloc(ar, n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = 0;
    }
    return d;
}

Ast *ast_new(AstArena *ar, AstKind k, SrcLoc loc)
{
    Ast *n = ast_alloc(ar, sizeof *n);
    if (!n)
        return NULL;
    n->kind = k;
    n->loc = loc;
    n->slot = n->scope = n->nslots = -1;
    return n;
}

Ast *ast_push(AstArena *ar, Ast *n, Ast *child)
{
    if (n->nitems == n->cap) {
        int ncap = n->cap ? n->cap * 2 : 4;
        Ast **items = ast_alloc(ar, sizeof *items * (size_t)ncap);
        if (!items)
            return NULL;
        if (n->nitems)
            memcpy(items, n->items, sizeof *items * (size_t)n->nitems);
        n->items = items;
        n->cap = ncap;
    }
    n->items[n->nitems++] = child;
    return n;
}

SrcLoc ast_span(SrcLoc a, SrcLoc b)
{
    SrcLoc r = a;
    r.last_line = b.last_line;
    r.last_column = b.last_column;
    return r;
}

const char *ast_kind_name(AstKind k)
{
    static const char *const names[] = {
        "num", "str", "bool", "nil", "color", "ident", "list", "tuple", "range", "unary",
        "binary", "call", "named", "index", "field", "addr", "block", "let", "assign",
        "incdec", "expr", "if", "while", "for-in", "for", "break", "continue", "return",
        "fn", "param", "with"};
    return (unsigned)k < sizeof names / sizeof *names ? names[k] : "?";
}

/* {====== Dump ======} */

static void dump_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        if (*s == '\n')
            fputs("\\n", f);
        else
            fputc(*s, f);
    }
    fputc('"', f);
}

static const char *op_text(int op)
{
    static char buf[2];
    static const char *const names[] = {"==", "!=", "<=", ">=", "&&", "||", "!", "**",
                                        "+=", "-=", "*=", "/=", "%="};
    if (op >= OP_EQ && op <= OP_MOD_ASSIGN)
        return names[op - OP_EQ];
    buf[0] = (char)op;
    buf[1] = 0;
    return buf;
}

void ast_dump(FILE *f, const Ast *n)
{
    if (!n) {
        fputs("_", f);
        return;
    }
    fprintf(f, "(%s", ast_kind_name(n->kind));
    if (n->op)
        fprintf(f, " %s", op_text(n->op));
    if (n->kind == AST_NUM || n->kind == AST_BOOL)
        fprintf(f, " %g", n->num);
    if (n->str) {
        fputc(' ', f);
        dump_str(f, n->str);
    }
    const Ast *kids[4] = {n->a, n->b, n->c, n->d};
    int last = 3;
    while (last >= 0 && !kids[last])
        last--;
    for (int i = 0; i <= last; i++) {
        fputc(' ', f);
        ast_dump(f, kids[i]);
    }
    for (int i = 0; i < n->nitems && n->kind != AST_STR; i++) {
        fputc(' ', f);
        ast_dump(f, n->items[i]);
    }
    fputc(')', f);
}
