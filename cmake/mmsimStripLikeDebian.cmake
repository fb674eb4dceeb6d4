# Run at install time (install(SCRIPT), mmsimInstall.cmake) after the files it names are in
# place: with `cmake --install --strip` or for the DEBs (CPACK_STRIP_FILES), strips as
# Debian's dh_strip does what CMake's own strip leaves (lintian: binary-has-unneeded-section,
# static-library-has-unneeded-sections): the .comment and .note sections of the programs,
# and the debugging symbols and those sections of the static libraries, deterministically.
#   MMSIM_STRIP                  the strip program
#   MMSIM_STRIP_PROGRAMS         programs, relative to the prefix
#   MMSIM_STRIP_ARCHIVES         static libraries, relative to the prefix
if(NOT CMAKE_INSTALL_DO_STRIP OR NOT MMSIM_STRIP)
  return()
endif()
string(REGEX REPLACE "/+$" "" mmsim_prefix "${CMAKE_INSTALL_PREFIX}")
set(mmsim_sections --remove-section=.comment --remove-section=.note)
foreach(kind PROGRAMS ARCHIVES)
  foreach(file IN LISTS MMSIM_STRIP_${kind})
    set(path "$ENV{DESTDIR}${mmsim_prefix}/${file}")
    if(NOT EXISTS "${path}")
      continue()  # not in this component
    endif()
    if(kind STREQUAL ARCHIVES)
      set(flags --strip-debug --enable-deterministic-archives ${mmsim_sections})
    else()
      set(flags ${mmsim_sections})
    endif()
    execute_process(COMMAND ${MMSIM_STRIP} ${flags} "${path}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${MMSIM_STRIP} ${flags} ${path} failed (exit ${rc})")
    endif()
  endforeach()
endforeach()
