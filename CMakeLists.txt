cmake_minimum_required(VERSION 3.22)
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

# ---- sanitizers (tools/test.sh --sanitize, --tsan): cmake/mmsimSanitizers.cmake ----------
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/mmsimSanitizers.cmake)

# ---- libFuzzer targets (tools/fuzz.sh) ----------------------------------------------------
# -DMMSIM_BUILD_FUZZERS=ON, with clang: every library is instrumented for coverage
# (fuzzer-no-link) and sanitized, and each tests/fuzz/*_fuzz.cc links libFuzzer's main. The
# same sources are replayed over their corpus by the normal build's ctest (see tests below).
option(MMSIM_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(MMSIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MMSIM_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a separate build folder with "
      "-DCMAKE_CXX_COMPILER=clang++ (tools/fuzz.sh does)")
  endif()
  if(MMSIM_SANITIZE OR MMSIM_TSAN)
    message(FATAL_ERROR "MMSIM_BUILD_FUZZERS already sanitizes; leave MMSIM_SANITIZE and "
                        "MMSIM_TSAN off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# cmake/: the find modules for MuJoCo and OSMesa, the install rules and the Debian package.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

# ---- mm::control: Eigen + urdfdom only, never MuJoCo ------------------------------------
file(GLOB MM_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/control/*.cc
                                               ${CMAKE_CURRENT_SOURCE_DIR}/src/control/qp/*.cc)
add_library(mm_control ${MM_CONTROL_SOURCES})
add_library(mm::control ALIAS mm_control)
set_target_properties(mm_control PROPERTIES EXPORT_NAME control POSITION_INDEPENDENT_CODE ON)
target_include_directories(mm_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(mm_control SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mm_control PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
# Eigen aligns its types to what the enabled vector instructions need (16 bytes for SSE, 32 for
# AVX, 64 for AVX-512). Pinned (to the -march=native value, so that build is unchanged): a
# program that links the installed library with other -march flags then lays out its structs
# (KinematicsData, ControllerOutput, ...) as the library does. Without it, a consumer built
# with the default flags crashes on the library's aligned AVX stores (tests/install/).
target_compile_definitions(mm_control PUBLIC EIGEN_MAX_ALIGN_BYTES=32
                                             EIGEN_MAX_STATIC_ALIGN_BYTES=32)
# Where DataDir() looks (see data_dir.h): given to data_dir.cc alone, so that no other code can
# reach into the source tree, and an installed library carries these paths only as fallbacks
# that it uses inside this build tree.
set(MMSIM_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/mmsim)
set_property(SOURCE src/control/data_dir.cc APPEND PROPERTY COMPILE_DEFINITIONS
  MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MMSIM_BUILD_DIR="${CMAKE_BINARY_DIR}"
  MMSIM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/mmsim")

# ---- mm::sim (MuJoCo 2.2 testbed), mm::scenario (YAML, lock-step loop), mmsim (CLI) -------
# -DMMSIM_BUILD_SIM=OFF gives the controller-only build: no MuJoCo, yaml-cpp or CLI11 needed.
file(GLOB MM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cc)
# The scenario layer in folders: schema/, experiment/, metrics/, output/, study/.
file(GLOB_RECURSE MM_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/scenario/*.cc)
file(GLOB MM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cc)
if(MMSIM_BUILD_SIM AND MM_SIM_SOURCES)
  find_package(MuJoCo 2.2 REQUIRED)
  # Off-screen rendering (renderer.cc, `mmsim run --video`) needs libOSMesa and nothing else.
  # Without it the renderer is left out and MMSIM_HAVE_RENDERER stays undefined.
  find_package(OSMesa)
  if(NOT OSMesa_FOUND)
    list(FILTER MM_SIM_SOURCES EXCLUDE REGEX "/renderer\\.cc$")
    message(STATUS "OSMesa not found: building without the off-screen renderer (--video)")
  endif()
  add_library(mm_sim ${MM_SIM_SOURCES})
  add_library(mm::sim ALIAS mm_sim)
  set_target_properties(mm_sim PROPERTIES EXPORT_NAME sim)
  target_link_libraries(mm_sim PUBLIC mm::control MuJoCo::MuJoCo)
  # The MJCF generator reads URDFs with TinyXML (mjcf_urdf.h), which urdfdom brings.
  target_link_libraries(mm_sim PRIVATE urdfdom::urdfdom_model)
  if(OSMesa_FOUND)
    target_link_libraries(mm_sim PRIVATE OSMesa::OSMesa)
    target_compile_definitions(mm_sim PUBLIC MMSIM_HAVE_RENDERER=1)
    set(MMSIM_HAVE_RENDERER ON)
  endif()
  set(MMSIM_HAVE_SIM ON)
endif()
if(MMSIM_HAVE_SIM AND MM_SCENARIO_SOURCES)
  find_package(yaml-cpp REQUIRED)
  add_library(mm_scenario ${MM_SCENARIO_SOURCES})
  add_library(mm::scenario ALIAS mm_scenario)
  set_target_properties(mm_scenario PROPERTIES EXPORT_NAME scenario)
  target_link_libraries(mm_scenario PUBLIC mm::sim yaml-cpp)
  # Private headers are included by their path under src/ ("scenario/schema/yaml_text.h").
  target_include_directories(mm_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set(MMSIM_HAVE_SCENARIO ON)
endif()
if(MMSIM_HAVE_SCENARIO AND MM_CLI_SOURCES)
  find_package(CLI11 REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(mmsim ${MM_CLI_SOURCES})
  target_link_libraries(mmsim PRIVATE mm::scenario CLI11::CLI11 Threads::Threads)
  # The overlay collector the videos share with the viewer (src/view/tick_overlay.h).
  target_include_directories(mmsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # The commit a study trial's manifest.json names (read at configure time: reconfigure after
  # a checkout; "unknown" outside a git checkout, e.g. a source package).
  execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE MMSIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_result ERROR_QUIET)
  if(NOT git_result EQUAL 0 OR MMSIM_GIT_COMMIT STREQUAL "")
    set(MMSIM_GIT_COMMIT unknown)
  endif()
  target_compile_definitions(mmsim PRIVATE MMSIM_VERSION="${PROJECT_VERSION}"
                                           MMSIM_GIT_COMMIT="${MMSIM_GIT_COMMIT}")
  set(MMSIM_HAVE_CLI ON)
endif()

# ---- mmsim view (src/view): the live window, GLFW 3.3 + MuJoCo's renderer -----------------
# The window shows frames of the off-screen renderer (the videos' scene and overlays), so it
# needs OSMesa as well as GLFW (Debian: libglfw3-dev); xvfb runs its tests without a display.
if(MMSIM_HAVE_CLI AND MMSIM_HAVE_RENDERER)
  find_package(glfw3 3.3 QUIET)
  find_package(ZLIB QUIET)
endif()
if(glfw3_FOUND AND ZLIB_FOUND)
  option(MMSIM_BUILD_VIEW "Build `mmsim view`, the live window (GLFW 3)" ON)
else()
  set(MMSIM_BUILD_VIEW OFF)
  message(STATUS "GLFW 3.3 (libglfw3-dev), zlib or the off-screen renderer not found: "
                 "mmsim without `view`")
endif()
if(MMSIM_BUILD_VIEW)
  file(GLOB MM_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/view/*.cc)
  # Internal to the executable (not installed or exported): linked into mmsim and its tests.
  add_library(mm_view STATIC ${MM_VIEW_SOURCES})
  target_include_directories(mm_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(mm_view PUBLIC mm::scenario PRIVATE glfw ZLIB::ZLIB)
  target_link_libraries(mmsim PRIVATE mm_view)
  target_compile_definitions(mmsim PRIVATE MMSIM_HAVE_VIEW=1)
endif()

# ---- mmsim ros (src/ros): the testbed and the controller as ROS 1 nodes ------------------
# Debian 12's ROS 1 (ros-core-dev, librosbag-dev). roscpp comes through pkg-config; rosbag's
# CMake config pulls in ament (pluginlib) and its .pc file names pluginlib, so rosbag and
# rosbag_storage are found as plain libraries next to their headers.
if(MMSIM_HAVE_CLI)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(ROSCPP QUIET IMPORTED_TARGET roscpp)
  endif()
  find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h)
  find_library(ROSBAG_LIBRARY rosbag)
  find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage)
  find_path(ROS_MSGS_INCLUDE_DIR sensor_msgs/LaserScan.h)
  # rosbag/bag.h includes pluginlib and what it includes, which Debian installs ament-style
  # (/usr/include/<package>/<package>/...): one folder each.
  set(MM_ROS_AMENT_INCLUDE_DIRS)
  set(MM_ROS_AMENT_FOUND ON)
  foreach(header pluginlib/class_loader.hpp class_loader/class_loader.hpp
                 rcpputils/shared_library.hpp rcutils/shared_library.h
                 ament_index_cpp/get_package_prefix.hpp)
    get_filename_component(package ${header} DIRECTORY)
    find_path(MM_ROS_INCLUDE_${package} ${header} PATH_SUFFIXES ${package})
    if(MM_ROS_INCLUDE_${package})
      list(APPEND MM_ROS_AMENT_INCLUDE_DIRS ${MM_ROS_INCLUDE_${package}})
    else()
      set(MM_ROS_AMENT_FOUND OFF)
    endif()
  endforeach()
endif()
# /tf's tf2_msgs/TFMessage: libtf2-msgs-dev, which ros-core-dev does not pull in.
find_path(TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
if(ROSCPP_FOUND AND ROSBAG_INCLUDE_DIR AND ROSBAG_LIBRARY AND ROSBAG_STORAGE_LIBRARY
   AND ROS_MSGS_INCLUDE_DIR AND MM_ROS_AMENT_FOUND AND TF2_MSGS_INCLUDE_DIR)
  option(MMSIM_BUILD_ROS "Build `mmsim ros sim|controller`, the ROS 1 nodes" ON)
else()
  set(MMSIM_BUILD_ROS OFF)
  message(STATUS "roscpp, librosbag or the ROS messages not found (ros-core-dev, "
                 "librosbag-dev, libtf2-msgs-dev): mmsim without `ros`")
endif()
if(MMSIM_BUILD_ROS)
  file(GLOB MM_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/*.cc)
  # Internal to the executable, as mm_view is: linked into mmsim and its tests.
  add_library(mm_ros STATIC ${MM_ROS_SOURCES})
  target_include_directories(mm_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_include_directories(mm_ros SYSTEM PUBLIC ${ROSBAG_INCLUDE_DIR} ${ROS_MSGS_INCLUDE_DIR}
                                             ${MM_ROS_AMENT_INCLUDE_DIRS})
  target_link_libraries(mm_ros PUBLIC mm::scenario PkgConfig::ROSCPP ${ROSBAG_LIBRARY}
                                      ${ROSBAG_STORAGE_LIBRARY})
  # tf_tree.cc reads the URDF's tree (each link's parent, fixed or moving) for /tf.
  target_include_directories(mm_ros SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(mm_ros PRIVATE urdfdom::urdfdom_model)
  target_link_libraries(mmsim PRIVATE mm_ros)
  target_compile_definitions(mmsim PRIVATE MMSIM_HAVE_ROS=1)
  target_include_directories(mm_ros SYSTEM PUBLIC ${TF2_MSGS_INCLUDE_DIR})
  # examples/ros: another controller (resolved rate, no QP) for `mmsim ros sim` to score; it
  # uses mm::control and roscpp only, as a project outside this one would.
  add_executable(ros_resolved_rate_example examples/ros/resolved_rate_controller.cc)
  target_include_directories(ros_resolved_rate_example SYSTEM PRIVATE ${ROS_MSGS_INCLUDE_DIR})
  target_link_libraries(ros_resolved_rate_example PRIVATE mm::control PkgConfig::ROSCPP)
endif()

# ---- install, find_package(mmsim), man pages (cmake/mmsimInstall.cmake); the DEBs at the end --
include(mmsimInstall)

# ---- tests: one executable per tests/<layer>/<file>_test.cc ------------------------------
if(MMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The tests that start threads: the CLI tests that run suite, sweep, study or reproduce (the
  # job pool), ensembles (RunAllMetrics), two renders at once, and the Python module's released
  # GIL (below). Their labels end in "_threads": `ctest -L threads` runs them (tools/test.sh
  # --tsan, under ThreadSanitizer). The *_experiments_test ensembles run the same RunAllMetrics
  # as ensemble_test, with tens to hundreds of runs each: statistics, not more thread code, so
  # they stay out of this set. `thread_tests` builds these and what they run (mmsim, the Python
  # module), nothing else.
  set(MMSIM_THREAD_TESTS ensemble_test renderer_test count_bounds_test interrupt_test mmsim_test
                         output_space_test reproduce_plan_test reproduce_test results_table_test
                         study_cli_test)
  add_custom_target(thread_tests)
  # mm_add_tests(<layer> <library>): one executable per tests/<layer>/**/*_test.cc (the
  # scenario layer's tests mirror its folders; figures/ holds the paper's ensembles).
  function(mm_add_tests layer library)
    file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${layer}/*_test.cc)
    foreach(test_src ${test_sources})
      get_filename_component(test_name ${test_src} NAME_WE)
      add_executable(${test_name} ${test_src})
      # tests/common/*.h, and src/ for the unit tests of internal headers (scenario/yaml_text.h).
      target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                                                      ${CMAKE_CURRENT_SOURCE_DIR}/src)
      target_link_libraries(${test_name} PRIVATE ${library} GTest::gtest GTest::gtest_main GTest::gmock)
      # The tests read their data (QP instances, scenarios) from the source tree.
      target_compile_definitions(${test_name} PRIVATE MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
      # The figure experiments run ensembles (tens to a hundred simulations per test): label
      # them, so that `ctest -LE figures` is the quick loop and `ctest -L figures` the rest.
      set(test_label unit)
      if(test_name MATCHES "_experiments_test$")
        set(test_label figures)
      endif()
      # The 100 random courses per footprint (600 runs) are statistics, not new code paths
      # (footprint_experiments_test runs every footprint): the normal build runs them, the
      # sanitizer build (--label-exclude no_sanitize, a regex) does not, to keep CI in budget.
      if(test_name STREQUAL "random_course_experiments_test")
        set(test_label figures_no_sanitize)
      endif()
      # A sanitized build neither compiles nor registers what its stage never runs.
      if(MMSIM_SANITIZE AND test_label MATCHES "no_sanitize")
        continue()
      endif()
      if(test_name IN_LIST MMSIM_THREAD_TESTS)
        set(test_label ${test_label}_threads)
        add_dependencies(thread_tests ${test_name})
      endif()
      # One ENVIRONMENT entry per variable: a ';' inside the value would split the property.
      gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
        PROPERTIES LABELS ${test_label}
                   ENVIRONMENT "MMSIM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
                   ENVIRONMENT_MODIFICATION "MMSIM_BINARY_DIR=set:${CMAKE_BINARY_DIR}")
    endforeach()
  endfunction()
  mm_add_tests(control mm::control)
  if(MMSIM_HAVE_SIM)
    mm_add_tests(sim mm::sim)
  endif()
  if(MMSIM_HAVE_SCENARIO)
    mm_add_tests(scenario mm::scenario)
    # The kinematics of every shipped robot against Orocos KDL (Debian: liborocos-kdl-dev),
    # for the tests only: the library never links it.
    find_package(orocos_kdl REQUIRED)
    target_include_directories(robot_kdl_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(robot_kdl_test PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
  if(MMSIM_HAVE_CLI)
    # CLI tests run the built mmsim binary (path in MMSIM_BINARY_DIR).
    mm_add_tests(cli mm::scenario)
    # The viewer's tests run mmsim view under an Xvfb server they start themselves.
    if(MMSIM_BUILD_VIEW)
      file(GLOB view_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/view/*_test.cc)
      foreach(test_src ${view_tests})
        get_filename_component(test_name ${test_src} NAME_WE)
        add_executable(${test_name} ${test_src})
        target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
        target_link_libraries(${test_name} PRIVATE mm_view ZLIB::ZLIB GTest::gtest
                                                   GTest::gtest_main GTest::gmock)
        target_compile_definitions(${test_name} PRIVATE
          MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
        # The window tests run in the ASan stage too: the 112 bytes LeakSanitizer found at the
        # exit of every window were Mesa's DRI driver's, unloaded by glfwTerminate before LSan
        # looked (the window now pins it loaded, src/view/window.cc).
        gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
          PROPERTIES LABELS view TIMEOUT 300
                     ENVIRONMENT "MMSIM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
                     ENVIRONMENT_MODIFICATION "MMSIM_BINARY_DIR=set:${CMAKE_BINARY_DIR}")
      endforeach()
    endif()
    add_dependencies(thread_tests mmsim)
    # tools/slurm/study.sbatch on a single-node Slurm cluster started by the test.
    add_subdirectory(tests/slurm)
    if(MMSIM_BUILD_ROS)
      add_subdirectory(tests/ros)
    endif()
  endif()
  # The install and the Debian package, used from outside this tree (tests/install/). Not in
  # sanitized builds: their installed libraries would need the sanitizers' link flags.
  if(MMSIM_HAVE_CLI AND NOT MMSIM_SANITIZE AND NOT MMSIM_BUILD_FUZZERS)
    add_test(NAME install.package
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_test.sh
                     ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    # COST: the longest test (1 to 4.5 min, docs/install.md) starts first, so that `ctest -j2`
    # does not end with it running alone (a clean CI checkout has no CTestCostData.txt).
    set_tests_properties(install.package PROPERTIES LABELS install TIMEOUT 600 COST 1000)
  endif()
  # The tools' shared results readers (tools/mmsim_results.py), with Debian's python3.
  add_test(NAME tools.mmsim_results
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/mmsim_results_test.py)
  set_tests_properties(tools.mmsim_results PROPERTIES LABELS unit TIMEOUT 60)
  # The report's Faults section (tools/fault_report.py) on hand-written runs.
  add_test(NAME tools.fault_report
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/fault_report_test.py)
  set_tests_properties(tools.fault_report PROPERTIES LABELS unit TIMEOUT 60)
  # The report's Every robot section (tools/robot_report.py) on hand-written runs.
  add_test(NAME tools.robot_report
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/robot_report_test.py)
  set_tests_properties(tools.robot_report PROPERTIES LABELS unit TIMEOUT 60)
  # The before/after comparer of every shipped scenario's CSVs (tools/compare_outputs.py).
  add_test(NAME tools.compare_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_outputs_test.py)
  set_tests_properties(tools.compare_outputs PROPERTIES LABELS unit TIMEOUT 60)
  # README.md and docs/: links, images and anchors resolve; mmsim command lines parse with the
  # built mmsim (MMSIM_PARSE_ONLY, src/cli/main.cc). tools/check_docs.py is the check itself.
  if(MMSIM_HAVE_CLI)
    add_test(NAME Docs.LinksAndCommands
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_docs.py
                     --mmsim $<TARGET_FILE:mmsim>)
    add_test(NAME Docs.CheckerSelfTest
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/check_docs_test.py)
    set_tests_properties(Docs.CheckerSelfTest PROPERTIES ENVIRONMENT "MMSIM_BINARY=$<TARGET_FILE:mmsim>")
  else()
    add_test(NAME Docs.LinksAndCommands
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_docs.py --links-only)
    add_test(NAME Docs.CheckerSelfTest
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/check_docs_test.py)
  endif()
  set_tests_properties(Docs.LinksAndCommands Docs.CheckerSelfTest PROPERTIES LABELS docs TIMEOUT 120)
  # No function in src/ over 80 lines but those in the allowlist, which only shrinks.
  add_test(NAME tools.function_lengths
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths.py
                   --check ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths_allowlist.txt)
  add_test(NAME tools.function_lengths_scanner
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/function_lengths_test.py)
  set_tests_properties(tools.function_lengths tools.function_lengths_scanner
                       PROPERTIES LABELS unit TIMEOUT 60)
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
    target_compile_definitions(${bench_name} PRIVATE MMSIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # sim_* benchmarks need mm::sim, scenario_* ones mm::scenario; skipped in a controller-only build.
    if(bench_name MATCHES "^sim_" AND MMSIM_HAVE_SIM)
      target_link_libraries(${bench_name} PRIVATE mm::sim)
    elseif(bench_name MATCHES "^scenario_" AND MMSIM_HAVE_SCENARIO)
      target_link_libraries(${bench_name} PRIVATE mm::scenario)
    elseif(bench_name MATCHES "^ros_" AND MMSIM_BUILD_ROS)
      # ros_*: the ROS nodes against a rosmaster of their own (tests/ros's helpers, gtest's
      # headers) and the mmsim binary as the other node.
      target_link_libraries(${bench_name} PRIVATE mm_ros GTest::gtest)
      target_compile_definitions(${bench_name} PRIVATE MMSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
      add_dependencies(${bench_name} mmsim)
    elseif(bench_name MATCHES "^view_" AND MMSIM_BUILD_VIEW AND TARGET GTest::gtest)
      # view_* run the built mmsim in a window, with the tests' Xvfb and process helpers.
      target_link_libraries(${bench_name} PRIVATE GTest::gtest)
      target_compile_definitions(${bench_name} PRIVATE MMSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
      add_dependencies(${bench_name} mmsim)
    elseif(bench_name MATCHES "^(sim|scenario|ros|view)_")
      set_target_properties(${bench_name} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()

# ---- fuzz targets (tests/fuzz): libFuzzer programs, and their corpus replayed by ctest --------
# Each tests/fuzz/<name>_fuzz.cc defines LLVMFuzzerTestOneInput; its seeds and regression
# inputs are in tests/fuzz/corpus/<name>_fuzz/. With MMSIM_BUILD_FUZZERS (clang) it becomes a
# libFuzzer program (tools/fuzz.sh runs them); in every build with tests it is also linked with
# tests/fuzz/replay_main.cc into <name>_fuzz_replay, which ctest runs once over the corpus.
file(GLOB MM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/*_fuzz.cc)
foreach(fuzz_src ${MM_FUZZ_SOURCES})
  get_filename_component(fuzz_name ${fuzz_src} NAME_WE)
  if(fuzz_name MATCHES "^scenario_")
    if(NOT MMSIM_HAVE_SCENARIO)
      continue()
    endif()
    set(fuzz_library mm::scenario)
  elseif(fuzz_name STREQUAL "urdf_loader_fuzz" AND MMSIM_HAVE_SCENARIO)
    set(fuzz_library mm::scenario)  # and the robot file reader (MMSIM_FUZZ_ROBOT_FILE)
  else()
    set(fuzz_library mm::control)
  endif()
  if(MMSIM_BUILD_FUZZERS)
    add_executable(${fuzz_name} ${fuzz_src})
    target_link_libraries(${fuzz_name} PRIVATE ${fuzz_library})
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
    if(fuzz_library STREQUAL "mm::scenario")
      target_compile_definitions(${fuzz_name} PRIVATE MMSIM_FUZZ_ROBOT_FILE=1)
    endif()
    list(APPEND MMSIM_FUZZERS ${fuzz_name})
  endif()
  if(MMSIM_BUILD_TESTS)
    add_executable(${fuzz_name}_replay ${fuzz_src} tests/fuzz/replay_main.cc)
    target_link_libraries(${fuzz_name}_replay PRIVATE ${fuzz_library})
    if(fuzz_library STREQUAL "mm::scenario")
      target_compile_definitions(${fuzz_name}_replay PRIVATE MMSIM_FUZZ_ROBOT_FILE=1)
    endif()
    add_test(NAME fuzz_replay.${fuzz_name}
             COMMAND ${fuzz_name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/corpus/${fuzz_name})
    # A regression that hangs (as the URDF joint loop did) fails in a minute, not at ctest's
    # default 1500 s; the whole corpus replays in well under a second.
    set_tests_properties(fuzz_replay.${fuzz_name} PROPERTIES LABELS fuzz_replay TIMEOUT 60)
  endif()
endforeach()
if(MMSIM_BUILD_FUZZERS)
  add_custom_target(fuzzers DEPENDS ${MMSIM_FUZZERS})
endif()

# ---- Python module `mmsim` (src/python, pybind11; tests/python) ---------------------------
# On by default when Debian's pybind11 is found and the scenario layer is built. The module
# links the static libraries, so they are compiled position-independent (mm_control already is).
# Debian's python3, not a pyenv one that may come first on PATH (pybind11 would build for it).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND MMSIM_HAVE_SCENARIO AND NOT MMSIM_BUILD_FUZZERS AND NOT MMSIM_SANITIZE)
  option(MMSIM_BUILD_PYTHON "Build the Python module mmsim (pybind11)" ON)
else()
  set(MMSIM_BUILD_PYTHON OFF)
  message(STATUS "pybind11 (pybind11-dev) or the scenario layer not found, or a fuzzer or "
                 "sanitizer build (python3 is not instrumented): no Python module")
endif()
if(MMSIM_BUILD_PYTHON)
  set_target_properties(mm_sim mm_scenario PROPERTIES POSITION_INDEPENDENT_CODE ON)
  file(GLOB MM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/python/*.cc)
  # NO_EXTRAS: no LTO or strip; the hot code is in the libraries, and LTO doubles the link time.
  pybind11_add_module(mmsim_python NO_EXTRAS ${MM_PYTHON_SOURCES})
  set_target_properties(mmsim_python PROPERTIES OUTPUT_NAME mmsim
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(mmsim_python PRIVATE mm::scenario)
  target_compile_definitions(mmsim_python PRIVATE MMSIM_VERSION="${PROJECT_VERSION}")
  # Its install and its data folder: cmake/mmsimPythonInstall.cmake.
  include(mmsimPythonInstall)
  # Not in sanitized builds (label *no_sanitize): an instrumented module cannot be loaded
  # into an uninstrumented python (python.threads below preloads ThreadSanitizer's runtime).
  if(MMSIM_BUILD_TESTS AND NOT MMSIM_BUILD_FUZZERS AND NOT MMSIM_TSAN)
    add_test(NAME python.bindings
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(python.bindings PROPERTIES LABELS python_no_sanitize TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MMSIM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR};MMSIM_BINARY_DIR=${CMAKE_BINARY_DIR}")
  endif()
  # The tests in which the module runs C++ in another Python thread with the GIL released,
  # under ThreadSanitizer: its runtime must be loaded before python3 starts (LD_PRELOAD).
  if(MMSIM_BUILD_TESTS AND MMSIM_TSAN)
    add_dependencies(thread_tests mmsim_python)
    add_test(NAME python.threads
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider -k releases_the_gil
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/python/test_scenario.py)
    set_tests_properties(python.threads PROPERTIES LABELS python_threads TIMEOUT 600
      ENVIRONMENT "LD_PRELOAD=${MMSIM_LIBTSAN};PYTHONPATH=${CMAKE_BINARY_DIR}/python;MMSIM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR};MMSIM_BINARY_DIR=${CMAKE_BINARY_DIR}")
  endif()
endif()

# ---- the Debian packages (`cpack -G DEB`): after every install rule and target ---------------
include(mmsimPackage)
