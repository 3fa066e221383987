# Animated GIFs from the command line: another reader (ImageMagick) decodes
# exactly the frames the timeline drew (compared with the PNG sequence of
# the same recording), with their delays and loop count; -D reaches the
# script; a 1000-frame timeline stays within a memory limit that keeping
# its frames could not.
. "$(dirname "$0")/lib.sh"
cat > moving.gfx <<'EOF'
let n = 4
canvas(64, 48)
frames(n, delay: 6) {
  background(hsv(frame * 40, 0.6, 0.4))
  setfillstyle(SOLID_FILL, YELLOW)
  fillellipse(8 + frame * 12, 24, 6, 6)
  text(2, 46, "f" + frame, size: 10)
  if frame == 1 { frame_delay(25) }
}
save("moving.gif", loop: 3)
save_frames("seq", stem: "f", digits: 3)
contact_sheet("sheet.png", cols: 3)
EOF
expect_rc 0 "$GFX" -q -D n=6 -o out moving.gfx
check '[ -f out/moving.gif ] && [ -f out/sheet.png ] && [ -f out/seq/f_005.png ]' "GIF, sequence and sheet written"
check '[ ! -f out/seq/f_006.png ]' "-D n=6 gave six frames"
check '! ls out | grep -q tmp' "no temporary files left"
if command -v convert >/dev/null 2>&1 && command -v identify >/dev/null 2>&1; then
    identify -format '%T ' out/moving.gif > delays.txt; echo >> delays.txt
    expect_file delays.txt "6 25 6 6 6 6 "
    identify -verbose out/moving.gif 2>/dev/null | grep -m1 'Iterations' | tr -d ' ' > loop.txt
    expect_file loop.txt "Iterations:3"
    convert out/moving.gif -coalesce coal_%d.png
    k=0
    for f in out/seq/f_*.png; do
        ae=$(compare -metric AE "coal_$k.png" "$f" null: 2>&1)
        check '[ "$ae" = "0" ]' "frame $k decoded by ImageMagick differs from the PNG (AE $ae)"
        k=$((k+1))
    done
    check '[ "$k" = "6" ] && [ ! -f coal_6.png ]' "ImageMagick sees six frames"
    identify -format '%wx%h\n' out/sheet.png > sheet.txt
    expect_file sheet.txt "208x108"
else
    echo "SKIP: ImageMagick not installed (decoding by another reader not checked)"
fi

# 1000 frames of 320x240 would need 307 MB if kept; 48 MiB is enough
cat > long.gfx <<'EOF'
canvas(320, 240)
frames(1000, delay: 2) {
  background(BLACK)
  setfillstyle(SOLID_FILL, CYAN)
  bar(frame % 300, 100, frame % 300 + 19, 139)
}
save("long.gif")
print(recorded_frames())
EOF
expect_rc 0 "$GFX" -q --max-memory 48 -o out long.gfx
expect_file stdout.txt "1000"
if command -v identify >/dev/null 2>&1; then
    identify out/long.gif | wc -l | tr -d ' ' > n.txt
    expect_file n.txt "1000"
fi
# ...while keeping the frames as images does not fit
expect_rc 70 "$GFX" -q --max-memory 48 -e 'canvas(320, 240)
let kept = []
frames(1000) { push(kept, snapshot()) }'
check 'grep -q "out of memory" stderr.txt' "keeping every frame runs out of memory"

# a failing timeline leaves no GIF behind
expect_rc 70 "$GFX" -q -o out -e 'frames(5) { if frame == 3 { error("stop") } }
save("broken.gif")'
check '[ ! -f out/broken.gif ]' "no GIF after an error"

# --frame N and the implicit NAME.gif need the CLI to call bi_anim.h
if grep -q bi_anim_set_frame "$SRC/interp/cli.c"; then
    expect_rc 0 "$GFX" -q --frame 2 -o fr moving.gfx
    check '[ -f fr/moving.png ] && [ ! -f fr/moving.gif ]' "--frame 2 writes moving.png only"
    if command -v compare >/dev/null 2>&1; then
        ae=$(compare -metric AE fr/moving.png out/seq/f_002.png null: 2>&1)
        check '[ "$ae" = "0" ]' "--frame 2 is frame 2 (AE $ae)"
    fi
    expect_rc 64 "$GFX" -q --frame 9 -o fr moving.gfx
    check 'grep -q "the animation has 4 frames (0 to 3)" stderr.txt' "--frame past the end"
    expect_rc 0 "$GFX" -q -o imp -e 'frames(3) { background(frame) }'
    check '[ -f imp/out.gif ] && [ ! -f imp/out.png ]' "a timeline without save leaves out.gif"
else
    echo "SKIP: cli.c does not call bi_anim_set_frame yet (--frame N, implicit NAME.gif)"
fi
finish
