/* codec_version: versions of libpng, zlib, libdeflate, giflib and libjpeg
 * (see codec_version.h). */
#include "codec/codec_version.h"

#include <png.h>
#include <stdio.h>
#include <string.h>
#include <zlib.h>
#include <gif_lib.h>
#include <jpeglib.h>
#include <jerror.h>
#include <libdeflate.h>

#define GFX_STR(x) #x
#define GFX_XSTR(x) GFX_STR(x)

static void set(RsLibVersion *v, const char *name, const char *built, const char *running)
{
    v->name = name;
    snprintf(v->built, sizeof v->built, "%s", built);
    snprintf(v->running, sizeof v->running, "%s", running);
}

/* libjpeg says only its API version at run time ("6b  27-Mar-1998"): the
 * first word of it. */
static void jpeg_running(char *buf, size_t cap)
{
    struct jpeg_error_mgr err;
    jpeg_std_error(&err);
    const char *v = JMSG_VERSION < err.last_jpeg_message ? err.jpeg_message_table[JMSG_VERSION]
                                                        : "";
    snprintf(buf, cap, "API %.*s", (int)strcspn(v, " "), v);
}

int codec_lib_versions(RsLibVersion *out, int cap)
{
    char jpeg_built[64], jpeg_run[64];
#ifdef LIBJPEG_TURBO_VERSION
    snprintf(jpeg_built, sizeof jpeg_built, "libjpeg-turbo %s, API %d",
             GFX_XSTR(LIBJPEG_TURBO_VERSION), JPEG_LIB_VERSION);
#else
    snprintf(jpeg_built, sizeof jpeg_built, "API %d", JPEG_LIB_VERSION);
#endif
    jpeg_running(jpeg_run, sizeof jpeg_run);
    RsLibVersion all[5];
    set(&all[0], "libpng", PNG_LIBPNG_VER_STRING, png_get_libpng_ver(NULL));
    set(&all[1], "zlib", ZLIB_VERSION, zlibVersion());
    set(&all[2], "libdeflate", LIBDEFLATE_VERSION_STRING, ""); /* (no run-time query) */
    set(&all[3], "giflib",
        GFX_XSTR(GIFLIB_MAJOR) "." GFX_XSTR(GIFLIB_MINOR) "." GFX_XSTR(GIFLIB_RELEASE), "");
    set(&all[4], "libjpeg", jpeg_built, jpeg_run);
    int n = cap < 5 ? cap : 5;
    memcpy(out, all, sizeof all[0] * (size_t)(n > 0 ? n : 0));
    return n > 0 ? n : 0;
}
