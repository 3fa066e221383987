# docs/builtins.md is generated from the builtin tables and must be current.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "$GFX" --list-builtins --markdown
if ! cmp -s stdout.txt "$SRC/docs/builtins.md"; then
    echo "FAIL: docs/builtins.md is stale; regenerate it with:"
    echo "  build/gfxlab --list-builtins --markdown > docs/builtins.md"
    diff "$SRC/docs/builtins.md" stdout.txt | head -20
    fails=$((fails+1))
fi
expect_rc 0 "$GFX" --list-builtins
check 'grep -q "^  circle\|^  print" stdout.txt' "--list-builtins prints the table"
finish
