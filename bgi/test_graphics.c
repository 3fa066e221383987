/* Tests of the graphics.h C API (global state, buffers, the screens kept
 * at closegraph, the virtual keyboard). */
#include "check.h"
#include "graphics.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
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
    /* no key script: a key read waits 3 s of virtual time, then gets Esc;
     * kbhit polls take 1 ms each, so the 3000th after that sees the next */
    CHECK_INT(kbhit(), 0);
    CHECK_INT(getch(), 27);
    int first = 0;
    for (int i = 1; i <= 4000 && !first; i++)
        if (kbhit())
            first = i;
    CHECK_INT(first, 3000);
    CHECK_INT(getch(), 27);
}

/* closegraph keeps the screen it closes (the getch above kept one). */
static void test_closegraph_png(void)
{
    unlink("bgi_test_graphics-2.png");
    putpixel(1, 1, WHITE);
    closegraph();
    CHECK_INT(graphresult(), grOk);
    struct stat sb;
    CHECK(stat("bgi_test_graphics-1.png", &sb) == 0 && sb.st_size > 100);
    CHECK(stat("bgi_test_graphics-2.png", &sb) == 0 && sb.st_size > 100);
    /* a window of any size (WinBGIm's title is accepted) */
    CHECK_INT(initwindow(320, 200, "title"), 0);
    CHECK_INT(getmaxx(), 319);
    CHECK_INT(initwindow(0, 200), -1);
    CHECK_INT(graphresult(), grError);
}

/* A screen that cannot be written: closegraph says grIOerror. */
static void test_closegraph_error(void)
{
    pid_t pid = fork();
    if (pid == 0) {
        setenv("GFX_TC_OUT", "no-such-dir", 1);
        int gd = DETECT, gm;
        initgraph(&gd, &gm, "");
        circle(10, 10, 5);
        closegraph();
        _exit(graphresult() == grIOerror ? 0 : 1);
    }
    int st;
    CHECK(waitpid(pid, &st, 0) == pid && WIFEXITED(st) && WEXITSTATUS(st) == 0);
}

int main(void)
{
    setenv("GFX_TC_OUT", ".", 1);
    setenv("GFX_TC_NAME", "bgi_test_graphics", 1);
    unsetenv("GFX_BGI_OUT");
    test_closegraph_error();
    test_before_init();
    test_basics();
    test_closegraph_png();
    return check_done("bgi_test_graphics");
}
