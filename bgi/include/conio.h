#ifndef GFX_CONIO_H
#define GFX_CONIO_H
/*
 * conio.h: Turbo C's console calls. On the graphics screen, text appears
 * at the text cursor with the 8x8 font (80 x 60 cells on 640x480), in
 * textcolor on textbackground; it is also written to the standard output
 * and to NAME.txt. getch, getche and kbhit read the key script (gfxcc
 * --keys); once it runs out, getch waits a while (virtual time) and returns
 * Esc, and kbhit turns true (docs/turboc.md).
 */
#ifdef __cplusplus
extern "C" {
#endif

#ifndef GFX_TC_COLORS
#define GFX_TC_COLORS /* graphics.h has the same enum */
enum COLORS { BLACK, BLUE, GREEN, CYAN, RED, MAGENTA, BROWN, LIGHTGRAY, DARKGRAY, LIGHTBLUE,
              LIGHTGREEN, LIGHTCYAN, LIGHTRED, LIGHTMAGENTA, YELLOW, WHITE };
#endif
#define BLINK 128

enum text_modes { LASTMODE = -1, BW40 = 0, C40, BW80, C80, MONO = 7, C4350 = 64 };
#define _NOCURSOR 0
#define _SOLIDCURSOR 1
#define _NORMALCURSOR 2

struct text_info {
    unsigned char winleft, wintop, winright, winbottom;
    unsigned char attribute, normattr, currmode, screenheight, screenwidth, curx, cury;
};

int getch(void);
int getche(void);
int kbhit(void);
int ungetch(int ch);
int putch(int ch);
int cputs(const char *str);
int cprintf(const char *format, ...);
char *cgets(char *str);
int cscanf(const char *format, ...);
void clrscr(void);
void clreol(void);
void delline(void);
void insline(void);
void gotoxy(int x, int y);
int wherex(void);
int wherey(void);
void window(int left, int top, int right, int bottom);
void textcolor(int newcolor);
void textbackground(int newcolor);
void textattr(int newattr);
void highvideo(void);
void lowvideo(void);
void normvideo(void);
void textmode(int newmode);
void _setcursortype(int cur_t);
void gettextinfo(struct text_info *r);

#ifdef __cplusplus
}
#endif
#endif
