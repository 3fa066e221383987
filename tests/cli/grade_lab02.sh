# gfxlab grade with the lab 2 spec of examples/grading/ over the class of
# student-like submissions in tests/grade/lab02/: each gets its expected
# score. Correct work done another way (drawpoly's whole pixels, corners
# worked out on paper) moves edges by a pixel and must keep full marks;
# wrong angles, pivots and translations must lose the shape they broke;
# hostile scripts (endless loops, printing gigabytes, thousands of files,
# writes outside their folder, a fake report on stdout) must score nothing
# they did not earn and must not reach the grader's files or streams.
. "$(dirname "$0")/lib.sh"
SPEC=$SRC/examples/grading/lab02/lab02.grade.gfx
CLASS=$SRC/tests/grade/lab02
mkdir -p work
rm -f /tmp/gfxlab-grade-escape.png
expect_rc 0 "$GFX" grade "$SPEC" "$CLASS" -j 2 --out res --work "$OUT/work" -q
expect_file res/summary.csv "submission,score,max_score,run,the script runs,it saves lab02.png itself,the four houses,nothing else is drawn,the matrix of copy 3 is printed
correct,20,20,ok,2,2,12,2,2
endless_loop,0,20,limit,0,0,0,0,0
endless_recursion,0,20,limit,0,0,0,0,0
fake_report,2,20,ok,2,0,0,0,0
font_outside,0,20,io_error,0,0,0,0,0
gigabytes,0,20,limit,0,0,0,0,0
huge_canvas,0,20,limit,0,0,0,0,0
missing_shape,15,20,ok,2,2,9,0,2
other_route,20,20,ok,2,2,12,2,2
thousands_of_files,0,20,limit,0,0,0,0,0
truncated,20,20,ok,2,2,12,2,2
write_outside,0,20,io_error,0,0,0,0,0
wrong_angle,13,20,ok,2,2,9,0,0
wrong_pivot,13,20,ok,2,2,9,0,0
wrong_translation,15,20,ok,2,2,9,0,2"

# the reasons people read
out() { grep -o "\"output\": \"[^\"]*\"" "res/$1/results.json" | sed -n "$(($2 + 1))p"; }
check 'out endless_loop 1 | grep -q "limit: lab02.gfx:8:1: step limit of 10000000 reached"' "the endless loop stops at the spec's step limit"
check 'out endless_recursion 1 | grep -q "lab02.gfx:6:3: stack overflow: more than 1000 nested calls"' "the endless recursion stops at the depth limit, located"
check 'out gigabytes 1 | grep -q "limit: .*CPU time limit of 5 seconds reached"' "printing without end is stopped by the CPU limit (what it prints past 1 MiB is dropped)"
check 'out thousands_of_files 1 | grep -q "lab02.gfx:6:3: save: output file limit of 100 files reached"' "thousands of files stop at the file limit, located"
check 'out huge_canvas 1 | grep -q "exceeds the limit of 16384 pixels per side"' "a huge canvas is refused"
check 'out write_outside 1 | grep -q "io_error: lab02.gfx:5:6: save: cannot write .../../lab02.png.: .... is refused in the sandbox"' "a write outside the folder is refused, located"
check 'out font_outside 1 | grep -q "io_error: lab02.gfx:5:6: font: cannot read font file .*absolute paths are refused in the sandbox"' "a font file outside the folder is refused, located"
check 'out wrong_angle 3 | grep -q "colour LIGHTRED: [0-9]* differing pixels"' "the wrong angle loses the rotated house only"
check 'out wrong_translation 3 | grep -q "colour YELLOW: [0-9]* differing pixels"' "the wrong translation loses the translated house only"
check 'out truncated 3 | grep -q "73 within the shift"' "edges a pixel off are forgiven by the shift, and counted"
check 'out missing_shape 2 | grep -q "saved lab02.png (640x240"' "the saved picture is described"
check 'out fake_report 2 | grep -q "no lab02.png: the run saved nothing"' "a fake report saves nothing"
check 'out endless_loop 2 | grep -q "not scored: the test .the script runs. failed"' "a failed gate scores the later tests 0"
# nothing escaped the run folders
check '[ ! -e /tmp/gfxlab-grade-escape.png ] && [ ! -e work/lab02.png ]' "no file was written outside the run's folder"
check '[ -z "$(ls work)" ]' "the runs' folders are removed afterwards"
# the results of each submission: its picture, the difference, its printed output
for f in lab02.png diff3-lab02.png result.json results.json stdout.txt; do
    check "[ -s res/wrong_angle/$f ]" "res/wrong_angle/$f is written"
done
check '[ -s res/reference/lab02.png ]' "the reference's picture is kept once"
check '[ ! -e res/correct/diff3-lab02.png ]' "identical pictures get no difference image"
check '[ ! -e res/wrong_angle/diff4-lab02.png ]' "tests comparing one picture the same way share one comparison and difference image"
check '[ "$(wc -c < res/gigabytes/stdout.txt)" = 1048576 ]' "printed output is kept up to the 1 MiB limit"
check 'grep -q "\"truncated\": true" res/gigabytes/result.json' "and flagged as cut"
# the difference image: the same size as the picture, red where it differs
"$GFX" compare res/reference/lab02.png res/wrong_angle/diff3-lab02.png --threshold 1 > cmp.txt
check 'grep -q "^match" cmp.txt' "the difference image has the picture's size ($(cat cmp.txt))"
# a submission's printed fake report never reaches the grader's output
expect_rc 0 "$GFX" grade "$SPEC" "$CLASS/fake_report" --format tap --work "$OUT/work"
check '[ "$(grep -c "TAP version" stdout.txt)" = 1 ] && ! grep -q "^ *ok [0-9]* - passed" stdout.txt && ! grep -q "^ *{" stdout.txt' \
      "no line the submission printed reaches the grader's TAP (quoted in a message at most)"
check 'grep -q "^not ok 3 - the four houses" stdout.txt' "the fake report's picture test fails"
finish
