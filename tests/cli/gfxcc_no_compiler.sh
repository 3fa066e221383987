# gfxcc on a machine without gcc: an I/O error (74) that says what to
# install, with the report's status io_error, and the program is not blamed.
. "$(dirname "$0")/lib.sh"
GFXCC=$(dirname "$GFX")/gfxcc
[ -x "$GFXCC" ] || { echo "FAIL: no gfxcc beside $GFX"; exit 1; }
mkdir bin
for t in sh rm env mkdir; do ln -s "$(command -v $t)" bin/$t; done
printf '#include <graphics.h>\nint main(void) { int gd = DETECT, gm; initgraph(&gd, &gm, ""); circle(10, 10, 5); closegraph(); return 0; }\n' > p.c
PATH=$OUT/bin expect_rc 74 "$GFXCC" p.c -o prog
check 'grep -q "cannot run the compiler gcc (install it: apt-get install gcc)" stderr.txt' \
    "the message names the package"
PATH=$OUT/bin expect_rc 74 "$GFXCC" --run p.c -o out --report r.json
check 'grep -q "\"status\": \"io_error\"" r.json' "the report says io_error"
check 'grep -q "apt-get install gcc" r.json' "the report carries the message"
check '[ ! -e prog ]' "no program was written"
finish
