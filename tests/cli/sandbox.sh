# --sandbox: every builtin that names a file goes through one confinement
# check. Each is tried with '..', an absolute path, a symbolic link to a
# file and to a folder, a hard link, and names holding a newline or a NUL.
. "$(dirname "$0")/lib.sh"
mkdir -p in out outside
cp "$SRC/examples/data/coffee.png" outside/photo.png
cp "$SRC/examples/models/house.obj" outside/house.obj
ln -s ../outside/photo.png in/flink.png
ln -s ../outside in/dlink
ln -s ../outside out/dlink
ln -s ../outside/photo.png out/wlink.png
ln -s ../outside/photo.png out/wlink.html
cp outside/photo.png in/hard.png
ln in/hard.png outside/hard-other-name.png
before=$(ls -lA outside | md5sum)
# try CODE EXPECTED: the sandboxed run fails and stderr holds EXPECTED
try() {
    printf 'canvas(8, 8)\nframes(2) { putpixel(frame, 0, WHITE) }\n%s\n' "$1" > in/t.gfx
    "$GFX" -q --sandbox -o out in/t.gfx > stdout.txt 2> stderr.txt
    rc=$?
    if [ "$rc" -eq 0 ] || ! grep -qF -- "$2" stderr.txt; then
        echo "FAIL: $1 (exit $rc) should fail with: $2"; head -1 stderr.txt; fails=$((fails+1))
    fi
}
# the builtins that read, and the one-line form of each with NAME in it
readers='load(NAME)
load_frames(NAME)
identify(NAME)
load_obj(NAME)
font(NAME)
text(1, 1, "x", font: NAME)
text_size("x", font: NAME)
webpage("p.html", images: [NAME])'
echo "$readers" | while IFS= read -r r; do
    b=${r%%(*}
    try "$(echo "$r" | sed 's|NAME|"../outside/photo.png"|')" "cannot"
    try "$(echo "$r" | sed 's|NAME|"../outside/photo.png"|')" "'..' is refused in the sandbox"
    try "$(echo "$r" | sed "s|NAME|\"$OUT/outside/photo.png\"|")" "absolute paths are refused in the sandbox"
    try "$(echo "$r" | sed 's|NAME|"flink.png"|')" "'flink.png' is a symbolic link (the sandbox follows no links)"
    try "$(echo "$r" | sed 's|NAME|"dlink/photo.png"|')" "'dlink' is a symbolic link (the sandbox follows no links)"
    try "$(echo "$r" | sed 's|NAME|"hard.png"|')" "the file has other names (hard links are refused in the sandbox)"
    try "$(echo "$r" | sed 's|NAME|"a\\nb.png"|')" "control characters such as a newline"
    try "$(echo "$r" | sed 's|NAME|"a\\0b.png"|')" "cannot hold a NUL byte"
    printf '%s\n' "$fails" > fails.txt
done
fails=$(cat fails.txt)
# the builtins that write
writers='save(NAME.png)
save(NAME.gif)
save_image(snapshot(), NAME.png)
save_frames(NAME)
contact_sheet(NAME.png)
webpage(NAME.html, images: [snapshot()])'
echo "$writers" | while IFS= read -r w; do
    try "$(echo "$w" | sed 's|NAME\([.a-z]*\)|"../outside/x\1"|')" "'..' is refused in the sandbox"
    try "$(echo "$w" | sed "s|NAME\([.a-z]*\)|\"$OUT/outside/x\1\"|")" "absolute paths are refused in the sandbox"
    try "$(echo "$w" | sed 's|NAME\([.a-z]*\)|"dlink/x\1"|')" "'dlink' is a symbolic link (the sandbox follows no links)"
    try "$(echo "$w" | sed 's|NAME\([.a-z]*\)|"a\\nb\1"|')" "control characters such as a newline"
    try "$(echo "$w" | sed 's|NAME\([.a-z]*\)|"a\\0b\1"|')" "cannot hold a NUL byte"
    printf '%s\n' "$fails" > fails.txt
done
fails=$(cat fails.txt)
# writing over a link to a file, and the folder a sequence goes into
try 'save("wlink.png")' "'wlink.png' is a symbolic link (the sandbox follows no links)"
try 'contact_sheet("wlink.png")' "'wlink.png' is a symbolic link"
try 'webpage("wlink.html", images: [snapshot()])' "'wlink.html' is a symbolic link"
try 'save_frames("dlink")' "save_frames: cannot create folder 'dlink': 'dlink' is a symbolic link"
check '[ "$(ls -lA outside | md5sum)" = "$before" ]' "nothing outside changed"
# the exact text of one of them, with its location
printf 'save("../escape.png")\n' > in/up.gfx
expect_rc 74 "$GFX" -q --sandbox -o out in/up.gfx
expect_file stderr.txt "in/up.gfx:1:6: error: save: cannot write '../escape.png': '..' is refused in the sandbox (files stay inside their folders)
    1 | save(\"../escape.png\")
      |      ^~~~~~~~~~~~~~~"
# inside the folders everything works: a file saved is loaded by the same
# name, the script's folder is read, the sample images are found by name
cp "$SRC/examples/models/house.obj" in/house.obj
printf 'canvas(8, 8)\nputpixel(1, 1, RED)\nsave("sub.png")\nlet a = load("sub.png")\nprint(a.width, identify("sub.png").width)\nprint(mesh_info(load_obj("house.obj")).faces > 0)\nprint(load("coffee.png").width, identify("astronaut.png").width)\n' > in/ok.gfx
expect_rc 0 "$GFX" -q --sandbox -o out in/ok.gfx
expect_file stdout.txt "8 8
true
600 512"
# without --sandbox, links and absolute paths are followed
printf 'canvas(4, 4)\nsave("dlink/x.png")\nprint(load("%s/outside/photo.png").width)\n' "$OUT" > in/free.gfx
expect_rc 0 "$GFX" -q -o out in/free.gfx
check '[ -f outside/x.png ]' "no sandbox: links are followed"
expect_file stdout.txt "600"
# the lookup order: the output folder before the script's folder
mkdir -p both/o
printf 'canvas(2, 2)\nsave("p.png")\n' > both/mk.gfx
"$GFX" -q -o both both/mk.gfx
printf 'canvas(3, 3)\nsave("p.png")\n' > both/mk3.gfx
"$GFX" -q -o both/o both/mk3.gfx
printf 'print(load("p.png").width)\n' > both/rd.gfx
expect_rc 0 "$GFX" -q -o both/o both/rd.gfx
expect_file stdout.txt "3"
rm both/o/p.png
expect_rc 0 "$GFX" -q -o both/o both/rd.gfx
expect_file stdout.txt "2"
printf 'print(load("nope.png"))\n' > both/no.gfx
expect_rc 74 "$GFX" -q -o both/o both/no.gfx
check 'grep -qF "No such file (looked in the output folder, the script'"'"'s folder and the sample images)" stderr.txt' \
      "a missing file says where it was looked for"
# the sample images come from GFX_SAMPLES when it is set
mkdir -p samples
cp "$SRC/examples/data/coffee.png" samples/only-here.png
printf 'print(load("only-here.png").height)\n' > in/s.gfx
GFX_SAMPLES=$OUT/samples expect_rc 0 "$GFX" -q --sandbox -o out in/s.gfx
expect_file stdout.txt "400"
finish
