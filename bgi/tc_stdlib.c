/* tc_stdlib: Turbo C's stdlib.h and string.h extras, gets, cgets and
 * cscanf, and the console ends of C++'s cout and cin (the prelude's
 * streambufs). Declared in include/gfx_tc_prelude.h and conio.h. */
#include "conio.h"
#include "tc.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* Prototypes as the prelude gives them to programs. */
void gfx_tc_randomize(void);
char *itoa(int value, char *string, int radix);
char *ltoa(long value, char *string, int radix);
char *ultoa(unsigned long value, char *string, int radix);
char *strupr(char *s);
char *strlwr(char *s);
char *strrev(char *s);
int stricmp(const char *a, const char *b);
int strcmpi(const char *a, const char *b);
int strnicmp(const char *a, const char *b, size_t n);
char *gfx_tc_gets(char *s);
int gfx_tc_system(const char *command);
void gfx_tc_console_out(const char *s, size_t n);
size_t gfx_tc_console_in(char *s, size_t n);

/* randomize: a fixed seed (GFX_TC_SEED, default 1), so that a program's
 * pictures are the same on every run. */
void gfx_tc_randomize(void)
{
    const char *v = getenv("GFX_TC_SEED");
    srand(v && *v ? (unsigned)strtoul(v, NULL, 10) : 1u);
}

/* Digits of v in radix 2..36, most significant first, after an optional '-'. */
static char *to_radix(unsigned long v, int neg, char *out, int radix)
{
    char tmp[72];
    int n = 0;
    if (radix < 2 || radix > 36) {
        out[0] = 0;
        return out;
    }
    do {
        int d = (int)(v % (unsigned long)radix);
        tmp[n++] = (char)(d < 10 ? '0' + d : 'a' + d - 10);
        v /= (unsigned long)radix;
    } while (v);
    char *p = out;
    if (neg)
        *p++ = '-';
    while (n)
        *p++ = tmp[--n];
    *p = 0;
    return out;
}

/* itoa and ltoa: negative values get a '-' only in radix 10, as in Turbo C
 * (other radixes show the two's complement). */
char *itoa(int value, char *string, int radix)
{
    if (radix == 10 && value < 0)
        return to_radix(0ul - (unsigned long)(long)value, 1, string, radix);
    return to_radix(radix == 10 ? (unsigned long)value : (unsigned)value, 0, string, radix);
}

char *ltoa(long value, char *string, int radix)
{
    if (radix == 10 && value < 0)
        return to_radix(0ul - (unsigned long)value, 1, string, radix);
    return to_radix((unsigned long)value, 0, string, radix);
}

char *ultoa(unsigned long value, char *string, int radix)
{
    return to_radix(value, 0, string, radix);
}

char *strupr(char *s)
{
    for (char *p = s; *p; p++)
        *p = (char)toupper((unsigned char)*p);
    return s;
}

char *strlwr(char *s)
{
    for (char *p = s; *p; p++)
        *p = (char)tolower((unsigned char)*p);
    return s;
}

char *strrev(char *s)
{
    size_t n = strlen(s);
    for (size_t i = 0; i < n / 2; i++) {
        char t = s[i];
        s[i] = s[n - 1 - i];
        s[n - 1 - i] = t;
    }
    return s;
}

int strnicmp(const char *a, const char *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        int ca = tolower((unsigned char)a[i]), cb = tolower((unsigned char)b[i]);
        if (ca != cb || !ca)
            return ca - cb;
    }
    return 0;
}

int stricmp(const char *a, const char *b)
{
    return strnicmp(a, b, (size_t)-1);
}

int strcmpi(const char *a, const char *b)
{
    return strnicmp(a, b, (size_t)-1);
}

/* gets: a line from stdin without its newline (no bound, as in Turbo C). */
char *gfx_tc_gets(char *s)
{
    int c;
    char *p = s;
    while ((c = getchar()) != EOF && c != '\n')
        *p++ = (char)c;
    *p = 0;
    return c == EOF && p == s ? NULL : s;
}

int gfx_tc_system(const char *command)
{
    if (command && strcasecmp(command, "cls") == 0) {
        clrscr();
        return 0;
    }
    if (command && strcasecmp(command, "pause") == 0) {
        static const char msg[] = "Press any key to continue . . . ";
        tc_session_start(NULL);
        tc_console_write(msg, sizeof msg - 1, false, true);
        getch();
        tc_console_write("\n", 1, false, true);
        return 0;
    }
    tc_console_flush();
    return system(command);
}

/* cgets: str[0] holds the room, str[1] gets the length, the text starts at
 * str + 2. */
char *cgets(char *str)
{
    int room = (unsigned char)str[0], n = 0, c;
    while (n < room - 1 && (c = getchar()) != EOF && c != '\n')
        str[2 + n++] = (char)c;
    str[1] = (char)n;
    str[2 + n] = 0;
    return str + 2;
}

int cscanf(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    int r = vscanf(format, ap);
    va_end(ap);
    return r;
}

void gfx_tc_console_out(const char *s, size_t n)
{
    tc_session_start(NULL);
    tc_console_write(s, n, false, true);
}

size_t gfx_tc_console_in(char *s, size_t n)
{
    tc_session_start(NULL);
    return tc_console_read_line(s, n);
}
