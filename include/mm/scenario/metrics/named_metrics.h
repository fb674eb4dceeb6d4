// The shape every run metric takes: a row of named values. Leaf headers (the accumulators,
// csv.h, ensemble.h) include this, not the runner.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mm::scenario {

/// One row of named metrics, in a stable order (the order of metrics.csv's columns).
using Metrics = std::vector<std::pair<std::string, double>>;

}  // namespace mm::scenario
