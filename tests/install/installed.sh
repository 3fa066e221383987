#!/bin/sh
# installed.sh BUILD SRC OUT: gfxlab as installed, from the installed files
# alone. `cmake --install BUILD` into a DESTDIR under OUT; no installed file
# names the source or the build tree; the tree is copied to a fresh place
# and run there (as root in a mount namespace where the source and build
# trees are hidden under an empty tmpfs): an example, a sample image loaded
# by name (also under --sandbox), a Turbo C program through gfxcc, C
# programs built against the library with pkg-config and find_package; a
# gfxcc whose library is missing says so.
set -u
BUILD=$(cd "$1" && pwd) SRC=$(cd "$2" && pwd) OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# ---- install into a DESTDIR ----
prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$BUILD/CMakeCache.txt")
DESTDIR="$OUT/dest" cmake --install "$BUILD" > "$OUT/install.log" 2>&1 ||
    { cat "$OUT/install.log"; echo "FAIL: cmake --install"; exit 1; }
root=$OUT/dest$prefix
for f in bin/gfxlab bin/gfxcc share/gfxlab/samples/coffee.png share/gfxlab/samples/astronaut.png \
         share/gfxlab/examples/lab01_shapes.gfx share/man/man1/gfxlab.1.gz share/man/man1/gfxcc.1.gz \
         share/bash-completion/completions/gfxlab share/bash-completion/completions/gfxcc \
         share/doc/gfxlab/language.md share/doc/gfxlab/README.md; do
    [ -e "$root/$f" ] || fail "$f is not installed"
done
for h in graphics.h conio.h dos.h; do
    [ -n "$(find "$root" -path "*/include/gfxlab/$h")" ] || fail "$h is not installed"
done
for l in libgfxbgi.a libgfxbgi.so libgfxbgi.so.0 pkgconfig/gfxlab.pc cmake/gfxlab/gfxlabConfig.cmake; do
    [ -n "$(find "$root" -path "*/lib*/$l")" ] || fail "lib/$l is not installed"
done

# ---- nothing refers back to the source or build tree ----
# (except in a sanitized test build: UBSan's messages name the source files
# as they were compiled, headers included, whatever the prefix maps say)
sanitized=false
grep -q '^GFX_SANITIZE:BOOL=ON' "$BUILD/CMakeCache.txt" && sanitized=true
if $sanitized; then
    echo "note: a sanitized build: its programs name their sources, not checked"
elif grep -rlF -e "$SRC" -e "$BUILD" "$OUT/dest" > "$OUT/refs.txt"; then
    fail "installed files name the source or build tree:"; cat "$OUT/refs.txt"
fi

# ---- a copy elsewhere, run with the source and build trees out of sight ----
scratch=$(mktemp -d /tmp/gfxlab-installed.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
copy=$scratch/copy
cp -a "$root" "$copy"
cat > "$scratch/run.sh" <<'EOF'
# run.sh COPY WORK: what the installed tree must do on its own (each step
# is checked by what it wrote)
set -u
copy=$1 work=$2
cd "$work" || exit 1
"$copy/bin/gfxlab" -q "$copy/share/gfxlab/examples/lab01_shapes.gfx" -o ex
"$copy/bin/gfxlab" -q -e 'canvas(40, 30); image(load("coffee.png"), fit: "cover")' -o byname
mkdir sb && printf 'canvas(40, 30)\nimage(load("astronaut.png"), fit: "cover")\nsave("a.png")\n' > sb/s.gfx
"$copy/bin/gfxlab" -q --sandbox sb/s.gfx -o sb/out
cat > lab.c <<'C'
#include <graphics.h>
#include <conio.h>
int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(YELLOW);
    circle(320, 240, 100);
    getch();
    closegraph();
    return 0;
}
C
"$copy/bin/gfxcc" --run lab.c -o cc > cc.txt
EOF
mkdir "$scratch/work"
if [ "$(id -u)" -eq 0 ] && unshare -m true 2>/dev/null; then
    hide="mount -t tmpfs tmpfs '$SRC'"
    case $BUILD in "$SRC"/*) ;; *) hide="$hide && mount -t tmpfs tmpfs '$BUILD'" ;; esac
    unshare -m sh -c "$hide && [ ! -e '$SRC/CMakeLists.txt' ] && sh '$scratch/run.sh' '$copy' '$scratch/work'" \
        > "$OUT/run.log" 2>&1 || { cat "$OUT/run.log"; fail "the installed copy does not run alone"; }
else
    echo "note: not root, the source tree stays visible (the copy runs anyway)"
    sh "$scratch/run.sh" "$copy" "$scratch/work" > "$OUT/run.log" 2>&1 ||
        { cat "$OUT/run.log"; fail "the installed copy does not run"; }
fi
w=$scratch/work
[ -s "$w/ex/lab01_shapes.png" ] || fail "the installed example wrote no lab01_shapes.png"
[ -s "$w/byname/out.png" ] || fail "load(\"coffee.png\") by name did not work"
[ -s "$w/sb/out/a.png" ] || fail "load(\"astronaut.png\") by name under --sandbox did not work"
[ -s "$w/cc/lab.png" ] || fail "gfxcc --run wrote no lab.png"

# the pictures are the build tree's
"$BUILD/gfxlab" -q "$SRC/examples/lab01_shapes.gfx" -o "$OUT/ref" ||
    fail "the build tree's gfxlab failed on lab01"
cmp -s "$w/ex/lab01_shapes.png" "$OUT/ref/lab01_shapes.png" ||
    fail "the installed gfxlab draws lab01 differently"

# ---- the C library through pkg-config and find_package ----
# (a sanitized build's library needs its programs built with the same runtimes)
san=""
$sanitized && san="-fsanitize=address,undefined"
libdir=$(dirname "$(find "$copy" -name libgfxbgi.so -path '*/lib*')")
cat > "$OUT/prog.c" <<'C'
#include <graphics.h>
int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    bar(10, 10, 50, 50);
    int ok = getpixel(20, 20) == WHITE;
    closegraph();
    return ok ? 0 : 1;
}
C
if PKG_CONFIG_PATH=$libdir/pkgconfig cc $san -o "$OUT/prog" "$OUT/prog.c" \
        $(PKG_CONFIG_PATH=$libdir/pkgconfig pkg-config --cflags --libs gfxlab) 2> "$OUT/cc.log"; then
    (cd "$OUT" && LD_LIBRARY_PATH=$libdir GFX_BGI_OUT="$OUT/prog.png" ./prog) ||
        fail "a program built with pkg-config's flags did not run"
    LD_LIBRARY_PATH=$libdir ldd "$OUT/prog" | grep -q "libgfxbgi.so.0 => $libdir" || fail "it is not linked with libgfxbgi.so.0"
else
    cat "$OUT/cc.log"; fail "pkg-config --cflags --libs gfxlab does not build a program"
fi
mkdir -p "$OUT/pkg"
cp "$OUT/prog.c" "$OUT/pkg/"
cat > "$OUT/pkg/CMakeLists.txt" <<'C'
cmake_minimum_required(VERSION 3.17)
project(uses_gfxlab C)
find_package(gfxlab 0 REQUIRED)
add_executable(prog_shared prog.c)
target_link_libraries(prog_shared PRIVATE gfxlab::gfxbgi)
add_executable(prog_static prog.c)
target_link_libraries(prog_static PRIVATE gfxlab::gfxbgi_static)
C
if cmake -S "$OUT/pkg" -B "$OUT/pkg/b" -DCMAKE_PREFIX_PATH="$copy" \
        -DCMAKE_C_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" > "$OUT/pkg.log" 2>&1 &&
        cmake --build "$OUT/pkg/b" >> "$OUT/pkg.log" 2>&1; then
    (cd "$OUT/pkg/b" && LD_LIBRARY_PATH=$libdir ./prog_shared && ./prog_static) ||
        fail "the find_package programs did not run"
    ldd "$OUT/pkg/b/prog_static" | grep -q libgfxbgi && fail "prog_static links libgfxbgi.so"
else
    cat "$OUT/pkg.log"; fail "find_package(gfxlab) does not build a program"
fi

# ---- a broken install says what is missing ----
rm -f "$(find "$copy" -name libgfxbgi.a)"
cd "$scratch/work"
"$copy/bin/gfxcc" lab.c -o lab2 > broken.txt 2>&1
rc=$?
[ "$rc" -eq 74 ] || fail "gfxcc without its library exited $rc, expected 74"
grep -q "^gfxcc: graphics.h or libgfxbgi.a is missing: they belong in ../include/gfxlab and" broken.txt ||
    { cat broken.txt; fail "gfxcc without its library does not say what is missing"; }

[ "$fails" -eq 0 ] && echo "ok" || { echo "$fails failure(s)"; exit 1; }
