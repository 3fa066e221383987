# The REPL on a real terminal (tmux): multi-line input, an error and the
# session going on, help(circle), the half-block picture of a known 4x4
# canvas cell by cell, :undo taking a drawing back on the screen, Ctrl-C
# dropping the statement being typed, Ctrl-C stopping a running one, tab completion of a named argument,
# and the history kept from one session to the next in $HOME.
. "$(dirname "$0")/lib.sh"
command -v tmux >/dev/null || { echo "FAIL: tmux is missing (tools/test.sh installs it)"; exit 1; }
mkdir home
# inside tmux the terminal is tmux itself: it answers the query, has no
# kitty or sixel, so the pictures are half-blocks
# expect_cells REGEX CELLS: the half-block cells on the screen below the
# line matching REGEX become CELLS (waiting up to 10 s for the picture)
expect_cells() {
    i=0
    while [ $i -lt 100 ]; do
        tmux_screen -e | sed -n "/$1/,\$p" | half_block_cells > cells.txt
        [ "$(cat cells.txt)" = "$2" ] && break
        sleep 0.1; i=$((i+1))
    done
    [ "$(cat cells.txt)" = "$2" ] || { echo "the screen:"; tmux_screen | grep -v '^$'; }
    expect_file cells.txt "$2"
}
start_repl() { tmux_start 100 40 "env -u GFXLAB_PREVIEW HOME=$OUT/home '$GFX' -q -o $OUT/pics"; }
start_repl
tmux_wait '>' # (keys typed before the prompt may go to the terminal query)

# multi-line input: the continuation prompt, then the function works
tmux_keys 'fn sq(a) {' Enter
tmux_wait '..'
tmux_keys 'return a * a' Enter '}' Enter 'sq(7) + 1' Enter
tmux_wait '50'

# an error with its caret, and the session goes on
tmux_keys 'circle(1, 2, "r")' Enter
tmux_wait "error: bad argument #3 to 'circle' (number expected, got string)"
tmux_wait '  |              ^~~'
tmux_keys 'print("still" + " here")' Enter
tmux_wait 'still here'

# help(circle): the signature, the doc line and the reference
tmux_keys 'help(circle)' Enter
tmux_wait 'circle(x:int, y:int, r:int)'
tmux_wait 'From docs/language.md, "13. 2D drawing":'

# the picture of a 4x4 canvas: 4 x 2 cells, each the upper pixel as
# foreground and the lower one as background
tmux_keys C-l 'canvas(4, 4)' Enter
tmux_keys 'putpixel(0, 0, RED); putpixel(1, 1, WHITE); putpixel(3, 2, #00ff00); putpixel(2, 3, #0000ff)' Enter
expect_cells 'putpixel(0, 0, RED)' "170,0,0/0,0,0 0,0,0/255,255,255 0,0,0/0,0,0 0,0,0/0,0,0
0,0,0/0,0,0 0,0,0/0,0,0 0,0,0/0,0,255 0,255,0/0,0,0"

# :undo: the drawing goes, and the picture shown again is all black
tmux_keys ':undo' Enter
tmux_wait 'undone: putpixel(0, 0, RED); putpixel(1, 1, WHITE)'
expect_cells 'undone: putpixel' "0,0,0/0,0,0 0,0,0/0,0,0 0,0,0/0,0,0 0,0,0/0,0,0
0,0,0/0,0,0 0,0,0/0,0,0 0,0,0/0,0,0 0,0,0/0,0,0"

# Ctrl-C stops a statement that runs (an endless loop, a long fill); the
# session and its variables go on
tmux_keys C-l 'let kept = 5' Enter 'while true { kept = kept }' Enter
sleep 0.5
tmux_keys C-c
tmux_wait 'error: interrupted (Ctrl-C)'
tmux_keys 'canvas(3000, 3000); for i in range(100000) { gaussian_blur(20) }' Enter
sleep 0.5
tmux_keys C-c
tmux_wait 'gaussian_blur'
tmux_keys 'print(kept * 2)' Enter
tmux_wait '10'

# Ctrl-C drops the unfinished statement; the next one runs alone
tmux_keys C-l 'if true {' Enter 'print("dropped")'
tmux_wait '.. print("dropped")'
tmux_keys C-c
tmux_wait '^C'
tmux_keys 'print(6 * 7)' Enter
tmux_wait '42'
check '! tmux_screen | grep -q "^dropped"' "Ctrl-C dropped the statement"

# tab completion: a named argument of the call being typed, a builtin
tmux_keys C-l 'setfillst' Tab
tmux_wait '> setfillstyle'
tmux_keys C-u 'text(1, 2, "a", outline_c' Tab
tmux_wait 'outline_color:'
tmux_keys C-u 'print("last line")' Enter
tmux_wait 'last line'

# Ctrl-D ends the session; the next one starts with its history
tmux_keys C-d
tmux_wait 'EXIT=0'
check '[ -s home/.gfxlab_history ]' "the history is kept in \$HOME/.gfxlab_history"
tmux_stop
start_repl
tmux_wait '>'
tmux_keys C-l Up
tmux_wait '> print("last line")'
tmux_keys Up
tmux_wait '> print(6 * 7)'
tmux_keys Enter
tmux_wait '42'
tmux_keys C-d
tmux_wait 'EXIT=0'
tmux_stop
finish
