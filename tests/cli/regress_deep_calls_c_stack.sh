# Recursion inside deeply nested expressions once overflowed the C stack
# (each call nests a C frame per level of the expression around it) before
# the depth limit was reached. Calls now stop while the stack has room left;
# where depends on the compiler's frame sizes, so only the message is fixed.
. "$(dirname "$0")/lib.sh"
open=$(i=0; while [ $i -lt 190 ]; do printf '1 + ('; i=$((i + 1)); done)
close=$(i=0; while [ $i -lt 190 ]; do printf ')'; i=$((i + 1)); done)
printf 'fn f(n) { if n == 0 { return 0 }\n  return %sf(n - 1)%s }\nprint(f(19999))\n' \
    "$open" "$close" > deep.gfx
expect_rc 70 "$GFX" -q --max-depth 20000 deep.gfx
check 'grep -q "^deep.gfx:2:[0-9]*: error: stack overflow: [0-9]* nested calls fill the interpreter.s stack" stderr.txt' "C stack full: an error"
printf 'fn f(n) { if n == 0 { return 0 }\n  return %sf(n - 1)%s }\nprint(f(199))\n' \
    "$open" "$close" > ok.gfx
expect_rc 0 "$GFX" -q ok.gfx
expect_file stdout.txt "37810"
finish
