# The one-way rule between the folders holds in this tree, and the checker
# catches each kind of upward include, naming the file and line.
. "$(dirname "$0")/lib.sh"
expect_rc 0 sh "$SRC/tools/check-layers.sh" "$SRC"
check '[ ! -s stdout.txt ]' "the tree follows the one-way rule: $(cat stdout.txt)"

# a copy with one violation of each rule planted at a known line
mkdir tree
cp -r "$SRC/grammar" "$SRC/interp" "$SRC/runtime" "$SRC/bgi" tree/
plant() { printf '#include "%s"\n' "$2" >> "tree/$1"; echo "$1:$(wc -l < "tree/$1")"; }
g=$(plant grammar/ast.c value.h)
r=$(plant runtime/core/rs.c interp.h)
u=$(plant runtime/raster2d/d2_line.c image/doc.h)
s=$(plant runtime/codec/load.c image/doc.h)
b=$(plant bgi/graphics.c ../interp/eval.h)
expect_rc 1 sh "$SRC/tools/check-layers.sh" tree
expect_file stdout.txt "$b: includes \"../interp/eval.h\" (interp/eval.h): bgi/ (the C API) may use only runtime/
$g: includes \"value.h\" (interp/value.h): grammar/ must not use interp/
$s: includes \"image/doc.h\" (runtime/image/doc.h): runtime/codec/ may use only runtime/{core, raster2d, text, render3d, codec}, not runtime/image/ above it
$r: includes \"interp.h\" (interp/interp.h): runtime/ must not use interp/
$u: includes \"image/doc.h\" (runtime/image/doc.h): runtime/raster2d/ may use only runtime/{core, raster2d}, not runtime/image/ above it"
finish
