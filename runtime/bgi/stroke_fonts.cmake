# The stroked BGI fonts' table (runtime/bgi/stroke_font.c): generated at build
# time from Debian's hershey-fonts-data by tools/hershey2c, never committed.
# Without the package every entry is NULL and the fonts use stand-ins.
set(GFX_HERSHEY_DIR /usr/share/hershey-fonts CACHE PATH "Hershey .jhf fonts (hershey-fonts-data)")
# TRIPLEX SMALL SANS_SERIF GOTHIC SCRIPT SIMPLEX TRIPLEX_SCR COMPLEX EUROPEAN BOLD
set(GFX_HERSHEY_FONTS rowmant futural futuram gothiceng scripts rowmans timesib timesr
    rowmand timesrb)
add_executable(hershey2c ${CMAKE_SOURCE_DIR}/tools/hershey2c.c)
target_compile_options(hershey2c PRIVATE ${GFX_WARN})
set(GFX_STROKE_DATA ${CMAKE_BINARY_DIR}/generated/bgi_stroke_data.c)
set(GFX_HERSHEY_FILES "")
foreach(f ${GFX_HERSHEY_FONTS})
  if(EXISTS ${GFX_HERSHEY_DIR}/${f}.jhf)
    list(APPEND GFX_HERSHEY_FILES ${GFX_HERSHEY_DIR}/${f}.jhf)
  endif()
endforeach()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${GFX_STROKE_DATA}
  COMMAND hershey2c ${GFX_STROKE_DATA} ${GFX_HERSHEY_DIR} ${GFX_HERSHEY_FONTS}
  DEPENDS hershey2c ${GFX_HERSHEY_FILES}
  COMMENT "Stroked BGI fonts from ${GFX_HERSHEY_DIR}")
target_sources(gfx_runtime PRIVATE ${GFX_STROKE_DATA})
