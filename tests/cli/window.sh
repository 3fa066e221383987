# gfxlab --window under Xvfb: the window shows the canvas at a whole
# factor (a screenshot equals the PNG enlarged 8 times), the title follows
# the mouse in canvas coordinates, s saves the picture shown, q closes;
# frames play at their delays; the REPL's window follows its statements;
# without a display the option fails cleanly. A build without SDL2 must
# refuse --window with a message saying so.
. "$(dirname "$0")/lib.sh"
if ! "$GFX" --help | grep -q -- '--window'; then
    echo "FAIL: --help does not mention --window"; exit 1
fi
printf 'canvas(40, 30)\nbackground(BLUE)\nsetcolor(YELLOW)\ncircle(20, 15, 10)\nputpixel(0, 0, RED)\n' > win.gfx
"$GFX" --window -e 'print(1)' > probe.out 2> probe.err
if grep -q "built without SDL2" probe.err; then
    expect_rc 64 "$GFX" --window win.gfx
    check 'grep -q "gfxlab: --window: this gfxlab was built without SDL2" stderr.txt' "no SDL2: says so"
    echo "(built without SDL2: only the refusal was tested)"
    finish
    exit
fi
for tool in Xvfb xdotool import xwininfo; do
    command -v $tool >/dev/null || { echo "FAIL: $tool is missing (tools/test.sh installs it)"; exit 1; }
done

# no display at all
expect_rc 74 env -u DISPLAY -u WAYLAND_DISPLAY "$GFX" --window win.gfx
check 'grep -q "cannot open a window: no display" stderr.txt' "no display: a clear error"

# Under AddressSanitizer, leaks are not checked while a window is open: SDL
# and the X11 and D-Bus libraries it loads keep memory until the process
# ends and unload themselves, so LeakSanitizer cannot tell whose it is.
# (The runs without a display above are checked.)
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
export ASAN_OPTIONS

# A display of our own: Xvfb picks a free number and writes it to
# display.txt (-displayfd), so tests running at once never share one; it is
# checked to answer before it is used.
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3> display.txt 2> xvfb.log &
xvfb=$!
i=0
until [ -s display.txt ] || ! kill -0 $xvfb 2>/dev/null || [ $i -gt 200 ]; do
    sleep 0.1; i=$((i+1))
done
n=$(head -n 1 display.txt)
[ -n "$n" ] && DISPLAY=:$n timeout 5 xwininfo -root >/dev/null 2>&1 ||
    { echo "FAIL: Xvfb did not start:"; cat xvfb.log; kill $xvfb 2>/dev/null; exit 1; }
trap 'kill $xvfb 2>/dev/null' EXIT
DISPLAY=:$n
export DISPLAY
unset WAYLAND_DISPLAY
# every X client below is given a time limit: a test must never wait forever
import() { timeout 20 import "$@"; } # (timeout runs the program, not this function)
xdotool() { timeout 20 xdotool "$@"; }

# the window of the window with this name, once it is on the screen
window_of() {
    i=0
    while [ $i -lt 200 ]; do
        id=$(xdotool search --name "$1" 2>/dev/null | head -n 1)
        if [ -n "$id" ] && xwininfo -id "$id" 2>/dev/null | grep -q IsViewable; then
            sleep 0.3; echo "$id"; return 0
        fi
        sleep 0.1; i=$((i+1))
    done
    echo "FAIL: no window called '$1'" >&2
    return 1
}
pixel() { convert "$1" -format "%[pixel:p{$2,$3}]" info:; }
# settle CONDITION: wait up to 10 s for CONDITION (a loaded machine is slow
# to pass events through the X server)
settle() { i=0; until eval "$1" || [ $i -gt 100 ]; do sleep 0.1; i=$((i+1)); done; }

# {====== A script's picture ======}
"$GFX" --window -o out win.gfx > w.out 2> w.err &
gfx=$!
id=$(window_of '^gfxlab: win - ') || { cat w.err; kill $gfx 2>/dev/null; fails=$((fails+1)); finish; }
import -window "$id" shot.png
convert out/win.png -scale 800% big.png
check '[ "$(compare -metric AE shot.png big.png null: 2>&1)" = 0 ]' \
    "the window shows the canvas enlarged 8 times, pixel for pixel"
check 'xdotool getwindowname $id | grep -q "40x30 at 8x"' "the title names the size and factor"
xdotool mousemove --window "$id" 81 41
settle 'xdotool getwindowname $id | grep -q "(10, 5)"'
check 'xdotool getwindowname $id | grep -q "(10, 5)"' "the title shows the mouse at canvas (10, 5)"
xdotool key --window "$id" s
settle 'xdotool getwindowname $id | grep -q "saved out/win-window-1.png"'
check '[ "$(compare -metric AE out/win-window-1.png out/win.png null: 2>&1)" = 0 ]' \
    "s saves the picture shown (out/win-window-1.png)"
check 'xdotool getwindowname $id | grep -q "saved out/win-window-1.png"' "the title says where it saved"
xdotool key --window "$id" q 2>/dev/null # (the key-up finds the window gone)
wait $gfx
check '[ $? = 0 ]' "q closes the window and the run ends with status 0"
check 'grep -q "the picture is in a window" w.err' "the run says where the picture is"

# {====== Frames at their delays ======}
printf 'canvas(20, 10)\nframes(2, delay: 60) {\n  if frame == 0 { background(RED) } else { background(GREEN) }\n}\n' > anim.gfx
"$GFX" --window -o out anim.gfx > a.out 2> a.err &
gfx=$!
id=$(window_of '^gfxlab: anim - ') || { cat a.err; kill $gfx 2>/dev/null; fails=$((fails+1)); finish; }
seen=""
k=0
until { echo "$seen" | grep -q "srgb(170,0,0)" && echo "$seen" | grep -q "srgb(0,170,0)"; } ||
    [ $k -gt 40 ]; do
    import -window "$id" f.png
    seen="$seen $(pixel f.png 5 5)"
    sleep 0.2; k=$((k+1))
done
check 'echo "$seen" | grep -q "srgb(170,0,0)" && echo "$seen" | grep -q "srgb(0,170,0)"' \
    "both frames are shown in turn (saw:$seen)"
xdotool key --window "$id" Escape 2>/dev/null
wait $gfx

# {====== --watch with a window: it follows each save; closing it ends watching ======}
printf 'canvas(12, 8)\nbackground(BLUE)\n' > w.gfx
"$GFX" --watch --window -o out w.gfx > wa.out 2> wa.err &
gfx=$!
id=$(window_of '^gfxlab: w - ') || { cat wa.err; kill $gfx 2>/dev/null; fails=$((fails+1)); finish; }
import -window "$id" w1.png
check '[ "$(pixel w1.png 4 4)" = "srgb(0,0,170)" ]' "--watch --window shows the first run"
sleep 0.3
printf 'canvas(12, 8)\nbackground(MAGENTA)\n' > w.tmp && mv w.tmp w.gfx
i=0
until import -window "$id" w2.png && [ "$(pixel w2.png 4 4)" = "srgb(170,0,170)" ] || [ $i -gt 50 ]; do
    sleep 0.1; i=$((i+1))
done
check '[ "$(pixel w2.png 4 4)" = "srgb(170,0,170)" ]' "the window follows the save"
xdotool key --window "$id" q 2>/dev/null
wait $gfx
check '[ $? = 0 ]' "closing the window ends --watch with status 0"

# {====== The REPL's window ======}
mkfifo in.fifo
"$GFX" -i -q --window --no-preview < in.fifo > r.out 2> r.err &
gfx=$!
exec 4> in.fifo
printf 'canvas(10, 10)\nbackground(RED)\n' >&4
id=$(window_of '^gfxlab: repl - ') || { cat r.err; exec 4>&-; kill $gfx 2>/dev/null; fails=$((fails+1)); finish; }
import -window "$id" r1.png
check '[ "$(pixel r1.png 3 3)" = "srgb(170,0,0)" ]' "the REPL's picture is in the window"
printf 'background(GREEN)\n' >&4
settle 'import -window "$id" r2.png && [ "$(pixel r2.png 3 3)" = "srgb(0,170,0)" ]'
check '[ "$(pixel r2.png 3 3)" = "srgb(0,170,0)" ]' "the window follows the next statement"
printf ':window\n' >&4
settle '! xwininfo -id $id >/dev/null 2>&1 || ! xwininfo -id $id | grep -q IsViewable'
check '! xwininfo -id $id >/dev/null 2>&1 || ! xwininfo -id $id | grep -q IsViewable' ":window closes it"
exec 4>&-
wait $gfx
check '[ $? = 0 ]' "the REPL ends normally"
finish
