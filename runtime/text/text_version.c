/* text_version: FreeType's version and the font folder (see
 * text_version.h). */
#include "text/text_version.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <stdio.h>

#ifndef GFX_DEFAULT_FONT_DIR
#define GFX_DEFAULT_FONT_DIR "/usr/share/fonts/truetype/dejavu"
#endif

void txt_lib_version(RsLibVersion *out)
{
    out->name = "FreeType";
    snprintf(out->built, sizeof out->built, "%d.%d.%d", FREETYPE_MAJOR, FREETYPE_MINOR,
             FREETYPE_PATCH);
    out->running[0] = 0;
    FT_Library lib;
    if (FT_Init_FreeType(&lib) == 0) {
        FT_Int major, minor, patch;
        FT_Library_Version(lib, &major, &minor, &patch);
        snprintf(out->running, sizeof out->running, "%d.%d.%d", major, minor, patch);
        FT_Done_FreeType(lib);
    }
}

const char *txt_default_font_dir(void)
{
    return GFX_DEFAULT_FONT_DIR;
}
