/* main: the gfxlab program. Everything happens in cli.c. */
#include "cli.h"

int main(int argc, char **argv)
{
    return gfx_main(argc, argv);
}
