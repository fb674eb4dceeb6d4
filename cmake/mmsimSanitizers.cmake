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
# Their optimisation level, after (so in place of) the build type's -O3. Instrumented code at
# -O3 is what makes these builds expensive: a test file takes 32 CPU-s with ASan and UBSan at
# -O3, 20 at -O1 (9 without sanitizers). The sanitizers' documentation asks for -O1 or higher,
# and the tests stay fast: MuJoCo, where the simulations spend their time, is Debian's
# uninstrumented library either way.
set(MMSIM_SANITIZER_OPT -O1 CACHE STRING
    "Optimisation flag of the MMSIM_SANITIZE and MMSIM_TSAN builds (replaces the build type's)")
if(MMSIM_SANITIZE AND MMSIM_TSAN)
  message(FATAL_ERROR "MMSIM_SANITIZE (ASan) and MMSIM_TSAN cannot be combined: configure "
                      "separate build folders (tools/test.sh --sanitize, tools/test.sh --tsan)")
endif()
# Their executables are 50 MB (the instrumentation and -g1): gold links one in 0.8 CPU-s where
# the default ld.bfd takes 1.4, over a hundred test programs. Binutils brings both.
if(MMSIM_SANITIZE OR MMSIM_TSAN)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold MMSIM_HAVE_LD_GOLD)
  if(MMSIM_HAVE_LD_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()
if(MMSIM_SANITIZE)
  add_compile_options(${MMSIM_SANITIZER_OPT} -fsanitize=address,undefined
                      -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MMSIM_TSAN)
  add_compile_options(${MMSIM_SANITIZER_OPT} -fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
  # The runtime that the Python test preloads (see python.threads below).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                  OUTPUT_VARIABLE MMSIM_LIBTSAN OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
