#ifndef GFX_WHERE_H
#define GFX_WHERE_H
/*
 * where: where gfxlab's own files are for the running program (the sample
 * images, the Turbo C headers and library), found from the program's own
 * location rather than from paths compiled in, so that
 *   - an installed tree works wherever it is copied (a DESTDIR, a USB
 *     stick): the files are at a fixed path relative to bin/;
 *   - a program in a build tree finds the source tree it was built from
 *     through the file gfxlab-source-tree that the build writes beside it.
 * Nothing here allocates; paths go into caller-sized buffers and a path
 * that does not fit is not used.
 */
#include <stdbool.h>
#include <stddef.h>

/* The folder of the running program (from /proc/self/exe, links
 * resolved) into buf. false if it cannot be known. */
bool rs_exe_dir(char *buf, size_t cap);

/* For a program in a build tree, the source tree it was built from (the
 * first line of gfxlab-source-tree beside the program or in the folder
 * above it, if it names a folder) into buf. false for an installed
 * program. */
bool rs_source_dir(char *buf, size_t cap);

/* dir/rel into buf, with links and '..' resolved, if it exists and is a
 * folder (want_dir) or a file (!want_dir). false otherwise. */
bool rs_find_under(const char *dir, const char *rel, bool want_dir, char *buf, size_t cap);

#endif
