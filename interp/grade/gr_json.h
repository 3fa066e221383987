#ifndef GFX_GR_JSON_H
#define GFX_GR_JSON_H
/*
 * gr_json: reading JSON (run reports, the values a probe wrote, a
 * submission's results when shards are merged) and writing numbers.
 *
 * gj_parse builds a tree in one allocation arena; every string is
 * NUL-terminated (a \u0000 in the text ends it early) with its byte length
 * beside it. The accessors take NULL and wrong types and return the
 * fallback, so a report missing a field reads as its default.
 *
 * Ownership: gj_parse returns a tree the caller frees with gj_free.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum GjType { GJ_NULL, GJ_BOOL, GJ_NUM, GJ_STR, GJ_ARR, GJ_OBJ } GjType;

typedef struct GjVal {
    GjType type;
    bool b;
    double num;
    char *str;                /* GJ_STR */
    size_t len;
    struct GjVal *items;      /* GJ_ARR and GJ_OBJ: n values */
    char **keys;              /* GJ_OBJ: n keys */
    int n;
} GjVal;

typedef struct GjDoc GjDoc;

/* Parse len bytes of JSON. NULL on a syntax error (err gets "line L: what")
 * or out of memory. Nesting deeper than 64 is an error. */
GjDoc *gj_parse(const char *text, size_t len, char *err, size_t errcap);

/* Read and parse a file (at most max bytes). */
GjDoc *gj_parse_file(const char *path, size_t max, char *err, size_t errcap);

const GjVal *gj_root(const GjDoc *d);
void gj_free(GjDoc *d);

/* Accessors: the member called key, item i, or the value with a fallback. */
const GjVal *gj_get(const GjVal *obj, const char *key);
const GjVal *gj_at(const GjVal *arr, int i);
int gj_len(const GjVal *arr);
double gj_num(const GjVal *v, double fallback);
const char *gj_str(const GjVal *v, const char *fallback);
bool gj_bool(const GjVal *v, bool fallback);
bool gj_is_null(const GjVal *v);       /* absent or null */

/* {====== Writing ======} */

/* A number as JSON: integers without a fraction, others in the fewest
 * digits that read back as the same double (at most 10 unless exact), null
 * for inf and nan. */
void gj_write_num(FILE *f, double x, bool exact);

/* A value written back as JSON text. */
void gj_write(FILE *f, const GjVal *v);

#endif
