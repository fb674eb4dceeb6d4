#include "mm/scenario/experiment/run_configs.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "mm/scenario/robot/robot_runtime.h"
#include "mm/scenario/run_parts.h"
#include "mm/sim/scene.h"

namespace mm::scenario {
namespace {

// A stale input is one that missed more than a couple of its samples, whatever the rate: the
// max age is at least 2.5 sample periods.
double AtLeastSamples(double max_age_s, double rate_hz) {
  return std::max(max_age_s, 2.5 / rate_hz);
}

// A scenario setting of the default robot's 9 inputs (base vx, vy, wz; 6 arm joints) at
// another robot's n_u: the base's inputs (a diff drive: vx's and wz's entries, vy's is unused),
// the arm's 6 entries as they are for 6 joints, else their common value for each joint (the
// loader checks that they are equal).
control::VectorNd AtRobotSize(const Eigen::Vector3d& base, const control::Vector6d& arm,
                              const control::Dims& d) {
  control::VectorNd v(d.n_u());
  if (d.base == control::BaseType::kOmni) v.head<3>() = base;
  if (d.base == control::BaseType::kDiffDrive) v.head<2>() << base[0], base[2];
  if (d.n_arm == 6) {
    v.tail<6>() = arm;
  } else {
    v.tail(d.n_arm).setConstant(arm[0]);
  }
  return v;
}

// The robot-sized vectors of a robot other than the default: R and the bounds from the
// scenario, the safe stop's brake at the robot file's acceleration limits (as the world's).
void SizeForRobot(const Scenario& s, const sim::WorldRobot& robot, control::ControllerConfig* c) {
  const control::Dims d = robot.dims();
  const ControllerSettings& in = s.controller;
  c->R_diag = AtRobotSize(in.R_diag.head<3>(), in.R_diag.tail<6>(), d);
  c->bounds.u_max = AtRobotSize(in.bounds.base, in.bounds.arm, d);
  c->bounds.u_min = control::Negated(c->bounds.u_max);
  c->watchdog.brake_accel.resize(d.n_u());
  for (int i = 0; i < d.n_u_base(); ++i) c->watchdog.brake_accel[i] = robot.base_accel_limit[i];
  for (int j = 0; j < d.n_arm; ++j) {
    c->watchdog.brake_accel[d.n_u_base() + j] = robot.arm_accel_limit[j];
  }
}

control::ControllerConfig DeriveController(const Scenario& s, const sim::WorldRobot* robot) {
  const ControllerSettings& in = s.controller;
  control::ControllerConfig c;
  c.dt = ControlPeriodS(s);
  c.task = s.task.mode;
  c.Q_diag = in.Q_diag;
  c.R_diag = in.R_diag;
  // One gain for all three tasks: a scenario runs one task, and the paper uses one Kp.
  const control::Matrix6d kp = in.Kp_diag.asDiagonal();
  c.pose.Kp = kp;
  c.admittance.Kp = kp;
  c.admittance.Kf = in.Kf_diag.asDiagonal();
  c.admittance.max_force_error_N = in.max_force_error_N;
  c.admittance.max_torque_error_Nm = in.max_torque_error_Nm;
  c.push.Kp = kp;
  c.push.v_push = in.push.v_push;
  c.push.alpha_push = in.push.alpha_push;
  c.push.alpha_f = in.push.alpha_f;
  c.push.f_threshold_N = in.push.f_threshold_N;
  c.push.goal_xy_m = in.push.goal_xy_m;
  c.push.goal_tolerance_m = in.push.goal_tolerance_m;
  c.bounds.u_max << in.bounds.base, in.bounds.arm;
  c.bounds.u_min = control::Negated(c.bounds.u_max);  // -0 for a locked input
  c.manipulability = in.manipulability;
  c.manipulability_weight = in.manipulability_weight;
  c.avoid_obstacles = in.avoid_obstacles;
  c.obstacles = in.obstacles;
  c.max_obstacle_rows = in.max_obstacle_rows;
  c.arm_avoidance = in.arm_avoidance;
  c.max_arm_rows = in.max_arm_rows;
  c.limit_joints = in.limit_joints;
  c.joint_limits = in.joint_limits;
  c.qp = in.qp;
  c.watchdog = in.watchdog;
  // The safe stop brakes at the robot's own limits.
  const sim::ActuationConfig& act = s.sim.actuation;
  c.watchdog.brake_accel << act.base_accel_limit, control::Vector6d::Constant(act.arm_accel_limit);
  // A noise-free sensor repeats its value legitimately: identical samples prove nothing.
  if (!s.noise.enabled) c.watchdog.freeze_samples = 0;
  c.watchdog.max_age_wrench_s = AtLeastSamples(c.watchdog.max_age_wrench_s, s.sim.ft_rate_hz);
  if (robot) SizeForRobot(s, *robot, &c);
  return c;
}

sim::WorldConfig DeriveWorld(const Scenario& s, const RobotFile* robot) {
  sim::WorldConfig w;
  w.model_path = s.sim.model_path;
  if (robot) {
    // sim.model_path, when given, replaces the robot's MJCF (it must have the same names).
    if (w.model_path.empty()) {
      const RobotMjcfSource mjcf = MjcfSourceOf(*robot);
      w.model_path = mjcf.path;
      w.model_xml = mjcf.text;
    }
    w.robot = WorldRobotOf(*robot);
  }
  w.scene_xml = s.sim.scene_xml + sim::SceneXml(s.environment);
  w.timestep_s = s.sim.timestep_s;
  w.control_period_s = ControlPeriodS(s);
  w.ft_rate_hz = s.sim.ft_rate_hz;
  w.foam_stiffness_N_per_m = s.sim.foam_stiffness_N_per_m;
  w.actuation = s.sim.actuation;
  w.noise = s.noise;
  w.seed = s.seed;
  return w;
}

}  // namespace

RunConfigs DeriveRunConfigs(const Scenario& scenario) {
  RunConfigs c;
  std::optional<RobotFile> robot;
  if (!scenario.robot.model.empty()) robot.emplace(LoadRobot(scenario.robot.model));
  c.world = DeriveWorld(scenario, robot ? &*robot : nullptr);
  c.controller = DeriveController(scenario, robot ? &c.world.robot : nullptr);
  c.lidar.rate_hz = scenario.lidar.sensor.rate_hz;
  c.lidar.noise_std_m = scenario.lidar.sensor.noise_std_m;
  c.lidar.range_max_m = scenario.lidar.sensor.range_max_m;
  c.lidar.seed = scenario.seed;
  c.lidar.noise_enabled = scenario.lidar.explicit_noise.value_or(scenario.noise.enabled);
  c.lidar_enabled = PartsOf(scenario).lidar;
  double& scan_age = c.controller.watchdog.max_age_obstacles_s;
  scan_age = c.lidar_enabled ? AtLeastSamples(scan_age, c.lidar.rate_hz)
                             : std::numeric_limits<double>::infinity();  // no scans to age
  return c;
}

double ControlPeriodS(const Scenario&) { return sim::kControlPeriodS; }

}  // namespace mm::scenario
