cmake_minimum_required(VERSION 3.16)
project(mmsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the controller's timing targets are for optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MMSIM_BUILD_SIM "Build the MuJoCo testbed (mm::sim, mm::scenario, mmsim)" ON)
option(MMSIM_BUILD_TESTS "Build the unit tests" ON)
option(MMSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
# The benchmark targets in the README are measured with -march=native, like the reference
# figures in shared/qp_instances; switch it off to build a portable library. AVX-512 is left
# out: GCC 12 reports false -Wmaybe-uninitialized warnings inside avx512fintrin.h for Eigen's
# kernels, and 9-variable problems gain nothing from 512-bit vectors.
option(MMSIM_NATIVE_ARCH "Compile with -march=native (without AVX-512)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MMSIM_NATIVE_ARCH)
  add_compile_options(-march=native -mno-avx512f)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

# ---- mm::control: Eigen + urdfdom only, never MuJoCo ------------------------------------
file(GLOB MM_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/control/*.cc)
add_library(mm_control ${MM_CONTROL_SOURCES})
add_library(mm::control ALIAS mm_control)
set_target_properties(mm_control PROPERTIES EXPORT_NAME control POSITION_INDEPENDENT_CODE ON)
target_include_directories(mm_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(mm_control SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mm_control PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
target_compile_definitions(mm_control PUBLIC
  MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The simulator layers arrive with the testbed issue; the option exists so that a build with
# -DMMSIM_BUILD_SIM=OFF is already the controller-only build the design card asks for.
if(MMSIM_BUILD_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim)
  add_subdirectory(src/sim)
endif()

# ---- install / export so other projects can find_package(mmsim) --------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS mm_control EXPORT mmsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/mm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES models/ur10_ridgeback.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/mmsim/models)
install(EXPORT mmsimTargets NAMESPACE mm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmsim)
configure_package_config_file(cmake/mmsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mmsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mmsim)

# ---- tests: one executable per tests/<layer>/<file>_test.cc ------------------------------
if(MMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB MM_CONTROL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/control/*_test.cc)
  foreach(test_src ${MM_CONTROL_TESTS})
    get_filename_component(test_name ${test_src} NAME_WE)
    add_executable(${test_name} ${test_src})
    target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_link_libraries(${test_name} PRIVATE mm::control GTest::gtest GTest::gtest_main GTest::gmock)
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "MMSIM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
endif()

# ---- benchmarks --------------------------------------------------------------------------
if(MMSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB MM_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/bench/*_bench.cc)
  foreach(bench_src ${MM_BENCHES})
    get_filename_component(bench_name ${bench_src} NAME_WE)
    add_executable(${bench_name} ${bench_src})
    target_include_directories(${bench_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_link_libraries(${bench_name} PRIVATE mm::control benchmark::benchmark benchmark::benchmark_main)
  endforeach()
endif()
