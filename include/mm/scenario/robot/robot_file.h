// Robot files: models/robots/<name>/robot.yaml (keys declared once in mm/sim/mjcf_robot_spec.h)
// and the URDF it names, read strictly and checked together. A fault is a ScenarioError at the
// robot file's line and key (the CLI's exit code 2), naming the URDF's own line when the fault
// is in the URDF:
//
//   models/robots/x/robot.yaml:19:9: arm.urdf: x.urdf:57: joint 'elbow' has no <limit ...>
//
// Checked: unknown, duplicate and missing keys, ranges, the footprint enclosing the chassis, one
// limit per base input; the URDF's shape (links defined, no loop, one root, limits present); the
// frames (arm.base_link, tool.ee_frame below it, the FT frame and body, the foam link); at least
// 6 arm joints, and no more than the controller holds (12 coordinates with the base's); one
// acceleration limit or one per joint; the homes' sizes and limits; the mount against the
// URDF's own base_link, where the URDF has one; and the controller's model of it builds.
#pragma once

#include <string>
#include <vector>

#include "mm/control/robot_model.h"
#include "mm/sim/mjcf_robot_spec.h"
#include "mm/sim/mjcf_urdf.h"

namespace mm::scenario {

/// A robot file with its URDF, checked.
struct RobotFile {
  sim::RobotSpec spec;
  sim::UrdfTree urdf;
  std::vector<int> arm_joints;  ///< indices in urdf.joints, arm base first

  int n_arm() const { return static_cast<int>(arm_joints.size()); }
  int n_q() const { return sim::BaseCoordinates(spec.base.type) + n_arm(); }
  int n_u() const { return sim::BaseInputs(spec.base.type) + n_arm(); }
  /// The home named `name`; throws std::invalid_argument listing the homes.
  const sim::ArmHome& Home(const std::string& name) const;
};

/// What the controller's model is built from (control::RobotModel::FromDescription): the base
/// type, the URDF, the arm's mount link and the EE frame. A loaded robot file's always builds.
control::RobotDescription ControllerDescription(const RobotFile& robot);

/// mm::control's base type of a robot file's base.
control::BaseType ControlBaseType(sim::BaseType base);

/// Reads `path`: a robot.yaml, or a folder holding one. Throws ScenarioError.
RobotFile LoadRobotFile(const std::string& path);
/// Same, from YAML text; `source` names it in messages, `dir` resolves its relative paths.
RobotFile LoadRobotString(const std::string& yaml, const std::string& source,
                          const std::string& dir);

/// models/robots under the data folder (mm/control/data_dir.h).
std::string RobotsDir();
/// The folders of RobotsDir() that hold a robot.yaml, sorted.
std::vector<std::string> RobotNames();
/// RobotsDir()/name; throws ScenarioError listing the robots for an unknown name.
RobotFile LoadRobot(const std::string& name);

/// The testbed's MJCF of the robot, generated from it (mm/sim/mjcf_robot.h).
std::string GeneratedMjcf(const RobotFile& robot);

/// docs/robots.md's key table: one table per section, from the declaration.
std::string RobotReferenceMarkdown();

}  // namespace mm::scenario
