# Run by `cmake --install` and cpack (install(SCRIPT), mmsimPythonInstall.cmake): installs the
# Python module into the folder Debian's python3 reads for the prefix given now.
#   MMSIM_PYTHON_MODULE       the built module
#   MMSIM_PYTHON_VERSION      X.Y, the python3 it was built for
#   MMSIM_PYTHON_INSTALL_DIR  a folder under the prefix chosen at configure time, or empty
#   MMSIM_STRIP               strip, for `cmake --install --strip` and the DEB
string(REGEX REPLACE "/+$" "" mmsim_prefix "${CMAKE_INSTALL_PREFIX}")
if(MMSIM_PYTHON_INSTALL_DIR)
  set(mmsim_python_dir ${MMSIM_PYTHON_INSTALL_DIR})
elseif(mmsim_prefix STREQUAL "/usr")
  set(mmsim_python_dir lib/python3/dist-packages)
else()
  set(mmsim_python_dir lib/python${MMSIM_PYTHON_VERSION}/dist-packages)
endif()
# A module needs no execute bit (Debian's dh_fixperms gives 0644 to shared objects).
file(INSTALL DESTINATION "${mmsim_prefix}/${mmsim_python_dir}" TYPE MODULE
     PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ FILES "${MMSIM_PYTHON_MODULE}")
get_filename_component(mmsim_module_name "${MMSIM_PYTHON_MODULE}" NAME)
if(CMAKE_INSTALL_DO_STRIP AND MMSIM_STRIP)
  # As Debian's dh_strip strips shared objects: the symbols --strip-unneeded keeps are the
  # dynamic ones python3 needs.
  execute_process(COMMAND ${MMSIM_STRIP} --strip-unneeded --remove-section=.comment
                          --remove-section=.note
                  "$ENV{DESTDIR}${mmsim_prefix}/${mmsim_python_dir}/${mmsim_module_name}"
                  RESULT_VARIABLE mmsim_strip_rc)
  if(NOT mmsim_strip_rc EQUAL 0)
    message(FATAL_ERROR "strip of the Python module failed (exit ${mmsim_strip_rc})")
  endif()
endif()
