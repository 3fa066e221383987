#ifndef GFX_CODEC_VERSION_H
#define GFX_CODEC_VERSION_H
/* codec_version: the versions of the image libraries the codecs use
 * (libpng, zlib, giflib, libjpeg), at build time and at run time. */
#include "core/libver.h"

/* Fill out[0..cap) with one entry per library; returns how many. */
int codec_lib_versions(RsLibVersion *out, int cap);

#endif
