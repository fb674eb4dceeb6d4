// The robot of models/ur10_ridgeback.urdf with the default EE frame, loaded once per test
// program (loading parses the URDF; the tests and benchmarks only read it).
#pragma once

#include "mm/control/robot_model.h"

namespace mm::test {

inline const control::RobotModel& DefaultRobot() {
  static const control::RobotModel model = control::RobotModel::FromUrdfFile(
      control::RobotModel::DefaultUrdfPath(), control::RobotModel::kDefaultEeFrame);
  return model;
}

}  // namespace mm::test
