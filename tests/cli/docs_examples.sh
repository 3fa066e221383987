# Every example in the documentation runs as written. Each fenced block of
# README.md and docs/**/*.md says its language after the opening fence;
# the gfxlab ones are run from examples/ (where data/ and models/ are):
#   ```gfxlab            a script: it must end with status 0 and print nothing
#                        on standard error (no error, no warning)
#   ```gfxlab error      it must stop with an error (status 65, 70 or 74)
#   ```gfxlab fragment   part of a script (names defined elsewhere): it must
#                        parse; only "undefined" names are allowed
# Other blocks (```sh, ```c, ```text, ...) are not run; a block without a
# language is an error, so no gfxlab example can escape this test.
. "$(dirname "$0")/lib.sh"
mkdir -p blocks
{ [ -f "$SRC/README.md" ] && echo "$SRC/README.md"; find "$SRC/docs" -name '*.md' | sort; } > files.txt
while read -r md; do
    rel=${md#"$SRC"/}
    awk -v rel="$rel" -v dir="blocks" '
        /^```/ {
            if (!open) {
                open = 1; start = FNR; info = substr($0, 4); sub(/[ \t]+$/, "", info)
                n = ++count; file = sprintf("%s/%s.%d", dir, gensub_safe(rel), n)
                printf "%s|%s:%d|%s\n", file, rel, start, info
                printf "" > file
                next
            }
            open = 0; close(file); next
        }
        open { print >> file }
        function gensub_safe(s,   t) { t = s; gsub(/[^A-Za-z0-9]/, "_", t); return t }
        END { if (open) printf "%s|%s:%d|UNCLOSED\n", file, rel, start }
    ' "$md"
done < files.txt > manifest.txt
check '[ "$(wc -l < manifest.txt)" -gt 40 ]' "found the documentation's code blocks"
ran=0
while IFS='|' read -r file where info; do
    case $info in
        "")
            echo "FAIL: $where: a fenced block without a language (write \`\`\`gfxlab, \`\`\`text, \`\`\`sh, ...)"
            fails=$((fails+1)) ;;
        UNCLOSED)
            echo "FAIL: $where: the fenced block is never closed"; fails=$((fails+1)) ;;
        gfxlab)
            ran=$((ran+1))
            (cd "$SRC/examples" && "$GFX" -q --max-time 900 -o "$OUT/$file.out" - < "$OUT/$file") \
                > "$file.stdout" 2> "$file.stderr"
            rc=$?
            if [ "$rc" != 0 ] || [ -s "$file.stderr" ]; then
                echo "FAIL: $where: the example exited $rc:"; cat "$file.stderr"; fails=$((fails+1))
            fi ;;
        "gfxlab error")
            ran=$((ran+1))
            (cd "$SRC/examples" && "$GFX" -q --max-time 900 -o "$OUT/$file.out" - < "$OUT/$file") \
                > "$file.stdout" 2> "$file.stderr"
            rc=$?
            if [ "$rc" = 0 ] || ! grep -q ': error: ' "$file.stderr"; then
                echo "FAIL: $where: the error example did not stop with an error (exit $rc)"
                fails=$((fails+1))
            fi ;;
        "gfxlab fragment")
            (cd "$SRC/examples" && "$GFX" --check - < "$OUT/$file") > "$file.stdout" 2> "$file.stderr"
            rc=$?
            if [ "$rc" != 0 ] && ! { [ "$rc" = 65 ] && grep -q "error: undefined" "$file.stderr"; }; then
                echo "FAIL: $where: the fragment does not parse:"; cat "$file.stderr"; fails=$((fails+1))
            fi ;;
        gfxlab*)
            echo "FAIL: $where: unknown gfxlab block kind '$info' (gfxlab, gfxlab error or gfxlab fragment)"
            fails=$((fails+1)) ;;
    esac
done < manifest.txt
check '[ "$ran" -gt 30 ]' "ran $ran examples"
finish
