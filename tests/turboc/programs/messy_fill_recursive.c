/* test: the student's own recursive 4-connected boundary fill with
   getpixel/putpixel, deep recursion included
   files: messy_fill_recursive.png
   pixel: messy_fill_recursive.png 200 200 ff55ff
   count: messy_fill_recursive.png ff55ff 39601
*/
#include<graphics.h>
#include<conio.h>
void bfill(int x,int y,int fill,int border)
{
 if(getpixel(x,y)!=border && getpixel(x,y)!=fill)
 {
  putpixel(x,y,fill);
  bfill(x+1,y,fill,border);
  bfill(x-1,y,fill,border);
  bfill(x,y+1,fill,border);
  bfill(x,y-1,fill,border);
 }
}
main()
{
 int gd=DETECT,gm;
 initgraph(&gd,&gm,"c:\\tc\\bgi");
 rectangle(100,100,300,300);
 bfill(200,200,LIGHTMAGENTA,WHITE);
 getch();
 closegraph();
 return 0;
}
