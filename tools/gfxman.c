/* gfxman: the manual pages and the bash completion, made at build time
 * from what the programs themselves say: their --help text (the usage
 * table) and, for gfxlab, the builtin tables (--list-builtins --markdown,
 * which is also docs/builtins.md). Nothing it writes is committed.
 *
 *     gfxman man TEMPLATE OUT PROGRAM [builtins]
 *     gfxman bash TEMPLATE OUT GFXLAB GFXCC
 *
 * man: copies the roff TEMPLATE to OUT, replacing each line
 * `.\" gfxman: PART` with PART made from PROGRAM --help: synopsis (the
 * usage lines), text (the paragraphs between usage and options), options
 * (every option, under the help's own headings), exit (the exit-status
 * paragraph), notes (the paragraphs after it), subcommands (for each
 * usage line "PROGRAM SUB ...", what PROGRAM SUB --help says, read the
 * same way); with "builtins", also builtins (every builtin function and
 * constant).
 * bash: copies the bash TEMPLATE to OUT, replacing the line
 * `# gfxman: words` with the words to complete: the options of both
 * programs (and of gfxlab's subcommands), which of them take a folder, a
 * file or code, the subcommands, and the builtin names.
 */
#include <ctype.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* {====== Reading a program's output ======} */

typedef struct Text {
    char **lines;
    int n, cap;
} Text;

static void *xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n);
    if (!q) {
        fprintf(stderr, "gfxman: out of memory\n");
        exit(1);
    }
    return q;
}

static void text_add(Text *t, const char *line)
{
    if (t->n == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 256;
        t->lines = xrealloc(t->lines, sizeof *t->lines * (size_t)t->cap);
    }
    size_t len = strlen(line);
    t->lines[t->n] = xrealloc(NULL, len + 1);
    memcpy(t->lines[t->n], line, len + 1);
    t->n++;
}

static void text_free(Text *t)
{
    for (int i = 0; i < t->n; i++)
        free(t->lines[i]);
    free(t->lines);
    memset(t, 0, sizeof *t);
}

/* The lines PROGRAM ARGS prints, without their newlines. With required,
 * a program that fails stops gfxman; otherwise its text is empty. */
static Text run(const char *program, const char *args, bool required)
{
    Text t = {0};
    char cmd[8192], line[8192];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>/dev/null", program, args);
    FILE *p = popen(cmd, "r");
    if (!p) {
        fprintf(stderr, "gfxman: cannot run %s\n", program);
        exit(1);
    }
    while (fgets(line, sizeof line, p)) {
        line[strcspn(line, "\n")] = 0;
        text_add(&t, line);
    }
    int rc = pclose(p);
    if (rc != 0 && required) {
        fprintf(stderr, "gfxman: '%s %s' failed\n", program, args);
        exit(1);
    }
    if (rc != 0)
        text_free(&t);
    return t;
}

static int indent_of(const char *s)
{
    int k = 0;
    while (s[k] == ' ')
        k++;
    return k;
}

static bool starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

static bool is_blank(const char *s)
{
    return s[indent_of(s)] == 0;
}

/* {====== The help text, parsed ======} */

/* "  -o, --out DIR       write output files" is an option line: the term,
 * then two spaces or more, then its description (continued on lines
 * indented further). A line with no such gap is a term alone. */
typedef struct Item {
    char term[512];
    char desc[4096];
    char heading[256]; /* the help's heading above it ("options"), or "" */
} Item;

typedef struct Help {
    Text usage;     /* "gfxlab [options] FILE      run a script" */
    Text intro;     /* lines between the usage and the options */
    Item items[256];
    int nitems;
    Text exit;      /* the exit-status paragraph */
    Text notes;     /* what follows it */
} Help;

static void append(char *buf, size_t cap, const char *s)
{
    size_t n = strlen(buf);
    snprintf(buf + n, cap - n, "%s%s", n ? " " : "", s);
}

static bool is_heading(const char *s)
{
    size_t n = strlen(s);
    return n > 1 && s[0] != ' ' && s[n - 1] == ':' && !strchr(s, '.');
}

/* Split an option line at its first gap of two spaces or more. */
static void parse_item(Item *it, const char *line, const char *heading)
{
    const char *s = line + indent_of(line);
    const char *gap = strstr(s, "  ");
    memset(it, 0, sizeof *it);
    snprintf(it->heading, sizeof it->heading, "%s", heading);
    if (!gap) {
        snprintf(it->term, sizeof it->term, "%s", s);
        return;
    }
    snprintf(it->term, sizeof it->term, "%.*s", (int)(gap - s), s);
    append(it->desc, sizeof it->desc, gap + indent_of(gap));
}

/* Usage lines begin "usage: PROG" and go on indented to PROG's column. */
static int parse_usage(Help *h, const Text *t, int i)
{
    if (i >= t->n || !starts_with(t->lines[i], "usage: "))
        return i;
    text_add(&h->usage, t->lines[i] + 7);
    for (i++; i < t->n && indent_of(t->lines[i]) == 7; i++)
        text_add(&h->usage, t->lines[i] + 7);
    return i;
}


static bool is_exit_line(const char *s)
{
    return starts_with(s, "exit status:") || starts_with(s, "Exit status:");
}

/* The exit-status paragraph ends with the line that ends a sentence. */
static void parse_tail(Help *h, const Text *t, int i)
{
    bool in_exit = true;
    for (; i < t->n; i++) {
        const char *s = t->lines[i];
        if (is_blank(s))
            continue;
        if (in_exit && is_exit_line(s)) {
            s += strlen("exit status:");
            s += indent_of(s);
        }
        text_add(in_exit ? &h->exit : &h->notes, s);
        size_t n = strlen(s);
        if (in_exit && n && s[n - 1] == '.')
            in_exit = false;
    }
}

/* A help text, parsed into a new Help (large: on the heap). */
static Help *parse_help(const Text *t)
{
    Help *h = xrealloc(NULL, sizeof *h);
    memset(h, 0, sizeof *h);
    char heading[256] = "";
    int i = parse_usage(h, t, 0);
    for (; i < t->n; i++) {
        const char *s = t->lines[i];
        int ind = indent_of(s);
        if (is_exit_line(s)) {
            parse_tail(h, t, i);
            break;
        }
        if (is_blank(s))
            continue;
        if (is_heading(s)) {
            snprintf(heading, sizeof heading, "%.*s", (int)strlen(s) - 1, s);
        } else if (ind >= 2 && ind < 6 && h->nitems < 256) {
            parse_item(&h->items[h->nitems++], s, heading);
        } else if (ind >= 6 && h->nitems) {
            Item *it = &h->items[h->nitems - 1];
            append(it->desc, sizeof it->desc, s + ind);
        } else if (ind == 0 && h->nitems == 0) {
            text_add(&h->intro, s);
        }
    }
    return h;
}

/* Subcommands: the usage lines whose first word after the program is a
 * lowercase word ("gfxlab compare A B"). */
static int subcommands(const Help *h, char names[][64], int cap)
{
    int n = 0;
    for (int i = 0; i < h->usage.n && n < cap; i++) {
        char cmd[1024], prog[64], word[64];
        const char *u = h->usage.lines[i], *gap = strstr(u, "  ");
        snprintf(cmd, sizeof cmd, "%.*s", gap ? (int)(gap - u) : (int)strlen(u), u);
        if (sscanf(cmd, "%63s %63s", prog, word) == 2 &&
            islower((unsigned char)word[0]) && strcmp(word, "options") != 0)
            snprintf(names[n++], 64, "%s", word);
    }
    return n;
}

/* The TEMPLATE to read and the OUT to write, or a message and false. */
static bool open_both(const char *template, const char *out, FILE **in, FILE **f)
{
    *in = fopen(template, "r");
    *f = fopen(out, "w");
    if (*in && *f)
        return true;
    fprintf(stderr, "gfxman: cannot open %s or %s\n", template, out);
    return false;
}

static void help_free(Help *h)
{
    text_free(&h->usage);
    text_free(&h->intro);
    text_free(&h->exit);
    text_free(&h->notes);
    free(h);
}

/* {====== roff ======} */

/* Text as roff: backslashes and hyphens escaped, `code` in bold. */
static void roff_text(FILE *f, const char *s)
{
    bool code = false;
    for (; *s; s++) {
        if (*s == '\\')
            fputs("\\e", f);
        else if (*s == '-')
            fputs("\\-", f);
        else if (*s == '`') {
            fputs(code ? "\\fR" : "\\fB", f);
            code = !code;
        } else
            fputc(*s, f);
    }
    if (code)
        fputs("\\fR", f);
}

/* A line of running text: a leading '.' or '\'' would be a request. */
static void roff_line(FILE *f, const char *s)
{
    if (*s == '.' || *s == '\'')
        fputs("\\&", f);
    roff_text(f, s);
    fputc('\n', f);
}

static void roff_font(FILE *f, const char *font, const char *s, size_t n)
{
    fprintf(f, "\\f%s", font);
    for (size_t i = 0; i < n; i++) {
        char c[2] = {s[i], 0};
        roff_text(f, c);
    }
    fputs("\\fR", f);
}

/* A word of a synopsis or an option term: options bold, placeholders
 * (FILE, DIR, "a b ESC", options) italic, the punctuation around them
 * roman. first_word: a lowercase word here is a subcommand (bold). */
static void roff_word(FILE *f, const char *w, size_t n, bool first_word)
{
    size_t a = 0, b = n;
    while (a < b && strchr("[]|,.", w[a]) && !(w[a] == '.' && a + 2 < b && w[a + 1] == '.'))
        a++;
    while (b > a && strchr("[],", w[b - 1]))
        b--;
    for (size_t i = 0; i < a; i++)
        roff_text(f, (char[2]){w[i], 0});
    if (b > a) {
        bool option = w[a] == '-';
        bool sub = first_word && islower((unsigned char)w[a]) && strcmp("options", w + a) != 0;
        roff_font(f, option || sub ? "B" : "I", w + a, b - a);
    }
    for (size_t i = b; i < n; i++)
        roff_text(f, (char[2]){w[i], 0});
}

/* A sequence of words, each through roff_word (quoted strings whole). */
static void roff_words(FILE *f, const char *s, bool subcommand_first)
{
    bool first = subcommand_first;
    while (*s) {
        if (*s == ' ') {
            fputc(' ', f);
            s++;
            continue;
        }
        size_t n = 0;
        if (*s == '"') {
            const char *q = strchr(s + 1, '"');
            n = q ? (size_t)(q - s) + 1 : strlen(s);
        } else {
            while (s[n] && s[n] != ' ')
                n++;
        }
        roff_word(f, s, n, first);
        first = false;
        s += n;
    }
}

static void man_synopsis(FILE *f, const Help *h)
{
    for (int i = 0; i < h->usage.n; i++) {
        const char *u = h->usage.lines[i];
        const char *gap = strstr(u, "  ");
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "%.*s", gap ? (int)(gap - u) : (int)strlen(u), u);
        const char *sp = strchr(cmd, ' ');
        fputs(i ? ".br\n" : "", f);
        fprintf(f, "\\fB%.*s\\fR", sp ? (int)(sp - cmd) : (int)strlen(cmd), cmd);
        if (sp)
            roff_words(f, sp, true);
        fputc('\n', f);
    }
}

static void man_paragraphs(FILE *f, const Text *t)
{
    for (int i = 0; i < t->n; i++)
        roff_line(f, t->lines[i]);
}

/* The usage lines' descriptions, one tagged paragraph each. */
static void man_text(FILE *f, const Help *h)
{
    for (int i = 0; i < h->usage.n; i++) {
        const char *u = h->usage.lines[i];
        const char *gap = strstr(u, "  ");
        if (!gap)
            continue;
        fprintf(f, ".TP\n");
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "%.*s", (int)(gap - u), u);
        const char *sp = strchr(cmd, ' ');
        fprintf(f, "\\fB%.*s\\fR", sp ? (int)(sp - cmd) : (int)strlen(cmd), cmd);
        if (sp)
            roff_words(f, sp, true);
        fputc('\n', f);
        roff_line(f, gap + indent_of(gap));
    }
    if (h->intro.n) {
        fputs(".PP\n", f);
        man_paragraphs(f, &h->intro);
    }
}

static void man_options(FILE *f, const Help *h)
{
    const char *heading = NULL;
    for (int i = 0; i < h->nitems; i++) {
        const Item *it = &h->items[i];
        if (it->heading[0] && (!heading || strcmp(heading, it->heading) != 0)) {
            heading = it->heading;
            fputs(".SS ", f);
            fputc(toupper((unsigned char)heading[0]), f);
            roff_text(f, heading + 1);
            fputc('\n', f);
        }
        fputs(".TP\n", f);
        roff_words(f, it->term, false);
        fputc('\n', f);
        if (it->desc[0])
            roff_line(f, it->desc);
    }
}

/* "- `circle(x:int, y:int, r:int)` — Circle outline." */
static void man_builtin(FILE *f, const char *s)
{
    const char *open = strchr(s, '('), *close = strstr(s, ")` ");
    const char *dash = strstr(s, "` — ");
    if (!open || !close || !dash || open > close) {
        roff_line(f, s);
        return;
    }
    fputs(".TP\n\\fB", f);
    for (const char *c = s + 3; c < open; c++)
        roff_text(f, (char[2]){*c, 0});
    fputs("\\fR(\\fI", f);
    for (const char *c = open + 1; c < close; c++)
        roff_text(f, (char[2]){*c, 0});
    fputs("\\fR)\n", f);
    roff_line(f, dash + strlen("` — "));
}

/* docs/builtins.md as roff: each domain a subsection, each builtin a
 * tagged paragraph, each group of constants a paragraph. */
static void man_builtins(FILE *f, const Text *md)
{
    for (int i = 0; i < md->n; i++) {
        const char *s = md->lines[i];
        if (is_blank(s) || starts_with(s, "# ") || starts_with(s, "Generated by"))
            continue;
        if (starts_with(s, "## ")) {
            fputs(".SS ", f);
            roff_line(f, s + 3);
        } else if (starts_with(s, "### ")) {
            fputs(".PP\n\\fI", f);
            roff_text(f, s + 4);
            fputs("\\fR\n", f);
        } else if (starts_with(s, "- `")) {
            man_builtin(f, s);
        } else {
            fputs(".PP\n", f);
            roff_line(f, s);
        }
    }
}

/* The file name of a program path ("build/gfxlab" -> "gfxlab"). */
static const char *program_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* Each subcommand of the usage table ("gfxlab compare A B") with what its
 * own --help says (PROGRAM SUB --help, the same shape as --help): its
 * usage lines and every option. Nothing when there are none. */
static void man_subcommands(FILE *f, const char *program, const Help *h)
{
    char subs[16][64];
    int nsub = subcommands(h, subs, 16);
    if (nsub)
        fputs(".SH SUBCOMMANDS\n", f);
    for (int i = 0; i < nsub; i++) {
        char args[256];
        snprintf(args, sizeof args, "%.63s --help", subs[i]);
        Text st = run(program, args, false);
        Help *sh = parse_help(&st);
        fprintf(f, ".SS \"%s %s\"\n", program_name(program), subs[i]);
        if (sh->usage.n) {
            fputs(".nf\n", f);
            man_synopsis(f, sh);
            fputs(".fi\n", f);
        }
        if (sh->intro.n) {
            fputs(".PP\n", f);
            man_paragraphs(f, &sh->intro);
        }
        for (int k = 0; k < sh->nitems; k++) {
            fputs(".TP\n", f);
            roff_words(f, sh->items[k].term, false);
            fputc('\n', f);
            if (sh->items[k].desc[0])
                roff_line(f, sh->items[k].desc);
        }
        if (sh->exit.n) {
            fputs(".PP\nExit status: ", f);
            man_paragraphs(f, &sh->exit);
        }
        help_free(sh);
        text_free(&st);
    }
}

static int make_man(const char *template, const char *out, const char *program, bool builtins)
{
    Text help = run(program, "--help", true);
    Help *hp = parse_help(&help);
    const Help *h = hp;
    Text md = {0};
    if (builtins)
        md = run(program, "--list-builtins --markdown", true);
    FILE *in, *f;
    if (!open_both(template, out, &in, &f))
        return 1;
    char line[4096];
    int rc = 0;
    while (fgets(line, sizeof line, in)) {
        char part[64] = "";
        if (sscanf(line, ".\\\" gfxman: %63s", part) != 1) {
            fputs(line, f);
            continue;
        }
        if (strcmp(part, "synopsis") == 0)
            man_synopsis(f, h);
        else if (strcmp(part, "text") == 0)
            man_text(f, h);
        else if (strcmp(part, "options") == 0)
            man_options(f, h);
        else if (strcmp(part, "subcommands") == 0)
            man_subcommands(f, program, h);
        else if (strcmp(part, "exit") == 0)
            man_paragraphs(f, &h->exit);
        else if (strcmp(part, "notes") == 0)
            man_paragraphs(f, &h->notes);
        else if (strcmp(part, "builtins") == 0)
            man_builtins(f, &md);
        else {
            fprintf(stderr, "gfxman: %s: unknown part '%s'\n", template, part);
            rc = 1;
            break;
        }
    }
    fclose(in);
    if (fclose(f) != 0)
        rc = 1;
    help_free(hp);
    text_free(&help);
    text_free(&md);
    return rc;
}

/* {====== bash completion ======} */

/* The options of one help text as bash words: "--out" and "-o", and into
 * args "[--out]=DIR" for those that take a value. */
static void bash_options(FILE *f, const char *var, const char *argvar, const Help *h)
{
    fprintf(f, "%s=(", var);
    for (int i = 0; i < h->nitems; i++) {
        char term[512];
        snprintf(term, sizeof term, "%s", h->items[i].term);
        for (char *w = strtok(term, ", "); w; w = strtok(NULL, ", "))
            if (w[0] == '-' && w[1])
                fprintf(f, " '%s'", w);
    }
    fprintf(f, ")\ndeclare -gA %s=(", argvar);
    for (int i = 0; i < h->nitems; i++) {
        char term[512];
        snprintf(term, sizeof term, "%s", h->items[i].term);
        /* "-o, --out DIR": DIR is the argument of -o and --out alike */
        char *opts[8], *save;
        int nopts = 0;
        for (char *w = strtok_r(term, ", ", &save); w; w = strtok_r(NULL, ", ", &save)) {
            if (w[0] == '-' && nopts < 8) {
                opts[nopts++] = w;
                continue;
            }
            for (int k = 0; k < nopts; k++)
                fprintf(f, " [%s]='%s'", opts[k], w[0] == '"' ? "KEYS" : w);
            break;
        }
    }
    fputs(")\n", f);
}

/* Every builtin function and constant named in docs/builtins.md. */
static void bash_builtins(FILE *f, const Text *md)
{
    fputs("_gfxlab_builtins=(", f);
    for (int i = 0; i < md->n; i++) {
        const char *s = md->lines[i];
        if (starts_with(s, "- `")) {
            fprintf(f, " %.*s", (int)strcspn(s + 3, "(`"), s + 3);
            continue;
        }
        if (starts_with(s, "#") || starts_with(s, "Generated") || starts_with(s, "Signatures"))
            continue;
        for (const char *q = strchr(s, '`'); q; q = strchr(q, '`')) {
            const char *end = strchr(q + 1, '`');
            if (!end)
                break;
            fprintf(f, " %.*s", (int)(end - q - 1), q + 1);
            q = end + 1;
        }
    }
    fputs(")\n", f);
}

static void bash_words(FILE *f, const char *gfxlab, const char *gfxcc)
{
    Text lt = run(gfxlab, "--help", true), ct = run(gfxcc, "--help", true);
    Text md = run(gfxlab, "--list-builtins --markdown", true);
    Help *lh = parse_help(&lt), *ch = parse_help(&ct);
    bash_options(f, "_gfxlab_opts", "_gfxlab_args", lh);
    bash_options(f, "_gfxcc_opts", "_gfxcc_args", ch);
    char subs[16][64];
    int nsub = subcommands(lh, subs, 16);
    fputs("_gfxlab_subcommands=(", f);
    for (int i = 0; i < nsub; i++)
        fprintf(f, " %s", subs[i]);
    fputs(")\n", f);
    for (int i = 0; i < nsub; i++) {
        char args[256], var[256], argvar[256];
        snprintf(args, sizeof args, "%.63s --help", subs[i]);
        Text st = run(gfxlab, args, false);
        snprintf(var, sizeof var, "_gfxlab_%.63s_opts", subs[i]);
        snprintf(argvar, sizeof argvar, "_gfxlab_%.63s_args", subs[i]);
        Help *sh = parse_help(&st);
        bash_options(f, var, argvar, sh);
        help_free(sh);
        text_free(&st);
    }
    bash_builtins(f, &md);
    help_free(lh);
    help_free(ch);
    text_free(&lt);
    text_free(&ct);
    text_free(&md);
}

static int make_bash(const char *template, const char *out, const char *gfxlab, const char *gfxcc)
{
    FILE *in, *f;
    if (!open_both(template, out, &in, &f))
        return 1;
    char line[4096];
    while (fgets(line, sizeof line, in)) {
        if (starts_with(line, "# gfxman: words"))
            bash_words(f, gfxlab, gfxcc);
        else
            fputs(line, f);
    }
    fclose(in);
    return fclose(f) == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc >= 5 && strcmp(argv[1], "man") == 0)
        return make_man(argv[2], argv[3], argv[4], argc > 5 && !strcmp(argv[5], "builtins"));
    if (argc == 6 && strcmp(argv[1], "bash") == 0)
        return make_bash(argv[2], argv[3], argv[4], argv[5]);
    fprintf(stderr, "usage: gfxman man TEMPLATE OUT PROGRAM [builtins]\n"
                    "       gfxman bash TEMPLATE OUT GFXLAB GFXCC\n");
    return 64;
}
