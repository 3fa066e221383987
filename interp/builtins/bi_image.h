#ifndef GFX_BI_IMAGE_H
#define GFX_BI_IMAGE_H
/*
 * bi_image: image values. An image value owns a BgiImage: RGBA pixels and,
 * for images copied from the screen with getimage, their BGI palette
 * indices (NULL index plane for loaded or computed images). Images print as
 * <image WxH> and have the fields width and height.
 */
#include "bgi/bgi.h"
#include "builtins.h"

extern const NativeKind bi_image_kind;

/* Wrap im (ownership passes to the value, even if this raises). */
Value bi_image_value(Interp *I, BgiImage *im);

/* Wrap an RGBA image (no index plane); ownership passes to the value. */
Value bi_image_from_rgba(Interp *I, RsImage *rgba);

/* The image of argument i (the signature must say image). */
BgiImage *bi_image_arg(Interp *I, BiArgs *a, int i);

/* The image of a value, or NULL if it is not an image. */
BgiImage *bi_image_of(Value v);

/* Field access on an image (width, height); false if not an image field. */
bool bi_image_field(Value v, const char *name, Value *out);

#endif
