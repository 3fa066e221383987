/* test: screens shown with long delays are each kept, and the animation
   GIF holds them with their times (1 s, 1 s, then the last one)
   files: slideshow-1.png slideshow-2.png slideshow-3.png slideshow.png slideshow.gif
   frames: slideshow.gif 3
   same: slideshow-3.png slideshow.png
   report: "kind": "gif", "bytes"
   pixel: slideshow-1.png 320 240 ffffff
   pixel: slideshow-2.png 320 240 ff5555
   pixel: slideshow-3.png 320 240 55ff55
*/
#include <graphics.h>
#include <dos.h>

int main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setfillstyle(SOLID_FILL, WHITE);
    bar(220, 140, 420, 340);
    delay(1000);
    cleardevice();
    setfillstyle(SOLID_FILL, LIGHTRED);
    fillellipse(320, 240, 100, 100);
    delay(1000);
    cleardevice();
    setfillstyle(SOLID_FILL, LIGHTGREEN);
    bar(270, 190, 370, 290);
    closegraph();
    return 0;
}
