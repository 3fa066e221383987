/* version: `gfxlab --version` (see version.h). */
#include "version.h"

#include "codec/codec_version.h"
#include "text/text_version.h"

#ifdef GFX_HAVE_EDITLINE
#include <histedit.h>
#endif
#ifdef GFX_HAVE_SDL2
#include "window.h"

#include <SDL.h>
#endif

#ifndef GFX_VERSION
#error "GFX_VERSION is set by CMakeLists.txt from the project version"
#endif

const char *gfx_version(void)
{
    return GFX_VERSION;
}

static void write_lib(FILE *f, const RsLibVersion *v)
{
    if (v->running[0])
        fprintf(f, "  %-10s %-29s running %s\n", v->name, v->built, v->running);
    else
        fprintf(f, "  %-10s %s\n", v->name, v->built);
}

/* The libraries of the interpreter itself: libedit, SDL2. */
static int interp_libs(RsLibVersion *out)
{
    int n = 0;
    (void)out; /* a build with neither (the browser's) lists none */
#ifdef GFX_HAVE_EDITLINE
    out[n].name = "libedit";
    snprintf(out[n].built, sizeof out[n].built, "API %d.%d", LIBEDIT_MAJOR, LIBEDIT_MINOR);
    out[n].running[0] = 0;
    n++;
#endif
#ifdef GFX_HAVE_SDL2
    SDL_version built;
    SDL_VERSION(&built);
    int running[3];
    out[n].name = "SDL2";
    snprintf(out[n].built, sizeof out[n].built, "%d.%d.%d", built.major, built.minor,
             built.patch);
    out[n].running[0] = 0;
    if (win_sdl_version(running)) /* opened only when asked for (window.c) */
        snprintf(out[n].running, sizeof out[n].running, "%d.%d.%d", running[0], running[1],
                 running[2]);
    n++;
#endif
    return n;
}

void gfx_write_version(FILE *f)
{
    RsLibVersion libs[16];
    int n = codec_lib_versions(libs, 12);
    txt_lib_version(&libs[n++]);
    n += interp_libs(libs + n);
    fprintf(f, "gfxlab %s\n", GFX_VERSION);
    fputs("built with (the version of its headers, and the loaded library's where it says):\n",
          f);
    for (int i = 0; i < n; i++)
        write_lib(f, &libs[i]);
    fprintf(f, "fonts: %s (DejaVu)\n", txt_default_font_dir());
}
