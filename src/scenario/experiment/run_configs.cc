#include "mm/scenario/experiment/run_configs.h"

#include <algorithm>
#include <limits>

#include "mm/scenario/run_parts.h"
#include "mm/sim/scene.h"

namespace mm::scenario {
namespace {

// A stale input is one that missed more than a couple of its samples, whatever the rate: the
// max age is at least 2.5 sample periods.
double AtLeastSamples(double max_age_s, double rate_hz) {
  return std::max(max_age_s, 2.5 / rate_hz);
}

control::ControllerConfig DeriveController(const Scenario& s) {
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
  return c;
}

sim::WorldConfig DeriveWorld(const Scenario& s) {
  sim::WorldConfig w;
  w.model_path = s.sim.model_path;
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
  c.controller = DeriveController(scenario);
  c.world = DeriveWorld(scenario);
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
