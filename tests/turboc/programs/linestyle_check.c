/* test: setlinestyle refuses a thickness Turbo C refuses (grError, the
   style unchanged); dashed and thick lines
   files: linestyle_check.png linestyle_check.txt
   txt: thickness 2: -11, still 3\n
   pixel: linestyle_check.png 100 99 ffffff
   pixel: linestyle_check.png 100 101 ffffff
   pixel: linestyle_check.png 104 200 ffffff
   pixel: linestyle_check.png 105 200 000000
*/
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

int main()
{
    int gd = DETECT, gm, err;
    struct linesettingstype ls;
    initgraph(&gd, &gm, "");
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    line(50, 100, 600, 100);
    setlinestyle(DOTTED_LINE, 0, 2);
    err = graphresult();
    getlinesettings(&ls);
    gotoxy(1, 40);
    printf("thickness 2: %d, still %d\n", err, ls.thickness);
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    line(100, 200, 600, 200);
    getch();
    closegraph();
    return 0;
}
