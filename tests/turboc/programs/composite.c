/* test: a composite transform (rotation about a pivot as a matrix
   product), the matrix printed on the graphics screen
   files: composite.png composite.txt
   txt: Rotation by 90 about (320,240):\n -0.00  -1.00 560.00\n  1.00  -0.00 -80.00\n  0.00   0.00   1.00\n
   pixel: composite.png 320 140 ffffff
   pixel: composite.png 420 240 55ffff
   sha256: composite.png f45780814897b8288d587fe37915b295f15ac58aa9f0ac4379ba452f1ac85fed
*/
#include <stdio.h>
#include <math.h>
#include <graphics.h>
#include <conio.h>

void mul(float a[3][3], float b[3][3], float r[3][3])
{
    int i, j, k;
    float t[3][3];
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            t[i][j] = 0;
            for (k = 0; k < 3; k++)
                t[i][j] += a[i][k] * b[k][j];
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            r[i][j] = t[i][j];
}

int main()
{
    int gd = DETECT, gm, i;
    float a = 90 * M_PI / 180, px = 320, py = 240;
    float t1[3][3] = {{1, 0, px}, {0, 1, py}, {0, 0, 1}};
    float r[3][3] = {{cos(a), -sin(a), 0}, {sin(a), cos(a), 0}, {0, 0, 1}};
    float t2[3][3] = {{1, 0, -px}, {0, 1, -py}, {0, 0, 1}};
    float m[3][3];
    initgraph(&gd, &gm, "");
    mul(t1, r, m);
    mul(m, t2, m);
    printf("Rotation by 90 about (320,240):\n");
    for (i = 0; i < 3; i++)
        printf("%6.2f %6.2f %6.2f\n", m[i][0], m[i][1], m[i][2] + 0.0);
    line(320, 240, 320, 140);
    setcolor(LIGHTCYAN);
    line(m[0][0] * 320 + m[0][1] * 240 + m[0][2], m[1][0] * 320 + m[1][1] * 240 + m[1][2],
         m[0][0] * 320 + m[0][1] * 140 + m[0][2] + 0.5, m[1][0] * 320 + m[1][1] * 140 + m[1][2] + 0.5);
    getch();
    closegraph();
    return 0;
}
