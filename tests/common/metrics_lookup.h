// Looking up a run's metrics by name, and finding the paper's scenario files, for the scenario
// tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "mm/scenario/experiment/runner.h"

namespace mm::test {

/// The source tree: $MMSIM_SOURCE_DIR (ctest sets it), else the path compiled in.
inline std::string SourceDir() {
  const char* env = std::getenv("MMSIM_SOURCE_DIR");
  return env ? env : MMSIM_SOURCE_DIR;
}

/// scenarios/paper/<name> in the source tree.
inline std::string PaperScenario(const std::string& name) {
  return SourceDir() + "/scenarios/paper/" + name;
}

inline bool Has(const scenario::Metrics& metrics, const std::string& key) {
  for (const auto& kv : metrics) {
    if (kv.first == key) return true;
  }
  return false;
}

/// The metric's value; a missing metric fails the test and reads as NaN, so no comparison
/// against it can pass.
inline double Get(const scenario::Metrics& metrics, const std::string& key) {
  for (const auto& [name, value] : metrics) {
    if (name == key) return value;
  }
  ADD_FAILURE() << "no metric " << key;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mm::test
