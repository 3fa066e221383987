#ifndef GFX_CLI_H
#define GFX_CLI_H
/* cli: the gfxlab command line (options, running, REPL). Returns the exit
 * status: 0 ok, 64 usage, 65 syntax error, 70 runtime error, 74 I/O. */
int gfx_main(int argc, char **argv);
#endif
