/* test: a crash (null pointer) after drawing: the screen drawn so far is
   saved, and the report says which signal
   files: crash_after_drawing.png
   status: signal SIGSEGV
   pixel: crash_after_drawing.png 150 100 ffffff
*/
#include <graphics.h>
#include <stdio.h>

int main()
{
    int gd = DETECT, gm;
    int *p = NULL;
    initgraph(&gd, &gm, "");
    circle(100, 100, 50);
    *p = 1;
    return 0;
}
