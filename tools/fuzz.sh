#!/bin/sh
# fuzz.sh: build the libFuzzer targets (clang, AddressSanitizer + UBSan) and
# run one of them, or each in turn, for a number of seconds.
#
#   sh tools/fuzz.sh TARGET SECONDS [libFuzzer options...]
#
# TARGET is script (the whole interpreter on scripts), png, gif, jpeg (the
# image loaders), obj (the OBJ reader), font (FreeType through
# runtime/text), compare (the image comparison: two images and the
# options, or two image files, see tests/fuzz/fuzz_compare.c) or all.
#
# The working corpus of each target lives in build-fuzz/corpus/TARGET and
# grows from run to run; each run first adds the seeds: the small files in
# tests/fuzz/seeds/TARGET and the examples and test files of its kind
# (scripts, images, meshes, fonts; for scripts also one with a 40 KB line).
# Inputs may grow to 64 KiB. A crash, leak, sanitizer report, timeout or memory
# blow-up is saved as build-fuzz/artifacts/TARGET-*; the command then exits
# non-zero. Every run prints one line per target: executions, executions
# per second, corpus size and what was found.
#
# Environment: GFX_FUZZ_BUILD (the build folder, default build-fuzz),
# GFX_FUZZ_NICE (niceness, default 5).
set -eu

ROOT=$(cd "$(dirname "$0")/.." && pwd)
FB=${GFX_FUZZ_BUILD:-$ROOT/build-fuzz}
ALL="script png gif jpeg obj font compare"

usage() {
    echo "usage: sh tools/fuzz.sh TARGET SECONDS [libFuzzer options...]" >&2
    echo "  TARGET: $ALL all" >&2
    exit 64
}
[ $# -ge 2 ] || usage
WHAT=$1 SECS=$2
shift 2
case $SECS in '' | *[!0-9]*) usage ;; esac
if [ "$WHAT" = all ]; then TARGETS=$ALL; else
    case " $ALL " in *" $WHAT "*) TARGETS=$WHAT ;; *) usage ;; esac
fi

# Build (installs clang and its runtimes when missing).
tlist=""
for t in $TARGETS; do tlist="$tlist fuzz_$t"; done
GFX_FUZZ=1 GFX_BUILD=$FB GFX_BUILD_TYPE=RelWithDebInfo GFX_TARGETS=$tlist \
    GFX_CMAKE_FLAGS="-DCMAKE_C_COMPILER=clang-14 -DGFX_FUZZ=ON" . "$ROOT/tools/setup.sh"
cd "$ROOT"

# seed TARGET DIR: copy the seeds of TARGET into its corpus DIR.
seed() {
    mkdir -p "$2"
    case $1 in
        script) find examples tests/lang tests/fuzz/seeds/script -name '*.gfx' ;;
        png) find tests examples -name '*.png' -size -64k ;;
        gif) find tests examples -name '*.gif' -size -64k ;;
        jpeg) find tests examples -name '*.jpg' -size -64k ;;
        obj) find tests examples -name '*.obj' -size -64k ;;
        font) find tests/fuzz/seeds/font tests/malformed -name '*.tt[fc]' -o -name '*.otf' ;;
        compare) find tests/fuzz/seeds/compare -type f ;;
    esac | while read -r f; do
        # one name per content, so seeds never pile up in the corpus
        cp "$f" "$2/seed-$(cksum < "$f" | tr ' ' '-')"
    done
    # a script with a 40 KB line (a pasted data table): libFuzzer grows inputs
    # only slowly past its largest seed, and long tokens must be in reach
    if [ "$1" = script ]; then
        awk 'BEGIN { printf "let data = ["; for (i = 0; i < 8000; i++) printf "%d, ", i * 7 % 1000;
                     printf "0]\nprint(len(data))\n" }' > "$2/seed-long-line"
    fi
}

# The folder scripts read from: small images, the meshes and a font.
DATA=$FB/fuzz-data
mkdir -p "$DATA"
cp tests/fuzz/seeds/png/* tests/fuzz/seeds/gif/* tests/fuzz/seeds/jpeg/* \
    tests/fuzz/seeds/obj/* "$DATA/"
cp /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf "$DATA/f.ttf"
export GFX_FUZZ_DATA=$DATA

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=""
mkdir -p "$FB/artifacts" "$FB/logs"
for t in $TARGETS; do
    corpus=$FB/corpus/$t
    seed "$t" "$corpus"
    maxlen=65536
    dict=""
    [ -f "tests/fuzz/dict/$t.dict" ] && dict="-dict=tests/fuzz/dict/$t.dict"
    if [ "$t" = script ]; then # every builtin name is a word of the language
        sed -n 's/^- `\([a-z_0-9]*\)(.*/"\1"/p' docs/builtins.md | sort -u |
            cat tests/fuzz/dict/script.dict - > "$FB/script.dict"
        dict="-dict=$FB/script.dict"
    fi
    log=$FB/logs/$t.log
    rc=0
    # shellcheck disable=SC2086
    nice -n "${GFX_FUZZ_NICE:-5}" "$FB/fuzz_$t" -max_total_time="$SECS" -max_len=$maxlen \
        -timeout=25 -rss_limit_mb=2048 $dict -print_final_stats=1 \
        -artifact_prefix="$FB/artifacts/$t-" "$@" "$corpus" > "$log" 2>&1 || rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    size=$(find "$corpus" -type f | wc -l)
    found="nothing"
    if [ "$rc" -ne 0 ]; then
        found="exit $rc: $(grep -m1 -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|fuzz:)' "$log" || echo see log)"
        failed="$failed $t"
    fi
    echo "fuzz $t: ${SECS} s, ${execs:-?} executions, ${rate:-?}/s, corpus $size, found: $found (log $log)"
done
if [ -n "$failed" ]; then
    echo "fuzz: findings in:$failed (inputs in $FB/artifacts/)" >&2
    exit 1
fi
