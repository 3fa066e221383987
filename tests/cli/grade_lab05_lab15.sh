# gfxlab grade with the 3D lab spec (lab 5) and the animation lab spec
# (lab 15) of examples/grading/ over the submissions in tests/grade/: each
# gets its expected score. A computed value is checked with computes()
# (numbers within a tolerance), a GIF frame by frame with its frame count
# and delays, and the implicit NAME.gif of a script that saved nothing
# does not count as the file the spec asks for.
. "$(dirname "$0")/lib.sh"
mkdir -p work
expect_rc 0 "$GFX" grade "$SRC/examples/grading/lab05/lab05.grade.gfx" "$SRC/tests/grade/lab05" \
    -j 2 --out r5 --work "$OUT/work" -q
expect_file r5/summary.csv "submission,score,max_score,run,the script runs,it saves lab05.png itself,the solids,the whole picture,the turned corner,the corner is printed
correct,20,20,ok,1,1,9,3,3,3
missing_shape,14,20,ok,1,1,6,0,3,3
no_depth_test,11,20,ok,1,1,3,0,3,3
other_route,20,20,ok,1,1,9,3,3,3
wrong_angle,5,20,ok,1,1,3,0,0,0
wrong_pivot,5,20,ok,1,1,3,0,0,0"
check 'grep -q "corner gives \[1.4142135623730951, 1, 0\], expected \[1.3660254037844386, 1, 0.3660254037844386\]" r5/wrong_angle/results.json' \
      "computes() shows the value and the expected one"
check 'grep -q "corner = \[1.3660254037844386, 1, 0.3660254037844386\] as expected" r5/other_route/results.json' \
      "a value computed another way (sin and cos) is within the tolerance"
check 'grep -q "region 120x300 at (280, 0): [0-9]* differing pixels" r5/missing_shape/results.json' \
      "the missing cone costs its region"

expect_rc 0 "$GFX" grade "$SRC/examples/grading/lab15/lab15.grade.gfx" "$SRC/tests/grade/lab15" \
    -j 2 --out r15 --work "$OUT/work" -q
expect_file r15/summary.csv "submission,score,max_score,run,the script runs,it saves spin.gif itself,24 frames of 8/100 s,the turning square,the caption
correct,20,20,ok,1,1,2,12,4
missing_text,16,20,ok,1,1,2,12,0
not_saved,1,20,ok,1,0,0,0,0
other_route,20,20,ok,1,1,2,12,4
wrong_delay,18,20,ok,1,1,0,12,4
wrong_direction,8,20,ok,1,1,2,0,4
wrong_frame_count,2,20,ok,1,1,0,0,0"
check 'grep -q "20 frames instead of 24" r15/wrong_frame_count/results.json' "the frame count is named"
check 'grep -q "24 frame delays differ" r15/wrong_delay/results.json' "differing delays are named"
check 'grep -q "no spin.gif; the run saved lab15.gif" r15/not_saved/results.json' \
      "the implicit lab15.gif is not the spin.gif the spec asks for"
check '[ -s r15/wrong_direction/diff4-spin.png ]' "a GIF's difference image is its worst frame, as PNG"
finish
