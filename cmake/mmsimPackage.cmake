# `cpack -G DEB` (in the build folder): two Debian packages from the install components,
#   mmsim      /usr/bin/mmsim, its man pages, /usr/share/mmsim (models, scenarios, tools) and
#              the Python module in /usr/lib/python3/dist-packages: what a user runs;
#   mmsim-dev  the headers, the static libraries and lib/cmake/mmsim, to build against them;
# each with /usr/share/doc/<package>/copyright and changelog.Debian.gz (mmsimDebianDocs.cmake).
# The packages install under /usr whatever CMAKE_INSTALL_PREFIX this build has (Debian Policy
# 9.1.2 leaves /usr/local to the local administrator): mmsim and the module find their data
# relative to their own files (DataDir(), src/python/data_dir.cc). Included last from
# CMakeLists.txt, when every target and install rule is known. docs/install.md lists what
# lintian still says about them, and why.
set(MMSIM_PACKAGE_MAINTAINER "mmsim maintainers <mmsim-maintainers@example.org>" CACHE STRING
    "Maintainer field of the Debian packages (Name <email>)")

# The one place the libraries keep a prefix compiled in is DataDir()'s last fallback, for a
# program outside /usr/bin that links mmsim-dev's libraries without $MMSIM_DATA_DIR.
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  message(STATUS "The DEBs install under /usr, but mmsim-dev's libraries fall back to "
    "${CMAKE_INSTALL_FULL_DATADIR}/mmsim: configure with -DCMAKE_INSTALL_PREFIX=/usr for "
    "packages to give to others (docs/install.md)")
endif()

set(CPACK_PACKAGE_NAME mmsim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPackDeb would put it before every package's own
# synopsis (the first line of CPACK_DEBIAN_<COMPONENT>_DESCRIPTION); under 80 characters.
set(CPACK_PACKAGE_CONTACT ${MMSIM_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Debian Policy 10.9: directories 0755, whatever the umask of the user who runs cpack.
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
    GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# Policy 10.1: binaries are stripped (lintian: unstripped-binary-or-object).
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL Runtime Development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The Debian revision comes from packaging/debian/changelog, whose last entry names the version.
set(CPACK_DEBIAN_PACKAGE_RELEASE ${MMSIM_DEBIAN_REVISION})
set(mmsim_deb_version ${PROJECT_VERSION}-${MMSIM_DEBIAN_REVISION})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME mmsim)
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "whole-body controller for mobile manipulators, with a MuJoCo testbed
The mmsim command line, with the robot's models (a UR10 on a Ridgeback), the
paper's scenarios and the report scripts, runs the controller against a MuJoCo
2.2 simulation and writes per-tick and summary tables; the Python module mmsim
gives the same runs, the world and the controller to python3.")
# The shared libraries mmsim links (libmujoco2.2.2, libosmesa6, libyaml-cpp0.7,
# liburdfdom-model3.0, ...) come from dpkg-shlibdeps, with their versions; Debian 12's names are
# the fallback where it is missing. `mmsim reproduce` runs tools/report.py with python3; its
# plots need matplotlib, numpy and PyYAML, and --video needs ffmpeg. The Python module is built
# for one python3 (its file name says cpython-XY), so it depends on that one, as dh_python3
# would write it.
find_program(MMSIM_DPKG_SHLIBDEPS dpkg-shlibdeps)
mark_as_advanced(MMSIM_DPKG_SHLIBDEPS)
set(mmsim_python_depends "python3")
if(MMSIM_BUILD_PYTHON)
  math(EXPR mmsim_python_next "${PYTHON_VERSION_MINOR} + 1")
  set(mmsim_python_depends "python3 (>= ${MMSIM_PYTHON_VERSION}~), \
python3 (<< ${PYTHON_VERSION_MAJOR}.${mmsim_python_next})")
endif()
if(MMSIM_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "${mmsim_python_depends}")
else()
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libc6, libstdc++6, libmujoco2.2.2, libosmesa6, \
libyaml-cpp0.7, liburdfdom-model3.0, ${mmsim_python_depends}")
endif()
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3-matplotlib, python3-numpy, python3-yaml")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "ffmpeg")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME mmsim-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
    "whole-body controller for mobile manipulators - development files
Headers, static libraries and the CMake package of mmsim: find_package(mmsim)
gives mm::control (Eigen and urdfdom only), mm::sim (the MuJoCo testbed) and
mm::scenario (scenario files and the experiment loop).")
# The data (the default URDF) is in mmsim; the rest is the exported targets' link interface.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "mmsim (= ${mmsim_deb_version}), libeigen3-dev, \
liburdfdom-dev")
if(MMSIM_HAVE_SIM)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libmujoco-dev")
endif()
if(MMSIM_HAVE_RENDERER)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libosmesa6-dev")
endif()
if(MMSIM_HAVE_SCENARIO)
  string(APPEND CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS ", libyaml-cpp-dev")
endif()

include(CPack)
