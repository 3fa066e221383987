# gfxlab --watch: the script runs again each time it is saved — written in
# place, or written elsewhere and renamed over it as vim does — and the
# screen shows each run's picture, output or error (with the caret) in
# place, never clearing the whole screen; without a terminal each run is
# reported as text. Ctrl-C (or SIGTERM) ends it with status 0.
. "$(dirname "$0")/lib.sh"
command -v tmux >/dev/null || { echo "FAIL: tmux is missing (tools/test.sh installs it)"; exit 1; }

expect_rc 64 "$GFX" --watch
check 'grep -q -- "--watch needs a script file to watch" stderr.txt' "--watch without a file"
expect_rc 64 "$GFX" --watch -e 'print(1)'
expect_rc 64 "$GFX" --watch --sandbox x.gfx
check 'grep -q -- "--watch is for working at your desk, not with --sandbox" stderr.txt' "--watch with --sandbox"
expect_rc 74 "$GFX" --watch nosuchdir/x.gfx
check "grep -q \"cannot watch 'nosuchdir'\" stderr.txt" "--watch of a folder that is not there"

# {====== On a terminal ======}
printf 'canvas(4, 2)\nbackground(BLUE)\nprint("one")\n' > w.gfx
tmux_start 80 24 "env -u GFXLAB_PREVIEW '$GFX' --watch w.gfx"
tmux -S "$TMUX_SOCK" pipe-pane -o "cat >> $OUT/raw.txt"
tmux_wait 'gfxlab --watch w.gfx - run 1 at'
tmux_wait 'one'
tmux_screen -e | half_block_cells > cells.txt
expect_file cells.txt "0,0,170/0,0,170 0,0,170/0,0,170 0,0,170/0,0,170 0,0,170/0,0,170"

# saved in place
sleep 0.3
printf 'canvas(4, 2)\nbackground(GREEN)\nputpixel(0, 0, RED)\nprint("two")\n' > w.gfx
tmux_wait 'run 2 at'
tmux_wait 'two'
check '! tmux_screen | grep -q "^one"' "the first run's output is gone"
tmux_screen -e | half_block_cells > cells.txt
expect_file cells.txt "170,0,0/0,170,0 0,170,0/0,170,0 0,170,0/0,170,0 0,170,0/0,170,0"

# saved by rename, with an error: the picture so far, the error and caret
sleep 0.3
printf 'canvas(4, 2)\nbackground(RED)\nbar(1, 2, 3)\n' > w.tmp && mv w.tmp w.gfx
tmux_wait 'run 3 at'
tmux_wait "w.gfx:3:1: error: bad argument #4 to 'bar' (number expected, got no value)"
tmux_wait '      | ^~~~~~~~~~~~'
tmux_wait 'gfxlab: wrote w.error.png (the picture as far as the script got)'
tmux_screen | head -1 > status.txt
check 'grep -q " - error$" status.txt' "the status line says error"
tmux_screen -e | half_block_cells > cells.txt
expect_file cells.txt "170,0,0/170,0,0 170,0,0/170,0,0 170,0,0/170,0,0 170,0,0/170,0,0"

# a syntax error: no picture, the error
sleep 0.3
printf 'canvas(4,\n' > w.gfx
tmux_wait 'run 4 at'
tmux_wait 'syntax error'
check '[ -z "$(tmux_screen -e | half_block_cells)" ]' "no picture after a syntax error"

tmux_keys C-c
tmux_wait 'EXIT=0'
tmux_stop
check '! grep -q "$(printf "\033")\[2J" raw.txt' "the screen is never cleared as a whole"
check 'grep -q "$(printf "\033")\[?2026h" raw.txt' "each redraw is a synchronized update"
check 'grep -q "$(printf "\033")\[?1049l" raw.txt' "the normal screen is back at the end"

# {====== Without a terminal ======}
printf 'print("first")\n' > t.gfx
"$GFX" --watch t.gfx > nt.out 2> nt.err &
pid=$!
i=0; until grep -q "run 1" nt.out 2>/dev/null || [ $i -gt 100 ]; do sleep 0.1; i=$((i+1)); done
sleep 0.3
printf 'print("second")\n' > t.gfx
i=0; until grep -q "run 2" nt.out 2>/dev/null || [ $i -gt 100 ]; do sleep 0.1; i=$((i+1)); done
kill -TERM $pid
wait $pid
check '[ $? = 0 ]' "SIGTERM ends --watch with status 0"
sed 's/ at [0-9:]* - / at T - /' nt.out > nt.txt
expect_file nt.txt "== gfxlab --watch t.gfx - run 1 at T - ok
first
== gfxlab --watch t.gfx - run 2 at T - ok
second"
expect_file nt.err "gfxlab: watching t.gfx (Ctrl-C stops)"
finish
