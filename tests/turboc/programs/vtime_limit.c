/* test: a menu loop that never exits: once the keys run out each getch
   waits 3 s of virtual time and returns Esc, until the virtual-time limit
   gfxcc: --keys "a" --max-vtime 10
   status: limit wall_time
   message: virtual time limit reached (10 s)
   txt: a27 27 27 
*/
#include <stdio.h>
#include <conio.h>

int main()
{
    int c;
    for (;;) {
        c = getch();
        if (c == 'a')
            printf("a");
        else
            printf("%d ", c);
    }
}
