// Which parts a run has, decided once from its scenario: the scene builds exactly these, the
// experiment adds the metrics and probes they need, and timeseries.csv has their columns.
#pragma once

#include "mm/scenario/scenario.h"

namespace mm::scenario {

struct RunParts {
  bool table = false;   ///< environment.table.enabled
  bool barrel = false;  ///< environment.barrel.enabled
  bool posts = false;   ///< environment.obstacles is not empty
  bool human = false;   ///< human.enabled
  bool faults = false;  ///< faults is not empty
  /// lidar.enabled, or (absent) whether there are posts to see.
  bool lidar = false;
  /// Ground-truth contacts are probed when there is something the robot may touch.
  bool contacts() const { return table || barrel || posts; }
};

RunParts PartsOf(const Scenario& scenario);

}  // namespace mm::scenario
