# ':help NAME' formats the variable's value between statements, outside any
# error boundary: a limit reached while formatting it (steps, string length)
# aborted the session. It says why the value is not shown, and the session
# goes on.
. "$(dirname "$0")/lib.sh"
printf 'let l = range(40)\npush(l, l)\n:help l\nprint(len(l))\n' > steps.txt
expect_rc 0 sh -c "'$GFX' -i -q --max-steps 30 < steps.txt"
expect_file stdout.txt "> > > l
  a variable (list): (not shown: step limit of 30 reached (raise it with --max-steps))
> 41
> "
# a value longer than the string limit is glimpsed, not refused
printf 'let s = "ab"\nfor i in 0..9 { s = s + s }\nlet l = [s, s]\n:help l\n:help s\n' > str.txt
expect_rc 0 sh -c "'$GFX' -i -q --max-string 0.0009765625 < str.txt"
check 'grep -qx "  a variable (list): \[\"abab.*\.\.\." stdout.txt' "a list longer than the string limit"
check 'grep -qx "  a variable (string): \"abab.*\.\.\." stdout.txt' "a string at the limit"
check '[ "$(wc -L < stdout.txt)" -lt 240 ]' "the glimpse is short"
check '[ ! -s stderr.txt ]' "no error for :help"
finish
