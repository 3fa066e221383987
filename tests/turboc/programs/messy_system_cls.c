/* test: system("cls") and system("pause") as DOS had them, gets for a
   name, strupr and a main without a type
   stdin: ravi\n
   files: messy_system_cls-1.png messy_system_cls-2.png messy_system_cls.png messy_system_cls.txt
   txt: Name? ravi\nPress any key to continue . . . \nHELLO RAVI
   pixel: messy_system_cls-1.png 100 50 ffffff
   pixel: messy_system_cls-2.png 100 50 000000
*/
#include<stdio.h>
#include<string.h>
#include<stdlib.h>
#include<graphics.h>
main()
{
char name[40];
int gd=DETECT,gm;
initgraph(&gd,&gm,"C:\\TC\\BGI");
circle(100,100,50);
printf("Name? ");
gets(name);
system("pause");
system("cls");
printf("HELLO %s",strupr(name));
getch();
closegraph();
}
