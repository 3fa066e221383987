# A token longer than the scanner's 16 KiB buffer (a comment, a name, a
# number, a string, a run of spaces) once wrote past flex's state buffer.
# Tokens of any length work; the scripts are generated here.
. "$(dirname "$0")/lib.sh"
run() { printf '%s\n' "$1" > long.gfx; expect_rc 0 "$GFX" -q long.gfx; }
# repeat CHAR N: N copies of CHAR
repeat() { printf "%0$2d" 0 | tr 0 "$1"; }
X=$(repeat x 40000)
run "//$X
print(1)"
expect_file stdout.txt "1"
run "/* $X */ print(2)"
expect_file stdout.txt "2"
run "let a$X = 3
print(a$X)"
expect_file stdout.txt "3"
run "print(len(\"$X\"))"
expect_file stdout.txt "40000"
run "print($(repeat 0 40000)7)"
expect_file stdout.txt "7"
run "print(0.5$(repeat 0 40000))"
expect_file stdout.txt "0.5"
run "print($(repeat ' ' 40000)4)"
expect_file stdout.txt "4"
# a type name before '(' is a call, whatever the spacing: int(x), int   (x)
run "print(int$(repeat ' ' 40000)(5.5))"
expect_file stdout.txt "5"
run "int$(repeat ' ' 40000)b = 6
print(b)"
expect_file stdout.txt "6"
# a long line of many tokens
run "let l = [$(repeat 1 20000 | sed 's/1/1,/g')1]
print(len(l))"
expect_file stdout.txt "20001"
# errors after a long token are located by byte column
printf '%s\n' "let s = \"$X\" +" > err.gfx
expect_rc 65 "$GFX" -q err.gfx
check 'grep -q "^err.gfx:1:40013: error: unexpected end of file" stderr.txt' "error after a long string"
finish
