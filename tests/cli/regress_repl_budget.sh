# After one REPL line reached a limit (steps, time, memory) every later line
# failed with the same limit: each line gets a fresh budget.
. "$(dirname "$0")/lib.sh"
printf 'let i = 0\nwhile true { i++ }\nprint(i)\nlet s = 0\nfor k in 0..100 { s += k }\nprint(s)\n' > steps.txt
expect_rc 0 sh -c "'$GFX' -i -q --max-steps 100000 < steps.txt"
expect_file stdout.txt "> > > 49999
> > > 4950
> "
expect_file stderr.txt "<repl>:1:14: error: step limit of 100000 reached (raise it with --max-steps)
    1 | while true { i++ }
      |              ^~~"
printf 'while true { }\nlet n = 0\nfor k in 0..1000 { n += 1 }\nprint(n)\n' > time.txt
expect_rc 0 sh -c "'$GFX' -i -q --max-time 0.3 < time.txt"
expect_file stdout.txt "> > > > 1000
> "
check 'grep -q "^<repl>:1:1: error: wall time limit of 0.3 seconds reached" stderr.txt' "time limit, then a fresh line"
printf 'let l = []\nwhile true { push(l, "some text that takes memory") }\nl = nil\nlet m = []\nfor i in 0..100000 { push(m, "item " + i) }\nprint(len(m))\n' > mem.txt
expect_rc 0 sh -c "'$GFX' -i -q --max-memory 16 < mem.txt"
expect_file stdout.txt "> > > > > > 100000
> "
check 'grep -q "out of memory: the script needs more than the 16 MiB limit" stderr.txt' "memory limit, then a fresh line"
finish
