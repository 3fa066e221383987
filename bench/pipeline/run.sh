#!/bin/sh
# Whole jobs on a 4000x3000 photo (load, one operation, save a PNG), ours
# against ImageMagick and vips, sides alternating (bench/pair.c): time and
# peak resident memory of each process, and the output sizes.
#   blur:   gaussian_blur(2)          convert -blur 0x2           vips gaussblur 2
#   resize: resize to 50% (Lanczos-3) convert -resize 50%         vips resize 0.5
#   gray:   grayscale("rec709")       convert -colorspace Gray    vips colourspace b-w
# Usage: sh bench/pipeline/run.sh [ROUNDS]     (default 3)
#        PIN=1 sh bench/pipeline/run.sh [ROUNDS]  every side on one core:
#          taskset -c 0 for all three, VIPS_CONCURRENCY=1 for vips and
#          MAGICK_THREAD_LIMIT=1 for ImageMagick (ours is one thread anyway)
# The photo is bench/save's (made there if missing). README.md has the figures.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
SAVE=${SAVE:-$ROOT/build-bench/save}
OUT=${OUT:-$ROOT/build-bench/pipeline}
GFX=${GFX:-$ROOT/build/gfxlab}
N=${1:-3}
PIN=${PIN:-0}
command -v vips >/dev/null 2>&1 || apt-get install -y libvips-tools >/dev/null
[ -f "$SAVE/photo.png" ] || OUT=$SAVE sh "$ROOT/bench/save/run.sh" 1 >/dev/null
GFX=$(cd "$(dirname "$GFX")" && pwd)/$(basename "$GFX")
mkdir -p "$OUT"
cd "$OUT"
cc -O2 -o pair "$ROOT/bench/pair.c"
cp "$SAVE/photo.png" in.png
printf 'canvas(4000, 3000)\nimage(load("in.png"))\ngaussian_blur(2)\nsave("ours_blur.png")\n' > blur.gfx
printf 'save_image(resize(load("in.png"), 2000, 1500), "ours_resize.png")\n' > resize.gfx
printf 'canvas(4000, 3000)\nimage(load("in.png"))\ngrayscale("rec709")\nsave("ours_gray.png")\n' > gray.gfx
IM=convert-im6.q16
echo "machine: $(nproc) x $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $($IM -version | head -1 | cut -d' ' -f2-3); $(vips --version)"
echo "image: 4000x3000, $((4000 * 3000 * 4)) bytes as RGBA; the memory goal is at most twice that ($((2 * 4000 * 3000 * 4 / 1048576)) MiB)"
ONE="" IM1="" VIPS1=""
if [ "$PIN" = 1 ]; then
    command -v taskset >/dev/null 2>&1 || { echo "PIN=1 needs taskset (util-linux)"; exit 1; }
    ONE="taskset -c 0 " IM1="env MAGICK_THREAD_LIMIT=1 " VIPS1="env VIPS_CONCURRENCY=1 "
    echo "pinned: every side on core 0, vips and ImageMagick with one thread"
fi
run() { # name ours-command im-args vips-args
    echo "== $1"
    ./pair -n "$N" -T "$1" ours="$ONE$2" im="$ONE$IM1$IM in.png $3 im_$1.png" \
        vips="$ONE${VIPS1}vips $4"
    echo "sizes: ours $(stat -c %s ours_$1.png) B, ImageMagick $(stat -c %s im_$1.png) B, vips $(stat -c %s vips_$1.png) B"
}
run blur "$GFX -q blur.gfx" "-blur 0x2" "gaussblur in.png vips_blur.png 2"
run resize "$GFX -q resize.gfx" "-resize 50%" "resize in.png vips_resize.png 0.5"
run gray "$GFX -q gray.gfx" "-colorspace Gray" "colourspace in.png vips_gray.png b-w"
