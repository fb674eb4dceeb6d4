// End-effector tasks: each turns the current and desired EE state into a reference twist
// V_ref (world frame, [v; omega], m/s and rad/s) for the QP objective ||J B u - V_ref||_Q^2 of (4).
//
// Wrench sign convention (used by AdmittanceTask and PushTask alike):
//   w_ee = [f; tau] is the wrench the END EFFECTOR APPLIES TO THE ENVIRONMENT, in the world
//   frame (N, N m). The FT sensor measures the opposite (the environment acting on the tool),
//   so the measurement is rotated to the world frame and negated, as the authors' code does
//   ("rotate to world and negate"). w_d uses the same convention: pressing down on a table
//   with f newtons is w_d = (0, 0, -f, 0, 0, 0).
// Why this is the stable sign for (7) with Kf >= 0: pressing harder than desired means
// w_ee,z < w_d,z (more negative), so dw_z = w_d,z - w_ee,z > 0 and v_ref,z = Kf dw_z > 0: the
// EE backs off. Against a contact of stiffness k the loop is dw <- (1 - dt Kf k) dw, a
// contraction whenever 0 < dt Kf k < 2 (paper numbers: 0.008 * 0.005 * 3000 = 0.12).
#pragma once

#include <limits>
#include <string_view>

#include "mm/control/fields.h"
#include "mm/control/se3.h"

namespace mm::control {

/// Configuration of the pose tracking task (5). Defaults are the paper's (Kp = I6).
struct PoseTaskConfig {
  Matrix6d Kp = Matrix6d::Identity();  ///< 1/s, symmetric positive semidefinite
};

/// Pose tracking reference (5): V_ref = Kp dP + V_d.
class PoseTask {
 public:
  /// Throws std::invalid_argument if Kp is non-finite, not symmetric or not PSD.
  explicit PoseTask(const PoseTaskConfig& config = {});

  static constexpr std::string_view name() { return "pose"; }
  const PoseTaskConfig& config() const { return config_; }

  /// dP is the pose error of (5) (see PoseError in se3.h); V_d the feed-forward twist.
  Vector6d Reference(const Vector6d& dP, const Vector6d& V_d) const;
  /// Same, computing dP = PoseError(desired, actual) (world frame).
  Vector6d Reference(const Pose& desired, const Pose& actual, const Vector6d& V_d) const;

 private:
  PoseTaskConfig config_;
};

/// Configuration of the admittance task (7). Defaults: Kp = I6, Kf = 0 (pure pose tracking);
/// the paper's force experiments use Kp = diag(1,1,0,1,1,1), Kf = diag(0,0,0.005,0,0,0).
struct AdmittanceTaskConfig {
  Matrix6d Kp = Matrix6d::Identity();  ///< 1/s, symmetric PSD
  Matrix6d Kf = Matrix6d::Zero();      ///< (m/s)/N and (rad/s)/(N m), symmetric PSD
  /// Saturation of the force part of the wrench error: if |dw_f| > max_force_error it is
  /// scaled to this norm (direction kept). The authors' MAX_COMPLIANCE_FORCE = 100 N; they
  /// clip the measured force, we clip the error: that bounds the compliance velocity to
  /// |Kf| * 100 N (0.5 m/s for the paper's Kf) for any w_d or spurious reading, and keeps the
  /// fixed point at w_ee = w_d (clipping the measurement would move it when |w_d| ~ 100 N).
  double max_force_error_N = 100.0;  ///< N, > 0
  /// Same for the torque part. No source gives a value; unbounded by default because the
  /// paper's Kf has no torque gain.
  double max_torque_error_Nm = std::numeric_limits<double>::infinity();  ///< N m, > 0
};

/// Result of one admittance evaluation, with diagnostics.
struct AdmittanceReference {
  Vector6d V_ref = Vector6d::Zero();  ///< world frame twist
  Vector6d dw = Vector6d::Zero();     ///< wrench error actually used (after saturation)
  bool force_saturated = false;       ///< the force part of dw was clipped
  bool torque_saturated = false;      ///< the torque part of dw was clipped
  /// false when w_d or w_ee had a NaN/Inf: then dw = 0 for this tick (pose tracking only),
  /// so a bad FT sample cannot poison V_ref even with Kf = 0.
  bool wrench_valid = true;
};

/// Admittance reference (7): V_ref = V_d + Kp dP + Kf sat(w_d - w_ee). See the file comment
/// for the sign convention of w_ee and w_d.
class AdmittanceTask {
 public:
  /// Throws std::invalid_argument (naming the field) on non-finite / non-PSD gains or
  /// non-positive saturation limits.
  explicit AdmittanceTask(const AdmittanceTaskConfig& config = {});

  static constexpr std::string_view name() { return "admittance"; }
  const AdmittanceTaskConfig& config() const { return config_; }

  AdmittanceReference Reference(const Vector6d& dP, const Vector6d& V_d, const Vector6d& w_d,
                                const Vector6d& w_ee) const;
  AdmittanceReference Reference(const Pose& desired, const Pose& actual, const Vector6d& V_d,
                                const Vector6d& w_d, const Vector6d& w_ee) const;

 private:
  AdmittanceTaskConfig config_;
};

/// Throws std::invalid_argument("<field>: ...") unless K is finite, symmetric and PSD.
/// Shared by the tasks' configuration checks.
void ValidateGainMatrix(const Matrix6d& K, std::string_view field);

/// "" when K is a finite symmetric positive semidefinite 6x6 matrix, else the error at `key`.
RuleError GainIsPsd(const Matrix6d& K, const char* key);

// The specs of the fields the scenario's controller section holds too: declared once, here.
inline const NumberSpec kMaxForceErrorSpec{kPositive, "N", "saturation of the force error"};
inline const NumberSpec kMaxTorqueErrorSpec{kPositiveOrInf, "N m",
                                            "saturation of the torque error (.inf: none)"};

/// The declarations (fields.h). The gains are matrices (a scenario gives their diagonals): a
/// rule checks them.
template <class A>
void Fields(A& a, PoseTaskConfig& c) {
  a.Rule("Kp symmetric positive semidefinite", [&] { return GainIsPsd(c.Kp, "Kp"); });
}

template <class A>
void Fields(A& a, AdmittanceTaskConfig& c) {
  a.Number("max_force_error_N", &c.max_force_error_N, kMaxForceErrorSpec);
  a.Number("max_torque_error_Nm", &c.max_torque_error_Nm, kMaxTorqueErrorSpec);
  a.Rule("Kp, Kf symmetric positive semidefinite", [&] {
    const RuleError kp = GainIsPsd(c.Kp, "Kp");
    return kp.path.empty() ? GainIsPsd(c.Kf, "Kf") : kp;
  });
}

/// Throw std::invalid_argument naming the config and field unless it satisfies its declaration.
void Validate(const PoseTaskConfig& config);
void Validate(const AdmittanceTaskConfig& config);

}  // namespace mm::control
