#include "mm/scenario/robot/robot_runtime.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace mm::scenario {

sim::WorldRobot WorldRobotOf(const RobotFile& robot) {
  const sim::RobotSpec& s = robot.spec;
  sim::WorldRobot w;
  w.base = ControlBaseType(s.base.type);
  w.arm_joints.clear();
  for (int k : robot.arm_joints) w.arm_joints.push_back(robot.urdf.joints[k].name);
  w.ee_site = s.tool.ee_frame;
  w.ft_site = s.ft_sensor.frame;
  w.lidar_site = s.lidar.frame;
  w.base_accel_limit = s.base.acceleration_limit;
  const std::vector<double>& arm = s.arm.acceleration_limit;
  w.arm_accel_limit = arm.size() == 1 ? std::vector<double>(robot.n_arm(), arm[0]) : arm;
  return w;
}

RobotMjcfSource MjcfSourceOf(const RobotFile& robot) {
  if (!robot.spec.curated_mjcf.empty()) return {robot.spec.curated_mjcf, ""};
  const std::filesystem::path folder = std::filesystem::path(robot.spec.source).parent_path();
  return {(folder / (robot.spec.name + ".generated.xml")).string(), GeneratedMjcf(robot)};
}

control::RobotModel ScenarioRobotModel(const Scenario& scenario) {
  if (scenario.robot.model.empty()) {
    return control::RobotModel::FromUrdfFile(control::RobotModel::DefaultUrdfPath(),
                                             control::RobotModel::kDefaultEeFrame);
  }
  const RobotFile robot = LoadRobot(scenario.robot.model);
  return control::RobotModel::FromDescription(ControllerDescription(robot));
}

control::VectorNd StartConfiguration(const Scenario& scenario, const control::Dims& dims) {
  if (scenario.robot.arm.size() != dims.n_arm) {
    throw std::invalid_argument("the scenario's robot.arm has " +
                                std::to_string(scenario.robot.arm.size()) +
                                " angles; the robot has " + std::to_string(dims.n_arm) +
                                " arm joints");
  }
  control::VectorNd q0(dims.n_q());
  q0.head(dims.n_q_base()) = scenario.robot.base.head(dims.n_q_base());
  q0.tail(dims.n_arm) = scenario.robot.arm;
  return q0;
}

}  // namespace mm::scenario
