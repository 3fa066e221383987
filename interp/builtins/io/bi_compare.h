#ifndef GFX_BI_COMPARE_H
#define GFX_BI_COMPARE_H
/*
 * bi_compare: the compare() builtin, and the pieces of it that grading
 * specs share (their image tests take the same options and give the same
 * figures).
 *
 * BI_COMPARE_OPTS is the options part of a signature, in this order:
 * threshold, shift, include_aa, region, mask, color, exact, max_diff,
 * max_diff_ratio, max_mae, min_psnr, min_ssim, delays. A builtin that takes
 * them puts the string at the position `first` of its parameters and reads
 * them with bi_compare_args.
 */
#include "builtins.h"
#include "image/compare.h"

#define BI_COMPARE_OPTS                                                                     \
    "threshold:num=0.1, shift:int=0, include_aa:bool=false, region:list?, mask:image?, "    \
    "color:color?, exact:bool=false, max_diff:num=0, max_diff_ratio:num?, max_mae:num?, "   \
    "min_psnr:num?, min_ssim:num?, delays:bool=true"

enum { BI_COMPARE_NOPTS = 13 };

/* Read the options at parameters first .. first+12 into *o and *l (raises
 * on bad values: a threshold outside 0..1, a region that is not [x, y, w,
 * h], a negative limit). max_diff is 0 unless another limit is given, then
 * it applies only when given too. */
void bi_compare_args(Interp *I, BiArgs *a, int first, CmpOpts *o, CmpLimits *l);

/* The figures of a comparison as a record: match, why, same_size, exact,
 * frames, pixels, changed, differing, antialiased, shifted, ratio, mae
 * (a list R, G, B, A), mae_rgb, max_delta, psnr, ssim, ssim_min, bbox
 * ([x, y, w, h] or nil) and diff (the difference image, or nil). Takes over
 * an->total.diff. */
Value bi_compare_record(Interp *I, CmpAnim *an, const CmpLimits *l);

#endif
