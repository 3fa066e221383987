# The implicit output: only a script that drew (or made a canvas) leaves
# NAME.png; --frame N writes only frame N.
. "$(dirname "$0")/lib.sh"
mkdir -p o1 o2 o3 o4
expect_rc 0 "$GFX" -o o1 -e 'print(text_size("abc").x > 0)'
expect_file stdout.txt "true"
check '[ -z "$(ls -A o1)" ]' "measuring text draws nothing: no out.png"
expect_rc 0 "$GFX" -q -o o1 -e 'print(getpixel(1, 1) == BLACK, len(layers()))'
check '[ -z "$(ls -A o1)" ]' "reading pixels draws nothing"
expect_rc 0 "$GFX" -q -o o2 -e 'canvas(10, 10)'
check '[ -f o2/out.png ]' "a canvas made counts"
expect_rc 0 "$GFX" -q -o o3 -e 'putpixel(1, 1, RED)'
check '[ -f o3/out.png ]' "drawing counts"
# --frame N on a script without frames: refused, and its saves wrote nothing
printf 'canvas(8, 8)\nputpixel(1, 1, RED)\nsave("still.png")\nsave_image(snapshot(), "copy.png")\n' > still.gfx
expect_rc 64 "$GFX" -q --frame 3 -o o4 still.gfx
check '[ -z "$(ls -A o4)" ]' "--frame on a script without frames writes nothing: $(ls -A o4)"
check 'grep -q "no frames" stderr.txt' "--frame says there are no frames: $(head -1 stderr.txt)"
# --frame N of an animation: only NAME.png, the script's saves are previews
printf 'canvas(8, 8)\nframes(4) { putpixel(frame, 0, WHITE) }\nsave("anim.gif")\nsave("still.png")\n' > anim.gfx
expect_rc 0 "$GFX" -q --frame 2 -o o5 anim.gfx
check '[ "$(ls -A o5)" = "anim.png" ]' "--frame N writes only NAME.png: $(ls -A o5)"
finish
