#!/bin/sh
# manpages.sh BUILD SRC OUT: gfxlab(1) and gfxcc(1), made at build time,
# render without a warning, and say everything --help and the builtin
# tables say: every option, every subcommand, every builtin function.
set -u
BUILD=$(cd "$1" && pwd) SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
for page in gfxlab gfxcc; do
    f=$BUILD/man/$page.1
    [ -s "$f" ] || { fail "$f was not made"; continue; }
    MANWIDTH=80 man --warnings -l "$f" 2> "$OUT/$page.warnings" > "$OUT/$page.txt"
    [ -s "$OUT/$page.warnings" ] && { fail "man warns about $page.1:"; cat "$OUT/$page.warnings"; }
    MANWIDTH=80 man --warnings -l "$f.gz" 2>&1 > /dev/null | grep -q . && fail "$page.1.gz warns"
    # every option of --help is in the page, as the page shows it
    "$BUILD/$page" --help | grep -oE '(^|[ ,])--?[a-zA-Z+][-a-zA-Z+]*' | tr -d ' ,' | sort -u |
        while read -r opt; do
            grep -qF -- "$opt" "$OUT/$page.txt" || echo "$opt"
        done > "$OUT/$page.missing"
    [ -s "$OUT/$page.missing" ] && { fail "$page.1 lacks options:"; cat "$OUT/$page.missing"; }
    head -n 1 "$OUT/$page.txt" | grep -q "^$(echo "$page" | tr a-z A-Z)(1)" ||
        fail "$page.1 does not start with its title"
done
# every subcommand of the usage table, with every option of its --help
for sub in $("$BUILD/gfxlab" --help | sed -nE 's/^(usage:| {6}) gfxlab ([a-z][a-z-]*)( .*|$)/\2/p'); do
    grep -q "^   gfxlab $sub" "$OUT/gfxlab.txt" || fail "gfxlab.1 lacks the subcommand $sub"
    "$BUILD/gfxlab" "$sub" --help | grep -oE '(^|[ ,])--?[a-zA-Z+][-a-zA-Z+]*' | tr -d ' ,' | sort -u |
        while read -r opt; do
            grep -qF -- "$opt" "$OUT/gfxlab.txt" || echo "$opt"
        done > "$OUT/$sub.missing"
    [ -s "$OUT/$sub.missing" ] && { fail "gfxlab.1 lacks options of $sub:"; cat "$OUT/$sub.missing"; }
done
# every builtin function of the tables is a tagged paragraph of gfxlab(1)
"$BUILD/gfxlab" --list-builtins --markdown | sed -n 's/^- `\([a-z_0-9]*\)(.*/\1/p' | sort -u > "$OUT/builtins"
[ "$(wc -l < "$OUT/builtins")" -gt 100 ] || fail "only $(wc -l < "$OUT/builtins") builtins listed"
while read -r name; do
    grep -qE "^       $name\(" "$OUT/gfxlab.txt" || echo "$name"
done < "$OUT/builtins" > "$OUT/builtins.missing"
[ -s "$OUT/builtins.missing" ] && { fail "gfxlab.1 lacks builtins:"; head "$OUT/builtins.missing"; }
# the version in the header is the program's
v=$("$BUILD/gfxlab" --version | sed -n '1s/^gfxlab //p')
grep -q "gfxlab $v" "$OUT/gfxlab.txt" || fail "gfxlab.1 is not of version $v"
grep -q "EXIT STATUS" "$OUT/gfxcc.txt" || fail "gfxcc.1 has no EXIT STATUS"
grep -q "65 the program does not compile" "$OUT/gfxcc.txt" || fail "gfxcc.1 lacks the exit codes"
[ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }
