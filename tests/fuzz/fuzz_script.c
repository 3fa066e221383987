/*
 * fuzz_script: libFuzzer target for the whole interpreter — the scanner,
 * parser, resolver and evaluator, and the builtins a script reaches — run
 * with small limits so that loops, recursion and huge canvases end as
 * ordinary errors. Any crash, leak, sanitizer report or hang is a bug.
 *
 * Build: cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DGFX_FUZZ=ON
 *        make -C build-fuzz fuzz_script
 * Run:   build-fuzz/fuzz_script -max_total_time=300 tests/fuzz/corpus examples tests/lang
 */
#include "interp.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    Limits lim = {0};
    lim.max_steps = 20000;
    lim.max_depth = 50;
    lim.max_memory = (size_t)64 << 20;
    lim.max_side = 256;
    lim.max_pixel_bytes = (size_t)1 << 20;
    Interp *I = interp_new(&lim);
    if (!I)
        return 0;
    FILE *devnull = fopen("/dev/null", "w");
    I->out = devnull;
    /* saves land here, or fail */
    if (interp_set_files(I, "/tmp/gfx-fuzz-out", "", false) != 0) {
        interp_free(I);
        fclose(devnull);
        return 0;
    }
    interp_run(I, "<fuzz>", (const char *)data, size, false);
    interp_free(I);
    fclose(devnull);
    return 0;
}
