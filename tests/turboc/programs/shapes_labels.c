/* test: basic shapes, each labelled with printf at the text cursor
   files: shapes_labels.png shapes_labels.txt
   txt: LAB 1: BASIC SHAPES\nline\ncircle r=50\nrectangle\nellipse\n
   status: ok
   pixel: shapes_labels.png 250 200 ffffff
   pixel: shapes_labels.png 350 150 ffffff
   pixel: shapes_labels.png 0 0 aaaaaa
   pixel: shapes_labels.png 300 300 000000
   sha256: shapes_labels.png b657598e05021fea4a52e36933c2b0c8692f608246ed6277f7a391dc7593125a
*/
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    printf("LAB 1: BASIC SHAPES\n");
    line(100, 150, 200, 300);
    gotoxy(13, 10);
    printf("line\n");
    circle(250, 250, 50);
    gotoxy(28, 20);
    printf("circle r=%d\n", 50);
    rectangle(350, 100, 500, 200);
    gotoxy(45, 14);
    printf("rectangle\n");
    ellipse(450, 350, 0, 360, 80, 40);
    gotoxy(52, 25);
    printf("ellipse\n");
    getch();
    closegraph();
    return 0;
}
