# The HTML report of gfxlab grade: per submission the reference, submission
# and difference images side by side, the score per test, the error with its
# source line and caret, the diff of printed output. Headless Chromium opens
# it and every image must have loaded; tidy, when present, finds no error.
# Chromium (Debian's package `chromium`) is required when CI is set.
. "$(dirname "$0")/lib.sh"
SPEC=$SRC/examples/grading/lab02/lab02.grade.gfx
C=$SRC/tests/grade/lab02
mkdir -p work
expect_rc 0 "$GFX" grade "$SPEC" "$C/correct" "$C/wrong_angle" "$C/endless_recursion" "$C/fake_report" \
    "$SRC/tests/grade/lab02/truncated" --out res --work "$OUT/work" -q -j 2
H=res/index.html
check 'head -1 $H | grep -qx "<!DOCTYPE html>"' "an HTML5 page"
check 'grep -q "<h2>wrong_angle: 13 / 20</h2>" $H' "a section per submission with its score"
check 'grep -q "<img src=\"reference/lab02.png\" alt=\"reference\">" $H' "the reference image"
check 'grep -q "<img src=\"wrong_angle/lab02.png\" alt=\"submission\">" $H' "the submission's image"
check 'grep -q "<img src=\"wrong_angle/diff3-lab02.png\" alt=\"difference\">" $H' "the difference image"
check 'grep -q "lab02.gfx:6:3: error: stack overflow: more than 1000 nested calls" $H' "the error with its location"
check 'grep -q "^    6 |   house(k + 1)$" $H && grep -q "^      |   ^</pre>$" $H' "its source line and a caret under column 3"
check 'grep -q "<span class=\"ins\">+TAP version 14</span>" $H' "the diff of printed output (what the fake report printed)"
check 'grep -q "<td class=\"failed num\">9</td>" $H' "the summary table scores each test"
check '! grep -q "<script" $H' "no script in the page"
if command -v tidy >/dev/null 2>&1; then
    tidy -q -e $H >tidy.txt 2>&1
    check '! grep -q "Error:" tidy.txt' "tidy finds no error: $(grep Error: tidy.txt | head -3)"
fi
CHROME=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROME" ]; then
    if [ -n "${CI:-}" ]; then
        echo "FAIL: chromium is not installed (apt-get install chromium); required when CI is set"
        fails=$((fails+1))
    else
        echo "skip: chromium is not installed; the browser checks did not run"
    fi
    finish
    exit 0
fi
# a copy of the report with a script that counts the images that loaded
sed 's|</body>|<script>addEventListener("load", function () { var n = 0, bad = [], im = document.images; for (var i = 0; i < im.length; i++) { if (im[i].complete \&\& im[i].naturalWidth > 0) n++; else bad.push(im[i].getAttribute("src")); } var p = document.createElement("pre"); p.id = "result"; p.textContent = "LOADED " + n + "/" + im.length + " " + bad.join(","); document.body.appendChild(p); });</script></body>|' \
    $H > res/probe.html
profile=$(mktemp -d)
timeout 60 "$CHROME" --headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run \
    --disable-component-update --disable-sync --disable-dev-shm-usage --user-data-dir="$profile" \
    --virtual-time-budget=10000 --dump-dom "file://$OUT/res/probe.html" > dom.txt 2>chrome.err
rm -rf "$profile"
n=$(grep -o "<img " $H | wc -l)
check "[ $n -ge 10 ] && grep -q 'LOADED $n/$n ' dom.txt" \
      "chromium loaded all $n images (got: $(grep -o 'LOADED[^<]*' dom.txt))"
finish
