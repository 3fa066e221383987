#!/bin/sh
# bench/grade: grading 200 lab-2 submissions with -j 2 (see README.md).
# ours:   gfxlab grade examples/grading/lab02/lab02.grade.gfx CLASS -j 2 --out RES
# anchor: what a teaching assistant would otherwise write: per submission a
#         sandboxed gfxlab run and ImageMagick's compare -metric AE against the
#         reference picture, two at a time with xargs -P 2
# alternating ours, anchor, ours, anchor... (PAIRS pairs); prints each run,
# the medians (submissions per second, CPU per submission, peak memory) and
# the median of the per-pair time ratios.
# Usage: sh bench/grade/run.sh [OUTDIR]   (GFX=path/to/gfxlab, PAIRS=3, N=200)
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
GFX=${GFX:-$ROOT/build/gfxlab}
OUT=${1:-/tmp/gfx-bench-grade}
PAIRS=${PAIRS:-3}
N=${N:-200}
SPEC=$ROOT/examples/grading/lab02/lab02.grade.gfx
command -v compare >/dev/null || { echo "bench/grade: needs ImageMagick (apt-get install imagemagick)"; exit 1; }
rm -rf "$OUT"; mkdir -p "$OUT/class"
# the class: the seven non-hostile kinds of tests/grade/lab02, in turn
kinds="correct other_route truncated wrong_angle wrong_pivot wrong_translation missing_shape"
i=0
while [ $i -lt "$N" ]; do
    for k in $kinds; do
        [ $i -lt "$N" ] || break
        i=$((i + 1))
        mkdir -p "$OUT/class/s$i"
        cp "$ROOT/tests/grade/lab02/$k/lab02.gfx" "$OUT/class/s$i/"
    done
done
"$GFX" -q -o "$OUT/ref" "$ROOT/examples/grading/lab02/lab02_ref.gfx" > /dev/null

# anchor: one submission
cat > "$OUT/one.sh" <<'SH'
#!/bin/sh
# one.sh GFX REF DIR: run DIR/lab02.gfx sandboxed, count differing pixels
d=$3
mkdir -p "$d/out"
cd "$d" && "$1" --sandbox --report report.json -o out -q --max-steps 10000000 lab02.gfx > stdout.txt 2>&1
ae=$(compare -metric AE "$2" out/lab02.png null: 2>&1) || true
echo "$d $ae" > ae.txt
SH

now() { date +%s.%N; }
run() {  # run NAME CMD...: wall seconds, CPU seconds, peak KiB on one line
    t0=$(now)
    /usr/bin/time -f "%U %S %M" -o "$OUT/time.txt" "$@" > /dev/null 2>&1
    t1=$(now)
    read -r u s m < "$OUT/time.txt"
    echo "$t0 $t1 $u $s $m" | awk '{printf "%.3f %.3f %d\n", $2 - $1, $3 + $4, $5}'
}
ours() {
    rm -rf "$OUT/res"
    run "$GFX" grade "$SPEC" "$OUT/class" -j 2 --out "$OUT/res" --work "$OUT" -q
}
anchor() {
    rm -rf "$OUT/copies"; cp -r "$OUT/class" "$OUT/copies"
    run sh -c "ls -d '$OUT'/copies/s* | xargs -P 2 -n 1 sh '$OUT/one.sh' '$GFX' '$OUT/ref/lab02.png'"
}
printf '%-8s %8s %8s %10s %10s %9s\n' run wall_s cpu_s subs/s cpu_ms/sub peak_MiB
k=0
: > "$OUT/pairs.txt"
while [ $k -lt "$PAIRS" ]; do
    k=$((k + 1))
    set -- $(ours); ow=$1 oc=$2 om=$3
    set -- $(anchor); aw=$1 ac=$2 am=$3
    for r in "ours $ow $oc $om" "anchor $aw $ac $am"; do
        echo "$r" | awk -v n="$N" '{printf "%-8s %8.2f %8.2f %10.1f %10.1f %9.1f\n", $1, $2, $3, n / $2, 1000 * $3 / n, $4 / 1024}'
    done
    echo "$ow $oc $om $aw $ac" >> "$OUT/pairs.txt"
done
sort -n "$OUT/pairs.txt" | awk -v n="$N" '
    { w[NR] = $1; c[NR] = $2; m[NR] = $3; rw[NR] = $4 / $1; rc[NR] = $5 / $2 }
    function med(a, k,   i, j, t) {
        for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
        return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2 }
    END {
        k = NR
        printf "median ours: %.1f submissions/s (wall), %.1f ms CPU per submission, %.0f submissions/s of 2 cores by CPU, peak %.1f MiB\n",
               n / med(w, k), 1000 * med(c, k) / n, 2 * n / med(c, k), med(m, k) / 1024
        printf "median of per-pair ratios anchor / ours: wall %.2f, CPU %.2f\n", med(rw, k), med(rc, k) }'
echo "scores: $(cut -d, -f2 "$OUT/res/summary.csv" | tail -n +2 | sort -n | uniq -c | tr '\n' ' ')"
