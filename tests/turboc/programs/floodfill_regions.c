/* test: floodfill of a polygon and of a circle's inside, boundary colour
   stopping the fill; the outside stays black
   files: floodfill_regions.png
   pixel: floodfill_regions.png 150 150 55ff55
   pixel: floodfill_regions.png 400 250 5555ff
   pixel: floodfill_regions.png 10 10 000000
   pixel: floodfill_regions.png 100 100 ffffff
*/
#include <graphics.h>
#include <conio.h>

int main()
{
    int gd = DETECT, gm;
    int poly[] = {100, 100, 250, 100, 250, 250, 100, 250, 100, 100};
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    drawpoly(5, poly);
    setfillstyle(SOLID_FILL, LIGHTGREEN);
    floodfill(150, 150, WHITE);
    setcolor(YELLOW);
    circle(400, 250, 80);
    setfillstyle(SOLID_FILL, LIGHTBLUE);
    floodfill(400, 250, YELLOW);
    getch();
    closegraph();
    return 0;
}
