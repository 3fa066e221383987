# An allocation failing while -D definitions were stored raised an error
# outside the error boundary: the process aborted. It is an ordinary
# "out of memory" error now (found by the allocation-failure sweep).
. "$(dirname "$0")/lib.sh"
expect_rc 70 "$GFX" -q --fail-alloc 1 -D size=3 -D name=text -e 'print(size, name)'
expect_file stderr.txt "gfxlab: error: out of memory"
expect_rc 0 "$GFX" -q --fail-alloc 1000 -D size=3 -D name=text -e 'print(size, name)'
check 'grep -q "^3 text$" stdout.txt' "the definitions reach the script"
check 'grep -q "^gfxlab: --fail-alloc: the run made [0-9]* allocations$" stderr.txt' "the allocation count"
finish
