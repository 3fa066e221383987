#ifndef GFX_IOSTREAM_H
#define GFX_IOSTREAM_H
/* iostream.h: Borland C++'s pre-standard streams are the standard ones,
 * with the std names visible as they were before namespaces. */
#include <iostream>
#include <iomanip>
using namespace std;
#endif
