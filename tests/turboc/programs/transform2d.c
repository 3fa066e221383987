/* test: 2D translation and scaling of a triangle read with scanf, the
   prompts and the typed answers on the graphics screen as DOS echoes them
   stdin: 100 200 200 200 150 100\n50 60\n2 2\n
   files: transform2d.png transform2d.txt
   txt: Enter the triangle (x1 y1 x2 y2 x3 y3): 100 200 200 200 150 100\nEnter tx ty: 50 60\nEnter sx sy: 2 2\n
   pixel: transform2d.png 150 100 ffffff
   pixel: transform2d.png 200 160 55ff55
   pixel: transform2d.png 300 200 ffff55
   pixel: transform2d.png 400 400 ffff55
*/
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

int x[3], y[3];

void triangle(int c)
{
    setcolor(c);
    line(x[0], y[0], x[1], y[1]);
    line(x[1], y[1], x[2], y[2]);
    line(x[2], y[2], x[0], y[0]);
}

int main()
{
    int gd = DETECT, gm, i, tx, ty;
    float sx, sy;
    initgraph(&gd, &gm, "C:\\TURBOC3\\BGI");
    printf("Enter the triangle (x1 y1 x2 y2 x3 y3): ");
    for (i = 0; i < 3; i++)
        scanf("%d %d", &x[i], &y[i]);
    triangle(WHITE);
    printf("Enter tx ty: ");
    scanf("%d %d", &tx, &ty);
    for (i = 0; i < 3; i++) {
        x[i] += tx;
        y[i] += ty;
    }
    triangle(LIGHTGREEN);
    printf("Enter sx sy: ");
    scanf("%f %f", &sx, &sy);
    for (i = 0; i < 3; i++) {
        x[i] = (x[i] - tx) * sx;
        y[i] = (y[i] - ty) * sy;
    }
    triangle(YELLOW);
    getch();
    closegraph();
    return 0;
}
