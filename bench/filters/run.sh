#!/bin/sh
# Filters and adjustments: ours against ImageMagick 6 and vips, one run.
# Usage: sh bench/filters/run.sh [RUNS]        (default 3; the minimum is kept)
# Makes the 4000x3000 photo once (ImageMagick, from the shared astronaut) in
# $OUT (default build-bench/filters, not committed) with the anchors'
# uncompressed copies, compiles bench_filters.c with the runtime sources it
# needs at -O2 (the project's default build), and runs it.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA=${GFX_DATA:-$ROOT/examples/data}
OUT=${OUT:-$ROOT/build-bench/filters}
command -v convert-im6.q16 >/dev/null 2>&1 || apt-get install -y imagemagick >/dev/null
command -v vips >/dev/null 2>&1 || apt-get install -y libvips-tools >/dev/null
mkdir -p "$OUT"
cd "$OUT"
[ -f big.png ] || convert-im6.q16 "$DATA/astronaut.png" -resize '4000x3000!' big.png
[ -f big.mpc ] || convert-im6.q16 big.png big.mpc
[ -f big.v ] || vips copy big.png big.v
printf '3 3 1 0\n0 -1 0\n-1 5 -1\n0 -1 0\n' > sharpen.mat
R=$ROOT/runtime
cc -O2 -std=c17 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -ffp-contract=off -fno-fast-math \
   -I"$R" "$ROOT/bench/filters/bench_filters.c" \
   "$R/core/rs.c" "$R/core/confine.c" "$R/core/image.c" "$R/core/canvas.c" "$R/codec/png_io.c" "$R/image/resample.c" "$R/image/flt_priv.c" \
   "$R/image/adjust.c" "$R/image/adjust_color.c" "$R/image/adjust_hist.c" "$R/image/filter.c" "$R/image/filter_blur.c" \
   "$R/image/filter_rank.c" "$R/image/effects.c" "$R/image/distort.c" -lpng -ldeflate -lz -lm -o bench_filters
convert-im6.q16 -version | head -1
vips --version
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
./bench_filters "$OUT" "${1:-3}"
