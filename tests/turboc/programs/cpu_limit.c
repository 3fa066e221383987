/* test: a program that never ends stops at the CPU time limit, with the
   screen it drew saved
   gfxcc: --max-cpu 1
   status: limit cpu_time
   message: CPU time limit reached (1 s)
   files: cpu_limit.png
   pixel: cpu_limit.png 320 140 ffffff
*/
#include <graphics.h>

int main()
{
    int gd = DETECT, gm;
    volatile long n = 0;
    initgraph(&gd, &gm, "");
    circle(320, 240, 100);
    for (;;)
        n++;
}
