# A script that fails after drawing leaves NAME.error.png, the picture as
# far as it got (-e and standard input: out.error.png); a syntax error (it
# drew nothing), --sandbox and --frame leave none; a run that succeeds
# leaves its ordinary output only.
. "$(dirname "$0")/lib.sh"
printf 'canvas(4, 3)\nbackground(BLUE)\nputpixel(1, 1, RED)\nputpixel(2, 2, "x")\nputpixel(3, 2, RED)\n' > fail.gfx
expect_rc 70 "$GFX" -o o fail.gfx
check '[ -f o/fail.error.png ] && [ ! -e o/fail.png ]' "fail.error.png, not fail.png"
check 'grep -q "gfxlab: wrote o/fail.error.png (the picture as far as the script got)" stderr.txt' \
    "the error picture is announced"
printf 'canvas(4, 3)\nbackground(BLUE)\nputpixel(1, 1, RED)\n' > sofar.gfx
expect_rc 0 "$GFX" -q -o o sofar.gfx
check '[ "$(compare -metric AE o/fail.error.png o/sofar.png null: 2>&1)" = 0 ]' \
    "the error picture has what was drawn before the error, and nothing after"

expect_rc 70 "$GFX" -q -o o2 -e 'canvas(2, 2); background(RED); error("stop")'
check '[ -f o2/out.error.png ]' "-e: out.error.png"
check '[ ! -s stderr.txt ] || ! grep -q "wrote" stderr.txt' "-q: no note"

expect_rc 65 "$GFX" -o o3 -e 'canvas(2, 2) +'
check '[ -z "$(ls o3)" ]' "a syntax error leaves nothing"
expect_rc 70 "$GFX" -o o4 -e 'print(1); error("no drawing")'
check '[ -z "$(ls o4)" ]' "a failure before drawing leaves nothing"
expect_rc 70 "$GFX" --sandbox -o o5 fail.gfx
check '[ -z "$(ls o5)" ]' "--sandbox leaves only what the script saved"
expect_rc 70 "$GFX" -o o6 --max-steps 1000 -e 'canvas(2, 2); background(RED); while true { }'
check '[ -z "$(ls o6)" ]' "a run stopped by a limit writes nothing past it"
finish
