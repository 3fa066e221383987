# The script fuzzer's first finding: its seed with a 40 KB line of data,
# mutated into one long token (the line commented out, or opened as a string
# or a block comment), wrote past flex's 16 KiB state buffer
# (AddressSanitizer: heap-buffer-overflow in the scanner). Each mutation now
# scans to the end and gets its ordinary error.
. "$(dirname "$0")/lib.sh"
# the seed, made as tools/fuzz.sh makes it
awk 'BEGIN { printf "let data = ["; for (i = 0; i < 8000; i++) printf "%d, ", i * 7 % 1000;
             printf "0]\nprint(len(data))\n" }' > seed.gfx
expect_rc 0 "$GFX" -q seed.gfx
expect_file stdout.txt "8001"
# mutate PREFIX: the seed with PREFIX in front
mutate() { { printf '%s' "$1"; cat seed.gfx; } > m.gfx; }
mutate '//'
expect_rc 65 "$GFX" -q m.gfx
check 'head -1 stderr.txt | grep -qx "m.gfx:2:11: error: undefined variable '"'"'data'"'"'"' \
    "the commented-out line: data is undefined"
mutate '"'
expect_rc 65 "$GFX" -q m.gfx
check 'head -1 stderr.txt | grep -qx "m.gfx:1:1: error: unterminated string"' \
    "a 40 KB unterminated string"
mutate '/*'
expect_rc 65 "$GFX" -q m.gfx
check 'head -1 stderr.txt | grep -qx "m.gfx:1:1: error: unterminated comment"' \
    "a 40 KB unterminated comment"
# the excerpt of the long line stays a window around the caret
check '[ "$(sed -n 2p stderr.txt | wc -c)" -lt 140 ]' "the source line is shown in a window"
finish
