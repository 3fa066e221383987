#!/bin/sh
# build.sh: build the playground, a static site (docs/playground.md).
#
#   sh web/tools/build.sh          the site in build/web/site ($GFX_WEB_BUILD/site)
#   sh web/tools/serve.sh          then serve it on http://127.0.0.1:8080/
#
# Installs what is missing from Debian's packages (emscripten, node and npm,
# dpkg-dev for the source packages, the fonts), builds the C libraries from
# Debian's source packages with emcc (once: build/web/deps is a cache), the
# module with emscripten (build/web/wasm), installs the page's npm packages
# (web/node_modules, from web/package-lock.json) and puts the site together.
# GFX_WEB_INSTALL_ONLY=1 installs the packages and stops (CI does that
# before the test suite, whose web/playground test then builds the site).
set -eu

WEB_ROOT=$(cd "$(dirname "$0")/../.." && pwd)
GFX_NEED_PKGS_ONLY=1 . "$WEB_ROOT/tools/setup.sh"
GFX_ROOT=$WEB_ROOT
WEB_BUILD=${GFX_WEB_BUILD:-$GFX_ROOT/build/web}

need_pkgs \
    emscripten /usr/bin/emcc  nodejs node  npm npm  dpkg-dev /usr/bin/dpkg-source \
    xz-utils xz  bzip2 bzip2  cmake cmake  make make  flex flex  bison bison \
    fonts-dejavu-core /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \
    hershey-fonts-data /usr/share/hershey-fonts/rowmant.jhf
[ "${GFX_WEB_INSTALL_ONLY:-0}" = 1 ] && exit 0

# emcc runs parts of itself under node; Debian's acorn is in /usr/share/nodejs
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
JOBS=$(nproc 2>/dev/null || echo 2)

echo "web: the C libraries (Debian's sources, built once into $WEB_BUILD/deps)" >&2
sh "$GFX_ROOT/web/tools/deps.sh" "$WEB_BUILD/deps"

echo "web: the module (emscripten, $WEB_BUILD/wasm)" >&2
cmake -S "$GFX_ROOT" -B "$WEB_BUILD/wasm" \
    -DCMAKE_TOOLCHAIN_FILE="$GFX_ROOT/web/cmake/wasm-toolchain.cmake" \
    -DGFX_WEB_DEPS="$WEB_BUILD/deps/prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX=/usr >/dev/null
cmake --build "$WEB_BUILD/wasm" --target gfxlab_web -j "$JOBS" -- --no-print-directory >/dev/null ||
    cmake --build "$WEB_BUILD/wasm" --target gfxlab_web -j 1

cd "$GFX_ROOT/web"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    echo "web: the page's npm packages (web/node_modules)" >&2
    npm ci --no-audit --no-fund --loglevel=error >/dev/null
fi
node tools/site.mjs "$WEB_BUILD/wasm/module" "$WEB_BUILD/site"
