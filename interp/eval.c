/* eval: the evaluator (see eval.h). */
#include "eval.h"

#include "builtins.h"
#include "resolve.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

typedef Value (*EvalFn)(Interp *, const Ast *);
typedef int (*ExecFn)(Interp *, const Ast *);
/* Every node has a handler chosen by ev_prepare for its kind and operands. */
#define EVAL(n) (((EvalFn)(n)->run)(I, (n)))
#define EXEC(n) (((ExecFn)(n)->run)(I, (n)))

static inline void step(Interp *I)
{
    if (++I->steps >= I->next_check)
        interp_steps(I, 0);
}

static inline Value *local(Interp *I, int slot)
{
    return &I->stack[I->fp + (size_t)slot];
}

_Noreturn static void rt_error(Interp *I, const Ast *at, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void rt_error(Interp *I, const Ast *at, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    interp_raise(I, 70, at, "%s", msg);
}

/* {====== Matrices ======} */

void ev_mat_mul(int n, const double *a, const double *b, double *out)
{
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += a[r * n + k] * b[k * n + c];
            out[r * n + c] = s + 0.0; /* + 0.0 turns -0 into 0 */
        }
}

/* Apply a 2D or 3D transform to a point tuple. */
static Value apply_point(Interp *I, const ObjXform *x, const ObjTuple *p, const Ast *at)
{
    int d = x->dim, n = d + 1;
    if (p->len != d)
        rt_error(I, at, "a %dD transform applies to %dD points, got a point of %d values", d, d,
                 p->len);
    double v[4] = {0, 0, 0, 1}, o[4];
    for (int i = 0; i < d; i++) {
        if (p->items[i].type != VAL_NUM)
            rt_error(I, at, "point coordinates must be numbers, got %s",
                     val_type_name(p->items[i]));
        v[i] = p->items[i].as.num;
    }
    v[d] = 1;
    for (int r = 0; r < n; r++) {
        double s = 0;
        for (int k = 0; k < n; k++)
            s += x->m[r * n + k] * v[k];
        o[r] = s;
    }
    Value out = val_tuple(I, d);
    double w = o[d] != 0 ? o[d] : 1;
    for (int i = 0; i < d; i++)
        AS_TUPLE(out)->items[i] = val_num(o[i] / w + 0.0);
    return out;
}

static Value apply_list(Interp *I, const ObjXform *x, Value list, const Ast *at)
{
    ObjList *l = AS_LIST(list);
    Value out = val_list(I, l->len);
    interp_push(I, out);
    for (int i = 0; i < l->len; i++) {
        if (!val_is(l->items[i], OBJ_TUPLE))
            rt_error(I, at, "a transform applies to points or lists of points, got a list of %s",
                     val_type_name(l->items[i]));
        Value p = apply_point(I, x, AS_TUPLE(l->items[i]), at);
        val_list_push(I, AS_LIST(out), p);
    }
    interp_popn(I, 1);
    return out;
}

/* {====== Operators ======} */

static const char *op_name(int op)
{
    static char buf[4];
    switch (op) {
    case OP_EQ: return "==";
    case OP_NE: return "!=";
    case OP_LE: return "<=";
    case OP_GE: return ">=";
    case OP_POW: return "**";
    case OP_AND: return "&&";
    case OP_OR: return "||";
    case OP_NOT: return "!";
    default: buf[0] = (char)op; buf[1] = 0; return buf;
    }
}

_Noreturn static void bad_operands(Interp *I, const Ast *n, int op, Value a, Value b)
{
    rt_error(I, n, "cannot apply '%s' to %s and %s", op_name(op), val_type_name(a),
             val_type_name(b));
}

static Value num_binop(Interp *I, const Ast *n, int op, double a, double b)
{
    switch (op) {
    case '+': return val_num(a + b);
    case '-': return val_num(a - b);
    case '*': return val_num(a * b);
    case '/':
        if (b == 0)
            rt_error(I, n, "division by zero");
        return val_num(a / b);
    case '%':
        if (b == 0)
            rt_error(I, n, "division by zero (in '%%')");
        return val_num(a - floor(a / b) * b);
    case OP_POW: return val_num(pow(a, b));
    case '<': return val_bool(a < b);
    case '>': return val_bool(a > b);
    case OP_LE: return val_bool(a <= b);
    case OP_GE: return val_bool(a >= b);
    case OP_EQ: return val_bool(a == b);
    case OP_NE: return val_bool(a != b);
    default: rt_error(I, n, "bad operator");
    }
}

static Value concat(Interp *I, const Ast *n, Value a, Value b)
{
    const Ast *call = I->cur_call;
    I->cur_call = n; /* a limit reached while joining points at the '+' */
    StrBuf *sb = interp_scratch(I);
    val_format(I, sb, a, false);
    val_format(I, sb, b, false);
    Value s = val_str(I, sb->s ? sb->s : "", sb->len);
    I->cur_call = call;
    return s;
}

/* Element-wise tuple arithmetic: t op u (both tuples) or t op scalar. */
static Value tuple_arith(Interp *I, const Ast *n, int op, Value a, Value b)
{
    bool ta = val_is(a, OBJ_TUPLE), tb = val_is(b, OBJ_TUPLE);
    int len = ta ? AS_TUPLE(a)->len : AS_TUPLE(b)->len;
    if (ta && tb && AS_TUPLE(b)->len != len)
        rt_error(I, n, "cannot apply '%s' to points of %d and %d values", op_name(op), len,
                 AS_TUPLE(b)->len);
    if ((op == '+' || op == '-') && !(ta && tb))
        bad_operands(I, n, op, a, b);
    if ((op == '*' || op == '/') && ta && tb)
        bad_operands(I, n, op, a, b);
    if (op == '/' && tb)
        bad_operands(I, n, op, a, b);
    Value out = val_tuple(I, len);
    for (int i = 0; i < len; i++) {
        Value x = ta ? AS_TUPLE(a)->items[i] : a, y = tb ? AS_TUPLE(b)->items[i] : b;
        if (x.type != VAL_NUM || y.type != VAL_NUM)
            bad_operands(I, n, op, x, y);
        AS_TUPLE(out)->items[i] = num_binop(I, n, op, x.as.num, y.as.num);
    }
    return out;
}

static Value list_concat(Interp *I, const Ast *n, Value a, Value b)
{
    ObjList *x = AS_LIST(a), *y = AS_LIST(b);
    if (x->len + y->len > I->lim.max_list)
        interp_limit(I, RS_LIMIT_LIST, n,
                     "list length limit of %d items reached (raise it with --max-list)",
                     I->lim.max_list);
    Value out = val_list(I, x->len + y->len);
    ObjList *o = AS_LIST(out);
    if (x->len)
        memcpy(o->items, x->items, sizeof(Value) * (size_t)x->len);
    if (y->len)
        memcpy(o->items + x->len, y->items, sizeof(Value) * (size_t)y->len);
    o->len = x->len + y->len;
    return out;
}

void ev_uniform3(double k, double m[16])
{
    memset(m, 0, sizeof(double) * 16);
    m[0] = m[5] = m[10] = k;
    m[15] = 1;
}

/* The matrix of x in dimension dim (a uniform 2D scale promotes to 3D). */
static const double *xform_in(const ObjXform *x, int dim, double tmp[16])
{
    if (x->dim == dim)
        return x->m;
    ev_uniform3(x->m[0], tmp);
    return tmp;
}

static Value xform_mul(Interp *I, const Ast *n, Value a, Value b)
{
    ObjXform *x = AS_XFORM(a);
    if (val_is(b, OBJ_XFORM)) {
        ObjXform *y = AS_XFORM(b);
        int dim = x->dim > y->dim ? x->dim : y->dim;
        if ((x->dim != dim && !x->uniform) || (y->dim != dim && !y->uniform))
            rt_error(I, n, "cannot combine a %dD and a %dD transform (2D transforms act on 2D "
                           "drawing, 3D ones on solids; rotate_z(deg) is the 3D turn about z)",
                     x->dim, y->dim);
        double m[16], ta[16], tb[16];
        ev_mat_mul(dim + 1, xform_in(x, dim, ta), xform_in(y, dim, tb), m);
        Value out = val_xform(I, dim, m);
        AS_XFORM(out)->uniform = x->uniform && y->uniform;
        return out;
    }
    if (val_is(b, OBJ_TUPLE) && x->uniform && AS_TUPLE(b)->len == 3) {
        ObjXform u = *x; /* a uniform scale applied to a 3D point */
        u.dim = 3;
        ev_uniform3(x->m[0], u.m);
        return apply_point(I, &u, AS_TUPLE(b), n);
    }
    if (val_is(b, OBJ_TUPLE))
        return apply_point(I, x, AS_TUPLE(b), n);
    if (val_is(b, OBJ_LIST))
        return apply_list(I, x, b, n);
    bad_operands(I, n, '*', a, b);
}

static Value compare_strings(Interp *I, const Ast *n, int op, Value a, Value b)
{
    int c = val_str_compare(AS_STR(a), AS_STR(b));
    switch (op) {
    case '<': return val_bool(c < 0);
    case '>': return val_bool(c > 0);
    case OP_LE: return val_bool(c <= 0);
    case OP_GE: return val_bool(c >= 0);
    default: rt_error(I, n, "bad operator");
    }
}

static Value binop_slow(Interp *I, const Ast *n, int op, Value a, Value b);

Value ev_binop(Interp *I, const Ast *at, int op, Value a, Value b)
{
    if (a.type == VAL_NUM && b.type == VAL_NUM)
        return num_binop(I, at, op, a.as.num, b.as.num);
    return binop_slow(I, at, op, a, b);
}

/* Everything but number-number arithmetic. */
static Value binop_slow(Interp *I, const Ast *n, int op, Value a, Value b)
{
    if (op == OP_EQ)
        return val_bool(val_equal(I, a, b));
    if (op == OP_NE)
        return val_bool(!val_equal(I, a, b));
    if (op == '+' && (val_is(a, OBJ_STR) || val_is(b, OBJ_STR)))
        return concat(I, n, a, b);
    if (op == '+' && val_is(a, OBJ_LIST) && val_is(b, OBJ_LIST))
        return list_concat(I, n, a, b);
    if (op == '*' && val_is(a, OBJ_XFORM))
        return xform_mul(I, n, a, b);
    if ((op == '+' || op == '-' || op == '*' || op == '/') &&
        (val_is(a, OBJ_TUPLE) || val_is(b, OBJ_TUPLE)))
        return tuple_arith(I, n, op, a, b);
    if ((op == '<' || op == '>' || op == OP_LE || op == OP_GE) && val_is(a, OBJ_STR) &&
        val_is(b, OBJ_STR))
        return compare_strings(I, n, op, a, b);
    /* a palette colour used as a number (setcolor(getcolor() + 1)) */
    if (a.type == VAL_COLOR && a.as.color.index != COLOR_RGB && b.type == VAL_NUM)
        return num_binop(I, n, op, a.as.color.index, b.as.num);
    if (b.type == VAL_COLOR && b.as.color.index != COLOR_RGB && a.type == VAL_NUM)
        return num_binop(I, n, op, a.as.num, b.as.color.index);
    bad_operands(I, n, op, a, b);
}

/* floor() without a libm call for the usual range (exact below 2^52). */
static inline double fast_floor(double x)
{
    if (x > -4.5e15 && x < 4.5e15) {
        double t = (double)(int64_t)x;
        return t > x ? t - 1 : t;
    }
    return floor(x);
}

/* The left operand is not a number: keep it alive while the right one is
 * evaluated, then take the general path. */
__attribute__((noinline)) static Value binop_obj(Interp *I, const Ast *n, Value a)
{
    interp_push(I, a);
    Value b = EVAL(n->b);
    interp_popn(I, 1);
    return binop_slow(I, n, n->op, a, b);
}

__attribute__((noinline)) static Value binop_numobj(Interp *I, const Ast *n, Value a, Value b)
{
    return binop_slow(I, n, n->op, a, b);
}

__attribute__((noinline)) static Value div_zero(Interp *I, const Ast *n)
{
    rt_error(I, n, n->op == '%' ? "division by zero (in '%%')" : "division by zero");
}

static Value h_local(Interp *I, const Ast *n);
static Value h_global(Interp *I, const Ast *n);
static Value h_num(Interp *I, const Ast *n);

/* Evaluate an operand, loading locals, globals and constants in place
 * instead of through their handlers (the common leaves of arithmetic). */
static inline Value operand(Interp *I, const Ast *c)
{
    EvalFn f = (EvalFn)c->run;
    if (f == h_local) {
        Value v = I->stack[I->fp + (size_t)c->slot];
        if (v.type != VAL_UNDEF)
            return v;
    } else if (f == h_num) {
        return val_num(c->num);
    } else if (f == h_global) {
        Value v = I->globals[c->slot].value;
        if (v.type != VAL_UNDEF)
            return v;
    }
    return f(I, c);
}

/* One handler per arithmetic/comparison operator, and a variant for a
 * constant right operand (x + 1, i % 2): numbers take the fast path. */
#define NUM_HANDLERS(name, expr)                                          \
    __attribute__((noinline)) static Value h_##name(Interp *I, const Ast *n) \
    {                                                                     \
        Value a = operand(I, n->a);                                       \
        if (a.type != VAL_NUM)                                            \
            return binop_obj(I, n, a);                                    \
        Value b = operand(I, n->b);                                       \
        if (b.type != VAL_NUM)                                            \
            return binop_numobj(I, n, a, b);                              \
        double x = a.as.num, y = b.as.num;                                \
        return expr;                                                      \
    }                                                                     \
    __attribute__((noinline)) static Value h_##name##_k(Interp *I, const Ast *n) \
    {                                                                     \
        Value a = operand(I, n->a);                                       \
        if (a.type != VAL_NUM)                                            \
            return binop_obj(I, n, a);                                    \
        double x = a.as.num, y = n->b->num;                               \
        return expr;                                                      \
    }

/* Variants for the operand shapes ev_prepare sees (L a local, G a global, K
 * a number literal, E any other expression): the leaves are read in place
 * and an E is evaluated without the leaf tests. Anything but two numbers
 * goes back to the general handler, which re-reads the leaves (they have no
 * side effects) and raises or takes the slow path. */
#define LOCAL_OF(c) (I->stack[I->fp + (size_t)(c)->slot])
#define GLOBAL_OF(c) (I->globals[(c)->slot].value)

/* The number in v, from its bits (so it moves register to register). */
static inline double num_bits(uint64_t bits)
{
    union { uint64_t u; double d; } w = {.u = bits};
    return w.d;
}

/* A leaf operand (local or global) is read word by word where it lies: the
 * slot was written as two words, and a 16-byte load would stall on them. */
#define LEAF_HANDLER(name, shape, expr, slot_of, getb, slow)              \
    static Value h_##name##_##shape(Interp *I, const Ast *n)              \
    {                                                                     \
        const Value *pa = &slot_of(n->a);                                 \
        if (pa->type != VAL_NUM)                                          \
            return slow;                                                  \
        double x = num_bits(pa->as.bits);                                 \
        Value b = getb;                                                   \
        if (b.type != VAL_NUM)                                            \
            return binop_numobj(I, n, val_num(x), b);                     \
        double y = num_bits(b.as.bits);                                   \
        return expr;                                                      \
    }
#define EXPR_HANDLER(name, shape, expr, getb)                             \
    static Value h_##name##_##shape(Interp *I, const Ast *n)              \
    {                                                                     \
        Value a = EVAL(n->a);                                             \
        if (a.type != VAL_NUM)                                            \
            return binop_obj(I, n, a);                                    \
        double x = num_bits(a.as.bits);                                   \
        Value b = getb;                                                   \
        if (b.type != VAL_NUM)                                            \
            return binop_numobj(I, n, a, b);                              \
        double y = num_bits(b.as.bits);                                   \
        return expr;                                                      \
    }
#define SHAPED_HANDLERS(name, expr)                                                       \
    NUM_HANDLERS(name, expr)                                                              \
    LEAF_HANDLER(name, lk, expr, LOCAL_OF, val_num(n->b->num), h_##name##_k(I, n))        \
    LEAF_HANDLER(name, gk, expr, GLOBAL_OF, val_num(n->b->num), h_##name##_k(I, n))       \
    LEAF_HANDLER(name, ll, expr, LOCAL_OF, LOCAL_OF(n->b), h_##name(I, n))                \
    LEAF_HANDLER(name, le, expr, LOCAL_OF, EVAL(n->b), h_##name(I, n))                    \
    LEAF_HANDLER(name, ge, expr, GLOBAL_OF, EVAL(n->b), h_##name(I, n))                   \
    EXPR_HANDLER(name, ek, expr, val_num(n->b->num))                                      \
    EXPR_HANDLER(name, ee, expr, EVAL(n->b))

SHAPED_HANDLERS(add, val_num(x + y))
SHAPED_HANDLERS(sub, val_num(x - y))
SHAPED_HANDLERS(mul, val_num(x * y))
SHAPED_HANDLERS(div, y == 0 ? div_zero(I, n) : val_num(x / y))
SHAPED_HANDLERS(mod, y == 0 ? div_zero(I, n) : val_num(x - fast_floor(x / y) * y))
SHAPED_HANDLERS(pow, val_num(pow(x, y)))
SHAPED_HANDLERS(lt, val_bool(x < y))
SHAPED_HANDLERS(le, val_bool(x <= y))
SHAPED_HANDLERS(gt, val_bool(x > y))
SHAPED_HANDLERS(ge, val_bool(x >= y))

static Value h_eq(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    interp_push(I, a);
    Value b = EVAL(n->b);
    interp_popn(I, 1);
    bool eq = a.type == VAL_NUM && b.type == VAL_NUM ? a.as.num == b.as.num : val_equal(I, a, b);
    return val_bool(n->op == OP_EQ ? eq : !eq);
}

static Value h_and(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    return val_truthy(a) ? EVAL(n->b) : a;
}

static Value h_or(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    return val_truthy(a) ? a : EVAL(n->b);
}

static Value eval_unary(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    if (n->op == OP_NOT)
        return val_bool(!val_truthy(a));
    if (a.type == VAL_NUM)
        return val_num(n->op == '-' ? -a.as.num : a.as.num);
    if (val_is(a, OBJ_TUPLE)) {
        ObjTuple *t = AS_TUPLE(a);
        Value out = val_tuple(I, t->len);
        for (int i = 0; i < t->len; i++) {
            if (t->items[i].type != VAL_NUM)
                rt_error(I, n, "cannot negate a point of %s", val_type_name(t->items[i]));
            AS_TUPLE(out)->items[i] = val_num(n->op == '-' ? -t->items[i].as.num : t->items[i].as.num);
        }
        return out;
    }
    rt_error(I, n, "cannot apply unary '%s' to %s", op_name(n->op), val_type_name(a));
}

/* {====== Names, indexing, fields ======} */

__attribute__((noinline)) static Value unset(Interp *I, const Ast *n)
{
    rt_error(I, n, "variable '%s' is used before it has a value", n->str);
}

static Value h_local(Interp *I, const Ast *n)
{
    Value v = *local(I, n->slot);
    return v.type == VAL_UNDEF ? unset(I, n) : v;
}

static Value h_global(Interp *I, const Ast *n)
{
    Value v = I->globals[n->slot].value;
    return v.type == VAL_UNDEF ? unset(I, n) : v;
}

static Value h_const(Interp *I, const Ast *n)
{
    (void)I;
    return ((const BiConst *)n->ref)->value;
}

static Value h_builtin_value(Interp *I, const Ast *n)
{
    ObjBuiltin *b = (ObjBuiltin *)gfx_new_obj(I, OBJ_BUILTIN, sizeof(ObjBuiltin));
    b->bi = n->ref;
    return val_obj(&b->obj);
}

/* Integer index into a sequence of len items (negative counts from the end). */
static int seq_index(Interp *I, const Ast *n, Value idx, int len, const char *what)
{
    if (idx.type != VAL_NUM)
        rt_error(I, n->b, "index must be a number, got %s", val_type_name(idx));
    double d = idx.as.num;
    if (d != floor(d))
        rt_error(I, n->b, "index must be a whole number, got %g", d);
    double k = d < 0 ? d + len : d;
    if (k < 0 || k >= len)
        rt_error(I, n->b, "index %g out of range (%s of %d)", d, what, len);
    return (int)k;
}

static Value index_value(Interp *I, const Ast *n, Value a, Value idx)
{
    if (val_is(a, OBJ_LIST))
        return AS_LIST(a)->items[seq_index(I, n, idx, AS_LIST(a)->len, "list")];
    if (val_is(a, OBJ_TUPLE))
        return AS_TUPLE(a)->items[seq_index(I, n, idx, AS_TUPLE(a)->len, "point")];
    if (val_is(a, OBJ_STR)) {
        int k = seq_index(I, n, idx, (int)AS_STR(a)->len, "string");
        return val_str(I, AS_STR(a)->chars + k, 1);
    }
    rt_error(I, n, "cannot index %s", val_type_name(a));
}

static Value eval_index(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    interp_push(I, a);
    Value idx = EVAL(n->b);
    interp_popn(I, 1);
    return index_value(I, n, a, idx);
}

static Value eval_field(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    return bi_field(I, a, n->str, n);
}

/* {====== Literals ======} */

static Value eval_seq(Interp *I, const Ast *n, bool tuple)
{
    size_t base = I->sp;
    for (int i = 0; i < n->nitems; i++)
        interp_push(I, EVAL(n->items[i]));
    Value out;
    if (tuple) {
        out = val_tuple(I, n->nitems);
        memcpy(AS_TUPLE(out)->items, &I->stack[base], sizeof(Value) * (size_t)n->nitems);
    } else {
        out = val_list(I, n->nitems);
        if (n->nitems)
            memcpy(AS_LIST(out)->items, &I->stack[base], sizeof(Value) * (size_t)n->nitems);
        AS_LIST(out)->len = n->nitems;
    }
    I->sp = base;
    return out;
}

static int hexd(char c)
{
    return c <= '9' ? c - '0' : (c | 32) - 'a' + 10;
}

static Value eval_color(const Ast *n)
{
    const char *s = n->str;
    size_t len = strlen(s);
    uint8_t ch[4] = {0, 0, 0, 255};
    int per = len <= 4 ? 1 : 2;
    for (size_t i = 0; i < len / (size_t)per; i++)
        ch[i] = (uint8_t)(per == 1 ? hexd(s[i]) * 17 : hexd(s[2 * i]) * 16 + hexd(s[2 * i + 1]));
    Color c = {ch[0], ch[1], ch[2], ch[3], COLOR_RGB};
    return val_color(c);
}

static Value eval_range(Interp *I, const Ast *n)
{
    Value a = EVAL(n->a);
    Value b = EVAL(n->b);
    if (a.type != VAL_NUM || b.type != VAL_NUM)
        rt_error(I, n, "range bounds must be numbers, got %s and %s", val_type_name(a),
                 val_type_name(b));
    return val_range(I, a.as.num, b.as.num, 1);
}

/* {====== Calls ======} */

static Value call_fn(Interp *I, ObjFn *fn, const Ast *call, size_t argbase, int nargs);
static Value unset(Interp *I, const Ast *n);

/* Evaluate a call's arguments onto the stack; returns how many. */
static int push_args(Interp *I, const Ast *call)
{
    interp_reserve(I, (size_t)call->nitems);
    for (int i = 0; i < call->nitems; i++) {
        const Ast *arg = call->items[i];
        Value v = EVAL(arg->kind == AST_NAMED ? arg->a : arg);
        /* evaluation leaves sp where it was, so the room reserved is still there */
        I->stack[I->sp++] = v;
    }
    return call->nitems;
}

static Value call_builtin(Interp *I, const Builtin *bi, const Ast *call)
{
    size_t base = I->sp;
    int n = push_args(I, call);
    Value r = bi_call(I, bi, call, &I->stack[base], (const Ast **)call->items, n, call->b);
    I->sp = base;
    return r;
}

/* Call the value f (already evaluated) of call node n. */
__attribute__((noinline)) static Value call_value_node(Interp *I, const Ast *n, Value f)
{
    size_t base = I->sp;
    interp_push(I, f);
    if (val_is(f, OBJ_FN)) {
        if (n->b)
            rt_error(I, n->b, "a block can only follow a call to a builtin such as frames() or layer()");
        int nargs = push_args(I, n);
        Value r = call_fn(I, AS_FN(f), n, base + 1, nargs);
        I->sp = base;
        return r;
    }
    if (val_is(f, OBJ_BUILTIN)) {
        Value r = call_builtin(I, ((ObjBuiltin *)f.as.obj)->bi, n);
        I->sp = base;
        return r;
    }
    rt_error(I, n->a, "attempt to call %s%s%s%s", val_type_name(f),
             n->a->kind == AST_IDENT ? " '" : "", n->a->kind == AST_IDENT ? n->a->str : "",
             n->a->kind == AST_IDENT ? "'" : "");
}

static Value eval_call(Interp *I, const Ast *n)
{
    if (n->a->kind == AST_IDENT && n->a->scope == SC_BUILTIN)
        return call_builtin(I, n->a->ref, n);
    return call_value_node(I, n, EVAL(n->a));
}

/* Bind arguments at argbase to the parameters of fn in the frame at base. */
static void bind_params(Interp *I, ObjFn *fn, const Ast *call, size_t argbase, int nargs,
                        size_t base)
{
    const Ast *decl = fn->decl;
    int np = decl->nitems;
    for (int i = 0; i < nargs; i++) {
        const Ast *arg = call ? call->items[i] : NULL;
        int p = i;
        if (arg && arg->kind == AST_NAMED) {
            p = rv_param_index(decl, arg->str);
            if (p < 0)
                rt_error(I, arg, "unknown argument '%s' to '%s'", arg->str, fn->name);
            if (I->stack[base + (size_t)p].type != VAL_UNDEF)
                rt_error(I, arg, "argument '%s' to '%s' given twice", arg->str, fn->name);
        } else if (p >= np) {
            rt_error(I, arg ? arg : call, "too many arguments to '%s' (expected at most %d, got %d)",
                     fn->name, np, nargs);
        }
        I->stack[base + (size_t)p] = I->stack[argbase + (size_t)i];
    }
    for (int p = 0; p < np; p++)
        if (I->stack[base + (size_t)p].type == VAL_UNDEF && !decl->items[p]->a)
            rt_error(I, call, "missing argument '%s' to '%s'", decl->items[p]->str, fn->name);
}

static void fill_defaults(Interp *I, ObjFn *fn)
{
    const Ast *decl = fn->decl;
    for (int p = 0; p < decl->nitems; p++) {
        Value *slot = local(I, p);
        if (slot->type != VAL_UNDEF)
            continue;
        Value d = EVAL(decl->items[p]->a);
        *local(I, p) = d;
    }
}

__attribute__((noinline)) _Noreturn static void too_deep(Interp *I, const Ast *call)
{
    interp_limit(I, RS_LIMIT_DEPTH, call,
                 "stack overflow: more than %d nested calls (raise it with --max-depth)",
                 I->lim.max_depth);
}

__attribute__((noinline)) _Noreturn static void c_stack_full(Interp *I, const Ast *call)
{
    interp_limit(I, RS_LIMIT_DEPTH, call,
                 "stack overflow: %d nested calls fill the interpreter's stack (calls inside "
                 "deeply nested expressions take more of it)", I->depth);
}

/* Each call nests C frames too: deep expressions around calls fill the C
 * stack sooner than the depth limit. */
static inline void stack_check(Interp *I, const Ast *call)
{
    uintptr_t here = interp_stack_here();
    size_t used = here < I->stack_base ? I->stack_base - here : here - I->stack_base;
    if (I->stack_room && used > I->stack_room)
        c_stack_full(I, call);
}

/* Run fn's body in the frame at base, whose slots hold the bound parameters
 * (defaults: fill the missing ones) and UNDEF elsewhere; sp is past them.
 * The call is on the chain of active calls while the body runs. */
static inline __attribute__((always_inline)) Value run_frame(Interp *I, ObjFn *fn,
                                                              const Ast *call, size_t base,
                                                              bool defaults)
{
    CallFrame cf = {I->calls, fn->name, I->cur_src, call};
    size_t old_fp = I->fp;
    const Source *old_src = I->cur_src;
    I->calls = &cf;
    I->depth++;
    I->fp = base;
    I->cur_src = fn->src;
    if (defaults)
        fill_defaults(I, fn);
    int st = EXEC(fn->decl->a); /* the body block's handler, as ev_exec_block chooses */
    /* word by word: I->ret was stored as two words, and a 16-byte load of
     * them (or of a nil built in memory) would wait for both stores */
    Value r;
    r.type = st == EV_RETURN ? I->ret.type : VAL_NIL;
    r.as.bits = st == EV_RETURN ? I->ret.as.bits : 0;
    I->ret.type = VAL_NIL;
    I->ret.as.bits = 0;
    I->depth--;
    I->fp = old_fp;
    I->cur_src = old_src;
    I->calls = cf.prev;
    I->sp = base;
    return r;
}

static Value call_fn(Interp *I, ObjFn *fn, const Ast *call, size_t argbase, int nargs)
{
    const Ast *decl = fn->decl;
    if (I->depth >= I->lim.max_depth)
        too_deep(I, call);
    stack_check(I, call);
    interp_gc_maybe(I);
    size_t base = I->sp;
    interp_reserve(I, (size_t)decl->nslots);
    for (int i = 0; i < decl->nslots; i++)
        I->stack[base + (size_t)i] = val_undef();
    I->sp = base + (size_t)decl->nslots;
    bind_params(I, fn, call, argbase, nargs, base);
    return run_frame(I, fn, call, base, true);
}

/* f(a, b, ...) with f a local or global name and every argument positional,
 * no block: when f holds a user function taking exactly that many
 * parameters, the arguments are evaluated straight into its frame (which
 * starts after f, kept on the stack for the collector); anything else takes
 * the general path. */
static Value h_call_pos(Interp *I, const Ast *n)
{
    const Ast *callee = n->a;
    Value f = callee->scope == SC_LOCAL ? LOCAL_OF(callee) : GLOBAL_OF(callee);
    if (!val_is(f, OBJ_FN) || AS_FN(f)->decl->nitems != n->nitems)
        return f.type == VAL_UNDEF ? unset(I, callee) : call_value_node(I, n, f);
    ObjFn *fn = AS_FN(f);
    size_t ns = (size_t)fn->decl->nslots, base = I->sp;
    if (base + 1 + ns > I->cap)
        interp_reserve(I, ns + 1);
    I->stack[base] = f;
    I->sp = base + 1;
    if (n->nitems == 1) { /* the common case, without the loop */
        Value v = EVAL(n->items[0]);
        I->stack[I->sp++] = v;
    } else {
        for (int i = 0; i < n->nitems; i++) {
            Value v = EVAL(n->items[i]);
            I->stack[I->sp++] = v;
        }
    }
    for (size_t i = (size_t)n->nitems; i < ns; i++)
        I->stack[base + 1 + i] = val_undef();
    I->sp = base + 1 + ns;
    if (I->depth >= I->lim.max_depth)
        too_deep(I, n);
    stack_check(I, n);
    interp_gc_maybe(I);
    Value r = run_frame(I, fn, n, base + 1, false);
    I->sp = base;
    return r;
}

Value ev_call_value(Interp *I, Value fn, const Value *args, int nargs, const Ast *at)
{
    size_t base = I->sp;
    interp_push(I, fn);
    for (int i = 0; i < nargs; i++)
        interp_push(I, args[i]);
    Value r;
    if (val_is(fn, OBJ_FN))
        r = call_fn(I, AS_FN(fn), NULL, base + 1, nargs);
    else if (val_is(fn, OBJ_BUILTIN))
        r = bi_call(I, ((ObjBuiltin *)fn.as.obj)->bi, at, &I->stack[base + 1], NULL, nargs, NULL);
    else
        rt_error(I, at, "attempt to call %s", val_type_name(fn));
    I->sp = base;
    return r;
}

/* {====== Expression handlers ======} */

static Value h_num(Interp *I, const Ast *n) { (void)I; return val_num(n->num); }
static Value h_str(Interp *I, const Ast *n) { return val_str(I, n->str, (size_t)n->nitems); }
static Value h_bool(Interp *I, const Ast *n) { (void)I; return val_bool(n->num != 0); }
static Value h_nil(Interp *I, const Ast *n) { (void)I; (void)n; return val_nil(); }
static Value h_color(Interp *I, const Ast *n) { (void)I; return eval_color(n); }
static Value h_list(Interp *I, const Ast *n) { return eval_seq(I, n, false); }
static Value h_tuple(Interp *I, const Ast *n) { return eval_seq(I, n, true); }
static Value h_addr(Interp *I, const Ast *n) { return EVAL(n->a); }

static Value h_call_builtin(Interp *I, const Ast *n)
{
    return call_builtin(I, n->a->ref, n);
}

/* A call of a builtin with a quick form (builtins.h; n->ref is its
 * BiQuick), positional arguments only and no block: the arguments are
 * evaluated onto the stack (kept there for the collector) and the quick
 * form tried; when it declines, bi_call makes the call with them. */
static Value h_call_quick(Interp *I, const Ast *n)
{
    size_t base = I->sp;
    int nargs = n->nitems;
    if (base + (size_t)nargs > I->cap)
        interp_reserve(I, (size_t)nargs);
    for (int i = 0; i < nargs; i++) {
        Value v = EVAL(n->items[i]);
        /* evaluation leaves sp where it was, so the room reserved is still there */
        I->stack[I->sp++] = v;
    }
    Value r = ((const BiQuick *)n->ref)->quick(I, &I->stack[base], nargs);
    if (r.type == VAL_UNDEF)
        r = bi_call(I, n->a->ref, n, &I->stack[base], (const Ast **)n->items, nargs, NULL);
    I->sp = base;
    return r;
}

/* A leaf argument: a number, a local, a global or a constant (RED). */
static bool is_leaf(const Ast *c)
{
    return c->kind == AST_NUM ||
           (c->kind == AST_IDENT &&
            (c->scope == SC_LOCAL || c->scope == SC_GLOBAL || c->scope == SC_CONST));
}

enum { QUICK_LEAVES = 4 }; /* most arguments h_call_quick_leaves takes */

/* The same when every argument is a leaf: reading one runs no code and
 * meets no collection, so the values are read into a C array and go onto
 * the stack only when the quick form declines. */
static Value h_call_quick_leaves(Interp *I, const Ast *n)
{
    Value args[QUICK_LEAVES];
    int nargs = n->nitems;
    for (int i = 0; i < nargs; i++) {
        const Ast *arg = n->items[i];
        args[i] = arg->run == (void (*)(void))h_const ? ((const BiConst *)arg->ref)->value
                                                      : operand(I, arg);
    }
    Value r = ((const BiQuick *)n->ref)->quick(I, args, nargs);
    if (r.type != VAL_UNDEF)
        return r;
    size_t base = I->sp;
    interp_reserve(I, (size_t)nargs);
    memcpy(&I->stack[base], args, sizeof(Value) * (size_t)nargs);
    I->sp = base + (size_t)nargs;
    r = bi_call(I, n->a->ref, n, &I->stack[base], (const Ast **)n->items, nargs, NULL);
    I->sp = base;
    return r;
}

/* The handler of a call of builtin bi with a quick form. */
static EvalFn quick_handler(const Ast *n)
{
    if (n->nitems > QUICK_LEAVES)
        return h_call_quick;
    for (int i = 0; i < n->nitems; i++)
        if (!is_leaf(n->items[i]))
            return h_call_quick;
    return h_call_quick_leaves;
}

static Value h_bad_expr(Interp *I, const Ast *n)
{
    rt_error(I, n, "cannot evaluate a %s here", ast_kind_name(n->kind));
}

Value ev_eval(Interp *I, const Ast *n)
{
    return EVAL(n);
}

static EvalFn ident_handler(const Ast *n)
{
    switch (n->scope) {
    case SC_LOCAL: return h_local;
    case SC_GLOBAL: return h_global;
    case SC_CONST: return h_const;
    case SC_BUILTIN: return h_builtin_value;
    default: return h_bad_expr;
    }
}

/* {====== Arithmetic trees ======}
 * An expression made only of + - * / % over number literals, locals and
 * globals, with at least two operators (s + i * 2 % 7), is computed on
 * doubles, without a Value per node. Its inner operator nodes run as
 * ArithFn, one per operator and operand shapes (chosen by ev_prepare, see
 * arith_mark), which read their leaves in place and call the inner nodes
 * below them directly; the root is h_arith (or a comparison, h_arith_lt
 * ...), whose ArithFn is in root->ref. The operations and their order are
 * those of the node handlers, so the result is the same number; anything
 * else (a variable that is not a number, a division by zero) sets *bad,
 * and arith_value evaluates the tree again the general way, which raises
 * or takes the slow path (the leaves have no side effects, so reading them
 * again is harmless). */

/* The number of operators of such a tree, or -1 if n is not one. */
static int arith_ops(const Ast *n)
{
    if (n->kind == AST_NUM)
        return 0;
    if (n->kind == AST_IDENT)
        return n->scope == SC_LOCAL || n->scope == SC_GLOBAL ? 0 : -1;
    if (n->kind != AST_BINARY ||
        !(n->op == '+' || n->op == '-' || n->op == '*' || n->op == '/' || n->op == '%'))
        return -1;
    int a = arith_ops(n->a), b = arith_ops(n->b);
    return a < 0 || b < 0 ? -1 : a + b + 1;
}

typedef double (*ArithFn)(Interp *, const Ast *, bool *);

/* Operands by shape: l a local, g a global, k a number literal, e an inner
 * operator node (its ArithFn in run). */
#define AR_l(c) ar_slot(&LOCAL_OF(c), bad)
#define AR_g(c) ar_slot(&GLOBAL_OF(c), bad)
#define AR_k(c) ((c)->num)
#define AR_e(c) (((ArithFn)(c)->run)(I, (c), bad))

static inline double ar_slot(const Value *p, bool *bad)
{
    if (p->type != VAL_NUM)
        *bad = true;
    return num_bits(p->as.bits);
}

#define AR_add(x, y) ((x) + (y))
#define AR_sub(x, y) ((x) - (y))
#define AR_mul(x, y) ((x) * (y))
#define AR_div(x, y) ((y) == 0 ? (*bad = true, 0) : (x) / (y))
#define AR_mod(x, y) ((y) == 0 ? (*bad = true, 0) : (x) - fast_floor((x) / (y)) * (y))

#define AR_FN(op, sa, sb)                                                  \
    static double ar_##op##_##sa##sb(Interp *I, const Ast *n, bool *bad)   \
    {                                                                      \
        (void)I, (void)bad; /* unused by the shapes without a variable */    \
        double x = AR_##sa(n->a), y = AR_##sb(n->b);                       \
        return AR_##op(x, y);                                              \
    }
#define AR_FNS(op)                                                                         \
    AR_FN(op, l, l) AR_FN(op, l, g) AR_FN(op, l, k) AR_FN(op, l, e)                        \
    AR_FN(op, g, l) AR_FN(op, g, g) AR_FN(op, g, k) AR_FN(op, g, e)                        \
    AR_FN(op, k, l) AR_FN(op, k, g) AR_FN(op, k, k) AR_FN(op, k, e)                        \
    AR_FN(op, e, l) AR_FN(op, e, g) AR_FN(op, e, k) AR_FN(op, e, e)
#define AR_ROW(op)                                                                         \
    {{ar_##op##_ll, ar_##op##_lg, ar_##op##_lk, ar_##op##_le},                             \
     {ar_##op##_gl, ar_##op##_gg, ar_##op##_gk, ar_##op##_ge},                             \
     {ar_##op##_kl, ar_##op##_kg, ar_##op##_kk, ar_##op##_ke},                             \
     {ar_##op##_el, ar_##op##_eg, ar_##op##_ek, ar_##op##_ee}}

AR_FNS(add)
AR_FNS(sub)
AR_FNS(mul)
AR_FNS(div)
AR_FNS(mod)

/* [operator][shape of a][shape of b] */
static const ArithFn arith_fns[5][4][4] = {AR_ROW(add), AR_ROW(sub), AR_ROW(mul),
                                           AR_ROW(div), AR_ROW(mod)};

/* The shape index of an operand of an arithmetic tree. */
static int ar_shape(const Ast *c)
{
    if (c->kind == AST_IDENT)
        return c->scope == SC_LOCAL ? 0 : 1;
    return c->kind == AST_NUM ? 2 : 3;
}

/* The entry of arith_fns for the operator node n. */
static const ArithFn *arith_fn_of(const Ast *n)
{
    int op = n->op == '+' ? 0 : n->op == '-' ? 1 : n->op == '*' ? 2 : n->op == '/' ? 3 : 4;
    return &arith_fns[op][ar_shape(n->a)][ar_shape(n->b)];
}

/* An operand of a comparison root: a leaf in place, an operator node by
 * its ArithFn. */
static inline double arith_of(Interp *I, const Ast *c, bool *bad)
{
    if (c->kind == AST_NUM)
        return c->num;
    if (c->kind == AST_IDENT)
        return c->scope == SC_LOCAL ? AR_l(c) : AR_g(c);
    return AR_e(c);
}

static bool is_arith_op(const Ast *n)
{
    return n->kind == AST_BINARY && (n->op == '+' || n->op == '-' || n->op == '*' ||
                                     n->op == '/' || n->op == '%');
}

/* The general evaluation of a node of an arithmetic tree (or of a
 * comparison of two), as the node handlers do it: operands left to right,
 * then ev_binop, which raises or takes the slow path. */
__attribute__((noinline)) static Value arith_value(Interp *I, const Ast *n)
{
    if (n->kind != AST_BINARY)
        return EVAL(n); /* a leaf: its own handler */
    Value a = arith_value(I, n->a);
    interp_push(I, a);
    Value b = arith_value(I, n->b);
    interp_popn(I, 1);
    return ev_binop(I, n, n->op, a, b);
}

static Value h_arith(Interp *I, const Ast *n)
{
    bool bad = false;
    double v = (*(const ArithFn *)n->ref)(I, n, &bad);
    return bad ? arith_value(I, n) : val_num(v);
}

/* A comparison of two arithmetic trees (or leaves). */
#define ARITH_CMP(name, cmp)                                              \
    static Value h_arith_##name(Interp *I, const Ast *n)                  \
    {                                                                     \
        bool bad = false;                                                 \
        double x = arith_of(I, n->a, &bad), y = arith_of(I, n->b, &bad);  \
        return bad ? arith_value(I, n) : val_bool(x cmp y);               \
    }
ARITH_CMP(lt, <)
ARITH_CMP(le, <=)
ARITH_CMP(gt, >)
ARITH_CMP(ge, >=)

/* After ev_prepare has prepared n and its children: when n is the root of
 * an arithmetic tree or a comparison of two, its operator children run as
 * ArithFn (their own children were marked when they were prepared, as
 * roots). */
static void arith_mark(Ast *n)
{
    EvalFn f = (EvalFn)n->run;
    if (f != h_arith && f != h_arith_lt && f != h_arith_le && f != h_arith_gt &&
        f != h_arith_ge)
        return;
    if (f == h_arith)
        n->ref = (void *)arith_fn_of(n);
    if (is_arith_op(n->a))
        n->a->run = (void (*)(void))*arith_fn_of(n->a);
    if (is_arith_op(n->b))
        n->b->run = (void (*)(void))*arith_fn_of(n->b);
}

/* The shape of an operand for the shaped handlers: 'l' local, 'g' global,
 * 'k' number literal, 'e' an expression that is none of these and no other
 * leaf, 'x' anything else (constants, builtins as values). */
static char operand_shape(const Ast *c)
{
    if (c->kind == AST_NUM)
        return 'k';
    if (c->kind == AST_IDENT)
        return c->scope == SC_LOCAL ? 'l' : c->scope == SC_GLOBAL ? 'g' : 'x';
    return 'e';
}

/* Pick the variant of an arithmetic or comparison handler for the shapes of
 * a and b (the general one when there is none). */
#define PICK_SHAPED(name)                                                       \
    (sa == 'l' && sb == 'k'   ? h_##name##_lk                                   \
     : sa == 'g' && sb == 'k' ? h_##name##_gk                                   \
     : sa == 'e' && sb == 'k' ? h_##name##_ek                                   \
     : sa == 'l' && sb == 'l' ? h_##name##_ll                                   \
     : sa == 'l' && sb == 'e' ? h_##name##_le                                   \
     : sa == 'g' && sb == 'e' ? h_##name##_ge                                   \
     : sa == 'e' && sb == 'e' ? h_##name##_ee                                   \
     : sb == 'k'              ? h_##name##_k                                    \
                              : h_##name)

static EvalFn shaped_handler(const Ast *n);

static EvalFn binary_handler(const Ast *n)
{
    int ka = arith_ops(n->a), kb = arith_ops(n->b);
    if (ka >= 0 && kb >= 0 && ka + kb >= 1) {
        switch (n->op) {
        case '+': case '-': case '*': case '/': case '%': return h_arith;
        case '<': return h_arith_lt;
        case OP_LE: return h_arith_le;
        case '>': return h_arith_gt;
        case OP_GE: return h_arith_ge;
        default: break;
        }
    }
    return shaped_handler(n);
}

/* The node handler of a binary expression, by operator and operand shapes. */
static EvalFn shaped_handler(const Ast *n)
{
    char sa = operand_shape(n->a), sb = operand_shape(n->b);
    switch (n->op) {
    case '+': return PICK_SHAPED(add);
    case '-': return PICK_SHAPED(sub);
    case '*': return PICK_SHAPED(mul);
    case '/': return PICK_SHAPED(div);
    case '%': return PICK_SHAPED(mod);
    case OP_POW: return PICK_SHAPED(pow);
    case '<': return PICK_SHAPED(lt);
    case OP_LE: return PICK_SHAPED(le);
    case '>': return PICK_SHAPED(gt);
    case OP_GE: return PICK_SHAPED(ge);
    case OP_EQ:
    case OP_NE: return h_eq;
    case OP_AND: return h_and;
    case OP_OR: return h_or;
    default: return h_bad_expr;
    }
}

/* Are all of a call's arguments positional? */
static bool positional(const Ast *call)
{
    for (int i = 0; i < call->nitems; i++)
        if (call->items[i]->kind == AST_NAMED)
            return false;
    return true;
}

static EvalFn expr_handler(const Ast *n)
{
    switch (n->kind) {
    case AST_NUM: return h_num;
    case AST_IDENT: return ident_handler(n);
    case AST_BINARY: return binary_handler(n);
    case AST_UNARY: return eval_unary;
    case AST_CALL:
        if (n->a->kind == AST_IDENT && n->a->scope == SC_BUILTIN)
            return !n->b && positional(n) && bi_quick_of(n->a->ref) ? quick_handler(n)
                                                                    : h_call_builtin;
        return n->a->kind == AST_IDENT && (n->a->scope == SC_LOCAL || n->a->scope == SC_GLOBAL) &&
                       !n->b && positional(n)
                   ? h_call_pos
                   : eval_call;
    case AST_STR: return h_str;
    case AST_BOOL: return h_bool;
    case AST_NIL: return h_nil;
    case AST_COLOR: return h_color;
    case AST_LIST: return h_list;
    case AST_TUPLE: return h_tuple;
    case AST_RANGE: return eval_range;
    case AST_INDEX: return eval_index;
    case AST_FIELD: return eval_field;
    case AST_ADDR: return h_addr;
    default: return h_bad_expr;
    }
}

/* {====== Assignment ======} */

static void store(Interp *I, const Ast *t, Value v)
{
    if (t->kind == AST_IDENT) {
        if (t->scope == SC_LOCAL)
            *local(I, t->slot) = v;
        else
            I->globals[t->slot].value = v;
        return;
    }
    /* t is AST_INDEX */
    interp_push(I, v);
    Value a = EVAL(t->a);
    interp_push(I, a);
    Value idx = EVAL(t->b);
    interp_popn(I, 2);
    if (!val_is(a, OBJ_LIST))
        rt_error(I, t, "cannot assign into %s (only list items can be assigned)",
                 val_type_name(a));
    AS_LIST(a)->items[seq_index(I, t, idx, AS_LIST(a)->len, "list")] = v;
}

static int compound_op(int op)
{
    switch (op) {
    case OP_ADD_ASSIGN: return '+';
    case OP_SUB_ASSIGN: return '-';
    case OP_MUL_ASSIGN: return '*';
    case OP_DIV_ASSIGN: return '/';
    default: return '%';
    }
}

/* target op= value: read, combine, store (the target is evaluated twice
 * only when it is an index expression without side effects of note). */
static void exec_assign(Interp *I, const Ast *n)
{
    Value v = EVAL(n->b);
    if (n->op != '=') {
        interp_push(I, v);
        Value old = EVAL(n->a);
        interp_popn(I, 1);
        int op = compound_op(n->op);
        v = old.type == VAL_NUM && v.type == VAL_NUM ? num_binop(I, n, op, old.as.num, v.as.num)
                                                     : binop_slow(I, n, op, old, v);
    }
    store(I, n->a, v);
}

static void exec_incdec(Interp *I, const Ast *n)
{
    Value old = EVAL(n->a);
    if (old.type != VAL_NUM)
        rt_error(I, n, "cannot apply '%s' to %s", n->op == '+' ? "++" : "--",
                 val_type_name(old));
    store(I, n->a, val_num(old.as.num + (n->op == '+' ? 1 : -1)));
}

static void exec_let(Interp *I, const Ast *n)
{
    for (int k = -1; k < n->nitems; k++) {
        const Ast *d = k < 0 ? n : n->items[k];
        if (d->scope == SC_GLOBAL && I->globals[d->slot].from_cli && I->depth == 0)
            continue; /* -D name=value overrides the script's default */
        Value v = d->a ? EVAL(d->a) : val_nil();
        if (d->scope == SC_LOCAL)
            *local(I, d->slot) = v;
        else
            I->globals[d->slot].value = v;
    }
}

/* {====== Control flow ======} */

/* A condition's truth; comparisons give booleans, tested first. */
static inline bool test(Interp *I, const Ast *c)
{
    Value v = EVAL(c);
    return v.type == VAL_BOOL ? v.as.b : val_truthy(v);
}

/* The branches are blocks, run by their own handlers (x_block1 for one
 * statement, x_block_xf when they hold transform statements: what
 * ev_exec_block would choose). */
static int exec_if(Interp *I, const Ast *n)
{
    for (;;) {
        if (test(I, n->a))
            return EXEC(n->b);
        if (!n->c)
            return EV_NORMAL;
        if (n->c->kind != AST_IF)
            return EXEC(n->c);
        n = n->c;
    }
}

/* if x < k (<= > >=), x a local, k a number literal: compared in place;
 * anything but a number in x goes to exec_if, which raises or compares
 * the general way. */
static int x_if_lk(Interp *I, const Ast *n)
{
    const Ast *c = n->a;
    const Value *p = &LOCAL_OF(c->a);
    if (p->type != VAL_NUM)
        return exec_if(I, n);
    double x = num_bits(p->as.bits), y = c->b->num;
    bool t = c->op == '<' ? x < y : c->op == OP_LE ? x <= y : c->op == '>' ? x > y : x >= y;
    if (t)
        return EXEC(n->b);
    return n->c ? EXEC(n->c) : EV_NORMAL; /* an else block, or the next if's handler */
}

/* The handler of an if: x_if_lk for a comparison of a local with a number. */
static ExecFn if_handler(const Ast *n)
{
    const Ast *c = n->a;
    bool cmp = c->kind == AST_BINARY &&
               (c->op == '<' || c->op == OP_LE || c->op == '>' || c->op == OP_GE);
    return cmp && operand_shape(c->a) == 'l' && operand_shape(c->b) == 'k' ? x_if_lk : exec_if;
}

/* One loop iteration's bookkeeping; returns true if the loop must stop
 * with *st as its status. */
static inline bool loop_tail(Interp *I, int *st)
{
    step(I);
    interp_gc_maybe(I);
    if (*st == EV_BREAK) {
        *st = EV_NORMAL;
        return true;
    }
    if (*st == EV_RETURN)
        return true;
    *st = EV_NORMAL;
    return false;
}

static int exec_while(Interp *I, const Ast *n)
{
    int st = EV_NORMAL;
    while (val_truthy(EVAL(n->a))) {
        st = EXEC(n->b);
        if (loop_tail(I, &st))
            return st;
    }
    return EV_NORMAL;
}

static int x_block1(Interp *I, const Ast *n);
static int x_expr(Interp *I, const Ast *n);

static int loop_numbers(Interp *I, const Ast *n, double a, double b, double s)
{
    if (s == 0 || isnan(s))
        rt_error(I, n->c ? n->c : n, "the step of a for loop must not be 0");
    if (isnan(a) || isnan(b))
        rt_error(I, n->a, "range bounds must not be nan");
    int st = EV_NORMAL;
    /* a body of one plain statement runs without its block's handler */
    const Ast *one = n->b->run == (void (*)(void))x_block1 ? n->b->items[0] : NULL;
    for (double k = 0;; k++) {
        double x = a + k * s;
        if (s > 0 ? !(x < b) : !(x > b))
            break;
        *local(I, n->slot) = val_num(x);
        if (one) {
            I->cur_stmt = one;
            step(I);
            if (one->run == (void (*)(void))x_expr) { /* a call: what x_expr does */
                EVAL(one->a);
                st = I->pending;
                I->pending = EV_NORMAL;
            } else {
                st = EXEC(one);
            }
        } else {
            st = EXEC(n->b);
        }
        if (loop_tail(I, &st))
            return st;
    }
    return EV_NORMAL;
}

static int loop_items(Interp *I, const Ast *n, Value seq)
{
    *local(I, n->nslots) = seq; /* keeps seq reachable */
    int st = EV_NORMAL;
    for (int i = 0;; i++) {
        int len = val_is(seq, OBJ_LIST) ? AS_LIST(seq)->len
                  : val_is(seq, OBJ_TUPLE) ? AS_TUPLE(seq)->len
                                           : (int)AS_STR(seq)->len;
        if (i >= len)
            break;
        Value v = val_is(seq, OBJ_LIST)    ? AS_LIST(seq)->items[i]
                  : val_is(seq, OBJ_TUPLE) ? AS_TUPLE(seq)->items[i]
                                           : val_str(I, AS_STR(seq)->chars + i, 1);
        *local(I, n->slot) = v;
        st = EXEC(n->b);
        if (loop_tail(I, &st))
            return st;
    }
    return EV_NORMAL;
}

static int exec_for_in(Interp *I, const Ast *n)
{
    double s = 1;
    if (n->c) {
        Value sv = EVAL(n->c);
        if (sv.type != VAL_NUM)
            rt_error(I, n->c, "the step of a for loop must be a number, got %s",
                     val_type_name(sv));
        s = sv.as.num;
    }
    if (n->a->kind == AST_RANGE) {
        Value a = EVAL(n->a->a);
        Value b = EVAL(n->a->b);
        if (a.type != VAL_NUM || b.type != VAL_NUM)
            rt_error(I, n->a, "range bounds must be numbers, got %s and %s", val_type_name(a),
                     val_type_name(b));
        return loop_numbers(I, n, a.as.num, b.as.num, s);
    }
    Value seq = EVAL(n->a);
    if (val_is(seq, OBJ_RANGE)) {
        ObjRange *r = AS_RANGE(seq);
        return loop_numbers(I, n, r->start, r->end, n->c ? s : r->step);
    }
    if (n->c)
        rt_error(I, n->c, "'step' only applies to a range a..b");
    if (val_is(seq, OBJ_LIST) || val_is(seq, OBJ_TUPLE) || val_is(seq, OBJ_STR))
        return loop_items(I, n, seq);
    rt_error(I, n->a, "cannot loop over %s (expected a range, list, point or string)",
             val_type_name(seq));
}

static int exec_for_c(Interp *I, const Ast *n)
{
    if (n->a)
        EXEC(n->a);
    int st = EV_NORMAL;
    while (!n->b || val_truthy(EVAL(n->b))) {
        st = EXEC(n->d);
        if (loop_tail(I, &st))
            return st;
        if (n->c)
            EXEC(n->c);
    }
    return EV_NORMAL;
}

static int exec_return(Interp *I, const Ast *n)
{
    I->ret = n->a ? EVAL(n->a) : val_nil();
    return EV_RETURN;
}

/* return x, x a local: read in place */
static int x_return_local(Interp *I, const Ast *n)
{
    Value v = LOCAL_OF(n->a);
    I->ret = v.type == VAL_UNDEF ? unset(I, n->a) : v;
    return EV_RETURN;
}

static void exec_fn(Interp *I, const Ast *n)
{
    ObjFn *fn = (ObjFn *)gfx_new_obj(I, OBJ_FN, sizeof(ObjFn));
    fn->decl = (Ast *)n;
    fn->name = n->str;
    fn->src = I->cur_src;
    if (n->scope == SC_LOCAL)
        *local(I, n->slot) = val_obj(&fn->obj);
    else
        I->globals[n->slot].value = val_obj(&fn->obj);
}

/* {====== Graphics state: with, push, pop ======} */

void ev_gpush(Interp *I)
{
    if (I->ngstack >= 10000)
        interp_raise(I, 70, NULL, "too many nested push() calls (more than 10000)");
    if (I->ngstack == I->cap_gstack) {
        int ncap = I->cap_gstack ? I->cap_gstack * 2 : 16;
        I->gstack = gfx_realloc(I, I->gstack, sizeof(GState) * (size_t)I->cap_gstack,
                                sizeof(GState) * (size_t)ncap);
        I->cap_gstack = ncap;
    }
    I->gstack[I->ngstack++] = I->gs;
}

void ev_gpop(Interp *I, const Ast *at)
{
    if (I->ngstack == 0)
        interp_raise(I, 70, at, "pop() without a matching push()");
    I->gs = I->gstack[--I->ngstack];
}

void ev_apply_state(Interp *I, Value v, const Ast *at)
{
    if (val_is(v, OBJ_XFORM)) {
        ObjXform *x = AS_XFORM(v);
        double m[16], u[16];
        if (x->dim == 2) {
            ev_mat_mul(3, I->gs.xf, x->m, m);
            memcpy(I->gs.xf, m, sizeof(double) * 9);
        }
        if (x->dim == 3 || x->uniform) {
            ev_mat_mul(4, I->gs.xf3, xform_in(x, 3, u), m);
            memcpy(I->gs.xf3, m, sizeof(double) * 16);
        }
        if (!x->uniform) /* solids refuse a 2D transform, 2D drawing a 3D one */
            *(x->dim == 2 ? &I->gs.xf2_at : &I->gs.xf3_at) = at;
        return;
    }
    if (v.type == VAL_COLOR) {
        bgi_setcolor(&I->gs.bgi, bi_to_bgi(v.as.color));
        return;
    }
    if (v.type == VAL_NIL)
        return; /* a state call such as color(RED) already applied itself */
    rt_error(I, at, "'with' expects a transform or a state call such as color(RED), got %s",
             val_type_name(v));
}

static int exec_with(Interp *I, const Ast *n)
{
    ev_gpush(I);
    int mark = I->ngstack;
    for (int i = 0; i < n->nitems; i++)
        ev_apply_state(I, EVAL(n->items[i]), n->items[i]);
    int st = ev_exec_block(I, n->a);
    if (I->ngstack != mark)
        rt_error(I, n, "unbalanced push()/pop() inside 'with' (%d left open)", I->ngstack - mark);
    ev_gpop(I, n);
    return st;
}

/* {====== Transform statements ======}
 * translate(100, 100) or rotate(45) written as a statement (Processing's
 * habit) composes onto the current transform until the end of the block
 * it is written in (or the with block, or a pop()). A block that holds
 * such statements runs as x_block_xf: the first one saves the transform,
 * and the block's end puts it back. */

typedef struct EvXfScope {
    bool saved;
    int ngstack;               /* push() depth when saved: a pop() since wins */
    double xf[9], xf3[16];
    const Ast *xf2_at, *xf3_at;
} EvXfScope;

/* Could this expression statement yield a transform to apply? A call of a
 * function value or of a builtin that makes transforms. */
static bool may_yield_xform(const Ast *e)
{
    if (e->kind != AST_CALL)
        return false;
    if (e->a->kind != AST_IDENT || e->a->scope != SC_BUILTIN)
        return true;
    return bi_makes_xform(e->a->ref);
}

static bool block_has_xform_stmt(const Ast *block)
{
    for (int i = 0; i < block->nitems; i++)
        if (block->items[i]->kind == AST_EXPR && may_yield_xform(block->items[i]->a))
            return true;
    return false;
}

static void xf_statement(Interp *I, Value v, const Ast *at)
{
    EvXfScope *sc = I->xf_scope;
    if (sc && !sc->saved) {
        sc->saved = true;
        sc->ngstack = I->ngstack;
        memcpy(sc->xf, I->gs.xf, sizeof sc->xf);
        memcpy(sc->xf3, I->gs.xf3, sizeof sc->xf3);
        sc->xf2_at = I->gs.xf2_at;
        sc->xf3_at = I->gs.xf3_at;
    }
    ev_apply_state(I, v, at);
}

static int x_expr_xf(Interp *I, const Ast *n)
{
    Value v = EVAL(n->a);
    if (val_is(v, OBJ_XFORM))
        xf_statement(I, v, n->a);
    int p = I->pending;
    I->pending = EV_NORMAL;
    return p;
}

static inline int block_items(Interp *I, const Ast *block);

static int x_block_xf(Interp *I, const Ast *n)
{
    EvXfScope sc; /* filled only when a transform statement runs */
    sc.saved = false;
    EvXfScope *outer = I->xf_scope;
    I->xf_scope = &sc;
    int st = block_items(I, n);
    I->xf_scope = outer;
    if (sc.saved && I->ngstack == sc.ngstack) {
        memcpy(I->gs.xf, sc.xf, sizeof sc.xf);
        memcpy(I->gs.xf3, sc.xf3, sizeof sc.xf3);
        I->gs.xf2_at = sc.xf2_at;
        I->gs.xf3_at = sc.xf3_at;
    }
    return st;
}

/* {====== Statement handlers ======} */

static int x_expr(Interp *I, const Ast *n)
{
    EVAL(n->a);
    int p = I->pending;
    I->pending = EV_NORMAL;
    return p;
}

static int x_assign(Interp *I, const Ast *n) { exec_assign(I, n); return EV_NORMAL; }
static int x_let(Interp *I, const Ast *n) { exec_let(I, n); return EV_NORMAL; }
static int x_incdec(Interp *I, const Ast *n) { exec_incdec(I, n); return EV_NORMAL; }
static int x_fn(Interp *I, const Ast *n) { exec_fn(I, n); return EV_NORMAL; }
static int x_break(Interp *I, const Ast *n) { (void)I; (void)n; return EV_BREAK; }
static int x_continue(Interp *I, const Ast *n) { (void)I; (void)n; return EV_CONTINUE; }

/* The value of an assignment's right-hand side: an arithmetic tree is
 * computed in place (no handler call), anything else by its handler. */
static inline Value rhs_value(Interp *I, const Ast *e)
{
    if (e->run == (void (*)(void))h_arith) {
        bool bad = false;
        double v = (*(const ArithFn *)e->ref)(I, e, &bad);
        if (!bad)
            return val_num(v);
    }
    return EVAL(e);
}

static int x_assign_local(Interp *I, const Ast *n)
{
    Value v = rhs_value(I, n->b);
    *local(I, n->a->slot) = v;
    return EV_NORMAL;
}

static int x_assign_global(Interp *I, const Ast *n)
{
    Value v = rhs_value(I, n->b);
    I->globals[n->a->slot].value = v;
    return EV_NORMAL;
}

/* x op= v where x (at *slot, re-read after v: evaluating v may move the
 * stack) held something: the general path, which raises on bad operands. */
__attribute__((noinline)) static void compound_slow(Interp *I, const Ast *n, Value v,
                                                    Value *(*slot)(Interp *, const Ast *))
{
    interp_push(I, v);
    Value old = *slot(I, n->a);
    interp_popn(I, 1);
    if (old.type == VAL_UNDEF)
        unset(I, n->a);
    *slot(I, n->a) = binop_slow(I, n, compound_op(n->op), old, v);
}

static Value *slot_local(Interp *I, const Ast *t) { return local(I, t->slot); }
static Value *slot_global(Interp *I, const Ast *t) { return &I->globals[t->slot].value; }

/* x += e and friends on a local or a global holding a number */
#define COMPOUND_HANDLER(where)                                             \
    static int x_compound_##where(Interp *I, const Ast *n)                  \
    {                                                                       \
        Value v = rhs_value(I, n->b);                                       \
        Value *p = slot_##where(I, n->a);                                   \
        if (p->type != VAL_NUM || v.type != VAL_NUM) {                      \
            compound_slow(I, n, v, slot_##where);                           \
            return EV_NORMAL;                                               \
        }                                                                   \
        double x = num_bits(p->as.bits), y = num_bits(v.as.bits);           \
        switch (n->op) {                                                    \
        case OP_ADD_ASSIGN: *p = val_num(x + y); break;                     \
        case OP_SUB_ASSIGN: *p = val_num(x - y); break;                     \
        case OP_MUL_ASSIGN: *p = val_num(x * y); break;                     \
        default: *p = num_binop(I, n, compound_op(n->op), x, y); break;     \
        }                                                                   \
        return EV_NORMAL;                                                   \
    }
COMPOUND_HANDLER(local)
COMPOUND_HANDLER(global)

static int x_incdec_local(Interp *I, const Ast *n)
{
    Value *p = local(I, n->a->slot);
    if (p->type != VAL_NUM) {
        exec_incdec(I, n);
        return EV_NORMAL;
    }
    p->as.num += n->op == '+' ? 1 : -1;
    return EV_NORMAL;
}

static int x_block1(Interp *I, const Ast *n)
{
    const Ast *s = n->items[0];
    I->cur_stmt = s;
    step(I);
    return EXEC(s);
}

static inline int block_items(Interp *I, const Ast *block);

/* A block of three or more statements without transform statements. */
static int x_block(Interp *I, const Ast *n)
{
    return block_items(I, n);
}

/* The same of two statements (a function's body, often), unrolled. */
static int x_block2(Interp *I, const Ast *n)
{
    const Ast *s = n->items[0];
    I->cur_stmt = s;
    step(I);
    int st = EXEC(s);
    if (st != EV_NORMAL)
        return st;
    s = n->items[1];
    I->cur_stmt = s;
    step(I);
    return EXEC(s);
}

static int x_block0(Interp *I, const Ast *n)
{
    (void)I;
    (void)n;
    return EV_NORMAL;
}

static int x_bad(Interp *I, const Ast *n)
{
    rt_error(I, n, "cannot run a %s here", ast_kind_name(n->kind));
}

int ev_exec(Interp *I, const Ast *n)
{
    I->cur_stmt = n;
    return EXEC(n);
}

static ExecFn assign_handler(const Ast *n)
{
    const Ast *t = n->a;
    if (t->kind != AST_IDENT)
        return x_assign;
    if (n->op == '=')
        return t->scope == SC_LOCAL ? x_assign_local : x_assign_global;
    return t->scope == SC_LOCAL ? x_compound_local : t->scope == SC_GLOBAL ? x_compound_global
                                                                            : x_assign;
}

static ExecFn stmt_handler(const Ast *n)
{
    switch (n->kind) {
    case AST_EXPR: return may_yield_xform(n->a) ? x_expr_xf : x_expr;
    case AST_ASSIGN: return assign_handler(n);
    case AST_LET: return x_let;
    case AST_INCDEC:
        return n->a->kind == AST_IDENT && n->a->scope == SC_LOCAL ? x_incdec_local : x_incdec;
    case AST_IF: return if_handler(n);
    case AST_WHILE: return exec_while;
    case AST_FOR_IN: return exec_for_in;
    case AST_FOR_C: return exec_for_c;
    case AST_BREAK: return x_break;
    case AST_CONTINUE: return x_continue;
    case AST_RETURN:
        return n->a && n->a->kind == AST_IDENT && n->a->scope == SC_LOCAL ? x_return_local
                                                                           : exec_return;
    case AST_FN: return x_fn;
    case AST_WITH: return exec_with;
    case AST_BLOCK:
        if (block_has_xform_stmt(n))
            return x_block_xf;
        return n->nitems == 1   ? x_block1
               : n->nitems == 2 ? x_block2
               : n->nitems == 0 ? x_block0
                                : x_block;
    default: return x_bad;
    }
}

static bool is_statement(AstKind k)
{
    return k >= AST_BLOCK && k != AST_PARAM;
}

void ev_prepare(Ast *n)
{
    for (; n && n->kind == AST_IF; n = n->c) { /* an else-if chain in a loop */
        n->run = (void (*)(void))stmt_handler(n);
        ev_prepare(n->a);
        ev_prepare(n->b);
    }
    if (!n)
        return;
    if (n->kind == AST_NAMED || n->kind == AST_PARAM) {
        ev_prepare(n->a);
        return;
    }
    n->run = is_statement(n->kind) ? (void (*)(void))stmt_handler(n)
                                   : (void (*)(void))expr_handler(n);
    if (n->run == (void (*)(void))h_call_quick || n->run == (void (*)(void))h_call_quick_leaves)
        n->ref = (void *)bi_quick_of(n->a->ref);
    ev_prepare(n->a);
    ev_prepare(n->b);
    ev_prepare(n->c);
    ev_prepare(n->d);
    for (int i = 0; i < n->nitems && n->kind != AST_STR; i++)
        ev_prepare(n->items[i]);
    if (n->kind == AST_BINARY)
        arith_mark(n);
}

int ev_exec_block(Interp *I, const Ast *block)
{
    if (block->run == (void (*)(void))x_block_xf)
        return x_block_xf(I, block);
    return block_items(I, block);
}

static inline int block_items(Interp *I, const Ast *block)
{
    for (int i = 0; i < block->nitems; i++) {
        const Ast *s = block->items[i];
        I->cur_stmt = s;
        step(I);
        int st = EXEC(s);
        if (st != EV_NORMAL)
            return st;
    }
    return EV_NORMAL;
}

static void echo(Interp *I, Value v)
{
    if (v.type == VAL_NIL)
        return;
    StrBuf *sb = interp_scratch(I);
    val_format(I, sb, v, true);
    sb_puts(sb, "\n");
    fwrite(sb->s, 1, sb->len, I->out);
}

void ev_run_chunk(Interp *I, const Ast *root, bool repl)
{
    size_t base = I->sp;
    interp_reserve(I, (size_t)root->nslots);
    for (int i = 0; i < root->nslots; i++)
        I->stack[base + (size_t)i] = val_undef();
    I->sp = base + (size_t)root->nslots;
    I->fp = base;
    I->xf_scope = NULL; /* top-level transform statements last to the end */
    /* functions first, so calls may precede definitions */
    for (int i = 0; i < root->nitems; i++)
        if (root->items[i]->kind == AST_FN)
            exec_fn(I, root->items[i]);
    for (int i = 0; i < root->nitems; i++) {
        const Ast *s = root->items[i];
        I->cur_stmt = s; /* an error without a node of its own points here */
        step(I);
        interp_gc_maybe(I);
        if (s->kind == AST_FN)
            continue;
        if (repl && s->kind == AST_EXPR) {
            I->cur_stmt = s;
            Value v = EVAL(s->a);
            if (val_is(v, OBJ_XFORM) && may_yield_xform(s->a))
                xf_statement(I, v, s->a); /* as in a script, and shown */
            echo(I, v);
            I->pending = EV_NORMAL;
        } else {
            EXEC(s);
        }
    }
    I->sp = base;
}
