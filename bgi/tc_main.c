/* tc_main: the main() gfxcc links in front of a Turbo C program, whose own
 * main the prelude renamed gfx_tc_user_main. It starts the session (so
 * printf before initgraph is kept too), calls the program's main whatever
 * its form (C, or C++ with (), (int, char **) or (int, char **, char **);
 * void or int), and returns its status; the session saves the screens at
 * exit. A void main's status is 0. */
#include "tc.h"

#include <stdio.h>

/* The program's main under each name it can have; only one is defined. */
extern int gfx_tc_user_main(int argc, char **argv, char **envp) __attribute__((weak));
extern int gfx_tc_cxx_main0(void) __asm__("_Z16gfx_tc_user_mainv") __attribute__((weak));
extern int gfx_tc_cxx_main2(int, char **) __asm__("_Z16gfx_tc_user_mainiPPc")
    __attribute__((weak));
extern int gfx_tc_cxx_main2k(int, const char **) __asm__("_Z16gfx_tc_user_mainiPPKc")
    __attribute__((weak));
extern int gfx_tc_cxx_main3(int, char **, char **) __asm__("_Z16gfx_tc_user_mainiPPcS0_")
    __attribute__((weak));

/* 1 when the program's main is void (defined by gfxcc's generated header). */
extern const int gfx_tc_main_void __attribute__((weak));

int main(int argc, char **argv, char **envp);
int main(int argc, char **argv, char **envp)
{
    tc_session_start(argc > 0 ? argv[0] : NULL);
    int r;
    if (gfx_tc_user_main)
        r = gfx_tc_user_main(argc, argv, envp);
    else if (gfx_tc_cxx_main0)
        r = gfx_tc_cxx_main0();
    else if (gfx_tc_cxx_main2)
        r = gfx_tc_cxx_main2(argc, argv);
    else if (gfx_tc_cxx_main2k)
        r = gfx_tc_cxx_main2k(argc, (const char **)argv);
    else if (gfx_tc_cxx_main3)
        r = gfx_tc_cxx_main3(argc, argv, envp);
    else {
        fprintf(stderr, "gfxcc: the program has no main function\n");
        return 70;
    }
    return &gfx_tc_main_void && gfx_tc_main_void ? 0 : r;
}
