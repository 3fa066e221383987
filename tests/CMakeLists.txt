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

# The allocation-failure sweep (oom/sweep.sh): allocation N of a run fails,
# for N = 1, 2, ...; every run must end in a clean "out of memory" error (no
# crash; no leak under LeakSanitizer). The focused scripts in oom/ get every
# allocation up to 400 and sparser ones after; every example the first 32
# and sparser ones to the end, except the heaviest, which run for minutes in
# a sanitizer build: only their first 64 allocations. lab11 and lab12 are
# left out: each of their runs decodes the 512x512 photo first (seconds in a
# sanitizer build, times every allocation swept); oom/image.gfx and
# oom/web.gfx load, filter and save images.
file(GLOB GFX_OOM_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oom/*.gfx)
foreach(script ${GFX_OOM_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME oom/${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/oom/sweep.sh
           $<TARGET_FILE:gfxlab> ${script} ${CMAKE_CURRENT_BINARY_DIR}/oom-out/${name} 400)
endforeach()
file(GLOB GFX_OOM_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.gfx)
set(GFX_OOM_HEAVY lab10_enhance lab13_layers_filters lab14_effects_modes anim_tween
    anim_greeting_card anim_screensaver)
list(FILTER GFX_OOM_EXAMPLES EXCLUDE REGEX "/lab1[12]_[a-z_]*\\.gfx$")
foreach(script ${GFX_OOM_EXAMPLES})
  get_filename_component(name ${script} NAME_WE)
  set(cap 0)
  if(name IN_LIST GFX_OOM_HEAVY)
    set(cap 64)
  endif()
  add_test(NAME oom/examples/${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/oom/sweep.sh
           $<TARGET_FILE:gfxlab> ${script} ${CMAKE_CURRENT_BINARY_DIR}/oom-out/example-${name} 32 ${cap})
endforeach()

# Installed like real software: the install tree on its own, the manual
# pages, the bash completion (tests/install/*.sh BUILD SRC OUT).
file(GLOB GFX_INSTALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/install/*.sh)
foreach(script ${GFX_INSTALL_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME install/${name} COMMAND bash ${script} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
           ${CMAKE_CURRENT_BINARY_DIR}/install-out/${name})
endforeach()
