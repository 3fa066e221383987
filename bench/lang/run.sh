#!/bin/sh
# Build and run the language benchmark: gfxlab vs Lua 5.4 and Python 3.
# usage: sh bench/lang/run.sh [RUNS]   (installs lua5.4 if missing)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
command -v lua5.4 >/dev/null || { apt-get install -y -qq lua5.4 >/dev/null || sudo apt-get install -y -qq lua5.4; }
[ -x "$root/build/gfxlab" ] || sh "$root/tools/setup.sh"
cc -O2 -o "$root/build/bench-lang" "$here/bench.c"
"$root/build/bench-lang" "$root/build/gfxlab" "${1:-5}"
