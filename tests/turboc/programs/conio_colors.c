/* test: conio text: cprintf in textcolor on textbackground, gotoxy and
   wherex/wherey, clrscr clearing the drawing
   files: conio_colors-1.png conio_colors-2.png conio_colors.png conio_colors.txt
   same: conio_colors-2.png conio_colors.png
   txt: before clrscrRED on BLUE at 12,5\n
   pixel: conio_colors-1.png 300 300 ffffff
   pixel: conio_colors.png 300 300 000000
   pixel: conio_colors.png 88 79 0000aa
   count: conio_colors.png aa0000 732
*/
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

int main()
{
    int gd = DETECT, gm, x, y;
    initgraph(&gd, &gm, "");
    circle(300, 250, 50);
    cputs("before clrscr");
    clrscr();
    gotoxy(12, 5);
    x = wherex();
    y = wherey();
    textcolor(RED);
    textbackground(BLUE);
    cprintf("RED on BLUE at %d,%d", x, y);
    printf("\n");
    getch();
    closegraph();
    return 0;
}
