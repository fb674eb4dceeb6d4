# FindMuJoCo: MuJoCo's shared library and headers as the imported target MuJoCo::MuJoCo, and
# MuJoCo_VERSION from mjVERSION_HEADER (222 is 2.2.2).
#
# Debian's libmujoco-dev has a mujocoConfig.cmake, but it requires OpenGL's development files
# (mmsim renders through OSMesa alone) and its target has no include directory; so the files are
# found here. Installed beside mmsimConfig.cmake, which uses it for find_dependency(MuJoCo).
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
mark_as_advanced(MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR)

if(MUJOCO_INCLUDE_DIR AND EXISTS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h")
  file(STRINGS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" _mujoco_version_line
       REGEX "^#define mjVERSION_HEADER [0-9]+$")
  string(REGEX REPLACE ".* ([0-9])([0-9])([0-9]+)$" "\\1.\\2.\\3" MuJoCo_VERSION
         "${_mujoco_version_line}")
  unset(_mujoco_version_line)
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo
  REQUIRED_VARS MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR
  VERSION_VAR MuJoCo_VERSION)

if(MuJoCo_FOUND AND NOT TARGET MuJoCo::MuJoCo)
  add_library(MuJoCo::MuJoCo UNKNOWN IMPORTED)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()
