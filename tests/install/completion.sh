#!/bin/bash
# completion.sh BUILD SRC OUT: the bash completion made at build time
# completes options, option arguments, scripts, Turbo C programs and
# builtin names inside -e CODE.
set -u
BUILD=$(cd "$1" && pwd) SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT/dir" "$OUT/labs" && cd "$OUT" || exit 1
touch lab.gfx notes.txt prog.c PROG.CPP
fails=0
# comp WORDS...: COMPREPLY for completing the last word, one per line, sorted
comp() {
    local fn=_gfxlab
    [[ $1 == gfxcc ]] && fn=_gfxcc
    COMP_WORDS=("$@")
    COMP_CWORD=$(($# - 1))
    COMPREPLY=()
    $fn
    printf '%s\n' "${COMPREPLY[@]}" | sort
}
expect() { # expect "EXPECTED LINES" WORDS...: the last word is being completed
    local want=$1 got
    shift
    got=$(comp "$@")
    if [[ "$got" != "$want" ]]; then
        echo "FAIL: completing '$*'"; echo "  expected: $(echo $want)"; echo "  got:      $(echo $got)"
        fails=$((fails + 1))
    fi
}
# shellcheck source=/dev/null
. "$BUILD/completion/gfxlab" || { echo "FAIL: the completion does not load"; exit 1; }
# the options come from --help: whatever it lists under --max-s
expect "$("$BUILD/gfxlab" --help | grep -oE -- '--max-s[a-z-]*' | sort -u)" 'gfxlab' '--max-s'
comp gfxlab --max-s | grep -qx -- --max-steps || { echo "FAIL: no --max-steps"; fails=$((fails + 1)); }
expect "--version" 'gfxlab' '--ve'
expect "dir" 'gfxlab' '-o' 'd'
expect "labs" 'gfxlab' '-o' 'la'
expect "labs" 'gfxlab' '--out' 'la'
expect "lab.gfx
labs" 'gfxlab' 'la'
expect "notes.txt" 'gfxlab' '--report' 'n'
expect "" 'gfxlab' '--max-steps' ''
expect "circle
circle_midpoint" 'gfxlab' '-e' 'circ'
expect "putpixel" 'gfxlab' '-e' 'putpix'
expect "SOLID_FILL" 'gfxlab' '-e' 'SOLID_F'
expect "print(sqrt" 'gfxlab' '-e' 'print(sqr'
expect "" 'gfxlab' '-e' 'no_such_builtin_x'
expect "--key-idle
--keys
--keys-file" 'gfxcc' '--ke'
expect "prog.c" 'gfxcc' 'p'
expect "PROG.CPP" 'gfxcc' 'P'
expect "dir" 'gfxcc' '--run' 'prog.c' '-o' 'd'
for s in "${_gfxlab_subcommands[@]}"; do
    comp gfxlab "${s:0:2}" | grep -qx "$s" || { echo "FAIL: subcommand $s"; fails=$((fails + 1)); }
done
[ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }
