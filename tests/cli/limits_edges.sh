# Limits at their value and one past it: steps, nested calls, string length
# and list length. Past the limit is a located error (exit 70) that names
# the limit.
. "$(dirname "$0")/lib.sh"
# steps: the report counts them (S); the run stops when the count reaches
# the limit, so S steps need --max-steps S + 1
printf 'let s = 0\nfor i in 0..100 { s += i }\nprint(s)\n' > steps.gfx
expect_rc 0 "$GFX" -q --report r.json steps.gfx
S=$(sed -n 's/.*"steps": \([0-9]*\), "peak_memory_bytes".*/\1/p' r.json)
check '[ -n "$S" ] && [ "$S" -gt 100 ]' "the report counts the steps"
expect_rc 0 "$GFX" -q --max-steps $((S + 1)) steps.gfx
expect_file stdout.txt "4950"
expect_rc 70 "$GFX" -q --max-steps "$S" steps.gfx
check 'grep -q "^steps.gfx:[23]:[0-9]*: error: step limit of $S reached (raise it with --max-steps)$" stderr.txt' "one step past the limit"
# the resolver counts too (one step per 64 nodes): 3,000 lets before any runs
i=0; while [ $i -lt 3000 ]; do echo "let v$i = $i"; i=$((i + 1)); done > lets.gfx
echo 'print("ran")' >> lets.gfx
expect_rc 70 "$GFX" -q --max-steps 10 lets.gfx
check '[ ! -s stdout.txt ]' "a step limit reached while resolving runs nothing"
check 'grep -q "^lets.gfx:[0-9]*:1: error: step limit of 10 reached" stderr.txt' "resolver steps, located"
# a loop with an empty body once reached the limit with no location
printf 'fn spin() {\n    while true { }\n}\nspin()\n' > empty.gfx
expect_rc 70 "$GFX" -q --max-steps 1000 empty.gfx
expect_file stderr.txt "empty.gfx:2:5: error: step limit of 1000 reached (raise it with --max-steps)
    2 |     while true { }
      |     ^~~~~~~~~~~~~~
  in spin(), called at empty.gfx:4:1"
expect_rc 70 "$GFX" -q --max-time 0.2 -e 'for i in 0..1e9 { }'
check 'grep -q "^<-e>:1:1: error: wall time limit of 0.2 seconds reached" stderr.txt' "an empty for loop, located"
# nested calls: --max-depth 50 allows 50
printf 'fn f(n) { if n == 0 { return 0 } return 1 + f(n - 1) }\nprint(f(depth - 1))\n' > depth.gfx
expect_rc 0 "$GFX" -q --max-depth 50 -D depth=50 depth.gfx
expect_file stdout.txt "49"
expect_rc 70 "$GFX" -q --max-depth 50 -D depth=51 depth.gfx
check 'grep -q "^depth.gfx:1:[0-9]*: error: stack overflow: more than 50 nested calls (raise it with --max-depth)$" stderr.txt' "depth one past"
# string length: --max-string takes MiB (a fraction gives bytes: 1/1024 MiB = 1 KiB)
printf 'let s = "x"\nfor i in 0..10 { s = s + s }\nprint(len(s))\ns = s + extra\nprint(len(s))\n' > str.gfx
expect_rc 0 "$GFX" -q --max-string 0.0009765625 -D extra= str.gfx
expect_file stdout.txt "1024
1024"
expect_rc 70 "$GFX" -q --max-string 0.0009765625 -D extra=y str.gfx
expect_file stderr.txt "str.gfx:4:5: error: string length limit of 1024 bytes reached (raise it with --max-string)
    4 | s = s + extra
      |     ^~~~~~~~~"
printf 'let s = "x"\nfor i in 0..20 { s = s + s }\nprint(len(s))\nlet t = s + "!"\n' > mib.gfx
expect_rc 70 "$GFX" -q --max-string 1 mib.gfx
expect_file stdout.txt "1048576"
check 'grep -q "^mib.gfx:4:9: error: string length limit of 1 MiB reached (raise it with --max-string)$" stderr.txt' "1 MiB one past"
expect_rc 70 "$GFX" -q --max-string 0.0009765625 -e 'let l = range(300)
print(str(l))'
check 'grep -q "error: string length limit of 1024 bytes reached" stderr.txt' "printed text is a string too"
expect_rc 70 "$GFX" -q --max-string 0.0009765625 -e 'print(len(replace(join(range(200), ""), "1", "11111")))'
check 'grep -q "error: string length limit of 1024 bytes reached" stderr.txt' "replace() within the limit"
# list length
printf 'let l = []\nfor i in 0..n { push(l, i) }\nprint(len(l))\n' > list.gfx
expect_rc 0 "$GFX" -q --max-list 1000 -D n=1000 list.gfx
expect_file stdout.txt "1000"
expect_rc 70 "$GFX" -q --max-list 1000 -D n=1001 list.gfx
expect_file stderr.txt "list.gfx:2:17: error: list length limit of 1000 items reached (raise it with --max-list)
    2 | for i in 0..n { push(l, i) }
      |                 ^~~~~~~~~~"
expect_rc 0 "$GFX" -q --max-list 1000 -e 'print(len(range(1000)), len(range(500) + range(500)), len(split(join(range(1000), ","), ",")))'
expect_file stdout.txt "1000 1000 1000"
for e in 'range(1001)' 'range(500) + range(501)' 'split(join(range(1000), ",") + ",x", ",")' \
         'copy(range(1000)) + [1]'; do
    expect_rc 70 "$GFX" -q --max-list 1000 -e "let l = $e"
    check 'grep -q "^<-e>:1:9: error: list length limit of 1000 items reached" stderr.txt' "list limit: $e"
done
expect_rc 64 "$GFX" --max-list 0 -e 'print(1)'
expect_rc 64 "$GFX" --max-string 2000 -e 'print(1)'
finish
