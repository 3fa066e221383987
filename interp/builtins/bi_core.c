/* bi_core: printing, maths, strings, lists, colours and state push/pop. */
#define _GNU_SOURCE /* memmem (POSIX.1-2024; glibc and musl declare it for _GNU_SOURCE) */
#include "builtins/image/bi_img.h"
#include "builtins.h"
#include "image/colorspace.h"
#include "eval.h"
#include "help.h"
#include "xmath.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NUM(i) bi_num(a, i)

/* {====== Printing and conversion ======} */

static Value bi_print(Interp *I, BiArgs *a)
{
    StrBuf *sb = interp_scratch(I);
    for (int i = 0; i < a->nrest; i++) {
        if (i)
            sb_puts(sb, " ");
        val_format(I, sb, a->rest[i], false);
    }
    sb_puts(sb, "\n");
    fwrite(sb->s, 1, sb->len, I->out);
    return val_nil();
}

static Value bi_tostr(Interp *I, BiArgs *a)
{
    StrBuf *sb = interp_scratch(I);
    val_format(I, sb, a->v[0], false);
    return val_str(I, sb->s ? sb->s : "", sb->len);
}

static Value bi_num_of(Interp *I, BiArgs *a)
{
    Value v = a->v[0];
    if (v.type == VAL_NUM)
        return v;
    if (v.type == VAL_BOOL)
        return val_num(v.as.b);
    if (v.type == VAL_COLOR && v.as.color.index != COLOR_RGB)
        return val_num(v.as.color.index);
    if (val_is(v, OBJ_STR)) {
        const char *s = AS_STR(v)->chars, *stop = s + AS_STR(v)->len;
        char *end;
        double d = strtod(s, &end);
        while (end < stop && *end == ' ')
            end++;
        if (end != s && end == stop)
            return val_num(d);
        bi_arg_error(I, a, 0, "'%.60s' is not a number", s);
    }
    bi_arg_error(I, a, 0, "cannot convert %s to a number", val_type_name(v));
}

static Value bi_type(Interp *I, BiArgs *a)
{
    return val_cstr(I, val_type_name(a->v[0]));
}

static Value bi_assert(Interp *I, BiArgs *a)
{
    if (!val_truthy(a->v[0]))
        interp_raise(I, 70, NULL, "assertion failed%s%s", a->given[1] ? ": " : "",
                     a->given[1] ? bi_str(a, 1) : "");
    return val_nil();
}

static Value bi_error_fn(Interp *I, BiArgs *a)
{
    interp_raise(I, 70, NULL, "%s", bi_str(a, 0));
}

/* {====== Maths (degrees) ======} */

static Value bi_sin(Interp *I, BiArgs *a) { (void)I; return val_num(xm_sind(NUM(0))); }
static Value bi_cos(Interp *I, BiArgs *a) { (void)I; return val_num(xm_cosd(NUM(0))); }
static Value bi_tan(Interp *I, BiArgs *a) { (void)I; return val_num(xm_tand(NUM(0))); }
static Value bi_asin(Interp *I, BiArgs *a) { (void)I; return val_num(xm_deg(asin(NUM(0)))); }
static Value bi_acos(Interp *I, BiArgs *a) { (void)I; return val_num(xm_deg(acos(NUM(0)))); }
static Value bi_atan(Interp *I, BiArgs *a) { (void)I; return val_num(xm_deg(atan(NUM(0)))); }
static Value bi_atan2(Interp *I, BiArgs *a) { (void)I; return val_num(xm_deg(atan2(NUM(0), NUM(1)))); }
static Value bi_abs(Interp *I, BiArgs *a) { (void)I; return val_num(fabs(NUM(0))); }
static Value bi_floor(Interp *I, BiArgs *a) { (void)I; return val_num(floor(NUM(0)) + 0.0); }
static Value bi_ceil(Interp *I, BiArgs *a) { (void)I; return val_num(ceil(NUM(0)) + 0.0); }
static Value bi_round(Interp *I, BiArgs *a) { (void)I; return val_num(round(NUM(0)) + 0.0); }
static Value bi_trunc(Interp *I, BiArgs *a) { (void)I; return val_num(trunc(NUM(0)) + 0.0); }
static Value bi_int_of(Interp *I, BiArgs *a) { (void)I; return val_num(bi_to_int(NUM(0)) + 0.0); }
static Value bi_pow(Interp *I, BiArgs *a) { (void)I; return val_num(pow(NUM(0), NUM(1))); }
static Value bi_exp(Interp *I, BiArgs *a) { (void)I; return val_num(exp(NUM(0))); }
static Value bi_hypot(Interp *I, BiArgs *a) { (void)I; return val_num(hypot(NUM(0), NUM(1))); }
static Value bi_radians(Interp *I, BiArgs *a) { (void)I; return val_num(NUM(0) * M_PI / 180); }
static Value bi_degrees(Interp *I, BiArgs *a) { (void)I; return val_num(NUM(0) * 180 / M_PI); }

static Value bi_sqrt(Interp *I, BiArgs *a)
{
    if (NUM(0) < 0)
        bi_arg_error(I, a, 0, "square root of a negative number (%g)", NUM(0));
    return val_num(sqrt(NUM(0)));
}

static Value bi_log(Interp *I, BiArgs *a)
{
    if (NUM(0) <= 0)
        bi_arg_error(I, a, 0, "logarithm of a number that is not positive (%g)", NUM(0));
    double base = a->given[1] ? NUM(1) : 0;
    return val_num(base ? log(NUM(0)) / log(base) : log(NUM(0)));
}

static Value bi_sign(Interp *I, BiArgs *a)
{
    (void)I;
    double x = NUM(0);
    return val_num(x > 0 ? 1 : x < 0 ? -1 : 0);
}

/* min/max over arguments, or over one list. */
static Value extreme(Interp *I, BiArgs *a, bool want_max)
{
    const Value *v = a->rest;
    int n = a->nrest;
    if (n == 1 && val_is(v[0], OBJ_LIST)) {
        n = AS_LIST(v[0])->len;
        v = AS_LIST(v[0])->items;
    }
    if (n == 0)
        bi_error(I, "needs at least one number");
    double best = 0;
    for (int i = 0; i < n; i++) {
        if (v[i].type != VAL_NUM)
            bi_error(I, "number expected, got %s", val_type_name(v[i]));
        if (i == 0 || (want_max ? v[i].as.num > best : v[i].as.num < best))
            best = v[i].as.num;
    }
    return val_num(best);
}

static Value bi_min(Interp *I, BiArgs *a) { return extreme(I, a, false); }
static Value bi_max(Interp *I, BiArgs *a) { return extreme(I, a, true); }

static Value bi_clamp(Interp *I, BiArgs *a)
{
    double x = NUM(0), lo = NUM(1), hi = NUM(2);
    if (lo > hi)
        bi_arg_error(I, a, 1, "lower bound %g is above the upper bound %g", lo, hi);
    return val_num(x < lo ? lo : x > hi ? hi : x);
}

static Value lerp_value(Interp *I, BiArgs *a, Value x, Value y, double t, int depth);

static Value lerp_seq(Interp *I, BiArgs *a, const Value *x, const Value *y, int n, double t,
                      int depth)
{
    Value out = val_tuple(I, n);
    interp_push(I, out);
    for (int i = 0; i < n; i++) {
        interp_tick(I, 1);
        AS_TUPLE(out)->items[i] = lerp_value(I, a, x[i], y[i], t, depth + 1);
    }
    interp_popn(I, 1);
    return out;
}

static Value lerp_value(Interp *I, BiArgs *a, Value x, Value y, double t, int depth)
{
    if (depth > 64)
        bi_error(I, "points nested too deeply to interpolate (more than 64 levels)");
    if (x.type == VAL_NUM && y.type == VAL_NUM)
        return val_num(x.as.num + (y.as.num - x.as.num) * t);
    if (x.type == VAL_COLOR && y.type == VAL_COLOR) {
        Color c = x.as.color, d = y.as.color, o;
        o.r = (uint8_t)lround(c.r + (d.r - c.r) * t);
        o.g = (uint8_t)lround(c.g + (d.g - c.g) * t);
        o.b = (uint8_t)lround(c.b + (d.b - c.b) * t);
        o.a = (uint8_t)lround(c.a + (d.a - c.a) * t);
        o.index = COLOR_RGB;
        return val_color(o);
    }
    if (val_is(x, OBJ_TUPLE) && val_is(y, OBJ_TUPLE) && AS_TUPLE(x)->len == AS_TUPLE(y)->len)
        return lerp_seq(I, a, AS_TUPLE(x)->items, AS_TUPLE(y)->items, AS_TUPLE(x)->len, t, depth);
    bi_error(I, "cannot interpolate between %s and %s", val_type_name(x), val_type_name(y));
}

static Value bi_lerp(Interp *I, BiArgs *a)
{
    double t = NUM(2);
    if (a->v[0].type == VAL_COLOR || a->v[1].type == VAL_COLOR) {
        if (!(t >= 0 && t <= 1))
            t = t < 0 ? 0 : 1;
    }
    return lerp_value(I, a, a->v[0], a->v[1], t, 0);
}

static Value bi_random(Interp *I, BiArgs *a)
{
    double r = xm_random(I->rng);
    if (!a->given[0])
        return val_num(r);
    if (!a->given[1]) {
        /* Turbo C's random(n): an integer 0 .. n-1 */
        double n = floor(NUM(0));
        if (n < 1)
            bi_arg_error(I, a, 0, "random(n) needs n >= 1, got %g", NUM(0));
        return val_num(floor(r * n));
    }
    return val_num(NUM(0) + r * (NUM(1) - NUM(0)));
}

static Value bi_seed(Interp *I, BiArgs *a)
{
    double n = NUM(0);
    /* any whole number a double holds exactly (fractions are cut, as in C) */
    if (!(fabs(n) < 9007199254740992.0))
        bi_arg_error(I, a, 0, "seed must be a number from -2^53 to 2^53, got %g", n);
    xm_seed(I->rng, (uint64_t)(int64_t)n);
    return val_nil();
}

/* {====== Strings ======} */

static Value bi_len(Interp *I, BiArgs *a)
{
    Value v = a->v[0];
    if (val_is(v, OBJ_STR))
        return val_num((double)AS_STR(v)->len);
    if (val_is(v, OBJ_LIST))
        return val_num(AS_LIST(v)->len);
    if (val_is(v, OBJ_TUPLE))
        return val_num(AS_TUPLE(v)->len);
    if (val_is(v, OBJ_RANGE)) {
        ObjRange *r = AS_RANGE(v);
        double n = ceil((r->end - r->start) / r->step);
        return val_num(n > 0 ? n : 0);
    }
    bi_arg_error(I, a, 0, "string, list, point or range expected, got %s", val_type_name(v));
}

static Value map_case(Interp *I, BiArgs *a, int (*fn)(int))
{
    ObjStr *s = AS_STR(a->v[0]);
    Value out = val_str(I, s->chars, s->len);
    for (size_t i = 0; i < s->len; i++)
        AS_STR(out)->chars[i] = (char)fn((unsigned char)s->chars[i]);
    return out;
}

static int up(int c) { return c >= 'a' && c <= 'z' ? c - 32 : c; }
static int down(int c) { return c >= 'A' && c <= 'Z' ? c + 32 : c; }
static Value bi_upper(Interp *I, BiArgs *a) { return map_case(I, a, up); }
static Value bi_lower(Interp *I, BiArgs *a) { return map_case(I, a, down); }

static Value bi_substr(Interp *I, BiArgs *a)
{
    ObjStr *s = AS_STR(a->v[0]);
    double start = NUM(1), n = a->given[2] ? NUM(2) : (double)s->len;
    if (start < 0)
        start += (double)s->len;
    if (start < 0)
        start = 0;
    if (start > (double)s->len)
        start = (double)s->len;
    if (n < 0)
        n = 0;
    if (start + n > (double)s->len)
        n = (double)s->len - start;
    return val_str(I, s->chars + (size_t)start, (size_t)n);
}

/* Strings are byte sequences that may hold NUL bytes: every string builtin
 * works on lengths, never on C strings. memmem is linear in the length of
 * the text (glibc's two-way search), so no text makes a search slow. */
static const char *find_in(const ObjStr *s, size_t from, const ObjStr *part)
{
    return memmem(s->chars + from, s->len - from, part->chars, part->len);
}

static Value bi_find(Interp *I, BiArgs *a)
{
    (void)I;
    const ObjStr *s = AS_STR(a->v[0]);
    const char *p = find_in(s, 0, AS_STR(a->v[1]));
    return val_num(p ? (double)(p - s->chars) : -1);
}

static Value bi_split(Interp *I, BiArgs *a)
{
    const ObjStr *s = AS_STR(a->v[0]);
    const ObjStr *sep = a->given[1] ? AS_STR(a->v[1]) : AS_STR(val_cstr(I, " "));
    if (sep->len == 0)
        bi_arg_error(I, a, 1, "separator must not be empty");
    Value out = val_list(I, 0);
    interp_push(I, out);
    for (size_t at = 0;;) {
        const char *p = find_in(s, at, sep);
        size_t n = p ? (size_t)(p - s->chars) - at : s->len - at;
        interp_tick(I, 1);
        val_list_push(I, AS_LIST(out), val_str(I, s->chars + at, n));
        if (!p)
            break;
        at += n + sep->len;
    }
    interp_popn(I, 1);
    return out;
}

/* Append n bytes to the scratch text, within the string-length limit. */
static void add_text(Interp *I, StrBuf *sb, const char *s, size_t n)
{
    val_check_string(I, sb->len + n);
    sb_add(sb, s, n);
}

static Value bi_join(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    const ObjStr *sep = a->given[1] ? AS_STR(a->v[1]) : NULL;
    StrBuf *sb = interp_scratch(I);
    for (int i = 0; i < l->len; i++) {
        if (i && sep)
            add_text(I, sb, sep->chars, sep->len);
        val_format(I, sb, l->items[i], false);
    }
    return val_str(I, sb->s ? sb->s : "", sb->len);
}

static Value bi_replace(Interp *I, BiArgs *a)
{
    const ObjStr *s = AS_STR(a->v[0]), *from = AS_STR(a->v[1]), *to = AS_STR(a->v[2]);
    if (from->len == 0)
        bi_arg_error(I, a, 1, "text to replace must not be empty");
    StrBuf *sb = interp_scratch(I);
    size_t at = 0;
    for (const char *p; (p = find_in(s, at, from)); at = (size_t)(p - s->chars) + from->len) {
        interp_tick(I, 1);
        add_text(I, sb, s->chars + at, (size_t)(p - s->chars) - at);
        add_text(I, sb, to->chars, to->len);
    }
    add_text(I, sb, s->chars + at, s->len - at);
    return val_str(I, sb->s ? sb->s : "", sb->len);
}

/* {====== Lists and state push/pop ======} */

/* push(list, value) appends; push() with no arguments saves the graphics
 * state (the unscoped form of with). */
static Value bi_push(Interp *I, BiArgs *a)
{
    if (!a->given[0]) {
        ev_gpush(I);
        return val_nil();
    }
    if (!val_is(a->v[0], OBJ_LIST))
        bi_arg_error(I, a, 0, "list expected, got %s", val_type_name(a->v[0]));
    if (!a->given[1])
        bi_arg_error(I, a, 1, "value expected, got no value");
    val_list_push(I, AS_LIST(a->v[0]), a->v[1]);
    return a->v[0];
}

static Value bi_pop(Interp *I, BiArgs *a)
{
    if (!a->given[0]) {
        ev_gpop(I, a->call);
        return val_nil();
    }
    if (!val_is(a->v[0], OBJ_LIST))
        bi_arg_error(I, a, 0, "list expected, got %s", val_type_name(a->v[0]));
    ObjList *l = AS_LIST(a->v[0]);
    if (l->len == 0)
        bi_arg_error(I, a, 0, "cannot pop from an empty list");
    return l->items[--l->len];
}

static Value bi_range(Interp *I, BiArgs *a)
{
    double start = a->given[1] ? NUM(0) : 0, end = a->given[1] ? NUM(1) : NUM(0);
    double st = a->given[2] ? NUM(2) : 1;
    if (st == 0 || isnan(st))
        bi_arg_error(I, a, 2, "step must not be 0");
    double count = ceil((end - start) / st);
    if (count > 1e7)
        bi_error(I, "range of %g items is too long (at most 10000000)", count);
    Value out = val_list(I, count > 0 ? (int)count : 0);
    for (double k = 0; k < count; k++)
        AS_LIST(out)->items[AS_LIST(out)->len++] = val_num(start + k * st);
    return out;
}

static Value bi_insert(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    double i = NUM(1);
    if (i < 0)
        i += l->len + 1;
    if (!(i >= 0 && i <= l->len))
        bi_arg_error(I, a, 1, "index %g out of range (list of %d)", NUM(1), l->len);
    val_list_push(I, l, a->v[2]);
    memmove(l->items + (int)i + 1, l->items + (int)i, sizeof(Value) * (size_t)(l->len - 1 - (int)i));
    l->items[(int)i] = a->v[2];
    return a->v[0];
}

static Value bi_remove(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    double i = NUM(1);
    if (i < 0)
        i += l->len;
    if (!(i >= 0 && i < l->len))
        bi_arg_error(I, a, 1, "index %g out of range (list of %d)", NUM(1), l->len);
    Value v = l->items[(int)i];
    memmove(l->items + (int)i, l->items + (int)i + 1, sizeof(Value) * (size_t)(l->len - 1 - (int)i));
    l->len--;
    return v;
}

static Value bi_reverse(Interp *I, BiArgs *a)
{
    (void)I;
    ObjList *l = AS_LIST(a->v[0]);
    for (int i = 0, j = l->len - 1; i < j; i++, j--) {
        Value t = l->items[i];
        l->items[i] = l->items[j];
        l->items[j] = t;
    }
    return a->v[0];
}

/* A total order (qsort needs one): numbers with nan last, strings by bytes
 * (a prefix first). */
static int cmp_values(const void *x, const void *y)
{
    const Value *a = x, *b = y;
    if (a->type == VAL_NUM && b->type == VAL_NUM) {
        double p = a->as.num, q = b->as.num;
        if (isnan(p) || isnan(q))
            return isnan(p) - isnan(q);
        return (p > q) - (p < q);
    }
    return val_str_compare(AS_STR(*a), AS_STR(*b));
}

static Value bi_sort(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    bool nums = true, strs = true;
    for (int i = 0; i < l->len; i++) {
        nums &= l->items[i].type == VAL_NUM;
        strs &= val_is(l->items[i], OBJ_STR);
    }
    if (!nums && !strs)
        bi_arg_error(I, a, 0, "can only sort a list of numbers or of strings");
    if (l->len > 1)
        qsort(l->items, (size_t)l->len, sizeof(Value), cmp_values);
    return a->v[0];
}

static Value bi_sum(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[0]);
    double s = 0;
    for (int i = 0; i < l->len; i++) {
        if (l->items[i].type != VAL_NUM)
            bi_arg_error(I, a, 0, "list of numbers expected, found %s", val_type_name(l->items[i]));
        s += l->items[i].as.num;
    }
    return val_num(s);
}

static Value bi_contains(Interp *I, BiArgs *a)
{
    (void)I;
    Value c = a->v[0];
    if (val_is(c, OBJ_STR))
        return val_bool(val_is(a->v[1], OBJ_STR) && find_in(AS_STR(c), 0, AS_STR(a->v[1])));
    const Value *it = val_is(c, OBJ_LIST) ? AS_LIST(c)->items : AS_TUPLE(c)->items;
    int n = val_is(c, OBJ_LIST) ? AS_LIST(c)->len : AS_TUPLE(c)->len;
    for (int i = 0; i < n; i++)
        if (val_equal(I, it[i], a->v[1]))
            return val_bool(true);
    return val_bool(false);
}

/* copy(list) copies a list; copy("layer") copies a layer's pixels into the
 * current layer (Photoshop's copy and paste, bi_img.c). */
static Value bi_copy(Interp *I, BiArgs *a)
{
    if (val_is(a->v[0], OBJ_STR))
        return bi_img_copy(I, a);
    ObjList *l = AS_LIST(a->v[0]);
    Value out = val_list(I, l->len);
    if (l->len)
        memcpy(AS_LIST(out)->items, l->items, sizeof(Value) * (size_t)l->len);
    AS_LIST(out)->len = l->len;
    return out;
}

/* {====== Colours ======} */

static uint8_t channel(Interp *I, BiArgs *a, int i)
{
    double v = NUM(i);
    if (!(v >= 0 && v <= 255))
        bi_arg_error(I, a, i, "channel must be 0..255, got %g", v);
    return (uint8_t)lround(v);
}

static Value bi_rgb(Interp *I, BiArgs *a)
{
    Color c = {channel(I, a, 0), channel(I, a, 1), channel(I, a, 2), 255, COLOR_RGB};
    if (a->n > 3 && a->given[3])
        c.a = channel(I, a, 3);
    return val_color(c);
}

static Value bi_hsv(Interp *I, BiArgs *a)
{
    double h = fmod(NUM(0), 360), s = NUM(1), v = NUM(2);
    if (h < 0)
        h += 360;
    if (!(s >= 0 && s <= 1))
        bi_arg_error(I, a, 1, "saturation must be 0..1, got %g", s);
    if (!(v >= 0 && v <= 1))
        bi_arg_error(I, a, 2, "value must be 0..1, got %g", v);
    double hsv[3] = {h, s, v}, rgb[3];
    cs_hsv_to_rgb(hsv, rgb); /* runtime/image/colorspace.c */
    Color col = {(uint8_t)lround(rgb[0] * 255), (uint8_t)lround(rgb[1] * 255),
                 (uint8_t)lround(rgb[2] * 255), 255, COLOR_RGB};
    if (a->given[3])
        col.a = channel(I, a, 3);
    return val_color(col);
}

/* {====== Tables ======} */

const Builtin bi_core_table[] = {
    {"print", bi_print, "...", "Print the values separated by spaces, then a newline."},
    {"str", bi_tostr, "value:any", "The printed form of a value, as a string."},
    {"num", bi_num_of, "value:any", "Convert a string (or boolean, palette colour) to a number."},
    {"type", bi_type, "value:any", "The type name of a value: \"number\", \"list\", ..."},
    {"assert", bi_assert, "cond:any, message:str?", "Stop with an error if cond is false or nil."},
    {"error", bi_error_fn, "message:str", "Stop with an error message."},
    {"sin", bi_sin, "deg:num", "Sine of an angle in degrees (exact at multiples of 30 and 45)."},
    {"cos", bi_cos, "deg:num", "Cosine of an angle in degrees."},
    {"tan", bi_tan, "deg:num", "Tangent of an angle in degrees."},
    {"asin", bi_asin, "x:num", "Arc sine, in degrees (-90..90)."},
    {"acos", bi_acos, "x:num", "Arc cosine, in degrees (0..180)."},
    {"atan", bi_atan, "x:num", "Arc tangent, in degrees (-90..90)."},
    {"atan2", bi_atan2, "y:num, x:num",
     "Angle of the vector (x, y) in degrees, -180..180, from +x towards +y: clockwise on the "
     "y-down screen, as rotate() turns."},
    {"sqrt", bi_sqrt, "x:num", "Square root."},
    {"abs", bi_abs, "x:num", "Absolute value."},
    {"floor", bi_floor, "x:num", "Largest integer <= x."},
    {"ceil", bi_ceil, "x:num", "Smallest integer >= x."},
    {"round", bi_round, "x:num", "Nearest integer (halves away from zero)."},
    {"trunc", bi_trunc, "x:num", "Integer part (toward zero)."},
    {"int", bi_int_of, "x:num", "C's conversion to int: toward zero (after snapping within 1e-9)."},
    {"pow", bi_pow, "x:num, y:num", "x to the power y (also x ** y)."},
    {"exp", bi_exp, "x:num", "e to the power x."},
    {"log", bi_log, "x:num, base:num?", "Natural logarithm, or to the given base."},
    {"hypot", bi_hypot, "x:num, y:num", "sqrt(x*x + y*y) without overflow."},
    {"sign", bi_sign, "x:num", "-1, 0 or 1."},
    {"radians", bi_radians, "deg:num", "Degrees to radians (angles are degrees everywhere else)."},
    {"degrees", bi_degrees, "rad:num", "Radians to degrees."},
    {"min", bi_min, "...", "Smallest of the numbers (or of one list)."},
    {"max", bi_max, "...", "Largest of the numbers (or of one list)."},
    {"clamp", bi_clamp, "x:num, lo:num, hi:num", "x limited to lo..hi."},
    {"lerp", bi_lerp, "a:num|point|point3|color|seq, b:num|point|point3|color|seq, t:num",
     "Linear interpolation a + (b - a) * t, for numbers, points and colours."},
    {"random", bi_random, "a:num?, b:num?",
     "random(): 0 <= x < 1; random(n): integer 0..n-1 (as Turbo C); random(a, b): a <= x < b."},
    {"seed", bi_seed, "n:num", "Restart random() from seed n (the default seed is fixed)."},
    {"len", bi_len, "value:any", "Length of a string, list, point or range."},
    {"upper", bi_upper, "s:str", "Upper-case copy (ASCII letters)."},
    {"lower", bi_lower, "s:str", "Lower-case copy (ASCII letters)."},
    {"substr", bi_substr, "s:str, start:int, count:int?", "Part of a string (negative start counts from the end)."},
    {"find", bi_find, "s:str, part:str", "Byte offset of part in s, or -1."},
    {"split", bi_split, "s:str, sep:str?", "Split at every sep (default a space)."},
    {"join", bi_join, "items:list, sep:str?", "Join printed items with sep between them."},
    {"replace", bi_replace, "s:str, from:str, to:str", "Replace every from with to."},
    {"push", bi_push, "list:any?, value:any?",
     "push(list, v) appends v and returns the list; push() saves the graphics state."},
    {"pop", bi_pop, "list:any?",
     "pop(list) removes and returns the last item; pop() restores the graphics state."},
    {"range", bi_range, "a:num, b:num?, step:num?", "List a, a+step, ... < b (range(n) is 0..n-1)."},
    {"insert", bi_insert, "list:list, index:int, value:any", "Insert value before index."},
    {"remove", bi_remove, "list:list, index:int", "Remove and return the item at index."},
    {"reverse", bi_reverse, "list:list", "Reverse a list in place and return it."},
    {"sort", bi_sort, "list:list", "Sort numbers or strings in place and return the list."},
    {"sum", bi_sum, "list:list", "Sum of a list of numbers."},
    {"contains", bi_contains, "container:str|seq, value:any", "Whether value is in the list or string."},
    {"copy", bi_copy, "what:list|str",
     "copy(list): a shallow copy of a list; copy(\"layer\"): paste that layer's pixels into the current layer."},
    {"rgb", bi_rgb, "r:num, g:num, b:num, a:num?", "A colour from 0..255 channels."},
    {"rgba", bi_rgb, "r:num, g:num, b:num, a:num", "A colour with alpha, all channels 0..255."},
    {"hsv", bi_hsv, "h:num, s:num, v:num, a:num?",
     "A colour from hue (degrees on the colour wheel: 0 red, 120 green, 240 blue), saturation and "
     "value (0..1)."},
    {"help", bi_help, "topic:any?",
     "Help on a builtin, constant or keyword: help(circle), help(\"for\"); help() lists them."},
    {NULL, NULL, NULL, NULL},
};

#define PAL(name, i, r, g, b) {name, {.type = VAL_COLOR, .as.color = {r, g, b, 255, i}}, "BGI colours"}
const BiConst bi_core_consts[] = {
    {"pi", {.type = VAL_NUM, .as.num = 3.14159265358979323846}, "Numbers"},
    {"PI", {.type = VAL_NUM, .as.num = 3.14159265358979323846}, "Numbers"},
    {"M_PI", {.type = VAL_NUM, .as.num = 3.14159265358979323846}, "Numbers"},
    {"inf", {.type = VAL_NUM, .as.num = HUGE_VAL}, "Numbers"},
    PAL("BLACK", 0, 0x00, 0x00, 0x00),
    PAL("BLUE", 1, 0x00, 0x00, 0xAA),
    PAL("GREEN", 2, 0x00, 0xAA, 0x00),
    PAL("CYAN", 3, 0x00, 0xAA, 0xAA),
    PAL("RED", 4, 0xAA, 0x00, 0x00),
    PAL("MAGENTA", 5, 0xAA, 0x00, 0xAA),
    PAL("BROWN", 6, 0xAA, 0x55, 0x00),
    PAL("LIGHTGRAY", 7, 0xAA, 0xAA, 0xAA),
    PAL("DARKGRAY", 8, 0x55, 0x55, 0x55),
    PAL("LIGHTBLUE", 9, 0x55, 0x55, 0xFF),
    PAL("LIGHTGREEN", 10, 0x55, 0xFF, 0x55),
    PAL("LIGHTCYAN", 11, 0x55, 0xFF, 0xFF),
    PAL("LIGHTRED", 12, 0xFF, 0x55, 0x55),
    PAL("LIGHTMAGENTA", 13, 0xFF, 0x55, 0xFF),
    PAL("YELLOW", 14, 0xFF, 0xFF, 0x55),
    PAL("WHITE", 15, 0xFF, 0xFF, 0xFF),
    {"TRANSPARENT", {.type = VAL_COLOR, .as.color = {0, 0, 0, 0, COLOR_RGB}}, "Colours"},
    {NULL, {0}, NULL},
};
