# Unit tests of runtime/ (link only the runtime: it must stand alone) and of
# grammar/ and interp/; language tests as scripts with // expect: lines.

file(GLOB GFX_RT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/rt_*.c)
foreach(src ${GFX_RT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${GFX_WARN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(${name} PRIVATE gfx_runtime)
  # each test runs in its own directory, so files it writes (and looks for)
  # never meet another test's running in parallel
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/unit-cwd/${name})
  add_test(NAME unit/${name} COMMAND ${name})
  set_tests_properties(unit/${name} PROPERTIES
    ENVIRONMENT "GFX_DATA=${CMAKE_SOURCE_DIR}/examples/data;GFX_TESTS=${CMAKE_CURRENT_SOURCE_DIR}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/unit-cwd/${name})
endforeach()

file(GLOB GFX_IN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/in_*.c)
foreach(src ${GFX_IN_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${GFX_WARN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(${name} PRIVATE gfx_interp)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/unit-cwd/${name})
  add_test(NAME unit/${name} COMMAND ${name})
  set_tests_properties(unit/${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/unit-cwd/${name})
endforeach()

# Language tests: every tests/lang/**/*.gfx is one ctest test.
add_executable(lang_runner ${CMAKE_CURRENT_SOURCE_DIR}/lang_runner.c)
target_compile_options(lang_runner PRIVATE ${GFX_WARN})
file(GLOB_RECURSE GFX_LANG_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lang/*.gfx)
# Each test directory gets its own output directory: names repeat across
# directories (values/lists.gfx, stdlib/lists.gfx), and tests run in parallel.
foreach(script ${GFX_LANG_TESTS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR}/lang ${script})
  get_filename_component(reldir ${rel} DIRECTORY)
  set(outdir ${CMAKE_CURRENT_BINARY_DIR}/lang-out/${reldir})
  file(MAKE_DIRECTORY ${outdir})
  add_test(NAME lang/${rel} COMMAND lang_runner $<TARGET_FILE:gfxlab> ${script} ${outdir})
endforeach()

# Shell-level tests (CLI behaviour, examples, golden images).
file(GLOB GFX_SH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(FILTER GFX_SH_TESTS EXCLUDE REGEX "/lib\\.sh$")
foreach(script ${GFX_SH_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli/${name} COMMAND sh ${script} $<TARGET_FILE:gfxlab> ${CMAKE_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/cli-out/${name})
endforeach()

# Hostile files loaded through the builtins (tests/malformed): the small ones
# are committed, the big ones written at test time by gen_malformed.
add_executable(gen_malformed ${CMAKE_CURRENT_SOURCE_DIR}/malformed/gen_malformed.c)
target_compile_options(gen_malformed PRIVATE ${GFX_WARN})
target_link_libraries(gen_malformed PRIVATE GIF::GIF JPEG::JPEG ZLIB::ZLIB)
add_test(NAME malformed/files
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/malformed/malformed.sh $<TARGET_FILE:gfxlab>
                 $<TARGET_FILE:gen_malformed> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/malformed-out)

# Installed like real software: the install tree on its own, the manual
# pages, the bash completion (tests/install/*.sh BUILD SRC OUT).
file(GLOB GFX_INSTALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/install/*.sh)
foreach(script ${GFX_INSTALL_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME install/${name} COMMAND bash ${script} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/install-out/${name})
endforeach()
