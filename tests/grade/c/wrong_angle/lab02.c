/* Lab 2 in Turbo C, rotated by 45 degrees instead of 30 */
#include <graphics.h>
#include <math.h>
#include <stdio.h>
#include <conio.h>

int house[10] = {20, 200, 100, 200, 100, 140, 60, 100, 20, 140};

void draw(double m[6], int color)
{
    int pts[12], i;
    for (i = 0; i < 5; i++) {
        double x = house[2 * i], y = house[2 * i + 1];
        pts[2 * i] = (int)floor(m[0] * x + m[1] * y + m[2] + 0.5);
        pts[2 * i + 1] = (int)floor(m[3] * x + m[4] * y + m[5] + 0.5);
    }
    pts[10] = pts[0];
    pts[11] = pts[1];
    setcolor(color);
    drawpoly(6, pts);
}

int main(void)
{
    int gd = DETECT, gm;
    double c = cos(45 * M_PI / 180), s = sin(45 * M_PI / 180);
    double id[6] = {1, 0, 0, 0, 1, 0};
    double t[6] = {1, 0, 140, 0, 1, 0};
    /* rotate -30 about (300, 200) after translating by (280, 0) */
    double r[6] = {c, s, 300 - c * 300 - s * 200 + c * 280, -s, c, 200 + s * 300 - c * 200 - s * 280};
    double sc[6] = {1.5, 0, 470 - 1.5 * 470 + 1.5 * 450, 0, 1.5, 200 - 1.5 * 200};
    initgraph(&gd, &gm, "");
    draw(id, WHITE);
    draw(t, YELLOW);
    draw(r, LIGHTRED);
    draw(sc, LIGHTGREEN);
    printf("%g %g %g\n", c, s, r[2]);
    getch();
    closegraph();
    return 0;
}
