# Every limit is configurable and reaching one is a located runtime error.
. "$(dirname "$0")/lib.sh"
expect_rc 70 "$GFX" --max-steps 5000 -e 'let i = 0
while true { i++ }'
check 'grep -q "^<-e>:2:14: error: step limit of 5000 reached" stderr.txt' "step limit"
expect_rc 70 "$GFX" --max-depth 50 -e 'fn f(n) { return f(n + 1) }
f(0)'
check 'grep -q "more than 50 nested calls" stderr.txt' "depth limit"
expect_rc 0 "$GFX" --max-depth 20000 -e 'fn f(n) { if n == 0 { return 0 } return 1 + f(n - 1) }
print(f(19000))'
expect_file stdout.txt "19000"
expect_rc 70 "$GFX" --max-time 0.2 -e 'while true { }'
check 'grep -q "time limit of 0.2 seconds reached" stderr.txt' "time limit"
expect_rc 70 "$GFX" --max-memory 16 -e 'let l = []
while true { push(l, "some text that takes memory") }'
check 'grep -q "out of memory: the script needs more than the 16 MiB limit" stderr.txt' "memory limit"
expect_rc 70 "$GFX" -e 'canvas(16385, 10)'
expect_file stderr.txt "<-e>:1:1: error: canvas: size 16385x10 exceeds the limit of 16384 pixels per side
    1 | canvas(16385, 10)
      | ^~~~~~~~~~~~~~~~~"
expect_rc 70 "$GFX" -e 'canvas(8192, 8193)'
check 'grep -q "exceeds the limit of 256 MiB of pixels" stderr.txt' "pixel-bytes limit"
expect_rc 70 "$GFX" --max-side 100 -e 'canvas(101, 10)'
check 'grep -q "limit of 100 pixels per side" stderr.txt' "--max-side lowers the side limit"
expect_rc 70 "$GFX" -e 'canvas(0, 10)'
check 'grep -q "size 0x10 is empty" stderr.txt' "empty canvas refused"
expect_rc 0 "$GFX" -q -e 'canvas(8192, 8192)'
finish
