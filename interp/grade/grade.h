#ifndef GFX_GRADE_H
#define GFX_GRADE_H
/*
 * grade: the two subcommands for tests and graders, dispatched by gfx_main
 * on argv[1]:
 *
 *   gfxlab compare A B [options]     how alike two images or GIFs are
 *                                    (exit 0 match, 1 differ, 2 unreadable
 *                                    or sizes differ, 64 usage)
 *   gfxlab grade SPEC SUBMISSION...  run each submission in a sandboxed
 *                                    child, score it against the spec, write
 *                                    the results (exit 0 graded, 64 usage,
 *                                    65 bad spec, 70 the reference failed,
 *                                    74 I/O)
 *
 * argv[0] is the subcommand's name. Both return the exit status.
 */
#include "image/compare.h"
#include "interp.h"

#include <stdio.h>

int gr_compare_main(int argc, char **argv);
int gr_grade_main(int argc, char **argv);

/* Every figure of a comparison as one JSON object (shared by compare --json
 * and the grading results). l may be NULL (no verdict is written). */
void gr_cmp_json(FILE *f, const CmpAnim *an, const CmpLimits *l);

/* The figures in one line of text ("56 of 2500 pixels differ (2.24%), ..."). */
void gr_cmp_summary(char *buf, size_t cap, const CmpAnim *an);

/* --probe EXPR... --probe-out FILE (gr_probe.c): after a run, evaluate each
 * expression in the script's globals and write their values as JSON
 * ({"results": [{"expr": E, "value": V} or {"expr": E, "error": M}]}).
 * 0, or -1 when FILE cannot be written. */
int gr_probe_write(Interp *I, const char *const *exprs, int n, const char *path);

/* The JSON form of a value (numbers exact; lists, points and transforms as
 * arrays; colours as "#rrggbb"; anything else as its printed form). */
void gr_value_json(Interp *I, FILE *f, Value v, int depth);

#endif
