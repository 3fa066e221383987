#ifndef GFX_AST_H
#define GFX_AST_H
/*
 * ast: the syntax tree of a gfxlab script, with a source span on every node.
 *
 * The grammar builds it and knows nothing of evaluation. Nodes live in an
 * AstArena: everything a parse allocates (nodes, strings, child arrays)
 * belongs to the arena and is freed with it by ast_arena_free, so error
 * recovery cannot leak. A few int fields (slot, depth, ...) are left for the
 * interpreter's resolver to fill in; the grammar sets them to -1.
 */
#include <stddef.h>
#include <stdio.h>

/* A span of source: 1-based lines and byte columns, last_* inclusive. */
typedef struct SrcLoc {
    int first_line, first_column;
    int last_line, last_column;
} SrcLoc;

typedef enum AstKind {
    /* expressions */
    AST_NUM,      /* num */
    AST_STR,      /* str (unescaped, NUL-terminated; len in nitems) */
    AST_BOOL,     /* num = 0 or 1 */
    AST_NIL,
    AST_COLOR,    /* str = hex digits without '#' */
    AST_IDENT,    /* str = name */
    AST_LIST,     /* items = elements */
    AST_TUPLE,    /* items = elements (2 or more) */
    AST_RANGE,    /* a .. b */
    AST_UNARY,    /* op a */
    AST_BINARY,   /* a op b (also && and ||, which short-circuit) */
    AST_CALL,     /* a = callee, items = arguments, b = trailing block or NULL */
    AST_NAMED,    /* str = name, a = value (only inside a call's items) */
    AST_INDEX,    /* a[b] */
    AST_FIELD,    /* a.str */
    AST_ADDR,     /* &a: C's address-of, accepted in calls copied from C; yields a */
    /* statements */
    AST_BLOCK,    /* items = statements */
    AST_LET,      /* str = name, a = initial value or NULL; items = more AST_LETs (int a, b) */
    AST_ASSIGN,   /* a = target, b = value, op = '=' or the compound operator token */
    AST_INCDEC,   /* a = target, op = '+' or '-' */
    AST_EXPR,     /* a = expression */
    AST_IF,       /* a = condition, b = then block, c = else (block or AST_IF) or NULL */
    AST_WHILE,    /* a = condition, b = body */
    AST_FOR_IN,   /* str = variable, a = iterable, c = step or NULL, b = body */
    AST_FOR_C,    /* a = init or NULL, b = condition or NULL, c = update or NULL, d = body */
    AST_BREAK,
    AST_CONTINUE,
    AST_RETURN,   /* a = value or NULL */
    AST_FN,       /* str = name, items = params (AST_PARAM), a = body */
    AST_PARAM,    /* str = name, a = default value or NULL */
    AST_WITH      /* items = state items, a = body */
} AstKind;

/* Operators stored in Ast.op (single-character ones are the character). */
enum {
    OP_EQ = 256, OP_NE, OP_LE, OP_GE, OP_AND, OP_OR, OP_NOT, OP_POW,
    OP_ADD_ASSIGN, OP_SUB_ASSIGN, OP_MUL_ASSIGN, OP_DIV_ASSIGN, OP_MOD_ASSIGN
};

typedef struct Ast Ast;
struct Ast {
    AstKind kind;
    SrcLoc loc;        /* span of the whole construct */
    int op;            /* operator, see above */
    double num;        /* AST_NUM, AST_BOOL */
    char *str;         /* name / string / colour digits (arena-owned) */
    Ast *a, *b, *c, *d;/* children; meaning by kind (see AstKind) */
    Ast **items;       /* child list (arena-owned) */
    int nitems;        /* used entries in items (AST_STR: byte length of str) */
    int cap;           /* allocated entries in items */
    /* filled by the interpreter's resolver, -1 until then */
    int slot;          /* variable slot / builtin number */
    int scope;         /* where slot lives (resolver-defined) */
    int nslots;        /* AST_FN / chunk: frame size */
    void *ref;         /* resolver-defined pointer (e.g. the builtin entry) */
    void (*run)(void); /* interpreter-defined handler for this node (cast before use) */
};

/* {====== Arena ======} */

typedef struct AstArena AstArena;

/* New empty arena, or NULL when out of memory. */
AstArena *ast_arena_new(void);

/* Free the arena and every node and string allocated from it. */
void ast_arena_free(AstArena *ar);

/* Zeroed memory from the arena; NULL when out of memory. */
void *ast_alloc(AstArena *ar, size_t n);

/* Copy n bytes of s into the arena as a NUL-terminated string. */
char *ast_strndup(AstArena *ar, const char *s, size_t n);

/* New node of kind k at loc (resolver fields -1). NULL when out of memory. */
Ast *ast_new(AstArena *ar, AstKind k, SrcLoc loc);

/* Append child to n->items; returns n, or NULL when out of memory. */
Ast *ast_push(AstArena *ar, Ast *n, Ast *child);

/* Name of a node kind, for debugging and the AST dump. */
const char *ast_kind_name(AstKind k);

/* Write n as an S-expression, e.g. (binary + (num 1) (num 2)); for tests
 * and `gfxlab --dump-ast`. */
void ast_dump(FILE *f, const Ast *n);

/* Merge two spans: from the start of a to the end of b. */
SrcLoc ast_span(SrcLoc a, SrcLoc b);

#endif
