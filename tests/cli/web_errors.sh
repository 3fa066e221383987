# Bad output for the web side: unwritable paths, a size budget that cannot
# be met, a page that cannot be written. Each is a clear error with the
# right exit status, and no file — partial, temporary or finished — is left
# (besides NAME.error.png, the picture of a run that failed after drawing).
. "$(dirname "$0")/lib.sh"
DATA=$SRC/examples/data
mkdir -p o
nothing_left() { [ -z "$(ls -A o | grep -v '\.error\.png$')" ]; }

# save(..., optimize: true) and save_image() into a missing directory: I/O error 74
printf 'canvas(8, 8)\nsave("missing/x.png", optimize: true)\n' > s1.gfx
expect_rc 74 "$GFX" -o o s1.gfx
expect_file stderr.txt "s1.gfx:2:6: error: save: cannot write 'missing/x.png': No such file or directory
    2 | save(\"missing/x.png\", optimize: true)
      |      ^~~~~~~~~~~~~~~
gfxlab: wrote o/s1.error.png (the picture as far as the script got)"
check nothing_left "a failed optimized save leaves nothing"
printf 'canvas(8, 8)\nsave_image(getimage(0, 0, 7, 7), "missing/x.png", colors: 4)\n' > s2.gfx
expect_rc 74 "$GFX" -o o s2.gfx
check 'grep -q "save_image: cannot write .missing/x.png.: No such file or directory" stderr.txt' \
      "save_image names the file it cannot write"
check nothing_left "a failed save_image leaves nothing"

# max_kb: too small for even two colours: error 70 at max_kb:, no file
printf 'canvas(64, 64)\nfor x in 0..64 { for y in 0..64 { putpixel(x, y, rgb(x * 4, y * 4, random(256))) } }\nsave("tiny.png", max_kb: 0.1)\n' > s3.gfx
expect_rc 70 "$GFX" -o o s3.gfx
check 'grep -q "s3.gfx:3:18: error: save: cannot fit .tiny.png. in 102 bytes: 2 colours already take" stderr.txt' \
      "max_kb says what does not fit: $(head -1 stderr.txt)"
check nothing_left "a budget that cannot be met leaves nothing"
# the same budget that can be met writes a file within it
printf 'canvas(64, 64)\nfor x in 0..64 { for y in 0..64 { putpixel(x, y, rgb(x * 4, y * 4, random(256))) } }\nsave("fits.png", max_kb: 3)\n' > s4.gfx
expect_rc 0 "$GFX" -o o s4.gfx
check '[ "$(wc -c < o/fits.png)" -le 3072 ]' "max_kb: 3 gives at most 3072 bytes"
rm -f o/fits.png

# a page whose own file cannot be written: the images it wrote are removed again
mkdir o/page.html
printf 'webpage("page.html", images: ["%s/coffee.png"], optimize: false)\n' "$DATA" > w1.gfx
expect_rc 74 "$GFX" -o o w1.gfx
check 'grep -q "webpage: cannot write .page.html.: it is a folder" stderr.txt' "the page's write error names it: $(head -1 stderr.txt)"
check '[ "$(ls -A o | grep -v "\.error\.png$")" = page.html ] && [ -z "$(ls -A o/page.html)" ]' "no image or temporary file is left"
rmdir o/page.html
# a page in a missing directory: nothing is written at all
printf 'canvas(8, 8)\nwebpage("missing/page.html", images: [getimage(0, 0, 7, 7)])\n' > w2.gfx
expect_rc 74 "$GFX" -o o w2.gfx
check nothing_left "a page in a missing directory writes nothing"
# a bad entry is found before anything is read or written
printf 'webpage("p.html", images: ["%s/coffee.png", nil])\n' "$DATA" > w3.gfx
expect_rc 70 "$GFX" -o o w3.gfx
check 'grep -q "item 2: a file name, an image or a list \[source, alt, width\] expected, got nil" stderr.txt' \
      "bad entries are named by position"
check nothing_left "a bad entry writes nothing"
# a file that is not an image
printf 'not an image\n' > notes.txt
printf 'webpage("p.html", images: ["notes.txt"])\n' > w4.gfx
expect_rc 74 "$GFX" -o o w4.gfx
check 'grep -q "webpage: cannot read .notes.txt.: not a PNG, GIF or JPEG file" stderr.txt' \
      "a file that is no image is named: $(head -1 stderr.txt)"
check nothing_left "a bad source writes nothing"
# resizing to 0 or past the limits, 0 or 300 colours: errors, and no output
printf 'canvas(8, 8)\nlet i = getimage(0, 0, 7, 7)\nsave_image(resize(i, 100000, 100000), "big.png")\n' > r1.gfx
expect_rc 70 "$GFX" -o o r1.gfx
check 'grep -q "larger than the limit of 16384 pixels per side" stderr.txt' "huge resize refused"
expect_rc 70 "$GFX" -o o --max-side 100 -e 'canvas(8, 8); print(resize(getimage(0, 0, 7, 7), 200, 10))'
check 'grep -q "size 200x10 is larger than the limit of 100 pixels per side" stderr.txt' \
      "the interpreter's --max-side applies to resize: $(head -1 stderr.txt)"
expect_rc 70 "$GFX" -o o -e 'canvas(8, 8); save("q.png", colors: 300)'
check nothing_left "no file after a refused palette"
finish
