# The CSS colour names agree with an independent table: ImageMagick's SVG
# colours (the same named colours, except gray and grey, which ImageMagick
# takes from X11; CSS's are #808080). Names that are also BGI names are the
# BGI palette colours here, by design, and print by their BGI name.
. "$(dirname "$0")/lib.sh"
if ! command -v convert >/dev/null 2>&1; then echo "ok (ImageMagick not installed: skipped)"; exit 0; fi
convert -list color | grep -w SVG | awk '{print tolower($1), $2}' \
    | grep -v '^gr[ae]y[0-9]*\ \|^none \|^transparent \|^opaque \|^matte \|^fractal \|^freeze ' \
    | sort -u > im.txt
check '[ "$(wc -l < im.txt)" -gt 130 ]' "ImageMagick lists the SVG colours"
awk '{printf "setcolor(\"%s\"); print(\"%s\", getcolor())\n", $1, $1}' im.txt > script.gfx
echo 'print("gray", GRAY, "grey", GREY)' >> script.gfx
expect_rc 0 "$GFX" -q script.gfx
check 'grep -qx "gray #808080 grey #808080" stdout.txt' "CSS gray is #808080"
bgi=" black blue brown cyan darkgray darkgrey green lightblue lightcyan lightgray lightgreen lightgrey magenta red white yellow "
grep -v '^gray ' stdout.txt | awk -v bgi="$bgi" '
    function hex(s) { return (index("0123456789abcdef", substr(s, 1, 1)) - 1) * 16 + index("0123456789abcdef", substr(s, 2, 1)) - 1 }
    NR == FNR { im[$1] = $2; next }
    $2 ~ /^#/ { n++; rgb = sprintf("srgb(%d,%d,%d)", hex(substr($2, 2, 2)), hex(substr($2, 4, 2)), hex(substr($2, 6, 2)));
                if (rgb != im[$1]) print "FAIL: " $1 " is " $2 ", ImageMagick says " im[$1]; next }
    index(bgi, " " $1 " ") == 0 { print "FAIL: " $1 " printed as " $2 " but is no BGI name" }
    END { if (n < 120) print "FAIL: compared only " n " colours"; else print "compared " n }' im.txt - > result.txt
check 'grep -q "^compared" result.txt' "the comparison ran"
sed -i '/^compared/d' result.txt
check '[ ! -s result.txt ]' "$(cat result.txt)"
finish
