// A robot file as a run uses it: the controller's model and the testbed's world come from the
// same robot.yaml and URDF (the MJCF is generated from them, mm/sim/mjcf_robot.h, unless the
// robot has a curated one).
#pragma once

#include <string>

#include "mm/control/robot_model.h"
#include "mm/scenario/robot/robot_file.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/config.h"

namespace mm::scenario {

/// The world's view of the robot: the joint and site names of its (generated or curated) MJCF
/// and the robot file's acceleration limits.
sim::WorldRobot WorldRobotOf(const RobotFile& robot);

/// The MJCF the world loads for `robot`: the curated file (`text` left empty) or the generated
/// text, named by a virtual file in the robot's folder.
struct RobotMjcfSource {
  std::string path;
  std::string text;  ///< "": read `path`
};
RobotMjcfSource MjcfSourceOf(const RobotFile& robot);

/// The controller's model of the scenario's robot: the default robot's URDF and EE frame
/// (RobotModel::DefaultUrdfPath), or those of the robot file robot.model names.
control::RobotModel ScenarioRobotModel(const Scenario& scenario);

/// The scenario's start (n_q of `dims`): the base's pose (none for a fixed base), the arm's.
control::VectorNd StartConfiguration(const Scenario& scenario, const control::Dims& dims);

}  // namespace mm::scenario
