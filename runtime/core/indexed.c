/* indexed: palette images shared by the quantizer and the palette writers. */
#include "indexed.h"

void rs_indexed_free(RsCtx *ctx, RsIndexed *im)
{
    if (!im)
        return;
    rs_free(ctx, im->px);
    rs_free(ctx, im);
}
