# The sanitizer builds. Each stops at the first report, so a test run is clean or it fails.
# -g1 gives the reports file:line; frame pointers give them whole stacks.
#
# MMSIM_SANITIZE (tools/test.sh --sanitize): AddressSanitizer (with LeakSanitizer, its default
# on x86-64 Linux) and UndefinedBehaviorSanitizer on every target.
#
# MMSIM_TSAN (tools/test.sh --tsan): ThreadSanitizer on every target. With GCC: its libtsan is
# a shared library, which the test of the Python module can LD_PRELOAD into Debian's
# (uninstrumented) python3 before the module is loaded; clang links its runtime into
# executables only. It cannot be combined with ASan (both own the shadow memory).
option(MMSIM_SANITIZE "Build with -fsanitize=address,undefined (no recovery)" OFF)
option(MMSIM_TSAN "Build with -fsanitize=thread (tools/test.sh --tsan)" OFF)
if(MMSIM_SANITIZE AND MMSIM_TSAN)
  message(FATAL_ERROR "MMSIM_SANITIZE (ASan) and MMSIM_TSAN cannot be combined: configure "
                      "separate build folders (tools/test.sh --sanitize, tools/test.sh --tsan)")
endif()
if(MMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MMSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
  # The runtime that the Python test preloads (see python.threads below).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                  OUTPUT_VARIABLE MMSIM_LIBTSAN OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
