/* dos.h shim for Turbo C lab programs: delay comes from graphics.h. */
#ifndef GFX_DOS_H
#define GFX_DOS_H
#include "graphics.h"
#endif
