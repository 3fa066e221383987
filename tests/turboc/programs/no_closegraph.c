/* test: a program that never calls closegraph (nor getch): the screen is
   saved when main returns
   files: no_closegraph.png
   pixel: no_closegraph.png 200 100 ffff55
   count: no_closegraph.png ffff55 10201
*/
#include <graphics.h>

int main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setfillstyle(SOLID_FILL, YELLOW);
    bar(150, 50, 250, 150);
    return 0;
}
