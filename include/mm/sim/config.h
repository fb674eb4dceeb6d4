// Settings of the simulated robot and its sensors. Defaults follow docs/sources.md §0
// (the real robot's controller limits and the sensors' datasheets).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace mm::sim {

// Limits of the fields below, checked by ValidateWorldConfig, LidarConfig's check and the
// scenario loader (one set of numbers). ValidateWorldConfig is the authority; the scenario
// loader reads its ranges from these constants so that a scenario error names the key first. They
// lie far beyond any real robot or sensor; they exist so that the counts derived from a value
// (physics substeps, sample indices t * rate) stay exact and in range, and so that a typo (1e300,
// 1e-300) is refused instead of running as nonsense.

/// s, the control period (125 Hz) of every run: the world's default and the scenario's only
/// value (scenarios do not set it; mm::scenario::ControlPeriodS returns it).
inline constexpr double kControlPeriodS = 0.008;
/// s: at most 800 physics substeps per 8 ms control period.
inline constexpr double kMinTimestepS = 1e-5;
/// Hz, for the FT sensor and the lidar: a sample at least every 10 s (a slower sensor is of no
/// use to a 125 Hz controller) and at most every 0.1 ms (faster than any physics step a
/// scenario uses, so higher rates change nothing; t * rate <= 1e10 over the longest run).
inline constexpr double kMinSensorRateHz = 0.1;
inline constexpr double kMaxSensorRateHz = 1e4;
/// Control periods between a command and its effect: the real robot's drivers take at least
/// one period; 16 bounds the command ring (World::kMaxLatencyTicks).
inline constexpr int kMinLatencyTicks = 1;
inline constexpr int kMaxLatencyTicks = 16;
/// Hz: a servo slower than this (a 10 s response) is no velocity interface. The upper bound is
/// omega h <= 0.3 with the timestep (ValidateWorldConfig).
inline constexpr double kMinServoFrequencyHz = 0.1;

/// How the simulated robot follows velocity commands, like the real position/velocity
/// controlled UR10 and Ridgeback: a command takes effect after `latency_ticks` control periods,
/// the followed velocity changes at most at the acceleration limits, and a stiff joint servo
/// (with gravity and bias compensation) tracks the integrated velocity.
struct ActuationConfig {
  /// Control periods between a command and its effect, in [kMinLatencyTicks, kMaxLatencyTicks]
  /// = [1, 16].
  int latency_ticks = 1;
  Eigen::Vector3d base_accel_limit = Eigen::Vector3d(1.0, 1.0, 1.0);  ///< m/s^2, m/s^2, rad/s^2
  double arm_accel_limit = 8.0;                                       ///< rad/s^2 per joint, > 0
  /// Hz, bandwidth of the joint servo behind the velocity interface: >= kMinServoFrequencyHz
  /// and 2 pi f timestep_s <= 0.3 (24 Hz at the default 2 ms step; see ValidateWorldConfig).
  double servo_frequency_hz = 10.0;
  /// > 0 (1: critically damped; 0 would be an undamped servo); no upper bound: the damping is
  /// integrated implicitly.
  double servo_damping_ratio = 1.0;
};

/// Sensor noise (standard deviations) and rates; all off when enabled = false.
struct NoiseConfig {
  bool enabled = true;
  double mocap_position_m = 0.0005;                             ///< Vicon base position, per axis
  double mocap_yaw_rad = 0.001;                                 ///< Vicon base yaw
  Eigen::Vector3d ft_force_N = Eigen::Vector3d(1.2, 1.2, 0.5);  ///< FT 300 datasheet
  Eigen::Vector3d ft_torque_Nm = Eigen::Vector3d(0.02, 0.02, 0.03);  ///< FT 300 datasheet
  double ft_bias_force_N = 2.0;  ///< std dev of the constant sensor bias (zeroed at start)
  double ft_bias_torque_Nm = 0.05;
};

struct WorldConfig {
  std::string model_path;  ///< MJCF file; empty: models/ur10_ridgeback.xml
  /// Extra MJCF inserted just before the model's closing </worldbody> (obstacles, tables,
  /// barrels); empty: the robot alone. Default-class geoms (contype = conaffinity = 1) collide
  /// with the robot and the floor.
  std::string scene_xml;
  /// s, physics step: in [kMinTimestepS, control_period_s] and divides control_period_s.
  double timestep_s = 0.002;
  double control_period_s = kControlPeriodS;  ///< 125 Hz
  /// Hz, FT 300 output rate (held between samples), in [kMinSensorRateHz, kMaxSensorRateHz].
  double ft_rate_hz = 100.0;
  /// N/m, the foam tip's spring (foam_joint's stiffness), > 0; 0: the model's own (3000 N/m in
  /// models/ur10_ridgeback.xml). Set on the compiled model, so a study of stiffnesses compiles
  /// the MJCF once (model_cache.h).
  double foam_stiffness_N_per_m = 0.0;
  ActuationConfig actuation;
  NoiseConfig noise;
  std::uint64_t seed = 1;
};

}  // namespace mm::sim
