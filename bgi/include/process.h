#ifndef GFX_PROCESS_H
#define GFX_PROCESS_H
/* process.h: exit, abort and system come from stdlib.h. */
#include <stdlib.h>
#endif
