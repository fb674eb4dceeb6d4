# tests/ros: the ROS 1 bridge against real ROS (a rosmaster each test starts on a free port of
# 127.0.0.1, with its own ROS_HOME and log folder), no mocks. `ctest -L ros` runs them alone.
file(GLOB ros_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_src ${ros_tests})
  get_filename_component(test_name ${test_src} NAME_WE)
  add_executable(${test_name} ${test_src})
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${test_name} PRIVATE mm_ros GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${test_name} PRIVATE MMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${test_name} mmsim ros_resolved_rate_example)
  # The tests that run the nodes stay out of the sanitizer stage until they have been run
  # under ASan there (roscpp keeps process-lifetime objects LeakSanitizer may report); the
  # unit tests of src/ros run in it. `ctest -L ros` (a regex) runs both.
  set(ros_label ros)
  if(test_name STREQUAL "sim_node_test")
    set(ros_label ros_no_sanitize)
  endif()
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${ros_label} TIMEOUT 180
               ENVIRONMENT "MMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
               ENVIRONMENT_MODIFICATION "MMSIM_BINARY_DIR=set:${CMAKE_BINARY_DIR}")
endforeach()
