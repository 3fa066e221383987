# Deeply nested code without brackets — 10,000 unary operators, 5,000
# right-nested '**', an else-if chain of 2,500 branches — once ended with
# bison's "memory exhausted". It gets the language's own limit message.
. "$(dirname "$0")/lib.sh"
# repeat TEXT N: N copies of TEXT
repeat() { i=0; while [ $i -lt "$2" ]; do printf '%s' "$1"; i=$((i+1)); done; }
too_deep() {
    expect_rc 65 "$GFX" -q deep.gfx
    check 'grep -q "^deep.gfx:[0-9]*:[0-9]*: error: expression nested too deeply$" stderr.txt' "$1"
}
printf 'print(%s1)\n' "$(repeat '- ' 10000)" > deep.gfx
too_deep "10000 unary minus"
printf 'print(%s1)\n' "$(repeat 'not ' 10000)" > deep.gfx
too_deep "10000 not"
printf 'print(%s1)\n' "$(repeat '2 ** ' 5000)" > deep.gfx
too_deep "5000 nested **"
{ echo 'let x = 1'; echo 'if x == 0 { }'; repeat 'else if x == 2 { }
' 2500; } > deep.gfx
too_deep "an else-if chain of 2500 branches"
# within the limit all of them work
printf 'print(%s1)\n' "$(repeat '- ' 150)" > ok.gfx
expect_rc 0 "$GFX" -q ok.gfx
expect_file stdout.txt "1"
printf 'print(%s1)\n' "$(repeat '1 ** ' 150)" > ok.gfx
expect_rc 0 "$GFX" -q ok.gfx
expect_file stdout.txt "1"
{ echo 'let x = 90'; echo 'if x == 0 { }'; i=1; while [ $i -lt 100 ]; do
  echo "else if x == $i { print($i) }"; i=$((i+1)); done; echo 'else { print("none") }'; } > ok.gfx
expect_rc 0 "$GFX" -q ok.gfx
expect_file stdout.txt "90"
finish
