/* test: extended keys come as DOS gives them (0, then the scan code),
   kbhit is true while a key waits, ungetch puts one back, bioskey
   gfxcc: --keys "UP LEFT F1 x ENTER 500ms y"
   txt: 0 72 0 75 0 59 kbhit=1 x x 13 late=0 bioskey=121\n
*/
#include <stdio.h>
#include <conio.h>
#include <bios.h>

int main()
{
    int i, c, d, e;
    for (i = 0; i < 6; i++)
        printf("%d ", getch());
    printf("kbhit=%d ", kbhit());
    c = getch();
    ungetch(c);
    d = getch();
    e = getch();
    printf("%c %c %d ", d, c, e);
    printf("late=%d ", kbhit());
    printf("bioskey=%d\n", bioskey(0));
    return 0;
}
