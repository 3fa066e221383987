# The interpreter's C stack: the run stays on the main thread when the
# stack it needs fits below a raised soft limit, and moves to a thread of
# its own when the hard limit is lower or the depth asks for more. Every
# way, a deep recursion inside nested expressions ends with its answer or
# with the located stack error, never with a crash.
. "$(dirname "$0")/lib.sh"
open=$(i=0; while [ $i -lt 190 ]; do printf '1 + ('; i=$((i + 1)); done)
close=$(i=0; while [ $i -lt 190 ]; do printf ')'; i=$((i + 1)); done)
printf 'fn f(n) { if n == 0 { return 0 }\n  return %sf(n - 1)%s }\nprint(f(N))\n' \
    "$open" "$close" > deep.gfx
# answer-or-error LABEL SHELL-PREFIX DEPTH: f(DEPTH - 1) under that prefix
deep() {
    sh -c "$2 \"\$0\" -q --max-depth $3 -D N=$(($3 - 1)) deep.gfx" "$GFX" >stdout.txt 2>stderr.txt
    rc=$?
    if [ $rc = 0 ]; then
        check "[ \"\$(cat stdout.txt)\" = $((190 * ($3 - 1))) ]" "$1: the answer"
    elif [ $rc = 70 ]; then # sanitizer builds have larger frames
        check 'grep -q "^deep.gfx:2:[0-9]*: error: stack overflow: [0-9]* nested calls fill the interpreter.s stack" stderr.txt' "$1: the stack error"
    else
        echo "FAIL: $1: exit status $rc"; cat stderr.txt; fails=$((fails + 1))
    fi
}
deep "default limits, main thread" "" 1000
deep "a stack of 112 MiB, main thread" "" 3000
deep "no stack limit" "ulimit -s unlimited;" 3000
deep "hard limit 8 MiB: a thread" "ulimit -H -s 8192;" 3000
deep "a depth past the main thread's room: a thread" "" 20000
# and the usual depth error, on each path
sh -c "ulimit -H -s 8192; \"\$0\" -e 'fn f(n) { return f(n + 1) } f(0)'" "$GFX" >stdout.txt 2>stderr.txt
check "[ $? = 70 ] && grep -q 'more than 1000 nested calls' stderr.txt" "depth error on a thread"
expect_rc 70 "$GFX" -e 'fn f(n) { return f(n + 1) } f(0)'
check "grep -q 'more than 1000 nested calls' stderr.txt" "depth error on the main thread"
finish
