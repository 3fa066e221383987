/* test: DDA line by putpixel, endpoints read with scanf, with the
   student's own round() (the C library has one too)
   stdin: 100 100 300 200\n
   files: dda_line.png dda_line.txt
   txt: Enter x1 y1 x2 y2: 100 100 300 200\nsteps=200\n
   count: dda_line.png ffff55 201
   pixel: dda_line.png 100 100 ffff55
   pixel: dda_line.png 300 200 ffff55
   pixel: dda_line.png 200 150 ffff55
*/
#include <stdio.h>
#include <graphics.h>
#include <math.h>
#include <conio.h>

int round(float a)
{
    return (int)(a + 0.5);
}

int main()
{
    int gd = DETECT, gm, i, steps;
    float x1, y1, x2, y2, dx, dy, xinc, yinc, x, y;
    printf("Enter x1 y1 x2 y2: ");
    scanf("%f %f %f %f", &x1, &y1, &x2, &y2);
    initgraph(&gd, &gm, "");
    dx = x2 - x1;
    dy = y2 - y1;
    steps = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
    xinc = dx / steps;
    yinc = dy / steps;
    x = x1;
    y = y1;
    for (i = 0; i <= steps; i++) {
        putpixel(round(x), round(y), YELLOW);
        x += xinc;
        y += yinc;
    }
    gotoxy(1, 50);
    printf("steps=%d\n", steps);
    getch();
    closegraph();
    return 0;
}
