# `cpack -G DEB` (in the build folder): two Debian packages from the install components,
#   mmsim      bin/mmsim and share/mmsim (models, scenarios, tools): what a user runs;
#   mmsim-dev  the headers, the static libraries and lib/cmake/mmsim, to build against them.
# The package installs under CMAKE_INSTALL_PREFIX, the prefix compiled into DataDir(): configure
# with -DCMAKE_INSTALL_PREFIX=/usr for a package to install system-wide.
set(MMSIM_PACKAGE_MAINTAINER "mmsim maintainers <mmsim-maintainers@example.org>" CACHE STRING
    "Maintainer field of the Debian packages (Name <email>)")

set(CPACK_PACKAGE_NAME mmsim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Whole-body differential-IK controller for a mobile manipulator, with a MuJoCo testbed")
set(CPACK_PACKAGE_CONTACT ${MMSIM_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_COMPONENTS_ALL Runtime Development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME mmsim)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "The mmsim command line with the robot's models, the paper's
scenarios and the report scripts.")
# The shared libraries mmsim links (libmujoco2.2.2, libosmesa6, libyaml-cpp0.7,
# liburdfdom-model3.0, ...) come from dpkg-shlibdeps, with their versions; Debian 12's names are
# the fallback where it is missing. `mmsim reproduce` runs tools/report.py with python3; its
# plots need matplotlib, numpy and PyYAML, and --video needs ffmpeg.
find_program(MMSIM_DPKG_SHLIBDEPS dpkg-shlibdeps)
mark_as_advanced(MMSIM_DPKG_SHLIBDEPS)
if(MMSIM_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "python3")
else()
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libc6, libstdc++6, libmujoco2.2.2, libosmesa6, \
libyaml-cpp0.7, liburdfdom-model3.0, python3")
endif()
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3-matplotlib, python3-numpy, python3-yaml")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "ffmpeg")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME mmsim-dev)
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "Headers, static libraries and the CMake package of mmsim: find_package(mmsim) gives
mm::control (Eigen and urdfdom only), mm::sim and mm::scenario.")
# The data (the default URDF) is in mmsim; the rest is the exported targets' link interface.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "mmsim (= ${PROJECT_VERSION}), libeigen3-dev, \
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
