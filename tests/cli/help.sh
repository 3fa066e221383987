# help() in scripts: a builtin's signature, doc line and the reference
# passage that shows it; a constant; a keyword by string; a user function;
# the list of topics; and the errors for a name nobody has and for a value
# that names nothing.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "$GFX" -e 'help(circle)'
head -n 4 stdout.txt > top.txt
expect_file top.txt 'circle(x:int, y:int, r:int)
  A circle outline (thickness, not style).
From docs/language.md, "13. 2D drawing":
    line(0, 0, 100, 50); rectangle(10, 10, 60, 40); circle(200, 100, 40)'

expect_rc 0 "$GFX" -e 'help(RED)'
head -n 2 stdout.txt > top.txt
expect_file top.txt 'RED
  a constant (BGI colours): RED (palette entry 4, #aa0000)'

expect_rc 0 "$GFX" -e 'help("while")'
head -n 3 stdout.txt > top.txt
expect_file top.txt 'while COND { ... }   (keyword)
  Repeat the block while COND is true.
From docs/language.md, "4. Statements":'
check 'grep -q "while x > 0 { x -= 1 }" stdout.txt' "the keyword's example is quoted"

# a builtin from another page: its own section there
expect_rc 0 "$GFX" -e 'help(gaussian_blur)'
check 'sed -n 3p stdout.txt | grep -q "From docs/lang/image.md, \"10. Filters and effects\":"' \
    "gaussian_blur is explained in the image page's filter section"

expect_rc 0 "$GFX" -e 'fn area(w, h = w) { return w * h }
help(area)
let f = sin
help(f)'
head -n 4 stdout.txt > top.txt
expect_file top.txt 'area(w, h = ...)
  a function of yours (defined in <-e> at line 1)
sin(deg:num)
  Sine of an angle in degrees (exact at multiples of 30 and 45).'

expect_rc 0 "$GFX" -e 'help(":undo")'
expect_file stdout.txt ':undo   (REPL command)
  Take back the last statement: its drawing and its variables.'

expect_rc 0 "$GFX" -e 'help()'
check 'grep -q "^Keywords:" stdout.txt && grep -q "^REPL commands:" stdout.txt' "the topics"
for t in "Core: values, math, strings, lists:" "Animation: timelines, tweens, clips, GIF:" \
    "3D solids, camera and hidden-surface removal:"; do
    check 'grep -qF "$t" stdout.txt' "the topics list the domain '$t'"
done
check 'grep -qw "setfillstyle" stdout.txt && grep -qw "SOLID_FILL" stdout.txt' \
    "the topics list builtins and the BGI constants"

expect_rc 70 "$GFX" -e 'help("nosuch")'
expect_file stderr.txt "<-e>:1:1: error: help: no builtin, constant, keyword or command is called 'nosuch' (help() lists them all)
    1 | help(\"nosuch\")
      | ^~~~~~~~~~~~~~"
expect_rc 70 "$GFX" -e 'help(3)'
expect_file stderr.txt "<-e>:1:6: error: bad argument #1 to 'help' (a name expected, as in help(circle) or help(\"for\"), got number)
    1 | help(3)
      |      ^"
finish
