# Programs outside mmsim that use the installed libraries, as a robot's software would:
# tests/install/install_test.sh configures them with CMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.22)
project(mmsim_consumer LANGUAGES CXX)

find_package(mmsim 0.1 REQUIRED COMPONENTS control OPTIONAL_COMPONENTS sim scenario)

# Default flags (no -march=native): the library's interface must not depend on them.
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mm::control)
# mmsim_DATA_DIR: the installed data, which the test compares with DataDir().
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${mmsim_DATA_DIR}")

if(mmsim_scenario_FOUND)
  add_executable(testbed testbed_main.cc)
  target_link_libraries(testbed PRIVATE mm::scenario)
endif()
