#!/bin/sh
# sweep.sh GFXLAB SCRIPT OUTDIR [DENSE [CAP]]: the allocation-failure sweep.
# Runs SCRIPT once to count its allocations (M), then again with allocation
# N made to fail, for N = 1 .. DENSE (every one; default: all M) and then
# sparsely (N grows by half each time) up to M — or up to CAP, without the
# counting run, for scripts too slow to run to the end many times. Every run must
# end cleanly: exit 0 (the failure was absorbed) or an "out of memory"
# error and exit 70 or 74 — never a crash, a sanitizer report or a leak
# (LeakSanitizer in the sanitizer builds makes a leak a non-zero exit). The
# error is located when the failure is in the script; one in the implicit
# save after the script, or in setting up, has no line to point at. The script runs from its own folder with -o OUTDIR/out and
# -D out_dir=OUTDIR/out (so it can load what it saved).
GFX=$1 SCRIPT=$2 OUT=$3 DENSE=${4:-0} CAP=${5:-0}
rm -rf "$OUT"; mkdir -p "$OUT"
cd "$(dirname "$SCRIPT")" || exit 1
name=$(basename "$SCRIPT")
if [ "$CAP" -gt 0 ]; then
    M="at least $CAP" # a capped sweep skips the full run that would count them
else
    "$GFX" -q --fail-alloc 1000000000000 -o "$OUT/out" -D "out_dir=$OUT/out" "$name" \
        > /dev/null 2> "$OUT/ref.txt"
    M=$(sed -n 's/^gfxlab: --fail-alloc: the run made \([0-9]*\) allocations$/\1/p' "$OUT/ref.txt")
    if [ -z "$M" ]; then echo "FAIL: $name does not run cleanly:"; cat "$OUT/ref.txt"; exit 1; fi
    CAP=$M
fi
[ "$DENSE" -gt 0 ] || DENSE=$CAP
fails=0 runs=0 n=1
while [ "$n" -le "$CAP" ]; do
    rm -rf "$OUT/out"
    "$GFX" -q --fail-alloc "$n" -o "$OUT/out" -D "out_dir=$OUT/out" "$name" > /dev/null 2> "$OUT/err.txt"
    rc=$?
    runs=$((runs + 1))
    ok=1
    case $rc in
        0) ;;
        70|74) grep -q "error: .*out of memory" "$OUT/err.txt" || ok=0 ;;
        *) ok=0 ;;
    esac
    if [ $ok = 0 ]; then
        fails=$((fails + 1))
        echo "FAIL: allocation $n of $M: exit $rc"; head -5 "$OUT/err.txt"
    fi
    if [ "$n" -lt "$DENSE" ]; then n=$((n + 1)); else n=$((n + n / 2 + 1)); fi
done
echo "$name: $runs runs ($M allocations; every one up to $DENSE, then sparser up to $CAP), $fails failure(s)"
[ $fails = 0 ]
