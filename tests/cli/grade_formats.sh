# The result formats of gfxlab grade, all from one grading: Gradescope's
# results.json (per submission, with every field Gradescope reads), TAP
# version 14 (checked line by line against the grammar: one plan per level,
# points in order, YAML blocks indented by two, subtests indented by four
# and closed by a point named like the subtest), JUnit XML (well formed,
# counts agreeing), JSON and CSV; several formats at once, each to its own
# file, and TAP to a descriptor the submissions cannot reach.
. "$(dirname "$0")/lib.sh"
SPEC=$SRC/examples/grading/lab02/lab02.grade.gfx
C=$SRC/tests/grade/lab02
mkdir -p work
# tap_check FILE: the TAP 14 grammar, as far as gfxlab grade writes it
tap_check() {
    awk '
    function fail(m) { printf "TAP line %d: %s: %s\n", NR, m, $0; bad = 1 }
    function close_level(l, desc) {
        if (plan[l] == "" ) fail("a subtest without a plan")
        else if (plan[l] != count[l]) fail("plan " plan[l] " but " count[l] " points")
        if (sub_name[l - 1] != "" && desc != sub_name[l - 1]) fail("subtest \"" sub_name[l - 1] "\" closed by \"" desc "\"")
        plan[l] = ""; count[l] = 0; sub_name[l - 1] = ""
    }
    NR == 1 { if ($0 != "TAP version 14") fail("the first line is not TAP version 14"); next }
    {
        match($0, /^ */); ind = RLENGTH; body = substr($0, ind + 1)
        if (in_yaml) {
            if (ind == yaml_ind && body == "...") in_yaml = 0
            else if (ind < yaml_ind && body != "") fail("a YAML line left of its block")
            next
        }
        if (body == "---") {
            if (ind % 4 != 2 || !just_point) fail("a YAML block not right after its point")
            in_yaml = 1; yaml_ind = ind; just_point = 0; next
        }
        just_point = 0
        if (ind % 4 != 0) { fail("indented by " ind); next }
        l = ind / 4
        if (body ~ /^1\.\.[0-9]+$/) { if (plan[l] != "") fail("a second plan"); plan[l] = substr(body, 4) + 0; next }
        if (body ~ /^# Subtest: /) { sub_name[l] = substr(body, 12); next }
        if (body ~ /^#/) next
        if (body ~ /^(not )?ok [0-9]+( - |$)/) {
            desc = body; sub(/^(not )?ok [0-9]+( - )?/, "", desc); sub(/ # (SKIP|TODO).*$/, "", desc)
            n = body; sub(/^(not )?ok /, "", n); n = n + 0
            if (count[l + 1] > 0 || plan[l + 1] != "") close_level(l + 1, desc)
            if (n != count[l] + 1) fail("point " n " after " count[l])
            count[l] = n; just_point = 1; points++
            next
        }
        fail("not TAP")
    }
    END {
        if (in_yaml) fail("an unclosed YAML block")
        if (plan[0] == "") fail("no plan")
        else if (plan[0] != count[0]) fail("plan " plan[0] " but " count[0] " points")
        exit bad
    }' "$1"
}

# {====== one submission ======}
expect_rc 0 "$GFX" grade "$SPEC" "$C/wrong_angle" --work "$OUT/work" \
    --format gradescope=gs.json --format tap=one.tap --format junit=one.xml --format csv=one.csv \
    --format json=one.json
check '[ ! -s stdout.txt ]' "with every format in a file, nothing is printed"
check 'tap_check one.tap' "one submission: valid TAP 14"
check '[ "$(head -2 one.tap | tail -1)" = "1..5" ] && grep -q "^not ok 3 - the four houses$" one.tap' \
      "a plan and one point per test"
check 'grep -q "^  score: 9$" one.tap && grep -q "^  max_score: 12$" one.tap' "points in the YAML block"
if command -v python3 >/dev/null 2>&1; then
    cat > gs_check.py <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["score"] == 13, r["score"]
assert isinstance(r["execution_time"], (int, float)) and isinstance(r["output"], str)
assert len(r["tests"]) == 5
for i, t in enumerate(r["tests"]):
    for k in ("name", "number", "score", "max_score", "status", "output", "visibility"):
        assert k in t, (i, k)
    assert t["number"] == str(i + 1) and t["status"] in ("passed", "failed")
    assert t["visibility"] == "visible"
    assert (t["status"] == "passed") == (t["score"] == t["max_score"]), t
assert sum(t["score"] for t in r["tests"]) == r["score"]
assert r["tests"][2]["extra_data"]["figures"]["differing"] > 0
PY
    check 'python3 gs_check.py gs.json' "Gradescope's results.json has every field, scores adding up"
    check 'python3 -m json.tool one.json > /dev/null' "the JSON results are valid JSON"
else
    echo "note: python3 is not installed; the JSON checks did not run"
fi
if command -v xmllint >/dev/null 2>&1; then
    check 'xmllint --noout one.xml' "the JUnit XML is well formed"
fi
check 'grep -q "<testsuites name=\"lab02.grade.gfx\" tests=\"5\" failures=\"3\" errors=\"0\" skipped=\"0\"" one.xml' \
      "JUnit counts the tests and failures"
check '[ "$(grep -c "<testcase " one.xml)" = 5 ] && [ "$(grep -c "<failure " one.xml)" = 3 ]' \
      "one testcase per test, a failure element per failed one"
expect_file one.csv "submission,score,max_score,run,the script runs,it saves lab02.png itself,the four houses,nothing else is drawn,the matrix of copy 3 is printed
wrong_angle,13,20,ok,2,2,9,0,0"

# Gradescope's way: one submission, --out the results folder
mkdir -p autograder/submission
cp "$C/wrong_angle/lab02.gfx" autograder/submission/
expect_rc 0 "$GFX" grade "$SPEC" autograder/submission --out autograder/results --work "$OUT/work" -q
check 'grep -q "^  \"score\": 13,$" autograder/results/results.json' "one submission: results.json at the top of --out"

# {====== a batch: subtests, skipped and errors ======}
expect_rc 0 "$GFX" grade "$SPEC" "$C/correct" "$C/endless_recursion" "$C/fake_report" \
    --work "$OUT/work" --out res -j 2 -q
check 'tap_check res/results.tap' "a batch: valid TAP 14 with a subtest per submission"
check 'grep -q "^# Subtest: endless_recursion$" res/results.tap && grep -q "^not ok 2 - endless_recursion$" res/results.tap' \
      "the subtest is closed by a point named like it"
check 'grep -q "^    not ok 2 - it saves lab02.png itself # SKIP a gate failed$" res/results.tap' \
      "tests after a failed gate are skipped in TAP"
check 'xmllint --noout res/junit.xml' "the batch's JUnit XML is well formed"
check '[ "$(grep -c "<testsuite " res/junit.xml)" = 3 ] && [ "$(grep -c "<skipped " res/junit.xml)" = 4 ]' \
      "a suite per submission; gated tests are skipped"
for s in correct endless_recursion fake_report; do
    check "[ -s res/$s/results.json ] && [ -s res/$s/result.json ]" "res/$s has its Gradescope results.json"
done
check '[ ! -e res/results.json ]' "no class-wide results.json: Gradescope's is per submission"
check '[ -s res/index.html ] && [ -s res/summary.csv ] && [ -s res/grade.json ]' "the summaries are written"
# --format with several submissions and no file: TAP to standard output
expect_rc 0 "$GFX" grade "$SPEC" "$C/correct" "$C/wrong_pivot" --work "$OUT/work" --format tap
check 'tap_check stdout.txt' "TAP on standard output"
expect_rc 64 "$GFX" grade "$SPEC" "$C/correct" "$C/wrong_pivot" --work "$OUT/work" --format gradescope=x.json
check 'grep -q "gradescope results are per submission" stderr.txt' "Gradescope's format wants one submission or --out"
expect_rc 64 "$GFX" grade "$SPEC" "$C/correct" --format tap --format csv
check 'grep -q "only one format can go to standard output" stderr.txt' "two formats cannot share standard output"
# TAP to descriptor 3, which the submission cannot write to: its fd 3 is closed
cat > fd3.gfx <<'G'
print("hello")
G
mkdir -p fdsub
cp "$C/correct/lab02.gfx" fdsub/
expect_rc 0 sh -c "\"$GFX\" grade \"$SPEC\" fdsub --work \"$OUT/work\" --format tap=fd:3 3> fd3.tap"
check 'tap_check fd3.tap && grep -q "^ok 3 - the four houses$" fd3.tap' "TAP written to descriptor 3"
check '[ ! -s stdout.txt ]' "and nothing to standard output"
expect_rc 64 "$GFX" grade "$SPEC" fdsub --format tap=fd:9
check 'grep -q "tap=fd:N needs an open descriptor" stderr.txt' "a closed descriptor is a usage error"
# a progress line on a terminal (script(1) gives the grader one), none otherwise
if command -v script >/dev/null 2>&1; then
    script -qec "\"$GFX\" grade \"$SPEC\" \"$C/correct\" \"$C/wrong_angle\" --out prog --work \"$OUT/work\"" /dev/null > tty.txt 2>&1
    check 'tr "\r" "\n" < tty.txt | grep -q "^graded 2/2, 1 with full marks$"' "a progress line on a terminal ($(tr '\r' '|' < tty.txt))"
    expect_rc 0 "$GFX" grade "$SPEC" "$C/correct" --out prog2 --work "$OUT/work"
    check '! grep -q "graded" stderr.txt' "and none when standard error is not a terminal"
fi
finish
