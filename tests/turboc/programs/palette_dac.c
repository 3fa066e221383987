/* test: setrgbpalette on the VGA DAC's 0..63 scale (63 is full), and
   setbkcolor recolouring the background already drawn
   files: palette_dac.png
   pixel: palette_dac.png 100 100 ff0000
   pixel: palette_dac.png 300 100 aa5500
   pixel: palette_dac.png 500 100 282828
   pixel: palette_dac.png 5 5 0000aa
*/
#include <graphics.h>
#include <conio.h>

int main()
{
    int gd = DETECT, gm;
    struct palettetype pal;
    initgraph(&gd, &gm, "");
    setfillstyle(SOLID_FILL, RED);
    bar(50, 50, 150, 150);
    setfillstyle(SOLID_FILL, BROWN);
    bar(250, 50, 350, 150);
    setfillstyle(SOLID_FILL, DARKGRAY);
    bar(450, 50, 550, 150);
    getpalette(&pal);
    setrgbpalette(pal.colors[RED], 63, 0, 0);
    setrgbpalette(pal.colors[DARKGRAY], 10, 10, 10);
    setbkcolor(BLUE);
    getch();
    closegraph();
    return 0;
}
