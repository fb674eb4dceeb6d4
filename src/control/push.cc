#include "mm/control/push.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mm/control/tasks.h"

namespace mm::control {

PushTask::PushTask(const PushTaskConfig& config) : config_(config) {
  Validate(config_);
  set_goal(config_.goal_xy_m);
}

void PushTask::set_goal(const Vector2d& goal_xy) {
  if (!goal_xy.allFinite()) {
    std::ostringstream os;
    os << "PushTaskConfig.goal_xy_m: expected finite, found (" << goal_xy.x() << ", " << goal_xy.y()
       << ")";
    throw std::invalid_argument(os.str());
  }
  config_.goal_xy_m = goal_xy;
}

void PushTask::Reset() {
  initialized_ = false;
  in_contact_ = false;
  goal_reached_ = false;
}

void PushTask::Reset(const Vector3d& p_ee) {
  Reset();
  const Vector2d dp = config_.goal_xy_m - p_ee.head<2>();
  const double dist = dp.norm();
  if (std::isfinite(dist) && dist >= config_.goal_tolerance_m) {
    n_p_ = dp / dist;
    n_f_ = n_p_;
    n_push_ = n_p_;
    initialized_ = true;
  }
}

Vector6d PushTask::Update(const Vector3d& p_ee, const Vector6d& dP, const Vector3d& f_ee) {
  const PushTaskConfig& c = config_;

  // n_p, or none at (or with no idea of) the goal.
  const Vector2d dp = c.goal_xy_m - p_ee.head<2>();  // dp_xy = S_xy dp
  const double dist = dp.norm();
  const bool have_n_p = std::isfinite(dist) && dist >= c.goal_tolerance_m;
  goal_reached_ = std::isfinite(dist) && dist < c.goal_tolerance_m;
  if (have_n_p) n_p_ = dp / dist;

  // Modified (13). A NaN force fails the comparison and counts as no force.
  const Vector2d f_xy = f_ee.head<2>();  // S_xy f_ee
  const double f_norm = f_xy.norm();
  in_contact_ = f_norm >= c.f_threshold_N && std::isfinite(f_norm) && f_norm > 0.0;
  if (in_contact_) {
    n_f_ = f_xy / f_norm;  // points from the EE into the object (f_ee is applied by the EE)
    initialized_ = true;
  } else if (have_n_p) {
    n_f_ = initialized_ ? Vector2d(Slerp(n_f_, n_p_, c.alpha_f)) : n_p_;
    initialized_ = true;
  }
  // else: no force and no goal direction: keep n_f as it was.

  Vector6d V_ref = Vector6d::Zero();
  V_ref.tail<4>() = (c.Kp * dP).tail<4>();  // [0 0; 0 I4] Kp dP of (15)
  if (have_n_p) {
    n_push_ = Slerp(n_f_, n_p_, c.alpha_push);  // (14)
    V_ref.head<2>() = c.v_push * n_push_;       // [I2; 0] v_push n_push of (15)
  }
  // Without n_p the x-y rows stay 0: the EE holds still in x-y (stop pushing at the goal).
  return V_ref;
}

Vector6d PushTask::Update(const Pose& actual, const Pose& desired, const Vector3d& f_ee) {
  return Update(actual.p, PoseError(desired, actual), f_ee);
}

}  // namespace mm::control
