// The scenario limits (src/scenario/schema/scenario_loader_limits.h, docs/scenario-reference.md): for each
// bound, an override just beyond it fails with a message naming the key and the bound, and one
// at the bound loads. And every numeric key refuses NaN and infinities.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The message of the ScenarioError that loading the empty scenario with `overrides` throws.
std::string Error(const std::vector<std::string>& overrides) {
  try {
    LoadScenarioString("", "test.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ScenarioError: ") + e.what();
  }
  return "<loaded>";
}

// A YAML list of `n` copies of `item`.
std::string ListOf(int n, const std::string& item) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + item;
  return s + "]";
}

// A schedule of `n` steps, 1 s apart.
std::string Schedule(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    s += (i ? ", " : "") + std::string("{t_s: ") + std::to_string(i) +
         ", wrench: [0, 0, -1, 0, 0, 0]}";
  }
  return s + "]";
}

// `n` posts in a row along +x, 1 m apart, away from the robot.
std::string Posts(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    s += (i ? ", " : "") + std::string("{position_m: [") + std::to_string(5 + i) +
         ", 5], radius_m: 0.1, height_m: 1}";
  }
  return s + "]";
}

struct Bound {
  std::string key;                  // named in the message
  std::vector<std::string> at;      // overrides at the bound: must load
  std::vector<std::string> beyond;  // just beyond it: must fail
  std::string bound;                // the bound as the message states it
};

std::vector<Bound> Bounds() {
  const std::string ellipse = "task.trajectory.type=ellipse";
  return {
      {"duration_s", {"duration_s=1e6"}, {"duration_s=1000000.001"}, "[0.008, 1e+06] s"},
      {"duration_s", {"duration_s=0.008"}, {"duration_s=0.0079"}, "[0.008, 1e+06] s"},
      {"task.trajectory.duration_s",
       {"task.trajectory.duration_s=1e6"},
       {"task.trajectory.duration_s=1000000.001"},
       "[0.008, 1e+06] s"},
      {"task.trajectory.duration_s",
       {"task.trajectory.duration_s=0.008"},
       {"task.trajectory.duration_s=0.0079"},
       "[0.008, 1e+06] s"},
      {"task.trajectory.laps",
       {ellipse, "task.trajectory.laps=1000"},
       {ellipse, "task.trajectory.laps=1001"},
       "[1, 1000]"},
      {"task.trajectory.laps",
       {ellipse, "task.trajectory.laps=1000", "task.trajectory.duration_s=1000"},
       {ellipse, "task.trajectory.laps=1000", "task.trajectory.duration_s=1000.001"},
       "laps * duration_s <= 1e+06 s"},
      {"task.wrench_schedule[0].t_s",
       {"task.wrench_schedule=[{t_s: 1e6, wrench: [0, 0, 0, 0, 0, 0]}]"},
       {"task.wrench_schedule=[{t_s: 1000000.001, wrench: [0, 0, 0, 0, 0, 0]}]"},
       "[0, 1e+06] s"},
      {"task.wrench_schedule",
       {"task.wrench_schedule=" + Schedule(1000)},
       {"task.wrench_schedule=" + Schedule(1001)},
       "at most 1000 steps"},
      {"sim.timestep_s", {"sim.timestep_s=1e-5"}, {"sim.timestep_s=0.99e-5"}, "at least 1e-05 s"},
      // The upper bound: the step must divide the control period (a slow servo keeps omega h).
      {"sim.timestep_s",
       {"sim.servo_frequency_hz=5", "sim.timestep_s=0.008"},
       {"sim.servo_frequency_hz=5", "sim.timestep_s=0.0081"},
       "divides the control period 0.008"},
      {"sim.ft_rate_hz", {"sim.ft_rate_hz=0.1"}, {"sim.ft_rate_hz=0.099"}, "[0.1, 10000] Hz"},
      {"sim.ft_rate_hz", {"sim.ft_rate_hz=1e4"}, {"sim.ft_rate_hz=10000.1"}, "[0.1, 10000] Hz"},
      {"lidar.rate_hz", {"lidar.rate_hz=0.1"}, {"lidar.rate_hz=0.099"}, "[0.1, 10000] Hz"},
      {"lidar.rate_hz", {"lidar.rate_hz=1e4"}, {"lidar.rate_hz=10000.1"}, "[0.1, 10000] Hz"},
      {"sim.servo_frequency_hz",
       {"sim.servo_frequency_hz=0.1"},
       {"sim.servo_frequency_hz=0.099"},
       "at least 0.1 Hz"},
      // 2 pi f h <= 0.3 at h = 2 ms: f <= 23.873 Hz.
      {"servo_frequency_hz",
       {"sim.servo_frequency_hz=23.87"},
       {"sim.servo_frequency_hz=23.88"},
       "timestep_s <= 0.3"},
      {"sim.latency_ticks", {"sim.latency_ticks=16"}, {"sim.latency_ticks=17"}, "[1, 16]"},
      {"sim.latency_ticks", {"sim.latency_ticks=1"}, {"sim.latency_ticks=0"}, "[1, 16]"},
      {"sim.servo_damping_ratio",
       {"sim.servo_damping_ratio=1e-9"},
       {"sim.servo_damping_ratio=0"},
       "> 0"},
      {"outputs.timeseries_every",
       {"outputs.timeseries_every=1000000"},
       {"outputs.timeseries_every=1000001"},
       "[1, 1000000]"},
      {"outputs.timeseries_every",
       {"outputs.timeseries_every=1"},
       {"outputs.timeseries_every=0"},
       "[1, 1000000]"},
      {"controller.obstacles.max_rows",
       {"controller.obstacles.max_rows=256"},
       {"controller.obstacles.max_rows=257"},
       "[0, 256]"},
      {"controller.qp.max_iterations",
       {"controller.qp.max_iterations=1000000"},
       {"controller.qp.max_iterations=1000001"},
       "[1, 1000000]"},
      {"lidar.capacity", {"lidar.capacity=256"}, {"lidar.capacity=257"}, "[1, 256]"},
      {"lidar.num_buckets", {"lidar.num_buckets=1081"}, {"lidar.num_buckets=1082"}, "[1, 1081]"},
      {"human.path_m",
       {"human.path_m=" + ListOf(1000, "[0, 0, 0.001]")},
       {"human.path_m=" + ListOf(1001, "[0, 0, 0.001]")},
       "at most 1000 points"},
      {"environment.obstacles",
       {"environment.obstacles=" + Posts(1000)},
       {"environment.obstacles=" + Posts(1001)},
       "at most 1000 posts"},
  };
}

TEST(ScenarioBounds, EachBoundLoadsAtTheBoundAndFailsJustBeyondIt) {
  for (const Bound& b : Bounds()) {
    EXPECT_EQ(Error(b.at), "<loaded>") << b.key << " at " << b.at.back();
    EXPECT_THAT(Error(b.beyond), AllOf(HasSubstr(b.key), HasSubstr(b.bound)))
        << b.key << " beyond " << b.beyond.back();
  }
}

TEST(ScenarioBounds, TheIssuesDurationIsRefusedWithTheLimitAndItsReason) {
  EXPECT_EQ(Error({"duration_s=1e300"}),
            "--set duration_s=1e300: expected a value in [0.008, 1e+06] s (scenario limit: one "
            "8 ms control tick to 1.25e8 ticks), found 1e300");
  // In a file: file, line, column and key.
  try {
    LoadScenarioString("name: x\nduration_s: 2e6\n", "long.yaml");
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("long.yaml:2:13: duration_s: expected a value in [0.008, "
                                    "1e+06] s"));
    EXPECT_EQ(e.key_path(), "duration_s");
  }
}

TEST(ScenarioBounds, TheServoBoundNamesTheKeyTheUserChanged) {
  EXPECT_THAT(Error({"sim.servo_frequency_hz=30"}),
              AllOf(HasSubstr("--set sim.servo_frequency_hz=30: "),
                    HasSubstr("servo_frequency_hz = 30 Hz with timestep_s = 0.002 s")));
  EXPECT_THAT(Error({"sim.timestep_s=0.004", "sim.servo_frequency_hz=15"}),
              HasSubstr("--set sim.servo_frequency_hz=15: "));
}

// Every numeric key, scalar or list, refuses .nan and +-.inf (and a literal that overflows to
// inf), whether or not it has a limit.
TEST(ScenarioBounds, EveryNumericKeyRefusesNanAndInfinity) {
  // key, and how to write one bad number X in it.
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"duration_s", "X"},
      {"robot.base", "[X, 0, 0]"},
      {"robot.arm", "[X, 0, 0, 0, 0, 0]"},
      {"controller.Q", "X"},
      {"controller.R", "X"},
      {"controller.Kp", "X"},
      {"controller.Kf", "X"},
      {"controller.max_force_error_N", "X"},
      {"controller.bounds.base", "[X, 1, 1]"},
      {"controller.bounds.arm_radps", "X"},
      {"controller.manipulability.weight", "X"},
      {"controller.obstacles.influence_m", "X"},
      {"controller.obstacles.safety_m", "X"},
      {"controller.obstacles.xi_mps", "X"},
      {"controller.obstacles.base_radius_m", "X"},
      {"controller.obstacles.max_rows", "X"},
      {"controller.joint_limits.influence_rad", "X"},
      {"controller.joint_limits.safety_rad", "X"},
      {"controller.joint_limits.xi_radps", "X"},
      {"controller.joint_limits.q_min_rad", "[X, 0, 0, 0, 0, 0]"},
      {"controller.joint_limits.q_max_rad", "[X, 0, 0, 0, 0, 0]"},
      {"controller.push.speed_mps", "X"},
      {"controller.push.alpha_push", "X"},
      {"controller.push.alpha_f_per_tick", "X"},
      {"controller.push.f_threshold_N", "X"},
      {"controller.push.goal_m", "[X, 0]"},
      {"controller.push.goal_tolerance_m", "X"},
      {"controller.qp.max_iterations", "X"},
      {"task.wrench_d", "[X, 0, 0, 0, 0, 0]"},
      {"task.wrench_schedule", "[{t_s: X, wrench: [0, 0, 0, 0, 0, 0]}]"},
      {"task.wrench_schedule", "[{t_s: 0, wrench: [0, X, 0, 0, 0, 0]}]"},
      {"task.trajectory.duration_s", "X"},
      {"task.trajectory.laps", "X"},
      {"task.trajectory.line.offset_m", "[X, 0, 0]"},
      {"task.trajectory.line.segments", "X"},
      {"task.trajectory.sine.length_m", "X"},
      {"task.trajectory.sine.amplitude_m", "X"},
      {"task.trajectory.sine.cycles", "X"},
      {"task.trajectory.figure8.radius_m", "X"},
      {"task.trajectory.square.side_m", "X"},
      {"task.trajectory.ellipse.rx_m", "X"},
      {"task.trajectory.ellipse.ry_m", "X"},
      {"task.trajectory.spiral.length_m", "X"},
      {"task.trajectory.spiral.radius_m", "X"},
      {"task.trajectory.spiral.turns", "X"},
      {"task.trajectory.rotate.axis1", "[X, 0, 1]"},
      {"task.trajectory.rotate.angle1_rad", "X"},
      {"task.trajectory.rotate.axis2", "[X, 0, 1]"},
      {"task.trajectory.rotate.angle2_rad", "X"},
      {"sim.timestep_s", "X"},
      {"sim.latency_ticks", "X"},
      {"sim.base_accel_limit", "[X, 1, 1]"},
      {"sim.arm_accel_limit_radps2", "X"},
      {"sim.servo_frequency_hz", "X"},
      {"sim.servo_damping_ratio", "X"},
      {"sim.ft_rate_hz", "X"},
      {"noise.mocap_position_m", "X"},
      {"noise.mocap_yaw_rad", "X"},
      {"noise.ft_force_N", "X"},
      {"noise.ft_torque_Nm", "X"},
      {"noise.ft_bias_force_N", "X"},
      {"noise.ft_bias_torque_Nm", "X"},
      {"environment.table.center_m", "[X, 0]"},
      {"environment.table.size_m", "[X, 1]"},
      {"environment.table.height_m", "X"},
      {"environment.table.thickness_m", "X"},
      {"environment.table.friction", "X"},
      {"environment.barrel.position_m", "[X, 0]"},
      {"environment.barrel.radius_m", "X"},
      {"environment.barrel.height_m", "X"},
      {"environment.barrel.mass_kg", "X"},
      {"environment.barrel.friction", "X"},
      {"environment.barrel.contact_friction", "X"},
      {"environment.obstacles", "[{position_m: [X, 0], radius_m: 0.1, height_m: 1}]"},
      {"environment.obstacles", "[{position_m: [3, 0], radius_m: X, height_m: 1}]"},
      {"environment.obstacles", "[{position_m: [3, 0], radius_m: 0.1, height_m: X}]"},
      {"environment.perturbation.time_s", "X"},
      {"environment.perturbation.duration_s", "X"},
      {"environment.perturbation.force_N", "[X, 0, 0]"},
      {"human.stiffness_N_per_m", "X"},
      {"human.damping_Ns_per_m", "X"},
      {"human.max_force_N", "X"},
      {"human.path_m", "[[X, 0, 0]]"},
      {"human.speed_mps", "X"},
      {"human.start_time_s", "X"},
      {"human.noise_N", "X"},
      {"human.noise_time_constant_s", "X"},
      {"lidar.rate_hz", "X"},
      {"lidar.noise_std_m", "X"},
      {"lidar.range_max_m", "X"},
      {"lidar.max_distance_m", "X"},
      {"lidar.gap_m", "X"},
      {"lidar.max_object_size_m", "X"},
      {"lidar.num_buckets", "X"},
      {"lidar.bucket_radius_m", "X"},
      {"lidar.capacity", "X"},
      {"lidar.memory_s", "X"},
      {"lidar.inflation_m", "X"},
      {"outputs.timeseries_every", "X"},
  };
  for (const auto& [key, form] : keys) {
    for (const std::string bad : {".nan", ".inf", "-.inf", "1e400"}) {
      std::string value = form;
      value.replace(value.find('X'), 1, bad);
      const std::string message = Error({key + "=" + value});
      EXPECT_THAT(message, HasSubstr("expected"));
      EXPECT_THAT(message, HasSubstr("found " + bad)) << key << "=" << value;
    }
  }
}

TEST(ScenarioBounds, InfinityOnlyAsWrittenWhereItIsAllowed) {
  EXPECT_EQ(Error({"controller.max_torque_error_Nm=.inf"}), "<loaded>");
  EXPECT_THAT(Error({"controller.max_torque_error_Nm=1e400"}),
              HasSubstr("expected a number > 0 or .inf (1e400 overflows a double), found 1e400"));
  EXPECT_THAT(Error({"controller.max_torque_error_Nm=.nan"}),
              HasSubstr("expected a number > 0 or .inf, found .nan"));
}

}  // namespace
}  // namespace mm::scenario
