/* conio.h shim for Turbo C lab programs: getch and kbhit come from graphics.h. */
#ifndef GFX_CONIO_H
#define GFX_CONIO_H
#include "graphics.h"
#endif
