#ifndef GFX_ALLOC_H
#define GFX_ALLOC_H
/* alloc.h: Turbo C's memory calls; far memory is ordinary memory here. */
#include <stdlib.h>
#define farmalloc(n) malloc(n)
#define farcalloc(n, s) calloc((n), (s))
#define farrealloc(p, n) realloc((p), (n))
#define farfree(p) free(p)
#define coreleft() 655360UL
#define farcoreleft() 655360UL
#endif
