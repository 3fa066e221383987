#!/bin/sh
# bless-error-test.sh GFXLAB TEST.gfx...: append the current diagnostics of
# each test script as its `// expect error N:` block. Only for a script
# whose output you have read and judged right; never to silence a failure.
set -eu
gfx=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
shift
for t in "$@"; do
    if grep -q '^// expect error' "$t"; then echo "skip $t (already has expectations)"; continue; fi
    dir=$(dirname "$t"); name=$(basename "$t")
    args=$(sed -n 's,^// args: ,,p' "$t")
    set +e
    # shellcheck disable=SC2086
    err=$(cd "$dir" && "$gfx" -q $args -o /tmp/bless-out "$name" 2>&1 >/dev/null)
    rc=$?
    set -e
    { echo "// expect error $rc:"; printf '%s\n' "$err" | sed 's,^,// ,; s,^// $,//,'; } >> "$t"
    echo "blessed $t (exit $rc)"
done
