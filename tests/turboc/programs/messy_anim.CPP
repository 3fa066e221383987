/* test: messy Borland C++: #include "graphics.h" in quotes, an animation
   until kbhit with a key that arrives after 1 s of virtual time, the
   loop counter used after the loop, int86 asking for a mouse (20 frames
   of the loop, and the last screen)
   gfxcc: --keys "1s q"
   files: messy_anim-1.png messy_anim-2.png messy_anim-3.png messy_anim.gif messy_anim.png messy_anim.txt
   frames: messy_anim.gif 21
   txt: no mouse\nframes 20 key q\n
*/
#include"graphics.h"
#include<conio.h>
#include<dos.h>
#include<stdio.h>
int main(){
int gd=DETECT,gm;
union REGS in,out;
initgraph(&gd,&gm,"");
in.x.ax=0;int86(0x33,&in,&out);
if(out.x.ax==0)printf("no mouse\n");
for(int i=0;!kbhit();i++){cleardevice();rectangle(10+i*5,100,60+i*5,150);delay(49);}
char c=getch();
printf("frames %d key %c\n",i,c);
closegraph();
return 0;}
