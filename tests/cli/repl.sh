# The REPL reading from a pipe: one statement at a time, echo of bare
# expressions, continuation lines for unfinished input, errors that do not
# end the session, the commands (:undo, :save, :save-script, :load, :size,
# :reset, :help), help without running, and the --preview file. (The REPL
# on a real terminal is tests/cli/repl_tmux.sh.)
. "$(dirname "$0")/lib.sh"
printf 'let x = 2\nx * 21\nfn f(a) {\n  return a + 1\n}\nf(x)\n1 +\n 2\nnosuchfn(\n)\nprint("still here")\n' > in.txt
expect_rc 0 sh -c "'$GFX' -i -q < in.txt"
expect_file stdout.txt "> > 42
> .. .. > 3
> .. 3
> .. > still here
> "
expect_file stderr.txt "<repl>:1:1: error: undefined function 'nosuchfn'
    1 | nosuchfn(
      | ^~~~~~~~"

# Without a terminal and without --preview no picture is written anywhere.
printf 'canvas(8, 8)\nputpixel(1, 1, RED)\n' > draw.txt
expect_rc 0 sh -c "'$GFX' -i -q -o pics0 < draw.txt"
check '[ ! -e pics0/gfxlab-repl.png ] && [ -z "$(ls pics0)" ]' "no picture file unless --preview asks"

# --preview FILE: rewritten after every change, announced once.
printf 'canvas(4, 4)\nputpixel(1, 1, RED)\nprint(1)\nputpixel(2, 2, WHITE)\n:save now.png\n' > prev.txt
expect_rc 0 sh -c "'$GFX' -i --preview pv.png -o pics1 < prev.txt"
check '[ -f pv.png ]' "--preview writes the file"
check 'compare -metric AE pv.png pics1/now.png null: 2>/dev/null' "the preview file is the picture at the end"
check '[ "$(grep -c "the picture is written to pv.png" stderr.txt)" = 1 ]' "the preview file is announced once"

# :undo takes back the last statement's drawing and variables; after a
# failed statement it takes back what that one left; :save-script writes
# the accepted statements, which redraw the same picture.
printf '%s\n' 'canvas(4, 4)' 'putpixel(1, 1, RED)' 'let n = 3' 'putpixel(2, 2, WHITE)' \
    'let h = canvas_hash()' 'n = 7' ':undo' 'print(n)' \
    'putpixel(0, 0, YELLOW); putpixel(3, 3, [1])' ':undo' 'print(canvas_hash() == h)' \
    'putpixel(0, 0, YELLOW); putpixel(3, 3, [1])' 'print(n)' ':undo' \
    'print(canvas_hash() == h)' ':undo' ':undo' 'putpixel(3, 0, BLUE)' \
    'print(canvas_hash() == h)' ':save pic.png' ':save-script s.gfx' > undo.txt
expect_rc 0 sh -c "'$GFX' -i -q -o pics2 < undo.txt"
expect_file stdout.txt "> > > > > > > undone: n = 7
> 3
> > undone: what the failed statement left
> true
> > 3
> undone: print(n) (and what a failed statement before it left)
> true
> undone: print(canvas_hash() == h)
> undone: print(canvas_hash() == h)
> > false
> wrote pics2/pic.png
> wrote pics2/s.gfx (8 statements)
> "
err="<repl>:1:40: error: bad argument #3 to 'putpixel' (color expected, got list)
    1 | putpixel(0, 0, YELLOW); putpixel(3, 3, [1])
      |                                        ^~~"
expect_file stderr.txt "$err
$err"
expect_file pics2/s.gfx "// gfxlab session: 8 statements, written by :save-script
canvas(4, 4)
putpixel(1, 1, RED)
let n = 3
putpixel(2, 2, WHITE)
let h = canvas_hash()
print(n)
putpixel(3, 0, BLUE)
print(canvas_hash() == h)"
expect_rc 0 "$GFX" -q -o rerun pics2/s.gfx
check 'cmp -s rerun/s.png pics2/pic.png' "the saved script redraws the picture :save wrote"

# :window without a display: an error, and the session goes on
printf ':window\nprint(2)\n' > win.txt
expect_rc 0 sh -c "env -u DISPLAY -u WAYLAND_DISPLAY '$GFX' -i -q < win.txt"
expect_file stdout.txt "> > 2
> "
check 'grep -q "window" stderr.txt' ":window says why it cannot open: $(cat stderr.txt)"

# :load runs a file as if typed (errors located in it); :size; :reset;
# commands by unique prefix; unknown and ambiguous commands; help.
printf 'putpixel(3, 3, GREEN)\nputpixel(1, 2, [1])\n' > bad.gfx
printf 'let r = 5\n' > good.gfx
printf '%s\n' ':load missing.gfx' ':load bad.gfx' ':l good.gfx' 'print(r)' ':size 8 6' \
    'print(getmaxx(), getmaxy())' ':size x' ':reset' 'print(r)' ':save a.png' ':nosuch' \
    ':s' 'circle' ':help :undo' ':help nosuchname' ':q' 'print("not reached")' > cmds.txt
expect_rc 0 sh -c "'$GFX' -i -q < cmds.txt"
expect_file stdout.txt "> > > > 5
> > 7 5
> usage: :size W H (two whole numbers, as in :size 320 200)
> a fresh start: a new canvas, no variables
> > nothing to save: nothing has been drawn yet
> unknown command ':nosuch' (:help lists the commands)
> ambiguous command ':s': :save :save-script :size
> circle(x:int, y:int, r:int)
  A circle outline (thickness, not style).
(help(circle) shows more)
> :undo   (REPL command)
  Take back the last statement: its drawing and its variables.
> no builtin, constant, keyword or command is called 'nosuchname'
help() lists every topic
> " -n
expect_file stderr.txt "gfxlab: error: cannot open 'missing.gfx': No such file or directory
bad.gfx:2:16: error: bad argument #3 to 'putpixel' (color expected, got list)
    2 | putpixel(1, 2, [1])
      |                ^~~
<repl>:1:7: error: undefined variable 'r'
    1 | print(r)
      |       ^"
finish
