/* test: settextstyle in each of Borland's fonts; textheight at charsize 4
   is Borland's (31, SMALL_FONT 9, the 8x8 font 32)
   files: stroked_fonts.png stroked_fonts.txt
   txt: 0:32 1:31 2:9 3:31 4:31 5:31 6:31 7:31 8:31 9:31 10:31 \n
   sha256: stroked_fonts.png d162e7ea84058fd1b3f04d9dbef44b7352853b7906529d754df9c57737d1a0e6
*/
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

int main()
{
    int gd = DETECT, gm, f;
    char *names[] = {"DEFAULT", "TRIPLEX", "SMALL", "SANS_SERIF", "GOTHIC", "SCRIPT",
                     "SIMPLEX", "TRIPLEX_SCR", "COMPLEX", "EUROPEAN", "BOLD"};
    initgraph(&gd, &gm, "");
    for (f = 0; f <= 10; f++) {
        settextstyle(f, HORIZ_DIR, 4);
        printf("%d:%d ", f, textheight("H"));
    }
    printf("\n");
    for (f = 0; f <= 10; f++) {
        setcolor(f + 5);
        settextstyle(f, HORIZ_DIR, f == SMALL_FONT ? 6 : 2);
        outtextxy(10, 20 + f * 40, names[f]);
        outtextxy(250, 20 + f * 40, "Turbo C 2.0");
    }
    settextstyle(TRIPLEX_FONT, VERT_DIR, 3);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    outtextxy(600, 240, "Vertical");
    getch();
    closegraph();
    return 0;
}
