// Settings of the simulated robot and its sensors. Defaults follow docs/sources.md §0
// (the real robot's controller limits and the sensors' datasheets).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mm/control/dims.h"
#include "mm/control/fields.h"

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

/// s: the longest run (11.6 days; the paper's longest is 180 s). A time t <= 1e6 s is resolved
/// to 1.2e-10 s, well inside the 1e-9 s slack with which the FT and lidar schedules compare
/// sample times; a scripted time (a waypoint, a schedule step) past it could never act.
inline constexpr double kMaxDurationS = 1e6;
/// Lists scanned every control tick (posts, a post's path, the human's path): 1000 keeps a
/// tick's scan at microseconds; the paper's longest list has 5 items.
inline constexpr std::size_t kMaxListItems = 1000;
inline constexpr const char* kListWhy = "scenario limit: it is scanned every control tick";

// The same bounds as the limits the declarations below carry (fields.h: checked after the
// range, each with why it exists, and listed in the generated scenario reference).
inline constexpr control::Limit kScheduleTime{0.0, kMaxDurationS, "s",
                                              "scenario limit: the longest run"};
inline constexpr control::Limit kTimestep{kMinTimestepS, std::numeric_limits<double>::infinity(),
                                          "s",
                                          "scenario limit: at most 800 physics steps per control "
                                          "period"};
inline constexpr control::Limit kSensorRate{kMinSensorRateHz, kMaxSensorRateHz, "Hz",
                                            "scenario limit: a sample every 10 s to every 0.1 ms"};
inline constexpr control::Limit kServoFrequency{kMinServoFrequencyHz,
                                                std::numeric_limits<double>::infinity(), "Hz",
                                                "scenario limit: a servo response within 10 s"};
/// omega h = 2 pi servo_frequency_hz timestep_s above which the explicit servo may go unstable
/// (World::ValidateStability checks the model-dependent rest).
inline constexpr double kMaxServoOmegaH = 0.3;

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

/// The declaration (mm/control/fields.h): the scenario's sim.latency_ticks ... keys, in order.
template <class A>
void Fields(A& a, ActuationConfig& c) {
  using namespace control;  // the vocabulary of fields.h
  a.Integer("latency_ticks", &c.latency_ticks,
            {kMinLatencyTicks, kMaxLatencyTicks, "control periods before a command acts"});
  a.template Vector<3>("base_accel_limit", &c.base_accel_limit,
                       {kPositive, "m/s^2, m/s^2, rad/s^2", "base acceleration limits"});
  a.Number("arm_accel_limit_radps2", &c.arm_accel_limit,
           {kPositive, "rad/s^2", "arm acceleration limit per joint"});
  a.Number("servo_frequency_hz", &c.servo_frequency_hz,
           {kPositive, "Hz", "joint servo bandwidth; 2 pi f timestep_s <= 0.3", kServoFrequency});
  a.Number("servo_damping_ratio", &c.servo_damping_ratio,
           {kPositive, "", "joint servo damping ratio (1: critical)"});
}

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

/// The declaration (fields.h): the scenario's noise keys, in their order.
template <class A>
void Fields(A& a, NoiseConfig& n) {
  using namespace control;
  a.Bool("enabled", &n.enabled, "sensor noise on (the lidar's too, unless lidar.noise)");
  a.Number("mocap_position_m", &n.mocap_position_m, {kNonNegative, "m", "base position std dev"});
  a.Number("mocap_yaw_rad", &n.mocap_yaw_rad, {kNonNegative, "rad", "base yaw std dev"});
  a.template Vector<3>("ft_force_N", &n.ft_force_N, {kNonNegative, "N", "force std dev", true});
  a.template Vector<3>("ft_torque_Nm", &n.ft_torque_Nm,
                       {kNonNegative, "N m", "torque std dev", true});
  a.Number("ft_bias_force_N", &n.ft_bias_force_N, {kNonNegative, "N", "std dev of the bias"});
  a.Number("ft_bias_torque_Nm", &n.ft_bias_torque_Nm, {kNonNegative, "N m", "std dev of the bias"});
}

// The specs of the WorldConfig fields the scenario's sim section holds too: declared once, here.
inline const control::NumberSpec kTimestepSpec{
    control::kPositive, "s", "physics step; divides the control period 0.008 s", kTimestep};
inline const control::NumberSpec kFtRateSpec{control::kPositive, "Hz", "FT sensor output rate",
                                             kSensorRate};
inline const control::NumberSpec kFoamStiffnessSpec{
    control::kNonNegative, "N/m", "the foam tip's spring; 0: the model's (3000 N/m)"};

/// The robot in the MJCF, as World drives it: its base type and the names of its joints, motors
/// and sites (the generated MJCF's, mm/sim/mjcf_robot.h). The base's joints are always
/// base_x_joint, base_y_joint and base_yaw_joint (none for a fixed base); every joint has a
/// unit-gear <motor> of its own name. The default is the curated UR10 on the Ridgeback
/// (models/ur10_ridgeback.xml). n_q = base coordinates + arm joints, n_u = base inputs + arm
/// joints (control::Dims): a differential-drive base has 3 joints and 2 inputs (v, wz).
struct WorldRobot {
  control::BaseType base = control::BaseType::kOmni;
  /// The arm's joints, in the controller's (the URDF chain's) order; at most
  /// control::kMaxDofs together with the base's coordinates.
  std::vector<std::string> arm_joints = {"shoulder_pan_joint", "shoulder_lift_joint",
                                         "elbow_joint",        "wrist_1_joint",
                                         "wrist_2_joint",      "wrist_3_joint"};
  std::string ee_site = "tool_tip";
  /// The FT sensor's site, with force/torque sensors ft_force and ft_torque on it; "": none
  /// (Measurement::w_ee stays zero).
  std::string ft_site = "ft_sensor";
  std::string lidar_site = "lidar";  ///< "": no lidar
  /// Acceleration limits of the base's inputs (m/s^2, rad/s^2; n_u_base entries); empty:
  /// ActuationConfig::base_accel_limit (a diff-drive base takes its vx and wz entries).
  std::vector<double> base_accel_limit;
  /// Acceleration limits of the arm's joints (one per joint); empty: ActuationConfig's
  /// arm_accel_limit for each.
  std::vector<double> arm_accel_limit;

  control::Dims dims() const { return {base, static_cast<int>(arm_joints.size())}; }
};

struct WorldConfig {
  std::string model_path;  ///< MJCF file; empty: models/ur10_ridgeback.xml
  /// The MJCF's text (a generated robot model), compiled as if it were the file model_path
  /// (which then need not exist); empty: read model_path.
  std::string model_xml;
  /// The robot in the model (the default: the curated UR10's names).
  WorldRobot robot;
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

/// "" when timestep_s divides period_s into whole physics steps, else the "expected" half of
/// the message: "a physics step that divides the control period 0.008 s (e.g. 0.001, ...)".
std::string DividesPeriod(double timestep_s, double period_s);
/// "" when timestep_s divides period_s, else the error at timestep_s.
control::RuleError TimestepDividesPeriod(double timestep_s, double period_s);
/// "" when 2 pi servo_frequency_hz timestep_s <= kMaxServoOmegaH, else the error at
/// actuation.servo_frequency_hz.
control::RuleError ServoIsStable(const WorldConfig& c);

/// The declaration (fields.h) of a world's settings; model_path, scene_xml and seed take any
/// value (a missing model is reported when it is loaded).
template <class A>
void Fields(A& a, WorldConfig& c) {
  using namespace control;
  a.Number("timestep_s", &c.timestep_s, kTimestepSpec);
  a.Number("control_period_s", &c.control_period_s, {kPositive, "s", "the control period"});
  a.Number("ft_rate_hz", &c.ft_rate_hz, kFtRateSpec);
  a.Number("foam_stiffness_N_per_m", &c.foam_stiffness_N_per_m, kFoamStiffnessSpec);
  a.Section("actuation", "the velocity interface", [&](auto& s) { Fields(s, c.actuation); });
  a.Section("noise", "sensor noise", [&](auto& s) { Fields(s, c.noise); });
  a.Rule("timestep_s divides control_period_s",
         [&] { return TimestepDividesPeriod(c.timestep_s, c.control_period_s); });
  a.Rule("2 pi servo_frequency_hz timestep_s <= 0.3", [&] { return ServoIsStable(c); });
}

}  // namespace mm::sim
