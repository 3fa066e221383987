#ifndef GFX_VERSION_INFO_H
#define GFX_VERSION_INFO_H
/*
 * version: gfxlab's version and the libraries it was built with.
 *
 * The version is set in one place, the project() line of CMakeLists.txt,
 * and reaches the code as the string literal GFX_VERSION (a compile
 * definition of gfx_interp; "0.1.0"). Code that needs it as a value calls
 * gfx_version(); code that builds a string constant may use GFX_VERSION.
 */
#include <stdio.h>

/* The version, e.g. "0.1.0". */
const char *gfx_version(void);

/* What `gfxlab --version` prints: the version line, then each library at
 * build time and, where the library says, at run time, then the font
 * folder. */
void gfx_write_version(FILE *f);

#endif
