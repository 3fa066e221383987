# graphics.h: Borland's BGI API (graphics.h, conio.h/dos.h shims) over
# runtime/bgi, so Turbo C lab programs compile and render headless.
# Enabled from the top-level CMakeLists.txt with add_subdirectory(bgi).

add_library(gfxbgi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/graphics.c)
target_include_directories(gfxbgi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gfxbgi PRIVATE ${GFX_WARN})
target_link_libraries(gfxbgi PUBLIC gfx_runtime)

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
