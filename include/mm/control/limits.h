// Limits: they produce bounds and constraint rows for the QP (4), in the layout of qp.h,
// each through the one interface of limit.h: Apply(const LimitContext&, LimitOutput*).
//
// The decision variable is u = [u_b; u_a] (n_u, dims.h): u_b the base's inputs in the BASE
// frame ((vx, vy, wz) omni, (v, omega) diff drive, none fixed; m/s, rad/s), u_a the arm's
// joint rates (rad/s, m/s for a prismatic joint). Rows are written as a' u <= b into
// QpProblem::A_in / b_in; bounds as lb <= u <= ub into QpProblem::lb / ub.
//
// Per-tick functions never allocate and never throw; construction validates and throws
// std::invalid_argument naming the field.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string_view>
#include <vector>

#include "mm/control/damper_gains.h"
#include "mm/control/dims.h"
#include "mm/control/fields.h"
#include "mm/control/footprint.h"
#include "mm/control/limit.h"
#include "mm/control/se3.h"

namespace mm::control {

/// Name of input i (0..8) of the default robot for messages: "base vx", ..., "wrist_3"; "?"
/// past them (another robot's entries are named by their index).
std::string_view InputName(int i);

// ---- Velocity bounds -------------------------------------------------------------------

/// u_min <= u <= u_max (n_u each). Defaults are the paper's controller limits for the default
/// robot (docs/sources.md §1): base 0.5 m/s, 0.5 m/s, 0.25 rad/s; arm 0.25 rad/s per joint;
/// u_min = -u_max. VelocityBoundsFor sizes them for another robot.
struct VelocityBounds {
  VelocityBounds();
  VectorNd u_min;
  VectorNd u_max;
};

/// -v entry by entry, exactly as a scalar negation (-0 for 0): Eigen 3.4.0's vectorized negation
/// of a VectorNd computes 0 - v, which turns a locked input's bound 0 into +0 and not -0 (the
/// sign reaches the command and the time series). u_min = Negated(u_max) for symmetric bounds.
VectorNd Negated(const VectorNd& v);

/// The paper's bounds for a robot of sizes `dims`: each base input as the Ridgeback's (a diff
/// drive: v at vx's 0.5 m/s, omega at wz's 0.25 rad/s), every arm joint at 0.25 rad/s.
VelocityBounds VelocityBoundsFor(const Dims& dims);

/// Name of input i of the arm alone (0..5): "shoulder_pan", ..., "wrist_3".
std::string_view ArmInputName(int i);

/// "" when u_min <= 0 <= u_max entry by entry, else the error at the first entry that is not.
/// Zero must be admissible: the controller's safe command is u = 0, and RelaxRowsToStop relies
/// on it.
RuleError StopIsAdmissible(const VelocityBounds& bounds);

/// The declaration (fields.h); library only (a scenario gives symmetric bounds).
template <class A>
void Fields(A& a, VelocityBounds& b) {
  a.Vector("u_min", &b.u_min,
           {kAny, "m/s, rad/s", "lower input bounds", false, false, &InputName});
  a.Vector("u_max", &b.u_max,
           {kAny, "m/s, rad/s", "upper input bounds", false, false, &InputName});
  a.Rule("u_min <= 0 <= u_max", [&] { return StopIsAdmissible(b); });
}

/// Throws std::invalid_argument naming the field ("VelocityBounds.u_min[2] (base wz)") unless
/// the bounds satisfy their declaration: every entry finite, u_min <= 0 <= u_max, and both of
/// one size.
void Validate(const VelocityBounds& bounds);

class VelocityLimit {
 public:
  explicit VelocityLimit(const VelocityBounds& bounds = {});  ///< validates
  static constexpr std::string_view name() { return "velocity"; }
  const VelocityBounds& bounds() const { return bounds_; }
  /// Narrows the box to [u_min, u_max]: after Clear(), lb = u_min and ub = u_max exactly.
  /// Reads nothing from the context. Run it first, so the dampers clamp into these bounds.
  void Apply(const LimitContext& context, LimitOutput* output) const;

 private:
  VelocityBounds bounds_;
};

// ---- Obstacle velocity dampers (8) -----------------------------------------------------

/// Defaults are the paper's slalom values (Section IV-E) and BASE_RADIUS: the circle model.
struct ObstacleDamperConfig {
  /// d_i = 1 m, d_s = 0.1 m (0 < d_s < d_i: the base may not approach past it), xi = 1 m/s.
  DamperGains gains = {1.0, 0.1, 1.0};
  Footprint footprint;  ///< the base's shape (footprint.h)
};

/// The declaration (fields.h): the scenario's controller.obstacles keys, in their order.
template <class A>
void Fields(A& a, ObstacleDamperConfig& o) {
  Fields(a, o.gains, kPositive);
  Fields(a, o.footprint);
}

/// What ObstacleDamper::Apply produced this tick.
struct ObstacleRowsInfo {
  int num_rows = 0;          ///< rows written (nearest first)
  int num_in_influence = 0;  ///< valid obstacles with d_o < d_i (> num_rows if capacity ran out)
  int num_invalid = 0;       ///< skipped: NaN/Inf data, negative radius, or centre on the base
                             ///< centre (no direction n_o)
  double min_distance_m = std::numeric_limits<double>::infinity();  ///< nearest d_o, m
};

/// Velocity dampers (8) that keep the base's footprint away from circular obstacles. For the
/// `circle` footprint:
///
/// Distance: d_o = |p_o - p_b| - r_o - r_b, the gap between the base circle and the obstacle
/// circle. The paper's text prints d_o = |p_o - p_b| - r_o, but it models the base as a circle
/// of radius r_b = 0.5 m and d_s is a distance "that cannot be crossed"; without r_b the bound
/// reaches 0 only when the base CENTRE is d_s from the obstacle's edge, by which time the base
/// circle overlaps the obstacle by r_b - d_s = 0.4 m. The authors' code subtracts BASE_RADIUS
/// too.
///
/// Row: n_o' [I2 0] B(q) u <= xi (d_o - d_s) / (d_i - d_s), with B_b(theta) rotating the
/// base-frame (vx, vy) into the world frame, so a = [R(theta)' n_o; 0 (wz); 0 (arm)]. (The
/// authors' code drops B, which is only right at yaw 0.)
///
/// For `box` and `circles`, d_o is the gap between the obstacle and the footprint's closest
/// point r_c (base frame; for `circles`, one row per circle), and the row is the closest
/// point's approach speed, with the yaw coupling of the base's twist:
///   n' (v_xy + w x r_c) <= xi (d_o - d_s) / (d_i - d_s) + n' v_o,   n, v_xy in the base frame,
/// so a = [n_x, n_y, r_c,x n_y - r_c,y n_x, 0 (arm)]: turning moves the corner, and the QP may
/// turn the base to slip through a gate. (For a centred circle r_c is parallel to n and the
/// yaw term vanishes, which is why the paper's model never uses the yaw.) Every model bounds
/// the speed relative to the obstacle's velocity v_o (zero for a static one).
///
/// The rows are written in the input space through B(q): a = [a_x, a_y, a_wz] are the
/// coefficients of the base twist (vx, vy, wz) in the base frame, which an omni base commands
/// directly. A differential-drive base's (v, omega) give the twist (v, 0, omega), so its row
/// is a = [a_x, a_wz, 0 (arm)]: it can only meet an obstacle beside it by turning, never by
/// sliding sideways. A fixed base gets no rows (it cannot move away).
class ObstacleDamper {
 public:
  explicit ObstacleDamper(const ObstacleDamperConfig& config = {},
                          BaseType base = BaseType::kOmni);  ///< validates
  static constexpr std::string_view name() { return "obstacle_velocity_damper"; }
  const ObstacleDamperConfig& config() const { return config_; }

  /// Appends up to output->capacity() - output->num_rows rows (A has n_u columns), nearest
  /// obstacle first, for the context's obstacles at the base pose q[0..2] = (x_b, y_b,
  /// theta_b) (m, m, rad, world); rows past the ones written are left untouched. If more
  /// obstacles are within d_i than fit, the nearest are kept: they have the tightest bounds
  /// (b grows with d_o), and the farther ones are the least likely to bind. No allocation.
  ObstacleRowsInfo Apply(const LimitContext& context, LimitOutput* output) const;

 private:
  ObstacleDamperConfig config_;
  BaseType base_;
};

// ---- Arm joint position limits as velocity dampers -------------------------------------

/// Defaults: the paper's controller position limits (docs/sources.md §1): pan +-0.75 pi, lift
/// [-1.25 pi, -0.25 pi], elbow +-pi, wrists +-2 pi.
///
/// Damper parameters (no paper value; the authors' code uses the same damper shape):
/// - influence 0.3 rad, safety 0.05 rad, xi = 0.25 rad/s = the arm's u_max. With xi = u_max
///   the damped bound meets the box bound exactly at the influence edge, so the admissible
///   set shrinks continuously. The bound falls at xi / (influence - safety) = 1 /s times the
///   speed, so a joint arriving at 0.25 rad/s is asked to decelerate at 0.25 rad/s^2, far
///   below the arm's 8 rad/s^2, and one tick of latency at 0.25 rad/s costs 2 mrad of the
///   50 mrad safety margin.
/// - Invariance (kinematic model q += dt u): with e = q - q_min - s, any admissible u gives
///   e' >= e (1 - dt xi / (i - s)); dt xi / (i - s) = 0.008 <= 1, so a joint that starts
///   outside the safety margin never enters it, and one inside it is pushed out.
struct JointLimitDamperConfig {
  JointLimitDamperConfig();
  Vector6d q_min;          ///< rad
  Vector6d q_max;          ///< rad; q_max - q_min > 2 * safety
  double influence = 0.3;  ///< rad, > safety: the damper acts within this of a limit
  double safety = 0.05;    ///< rad, >= 0: margin the joint may not enter
  double xi = 0.25;        ///< rad/s, > 0: allowed approach speed at the influence edge
};

/// "" when safety < influence and every joint's range holds both margins, else the error.
RuleError JointLimitsLeaveRoom(const JointLimitDamperConfig& j);

/// The declaration (fields.h): the scenario's controller.joint_limits keys, in their order.
template <class A>
void Fields(A& a, JointLimitDamperConfig& j) {
  a.Number("influence_rad", &j.influence, {kPositive, "rad", "the damper acts within this"});
  a.Number("safety_rad", &j.safety, {kNonNegative, "rad", "margin the joint may not enter"});
  a.Number("xi_radps", &j.xi,
           {kPositive, "rad/s", "approach speed allowed at the influence edge"});
  a.template Vector<6>("q_min_rad", &j.q_min,
                       {kAny, "rad", "lower position limits", false, false, &ArmInputName});
  a.template Vector<6>("q_max_rad", &j.q_max,
                       {kAny, "rad", "upper position limits", false, false, &ArmInputName});
  a.Rule("safety_rad < influence_rad and q_max_rad > q_min_rad + 2 safety_rad",
         [&] { return JointLimitsLeaveRoom(j); });
}

/// What JointLimitDamper::Apply did, per arm joint (bit j = joint j).
struct JointDamperInfo {
  unsigned lower_active = 0;  ///< lower damper within influence
  unsigned upper_active = 0;  ///< upper damper within influence
  unsigned clamped = 0;       ///< the damper bound left [lb, ub] and was clamped into it
};

class JointLimitDamper {
 public:
  /// The default robot's six arm joints with config.q_min, q_max. Validates.
  explicit JointLimitDamper(const JointLimitDamperConfig& config = {});
  /// A robot of sizes `dims` whose n_arm joints have the position limits q_min, q_max (rad,
  /// m; +-inf: no damper on that side) and config's damper parameters (its q_min, q_max, the
  /// scenario's six, are not read). Validates (the same rule as the config's).
  JointLimitDamper(const JointLimitDamperConfig& config, const Dims& dims, const VectorNd& q_min,
                   const VectorNd& q_max);
  static constexpr std::string_view name() { return "joint_position_damper"; }
  const JointLimitDamperConfig& config() const { return config_; }

  /// Tightens the arm entries (n_u_base..n_u-1) of output->lb and ub given the context's
  /// generalized configuration q = [q_b, q_a] (n_q):
  ///   within influence of q_min: lb_j = max(lb_j, -xi (q_j - q_min - s) / (i - s)),
  ///   within influence of q_max: ub_j = min(ub_j,  xi (q_max - q_j - s) / (i - s)),
  /// each damper bound first clamped into the incoming [lb_j, ub_j] so lb <= ub holds on exit
  /// whenever it held on entry. Clamping only happens inside the safety margin (or past the
  /// limit), where the damper asks to move out faster than ub (lb) allows: then lb = ub (the
  /// joint moves out at full admissible speed), never an infeasible box. The two dampers of
  /// one joint cannot contradict each other because q_max - q_min > 2 s (validated).
  JointDamperInfo Apply(const LimitContext& context, LimitOutput* output) const;

 private:
  JointLimitDamperConfig config_;
  Dims dims_;
  VectorNd q_min_, q_max_;  // n_arm
};

static_assert(IsLimit<VelocityLimit>::value && IsLimit<ObstacleDamper>::value &&
              IsLimit<JointLimitDamper>::value);

// ---- Fallbacks for an infeasible QP -----------------------------------------------------

/// min over the box lb <= u <= ub of a' u = sum_i min(a_i lb_i, a_i ub_i). a, lb, ub: size n.
/// (a may be a row of a column-major matrix: A.row(k).)
double MinOverBox(const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& a,
                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                  const Eigen::Ref<const Eigen::VectorXd>& ub);

/// First fallback when the QP is infeasible because inequality rows contradict the bounds
/// (e.g. a noisy distance below d_s asks the base to back away faster than u_max allows).
/// For each of the first num_rows rows of A / b: if b_k < MinOverBox(a_k) it raises b_k to
/// MinOverBox(a_k) + 1e-9 (a hair of slack so round-off cannot leave it infeasible), the
/// smallest change that the box can satisfy: the base then backs away as fast as it can
/// along that row. Rows that were already satisfiable are untouched, so a feasible problem
/// is unchanged. Returns the number of rows raised.
///
/// Each row becomes satisfiable on its own, but rows can still contradict EACH OTHER (two
/// obstacles on opposite sides both closer than d_s). If the QP is still infeasible, use
/// RelaxRowsToStop.
int RelaxRowsToBox(const Eigen::Ref<const Eigen::VectorXd>& lb,
                   const Eigen::Ref<const Eigen::VectorXd>& ub,
                   const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::VectorXd> b,
                   int num_rows);

/// Second fallback: b_k = max(b_k, 0) for the first num_rows rows. The obstacle rows touch
/// only the base columns, so any u with u_b = 0 then satisfies all of them; u_b = 0
/// is inside the box (Validate requires u_min <= 0 <= u_max and the joint dampers touch only
/// the arm), and the arm part can be any point of its (non-empty) box. So the problem is
/// feasible: the base may at worst not approach any obstacle. (For general rows this holds
/// whenever u = 0 is inside the box.) Returns the number of rows raised.
int RelaxRowsToStop(Eigen::Ref<Eigen::VectorXd> b, int num_rows);

}  // namespace mm::control
