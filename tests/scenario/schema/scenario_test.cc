#include "mm/scenario/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "mm/scenario/experiment/run_configs.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// Every field of two scenarios, so a forgotten key in the reader or in ToYaml shows up.
void ExpectSame(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.robot.model, b.robot.model);
  EXPECT_EQ(a.robot.base, b.robot.base);
  EXPECT_EQ(a.robot.arm, b.robot.arm);
  EXPECT_EQ(a.robot.arm_name, b.robot.arm_name);
  // The controller and world configs a run gets, so the derivation is compared too.
  const RunConfigs ra = DeriveRunConfigs(a), rb = DeriveRunConfigs(b);
  const control::ControllerConfig &c = ra.controller, &d = rb.controller;
  EXPECT_EQ(c.dt, d.dt);
  EXPECT_EQ(c.Q_diag, d.Q_diag);
  EXPECT_EQ(c.R_diag, d.R_diag);
  EXPECT_EQ(c.task, d.task);
  EXPECT_EQ(c.pose.Kp, d.pose.Kp);
  EXPECT_EQ(c.admittance.Kp, d.admittance.Kp);
  EXPECT_EQ(c.admittance.Kf, d.admittance.Kf);
  EXPECT_EQ(c.admittance.max_force_error_N, d.admittance.max_force_error_N);
  EXPECT_EQ(c.admittance.max_torque_error_Nm, d.admittance.max_torque_error_Nm);
  EXPECT_EQ(c.push.v_push, d.push.v_push);
  EXPECT_EQ(c.push.alpha_push, d.push.alpha_push);
  EXPECT_EQ(c.push.alpha_f, d.push.alpha_f);
  EXPECT_EQ(c.push.f_threshold_N, d.push.f_threshold_N);
  EXPECT_EQ(c.push.Kp, d.push.Kp);
  EXPECT_EQ(c.push.goal_xy_m, d.push.goal_xy_m);
  EXPECT_EQ(c.push.goal_tolerance_m, d.push.goal_tolerance_m);
  EXPECT_EQ(c.bounds.u_min, d.bounds.u_min);
  EXPECT_EQ(c.bounds.u_max, d.bounds.u_max);
  EXPECT_EQ(c.avoid_obstacles, d.avoid_obstacles);
  EXPECT_EQ(c.obstacles.gains.influence_m, d.obstacles.gains.influence_m);
  EXPECT_EQ(c.obstacles.gains.safety_m, d.obstacles.gains.safety_m);
  EXPECT_EQ(c.obstacles.gains.xi, d.obstacles.gains.xi);
  EXPECT_EQ(c.obstacles.footprint.base_radius_m, d.obstacles.footprint.base_radius_m);
  EXPECT_EQ(c.max_obstacle_rows, d.max_obstacle_rows);
  EXPECT_EQ(c.limit_joints, d.limit_joints);
  EXPECT_EQ(c.joint_limits.q_min, d.joint_limits.q_min);
  EXPECT_EQ(c.joint_limits.q_max, d.joint_limits.q_max);
  EXPECT_EQ(c.joint_limits.influence, d.joint_limits.influence);
  EXPECT_EQ(c.joint_limits.safety, d.joint_limits.safety);
  EXPECT_EQ(c.joint_limits.xi, d.joint_limits.xi);
  EXPECT_EQ(c.manipulability, d.manipulability);
  EXPECT_EQ(c.manipulability_weight, d.manipulability_weight);
  EXPECT_EQ(c.qp.max_iterations, d.qp.max_iterations);
  EXPECT_EQ(c.qp.warm_start, d.qp.warm_start);
  EXPECT_EQ(a.task.mode, b.task.mode);
  const control::TrajectoryConfig &t = a.task.trajectory, &u = b.task.trajectory;
  EXPECT_EQ(t.type, u.type);
  EXPECT_EQ(t.duration_s, u.duration_s);
  EXPECT_EQ(t.line.offset_m, u.line.offset_m);
  EXPECT_EQ(t.line.segments, u.line.segments);
  EXPECT_EQ(t.sine.length_m, u.sine.length_m);
  EXPECT_EQ(t.sine.amplitude_m, u.sine.amplitude_m);
  EXPECT_EQ(t.sine.cycles, u.sine.cycles);
  EXPECT_EQ(t.figure8.radius_m, u.figure8.radius_m);
  EXPECT_EQ(t.square.side_m, u.square.side_m);
  EXPECT_EQ(t.ellipse.rx_m, u.ellipse.rx_m);
  EXPECT_EQ(t.ellipse.ry_m, u.ellipse.ry_m);
  EXPECT_EQ(t.spiral.length_m, u.spiral.length_m);
  EXPECT_EQ(t.spiral.radius_m, u.spiral.radius_m);
  EXPECT_EQ(t.spiral.turns, u.spiral.turns);
  EXPECT_EQ(t.rotate.axis1, u.rotate.axis1);
  EXPECT_EQ(t.rotate.angle1_rad, u.rotate.angle1_rad);
  EXPECT_EQ(t.rotate.axis2, u.rotate.axis2);
  EXPECT_EQ(t.rotate.angle2_rad, u.rotate.angle2_rad);
  EXPECT_EQ(t.laps, u.laps);
  EXPECT_EQ(a.task.wrench_d, b.task.wrench_d);
  ASSERT_EQ(a.task.wrench_schedule.size(), b.task.wrench_schedule.size());
  for (std::size_t i = 0; i < a.task.wrench_schedule.size(); ++i) {
    EXPECT_EQ(a.task.wrench_schedule[i].t_s, b.task.wrench_schedule[i].t_s);
    EXPECT_EQ(a.task.wrench_schedule[i].wrench, b.task.wrench_schedule[i].wrench);
  }
  ASSERT_EQ(a.faults.size(), b.faults.size());
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    const FaultSpec &p = a.faults[i], &q = b.faults[i];
    EXPECT_EQ(p.t_s, q.t_s);
    EXPECT_EQ(p.duration_s, q.duration_s);
    EXPECT_EQ(p.recovery_s, q.recovery_s);
    EXPECT_TRUE(p.params == q.params);  // the type and each of its parameters
  }
  const sim::SceneConfig &e = a.environment, &f = b.environment;
  EXPECT_EQ(e.table.enabled, f.table.enabled);
  EXPECT_EQ(e.table.center_m, f.table.center_m);
  EXPECT_EQ(e.table.size_m, f.table.size_m);
  EXPECT_EQ(e.table.height_m, f.table.height_m);
  EXPECT_EQ(e.table.thickness_m, f.table.thickness_m);
  EXPECT_EQ(e.table.friction, f.table.friction);
  EXPECT_EQ(e.barrel.enabled, f.barrel.enabled);
  EXPECT_EQ(e.barrel.position_m, f.barrel.position_m);
  EXPECT_EQ(e.barrel.radius_m, f.barrel.radius_m);
  EXPECT_EQ(e.barrel.height_m, f.barrel.height_m);
  EXPECT_EQ(e.barrel.mass_kg, f.barrel.mass_kg);
  EXPECT_EQ(e.barrel.friction, f.barrel.friction);
  EXPECT_EQ(e.barrel.contact_friction, f.barrel.contact_friction);
  EXPECT_EQ(e.perturbation.enabled, f.perturbation.enabled);
  EXPECT_EQ(e.perturbation.time_s, f.perturbation.time_s);
  EXPECT_EQ(e.perturbation.duration_s, f.perturbation.duration_s);
  EXPECT_EQ(e.perturbation.force_N, f.perturbation.force_N);
  const sim::HumanConfig &h = a.human, &g = b.human;
  EXPECT_EQ(h.enabled, g.enabled);
  EXPECT_EQ(h.stiffness_N_per_m, g.stiffness_N_per_m);
  EXPECT_EQ(h.damping_Ns_per_m, g.damping_Ns_per_m);
  EXPECT_EQ(h.max_force_N, g.max_force_N);
  EXPECT_EQ(h.path_m, g.path_m);
  EXPECT_EQ(h.speed_mps, g.speed_mps);
  EXPECT_EQ(h.start_time_s, g.start_time_s);
  EXPECT_EQ(h.noise_N, g.noise_N);
  EXPECT_EQ(h.noise_time_constant_s, g.noise_time_constant_s);
  const sim::WorldConfig &w = ra.world, &x = rb.world;
  EXPECT_EQ(w.model_path, x.model_path);
  EXPECT_EQ(w.scene_xml, x.scene_xml);
  EXPECT_EQ(w.timestep_s, x.timestep_s);
  EXPECT_EQ(w.control_period_s, x.control_period_s);
  EXPECT_EQ(w.ft_rate_hz, x.ft_rate_hz);
  EXPECT_EQ(w.actuation.latency_ticks, x.actuation.latency_ticks);
  EXPECT_EQ(w.actuation.base_accel_limit, x.actuation.base_accel_limit);
  EXPECT_EQ(w.actuation.arm_accel_limit, x.actuation.arm_accel_limit);
  EXPECT_EQ(w.actuation.servo_frequency_hz, x.actuation.servo_frequency_hz);
  EXPECT_EQ(w.actuation.servo_damping_ratio, x.actuation.servo_damping_ratio);
  EXPECT_EQ(w.noise.enabled, x.noise.enabled);
  EXPECT_EQ(w.noise.mocap_position_m, x.noise.mocap_position_m);
  EXPECT_EQ(w.noise.mocap_yaw_rad, x.noise.mocap_yaw_rad);
  EXPECT_EQ(w.noise.ft_force_N, x.noise.ft_force_N);
  EXPECT_EQ(w.noise.ft_torque_Nm, x.noise.ft_torque_Nm);
  EXPECT_EQ(w.noise.ft_bias_force_N, x.noise.ft_bias_force_N);
  EXPECT_EQ(w.noise.ft_bias_torque_Nm, x.noise.ft_bias_torque_Nm);
  EXPECT_EQ(w.seed, x.seed);
  EXPECT_EQ(a.sim.model_path, b.sim.model_path);
  EXPECT_EQ(a.sim.scene_xml, b.sim.scene_xml);
  const LidarSettings &l = a.lidar, &m = b.lidar;
  EXPECT_EQ(l.explicit_enabled, m.explicit_enabled);
  EXPECT_EQ(l.explicit_noise, m.explicit_noise);
  EXPECT_EQ(ra.lidar_enabled, rb.lidar_enabled);
  EXPECT_EQ(ra.lidar.noise_enabled, rb.lidar.noise_enabled);
  EXPECT_EQ(ra.lidar.seed, rb.lidar.seed);
  EXPECT_EQ(l.sensor.rate_hz, m.sensor.rate_hz);
  EXPECT_EQ(l.sensor.noise_std_m, m.sensor.noise_std_m);
  EXPECT_EQ(l.sensor.range_max_m, m.sensor.range_max_m);
  EXPECT_EQ(l.extraction.method, m.extraction.method);
  EXPECT_EQ(l.extraction.clusters.max_distance_m, m.extraction.clusters.max_distance_m);
  EXPECT_EQ(l.extraction.buckets.max_distance_m, m.extraction.buckets.max_distance_m);
  EXPECT_EQ(l.extraction.clusters.gap_m, m.extraction.clusters.gap_m);
  EXPECT_EQ(l.extraction.clusters.max_object_size_m, m.extraction.clusters.max_object_size_m);
  EXPECT_EQ(l.extraction.buckets.num_buckets, m.extraction.buckets.num_buckets);
  EXPECT_EQ(l.extraction.buckets.obstacle_radius_m, m.extraction.buckets.obstacle_radius_m);
  EXPECT_EQ(l.capacity, m.capacity);
  EXPECT_EQ(l.memory_s, m.memory_s);
  EXPECT_EQ(l.inflation_m, m.inflation_m);
  ASSERT_EQ(a.environment.obstacles.size(), b.environment.obstacles.size());
  for (std::size_t i = 0; i < a.environment.obstacles.size(); ++i) {
    EXPECT_EQ(a.environment.obstacles[i].position_m, b.environment.obstacles[i].position_m);
    EXPECT_EQ(a.environment.obstacles[i].radius_m, b.environment.obstacles[i].radius_m);
    EXPECT_EQ(a.environment.obstacles[i].height_m, b.environment.obstacles[i].height_m);
  }
  EXPECT_EQ(a.outputs.timeseries, b.outputs.timeseries);
  EXPECT_EQ(a.outputs.metrics, b.outputs.metrics);
  EXPECT_EQ(a.outputs.timeseries_every, b.outputs.timeseries_every);
}

Scenario Load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return LoadScenarioString(yaml, "test.yaml", overrides);
}

// The message of the ScenarioError that loading `yaml` throws ("" and a failure if none).
std::string Error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Load(yaml, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

class TempDir {
 public:
  TempDir() {
    path_ =
        fs::temp_directory_path() /
        ("mm_scenario_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---- Defaults ------------------------------------------------------------------------------

TEST(ScenarioDefaults, EmptyFileGivesTheStructDefaults) {
  const Scenario s = Load("");
  Scenario expected;  // the structs' defaults: the paper's values
  expected.name = "test";
  expected.source = "test.yaml";
  ExpectSame(s, expected);
  EXPECT_EQ(s.source, "test.yaml");
  // Spot checks that the defaults are what the structs say (not restated numbers).
  EXPECT_EQ(s.controller.Q_diag, control::ControllerConfig{}.Q_diag);
  EXPECT_EQ(s.task.trajectory.type, control::TrajectoryConfig{}.type);
  EXPECT_EQ(s.sim.timestep_s, sim::WorldConfig{}.timestep_s);
  EXPECT_EQ(s.robot.arm, HomeArm("standard"));
  EXPECT_EQ(s.robot.arm_name, "standard");
}

TEST(ScenarioDefaults, EmptyMapAndCommentsOnly) {
  ExpectSame(Load("{}"), Load(""));
  ExpectSame(Load("# nothing here\n"), Load(""));
}

TEST(ScenarioDefaults, NameDefaultsToFileStem) {
  TempDir dir;
  const std::string path = dir.Write("paper/figure8_full_pose.yaml", "duration_s: 1\n");
  const Scenario s = LoadScenarioFile(path);
  EXPECT_EQ(s.name, "figure8_full_pose");
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(LoadScenarioString("", "<string>").name, "scenario");
}

TEST(ScenarioDefaults, Homes) {
  EXPECT_THAT(HomeNames(), ::testing::ElementsAre("standard", "push", "push_low"));
  control::Vector6d push;
  push << 0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708;
  EXPECT_EQ(HomeArm("push"), push);
  EXPECT_THROW(HomeArm("nope"), std::invalid_argument);
}

// ---- Every key, one test per section --------------------------------------------------------

TEST(ScenarioParse, TopLevel) {
  const Scenario s = Load(R"(
name: figure8_full_pose
description: "Table I, Figure 8, full pose"
duration_s: 12.5
seed: 18446744073709551615
)");
  EXPECT_EQ(s.name, "figure8_full_pose");
  EXPECT_EQ(s.description, "Table I, Figure 8, full pose");
  EXPECT_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(DeriveRunConfigs(s).world.seed, s.seed);
  EXPECT_EQ(DeriveRunConfigs(s).lidar.seed, s.seed);
}

TEST(ScenarioParse, Robot) {
  Scenario s = Load("robot: {base: [-2, 0.5, 0.1], arm: push_low}");
  EXPECT_EQ(s.robot.base, Eigen::Vector3d(-2, 0.5, 0.1));
  EXPECT_EQ(s.robot.arm, HomeArm("push_low"));
  EXPECT_EQ(s.robot.arm_name, "push_low");
  s = Load("robot: {arm: [0.1, -1.5, 1, 0, 0.5, -0.5]}");
  control::Vector6d arm;
  arm << 0.1, -1.5, 1, 0, 0.5, -0.5;
  EXPECT_EQ(s.robot.arm, arm);
  EXPECT_EQ(s.robot.arm_name, "");
}

TEST(ScenarioParse, Controller) {
  const Scenario s = Load(R"(
controller:
  Q: [1, 1, 1, 0, 0, 0]
  R: 2
  Kp: [1, 1, 0, 1, 1, 1]
  Kf: [0, 0, 0.005, 0, 0, 0]
  max_force_error_N: 50
  max_torque_error_Nm: 3
  bounds: {base: [0.4, 0.3, 0.2], arm_radps: 0.1}
  manipulability: {mode: constraint, weight: 0.5}
  obstacles: {enabled: false, influence_m: 1.5, safety_m: 0.2, xi_mps: 0.5, base_radius_m: 0.55, max_rows: 10}
  joint_limits:
    enabled: false
    influence_rad: 0.4
    safety_rad: 0.1
    xi_radps: 0.2
    q_min_rad: [-2, -4, -3, -6, -6, -6]
    q_max_rad: [2, -0.5, 3, 6, 6, 6]
  push: {speed_mps: 0.1, alpha_push: -1, alpha_f_per_tick: 0.02, f_threshold_N: 3, goal_m: [4, 1],
         goal_tolerance_m: 0.05}
  qp: {max_iterations: 50, warm_start: false}
)");
  const control::ControllerConfig c = DeriveRunConfigs(s).controller;
  control::Vector6d v6;
  v6 << 1, 1, 1, 0, 0, 0;
  EXPECT_EQ(c.Q_diag, v6);
  EXPECT_EQ(c.R_diag, control::Vector9d::Constant(2.0));
  v6 << 1, 1, 0, 1, 1, 1;
  const control::Matrix6d kp = v6.asDiagonal();
  EXPECT_EQ(c.pose.Kp, kp);
  EXPECT_EQ(c.admittance.Kp, kp);
  EXPECT_EQ(c.push.Kp, kp);
  v6 << 0, 0, 0.005, 0, 0, 0;
  EXPECT_EQ(c.admittance.Kf, control::Matrix6d(v6.asDiagonal()));
  EXPECT_EQ(c.admittance.max_force_error_N, 50);
  EXPECT_EQ(c.admittance.max_torque_error_Nm, 3);
  control::Vector9d u;
  u << 0.4, 0.3, 0.2, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1;
  EXPECT_EQ(c.bounds.u_max, u);
  EXPECT_EQ(c.bounds.u_min, -u);
  EXPECT_EQ(c.manipulability, control::ManipulabilityMode::kConstraint);
  EXPECT_EQ(c.manipulability_weight, 0.5);
  EXPECT_FALSE(c.avoid_obstacles);
  EXPECT_EQ(c.obstacles.gains.influence_m, 1.5);
  EXPECT_EQ(c.obstacles.gains.safety_m, 0.2);
  EXPECT_EQ(c.obstacles.gains.xi, 0.5);
  EXPECT_EQ(c.obstacles.footprint.base_radius_m, 0.55);
  EXPECT_EQ(c.max_obstacle_rows, 10);
  EXPECT_FALSE(c.limit_joints);
  EXPECT_EQ(c.joint_limits.influence, 0.4);
  EXPECT_EQ(c.joint_limits.safety, 0.1);
  EXPECT_EQ(c.joint_limits.xi, 0.2);
  EXPECT_EQ(c.joint_limits.q_min[1], -4);
  EXPECT_EQ(c.joint_limits.q_max[1], -0.5);
  EXPECT_EQ(c.push.v_push, 0.1);
  EXPECT_EQ(c.push.alpha_push, -1);
  EXPECT_EQ(c.push.alpha_f, 0.02);
  EXPECT_EQ(c.push.f_threshold_N, 3);
  EXPECT_EQ(c.push.goal_xy_m, Eigen::Vector2d(4, 1));
  EXPECT_EQ(c.push.goal_tolerance_m, 0.05);
  EXPECT_EQ(c.qp.max_iterations, 50);
  EXPECT_FALSE(c.qp.warm_start);
}

TEST(ScenarioParse, ControllerScalarGainsAndModes) {
  const Scenario s = Load("controller: {Q: 10, manipulability: {mode: objective}}");
  EXPECT_EQ(s.controller.Q_diag, control::Vector6d::Constant(10));
  EXPECT_EQ(s.controller.manipulability, control::ManipulabilityMode::kObjective);
  EXPECT_EQ(Load("controller: {manipulability: {mode: off}}").controller.manipulability,
            control::ManipulabilityMode::kOff);
  EXPECT_TRUE(
      std::isinf(Load("controller: {max_torque_error_Nm: .inf}").controller.max_torque_error_Nm));
}

TEST(ScenarioParse, Task) {
  const Scenario s = Load(R"(
task:
  mode: admittance
  wrench_d: [0, 0, -10, 0, 0, 0]
  trajectory:
    type: rotate
    duration_s: 15
    line: {offset_m: [4, 0, 0], segments: 3}
    sine: {length_m: 2, amplitude_m: 0.5, cycles: 2}
    figure8: {radius_m: 0.3}
    square: {side_m: 0.8}
    ellipse: {rx_m: 0.25, ry_m: 0.45}
    spiral: {length_m: 2.5, radius_m: 0.4, turns: 3}
    rotate:
      axis1: [0, 1, 0]
      angle1_rad: 1
      axis2: [1, 0, 0]
      angle2_rad: -1
)");
  EXPECT_EQ(s.task.mode, control::TaskMode::kAdmittance);
  EXPECT_EQ(DeriveRunConfigs(s).controller.task, control::TaskMode::kAdmittance);
  control::Vector6d w;
  w << 0, 0, -10, 0, 0, 0;
  EXPECT_EQ(s.task.wrench_d, w);
  const control::TrajectoryConfig& t = s.task.trajectory;
  EXPECT_EQ(t.type, control::TrajectoryType::kRotate);
  EXPECT_EQ(t.duration_s, 15);
  EXPECT_EQ(t.line.offset_m, Eigen::Vector3d(4, 0, 0));
  EXPECT_EQ(t.line.segments, 3);
  EXPECT_EQ(t.sine.length_m, 2);
  EXPECT_EQ(t.sine.amplitude_m, 0.5);
  EXPECT_EQ(t.sine.cycles, 2);
  EXPECT_EQ(t.figure8.radius_m, 0.3);
  EXPECT_EQ(t.square.side_m, 0.8);
  EXPECT_EQ(t.ellipse.rx_m, 0.25);
  EXPECT_EQ(t.ellipse.ry_m, 0.45);
  EXPECT_EQ(t.spiral.length_m, 2.5);
  EXPECT_EQ(t.spiral.radius_m, 0.4);
  EXPECT_EQ(t.spiral.turns, 3);
  EXPECT_EQ(t.rotate.axis1, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(t.rotate.angle1_rad, 1);
  EXPECT_EQ(t.rotate.axis2, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(t.rotate.angle2_rad, -1);
}

TEST(ScenarioParse, EveryTrajectoryTypeAndMode) {
  for (const char* type :
       {"line", "sine", "figure8", "square", "ellipse", "spiral", "rotate", "point"}) {
    const Scenario s = Load(std::string("task: {trajectory: {type: ") + type + "}}");
    EXPECT_EQ(control::ToString(s.task.trajectory.type), type);
  }
  for (const char* mode : {"pose", "admittance", "push"}) {
    EXPECT_EQ(control::ToString(Load(std::string("task: {mode: ") + mode + "}").task.mode), mode);
  }
}

TEST(ScenarioParse, Sim) {
  TempDir dir;
  dir.Write("models/robot.xml", "<mujoco/>");
  const std::string path = dir.Write("s.yaml", R"(
sim:
  model_path: models/robot.xml
  scene_xml: <geom type="cylinder" size="0.1 0.5" pos="1 0 0.5"/>
  timestep_s: 0.001
  latency_ticks: 2
  base_accel_limit: [2, 2, 1.5]
  arm_accel_limit_radps2: 4
  servo_frequency_hz: 20
  servo_damping_ratio: 0.7
  ft_rate_hz: 63
)");
  const Scenario s = LoadScenarioFile(path);
  // Relative to the scenario file, stored absolute so the written scenario.yaml works anywhere.
  EXPECT_EQ(fs::path(s.sim.model_path),
            fs::absolute(dir.path() / "models/robot.xml").lexically_normal());
  EXPECT_EQ(s.sim.scene_xml, "<geom type=\"cylinder\" size=\"0.1 0.5\" pos=\"1 0 0.5\"/>");
  EXPECT_EQ(s.sim.timestep_s, 0.001);
  EXPECT_EQ(s.sim.actuation.latency_ticks, 2);
  EXPECT_EQ(s.sim.actuation.base_accel_limit, Eigen::Vector3d(2, 2, 1.5));
  EXPECT_EQ(s.sim.actuation.arm_accel_limit, 4);
  EXPECT_EQ(s.sim.actuation.servo_frequency_hz, 20);
  EXPECT_EQ(s.sim.actuation.servo_damping_ratio, 0.7);
  EXPECT_EQ(s.sim.ft_rate_hz, 63);
  // The run's world gets them, with the seed, the noise and the control period.
  const sim::WorldConfig w = DeriveRunConfigs(s).world;
  EXPECT_EQ(w.timestep_s, 0.001);
  EXPECT_EQ(w.actuation.latency_ticks, 2);
  EXPECT_EQ(w.ft_rate_hz, 63);
  EXPECT_EQ(w.control_period_s, sim::kControlPeriodS);
  EXPECT_EQ(DeriveRunConfigs(s).controller.dt, sim::kControlPeriodS);
}

TEST(ScenarioParse, Noise) {
  const Scenario s = Load(R"(
noise:
  enabled: false
  mocap_position_m: 0.001
  mocap_yaw_rad: 0.002
  ft_force_N: [1, 2, 3]
  ft_torque_Nm: 0
  ft_bias_force_N: 0.5
  ft_bias_torque_Nm: 0.01
)");
  const sim::NoiseConfig& n = s.noise;
  EXPECT_FALSE(n.enabled);
  EXPECT_EQ(n.mocap_position_m, 0.001);
  EXPECT_EQ(n.mocap_yaw_rad, 0.002);
  EXPECT_EQ(n.ft_force_N, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(n.ft_torque_Nm, Eigen::Vector3d::Zero());
  EXPECT_EQ(n.ft_bias_force_N, 0.5);
  EXPECT_EQ(n.ft_bias_torque_Nm, 0.01);
}

TEST(ScenarioParse, Outputs) {
  const Scenario s = Load("outputs: {timeseries: false, metrics: false, timeseries_every: 5}");
  EXPECT_FALSE(s.outputs.timeseries);
  EXPECT_FALSE(s.outputs.metrics);
  EXPECT_EQ(s.outputs.timeseries_every, 5);
}

// ---- Overrides -------------------------------------------------------------------------------

TEST(ScenarioOverrides, ScalarsListsAndNewSections) {
  const Scenario s =
      Load("duration_s: 30\ncontroller: {R: 3}\n",
           {"duration_s=5", "controller.Q=[1,1,1,0,0,0]", "task.mode=push", "noise.enabled=false"});
  EXPECT_EQ(s.duration_s, 5);
  control::Vector6d q;
  q << 1, 1, 1, 0, 0, 0;
  EXPECT_EQ(s.controller.Q_diag, q);
  EXPECT_EQ(s.controller.R_diag, control::Vector9d::Constant(3));  // the file's value stays
  EXPECT_EQ(s.task.mode, control::TaskMode::kPush);
  EXPECT_FALSE(s.noise.enabled);
}

TEST(ScenarioOverrides, MapsMergeAndLaterOverridesWin) {
  const Scenario s = Load("controller: {obstacles: {influence_m: 2, xi_mps: 0.5}}",
                          {"controller.obstacles={xi_mps: 0.7}", "seed=3", "seed=4"});
  EXPECT_EQ(s.controller.obstacles.gains.influence_m, 2);  // kept from the file
  EXPECT_EQ(s.controller.obstacles.gains.xi, 0.7);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(DeriveRunConfigs(s).world.seed, 4u);
}

TEST(ScenarioOverrides, IndicesChangeOneItemOfAList) {
  const char* file =
      "controller: {Q: [10, 10, 10, 0, 0, 0]}\n"
      "environment:\n"
      "  obstacles:\n"
      "    - {position_m: [-1, -0.5], radius_m: 0.1}\n"
      "    - {position_m: [0, 0.5], radius_m: 0.1}\n";
  const Scenario s = Load(file, {"controller.Q[2]=5", "environment.obstacles[1]={radius_m: 0.2}",
                                 "environment.obstacles[0].position_m[1]=-0.6"});
  control::Vector6d q;
  q << 10, 10, 5, 0, 0, 0;
  EXPECT_EQ(s.controller.Q_diag, q);
  ASSERT_EQ(s.environment.obstacles.size(), 2u);
  EXPECT_EQ(s.environment.obstacles[0].position_m, Eigen::Vector2d(-1, -0.6));
  EXPECT_EQ(s.environment.obstacles[0].radius_m, 0.1);
  EXPECT_EQ(s.environment.obstacles[1].position_m, Eigen::Vector2d(0, 0.5));  // merged, kept
  EXPECT_EQ(s.environment.obstacles[1].radius_m, 0.2);
}

TEST(ScenarioErrors, BadSetIndex) {
  const char* file = "controller: {Q: 1}\nenvironment: {obstacles: [{position_m: [1, 0]}]}\n";
  EXPECT_THAT(Error(file, {"environment.obstacles[1].radius_m=0.2"}),
              HasSubstr("--set environment.obstacles[1].radius_m=0.2: environment.obstacles: no "
                        "item [1], the list has 1 item"));
  EXPECT_THAT(Error(file, {"controller.Q[0]=1"}),
              HasSubstr("--set controller.Q[0]=1: controller.Q: expected a list to take item [0] "
                        "of, found 1"));
  EXPECT_THAT(Error(file, {"controller[0]=1"}),
              HasSubstr("controller: expected a list to take item [0] of, found a map"));
  EXPECT_THAT(Error(file, {"environment.obstacles[0]={radius_m: -1}"}),
              HasSubstr("--set environment.obstacles[0]={radius_m: -1}: "
                        "environment.obstacles[0].radius_m: expected a finite number > 0"));
  for (const char* bad : {"controller.Q[x]=1", "controller.Q[]=1", "controller.Q[1=1",
                          "controller.Q[1]x=1", "[0]=1", "controller.Q[1234567]=1"}) {
    EXPECT_THAT(Error(file, {bad}), HasSubstr("expected key.path=value with keys")) << bad;
  }
}

TEST(ScenarioOverrides, AppliedBeforeValidation) {
  // The file alone is invalid (safety >= influence); the override makes it valid.
  EXPECT_NO_THROW(
      Load("controller: {obstacles: {safety_m: 1.2}}", {"controller.obstacles.influence_m=2"}));
}

// ---- ToYaml ---------------------------------------------------------------------------------

std::string StripComments(const std::string& yaml) {
  std::string out, line;
  std::istringstream in(yaml);
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    out += line + "\n";
  }
  return out;
}

TEST(ScenarioToYaml, DefaultsRoundTrip) {
  const Scenario a = Load("");
  const Scenario b = LoadScenarioString(ToYaml(a), "effective.yaml");
  ExpectSame(a, b);
}

TEST(ScenarioToYaml, EverythingRoundTrips) {
  const std::string yaml = R"(
name: rt
description: "quotes \" and: colons, #hash"
duration_s: 0.1
seed: 42
robot: {base: [0.1, -0.2, 0.3], arm: [0.1, -1.5, 1, 0, 0.5, -0.5]}
controller:
  Q: [1, 2, 3, 0, 0.1, 0.2]
  R: [1, 2, 3, 4, 5, 6, 7, 8, 9.5]
  Kp: [1, 1, 0, 1, 1, 1]
  Kf: [0, 0, 0.005, 0, 0, 0]
  max_torque_error_Nm: 2
  bounds: {base: [0.1, 0.2, 0.3], arm_radps: [0.1, 0.2, 0.3, 0.1, 0.2, 0.3]}
  manipulability: {mode: objective, weight: 0.3333333333333333}
  obstacles: {enabled: false, max_rows: 3}
  joint_limits: {influence_rad: 0.35}
  push: {goal_m: [2, -1]}
  qp: {max_iterations: 7}
task: {mode: push, wrench_d: [1, 2, 3, 4, 5, 6], trajectory: {type: spiral, spiral: {turns: 0.1}}}
sim:
  timestep_s: 0.001
  latency_ticks: 3
  scene_xml: |
    <body name="barrel" pos="1 0 0">
      <geom type="cylinder" size="0.28 0.425"/>
    </body>
noise: {ft_force_N: [0.1, 0.2, 0.3]}
outputs: {timeseries_every: 10}
)";
  const Scenario a = Load(yaml, {"controller.manipulability.weight=0.1"});
  const std::string written = ToYaml(a);
  const Scenario b = LoadScenarioString(written, "effective.yaml");
  ExpectSame(a, b);
  EXPECT_EQ(b.controller.manipulability_weight, 0.1);
  EXPECT_EQ(StripComments(ToYaml(b)), StripComments(written));
  EXPECT_THAT(written, HasSubstr("# Loaded from: test.yaml"));
}

TEST(ScenarioToYaml, ContactSectionsRoundTrip) {
  const std::string yaml = R"(
task:
  mode: admittance
  trajectory: {type: ellipse, duration_s: 60, laps: 3}
  wrench_schedule:
    - {t_s: 0, wrench: [0, 0, -5, 0, 0, 0]}
    - {t_s: 8.5, wrench: [0, 0, -10, 0, 0, 0.25]}
environment:
  table: {enabled: true, center_m: [1.1, 0.15], size_m: [0.8, 1.2], height_m: 0.59,
          thickness_m: 0.05, friction: 0.3}
  barrel: {enabled: true, position_m: [0.3, -0.1], radius_m: 0.3, height_m: 0.9, mass_kg: 9,
           friction: 0.35, contact_friction: 0.2}
  perturbation: {enabled: true, time_s: 8, duration_s: 0.25, force_N: [0, 25, 1]}
human:
  enabled: true
  stiffness_N_per_m: 150
  damping_Ns_per_m: 12
  max_force_N: 35
  path_m: [[1, 0, 0], [1, 0.5, 0.1]]
  speed_mps: 0.3
  start_time_s: 2
  noise_N: 1.5
  noise_time_constant_s: 0.1
)";
  const Scenario a = Load(yaml);
  EXPECT_EQ(a.task.trajectory.laps, 3);
  ASSERT_EQ(a.task.wrench_schedule.size(), 2u);
  EXPECT_EQ(a.task.wrench_schedule[1].t_s, 8.5);
  EXPECT_EQ(DesiredWrench(a.task, 0.0)[2], -5.0);
  EXPECT_EQ(DesiredWrench(a.task, 8.49)[2], -5.0);
  EXPECT_EQ(DesiredWrench(a.task, 8.5)[2], -10.0);
  EXPECT_EQ(a.environment.barrel.contact_friction, 0.2);
  ASSERT_EQ(a.human.path_m.size(), 2u);
  EXPECT_EQ(a.human.path_m[1], Eigen::Vector3d(1, 0.5, 0.1));
  const std::string written = ToYaml(a);
  const Scenario b = LoadScenarioString(written, "effective.yaml");
  ExpectSame(a, b);
  EXPECT_EQ(StripComments(ToYaml(b)), StripComments(written));
  // No schedule: wrench_d throughout.
  const Scenario c = Load("task: {wrench_d: [0, 0, -3, 0, 0, 0]}");
  EXPECT_EQ(DesiredWrench(c.task, 100.0)[2], -3.0);
}

TEST(ScenarioErrors, ContactSections) {
  EXPECT_THAT(Error("environment:\n  table: {heigth_m: 1}\n"),
              AllOf(HasSubstr("test.yaml:2:11: environment.table.heigth_m: unknown key"),
                    HasSubstr("did you mean 'height_m'?")));
  EXPECT_THAT(Error("environment:\n  table: {height_m: 0.01}\n"),
              HasSubstr("environment.table.height_m: expected height_m > thickness_m = 0.04"));
  EXPECT_THAT(Error("environment:\n  perturbation: {enabled: true}\n"),
              HasSubstr("test.yaml:2:18: environment.perturbation.enabled: expected a barrel"));
  EXPECT_THAT(Error("environment:\n  barrel: {mass_kg: 0}\n"),
              HasSubstr("environment.barrel.mass_kg: expected a finite number > 0, found 0"));
  EXPECT_THAT(Error("task:\n  wrench_schedule:\n    - {t_s: 1, wrench: [0, 0, -5, 0, 0, 0]}\n"
                    "    - {t_s: 1, wrench: [0, 0, -9, 0, 0, 0]}\n"),
              HasSubstr("test.yaml:4:8: task.wrench_schedule[1].t_s: expected t_s > 1"));
  EXPECT_THAT(Error("task:\n  wrench_schedule: [{t_s: 1}]\n"),
              HasSubstr("task.wrench_schedule[0]: expected both t_s and wrench, found no wrench"));
  EXPECT_THAT(Error("task:\n  wrench_schedule: [{t_s: 1, wrench: [1, 2]}]\n"),
              HasSubstr("task.wrench_schedule[0].wrench: expected a list of 6 numbers"));
  EXPECT_THAT(Error("task:\n  trajectory: {type: line, laps: 2}\n"),
              HasSubstr("test.yaml:2:28: task.trajectory.laps: expected 1 for a shape that does "
                        "not end where it starts"));
  EXPECT_THAT(Error("human: {max_force_N: -1}\n"),
              HasSubstr("test.yaml:1:22: human.max_force_N: expected a finite number > 0"));
  EXPECT_THAT(Error("human: {path_m: [[1, 2]]}\n"),
              HasSubstr("human.path_m[0]: expected a list of 3 numbers"));
}

// Every file under scenarios/: load, write, load again; every field agrees, and the second write
// is the first, text for text.
TEST(ScenarioToYaml, EveryScenarioFileRoundTrips) {
  const char* source = std::getenv("MMSIM_SOURCE_DIR");  // set by ctest
  ASSERT_NE(source, nullptr) << "MMSIM_SOURCE_DIR is not set (run through ctest)";
  int files = 0;
  for (const fs::path& path : mm::test::ScenarioFilesUnder(fs::path(source) / "scenarios")) {
    SCOPED_TRACE(path.string());
    ++files;
    const Scenario a = LoadScenarioFile(path.string());
    const std::string written = ToYaml(a);
    const Scenario b = LoadScenarioString(written, path.string());
    ExpectSame(a, b);
    EXPECT_EQ(ToYaml(b), written);
  }
  EXPECT_GE(files, 28);
}

TEST(ScenarioToYaml, NamedHomeStaysNamed) {
  const std::string written = ToYaml(Load("robot: {arm: push}"));
  EXPECT_THAT(written, HasSubstr("  arm: push\n"));
}

TEST(ScenarioToYaml, RefusesWhatTheSchemaCannotSay) {
  Scenario s = Load("");
  // One YAML key (lidar.max_distance_m) sets both extraction methods' member.
  s.lidar.extraction.buckets.max_distance_m = 5.0;
  EXPECT_THROW(ToYaml(s), std::invalid_argument);
}

// ---- One test per class of mistake ----------------------------------------------------------

TEST(ScenarioErrors, UnknownKey) {
  const std::string e = Error("duration_s: 1\nfoo: 2\n");
  EXPECT_THAT(e, AllOf(HasSubstr("test.yaml:2:1: foo: unknown key 'foo' at the top level"),
                       HasSubstr("[valid: name, description, duration_s, seed, robot, "
                                 "controller, task, sim, noise, environment, human, outputs, "
                                 "lidar, faults]")));
  EXPECT_THAT(e, Not(HasSubstr("did you mean")));
}

TEST(ScenarioErrors, TypoWithSuggestion) {
  const std::string e = Error("controller:\n  Qx: [1, 1, 1, 1, 1, 1]\n");
  EXPECT_THAT(e, AllOf(HasSubstr("test.yaml:2:3: controller.Qx: unknown key 'Qx' in controller; "
                                 "did you mean 'Q'?"),
                       HasSubstr("[valid: Q, R, Kp, Kf,")));
  EXPECT_THAT(Error("task: {trajectory: {figure8: {radius: 0.3}}}"),
              HasSubstr("did you mean 'radius_m'?"));
  EXPECT_THAT(Error("task: {trajectory: {figure_8: {radius_m: 0.3}}}"),
              HasSubstr("did you mean 'figure8'?"));
  EXPECT_THAT(Error("controller: {kp: 1}"), HasSubstr("did you mean 'Kp'?"));
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_THAT(
      Error("duration_s: thirty\n"),
      HasSubstr("test.yaml:1:13: duration_s: expected a finite number > 0, found 'thirty'"));
  EXPECT_THAT(Error("duration_s: \"30\"\n"),
              HasSubstr("duration_s: expected a finite number > 0, found the string \"30\""));
  EXPECT_THAT(Error("controller: [1, 2]\n"),
              HasSubstr("test.yaml:1:13: controller: expected a map with keys Q, R, Kp"));
  EXPECT_THAT(Error("noise: {enabled: yes}\n"),
              HasSubstr("noise.enabled: expected true or false, found 'yes'"));
  EXPECT_THAT(Error("sim: {latency_ticks: 1.5}\n"),
              HasSubstr("sim.latency_ticks: expected an integer in [1, 16], found 1.5"));
  EXPECT_THAT(
      Error("duration_s:\n"),
      HasSubstr("test.yaml:1:1: duration_s: expected a finite number > 0, found nothing (null)"));
}

TEST(ScenarioErrors, WrongListLength) {
  EXPECT_THAT(Error("controller:\n  R: [1, 1, 1]\n"),
              HasSubstr("test.yaml:2:6: controller.R: expected a list of 9 numbers or one number "
                        "for all (each a finite number > 0), found a list of 3"));
  EXPECT_THAT(Error("robot: {base: [0, 0]}"),
              HasSubstr("robot.base: expected a list of 3 numbers (each a finite number in "
                        "[-10000, 10000]), found a list of 2"));
}

TEST(ScenarioErrors, OutOfRange) {
  EXPECT_THAT(Error("duration_s: -1\n"),
              HasSubstr("test.yaml:1:13: duration_s: expected a finite number > 0, found -1"));
  EXPECT_THAT(Error("controller:\n  R: [1, 1, 1, 0, 1, 1, 1, 1, 1]\n"),
              HasSubstr("test.yaml:2:16: controller.R[3]: expected a finite number > 0, found 0"));
  EXPECT_THAT(Error("controller: {Q: -1}"),
              HasSubstr("controller.Q: expected a finite number >= 0, found -1"));
  EXPECT_THAT(Error("controller: {Q: [1, 1, .nan, 1, 1, 1]}"),
              HasSubstr("controller.Q[2]: expected a finite number >= 0, found .nan"));
  EXPECT_THAT(Error("sim: {latency_ticks: 0}"),
              HasSubstr("sim.latency_ticks: expected an integer in [1, 16], found 0"));
  EXPECT_THAT(
      Error("controller: {push: {alpha_push: 0.5}}"),
      HasSubstr("controller.push.alpha_push: expected a finite number in [-1, 0], found 0.5"));
  EXPECT_THAT(Error("controller:\n  obstacles: {influence_m: 0.5, safety_m: 0.6}\n"),
              HasSubstr("test.yaml:2:33: controller.obstacles.safety_m: expected safety_m < "
                        "influence_m = 0.5, found 0.6"));
  EXPECT_THAT(Error("robot:\n  arm: [0, 0.5, 0, 0, 0, 0]\n"),
              HasSubstr("test.yaml:2:12: robot.arm[1]: expected shoulder_lift within the "
                        "controller's position limits [-3.9269908169872414, "
                        "-0.7853981633974483] rad, found 0.5"));
  EXPECT_THAT(Error("seed: -1"),
              HasSubstr("seed: expected an integer in [0, 18446744073709551615], found -1"));
}

TEST(ScenarioErrors, UnknownEnumValue) {
  EXPECT_THAT(Error("task:\n  mode: pse\n"),
              HasSubstr("test.yaml:2:9: task.mode: expected a task mode, found 'pse'; did you "
                        "mean 'pose'? [valid: pose, admittance, push]"));
  EXPECT_THAT(Error("task: {trajectory: {type: circle}}"),
              HasSubstr("task.trajectory.type: expected a trajectory type, found 'circle' "
                        "[valid: line, sine, figure8, square, ellipse, spiral, rotate, point]"));
  EXPECT_THAT(Error("controller: {manipulability: {mode: on}}"),
              HasSubstr("[valid: off, objective, constraint]"));
}

TEST(ScenarioErrors, UnknownHomeName) {
  EXPECT_THAT(Error("robot:\n  arm: standart\n"),
              HasSubstr("test.yaml:2:8: robot.arm: expected a home name or a list of 6 joint "
                        "angles (rad), found 'standart'; did you mean 'standard'? [valid: "
                        "standard, push, push_low]"));
}

TEST(ScenarioErrors, BadTimestep) {
  EXPECT_THAT(Error("sim:\n  timestep_s: 0.003\n"),
              HasSubstr("test.yaml:2:15: sim.timestep_s: expected a physics step that divides "
                        "the control period 0.008 s (e.g. 0.001, 0.002, 0.004), found 0.003"));
  EXPECT_THAT(Error("sim: {timestep_s: 0.016}"),
              HasSubstr("sim.timestep_s: expected a physics step"));
  EXPECT_NO_THROW(Load("sim: {timestep_s: 0.004}"));
}

TEST(ScenarioErrors, YamlSyntaxError) {
  const std::string e = Error("duration_s: 1\ncontroller: {Q: [1, 2\nseed: 3\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:"));
  EXPECT_THAT(e, HasSubstr(": YAML syntax error: "));
  try {
    Load("a: 1\n  b: 2\n");
    ADD_FAILURE();
  } catch (const ScenarioError& err) {
    EXPECT_EQ(err.line(), 2);
    EXPECT_EQ(err.file(), "test.yaml");
    EXPECT_THAT(err.what(), HasSubstr("test.yaml:2:"));
  }
}

TEST(ScenarioErrors, BadSetSyntax) {
  EXPECT_THAT(Error("", {"controller.Q"}),
              HasSubstr("--set controller.Q: expected key.path=value, found no '='"));
  EXPECT_THAT(Error("", {"=1"}),
              HasSubstr("--set =1: expected key.path=value, found an empty key path"));
  EXPECT_THAT(Error("", {"controller..Q=1"}),
              HasSubstr("--set controller..Q=1: expected key.path=value with keys"));
  EXPECT_THAT(Error("", {"controller.Q=[1, 2"}),
              HasSubstr("--set controller.Q=[1, 2: the value is not valid YAML"));
}

TEST(ScenarioErrors, BadSetKeyOrValueNamesTheOverride) {
  EXPECT_THAT(Error("controller: {R: 1}\n", {"controller.Qx=1"}),
              HasSubstr("--set controller.Qx=1: unknown key 'Qx' in controller; did you mean "
                        "'Q'? [valid: Q, R,"));
  EXPECT_THAT(Error("", {"controler.Q=1"}),
              HasSubstr("--set controler.Q=1: controler: unknown key 'controler' at the top "
                        "level; did you mean 'controller'?"));
  EXPECT_THAT(Error("", {"controller.R=0"}),
              HasSubstr("--set controller.R=0: expected a finite number > 0, found 0"));
  EXPECT_THAT(Error("", {"controller.obstacles={xi_mps: -1}"}),
              HasSubstr("--set controller.obstacles={xi_mps: -1}: controller.obstacles.xi_mps: "
                        "expected a finite number > 0, found -1"));
  EXPECT_THAT(Error("duration_s: 3\n", {"duration_s.x=1"}),
              HasSubstr("--set duration_s.x=1: duration_s: expected a map to set 'x' in, found 3"));
}

TEST(ScenarioErrors, DuplicateKey) {
  EXPECT_THAT(Error("seed: 1\nduration_s: 2\nseed: 3\n"),
              HasSubstr("test.yaml:3:1: seed: duplicate key 'seed' (first at line 1)"));
  // The file's mistake even when a --set writes the same key.
  EXPECT_THAT(Error("seed: 1\nduration_s: 2\nseed: 3\n", {"seed=4"}),
              HasSubstr("test.yaml:3:1: seed: duplicate key 'seed' (first at line 1)"));
}

TEST(ScenarioErrors, SimSectionTheWorldWouldRefuse) {
  EXPECT_THAT(Error("", {"sim.latency_ticks=17"}),
              HasSubstr("--set sim.latency_ticks=17: expected an integer in [1, 16], found 17"));
  // 10 Hz servo, 8 ms step: omega h = 0.50 > 0.3.
  EXPECT_THAT(
      Error("sim:\n  timestep_s: 0.008\n"),
      HasSubstr("test.yaml:2:3: sim.timestep_s: WorldConfig.timestep_s: expected omega h = 2 pi "
                "servo_frequency_hz timestep_s <= 0.3 (the explicit servo may go unstable; lower "
                "the timestep or the servo frequency), found servo_frequency_hz = 10 Hz with "
                "timestep_s = 0.008 s: omega h = 0.502655"));
}

TEST(ScenarioErrors, IndexIntoADefaultSaysToGiveTheWholeValue) {
  EXPECT_THAT(Error("", {"controller.R[2]=5"}),
              HasSubstr("--set controller.R[2]=5: controller.R: expected a list to take item [2] "
                        "of, found nothing (null) (an index changes an item of a list written in "
                        "the file or an earlier --set; give the whole value instead: --set "
                        "controller.R=[...])"));
  EXPECT_THAT(Error("controller: {R: 1}\n", {"controller={[1]: 2}"}),
              HasSubstr("--set controller={[1]: 2}: controller: expected key names in the map, "
                        "found a list of 1"));
}

TEST(ScenarioErrors, SpecialFilesAreRefusedBeforeReading) {
  try {
    LoadScenarioFile("/dev/zero");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: expected a scenario file, found a special file"));
  }
}

TEST(ScenarioErrors, CrossFieldChecks) {
  EXPECT_THAT(
      Error("task: {trajectory: {rotate: {axis1: [0, 0, 0]}}}"),
      HasSubstr("task.trajectory.rotate.axis1: expected a non-zero axis, found a list of 3"));
  EXPECT_THAT(Error("controller:\n  joint_limits: {q_min_rad: [0, 0, 0, 0, 0, 0], q_max_rad: [0, "
                    "0, 0, 0, 0, 0]}\n"),
              HasSubstr("test.yaml:2:61: controller.joint_limits.q_max_rad[0]: expected "
                        "q_max_rad[0] > q_min_rad[0] + 2 safety_rad = 0.1, found 0"));
}

TEST(ScenarioErrors, ControlRulesAreTheReadersToo) {
  // mm::control wants an axis of norm >= 1e-9; the reader walks the same declaration, so the
  // error names the file, the line and the key itself.
  EXPECT_THAT(Error("task:\n  trajectory: {rotate: {axis1: [1e-12, 0, 0]}}\n"),
              HasSubstr("test.yaml:2:25: task.trajectory.rotate.axis1: expected an axis of norm "
                        ">= 1e-9 (a shorter one has no reliable direction), found norm 1e-12"));
}

TEST(ScenarioErrors, FileProblems) {
  TempDir dir;
  const std::string missing = (dir.path() / "missing.yaml").string();
  try {
    LoadScenarioFile(missing);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing + ": cannot open scenario file"));
  }
  const std::string bad = dir.Write("bad.yaml", "name: x\nsim: {model_path: nope.xml}\n");
  try {
    LoadScenarioFile(bad);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad + ":2:19: sim.model_path: expected an existing MJCF "
                                          "file, found \"nope.xml\""));
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 19);
    EXPECT_EQ(e.key_path(), "sim.model_path");
  }
}

TEST(ScenarioErrors, BadName) {
  EXPECT_THAT(Error("name: ../escape\n"),
              HasSubstr("test.yaml:1:1: name: expected a name of letters, digits"));
  try {
    LoadScenarioString("", "my file.yaml");
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("my file.yaml: name: the default name (the file stem) is "
                                    "not usable; set 'name:' to a name of letters"));
  }
}

// ---- Obstacles and the lidar ------------------------------------------------------------------

TEST(ScenarioObstacles, PostsAndLidarLoadAndRoundTrip) {
  const std::string yaml = R"(
environment:
  obstacles:
    - {position_m: [-1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.5], radius_m: 0.2}
lidar: {noise: false, rate_hz: 20, noise_std_m: 0.01, range_max_m: 8, method: buckets,
        max_distance_m: 1.5, gap_m: 0.3, max_object_size_m: 0.5, num_buckets: 12,
        bucket_radius_m: 0.04, capacity: 20, memory_s: 2, inflation_m: 0.02}
)";
  const Scenario a = Load(yaml);
  ASSERT_EQ(a.environment.obstacles.size(), 2u);
  EXPECT_EQ(a.environment.obstacles[0].position_m, Eigen::Vector2d(-1, -0.5));
  EXPECT_EQ(a.environment.obstacles[1].radius_m, 0.2);
  EXPECT_EQ(a.environment.obstacles[1].height_m, 1.0);  // the default
  EXPECT_TRUE(DeriveRunConfigs(a).lidar_enabled);       // obstacles exist
  EXPECT_FALSE(DeriveRunConfigs(a).lidar.noise_enabled);
  EXPECT_EQ(a.lidar.sensor.rate_hz, 20.0);
  EXPECT_EQ(a.lidar.extraction.method, control::ExtractionMethod::kBuckets);
  EXPECT_EQ(a.lidar.extraction.buckets.max_distance_m, 1.5);
  EXPECT_EQ(a.lidar.extraction.clusters.max_distance_m, 1.5);
  EXPECT_EQ(a.lidar.extraction.buckets.num_buckets, 12);
  EXPECT_EQ(a.lidar.capacity, 20);
  EXPECT_EQ(a.lidar.inflation_m, 0.02);
  const std::string written = ToYaml(a);
  const Scenario b = LoadScenarioString(written, "effective.yaml");
  ASSERT_EQ(b.environment.obstacles.size(), 2u);
  EXPECT_EQ(b.environment.obstacles[1].position_m, a.environment.obstacles[1].position_m);
  EXPECT_EQ(b.lidar.explicit_noise, a.lidar.explicit_noise);
  EXPECT_EQ(b.lidar.extraction.clusters.gap_m, 0.3);
  EXPECT_EQ(b.lidar.memory_s, 2.0);
  EXPECT_EQ(StripComments(ToYaml(b)), StripComments(written));
}

TEST(ScenarioObstacles, LidarDefaultsFollowTheSceneAndTheNoiseSwitch) {
  auto enabled = [](const Scenario& s) { return DeriveRunConfigs(s).lidar_enabled; };
  auto noise = [](const Scenario& s) { return DeriveRunConfigs(s).lidar.noise_enabled; };
  EXPECT_FALSE(enabled(Load("")));
  EXPECT_TRUE(noise(Load("")));
  EXPECT_FALSE(noise(Load("noise: {enabled: false}")));
  EXPECT_TRUE(enabled(Load("lidar: {enabled: true}")));
  EXPECT_FALSE(
      enabled(Load("environment: {obstacles: [{position_m: [1, 1]}]}\nlidar: {enabled: false}")));
  EXPECT_TRUE(enabled(Load("environment: {obstacles: [{position_m: [1, 1]}]}")));
  // Overrides give courses without a file.
  const Scenario s = Load("", {"environment.obstacles=[{position_m: [2, 0], radius_m: 0.3}]"});
  ASSERT_EQ(s.environment.obstacles.size(), 1u);
  EXPECT_TRUE(enabled(s));
  // Stored once: absent keys stay absent, and follow their key after a round trip.
  EXPECT_FALSE(Load("").lidar.explicit_enabled.has_value());
  const Scenario quiet = LoadScenarioString(ToYaml(Load("noise: {enabled: false}")), "e.yaml");
  EXPECT_FALSE(quiet.lidar.explicit_noise.has_value());
  EXPECT_FALSE(noise(quiet));
  EXPECT_TRUE(noise(LoadScenarioString(ToYaml(quiet), "e.yaml", {"noise.enabled=true"})));
}

TEST(ScenarioErrors, ObstaclesAndLidar) {
  EXPECT_THAT(Error("environment:\n  obstacles: {position_m: [1, 1]}\n"),
              HasSubstr("environment.obstacles: expected a list of {position_m"));
  EXPECT_THAT(Error("environment:\n  obstacles: [{position_m: [1, 1], radius: 1}]\n"),
              AllOf(HasSubstr("test.yaml:2:36: environment.obstacles[0].radius: unknown key"),
                    HasSubstr("did you mean 'radius_m'?")));
  EXPECT_THAT(Error("environment:\n  obstacles: [{radius_m: 0}]\n"),
              HasSubstr("environment.obstacles[0].radius_m: expected a finite number > 0"));
  EXPECT_THAT(Error("lidar: {method: kmeans}\n"),
              AllOf(HasSubstr("test.yaml:1:17: lidar.method: expected an extraction method"),
                    HasSubstr("[valid: buckets, clusters]")));
  EXPECT_THAT(Error("lidar: {capacity: 0}\n"), HasSubstr("lidar.capacity"));
  EXPECT_THAT(Error("lidar: {rate: 40}\n"),
              AllOf(HasSubstr("test.yaml:1:9: lidar.rate: unknown key"), HasSubstr("rate_hz")));
  EXPECT_THAT(Error("lidar: {inflation_m: -0.1}\n"), HasSubstr("lidar.inflation_m: expected"));
}

}  // namespace
}  // namespace mm::scenario
