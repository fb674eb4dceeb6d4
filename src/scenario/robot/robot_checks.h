// The checks of a robot file against its URDF (internal to mm::scenario; robot_file.h lists
// them). Each fails with a ScenarioError at the robot file's key.
#pragma once

#include <vector>

#include "mm/sim/mjcf_robot_spec.h"
#include "mm/sim/mjcf_urdf.h"
#include "scenario/robot/robot_reader.h"

namespace mm::scenario::detail {

/// Checks `s` against `t` and returns the arm's movable joints (indices in t.joints).
std::vector<int> CheckAgainstUrdf(const RobotReader& r, const sim::RobotSpec& s,
                                  const sim::UrdfTree& t);

}  // namespace mm::scenario::detail
