#!/bin/bash
# tables.sh BUILD SRC OUT: the manual page and the completion follow the
# programs' tables, subcommands included. gfxman is run on a gfxlab whose
# --help has two subcommands of its own (compare, grade, each with a --help
# of its own, in place of the real ones where the build has them): both appear in gfxlab(1) with their options, without a man
# warning, and complete, as do their options and option arguments.
set -u
BUILD=$(cd "$1" && pwd) SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT/bin" "$OUT/cwd/dir" && OUT=$(cd "$OUT" && pwd)
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$OUT/bin/gfxlab" <<SH
#!/bin/sh
case "\$1 \${2:-}" in
"--help ")
    "$BUILD/gfxlab" --help | awk '/^ +gfxlab (compare|grade) / { next } { print } NR == 3 {
        print "       gfxlab compare A B [options]   compare two pictures"
        print "       gfxlab grade SPEC SUBMISSION...   grade submissions" }' ;;
"compare --help")
    printf '%s\n' 'usage: gfxlab compare A B [options]' '' 'Compare two pictures.' '' 'options:' \\
        '  --tolerance N   channel difference allowed' '  --diff FILE     write the differences' \\
        '' 'exit status: 0 same, 1 different, 74 input/output error.' ;;
"grade --help")
    printf '%s\n' 'usage: gfxlab grade SPEC SUBMISSION...' '' 'options:' \\
        '  -j, --jobs N    submissions run at once' '  --json FILE     the results' ;;
*)
    exec "$BUILD/gfxlab" "\$@" ;;
esac
SH
chmod +x "$OUT/bin/gfxlab"
"$BUILD/gfxman" man "$BUILD/man/gfxlab.1.in" "$OUT/gfxlab.1" "$OUT/bin/gfxlab" builtins ||
    fail "gfxman man failed"
"$BUILD/gfxman" bash "$SRC/tools/completion/gfxlab.bash.in" "$OUT/completion" "$OUT/bin/gfxlab" \
    "$BUILD/gfxcc" || fail "gfxman bash failed"

# ---- the manual page ----
MANWIDTH=80 man --warnings -l "$OUT/gfxlab.1" 2> "$OUT/warnings" > "$OUT/gfxlab.txt"
[ -s "$OUT/warnings" ] && { fail "man warns:"; cat "$OUT/warnings"; }
for want in '^SUBCOMMANDS' '^   gfxlab compare' '^   gfxlab grade' 'gfxlab compare A B \[options\]' \
            '--tolerance N' 'write the differences' '-j, --jobs N' 'Exit status: 0 same, 1 different' \
            '^       --max-steps N' '^       circle\('; do
    grep -qE -- "$want" "$OUT/gfxlab.txt" || fail "gfxlab.1 lacks /$want/"
done
# the page of the real gfxlab has the section only when it has subcommands
"$BUILD/gfxlab" --help | grep -qE '^(usage:| {6}) gfxlab [a-z]' ||
    { grep -q '^\.SH SUBCOMMANDS' "$BUILD/man/gfxlab.1" && fail "an empty SUBCOMMANDS section"; }

# ---- the completion ----
cd "$OUT/cwd" && touch a.png b.png
comp() {
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=()
    _gfxlab
    [ ${#COMPREPLY[@]} -eq 0 ] || printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' '
}
# shellcheck source=/dev/null
. "$OUT/completion" || fail "the completion does not load"
expect() { # expect "WANTED WORDS " WORDS...
    local want=$1 got; shift
    got=$(comp "$@")
    [ "$got" = "$want" ] || fail "completing '$*': expected '$want', got '$got'"
}
expect "compare " gfxlab co
expect "grade " gfxlab gr
expect "--tolerance " gfxlab compare --to
expect "--diff " gfxlab compare a.png b.png --d
expect "a.png " gfxlab compare --diff a
expect "" gfxlab compare --tolerance ''
expect "--jobs " gfxlab grade --jo
expect "--max-steps " gfxlab --max-ste
[ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }
