# lib.sh: helpers for the CLI tests (sourced). $GFX is the gfxlab binary,
# $SRC the source tree, $OUT a fresh scratch directory.
set -u
GFX=$1 SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT" || exit 1
fails=0
# expect_rc CODE CMD...: run CMD, check its exit status
expect_rc() {
    want=$1; shift
    "$@" >stdout.txt 2>stderr.txt
    got=$?
    if [ "$got" != "$want" ]; then
        echo "FAIL: '$*' exited $got, expected $want"; cat stderr.txt; fails=$((fails+1))
    fi
}
# expect_file FILE CONTENT [-n]: FILE holds exactly CONTENT (plus a newline,
# unless -n)
expect_file() {
    if [ "${3:-}" = -n ]; then printf '%s' "$2"; else printf '%s\n' "$2"; fi > expected.txt
    if ! cmp -s "$1" expected.txt; then
        echo "FAIL: $1 differs from the expectation:"; diff expected.txt "$1"; fails=$((fails+1))
    fi
}
check() { if ! eval "$1"; then echo "FAIL: $2"; fails=$((fails+1)); fi; }
finish() { [ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }; }

# {====== A terminal program under tmux (tests that need a real terminal) ======}
# tmux_start W H CMD: run CMD in a detached tmux session of W x H cells on a
# socket of this test's own; when CMD ends the pane shows "EXIT=status".
# (The shell around CMD survives a Ctrl-C sent to CMD: the trap's handler
# is reset for CMD itself.)
tmux_start() {
    # a socket per session: a server being stopped is never asked for the next
    TMUX_N=$((${TMUX_N:-0} + 1))
    TMUX_SOCK=$OUT/tmux$TMUX_N.sock
    trap tmux_stop EXIT
    tmux -S "$TMUX_SOCK" -f /dev/null new-session -d -x "$1" -y "$2" \
        "trap : INT; $3; echo EXIT=\$?; sleep 600"
}
tmux_keys() { tmux -S "$TMUX_SOCK" send-keys "$@"; }
# the screen as text (-e: with colours as SGR sequences)
tmux_screen() { tmux -S "$TMUX_SOCK" capture-pane -p "$@"; }
# tmux_wait TEXT [SECONDS]: until the screen shows TEXT (a fixed string)
tmux_wait() {
    i=0
    while [ "$i" -lt $((${2:-15} * 10)) ]; do
        tmux_screen | grep -qF -- "$1" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL: the screen never showed '$1'; it shows:"; tmux_screen | grep -v '^$'
    fails=$((fails+1))
    return 1
}
tmux_stop() { tmux -S "$TMUX_SOCK" kill-server 2>/dev/null; }
# half_block_cells: the half-block cells (U+2580) of captured lines
# (tmux_screen -e) as "fg/bg" per cell, each r,g,b or "-" for the
# terminal's default colour: one line of output per screen line that has
# any cells
half_block_cells() {
    LC_ALL=C sed -e 's/$/@EOL@/' -e 's/\x1b\[\([0-9;]*\)m/\n{\1}\n/g' | LC_ALL=C awk '
        function sgr(s,   n, p, i) {
            if (s == "") { fg = "-"; bg = "-"; return }
            n = split(s, p, ";")
            for (i = 1; i <= n; i++) {
                if (p[i] == 0) { fg = "-"; bg = "-" }
                else if (p[i] == 39) fg = "-"
                else if (p[i] == 49) bg = "-"
                else if ((p[i] == 38 || p[i] == 48) && p[i + 1] == 2) {
                    c = p[i + 2] "," p[i + 3] "," p[i + 4]
                    if (p[i] == 38) fg = c; else bg = c
                    i += 4
                }
            }
        }
        BEGIN { fg = "-"; bg = "-"; line = "" }
        /^\{[0-9;]*\}$/ { sgr(substr($0, 2, length($0) - 2)); next }
        {
            t = $0
            while ((k = index(t, "\342\226\200")) > 0) {
                line = line (line == "" ? "" : " ") fg "/" bg
                t = substr(t, k + 3)
            }
            if (index(t, "@EOL@") > 0) {
                if (line != "") print line
                line = ""
            }
        }'
}
