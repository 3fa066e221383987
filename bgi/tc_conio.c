/* tc_conio: conio.h, dos.h and bios.h as a Turbo C program uses them, on
 * the virtual clock, the scripted keyboard and the console (tc.h). */
#include "conio.h"
#include "dos.h"
#include "bios.h"
#include "tc.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int ungot = -1; /* ungetch's key */

/* {====== Keyboard ======} */

/* The next key; the screen waited on is kept first, or (getche) after
 * the key's echo. */
static int read_key(bool echo)
{
    tc_session_start(NULL);
    int c = ungot;
    ungot = -1;
    if (c < 0) {
        uint64_t at;
        tc_keys_peek(&at);
        tc_wait_key(at, !echo);
        c = tc_keys_take();
    }
    if (echo && c > 0) {
        char ch = (char)c;
        tc_console_write(&ch, 1, true, false);
    }
    if (echo)
        tc_keep_screen();
    return c;
}

int getch(void)
{
    return read_key(false);
}

int getche(void)
{
    return read_key(true);
}

int kbhit(void)
{
    tc_session_start(NULL);
    if (ungot >= 0)
        return 1;
    uint64_t at;
    tc_keys_peek(&at);
    if (at <= tc_now())
        return 1;
    tc_poll();
    return at <= tc_now();
}

int ungetch(int ch)
{
    if (ungot >= 0)
        return EOF;
    ungot = ch & 255;
    return ungot;
}

int bioskey(int cmd)
{
    if (cmd == 1)
        return kbhit() ? 1 : 0;
    if (cmd != 0 && cmd != 0x10)
        return 0;
    int c = getch();
    return c == 0 ? getch() << 8 : c;
}

/* {====== Text output ======} */

int putch(int ch)
{
    tc_session_start(NULL);
    char c = (char)ch;
    tc_console_write(&c, 1, true, true);
    return ch & 255;
}

int cputs(const char *s)
{
    tc_session_start(NULL);
    tc_console_write(s, strlen(s), true, true);
    return s[0] ? (unsigned char)s[strlen(s) - 1] : 0;
}

int cprintf(const char *fmt, ...)
{
    tc_session_start(NULL);
    va_list ap;
    va_start(ap, fmt);
    char small[1024], *buf = small;
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return n;
    if ((size_t)n >= sizeof small && (buf = malloc((size_t)n + 1)) != NULL) {
        va_start(ap, fmt);
        vsnprintf(buf, (size_t)n + 1, fmt, ap);
        va_end(ap);
    }
    if (!buf)
        return -1;
    tc_console_write(buf, strlen(buf), true, true);
    if (buf != small)
        free(buf);
    return n;
}

void clrscr(void)
{
    tc_session_start(NULL);
    tc_console_clear();
}

void clreol(void)
{
    tc_console_clreol();
}

void delline(void)
{
    tc_console_lines(0);
}

void insline(void)
{
    tc_console_lines(1);
}

void gotoxy(int x, int y)
{
    tc_console_gotoxy(x, y);
}

int wherex(void)
{
    return tc_console_wherex();
}

int wherey(void)
{
    return tc_console_wherey();
}

void window(int left, int top, int right, int bottom)
{
    tc_console_window(left, top, right, bottom);
}

void textcolor(int newcolor)
{
    int fg, bg;
    tc_console_get_attr(&fg, &bg);
    tc_console_attr(newcolor, bg);
}

void textbackground(int newcolor)
{
    int fg, bg;
    tc_console_get_attr(&fg, &bg);
    tc_console_attr(fg, newcolor);
}

void textattr(int newattr)
{
    tc_console_attr(newattr & 15, (newattr >> 4) & 7);
}

void highvideo(void)
{
    int fg, bg;
    tc_console_get_attr(&fg, &bg);
    tc_console_attr(fg | 8, bg);
}

void lowvideo(void)
{
    int fg, bg;
    tc_console_get_attr(&fg, &bg);
    tc_console_attr(fg & 7, bg);
}

void normvideo(void)
{
    tc_console_attr(7, 0);
}

void textmode(int newmode)
{
    (void)newmode;
    tc_console_attr(7, 0);
    tc_console_window(1, 1, 80, 25);
    tc_console_clear();
}

void _setcursortype(int cur_t)
{
    (void)cur_t;
}

void gettextinfo(struct text_info *r)
{
    memset(r, 0, sizeof *r);
    int fg, bg;
    tc_console_get_attr(&fg, &bg);
    r->winleft = r->wintop = 1;
    r->winright = 80;
    r->winbottom = 25;
    r->attribute = r->normattr = (unsigned char)(fg | bg << 4);
    r->currmode = 3;
    r->screenheight = 25;
    r->screenwidth = 80;
    r->curx = (unsigned char)wherex();
    r->cury = (unsigned char)wherey();
}

/* {====== dos.h ======} */

void delay(unsigned milliseconds)
{
    tc_session_start(NULL);
    tc_delay(milliseconds);
}

unsigned gfx_tc_sleep(unsigned seconds)
{
    tc_session_start(NULL);
    tc_delay(seconds * 1000u);
    return 0;
}

void sound(unsigned frequency)
{
    (void)frequency; /* there is no speaker: the program runs on silently */
}

void nosound(void)
{
}

/* The BIOS and DOS services programs call: mouse (int 33h) says there is
 * none, the keyboard (int 16h) reads scripted keys, video (int 10h) mode
 * changes are ignored; everything else returns the registers unchanged. */
int int86(int intno, union REGS *inregs, union REGS *outregs)
{
    union REGS r = *inregs;
    r.x.cflag = 0;
    if (intno == 0x33 && inregs->x.ax == 0)
        r.x.ax = 0;
    else if (intno == 0x16 && (inregs->h.ah == 0 || inregs->h.ah == 0x10))
        r.x.ax = (unsigned short)bioskey(0);
    else if (intno == 0x16 && (inregs->h.ah == 1 || inregs->h.ah == 0x11))
        r.x.flags = kbhit() ? 0 : 0x40; /* ZF set: no key */
    *outregs = r;
    return r.x.ax;
}

int int86x(int intno, union REGS *inregs, union REGS *outregs, struct SREGS *segregs)
{
    (void)segregs;
    return int86(intno, inregs, outregs);
}

int intdos(union REGS *inregs, union REGS *outregs)
{
    return int86(0x21, inregs, outregs);
}

void segread(struct SREGS *segp)
{
    memset(segp, 0, sizeof *segp);
}

unsigned char inportb(int portid)
{
    (void)portid;
    return 0;
}

void outportb(int portid, unsigned char value)
{
    (void)portid;
    (void)value;
}

void gettime(struct time *t)
{
    time_t now = time(NULL);
    struct tm tm;
    localtime_r(&now, &tm);
    t->ti_hour = (unsigned char)tm.tm_hour;
    t->ti_min = (unsigned char)tm.tm_min;
    t->ti_sec = (unsigned char)tm.tm_sec;
    t->ti_hund = 0;
}

void gfx_tc_getdate(struct date *d)
{
    time_t now = time(NULL);
    struct tm tm;
    localtime_r(&now, &tm);
    d->da_year = tm.tm_year + 1900;
    d->da_mon = (char)(tm.tm_mon + 1);
    d->da_day = (char)tm.tm_mday;
}
