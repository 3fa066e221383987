# Deeply nested code without brackets — 10,000 unary operators, 5,000
# right-nested '**' — once ended with bison's "memory exhausted". It gets
# the language's own limit message. An else-if chain (2,500 branches ended
# the same way, then at 200 as too deep) is not nesting: any length runs.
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
awk 'BEGIN { print "let x = 49999"; print "if x == 0 { print(0) }";
             for (i = 1; i < 50000; i++) printf "else if x == %d { print(%d) }\n", i, i;
             print "else { print(\"none\") }" }' > long.gfx
expect_rc 0 "$GFX" -q long.gfx
expect_file stdout.txt "49999"
sed 's/^let x = 49999/let x = -1/' long.gfx > none.gfx
expect_rc 0 "$GFX" -q none.gfx
expect_file stdout.txt "none"
# a chain inside a function, reached by a call, resolved and run alike
{ echo 'fn f(x) {'; sed -n '2,$p' long.gfx; echo '}'; echo 'f(31337)'; } > fn.gfx
expect_rc 0 "$GFX" -q fn.gfx
expect_file stdout.txt "31337"
# real nesting, blocks in blocks without brackets' limit, stays limited
{ repeat 'if true { ' 220; echo 'print(1)'; repeat '} ' 220; echo; } > deep.gfx
expect_rc 65 "$GFX" -q deep.gfx
check 'grep -Eq "^deep.gfx:1:[0-9]+: error: (expression|statements) nested too deeply$" stderr.txt' \
    "220 nested if blocks"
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
