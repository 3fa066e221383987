#ifndef GFX_LIBVER_H
#define GFX_LIBVER_H
/*
 * libver: the version of a library the runtime is built with, as the
 * headers said at build time and as the library says at run time (for
 * `gfxlab --version`). Filled in by the folder that uses the library
 * (codec_lib_versions in codec/, txt_lib_version in text/).
 */

typedef struct RsLibVersion {
    const char *name;  /* "libpng", "zlib", ... (a string constant) */
    char built[64];    /* the headers' version when gfxlab was built */
    char running[64];  /* the loaded library's own, "" when it cannot say */
} RsLibVersion;

#endif
