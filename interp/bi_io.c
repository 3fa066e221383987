/* bi_io: (domain being written) */
#include "builtins.h"

int bi_io_init(Interp *I)
{
    (void)I;
    return 0;
}

void bi_io_free(Interp *I)
{
    (void)I;
}

void bi_io_mark(Interp *I)
{
    (void)I;
}

const Builtin bi_io_table[] = {
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_io_consts[] = {
    {NULL, {0}, NULL},
};

void bi_io_save_png(Interp *I, BiArgs *a, const char *full)
{
    (void)a;
    if (bi_save_png(I, full) != RS_OK)
        interp_raise(I, 74, a->node[0], "save: %s", I->rs.err);
}
