# Exit codes and messages of the command line itself.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "$GFX" --help
check 'grep -q "usage: gfxlab" stdout.txt' "--help prints the usage"
check 'grep -q "74 input/output error" stdout.txt' "--help documents the exit codes"
expect_rc 0 "$GFX" --version
check 'grep -Eq "^gfxlab [0-9]+\.[0-9]+" stdout.txt' "--version prints a version"
expect_rc 64 "$GFX" --frobnicate
expect_file stderr.txt "gfxlab: unknown option '--frobnicate'
(try 'gfxlab --help')"
expect_rc 64 "$GFX" -e
expect_rc 64 "$GFX" a.gfx b.gfx
expect_rc 64 "$GFX" --max-steps abc -e 'print(1)'
expect_file stderr.txt "gfxlab: bad value for option: --max-steps
(try 'gfxlab --help')"
expect_rc 64 "$GFX" -D novalue -e ''
expect_rc 74 "$GFX" no-such-script.gfx
expect_file stderr.txt "gfxlab: error: cannot open 'no-such-script.gfx': No such file or directory"
expect_rc 0 "$GFX" -e 'print(6 * 7)'
expect_file stdout.txt "42"
expect_rc 65 "$GFX" -e 'print(('
expect_rc 70 "$GFX" -e 'print(1 / 0)'
expect_file stderr.txt "<-e>:1:7: error: division by zero
    1 | print(1 / 0)
      |       ^~~~~"
printf 'print("from stdin")\n' > in.gfx
expect_rc 0 sh -c "'$GFX' - < in.gfx"
expect_file stdout.txt "from stdin"
expect_rc 0 sh -c "'$GFX' < in.gfx"
expect_file stdout.txt "from stdin"
printf 'let)\n' > bad.gfx
expect_rc 65 sh -c "'$GFX' - < bad.gfx"
expect_file stderr.txt "<stdin>:1:4: error: unexpected ')', expected name
    1 | let)
      |    ^"
expect_rc 65 "$GFX" --check bad.gfx
expect_rc 0 "$GFX" --check in.gfx
check '[ ! -s stdout.txt ]' "--check runs nothing"
finish
