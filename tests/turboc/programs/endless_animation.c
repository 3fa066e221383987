/* test: an animation that never ends stops at the frame limit with its
   GIF and screen saved
   gfxcc: --max-frames 40
   status: limit frames
   message: frame limit reached (40 frames)
   files: endless_animation.gif endless_animation.png
   frames: endless_animation.gif 40
*/
#include <graphics.h>
#include <dos.h>

int main()
{
    int gd = DETECT, gm, x = 0;
    initgraph(&gd, &gm, "");
    for (;;) {
        cleardevice();
        circle(x % 640, 240, 30);
        x += 8;
        delay(30);
    }
}
