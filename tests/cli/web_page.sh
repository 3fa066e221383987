# webpage(): the page and its optimized images, checked as a browser sees
# them. Headless Chromium loads the page at device scale 1 and 2 (so both the
# 1x and the 2x files of every srcset are fetched): every image must have
# loaded (naturalWidth > 0), and a screenshot must not be blank. tidy, when
# present, checks that the page is valid HTML5 without a warning.
# Chromium (Debian's package `chromium`) is required when CI is set; without
# CI a missing browser skips those checks with a message.
. "$(dirname "$0")/lib.sh"
DATA=$SRC/examples/data
cat > page.gfx <<G
canvas(160, 120)
setbkcolor(WHITE); cleardevice()
setfillstyle(SOLID_FILL, RED); bar(10, 10, 70, 60)
setcolor(BLUE); circle(110, 70, 35)
let drawing = getimage(0, 0, 159, 119)
let r = webpage("index.html", title: "Lab 12 & <friends>", intro: "Optimized for the web.",
                images: [["$DATA/coffee.png", "A cup of coffee", 300],
                         ["$DATA/astronaut.png", "An astronaut"],
                         [drawing, "A lab drawing"]], colors: 256, optimize: false)
for p in r { print(p.src, p.src2x, p.width, p.height) }
G
expect_rc 0 "$GFX" -q -o out page.gfx
expect_file stdout.txt "coffee-300.png coffee-600.png 300 200
astronaut-256.png astronaut-512.png 256 256
a-lab-drawing-80.png a-lab-drawing-160.png 80 60"
for f in index.html coffee-300.png coffee-600.png astronaut-256.png astronaut-512.png \
         a-lab-drawing-80.png a-lab-drawing-160.png; do
    check "[ -s out/$f ]" "webpage wrote out/$f"
done
check '[ -z "$(find out -name "*.tmp*")" ]' "no temporary files are left"
check 'head -1 out/index.html | grep -qx "<!DOCTYPE html>"' "the page starts with the HTML5 doctype"
check 'grep -q "<title>Lab 12 &amp; &lt;friends&gt;</title>" out/index.html' "the title is escaped"
check '[ "$(grep -c "<img src=" out/index.html)" = 3 ]' "three images on the page"
check 'grep -q "<img src=\"coffee-300.png\" srcset=\"coffee-300.png 1x, coffee-600.png 2x\" width=\"300\" height=\"200\" alt=\"A cup of coffee\">" out/index.html' \
      "img has src, srcset 1x/2x, width, height and alt"
check 'grep -q "<td class=\"num\">466,706 B</td>" out/index.html' "the table shows the original size"
check 'grep -q "PNG palette, 256 colours" out/index.html' "the table shows the optimized format"
# the same script gives the same bytes
mkdir -p again
expect_rc 0 "$GFX" -q -o again page.gfx
check 'for f in out/*; do cmp -s "$f" "again/${f#out/}" || exit 1; done' "two runs write identical files"
if command -v tidy >/dev/null 2>&1; then
    check 'tidy -q -e out/index.html >tidy.txt 2>&1' "tidy finds no error or warning: $(cat tidy.txt 2>/dev/null)"
else
    echo "note: tidy is not installed; HTML validation skipped"
fi

# {====== In a browser ======}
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
chrome() {
    profile=$(mktemp -d)
    timeout 60 "$CHROME" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --disable-dev-shm-usage --user-data-dir="$profile" "$@" 2>chrome.err
    rc=$?
    rm -rf "$profile"
    return $rc
}
# a copy of the page with a script that reports how many images loaded
sed 's|</body>|<script>addEventListener("load", function () { var n = 0, im = document.images; for (var i = 0; i < im.length; i++) if (im[i].complete \&\& im[i].naturalWidth > 0) n++; var p = document.createElement("pre"); p.id = "result"; p.textContent = "LOADED " + n + "/" + im.length + " " + im[0].currentSrc.replace(/.*\\//, ""); document.body.appendChild(p); });</script></body>|' \
    out/index.html > out/probe.html
for scale in 1 2; do
    chrome --force-device-scale-factor=$scale --virtual-time-budget=10000 --dump-dom \
        "file://$OUT/out/probe.html" > dom$scale.txt
    want=$([ $scale = 1 ] && echo coffee-300.png || echo coffee-600.png)
    check "grep -q 'LOADED 3/3 $want' dom$scale.txt" \
          "at scale $scale every image loaded, the first from $want (got: $(grep -o 'LOADED[^<]*' dom$scale.txt))"
done
chrome --window-size=1200,900 --screenshot="$OUT/shot.png" "file://$OUT/out/index.html" >/dev/null
check '[ -s shot.png ]' "chromium took a screenshot"
# count the screenshot's colours with a small libpng program
cat > colors.c <<'C'
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
int main(int argc, char **argv)
{
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (argc < 2 || !png_image_begin_read_from_file(&im, argv[1]))
        return 2;
    im.format = PNG_FORMAT_RGB;
    size_t n = (size_t)im.width * im.height;
    unsigned char *px = malloc(n * 3), *seen = calloc(1 << 21, 1);
    if (!px || !seen || !png_image_finish_read(&im, NULL, px, 0, NULL))
        return 2;
    long count = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned v = (unsigned)px[3 * i] << 16 | (unsigned)px[3 * i + 1] << 8 | px[3 * i + 2];
        if (!(seen[v >> 3] & (1 << (v & 7)))) {
            seen[v >> 3] |= (unsigned char)(1 << (v & 7));
            count++;
        }
    }
    printf("%u %u %ld\n", im.width, im.height, count);
    return 0;
}
C
if cc -O2 -o colors colors.c -lpng 2>cc.err; then
    read -r shot_w shot_h shot_n <<EOF2
$(./colors shot.png)
EOF2
    check '[ "${shot_w:-0}" = 1200 ] && [ "${shot_n:-0}" -gt 100 ]' \
          "the screenshot is 1200 px wide and not blank (got ${shot_w:-?}x${shot_h:-?} with ${shot_n:-?} colours)"
else
    echo "FAIL: cannot compile the colour counter: $(cat cc.err)"; fails=$((fails+1))
fi
finish
