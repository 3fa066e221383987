/* bi_3d: (domain being written) */
#include "builtins.h"

int bi_3d_init(Interp *I)
{
    (void)I;
    return 0;
}

void bi_3d_free(Interp *I)
{
    (void)I;
}

void bi_3d_mark(Interp *I)
{
    (void)I;
}

const Builtin bi_3d_table[] = {
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_3d_consts[] = {
    {NULL, {0}, NULL},
};
