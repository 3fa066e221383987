# Install rules: what `cmake --install build [--prefix P]` puts where (the
# GNUInstallDirs layout), the manual pages and the bash completion made at
# build time, and the Debian package (cmake/package.cmake). Installed files
# never name the source or build tree: the programs find their files
# relative to their own folder (runtime/core/where.h).
include(CMakePackageConfigHelpers)

# What is installed never names the source or build tree: __FILE__ and the
# debug information of its code say interp/eval.c, not the checkout's
# absolute path (the tests, which are not installed, keep theirs).
foreach(target gfx_runtime gfx_generated gfx_grammar gfx_interp gfxlab gfxbgi gfxcc)
  target_compile_options(${target} PRIVATE -ffile-prefix-map=${CMAKE_SOURCE_DIR}/=
                         -ffile-prefix-map=${CMAKE_BINARY_DIR}/=)
endforeach()

set(GFX_DATA_DEST ${CMAKE_INSTALL_DATADIR}/gfxlab)
set(GFX_CMAKE_DEST ${CMAKE_INSTALL_LIBDIR}/cmake/gfxlab)

# ---- programs, the C library, its headers ----
install(TARGETS gfxlab gfxcc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS gfxbgi_shared gfxbgi_static EXPORT gfxlabTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gfxlab)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/bgi/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gfxlab)

# find_package(gfxlab): gfxlab::gfxbgi (shared) and gfxlab::gfxbgi_static.
install(EXPORT gfxlabTargets NAMESPACE gfxlab:: DESTINATION ${GFX_CMAKE_DEST})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/gfxlabConfig.cmake.in
  ${CMAKE_BINARY_DIR}/pkg/gfxlabConfig.cmake INSTALL_DESTINATION ${GFX_CMAKE_DEST}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pkg/gfxlabConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/pkg/gfxlabConfig.cmake
        ${CMAKE_BINARY_DIR}/pkg/gfxlabConfigVersion.cmake DESTINATION ${GFX_CMAKE_DEST})

# pkg-config: the prefix is found from the .pc file's own folder.
set(GFX_PC_DEST ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH GFX_PC_TO_PREFIX ${CMAKE_INSTALL_PREFIX}/${GFX_PC_DEST}
     ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" GFX_PC_TO_PREFIX "${GFX_PC_TO_PREFIX}")
gfx_runtime_link_names(GFX_BGI_LINK_NAMES)
list(JOIN GFX_BGI_LINK_NAMES " " GFX_PC_PRIVATE)
configure_file(${CMAKE_SOURCE_DIR}/cmake/gfxlab.pc.in ${CMAKE_BINARY_DIR}/pkg/gfxlab.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/pkg/gfxlab.pc DESTINATION ${GFX_PC_DEST})

# ---- the sample images, the examples, the documentation ----
install(FILES ${CMAKE_SOURCE_DIR}/examples/data/coffee.png
        ${CMAKE_SOURCE_DIR}/examples/data/astronaut.png
        ${CMAKE_SOURCE_DIR}/examples/data/README.md
        DESTINATION ${GFX_DATA_DEST}/samples)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${GFX_DATA_DEST}/examples
        PATTERN data EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        PATTERN man EXCLUDE)

# ---- manual pages and bash completion, from the programs' own tables ----
add_executable(gfxman ${CMAKE_SOURCE_DIR}/tools/gfxman.c)
target_compile_options(gfxman PRIVATE ${GFX_WARN})
string(TIMESTAMP GFX_MAN_DATE "%Y-%m-%d" UTC) # SOURCE_DATE_EPOCH when set
set(GFX_MAN_SAMPLES ${CMAKE_INSTALL_FULL_DATADIR}/gfxlab/samples)
set(GFX_MAN_EXAMPLES ${CMAKE_INSTALL_FULL_DATADIR}/gfxlab/examples)
set(GFX_MAN_DOCS ${CMAKE_INSTALL_FULL_DOCDIR})
set(GFX_MAN_INCLUDE ${CMAKE_INSTALL_FULL_INCLUDEDIR}/gfxlab)
set(GFX_MAN_LIB ${CMAKE_INSTALL_FULL_LIBDIR}/libgfxbgi.a)
find_program(GFX_GZIP gzip REQUIRED)
set(GFX_MAN_PAGES "")
foreach(page gfxlab gfxcc)
  configure_file(${CMAKE_SOURCE_DIR}/docs/man/${page}.1.in ${CMAKE_BINARY_DIR}/man/${page}.1.in
                 @ONLY)
  set(extra "")
  if(page STREQUAL "gfxlab")
    set(extra builtins)
  endif()
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/man/${page}.1 ${CMAKE_BINARY_DIR}/man/${page}.1.gz
    COMMAND gfxman man ${CMAKE_BINARY_DIR}/man/${page}.1.in ${CMAKE_BINARY_DIR}/man/${page}.1
            $<TARGET_FILE:${page}> ${extra}
    COMMAND ${GFX_GZIP} -9 -n -f -k ${CMAKE_BINARY_DIR}/man/${page}.1
    DEPENDS gfxman ${page} ${CMAKE_BINARY_DIR}/man/${page}.1.in
    COMMENT "Manual page ${page}(1)" VERBATIM)
  list(APPEND GFX_MAN_PAGES ${CMAKE_BINARY_DIR}/man/${page}.1.gz)
endforeach()
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/completion/gfxlab
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/completion
  COMMAND gfxman bash ${CMAKE_SOURCE_DIR}/tools/completion/gfxlab.bash.in
          ${CMAKE_BINARY_DIR}/completion/gfxlab $<TARGET_FILE:gfxlab> $<TARGET_FILE:gfxcc>
  DEPENDS gfxman gfxlab gfxcc ${CMAKE_SOURCE_DIR}/tools/completion/gfxlab.bash.in
  COMMENT "bash completion" VERBATIM)
add_custom_target(gfx_man_and_completion ALL
                  DEPENDS ${GFX_MAN_PAGES} ${CMAKE_BINARY_DIR}/completion/gfxlab)
install(FILES ${GFX_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${CMAKE_BINARY_DIR}/completion/gfxlab
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${CMAKE_BINARY_DIR}/completion/gfxlab
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME gfxcc)

include(${CMAKE_SOURCE_DIR}/cmake/package.cmake)
