# gfx_runtime_link_names(OUT): the libraries gfx_runtime links, as linker
# arguments that need only the libraries' run-time packages: a shared
# library by its SONAME (-l:libpng16.so.16, which libpng16-16 installs; the
# -dev package's libpng.so is only a link to it), a plain name as -lNAME, a
# static archive by its path. For gfxcc, gfxlab.pc and the CMake package,
# which link the static libgfxbgi.a into a program.

# The linker argument for one library file.
function(gfx_lib_link_name path out)
  get_filename_component(real ${path} REALPATH)
  set(arg ${real})
  if(real MATCHES "\\.so(\\.[0-9.]+)?$" AND CMAKE_OBJDUMP)
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${real} OUTPUT_VARIABLE dump
                    ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0 AND dump MATCHES "SONAME +([^ \n]+)")
      set(arg "-l:${CMAKE_MATCH_1}")
    endif()
  endif()
  set(${out} ${arg} PARENT_SCOPE)
endfunction()

# The file of an imported target (whichever configuration it has).
function(gfx_imported_file target out)
  set(file "")
  foreach(prop IMPORTED_LOCATION IMPORTED_LOCATION_RELEASE IMPORTED_LOCATION_RELWITHDEBINFO
               IMPORTED_LOCATION_NOCONFIG IMPORTED_LOCATION_DEBUG)
    get_target_property(file ${target} ${prop})
    if(file)
      break()
    endif()
  endforeach()
  set(${out} ${file} PARENT_SCOPE)
endfunction()

# Append the link names of the items (targets, paths, names) to the list
# named by acc, depth first, each once.
function(gfx_collect_link_names items acc)
  set(names ${${acc}})
  foreach(item ${items})
    if(item MATCHES "^\\$<" OR item MATCHES "^-")
      continue()
    elseif(TARGET ${item})
      get_target_property(type ${item} TYPE)
      if(type STREQUAL "INTERFACE_LIBRARY")
        set(file "")
      else()
        gfx_imported_file(${item} file)
      endif()
      if(file)
        gfx_lib_link_name(${file} name)
        list(APPEND names ${name})
      endif()
      get_target_property(deps ${item} INTERFACE_LINK_LIBRARIES)
      if(deps)
        gfx_collect_link_names("${deps}" names)
      endif()
    elseif(IS_ABSOLUTE ${item})
      gfx_lib_link_name(${item} name)
      list(APPEND names ${name})
    else()
      list(APPEND names -l${item})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES names)
  set(${acc} ${names} PARENT_SCOPE)
endfunction()

function(gfx_runtime_link_names out)
  get_target_property(libs gfx_runtime LINK_LIBRARIES)
  set(names "")
  gfx_collect_link_names("${libs}" names)
  # libm last: the other libraries use it
  list(REMOVE_ITEM names -lm)
  list(APPEND names -lm)
  set(${out} ${names} PARENT_SCOPE)
endfunction()
