#!/bin/sh
# deps.sh: the C libraries the browser build links (zlib, libpng, giflib,
# libjpeg-turbo, FreeType, libdeflate), built with emcc from Debian's source
# packages into DEPS/prefix (include/ and lib/).
#
#   sh web/tools/deps.sh DEPS
#
# Debian's source packages are fetched with apt-get through a private list
# (DEPS/apt: one deb-src line for the system's Debian mirror), so the
# system's apt configuration is never touched. Each library is unpacked with
# dpkg-source (Debian's patches applied) and built once: a stamp beside the
# prefix records the version, and a second run with the same versions does
# nothing. Emscripten's own "ports" are never used (they download from the
# network at build time).
set -eu

DEPS=${1:?usage: deps.sh DEPS-DIR}
mkdir -p "$DEPS"
DEPS=$(cd "$DEPS" && pwd)
PREFIX=$DEPS/prefix
mkdir -p "$PREFIX/include" "$PREFIX/lib" "$DEPS/dl" "$DEPS/src" "$DEPS/obj"

# emcc runs parts of itself under node; Debian's acorn lives in /usr/share/nodejs.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
CFLAGS_DEPS="-O2 -ffp-contract=off -fno-fast-math"
JOBS=$(nproc 2>/dev/null || echo 2)

# {====== Source packages ======}

# The Debian mirror of the system's own apt configuration.
mirror() {
    uri=$(sed -n 's/^URIs:[[:space:]]*//p' /etc/apt/sources.list.d/*.sources 2>/dev/null |
          tr ' ' '\n' | grep -v security | head -n 1)
    if [ -z "$uri" ]; then
        uri=$(sed -n 's/^deb[[:space:]]\+\(\[[^]]*\][[:space:]]\+\)\?\([^[:space:]]*\).*/\2/p' \
              /etc/apt/sources.list 2>/dev/null | grep -v security | head -n 1)
    fi
    echo "${uri:-http://deb.debian.org/debian}"
}

APT_OPTS="-o Dir::Etc::SourceList=$DEPS/apt/sources.list -o Dir::Etc::SourceParts=/dev/null \
-o Dir::State::Lists=$DEPS/apt/lists -o Dir::Cache=$DEPS/apt/cache \
-o Debug::NoLocking=1 -o APT::Sandbox::User=root"

apt_lists() {
    [ -f "$DEPS/apt/updated" ] && return 0
    mkdir -p "$DEPS/apt/lists/partial" "$DEPS/apt/cache"
    suite=$(. /etc/os-release 2>/dev/null && echo "${VERSION_CODENAME:-bookworm}")
    echo "deb-src $(mirror) ${suite:-bookworm} main" > "$DEPS/apt/sources.list"
    echo "deps: apt-get update (source lists: $(cat "$DEPS/apt/sources.list"))" >&2
    # shellcheck disable=SC2086
    apt-get -q $APT_OPTS update >/dev/null
    touch "$DEPS/apt/updated"
}

# Fetch and unpack source package $1; prints the unpacked directory.
unpack() {
    pkg=$1
    dsc=$(ls "$DEPS/dl/${pkg}_"*.dsc 2>/dev/null | head -n 1 || true)
    if [ -z "$dsc" ]; then
        apt_lists
        echo "deps: fetching the source of $pkg" >&2
        # shellcheck disable=SC2086
        (cd "$DEPS/dl" && apt-get -q $APT_OPTS source --download-only "$pkg" >/dev/null)
        dsc=$(ls "$DEPS/dl/${pkg}_"*.dsc | head -n 1)
    fi
    ver=$(sed -n 's/^Version:[[:space:]]*//p' "$dsc" | head -n 1)
    ver=${ver#*:} # no epoch: a ':' in a path breaks make
    dir=$DEPS/src/$pkg-$ver
    if [ ! -f "$dir/.unpacked" ]; then
        rm -rf "$dir"
        dpkg-source --no-check -x "$dsc" "$dir" >/dev/null
        rm -f "$DEPS/src/${pkg}_"* # the copies of the tarballs dpkg-source leaves there
        touch "$dir/.unpacked"
    fi
    echo "$dir"
}

# Whether library $1 at version-directory $2 is already built.
built() {
    [ -f "$PREFIX/.built-$1" ] && [ "$(cat "$PREFIX/.built-$1")" = "$2" ]
}

# Compile the C files given after $1 (the library name) into lib$1.a.
# Run from the library's source directory; INCS holds -I flags.
compile_lib() {
    name=$1
    shift
    obj=$DEPS/obj/$name
    rm -rf "$obj"
    mkdir -p "$obj"
    # shellcheck disable=SC2016
    printf '%s\n' "$@" | xargs -P "$JOBS" -I{} sh -c \
        'emcc $0 -c "$1" -o "$2/$(basename "$1" .c).o"' "$CFLAGS_DEPS ${INCS:-}" {} "$obj"
    rm -f "$PREFIX/lib/lib$name.a"
    emar rcs "$PREFIX/lib/lib$name.a" "$obj"/*.o
}

# {====== The libraries ======}

build_zlib() {
    src=$(unpack zlib)
    built zlib "$src" && return 0
    echo "deps: building zlib ($(basename "$src"))" >&2
    (cd "$src" && INCS="-DHAVE_UNISTD_H -DHAVE_STDARG_H" compile_lib z adler32.c compress.c \
        crc32.c deflate.c gzclose.c gzlib.c gzread.c gzwrite.c infback.c inffast.c inflate.c \
        inftrees.c trees.c uncompr.c zutil.c)
    cp "$src/zlib.h" "$src/zconf.h" "$PREFIX/include/"
    echo "$src" > "$PREFIX/.built-zlib"
}

build_libpng() {
    src=$(unpack libpng1.6)
    built libpng "$src" && return 0
    echo "deps: building libpng ($(basename "$src"))" >&2
    cp "$src/scripts/pnglibconf.h.prebuilt" "$src/pnglibconf.h"
    (cd "$src" && INCS="-I$PREFIX/include -DPNG_ARM_NEON_OPT=0 -DPNG_INTEL_SSE_OPT=0" \
        compile_lib png16 png.c pngerror.c pngget.c pngmem.c pngpread.c pngread.c pngrio.c \
        pngrtran.c pngrutil.c pngset.c pngtrans.c pngwio.c pngwrite.c pngwtran.c pngwutil.c)
    ln -sf libpng16.a "$PREFIX/lib/libpng.a"
    cp "$src/png.h" "$src/pngconf.h" "$src/pnglibconf.h" "$PREFIX/include/"
    echo "$src" > "$PREFIX/.built-libpng"
}

build_giflib() {
    src=$(unpack giflib)
    built giflib "$src" && return 0
    echo "deps: building giflib ($(basename "$src"))" >&2
    (cd "$src" && compile_lib gif dgif_lib.c egif_lib.c gifalloc.c gif_err.c gif_font.c \
        gif_hash.c openbsd-reallocarray.c quantize.c)
    cp "$src/gif_lib.h" "$PREFIX/include/"
    echo "$src" > "$PREFIX/.built-giflib"
}

# libjpeg-turbo with its own CMake (it generates jconfig.h), without SIMD:
# its SIMD code is x86/ARM assembly and its results are the C code's. The
# type sizes are given: CMake's check_type_size misreads them under emcc.
build_libjpeg() {
    src=$(unpack libjpeg-turbo)
    built libjpeg "$src" && return 0
    echo "deps: building libjpeg-turbo ($(basename "$src"))" >&2
    b=$DEPS/obj/libjpeg
    rm -rf "$b"
    emcmake cmake -S "$src" -B "$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS="$CFLAGS_DEPS" \
        -DCMAKE_C_FLAGS_RELEASE="" -DENABLE_SHARED=OFF -DENABLE_STATIC=ON -DWITH_SIMD=OFF \
        -DWITH_TURBOJPEG=OFF -DWITH_JAVA=OFF -DWITH_ARITH_ENC=ON -DWITH_ARITH_DEC=ON \
        -DHAVE_SIZE_T=TRUE -DSIZE_T=4 -DHAVE_UNSIGNED_LONG=TRUE -DUNSIGNED_LONG=4 \
        >"$b.log" 2>&1 || { cat "$b.log" >&2; exit 1; }
    cmake --build "$b" --target jpeg-static -j "$JOBS" >>"$b.log" 2>&1 ||
        { tail -40 "$b.log" >&2; exit 1; }
    cp "$b/libjpeg.a" "$PREFIX/lib/libjpeg.a"
    cp "$b/jconfig.h" "$src/jpeglib.h" "$src/jmorecfg.h" "$src/jerror.h" "$PREFIX/include/"
    echo "$src" > "$PREFIX/.built-libjpeg"
}

# FreeType with its own CMake, with zlib as Debian builds it (else it
# compiles in its own copy, which clashes with ours); none of its other
# optional libraries (PNG glyphs, HarfBuzz, Brotli) is used by the runtime.
build_freetype() {
    src=$(unpack freetype)
    built freetype "$src dda" && return 0
    echo "deps: building FreeType ($(basename "$src"))" >&2
    # The rasterizer flattens curves by DDA on x86-64 and ARM64 (where the
    # CLI runs) and by binary splits elsewhere, which moves an edge pixel's
    # coverage by a step now and then: give wasm the DDA (its plain C form;
    # the SSE2 one computes the same integers), so glyphs come out the same.
    grep -q '__wasm__' "$src/src/smooth/ftgrays.c" ||
        sed -i 's/^#if FT_SSE2                || \\$/#if FT_SSE2 || defined( __wasm__ ) || \\/' \
            "$src/src/smooth/ftgrays.c"
    grep -q '__wasm__' "$src/src/smooth/ftgrays.c" ||
        { echo "deps: cannot give FreeType's rasterizer the DDA" >&2; exit 1; }
    b=$DEPS/obj/freetype
    rm -rf "$b"
    emcmake cmake -S "$src" -B "$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS="$CFLAGS_DEPS" \
        -DCMAKE_C_FLAGS_RELEASE="" -DCMAKE_INSTALL_PREFIX="$PREFIX" -DBUILD_SHARED_LIBS=OFF \
        -DFT_REQUIRE_ZLIB=ON -DZLIB_LIBRARY="$PREFIX/lib/libz.a" \
        -DZLIB_INCLUDE_DIR="$PREFIX/include" -DFT_DISABLE_BZIP2=ON -DFT_DISABLE_PNG=ON \
        -DFT_DISABLE_HARFBUZZ=ON -DFT_DISABLE_BROTLI=ON \
        >"$b.log" 2>&1 || { cat "$b.log" >&2; exit 1; }
    cmake --build "$b" -j "$JOBS" >>"$b.log" 2>&1 || { tail -40 "$b.log" >&2; exit 1; }
    cmake --install "$b" >>"$b.log" 2>&1 || { tail -40 "$b.log" >&2; exit 1; }
    echo "$src dda" > "$PREFIX/.built-freetype"
}

build_libdeflate() {
    src=$(unpack libdeflate)
    built libdeflate "$src" && return 0
    echo "deps: building libdeflate ($(basename "$src"))" >&2
    (cd "$src" && INCS="-I." compile_lib deflate lib/adler32.c lib/crc32.c \
        lib/deflate_compress.c lib/deflate_decompress.c lib/gzip_compress.c \
        lib/gzip_decompress.c lib/utils.c lib/zlib_compress.c lib/zlib_decompress.c)
    cp "$src/libdeflate.h" "$PREFIX/include/"
    echo "$src" > "$PREFIX/.built-libdeflate"
}

for lib in ${GFX_WEB_DEPS:-zlib libpng giflib libjpeg freetype libdeflate}; do
    "build_$lib"
done
