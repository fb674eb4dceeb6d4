// How many bytes a run will write, known before it starts, so that a run that cannot fit on
// the disk is refused instead of filling it (a 1e5 s run writes about 12 GB of CSV).
#pragma once

#include <cstdint>
#include <string>

#include "mm/scenario/scenario.h"

namespace mm::scenario {

/// Upper bounds (bytes) of the files RunScenario and the CLI write into a run's folder. Each
/// CSV bound is rows x the longest text every column can take (csv.h: kLongestNumberChars for a
/// real value, fewer for the time and the integer-valued columns: the column kinds of timeseries.h)
/// plus the header, so it holds for any values; for the paper's runs it is 1.2-1.5x what is written
/// (output_estimate_test). states.bin's bound (outputs.states) takes every tick at the most
/// obstacles and returns it can hold; finding the model's sizes builds the scenario's World
/// (a copy of the cached model for the run that follows). The video is the CLI's (its size and
/// rate are command-line flags) and not included.
struct OutputEstimate {
  std::uint64_t scenario_yaml = 0;
  std::uint64_t timeseries_csv = 0;  ///< 0 when outputs.timeseries is false
  std::uint64_t timing_csv = 0;      ///< 0 when outputs.timeseries is false
  std::uint64_t metrics_csv = 0;     ///< 0 when outputs.metrics is false
  std::uint64_t states_bin = 0;      ///< 0 when outputs.states is false
  std::uint64_t timeseries_rows = 0;
  std::uint64_t Total() const {
    return scenario_yaml + timeseries_csv + timing_csv + metrics_csv + states_bin;
  }
};

/// Throws ScenarioError (as a run would) when outputs.states is on and the model does not load.
OutputEstimate EstimateOutputBytes(const Scenario& scenario);

/// "12.3 GB", "840 kB", "512 B": decimal units (1 GB = 1e9 bytes, as df -H and disk labels),
/// three significant digits.
std::string FormatBytes(std::uint64_t bytes);

}  // namespace mm::scenario
