#!/bin/sh
# setup.sh: install what gfxlab needs from Debian's packages (only what is
# missing), then configure and build it in build/ (or $GFX_BUILD).
# Sourced by examples.sh and test.sh; safe to run again.
set -eu

GFX_ROOT=$(cd "$(dirname "$0")/.." && pwd)
GFX_BUILD=${GFX_BUILD:-$GFX_ROOT/build}

# package  file-or-command-that-shows-it-is-installed
need_pkgs() {
    missing=""
    while [ $# -ge 2 ]; do
        pkg=$1 probe=$2
        shift 2
        case $probe in
            /*) [ -e "$probe" ] || missing="$missing $pkg" ;;
            *) command -v "$probe" >/dev/null 2>&1 || missing="$missing $pkg" ;;
        esac
    done
    [ -z "$missing" ] && return 0
    echo "setup: installing$missing" >&2
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
            echo "setup: need root (or sudo) to install:$missing" >&2; exit 1
        fi
    fi
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq >/dev/null 2>&1 || true
    # shellcheck disable=SC2086
    $SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
}
# Sourced with GFX_NEED_PKGS_ONLY=1 for need_pkgs alone (web/tools/build.sh).
if [ "${GFX_NEED_PKGS_ONLY:-0}" = 1 ]; then return 0; fi

need_pkgs \
    cmake cmake  make make  gcc gcc  flex flex  bison bison  pkg-config pkg-config \
    libpng-dev /usr/include/png.h  zlib1g-dev /usr/include/zlib.h \
    libgif-dev /usr/include/gif_lib.h  libjpeg-dev /usr/include/jpeglib.h \
    libfreetype-dev /usr/include/freetype2/ft2build.h \
    libedit-dev /usr/include/editline/readline.h \
    libsdl2-dev /usr/include/SDL2/SDL.h \
    fonts-dejavu-core /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \
    hershey-fonts-data /usr/share/hershey-fonts/rowmant.jhf \
    g++ g++  bubblewrap bwrap
# the libFuzzer targets (tools/fuzz.sh) need clang and its sanitizer runtimes;
# the memcheck run (tools/valgrind.sh) needs valgrind
if [ "${GFX_FUZZ:-0}" = 1 ]; then
    need_pkgs clang-14 clang-14 \
        libclang-rt-14-dev /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a
fi
if [ "${GFX_VALGRIND:-0}" = 1 ]; then
    need_pkgs valgrind valgrind
fi

# A clang build (CC=clang: CI's second sanitizer build and the gcc-vs-clang
# output check) needs clang and its sanitizer runtimes.
case ${CC:-} in
    *clang*)
        rt=$(ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.asan-x86_64.a 2>/dev/null | head -n 1)
        need_pkgs clang clang \
            libclang-rt-14-dev "${rt:-/usr/lib/llvm-14/lib/clang/libclang_rt.asan-x86_64.a}" ;;
esac

JOBS=$(nproc 2>/dev/null || echo 2)
cmake -S "$GFX_ROOT" -B "$GFX_BUILD" -DCMAKE_BUILD_TYPE=${GFX_BUILD_TYPE:-RelWithDebInfo} \
    ${GFX_CMAKE_FLAGS:-} >/dev/null
# GFX_TARGETS (optional): build only these targets
cmake --build "$GFX_BUILD" -j "$JOBS" ${GFX_TARGETS:+--target $GFX_TARGETS} \
    -- --no-print-directory >/dev/null || \
    cmake --build "$GFX_BUILD" -j 1 ${GFX_TARGETS:+--target $GFX_TARGETS}
# GFX_WEB=1: the browser playground too (docs/playground.md)
if [ "${GFX_WEB:-0}" = 1 ]; then
    sh "$GFX_ROOT/web/tools/build.sh"
fi
