/* test: a menu driven by getch over several screens; scripted keys pick
   the circle, the rectangle, an invalid key, then exit
   gfxcc: --keys "1 SPACE 2 SPACE x SPACE 4"
   files: menu_screens-1.png menu_screens-2.png menu_screens-3.png menu_screens-4.png menu_screens-5.png menu_screens-6.png menu_screens-7.png menu_screens.png menu_screens.txt
   differ: menu_screens-1.png menu_screens-3.png
   same: menu_screens-7.png menu_screens.png
   differ: menu_screens-2.png menu_screens-4.png
   pixel: menu_screens-2.png 420 240 ffff55
   pixel: menu_screens-4.png 200 150 55ffff
   txt: MENU\n1. Circle\n2. Rectangle\n3. Ellipse\n4. Exit\nYour choice: 1MENU\n1. Circle\n2. Rectangle\n3. Ellipse\n4. Exit\nYour choice: 2MENU\n1. Circle\n2. Rectangle\n3. Ellipse\n4. Exit\nYour choice: xInvalid choice!MENU\n1. Circle\n2. Rectangle\n3. Ellipse\n4. Exit\nYour choice: 4
*/
#include <stdio.h>
#include <conio.h>
#include <graphics.h>
#include <stdlib.h>

int main()
{
    int gd = DETECT, gm;
    char ch;
    initgraph(&gd, &gm, "");
    do {
        cleardevice();
        gotoxy(30, 10);
        printf("MENU\n");
        printf("1. Circle\n2. Rectangle\n3. Ellipse\n4. Exit\n");
        printf("Your choice: ");
        ch = getche();
        cleardevice();
        switch (ch) {
        case '1': setcolor(YELLOW); circle(320, 240, 100); break;
        case '2': setcolor(LIGHTCYAN); rectangle(200, 150, 440, 330); break;
        case '3': ellipse(320, 240, 0, 360, 150, 80); break;
        case '4': break;
        default: printf("Invalid choice!"); break;
        }
        if (ch != '4')
            getch();
    } while (ch != '4');
    closegraph();
    return 0;
}
