# gfxlab compare A B: exit 0 when the images match under the options, 1 when
# they differ, 2 when a file cannot be read or the sizes differ, 64 for a
# usage error; --json carries every figure and the bounding box; --diff
# writes the difference image (red differing, yellow anti-aliased, a faded
# copy of A elsewhere); GIFs compare frame by frame with their frame counts
# and delays.
. "$(dirname "$0")/lib.sh"
pic() {  # pic NAME X: a 60x40 picture with a white rectangle outline at x = X
    printf 'canvas(60, 40)\nsetcolor(WHITE)\nrectangle(%s, 10, %s, 30)\nsetcolor(YELLOW)\nline(5, 35, 50, 35)\nsave("%s.png")\n' "$2" "$(($2 + 30))" "$1" > "$1.gfx"
    "$GFX" -q -o . "$1.gfx"
}
pic a 10
pic b 11
pic c 10
expect_rc 0 "$GFX" compare a.png c.png
expect_file stdout.txt "match: identical (2400 pixels)"
expect_rc 1 "$GFX" compare a.png b.png
check 'grep -q "^differ: 80 differing pixels (at most 0 allowed): 80 of 2400 pixels differ (3.33%) in 32x21 at (10, 10)" stdout.txt' \
      "the rectangle moved by a pixel: both columns at each side differ (21 + 19 on each) ($(cat stdout.txt))"
expect_rc 0 "$GFX" compare a.png b.png --shift 1
check 'grep -q "80 within the shift" stdout.txt' "one pixel of shift forgives them, and counts them"
expect_rc 0 "$GFX" compare a.png b.png --max-diff 80
expect_rc 1 "$GFX" compare a.png b.png --max-diff 79
expect_rc 0 "$GFX" compare a.png b.png --max-diff-ratio 0.034
expect_rc 1 "$GFX" compare a.png b.png --exact --shift 1
expect_rc 0 "$GFX" compare a.png b.png --region 0,32,60,8
expect_rc 0 "$GFX" compare a.png b.png --color YELLOW
expect_rc 1 "$GFX" compare a.png b.png --color WHITE
expect_rc 0 "$GFX" compare a.png b.png --color '#ffffff' --shift 1
# --json: every figure
expect_rc 1 "$GFX" compare a.png b.png --json
for k in '"match": false' '"differing": 80' '"changed": 80' '"pixels": 2400' '"antialiased": 0' \
         '"bbox": {"x": 10, "y": 10, "w": 32, "h": 21}' '"mae": [' '"psnr": ' '"ssim": ' \
         '"frames_a": 1' '"size_a": [60, 40]'; do
    check "grep -qF '$k' stdout.txt" "--json has $k"
done
if command -v python3 >/dev/null 2>&1; then
    check 'python3 -m json.tool stdout.txt > /dev/null' "--json is valid JSON"
fi
expect_rc 0 "$GFX" compare a.png c.png --json
check 'grep -qF "\"psnr\": null" stdout.txt && grep -qF "\"bbox\": null" stdout.txt' \
      "identical: infinite PSNR is null, no bounding box"
# --diff: 80 red pixels, the rest gray
expect_rc 1 "$GFX" compare a.png b.png --diff d.png
check '[ -s d.png ]' "the difference image is written"
expect_rc 0 "$GFX" compare d.png d.png --color '#ff0000' --threshold 0 --json
check 'grep -qF "\"pixels\": 80" stdout.txt' "80 red pixels in the difference image"
# failures: unreadable, sizes, usage
expect_rc 2 "$GFX" compare a.png missing.png
expect_file stderr.txt "gfxlab compare: cannot load 'missing.png': No such file or directory"
printf 'not an image' > junk.png
expect_rc 2 "$GFX" compare a.png junk.png
check 'grep -q "junk.png" stderr.txt' "a file that is no image is named"
printf 'canvas(61, 40)\nsave("big.png")\n' > big.gfx
"$GFX" -q -o . big.gfx
expect_rc 2 "$GFX" compare a.png big.png
expect_file stdout.txt "differ: the size is 61x40 instead of 60x40"
expect_rc 64 "$GFX" compare a.png
expect_rc 64 "$GFX" compare a.png b.png --shift 17
expect_rc 64 "$GFX" compare a.png b.png --threshold x
expect_rc 64 "$GFX" compare a.png b.png --region 1,2,3
expect_rc 64 "$GFX" compare a.png b.png --bogus
expect_file stderr.txt "gfxlab compare: unknown option '--bogus'
(try 'gfxlab compare --help')"
expect_rc 2 "$GFX" compare a.png b.png --mask missing.png
# GIFs: frame counts and delays count
gif() {  # gif NAME FRAMES DELAY
    printf 'canvas(30, 20)\nframes(%s, delay: %s) {\n  background(BLACK)\n  setcolor(WHITE)\n  circle(15, 10, 2 + frame)\n}\nsave("%s.gif")\n' "$2" "$3" "$1" > "$1.gfx"
    "$GFX" -q -o . "$1.gfx"
}
gif g1 6 5
gif g2 6 5
gif g3 5 5
gif g4 6 7
expect_rc 0 "$GFX" compare g1.gif g2.gif
check 'grep -q "6 frames (expected 6), 0 delays differ" stdout.txt' "GIFs compare frame by frame"
expect_rc 1 "$GFX" compare g1.gif g3.gif
check 'grep -q "^differ: 5 frames instead of 6" stdout.txt' "a missing frame differs ($(cat stdout.txt))"
expect_rc 1 "$GFX" compare g1.gif g4.gif
check 'grep -q "^differ: 6 frame delays differ" stdout.txt' "delays are compared"
expect_rc 0 "$GFX" compare g1.gif g4.gif --no-delays
expect_rc 0 "$GFX" compare --help
check 'grep -q "exit status: 0 match, 1 differ, 2" stdout.txt' "the help states the exit codes"
finish
