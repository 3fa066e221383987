#ifndef GFX_MEM_H
#define GFX_MEM_H
/* mem.h: Turbo C's memory block calls are string.h's. */
#include <string.h>
#endif
