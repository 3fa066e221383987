#!/bin/sh
# Lossless PNG optimization: runtime/png_opt against `optipng -o7`, one run.
# Usage: sh bench/png/run.sh [EFFORT...]      (default effort: 2)
# Builds the runtime (Release) in build-bench/, compiles bench_png.c, makes
# the lab drawings and runs both tools on them and on the shared photos.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA=${GFX_DATA:-$ROOT/examples/data}
OUT=${OUT:-$ROOT/build-bench/png}
command -v optipng >/dev/null 2>&1 || apt-get install -y optipng >/dev/null
cmake -S "$ROOT" -B "$ROOT/build-bench" -DCMAKE_BUILD_TYPE=Release >/dev/null
make -C "$ROOT/build-bench" -j2 gfx_runtime >/dev/null
mkdir -p "$OUT"
cc -O2 -std=c17 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -ffp-contract=off \
   -I"$ROOT/runtime" "$ROOT/bench/png/bench_png.c" "$ROOT/build-bench/libgfx_runtime.a" \
   -lpng -ldeflate -lz -lgif -ljpeg -lfreetype -lm -o "$OUT/bench_png"
optipng -v 2>/dev/null | head -1
"$OUT/bench_png" "$OUT" "$@" -- "$DATA/astronaut.png" "$DATA/coffee.png"
