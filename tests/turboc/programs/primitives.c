/* test: every BGI primitive from C gives the pixels the same calls give
   from a script (primitives.gfx)
   script: ../same/primitives.gfx primitives_script.png
   same: primitives.png script/primitives_script.png
   status: ok
*/
#include <graphics.h>

int main(void)
{
    int gd = DETECT, gm, i;
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    line(10, 10, 200, 60);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    line(10, 20, 200, 70);
    setlinestyle(DASHED_LINE, 0, THICK_WIDTH);
    line(10, 30, 200, 120);
    setlinestyle(USERBIT_LINE, 0xF0F0, NORM_WIDTH);
    rectangle(220, 10, 320, 80);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(YELLOW);
    circle(400, 50, 40);
    arc(500, 50, 30, 250, 40);
    ellipse(590, 50, 0, 360, 40, 20);
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    circle(60, 170, 30);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setfillstyle(HATCH_FILL, LIGHTRED);
    fillellipse(160, 170, 40, 25);
    setfillstyle(SOLID_FILL, LIGHTGREEN);
    pieslice(260, 170, 45, 300, 40);
    setfillstyle(XHATCH_FILL, LIGHTBLUE);
    sector(360, 170, 0, 135, 50, 30);
    setfillstyle(SLASH_FILL, MAGENTA);
    bar(420, 130, 480, 210);
    setfillstyle(INTERLEAVE_FILL, CYAN);
    bar3d(510, 150, 570, 210, 15, 1);
    setcolor(LIGHTCYAN);
    { int p[] = {20, 250, 80, 240, 110, 300, 40, 320, 20, 250}; drawpoly(5, p); }
    setfillstyle(CLOSE_DOT_FILL, YELLOW);
    { int q[] = {140, 250, 220, 250, 200, 320, 130, 300}; fillpoly(4, q); }
    setcolor(WHITE);
    rectangle(240, 240, 320, 320);
    line(240, 240, 320, 320);
    setfillstyle(WIDE_DOT_FILL, LIGHTMAGENTA);
    floodfill(300, 260, WHITE);
    for (i = 0; i < 40; i++) putpixel(340 + i, 240 + i % 7, i % 16);
    moveto(400, 250);
    lineto(450, 260);
    linerel(20, 40);
    moverel(10, 0);
    lineto(520, 250);
    setwritemode(XOR_PUT);
    line(400, 255, 530, 255);
    setwritemode(COPY_PUT);
    outtextxy(20, 340, "The 8x8 font");
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 2);
    outtextxy(20, 360, "Triplex");
    settextstyle(GOTHIC_FONT, HORIZ_DIR, 3);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    outtextxy(320, 400, "Gothic centred");
    settextjustify(LEFT_TEXT, TOP_TEXT);
    settextstyle(SANS_SERIF_FONT, VERT_DIR, 2);
    outtextxy(600, 300, "Sans up");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(300, 440, "size 2");
    setviewport(540, 330, 630, 470, 1);
    setcolor(LIGHTRED);
    circle(40, 40, 60);
    line(0, 0, 200, 200);
    setviewport(0, 0, 639, 479, 1);
    setpalette(CYAN, 62);
    closegraph();
    return 0;
}
