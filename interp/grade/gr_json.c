/* gr_json: a small recursive-descent JSON reader (see gr_json.h). */
#include "gr_json.h"

#include "core/json.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Allocation arena: blocks freed together. */
typedef struct GjBlock {
    struct GjBlock *next;
    size_t used, cap;
    _Alignas(max_align_t) unsigned char data[];
} GjBlock;

struct GjDoc {
    GjBlock *blocks;
    GjVal root;
};

typedef struct Parser {
    GjDoc *doc;
    const char *p, *end, *start;
    char *err;
    size_t errcap;
    int depth;
    bool failed;
} Parser;

static void *arena(Parser *ps, size_t n)
{
    n = (n + 15) & ~(size_t)15;
    GjBlock *b = ps->doc->blocks;
    if (!b || b->cap - b->used < n) {
        size_t cap = n > 65536 ? n : 65536;
        GjBlock *nb = malloc(sizeof *nb + cap);
        if (!nb) {
            ps->failed = true;
            snprintf(ps->err, ps->errcap, "out of memory");
            return NULL;
        }
        nb->next = b, nb->used = 0, nb->cap = cap;
        ps->doc->blocks = b = nb;
    }
    void *r = b->data + b->used;
    b->used += n;
    return r;
}

static bool fail(Parser *ps, const char *what)
{
    if (!ps->failed) {
        int line = 1;
        for (const char *q = ps->start; q < ps->p; q++)
            line += *q == '\n';
        snprintf(ps->err, ps->errcap, "line %d: %s", line, what);
    }
    ps->failed = true;
    return false;
}

static void skip_ws(Parser *ps)
{
    while (ps->p < ps->end && (*ps->p == ' ' || *ps->p == '\n' || *ps->p == '\t' || *ps->p == '\r'))
        ps->p++;
}

static bool literal(Parser *ps, const char *word)
{
    size_t n = strlen(word);
    if ((size_t)(ps->end - ps->p) < n || memcmp(ps->p, word, n) != 0)
        return fail(ps, "unexpected text");
    ps->p += n;
    return true;
}

static int hex4(const char *p)
{
    int v = 0;
    for (int i = 0; i < 4; i++) {
        char c = p[i];
        int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
              : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
        if (d < 0)
            return -1;
        v = v * 16 + d;
    }
    return v;
}

static size_t put_utf8(char *o, uint32_t c)
{
    if (c < 0x80) {
        o[0] = (char)c;
        return 1;
    }
    if (c < 0x800) {
        o[0] = (char)(0xC0 | c >> 6), o[1] = (char)(0x80 | (c & 0x3F));
        return 2;
    }
    if (c < 0x10000) {
        o[0] = (char)(0xE0 | c >> 12), o[1] = (char)(0x80 | (c >> 6 & 0x3F));
        o[2] = (char)(0x80 | (c & 0x3F));
        return 3;
    }
    o[0] = (char)(0xF0 | c >> 18), o[1] = (char)(0x80 | (c >> 12 & 0x3F));
    o[2] = (char)(0x80 | (c >> 6 & 0x3F)), o[3] = (char)(0x80 | (c & 0x3F));
    return 4;
}

/* A \u escape at p (after the backslash and u); returns the code point or -1. */
static long unicode_escape(Parser *ps)
{
    if (ps->end - ps->p < 4)
        return -1;
    long c = hex4(ps->p);
    ps->p += 4;
    if (c >= 0xD800 && c <= 0xDBFF && ps->end - ps->p >= 6 && ps->p[0] == '\\' &&
        ps->p[1] == 'u') {
        long lo = hex4(ps->p + 2);
        if (lo >= 0xDC00 && lo <= 0xDFFF) {
            ps->p += 6;
            return 0x10000 + ((c - 0xD800) << 10) + (lo - 0xDC00);
        }
    }
    if (c >= 0xD800 && c <= 0xDFFF)
        c = 0xFFFD;
    return c;
}

static bool parse_string(Parser *ps, char **out, size_t *len)
{
    ps->p++; /* the quote */
    const char *q = ps->p;
    while (q < ps->end && *q != '"')
        q += *q == '\\' ? 2 : 1;
    if (q >= ps->end)
        return fail(ps, "unterminated string");
    char *o = arena(ps, (size_t)(q - ps->p) + 1);
    if (!o)
        return false;
    size_t n = 0;
    while (*ps->p != '"') {
        char c = *ps->p++;
        if ((unsigned char)c < 0x20)
            return fail(ps, "control character in a string");
        if (c != '\\') {
            o[n++] = c;
            continue;
        }
        static const char pairs[] = "\"\"\\\\//b\bf\fn\nr\rt\t";
        char e = *ps->p++;
        const char *map = e ? strchr(pairs, e) : NULL;
        if (e == 'u') {
            long cp = unicode_escape(ps);
            if (cp < 0)
                return fail(ps, "bad \\u escape");
            n += put_utf8(o + n, (uint32_t)cp);
        } else if (map && (map - pairs) % 2 == 0) {
            o[n++] = map[1];
        } else {
            return fail(ps, "bad escape in a string");
        }
    }
    ps->p++;
    o[n] = 0;
    *out = o;
    *len = n;
    return true;
}

static bool parse_value(Parser *ps, GjVal *v);

static bool parse_items(Parser *ps, GjVal *v, bool object)
{
    char close = object ? '}' : ']';
    ps->p++;
    GjVal tmp[32];
    char *tkeys[32];
    GjVal *items = tmp;
    char **keys = tkeys;
    int n = 0, cap = 32;
    skip_ws(ps);
    if (ps->p < ps->end && *ps->p == close) {
        ps->p++;
        return true;
    }
    for (;;) {
        if (n == cap) {
            GjVal *ni = arena(ps, sizeof *ni * (size_t)cap * 2);
            char **nk = arena(ps, sizeof *nk * (size_t)cap * 2);
            if (!ni || !nk)
                return false;
            memcpy(ni, items, sizeof *ni * (size_t)n);
            memcpy(nk, keys, sizeof *nk * (size_t)n);
            items = ni, keys = nk, cap *= 2;
        }
        skip_ws(ps);
        keys[n] = NULL;
        if (object) {
            size_t kl;
            if (ps->p >= ps->end || *ps->p != '"' || !parse_string(ps, &keys[n], &kl))
                return fail(ps, "expected a member name");
            skip_ws(ps);
            if (ps->p >= ps->end || *ps->p++ != ':')
                return fail(ps, "expected ':'");
        }
        if (!parse_value(ps, &items[n]))
            return false;
        n++;
        skip_ws(ps);
        if (ps->p < ps->end && *ps->p == ',') {
            ps->p++;
            continue;
        }
        if (ps->p < ps->end && *ps->p == close) {
            ps->p++;
            break;
        }
        return fail(ps, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
    v->items = arena(ps, sizeof *v->items * (size_t)n);
    v->keys = object ? arena(ps, sizeof *v->keys * (size_t)n) : NULL;
    if (!v->items || (object && !v->keys))
        return false;
    memcpy(v->items, items, sizeof *items * (size_t)n);
    if (object)
        memcpy(v->keys, keys, sizeof *keys * (size_t)n);
    v->n = n;
    return true;
}

static bool parse_number(Parser *ps, GjVal *v)
{
    char buf[64];
    size_t n = 0;
    while (ps->p + n < ps->end && n < sizeof buf - 1 && strchr("+-0123456789.eE", ps->p[n]))
        n++;
    memcpy(buf, ps->p, n);
    buf[n] = 0;
    char *end;
    errno = 0;
    v->num = strtod(buf, &end);
    if (n == 0 || end != buf + n)
        return fail(ps, "bad number");
    ps->p += n;
    v->type = GJ_NUM;
    return true;
}

static bool parse_value(Parser *ps, GjVal *v)
{
    memset(v, 0, sizeof *v);
    skip_ws(ps);
    if (ps->p >= ps->end)
        return fail(ps, "unexpected end of input");
    if (++ps->depth > 64)
        return fail(ps, "nested too deeply");
    bool ok;
    switch (*ps->p) {
    case '{': v->type = GJ_OBJ; ok = parse_items(ps, v, true); break;
    case '[': v->type = GJ_ARR; ok = parse_items(ps, v, false); break;
    case '"': v->type = GJ_STR; ok = parse_string(ps, &v->str, &v->len); break;
    case 't': v->type = GJ_BOOL; v->b = true; ok = literal(ps, "true"); break;
    case 'f': v->type = GJ_BOOL; ok = literal(ps, "false"); break;
    case 'n': v->type = GJ_NULL; ok = literal(ps, "null"); break;
    default: ok = parse_number(ps, v); break;
    }
    ps->depth--;
    return ok;
}

GjDoc *gj_parse(const char *text, size_t len, char *err, size_t errcap)
{
    GjDoc *d = calloc(1, sizeof *d);
    char dummy[8];
    if (!err)
        err = dummy, errcap = sizeof dummy;
    if (!d) {
        snprintf(err, errcap, "out of memory");
        return NULL;
    }
    Parser ps = {d, text, text + len, text, err, errcap, 0, false};
    bool ok = parse_value(&ps, &d->root);
    skip_ws(&ps);
    if (ok && ps.p != ps.end)
        ok = fail(&ps, "text after the value");
    if (!ok) {
        gj_free(d);
        return NULL;
    }
    return d;
}

GjDoc *gj_parse_file(const char *path, size_t max, char *err, size_t errcap)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errcap, "cannot open '%s': %s", path, strerror(errno));
        return NULL;
    }
    char *buf = malloc(max + 1);
    size_t n = buf ? fread(buf, 1, max + 1, f) : 0;
    fclose(f);
    if (!buf || n > max) {
        snprintf(err, errcap, buf ? "'%s' is larger than %zu bytes" : "out of memory", path, max);
        free(buf);
        return NULL;
    }
    GjDoc *d = gj_parse(buf, n, err, errcap);
    free(buf);
    return d;
}

const GjVal *gj_root(const GjDoc *d)
{
    return d ? &d->root : NULL;
}

void gj_free(GjDoc *d)
{
    if (!d)
        return;
    for (GjBlock *b = d->blocks, *next; b; b = next) {
        next = b->next;
        free(b);
    }
    free(d);
}

/* {====== Accessors ======} */

const GjVal *gj_get(const GjVal *obj, const char *key)
{
    if (!obj || obj->type != GJ_OBJ)
        return NULL;
    for (int i = 0; i < obj->n; i++)
        if (strcmp(obj->keys[i], key) == 0)
            return &obj->items[i];
    return NULL;
}

const GjVal *gj_at(const GjVal *arr, int i)
{
    return arr && arr->type == GJ_ARR && i >= 0 && i < arr->n ? &arr->items[i] : NULL;
}

int gj_len(const GjVal *arr)
{
    return arr && arr->type == GJ_ARR ? arr->n : 0;
}

double gj_num(const GjVal *v, double fallback)
{
    return v && v->type == GJ_NUM ? v->num : fallback;
}

const char *gj_str(const GjVal *v, const char *fallback)
{
    return v && v->type == GJ_STR ? v->str : fallback;
}

bool gj_bool(const GjVal *v, bool fallback)
{
    return v && v->type == GJ_BOOL ? v->b : fallback;
}

bool gj_is_null(const GjVal *v)
{
    return !v || v->type == GJ_NULL;
}

void gj_write_num(FILE *f, double x, bool exact)
{
    if (!isfinite(x)) {
        fputs("null", f);
        return;
    }
    if (x == floor(x) && fabs(x) < 1e15) {
        fprintf(f, "%.0f", x);
        return;
    }
    /* the shortest form that reads back as x (at most 10 digits unless exact) */
    char buf[40];
    for (int p = 1; p <= 17; p++) {
        snprintf(buf, sizeof buf, "%.*g", p, x);
        if (strtod(buf, NULL) == x || (!exact && p == 10))
            break;
    }
    fputs(buf, f);
}

void gj_write(FILE *f, const GjVal *v)
{
    if (!v) {
        fputs("null", f);
        return;
    }
    switch (v->type) {
    case GJ_NULL: fputs("null", f); break;
    case GJ_BOOL: fputs(v->b ? "true" : "false", f); break;
    case GJ_NUM: gj_write_num(f, v->num, true); break;
    case GJ_STR: json_write_strn(f, v->str, v->len); break;
    case GJ_ARR:
    case GJ_OBJ:
        fputc(v->type == GJ_ARR ? '[' : '{', f);
        for (int i = 0; i < v->n; i++) {
            fputs(i ? ", " : "", f);
            if (v->type == GJ_OBJ) {
                json_write_str(f, v->keys[i]);
                fputs(": ", f);
            }
            gj_write(f, &v->items[i]);
        }
        fputc(v->type == GJ_ARR ? ']' : '}', f);
        break;
    }
}
