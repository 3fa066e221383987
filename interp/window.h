#ifndef GFX_WINDOW_H
#define GFX_WINDOW_H
/*
 * window: the picture in a real window, through SDL2 (built when CMake
 * finds it; Debian's libsdl2-dev). A thread of its own owns every SDL call
 * and keeps the window responsive while the REPL waits for a line or
 * --watch waits for a save.
 *
 * The window shows the canvas scaled by a whole factor (the largest that
 * fits 90% of the screen, at most 8; resizing the window keeps whole
 * factors, letterboxed), plays frames at their delays in a loop, shows the
 * mouse position in canvas coordinates in the title, and reads keys:
 * s saves the picture shown as NAME-window-N.png (the first N not taken)
 * in the save folder, space pauses or resumes frames, Left and Right step
 * through them, 1 to 8 set the factor, q or Escape close the window.
 *
 * Ownership: win_open returns a window that win_free closes (joining its
 * thread). Images passed to win_show belong to the window from then on,
 * also when it has been closed by the user.
 */
#include "core/image.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct GfxWindow GfxWindow;

/* True if this build has SDL2. */
bool win_supported(void);

/* The version of the SDL2 library that would be loaded (major, minor,
 * patch); false when the build has none or it cannot be loaded. */
bool win_sdl_version(int version[3]);

/* Open a window named after name, saving into save_dir ("" = the current
 * folder). NULL with a reason in err when it cannot be opened. It appears
 * with the first picture. */
GfxWindow *win_open(const char *name, const char *save_dir, char *err, size_t cap);

/* Show frames[0..n) (n = 1: a still) with their delays (hundredths of a
 * second); the window takes the images and the arrays' contents. */
void win_show(GfxWindow *w, RsImage **frames, const int *delays, int n);

/* False once the user has closed the window. */
bool win_is_open(GfxWindow *w);

/* Block until the user closes the window. */
void win_wait(GfxWindow *w);

/* Close the window (if still open) and free it; NULL is allowed. */
void win_free(GfxWindow *w);

#endif
