#!/bin/sh
# The language against Lua 5.4 (and CPython 3 for calls and start-up):
# whole processes, sides alternating (bench/pair.c), median of the per-round
# ratios. Scripts in scripts/:
#   start-up      an empty program                  (-e '' / -c '')
#   fib           recursive fib(32)                 fib.gfx / fib.lua / fib.py
#   loops         s = s + i * 2 % 7 and s += ..., ten million times, at top
#                 level and inside a function       loop_*.gfx / loop_*.lua
#   putpixel      putpixel on a 1000x1000 canvas, a million times, against a
#                 million stores into a Lua table   putpixel.gfx / putpixel.lua
# Usage: sh bench/lang/run.sh [ROUNDS]     (default 7; start-up runs 40 times as many)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
GFX=${GFX:-$root/build/gfxlab}
OUT=${OUT:-$root/build-bench/lang}
N=${1:-7}
# Debian's python3, not a version-manager shim that adds its own start-up
PY=/usr/bin/python3
[ -x $PY ] || PY=python3
command -v lua5.4 >/dev/null || apt-get install -y -qq lua5.4 >/dev/null
[ -x "$GFX" ] || sh "$root/tools/setup.sh"
mkdir -p "$OUT"
cc -O2 -o "$OUT/pair" "$root/bench/pair.c"
P="$OUT/pair" S="$here/scripts"
echo "machine: $(nproc) x $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(lua5.4 -v); $($PY --version)"
echo "== start-up: an empty program"
$P -n $((N * 40)) -w 10 -T startup ours="$GFX -e ''" lua="lua5.4 -e ''" python="$PY -c ''"
echo "== fib(32)"
$P -n "$N" -T fib ours="$GFX $S/fib.gfx" lua="lua5.4 $S/fib.lua" python="$PY $S/fib.py"
echo "== 10M loop at top level: s = s + i * 2 % 7 and s += i * 2 % 7"
$P -n "$N" -T loop_top ours_set="$GFX $S/loop_top_set.gfx" lua="lua5.4 $S/loop_top.lua"
$P -n "$N" -T loop_top ours_add="$GFX $S/loop_top_add.gfx" lua="lua5.4 $S/loop_top.lua"
echo "== 10M loop inside a function"
$P -n "$N" -T loop_fn ours_set="$GFX $S/loop_fn_set.gfx" lua="lua5.4 $S/loop_fn.lua"
$P -n "$N" -T loop_fn ours_add="$GFX $S/loop_fn_add.gfx" lua="lua5.4 $S/loop_fn.lua"
echo "== 1M putpixel (ours, with the implicit save of the canvas) / 1M table stores (Lua)"
$P -n "$N" -T putpixel ours="$GFX -q -o $OUT $S/putpixel.gfx" lua="lua5.4 $S/putpixel.lua"
