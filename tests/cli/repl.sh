# The REPL: one statement at a time, echo of bare expressions, continuation
# lines for unfinished input, errors that do not end the session, and the
# preview image written after each line that drew.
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
printf 'canvas(8, 8)\nputpixel(1, 1, RED)\n' > draw.txt
expect_rc 0 sh -c "'$GFX' -i -o pics < draw.txt"
check '[ -f pics/gfxlab-repl.png ]' "the REPL writes a preview after a drawing line"
check 'grep -q "gfxlab-repl.png after every line" stderr.txt' "the preview is announced once"
finish
