/* repl_edit: line editing, history and completion for the REPL (see
 * repl_edit.h). */
#include "repl_edit.h"

#include "help.h"

#include <ctype.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef GFX_HAVE_EDITLINE
#include <editline/readline.h>
#endif

struct ReplEdit {
    Interp *I;
    bool tty;               /* editing a terminal's lines */
    char history[4200];     /* the history file, "" for none */
    char **cands;           /* completion candidates for the word being completed */
    int ncands, capcands, next;
};

/* Plain reading: a line of standard input. */
static char *plain_line(const char *prompt)
{
    fputs(prompt, stdout);
    fflush(stdout);
    char *line = NULL;
    size_t cap = 0;
    ssize_t n = getline(&line, &cap, stdin);
    if (n < 0) {
        free(line);
        return NULL;
    }
    if (n && line[n - 1] == '\n')
        line[n - 1] = 0;
    return line;
}

#ifdef GFX_HAVE_EDITLINE

/* The readline interface passes no user data to its completion hooks, so
 * the session being completed is found here (set only while a line is
 * read). */
static ReplEdit *completing;

static void add_cand(ReplEdit *e, const char *text, const char *name, const char *suffix)
{
    size_t n = strlen(text);
    if (strncmp(name, text, n) != 0)
        return;
    char full[160];
    snprintf(full, sizeof full, "%s%s", name, suffix);
    for (int i = 0; i < e->ncands; i++)
        if (strcmp(e->cands[i], full) == 0)
            return;
    if (e->ncands == e->capcands) {
        int ncap = e->capcands ? e->capcands * 2 : 64;
        char **nc = realloc(e->cands, sizeof *nc * (size_t)ncap);
        if (!nc)
            return;
        e->cands = nc;
        e->capcands = ncap;
    }
    if ((e->cands[e->ncands] = strdup(full)))
        e->ncands++;
}

static void clear_cands(ReplEdit *e)
{
    for (int i = 0; i < e->ncands; i++)
        free(e->cands[i]);
    e->ncands = e->next = 0;
}

/* The name of the call whose argument list the cursor is in (before
 * start), into name; false if none. */
static bool open_call(const char *line, int start, char *name, size_t cap)
{
    int depth = 0;
    for (int i = start - 1; i >= 0; i--) {
        if (line[i] == ')' || line[i] == ']')
            depth++;
        else if ((line[i] == '(' || line[i] == '[') && depth > 0)
            depth--;
        else if (line[i] == '(') {
            int end = i;
            while (end > 0 && line[end - 1] == ' ')
                end--;
            int b = end;
            while (b > 0 && (isalnum((unsigned char)line[b - 1]) || line[b - 1] == '_'))
                b--;
            if (b == end || (size_t)(end - b) >= cap)
                return false;
            snprintf(name, cap, "%.*s", end - b, line + b);
            return true;
        }
    }
    return false;
}

/* The named arguments of the call being typed. */
static void add_params(ReplEdit *e, const char *text, int start)
{
    char callee[64];
    if (!open_call(rl_line_buffer, start, callee, sizeof callee))
        return;
    for (int i = 0; i < e->I->nglobals; i++) {
        Value v = e->I->globals[i].value;
        if (strcmp(e->I->globals[i].name, callee) == 0 && val_is(v, OBJ_FN)) {
            const Ast *d = AS_FN(v)->decl;
            for (int k = 0; k < d->nitems; k++)
                add_cand(e, text, d->items[k]->str, ": ");
            return;
        }
    }
    const Builtin *b = bi_lookup(e->I, callee);
    char names[BI_MAXPARAMS][32];
    int n = b ? help_params(b, names, BI_MAXPARAMS) : 0;
    for (int k = 0; k < n; k++)
        add_cand(e, text, names[k], ": ");
}

static void add_consts(ReplEdit *e, const char *text, const BiConst *c)
{
    for (; c->name; c++)
        add_cand(e, text, c->name, "");
}

/* Every name the language knows, and the session's. */
static void add_names(ReplEdit *e, const char *text)
{
    for (int i = 0; help_keywords[i]; i++)
        add_cand(e, text, help_keywords[i], "");
    for (int i = 0; i < e->I->nglobals; i++)
        if (e->I->globals[i].value.type != VAL_UNDEF && e->I->globals[i].name[0] != '<')
            add_cand(e, text, e->I->globals[i].name, "");
    const Builtin *fns;
    const BiConst *consts, *extra;
    for (int d = 0; bi_domain(e->I, d, &fns, &consts, &extra); d++) {
        for (; fns->name; fns++)
            add_cand(e, text, fns->name, "");
        add_consts(e, text, consts);
        add_consts(e, text, extra);
    }
}

static char *next_cand(const char *text, int state)
{
    (void)text;
    ReplEdit *e = completing;
    if (state == 0)
        e->next = 0;
    return e->next < e->ncands ? strdup(e->cands[e->next++]) : NULL;
}

static bool file_command(const char *line)
{
    static const char *const cmds[] = {":load ", ":save ", ":save-script ", ":l ", NULL};
    for (int i = 0; cmds[i]; i++)
        if (strncmp(line, cmds[i], strlen(cmds[i])) == 0)
            return true;
    return false;
}

static char **complete(const char *text, int start, int end)
{
    (void)end;
    ReplEdit *e = completing;
    clear_cands(e);
    if (file_command(rl_line_buffer))
        return NULL; /* file names: readline's own completion */
    rl_attempted_completion_over = 1;
    if (start == 0 && text[0] == ':') {
        for (int i = 0; i < RC_COUNT; i++)
            add_cand(e, text, help_commands[i].name, "");
    } else {
        add_params(e, text, start);
        add_names(e, text);
    }
    return e->ncands ? rl_completion_matches(text, next_cand) : NULL;
}

static void history_path(ReplEdit *e)
{
    const char *home = getenv("HOME");
    e->history[0] = 0;
    if (home && *home)
        snprintf(e->history, sizeof e->history, "%s/.gfxlab_history", home);
}

static void open_editing(ReplEdit *e)
{
    e->tty = isatty(0) && isatty(1);
    if (!e->tty)
        return;
    using_history();
    stifle_history(1000);
    history_path(e);
    if (e->history[0])
        read_history(e->history);
    rl_attempted_completion_function = complete;
    rl_completion_append_character = '\0';
    static char breaks[] = " \t\n\"\\'`@$><=;|&{(,+-*/%[]!";
    rl_basic_word_break_characters = breaks;
    rl_completer_word_break_characters = breaks;
}

/* Ctrl-C while a line is read: readline returns NULL, and this says it
 * was not the end of input. While code runs Ctrl-C keeps its usual effect.
 * The signal may arrive in another thread (gfx_main waits for the one that
 * runs the REPL): it is passed on to the reading thread, whose read() it
 * must interrupt. */
static volatile sig_atomic_t interrupted;
static pthread_t reader;

static void on_interrupt(int sig)
{
    if (!pthread_equal(pthread_self(), reader))
        pthread_kill(reader, sig);
    else
        interrupted = 1;
}

static char *edited_line(ReplEdit *e, const char *prompt, bool *cancelled)
{
    struct sigaction sa, old;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_interrupt;
    reader = pthread_self();
    sigaction(SIGINT, &sa, &old);
    interrupted = 0;
    completing = e;
    char *l = readline(prompt);
    completing = NULL;
    sigaction(SIGINT, &old, NULL);
    if (!l && interrupted) {
        *cancelled = true;
        fputs("^C\n", stdout);
        return strdup("");
    }
    if (l && *l) {
        add_history(l);
        if (e->history[0])
            write_history(e->history);
    }
    return l;
}

#endif

ReplEdit *edit_open(Interp *I)
{
    ReplEdit *e = calloc(1, sizeof *e);
    if (!e)
        return NULL;
    e->I = I;
#ifdef GFX_HAVE_EDITLINE
    open_editing(e);
#endif
    return e;
}

void edit_bind(ReplEdit *e, Interp *I)
{
    if (e)
        e->I = I;
}

char *edit_read(ReplEdit *e, const char *prompt, bool *cancelled)
{
    *cancelled = false;
#ifdef GFX_HAVE_EDITLINE
    if (e && e->tty)
        return edited_line(e, prompt, cancelled);
#endif
    (void)e;
    return plain_line(prompt);
}

void edit_close(ReplEdit *e)
{
    if (!e)
        return;
    for (int i = 0; i < e->ncands; i++)
        free(e->cands[i]);
    free(e->cands);
    free(e);
}
