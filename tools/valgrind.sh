#!/bin/sh
# valgrind.sh: every example under valgrind's memcheck must show 0 errors
# and 0 leaks (definite, indirect or possible) and exit 0. Builds gfxlab
# without sanitizers at -O1 -g in build-vg/ (installs valgrind when
# missing), runs the examples two at a time and prints one line per
# example; the exit status is non-zero if any failed.
#
#   sh tools/valgrind.sh [EXAMPLE.gfx...]      (default: examples/*.gfx)
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
VG=${GFX_VG_BUILD:-$ROOT/build-vg}

# --one FILE (internal): run one example, its log in build-vg/memcheck/NAME.log
if [ "${1:-}" = --one ]; then
    name=$(basename "$2" .gfx)
    log=$VG/memcheck/$name.log
    start=$(date +%s)
    rc=0
    valgrind -q --error-exitcode=99 --leak-check=full \
        --show-leak-kinds=definite,indirect,possible \
        --errors-for-leak-kinds=definite,indirect,possible \
        --log-file="$log" "$VG/gfxlab" -q -o "$VG/memcheck/$name" "$2" > /dev/null 2>&1 || rc=$?
    secs=$(($(date +%s) - start))
    if [ "$rc" -eq 0 ] && [ ! -s "$log" ]; then
        echo "memcheck $name: ok (${secs} s)"
    else
        echo "memcheck $name: FAILED, exit $rc (${secs} s), see $log"
    fi
    exit 0
fi

# CMake takes CFLAGS only when it first configures a folder
export CFLAGS="-O1 -g"
grep -qx 'CMAKE_C_FLAGS:STRING=-O1 -g' "$VG/CMakeCache.txt" 2>/dev/null || rm -f "$VG/CMakeCache.txt"
GFX_VALGRIND=1 GFX_BUILD=$VG GFX_BUILD_TYPE=None GFX_TARGETS=gfxlab . "$ROOT/tools/setup.sh"
cd "$ROOT"
[ $# -gt 0 ] || set -- examples/*.gfx
rm -rf "$VG/memcheck"
mkdir -p "$VG/memcheck"
results=$VG/memcheck/results.txt
start=$(date +%s)
for f in "$@"; do printf '%s\n' "$f"; done |
    GFX_VG_BUILD=$VG xargs -P 2 -n 1 sh "$ROOT/tools/valgrind.sh" --one | tee "$results"
n=$(grep -c ': ok ' "$results" || true)
bad=$(grep -c FAILED "$results" || true)
echo "memcheck: $n passed, $bad failed ($(($(date +%s) - start)) s)"
[ "$bad" -eq 0 ]
