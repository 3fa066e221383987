#ifndef GFX_CONFINE_H
#define GFX_CONFINE_H
/*
 * confine: the one way runtime/ opens files — every file a run reads or
 * writes, for the language and for the C API alike, is opened here.
 *
 * A context may carry a file policy (ctx->files, an RsFiles). Without one,
 * paths are used as given (relative to the current directory). With one:
 *   - a file that is read is looked up in the output folder, then the
 *     script's folder, then the sample images (the first that has it);
 *     an absolute path is used as it is;
 *   - a file that is written goes to the output folder;
 *   - under the sandbox (strict) a path must be relative, without "..",
 *     and every folder and file on its way is opened with O_NOFOLLOW, so
 *     no symbolic link is followed; a file read must be a regular file
 *     with no other name (a hard link could lead anywhere);
 *   - names holding control characters (a newline) are always refused;
 *   - the number of files written and their total size are limited, and
 *     every file written is listed (RsOutput) for the run's report.
 *
 * Writes are atomic: the bytes go to a temporary file ".gfxlab-tmp-*" in
 * the target's folder, renamed over the target only when complete (and only
 * while no limit of the run has been reached), so a failed, stopped or
 * interrupted write never leaves a partial file. A temporary file left by a
 * killed process is removed by the next write into that folder.
 *
 * Ownership: the caller owns an RsFiles (rs_files_new / rs_files_free) and
 * points ctx->files at it; it copies the folder names it is given.
 */
#include "rs.h"

#include <stdbool.h>
#include <stdio.h>

/* A file the run wrote. */
typedef struct RsOutput {
    char *path;        /* relative to the output folder (as given if outside it) */
    uint64_t bytes;    /* its size */
    bool implicit;     /* written as the run's implicit output */
} RsOutput;

/* Told of every file written (removed false) or removed again (true). */
typedef void (*RsOutputFn)(void *ud, const RsOutput *o, bool removed);

typedef struct RsFiles {
    bool strict;            /* the sandbox rules above */
    bool discard;           /* writes succeed but keep nothing (a preview run) */
    bool implicit;          /* files written now are the implicit output */
    char *dir[3];           /* output folder, script's folder, sample images; "" is the
                               current directory, NULL none (owned) */
    long max_files;         /* distinct files a run may write, 0 = no limit */
    uint64_t max_bytes;     /* their total size, 0 = no limit */
    uint64_t bytes;         /* total size of the files listed */
    RsOutput *out;          /* every file written, in order (owned) */
    int nout, cap_out;
    RsOutputFn on_output;   /* or NULL */
    void *on_output_ud;
    uint64_t cleaned[16][2];/* folders (device, inode) cleared of stale temporaries */
    int ncleaned;
} RsFiles;

enum { RS_DIR_OUT = 0, RS_DIR_SCRIPT = 1, RS_DIR_SAMPLES = 2 };

/* {====== The policy ======} */

/* A policy writing to out_dir and reading from out_dir, script_dir and
 * samples_dir ("" is the current directory; script_dir and samples_dir may
 * be NULL). NULL when out of memory. */
RsFiles *rs_files_new(RsCtx *ctx, const char *out_dir, const char *script_dir,
                      const char *samples_dir, bool strict);
void rs_files_free(RsCtx *ctx, RsFiles *f);

/* Check a name a caller was given: not empty, no control characters, and
 * under the sandbox relative and without "..". RS_OK, or RS_ERR with
 * ctx->err saying why ("cannot <verb> 'x': ..."). */
int rs_check_name(RsCtx *ctx, const char *path, const char *verb);

/* {====== Reading ======} */

/* Open a regular file for reading through the lookup of the policy (see
 * above); verb words the error ("cannot <verb> 'x': No such file (looked in
 * out/, labs/ and the sample images)"). A descriptor, or -1 with ctx->err
 * set. *which (may be NULL) gets the RS_DIR_* folder it was found in, or -1
 * for an absolute path or no policy. */
int rs_open_read(RsCtx *ctx, const char *path, const char *verb, int *which);

/* The same as a stdio stream ("rb"), or NULL. */
FILE *rs_fopen_read(RsCtx *ctx, const char *path, const char *verb);

/* Read a whole file (at most max bytes) into an rs_malloc'd buffer (*n
 * bytes; one byte more is allocated and set to 0). NULL with ctx->err set. */
unsigned char *rs_read_file(RsCtx *ctx, const char *path, size_t max, const char *verb,
                            size_t *n);

/* {====== Writing ======} */

/* Open a temporary file beside path (in the output folder) for writing;
 * *tmp receives a handle (owned, released by rs_atomic_close). Checks the
 * name, the folders on the way and the file-count limit. NULL on failure
 * with ctx->err set (RS_STOP-worthy when ctx->stopped). */
FILE *rs_atomic_open(RsCtx *ctx, const char *path, char **tmp);

/* Finish an atomic write: close f and rename the temporary file over path
 * when ok is true and no limit of the run has been reached (checked now),
 * otherwise remove it. Releases tmp. Returns RS_OK, RS_ERR, or RS_STOP
 * when a limit was reached. */
int rs_atomic_close(RsCtx *ctx, FILE *f, char *tmp, const char *path, bool ok);

/* Remove a file the run wrote (path as given to rs_atomic_open) and drop
 * it from the list. RS_OK or RS_ERR. */
int rs_remove_output(RsCtx *ctx, const char *path);

/* Create the folder path (and its parents) in the output folder. RS_OK or
 * RS_ERR ("cannot create folder 'x': ..."). */
int rs_make_dirs(RsCtx *ctx, const char *path);

#endif
