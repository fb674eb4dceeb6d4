// The scenario's robot section (scenario_loader.h): robot.model selects a robot file, and the
// arm's joint lists are that robot's size. A scenario names its robot in `robot.model`; the
// start's arm (a home of the robot file, or one angle per arm joint) is read against it.
#include <algorithm>
#include <sstream>
#include <string>

#include "mm/control/limits.h"
#include "scenario/schema/scenario_loader.h"

namespace mm::scenario::detail {

void Loader::PeekRobot(const YAML::Node& root) {
  if (!root.IsMap()) return;
  const YAML::Node robot = root["robot"];
  if (!robot || !robot.IsMap()) return;  // the section's reader reports the wrong type
  arm_given_ = static_cast<bool>(robot["arm"]);
  const YAML::Node model = robot["model"];
  if (!model || !model.IsScalar() || model.Scalar().empty()) return;
  const std::string name = model.Scalar();
  const std::vector<std::string> names = RobotNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    const Keys valid(names.begin(), names.end());
    std::string msg = "expected a robot of " + RobotsDir() + ", found " + Quote(name);
    const std::string hint = Suggest(name, valid);
    if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
    r_.Fail(model, "robot.model", msg + " [valid: " + Join(valid) + "]");
  }
  robot_.emplace(LoadRobot(name));  // a bad robot file: its own file, line and key
}

// A robot named without robot.arm starts at its `standard` home, else at its first.
void Loader::DefaultArm(RobotStart* robot) const {
  if (!robot_ || arm_given_) return;
  const std::vector<sim::ArmHome>& homes = robot_->spec.homes;
  if (homes.empty()) {
    r_.FailAt(r_.KeyMark("robot.model"), "robot.model",
              "expected robot.arm: " + robot_->spec.name + " has no homes to start at");
  }
  const auto standard = std::find_if(homes.begin(), homes.end(),
                                     [](const sim::ArmHome& h) { return h.name == "standard"; });
  const sim::ArmHome& home = standard != homes.end() ? *standard : homes.front();
  robot->arm_name = home.name;
  robot->arm = Eigen::Map<const Eigen::VectorXd>(home.q.data(),
                                                 static_cast<Eigen::Index>(home.q.size()));
}

void Loader::ReadArmList(const YAML::Node& v, const std::string& path, RobotStart* robot) {
  robot->arm.resize(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string element = IndexPath(path, static_cast<int>(i));
    r_.RecordMark(element, v[i].Mark());
    robot->arm[static_cast<Eigen::Index>(i)] = r_.Number(v[i], element, kAny);
  }
  robot->arm_name.clear();
}

void Loader::Arm(const char* key, RobotStart* robot, const char*) {
  if (!Mine(key)) return;
  const YAML::Node& v = Value();
  const std::string path = Here();
  const int n_arm = robot_ ? robot_->n_arm() : 6;
  if (v.IsSequence() && v.size() == static_cast<std::size_t>(n_arm)) {
    ReadArmList(v, path, robot);
    return;
  }
  Keys names;
  if (robot_) {
    for (const sim::ArmHome& h : robot_->spec.homes) names.emplace_back(h.name);
  } else {
    names.assign(HomeNames().begin(), HomeNames().end());
  }
  if (v.IsScalar()) {
    for (std::string_view home : names) {
      if (v.Scalar() != home) continue;
      robot->arm_name = std::string(home);
      if (robot_) {
        const std::vector<double>& q = robot_->Home(robot->arm_name).q;
        robot->arm =
            Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
      } else {
        robot->arm = HomeArm(robot->arm_name);
      }
      return;
    }
  }
  std::string msg = "expected a home name or a list of " + std::to_string(n_arm) +
                    " joint angles (rad)" +
                    (robot_ ? " (" + robot_->spec.name + "'s arm joints)" : std::string()) +
                    ", found " + Describe(v);
  if (v.IsScalar()) {
    const std::string hint = Suggest(v.Scalar(), names);
    if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
  }
  r_.Fail(v, path, msg + " [valid: " + Join(names) + "]");
}

// The start must be inside the controller's position limits: the joint dampers assume it,
// and a start outside them is a typo (degrees for radians, a sign) far more often than intent.
// A 6-joint arm's dampers use the scenario's limits (controller.joint_limits), any other the
// URDF's (WholeBodyController).
void Loader::CheckArm(const Scenario& s) const {
  if (robot_ && robot_->n_arm() != 6) return CheckArmInUrdf(s);
  const control::JointLimitDamperConfig& lim = s.controller.joint_limits;
  for (int j = 0; j < 6; ++j) {
    const double q = s.robot.arm[j];
    if (q >= lim.q_min[j] && q <= lim.q_max[j]) continue;
    std::ostringstream msg;
    msg << "expected " << control::InputName(3 + j) << " within the controller's position limits ["
        << FormatNumber(lim.q_min[j]) << ", " << FormatNumber(lim.q_max[j]) << "] rad, found "
        << FormatNumber(q);
    if (!s.robot.arm_name.empty()) {
      msg << " (home '" << s.robot.arm_name << "')";
      r_.FailAt(r_.KeyMark("robot.arm"), "robot.arm", msg.str());
    }
    const std::string path = IndexPath("robot.arm", j);
    r_.FailAt(r_.KeyMark(path), path, msg.str());
  }
}

void Loader::CheckArmInUrdf(const Scenario& s) const {
  for (int j = 0; j < robot_->n_arm(); ++j) {
    const sim::UrdfJoint& joint = robot_->urdf.joints[robot_->arm_joints[j]];
    const double q = s.robot.arm[j];
    if (!joint.has_limit || (q >= joint.lower && q <= joint.upper)) continue;
    std::ostringstream msg;
    msg << "expected " << joint.name << " within the URDF's position limits ["
        << FormatNumber(joint.lower) << ", " << FormatNumber(joint.upper) << "] rad, found "
        << FormatNumber(q);
    const std::string path = IndexPath("robot.arm", j);
    r_.FailAt(r_.KeyMark(path), path, msg.str());
  }
}

// The controller's keys of the default robot's 9 inputs (controller.R; bounds.base and
// bounds.arm_radps) apply to another robot input by input (run_configs.cc): its base's inputs,
// and the 6 arm entries as they are for a 6-joint arm, else their one common value for every
// joint.
void Loader::CheckRobotSizedKeys(const Scenario& s) const {
  if (!robot_ || robot_->n_arm() == 6) return;
  auto check = [&](const std::string& path, const control::Vector6d& arm, int offset) {
    if ((arm.array() == arm[0]).all()) return;
    r_.FailAt(r_.KeyMark(path), path,
              "expected one value for every arm joint: " + robot_->spec.name + " has " +
                  std::to_string(robot_->n_arm()) + " arm joints, and the " +
                  std::to_string(offset + 6) + " entries of this key are the default robot's; "
                  "found " + FormatList<6>(arm) + " for its arm");
  };
  check("controller.R", s.controller.R_diag.tail<6>(), 3);
  check("controller.bounds.arm_radps", s.controller.bounds.arm, 0);
}

}  // namespace mm::scenario::detail
