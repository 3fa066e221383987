/* value: constructors, equality and the printed form of values. */
#include "value.h"

#include "builtins.h"
#include "interp.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

uint32_t val_hash(const char *s, size_t n)
{
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) {
        h ^= (uint8_t)s[i];
        h *= 16777619u;
    }
    return h;
}

/* {====== Size limits ======} */

void val_check_string(Interp *I, size_t len)
{
    size_t max = I->lim.max_string;
    if (len <= max)
        return;
    if (max % ((size_t)1 << 20) == 0)
        interp_limit(I, RS_LIMIT_STRING, NULL,
                     "string length limit of %zu MiB reached (raise it with --max-string)",
                     max >> 20);
    interp_limit(I, RS_LIMIT_STRING, NULL,
                 "string length limit of %zu bytes reached (raise it with --max-string)", max);
}

void val_check_list(Interp *I, size_t len)
{
    if (len > (size_t)I->lim.max_list)
        interp_limit(I, RS_LIMIT_LIST, NULL,
                     "list length limit of %d items reached (raise it with --max-list)",
                     I->lim.max_list);
}

/* {====== Constructors ======} */

Value val_str(Interp *I, const char *s, size_t len)
{
    val_check_string(I, len);
    ObjStr *o = (ObjStr *)gfx_new_obj(I, OBJ_STR, sizeof(ObjStr) + len + 1);
    o->len = len;
    memcpy(o->chars, s, len);
    o->chars[len] = 0;
    o->hash = val_hash(s, len);
    return val_obj(&o->obj);
}

Value val_cstr(Interp *I, const char *s)
{
    return val_str(I, s, strlen(s));
}

Value val_strf(Interp *I, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0)
        n = 0;
    return val_str(I, buf, (size_t)n < sizeof buf ? (size_t)n : sizeof buf - 1);
}

Value val_list(Interp *I, int cap)
{
    val_check_list(I, cap > 0 ? (size_t)cap : 0);
    ObjList *l = (ObjList *)gfx_new_obj(I, OBJ_LIST, sizeof(ObjList));
    l->items = NULL;
    l->len = l->cap = 0;
    Value v = val_obj(&l->obj);
    if (cap > 0) {
        interp_push(I, v);
        l->items = gfx_alloc(I, sizeof(Value) * (size_t)cap);
        l->cap = cap;
        interp_popn(I, 1);
    }
    return v;
}

void val_list_push(Interp *I, ObjList *l, Value v)
{
    if (l->len >= I->lim.max_list)
        val_check_list(I, (size_t)l->len + 1);
    if (l->len == l->cap) {
        int ncap = l->cap ? l->cap * 2 : 4;
        /* v may be the only reference to an object: keep it reachable */
        interp_push(I, v);
        l->items = gfx_realloc(I, l->items, sizeof(Value) * (size_t)l->cap,
                               sizeof(Value) * (size_t)ncap);
        l->cap = ncap;
        interp_popn(I, 1);
    }
    l->items[l->len++] = v;
}

Value val_tuple(Interp *I, int len)
{
    ObjTuple *t = (ObjTuple *)gfx_new_obj(I, OBJ_TUPLE, sizeof(ObjTuple) + sizeof(Value) * (size_t)len);
    t->len = len;
    for (int i = 0; i < len; i++)
        t->items[i] = val_nil();
    return val_obj(&t->obj);
}

Value val_point(Interp *I, double x, double y)
{
    Value v = val_tuple(I, 2);
    AS_TUPLE(v)->items[0] = val_num(x);
    AS_TUPLE(v)->items[1] = val_num(y);
    return v;
}

Value val_point3(Interp *I, double x, double y, double z)
{
    Value v = val_tuple(I, 3);
    AS_TUPLE(v)->items[0] = val_num(x);
    AS_TUPLE(v)->items[1] = val_num(y);
    AS_TUPLE(v)->items[2] = val_num(z);
    return v;
}

Value val_range(Interp *I, double start, double end, double step)
{
    ObjRange *r = (ObjRange *)gfx_new_obj(I, OBJ_RANGE, sizeof(ObjRange));
    r->start = start;
    r->end = end;
    r->step = step;
    return val_obj(&r->obj);
}

Value val_xform(Interp *I, int dim, const double *m)
{
    ObjXform *x = (ObjXform *)gfx_new_obj(I, OBJ_XFORM, sizeof(ObjXform));
    x->dim = dim;
    x->uniform = false;
    memset(x->m, 0, sizeof x->m);
    memcpy(x->m, m, sizeof(double) * (dim == 2 ? 9 : 16));
    return val_obj(&x->obj);
}

Value val_native(Interp *I, const NativeKind *kind, void *data, size_t bytes)
{
    ObjNative *n = (ObjNative *)gfx_new_obj(I, OBJ_NATIVE, sizeof(ObjNative));
    n->kind = kind;
    n->data = data;
    n->obj.size += bytes;
    return val_obj(&n->obj);
}

/* {====== Records ======} */

typedef struct Record {
    int n;
    const char *const *names;
    Value vals[];
} Record;

static size_t record_size(int n)
{
    return sizeof(Record) + sizeof(Value) * (size_t)n;
}

static void record_free(Interp *I, void *data)
{
    gfx_free(I, data, record_size(((Record *)data)->n));
}

static void record_mark(Interp *I, void *data)
{
    Record *r = data;
    for (int i = 0; i < r->n; i++)
        interp_mark(I, r->vals[i]);
}

static const NativeKind record_kind = {"record", record_free, record_mark};

Value val_record(Interp *I, int n, const char *const *names, const Value *vals)
{
    Record *r = gfx_alloc(I, record_size(n));
    r->n = n;
    r->names = names;
    for (int i = 0; i < n; i++)
        r->vals[i] = val_nil(); /* nothing to mark until it is wrapped */
    interp_hold(I, r, record_free); /* freed by the error boundary if wrapping fails */
    Value v = val_native(I, &record_kind, r, record_size(n));
    interp_release(I);
    for (int i = 0; i < n; i++)
        r->vals[i] = vals[i];
    return v;
}

bool val_record_get(Value rec, const char *name, Value *out)
{
    Record *r = val_native_data(rec, &record_kind);
    for (int i = 0; r && i < r->n; i++)
        if (strcmp(r->names[i], name) == 0) {
            *out = r->vals[i];
            return true;
        }
    return false;
}

/* {====== Inspection ======} */

const char *val_type_name(Value v)
{
    switch (v.type) {
    case VAL_UNDEF: return "no value";
    case VAL_NIL: return "nil";
    case VAL_BOOL: return "boolean";
    case VAL_NUM: return "number";
    case VAL_COLOR: return "color";
    default: break;
    }
    switch (v.as.obj->type) {
    case OBJ_STR: return "string";
    case OBJ_LIST: return "list";
    case OBJ_TUPLE: return AS_TUPLE(v)->len <= 3 ? "point" : "tuple";
    case OBJ_RANGE: return "range";
    case OBJ_XFORM: return "transform";
    case OBJ_FN: case OBJ_BUILTIN: return "function";
    case OBJ_NATIVE: return AS_NATIVE(v)->kind->name;
    default: return "?";
    }
}

int val_str_compare(const ObjStr *a, const ObjStr *b)
{
    size_t n = a->len < b->len ? a->len : b->len;
    int c = memcmp(a->chars, b->chars, n);
    return c ? c : (a->len > b->len) - (a->len < b->len);
}

void *val_native_data(Value v, const NativeKind *k)
{
    return val_is(v, OBJ_NATIVE) && AS_NATIVE(v)->kind == k ? AS_NATIVE(v)->data : NULL;
}

/* {====== Walks over nested values ======}
 * Comparing and printing go through nested lists, points and records with
 * an explicit stack (I->walk) rather than recursion, so no nesting depth
 * can exhaust the C stack. A container on the current path carries a walk
 * bit (WALK_A; WALK_B for the right side of a comparison), which is how a
 * list that contains itself is recognised; the entry that set a bit clears
 * it when done, and val_walk_abort clears them all when an error unwinds. */

typedef struct ValWalk {
    Obj *a, *b;           /* the containers (b: the right side of a comparison) */
    const Value *ia, *ib; /* their items */
    int n, i;             /* item count, next item */
    uint8_t set;          /* the walk bits this entry set */
} ValWalk;

enum { WALK_A = 1, WALK_B = 2 };

static void walk_push(Interp *I, Obj *a, const Value *ia, Obj *b, const Value *ib, int n)
{
    if (I->nwalk == I->cap_walk) {
        size_t ncap = I->cap_walk ? I->cap_walk * 2 : 64;
        I->walk = gfx_realloc(I, I->walk, sizeof(ValWalk) * I->cap_walk, sizeof(ValWalk) * ncap);
        I->cap_walk = ncap;
    }
    ValWalk *w = &I->walk[I->nwalk++];
    *w = (ValWalk){a, b, ia, ib, n, 0, 0};
    if (!(a->walk & WALK_A)) {
        a->walk |= WALK_A;
        w->set |= WALK_A;
    }
    if (b && !(b->walk & WALK_B)) {
        b->walk |= WALK_B;
        w->set |= WALK_B;
    }
}

static void walk_pop(Interp *I)
{
    ValWalk *w = &I->walk[--I->nwalk];
    if (w->set & WALK_A)
        w->a->walk &= (uint8_t)~WALK_A;
    if (w->set & WALK_B)
        w->b->walk &= (uint8_t)~WALK_B;
}

static void walk_unwind(Interp *I, size_t base)
{
    while (I->nwalk > base)
        walk_pop(I);
}

void val_walk_abort(Interp *I)
{
    walk_unwind(I, 0);
}

void val_walk_free(Interp *I)
{
    val_walk_abort(I);
    gfx_free(I, I->walk, sizeof(ValWalk) * I->cap_walk);
    I->walk = NULL;
    I->cap_walk = 0;
}

/* The items of a list or point (and with records, of a record). */
static bool items_of(Value v, bool records, const Value **items, int *n)
{
    if (val_is(v, OBJ_LIST)) {
        *items = AS_LIST(v)->items;
        *n = AS_LIST(v)->len;
        return true;
    }
    if (val_is(v, OBJ_TUPLE)) {
        *items = AS_TUPLE(v)->items;
        *n = AS_TUPLE(v)->len;
        return true;
    }
    Record *r = records ? val_native_data(v, &record_kind) : NULL;
    if (r) {
        *items = r->vals;
        *n = r->n;
        return true;
    }
    return false;
}

/* {====== Equality ======} */

/* Transforms are equal when every entry agrees to within 1e-9 (relative to
 * the entry's size): composites computed two ways differ in the last bits. */
static bool xform_equal(const ObjXform *x, const ObjXform *y)
{
    if (x->dim != y->dim)
        return false;
    int n = (x->dim + 1) * (x->dim + 1);
    for (int i = 0; i < n; i++) {
        double d = fabs(x->m[i] - y->m[i]), s = fmax(1, fmax(fabs(x->m[i]), fabs(y->m[i])));
        if (!(d <= 1e-9 * s))
            return false;
    }
    return true;
}

static bool color_num_equal(Color c, double n)
{
    return c.index != COLOR_RGB && n == (double)c.index;
}

enum { EQ_NO = 0, EQ_YES = 1, EQ_ITEMS = 2 };

/* Compare two objects as far as can be done without their items: EQ_ITEMS
 * means two distinct lists (or points) of the same length, equal if their
 * items are. */
static int obj_equal(Value a, Value b)
{
    Obj *x = a.as.obj, *y = b.as.obj;
    if (x == y)
        return EQ_YES;
    if (x->type != y->type)
        return EQ_NO;
    switch (x->type) {
    case OBJ_STR:
        return AS_STR(a)->len == AS_STR(b)->len &&
               memcmp(AS_STR(a)->chars, AS_STR(b)->chars, AS_STR(a)->len) == 0;
    case OBJ_LIST:
        return AS_LIST(a)->len != AS_LIST(b)->len ? EQ_NO : AS_LIST(a)->len ? EQ_ITEMS : EQ_YES;
    case OBJ_TUPLE:
        return AS_TUPLE(a)->len != AS_TUPLE(b)->len ? EQ_NO : EQ_ITEMS;
    case OBJ_RANGE:
        return AS_RANGE(a)->start == AS_RANGE(b)->start && AS_RANGE(a)->end == AS_RANGE(b)->end &&
               AS_RANGE(a)->step == AS_RANGE(b)->step;
    case OBJ_XFORM: return xform_equal(AS_XFORM(a), AS_XFORM(b));
    case OBJ_BUILTIN:
        return ((ObjBuiltin *)x)->bi == ((ObjBuiltin *)y)->bi;
    default:
        return EQ_NO;
    }
}

static int shallow_equal(Value a, Value b)
{
    if (a.type == VAL_COLOR && b.type == VAL_NUM)
        return color_num_equal(a.as.color, b.as.num);
    if (a.type == VAL_NUM && b.type == VAL_COLOR)
        return color_num_equal(b.as.color, a.as.num);
    if (a.type != b.type)
        return EQ_NO;
    switch (a.type) {
    case VAL_UNDEF:
    case VAL_NIL: return EQ_YES;
    case VAL_BOOL: return a.as.b == b.as.b;
    case VAL_NUM: return a.as.num == b.as.num;
    case VAL_COLOR:
        if (a.as.color.index != COLOR_RGB && b.as.color.index != COLOR_RGB)
            return a.as.color.index == b.as.color.index;
        return a.as.color.r == b.as.color.r && a.as.color.g == b.as.color.g &&
               a.as.color.b == b.as.color.b && a.as.color.a == b.as.color.a;
    default: return obj_equal(a, b);
    }
}

static void push_pair(Interp *I, Value a, Value b)
{
    const Value *ia = NULL, *ib = NULL;
    int n = 0;
    items_of(a, false, &ia, &n);
    items_of(b, false, &ib, &n);
    walk_push(I, a.as.obj, ia, b.as.obj, ib, n);
}

bool val_equal(Interp *I, Value a, Value b)
{
    int eq = shallow_equal(a, b);
    if (eq != EQ_ITEMS)
        return eq == EQ_YES;
    size_t base = I->nwalk;
    push_pair(I, a, b);
    while (I->nwalk > base) {
        ValWalk *w = &I->walk[I->nwalk - 1];
        if (w->i == w->n) {
            walk_pop(I);
            continue;
        }
        Value x = w->ia[w->i], y = w->ib[w->i];
        w->i++;
        interp_tick(I, 1);
        eq = shallow_equal(x, y);
        if (eq == EQ_NO) {
            walk_unwind(I, base);
            return false;
        }
        if (eq == EQ_YES)
            continue;
        /* both already on the path: comparing them would go round forever */
        if ((x.as.obj->walk & WALK_A) && (y.as.obj->walk & WALK_B))
            interp_raise(I, 70, NULL, "cannot compare two %ss that both contain themselves",
                         val_is(x, OBJ_LIST) ? "list" : "point");
        push_pair(I, x, y);
    }
    return true;
}

/* {====== Text buffers ======} */

void sb_init(StrBuf *b)
{
    b->s = NULL;
    b->len = b->cap = 0;
}

void sb_free(StrBuf *b)
{
    free(b->s);
    sb_init(b);
}

void sb_add(StrBuf *b, const char *s, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t ncap = b->cap ? b->cap : 64;
        while (ncap < b->len + n + 1)
            ncap *= 2;
        char *ns = realloc(b->s, ncap);
        if (!ns)
            return; /* output is truncated rather than lost entirely */
        b->s = ns;
        b->cap = ncap;
    }
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = 0;
}

void sb_puts(StrBuf *b, const char *s)
{
    sb_add(b, s, strlen(s));
}

void sb_printf(StrBuf *b, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n > 0)
        sb_add(b, buf, (size_t)n < sizeof buf ? (size_t)n : sizeof buf - 1);
}

/* {====== Printed forms ======} */

void val_format_num(char *buf, size_t cap, double n)
{
    if (isnan(n)) {
        snprintf(buf, cap, "nan");
        return;
    }
    if (isinf(n)) {
        snprintf(buf, cap, n > 0 ? "inf" : "-inf");
        return;
    }
    if (n == 0) {
        snprintf(buf, cap, "0"); /* also -0 */
        return;
    }
    if (n == floor(n) && fabs(n) < 1e16) {
        snprintf(buf, cap, "%.0f", n);
        return;
    }
    /* 14 significant digits, as Lua prints: floating-point noise such as
     * 150.00000000000003 from a rotation shows as 150 */
    snprintf(buf, cap, "%.14g", n);
    if (strcmp(buf, "-0") == 0)
        snprintf(buf, cap, "0");
}

static void format_color(StrBuf *b, Color c)
{
    static const char *const names[16] = {
        "BLACK", "BLUE", "GREEN", "CYAN", "RED", "MAGENTA", "BROWN", "LIGHTGRAY", "DARKGRAY",
        "LIGHTBLUE", "LIGHTGREEN", "LIGHTCYAN", "LIGHTRED", "LIGHTMAGENTA", "YELLOW", "WHITE"};
    if (c.index != COLOR_RGB) {
        sb_puts(b, names[c.index & 15]);
        return;
    }
    sb_printf(b, "#%02x%02x%02x", c.r, c.g, c.b);
    if (c.a != 255)
        sb_printf(b, "%02x", c.a);
}

static void format_matrix(StrBuf *b, const ObjXform *x)
{
    int n = x->dim + 1;
    char cells[16][40];
    int width[4] = {1, 1, 1, 1}; /* per column, so columns line up */
    for (int i = 0; i < n * n; i++) {
        val_format_num(cells[i], sizeof cells[i], x->m[i]);
        int w = (int)strlen(cells[i]);
        if (w > width[i % n])
            width[i % n] = w;
    }
    for (int r = 0; r < n; r++) {
        sb_puts(b, r ? "\n[" : "[");
        for (int c = 0; c < n; c++)
            sb_printf(b, "%s%*s", c ? "  " : "", width[c], cells[r * n + c]);
        sb_puts(b, "]");
    }
}

/* Everything but the items of lists, points and records. */
static void format_obj(StrBuf *b, Value v, bool quote)
{
    char num[64], num2[64], num3[64];
    switch (v.as.obj->type) {
    case OBJ_STR:
        if (quote)
            sb_puts(b, "\"");
        sb_add(b, AS_STR(v)->chars, AS_STR(v)->len);
        if (quote)
            sb_puts(b, "\"");
        break;
    case OBJ_RANGE:
        val_format_num(num, sizeof num, AS_RANGE(v)->start);
        val_format_num(num2, sizeof num2, AS_RANGE(v)->end);
        sb_printf(b, "%s..%s", num, num2);
        if (AS_RANGE(v)->step != 1) {
            val_format_num(num3, sizeof num3, AS_RANGE(v)->step);
            sb_printf(b, " step %s", num3);
        }
        break;
    case OBJ_XFORM: format_matrix(b, AS_XFORM(v)); break;
    case OBJ_FN: sb_printf(b, "<fn %s>", AS_FN(v)->name); break;
    case OBJ_BUILTIN: sb_printf(b, "<builtin %s>", ((ObjBuiltin *)v.as.obj)->bi->name); break;
    case OBJ_NATIVE: bi_format_native(b, v); break;
    default: break;
    }
}

static void format_leaf(StrBuf *b, Value v, bool quote)
{
    char num[64];
    switch (v.type) {
    case VAL_UNDEF:
    case VAL_NIL: sb_puts(b, "nil"); break;
    case VAL_BOOL: sb_puts(b, v.as.b ? "true" : "false"); break;
    case VAL_NUM:
        val_format_num(num, sizeof num, v.as.num);
        sb_puts(b, num);
        break;
    case VAL_COLOR: format_color(b, v.as.color); break;
    default: format_obj(b, v, quote); break;
    }
}

/* Brackets of a container: [list], (point), {record}. */
static const char *brackets(const Obj *o)
{
    return o->type == OBJ_LIST ? "[]" : o->type == OBJ_TUPLE ? "()" : "{}";
}

static void open_container(Interp *I, StrBuf *b, Value v, const Value *items, int n)
{
    sb_add(b, brackets(v.as.obj), 1);
    walk_push(I, v.as.obj, items, NULL, NULL, n);
}

/* val_format, or with cap < SIZE_MAX its brief form: it stops once b
 * holds more than cap bytes and is not held to the string-length limit. */
static void format_upto(Interp *I, StrBuf *b, Value v, bool quote, size_t cap)
{
    const Value *items;
    int n;
    if (!items_of(v, true, &items, &n)) {
        format_leaf(b, v, quote);
        if (cap == SIZE_MAX)
            val_check_string(I, b->len);
        return;
    }
    size_t base = I->nwalk;
    open_container(I, b, v, items, n);
    while (I->nwalk > base) {
        ValWalk *w = &I->walk[I->nwalk - 1];
        if (w->i == w->n) {
            sb_add(b, brackets(w->a) + 1, 1);
            walk_pop(I);
            continue;
        }
        int i = w->i++;
        if (i)
            sb_puts(b, ", ");
        if (w->a->type == OBJ_NATIVE)
            sb_printf(b, "%s: ", ((Record *)((ObjNative *)w->a)->data)->names[i]);
        Value c = w->ia[i];
        interp_tick(I, 1);
        if (!items_of(c, true, &items, &n))
            format_leaf(b, c, true);
        else if (c.as.obj->walk & WALK_A)
            sb_puts(b, c.as.obj->type == OBJ_LIST ? "[...]" : c.as.obj->type == OBJ_TUPLE ? "(...)" : "{...}");
        else
            open_container(I, b, c, items, n);
        if (cap == SIZE_MAX) {
            val_check_string(I, b->len);
        } else if (b->len > cap) {
            walk_unwind(I, base);
            return;
        }
    }
}

void val_format(Interp *I, StrBuf *b, Value v, bool quote)
{
    format_upto(I, b, v, quote, SIZE_MAX);
}

void val_format_brief(Interp *I, StrBuf *b, Value v, size_t cap)
{
    format_upto(I, b, v, true, cap);
}
