# web/: the browser playground (docs/playground.md).
#
# Under emscripten (web/tools/build.sh configures it with
# web/cmake/wasm-toolchain.cmake) this builds the module: gfxlab.js and
# gfxlab.wasm, the interpreter and runtime with gfx_web.c as the entry.
# In the native build it adds the test that drives the built site in
# headless Chromium (skipped when the browser, the npm packages or a current
# site are missing).

if(EMSCRIPTEN)
  add_executable(gfxlab_web ${CMAKE_CURRENT_SOURCE_DIR}/wasm/gfx_web.c
                            ${CMAKE_CURRENT_SOURCE_DIR}/wasm/memfile.c)
  target_compile_options(gfxlab_web PRIVATE ${GFX_WARN})
  target_link_libraries(gfxlab_web PRIVATE gfx_interp)
  set_target_properties(gfxlab_web PROPERTIES OUTPUT_NAME gfxlab
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/module)
  set(GFX_WEB_EXPORTS _malloc _free _gfx_web_main _gfx_web_open _gfx_web_error _gfx_web_width
      _gfx_web_height _gfx_web_frames _gfx_web_loop _gfx_web_delay _gfx_web_pixels
      _gfx_web_close _gfx_web_write_png _gfx_web_gif_open _gfx_web_gif_next _gfx_web_gif_error
      _gfx_web_gif_width _gfx_web_gif_height _gfx_web_gif_loop _gfx_web_gif_pixels
      _gfx_web_gif_delay _gfx_web_gif_close)
  list(JOIN GFX_WEB_EXPORTS "," GFX_WEB_EXPORTS)
  target_link_options(gfxlab_web PRIVATE
    -sMODULARIZE=1 -sEXPORT_NAME=createGfxlab -sENVIRONMENT=worker
    -sINVOKE_RUN=0 -sEXIT_RUNTIME=0 -sFORCE_FILESYSTEM=1
    # the CLI's default memory limit is 2 GiB of script data, beside the heap itself
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sMAXIMUM_MEMORY=4GB
    # the C stack the CLI's run thread has for the default depth limit
    -sTOTAL_STACK=32MB
    -sEXPORTED_FUNCTIONS=${GFX_WEB_EXPORTS}
    -sEXPORTED_RUNTIME_METHODS=FS,UTF8ToString,stringToUTF8,lengthBytesUTF8
    --js-library ${CMAKE_CURRENT_SOURCE_DIR}/wasm/library_posix.js)
  set_property(TARGET gfxlab_web APPEND PROPERTY LINK_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/wasm/library_posix.js)
  # hershey2c (the stroked fonts' table) runs under node at build time, on
  # the real file system
  set_property(TARGET hershey2c APPEND PROPERTY LINK_OPTIONS
               -sENVIRONMENT=node -sNODERAWFS=1 -sWASM_ASYNC_COMPILATION=0)
  return()
endif()

# The native build: the playground in headless Chromium against this gfxlab
# (web/tools/test.sh skips, exit 77, when the browser, the npm packages or a
# current site are missing).
add_test(NAME web/playground
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tools/test.sh $<TARGET_FILE:gfxlab>)
set_tests_properties(web/playground PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
