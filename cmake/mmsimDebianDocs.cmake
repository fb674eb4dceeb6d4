# The files Debian Policy wants in every package's /usr/share/doc/<package>/ (12.5, 12.7):
#   copyright             packaging/debian/copyright, machine-readable (DEP-5)
#   changelog.Debian.gz   packaging/debian/changelog, gzip -9n
# for both packages: share/doc/mmsim (component Runtime) and share/doc/mmsim-dev
# (Development). A plain `cmake --install` gets them too: the licence belongs beside any copy.
# Sets, from the changelog's last entry, for mmsimPackage.cmake and mmsimManPages.cmake:
#   MMSIM_DEBIAN_REVISION   the Debian revision (1 in 0.1.0-1)
#   MMSIM_DEBIAN_TIMESTAMP  its date in seconds since 1970 (empty without dpkg-parsechangelog)
set(mmsim_debian_dir ${CMAKE_CURRENT_SOURCE_DIR}/packaging/debian)
set(mmsim_changelog ${mmsim_debian_dir}/changelog)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${mmsim_changelog})

# The package's version is the changelog's (Debian's rule); its upstream part must be the
# project's, so that a release that forgets its changelog entry fails here, not in lintian.
file(STRINGS ${mmsim_changelog} mmsim_changelog_head LIMIT_COUNT 1)
if(NOT mmsim_changelog_head MATCHES "^mmsim \\(([^)-]+)-([^)]+)\\) ")
  message(FATAL_ERROR "${mmsim_changelog}:1: expected 'mmsim (UPSTREAM-REVISION) "
    "DISTRIBUTION; urgency=...', found '${mmsim_changelog_head}'")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "${mmsim_changelog}:1: the last entry is for version ${CMAKE_MATCH_1}, "
    "the project is ${PROJECT_VERSION} (CMakeLists.txt): add an entry "
    "'mmsim (${PROJECT_VERSION}-1) ...' (dch -v ${PROJECT_VERSION}-1)")
endif()
set(MMSIM_DEBIAN_REVISION ${CMAKE_MATCH_2})

set(MMSIM_DEBIAN_TIMESTAMP)
find_program(MMSIM_DPKG_PARSECHANGELOG dpkg-parsechangelog)
mark_as_advanced(MMSIM_DPKG_PARSECHANGELOG)
if(MMSIM_DPKG_PARSECHANGELOG)
  execute_process(COMMAND ${MMSIM_DPKG_PARSECHANGELOG} -l ${mmsim_changelog} -S Timestamp
                  OUTPUT_VARIABLE MMSIM_DEBIAN_TIMESTAMP OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE mmsim_parse_rc ERROR_VARIABLE mmsim_parse_err)
  if(NOT mmsim_parse_rc EQUAL 0)
    message(FATAL_ERROR "${mmsim_changelog}: dpkg-parsechangelog failed: ${mmsim_parse_err}")
  endif()
endif()

# -n: no file name or time stamp in the archive (lintian: package-contains-timestamped-gzip).
find_program(MMSIM_GZIP gzip REQUIRED)
set(mmsim_changelog_gz ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz)
add_custom_command(
  OUTPUT ${mmsim_changelog_gz}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/packaging
  COMMAND sh -c "${MMSIM_GZIP} -9nc \"$1\" > \"$2\"" gzip ${mmsim_changelog} ${mmsim_changelog_gz}
  DEPENDS ${mmsim_changelog}
  COMMENT "changelog.Debian.gz (gzip -9n)"
  VERBATIM)
add_custom_target(mmsim_changelog ALL DEPENDS ${mmsim_changelog_gz})

foreach(mmsim_doc_component Runtime Development)
  if(mmsim_doc_component STREQUAL Runtime)
    set(mmsim_doc_dir ${CMAKE_INSTALL_DOCDIR})
  else()
    set(mmsim_doc_dir ${CMAKE_INSTALL_DATAROOTDIR}/doc/mmsim-dev)
  endif()
  install(FILES ${mmsim_debian_dir}/copyright ${mmsim_changelog_gz}
          DESTINATION ${mmsim_doc_dir} COMPONENT ${mmsim_doc_component})
endforeach()
