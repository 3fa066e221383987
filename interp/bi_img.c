/* bi_img: (domain being written) */
#include "builtins.h"

int bi_img_init(Interp *I)
{
    (void)I;
    return 0;
}

void bi_img_free(Interp *I)
{
    (void)I;
}

void bi_img_mark(Interp *I)
{
    (void)I;
}

const Builtin bi_img_table[] = {
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_img_consts[] = {
    {NULL, {0}, NULL},
};
