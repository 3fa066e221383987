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
    static Value h_##name(Interp *I, const Ast *n)                        \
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
    static Value h_##name##_k(Interp *I, const Ast *n)                    \
    {                                                                     \
        Value a = operand(I, n->a);                                       \
        if (a.type != VAL_NUM)                                            \
            return binop_obj(I, n, a);                                    \
        double x = a.as.num, y = n->b->num;                               \
        return expr;                                                      \
    }

NUM_HANDLERS(add, val_num(x + y))
NUM_HANDLERS(sub, val_num(x - y))
NUM_HANDLERS(mul, val_num(x * y))
NUM_HANDLERS(div, y == 0 ? div_zero(I, n) : val_num(x / y))
NUM_HANDLERS(mod, y == 0 ? div_zero(I, n) : val_num(x - fast_floor(x / y) * y))
NUM_HANDLERS(pow, val_num(pow(x, y)))
NUM_HANDLERS(lt, val_bool(x < y))
NUM_HANDLERS(le, val_bool(x <= y))
NUM_HANDLERS(gt, val_bool(x > y))
NUM_HANDLERS(ge, val_bool(x >= y))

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

/* Evaluate a call's arguments onto the stack; returns how many. */
static int push_args(Interp *I, const Ast *call)
{
    interp_reserve(I, (size_t)call->nitems);
    for (int i = 0; i < call->nitems; i++) {
        const Ast *arg = call->items[i];
        interp_push(I, EVAL(arg->kind == AST_NAMED ? arg->a : arg));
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

static Value eval_call(Interp *I, const Ast *n)
{
    if (n->a->kind == AST_IDENT && n->a->scope == SC_BUILTIN)
        return call_builtin(I, n->a->ref, n);
    Value f = EVAL(n->a);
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

static void push_trace(Interp *I, const char *name, const Ast *call)
{
    if (I->nframes == I->cap_frames) {
        int ncap = I->cap_frames ? I->cap_frames * 2 : 32;
        I->frames = gfx_realloc(I, I->frames, sizeof(TraceFrame) * (size_t)I->cap_frames,
                                sizeof(TraceFrame) * (size_t)ncap);
        I->cap_frames = ncap;
    }
    TraceFrame *f = &I->frames[I->nframes++];
    f->fn = name;
    f->src = I->cur_src;
    f->loc = call ? call->loc : (SrcLoc){0, 0, 0, 0};
}

static Value call_fn(Interp *I, ObjFn *fn, const Ast *call, size_t argbase, int nargs)
{
    const Ast *decl = fn->decl;
    if (I->depth >= I->lim.max_depth)
        interp_limit(I, RS_LIMIT_DEPTH, call,
                     "stack overflow: more than %d nested calls (raise it with --max-depth)",
                     I->lim.max_depth);
    /* each call nests C frames too: deep expressions around calls fill the C stack sooner */
    uintptr_t here = interp_stack_here();
    size_t used = here < I->stack_base ? I->stack_base - here : here - I->stack_base;
    if (I->stack_room && used > I->stack_room)
        interp_limit(I, RS_LIMIT_DEPTH, call,
                     "stack overflow: %d nested calls fill the interpreter's stack (calls inside "
                     "deeply nested expressions take more of it)", I->depth);
    interp_gc_maybe(I);
    size_t base = I->sp;
    interp_reserve(I, (size_t)decl->nslots);
    for (int i = 0; i < decl->nslots; i++)
        I->stack[base + (size_t)i] = val_undef();
    I->sp = base + (size_t)decl->nslots;
    bind_params(I, fn, call, argbase, nargs, base);
    push_trace(I, fn->name, call);
    size_t old_fp = I->fp;
    const Source *old_src = I->cur_src;
    I->depth++;
    I->fp = base;
    I->cur_src = fn->src;
    fill_defaults(I, fn);
    int st = ev_exec_block(I, decl->a);
    Value r = st == EV_RETURN ? I->ret : val_nil();
    I->ret = val_nil();
    I->depth--;
    I->fp = old_fp;
    I->cur_src = old_src;
    I->nframes--;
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

static EvalFn binary_handler(const Ast *n)
{
    bool k = n->b->kind == AST_NUM;
    switch (n->op) {
    case '+': return k ? h_add_k : h_add;
    case '-': return k ? h_sub_k : h_sub;
    case '*': return k ? h_mul_k : h_mul;
    case '/': return k ? h_div_k : h_div;
    case '%': return k ? h_mod_k : h_mod;
    case OP_POW: return k ? h_pow_k : h_pow;
    case '<': return k ? h_lt_k : h_lt;
    case OP_LE: return k ? h_le_k : h_le;
    case '>': return k ? h_gt_k : h_gt;
    case OP_GE: return k ? h_ge_k : h_ge;
    case OP_EQ:
    case OP_NE: return h_eq;
    case OP_AND: return h_and;
    case OP_OR: return h_or;
    default: return h_bad_expr;
    }
}

static EvalFn expr_handler(const Ast *n)
{
    switch (n->kind) {
    case AST_NUM: return h_num;
    case AST_IDENT: return ident_handler(n);
    case AST_BINARY: return binary_handler(n);
    case AST_UNARY: return eval_unary;
    case AST_CALL:
        return n->a->kind == AST_IDENT && n->a->scope == SC_BUILTIN ? h_call_builtin : eval_call;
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

static int exec_if(Interp *I, const Ast *n)
{
    for (;;) {
        if (val_truthy(EVAL(n->a)))
            return ev_exec_block(I, n->b);
        if (!n->c)
            return EV_NORMAL;
        if (n->c->kind != AST_IF)
            return ev_exec_block(I, n->c);
        n = n->c;
    }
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

static int loop_numbers(Interp *I, const Ast *n, double a, double b, double s)
{
    if (s == 0 || isnan(s))
        rt_error(I, n->c ? n->c : n, "the step of a for loop must not be 0");
    if (isnan(a) || isnan(b))
        rt_error(I, n->a, "range bounds must not be nan");
    int st = EV_NORMAL;
    for (double k = 0;; k++) {
        double x = a + k * s;
        if (s > 0 ? !(x < b) : !(x > b))
            break;
        *local(I, n->slot) = val_num(x);
        st = EXEC(n->b);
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

static int x_assign_local(Interp *I, const Ast *n)
{
    Value v = EVAL(n->b);
    *local(I, n->a->slot) = v;
    return EV_NORMAL;
}

static int x_assign_global(Interp *I, const Ast *n)
{
    I->globals[n->a->slot].value = EVAL(n->b);
    return EV_NORMAL;
}

/* x += e and friends on a local holding a number */
static int x_compound_local(Interp *I, const Ast *n)
{
    Value v = EVAL(n->b);
    Value *p = local(I, n->a->slot);
    if (p->type != VAL_NUM || v.type != VAL_NUM) {
        interp_push(I, v);
        Value old = *local(I, n->a->slot);
        interp_popn(I, 1);
        if (old.type == VAL_UNDEF)
            unset(I, n->a);
        *local(I, n->a->slot) = binop_slow(I, n, compound_op(n->op), old, v);
        return EV_NORMAL;
    }
    *p = num_binop(I, n, compound_op(n->op), p->as.num, v.as.num);
    return EV_NORMAL;
}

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
    return t->scope == SC_LOCAL ? x_compound_local : x_assign;
}

static ExecFn stmt_handler(const Ast *n)
{
    switch (n->kind) {
    case AST_EXPR: return may_yield_xform(n->a) ? x_expr_xf : x_expr;
    case AST_ASSIGN: return assign_handler(n);
    case AST_LET: return x_let;
    case AST_INCDEC:
        return n->a->kind == AST_IDENT && n->a->scope == SC_LOCAL ? x_incdec_local : x_incdec;
    case AST_IF: return exec_if;
    case AST_WHILE: return exec_while;
    case AST_FOR_IN: return exec_for_in;
    case AST_FOR_C: return exec_for_c;
    case AST_BREAK: return x_break;
    case AST_CONTINUE: return x_continue;
    case AST_RETURN: return exec_return;
    case AST_FN: return x_fn;
    case AST_WITH: return exec_with;
    case AST_BLOCK:
        if (block_has_xform_stmt(n))
            return x_block_xf;
        return n->nitems == 1 ? x_block1 : n->nitems == 0 ? x_block0 : ev_exec_block;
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
    ev_prepare(n->a);
    ev_prepare(n->b);
    ev_prepare(n->c);
    ev_prepare(n->d);
    for (int i = 0; i < n->nitems && n->kind != AST_STR; i++)
        ev_prepare(n->items[i]);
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
