# Grading specs: every kind of test (runs, fails, saves with and without the
# implicit picture, prints exact/lines/regex/number with partial credit per
# line, computes, a function of the run), inputs copied beside every run,
# submission() choosing among several scripts, visibility, gates; and the
# failure paths: a wrong spec gets one located error, a failing reference
# stops the grading, a submission that cannot be run is scored 0 with why,
# the grading builtins mean nothing outside a spec.
. "$(dirname "$0")/lib.sh"
mkdir -p work spec subs
W="--work $OUT/work"

# {====== printed output ======}
cat > spec/ref.gfx <<'G'
print("sqrt(1/2) =", sqrt(0.5))
print("angle", 45)
print("done")
G
cat > spec/print.grade.gfx <<'G'
reference("ref.gfx")
test("exactly", 1, prints(mode: "exact"))
test("by lines", 1, prints())
test("numbers", 2, prints(mode: "number"))
test("numbers per line", 3, prints(mode: "number", per_line: true))
test("a pattern", 1, prints("^angle [0-9]+$", mode: "regex"))
test("given text", 1, prints("sqrt(1/2) = 0.70710678118655\nangle 45\ndone\n"))
G
mkdir -p subs/same subs/noise subs/spaces subs/half
cp spec/ref.gfx subs/same/s.gfx
printf 'print("sqrt(1/2) = 0.70710678118778")\nprint("angle", 45)\nprint("done")\n' > subs/noise/s.gfx
printf 'print("sqrt(1/2) =", sqrt(0.5), "  ")\nprint("angle", 45)\nprint("done")\nprint("")\n' > subs/spaces/s.gfx
printf 'print("sqrt(1/2) =", 0.7)\nprint("angle", 45)\nprint("finished")\n' > subs/half/s.gfx
expect_rc 0 "$GFX" grade spec/print.grade.gfx subs/same subs/noise subs/spaces subs/half $W --format csv
expect_file stdout.txt "submission,score,max_score,run,exactly,by lines,numbers,numbers per line,a pattern,given text
half,2,9,ok,0,0,0,1,1,0
noise,6,9,ok,0,0,2,3,1,0
same,9,9,ok,1,1,2,3,1,1
spaces,8,9,ok,0,1,2,3,1,1"
expect_rc 0 "$GFX" grade spec/print.grade.gfx subs/half $W
check 'grep -q "line 1: expected \"sqrt(1/2) = 0.70710678118655\", got \"sqrt(1/2) = 0.7\": 0.7 is not 0.70710678118655 (within rel 1e-09, abs 1e-12) (1 of 3 lines right)" stdout.txt' \
      "a numeric mismatch names both numbers and the tolerance"

# {====== runs, fails, saves, computes, a function; inputs; visibility ======}
cat > spec/area.gfx <<'G'
fn area(w, h) { return w * h }
let data = load("grid.png")
canvas(20, 10)
putpixel(1, 1, RED)
save("pic.png")
G
printf 'canvas(8, 8)\nsave("grid.png")\n' > spec/mkgrid.gfx
"$GFX" -q -o spec spec/mkgrid.gfx
cat > spec/kinds.grade.gfx <<'G'
reference("area.gfx")
inputs("grid.png")
submission("main.gfx")
test("runs", 1, runs())
test("saves pic.png", 1, saves("pic.png"), visibility: "hidden")
test("pic.png or the implicit one", 1, saves("main.png", implicit: true))
test("area", 2, computes("area(3, 4)"))
test("area by hand", 1, computes("area(0.1, 3)", 0.3))
test("a list", 1, computes("[area(1, 2), area(2, 2)]", [2, 4]))
fn stepper(run) {
  if run.status != "ok" { return [0, "the run failed: " + run.error] }
  return [0.5, "half: " + run.steps + " steps"]
}
test("by the spec's own function", 2, stepper, visibility: "after_published")
G
mkdir -p subs/k_ok subs/k_implicit subs/k_wrong subs/k_two
cp spec/area.gfx subs/k_ok/main.gfx
printf 'fn area(w, h) { return w * h }\nlet data = load("grid.png")\ncanvas(20, 10)\n' > subs/k_implicit/main.gfx
printf 'fn area(w, h) { return w + h }\nlet data = load("grid.png")\n' > subs/k_wrong/main.gfx
cp spec/area.gfx subs/k_two/main.gfx
printf 'error("not me")\n' > subs/k_two/other.gfx
expect_rc 0 "$GFX" grade spec/kinds.grade.gfx subs/k_ok subs/k_implicit subs/k_wrong subs/k_two $W --out kres -q
expect_file kres/summary.csv "submission,score,max_score,run,runs,saves pic.png,pic.png or the implicit one,area,area by hand,a list,by the spec's own function
k_implicit,7,9,ok,1,0,1,2,1,1,1
k_ok,7,9,ok,1,1,0,2,1,1,1
k_two,7,9,ok,1,1,0,2,1,1,1
k_wrong,2,9,ok,1,0,0,0,0,0,1"
check 'grep -q "area(3, 4) gives 7, expected 12" kres/k_wrong/result.json' "computes() shows both values"
check 'grep -q "\"area by hand\", \"number\": \"5\", \"score\": 1" kres/k_ok/results.json' \
      "0.1 * 3 equals 0.3 within the tolerance"
check 'grep -q "\"visibility\": \"hidden\"" kres/k_ok/results.json && grep -q "\"visibility\": \"after_published\"" kres/k_ok/results.json' \
      "visibility reaches Gradescope's results"
check 'grep -q "half: [0-9]* steps" kres/k_ok/result.json' "a function of the run scores a fraction with a message"
check 'grep -q "\"name\": \"by the spec.s own function\", \"number\": \"7\", \"score\": 1, \"max_score\": 2" kres/k_ok/results.json' "half of 2 points"
check 'grep -q "saved main.png (20x10, " kres/k_implicit/result.json && grep -q "no main.png; the run saved pic.png" kres/k_ok/result.json' \
      "the implicit main.png counts where the spec allows it"

# {====== failing the expected way; gates ======}
cat > spec/fails.grade.gfx <<'G'
reference(stdout: "none.txt")
test("rejects a negative side", 3, fails("runtime_error", message: "negative side", line: 2), gate: true)
test("after the gate", 1, runs())
G
: > spec/none.txt
mkdir -p subs/f_good subs/f_other subs/f_ok
printf 'let s = -1\nif s < 0 { error("negative side") }\n' > subs/f_good/s.gfx
printf 'let s = -1\nprint(1 / 0)\n' > subs/f_other/s.gfx
printf 'print("fine")\n' > subs/f_ok/s.gfx
expect_rc 0 "$GFX" grade spec/fails.grade.gfx subs/f_good subs/f_other subs/f_ok $W --format csv
expect_file stdout.txt "submission,score,max_score,run,rejects a negative side,after the gate
f_good,3,4,runtime_error,3,0
f_ok,0,4,ok,0,0
f_other,0,4,runtime_error,0,0"

# {====== submissions that cannot be run ======}
mkdir -p subs/empty subs/many
printf 'print(1)\n' > subs/many/a.gfx
printf 'print(2)\n' > subs/many/b.gfx
# links and pipes in a submission are not copied: they could lead out of it
mkdir -p subs/linked
ln -s /etc/hostname subs/linked/s.gfx
mkfifo subs/linked/pipe.gfx 2>/dev/null || true
expect_rc 0 "$GFX" grade spec/print.grade.gfx subs/linked $W
check 'grep -q "^linked: 0 / 9: the folder holds no script" stdout.txt' "a link named like a script is not one"
mkdir -p subs/withlink
cp spec/ref.gfx subs/withlink/s.gfx
ln -s /etc/passwd subs/withlink/passwd.png
expect_rc 0 "$GFX" grade spec/print.grade.gfx subs/withlink $W --keep
check '[ -n "$(find "$OUT/work" -name s.gfx)" ] && [ -z "$(find "$OUT/work" -name passwd.png)" ]' \
      "the script is copied into the run's folder, a link to a file outside is not"
rm -rf "$OUT/work"/gfxlab-grade-*
# a submission named that does not exist is graded 0 with the reason, and
# the grading exits 74 so that a typo on the command line is noticed
expect_rc 74 "$GFX" grade spec/print.grade.gfx subs/empty subs/many subs/nowhere $W
check 'grep -q "^empty: 0 / 9: the folder holds no script (.gfx, .c or .cpp)$" stdout.txt' "an empty folder"
check 'grep -q "^many: 0 / 9: the folder holds several scripts (a.gfx, b.gfx)" stdout.txt' "several scripts"
check 'grep -q "^nowhere: 0 / 9: cannot read .*subs/nowhere.: No such file or directory$" stdout.txt' "a missing submission"
check 'grep -q "^gfxlab grade: cannot read .*subs/nowhere.: No such file or directory$" stderr.txt' "and it is said"
expect_rc 74 "$GFX" grade spec/print.grade.gfx subs/nowhere subs/same $W --out missing -q
check '[ "$(jq -r .tests[0].output missing/nowhere/results.json)" = "not run: cannot read '"'subs/nowhere'"': No such file or directory" ] && [ -s missing/same/results.json ]' \
      "its results are written all the same, and the others' ($(jq -r .tests[0].output missing/nowhere/results.json))"
# a results file that cannot be written is a non-zero exit
mkdir -p blocked && : > blocked/same
expect_rc 74 "$GFX" grade spec/print.grade.gfx subs/same $W --out blocked -q
check 'grep -q "^gfxlab grade: cannot write .blocked/same/result.json.: " stderr.txt' "an unwritable result is said: $(head -1 stderr.txt)"
# {====== wrong specs ======}
printf 'reference("nope.gfx")\ntest("x", 1, runs())\n' > spec/bad1.grade.gfx
expect_rc 74 "$GFX" grade spec/bad1.grade.gfx subs/same $W
check 'grep -q "spec/bad1.grade.gfx:1:11: error: reference: cannot open .nope.gfx. (paths are relative to the spec.s folder)" stderr.txt' \
      "a missing reference is located ($(head -1 stderr.txt))"
printf 'test("x", 1, matches("a.png"))\n' > spec/bad2.grade.gfx
expect_rc 70 "$GFX" grade spec/bad2.grade.gfx subs/same $W
check 'grep -q "matches: name the reference first" stderr.txt' "an image test needs a reference"
printf 'reference("ref.gfx")\n' > spec/bad3.grade.gfx
expect_rc 65 "$GFX" grade spec/bad3.grade.gfx subs/same $W
check 'grep -q "the spec defines no test" stderr.txt' "a spec without tests"
printf 'reference("ref.gfx")\ntest("x", 1, runs())\ntest("x", 1, runs())\n' > spec/bad4.grade.gfx
expect_rc 70 "$GFX" grade spec/bad4.grade.gfx subs/same $W
check 'grep -q "there is a test called .x. already" stderr.txt' "duplicate test names"
printf 'reference("ref.gfx")\ntest("x", 1, runs(), visibility: "secret")\n' > spec/bad5.grade.gfx
expect_rc 70 "$GFX" grade spec/bad5.grade.gfx subs/same $W
check 'grep -q "visibility must be visible, hidden, after_due_date or after_published" stderr.txt' "visibility names"
printf 'reference("ref.gfx")\ntest("x", 1, prints("[", mode: "regex"))\n' > spec/bad6.grade.gfx
expect_rc 70 "$GFX" grade spec/bad6.grade.gfx subs/same $W
check 'grep -q "bad regular expression" stderr.txt' "a bad regular expression"
printf 'reference("ref.gfx"\n' > spec/bad7.grade.gfx
expect_rc 65 "$GFX" grade spec/bad7.grade.gfx subs/same $W
printf 'error("the model solution is broken")\n' > spec/broken.gfx
printf 'reference("broken.gfx")\ntest("x", 1, runs())\n' > spec/bad8.grade.gfx
expect_rc 70 "$GFX" grade spec/bad8.grade.gfx subs/same $W
check 'grep -q "the reference .*broken.gfx failed: runtime_error at broken.gfx:1:1: the model solution is broken" stderr.txt' \
      "a failing reference stops the grading ($(cat stderr.txt))"
expect_rc 64 "$GFX" grade spec/print.grade.gfx
expect_rc 64 "$GFX" grade spec/print.grade.gfx subs/same -j 0
expect_rc 64 "$GFX" grade spec/print.grade.gfx subs/same --format pdf
expect_rc 0 "$GFX" grade --help
# outside a spec the grading builtins say what they are for
expect_rc 70 "$GFX" -e 'test("x", 1, runs())'
check 'grep -q "runs: only a grading spec can call this" stderr.txt' "runs() outside a spec"
finish
