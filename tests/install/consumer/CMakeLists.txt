# A program outside mmsim that uses the installed controller library, as a robot's software
# would: tests/install/install_test.sh configures it with CMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.22)
project(mmsim_consumer LANGUAGES CXX)

find_package(mmsim 0.1 REQUIRED COMPONENTS control)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mm::control)
# mmsim_DATA_DIR: the installed data, which the test compares with DataDir().
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${mmsim_DATA_DIR}")
