# lib.sh: helpers for the CLI tests (sourced). $GFX is the gfxlab binary,
# $SRC the source tree, $OUT a fresh scratch directory.
set -u
GFX=$1 SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT" || exit 1
fails=0
# expect_rc CODE CMD...: run CMD, check its exit status
expect_rc() {
    want=$1; shift
    "$@" >stdout.txt 2>stderr.txt
    got=$?
    if [ "$got" != "$want" ]; then
        echo "FAIL: '$*' exited $got, expected $want"; cat stderr.txt; fails=$((fails+1))
    fi
}
# expect_file FILE CONTENT: FILE holds exactly CONTENT (plus a newline)
expect_file() {
    printf '%s\n' "$2" > expected.txt
    if ! cmp -s "$1" expected.txt; then
        echo "FAIL: $1 differs from the expectation:"; diff expected.txt "$1"; fails=$((fails+1))
    fi
}
check() { if ! eval "$1"; then echo "FAIL: $2"; fails=$((fails+1)); fi; }
finish() { [ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }; }
