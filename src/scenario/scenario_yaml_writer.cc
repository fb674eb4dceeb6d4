// ToYaml: the effective scenario as a file that loads back to the same Scenario. The keys and
// their order are the schema that scenario_loader*.cc reads.
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mm/scenario/scenario.h"
#include "yaml_text.h"

namespace mm::scenario {

using control::Vector6d;
using detail::FormatList;
using detail::FormatNumber;
using detail::Quote;

std::string ToYaml(const Scenario& s) {
  const control::ControllerConfig& c = s.controller;
  const control::TrajectoryConfig& t = s.task.trajectory;
  const sim::WorldConfig& w = s.world;
  const sim::NoiseConfig& noise = w.noise;
  const sim::SceneConfig& env = s.environment;

  // Refuse what the schema cannot say rather than write a file that runs something else.
  auto require = [](bool ok, const std::string& what) {
    if (!ok)
      throw std::invalid_argument("ToYaml: " + what + " cannot be expressed in a scenario file");
  };
  auto is_diagonal = [](const control::Matrix6d& m) {
    return (m - control::Matrix6d(m.diagonal().asDiagonal())).isZero(0.0);
  };
  require(is_diagonal(c.pose.Kp), "a non-diagonal controller.pose.Kp");
  require(is_diagonal(c.admittance.Kf), "a non-diagonal controller.admittance.Kf");
  require(c.admittance.Kp == c.pose.Kp && c.push.Kp == c.pose.Kp,
          "pose, admittance and push Kp that differ");
  require(c.bounds.u_min == -c.bounds.u_max, "velocity bounds with u_min != -u_max");
  require(c.task == s.task.mode, "controller.task != task.mode");
  require(w.seed == s.seed, "world.seed != seed");
  require(c.dt == control::ControllerConfig{}.dt &&
              w.control_period_s == sim::WorldConfig{}.control_period_s,
          "a control period other than the default");

  std::string arm;
  if (!s.robot.arm_name.empty() &&
      std::find(HomeNames().begin(), HomeNames().end(), s.robot.arm_name) != HomeNames().end() &&
      HomeArm(s.robot.arm_name) == s.robot.arm) {
    arm = s.robot.arm_name;
  } else {
    arm = FormatList<6>(s.robot.arm);
  }
  auto num = FormatNumber;
  auto b = [](bool v) { return v ? "true" : "false"; };
  const Vector6d kp = c.pose.Kp.diagonal();
  const Vector6d kf = c.admittance.Kf.diagonal();

  std::ostringstream os;
  os << "# Effective scenario (defaults + file + --set overrides), written by mmsim.\n";
  if (!s.source.empty()) {
    std::string src = s.source;
    std::replace(src.begin(), src.end(), '\n', ' ');
    os << "# Loaded from: " << src << "\n";
  }
  os << "name: " << Quote(s.name) << "\n"
     << "description: " << Quote(s.description) << "\n"
     << "duration_s: " << num(s.duration_s) << "\n"
     << "seed: " << s.seed << "\n"
     << "robot:\n"
     << "  base: " << FormatList<3>(s.robot.base) << "  # x m, y m, yaw rad\n"
     << "  arm: " << arm << "\n"
     << "controller:\n"
     << "  Q: " << FormatList<6>(c.Q_diag) << "\n"
     << "  R: " << FormatList<9>(c.R_diag) << "\n"
     << "  Kp: " << FormatList<6>(kp) << "\n"
     << "  Kf: " << FormatList<6>(kf) << "\n"
     << "  max_force_error_N: " << num(c.admittance.max_force_error) << "\n"
     << "  max_torque_error_Nm: " << num(c.admittance.max_torque_error) << "\n"
     << "  bounds:\n"
     << "    base: " << FormatList<3>(c.bounds.u_max.head<3>()) << "\n"
     << "    arm: " << FormatList<6>(c.bounds.u_max.tail<6>()) << "\n"
     << "  manipulability:\n"
     << "    mode: " << control::ToString(c.manipulability) << "\n"
     << "    weight: " << num(c.manipulability_weight) << "\n"
     << "  obstacles:\n"
     << "    enabled: " << b(c.avoid_obstacles) << "\n"
     << "    influence_m: " << num(c.obstacles.influence_distance) << "\n"
     << "    safety_m: " << num(c.obstacles.safety_distance) << "\n"
     << "    xi: " << num(c.obstacles.xi) << "\n"
     << "    base_radius_m: " << num(c.obstacles.base_radius) << "\n"
     << "    max_rows: " << c.max_obstacle_rows << "\n"
     << "  joint_limits:\n"
     << "    enabled: " << b(c.limit_joints) << "\n"
     << "    influence_rad: " << num(c.joint_limits.influence) << "\n"
     << "    safety_rad: " << num(c.joint_limits.safety) << "\n"
     << "    xi: " << num(c.joint_limits.xi) << "\n"
     << "    q_min_rad: " << FormatList<6>(c.joint_limits.q_min) << "\n"
     << "    q_max_rad: " << FormatList<6>(c.joint_limits.q_max) << "\n"
     << "  push:\n"
     << "    v_push: " << num(c.push.v_push) << "\n"
     << "    alpha_push: " << num(c.push.alpha_push) << "\n"
     << "    alpha_f: " << num(c.push.alpha_f) << "\n"
     << "    f_threshold_N: " << num(c.push.f_threshold) << "\n"
     << "    goal: " << FormatList<2>(c.push.goal_xy) << "\n"
     << "    goal_tolerance_m: " << num(c.push.goal_tolerance) << "\n"
     << "  qp:\n"
     << "    max_iterations: " << c.qp.max_iterations << "\n"
     << "    warm_start: " << b(c.qp.warm_start) << "\n"
     << "task:\n"
     << "  mode: " << control::ToString(s.task.mode) << "\n"
     << "  trajectory:\n"
     << "    type: " << control::ToString(t.type) << "\n"
     << "    duration_s: " << num(t.duration_s) << "\n"
     << "    laps: " << t.laps << "\n"
     << "    line_offset_m: " << FormatList<3>(t.line_offset) << "\n"
     << "    line_segments: " << t.line_segments << "\n"
     << "    sine_length_m: " << num(t.sine_length_m) << "\n"
     << "    sine_amplitude_m: " << num(t.sine_amplitude_m) << "\n"
     << "    sine_cycles: " << num(t.sine_cycles) << "\n"
     << "    figure8_radius_m: " << num(t.figure8_radius_m) << "\n"
     << "    square_side_m: " << num(t.square_side_m) << "\n"
     << "    ellipse_rx_m: " << num(t.ellipse_rx_m) << "\n"
     << "    ellipse_ry_m: " << num(t.ellipse_ry_m) << "\n"
     << "    spiral_length_m: " << num(t.spiral_length_m) << "\n"
     << "    spiral_radius_m: " << num(t.spiral_radius_m) << "\n"
     << "    spiral_turns: " << num(t.spiral_turns) << "\n"
     << "    rotate_axis1: " << FormatList<3>(t.rotate_axis1) << "\n"
     << "    rotate_angle1_rad: " << num(t.rotate_angle1_rad) << "\n"
     << "    rotate_axis2: " << FormatList<3>(t.rotate_axis2) << "\n"
     << "    rotate_angle2_rad: " << num(t.rotate_angle2_rad) << "\n"
     << "  wrench_d: " << FormatList<6>(s.task.wrench_d) << "\n";
  os << "  wrench_schedule: [";
  for (std::size_t i = 0; i < s.task.wrench_schedule.size(); ++i) {
    const WrenchStep& step = s.task.wrench_schedule[i];
    os << (i ? ", " : "") << "{t_s: " << num(step.t_s) << ", wrench: " << FormatList<6>(step.wrench)
       << "}";
  }
  os << "]\n"
     << "sim:\n"
     << "  model_path: " << Quote(w.model_path) << "\n"
     << "  scene_xml: " << Quote(w.scene_xml) << "\n"
     << "  timestep_s: " << num(w.timestep_s) << "\n"
     << "  latency_ticks: " << w.actuation.latency_ticks << "\n"
     << "  base_accel_limit: " << FormatList<3>(w.actuation.base_accel_limit) << "\n"
     << "  arm_accel_limit: " << num(w.actuation.arm_accel_limit) << "\n"
     << "  servo_frequency_hz: " << num(w.actuation.servo_frequency_hz) << "\n"
     << "  servo_damping_ratio: " << num(w.actuation.servo_damping_ratio) << "\n"
     << "  ft_rate_hz: " << num(w.ft_rate_hz) << "\n"
     << "noise:\n"
     << "  enabled: " << b(noise.enabled) << "\n"
     << "  mocap_position_m: " << num(noise.mocap_position_m) << "\n"
     << "  mocap_yaw_rad: " << num(noise.mocap_yaw_rad) << "\n"
     << "  ft_force_N: " << FormatList<3>(noise.ft_force_N) << "\n"
     << "  ft_torque_Nm: " << FormatList<3>(noise.ft_torque_Nm) << "\n"
     << "  ft_bias_force_N: " << num(noise.ft_bias_force_N) << "\n"
     << "  ft_bias_torque_Nm: " << num(noise.ft_bias_torque_Nm) << "\n"
     << "environment:\n"
     << "  table:\n"
     << "    enabled: " << b(env.table.enabled) << "\n"
     << "    center_m: " << FormatList<2>(env.table.center_m) << "\n"
     << "    size_m: " << FormatList<2>(env.table.size_m) << "\n"
     << "    height_m: " << num(env.table.height_m) << "\n"
     << "    thickness_m: " << num(env.table.thickness_m) << "\n"
     << "    friction: " << num(env.table.friction) << "\n"
     << "  barrel:\n"
     << "    enabled: " << b(env.barrel.enabled) << "\n"
     << "    position_m: " << FormatList<2>(env.barrel.position_m) << "\n"
     << "    radius_m: " << num(env.barrel.radius_m) << "\n"
     << "    height_m: " << num(env.barrel.height_m) << "\n"
     << "    mass_kg: " << num(env.barrel.mass_kg) << "\n"
     << "    friction: " << num(env.barrel.friction) << "\n"
     << "    contact_friction: " << num(env.barrel.contact_friction) << "\n"
     << "  obstacles: [";
  for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
    const sim::ObstacleConfig& o = env.obstacles[i];
    os << (i ? ", " : "") << "{position_m: " << FormatList<2>(o.position_m)
       << ", radius_m: " << num(o.radius_m) << ", height_m: " << num(o.height_m) << "}";
  }
  const LidarSettings& lidar = s.lidar;
  if (lidar.extraction.clusters.max_distance_m != lidar.extraction.buckets.max_distance_m) {
    throw std::invalid_argument(
        "ToYaml: lidar max_distance_m differs between the cluster and bucket methods");
  }
  os << "]\n"
     << "  perturbation:\n"
     << "    enabled: " << b(env.perturbation.enabled) << "\n"
     << "    time_s: " << num(env.perturbation.time_s) << "\n"
     << "    duration_s: " << num(env.perturbation.duration_s) << "\n"
     << "    force_N: " << FormatList<3>(env.perturbation.force_N) << "\n"
     << "human:\n"
     << "  enabled: " << b(s.human.enabled) << "\n"
     << "  stiffness_N_per_m: " << num(s.human.stiffness_N_per_m) << "\n"
     << "  damping_Ns_per_m: " << num(s.human.damping_Ns_per_m) << "\n"
     << "  max_force_N: " << num(s.human.max_force_N) << "\n"
     << "  path_m: [";
  for (std::size_t i = 0; i < s.human.path_m.size(); ++i) {
    os << (i ? ", " : "") << FormatList<3>(s.human.path_m[i]);
  }
  os << "]\n"
     << "  speed_mps: " << num(s.human.speed_mps) << "\n"
     << "  start_time_s: " << num(s.human.start_time_s) << "\n"
     << "  noise_N: " << num(s.human.noise_N) << "\n"
     << "  noise_time_constant_s: " << num(s.human.noise_time_constant_s) << "\n"
     << "lidar:\n"
     << "  enabled: " << b(lidar.enabled) << "\n"
     << "  noise: " << b(lidar.noise) << "\n"
     << "  rate_hz: " << num(lidar.sensor.rate_hz) << "\n"
     << "  noise_std_m: " << num(lidar.sensor.noise_std_m) << "\n"
     << "  range_max_m: " << num(lidar.sensor.range_max_m) << "\n"
     << "  method: "
     << (lidar.extraction.method == control::ExtractionMethod::kBuckets ? "buckets" : "clusters")
     << "\n"
     << "  max_distance_m: " << num(lidar.extraction.clusters.max_distance_m) << "\n"
     << "  gap_m: " << num(lidar.extraction.clusters.gap_m) << "\n"
     << "  max_object_size_m: " << num(lidar.extraction.clusters.max_object_size_m) << "\n"
     << "  num_buckets: " << lidar.extraction.buckets.num_buckets << "\n"
     << "  bucket_radius_m: " << num(lidar.extraction.buckets.obstacle_radius_m) << "\n"
     << "  capacity: " << lidar.capacity << "\n"
     << "  memory_s: " << num(lidar.memory_s) << "\n"
     << "  inflation_m: " << num(lidar.inflation_m) << "\n"
     << "outputs:\n"
     << "  timeseries: " << b(s.outputs.timeseries) << "\n"
     << "  metrics: " << b(s.outputs.metrics) << "\n"
     << "  timeseries_every: " << s.outputs.timeseries_every << "\n";
  return os.str();
}

}  // namespace mm::scenario
