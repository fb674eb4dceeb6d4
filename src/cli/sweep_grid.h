// A grid of scenario overrides: the Cartesian product of "key.path=v1,v2,..." parameters, as
// `mmsim sweep --param` and the reproduce plan's `grid` give them.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

/// One point of a grid: its run name suffix and its overrides, in parameter order.
struct SweepPoint {
  std::vector<std::string> keys, values;
  std::string suffix;  ///< "_weight-5_mode-objective": last key component and value

  /// `base` followed by this point's "key=value" overrides.
  std::vector<std::string> Overrides(std::vector<std::string> base) const;
};

/// A grid has at most this many points, each a run (and a folder): 10000 runs of the paper's
/// 17-30 s scenarios are about a day of a 2-core machine.
constexpr long kMaxSweepPoints = 10000;

/// The Cartesian product of the parameters' values (the first parameter varies slowest).
/// Commas inside [] and {} stay in one value. Throws std::invalid_argument for a parameter
/// without '=' or without values, a value given twice, or a grid of more than kMaxSweepPoints
/// points (counted before any point is built).
std::vector<SweepPoint> SweepGrid(const std::vector<std::string>& params);

}  // namespace mm::cli
