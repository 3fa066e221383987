/* builtins: the registry, signature parsing, argument checks and the
 * generated reference (see builtins.h). */
#include "builtins.h"

#include "bgi/bgi.h"
#include "eval.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static const BiConst bi_no_consts[] = {{NULL, {0}, NULL}};

/* Every table of the interpreter, in documentation order. */
typedef struct BiDomain {
    const char *name;          /* heading in the reference */
    const Builtin *fns;
    const BiConst *consts;
} BiDomain;

static const BiDomain domains[] = {
    {"Core: values, math, strings, lists", bi_core_table, bi_core_consts},
    {"Colours beyond the BGI palette", bi_color_table, bi_color_consts},
    {"Canvas and output", bi_canvas_table, bi_canvas_consts},
    {"Transforms (2D and 3D)", bi_xform_table, bi_no_consts},
    {"BGI drawing (graphics.h) and raster algorithms", bi_draw_table, bi_no_consts},
    {"Text (FreeType)", bi_text_table, bi_no_consts},
    {"3D solids, camera and hidden-surface removal", bi_3d_table, bi_3d_consts},
    {"3D lines, points, axes and projected points", bi_3d_draw_table, bi_no_consts},
    {"Images: loading, layers, masks, blending, adjustments, filters, colour modes", bi_img_table,
     bi_img_consts},
    {"Images for the web: resizing, quantizing, optimizing, web pages", bi_io_table, bi_io_consts},
    {"Animation: timelines, tweens, clips, GIF", bi_anim_table, bi_anim_consts},
    {"Grading specs (gfxlab grade)", bi_grade_table, bi_no_consts},
    {NULL, NULL, NULL},
};

enum { PF_OPTIONAL = 1, PF_DEFAULT = 2 };
enum { DK_NUM, DK_STR, DK_BOOL, DK_NIL, DK_CONST };

typedef struct BiParam {
    const char *name;
    uint32_t types;
    uint8_t flags;     /* PF_* */
    uint8_t dkind;     /* kind of default (DK_*) */
    double dnum;
    const char *dstr;
    Value dval;
} BiParam;

/* A builtin's parsed signature. Signatures are parsed on the first call of
 * each builtin (most runs use a few of the hundreds), not at start-up. */
typedef struct BiSpec {
    const Builtin *bi;
    bool parsed;       /* the fields below are filled in */
    char *sig;         /* owned copy of bi->sig, cut into the parameters' strings */
    BiParam *params;
    int n;
    bool variadic;
    int block;         /* 0 none, 1 optional, 2 required */
} BiSpec;

typedef struct BiRegistry {
    BiSpec *specs;             /* one per builtin */
    int nspecs;
    const BiSpec **fn_hash;    /* open addressing by name */
    const BiConst **c_hash;
    const BiSpec **p_hash;     /* open addressing by the Builtin's address (calls) */
    int hash_size;             /* power of two */
    BiConst *bgi;              /* every BGI constant by name (from runtime/bgi/bgi.c) */
} BiRegistry;

/* {====== Hashing ======} */

static uint32_t name_hash(const char *s)
{
    return val_hash(s, strlen(s));
}

static void hash_put(void **table, int size, const char *name, void *entry,
                     const char *(*key)(const void *))
{
    uint32_t i = name_hash(name) & (uint32_t)(size - 1);
    while (table[i] && strcmp(key(table[i]), name) != 0)
        i = (i + 1) & (uint32_t)(size - 1);
    if (!table[i])
        table[i] = entry;
}

static const char *spec_key(const void *e) { return ((const BiSpec *)e)->bi->name; }
static const char *const_key(const void *e) { return ((const BiConst *)e)->name; }

static const void *hash_get(const void *const *table, int size, const char *name,
                            const char *(*key)(const void *))
{
    uint32_t i = name_hash(name) & (uint32_t)(size - 1);
    while (table[i]) {
        if (strcmp(key(table[i]), name) == 0)
            return table[i];
        i = (i + 1) & (uint32_t)(size - 1);
    }
    return NULL;
}

static uint32_t ptr_hash(const void *p)
{
    uint64_t x = (uint64_t)(uintptr_t)p;
    return (uint32_t)((x >> 4) * 0x9E3779B97F4A7C15ull >> 32);
}

static void ptr_put(BiRegistry *r, const BiSpec *sp)
{
    uint32_t i = ptr_hash(sp->bi) & (uint32_t)(r->hash_size - 1);
    while (r->p_hash[i])
        i = (i + 1) & (uint32_t)(r->hash_size - 1);
    r->p_hash[i] = sp;
}

/* {====== Signatures ======} */

static uint32_t type_bit(const char *t, size_t n)
{
    static const struct {
        const char *name;
        uint32_t bit;
    } types[] = {{"num", T_NUM}, {"int", T_INT}, {"str", T_STR}, {"bool", T_BOOL},
                 {"color", T_COLOR}, {"list", T_LIST}, {"point", T_POINT},
                 {"point3", T_POINT3}, {"xform", T_XFORM}, {"fn", T_FN}, {"image", T_IMAGE},
                 {"nil", T_NIL}, {"seq", T_SEQ}, {"native", T_NATIVE}, {"any", T_ANY}};
    for (size_t i = 0; i < sizeof types / sizeof *types; i++)
        if (strlen(types[i].name) == n && strncmp(types[i].name, t, n) == 0)
            return types[i].bit;
    return 0;
}

static void parse_default(Interp *I, BiParam *p, char *d)
{
    p->flags |= PF_DEFAULT;
    char *end;
    double x = strtod(d, &end);
    if (end != d && *end == 0) {
        p->dkind = DK_NUM;
        p->dnum = x;
    } else if (d[0] == '"') {
        p->dkind = DK_STR;
        d[strlen(d) - 1] = 0;
        p->dstr = d + 1;
    } else if (strcmp(d, "true") == 0 || strcmp(d, "false") == 0) {
        p->dkind = DK_BOOL;
        p->dnum = d[0] == 't';
    } else if (strcmp(d, "nil") == 0) {
        p->dkind = DK_NIL;
    } else {
        const BiConst *c = bi_lookup_const(I, d);
        p->dkind = c ? DK_CONST : DK_NIL;
        p->dval = c ? c->value : val_nil();
    }
}

/* Parse one "name:type|type=default" (or "name:type?") in place. */
static void parse_param(Interp *I, BiParam *p, char *s)
{
    memset(p, 0, sizeof *p);
    char *colon = strchr(s, ':');
    char *eq = strchr(s, '=');
    if (eq)
        *eq = 0;
    p->name = s;
    if (colon) {
        *colon = 0;
        char *t = colon + 1;
        size_t len = strlen(t);
        if (len && t[len - 1] == '?') {
            p->flags |= PF_OPTIONAL;
            t[--len] = 0;
        }
        while (*t) {
            size_t n = strcspn(t, "|");
            p->types |= type_bit(t, n);
            t += n + (t[n] == '|');
        }
    } else {
        p->types = T_ANY;
    }
    if (eq)
        parse_default(I, p, eq + 1);
}

/* Split a signature at ", " outside quotes. */
static int split_sig(char *s, char **parts, int max)
{
    int n = 0;
    bool quoted = false;
    char *start = s;
    for (char *c = s;; c++) {
        if (*c == '"')
            quoted = !quoted;
        if ((*c == ',' && !quoted) || *c == 0) {
            bool last = *c == 0;
            *c = 0;
            while (*start == ' ')
                start++;
            if (*start && n < max)
                parts[n++] = start;
            if (last)
                break;
            start = c + 1;
        }
    }
    return n;
}

/* Parse sp's signature (first call of the builtin). Raises when out of
 * memory. */
static void parse_spec(Interp *I, BiSpec *sp)
{
    const Builtin *bi = sp->bi;
    size_t len = strlen(bi->sig);
    char *s = malloc(len + 1);
    if (!s)
        interp_raise(I, 70, NULL, "out of memory");
    memcpy(s, bi->sig, len + 1);
    sp->sig = s;
    char *parts[BI_MAXPARAMS + 2];
    int n = split_sig(s, parts, BI_MAXPARAMS + 2);
    if (n && strncmp(parts[n - 1], "{}", 2) == 0) {
        sp->block = parts[n - 1][2] == '?' ? 1 : 2;
        n--;
    }
    if (n && strcmp(parts[n - 1], "...") == 0) {
        sp->variadic = true;
        n--;
    }
    sp->params = calloc((size_t)(n ? n : 1), sizeof(BiParam));
    if (!sp->params)
        interp_raise(I, 70, NULL, "out of memory");
    sp->n = n;
    for (int i = 0; i < n; i++)
        parse_param(I, &sp->params[i], parts[i]);
    sp->parsed = true;
}

/* {====== Domains ======} */

int bi_domains_init(Interp *I)
{
    return bi_3d_init(I) || bi_img_init(I) || bi_anim_init(I) || bi_io_init(I);
}

void bi_domains_free(Interp *I)
{
    bi_io_free(I);
    bi_anim_free(I);
    bi_img_free(I);
    bi_3d_free(I);
}

void bi_domains_mark(Interp *I)
{
    bi_3d_mark(I);
    bi_img_mark(I);
    bi_anim_mark(I);
    bi_io_mark(I);
}

/* {====== Registry ======} */

static size_t count_bgi(void)
{
    size_t n = 0;
    while (bgi_constants[n].name)
        n++;
    return n;
}

/* Borland's constants (SOLID_FILL, COPY_PUT, TRIPLEX_FONT, ...) as numbers;
 * the colour names are already colours from the core table. */
static void add_bgi_constants(BiRegistry *r)
{
    size_t n = count_bgi();
    r->bgi = calloc(n + 1, sizeof(BiConst));
    if (!r->bgi)
        return;
    for (size_t i = 0; i < n; i++) {
        r->bgi[i].name = bgi_constants[i].name;
        r->bgi[i].value = val_num(bgi_constants[i].value);
        r->bgi[i].doc = "BGI constants (graphics.h)";
        hash_put((void **)r->c_hash, r->hash_size, r->bgi[i].name, &r->bgi[i], const_key);
    }
}

void bi_registry_init(Interp *I)
{
    BiRegistry *r = calloc(1, sizeof *r);
    if (!r)
        return;
    size_t nfn = 0, nconst = 0;
    for (const BiDomain *d = domains; d->name; d++) {
        for (const Builtin *b = d->fns; b->name; b++)
            nfn++;
        for (const BiConst *c = d->consts; c->name; c++)
            nconst++;
    }
    r->hash_size = 1024;
    nconst += count_bgi();
    while ((size_t)r->hash_size < 2 * (nfn + nconst))
        r->hash_size *= 2;
    r->specs = calloc(nfn, sizeof(BiSpec));
    r->fn_hash = calloc((size_t)r->hash_size, sizeof(void *));
    r->c_hash = calloc((size_t)r->hash_size, sizeof(void *));
    r->p_hash = calloc((size_t)r->hash_size, sizeof(void *));
    if (!r->specs || !r->fn_hash || !r->c_hash || !r->p_hash) {
        I->reg = r;
        bi_registry_free(I);
        return;
    }
    I->reg = r;
    for (const BiDomain *d = domains; d->name; d++)
        for (const BiConst *c = d->consts; c->name; c++)
            hash_put((void **)r->c_hash, r->hash_size, c->name, (void *)c, const_key);
    add_bgi_constants(r);
    for (const BiDomain *d = domains; d->name; d++)
        for (const Builtin *b = d->fns; b->name; b++) {
            BiSpec *sp = &r->specs[r->nspecs++];
            sp->bi = b;
            hash_put((void **)r->fn_hash, r->hash_size, b->name, sp, spec_key);
            ptr_put(r, sp);
        }
}

void bi_registry_free(Interp *I)
{
    BiRegistry *r = I->reg;
    if (!r)
        return;
    for (int i = 0; r->specs && i < r->nspecs; i++) {
        free(r->specs[i].params);
        free(r->specs[i].sig);
    }
    free(r->specs);
    free(r->fn_hash);
    free(r->c_hash);
    free(r->p_hash);
    free(r->bgi);
    free(r);
    I->reg = NULL;
}

/* The spec of a builtin by its table row (every call goes through here). */
static const BiSpec *spec_by_ptr(Interp *I, const Builtin *bi)
{
    BiRegistry *r = I->reg;
    uint32_t i = ptr_hash(bi) & (uint32_t)(r->hash_size - 1);
    while (r->p_hash[i]->bi != bi)
        i = (i + 1) & (uint32_t)(r->hash_size - 1);
    BiSpec *sp = (BiSpec *)r->p_hash[i]; /* the registry owns it; only parsing writes */
    if (!sp->parsed)
        parse_spec(I, sp);
    return sp;
}

static const BiSpec *spec_of(Interp *I, const char *name)
{
    return hash_get((const void *const *)I->reg->fn_hash, I->reg->hash_size, name, spec_key);
}

const Builtin *bi_lookup(Interp *I, const char *name)
{
    const BiSpec *sp = spec_of(I, name);
    return sp ? sp->bi : NULL;
}

const BiConst *bi_lookup_const(Interp *I, const char *name)
{
    return hash_get((const void *const *)I->reg->c_hash, I->reg->hash_size, name, const_key);
}

void bi_suggest_names(Interp *I, void (*fn)(void *, const char *), void *ud)
{
    for (const BiDomain *d = domains; d->name; d++) {
        for (const Builtin *b = d->fns; b->name; b++)
            fn(ud, b->name);
        for (const BiConst *c = d->consts; c->name; c++)
            fn(ud, c->name);
    }
    for (const BiConst *c = I->reg->bgi; c && c->name; c++)
        fn(ud, c->name);
}

/* {====== Argument checks ======} */

static void type_list(char *buf, size_t cap, uint32_t types)
{
    static const struct {
        uint32_t bit;
        const char *name;
    } names[] = {{T_NUM | T_INT, "number"}, {T_STR, "string"}, {T_BOOL, "boolean"},
                 {T_COLOR, "color"}, {T_POINT, "point"}, {T_POINT3, "3D point"},
                 {T_LIST, "list"}, {T_SEQ, "list"}, {T_XFORM, "transform"}, {T_FN, "function"},
                 {T_IMAGE, "image"}, {T_NATIVE, "object"}, {T_NIL, "nil"}};
    buf[0] = 0;
    int k = 0;
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        if (!(types & names[i].bit) || (names[i].bit == T_SEQ && (types & T_LIST)))
            continue;
        size_t n = strlen(buf);
        snprintf(buf + n, cap - n, "%s%s", k++ ? " or " : "", names[i].name);
    }
}

static void arg_label(char *buf, size_t cap, BiArgs *a, int i, const BiSpec *sp)
{
    const Ast *node = a->node[i];
    if (node && node->kind == AST_NAMED)
        snprintf(buf, cap, "'%s'", sp->params[i].name);
    else
        snprintf(buf, cap, "#%d", i + 1);
}

void bi_arg_error(Interp *I, BiArgs *a, int i, const char *fmt, ...)
{
    char msg[300], label[64];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const BiSpec *sp = spec_by_ptr(I, I->cur_bi);
    arg_label(label, sizeof label, a, i, sp);
    interp_raise(I, 70, a->node[i] ? a->node[i] : a->call, "bad argument %s to '%s' (%s)", label,
                 I->cur_bi->name, msg);
}

void bi_error(Interp *I, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    interp_raise(I, 70, NULL, "%s: %s", I->cur_bi ? I->cur_bi->name : "?", msg);
}

double bi_to_int(double x)
{
    if (x > -4.5e15 && x < 4.5e15 && (double)(int64_t)x == x)
        return x; /* already whole (the usual case): what the rounding below gives */
    double r = round(x);
    if (fabs(x - r) < 1e-9)
        return r;
    return trunc(x);
}

static bool is_nums(const Value *v, int n, int want)
{
    if (n != want)
        return false;
    for (int i = 0; i < n; i++)
        if (v[i].type != VAL_NUM)
            return false;
    return true;
}

static bool is_point(Value v, int dim)
{
    if (val_is(v, OBJ_TUPLE))
        return is_nums(AS_TUPLE(v)->items, AS_TUPLE(v)->len, dim);
    if (val_is(v, OBJ_LIST))
        return is_nums(AS_LIST(v)->items, AS_LIST(v)->len, dim);
    return false;
}

/* Does v fit the type set? Converts in place where a conversion is defined. */
static bool fits(Value *v, uint32_t t)
{
    switch (v->type) {
    case VAL_NUM:
        if (t & (T_NUM | T_INT))
            return true;
        if ((t & T_COLOR) && v->as.num >= 0 && v->as.num == floor(v->as.num) &&
            v->as.num < 16) {
            int idx = (int)v->as.num; /* a BGI palette entry */
            uint8_t rgb[3];
            rs_default_rgb(idx, rgb);
            Color c = {rgb[0], rgb[1], rgb[2], 255, (uint8_t)idx};
            *v = val_color(c);
            return true;
        }
        return false;
    case VAL_NIL: return (t & T_NIL) != 0;
    case VAL_BOOL: return (t & T_BOOL) != 0;
    case VAL_COLOR:
        if (t & T_COLOR)
            return true;
        if ((t & T_INT) && v->as.color.index != COLOR_RGB) {
            *v = val_num(v->as.color.index); /* setpalette(RED, 62): RED is 4, as in C */
            return true;
        }
        return false;
    default: break;
    }
    switch (v->as.obj->type) {
    case OBJ_STR: return (t & T_STR) != 0;
    case OBJ_LIST:
        return (t & (T_LIST | T_SEQ)) || ((t & T_POINT) && is_point(*v, 2)) ||
               ((t & T_POINT3) && is_point(*v, 3));
    case OBJ_TUPLE:
        return (t & T_SEQ) || ((t & T_POINT) && is_point(*v, 2)) ||
               ((t & T_POINT3) && is_point(*v, 3));
    case OBJ_XFORM: return (t & T_XFORM) != 0;
    case OBJ_FN:
    case OBJ_BUILTIN: return (t & T_FN) != 0;
    case OBJ_NATIVE:
        return (t & T_NATIVE) ||
               ((t & T_IMAGE) && strcmp(AS_NATIVE(*v)->kind->name, "image") == 0);
    default: return false;
    }
}

static void check_type(Interp *I, BiArgs *a, int i, const BiParam *p)
{
    Value *v = &a->v[i];
    if (p->types == T_ANY || fits(v, p->types)) {
        if ((p->types & T_INT) && !(p->types & T_NUM) && v->type == VAL_NUM) {
            if (isnan(v->as.num))
                bi_arg_error(I, a, i, "number expected, got nan");
            v->as.num = bi_to_int(v->as.num);
            /* as C converts to int, where C is defined: an int parameter
             * holds a value that any (int) cast in a binding can take */
            if (!(v->as.num >= INT_MIN && v->as.num <= INT_MAX))
                bi_arg_error(I, a, i, "number out of range, got %g", v->as.num);
        }
        return;
    }
    char want[160];
    type_list(want, sizeof want, p->types);
    if ((p->types & T_COLOR) && v->type == VAL_NUM) {
        char hint[300];
        bi_color_number_hint(hint, sizeof hint, v->as.num);
        bi_arg_error(I, a, i, "%s", hint);
    }
    if ((p->types & T_COLOR) && v->type == VAL_NIL)
        bi_arg_error(I, a, i, "color expected, got nil (color(c) sets the drawing colour and "
                              "returns nothing; a colour value is rgb(r, g, b), gray(v), #rrggbb "
                              "or a name)");
    if ((p->types & T_COLOR) && val_is(*v, OBJ_STR)) {
        Color c;
        if (bi_color_name(I, AS_STR(*v)->chars, &c)) {
            *v = val_color(c);
            return;
        }
        bi_arg_error(I, a, i, "unknown colour name \"%.40s\" (the BGI names such as \"red\", the "
                              "CSS names such as \"orange\", or \"#rrggbb\")",
                     AS_STR(*v)->chars);
    }
    bi_arg_error(I, a, i, "%s expected, got %s", want, val_type_name(*v));
}

static Value default_value(Interp *I, const BiParam *p)
{
    switch (p->dkind) {
    case DK_NUM: return val_num(p->dnum);
    case DK_STR: return val_cstr(I, p->dstr);
    case DK_BOOL: return val_bool(p->dnum != 0);
    case DK_CONST: return p->dval;
    default: return val_nil();
    }
}

static int find_param(const BiSpec *sp, const char *name)
{
    for (int i = 0; i < sp->n; i++)
        if (strcmp(sp->params[i].name, name) == 0)
            return i;
    return -1;
}

_Noreturn static void unknown_named(Interp *I, const BiSpec *sp, const Ast *node)
{
    char names[300] = "";
    for (int i = 0; i < sp->n; i++) {
        size_t n = strlen(names);
        snprintf(names + n, sizeof names - n, "%s%s", i ? ", " : "", sp->params[i].name);
    }
    interp_raise(I, 70, node, "unknown argument '%s' to '%s' (it takes: %s)", node->str,
                 sp->bi->name, sp->n ? names : "no named arguments");
}

/* Place evaluated arguments into a->v by position or name. */
static void place_args(Interp *I, const BiSpec *sp, BiArgs *a, Value *args, const Ast **nodes,
                       int nargs)
{
    for (int i = 0; i < nargs; i++) {
        const Ast *node = nodes ? nodes[i] : NULL;
        int p = i;
        if (node && node->kind == AST_NAMED) {
            p = find_param(sp, node->str);
            if (p < 0)
                unknown_named(I, sp, node);
            if (a->given[p])
                interp_raise(I, 70, node, "argument '%s' to '%s' given twice", node->str,
                             sp->bi->name);
        } else if (p >= sp->n) {
            if (sp->variadic) {
                if (!a->rest) {
                    a->rest = &args[i];
                    a->rest_node = nodes ? &nodes[i] : NULL;
                }
                a->nrest++;
                continue;
            }
            interp_raise(I, 70, node ? node : a->call,
                         "too many arguments to '%s' (expected at most %d, got %d)", sp->bi->name,
                         sp->n, nargs);
        }
        a->v[p] = args[i];
        a->given[p] = true;
        a->node[p] = node;
    }
}

/* Parameter i was not passed: its default, nil if optional, else an error. */
static void fill_missing(Interp *I, const BiSpec *sp, BiArgs *a, int i)
{
    const BiParam *p = &sp->params[i];
    if (p->flags & PF_DEFAULT)
        a->v[i] = default_value(I, p);
    else if (p->flags & PF_OPTIONAL)
        a->v[i] = val_nil();
    else {
        char want[160];
        type_list(want, sizeof want, p->types);
        bi_arg_error(I, a, i, "%s expected, got no value", want);
    }
}

static void fill_and_check(Interp *I, const BiSpec *sp, BiArgs *a)
{
    for (int i = 0; i < sp->n; i++) {
        if (a->given[i])
            check_type(I, a, i, &sp->params[i]);
        else
            fill_missing(I, sp, a, i);
    }
}

/* The common call: every argument positional and within the signature.
 * Places and checks them (numbers and colours where they fit are accepted
 * in line, the rest by check_type) and fills the defaults; false, with
 * nothing changed, when place_args has to do it. */
static bool place_positional(Interp *I, const BiSpec *sp, BiArgs *a, Value *args,
                             const Ast **nodes, int nargs)
{
    if (nargs > sp->n)
        return false;
    for (int i = 0; i < nargs; i++)
        if (nodes && nodes[i]->kind == AST_NAMED)
            return false;
    for (int i = 0; i < nargs; i++) {
        const BiParam *p = &sp->params[i];
        Value *v = &a->v[i];
        *v = args[i];
        a->given[i] = true;
        a->node[i] = nodes ? nodes[i] : NULL;
        if (v->type == VAL_NUM && (p->types & T_NUM))
            continue;
        if (v->type == VAL_NUM && (p->types & T_INT) && v->as.num == v->as.num) {
            v->as.num = bi_to_int(v->as.num);
            continue;
        }
        if (v->type == VAL_COLOR && (p->types & T_COLOR))
            continue;
        check_type(I, a, i, p);
    }
    for (int i = nargs; i < sp->n; i++)
        fill_missing(I, sp, a, i);
    return true;
}

Value bi_call(Interp *I, const Builtin *bi, const Ast *call, Value *args, const Ast **nodes,
              int nargs, const Ast *block)
{
    const BiSpec *sp = spec_by_ptr(I, bi);
    BiArgs a;
    a.n = sp->n;
    memset(a.given, 0, sizeof a.given); /* cheap, and safe for any index */
    memset(a.node, 0, sizeof a.node[0] * (size_t)sp->n);
    a.rest = NULL;
    a.rest_node = NULL;
    a.nrest = 0;
    a.block = block;
    a.call = call;
    const Ast *old_call = I->cur_call;
    const Builtin *old_bi = I->cur_bi;
    I->cur_call = call;
    I->cur_bi = bi;
    if (block && !sp->block)
        interp_raise(I, 70, block, "'%s' does not take a { ... } block", bi->name);
    if (!block && sp->block == 2)
        interp_raise(I, 70, call, "'%s' needs a { ... } block after the call", bi->name);
    if (!place_positional(I, sp, &a, args, nodes, nargs)) {
        place_args(I, sp, &a, args, nodes, nargs);
        fill_and_check(I, sp, &a);
    }
    Value r = bi->fn(I, &a);
    interp_poll(I); /* a builtin that ran long (or stopped) ends the run here */
    I->cur_call = old_call;
    I->cur_bi = old_bi;
    return r;
}

const BiQuick *bi_quick_of(const Builtin *b)
{
    for (const BiQuick *q = bi_draw_quick; q->fn; q++)
        if (q->fn == b->fn)
            return q;
    return NULL;
}

/* {====== Accessors ======} */

double bi_num(BiArgs *a, int i)
{
    Value v = a->v[i];
    return v.type == VAL_NUM ? v.as.num : v.type == VAL_COLOR ? v.as.color.index : 0;
}

int bi_int(Interp *I, BiArgs *a, int i)
{
    double d = bi_num(a, i);
    if (!(d >= -1e9 && d <= 1e9))
        bi_arg_error(I, a, i, "number out of range, got %g", d);
    return (int)d;
}

const char *bi_str(BiArgs *a, int i)
{
    return val_is(a->v[i], OBJ_STR) ? AS_STR(a->v[i])->chars : "";
}

bool bi_bool(BiArgs *a, int i)
{
    return val_truthy(a->v[i]) && !(a->v[i].type == VAL_NUM && a->v[i].as.num == 0);
}

Color bi_color(BiArgs *a, int i)
{
    return a->v[i].as.color;
}

void bi_point(BiArgs *a, int i, double *x, double *y)
{
    Value v = a->v[i];
    const Value *it = val_is(v, OBJ_TUPLE) ? AS_TUPLE(v)->items : AS_LIST(v)->items;
    *x = it[0].as.num;
    *y = it[1].as.num;
}

double *bi_points_buffer(Interp *I, size_t n)
{
    size_t want = 2 * n + 2;
    if (want > I->cap_scratch_d) {
        size_t ncap = I->cap_scratch_d ? I->cap_scratch_d : 64;
        while (ncap < want)
            ncap *= 2;
        I->scratch_d = gfx_realloc(I, I->scratch_d, sizeof(double) * I->cap_scratch_d,
                                   sizeof(double) * ncap);
        I->cap_scratch_d = ncap;
    }
    return I->scratch_d;
}

int *bi_scratch_ints(Interp *I, size_t n)
{
    if (n > I->cap_scratch_i) {
        size_t ncap = I->cap_scratch_i ? I->cap_scratch_i : 64;
        while (ncap < n)
            ncap *= 2;
        I->scratch_i = gfx_realloc(I, I->scratch_i, sizeof(int) * I->cap_scratch_i,
                                   sizeof(int) * ncap);
        I->cap_scratch_i = ncap;
    }
    return I->scratch_i;
}

static bool coord(Value v, double *out)
{
    if (v.type != VAL_NUM || !isfinite(v.as.num))
        return false;
    *out = v.as.num;
    return true;
}

double *bi_points(Interp *I, BiArgs *a, int i, int *n)
{
    Value v = a->v[i];
    const Value *it = val_is(v, OBJ_LIST) ? AS_LIST(v)->items : AS_TUPLE(v)->items;
    int len = val_is(v, OBJ_LIST) ? AS_LIST(v)->len : AS_TUPLE(v)->len;
    bool flat = len == 0 || it[0].type == VAL_NUM;
    if (flat && len % 2)
        bi_arg_error(I, a, i, "a flat list of coordinates needs an even count, got %d", len);
    int count = flat ? len / 2 : len;
    double *xy = bi_points_buffer(I, (size_t)count);
    for (int k = 0; k < count; k++) {
        bool ok;
        if (flat) {
            ok = coord(it[2 * k], &xy[2 * k]) && coord(it[2 * k + 1], &xy[2 * k + 1]);
        } else {
            Value p = it[k];
            ok = val_is(p, OBJ_TUPLE) && AS_TUPLE(p)->len == 2 &&
                 coord(AS_TUPLE(p)->items[0], &xy[2 * k]) &&
                 coord(AS_TUPLE(p)->items[1], &xy[2 * k + 1]);
        }
        if (!ok)
            bi_arg_error(I, a, i, "point %d is not a pair of finite numbers", k + 1);
    }
    *n = count;
    return xy;
}

TxtFonts *bi_fonts(Interp *I)
{
    if (!I->fonts) {
        I->fonts = txt_fonts_new(&I->rs, NULL);
        if (!I->fonts)
            interp_rs_fail(I, RS_ERR);
    }
    return I->fonts;
}

int bi_run_block(Interp *I, BiArgs *a)
{
    const Ast *call = I->cur_call;
    const Builtin *bi = I->cur_bi;
    I->cur_call = NULL;
    I->cur_bi = NULL;
    int st = ev_exec_block(I, a->block);
    I->cur_call = call;
    I->cur_bi = bi;
    return st;
}

/* {====== Reference ======} */

static void write_entry(FILE *f, const Builtin *b, bool md)
{
    if (md)
        fprintf(f, "- `%s(%s)` — %s\n", b->name, b->sig, b->doc);
    else
        fprintf(f, "  %s(%s)\n      %s\n", b->name, b->sig, b->doc);
}

static void write_consts(FILE *f, const BiConst *c, bool md)
{
    const char *group = NULL;
    for (; c->name; c++) {
        if (!group || strcmp(group, c->doc) != 0) {
            group = c->doc;
            fprintf(f, md ? "\n%s: " : "\n  %s: ", group);
        } else {
            fputs(", ", f);
        }
        fprintf(f, md ? "`%s`" : "%s", c->name);
    }
    fputs("\n", f);
}

void bi_write_reference(Interp *I, FILE *f, bool md)
{
    if (md)
        fputs("# gfxlab builtins\n\nGenerated by `gfxlab --list-builtins --markdown` from the "
              "builtin tables; do not edit by hand.\n\nSignatures read `name:type=default`; "
              "`type?` is optional, `...` takes more arguments, `{}` means the call takes a "
              "block.\n",
              f);
    for (const BiDomain *d = domains; d->name; d++) {
        fprintf(f, md ? "\n## %s\n\n" : "\n%s\n", d->name);
        for (const Builtin *b = d->fns; b->name; b++)
            write_entry(f, b, md);
        if (d->consts[0].name) {
            fputs(md ? "\n### Constants\n" : "\n Constants:", f);
            write_consts(f, d->consts, md);
        }
        if (d->fns == bi_draw_table && I->reg->bgi) {
            fputs(md ? "\n### Constants\n" : "\n Constants:", f);
            write_consts(f, I->reg->bgi, md);
        }
    }
}

/* {====== The tables, for help() ======} */

const char *bi_domain(Interp *I, int i, const Builtin **fns, const BiConst **consts,
                      const BiConst **extra)
{
    if (i < 0 || i >= (int)(sizeof domains / sizeof *domains) - 1)
        return NULL;
    *fns = domains[i].fns;
    *consts = domains[i].consts;
    *extra = domains[i].fns == bi_draw_table && I->reg->bgi ? I->reg->bgi : bi_no_consts;
    return domains[i].name;
}
