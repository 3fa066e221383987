#ifndef GFX_IOMANIP_H
#define GFX_IOMANIP_H
/* iomanip.h: the standard manipulators, names outside std as Borland had them. */
#include "iostream.h"
#endif
