/* test: WinBGIm style: initwindow with a title, int main, bar and
   outtextxy, itoa for the numbers
   files: messy_winbgim.png
   status: ok
   pixel: messy_winbgim.png 50 250 55ffff
   report: "width": 400, "height": 300
*/
#include <graphics.h>
#include <stdlib.h>

int main()
{
    initwindow(400, 300, "Bar chart");
    char buf[10];
    for (int i = 0; i < 5; i++) {
        setfillstyle(SOLID_FILL, LIGHTCYAN);
        bar(20 + i * 70, 280 - 40 * (i + 1), 70 + i * 70, 280);
        outtextxy(35 + i * 70, 285, itoa((i + 1) * 10, buf, 10));
    }
    getch();
    closegraph();
    return 0;
}
