/* test: the midpoint circle by putpixel (8-way symmetry), then BGI's
   circle() on the next screen, with the same pixels
   files: midpoint_circle-1.png midpoint_circle-2.png midpoint_circle.png
   same: midpoint_circle-1.png midpoint_circle-2.png
   count: midpoint_circle-1.png ffffff 564
   pixel: midpoint_circle-1.png 420 240 ffffff
   pixel: midpoint_circle-1.png 320 140 ffffff
*/
#include <graphics.h>
#include <conio.h>

void plot8(int xc, int yc, int x, int y)
{
    putpixel(xc + x, yc + y, WHITE);
    putpixel(xc - x, yc + y, WHITE);
    putpixel(xc + x, yc - y, WHITE);
    putpixel(xc - x, yc - y, WHITE);
    putpixel(xc + y, yc + x, WHITE);
    putpixel(xc - y, yc + x, WHITE);
    putpixel(xc + y, yc - x, WHITE);
    putpixel(xc - y, yc - x, WHITE);
}

void midpoint(int xc, int yc, int r)
{
    int x = 0, y = r, p = 1 - r;
    while (x <= y) {
        plot8(xc, yc, x, y);
        x++;
        if (p < 0)
            p += 2 * x + 1;
        else {
            y--;
            p += 2 * (x - y) + 1;
        }
    }
}

int main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    midpoint(320, 240, 100);
    getch();
    cleardevice();
    circle(320, 240, 100);
    getch();
    closegraph();
    return 0;
}
