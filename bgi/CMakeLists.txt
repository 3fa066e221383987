# bgi/: Borland's graphics.h for Turbo C programs (the gfxbgi library with
# its conio.h, dos.h, ... in include/) and gfxcc, which compiles such a
# program unchanged and runs it (docs/turboc.md).
# Enabled from the top-level CMakeLists.txt with add_subdirectory(bgi).

set(GFX_BGI_SRC graphics.c tc_session.c tc_console.c tc_keys.c tc_conio.c tc_stdlib.c tc_main.c)
list(TRANSFORM GFX_BGI_SRC PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(gfxbgi STATIC ${GFX_BGI_SRC})
target_include_directories(gfxbgi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gfxbgi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gfxbgi PRIVATE ${GFX_WARN})
target_link_libraries(gfxbgi PUBLIC gfx_runtime)

# The installed library, from the same objects: libgfxbgi.a with the runtime
# in it (one archive to link) and libgfxbgi.so, which hides the runtime's
# symbols and shows only the C API. Both are position-independent.
set_target_properties(gfx_runtime gfxbgi PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(gfx_runtime PRIVATE -fno-semantic-interposition)
target_compile_options(gfxbgi PRIVATE -fno-semantic-interposition)
add_library(gfxbgi_static STATIC $<TARGET_OBJECTS:gfxbgi> $<TARGET_OBJECTS:gfx_runtime>)
add_library(gfxbgi_shared SHARED $<TARGET_OBJECTS:gfxbgi>)
target_link_libraries(gfxbgi_shared PRIVATE gfx_runtime)
target_link_options(gfxbgi_shared PRIVATE -Wl,--exclude-libs,ALL)
# every symbol resolved at link time, except in sanitized builds: clang
# leaves the sanitizer runtime to the program that loads the library
if(NOT GFX_SANITIZE)
  target_link_options(gfxbgi_shared PRIVATE -Wl,--no-undefined)
endif()
foreach(lib gfxbgi_static gfxbgi_shared)
  set_target_properties(${lib} PROPERTIES OUTPUT_NAME gfxbgi
    ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endforeach()
set_target_properties(gfxbgi_shared PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME gfxbgi)
set_target_properties(gfxbgi_static PROPERTIES EXPORT_NAME gfxbgi_static)
foreach(lib gfxbgi_static gfxbgi_shared)
  target_include_directories(${lib} INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gfxlab>)
endforeach()

# The libraries the runtime links, by the names their run-time packages
# install (-l:libpng16.so.16, not the -dev package's libpng.so): what gfxcc,
# the pkg-config file and the CMake package link a static libgfxbgi.a with.
include(${CMAKE_SOURCE_DIR}/cmake/sonames.cmake)
gfx_runtime_link_names(GFX_BGI_LINK_NAMES)
target_link_libraries(gfxbgi_static INTERFACE ${GFX_BGI_LINK_NAMES})

# gfxcc finds its headers and library relative to its own folder: beside an
# installed gfxcc (wherever the tree is copied), or in the build tree
# through the file gfxlab-source-tree (runtime/core/where.h).
file(GLOB GFXCC_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gfxcc/*.c)
add_executable(gfxcc ${GFXCC_SRC})
set_target_properties(gfxcc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(gfxcc PRIVATE ${GFX_WARN})
target_include_directories(gfxcc PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
list(JOIN GFX_BGI_LINK_NAMES "|" GFXCC_LINK)
set(GFXCC_SAN "")
if(GFX_SANITIZE)
  set(GFXCC_SAN "-fsanitize=address,undefined")
endif()
file(RELATIVE_PATH GFXCC_REL_INCLUDE /root/${CMAKE_INSTALL_BINDIR}
     /root/${CMAKE_INSTALL_INCLUDEDIR}/gfxlab)
file(RELATIVE_PATH GFXCC_REL_LIB /root/${CMAKE_INSTALL_BINDIR}
     /root/${CMAKE_INSTALL_LIBDIR}/libgfxbgi.a)
target_compile_definitions(gfxcc PRIVATE
  GFXCC_VERSION="${PROJECT_VERSION}"
  GFXCC_REL_INCLUDE="${GFXCC_REL_INCLUDE}"
  GFXCC_REL_LIB="${GFXCC_REL_LIB}"
  GFXCC_LINK_LIBS="${GFXCC_LINK}"
  GFXCC_SAN_FLAGS="${GFXCC_SAN}"
  GFXCC_SANITIZED=$<BOOL:${GFX_SANITIZE}>)
# the sha256 of the report and the paths come from the runtime's core
target_link_libraries(gfxcc PRIVATE gfx_runtime)
add_dependencies(gfxcc gfxbgi_static)

# A Turbo C style lab program (see example_lab1.c).
add_executable(bgi_example_lab1 ${CMAKE_CURRENT_SOURCE_DIR}/example_lab1.c)
target_compile_options(bgi_example_lab1 PRIVATE ${GFX_WARN})
target_link_libraries(bgi_example_lab1 PRIVATE gfxbgi)

# Tests of the C API, and the example must run to completion.
add_executable(bgi_test_graphics ${CMAKE_CURRENT_SOURCE_DIR}/test_graphics.c)
target_compile_options(bgi_test_graphics PRIVATE ${GFX_WARN})
target_include_directories(bgi_test_graphics PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
target_link_libraries(bgi_test_graphics PRIVATE gfxbgi)
add_test(NAME bgi/graphics_h COMMAND bgi_test_graphics
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME bgi/example_lab1 COMMAND bgi_example_lab1
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bgi/example_lab1 PROPERTIES
                     ENVIRONMENT "GFX_BGI_OUT=${CMAKE_CURRENT_BINARY_DIR}/example_lab1.png")

# Turbo C lab programs (tests/turboc/programs): each compiled and run with
# gfxcc, its screens, frames and text checked by tc_runner against the
# expectations in its first comment.
add_executable(tc_runner ${CMAKE_SOURCE_DIR}/tests/turboc/tc_runner.c)
target_compile_options(tc_runner PRIVATE ${GFX_WARN})
target_include_directories(tc_runner PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
target_link_libraries(tc_runner PRIVATE gfx_runtime)
file(GLOB GFX_TC_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/turboc/programs/*)
foreach(program ${GFX_TC_PROGRAMS})
  get_filename_component(name ${program} NAME)
  add_test(NAME turboc/${name} COMMAND tc_runner $<TARGET_FILE:gfxcc> ${program}
           ${CMAKE_CURRENT_BINARY_DIR}/turboc-out/${name})
  set_tests_properties(turboc/${name} PROPERTIES ENVIRONMENT "GFX_GFXLAB=$<TARGET_FILE:gfxlab>")
endforeach()
