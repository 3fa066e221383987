/* test: a bar chart with bar3d, fill patterns and outtextxy labels
   files: bar3d_chart.png
   pixel: bar3d_chart.png 120 400 ff5555
   pixel: bar3d_chart.png 100 350 ffffff
   pixel: bar3d_chart.png 175 310 ffffff
   status: ok
   sha256: bar3d_chart.png 564e49efe1d857f413302d364babb89bc49293f91f47923b3d2c4a3fcf4c423e
*/
#include <graphics.h>
#include <conio.h>

int main()
{
    int gd = DETECT, gm, i;
    int h[4] = {100, 200, 150, 250};
    char *name[4] = {"Mon", "Tue", "Wed", "Thu"};
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    line(80, 420, 600, 420);
    line(80, 420, 80, 80);
    for (i = 0; i < 4; i++) {
        setfillstyle(i + 1, LIGHTRED + i % 2);
        bar3d(100 + i * 120, 420 - h[i], 160 + i * 120, 420, 15, 1);
        outtextxy(115 + i * 120, 430, name[i]);
    }
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(200, 40, "Sales");
    getch();
    closegraph();
    return 0;
}
