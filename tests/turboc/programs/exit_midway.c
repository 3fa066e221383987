/* test: exit() from a function after drawing; the screen is saved
   files: exit_midway.png exit_midway.txt
   txt: bye
   pixel: exit_midway.png 300 300 55ff55
   status: runtime_error
   report: "program_exit_code": 3
*/
#include <stdio.h>
#include <stdlib.h>
#include <graphics.h>

void finish(void)
{
    printf("bye");
    exit(3);
}

int main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setcolor(LIGHTGREEN);
    line(300, 0, 300, 479);
    finish();
    circle(100, 100, 50);
    return 0;
}
