/* repl: the interactive prompt. Each complete statement runs at once;
 * an incomplete one (an open block, a trailing operator) reads continuation
 * lines; errors are printed and the session goes on. */
#include "cli.h"

#include "diag.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef GFX_HAVE_EDITLINE
#include <editline/readline.h>
#endif

#ifndef GFX_VERSION
#define GFX_VERSION "0.0"
#endif

static char *read_line(const char *prompt)
{
#ifdef GFX_HAVE_EDITLINE
    if (isatty(0)) {
        char *l = readline(prompt);
        if (l && *l)
            add_history(l);
        return l;
    }
#endif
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

/* After each statement that drew, the canvas is written to gfxlab-repl.png
 * so an image viewer shows every line's effect. */
static void repl_preview(Interp *I, const Options *o, bool *told)
{
    if (!I->touched)
        return;
    char full[4400];
    cli_out_path(I, "gfxlab-repl.png", full, sizeof full);
    if (cli_save_canvas(I, full) == EXIT_OK && !*told && !o->quiet) {
        fprintf(stderr, "(the canvas is written to %s after every line)\n", full);
        *told = true;
    }
    I->touched = false;
}

int cli_repl(Interp *I, const Options *o)
{
    if (!o->quiet)
        printf("gfxlab %s — type statements; a bare expression prints its value; Ctrl-D quits\n",
               GFX_VERSION);
    char *buf = NULL;
    size_t len = 0;
    bool told = false;
    for (;;) {
        char *line = read_line(len ? ".. " : "> ");
        if (!line)
            break;
        size_t n = strlen(line);
        char *nb = realloc(buf, len + n + 2);
        if (!nb) {
            free(line);
            break;
        }
        buf = nb;
        memcpy(buf + len, line, n);
        len += n;
        buf[len++] = '\n';
        buf[len] = 0;
        free(line);
        if (interp_check_complete(I, buf, len) < 0)
            continue; /* incomplete: read a continuation line */
        interp_new_budget(I); /* a limit reached by one line does not end the next */
        if (interp_run(I, "<repl>", buf, len, true))
            diag_print(stderr, &I->err);
        fflush(I->out);
        repl_preview(I, o, &told);
        len = 0;
    }
    free(buf);
    putchar('\n'); /* end the last prompt's line */
    return EXIT_OK;
}
