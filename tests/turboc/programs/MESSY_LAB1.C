/* test: messy Turbo C style: upper-case file and include names, no
   spaces, void main, clrscr, a far pointer, random/randomize, getch at
   the end, the driver path of a DOS install
   files: MESSY_LAB1.png MESSY_LAB1.txt
   status: ok
   txt: Lab 1 - Shapes\nPress any key...
   pixel: MESSY_LAB1.png 320 140 ffff55
*/
#include<STDIO.H>
#include<CONIO.H>
#include<GRAPHICS.H>
#include<Stdlib.h>
#include<DOS.H>
void main()
{
int gd=DETECT,gm,i,r;
char far *msg="Hello";
clrscr();
initgraph(&gd,&gm,"C:\\TC\\BGI");
randomize();
printf("Lab 1 - Shapes\n");
setcolor(YELLOW);
circle(320,240,100);
for(i=0;i<20;i++){r=random(50);putpixel(10+r,400,WHITE);}
outtextxy(280,240,msg);
sound(440);delay(100);nosound();
printf("Press any key...");
getch();
closegraph();
}
