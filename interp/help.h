#ifndef GFX_HELP_H
#define GFX_HELP_H
/*
 * help: what the prompt knows about a name. help(name), `:help name` and a
 * bare builtin name at the prompt print a builtin's signature and doc line
 * (from its table row), a constant's group and value, a keyword's syntax,
 * a REPL command, or a variable or function of the session, followed by
 * the passages of the language reference that show the name in code.
 * help() lists every topic.
 *
 * The reference pages are compiled into the program (help_docs, generated
 * at build time by tools/embed-docs.cmake from docs/language.md,
 * docs/repl.md and the pages of docs/lang/), so help works wherever the
 * binary is.
 */
#include "builtins.h"

#include <stdbool.h>
#include <stdio.h>

/* A reference page compiled into the program. */
typedef struct HelpDoc {
    const char *path;   /* "docs/language.md"; NULL ends help_docs */
    const char *text;   /* its markdown, NUL-terminated */
} HelpDoc;

extern const HelpDoc help_docs[];

/* The REPL's commands (repl.c runs them; help describes them). */
typedef enum ReplCmd {
    RC_HELP, RC_RESET, RC_UNDO, RC_SAVE, RC_SAVE_SCRIPT, RC_LOAD, RC_SIZE, RC_WINDOW, RC_QUIT,
    RC_COUNT
} ReplCmd;

typedef struct HelpCmd {
    const char *name;   /* ":undo" */
    const char *args;   /* "FILE", "W H", "" */
    const char *doc;    /* one line */
} HelpCmd;

extern const HelpCmd help_commands[RC_COUNT];

/* The language's keywords, NULL-terminated. */
extern const char *const help_keywords[];

/* The builtin help(topic?) (its row is in bi_core.c): help on the name
 * written as the argument (help(circle), help(RED)), on a string
 * (help("for"), help(":undo")) or on a function value; without an argument
 * the list of topics. Prints to I->out; an unknown name is an error. */
Value bi_help(Interp *I, BiArgs *a);

/* Print help on name to f; false (nothing printed) if nothing is called
 * that. */
bool help_name(Interp *I, FILE *f, const char *name);

/* Print the list of topics to f. */
void help_list(Interp *I, FILE *f);

/* Print "unknown name, these start alike: ..." for name to f. */
void help_unknown(Interp *I, FILE *f, const char *name);

/* "circle(x:int, y:int, r:int)" into buf. */
void help_signature(const Builtin *b, char *buf, size_t cap);

/* The parameter names of b's signature into names[0..max) (each at most
 * 31 bytes); returns how many. */
int help_params(const Builtin *b, char names[][32], int max);

/* The command called name, or a unique prefix of one (":u" is :undo):
 * its index, -1 if unknown, -2 if ambiguous. */
int help_find_command(const char *name);

#endif
