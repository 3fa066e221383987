/* gr_text: printed output against the expected text: exact, by lines
 * (trailing spaces and blank lines at the end ignored), by regular
 * expression, or numerically (numbers within a tolerance, the rest equal),
 * and a line diff for people (see gr.h). */
#include "gr.h"

#include <ctype.h>
#include <math.h>
#include <regex.h>
#include <stdlib.h>
#include <string.h>

bool gr_num_close(double a, double b, double rel, double abs)
{
    if (a == b)
        return true;
    double m = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    return fabs(a - b) <= abs + rel * m;
}

/* {====== Lines ======} */

typedef struct Lines {
    const char **s;    /* starts */
    size_t *n;         /* lengths without trailing blanks */
    int count;
} Lines;

static void split_lines(Grader *G, const char *text, Lines *l)
{
    l->count = 0;
    int cap = 16;
    l->s = gr_alloc(G, sizeof *l->s * (size_t)cap);
    l->n = gr_alloc(G, sizeof *l->n * (size_t)cap);
    const char *p = text;
    while (*p) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        size_t m = n;
        while (m > 0 && (p[m - 1] == ' ' || p[m - 1] == '\t' || p[m - 1] == '\r'))
            m--;
        if (l->count == cap) {
            cap *= 2;
            l->s = gr_realloc(G, l->s, sizeof *l->s * (size_t)cap);
            l->n = gr_realloc(G, l->n, sizeof *l->n * (size_t)cap);
        }
        l->s[l->count] = p;
        l->n[l->count++] = m;
        p += n + (e ? 1 : 0);
    }
    while (l->count > 0 && l->n[l->count - 1] == 0)
        l->count--;
}

static void free_lines(Lines *l)
{
    free(l->s);
    free(l->n);
}

/* {====== Numbers inside text ======} */

/* The length of a decimal number at p ([+-]digits[.digits][e[+-]digits]),
 * or 0; after is the character before p (numbers do not start inside a
 * word). */
static size_t number_at(const char *p, const char *end, char before)
{
    if (isalnum((unsigned char)before) || before == '_' || before == '.')
        return 0;
    const char *q = p;
    if (q < end && (*q == '-' || *q == '+'))
        q++;
    const char *d0 = q;
    while (q < end && isdigit((unsigned char)*q))
        q++;
    bool digits = q > d0;
    if (q < end && *q == '.') {
        const char *f = ++q;
        while (q < end && isdigit((unsigned char)*q))
            q++;
        digits = digits || q > f;
        if (q == f && !digits)
            return 0;
    }
    if (!digits)
        return 0;
    if (q < end && (*q == 'e' || *q == 'E')) {
        const char *e = q + 1;
        if (e < end && (*e == '-' || *e == '+'))
            e++;
        const char *ed = e;
        while (e < end && isdigit((unsigned char)*e))
            e++;
        if (e > ed)
            q = e;
    }
    if (q < end && (isalpha((unsigned char)*q) || *q == '_'))
        return 0;
    return (size_t)(q - p);
}

typedef struct Tok {
    bool num;
    double v;
    const char *s;
    size_t n;
} Tok;

/* The next token of [*p, end): a number or a run of other characters
 * (blanks only separate tokens: columns may be padded differently). False
 * at the end. */
static bool next_tok(const char **p, const char *end, const char *start, Tok *t)
{
    const char *q = *p;
    while (q < end && (*q == ' ' || *q == '\t'))
        q++;
    if (q >= end)
        return false;
    t->s = q;
    size_t n = number_at(q, end, q > start ? q[-1] : ' ');
    if (n) {
        char buf[64];
        size_t k = n < 63 ? n : 63;
        memcpy(buf, q, k);
        buf[k] = 0;
        t->num = true, t->v = strtod(buf, NULL), t->n = n;
        *p = q + n;
        return true;
    }
    const char *w = q + 1;
    while (w < end && *w != ' ' && *w != '\t' && !number_at(w, end, w[-1]))
        w++;
    t->num = false, t->n = (size_t)(w - q);
    *p = w;
    return true;
}

/* Whether two lines agree, numbers within the tolerance. */
static bool numeric_line(const char *a, size_t na, const char *b, size_t nb, double rel,
                         double abs, char *why, size_t cap)
{
    const char *pa = a, *pb = b;
    Tok ta, tb;
    for (;;) {
        bool ha = next_tok(&pa, a + na, a, &ta), hb = next_tok(&pb, b + nb, b, &tb);
        if (!ha || !hb) {
            if (ha != hb)
                snprintf(why, cap, "%s", ha ? "the line ends early" : "the line goes on");
            return ha == hb;
        }
        if (ta.num && tb.num) {
            if (!gr_num_close(ta.v, tb.v, rel, abs)) {
                snprintf(why, cap, "%.*s is not %.*s (within rel %g, abs %g)", (int)tb.n, tb.s,
                         (int)ta.n, ta.s, rel, abs);
                return false;
            }
        } else if (ta.num != tb.num || ta.n != tb.n || memcmp(ta.s, tb.s, ta.n) != 0) {
            snprintf(why, cap, "'%.*s' instead of '%.*s'", (int)(tb.n > 40 ? 40 : tb.n), tb.s,
                     (int)(ta.n > 40 ? 40 : ta.n), ta.s);
            return false;
        }
    }
}

/* {====== Scores ======} */

static char *clip(Grader *G, const char *s, size_t n)
{
    return n > 60 ? gr_printf(G, "\"%.57s...\"", s) : gr_printf(G, "\"%.*s\"", (int)n, s);
}

static double by_lines(Grader *G, bool numeric, const char *expect, const char *got,
                       double rel, double abs, bool per_line, char **why)
{
    Lines e, g;
    split_lines(G, expect, &e);
    split_lines(G, got, &g);
    int good = 0, first_bad = -1;
    char reason[200] = "";
    for (int i = 0; i < e.count; i++) {
        bool ok = false;
        char r[200] = "";
        if (i < g.count)
            ok = numeric ? numeric_line(e.s[i], e.n[i], g.s[i], g.n[i], rel, abs, r, sizeof r)
                         : e.n[i] == g.n[i] && memcmp(e.s[i], g.s[i], e.n[i]) == 0;
        good += ok;
        if (!ok && first_bad < 0) {
            first_bad = i;
            snprintf(reason, sizeof reason, "%s", r);
        }
    }
    double score;
    if (per_line)
        score = e.count ? (double)good / e.count : g.count == 0;
    else
        score = good == e.count && g.count == e.count;
    if (first_bad >= 0) {
        char *want = clip(G, e.s[first_bad], e.n[first_bad]);
        char *have = first_bad < g.count ? clip(G, g.s[first_bad], g.n[first_bad])
                                         : gr_strdup(G, "nothing");
        *why = gr_printf(G, "line %d: expected %s, got %s%s%s (%d of %d lines right)",
                         first_bad + 1, want, have, reason[0] ? ": " : "", reason, good, e.count);
        free(want);
        free(have);
    } else if (g.count != e.count) {
        *why = gr_printf(G, "%d lines printed, %d expected", g.count, e.count);
    } else {
        *why = gr_printf(G, "all %d lines right", e.count);
    }
    free_lines(&e);
    free_lines(&g);
    return score;
}

static double by_regex(Grader *G, const char *pattern, const char *got, char **why)
{
    regex_t re;
    int rc = regcomp(&re, pattern, REG_EXTENDED | REG_NEWLINE | REG_NOSUB);
    if (rc != 0) {
        char buf[160];
        regerror(rc, &re, buf, sizeof buf);
        *why = gr_printf(G, "bad regular expression: %s", buf);
        return 0;
    }
    bool ok = regexec(&re, got, 0, NULL, 0) == 0;
    regfree(&re);
    *why = gr_printf(G, ok ? "the output matches /%s/" : "the output does not match /%s/",
                     pattern);
    return ok;
}

double gr_text_score(Grader *G, GrPrintMode mode, const char *expect, const char *got,
                     double rel, double abs, bool per_line, char **why)
{
    switch (mode) {
    case GP_EXACT: {
        bool ok = strcmp(expect, got) == 0;
        if (ok) {
            *why = gr_strdup(G, "the output is exactly as expected");
            return 1;
        }
        size_t i = 0;
        int line = 1;
        while (expect[i] && expect[i] == got[i])
            line += expect[i++] == '\n';
        *why = gr_printf(G, "the output differs from line %d on", line);
        return 0;
    }
    case GP_LINES: return by_lines(G, false, expect, got, rel, abs, per_line, why);
    case GP_NUMBER: return by_lines(G, true, expect, got, rel, abs, per_line, why);
    case GP_REGEX: return by_regex(G, expect, got, why);
    }
    return 0;
}

/* {====== The diff ======} */

static void add_line(Grader *G, char **out, size_t *len, char mark, const char *s, size_t n)
{
    *out = gr_realloc(G, *out, *len + n + 3);
    (*out)[(*len)++] = mark;
    memcpy(*out + *len, s, n);
    *len += n;
    (*out)[(*len)++] = '\n';
    (*out)[*len] = 0;
}

char *gr_text_diff(Grader *G, const char *a, const char *b, int max_lines)
{
    Lines x, y;
    split_lines(G, a, &x);
    split_lines(G, b, &y);
    int n = x.count < 2000 ? x.count : 2000, m = y.count < 2000 ? y.count : 2000;
    bool same = n == m;
    for (int i = 0; same && i < n; i++)
        same = x.n[i] == y.n[i] && memcmp(x.s[i], y.s[i], x.n[i]) == 0;
    if (same) {
        free_lines(&x);
        free_lines(&y);
        return NULL;
    }
    /* longest common subsequence, from the end */
    uint16_t *L = gr_alloc(G, sizeof *L * (size_t)(n + 1) * (size_t)(m + 1));
#define AT(i, j) L[(size_t)(i) * (size_t)(m + 1) + (size_t)(j)]
    for (int i = n - 1; i >= 0; i--)
        for (int j = m - 1; j >= 0; j--)
            AT(i, j) = x.n[i] == y.n[j] && memcmp(x.s[i], y.s[j], x.n[i]) == 0
                           ? (uint16_t)(AT(i + 1, j + 1) + 1)
                           : AT(i + 1, j) > AT(i, j + 1) ? AT(i + 1, j) : AT(i, j + 1);
    char *out = NULL;
    size_t len = 0;
    int i = 0, j = 0, lines = 0;
    while ((i < n || j < m) && lines < max_lines) {
        if (i < n && j < m && x.n[i] == y.n[j] && memcmp(x.s[i], y.s[j], x.n[i]) == 0)
            add_line(G, &out, &len, ' ', x.s[i], x.n[i]), i++, j++;
        else if (j < m && (i == n || AT(i, j + 1) >= AT(i + 1, j)))
            add_line(G, &out, &len, '+', y.s[j], y.n[j]), j++;
        else
            add_line(G, &out, &len, '-', x.s[i], x.n[i]), i++;
        lines++;
    }
#undef AT
    if (i < n || j < m)
        add_line(G, &out, &len, ' ', "...", 3);
    free(L);
    free_lines(&x);
    free_lines(&y);
    return out;
}
