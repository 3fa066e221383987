/* help: help(name), :help and the list of topics (see help.h). The passages
 * quoted from the reference are found by where the name appears in code:
 * in `inline code` or in a fenced code block. */
#include "help.h"

#include "interp.h"

#include <ctype.h>
#include <string.h>

const HelpCmd help_commands[RC_COUNT] = {
    [RC_HELP] = {":help", "[NAME]", "Help on a builtin, constant, keyword or command; "
                 "without NAME the list of topics."},
    [RC_RESET] = {":reset", "", "Start afresh: a new canvas, no variables, no statements."},
    [RC_UNDO] = {":undo", "", "Take back the last statement: its drawing and its variables."},
    [RC_SAVE] = {":save", "FILE", "Write the picture (FILE.png; FILE.gif: the frames)."},
    [RC_SAVE_SCRIPT] = {":save-script", "FILE",
                        "Write the accepted statements as a script that redraws the picture."},
    [RC_LOAD] = {":load", "FILE", "Run a script file here, as if its lines were typed."},
    [RC_SIZE] = {":size", "[W H]", "A new W x H canvas (like canvas(W, H)); without W H the "
                 "canvas and preview sizes."},
    [RC_WINDOW] = {":window", "", "Open the picture in a window (or close it)."},
    [RC_QUIT] = {":quit", "", "Leave (so does Ctrl-D)."},
};

const char *const help_keywords[] = {
    "let", "fn", "if", "else", "while", "for", "in", "step", "break", "continue", "return",
    "with", "true", "false", "nil", "and", "or", "not", "var", NULL,
};

/* A keyword: its forms, what it does and the section that explains it. */
typedef struct HelpKeyword {
    const char *name;
    const char *syntax;
    const char *doc;
    const char *page;
    const char *section;   /* a prefix of the section's heading */
} HelpKeyword;

static const HelpKeyword keyword_help[] = {
    {"let", "let NAME = VALUE   let NAME   int NAME = VALUE, NAME2",
     "Declare a variable (at the top level: a global, visible in functions).",
     "docs/language.md", "4. Statements"},
    {"var", "var NAME = VALUE", "C's way of writing let.", "docs/language.md",
     "1. Lexical structure"},
    {"fn", "fn NAME(a, b = default) { ... }", "Define a function (a value, callable before "
     "its definition).", "docs/language.md", "5. Functions"},
    {"return", "return   return VALUE", "Leave the function, with a value (nil without).",
     "docs/language.md", "5. Functions"},
    {"if", "if COND { ... } else if COND { ... } else { ... }",
     "Run a block when COND is true (only false and nil are false).", "docs/language.md",
     "4. Statements"},
    {"else", "if COND { ... } else { ... }", "The other branch of an if.", "docs/language.md",
     "4. Statements"},
    {"while", "while COND { ... }", "Repeat the block while COND is true.", "docs/language.md",
     "4. Statements"},
    {"for", "for i in A..B step S { }   for item in LIST { }   for (init; cond; update) { }",
     "Loop over a range, a list, a point or a string, or C's three-part loop.",
     "docs/language.md", "4. Statements"},
    {"in", "for NAME in ITERABLE { ... }", "Part of a for loop.", "docs/language.md",
     "4. Statements"},
    {"step", "for i in A..B step S { ... }", "The step of a numeric for loop (not 0).",
     "docs/language.md", "4. Statements"},
    {"break", "break", "Leave the innermost loop (or a frames() timeline).", "docs/language.md",
     "4. Statements"},
    {"continue", "continue", "Go on with the next iteration (or skip a frame).",
     "docs/language.md", "4. Statements"},
    {"with", "with ITEM, ITEM { ... }", "Save the graphics state, apply transforms, colours "
     "or state calls, run the block, restore the state.", "docs/language.md",
     "6. Graphics state"},
    {"true", "true", "The boolean true.", "docs/language.md", "2. Values"},
    {"false", "false", "The boolean false (false and nil are the only false values).",
     "docs/language.md", "2. Values"},
    {"nil", "nil", "No value: a let without initializer, a function without return.",
     "docs/language.md", "2. Values"},
    {"and", "A and B   A && B", "A if A is false or nil, else B (short-circuit).",
     "docs/language.md", "3. Expressions"},
    {"or", "A or B   A || B", "A unless A is false or nil, else B (short-circuit).",
     "docs/language.md", "3. Expressions"},
    {"not", "not A   !A", "true if A is false or nil.", "docs/language.md", "3. Expressions"},
    {NULL, NULL, NULL, NULL, NULL},
};

/* {====== Signatures ======} */

void help_signature(const Builtin *b, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s(%s)", b->name, b->sig);
}

int help_params(const Builtin *b, char names[][32], int max)
{
    int n = 0;
    bool quoted = false, in_name = true;
    size_t len = 0;
    for (const char *s = b->sig;; s++) {
        if (*s == '"')
            quoted = !quoted;
        if ((*s == ',' && !quoted) || *s == 0) {
            if (len && n < max && strcmp(names[n], "...") != 0 && names[n][0] != '{')
                n++;
            if (!*s)
                return n;
            len = 0;
            in_name = true;
            continue;
        }
        if (*s == ':' || *s == '=' || *s == '?')
            in_name = false;
        if (in_name && *s != ' ' && n < max && len < 31) {
            names[n][len++] = *s;
            names[n][len] = 0;
        }
    }
}

int help_find_command(const char *name)
{
    int found = -1;
    size_t n = strlen(name);
    for (int i = 0; i < RC_COUNT; i++) {
        if (strcmp(help_commands[i].name, name) == 0)
            return i;
        if (n > 1 && strncmp(help_commands[i].name, name, n) == 0)
            found = found == -1 ? i : -2;
    }
    return found;
}

/* {====== The reference: sections and mentions in code ======} */

static bool ident_char(char c)
{
    return isalnum((unsigned char)c) || c == '_';
}

/* Does name occur as a whole word in s[0..n)? */
static bool has_word(const char *s, size_t n, const char *name)
{
    size_t k = strlen(name);
    for (size_t i = 0; i + k <= n; i++) {
        if (memcmp(s + i, name, k) != 0)
            continue;
        bool left = i == 0 || !ident_char(s[i - 1]);
        bool right = i + k == n || !ident_char(s[i + k]);
        if (left && right)
            return true;
    }
    return false;
}

/* Mentions of name in the code of one line: the whole line inside a fence,
 * else each `inline code` span. */
static int code_mentions(const char *line, size_t n, const char *name, bool fenced)
{
    if (fenced)
        return has_word(line, n, name);
    int count = 0;
    const char *end = line + n;
    for (const char *p = memchr(line, '`', n); p && p < end;) {
        const char *q = memchr(p + 1, '`', (size_t)(end - p - 1));
        if (!q)
            break;
        count += has_word(p + 1, (size_t)(q - p - 1), name);
        p = q + 1 < end ? memchr(q + 1, '`', (size_t)(end - q - 1)) : NULL;
    }
    return count;
}

static bool is_fence(const char *line, size_t n)
{
    return n >= 3 && strncmp(line, "```", 3) == 0;
}

static size_t line_len(const char *p)
{
    const char *nl = strchr(p, '\n');
    return nl ? (size_t)(nl - p) : strlen(p);
}

static const char *next_line(const char *p)
{
    const char *nl = strchr(p, '\n');
    return nl ? nl + 1 : NULL;
}

/* A section of a page: from its heading line to the next heading. */
typedef struct Section {
    const HelpDoc *doc;
    const char *start;     /* the heading line */
    const char *end;       /* the next heading, or the end of the page */
} Section;

/* The section that starts at or after p (p: a line start); false at the end. */
static bool section_at(const HelpDoc *doc, const char *p, Section *s)
{
    bool fenced = false;
    s->doc = doc;
    s->start = NULL;
    for (; p && *p; p = next_line(p)) {
        size_t n = line_len(p);
        if (is_fence(p, n))
            fenced = !fenced;
        if (fenced || p[0] != '#')
            continue;
        if (s->start) {
            s->end = p;
            return true;
        }
        s->start = p;
    }
    s->end = s->start ? s->start + strlen(s->start) : NULL;
    return s->start != NULL;
}

/* How strongly the section is about name: its mentions in code, the
 * heading counting five times. */
static int section_score(const Section *s, const char *name)
{
    int score = 5 * code_mentions(s->start, line_len(s->start), name, false);
    bool fenced = false;
    for (const char *p = next_line(s->start); p && p < s->end; p = next_line(p)) {
        size_t n = line_len(p);
        if (is_fence(p, n)) {
            fenced = !fenced;
            continue;
        }
        score += code_mentions(p, n, name, fenced);
    }
    return score;
}

/* The section most about name on page path (every page when path is
 * NULL); false if none mentions it. */
static bool best_section(const char *path, const char *name, Section *best)
{
    int top = 0;
    for (const HelpDoc *d = help_docs; d->path; d++) {
        if (path && strcmp(d->path, path) != 0)
            continue;
        Section s;
        for (const char *p = d->text; p && section_at(d, p, &s); p = s.end) {
            int sc = section_score(&s, name);
            if (sc > top) {
                top = sc;
                *best = s;
            }
            if (!*s.end)
                break;
        }
    }
    return top > 0;
}

/* The section whose heading starts with title on page path. */
static bool titled_section(const char *path, const char *title, Section *out)
{
    for (const HelpDoc *d = help_docs; d->path; d++) {
        if (strcmp(d->path, path) != 0)
            continue;
        Section s;
        for (const char *p = d->text; p && section_at(d, p, &s); p = s.end) {
            const char *h = s.start;
            while (*h == '#' || *h == ' ')
                h++;
            if (strncmp(h, title, strlen(title)) == 0) {
                *out = s;
                return true;
            }
            if (!*s.end)
                break;
        }
    }
    return false;
}

/* Where each table's builtins and constants are explained: a page, and
 * for some a section that is theirs. */
typedef struct Home {
    const Builtin *fns;
    const BiConst *consts;
    const char *page;
    const char *section;   /* NULL: the section of the page most about the name */
} Home;

static const Home homes[] = {
    {bi_draw_table, NULL, "docs/language.md", "13. 2D drawing"},
    {bi_xform_table, NULL, "docs/language.md", "Transforms"},
    {bi_text_table, NULL, "docs/language.md", "14. Text"},
    {bi_3d_table, bi_3d_consts, "docs/lang/3d.md", NULL},
    {bi_img_table, bi_img_consts, "docs/lang/image.md", NULL},
    {bi_io_table, bi_io_consts, "docs/lang/web.md", NULL},
    {bi_anim_table, bi_anim_consts, "docs/lang/anim.md", NULL},
    {NULL, NULL, "docs/language.md", NULL}, /* the others: core, canvas, BGI constants */
};

static const Home *home_of(const Builtin *b, const BiConst *c)
{
    const Home *h = homes;
    for (; h->page && h->fns; h++) {
        for (const Builtin *r = h->fns; b && r->name; r++)
            if (r == b)
                return h;
        for (const BiConst *r = h->consts; c && r && r->name; r++)
            if (r == c)
                return h;
    }
    return h;
}

/* The section to quote for a builtin or constant called name: its home
 * section if that shows it, else the page's section most about it, else
 * the section of any page most about it. */
static bool reference_of(const Home *h, const char *name, Section *s)
{
    if (h->section && titled_section(h->page, h->section, s) && section_score(s, name) > 0)
        return true;
    return best_section(h->page, name, s) || best_section(NULL, name, s);
}

enum { QUOTE_LINES = 14 };

/* Print the lines [from, to) of a prose block, indented; of a table only
 * the header and the rows that show name. */
static int print_block(FILE *f, const char *from, const char *to, const char *name, int budget)
{
    int printed = 0;
    bool table = from[0] == '|';
    for (const char *p = from; p && p < to && printed < budget; p = next_line(p)) {
        size_t n = line_len(p);
        if (table && p != from && !code_mentions(p, n, name, false))
            continue;
        fprintf(f, "  %.*s\n", (int)n, p);
        printed++;
    }
    return printed;
}

/* Quote from the section what shows name: each prose block (paragraph,
 * list item, table) with name in its code, and each line of a code block
 * that has name. At most QUOTE_LINES lines. */
static void quote_section(FILE *f, const Section *s, const char *name)
{
    const char *h = s->start;
    while (*h == '#' || *h == ' ')
        h++;
    fprintf(f, "From %s, \"%.*s\":\n", s->doc->path, (int)line_len(h), h);
    int left = QUOTE_LINES;
    bool fenced = false, hit = false;
    const char *block = NULL;
    for (const char *p = next_line(s->start); p && p < s->end && left > 0; p = next_line(p)) {
        size_t n = line_len(p);
        bool blank = n == 0, fence = is_fence(p, n);
        if (!fenced && (blank || fence) && block) {
            if (hit)
                left -= print_block(f, block, p, name, left);
            block = NULL;
            hit = false;
        }
        if (fence) {
            fenced = !fenced;
            continue;
        }
        if (fenced) {
            if (has_word(p, n, name) && left-- > 0)
                fprintf(f, "    %.*s\n", (int)n, p);
            continue;
        }
        bool item = n >= 2 && (p[0] == '-' || p[0] == '*') && p[1] == ' ';
        if (item && block) {
            if (hit)
                left -= print_block(f, block, p, name, left);
            block = NULL;
            hit = false;
        }
        if (!blank && !block)
            block = p;
        hit = hit || code_mentions(p, n, name, false);
    }
    if (block && hit && left > 0)
        left -= print_block(f, block, s->end, name, left);
    if (left <= 0)
        fprintf(f, "  (more in %s)\n", s->doc->path);
}

/* {====== Help on one name ======} */

static void help_builtin(Interp *I, FILE *f, const Builtin *b)
{
    (void)I;
    char sig[1024];
    help_signature(b, sig, sizeof sig);
    fprintf(f, "%s\n  %s\n", sig, b->doc);
    Section s;
    if (reference_of(home_of(b, NULL), b->name, &s))
        quote_section(f, &s, b->name);
}

typedef struct FormatCall {
    StrBuf *b;
    Value v;
} FormatCall;

static void format_call(Interp *I, void *ud)
{
    FormatCall *c = ud;
    val_format_brief(I, c->b, c->v, 200);
}

/* The first 200 bytes or so of v as the language prints it. Help runs
 * between statements, outside any error boundary, and formatting may reach
 * the step limit or run out of memory: then the message says so instead. */
static void format_value(Interp *I, StrBuf *b, Value v)
{
    FormatCall c = {b, v};
    if (interp_pcall(I, format_call, &c) == 0)
        return;
    b->len = 0;
    sb_printf(b, "(not shown: %s)", I->err.msg);
}

static void help_const(Interp *I, FILE *f, const BiConst *c)
{
    StrBuf b;
    sb_init(&b);
    format_value(I, &b, c->value);
    if (c->value.type == VAL_COLOR && c->value.as.color.index != COLOR_RGB)
        sb_printf(&b, " (palette entry %d, #%02x%02x%02x)", c->value.as.color.index,
                  c->value.as.color.r, c->value.as.color.g, c->value.as.color.b);
    fprintf(f, "%s\n  a constant (%s): %s\n", c->name, c->doc, b.s ? b.s : "");
    sb_free(&b);
    Section s;
    if (reference_of(home_of(NULL, c), c->name, &s))
        quote_section(f, &s, c->name);
    (void)I;
}

static bool help_keyword(FILE *f, const char *name)
{
    for (const HelpKeyword *k = keyword_help; k->name; k++) {
        if (strcmp(k->name, name) != 0)
            continue;
        fprintf(f, "%s   (keyword)\n  %s\n", k->syntax, k->doc);
        Section s;
        if (titled_section(k->page, k->section, &s))
            quote_section(f, &s, name);
        return true;
    }
    return false;
}

static bool help_command(FILE *f, const char *name)
{
    int i = help_find_command(name);
    if (i < 0)
        return false;
    const HelpCmd *c = &help_commands[i];
    fprintf(f, "%s%s%s   (REPL command)\n  %s\n", c->name, c->args[0] ? " " : "", c->args, c->doc);
    return true;
}

/* A user function's parameters, as written. */
static void fn_params(FILE *f, const ObjFn *fn)
{
    const Ast *d = fn->decl;
    fprintf(f, "%s(", fn->name);
    for (int i = 0; i < d->nitems; i++)
        fprintf(f, "%s%s%s", i ? ", " : "", d->items[i]->str, d->items[i]->a ? " = ..." : "");
    fputs(")", f);
}

/* A global of the session called name (not the builtin of the same name). */
static bool help_global(Interp *I, FILE *f, const char *name)
{
    for (int i = 0; i < I->nglobals; i++) {
        Value v = I->globals[i].value;
        if (strcmp(I->globals[i].name, name) != 0 || v.type == VAL_UNDEF)
            continue;
        if (val_is(v, OBJ_BUILTIN))
            return false;
        if (val_is(v, OBJ_FN)) {
            fn_params(f, AS_FN(v));
            fprintf(f, "\n  a function of yours (defined in %s at line %d)\n",
                    AS_FN(v)->src ? AS_FN(v)->src->name : "?", AS_FN(v)->decl->loc.first_line);
            return true;
        }
        StrBuf b;
        sb_init(&b);
        format_value(I, &b, v);
        fprintf(f, "%s\n  a variable (%s): %.200s%s\n", name, val_type_name(v), b.s ? b.s : "",
                b.len > 200 ? "..." : "");
        sb_free(&b);
        return true;
    }
    return false;
}

bool help_name(Interp *I, FILE *f, const char *name)
{
    if (name[0] == ':')
        return help_command(f, name);
    if (help_global(I, f, name))
        return true;
    const Builtin *b = bi_lookup(I, name);
    if (b) {
        help_builtin(I, f, b);
        return true;
    }
    const BiConst *c = bi_lookup_const(I, name);
    if (c) {
        help_const(I, f, c);
        return true;
    }
    return help_keyword(f, name);
}

/* {====== Unknown names and the list of topics ======} */

typedef struct Alike {
    const char *name;
    FILE *f;
    int shown;
} Alike;

static void offer_alike(void *ud, const char *cand)
{
    Alike *a = ud;
    if (a->shown < 12 && strncmp(cand, a->name, 2) == 0)
        fprintf(a->f, "%s%s", a->shown++ ? ", " : " (names starting with those letters: ", cand);
}

void help_unknown(Interp *I, FILE *f, const char *name)
{
    fprintf(f, "no builtin, constant, keyword or command is called '%s'", name);
    Alike a = {name, f, 0};
    if (strlen(name) >= 2)
        bi_suggest_names(I, offer_alike, &a);
    fputs(a.shown ? ")\n" : "\n", f);
    fputs("help() lists every topic\n", f);
}

/* Words wrapped to 78 columns; continuation lines start at column indent. */
typedef struct Wrap {
    FILE *f;
    int col;
    int indent;
} Wrap;

static void wrap_word_n(Wrap *w, const char *s, int n)
{
    if (w->col + n + 1 > 78) {
        fprintf(w->f, "\n%*s", w->indent, "");
        w->col = w->indent;
    }
    fprintf(w->f, " %.*s", n, s);
    w->col += n + 1;
}

static void wrap_word(Wrap *w, const char *s)
{
    wrap_word_n(w, s, (int)strlen(s));
}

/* A command and its doc line, the doc wrapped in its column. */
static void list_command(FILE *f, const HelpCmd *c)
{
    char head[40];
    snprintf(head, sizeof head, "%s %s", c->name, c->args);
    fprintf(f, "  %-19s", head);
    Wrap w = {f, 21, 21};
    for (const char *p = c->doc; *p;) {
        int n = (int)strcspn(p, " ");
        wrap_word_n(&w, p, n);
        p += n + (p[n] == ' ');
    }
    fputs("\n", f);
}

static void list_consts(Wrap *w, const BiConst *c)
{
    for (; c->name; c++)
        wrap_word(w, c->name);
}

void help_list(Interp *I, FILE *f)
{
    fputs("help(name) or :help name shows a builtin (its signature, doc line and reference),\n"
          "a constant, a keyword or a REPL command. The topics:\n\nKeywords:\n   ",
          f);
    Wrap w = {f, 3, 3};
    for (int i = 0; help_keywords[i]; i++)
        wrap_word(&w, help_keywords[i]);
    fputs("\n\nREPL commands:\n", f);
    for (int i = 0; i < RC_COUNT; i++)
        list_command(f, &help_commands[i]);
    const Builtin *fns;
    const BiConst *consts, *extra;
    const char *title;
    for (int d = 0; (title = bi_domain(I, d, &fns, &consts, &extra)); d++) {
        fprintf(f, "\n%s:\n   ", title);
        w.col = 3;
        for (const Builtin *b = fns; b->name; b++)
            wrap_word(&w, b->name);
        if (consts[0].name || extra[0].name) {
            fputs("\n  constants:\n   ", f);
            w.col = 3;
            list_consts(&w, consts);
            list_consts(&w, extra);
        }
        fputs("\n", f);
    }
}

/* {====== The builtin ======} */

/* The name the argument stands for: a function value's own name
 * (help(f) after let f = sin is sin's help), else the name as written
 * (help(RED), help(x)), else a string's text; NULL otherwise. */
static const char *topic_name(BiArgs *a)
{
    const Ast *n = a->node[0];
    Value v = a->v[0];
    if (val_is(v, OBJ_BUILTIN))
        return ((ObjBuiltin *)v.as.obj)->bi->name;
    if (val_is(v, OBJ_FN))
        return AS_FN(v)->name;
    if (n && n->kind == AST_IDENT)
        return n->str;
    if (val_is(v, OBJ_STR))
        return AS_STR(v)->chars;
    return NULL;
}

Value bi_help(Interp *I, BiArgs *a)
{
    if (!a->given[0]) {
        help_list(I, I->out);
        return val_nil();
    }
    const char *name = topic_name(a);
    if (!name)
        bi_arg_error(I, a, 0, "a name expected, as in help(circle) or help(\"for\"), got %s",
                     val_type_name(a->v[0]));
    if (!help_name(I, I->out, name))
        bi_error(I, "no builtin, constant, keyword or command is called '%s' (help() lists "
                 "them all)", name);
    return val_nil();
}
