// The whole-body controller: each 8 ms tick it turns measurements and the reference into joint
// velocities u by solving the QP (4), optionally followed by the hierarchical QP (12).
//
//   QP1 (4):  min ||J B u - V_ref||_Q^2 + ||u||_R^2 [- w dt grad_m' B u  (11), Objective form]
//             s.t. lb <= u <= ub (velocity bounds tightened by the arm's position dampers),
//                  obstacle velocity dampers (8).
//   QP2 (12): min -w dt grad_m' B u + ||u||_R^2   (Constraint form)
//             s.t. J B u = J B u*, the same bounds and rows.
//
// In the solver's form 1/2 u'Hu + g'u: H = 2 (A'QA + R), g = -2 A'Q V_ref (+ the linear term),
// A = J B. Everything is allocated in the constructor; Update() does not allocate.
#pragma once

#include <array>
#include <limits>
#include <string_view>

#include "mm/control/arm_collision.h"
#include "mm/control/controller_input.h"
#include "mm/control/dims.h"
#include "mm/control/enum_names.h"
#include "mm/control/fields.h"
#include "mm/control/input_fault.h"
#include "mm/control/kinematics.h"
#include "mm/control/limits.h"
#include "mm/control/push.h"
#include "mm/control/qp.h"
#include "mm/control/robot_model.h"
#include "mm/control/tasks.h"
#include "mm/control/watchdog.h"

namespace mm::control {

/// Where V_ref comes from.
enum class TaskMode {
  kPose,        ///< pose tracking (5)
  kAdmittance,  ///< admittance (7)
  kPush,        ///< pushing (13)-(15)
};
/// The scenario file's `task.mode` names.
inline constexpr auto kTaskModeNames = MakeEnumNames<TaskMode>(
    "task mode",
    {{TaskMode::kPose, "pose"}, {TaskMode::kAdmittance, "admittance"}, {TaskMode::kPush, "push"}});
std::string_view ToString(TaskMode mode);
TaskMode ParseTaskMode(std::string_view name);  ///< throws std::invalid_argument listing names

enum class ManipulabilityMode {
  kOff,         ///< no manipulability term
  kObjective,   ///< (11) added to the objective of (4)
  kConstraint,  ///< the second QP (12)
};
/// The scenario file's `controller.manipulability` names.
inline constexpr auto kManipulabilityModeNames = MakeEnumNames<ManipulabilityMode>(
    "manipulability mode", {{ManipulabilityMode::kOff, "off"},
                            {ManipulabilityMode::kObjective, "objective"},
                            {ManipulabilityMode::kConstraint, "constraint"}});
std::string_view ToString(ManipulabilityMode mode);
ManipulabilityMode ParseManipulabilityMode(std::string_view name);

/// What the controller did when a QP had no usable solution. Each step keeps every constraint
/// it can: the obstacle rows are relaxed only as far as needed, the base is stopped only when
/// that is not enough, and a zero command is the last resort.
enum class Fallback {
  kNone,
  kRelaxedObstacleRows,  ///< rows raised to what the bounds can satisfy (RelaxRowsToBox)
  kStopTowardObstacles,  ///< rows raised to 0: the base may not approach any obstacle
  kZeroCommand,          ///< QP1 failed for another reason: u = 0 (clamped into the bounds)
  kSafeStop,  ///< an input is stale or implausible (watchdog.h): brake to rest at the accel limits
  kBackAway,  ///< the FT sensor froze in contact: the EE backs away along the last contact normal
};
/// The names of ControllerOutput::fallback (Python's `fallback`, the metrics' column names).
inline constexpr auto kFallbackNames =
    MakeEnumNames<Fallback>("fallback", {{Fallback::kNone, "none"},
                                         {Fallback::kRelaxedObstacleRows, "relaxed_obstacle_rows"},
                                         {Fallback::kStopTowardObstacles, "stop_toward_obstacles"},
                                         {Fallback::kZeroCommand, "zero_command"},
                                         {Fallback::kSafeStop, "safe_stop"},
                                         {Fallback::kBackAway, "back_away"}});
std::string_view ToString(Fallback fallback);

/// Defaults are the paper's values for the default robot: R = I9 (all experiments), Q = 100 I6
/// and Kp = I6 (full-pose tracking, Section IV-B), the controller's velocity bounds, the
/// slalom's damper parameters. ControllerConfigFor sizes them (R, bounds, brake_accel: n_u
/// entries) for another robot.
struct ControllerConfig {
  double dt = 0.008;                            ///< s, the control period (125 Hz)
  Vector6d Q_diag = Vector6d::Constant(100.0);  ///< diagonal of Q >= 0
  VectorNd R_diag = VectorNd::Ones(kNumJoints);  ///< diagonal of R > 0, n_u entries
  TaskMode task = TaskMode::kPose;
  PoseTaskConfig pose;
  AdmittanceTaskConfig admittance;
  PushTaskConfig push;
  VelocityBounds bounds;
  bool avoid_obstacles = true;
  ObstacleDamperConfig obstacles;
  int max_obstacle_rows = 16;  ///< QP rows reserved for obstacles (nearest kept), in [0, 256]
  /// The arm's capsule dampers (arm_collision.h); off by default.
  ArmCollisionConfig arm_avoidance;
  /// QP rows reserved for them (tightest kept) when enabled, in [0, 256]; none when disabled,
  /// so the paper's QP is unchanged.
  int max_arm_rows = 32;
  bool limit_joints = true;
  JointLimitDamperConfig joint_limits;
  ManipulabilityMode manipulability = ManipulabilityMode::kOff;
  double manipulability_weight = 0.0;  ///< w >= 0 of (11) and (12)
  QpSettings qp;
  WatchdogConfig watchdog;  ///< input freshness and plausibility (watchdog.h)
};

// The specs of the fields the scenario's controller section holds too (controller.Q, .R,
// manipulability.weight, obstacles.max_rows, arm_avoidance.max_rows): declared once, here.
inline const VectorSpec kQDiagSpec{kNonNegative, "", "diagonal of Q in (4)", true};
inline const VectorSpec kRDiagSpec{kPositive, "", "diagonal of R in (4)", true};
inline const NumberSpec kManipulabilityWeightSpec{kNonNegative, "", "w of (11), (12)"};
inline const IntSpec kObstacleRowsSpec{0, 256, "QP rows reserved for obstacles"};
inline const IntSpec kArmRowsSpec{0, 256, "QP rows reserved for the arm when enabled"};

/// The declaration (fields.h) of the controller's own fields; the sub-configs (tasks,
/// dampers, watchdog) are checked by their own constructors.
template <class A>
void Fields(A& a, ControllerConfig& c) {
  a.Number("dt", &c.dt, {kPositive, "s", "the control period"});
  a.template Vector<6>("Q_diag", &c.Q_diag, kQDiagSpec);
  a.Vector("R_diag", &c.R_diag, kRDiagSpec);
  a.Section("bounds", "the input bounds", [&](auto& b) { Fields(b, c.bounds); });
  a.Integer("max_obstacle_rows", &c.max_obstacle_rows, kObstacleRowsSpec);
  a.Integer("max_arm_rows", &c.max_arm_rows, kArmRowsSpec);
  a.Number("manipulability_weight", &c.manipulability_weight, kManipulabilityWeightSpec);
  a.Section("qp", "the QP solver", [&](auto& q) {
    q.Integer("max_iterations", &c.qp.max_iterations,
              {1, std::numeric_limits<int>::max(), "active-set changes"});
  });
}

/// Throws std::invalid_argument naming the field unless `config` satisfies its declaration.
void Validate(const ControllerConfig& config);

/// The defaults sized for `model`: R = I (n_u), the paper's bounds per input
/// (VelocityBoundsFor), braking at the default robot's base and arm accelerations per input.
ControllerConfig ControllerConfigFor(const RobotModel& model);

/// The command and what it took to get it.
struct ControllerOutput {
  /// n_u inputs: the base's in the base frame ((vx, vy, wz) omni, (v, omega) diff drive), then
  /// the arm's rates.
  VectorNd u = VectorNd::Zero(kNumJoints);
  Vector6d V_ref = Vector6d::Zero();  ///< the reference twist given to (4)
  Pose X_WE;                          ///< measured EE pose
  Vector6d pose_error = Vector6d::Zero();  ///< dP of (5)
  double manipulability = 0.0;             ///< m(q) of (9)
  /// QP (4) was solved this tick; false when no QP ran (the watchdog's safe stop, a q that is
  /// not finite), so that a stop by design is not counted as a solver failure.
  bool qp1_solved = false;
  QpStatus qp1_status = QpStatus::kBadInput;  ///< kBadInput when !qp1_solved
  int qp1_iterations = 0;
  bool qp2_solved = false;  ///< the Constraint form ran this tick
  QpStatus qp2_status = QpStatus::kBadInput;
  int qp2_iterations = 0;
  int num_active = 0;                 ///< active bounds and rows at the emitted solution
  int num_obstacle_rows = 0;          ///< damper rows in the QP this tick
  unsigned joint_dampers_active = 0;  ///< bit j: arm joint j's position damper binds its bounds
  Fallback fallback = Fallback::kNone;
  unsigned input_faults = 0;  ///< bits of InputFault (watchdog.h) the watchdog saw this tick
  double solve_time_s = 0.0;  ///< wall time of the QP solve(s)
  /// Arm capsule damper rows in the QP this tick.
  int num_arm_rows = 0;
  /// m: the nearest capsule-obstacle distance the arm dampers saw within d_i (+inf: none).
  double min_arm_distance_m = std::numeric_limits<double>::infinity();
  /// The push task's (push.h) contact flag and direction after this tick (kPush only).
  bool push_contact = false;
  Vector2d n_push = Vector2d::UnitX();
};

class WholeBodyController {
 public:
  /// Validates the config (throws std::invalid_argument, also when R_diag, the bounds or
  /// brake_accel do not have the robot's n_u entries) and allocates everything. The arm's
  /// position dampers use config.joint_limits' q_min, q_max for a 6-joint arm and the URDF's
  /// limits for any other.
  WholeBodyController(const RobotModel& model, const ControllerConfig& config = {});

  /// One control tick. Never throws, never allocates, never returns NaN or a command outside
  /// the velocity bounds. An input whose q does not have the robot's n_q entries gets the zero
  /// command (kBadInput).
  const ControllerOutput& Update(const ControllerInput& input);

  /// The base pose this tick's Update(input) will use: the motion-capture reading when it is
  /// fresh and plausible, else the odometry estimate (for placing this tick's scan).
  Vector3d BaseEstimate(const ControllerInput& input) const {
    return watchdog_.BaseEstimate(input, out_.u);
  }

  /// Forget the QP warm starts, the pushing state and the watchdog's history.
  void Reset();

  const ControllerConfig& config() const { return config_; }
  const RobotModel& model() const { return model_; }
  /// The push task's state (n_f, n_push, contact) for diagnostics.
  const PushTask& push_task() const { return push_; }

 private:
  /// QP1's box and rows from the limits; false (box only) when q is not finite.
  bool ApplyLimits(const ControllerInput& input);
  Vector6d ComputeReference(const ControllerInput& input);
  void BuildQp1(const Matrix6Nd& JB, const Vector6d& V_ref, const VectorNd& linear);
  bool SolveQp1WithFallbacks();
  void SolveQp2(const Matrix6Nd& JB, const VectorNd& linear);
  void EmitSafe(const VectorNd& u);
  /// u_prev moved toward rest by at most the braking acceleration for one period.
  VectorNd Brake(const VectorNd& u_prev) const;
  /// The manipulability m and the linear term -w dt B' grad_m of (11) / (12) into `linear`.
  void ManipulabilityTerm(double yaw, bool want_gradient, VectorNd* linear);
  /// V_ref away from the contact along the last plausible force, until back_away_m is covered.
  Vector6d BackAway(const ControllerInput& input);
  /// In admittance: above the force bound, V_ref may not push further into the contact.
  void BoundForce(const ControllerInput& input, Vector6d* V_ref) const;

  RobotModel model_;
  ControllerConfig config_;
  PoseTask pose_task_;
  AdmittanceTask admittance_task_;
  PushTask push_;
  VelocityLimit velocity_limit_;
  ObstacleDamper obstacle_damper_;
  ArmCollisionDamper arm_damper_;
  JointLimitDamper joint_damper_;
  InputWatchdog watchdog_;
  unsigned relevant_faults_;  // InputFault bits that matter for this task and these limits
  double backed_away_m_ = 0.0;

  // Per-tick scratch, kept here so that a tick copies and allocates nothing.
  KinematicsData kin_;
  std::array<Matrix6Nd, kMaxDofs> dJa_dqa_;
  Matrix6Nd JB_;     // J B of this tick
  VectorNd u_prev_;  // the previous tick's command
  VectorNd linear_;  // the manipulability term (zero when off)
  VectorNd zero_u_;  // n_u zeros: QP1's linear term unless the Objective form asks for one
  LimitContext limit_context_;
  QpProblem qp1_, qp2_;
  QpSolver solver1_, solver2_;
  ControllerOutput out_;
};

}  // namespace mm::control
