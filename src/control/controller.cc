#include "mm/control/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mm/control/manipulability.h"
#include "mm/control/planar.h"

namespace mm::control {
namespace {

// QP rows: the base's obstacle rows, then the arm's when its dampers are on.
int NumRows(const ControllerConfig& c) {
  return c.max_obstacle_rows + (c.arm_avoidance.enabled ? c.max_arm_rows : 0);
}

// A pose-only task does not read the wrench, a controller without obstacle rows no scan.
unsigned RelevantFaults(const ControllerConfig& c) {
  unsigned bits = ~0u;
  if (c.task == TaskMode::kPose) bits &= ~(kWrenchStale | kWrenchSpike | kWrenchFrozen);
  if (!c.avoid_obstacles && !(c.arm_avoidance.enabled && c.arm_avoidance.posts)) {
    bits &= ~kObstaclesStale;
  }
  return bits;
}

// The diagnostics a tick that ends early (a fallback) must not carry over from the last one.
void ClearTick(ControllerOutput* out) {
  out->fallback = Fallback::kNone;
  out->qp1_solved = false;
  out->qp2_solved = false;
  out->qp2_iterations = 0;
  out->num_active = 0;
  out->num_obstacle_rows = 0;
  out->num_arm_rows = 0;
  out->min_arm_distance_m = std::numeric_limits<double>::infinity();
  out->joint_dampers_active = 0;
}

// The arm's position dampers: the config's six limits for a 6-joint arm (the paper's, the
// scenario's keys), the URDF's for any other.
JointLimitDamper MakeJointDamper(const RobotModel& model, const JointLimitDamperConfig& c) {
  if (model.n_arm() == 6) return JointLimitDamper(c, model.dims(), c.q_min, c.q_max);
  return JointLimitDamper(c, model.dims(), model.lower_limits().tail(model.n_arm()),
                          model.upper_limits().tail(model.n_arm()));
}

// The config's robot-sized vectors must have the robot's n_u entries.
const ControllerConfig& CheckSizes(const ControllerConfig& c, const RobotModel& model) {
  const int n_u = model.n_u();
  auto check = [&](const char* field, Eigen::Index size) {
    if (size == n_u) return;
    throw std::invalid_argument(std::string("ControllerConfig.") + field + ": expected " +
                                std::to_string(n_u) + " entries (the robot's inputs n_u), found " +
                                std::to_string(size) + " (ControllerConfigFor sizes them)");
  };
  check("R_diag", c.R_diag.size());
  check("bounds.u_min", c.bounds.u_min.size());
  check("bounds.u_max", c.bounds.u_max.size());
  check("watchdog.brake_accel", c.watchdog.brake_accel.size());
  return c;
}

// Faults after which nothing the controller computes can be trusted: brake to rest.
constexpr unsigned kStopFaults =
    kBaseStale | kBaseJump | kJointsStale | kJointFrozen | kWrenchStale | kObstaclesStale;

}  // namespace

std::string_view ToString(TaskMode mode) { return kTaskModeNames.ToString(mode); }
TaskMode ParseTaskMode(std::string_view name) { return kTaskModeNames.Parse(name); }

std::string_view ToString(ManipulabilityMode mode) {
  return kManipulabilityModeNames.ToString(mode);
}
ManipulabilityMode ParseManipulabilityMode(std::string_view name) {
  return kManipulabilityModeNames.Parse(name);
}

std::string_view ToString(Fallback fallback) { return kFallbackNames.ToString(fallback); }

ControllerConfig ControllerConfigFor(const RobotModel& model) {
  ControllerConfig c;
  const int n_u = model.n_u(), n_ub = model.n_u_base();
  c.R_diag = VectorNd::Ones(n_u);
  c.bounds = VelocityBoundsFor(model.dims());
  const VectorNd accel = c.watchdog.brake_accel;  // the default robot's: base 1, arm 8
  c.watchdog.brake_accel.setConstant(n_u, accel[kNumJoints - 1]);
  c.watchdog.brake_accel.head(n_ub).setConstant(accel[0]);
  return c;
}

WholeBodyController::WholeBodyController(const RobotModel& model, const ControllerConfig& config)
    : model_(model),
      config_((Validate(config), CheckSizes(config, model))),
      pose_task_(config.pose),
      admittance_task_(config.admittance),
      push_(config.push),
      velocity_limit_(config.bounds),
      obstacle_damper_(config.obstacles, model.base_type()),
      arm_damper_(model, config.arm_avoidance),
      joint_damper_(MakeJointDamper(model, config.joint_limits)),
      watchdog_(config.watchdog, model.dims()),
      relevant_faults_(RelevantFaults(config)),
      qp1_(model.n_u(), NumRows(config), 0),
      qp2_(model.n_u(), NumRows(config), 6),
      solver1_(model.n_u(), NumRows(config), 0, config.qp),
      solver2_(model.n_u(), NumRows(config), 6, config.qp) {
  for (auto& m : dJa_dqa_) m.setZero(6, model.n_arm());
  out_.u.setZero(model.n_u());
  JB_.setZero(6, model.n_u());
  u_prev_.setZero(model.n_u());
  linear_.setZero(model.n_u());
  zero_u_.setZero(model.n_u());
  limit_context_.q.setZero(model.n_q());
  qp2_.H = 2.0 * config_.R_diag.asDiagonal();  // constant: (12) keeps only ||u||_R^2
}

void WholeBodyController::Reset() {
  watchdog_.Reset();
  backed_away_m_ = 0.0;
  solver1_.ResetWarmStart();
  solver2_.ResetWarmStart();
  push_.Reset();
}

Vector6d WholeBodyController::ComputeReference(const ControllerInput& in) {
  switch (config_.task) {
    case TaskMode::kPose:
      return pose_task_.Reference(out_.pose_error, in.V_d);
    case TaskMode::kAdmittance:
      return admittance_task_.Reference(out_.pose_error, in.V_d, in.w_d, in.w_ee).V_ref;
    case TaskMode::kPush: {
      const Vector6d V = push_.Update(out_.X_WE.p, out_.pose_error, in.w_ee.head<3>());
      out_.push_contact = push_.in_contact();
      out_.n_push = push_.n_push();
      return V;
    }
  }
  return Vector6d::Zero();
}

namespace {

// (4) expanded: ||A u - V||_Q^2 + ||u||_R^2 = u'(A'QA + R)u - 2 V'QA u + const, for A of N
// columns (Eigen::Dynamic: any robot, fixed capacity).
template <int N, typename JacobianA>
void FillQp1(const JacobianA& JB, const Vector6d& Q_diag, const VectorNd& R_diag,
             const Vector6d& V_ref, const VectorNd& linear, QpProblem* qp) {
  constexpr int kMax = N == Eigen::Dynamic ? kMaxDofs : N;
  using MatrixA6 = Eigen::Matrix<double, N, 6, 0, kMax, 6>;
  using MatrixAA = Eigen::Matrix<double, N, N, 0, kMax, kMax>;
  const MatrixA6 AtQ = JB.transpose() * Q_diag.asDiagonal();
  // lazyProduct: at 9x6x9 Eigen would otherwise pick its blocked GEMM kernel (packing and all),
  // several times slower than the plain loops for this size.
  MatrixAA H = AtQ.lazyProduct(JB);
  H.diagonal() += R_diag;
  qp->H = 2.0 * H;
  qp->g = -2.0 * AtQ * V_ref + linear;
}

}  // namespace

void WholeBodyController::BuildQp1(const Matrix6Nd& JB, const Vector6d& V_ref,
                                   const VectorNd& linear) {
  if (JB.cols() == kNumJoints) {
    // The default robot's sizes: the fixed 9x6x9 product sums in the order the paper's
    // results were computed in (dims.h).
    const Eigen::Map<const Matrix69d, Eigen::AlignedMax> JB9(JB.data());
    FillQp1<kNumJoints>(JB9, config_.Q_diag, config_.R_diag, V_ref, linear, &qp1_);
  } else {
    FillQp1<Eigen::Dynamic>(JB, config_.Q_diag, config_.R_diag, V_ref, linear, &qp1_);
  }
}

bool WholeBodyController::SolveQp1WithFallbacks() {
  const QpSolution* s = &solver1_.Solve(qp1_);
  int iterations = s->iterations;
  if (s->status == QpStatus::kInfeasible && qp1_.num_in > 0) {
    // Obstacle rows contradict the bounds (e.g. a noisy distance below d_s): let the base back
    // away as fast as the bounds allow, then, if rows still contradict each other, stop it.
    RelaxRowsToBox(qp1_.lb, qp1_.ub, qp1_.A_in.topRows(qp1_.num_in), qp1_.b_in, qp1_.num_in);
    out_.fallback = Fallback::kRelaxedObstacleRows;
    s = &solver1_.Solve(qp1_);
    iterations += s->iterations;
    if (s->status == QpStatus::kInfeasible) {
      // b >= 0 lets u = 0 satisfy every row, the arm's too (they touch arm columns): feasible
      // whenever 0 is in the box, i.e. unless a joint damper is pushing a joint out of its margin.
      RelaxRowsToStop(qp1_.b_in, qp1_.num_in);
      out_.fallback = Fallback::kStopTowardObstacles;
      s = &solver1_.Solve(qp1_);
      iterations += s->iterations;
    }
  }
  out_.qp1_solved = true;
  out_.qp1_status = s->status;
  out_.qp1_iterations = iterations;
  if (s->status != QpStatus::kOptimal) return false;
  const bool finite = AtDefaultSize(s->x.size(), [&](auto size) {
    using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
    const Eigen::Map<const Vector> x(s->x.data(), s->x.size());
    if (!x.allFinite()) return false;
    out_.u.resize(x.size());
    Eigen::Map<Vector>(out_.u.data(), x.size()) = x;
    return true;
  });
  if (!finite) return false;
  out_.num_active = static_cast<int>(s->active_set.size());
  return true;
}

void WholeBodyController::SolveQp2(const Matrix6Nd& JB, const VectorNd& linear) {
  // (12): the task-space velocity of QP1's solution stays exact; only the null space moves.
  qp2_.g = linear;
  qp2_.lb = qp1_.lb;
  qp2_.ub = qp1_.ub;
  qp2_.num_in = qp1_.num_in;
  qp2_.A_in.topRows(qp1_.num_in) = qp1_.A_in.topRows(qp1_.num_in);
  qp2_.b_in.head(qp1_.num_in) = qp1_.b_in.head(qp1_.num_in);
  qp2_.num_eq = 6;
  AtDefaultSize(JB.cols(), [&](auto size) {
    using MatrixJ = Eigen::Matrix<double, 6, decltype(size)::value>;
    using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
    const Eigen::Map<const MatrixJ> J(JB.data(), 6, JB.cols());
    qp2_.A_eq.topRows<6>() = J;
    qp2_.b_eq.head<6>() = J * Eigen::Map<const Vector>(out_.u.data(), out_.u.size());
  });
  const QpSolution& s = solver2_.Solve(qp2_);
  out_.qp2_solved = true;
  out_.qp2_status = s.status;
  out_.qp2_iterations = s.iterations;
  // If (12) fails (e.g. round-off makes J B u = J B u* and the bounds look inconsistent), u*
  // is still an optimal answer to the primary task: keep it.
  if (s.status == QpStatus::kOptimal && s.x.allFinite()) {
    out_.u = s.x;
    out_.num_active = static_cast<int>(s.active_set.size());
  }
}

bool WholeBodyController::ApplyLimits(const ControllerInput& in) {
  LimitContext& context = limit_context_;
  context.q.resize(in.q.size());
  const bool finite_q = AtDefaultSize(in.q.size(), [&](auto size) {
    using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
    const Eigen::Map<const Vector> q(in.q.data(), in.q.size());
    Eigen::Map<Vector>(context.q.data(), q.size()) = q;
    return q.allFinite();
  });
  context.dt = config_.dt;
  context.obstacles = in.obstacles;
  context.num_obstacles = in.num_obstacles;
  context.solids = in.solids;
  context.num_solids = in.num_solids;
  LimitOutput limits(qp1_.lb, qp1_.ub, qp1_.A_in, qp1_.b_in);
  limits.Clear();
  // The velocity box first: every exit of Update must respect it, and the dampers clamp into
  // it. Without a finite q no damper can be placed, and the box alone is kept.
  velocity_limit_.Apply(context, &limits);
  qp1_.num_in = 0;
  if (!finite_q) return false;
  if (config_.limit_joints) {
    const JointDamperInfo info = joint_damper_.Apply(context, &limits);
    out_.joint_dampers_active = info.lower_active | info.upper_active;
  }
  if (config_.avoid_obstacles) {
    // The base's rows in their own max_obstacle_rows, so that they leave the arm its rows.
    LimitOutput base_rows(qp1_.lb, qp1_.ub, qp1_.A_in.topRows(config_.max_obstacle_rows),
                          qp1_.b_in.head(config_.max_obstacle_rows));
    base_rows.num_rows = limits.num_rows;
    out_.num_obstacle_rows = obstacle_damper_.Apply(context, &base_rows).num_rows;
    limits.num_rows = base_rows.num_rows;
  }
  if (config_.arm_avoidance.enabled) {
    const ArmRowsInfo arm = arm_damper_.Apply(context, &limits);
    out_.num_arm_rows = arm.num_rows;
    out_.min_arm_distance_m = arm.min_distance_m;
  }
  qp1_.num_in = limits.num_rows;
  return true;
}

void WholeBodyController::EmitSafe(const VectorNd& u) {
  out_.u.resize(u.size());
  AtDefaultSize(u.size(), [&](auto size) {
    using Vector = Eigen::Matrix<double, decltype(size)::value, 1>;
    const Eigen::Index n = u.size();
    Eigen::Map<Vector>(out_.u.data(), n) =
        Eigen::Map<const Vector>(u.data(), n)
            .cwiseMax(Eigen::Map<const Vector>(qp1_.lb.data(), n))
            .cwiseMin(Eigen::Map<const Vector>(qp1_.ub.data(), n));
  });
}

VectorNd WholeBodyController::Brake(const VectorNd& u_prev) const {
  VectorNd u(u_prev.size());
  for (int i = 0; i < u_prev.size(); ++i) {
    const double step = config_.watchdog.brake_accel[i] * config_.dt;
    const double speed = std::isfinite(u_prev[i]) ? std::max(std::abs(u_prev[i]) - step, 0.0) : 0.0;
    u[i] = std::copysign(speed, u_prev[i]);
  }
  return u;
}

Vector6d WholeBodyController::BackAway(const ControllerInput& in) {
  const Vector3d f = in.w_ee.head<3>();
  Vector6d V = Vector6d::Zero();
  if (backed_away_m_ < config_.watchdog.back_away_m && f.norm() > 0.0) {
    V.head<3>() = -config_.watchdog.back_away_speed_mps * f.normalized();
    backed_away_m_ += config_.watchdog.back_away_speed_mps * config_.dt;
  }
  return V;
}

void WholeBodyController::BoundForce(const ControllerInput& in, Vector6d* V_ref) const {
  const Vector3d f = in.w_ee.head<3>();
  const double bound = config_.watchdog.force_bound_factor * in.w_d.head<3>().norm() +
                       config_.watchdog.force_bound_offset_N;
  const double norm = f.norm();
  if (!(norm > bound)) return;
  const Vector3d n = f / norm;
  const double into = V_ref->head<3>().dot(n);
  if (into > 0.0) V_ref->head<3>() -= into * n;
}

void WholeBodyController::ManipulabilityTerm(double yaw, bool want_gradient, VectorNd* linear) {
  linear->setZero(model_.n_u());
  if (!want_gradient) {
    out_.manipulability = ManipulabilityIndex(kin_.J_WE, model_.n_arm());
    return;
  }
  ComputeArmJacobianDerivatives(model_, kin_, &dJa_dqa_);
  VectorNd grad;
  out_.manipulability = ArmManipulabilityGradient(kin_.J_WE, model_.n_arm(), dJa_dqa_, &grad);
  *linear = -config_.manipulability_weight * config_.dt *
            ApplyInputMapTranspose(model_.base_type(), PlanarRotation(yaw), grad);
}

const ControllerOutput& WholeBodyController::Update(const ControllerInput& raw) {
  using Clock = std::chrono::steady_clock;
  u_prev_ = out_.u;
  const VectorNd& u_prev = u_prev_;
  if (raw.q.size() != model_.n_q()) {  // not this robot's q: nothing can be computed
    ClearTick(&out_);
    out_.qp1_status = QpStatus::kBadInput;
    out_.qp1_iterations = 0;
    out_.fallback = Fallback::kZeroCommand;
    out_.u.setZero(model_.n_u());
    return out_;
  }
  const ControllerInput& in = watchdog_.Check(raw, u_prev);
  out_.input_faults = watchdog_.faults() & relevant_faults_;
  ClearTick(&out_);
  out_.push_contact = push_.in_contact();  // kept through a fallback tick
  out_.n_push = push_.n_push();

  if (!ApplyLimits(in)) {
    out_.qp1_status = QpStatus::kBadInput;
    out_.qp1_iterations = 0;
    out_.fallback = Fallback::kZeroCommand;
    EmitSafe(VectorNd::Zero(model_.n_u()));
    return out_;
  }

  ComputeKinematics(model_, in.q, &kin_);
  out_.X_WE = kin_.X_WE;
  out_.pose_error = PoseError(in.desired, kin_.X_WE);
  const unsigned faults = out_.input_faults;
  const bool frozen_in_contact =
      (faults & kWrenchFrozen) && in.w_ee.head<3>().norm() >= config_.watchdog.contact_N;
  if ((faults & kStopFaults) || ((faults & kWrenchFrozen) && !frozen_in_contact)) {
    out_.qp1_status = QpStatus::kBadInput;
    out_.qp1_iterations = 0;
    out_.fallback = Fallback::kSafeStop;
    EmitSafe(Brake(u_prev));
    return out_;
  }
  if (!frozen_in_contact) backed_away_m_ = 0.0;

  const double yaw = model_.n_q_base() > 0 ? in.q[2] : 0.0;
  InputJacobian(model_, kin_.J_WE, yaw, &JB_);
  const Matrix6Nd& JB = JB_;

  // Manipulability (9) and the linear term -w dt B' grad_m of (11) / (12).
  const bool want_gradient =
      config_.manipulability != ManipulabilityMode::kOff && config_.manipulability_weight > 0.0;
  ManipulabilityTerm(yaw, want_gradient, &linear_);
  const VectorNd& linear = linear_;

  if (frozen_in_contact) {
    out_.V_ref = BackAway(in);
    out_.fallback = Fallback::kBackAway;
  } else {
    out_.V_ref = ComputeReference(in);
    if (config_.task == TaskMode::kAdmittance) BoundForce(in, &out_.V_ref);
  }
  if (!out_.V_ref.allFinite()) out_.V_ref.setZero();  // a bad reference must not poison u

  const VectorNd& qp1_linear =
      config_.manipulability == ManipulabilityMode::kObjective ? linear : zero_u_;
  BuildQp1(JB, out_.V_ref, qp1_linear);

  const auto start = Clock::now();
  if (!SolveQp1WithFallbacks()) {
    out_.fallback = Fallback::kZeroCommand;
    EmitSafe(VectorNd::Zero(model_.n_u()));
  } else if (config_.manipulability == ManipulabilityMode::kConstraint && want_gradient) {
    SolveQp2(JB, linear);
  }
  out_.solve_time_s = std::chrono::duration<double>(Clock::now() - start).count();

  // The solver meets the bounds to round-off; clamp so the command is inside them exactly.
  EmitSafe(out_.u);
  return out_;
}

}  // namespace mm::control
