# The REPL prints the value of a bare expression and never warns that it
# is unused; a transform statement is applied there as in a script (and
# its matrix shown).
. "$(dirname "$0")/lib.sh"
printf 'sin(30)\ntranslate(10, 0)\nprint(transform() * (0, 0))\n' > in.txt
expect_rc 0 sh -c "'$GFX' -i -q < in.txt"
expect_file stdout.txt "> 0.5
> [1  0  10]
[0  1   0]
[0  0   1]
> (10, 0)
> "
check '[ ! -s stderr.txt ]' "the REPL warns about nothing: $(cat stderr.txt)"
# the same lines as a script: a warning for the unused value, the transform applied
printf 'sin(30)\ntranslate(10, 0)\nprint(transform() * (0, 0))\n' > s.gfx
expect_rc 0 "$GFX" -q s.gfx
expect_file stdout.txt "(10, 0)"
expect_file stderr.txt "s.gfx:1:1: warning: the value of sin() is not used
    1 | sin(30)
      | ^~~~~~~"
finish
