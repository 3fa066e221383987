# The Debian package: `cpack -G DEB` in the build tree (tools/deb.sh builds
# it with the /usr layout and checks it). dpkg-shlibdeps turns the
# libraries the programs and libgfxbgi.so link into their Debian packages
# (libpng16-16, libgif7, libjpeg62-turbo, libfreetype6, zlib1g, libedit2,
# ...), each with the version this build needs; the rest is named here.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gfxlab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the gfxlab authors")
set(GFX_DEB_MAINTAINER "gfxlab authors <gfxlab@users.noreply.example.org>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT ${GFX_DEB_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "graphics language for computer-graphics lab exercises")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"gfxlab runs scripts of a small graphics language made for the exercises
of a computer-graphics lab: BGI-style 2D drawing (the Turbo C graphics.h
calls), 2D and 3D transforms, cubes, cones and cylinders with hidden-surface
removal, image layers, masks, blend modes and filters, images for the web
and animated GIFs. Output is PNG and GIF. It has an interactive prompt,
limits and a sandbox for grading untrusted scripts, and JSON run reports.
.
gfxcc compiles Turbo C and Borland C++ graphics.h programs unchanged with
gcc or g++ and runs them headless: every screen becomes a PNG. The C
library behind it (libgfxbgi), its headers, a pkg-config file and a CMake
package are included.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # gfxlab_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libgfxbgi.so.0: a shlibs file (what a package built against it depends
# on) and the ldconfig trigger, instead of maintainer scripts calling it
set(GFX_DEB_CONTROL ${CMAKE_BINARY_DIR}/pkg/debian)
file(WRITE ${GFX_DEB_CONTROL}/shlibs
  "libgfxbgi ${PROJECT_VERSION_MAJOR} gfxlab (>= ${PROJECT_VERSION})\n")
file(WRITE ${GFX_DEB_CONTROL}/triggers "activate-noawait ldconfig\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${GFX_DEB_CONTROL}/shlibs ${GFX_DEB_CONTROL}/triggers)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The text builtins' fonts; gfxcc's compilers (g++ brings libc6-dev and
# libstdc++'s headers) and the isolation of its --sandbox.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gcc, g++, libc6-dev, bubblewrap")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# the copyright file and changelog Debian asks for, added to the staged tree
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_SOURCE_DIR}/cmake/deb-docs.cmake)
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_BINARY_DIR}/pkg/deb-vars.cmake)
file(WRITE ${CMAKE_BINARY_DIR}/pkg/deb-vars.cmake
  "set(GFX_DEB_DOCDIR \"${CMAKE_INSTALL_DOCDIR}\")\n"
  "set(GFX_DEB_LICENSE \"${CMAKE_SOURCE_DIR}/LICENSE\")\n"
  "set(GFX_DEB_GZIP \"${GFX_GZIP}\")\n"
  "set(GFX_DEB_VERSION \"${PROJECT_VERSION}\")\n"
  "set(GFX_DEB_MAINTAINER \"${GFX_DEB_MAINTAINER}\")\n")
include(CPack)
