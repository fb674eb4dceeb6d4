// A study's trials run in this process without writing files, for tests and programs that
// want the metrics in memory (the command line's `mmsim study run` adds folders, manifests,
// shards and resuming on top of the same draws).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mm/scenario/study/study.h"

namespace mm::scenario {

struct TrialResult {
  int index = 0;
  std::uint64_t seed = 1;
  Scenario scenario;  ///< the trial's effective scenario
  Metrics metrics;
};

/// Runs the trials first .. first + count - 1 (clipped to the study's count) on `threads`
/// threads; results in trial order whatever `threads` is. Throws ScenarioError for a trial the
/// schema refuses, before any run, and rethrows a run's std::runtime_error.
std::vector<TrialResult> RunStudyTrials(const Study& study, int first, int count, int threads);

}  // namespace mm::scenario
