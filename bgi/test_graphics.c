/* Tests of the graphics.h C API (global state, buffers, PNG on closegraph). */
#include "check.h"
#include "graphics.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

static void test_before_init(void)
{
    line(0, 0, 10, 10);
    CHECK_INT(graphresult(), grNoInitGraph);
    CHECK_INT(graphresult(), grOk);
}

static void test_basics(void)
{
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    CHECK_INT(gd, VGA);
    CHECK_INT(gm, VGAHI);
    CHECK_INT(graphresult(), grOk);
    CHECK_INT(getmaxx(), 639);
    CHECK_INT(getmaxy(), 479);
    CHECK_INT(getcolor(), WHITE);
    putpixel(3, 4, 17); /* low 4 bits: BLUE */
    CHECK_INT(getpixel(3, 4), BLUE);
    putpixel(5, 4, COLOR(1, 2, 3));
    CHECK_INT(getpixel(5, 4), COLOR(1, 2, 3));
    setcolor(YELLOW);
    line(10, 10, 20, 10);
    CHECK_INT(getpixel(15, 10), YELLOW);
    /* getimage/putimage through a malloc'ed buffer of imagesize bytes */
    unsigned n = imagesize(10, 10, 20, 11);
    CHECK_INT(n, 4 + 5 * 11 * 2);
    void *buf = malloc(n);
    getimage(10, 10, 20, 11, buf);
    putimage(100, 100, buf, XOR_PUT);
    CHECK_INT(getpixel(105, 100), YELLOW);
    putimage(100, 100, buf, XOR_PUT);
    CHECK_INT(getpixel(105, 100), BLACK);
    free(buf);
    struct palettetype pal;
    getpalette(&pal);
    CHECK_INT(pal.size, 16);
    CHECK_INT(pal.colors[BROWN], EGA_BROWN);
    CHECK_INT(getdefaultpalette()->colors[WHITE], EGA_WHITE);
    struct linesettingstype ls;
    setlinestyle(DOTTED_LINE, 0, THICK_WIDTH);
    getlinesettings(&ls);
    CHECK(ls.linestyle == DOTTED_LINE && ls.thickness == THICK_WIDTH);
    setlinestyle(9, 0, 1);
    CHECK_INT(graphresult(), grError);
    CHECK_INT(textwidth("abc"), 24);
    CHECK_INT(kbhit(), 0);
    CHECK_INT(getch(), 27);
    int hits = 0;
    for (int i = 0; i < 200; i++)
        hits += kbhit();
    CHECK(hits > 0);
}

static void test_closegraph_png(void)
{
    setenv("GFX_BGI_OUT", "bgi_test_graphics.png", 1);
    unlink("bgi_test_graphics.png");
    closegraph();
    struct stat sb;
    CHECK(stat("bgi_test_graphics.png", &sb) == 0 && sb.st_size > 100);
    unlink("bgi_test_graphics.png");
    /* a window of any size */
    CHECK_INT(initwindow(320, 200), 0);
    CHECK_INT(getmaxx(), 319);
    setenv("GFX_BGI_OUT", "no-such-dir/x.png", 1);
    closegraph();
    CHECK_INT(graphresult(), grIOerror);
}

int main(void)
{
    test_before_init();
    test_basics();
    test_closegraph_png();
    return check_done("bgi_test_graphics");
}
