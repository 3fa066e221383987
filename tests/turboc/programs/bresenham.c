/* test: Bresenham's line by putpixel with global x1, y1 (names the maths
   library also has); its pixels are those of BGI's line()
   files: bresenham-1.png bresenham-2.png bresenham.png bresenham.txt
   count: bresenham-1.png ff5555 301
   same: bresenham-1.png bresenham-2.png
   pixel: bresenham-1.png 50 60 ff5555
   pixel: bresenham-1.png 350 160 ff5555
   txt: Bresenham\nBresenham\n
*/
#include <stdio.h>
#include <conio.h>
#include <graphics.h>
#include <stdlib.h>

int x1 = 50, y1 = 60, x2 = 350, y2 = 160;

void bres(int xa, int ya, int xb, int yb)
{
    int dx = abs(xb - xa), dy = abs(yb - ya);
    int p = 2 * dy - dx, x = xa, y = ya;
    putpixel(x, y, LIGHTRED);
    while (x < xb) {
        x++;
        if (p < 0)
            p += 2 * dy;
        else {
            y++;
            p += 2 * (dy - dx);
        }
        putpixel(x, y, LIGHTRED);
    }
}

int main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    printf("Bresenham\n");
    bres(x1, y1, x2, y2);
    getch();
    cleardevice();
    gotoxy(1, 1); /* cleardevice does not move the text cursor */
    printf("Bresenham\n");
    setcolor(LIGHTRED);
    line(x1, y1, x2, y2);
    getch();
    closegraph();
    return 0;
}
