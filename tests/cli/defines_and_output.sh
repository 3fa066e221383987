# -D overrides, -o output directories, implicit and explicit saves.
. "$(dirname "$0")/lib.sh"
cat > defs.gfx <<'G'
let size = 10
let name = "default"
print(size * 2, name, flag)
G
expect_rc 65 "$GFX" defs.gfx
expect_rc 0 "$GFX" -D size=21 -D name=hello -D flag=true defs.gfx
expect_file stdout.txt "42 hello true"
expect_rc 0 "$GFX" -Dflag=#ff0000 defs.gfx
expect_file stdout.txt "20 default #ff0000"
expect_rc 0 "$GFX" -D flag=RED defs.gfx
expect_file stdout.txt "20 default RED"
# a script that draws and saves nothing leaves NAME.png in the output dir
printf 'canvas(4, 3)\nputpixel(1, 1, WHITE)\n' > dot.gfx
expect_rc 0 "$GFX" -q -o out/nested dot.gfx
check '[ -f out/nested/dot.png ]' "implicit save writes out/nested/dot.png"
expect_rc 0 "$GFX" dot.gfx
check 'grep -q "wrote dot.png" stderr.txt' "implicit save is reported on stderr"
expect_rc 0 "$GFX" -q -e 'canvas(2, 2)'
check '[ -f out.png ]' "-e scripts that draw leave out.png"
# a script that only prints leaves nothing
rm -f *.png
printf 'print(1)\n' > quiet.gfx
expect_rc 0 "$GFX" quiet.gfx
check '[ ! -f quiet.png ]' "a script that never touches the canvas writes no PNG"
# an explicit save goes to the output dir, and suppresses the implicit one
printf 'canvas(3, 3)\nsave("mine.png")\n' > explicit.gfx
expect_rc 0 "$GFX" -o o2 explicit.gfx
check '[ -f o2/mine.png ] && [ ! -f o2/explicit.png ]' "save() writes to -o and replaces the implicit file"
# an unwritable path fails with 74 and leaves no partial or temporary file
printf 'canvas(3, 3)\nsave("missing-dir/x.png")\n' > fail.gfx
expect_rc 74 "$GFX" -o o3 fail.gfx
expect_file stderr.txt "fail.gfx:2:6: error: save: cannot write 'missing-dir/x.png': No such file or directory
    2 | save(\"missing-dir/x.png\")
      |      ^~~~~~~~~~~~~~~~~~~
gfxlab: wrote o3/fail.error.png (the picture as far as the script got)"
check '[ "$(ls -A o3)" = fail.error.png ]' "a failed save leaves nothing behind but the error picture"
expect_rc 70 "$GFX" -e 'canvas(1, 1); save("x.bmp")'
check 'grep -q "unsupported file type" stderr.txt' "unknown extensions are refused"
finish
