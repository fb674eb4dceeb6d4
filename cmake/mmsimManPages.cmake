# Man pages of mmsim and its subcommands, generated from their --help by Debian's help2man
# (mmsimHelp2Man.cmake) after each link of mmsim, installed gzip'ed in share/man/man1
# (component Runtime). Debian Policy wants a page for every program in /usr/bin; lintian
# reports binary-without-manpage otherwise. Without help2man (tools/setup.sh installs it) the
# install has no pages, and the install test, which checks the DEB for them, fails.
find_program(MMSIM_HELP2MAN help2man)
find_program(MMSIM_GZIP gzip)
mark_as_advanced(MMSIM_HELP2MAN MMSIM_GZIP)
if(NOT MMSIM_HELP2MAN OR NOT MMSIM_GZIP)
  message(STATUS "help2man or gzip not found: no man pages (tools/setup.sh installs help2man)")
  return()
endif()

set(mmsim_man_dir ${CMAKE_BINARY_DIR}/man)
# The pages carry the date of the Debian changelog's last entry (mmsimDebianDocs.cmake), not
# the day of the build.
set(mmsim_man_epoch)
if(MMSIM_DEBIAN_TIMESTAMP)
  set(mmsim_man_epoch -DSOURCE_DATE_EPOCH=${MMSIM_DEBIAN_TIMESTAMP})
endif()
add_custom_command(
  OUTPUT ${mmsim_man_dir}/stamp
  COMMAND ${CMAKE_COMMAND} -DMMSIM_EXE=$<TARGET_FILE:mmsim> -DMMSIM_VERSION=${PROJECT_VERSION}
          -DHELP2MAN=${MMSIM_HELP2MAN} -DGZIP=${MMSIM_GZIP} -DOUT_DIR=${mmsim_man_dir}
          ${mmsim_man_epoch} -P ${CMAKE_CURRENT_LIST_DIR}/mmsimHelp2Man.cmake
  DEPENDS mmsim ${CMAKE_CURRENT_LIST_DIR}/mmsimHelp2Man.cmake
  COMMENT "Man pages from mmsim --help (help2man)"
  VERBATIM)
add_custom_target(mmsim_man ALL DEPENDS ${mmsim_man_dir}/stamp)
install(DIRECTORY ${mmsim_man_dir}/man1 DESTINATION ${CMAKE_INSTALL_MANDIR} COMPONENT Runtime)
