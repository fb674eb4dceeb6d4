# Install of the Python module (target mmsim_python, component Runtime) and where the
# installed module finds models/ and scenarios/. Included from CMakeLists.txt's Python section.
#
# Where Debian's python3 looks: <prefix>/lib/python3/dist-packages for the /usr prefix (Debian
# Policy's place for packaged modules: the DEB, whose prefix is /usr whatever this build was
# configured with), lib/python3.X/dist-packages for any other (/usr/local, a user's prefix).
# The choice is made at install time (mmsimInstallPythonModule.cmake), from the prefix the
# install is given: `cmake --install --prefix`, or cpack's /usr.
set(mmsim_python_dir_doc "Install folder of the Python module under the prefix (empty: \
Debian's python3 folder for the prefix given at install time)")
set(MMSIM_PYTHON_INSTALL_DIR "" CACHE STRING "${mmsim_python_dir_doc}")
# A cache written before the choice moved to install time holds one of its two answers.
if(MMSIM_PYTHON_INSTALL_DIR MATCHES "^lib/python3(\\.[0-9]+)?/dist-packages$")
  set(MMSIM_PYTHON_INSTALL_DIR "" CACHE STRING "${mmsim_python_dir_doc}" FORCE)
endif()
set(MMSIM_PYTHON_VERSION ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})

install(CODE "set(MMSIM_PYTHON_MODULE \"$<TARGET_FILE:mmsim_python>\")
set(MMSIM_PYTHON_VERSION ${MMSIM_PYTHON_VERSION})
set(MMSIM_PYTHON_INSTALL_DIR \"${MMSIM_PYTHON_INSTALL_DIR}\")
set(MMSIM_STRIP \"${CMAKE_STRIP}\")" COMPONENT Runtime)
install(SCRIPT ${CMAKE_CURRENT_LIST_DIR}/mmsimInstallPythonModule.cmake COMPONENT Runtime)

# models/ and scenarios/ for the module: python3 is the running program, so DataDir()'s
# rule by executable does not apply; data_dir.cc applies it to the module's own file. Both of
# Debian's folders lie three levels below the prefix, so one relative path serves both.
if(MMSIM_PYTHON_INSTALL_DIR)
  set(mmsim_python_dir ${MMSIM_PYTHON_INSTALL_DIR})
else()
  set(mmsim_python_dir lib/python${MMSIM_PYTHON_VERSION}/dist-packages)
endif()
file(RELATIVE_PATH MMSIM_PYTHON_TO_DATA ${CMAKE_INSTALL_PREFIX}/${mmsim_python_dir}
     ${CMAKE_INSTALL_FULL_DATADIR}/mmsim)
set_property(SOURCE src/python/data_dir.cc APPEND PROPERTY COMPILE_DEFINITIONS
  MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" MMSIM_BUILD_DIR="${CMAKE_BINARY_DIR}"
  MMSIM_PYTHON_TO_DATA="${MMSIM_PYTHON_TO_DATA}"
  MMSIM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/mmsim")
