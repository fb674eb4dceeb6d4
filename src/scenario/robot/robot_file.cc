// Robot files (mm/scenario/robot/robot_file.h): read, checked against the URDF, listed.
#include "mm/scenario/robot/robot_file.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "mm/control/data_dir.h"
#include "mm/control/robot_model.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/mjcf_robot.h"
#include "scenario/robot/robot_checks.h"
#include "scenario/robot/robot_reader.h"
#include "scenario/schema/scenario_loader.h"
#include "scenario/schema/yaml_text.h"

namespace mm::scenario {

namespace fs = std::filesystem;

const sim::ArmHome& RobotFile::Home(const std::string& name) const {
  std::vector<std::string> names;
  for (const sim::ArmHome& h : spec.homes) {
    if (h.name == name) return h;
    names.push_back(h.name);
  }
  throw std::invalid_argument("robot '" + spec.name + "' has no home '" + name +
                              "'; homes: " + detail::Join(names));
}

control::BaseType ControlBaseType(sim::BaseType base) {
  switch (base) {
    case sim::BaseType::kOmni:
      return control::BaseType::kOmni;
    case sim::BaseType::kDiffDrive:
      return control::BaseType::kDiffDrive;
    case sim::BaseType::kFixed:
      return control::BaseType::kFixed;
  }
  return control::BaseType::kOmni;
}

control::RobotDescription ControllerDescription(const RobotFile& robot) {
  control::RobotDescription d;
  d.base = ControlBaseType(robot.spec.base.type);
  d.urdf_path = robot.spec.arm.urdf;
  d.ee_frame = robot.spec.tool.ee_frame;
  d.base_link = robot.spec.arm.base_link;
  return d;
}

namespace {

// `folder`: the robot's folder name, which its name must equal; "" for text from elsewhere.
RobotFile Load(const std::string& yaml, const std::string& source, const std::string& dir,
               const std::string& folder) {
  const YAML::Node root = detail::ParseYamlText(yaml, source);
  detail::RobotReader reader(source, dir);
  RobotFile robot;
  robot.spec.source = source;
  reader.Read(root, &robot.spec);
  // A robot is found by its folder's name: the two must agree.
  if (!folder.empty() && robot.spec.name != folder) {
    reader.FailAt("name",
                  "expected the folder's name '" + folder + "', found '" + robot.spec.name + "'");
  }
  try {
    robot.urdf = sim::ReadUrdfFile(robot.spec.arm.urdf);
  } catch (const sim::UrdfError& e) {
    reader.FailAt("arm.urdf", e.what());
  }
  robot.arm_joints = detail::CheckAgainstUrdf(reader, robot.spec, robot.urdf);
  // The controller reads the URDF with its own parser (urdfdom): what it refuses (a text that
  // is not UTF-8, say), the robot file's check refuses too, rather than the first run.
  try {
    (void)control::RobotModel::FromDescription(ControllerDescription(robot));
  } catch (const std::runtime_error& e) {
    reader.FailAt("arm.urdf", std::string("the controller's model: ") + e.what());
  }
  return robot;
}

}  // namespace

RobotFile LoadRobotString(const std::string& yaml, const std::string& source,
                          const std::string& dir) {
  return Load(yaml, source, dir, "");
}

RobotFile LoadRobotFile(const std::string& path) {
  std::error_code ec;
  fs::path file(path);
  if (fs::is_directory(file, ec)) file /= "robot.yaml";
  const std::string text = detail::ReadInputFile(file.string(), "robot");
  const fs::path dir = fs::absolute(file).lexically_normal().parent_path();
  return Load(text, file.string(), dir.string(), dir.filename().string());
}

std::string RobotsDir() { return control::DataDir() + "/models/robots"; }

std::vector<std::string> RobotNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(RobotsDir(), ec)) {
    if (fs::is_regular_file(entry.path() / "robot.yaml", ec)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

RobotFile LoadRobot(const std::string& name) {
  const std::vector<std::string> names = RobotNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::vector<std::string_view> keys(names.begin(), names.end());
    const std::string hint = detail::Suggest(name, keys);
    throw ScenarioError("unknown robot '" + name + "'" +
                            (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                            " [valid: " + detail::Join(names) + "]",
                        RobotsDir(), 0, 0, "robot");
  }
  return LoadRobotFile(RobotsDir() + "/" + name);
}

std::string GeneratedMjcf(const RobotFile& robot) { return sim::RobotMjcf(robot.spec, robot.urdf); }

}  // namespace mm::scenario
