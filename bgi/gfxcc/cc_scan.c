/* cc_scan: a light C/C++ scanner over the student's file. It does not
 * parse: it skips comments, strings and preprocessor lines, tracks brace
 * and parenthesis depth, and notes what gfxcc must know (gfxcc.h). */
#include "gfxcc.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SOURCE (16u << 20)

static const char *const keywords[] = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else",
    "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register",
    "restrict", "return", "short", "signed", "sizeof", "static", "struct", "switch",
    "typedef", "union", "unsigned", "void", "volatile", "while", "bool", "class", "public",
    "private", "protected", "template", "typename", "namespace", "using", "new", "delete",
    "operator", "virtual", "friend", "this", "true", "false", "asm", NULL};

/* Turbo C's memory-model and calling-convention keywords. */
static const char *const tc_keywords[] = {"far", "near", "huge", "_far", "_near", "_huge",
                                          "__far", "__near", "__huge", "cdecl", "_cdecl",
                                          "pascal", "_pascal", "__pascal", NULL};

static bool in_list(const char *const *list, const char *s, size_t n)
{
    for (; *list; list++)
        if (strlen(*list) == n && memcmp(*list, s, n) == 0)
            return true;
    return false;
}

static int add_string(char ***v, int *n, const char *s, size_t len)
{
    for (int i = 0; i < *n; i++)
        if (strlen((*v)[i]) == len && memcmp((*v)[i], s, len) == 0)
            return 0;
    char **nv = realloc(*v, (size_t)(*n + 1) * sizeof *nv);
    if (!nv)
        return -1;
    *v = nv;
    if (!(nv[*n] = malloc(len + 1)))
        return -1;
    memcpy(nv[*n], s, len);
    nv[*n][len] = 0;
    (*n)++;
    return 0;
}

/* Skip a comment, string or character literal at p; returns the position
 * after it, or p when there is none. */
static const char *skip_literal(const char *p, const char *end)
{
    if (p + 1 < end && p[0] == '/' && p[1] == '*') {
        const char *q = p + 2;
        while (q + 1 < end && !(q[0] == '*' && q[1] == '/'))
            q++;
        return q + 1 < end ? q + 2 : end;
    }
    if (p + 1 < end && p[0] == '/' && p[1] == '/') {
        while (p < end && *p != '\n')
            p++;
        return p;
    }
    if (*p == '"' || *p == '\'') {
        char quote = *p++;
        while (p < end && *p != quote && *p != '\n')
            p += *p == '\\' && p + 1 < end ? 2 : 1;
        return p < end ? p + 1 : end;
    }
    return p;
}

/* A preprocessor line from p (at its '#'); notes an #include's name. */
static const char *preprocessor(const char *p, const char *end, CcScan *sc)
{
    const char *q = p + 1;
    while (q < end && (*q == ' ' || *q == '\t'))
        q++;
    if (end - q > 7 && strncmp(q, "include", 7) == 0) {
        q += 7;
        while (q < end && (*q == ' ' || *q == '\t'))
            q++;
        char close = *q == '<' ? '>' : *q == '"' ? '"' : 0;
        const char *r = q + 1;
        while (close && r < end && *r != close && *r != '\n')
            r++;
        if (close && r < end && *r == close && r > q + 1)
            if (sc)
            add_string(&sc->includes, &sc->nincludes, q + 1, (size_t)(r - q - 1));
    }
    /* the rest of the logical line (backslash-newline continues it) */
    while (p < end && *p != '\n') {
        const char *s = skip_literal(p, end);
        if (s != p) {
            p = s;
            continue;
        }
        p += *p == '\\' && p + 1 < end ? 2 : 1;
    }
    return p;
}

/* The start of the next token from p: comments, literals, white space and
 * preprocessor lines are skipped (an #include's name is noted in sc, if
 * given). */
static const char *next_token(const char *p, const char *end, bool *line_start, CcScan *sc)
{
    while (p < end) {
        const char *s = skip_literal(p, end);
        if (s != p) {
            p = s;
            continue;
        }
        if (*p == '\n')
            *line_start = true;
        if (isspace((unsigned char)*p)) {
            p++;
            continue;
        }
        if (*p == '#' && *line_start) {
            p = preprocessor(p, end, sc);
            continue;
        }
        *line_start = false;
        return p;
    }
    return end;
}

typedef struct Tok {
    const char *s;
    size_t n;
    bool ident;
} Tok;

/* Is the token after a Turbo C keyword what a keyword use looks like? */
static bool keyword_use(const Tok *next)
{
    return next->ident || (next->n == 1 && (next->s[0] == '*' || next->s[0] == '('));
}

static void note(CcScan *sc, const Tok *prev2, const Tok *prev, const Tok *t, int brace,
                 int paren, int *far_uses, bool *far_ident)
{
    if (prev->ident && in_list(tc_keywords, prev->s, prev->n)) {
        ++*far_uses;
        if (!keyword_use(t))
            *far_ident = true;
    }
    if (brace == 0 && paren == 0 && t->n == 1 && t->s[0] == '(' && prev->n == 4 &&
        memcmp(prev->s, "main", 4) == 0 && prev2->n == 4 && memcmp(prev2->s, "void", 4) == 0)
        sc->void_main = true;
    if (brace == 0 && paren == 0 && t->ident && !in_list(keywords, t->s, t->n) &&
        !in_list(tc_keywords, t->s, t->n))
        add_string(&sc->names, &sc->nnames, t->s, t->n);
}

static void scan(const char *p, const char *end, CcScan *sc)
{
    int brace = 0, paren = 0, far_uses = 0;
    bool far_ident = false, line_start = true;
    Tok prev2 = {"", 0, false}, prev = {"", 0, false};
    while ((p = next_token(p, end, &line_start, sc)) < end) {
        Tok t = {p, 1, false};
        if (isalpha((unsigned char)*p) || *p == '_') {
            while (p + t.n < end && (isalnum((unsigned char)p[t.n]) || p[t.n] == '_'))
                t.n++;
            t.ident = true;
        } else if (isdigit((unsigned char)*p)) {
            while (p + t.n < end && (isalnum((unsigned char)p[t.n]) || p[t.n] == '.'))
                t.n++;
        }
        note(sc, &prev2, &prev, &t, brace, paren, &far_uses, &far_ident);
        brace += (*p == '{') - (*p == '}');
        paren += (*p == '(') - (*p == ')');
        if (brace < 0)
            brace = 0;
        if (paren < 0)
            paren = 0;
        prev2 = prev;
        prev = t;
        p += t.n;
    }
    sc->keyword_far = far_uses > 0 && !far_ident;
}

int cc_scan_file(const char *path, CcScan *sc, char *err, size_t cap)
{
    memset(sc, 0, sizeof *sc);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, cap, "cannot open '%s': %s", path, strerror(errno));
        return -1;
    }
    char *buf = malloc(MAX_SOURCE);
    size_t n = buf ? fread(buf, 1, MAX_SOURCE, f) : 0;
    int rd_err = ferror(f);
    fclose(f);
    if (!buf || rd_err) {
        snprintf(err, cap, "cannot read '%s'", path);
        free(buf);
        return -1;
    }
    if (n == MAX_SOURCE) {
        snprintf(err, cap, "'%s' is larger than %u MiB", path, MAX_SOURCE >> 20);
        free(buf);
        return -1;
    }
    scan(buf, buf + n, sc);
    free(buf);
    return 0;
}

void cc_scan_free(CcScan *sc)
{
    for (int i = 0; i < sc->nnames; i++)
        free(sc->names[i]);
    for (int i = 0; i < sc->nincludes; i++)
        free(sc->includes[i]);
    free(sc->names);
    free(sc->includes);
    memset(sc, 0, sizeof *sc);
}

bool cc_scan_declares(const CcScan *sc, const char *name)
{
    for (int i = 0; i < sc->nnames; i++)
        if (strcmp(sc->names[i], name) == 0)
            return true;
    return false;
}

/* {====== Borland C++'s for-scope ======} */

static const char *const for_types[] = {"int", "unsigned", "signed", "long", "short", "char",
                                        "float", "double", "register", "const", NULL};

static const char *skip_space(const char *p, const char *end)
{
    while (p < end && isspace((unsigned char)*p))
        p++;
    return p;
}

static size_t ident_len(const char *p, const char *end)
{
    size_t n = 0;
    if (p < end && (isalpha((unsigned char)*p) || *p == '_'))
        while (p + n < end && (isalnum((unsigned char)p[n]) || p[n] == '_'))
            n++;
    return n;
}

/* At p (just after "for"): "( TYPE name = e, name2 = e2;" with plain
 * declarators? Then the declaration to hoist goes to decl and *init_at is
 * where the names start (the type words are dropped from the loop). */
static bool for_decl(const char *p, const char *end, char *decl, size_t cap,
                     const char **init_at, const char **init_end)
{
    p = skip_space(p, end);
    if (p >= end || *p != '(')
        return false;
    const char *q = skip_space(p + 1, end), *types = q;
    size_t n;
    int ntypes = 0;
    while ((n = ident_len(q, end)) > 0 && in_list(for_types, q, n)) {
        q = skip_space(q + n, end);
        ntypes++;
    }
    if (ntypes == 0)
        return false;
    size_t tlen = (size_t)(q - types), len = 0;
    if (tlen + 2 >= cap)
        return false;
    memcpy(decl, types, tlen);
    len = tlen;
    *init_at = q;
    int depth = 0;
    for (bool want_name = true; q < end; q++) {
        if (want_name) {
            q = skip_space(q, end);
            n = ident_len(q, end);
            if (n == 0 || len + n + 3 >= cap)
                return false;
            if (len > tlen)
                decl[len++] = ',';
            memcpy(decl + len, q, n);
            len += n;
            q = skip_space(q + n, end);
            if (q >= end || (*q != '=' && *q != ';' && *q != ','))
                return false; /* a pointer, an array, a range for, ...: left alone */
            want_name = false;
        }
        if (*q == '(' || *q == '[')
            depth++;
        else if (*q == ')' || *q == ']')
            depth--;
        else if (depth == 0 && *q == ',')
            want_name = true;
        else if (depth == 0 && *q == ';') {
            decl[len++] = ';';
            decl[len++] = ' ';
            decl[len] = 0;
            *init_end = q;
            return true;
        } else if (*q == '{' || *q == '}' || depth < 0)
            return false;
    }
    return false;
}

static int append(char **out, size_t *n, size_t *cap, const char *s, size_t k)
{
    if (*n + k + 1 > *cap) {
        size_t c = *cap ? *cap * 2 : 65536;
        while (c < *n + k + 1)
            c *= 2;
        char *t = realloc(*out, c);
        if (!t)
            return -1;
        *out = t;
        *cap = c;
    }
    memcpy(*out + *n, s, k);
    *n += k;
    (*out)[*n] = 0;
    return 0;
}

char *cc_hoist_for(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *src = malloc(MAX_SOURCE);
    size_t len = src ? fread(src, 1, MAX_SOURCE - 1, f) : 0;
    fclose(f);
    if (!src)
        return NULL;
    const char *p = src, *end = src + len, *copied = src;
    char *out = NULL, decl[512];
    size_t n = 0, cap = 0;
    int changed = 0;
    char head[4200];
    snprintf(head, sizeof head, "#line 1 \"%s\"\n", path);
    append(&out, &n, &cap, head, strlen(head));
    bool line_start = true;
    while ((p = next_token(p, end, &line_start, NULL)) < end) {
        size_t k = ident_len(p, end);
        const char *init, *init_end;
        if (k == 3 && memcmp(p, "for", 3) == 0 && (p == src || !isalnum((unsigned char)p[-1])) &&
            for_decl(p + 3, end, decl, sizeof decl, &init, &init_end)) {
            append(&out, &n, &cap, copied, (size_t)(p - copied));
            append(&out, &n, &cap, decl, strlen(decl));
            append(&out, &n, &cap, p, (size_t)(strchr(p, '(') + 1 - p));
            copied = init;
            changed++;
            p = init_end;
            continue;
        }
        p += k ? k : 1;
    }
    append(&out, &n, &cap, copied, (size_t)(end - copied));
    free(src);
    if (!changed) {
        free(out);
        return NULL;
    }
    return out;
}
