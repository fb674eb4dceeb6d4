# FindOSMesa: Mesa's off-screen rendering library as the imported target OSMesa::OSMesa.
#
# MuJoCo's GLAD finds OSMesaGetProcAddress at run time, so the renderer needs libOSMesa and
# nothing else (no -lGL or -lEGL; docs/sources.md §4). Installed beside mmsimConfig.cmake: the
# static mm::sim of a build with the renderer needs it at link time.
find_library(OSMESA_LIBRARY OSMesa)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
mark_as_advanced(OSMESA_LIBRARY OSMESA_INCLUDE_DIR)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OSMesa REQUIRED_VARS OSMESA_LIBRARY OSMESA_INCLUDE_DIR)

if(OSMesa_FOUND AND NOT TARGET OSMesa::OSMesa)
  add_library(OSMesa::OSMesa UNKNOWN IMPORTED)
  set_target_properties(OSMesa::OSMesa PROPERTIES
    IMPORTED_LOCATION "${OSMESA_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")
endif()
