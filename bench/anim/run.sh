#!/bin/sh
# End-to-end GIF benchmark through the language (see README.md): the
# 120-frame 320x240 animation of spin120.gfx rendered and encoded by
# gfxlab, against ImageMagick building a GIF from the same frames as PNGs
# and gifsicle -O3 optimizing unoptimized GIFs of them. The two timed sides
# alternate ROUNDS times (environment, default 3).
# Usage: sh bench/anim/run.sh [OUTDIR]   (GFX=path/to/gfxlab, default build/gfxlab)
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
GFX=${GFX:-$HERE/../../build/gfxlab}
OUT=${1:-/tmp/gfx-bench-anim}
rm -rf "$OUT"; mkdir -p "$OUT"
now() { date +%s.%N; }
ms() { echo "$1 $2" | awk '{printf "%.0f", ($2 - $1) * 1000}'; }
size() { wc -c < "$1" | tr -d ' '; }

"$GFX" -q -o "$OUT" -D png_frames=true "$HERE/spin120.gfx"   # the same frames as PNGs
# ours and ImageMagick in turn, ROUNDS times: medians, and the median of the
# per-round ratios (bench/pair.c)
cc -O2 -o "$OUT/pair" "$HERE/../pair.c"
"$OUT/pair" -n "${ROUNDS:-3}" -w 0 -T anim ours="$GFX -q -o $OUT $HERE/spin120.gfx" \
    im="sh -c 'convert -delay 4 -loop 0 $OUT/frames/frame_*.png $OUT/im.gif'" | tee "$OUT/pair.txt"
ours_ms=$(awk '$1 == "@" && $3 == "ours" {printf "%.0f", $4}' "$OUT/pair.txt")
im_ms=$(awk '$1 == "@" && $3 == "im" {printf "%.0f", $4}' "$OUT/pair.txt")
ratio=$(awk '$1 == "@" && $3 == "im" {printf "%.3f", $7}' "$OUT/pair.txt")
gifsicle -w -O3 "$OUT/im.gif" -o "$OUT/im_O3.gif"
# (b): the same pixels as ours, every frame whole, then optimized by gifsicle
gifsicle -w --unoptimize "$OUT/ours.gif" -o "$OUT/full.gif"
t0=$(now); gifsicle -w -O3 "$OUT/full.gif" -o "$OUT/full_O3.gif"; t1=$(now)
gs_ms=$(ms "$t0" "$t1")
# two other readers agree on our frames: ImageMagick's composition of
# ours.gif and gifsicle's (full.gif); and their quality against the PNGs
convert "$OUT/ours.gif" -coalesce "$OUT/dec_%03d.png"
convert "$OUT/full.gif" "$OUT/gs_%03d.png"
bad=0 psnr=0
for k in $(seq 0 119); do
    d=$(printf '%s/dec_%03d.png' "$OUT" "$k")
    g=$(printf '%s/gs_%03d.png' "$OUT" "$k")
    f=$(printf '%s/frames/frame_%04d.png' "$OUT" "$k")
    ae=$(compare -metric AE "$d" "$g" null: 2>&1) || true
    [ "$ae" = "0" ] || bad=$((bad + 1))
    p=$(compare -metric PSNR "$d" "$f" null: 2>&1) || true
    psnr=$(echo "$psnr $p" | awk '{print $1 + $2}')
done
echo "frames: $(identify "$OUT/ours.gif" | wc -l); ImageMagick and gifsicle disagree on $bad;" \
     "mean PSNR against the PNG frames $(echo "$psnr" | awk '{printf "%.2f", $1 / 120}') dB"
printf '%-44s %10s %9s\n' output bytes ms
printf '%-44s %10s %9s\n' "ours: gfxlab script, render + encode" "$(size "$OUT/ours.gif")" "$ours_ms"
printf '%-44s %10s %9s\n' "ImageMagick convert from the PNGs = (a)" "$(size "$OUT/im.gif")" "$im_ms"
printf '%-44s %10s %9s\n' "gifsicle -O3 on (a)" "$(size "$OUT/im_O3.gif")" "-"
printf '%-44s %10s %9s\n' "(b) our pixels, full frames (--unoptimize)" "$(size "$OUT/full.gif")" "-"
printf '%-44s %10s %9s\n' "gifsicle -O3 on (b)" "$(size "$OUT/full_O3.gif")" "$gs_ms"
awk -v o="$(size "$OUT/ours.gif")" -v a="$(size "$OUT/im_O3.gif")" -v b="$(size "$OUT/full_O3.gif")" \
    -v r="$ratio" 'BEGIN {
    printf "size ours / gifsicle -O3 (a): %.3f   ours / gifsicle -O3 (b): %.3f\n", o / a, o / b
    printf "time ours / ImageMagick: %s (median of the per-round ratios)\n", r }'
