/* test: a program that does not compile: the report says where
   status: syntax_error
   message: expected
   report: "file": 
   report: "line": 11
*/
#include<graphics.h>
void main()
{
int gd=DETECT,gm;
initgraph(&gd,&gm,"")
circle(100,100,50);
}
