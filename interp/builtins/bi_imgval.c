/* bi_imgval: image values (see bi_image.h). */
#include "bi_image.h"

#include <string.h>

static void image_free(Interp *I, void *data)
{
    bgi_image_free(&I->rs, data);
}

const NativeKind bi_image_kind = {"image", image_free, NULL};

static size_t image_bytes(const BgiImage *im)
{
    return (size_t)im->w * (size_t)im->h * (im->index ? 5 : 4);
}

Value bi_image_value(Interp *I, BgiImage *im)
{
    interp_hold(I, im, image_free); /* freed by the error boundary if wrapping fails */
    Value v = val_native(I, &bi_image_kind, im, image_bytes(im));
    interp_release(I);
    return v;
}

Value bi_image_from_rgba(Interp *I, RsImage *rgba)
{
    BgiImage *im = rs_calloc(&I->rs, 1, sizeof *im);
    if (!im) {
        rs_image_free(&I->rs, rgba);
        interp_rs_fail(I, RS_ERR);
    }
    im->w = rgba->w;
    im->h = rgba->h;
    im->rgba = rgba;
    return bi_image_value(I, im);
}

BgiImage *bi_image_of(Value v)
{
    return val_native_data(v, &bi_image_kind);
}

BgiImage *bi_image_arg(Interp *I, BiArgs *a, int i)
{
    BgiImage *im = bi_image_of(a->v[i]);
    if (!im)
        bi_arg_error(I, a, i, "image expected, got %s", val_type_name(a->v[i]));
    return im;
}

bool bi_image_field(Value v, const char *name, Value *out)
{
    BgiImage *im = bi_image_of(v);
    if (!im)
        return false;
    if (strcmp(name, "width") == 0 || strcmp(name, "w") == 0)
        *out = val_num(im->w);
    else if (strcmp(name, "height") == 0 || strcmp(name, "h") == 0)
        *out = val_num(im->h);
    else
        return false;
    return true;
}
