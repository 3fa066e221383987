/* Unit tests of the image builtins (interp/builtins/image/bi_img*.c) for what scripts
 * cannot check: golden hashes of the four image examples (labs 10, 11, 13,
 * 14, whose pictures were looked at), clean-up after an error inside a
 * mask or adjustment block (the REPL goes on), and a clean "out of memory"
 * with nothing leaked when any allocation of an image script fails. */
#include "builtins.h"
#include "check.h"
#include "testpng.h"
#include "interp.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* The repository's examples/ folder, from this file's path. */
static void examples_dir(char *buf, size_t cap)
{
    snprintf(buf, cap, "%s", __FILE__);
    char *slash = strrchr(buf, '/');
    if (slash)
        *slash = 0; /* tests/unit */
    size_t n = strlen(buf);
    snprintf(buf + n, cap - n, "/../../examples");
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = 0;
    fclose(f);
    *len = (size_t)n;
    return s;
}

/* FNV-1a of the final composite (what canvas_hash() prints). */
static uint64_t composite_hash(Interp *I)
{
    RsImage *im = img_doc_composite(&I->rs, interp_doc(I));
    if (!im)
        return 0;
    uint64_t h = test_image_hash(im);
    rs_image_free(&I->rs, im);
    return h;
}

/* Run examples/NAME.gfx as the CLI would (paths against examples/, output
 * into ./out-NAME) and compare the final picture's hash. */
static void check_example(const char *name, uint64_t want, const char *saved)
{
    char dir[1024], path[1200], out[256];
    examples_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/%s.gfx", dir, name);
    snprintf(out, sizeof out, "out-%s", name);
    mkdir(out, 0755);
    size_t len;
    char *src = slurp(path, &len);
    CHECK(src != NULL);
    if (!src)
        return;
    Interp *I = interp_new(NULL);
    FILE *devnull = fopen("/dev/null", "w");
    I->out = devnull;
    CHECK_INT(interp_set_files(I, out, dir, false), 0);
    int rc = interp_run(I, path, src, len, false);
    CHECK_INT(rc, 0);
    if (rc)
        fprintf(stderr, "%s: %s\n", name, I->err.msg);
    uint64_t h = composite_hash(I);
    if (h != want)
        fprintf(stderr, "%s: composite hash %016llx\n", name, (unsigned long long)h);
    CHECK(h == want);
    char file[512];
    snprintf(file, sizeof file, "%s/%s", out, saved);
    CHECK(access(file, R_OK) == 0);
    fclose(devnull);
    interp_free(I);
    free(src);
}

/* The hashes are of the pictures as they were looked at (FreeType's DejaVu
 * fonts from Debian draw the text in them). */
static void test_examples(void)
{
    check_example("lab10_enhance", 0x0aad5ac0ea86bf6bULL, "lab10_enhanced.png");
    check_example("lab11_gray", 0x57285fdaaa27f6ebULL, "lab11_gray.png");
    check_example("lab13_layers_filters", 0x3567dc95ac2d88a8ULL, "lab13_layers_filters.png");
    check_example("lab14_effects_modes", 0xff59564c7728e7edULL, "lab14_effects_modes.png");
}

/* Run src (REPL style: state is kept between calls) and return what it
 * printed, in buf. */
static int run_capture(Interp *I, const char *src, char *buf, size_t cap)
{
    FILE *f = fmemopen(buf, cap, "w");
    I->out = f;
    int rc = interp_run(I, "<repl>", src, strlen(src), true);
    fclose(f);
    I->out = stdout;
    return rc;
}

/* An error inside a mask block leaves no hidden layer behind, and one
 * inside an adjustment block does not keep recording adjustments. */
static void test_block_errors(void)
{
    Interp *I = interp_new(NULL);
    char out[512];
    CHECK_INT(run_capture(I, "canvas(2, 1)\nlayer(\"a\") { }\n", out, sizeof out), 0);
    CHECK_INT(run_capture(I, "mask(\"a\") { circle(1, 1, 1); error(\"boom\") }\n", out, sizeof out),
              70);
    CHECK(strstr(I->err.msg, "boom") != NULL);
    memset(out, 0, sizeof out);
    CHECK_INT(run_capture(I, "print(layers(), current_layer())\n", out, sizeof out), 0);
    CHECK_STR(out, "[\"background\", \"a\"] a\n"); /* mask("a") made "a" current */
    CHECK_INT(run_capture(I, "adjustment(\"adj\") { negate(); error(\"boom\") }\n", out, sizeof out),
              70);
    memset(out, 0, sizeof out);
    CHECK_INT(run_capture(I, "layer(\"background\")\nputpixel(0, 0, rgb(10, 20, 30))\nnegate()\n"
                             "print(getpixel(0, 0))\n", out, sizeof out), 0);
    CHECK_STR(out, "#f5ebe1\n");
    /* the layer the failed adjustment block made stays, with no adjustment yet */
    memset(out, 0, sizeof out);
    CHECK_INT(run_capture(I, "print(layers())\n", out, sizeof out), 0);
    CHECK_STR(out, "[\"background\", \"a\", \"adj\"]\n");
    /* a layer block left by an error: the previous layer is current again */
    CHECK_INT(run_capture(I, "layer(\"a\") { error(\"boom\") }\n", out, sizeof out), 70);
    memset(out, 0, sizeof out);
    CHECK_INT(run_capture(I, "print(current_layer())\n", out, sizeof out), 0);
    CHECK_STR(out, "background\n");
    interp_free(I);
}

/* Fail allocation N for every N until the script succeeds: a clean "out
 * of memory" every time, and nothing leaks (ASan). Records such as
 * histogram()'s counts are left out: val_record leaked its block when
 * wrapping it failed (fixed in value.c by interp_hold). */
static void test_oom(void)
{
    char dir[1024], src[2048];
    examples_dir(dir, sizeof dir); /* .../examples: the fixtures are in ../tests/lang/image/data */
    const char *fmt =
        "canvas(8, 8)\nlayer(\"a\") { background(RED) }\n"
        "mask(\"a\") { fill(WHITE); circle(4, 4, 2) }\n"
        "gaussian_blur(1)\nselect_ellipse(4, 4, 3)\nlevels(black: 10)\nfade(0.5)\n"
        "adjustment(\"x\") { negate(); curves([(0, 0), (128, 100), (255, 255)]) }\n"
        "let ch = channels(space: \"cmyk\")\nlet m = merge(ch, space: \"cmyk\")\n"
        "let p = histogram(plot: true)\nmode(\"indexed\", colors: 4)\n"
        "duplicate_layer(\"a\")\nmerge_down(\"a copy\")\ndrop_shadow(layer: \"a\")\nflatten()\n"
        "let f = load_frames(\"%s/../tests/lang/image/data/anim.gif\")\n"
        "image(f[1], fit: \"cover\")\nprint(len(ch), len(f), snapshot())\n";
    snprintf(src, sizeof src, fmt, dir);
    int failures = 0, ok_at = 0;
    for (uint64_t n = 1; n < 20000 && !ok_at; n++) {
        Interp *I = interp_new(NULL);
        FILE *devnull = fopen("/dev/null", "w");
        I->out = devnull;
        I->fail_at = I->alloc_count + n;
        int rc = interp_run(I, "oom.gfx", src, strlen(src), false);
        if (rc == 0) {
            ok_at = (int)n;
        } else {
            failures++;
            CHECK_INT(rc, 70);
            if (!strstr(I->err.msg, "out of memory")) {
                fprintf(stderr, "allocation %d: %s\n", (int)n, I->err.msg);
                CHECK(0);
            }
        }
        fclose(devnull);
        interp_free(I);
    }
    CHECK(ok_at > 50);
    CHECK(failures == ok_at - 1);
}

int main(void)
{
    test_block_errors();
    test_oom();
    test_examples();
    return check_done("in_img");
}
