# No verdict depends on the machine's load or on -j: the same class graded
# one at a time and eight at once, with a CPU hog on every core, gets the
# same results. Limits rest on steps and CPU time, never on wall time: the
# slow-but-correct submission passes even when eight runs share two cores.
. "$(dirname "$0")/lib.sh"
mkdir -p work class spec
cp "$SRC/examples/grading/lab02/lab02_ref.gfx" spec/
cat > spec/det.grade.gfx <<'G'
reference("lab02_ref.gfx")
limits(cpu: 20, steps: 3e7)
test("runs", 2, runs(), gate: true)
test("the picture", 10, matches("lab02.png", shift: 1))
test("the matrix", 2, prints(mode: "number"))
G
for s in correct truncated wrong_angle endless_loop endless_recursion; do
    cp -r "$SRC/tests/grade/lab02/$s" class/
done
# about 1.4e7 steps of work, then the right picture: slow, not wrong
mkdir -p class/slow_but_right
{ printf 'let x = 0\nfor i in 0..7000000 { x += i }\n'; cat "$SRC/tests/grade/lab02/correct/lab02.gfx"; } \
    > class/slow_but_right/lab02.gfx
expect_rc 0 "$GFX" grade spec/det.grade.gfx class --out j1 --work "$OUT/work" -q -j 1
# a CPU hog per core while eight run at once
hogs=""
for i in 1 2 3; do sh -c 'while :; do :; done' & hogs="$hogs $!"; done
expect_rc 0 "$GFX" grade spec/det.grade.gfx class --out j8 --work "$OUT/work" -q -j 8
for p in $hogs; do kill "$p"; done
expect_file j1/summary.csv "submission,score,max_score,run,runs,the picture,the matrix
correct,14,14,ok,2,10,2
endless_loop,0,14,limit,0,0,0
endless_recursion,0,14,limit,0,0,0
slow_but_right,14,14,ok,2,10,2
truncated,14,14,ok,2,10,2
wrong_angle,2,14,ok,2,0,0"
check 'cmp -s j1/summary.csv j8/summary.csv' "-j 8 under load gives the same scores as -j 1: $(diff j1/summary.csv j8/summary.csv)"
norm() { sed -E 's/"(execution_time|seconds|cpu_seconds)": [0-9.e+-]+/"\1": T/g' "$1"; }
norm j1/grade.json > a.json; norm j8/grade.json > b.json
check 'cmp -s a.json b.json' "and the same results in every detail but the times: $(diff a.json b.json | cut -c 1-300 | head -4)"
check 'grep -q "step limit of 30000000 reached" j8/endless_loop/result.json' "the endless loop stops at the step limit, not a clock"
finish
