#!/bin/sh
# malformed.sh: every hostile file of tests/malformed (and the big ones
# gen_malformed writes at test time) loaded through the builtin a student
# uses ends in exactly the error that expected.txt gives for it: the exit
# status and the first line of stderr, exactly, followed by the source line
# and the caret, and no output file.
#
#   sh malformed.sh GFXLAB GEN_MALFORMED SOURCE_DIR OUT_DIR
set -u
GFX=$1 GEN=$2 SRC=$3 OUT=$4
rm -rf "$OUT"
mkdir -p "$OUT/in" "$OUT/out" || exit 1
cp "$SRC"/tests/malformed/*.png "$SRC"/tests/malformed/*.gif "$SRC"/tests/malformed/*.jpg \
    "$SRC"/tests/malformed/*.obj "$SRC"/tests/malformed/*.ttf "$OUT/in/" || exit 1
"$GEN" big "$OUT/in" || { echo "FAIL: gen_malformed big"; exit 1; }
# a real font cut short
head -c 2000 /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf > "$OUT/in/font_truncated.ttf"
cd "$OUT/in" || exit 1

fails=0 runs=0
while IFS='|' read -r code opts stmt want; do
    code=$(echo "$code" | tr -d ' ')
    case $code in '' | '#'*) continue ;; esac
    opts=$(echo "$opts" | sed 's/^ *//; s/ *$//')
    [ "$opts" = - ] && opts=""
    stmt=$(echo "$stmt" | sed 's/^ *//; s/ *$//')
    want=$(echo "$want" | sed 's/^ *//; s/ *$//')
    printf '%s\n' "$stmt" > t.gfx
    runs=$((runs + 1))
    # shellcheck disable=SC2086
    "$GFX" $opts -o "$OUT/out" t.gfx > stdout.txt 2> stderr.txt
    got=$?
    first=$(head -n 1 stderr.txt)
    lines=$(wc -l < stderr.txt)
    if [ "$got" != "$code" ] || [ "$first" != "$want" ] || [ "$lines" -ne 3 ]; then
        echo "FAIL: $stmt ${opts:+(options $opts)}"
        echo "  expected exit $code: $want"
        echo "  got exit $got ($lines lines):"
        sed 's/^/    /' stderr.txt
        fails=$((fails + 1))
    fi
    if [ -n "$(ls "$OUT/out")" ]; then
        echo "FAIL: $stmt left files: $(ls "$OUT/out")"
        rm -f "$OUT/out"/*
        fails=$((fails + 1))
    fi
done < "$SRC/tests/malformed/expected.txt"
[ "$runs" -gt 0 ] || { echo "FAIL: no rows in expected.txt"; exit 1; }
echo "$((runs - fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
