#!/bin/sh
# Build and run the GIF benchmark (see README.md). Needs gcc, libgif-dev,
# libpng-dev, gifsicle and ImageMagick (apt-get install -y gifsicle imagemagick).
# Usage: sh bench/gif/run.sh [OUTDIR]      (default /tmp/gfx-bench-gif)
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
R=$HERE/../../runtime
OUT=${1:-/tmp/gfx-bench-gif}
DATA=${GFX_DATA:-$HERE/../../examples/data}
mkdir -p "$OUT"
gcc -std=c17 -O2 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -I"$R" \
    "$HERE/bench_gif.c" "$R/codec/gif_enc.c" "$R/codec/gif_lzw.c" "$R/codec/quantize.c" "$R/core/indexed.c" \
    "$R/codec/png_io.c" "$R/core/confine.c" "$R/core/image.c" "$R/core/rs.c" -lgif -lpng -ldeflate -lz -lm -o "$OUT/bench_gif"
"$OUT/bench_gif" "$OUT" "$DATA/coffee.png"
