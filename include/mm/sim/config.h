// Settings of the simulated robot and its sensors. Defaults follow shared/FACTS.md section 0
// (the real robot's controller limits and the sensors' datasheets).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace mm::sim {

/// How the simulated robot follows velocity commands, like the real position/velocity
/// controlled UR10 and Ridgeback: a command takes effect after `latency_ticks` control periods,
/// the followed velocity changes at most at the acceleration limits, and a stiff joint servo
/// (with gravity and bias compensation) tracks the integrated velocity.
struct ActuationConfig {
  int latency_ticks = 1;  ///< >= 1 control periods between a command and its effect
  Eigen::Vector3d base_accel_limit = Eigen::Vector3d(1.0, 1.0, 1.0);  ///< m/s^2, m/s^2, rad/s^2
  double arm_accel_limit = 8.0;      ///< rad/s^2 per joint
  double servo_frequency_hz = 10.0;  ///< bandwidth of the joint servo behind the velocity interface
  double servo_damping_ratio = 1.0;
};

/// Sensor noise (standard deviations) and rates; all off when enabled = false.
struct NoiseConfig {
  bool enabled = true;
  double mocap_position_m = 0.0005;  ///< Vicon base position, per axis
  double mocap_yaw_rad = 0.001;      ///< Vicon base yaw
  Eigen::Vector3d ft_force_N = Eigen::Vector3d(1.2, 1.2, 0.5);       ///< FT 300 datasheet
  Eigen::Vector3d ft_torque_Nm = Eigen::Vector3d(0.02, 0.02, 0.03);  ///< FT 300 datasheet
  double ft_bias_force_N = 2.0;    ///< std dev of the constant sensor bias (zeroed at start)
  double ft_bias_torque_Nm = 0.05;
};

struct WorldConfig {
  std::string model_path;          ///< MJCF file; empty: models/ur10_ridgeback.xml
  /// Extra MJCF inserted just before the model's closing </worldbody> (obstacles, tables,
  /// barrels); empty: the robot alone. Default-class geoms (contype = conaffinity = 1) collide
  /// with the robot and the floor.
  std::string scene_xml;
  double timestep_s = 0.002;       ///< physics step; must divide control_period_s
  double control_period_s = 0.008; ///< 125 Hz
  double ft_rate_hz = 100.0;       ///< FT 300 output rate (held between samples)
  ActuationConfig actuation;
  NoiseConfig noise;
  std::uint64_t seed = 1;
};

}  // namespace mm::sim
