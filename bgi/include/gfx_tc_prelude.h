#ifndef GFX_TC_PRELUDE_H
#define GFX_TC_PRELUDE_H
/*
 * gfx_tc_prelude.h: what gfxcc puts in front of a Turbo C program (through
 * the header it generates for each build, which first defines
 * GFX_TC_USER_<name> for every name the program declares at file scope,
 * then includes this, then renames the program's own copies of names the C
 * library also declares). It gives the program what Turbo C took for
 * granted:
 *
 *   - the standard headers (stdio, stdlib, string, math with M_PI, ctype,
 *     time, limits), and in C++ iostream with cout and cin on the console;
 *   - Turbo C's stdlib.h and string.h extras: random(n), randomize() (a
 *     fixed seed, so runs repeat), itoa, ltoa, ultoa, strupr, strlwr,
 *     strrev, stricmp, strcmpi, strnicmp, max and min (C), gets, and
 *     system("cls") / system("pause");
 *   - conio.h's and dos.h's calls declared even where the program forgot
 *     the include (Turbo C let C programs call undeclared functions);
 *   - main renamed, so that void main() works and the library's main can
 *     save the screens however the program ends.
 *
 * A name the program defines itself (GFX_TC_USER_<name>) is left alone.
 */
#ifdef __cplusplus
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <streambuf>
/* and libstdc++'s <stdlib.h> & co. (their using-declarations must see the
 * real names before the renames below) */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#define GFX_TC_C extern "C"
#else
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#define GFX_TC_C
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#define M_PI_2 1.57079632679489661923
#define M_PI_4 0.78539816339744830962
#define M_1_PI 0.31830988618379067154
#define M_2_PI 0.63661977236758134308
#define M_E 2.7182818284590452354
#define M_SQRT2 1.41421356237309504880
#define M_SQRT1_2 0.70710678118654752440
#define M_LN2 0.69314718055994530942
#define M_LN10 2.30258509299404568402
#endif

/* {====== Turbo C's stdlib.h and string.h extras ======} */

#ifndef GFX_TC_USER_random
#define random(num) (rand() % (num))
#endif
#ifndef GFX_TC_USER_randomize
#define randomize() gfx_tc_randomize()
#endif
GFX_TC_C void gfx_tc_randomize(void);
#if !defined(__cplusplus) && !defined(GFX_TC_USER_max) && !defined(max)
#define max(a, b) (((a) > (b)) ? (a) : (b))
#endif
#if !defined(__cplusplus) && !defined(GFX_TC_USER_min) && !defined(min)
#define min(a, b) (((a) < (b)) ? (a) : (b))
#endif
#ifndef GFX_TC_USER_itoa
GFX_TC_C char *itoa(int value, char *string, int radix);
#endif
#ifndef GFX_TC_USER_ltoa
GFX_TC_C char *ltoa(long value, char *string, int radix);
#endif
#ifndef GFX_TC_USER_ultoa
GFX_TC_C char *ultoa(unsigned long value, char *string, int radix);
#endif
#ifndef GFX_TC_USER_strupr
GFX_TC_C char *strupr(char *s);
#endif
#ifndef GFX_TC_USER_strlwr
GFX_TC_C char *strlwr(char *s);
#endif
#ifndef GFX_TC_USER_strrev
GFX_TC_C char *strrev(char *s);
#endif
#ifndef GFX_TC_USER_stricmp
GFX_TC_C int stricmp(const char *a, const char *b);
#endif
#ifndef GFX_TC_USER_strcmpi
GFX_TC_C int strcmpi(const char *a, const char *b);
#endif
#ifndef GFX_TC_USER_strnicmp
GFX_TC_C int strnicmp(const char *a, const char *b, size_t n);
#endif
#ifndef GFX_TC_USER_gets
#define gets gfx_tc_gets
GFX_TC_C char *gfx_tc_gets(char *s);
#endif
/* system("cls") clears the screen and system("pause") waits for a key, as
 * on DOS; other commands run as usual. */
#ifndef GFX_TC_USER_system
#define system gfx_tc_system
GFX_TC_C int gfx_tc_system(const char *command);
#endif

/* {====== conio.h and dos.h, declared for programs that forgot them ======} */

#ifndef GFX_TC_USER_getch
GFX_TC_C int getch(void);
#endif
#ifndef GFX_TC_USER_getche
GFX_TC_C int getche(void);
#endif
#ifndef GFX_TC_USER_kbhit
GFX_TC_C int kbhit(void);
#endif
#ifndef GFX_TC_USER_clrscr
GFX_TC_C void clrscr(void);
#endif
#ifndef GFX_TC_USER_gotoxy
GFX_TC_C void gotoxy(int x, int y);
#endif
#ifndef GFX_TC_USER_delay
GFX_TC_C void delay(unsigned milliseconds);
#endif
#ifndef GFX_TC_USER_textcolor
GFX_TC_C void textcolor(int newcolor);
#endif
#ifndef GFX_TC_USER_textbackground
GFX_TC_C void textbackground(int newcolor);
#endif
#ifndef GFX_TC_USER_cprintf
GFX_TC_C int cprintf(const char *format, ...);
#endif
#ifndef GFX_TC_USER_cputs
GFX_TC_C int cputs(const char *str);
#endif
#ifndef GFX_TC_USER_putch
GFX_TC_C int putch(int ch);
#endif

/* {====== cout and cin on the console ======} */

GFX_TC_C void gfx_tc_console_out(const char *s, size_t n);
GFX_TC_C size_t gfx_tc_console_in(char *s, size_t n);

#ifdef __cplusplus
namespace gfx_tc {
class OutBuf : public std::streambuf {
protected:
    int_type overflow(int_type c)
    {
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            char ch = traits_type::to_char_type(c);
            gfx_tc_console_out(&ch, 1);
        }
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char *s, std::streamsize n)
    {
        gfx_tc_console_out(s, (size_t)n);
        return n;
    }
};
class InBuf : public std::streambuf {
    char buf[4096];
protected:
    int_type underflow()
    {
        size_t n = gfx_tc_console_in(buf, sizeof buf);
        if (n == 0)
            return traits_type::eof();
        setg(buf, buf, buf + n);
        return traits_type::to_int_type(buf[0]);
    }
};
/* cout and cin go through the console from before main on. */
struct Hook {
    OutBuf out;
    InBuf in;
    std::streambuf *old_out, *old_in;
    Hook() : old_out(std::cout.rdbuf(&out)), old_in(std::cin.rdbuf(&in)) {}
    ~Hook()
    {
        std::cout.rdbuf(old_out);
        std::cin.rdbuf(old_in);
    }
};
static Hook hook;
}
#endif

#endif
