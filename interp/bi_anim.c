/* bi_anim: (domain being written) */
#include "builtins.h"

int bi_anim_init(Interp *I)
{
    (void)I;
    return 0;
}

void bi_anim_free(Interp *I)
{
    (void)I;
}

void bi_anim_mark(Interp *I)
{
    (void)I;
}

const Builtin bi_anim_table[] = {
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_anim_consts[] = {
    {NULL, {0}, NULL},
};

void bi_anim_save_gif(Interp *I, BiArgs *a, const char *full)
{
    (void)full;
    bi_arg_error(I, a, 0, "GIF output is not available yet");
}
