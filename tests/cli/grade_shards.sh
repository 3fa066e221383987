# A class graded in two shards through GNU parallel (as on two hosts or two
# Slurm array tasks), then joined with gfxlab grade --merge: the merged
# results equal those of grading the class at once.
# GNU parallel (Debian's package `parallel`) is required when CI is set.
. "$(dirname "$0")/lib.sh"
SPEC=$SRC/examples/grading/lab02/lab02.grade.gfx
mkdir -p work class
for s in correct other_route truncated wrong_angle wrong_pivot wrong_translation missing_shape \
         endless_recursion fake_report; do
    cp -r "$SRC/tests/grade/lab02/$s" class/
done
expect_rc 0 "$GFX" grade "$SPEC" class --out whole --work "$OUT/work" -q -j 2
if ! command -v parallel >/dev/null 2>&1; then
    if [ -n "${CI:-}" ]; then
        echo "FAIL: GNU parallel is not installed (apt-get install parallel); required when CI is set"
        fails=$((fails+1))
    else
        echo "skip: GNU parallel is not installed; the shard checks did not run"
    fi
    finish
    exit 0
fi
expect_rc 0 parallel --will-cite --halt now,fail=1 \
    "\"$GFX\" grade \"$SPEC\" class --shard {}/2 --out shards/{} --work \"$OUT/work\" -q" ::: 1 2
check '[ "$(ls shards/1 | grep -vc "\.")" -ge 5 ] && [ "$(ls shards/2 | grep -vc "\.")" -ge 5 ]' \
      "each shard graded its share (with the reference): $(ls shards/1 | tr '\n' ' ')/ $(ls shards/2 | tr '\n' ' ')"
check '! diff -q shards/1/summary.csv shards/2/summary.csv >/dev/null' "the shards hold different submissions"
expect_rc 0 "$GFX" grade --merge shards/1 shards/2 --out merged -q
check 'cmp -s whole/summary.csv merged/summary.csv' "the merged summary equals the whole class's: $(diff whole/summary.csv merged/summary.csv)"
# the JSON results agree too, but for times
norm() { sed -E 's/"(execution_time|seconds|cpu_seconds)": [0-9.e+-]+/"\1": T/g' "$1"; }
norm whole/grade.json > w.json; norm merged/grade.json > m.json
check 'cmp -s w.json m.json' "the merged JSON equals the whole class's (times aside)"
check 'cmp -s whole/results.tap merged/results.tap' "and so does the TAP"
for s in correct wrong_angle endless_recursion; do
    check "[ -s merged/$s/results.json ] && [ -s merged/$s/lab02.png -o $s = endless_recursion ]" \
          "merged/$s holds the submission's results and pictures"
done
check '[ -s merged/reference/lab02.png ] && [ -s merged/index.html ]' "the reference and the HTML report are merged"
expect_rc 64 "$GFX" grade --merge shards/1
check 'grep -q "needs the shards. results folders and --out" stderr.txt' "--merge needs --out"
expect_rc 74 "$GFX" grade --merge class --out nothing -q
check 'grep -q "no graded submission" stderr.txt' "a folder of no results is an error"
expect_rc 64 "$GFX" grade "$SPEC" class --shard 3/2
finish
