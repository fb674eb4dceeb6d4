// The input watchdog: before each tick's QP it checks that the measurements are fresh and
// physically possible, and hands the controller what it can still trust.
//
// - Freshness: every input carries a time stamp (InputStamps); one older than its max age is
//   stale. A stream that stops (motion capture lost, a dead FT cable, no scan) keeps its last
//   stamp.
// - Plausibility: a motion-capture pose farther from the odometry prediction than the base can
//   move is a jump and is rejected; a wrench sample that changes faster than a contact force
//   can is a spike and is rejected (the last plausible sample is held) unless it persists,
//   which makes it a real step.
// - Liveness: a sensor that republishes a held value keeps a fresh stamp. The FT 300's noise
//   (about 1 N) makes two bit-identical samples impossible, so a run of them means the sensor
//   froze; an arm joint that reads exactly the same while it is commanded to move froze too.
//
// Between motion-capture readings, and through a loss or a rejected jump, the base pose is
// dead-reckoned from the commanded base velocity ("odometry"): the obstacles, kept in the
// world frame, stay where they were relative to the estimate. Allocates nothing.
#pragma once

#include <array>

#include "mm/control/controller_input.h"
#include "mm/control/fields.h"
#include "mm/control/input_fault.h"

namespace mm::control {

/// Ages are s; an infinite age switches the check off (e.g. the wrench in a pose-only task).
struct WatchdogConfig {
  bool enabled = true;
  double max_age_base_s = 0.05;       ///< Vicon streams at 100+ Hz: 5 missed frames
  double max_age_joints_s = 0.05;     ///< encoders arrive every tick
  double max_age_wrench_s = 0.05;     ///< FT 300 at 100 Hz: 5 missed samples
  double max_age_obstacles_s = 0.25;  ///< UST-10LX at 40 Hz: 10 missed scans
  /// A pose farther than this from the odometry prediction is a jump: well above the Vicon's
  /// 0.5 mm noise and the dead-reckoning error over a few ticks.
  double jump_m = 0.05;
  double jump_rad = 0.05;
  /// N/s: a jump of more than rate * dt + noise_N between two samples is a spike. The hardest
  /// real change in the paper's runs is the barrel impact of Fig. 11, 51 N between two 100 Hz
  /// samples (5100 N/s); the foam-tipped contacts of Figs. 6 and 7 change by 7 N at most.
  /// 6000 N/s + 10 N = 70 N per sample leaves room above the impact; a smaller glitch passes
  /// as a force (and the force bound below still holds the admittance).
  double max_wrench_rate_N_per_s = 6000.0;
  double wrench_noise_N = 10.0;
  int spike_samples = 2;   ///< a jump that lasts longer than this many samples is real
  int freeze_samples = 5;  ///< identical FT samples in a row that mean frozen; 0: no check
  /// A joint commanded faster than min_rate that reads exactly the same for this long froze.
  /// Longer than the longest command latency (16 ticks, 0.128 s), so that a joint starting
  /// to move is not taken for frozen; any motion changes an encoder reading.
  double joint_freeze_s = 0.2;
  double joint_freeze_min_rate = 0.01;  ///< rad/s
  /// Braking to rest: the robot's acceleration limits per input (n_u: base m/s^2, rad/s^2; arm
  /// rad/s^2). The default robot's: the Ridgeback's 1 and the UR10's 8 (docs/sources.md).
  VectorNd brake_accel = (Vector9d() << 1.0, 1.0, 1.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0).finished();
  double back_away_speed_mps = 0.05;  ///< when the FT sensor froze in contact
  double back_away_m = 0.05;          ///< then hold
  double contact_N = 3.0;             ///< |f| above which the EE is in contact
  /// In contact (admittance), a measured force above factor |f_d| + offset lets the EE only
  /// retreat along the force: V_ref may not push further into the surface.
  double force_bound_factor = 1.5;
  double force_bound_offset_N = 10.0;
};

/// "" when every brake_accel entry is finite and > 0, else the error at the first that is not.
RuleError BrakesEveryInput(const WatchdogConfig& c);

/// The declaration (fields.h): the scenario's controller.watchdog keys, in their order.
/// brake_accel is not a key (a run brakes at the robot's acceleration limits): a rule checks it.
template <class A>
void Fields(A& a, WatchdogConfig& w) {
  a.Bool("enabled", &w.enabled, "check the inputs' age and plausibility");
  a.Number("max_age_base_s", &w.max_age_base_s,
           {kPositiveOrInf, "s", "motion capture (.inf: off)"});
  a.Number("max_age_joints_s", &w.max_age_joints_s, {kPositiveOrInf, "s", "encoders (.inf: off)"});
  a.Number("max_age_wrench_s", &w.max_age_wrench_s,
           {kPositiveOrInf, "s", "FT sample, at least 2.5 sample periods are used (.inf: off)"});
  a.Number("max_age_obstacles_s", &w.max_age_obstacles_s,
           {kPositiveOrInf, "s", "scan, at least 2.5 scan periods are used (.inf: off)"});
  a.Number("jump_m", &w.jump_m, {kPositive, "m", "a pose this far from the odometry is a jump"});
  a.Number("jump_rad", &w.jump_rad, {kPositive, "rad", "a yaw this far from it is a jump"});
  a.Number("max_wrench_rate_N_per_s", &w.max_wrench_rate_N_per_s,
           {kPositive, "N/s", "a force changing faster is a spike"});
  a.Number("wrench_noise_N", &w.wrench_noise_N, {kNonNegative, "N", "allowed on top of the rate"});
  a.Integer("spike_samples", &w.spike_samples, {0, 1000, "a jump lasting longer is a real step"});
  a.Integer(
      "freeze_samples", &w.freeze_samples,
      {0, 1000, "identical FT samples in a row that mean frozen (0: off; off without noise)"});
  a.Number("joint_freeze_s", &w.joint_freeze_s,
           {kPositive, "s", "a joint commanded to move that reads the same so long froze"});
  a.Number("joint_freeze_min_radps", &w.joint_freeze_min_rate,
           {kPositive, "rad/s", "the command above which a joint must move"});
  a.Number("back_away_speed_mps", &w.back_away_speed_mps,
           {kNonNegative, "m/s", "EE speed away from a contact when the FT froze"});
  a.Number("back_away_m", &w.back_away_m, {kNonNegative, "m", "then hold"});
  a.Number("contact_N", &w.contact_N, {kNonNegative, "N", "|f| above which the EE is in contact"});
  a.Number("force_bound_factor", &w.force_bound_factor,
           {kNonNegative, "", "above factor |f_d| + offset the admittance only retreats"});
  a.Number("force_bound_offset_N", &w.force_bound_offset_N, {kNonNegative, "N", "the offset"});
  a.Rule("brake_accel > 0 (the robot's acceleration limits)", [&] { return BrakesEveryInput(w); });
}

/// Throws std::invalid_argument naming the field unless `config` satisfies its declaration.
void Validate(const WatchdogConfig& config);

class InputWatchdog {
 public:
  /// For a robot of sizes `dims` (a fixed base has no base reading to check). Validates.
  explicit InputWatchdog(const WatchdogConfig& config = {}, const Dims& dims = {});

  /// Checks one tick's input against the last command u_prev (what the base was told, for the
  /// odometry) and returns the input the controller should use: the base pose estimate in q,
  /// the last plausible wrench in w_ee. faults() tells what was found.
  const ControllerInput& Check(const ControllerInput& in, const VectorNd& u_prev);

  /// The base pose Check would use for `in` now, without changing any state (for a caller
  /// that must place this tick's scan before Update).
  /// (Zero for a fixed base.)
  Vector3d BaseEstimate(const ControllerInput& in, const VectorNd& u_prev) const;

  unsigned faults() const { return faults_; }  ///< InputFault bits of the last Check
  void Reset();
  const WatchdogConfig& config() const { return config_; }

 private:
  struct BaseReading {
    Vector3d pose;
    bool is_new;    // a reading that was not there at the last Check
    bool accepted;  // false: no new reading, or a jump; the prediction is used
  };
  BaseReading ReadBase(const ControllerInput& in, const VectorNd& u_prev) const;
  void CheckJoints(const ControllerInput& in, const VectorNd& u_prev, double dt);
  void CheckWrench(const ControllerInput& in);
  // A new FT sample: counts identical ones, holds a spike back, else takes it as plausible.
  void JudgeWrenchSample(const Vector6d& w, double stamp);

  WatchdogConfig config_;
  Dims dims_;
  bool started_ = false;
  double last_t_ = 0.0;
  unsigned faults_ = 0;
  Vector3d base_ = Vector3d::Zero();
  double base_good_stamp_ = 0.0, base_seen_stamp_ = 0.0;
  VectorNd arm_prev_;  // n_arm
  std::array<double, kMaxDofs> joint_still_s_{};
  unsigned joints_frozen_ = 0;
  Vector6d wrench_good_ = Vector6d::Zero(), wrench_prev_ = Vector6d::Zero();
  double wrench_good_stamp_ = 0.0, wrench_seen_stamp_ = 0.0;
  int spike_count_ = 0, identical_count_ = 0;
  ControllerInput checked_;
};

}  // namespace mm::control
