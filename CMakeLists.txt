cmake_minimum_required(VERSION 3.17)
project(gfxlab VERSION 0.1.0 LANGUAGES C)
include(GNUInstallDirs)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GFX_WERROR "Treat warnings in hand-written code as errors" OFF)
option(GFX_SANITIZE "Build with AddressSanitizer and UBSan (no recovery)" OFF)
option(GFX_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Same output bytes at every optimization level and with every compiler.
add_compile_options(-ffp-contract=off -fno-fast-math)
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
# A program in this build tree finds the source tree (the sample images, the
# Turbo C headers) through this file beside it (runtime/core/where.h).
file(WRITE ${CMAKE_BINARY_DIR}/gfxlab-source-tree "${CMAKE_SOURCE_DIR}\n")
if(GFX_SANITIZE)
  # float-cast-overflow: a double out of an integer's range converted to it
  # (gcc leaves it out of "undefined"; clang includes it)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
endif()

if(GFX_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

set(GFX_WARN -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(GFX_WERROR)
  list(APPEND GFX_WARN -Werror)
endif()

find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GIF REQUIRED)
find_package(JPEG REQUIRED)
find_package(Freetype REQUIRED)
find_package(BISON 3.6 REQUIRED)
find_package(FLEX 2.6 REQUIRED)
find_package(Threads REQUIRED)
find_path(DEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(DEFLATE_LIBRARY deflate REQUIRED)
find_library(EDIT_LIBRARY edit)
find_path(EDIT_INCLUDE_DIR editline/readline.h)
# SDL2 (Debian: libsdl2-dev) is optional: without it only --window is missing.
find_package(SDL2 QUIET)

# ---- runtime/: the graphics library (knows nothing of the language) ----
file(GLOB_RECURSE GFX_RUNTIME_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/*.c)
add_library(gfx_runtime STATIC ${GFX_RUNTIME_SRC})
target_include_directories(gfx_runtime PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
target_compile_options(gfx_runtime PRIVATE ${GFX_WARN})
# Start-up: gfxlab itself links the image, font and line-editing libraries
# statically, so the dynamic loader maps only libc and libm; as shared
# libraries (14 with their dependencies) they took about half of an empty
# run's time (bench/lang). The archives come with the same Debian -dev
# packages. The runtime's own interface keeps the shared libraries (for
# libgfxbgi.so, gfxcc and the installed package); for gfxlab the archives
# come first on the link line and it links with --as-needed, so the shared
# copies are left out.
# A build for /usr is a distribution's package: it links the shared
# libraries, as Debian's policy asks (lintian's embedded-library error), and
# its package depends on them by name.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(GFX_STATIC_DEPS_DEFAULT OFF)
else()
  set(GFX_STATIC_DEPS_DEFAULT ON)
endif()
option(GFX_STATIC_DEPS "Link gfxlab with libpng, zlib, giflib, libjpeg, FreeType, libdeflate, libedit statically" ${GFX_STATIC_DEPS_DEFAULT})
set(GFX_STATIC_RUNTIME_LIBS "")
set(GFX_STATIC_EDIT_LIBS "")
if(GFX_STATIC_DEPS)
  foreach(lib freetype png16 brotlidec brotlicommon z gif jpeg deflate edit tinfo bsd md)
    find_library(GFX_A_${lib} NAMES lib${lib}.a)
  endforeach()
  if(GFX_A_freetype AND GFX_A_png16 AND GFX_A_brotlidec AND GFX_A_brotlicommon AND GFX_A_z AND
     GFX_A_gif AND GFX_A_jpeg AND GFX_A_deflate)
    set(GFX_STATIC_RUNTIME_LIBS ${GFX_A_freetype} ${GFX_A_png16} ${GFX_A_brotlidec}
        ${GFX_A_brotlicommon} ${GFX_A_z} ${GFX_A_gif} ${GFX_A_jpeg} ${GFX_A_deflate})
  endif()
  if(GFX_A_edit AND GFX_A_tinfo AND GFX_A_bsd AND GFX_A_md)
    set(GFX_STATIC_EDIT_LIBS ${GFX_A_edit} ${GFX_A_tinfo} ${GFX_A_bsd} ${GFX_A_md})
  endif()
endif()
target_include_directories(gfx_runtime PRIVATE ${DEFLATE_INCLUDE_DIR})
# a target that sets GFX_LINK_STATIC (gfxlab) gets the archives first
add_library(gfx_static_deps INTERFACE)
target_link_libraries(gfx_static_deps INTERFACE ${GFX_STATIC_RUNTIME_LIBS})
target_link_libraries(gfx_runtime PUBLIC
  "$<$<BOOL:$<TARGET_PROPERTY:GFX_LINK_STATIC>>:gfx_static_deps>"
  PNG::PNG ZLIB::ZLIB GIF::GIF JPEG::JPEG Freetype::Freetype ${DEFLATE_LIBRARY} m)
# Where the text builtins find DejaVu (Debian: fonts-dejavu-core); elsewhere
# fontconfig says where DejaVuSans.ttf is.
set(GFX_FONT_DIR_DEFAULT /usr/share/fonts/truetype/dejavu)
if(NOT EXISTS ${GFX_FONT_DIR_DEFAULT}/DejaVuSans.ttf)
  find_program(GFX_FC_MATCH fc-match)
  if(GFX_FC_MATCH)
    execute_process(COMMAND ${GFX_FC_MATCH} -f "%{file}" "DejaVu Sans:style=Book"
                    OUTPUT_VARIABLE fc_file ERROR_QUIET)
    if(fc_file MATCHES "/DejaVuSans\\.ttf$")
      get_filename_component(GFX_FONT_DIR_DEFAULT ${fc_file} DIRECTORY)
    endif()
  endif()
endif()
set(GFX_FONT_DIR ${GFX_FONT_DIR_DEFAULT} CACHE PATH "Folder of the DejaVu TrueType fonts")
target_compile_definitions(gfx_runtime PRIVATE GFX_DEFAULT_FONT_DIR="${GFX_FONT_DIR}")
include(${CMAKE_SOURCE_DIR}/runtime/bgi/stroke_fonts.cmake)

# ---- grammar/: scanner, parser, AST ----
BISON_TARGET(GfxParser ${CMAKE_SOURCE_DIR}/grammar/parser.y ${CMAKE_BINARY_DIR}/parser.c
             DEFINES_FILE ${CMAKE_BINARY_DIR}/parser.h
             COMPILE_FLAGS "-Wall -Wcounterexamples")
FLEX_TARGET(GfxLexer ${CMAKE_SOURCE_DIR}/grammar/lexer.l ${CMAKE_BINARY_DIR}/lexer.c
            DEFINES_FILE ${CMAKE_BINARY_DIR}/lexer.h)
ADD_FLEX_BISON_DEPENDENCY(GfxLexer GfxParser)
add_library(gfx_generated OBJECT ${BISON_GfxParser_OUTPUTS} ${FLEX_GfxLexer_OUTPUTS})
target_include_directories(gfx_generated PUBLIC ${CMAKE_SOURCE_DIR}/grammar ${CMAKE_BINARY_DIR})
target_compile_options(gfx_generated PRIVATE -Wno-unused-function)
file(GLOB GFX_GRAMMAR_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/grammar/*.c)
add_library(gfx_grammar STATIC ${GFX_GRAMMAR_SRC} $<TARGET_OBJECTS:gfx_generated>)
target_include_directories(gfx_grammar PUBLIC ${CMAKE_SOURCE_DIR}/grammar ${CMAKE_BINARY_DIR})
target_compile_options(gfx_grammar PRIVATE ${GFX_WARN})

# ---- interp/: values, evaluator, builtins, CLI ----
file(GLOB_RECURSE GFX_INTERP_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/interp/*.c)
list(REMOVE_ITEM GFX_INTERP_SRC ${CMAKE_SOURCE_DIR}/interp/main.c)
# help() quotes the reference: the pages are compiled in (interp/help.h).
file(GLOB GFX_HELP_DOCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/language.md
     ${CMAKE_SOURCE_DIR}/docs/repl.md ${CMAKE_SOURCE_DIR}/docs/lang/*.md)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/help_docs.c
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/help_docs.c
          "-DFILES=${GFX_HELP_DOCS}" -P ${CMAKE_SOURCE_DIR}/tools/embed-docs.cmake
  DEPENDS ${GFX_HELP_DOCS} ${CMAKE_SOURCE_DIR}/tools/embed-docs.cmake VERBATIM)
add_library(gfx_interp STATIC ${GFX_INTERP_SRC} ${CMAKE_BINARY_DIR}/help_docs.c)
target_include_directories(gfx_interp PUBLIC ${CMAKE_SOURCE_DIR}/interp)
target_compile_options(gfx_interp PRIVATE ${GFX_WARN})
# Values are 16-byte structs returned in two registers; GCC's basic-block
# vectorizer packs them into one SSE register and back on every return,
# which costs the evaluator about a tenth of its time (bench/lang).
include(CheckCCompilerFlag)
check_c_compiler_flag(-fno-tree-slp-vectorize GFX_HAVE_NO_SLP)
if(GFX_HAVE_NO_SLP)
  target_compile_options(gfx_interp PRIVATE -fno-tree-slp-vectorize)
endif()
target_compile_definitions(gfx_interp PRIVATE GFX_VERSION="${PROJECT_VERSION}")
# The sample images every script may load by name (load("coffee.png")):
# in a build tree the source tree's copy (found through gfxlab-source-tree),
# else the data folder relative to the installed gfxlab, else where it was
# to be installed; $GFX_SAMPLES overrides them (interp_samples_dir).
file(RELATIVE_PATH GFX_SAMPLES_REL ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/gfxlab/samples)
target_compile_definitions(gfx_interp PRIVATE
  GFX_SAMPLES_REL="${GFX_SAMPLES_REL}"
  GFX_SAMPLES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gfxlab/samples")
target_link_libraries(gfx_interp PUBLIC gfx_grammar gfx_runtime Threads::Threads)
if(EDIT_LIBRARY AND EDIT_INCLUDE_DIR)
  target_compile_definitions(gfx_interp PRIVATE GFX_HAVE_EDITLINE=1)
  target_include_directories(gfx_interp PRIVATE ${EDIT_INCLUDE_DIR})
  if(GFX_STATIC_EDIT_LIBS)
    target_link_libraries(gfx_interp PUBLIC ${GFX_STATIC_EDIT_LIBS})
  else()
    target_link_libraries(gfx_interp PUBLIC ${EDIT_LIBRARY})
  endif()
endif()
if(SDL2_FOUND)
  # opened with dlopen when a window is asked for (interp/window.c): only its headers here
  target_compile_definitions(gfx_interp PRIVATE GFX_HAVE_SDL2=1 GFX_SDL2_SONAME="libSDL2-2.0.so.0")
  target_include_directories(gfx_interp PRIVATE
                             $<TARGET_PROPERTY:SDL2::SDL2,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(gfx_interp PUBLIC ${CMAKE_DL_LIBS})
  message(STATUS "SDL2 found: gfxlab --window is available")
else()
  message(STATUS "SDL2 not found (Debian: libsdl2-dev): gfxlab is built without --window")
endif()

add_executable(gfxlab ${CMAKE_SOURCE_DIR}/interp/main.c)
target_compile_options(gfxlab PRIVATE ${GFX_WARN})
target_link_libraries(gfxlab PRIVATE gfx_interp)
if(GFX_STATIC_RUNTIME_LIBS)
  set_property(TARGET gfxlab PROPERTY GFX_LINK_STATIC ON)
  target_link_options(gfxlab PRIVATE -Wl,--as-needed)
endif()
# Start-up: relative relocations packed (DT_RELR, glibc 2.36 and binutils
# 2.38 on): the loader reads a few hundred bytes for them instead of
# 150 KB, and the program stays position-independent.
include(CheckCSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -Wl,-z,pack-relative-relocs)
check_c_source_compiles("int main(void) { return 0; }" GFX_HAVE_RELR)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(GFX_HAVE_RELR)
  target_link_options(gfxlab PRIVATE -Wl,-z,pack-relative-relocs)
endif()

if(GFX_FUZZ)
  add_executable(fuzz_script ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_script.c)
  target_link_libraries(fuzz_script PRIVATE gfx_interp)
  target_link_options(fuzz_script PRIVATE -fsanitize=fuzzer)
  # the runtime's loaders: one target per format, then OBJ meshes, fonts and the comparison
  foreach(fmt PNG GIF JPEG)
    string(TOLOWER ${fmt} lower)
    add_executable(fuzz_${lower} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_image.c)
    target_compile_definitions(fuzz_${lower} PRIVATE FUZZ_FORMAT=IMG_FORMAT_${fmt})
    list(APPEND GFX_FUZZ_RT fuzz_${lower})
  endforeach()
  foreach(name obj font compare)
    add_executable(fuzz_${name} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_${name}.c)
    list(APPEND GFX_FUZZ_RT fuzz_${name})
  endforeach()
  foreach(t ${GFX_FUZZ_RT})
    target_compile_options(${t} PRIVATE ${GFX_WARN})
    target_link_libraries(${t} PRIVATE gfx_runtime)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- tests ----
enable_testing()
if(EMSCRIPTEN) # the browser build (web/tools/build.sh): the playground's module only
  add_subdirectory(web)
  return()
endif()
add_subdirectory(tests)
add_subdirectory(bgi)
add_subdirectory(web playground) # the playground's browser test

# ---- install rules, man pages, completion and the Debian package ----
include(${CMAKE_SOURCE_DIR}/cmake/install.cmake)
