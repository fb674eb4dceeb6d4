// The pushing task of Section III-E, (13)-(15): push an unmodelled object toward a goal in
// the world x-y plane using only the sensed EE force and the goal position.
//
// Conventions:
// - f_ee is the force the EE applies to the object, world frame (the FT reading rotated to the
//   world and negated; the same convention as w_ee in tasks.h). While pushing it points from
//   the EE into the object, so n_f = +f_xy / |f_xy| (13) is the contact direction "along the
//   push". Passing the raw sensor reaction instead would flip n_f and make the EE walk away.
// - n_p = dp_xy / |dp_xy| with dp_xy = goal_xy - p_ee,xy: the direction from the EE to the goal.
// - Slerp is se3.h's planar slerp (14); alpha_push < 0 turns n_push away from n_p.
// - Rates are per Update() call, i.e. per control tick (125 Hz): alpha_f = 0.01 per tick turns
//   n_f toward n_p with a time constant of about 1 / (0.01 * 125 Hz) = 0.8 s.
#pragma once

#include <string_view>

#include "mm/control/fields.h"
#include "mm/control/se3.h"

namespace mm::control {

/// Defaults are the paper's pushing experiment (Section IV-G) except alpha_push; see
/// docs/sources.md §0.
struct PushTaskConfig {
  double v_push = 0.2;  ///< m/s, speed along n_push, >= 0
  /// The paper prints 0.5 but states -1 <= alpha_push <= 0 and its code uses -0.5.
  double alpha_push = -0.5;
  double alpha_f = 0.01;  ///< per tick, in [0, 1]: rate at which n_f returns to n_p (mod. (13))
  double f_threshold_N = 5.0;  ///< N, f_T of (13), >= 0 (FT 300 recommended threshold)
  /// 1/s. Only rows z, wx, wy, wz of Kp dP are used, per (15).
  Matrix6d Kp = Matrix6d::Identity();
  Vector2d goal_xy_m = Vector2d(3.0, 0.0);  ///< m, world frame; the paper pushes toward (3, 0)
  /// m, > 0. When |dp_xy| < goal_tolerance, n_p is undefined (or meaningless: at 0.2 m/s one
  /// tick moves 1.6 mm and would overshoot and flip it), so the x-y push stops.
  double goal_tolerance_m = 0.01;
};

/// The declaration (fields.h) of the pushing task's keys a scenario sets (its PushSettings
/// holds them without Kp, which it shares with the other tasks): once, for either struct.
template <class A, class P>
void PushFields(A& a, P& p) {
  a.Number("speed_mps", &p.v_push, {kNonNegative, "m/s", "v_push, the speed along n_push"});
  a.Number("alpha_push", &p.alpha_push,
           {Between(-1.0, 0.0), "", "alpha_push of (14); the paper prints 0.5 but uses -0.5"});
  a.Number("alpha_f_per_tick", &p.alpha_f,
           {Between(0.0, 1.0), "1/tick", "alpha_f, the rate of n_f toward n_p (13)"});
  a.Number("f_threshold_N", &p.f_threshold_N, {kNonNegative, "N", "contact force threshold f_T"});
  a.template Vector<2>("goal_m", &p.goal_xy_m, {kAny, "m", "world x, y to push toward"});
  a.Number("goal_tolerance_m", &p.goal_tolerance_m, {kPositive, "m", "x-y push stops within it"});
}

/// "" when K is a finite symmetric positive semidefinite matrix, else the error (tasks.h).
RuleError GainIsPsd(const Matrix6d& K, const char* key);

template <class A>
void Fields(A& a, PushTaskConfig& c) {
  PushFields(a, c);
  a.Rule("Kp symmetric positive semidefinite", [&] { return GainIsPsd(c.Kp, "Kp"); });
}

/// Throws std::invalid_argument naming the field unless `config` satisfies its declaration.
void Validate(const PushTaskConfig& config);

class PushTask {
 public:
  /// Throws std::invalid_argument naming the field on a bad value.
  explicit PushTask(const PushTaskConfig& config = {});

  static constexpr std::string_view name() { return "push"; }
  const PushTaskConfig& config() const { return config_; }
  /// Moves the goal (m, world frame); keeps n_f. Throws std::invalid_argument if non-finite.
  void set_goal(const Vector2d& goal_xy);

  /// Forget n_f: the next Update() initialises it to n_p (or to the force direction if that
  /// tick is in contact).
  void Reset();
  /// Initialise n_f toward the goal from EE position p_ee now (if p_ee is not at the goal).
  void Reset(const Vector3d& p_ee);

  /// One control tick: updates n_f by the modified (13), n_push by (14), returns V_ref (15)
  /// (world frame twist). p_ee: EE position (m, world). dP: pose error (5) of the desired
  /// pose; only its z and orientation rows matter (via Kp). f_ee: EE force on the object
  /// (N, world). A non-finite f_ee counts as "no force"; a non-finite p_ee stops the x-y push.
  Vector6d Update(const Vector3d& p_ee, const Vector6d& dP, const Vector3d& f_ee);
  /// Same with dP = PoseError(desired, actual) and p_ee = actual.p.
  Vector6d Update(const Pose& actual, const Pose& desired, const Vector3d& f_ee);

  // Diagnostics, valid after Update().
  const Vector2d& n_f() const { return n_f_; }         ///< contact direction (unit)
  const Vector2d& n_p() const { return n_p_; }         ///< goal direction (unit; last defined)
  const Vector2d& n_push() const { return n_push_; }   ///< push direction (unit; last defined)
  bool in_contact() const { return in_contact_; }      ///< |f_xy| >= f_threshold this tick
  bool goal_reached() const { return goal_reached_; }  ///< |dp_xy| < goal_tolerance this tick
  bool initialized() const { return initialized_; }    ///< n_f has been set

 private:
  PushTaskConfig config_;
  Vector2d n_f_ = Vector2d::UnitX();
  Vector2d n_p_ = Vector2d::UnitX();
  Vector2d n_push_ = Vector2d::UnitX();
  bool in_contact_ = false;
  bool goal_reached_ = false;
  bool initialized_ = false;
};

}  // namespace mm::control
