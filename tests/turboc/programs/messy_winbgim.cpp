/* test: WinBGIm style: initwindow with a title, int main, bar and
   outtextxy, itoa for the numbers
   files: messy_winbgim.png
   status: ok
   pixel: messy_winbgim.png 50 250 55ffff
   report: "width": 400, "height": 300
   sha256: messy_winbgim.png 54e5597940ea2335baf1fad2f1fe3463da3acc242bd524a69c090352384ff915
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
