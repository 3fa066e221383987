/* test: a bouncing ball animated with delay until a key is hit; no keys
   are scripted, so kbhit turns true after the idle time (3 s of virtual
   time, frames of 50 ms and 1 ms per kbhit poll)
   files: bounce.gif bounce.png
   frames: bounce.gif 59
   status: ok
   pixel: bounce.png 339 214 ff5555
*/
#include <graphics.h>
#include <conio.h>
#include <dos.h>

int main()
{
    int gd = DETECT, gm, x = 40, y = 40, dx = 5, dy = 3;
    initgraph(&gd, &gm, "");
    while (!kbhit()) {
        cleardevice();
        setcolor(WHITE);
        rectangle(0, 0, getmaxx(), getmaxy());
        setfillstyle(SOLID_FILL, LIGHTRED);
        fillellipse(x, y, 20, 20);
        x += dx;
        y += dy;
        if (x <= 20 || x >= getmaxx() - 20)
            dx = -dx;
        if (y <= 20 || y >= getmaxy() - 20)
            dy = -dy;
        delay(50);
    }
    closegraph();
    return 0;
}
