#ifndef GFX_VALUE_H
#define GFX_VALUE_H
/*
 * value: the values of the gfxlab language and the heap objects behind them.
 *
 * A Value is 16 bytes: a type tag and an immediate (number, boolean, colour)
 * or a pointer to a heap object. Heap objects are created only through
 * val_new_* (which go through the interpreter's allocation funnel), are
 * linked into the interpreter's object list, and are freed by the garbage
 * collector (interp.c) or when the interpreter is destroyed — never by hand.
 * So a longjmp out of evaluation leaks nothing.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct Interp Interp;
typedef struct Obj Obj;

typedef enum ValType {
    VAL_UNDEF = 0, /* internal: a declared variable not yet given a value */
    VAL_NIL,
    VAL_BOOL,
    VAL_NUM,
    VAL_COLOR,
    VAL_OBJ
} ValType;

/* A colour: RGBA plus the BGI palette index it names (0..15) or COLOR_RGB. */
typedef struct Color {
    uint8_t r, g, b, a;
    uint8_t index; /* palette entry, or COLOR_RGB for a direct colour */
} Color;
#define COLOR_RGB 0xFF

typedef struct Value {
    uint64_t type; /* a ValType (full word: keeps returns in registers) */
    union {
        double num;
        bool b;
        Color color;
        Obj *obj;
    } as;
} Value;

typedef enum ObjType {
    OBJ_STR,
    OBJ_LIST,
    OBJ_TUPLE,
    OBJ_RANGE,
    OBJ_XFORM,    /* 2D (3x3) or 3D (4x4) transform */
    OBJ_FN,       /* user function */
    OBJ_BUILTIN,  /* builtin function as a value */
    OBJ_NATIVE    /* runtime data (image, mesh, font...) with a finalizer */
} ObjType;

struct Obj {
    Obj *next;       /* interpreter's list of all objects */
    size_t size;     /* bytes charged to the memory limit */
    uint8_t type;    /* an ObjType */
    uint8_t marked;  /* GC mark */
    uint8_t walk;    /* on the path of a value walk (value.c: cycle detection) */
};

typedef struct ObjStr {
    Obj obj;
    size_t len;      /* bytes, not counting the terminating NUL */
    uint32_t hash;   /* FNV-1a of the bytes */
    char chars[];    /* NUL-terminated */
} ObjStr;

typedef struct ObjList {
    Obj obj;
    Value *items;    /* allocated through the funnel */
    int len, cap;
} ObjList;

typedef struct ObjTuple {
    Obj obj;
    int len;         /* 2 or 3 (points); any length >= 2 is allowed */
    Value items[];
} ObjTuple;

typedef struct ObjRange {
    Obj obj;
    double start, end, step; /* half-open: start, start+step, ... < end */
} ObjRange;

typedef struct ObjXform {
    Obj obj;
    int dim;         /* 2 (3x3 matrix) or 3 (4x4 matrix) */
    bool uniform;    /* a 2D uniform scale(k): applies to 3D solids as well */
    double m[16];    /* row-major; for dim 2 the first 9 entries */
} ObjXform;

typedef struct Ast Ast;
struct Source;
typedef struct ObjFn {
    Obj obj;
    Ast *decl;                 /* the AST_FN node (its arena outlives the function) */
    const char *name;
    const struct Source *src;  /* the source it was defined in (for errors) */
} ObjFn;

struct Builtin;
typedef struct ObjBuiltin {
    Obj obj;
    const struct Builtin *bi;
} ObjBuiltin;

/* Runtime data owned by a value: kind names the type for messages ("image"),
 * free releases data when the object dies, mark (optional) marks values it
 * holds. */
typedef struct NativeKind {
    const char *name;
    void (*free)(Interp *I, void *data);
    void (*mark)(Interp *I, void *data);
} NativeKind;

typedef struct ObjNative {
    Obj obj;
    const NativeKind *kind;
    void *data;
} ObjNative;

/* {====== Constructors ======} */
static inline Value val_nil(void) { Value v = {.type = VAL_NIL}; return v; }
static inline Value val_undef(void) { Value v = {.type = VAL_UNDEF}; return v; }
static inline Value val_num(double n) { Value v = {.type = VAL_NUM, .as.num = n}; return v; }
static inline Value val_bool(bool b) { Value v = {.type = VAL_BOOL, .as.b = b}; return v; }
static inline Value val_color(Color c) { Value v = {.type = VAL_COLOR, .as.color = c}; return v; }
static inline Value val_obj(Obj *o) { Value v = {.type = VAL_OBJ, .as.obj = o}; return v; }

static inline bool val_is(Value v, ObjType t) { return v.type == VAL_OBJ && v.as.obj->type == t; }
#define AS_STR(v) ((ObjStr *)(v).as.obj)
#define AS_LIST(v) ((ObjList *)(v).as.obj)
#define AS_TUPLE(v) ((ObjTuple *)(v).as.obj)
#define AS_RANGE(v) ((ObjRange *)(v).as.obj)
#define AS_XFORM(v) ((ObjXform *)(v).as.obj)
#define AS_FN(v) ((ObjFn *)(v).as.obj)
#define AS_NATIVE(v) ((ObjNative *)(v).as.obj)

/* New objects (raise "out of memory" through the interpreter on failure). */
Value val_str(Interp *I, const char *s, size_t len);
Value val_cstr(Interp *I, const char *s);
Value val_strf(Interp *I, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
Value val_list(Interp *I, int cap);
Value val_tuple(Interp *I, int len);            /* items set to nil */
Value val_point(Interp *I, double x, double y);
Value val_point3(Interp *I, double x, double y, double z);
Value val_range(Interp *I, double start, double end, double step);
Value val_xform(Interp *I, int dim, const double *m);
Value val_native(Interp *I, const NativeKind *kind, void *data, size_t bytes);

/* A record: a fixed set of named fields (getviewsettings(), stats(), ...).
 * names must be string constants; vals are copied. Fields read as r.name. */
Value val_record(Interp *I, int n, const char *const *names, const Value *vals);

/* The field called name of a record, or false if it has none. */
bool val_record_get(Value rec, const char *name, Value *out);

/* Append to a list (grows through the funnel). */
void val_list_push(Interp *I, ObjList *l, Value v);

/* Raise the limit error (string_length, list_length) unless a string of
 * len bytes / a list of len items is within the limits in force. */
void val_check_string(Interp *I, size_t len);
void val_check_list(Interp *I, size_t len);

/* {====== Inspection ======} */

/* The name used in messages: "number", "string", "list", "point", "image"... */
const char *val_type_name(Value v);

/* Truthiness, as in C: nil, false, the number 0 (and -0) and a palette
 * colour of index 0 (BLACK, which is 0 in C: if (getpixel(x, y)) ...) are
 * false; everything else is true (nan, "", [] and direct colours too). */
static inline bool val_truthy(Value v)
{
    switch (v.type) {
    case VAL_NUM: return v.as.num != 0;
    case VAL_BOOL: return v.as.b;
    case VAL_COLOR: return v.as.color.index != 0;
    case VAL_OBJ: return true;
    default: return false; /* nil, undefined */
    }
}

/* Deep equality (numbers by value, lists/tuples element-wise, colours by
 * RGBA — a palette colour also equals the number of its index). Iterative:
 * values nested any depth compare without growing the C stack; each item
 * compared counts a step; two values that both contain themselves (so that
 * comparing them would never end) are an error. */
bool val_equal(Interp *I, Value a, Value b);

/* Abandon the value walks in progress (the error boundary calls this when
 * an error unwinds out of one): clears their marks on objects. */
void val_walk_abort(Interp *I);

/* Free the walks' stack (interp_free). */
void val_walk_free(Interp *I);

/* FNV-1a hash of n bytes (strings, and names in the interpreter's tables). */
uint32_t val_hash(const char *s, size_t n);

/* Byte order of two strings (a prefix comes first): <0, 0 or >0. */
int val_str_compare(const ObjStr *a, const ObjStr *b);

/* Native data of kind k, or NULL if v is not such a value. */
void *val_native_data(Value v, const NativeKind *k);

/* {====== Printing ======}
 * A growable text buffer and the readable form of every value. */
typedef struct StrBuf {
    char *s;
    size_t len, cap;
} StrBuf;

void sb_init(StrBuf *b);
void sb_free(StrBuf *b);
void sb_add(StrBuf *b, const char *s, size_t n);
void sb_puts(StrBuf *b, const char *s);
void sb_printf(StrBuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Append v's printed form; quote: strings inside lists are quoted (at the
 * top level only when quote is set). Iterative, so nesting depth is not
 * limited by the C stack; a list that contains itself prints as [...] where
 * it recurs; each item printed counts a step, and text longer than the
 * string-length limit is an error (so b should be interp_scratch(I), which
 * an error cannot leak). */
void val_format(Interp *I, StrBuf *b, Value v, bool quote);
/* The start of v's printed form (strings quoted), for a glimpse of a value:
 * it stops soon after cap bytes, so b may end mid-item, and it is not held
 * to the string-length limit; items still count steps. */
void val_format_brief(Interp *I, StrBuf *b, Value v, size_t cap);

/* Shortest text that reads back as n; integers without a decimal point. */
void val_format_num(char *buf, size_t cap, double n);

#endif
