# Run by cpack before it builds the .deb (CPACK_PRE_BUILD_SCRIPTS): adds
# what Debian asks of every package to the staged tree: the copyright file
# (cmake/debian/copyright.in with LICENSE's text) and changelog.gz.
set(doc ${CPACK_TEMPORARY_INSTALL_DIRECTORY}/usr/${GFX_DEB_DOCDIR})
if(NOT IS_DIRECTORY ${doc})
  message(FATAL_ERROR "no ${doc} in the staged package")
endif()
file(STRINGS ${GFX_DEB_LICENSE} lines)
set(GFX_LICENSE_TEXT "")
foreach(line IN LISTS lines)
  if(line STREQUAL "")
    string(APPEND GFX_LICENSE_TEXT " .\n")
  else()
    string(APPEND GFX_LICENSE_TEXT " ${line}\n")
  endif()
endforeach()
string(REGEX REPLACE "\n$" "" GFX_LICENSE_TEXT "${GFX_LICENSE_TEXT}")
get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
configure_file(${here}/debian/copyright.in ${doc}/copyright @ONLY)
string(TIMESTAMP date "%a, %d %b %Y %H:%M:%S +0000" UTC)
file(WRITE ${doc}/changelog
  "gfxlab (${GFX_DEB_VERSION}) unstable; urgency=medium\n\n"
  "  * gfxlab ${GFX_DEB_VERSION}.\n\n"
  " -- ${GFX_DEB_MAINTAINER}  ${date}\n")
execute_process(COMMAND ${GFX_DEB_GZIP} -9 -n -f ${doc}/changelog RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip ${doc}/changelog failed")
endif()
