// Scenario files: a strict YAML description of one experiment, turned into typed configs.
//
// Every key is optional; an absent key keeps the default of the config struct it maps to
// (ControllerConfig, TrajectoryConfig, WorldConfig, ...), which are the paper's values, so the
// scenario layer restates no numbers. Unknown keys, wrong types, wrong list lengths and
// out-of-range values are errors (ScenarioError) that name the file, line, column and key
// path, say what was expected and what was found, and list the valid choices:
//
//   paper/fig8.yaml:7:5: controller.Qx: unknown key 'Qx' in controller; did you mean 'Q'?
//   [valid: Q, R, Kp, ...]
//
// The schema is declared once, section by section, in src/scenario/schema/scenario_fields.h: that one
// declaration drives the reader, ToYaml, ScenarioJsonSchema() and docs/scenario-reference.md
// (schema.h). Every run folder holds the full scenario.yaml it ran.
//
// Values that become a count, a period or an allocation have scenario limits far beyond any
// experiment (docs/scenario-reference.md; stated at each field below and in the config structs):
//
//   fig8.yaml: --set duration_s=1e300: expected a value in [0.008, 1000000] s (...), found 1e300
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mm/control/controller.h"
#include "mm/control/obstacle_extraction.h"
#include "mm/control/obstacle_memory.h"
#include "mm/control/trajectory.h"
#include "mm/scenario/experiment/faults.h"
#include "mm/sim/config.h"
#include "mm/sim/human.h"
#include "mm/sim/lidar.h"
#include "mm/sim/scene.h"

namespace mm::scenario {

/// Names of the arm home configurations (docs/sources.md §1): "standard", "push", "push_low".
const std::vector<std::string>& HomeNames();
/// The arm joint angles (rad, DH convention) of a named home. Throws std::invalid_argument
/// listing HomeNames() for an unknown name.
control::Vector6d HomeArm(std::string_view name);

/// The robot and where it starts.
struct RobotStart {
  /// A folder of models/robots (mm/scenario/robot/robot_file.h): the controller's model and
  /// the testbed's MJCF both come from its robot.yaml and URDF. "": the default, the UR10 on
  /// the Ridgeback with its curated MJCF (models/ur10_ridgeback.xml).
  std::string model;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< x (m), y (m), yaw (rad), world frame
  /// The arm's joint angles (rad), one per arm joint of the robot (6 for the default).
  control::VectorNd arm = HomeArm("standard");
  /// The home `arm` came from (the robot file's homes, or HomeNames() for the default), or ""
  /// when the file gave explicit angles.
  std::string arm_name = "standard";
};

/// The pushing task's parameters (control::PushTaskConfig without its gain: the one Kp is in
/// ControllerSettings).
struct PushSettings {
  double v_push = control::PushTaskConfig{}.v_push;                      ///< m/s, >= 0
  double alpha_push = control::PushTaskConfig{}.alpha_push;              ///< in [-1, 0]
  double alpha_f = control::PushTaskConfig{}.alpha_f;                    ///< per tick, in [0, 1]
  double f_threshold_N = control::PushTaskConfig{}.f_threshold_N;        ///< N, >= 0
  control::Vector2d goal_xy_m = control::PushTaskConfig{}.goal_xy_m;     ///< m, world frame
  double goal_tolerance_m = control::PushTaskConfig{}.goal_tolerance_m;  ///< m, > 0
};

/// Symmetric velocity bounds: u_min = -u_max (control::VelocityBounds holds both).
struct SpeedBounds {
  Eigen::Vector3d base = control::VelocityBounds{}.u_max.head<3>();   ///< m/s, m/s, rad/s
  control::Vector6d arm = control::VelocityBounds{}.u_max.tail<6>();  ///< rad/s
};

/// The controller's settings, each once: DeriveRunConfigs (run_configs.h) turns them into the
/// control::ControllerConfig of a run, with the task mode and the control period.
struct ControllerSettings {
  control::Vector6d Q_diag = control::ControllerConfig{}.Q_diag;  ///< diagonal of Q, >= 0
  control::Vector9d R_diag = control::ControllerConfig{}.R_diag;  ///< diagonal of R, > 0
  /// 1/s, the diagonal of the one Kp of the pose, admittance and push tasks.
  control::Vector6d Kp_diag = control::PoseTaskConfig{}.Kp.diagonal();
  /// (m/s)/N, (rad/s)/(N m): the admittance gain's diagonal.
  control::Vector6d Kf_diag = control::AdmittanceTaskConfig{}.Kf.diagonal();
  double max_force_error_N = control::AdmittanceTaskConfig{}.max_force_error_N;
  double max_torque_error_Nm = control::AdmittanceTaskConfig{}.max_torque_error_Nm;
  SpeedBounds bounds;
  control::ManipulabilityMode manipulability = control::ControllerConfig{}.manipulability;
  double manipulability_weight = control::ControllerConfig{}.manipulability_weight;
  bool avoid_obstacles = control::ControllerConfig{}.avoid_obstacles;
  control::ObstacleDamperConfig obstacles;
  int max_obstacle_rows = control::ControllerConfig{}.max_obstacle_rows;
  bool limit_joints = control::ControllerConfig{}.limit_joints;
  control::JointLimitDamperConfig joint_limits;
  /// The arm's capsule dampers (control/arm_collision.h); `links` is not in the schema (all).
  control::ArmCollisionConfig arm_avoidance;
  int max_arm_rows = control::ControllerConfig{}.max_arm_rows;
  /// The scene's table and barrel are known obstacles for the arm (the tool may touch them:
  /// they are the contact tasks' targets). The posts come from the lidar (arm_avoidance.posts).
  bool arm_avoids_table = true;
  bool arm_avoids_barrel = true;
  PushSettings push;
  control::QpSettings qp;
  /// Input freshness and plausibility; brake_accel is not read (the robot's acceleration
  /// limits, sim.actuation, are used).
  control::WatchdogConfig watchdog;
};

/// One step of a piecewise-constant desired-wrench schedule.
struct WrenchStep {
  double t_s = 0.0;  ///< s, start of the step, in [0, 1e6] (the longest run)
  control::Vector6d wrench = control::Vector6d::Zero();  ///< N, N m (convention of tasks.h)
};

/// What the end effector does. The mode is stored here only; DeriveRunConfigs gives it to the
/// controller.
struct TaskSettings {
  control::TaskMode mode = control::TaskMode::kPose;
  control::TrajectoryConfig trajectory;
  /// Desired wrench (N, N m), world frame, in the convention of control/tasks.h.
  control::Vector6d wrench_d = control::Vector6d::Zero();
  /// Optional schedule (strictly increasing t_s, at most 1000 steps: it is scanned every tick):
  /// w_d(t) is the wrench of the last step with t_s <= t, and wrench_d before the first one.
  /// Empty: wrench_d throughout.
  std::vector<WrenchStep> wrench_schedule;
};

/// w_d at time t (s) from the task's wrench_d and schedule. Never allocates.
control::Vector6d DesiredWrench(const TaskSettings& task, double t);

/// The simulator (sim::WorldConfig without the control period, the seed and the noise, which
/// are stored once elsewhere; DeriveRunConfigs assembles the WorldConfig).
struct SimSettings {
  std::string model_path;  ///< MJCF file, absolute once loaded; empty: models/ur10_ridgeback.xml
  std::string scene_xml;   ///< extra MJCF before </worldbody> (see sim::WorldConfig)
  double timestep_s = sim::WorldConfig{}.timestep_s;  ///< s, divides the control period
  double ft_rate_hz = sim::WorldConfig{}.ft_rate_hz;  ///< Hz
  double foam_stiffness_N_per_m = 0.0;                ///< N/m; 0: the model's
  sim::ActuationConfig actuation;
};

struct OutputSettings {
  bool timeseries = true;    ///< write the per-tick CSV
  bool metrics = true;       ///< write metrics.csv
  int timeseries_every = 1;  ///< write every Nth control tick, in [1, 1e6]
  bool states = false;       ///< write states.bin (output/state_record.h) for `mmsim view --replay`
};

/// The lidar's own settings (sim::LidarConfig without the seed and the noise switch).
struct LidarSensorSettings {
  double rate_hz = sim::LidarConfig{}.rate_hz;          ///< Hz, in [0.1, 1e4]
  double noise_std_m = sim::LidarConfig{}.noise_std_m;  ///< m, >= 0
  double range_max_m = sim::LidarConfig{}.range_max_m;  ///< m, > range_min_m
};

/// The front UST-10LX and the scan-to-obstacle extraction feeding the dampers (8). A run with
/// the lidar enabled scans at rate_hz, extracts circles from each new scan (sensor pose from the
/// MEASURED base pose) and holds them as ControllerInput::obstacles until the next scan.
struct LidarSettings {
  /// The file's lidar.enabled; absent (nullopt): on exactly when environment.obstacles is not
  /// empty. Resolved by DeriveRunConfigs (RunConfigs::lidar_enabled).
  std::optional<bool> explicit_enabled;
  /// The file's lidar.noise; absent (nullopt): noise.enabled. Resolved by DeriveRunConfigs.
  std::optional<bool> explicit_noise;
  /// rate_hz, noise_std_m, range_max_m; the beams are the UST-10LX's 1081 (fov_rad and
  /// resolution_rad are not in the schema).
  LidarSensorSettings sensor;
  /// method, max_distance_m (both methods), clusters.gap_m, clusters.max_object_size_m,
  /// buckets.num_buckets (in [1, 1081]: at most one bucket per beam), buckets.obstacle_radius_m
  /// are in the schema; the one max_distance_m key sets both methods' member.
  control::ObstacleExtractionConfig extraction;
  /// Obstacles kept per scan (the nearest), in [1, 256] (as ControllerConfig::max_obstacle_rows);
  /// the runner allocates 2 capacity for the memory below.
  int capacity = 32;
  /// s, >= 0: an obstacle seen in an earlier scan whose centre is now in the sensor's blind
  /// sector behind the base (outside the field of view, 30 deg margin) is kept for this long
  /// after it was last seen (a post cut by the edge of the view refreshes it): the front laser
  /// cannot see a post the base is passing, while the base can still swerve into it. 0: only
  /// the latest scan.
  double memory_s = 30.0;
  /// m, >= 0: added to every extracted radius, a margin for the fit's error under range noise
  /// (the dampers keep the ESTIMATED circles d_s apart; the metrics measure the true ones).
  double inflation_m = 0.0;
  /// Successive scans a return must appear in to become an obstacle: ghosts rarely repeat
  /// (mm/control/obstacle_memory.h); 1: at once.
  int confirm_scans = 5;
  /// track_velocity and track_*: the memory's tracker of moving obstacles
  /// (mm/control/obstacle_memory.h). Off by default: the paper's posts are static, and its
  /// figures are reproduced unchanged with it off; the moving scenarios turn it on.
  control::ObstacleTrackingConfig tracking;
};

/// A scenario: every value once. The configs of the controller, the world and the lidar are
/// derived from it by DeriveRunConfigs (run_configs.h), the only place that copies values.
struct Scenario {
  std::string name;  ///< also the run folder's name; default: the file stem
  std::string description;
  std::string source;  ///< file path, or the source name given to LoadScenarioString
  /// Simulated time (s), in [0.008, 1e6]: at least one 8 ms control tick, at most 1.25e8
  /// ticks, over which t stays resolved to 1.2e-10 s (the sensor schedules' slack is 1e-9 s).
  double duration_s = 30.0;
  std::uint64_t seed = 1;  ///< the noise seed of the world, the lidar and the human
  RobotStart robot;
  ControllerSettings controller;
  TaskSettings task;
  SimSettings sim;         ///< timestep, actuation (limits in mm/sim/config.h)
  sim::NoiseConfig noise;  ///< sensor noise; `enabled` is the one noise switch
  /// Table, barrel, perturbation, at most 1000 obstacle posts (added to the world's scene_xml).
  sim::SceneConfig environment;
  sim::HumanConfig human;  ///< a virtual human pulling the EE; path_m: at most 1000 points
  LidarSettings lidar;     ///< obstacle sensing (environment.obstacles)
  OutputSettings outputs;
  /// Injected sensor and actuation faults (faults.h), at most kMaxFaults; empty: none.
  std::vector<FaultSpec> faults;
};

/// A bad scenario file or override. what() is the whole one-line message, ready to print:
/// "FILE:LINE:COL: key.path: expected ..., found ... [valid: ...]", or "--set TEXT: ..." when
/// the bad value came from an override.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& message, std::string file, int line, int column,
                std::string key_path);
  const std::string& file() const { return file_; }          ///< the scenario file or "--set ..."
  int line() const { return line_; }                         ///< 1-based; 0 when unknown
  int column() const { return column_; }                     ///< 1-based; 0 when unknown
  const std::string& key_path() const { return key_path_; }  ///< e.g. "controller.Q[2]"

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
};

/// Loads and validates a scenario file. `overrides` are "key.path=value" strings (the value is
/// parsed as YAML, so "controller.Q=[1,1,1,0,0,0]" works), applied in order on top of the file
/// before validation; a map value is merged into the file's map. A relative sim.model_path is
/// resolved against the file's folder. Throws ScenarioError.
Scenario LoadScenarioFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from YAML text; `source_name` stands for the file in messages and gives the default
/// name (its stem). Relative model paths are resolved against the current directory.
Scenario LoadScenarioString(const std::string& yaml, const std::string& source_name,
                            const std::vector<std::string>& overrides = {});

/// The effective scenario (defaults + file + overrides) as YAML that loads back to the same
/// Scenario: every key is written, numbers in shortest round-trip form; a key whose default
/// follows another key and was not given is written as null (with the value it resolves to in
/// a comment). Throws std::invalid_argument if the Scenario holds something the schema cannot
/// express (lidar max_distance_m that differs between the two extraction methods).
std::string ToYaml(const Scenario& scenario);

}  // namespace mm::scenario
