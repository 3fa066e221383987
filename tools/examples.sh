#!/bin/sh
# examples.sh: install what is missing, build, and render every example in
# examples/ into out/ (one PNG or GIF per example, plus what each saves).
set -eu
. "$(dirname "$0")/setup.sh"
OUT=${1:-$GFX_ROOT/out}
mkdir -p "$OUT"
status=0
for f in "$GFX_ROOT"/examples/*.gfx; do
    name=$(basename "$f" .gfx)
    if "$GFX_BUILD/gfxlab" -q -o "$OUT" "$f" > "$OUT/$name.txt"; then
        echo "rendered $name"
    else
        echo "FAILED: $name" >&2
        status=1
    fi
done
echo "outputs are in $OUT"
exit $status
