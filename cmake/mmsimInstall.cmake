# Install rules and the exported package: `cmake --install` puts
#   bin/mmsim                                   the CLI (component Runtime)
#   share/man/man1/mmsim*.1.gz                  its man pages (Runtime; mmsimManPages.cmake)
#   share/mmsim/{models,scenarios,tools}        its data: DataDir() finds it from bin/ (Runtime)
#   share/doc/mmsim{,-dev}/                     README.md, copyright, changelog.Debian.gz
#                                               (Runtime, Development; mmsimDebianDocs.cmake)
#   lib/python3*/dist-packages/mmsim*.so        the Python module (Runtime; mmsimPythonInstall)
#   include/mm/, lib/libmm_*.a                  the libraries (component Development)
#   lib/cmake/mmsim/                            find_package(mmsim): mm::control, mm::sim and
#                                               mm::scenario when built (Development)
# Included from CMakeLists.txt after the targets; MMSIM_HAVE_{SIM,RENDERER,SCENARIO,CLI} say
# which exist, MMSIM_DATA_INSTALL_DIR is share/mmsim.
include(CMakePackageConfigHelpers)

set(MMSIM_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mmsim)
set(mmsim_libraries mm_control)
install(DIRECTORY include/mm/control DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mm
        COMPONENT Development)
if(MMSIM_HAVE_SIM)
  list(APPEND mmsim_libraries mm_sim)
  install(DIRECTORY include/mm/sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mm
          COMPONENT Development)
  install(FILES cmake/FindMuJoCo.cmake cmake/FindOSMesa.cmake
          DESTINATION ${MMSIM_CMAKE_INSTALL_DIR} COMPONENT Development)
endif()
if(MMSIM_HAVE_SCENARIO)
  list(APPEND mmsim_libraries mm_scenario)
  install(DIRECTORY include/mm/scenario DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mm
          COMPONENT Development)
endif()
install(TARGETS ${mmsim_libraries} EXPORT mmsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Runtime)
install(EXPORT mmsimTargets NAMESPACE mm:: DESTINATION ${MMSIM_CMAKE_INSTALL_DIR}
        COMPONENT Development)

# The models serve mm::control too (RobotModel::DefaultUrdfPath()); the scenarios and the
# report's Python (report.py and the modules it imports, not their tests) only the CLI.
install(DIRECTORY models/ DESTINATION ${MMSIM_DATA_INSTALL_DIR}/models COMPONENT Runtime)
if(MMSIM_HAVE_CLI)
  install(TARGETS mmsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
  install(DIRECTORY scenarios/ DESTINATION ${MMSIM_DATA_INSTALL_DIR}/scenarios
          COMPONENT Runtime)
  install(DIRECTORY tools/ DESTINATION ${MMSIM_DATA_INSTALL_DIR}/tools COMPONENT Runtime
          USE_SOURCE_PERMISSIONS FILES_MATCHING PATTERN "*.py" PATTERN "*_test.py" EXCLUDE
          PATTERN "__pycache__" EXCLUDE PATTERN "figures" EXCLUDE PATTERN "slurm" EXCLUDE)
endif()
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
include(mmsimDebianDocs)
# The pages are made by running mmsim: not in a cross build, nor in a sanitized one (never
# installed or packaged, and a sanitizer's report at exit would fail the build).
get_directory_property(mmsim_compile_options COMPILE_OPTIONS)
if(MMSIM_HAVE_CLI AND NOT CMAKE_CROSSCOMPILING
   AND NOT "${mmsim_compile_options} ${CMAKE_CXX_FLAGS}" MATCHES "-fsanitize")
  include(mmsimManPages)
endif()

# After the programs and libraries above: the rest of the strip Debian does (the DEBs strip).
set(mmsim_strip_programs)
if(MMSIM_HAVE_CLI)
  set(mmsim_strip_programs ${CMAKE_INSTALL_BINDIR}/$<TARGET_FILE_NAME:mmsim>)
endif()
set(mmsim_strip_archives)
foreach(lib IN LISTS mmsim_libraries)
  list(APPEND mmsim_strip_archives ${CMAKE_INSTALL_LIBDIR}/$<TARGET_FILE_NAME:${lib}>)
endforeach()
foreach(component Runtime Development)
  install(CODE "set(MMSIM_STRIP \"${CMAKE_STRIP}\")
set(MMSIM_STRIP_PROGRAMS \"${mmsim_strip_programs}\")
set(MMSIM_STRIP_ARCHIVES \"${mmsim_strip_archives}\")" COMPONENT ${component})
  install(SCRIPT ${CMAKE_CURRENT_LIST_DIR}/mmsimStripLikeDebian.cmake COMPONENT ${component})
endforeach()

# mmsimConfig.cmake finds the dependencies of the exported targets' link interface: Eigen and
# urdfdom for mm::control, MuJoCo (and OSMesa) for mm::sim, yaml-cpp for mm::scenario.
set(MMSIM_CONFIG_HAVE_SIM ${MMSIM_HAVE_SIM})
set(MMSIM_CONFIG_HAVE_RENDERER ${MMSIM_HAVE_RENDERER})
set(MMSIM_CONFIG_HAVE_SCENARIO ${MMSIM_HAVE_SCENARIO})
foreach(flag MMSIM_CONFIG_HAVE_SIM MMSIM_CONFIG_HAVE_RENDERER MMSIM_CONFIG_HAVE_SCENARIO)
  if(NOT ${flag})
    set(${flag} OFF)
  endif()
endforeach()
configure_package_config_file(cmake/mmsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfig.cmake
  INSTALL_DESTINATION ${MMSIM_CMAKE_INSTALL_DIR}
  PATH_VARS MMSIM_DATA_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfigVersion.cmake
        DESTINATION ${MMSIM_CMAKE_INSTALL_DIR} COMPONENT Development)
