/* Unit tests of interp/: value printing, equality, the GC and the
 * allocation funnel (fail the Nth allocation: a clean error, no leak),
 * and a PNG round trip of a drawn canvas read back with libpng. */
#include "builtins.h"
#include "check.h"
#include "testpng.h"
#include "interp.h"

#include <png.h>
#include <stdlib.h>
#include <unistd.h>

static const char *fmt(Interp *I, Value v)
{
    static char buf[256];
    StrBuf *sb = interp_scratch(I);
    val_format(I, sb, v, true);
    snprintf(buf, sizeof buf, "%s", sb->s ? sb->s : "");
    return buf;
}

static void test_numbers(void)
{
    char b[64];
    val_format_num(b, sizeof b, 6765);
    CHECK_STR(b, "6765");
    val_format_num(b, sizeof b, 0.1);
    CHECK_STR(b, "0.1");
    val_format_num(b, sizeof b, 1.0 / 3);
    CHECK_STR(b, "0.33333333333333");
    val_format_num(b, sizeof b, -0.0);
    CHECK_STR(b, "0");
    val_format_num(b, sizeof b, 1e300);
    CHECK_STR(b, "1e+300");
    val_format_num(b, sizeof b, 123456789012345678.0);
    CHECK_STR(b, "1.2345678901235e+17");
}

/* Values built inside a protected call (allocation may raise). */
static void build_values(Interp *I, void *ud)
{
    (void)ud;
    Value l = val_list(I, 0);
    interp_push(I, l);
    val_list_push(I, AS_LIST(l), val_num(1));
    val_list_push(I, AS_LIST(l), val_cstr(I, "two"));
    val_list_push(I, AS_LIST(l), val_point(I, 3, 4.5));
    CHECK_STR(fmt(I, l), "[1, \"two\", (3, 4.5)]");
    Value m = val_list(I, 0);
    interp_push(I, m);
    val_list_push(I, AS_LIST(m), val_num(1));
    val_list_push(I, AS_LIST(m), val_cstr(I, "two"));
    val_list_push(I, AS_LIST(m), val_point(I, 3, 4.5));
    CHECK(val_equal(I, l, m));
    val_list_push(I, AS_LIST(m), val_nil());
    CHECK(!val_equal(I, l, m));
    double id[9] = {1, 0, 10, 0, 1, 20, 0, 0, 1};
    CHECK_STR(fmt(I, val_xform(I, 2, id)), "[1  0  10]\n[0  1  20]\n[0  0   1]");
    Color red = {0xAA, 0, 0, 255, 4}, rgb = {0xAA, 0, 0, 255, COLOR_RGB};
    CHECK(val_equal(I, val_color(red), val_num(4)));
    CHECK(val_equal(I, val_color(red), val_color(rgb)));
    CHECK_STR(fmt(I, val_color(red)), "RED");
    CHECK_STR(fmt(I, val_color(rgb)), "#aa0000");
    interp_popn(I, 2);
}

static void test_values_and_gc(void)
{
    Interp *I = interp_new(NULL);
    CHECK_INT(interp_pcall(I, build_values, NULL), 0);
    size_t before = I->mem_used;
    interp_gc(I); /* the lists were popped: collected */
    CHECK(I->mem_used < before);
    interp_free(I);
}

/* Fail allocation N for every N until the script succeeds: each failure is
 * a clean "out of memory" error and nothing leaks (ASan checks leaks). */
static void test_oom(void)
{
    const char *src = "let l = []\nfor i in 0..50 { push(l, \"item \" + i) }\n"
                      "fn f(n) { return [n, (n, n)] }\nprint(len(l), f(2))\n";
    int failures = 0, ok_at = 0;
    for (uint64_t n = 1; n < 2000 && !ok_at; n++) {
        Interp *I = interp_new(NULL);
        FILE *devnull = fopen("/dev/null", "w");
        I->out = devnull;
        I->fail_at = I->alloc_count + n;
        int rc = interp_run(I, "oom.gfx", src, strlen(src), false);
        if (rc == 0)
            ok_at = (int)n;
        else {
            failures++;
            CHECK_INT(rc, 70);
            CHECK(strstr(I->err.msg, "out of memory") != NULL);
        }
        fclose(devnull);
        interp_free(I);
    }
    CHECK(ok_at > 10);
    CHECK(failures == ok_at - 1);
}


static void test_png_roundtrip(void)
{
    Interp *I = interp_new(NULL);
    const char *src = "canvas(5, 4)\nbackground(BLUE)\nputpixel(0, 0, WHITE)\n"
                      "putpixel(4, 3, #ff8800)\nputpixel(2, 1, rgba(255, 255, 255, 128))\n"
                      "save(\"in_values.png\")\n";
    CHECK_INT(interp_run(I, "png.gfx", src, strlen(src), false), 0);
    int w = 0, h = 0;
    uint8_t *px = test_read_png("in_values.png", &w, &h, NULL);
    CHECK(px != NULL);
    if (px) {
        CHECK_INT(w, 5);
        CHECK_INT(h, 4);
        const uint8_t *p = px;
        CHECK(p[0] == 255 && p[1] == 255 && p[2] == 255 && p[3] == 255);   /* WHITE */
        p = px + 4 * (3 * 5 + 4);
        CHECK(p[0] == 255 && p[1] == 0x88 && p[2] == 0 && p[3] == 255);    /* #ff8800 */
        p = px + 4 * (1 * 5 + 2);
        /* 50% white over BLUE (0,0,AA): (128*255 + 127*c) / 255 rounded */
        CHECK(p[0] == 128 && p[1] == 128 && p[2] == (128 * 255 + 127 * 0xAA + 127) / 255);
        p = px + 4 * (2 * 5 + 1);
        CHECK(p[0] == 0 && p[1] == 0 && p[2] == 0xAA && p[3] == 255);      /* BLUE */
        free(px);
    }
    unlink("in_values.png");
    interp_free(I);
}

int main(void)
{
    test_numbers();
    test_values_and_gc();
    test_oom();
    test_png_roundtrip();
    return check_done("in_values");
}
