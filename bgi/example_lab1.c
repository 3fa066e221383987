/* Lab 1, as a Turbo C program: basic shapes with BGI calls. Build it against
 * gfxbgi and run it; the picture is written to graphics.png (or to the file
 * named by GFX_BGI_OUT) when closegraph is called. */
#include <conio.h>
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, err;
    int poly[] = {320, 300, 370, 200, 420, 300, 420, 350, 320, 350, 320, 300};

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    err = graphresult();
    if (err != grOk) {
        printf("Graphics error: %s\n", grapherrormsg(err));
        return 1;
    }
    setbkcolor(BLUE);
    cleardevice();
    setcolor(WHITE);
    rectangle(0, 0, getmaxx(), getmaxy());
    line(100, 150, 200, 300);
    circle(250, 200, 30);
    rectangle(100, 100, 300, 200);
    setfillstyle(SOLID_FILL, RED);
    bar(100, 320, 150, 460);
    setfillstyle(HATCH_FILL, YELLOW);
    bar3d(180, 380, 260, 460, 20, 1);
    ellipse(150, 200, 0, 360, 40, 20);
    setcolor(LIGHTGREEN);
    arc(250, 250, 0, 110, 30);
    drawpoly(6, poly);
    setfillstyle(XHATCH_FILL, LIGHTMAGENTA);
    fillpoly(6, poly);
    setcolor(YELLOW);
    setfillstyle(SOLID_FILL, LIGHTCYAN);
    pieslice(520, 120, 30, 300, 60);
    setfillstyle(INTERLEAVE_FILL, GREEN);
    fillellipse(520, 300, 70, 40);
    setlinestyle(DASHED_LINE, 0, THICK_WIDTH);
    line(450, 420, 620, 420);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(WHITE);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(20, 20, "Lab 1: basic shapes");
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    settextjustify(LEFT_TEXT, BOTTOM_TEXT); /* vertical text reads upwards from y */
    outtextxy(615, 460, "graphics.h");
    getch();
    closegraph();
    return 0;
}
