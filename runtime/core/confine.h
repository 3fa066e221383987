#ifndef GFX_CONFINE_H
#define GFX_CONFINE_H
/*
 * confine: the one way runtime/ opens files.
 *
 * Files are written atomically: the bytes go to a temporary file in the
 * target's directory, which is renamed over the target only when complete,
 * so a failed or interrupted write never leaves a partial file.
 */
#include "rs.h"

#include <stdbool.h>
#include <stdio.h>

/* {====== Atomic files (shared by every writer) ======} */

/* Open a temporary file beside path for writing; *tmp receives its name
 * (owned, free with rs_free). NULL on failure with ctx->err set. */
FILE *rs_atomic_open(RsCtx *ctx, const char *path, char **tmp);

/* Finish an atomic write: close f and rename tmp over path when ok is true,
 * otherwise remove tmp. Frees tmp. Returns RS_OK or RS_ERR. */
int rs_atomic_close(RsCtx *ctx, FILE *f, char *tmp, const char *path, bool ok);

#endif
