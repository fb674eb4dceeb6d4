// The lock-step experiment loop: each 8 ms, measure, call mm::control, apply, step.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mm/scenario/scenario.h"

namespace mm::scenario {

struct RunOptions {
  /// Folder for this run's outputs (created; written via temporary names then renamed).
  /// Empty: write nothing (tests, benchmarks).
  std::string out_dir;
  /// Called about 10 times per simulated second with (t, duration), for a progress line.
  std::function<void(double, double)> progress;
};

/// One row of named metrics, in a stable order (the order of metrics.csv's columns).
using Metrics = std::vector<std::pair<std::string, double>>;

struct RunSummary {
  std::string name;        ///< scenario name
  std::string out_dir;     ///< where the outputs went ("" if none)
  Metrics metrics;         ///< also written to metrics.csv
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long ticks = 0;
  long qp_failures = 0;    ///< ticks whose QP1 was not optimal (fallbacks included)
};

/// Runs the scenario to its end. Throws std::runtime_error on a set-up problem (model file,
/// output folder); per-tick problems are counted, never thrown.
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace mm::scenario
