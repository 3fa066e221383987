#!/bin/sh
# check-layers.sh [ROOT]: the one-way rule of docs/architecture.md, read
# from the #include lines of every C file under ROOT (default: this
# checkout). Dependencies point down only:
#
#   interp/  ->  grammar/, runtime/
#   bgi/     ->  runtime/                (the graphics.h C API)
#   grammar/ ->  nothing of the project's other folders
#   runtime/ ->  nothing outside runtime/; inside it, each folder uses only
#                itself and the folders before it in RUNTIME_ORDER.
#
# A quoted include is resolved the way the compiler does it: beside the
# including file first, then in the include roots (runtime/, interp/,
# grammar/, bgi/). Headers generated into the build tree (parser.h,
# lexer.h) belong to grammar/. Prints each offending include as
# FILE:LINE: ... and exits 1 if there is one, 0 otherwise.
set -eu
ROOT=$(cd "${1:-$(dirname "$0")/..}" && pwd)
RUNTIME_ORDER="core raster2d text render3d codec image anim bgi"

cd "$ROOT"
find grammar interp runtime bgi -type f \( -name '*.c' -o -name '*.h' -o -name '*.l' -o -name '*.y' \) |
    sort |
    while IFS= read -r file; do
        grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" |
            sed 's/^\([0-9]*\):[^"]*"\([^"]*\)".*/\1 \2/' |
            while read -r line inc; do
                dir=$(dirname "$file")
                target=""
                for cand in "$dir/$inc" "runtime/$inc" "interp/$inc" "grammar/$inc" "bgi/$inc"; do
                    if [ -f "$cand" ]; then
                        target=$cand
                        break
                    fi
                done
                case $inc in parser.h | lexer.h) [ -n "$target" ] || target="grammar/$inc" ;; esac
                [ -n "$target" ] || continue # a system header written with quotes
                # normalise a/b/../c to a/c
                target=$(printf '%s\n' "$target" | sed -e 's|/\./|/|g' -e ':a' -e 's|[^/]*/\.\./||' -e 'ta')
                echo "$file $line $inc $target"
            done
    done |
    awk -v order="$RUNTIME_ORDER" '
    BEGIN { n = split(order, o, " "); for (i = 1; i <= n; i++) rank[o[i]] = i; bad = 0 }
    function top(p) { split(p, a, "/"); return a[1] }
    function sub1(p) { split(p, a, "/"); return a[2] }
    function fail(msg) { printf "%s:%s: includes \"%s\" (%s): %s\n", $1, $2, $3, $4, msg; bad = 1 }
    {
        from = top($1); to = top($4)
        if (from == to && from != "runtime") next
        if (from == "grammar") { fail("grammar/ must not use " to "/"); next }
        if (from == "bgi" && to != "runtime") { fail("bgi/ (the C API) may use only runtime/"); next }
        if (from == "runtime") {
            if (to != "runtime") { fail("runtime/ must not use " to "/"); next }
            f = sub1($1); t = sub1($4)
            if (!(f in rank)) { fail("runtime/" f "/ is not a known layer (add it to RUNTIME_ORDER)"); next }
            if (!(t in rank)) { fail("runtime/" t "/ is not a known layer (add it to RUNTIME_ORDER)"); next }
            if (rank[t] > rank[f]) {
                allowed = o[1]
                for (i = 2; i <= rank[f]; i++) allowed = allowed ", " o[i]
                fail("runtime/" f "/ may use only runtime/{" allowed "}, not runtime/" t "/ above it")
            }
        }
    }
    END { exit bad }'
