#!/bin/sh
# version.sh BUILD SRC OUT: gfxlab --version says the project's version
# (CMake's, the one place it is set) and the libraries it was built with,
# SDL2 among them when the build found it,
# each with the version its headers say; the run report carries the same
# version.
set -u
BUILD=$(cd "$1" && pwd) SRC=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
"$BUILD/gfxlab" --version > v.txt || fail "--version exited $?"
want=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$BUILD/CMakeCache.txt")
[ -n "$want" ] || fail "no project version in CMakeCache.txt"
[ "$(head -n 1 v.txt)" = "gfxlab $want" ] || fail "first line '$(head -n 1 v.txt)', expected 'gfxlab $want'"
"$BUILD/gfxcc" --version | grep -qx "gfxcc $want" || fail "gfxcc --version is not $want"
# lib NAME VERSION: the line of NAME starts with VERSION
lib() {
    grep -Eq "^  $1 +$2( |\$)" v.txt || fail "$1 is not listed as $2: $(grep "^  $1 " v.txt)"
}
hdr() { sed -n "s/^#define $2[[:space:]]*\"*\([^\"[:space:]]*\)\"*.*/\1/p" "$1" | head -n 1; }
inc=$(echo '#include <png.h>' | cc -E -M - 2>/dev/null | tr ' ' '\n' | grep '/png.h$' | head -n 1)
lib libpng "$(hdr "${inc:-/usr/include/png.h}" PNG_LIBPNG_VER_STRING)"
lib zlib "$(hdr /usr/include/zlib.h ZLIB_VERSION)"
lib libdeflate "$(hdr /usr/include/libdeflate.h LIBDEFLATE_VERSION_STRING)"
lib giflib "$(hdr /usr/include/gif_lib.h GIFLIB_MAJOR).$(hdr /usr/include/gif_lib.h GIFLIB_MINOR).$(hdr /usr/include/gif_lib.h GIFLIB_RELEASE)"
ft=/usr/include/freetype2/freetype/freetype.h
lib FreeType "$(hdr $ft FREETYPE_MAJOR).$(hdr $ft FREETYPE_MINOR).$(hdr $ft FREETYPE_PATCH)"
grep -Eq "^  libjpeg +(libjpeg-turbo [0-9.]+, )?API [0-9]+" v.txt || fail "libjpeg is not listed"
# SDL2 when the build found it (its --window), and not otherwise
if grep -q '^SDL2_DIR:PATH=/' "$BUILD/CMakeCache.txt"; then
    sv=$(echo '#include <SDL_version.h>' | cc -E -M $(pkg-config --cflags sdl2 2>/dev/null) - 2>/dev/null |
        tr ' ' '\n' | grep '/SDL_version.h$' | head -n 1)
    sv=${sv:-/usr/include/SDL2/SDL_version.h}
    lib SDL2 "$(hdr "$sv" SDL_MAJOR_VERSION).$(hdr "$sv" SDL_MINOR_VERSION).$(hdr "$sv" SDL_PATCHLEVEL)"
    grep -Eq "^  SDL2 .* running [0-9]+\.[0-9]+\.[0-9]+$" v.txt || fail "SDL2's run-time version is missing"
else
    grep -q "^  SDL2 " v.txt && fail "SDL2 is listed, but the build has none"
fi
# run-time versions of the libraries that say theirs: the loaded ones
grep -Eq "^  libpng .* running [0-9]+\.[0-9]+\.[0-9]+$" v.txt || fail "libpng's run-time version is missing"
grep -Eq "^  FreeType .* running [0-9]+\.[0-9]+\.[0-9]+$" v.txt || fail "FreeType's run-time version is missing"
grep -q "^fonts: /" v.txt || fail "the font folder is missing"
# the report names the same version
"$BUILD/gfxlab" --report r.json -e 'print(1)' > /dev/null 2>&1
grep -q "\"gfxlab\": \"$want\"" r.json || fail "the report does not say gfxlab $want: $(head -c 80 r.json)"
[ "$fails" -eq 0 ] && echo "ok" || { cat v.txt; echo "$fails failure(s)"; exit 1; }
