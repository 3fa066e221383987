/* test: Borland C++ style: iostream.h, void main, cout and cin on the
   graphics screen, a loop variable used after its for (old for-scope)
   stdin: 5\n
   files: cpp_iostream.png cpp_iostream.txt
   txt: How many circles? 5\nDrew 5 circles, last i = 5\n
   status: ok
   pixel: cpp_iostream.png 370 240 ffffff
   pixel: cpp_iostream.png 470 240 ffffff
*/
#include <iostream.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, n;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    cout << "How many circles? ";
    cin >> n;
    for (int i = 0; i < n; i++)
        circle(320, 240, 50 + 25 * i);
    cout << "Drew " << n << " circles, last i = " << i << endl;
    getch();
    closegraph();
}
