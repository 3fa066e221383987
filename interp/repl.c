/* repl: the interactive prompt. Each complete statement runs at once; an
 * incomplete one (an open block, a trailing operator) reads continuation
 * lines; errors are printed and the session goes on. After each statement
 * that changed the picture, the picture is shown (view.h: in the terminal,
 * a --preview file, the window); frames of a timeline play.
 *
 * The session keeps the statements that ran without error. :undo builds a
 * fresh interpreter and runs all of them but the last again (their output
 * hidden), which takes back the last one's drawing, variables, layers and
 * scene exactly; :save-script writes them as a script. Lines starting with
 * ':' are commands (help.h lists them); help(NAME) and a bare builtin name
 * are answered without running anything. Line editing, history (kept in
 * ~/.gfxlab_history) and tab completion are in repl_edit.c. */
#include "cli.h"

#include "core/confine.h"
#include "diag.h"
#include "help.h"
#include "repl_edit.h"
#include "view.h"

#include <ctype.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GFX_VERSION
#define GFX_VERSION "0.0"
#endif

/* A statement (or a loaded file) that ran without error. */
typedef struct Entry {
    char *name;     /* "<repl>" or the loaded file's path */
    char *text;     /* its source, ending in a newline */
    size_t len;
    char *dir;      /* the folder load() resolves against while it runs */
} Entry;

typedef struct Repl {
    Interp **pI;        /* the caller's interpreter (replaced by :reset and :undo) */
    const Options *o;
    View view;
    Entry *acc;         /* the accepted statements, in order */
    int nacc, cap;
    bool failed;        /* the last statement raised after it may have changed things */
    bool leftovers;     /* a statement raised since the last rebuild */
    bool told;          /* the --preview file was announced */
    bool quit;
} Repl;

/* {====== Running code ======} */

/* Ctrl-C while code runs stops that code, not the session: the handler
 * raises a flag that the runtime's work hook reads at its next check of the
 * limits (a few thousand steps, or a row of pixels, later). */
static volatile sig_atomic_t interrupt_flag;

static void on_interrupt(int sig)
{
    (void)sig;
    interrupt_flag = 1;
}

static int interrupt_tick(void *ud, uint64_t work)
{
    (void)work;
    if (!interrupt_flag)
        return 0;
    RsCtx *rs = ud;
    snprintf(rs->err, sizeof rs->err, "interrupted (Ctrl-C)");
    return RS_TICK_REASON;
}

/* Every run of code goes through here: typed, loaded or replayed. */
static int repl_exec(Interp *I, const char *name, const char *text, size_t len)
{
    interp_new_budget(I); /* a limit reached by one statement does not end the next */
    struct sigaction sa, old;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    interrupt_flag = 0;
    RsTickFn old_tick = I->rs.tick;
    void *old_ud = I->rs.tick_ud;
    I->rs.tick = interrupt_tick;
    I->rs.tick_ud = &I->rs;
    sigaction(SIGINT, &sa, &old);
    int rc = interp_run(I, name, text, len, true);
    sigaction(SIGINT, &old, NULL);
    if (interrupt_flag && isatty(STDIN_FILENO))
        fputc('\n', stderr); /* after the terminal's ^C */
    I->rs.tick = old_tick;
    I->rs.tick_ud = old_ud;
    return rc;
}

static bool accept(Repl *R, const char *name, const char *text, size_t len, const char *dir)
{
    if (R->nacc == R->cap) {
        int ncap = R->cap ? R->cap * 2 : 32;
        Entry *na = realloc(R->acc, sizeof *na * (size_t)ncap);
        if (!na)
            return false;
        R->acc = na;
        R->cap = ncap;
    }
    Entry *e = &R->acc[R->nacc];
    e->name = strdup(name);
    e->text = strndup(text, len);
    e->dir = strdup(dir);
    e->len = len;
    if (!e->name || !e->text || !e->dir) {
        free(e->name), free(e->text), free(e->dir);
        return false;
    }
    R->nacc++;
    return true;
}

static void drop_entries(Repl *R, int from)
{
    while (R->nacc > from) {
        Entry *e = &R->acc[--R->nacc];
        free(e->name), free(e->text), free(e->dir);
    }
}

/* Show what changed since mark. */
static void show(Repl *R, const ViewMark *mark)
{
    fflush(stdout);
    if (view_changed(&R->view, *R->pI, mark) && R->view.file && !R->told && !R->o->quiet) {
        fprintf(stderr, "(the picture is written to %s after every change)\n", R->view.file);
        R->told = true;
    }
}

/* Run code as a statement of the session: record it if it ran. */
static void run_statement(Repl *R, const char *name, const char *text, size_t len,
                          const char *dir, bool record)
{
    Interp *I = *R->pI;
    ViewMark mark = view_mark(I);
    char *saved_dir = I->script_dir;
    I->script_dir = strdup(dir);
    if (!I->script_dir)
        I->script_dir = saved_dir, saved_dir = NULL;
    int rc = repl_exec(I, name, text, len);
    fflush(I->out);
    if (saved_dir) {
        free(I->script_dir);
        I->script_dir = saved_dir;
    }
    if (rc)
        diag_print(stderr, &I->err);
    if (rc == 0 && record && !accept(R, name, text, len, dir))
        diag_plain(stderr, "out of memory: this statement will be missing from :undo and "
                   ":save-script");
    R->failed = rc != 0 && rc != EXIT_SYNTAX;
    R->leftovers = R->leftovers || R->failed;
    show(R, &mark);
}

/* A fresh interpreter that has run the first n accepted statements again,
 * with their output hidden; it replaces the session's. */
static void rebuild(Repl *R, int n)
{
    Interp *J = interp_new(&R->o->lim);
    if (!J || cli_setup(J, R->o) != 0) {
        interp_free(J);
        diag_plain(stderr, "cannot start afresh: out of memory");
        return;
    }
    FILE *quiet = fopen("/dev/null", "w");
    J->out = quiet ? quiet : stdout;
    for (int i = 0; i < n; i++) {
        free(J->script_dir);
        J->script_dir = strdup(R->acc[i].dir);
        if (repl_exec(J, R->acc[i].name, R->acc[i].text, R->acc[i].len) != 0) {
            fprintf(stderr, "gfxlab: statement %d of the session failed when run again:\n",
                    i + 1);
            diag_print(stderr, &J->err);
            n = i;
        }
    }
    free(J->script_dir);
    J->script_dir = strdup((*R->pI)->script_dir);
    fflush(J->out);
    J->out = stdout;
    if (quiet)
        fclose(quiet);
    drop_entries(R, n);
    interp_free(*R->pI);
    *R->pI = J;
}

/* {====== Commands ======} */

/* The argument after a command: the rest of the line, trimmed. */
static char *arg_of(char *line)
{
    char *p = line + strcspn(line, " \t");
    while (*p == ' ' || *p == '\t')
        p++;
    char *end = p + strlen(p);
    while (end > p && isspace((unsigned char)end[-1]))
        *--end = 0;
    return p;
}

static void cmd_undo(Repl *R)
{
    if (!R->failed && R->nacc == 0) {
        printf("nothing to undo\n");
        return;
    }
    int keep = R->failed ? R->nacc : R->nacc - 1;
    if (R->failed)
        printf("undone: what the failed statement left\n");
    else
        printf("undone: %.*s%s\n", (int)strcspn(R->acc[keep].text, "\n"), R->acc[keep].text,
               R->leftovers ? " (and what a failed statement before it left)" : "");
    bool had_canvas = (*R->pI)->doc != NULL;
    rebuild(R, keep);
    R->failed = R->leftovers = false;
    ViewMark mark = view_mark(*R->pI);
    if (!(*R->pI)->doc && had_canvas) {
        view_forget(&R->view);
        printf("(the canvas is empty now)\n");
    }
    show(R, &mark);
}

static void cmd_reset(Repl *R)
{
    drop_entries(R, 0);
    R->failed = R->leftovers = false;
    rebuild(R, 0);
    view_forget(&R->view);
    printf("a fresh start: a new canvas, no variables\n");
}

/* A string literal for path (quotes and backslashes escaped). */
static void quoted(const char *path, char *buf, size_t cap)
{
    size_t n = 0;
    buf[n++] = '"';
    for (const char *p = path; *p && n + 3 < cap; p++) {
        if (*p == '"' || *p == '\\')
            buf[n++] = '\\';
        buf[n++] = *p;
    }
    buf[n++] = '"';
    buf[n] = 0;
}

static void cmd_save(Repl *R, const char *file)
{
    Interp *I = *R->pI;
    if (!*file) {
        printf("usage: :save FILE.png (or FILE.gif for the frames)\n");
        return;
    }
    if (!interp_doc_peek(I)) {
        printf("nothing to save: nothing has been drawn yet\n");
        return;
    }
    char code[4200], lit[4100];
    quoted(file, lit, sizeof lit);
    snprintf(code, sizeof code, "save(%s)\n", lit);
    if (repl_exec(I, "<:save>", code, strlen(code)) != 0) {
        diag_print(stderr, &I->err);
        return;
    }
    char full[4400];
    cli_out_path(I, file, full, sizeof full);
    printf("wrote %s\n", full);
}

static bool write_script(Repl *R, FILE *f)
{
    fprintf(f, "// gfxlab session: %d statement%s, written by :save-script\n", R->nacc,
            R->nacc == 1 ? "" : "s");
    for (int i = 0; i < R->nacc; i++) {
        const Entry *e = &R->acc[i];
        if (strcmp(e->name, "<repl>") != 0)
            fprintf(f, "// from :load %s\n", e->name);
        fwrite(e->text, 1, e->len, f);
        if (e->len && e->text[e->len - 1] != '\n')
            fputc('\n', f);
    }
    return !ferror(f);
}

static void cmd_save_script(Repl *R, const char *file)
{
    if (!*file) {
        printf("usage: :save-script FILE.gfx\n");
        return;
    }
    char full[4400];
    cli_out_path(*R->pI, file, full, sizeof full);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    ctx.files = (*R->pI)->files; /* into the output folder, as save() writes */
    char *tmp;
    FILE *f = rs_atomic_open(&ctx, file, &tmp);
    if (!f || rs_atomic_close(&ctx, f, tmp, file, write_script(R, f)) != RS_OK) {
        diag_plain(stderr, "%s", ctx.err);
        return;
    }
    printf("wrote %s (%d statement%s)\n", full, R->nacc, R->nacc == 1 ? "" : "s");
}

static void cmd_load(Repl *R, const char *file)
{
    if (!*file) {
        printf("usage: :load FILE.gfx\n");
        return;
    }
    FILE *f = fopen(file, "rb");
    if (!f) {
        diag_plain(stderr, "cannot open '%s': %s", file, strerror(errno));
        return;
    }
    char *text = NULL;
    size_t cap = 0;
    ssize_t n = getdelim(&text, &cap, 0, f);
    fclose(f);
    if (n < 0) {
        free(text);
        diag_plain(stderr, "cannot read '%s'", file);
        return;
    }
    const char *slash = strrchr(file, '/');
    char *dir = slash ? strndup(file, (size_t)(slash - file + (slash == file))) : strdup("");
    if (dir)
        run_statement(R, file, text, (size_t)n, dir, true);
    free(dir);
    free(text);
}

static void cmd_size(Repl *R, char *args)
{
    Interp *I = *R->pI;
    if (!*args) {
        const PvTerm *t = &R->view.term;
        int w, h;
        interp_doc_size(I, &w, &h);
        printf("canvas %dx%d; pictures in the terminal: %s (%s), %dx%d cells\n", w, h,
               pv_proto_name(t->proto), t->how, t->cols, t->rows);
        return;
    }
    char *end;
    long w = strtol(args, &end, 10), h = strtol(end, &end, 10);
    while (isspace((unsigned char)*end))
        end++;
    if (*end || w <= 0 || h <= 0) {
        printf("usage: :size W H (two whole numbers, as in :size 320 200)\n");
        return;
    }
    char code[64];
    snprintf(code, sizeof code, "canvas(%ld, %ld)\n", w, h);
    run_statement(R, "<repl>", code, strlen(code), (*R->pI)->script_dir, true);
}

static void cmd_window(Repl *R)
{
    char err[300];
    bool was_open = view_window_open(&R->view);
    if (!view_window(&R->view, true, err, sizeof err))
        diag_plain(stderr, "%s", err);
    else
        printf(was_open ? "the window is closed\n" : "the picture is in a window\n");
}

static void cmd_help(Repl *R, const char *name)
{
    if (!*name)
        help_list(*R->pI, stdout);
    else if (!help_name(*R->pI, stdout, name))
        help_unknown(*R->pI, stdout, name);
}

/* A line starting with ':'. */
static void command(Repl *R, char *line)
{
    char name[32];
    snprintf(name, sizeof name, "%.*s", (int)strcspn(line, " \t"), line);
    char *args = arg_of(line);
    int c = help_find_command(name);
    if (c == -2) {
        printf("ambiguous command '%s':", name);
        for (int i = 0; i < RC_COUNT; i++)
            if (strncmp(help_commands[i].name, name, strlen(name)) == 0)
                printf(" %s", help_commands[i].name);
        printf("\n");
        return;
    }
    switch (c) {
    case RC_HELP: cmd_help(R, args); break;
    case RC_RESET: cmd_reset(R); break;
    case RC_UNDO: cmd_undo(R); break;
    case RC_SAVE: cmd_save(R, args); break;
    case RC_SAVE_SCRIPT: cmd_save_script(R, args); break;
    case RC_LOAD: cmd_load(R, args); break;
    case RC_SIZE: cmd_size(R, args); break;
    case RC_WINDOW: cmd_window(R); break;
    case RC_QUIT: R->quit = true; break;
    default: printf("unknown command '%s' (:help lists the commands)\n", name); break;
    }
    fflush(stdout);
}

/* {====== Answers without running ======} */

/* The identifier that is all of text[0..len) (spaces around allowed), or
 * false. */
static bool only_word(const char *text, size_t len, char *word, size_t cap)
{
    size_t i = 0, n = 0;
    while (i < len && isspace((unsigned char)text[i]))
        i++;
    while (i < len && (isalnum((unsigned char)text[i]) || text[i] == '_') && n + 1 < cap)
        word[n++] = text[i++];
    word[n] = 0;
    while (i < len && isspace((unsigned char)text[i]))
        i++;
    return n > 0 && i == len && !isdigit((unsigned char)word[0]);
}

/* help(WORD) or help(): the topic (possibly ""), or false. */
static bool help_call(const char *text, size_t len, char *word, size_t cap)
{
    while (len && isspace((unsigned char)*text))
        text++, len--;
    while (len && isspace((unsigned char)text[len - 1]))
        len--;
    if (len < 6 || strncmp(text, "help", 4) != 0 || text[len - 1] != ')')
        return false;
    size_t i = 4;
    while (i < len && text[i] == ' ')
        i++;
    if (i >= len || text[i] != '(')
        return false;
    word[0] = 0;
    return len - 1 == i + 1 || only_word(text + i + 1, len - 2 - i, word, cap);
}

static bool defined_global(Interp *I, const char *name)
{
    for (int i = 0; i < I->nglobals; i++)
        if (strcmp(I->globals[i].name, name) == 0 && I->globals[i].value.type != VAL_UNDEF)
            return !val_is(I->globals[i].value, OBJ_BUILTIN);
    return false;
}

/* Answer help(WORD) and a bare builtin name; true if answered. */
static bool answer(Repl *R, const char *text, size_t len)
{
    Interp *I = *R->pI;
    char word[128];
    if (help_call(text, len, word, sizeof word)) {
        cmd_help(R, word);
        return true;
    }
    const Builtin *b;
    if (!only_word(text, len, word, sizeof word) || defined_global(I, word) ||
        !(b = bi_lookup(I, word)))
        return false;
    char sig[1024];
    help_signature(b, sig, sizeof sig);
    printf("%s\n  %s\n(help(%s) shows more)\n", sig, b->doc, word);
    return true;
}

/* {====== The loop ======} */

static void chunk(Repl *R, const char *text, size_t len)
{
    if (answer(R, text, len)) {
        fflush(stdout);
        return;
    }
    run_statement(R, "<repl>", text, len, (*R->pI)->script_dir, true);
}

static void start(Repl *R)
{
    const Options *o = R->o;
    bool term = !o->no_preview && !o->preview;
    view_init(&R->view, term, o->preview, "repl", o->out_dir ? o->out_dir : "");
    if (o->window)
        cmd_window(R);
    if (!o->quiet)
        printf("gfxlab %s - type statements; a bare expression prints its value; "
               ":help for help; Ctrl-D quits\n", GFX_VERSION);
}

/* Add a line to the statement being typed (buf, len); false when out of
 * memory. */
static bool gather(char **buf, size_t *len, const char *line)
{
    size_t n = strlen(line);
    char *nb = realloc(*buf, *len + n + 2);
    if (!nb)
        return false;
    memcpy(nb + *len, line, n);
    *len += n;
    nb[(*len)++] = '\n';
    nb[*len] = 0;
    *buf = nb;
    return true;
}

/* Read and run until the end of input or :quit. */
static void loop(Repl *R, ReplEdit *ed)
{
    char *buf = NULL;
    size_t len = 0;
    while (!R->quit) {
        edit_bind(ed, *R->pI);
        bool cancelled;
        char *line = edit_read(ed, len ? ".. " : "> ", &cancelled);
        if (!line)
            break;
        bool ok = true;
        if (cancelled)
            len = 0;
        else if (len == 0 && line[0] == ':')
            command(R, line);
        else if ((ok = gather(&buf, &len, line)) &&
                 interp_check_complete(*R->pI, buf, len) >= 0) { /* else: read more lines */
            chunk(R, buf, len);
            len = 0;
        }
        free(line);
        if (!ok)
            break;
    }
    free(buf);
}

int cli_repl(Interp **I, const Options *o)
{
    Repl R;
    memset(&R, 0, sizeof R);
    R.pI = I;
    R.o = o;
    start(&R);
    ReplEdit *ed = edit_open(*I);
    loop(&R, ed);
    edit_close(ed);
    drop_entries(&R, 0);
    free(R.acc);
    view_free(&R.view);
    if (!R.quit)
        putchar('\n'); /* end the last prompt's line */
    return EXIT_OK;
}
