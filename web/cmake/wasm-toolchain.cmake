# The browser build's toolchain: Debian's emscripten, and the C libraries
# that web/tools/deps.sh builds from Debian's sources into GFX_WEB_DEPS
# (a prefix with include/ and lib/). web/tools/build.sh passes both; by hand:
#   cmake -S . -B build/web/wasm -DCMAKE_TOOLCHAIN_FILE=web/cmake/wasm-toolchain.cmake \
#         -DGFX_WEB_DEPS=$PWD/build/web/deps/prefix -DCMAKE_BUILD_TYPE=Release
# (or `cmake --preset wasm`, which says the same).
if(NOT GFX_EM_ROOT)
  find_program(GFX_EMCC emcc)
  if(NOT GFX_EMCC)
    message(FATAL_ERROR "emcc not found: install Debian's emscripten package")
  endif()
  get_filename_component(GFX_EMCC_REAL ${GFX_EMCC} REALPATH)
  get_filename_component(GFX_EM_ROOT ${GFX_EMCC_REAL} DIRECTORY)
endif()
include(${GFX_EM_ROOT}/cmake/Modules/Platform/Emscripten.cmake)

if(NOT GFX_WEB_DEPS)
  message(FATAL_ERROR "set GFX_WEB_DEPS to the prefix built by web/tools/deps.sh")
endif()
list(APPEND CMAKE_FIND_ROOT_PATH ${GFX_WEB_DEPS})
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES GFX_WEB_DEPS GFX_EM_ROOT)

# emcc runs its JavaScript optimizer under node, which finds Debian's acorn
# only in /usr/share/nodejs.
set(CMAKE_C_COMPILER_LAUNCHER env NODE_PATH=/usr/share/nodejs)
set(CMAKE_C_LINKER_LAUNCHER env NODE_PATH=/usr/share/nodejs)

# No window in a browser (gfxlab --window is SDL2's): emscripten's own SDL2
# would be a port it downloads, so it is never looked for.
set(CMAKE_DISABLE_FIND_PACKAGE_SDL2 TRUE)

# WebAssembly features every current browser has: SIMD (128-bit vectors, so
# the compiler vectorizes the pixel loops) and bulk memory (memcpy and
# memset as single instructions instead of loops and calls out to
# JavaScript). Integer and IEEE float vector operations give the same
# results as scalar ones, and -ffp-contract=off (no fused multiply-add)
# still holds, so the pixels stay the CLI's.
set(CMAKE_C_FLAGS_INIT "-msimd128 -mbulk-memory")
