#!/bin/sh
# Build and run the quantizer benchmark (see README.md). Needs gcc, libpng-dev,
# pngquant, optipng and ImageMagick (apt-get install -y pngquant optipng imagemagick).
# Usage: sh bench/quantize/run.sh [OUTDIR]      (default /tmp/gfx-bench-quantize)
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
R=$HERE/../../runtime
OUT=${1:-/tmp/gfx-bench-quantize}
DATA=${GFX_DATA:-$HERE/../../examples/data}
mkdir -p "$OUT"
gcc -std=c17 -O2 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -I"$R" \
    "$HERE/bench_quantize.c" "$R/codec/quantize.c" "$R/core/indexed.c" "$R/core/image.c" "$R/core/rs.c" \
    -lpng -lm -o "$OUT/bench_quantize"
"$OUT/bench_quantize" "$OUT" "$DATA/astronaut.png" "$DATA/coffee.png"
