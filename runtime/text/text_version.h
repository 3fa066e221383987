#ifndef GFX_TEXT_VERSION_H
#define GFX_TEXT_VERSION_H
/* text_version: FreeType's version at build time and at run time, and the
 * folder the text builtins look up font families in. */
#include "core/libver.h"

/* FreeType's entry. */
void txt_lib_version(RsLibVersion *out);

/* The default font folder (GFX_DEFAULT_FONT_DIR, set by the build). */
const char *txt_default_font_dir(void);

#endif
