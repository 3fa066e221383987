#!/bin/sh
# A plain save() of a 4000x3000 photo and of a smooth (upscaled) one, against
# ImageMagick's default PNG writer, whole processes from loading the input
# to the written file, sides alternating (bench/pair.c).
# Usage: sh bench/save/run.sh [ROUNDS]     (default 5)
# Inputs (made once in $OUT, default build-bench/save, not committed):
#   smooth.png  the shared astronaut upscaled to 4000x3000 by ImageMagick
#   photo.png   smooth.png with film grain (grain.c): pixel-level detail
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA=${GFX_DATA:-$ROOT/examples/data}
OUT=${OUT:-$ROOT/build-bench/save}
GFX=${GFX:-$ROOT/build/gfxlab}
N=${1:-5}
command -v convert-im6.q16 >/dev/null 2>&1 || apt-get install -y imagemagick >/dev/null
[ -x "$GFX" ] || sh "$ROOT/tools/setup.sh"
GFX=$(cd "$(dirname "$GFX")" && pwd)/$(basename "$GFX")
mkdir -p "$OUT"
cd "$OUT"
cc -O2 -o pair "$ROOT/bench/pair.c"
cc -O2 -o grain "$ROOT/bench/save/grain.c" -lpng
[ -f smooth.png ] || convert-im6.q16 "$DATA/astronaut.png" -resize '4000x3000!' smooth.png
[ -f photo.png ] || ./grain smooth.png photo.png
for f in photo smooth; do
    printf 'canvas(4000, 3000)\nimage(load("%s.png"))\nsave("ours_%s.png")\n' $f $f > save_$f.gfx
done
echo "machine: $(nproc) x $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(convert-im6.q16 -version | head -1 | cut -d' ' -f2-3)"
for f in photo smooth; do
    echo "== $f.png: load, save(\"x.png\") (ours) / convert in.png out.png (ImageMagick)"
    ./pair -n "$N" -T "save_$f" ours="$GFX -q save_$f.gfx" im="convert-im6.q16 $f.png im_$f.png"
    o=$(stat -c %s ours_$f.png) i=$(stat -c %s im_$f.png)
    echo "size: ours $o B, ImageMagick $i B, ours/ImageMagick $(echo "$o $i" | awk '{printf "%.4f", $1 / $2}')"
    convert-im6.q16 "$f.png" ours_$f.png -metric AE -compare -format '%[distortion]' info: 2>/dev/null |
        awk '{print "pixels differing from the input: " $1}'
done
