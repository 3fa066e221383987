#!/bin/sh
# The web-images benchmark in one command, one run of each tool:
#   1. lossless: our optimizer (save(..., optimize: true)) against `optipng -o7`
#      (bench_png.c, also used by run.sh);
#   2. 256 colours: our save(..., colors: 256) against `pngquant 256` followed
#      by `optipng -o7`: size and PSNR against the original (bench_png_quant.c);
# on the shared photos and on the two lab drawings bench_png makes (a flat
# 9-colour one and an anti-aliased one). Each prints its ratios.
# Usage: sh bench/png/web.sh        (BUILD= and OUT= override the directories)
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA=${GFX_DATA:-$ROOT/examples/data}
BUILD=${BUILD:-$ROOT/build-bench}
OUT=${OUT:-$BUILD/png}
for tool in optipng pngquant; do
    command -v $tool >/dev/null 2>&1 || apt-get install -y $tool >/dev/null
done
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
make -C "$BUILD" -j2 gfx_runtime >/dev/null
mkdir -p "$OUT"
for prog in bench_png bench_png_quant; do
    cc -O2 -std=c17 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -ffp-contract=off \
       -I"$ROOT/runtime" "$ROOT/bench/png/$prog.c" "$BUILD/libgfx_runtime.a" \
       -lpng -lz -lgif -ljpeg -lfreetype -lm -o "$OUT/$prog"
done
echo "$(optipng -v 2>/dev/null | head -1); pngquant $(pngquant --version 2>&1 | head -1); $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "== lossless: ours (effort 2 = optimize: true, and 0 = plain save) vs optipng -o7"
"$OUT/bench_png" "$OUT" 2 0 -- "$DATA/astronaut.png" "$DATA/coffee.png"
echo
echo "== 256 colours: ours vs pngquant 256 + optipng -o7 (PSNR against the original)"
"$OUT/bench_png_quant" "$OUT" "$DATA/astronaut.png" "$DATA/coffee.png" "$OUT/lab_flat.png" \
    "$OUT/lab_aa.png"
