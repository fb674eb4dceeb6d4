// A fuzz target's assertion: a broken invariant must stop the fuzzer (and fail the replay
// test) with a message, in builds with or without NDEBUG.
#pragma once

#include <cstdio>
#include <cstdlib>

#define MM_FUZZ_CHECK(cond)                                                                  \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)
