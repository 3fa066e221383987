#!/bin/sh
# readme-images.sh: render every example and refresh the pictures the README
# shows in docs/img/ (photos scaled to at most 640 pixels wide and reduced to
# 256 colours to keep the repository small; drawings and GIFs as they are).
set -eu
. "$(dirname "$0")/setup.sh"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for f in "$GFX_ROOT"/examples/*.gfx; do
    "$GFX_BUILD/gfxlab" -q -o "$TMP" "$f" > /dev/null
done
for f in "$GFX_ROOT"/examples/*.gfx; do
    stem=$(basename "$f" .gfx)
    [ -f "$TMP/$stem.gif" ] && cp "$TMP/$stem.gif" "$GFX_ROOT/docs/img/"
    png="$TMP/$stem.png"
    [ -f "$png" ] || continue
    name=$stem.png
    "$GFX_BUILD/gfxlab" -q -o "$GFX_ROOT/docs/img" -e "
        let im = load(\"$png\")
        if im.width > 640 { im = resize(im, 640) }
        if color_count(im) > 256 {
            save_image(im, \"$name\", colors: 256, dither: true)
        } else {
            save_image(im, \"$name\", optimize: true)
        }"
done
ls -la "$GFX_ROOT/docs/img"
