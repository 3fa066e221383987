/*
 * fuzz_script: libFuzzer target for the whole interpreter — the scanner,
 * parser, resolver and evaluator, and the builtins a script reaches — run
 * with small limits so that loops, recursion and huge canvases end as
 * ordinary errors. Any crash, leak, sanitizer report or hang is a bug.
 *
 * Inputs of any length are run; tools/fuzz.sh lets libFuzzer grow them to
 * 64 KiB (-max_len=65536), past the 16 KiB flex keeps for one token.
 * The run is sandboxed: files are read from $GFX_FUZZ_DATA (tools/fuzz.sh
 * fills it with small images, meshes and a font, so load(), load_obj() and
 * font() reach real decoders) and written to a private folder only.
 *
 * Build and run: sh tools/fuzz.sh script 60
 */
#define _XOPEN_SOURCE 700 /* nftw */
#include "interp.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char dir[64];

static int remove_one(const char *p, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    remove(p);
    return 0;
}

static void remove_dir(void)
{
    nftw(dir, remove_one, 16, FTW_DEPTH | FTW_PHYS);
}

/* Where saves go: a folder of this process (fuzzing jobs run side by side),
 * removed with what the scripts saved when libFuzzer exits. */
static const char *out_dir(void)
{
    if (!dir[0]) {
        snprintf(dir, sizeof dir, "/tmp/gfx-fuzz-out-%ld", (long)getpid());
        mkdir(dir, 0700);
        atexit(remove_dir);
    }
    return dir;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    Limits lim = {0};
    lim.max_steps = 20000;
    lim.max_depth = 50;
    lim.max_memory = (size_t)64 << 20;
    lim.max_side = 256;
    lim.max_pixel_bytes = (size_t)1 << 20;
    lim.max_seconds = 5;
    Interp *I = interp_new(&lim);
    if (!I)
        return 0;
    FILE *devnull = fopen("/dev/null", "w");
    I->out = devnull;
    /* sandboxed: saves land in the scratch folder, reads come from the
     * data folder (images, meshes, a font) */
    const char *in = getenv("GFX_FUZZ_DATA");
    if (interp_set_files(I, out_dir(), in && in[0] ? in : out_dir(), true) != 0) {
        interp_free(I);
        fclose(devnull);
        return 0;
    }
    interp_run(I, "<fuzz>", (const char *)data, size, false);
    interp_free(I);
    fclose(devnull);
    return 0;
}
