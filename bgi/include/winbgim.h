#ifndef GFX_WINBGIM_H
#define GFX_WINBGIM_H
/* winbgim.h: WinBGIm programs use the same graphics.h. */
#include "graphics.h"
#include "conio.h"
#endif
