#ifndef GFX_FSTREAM_H
#define GFX_FSTREAM_H
/* fstream.h: the standard file streams, names outside std as Borland had them. */
#include "iostream.h"
#include <fstream>
#endif
