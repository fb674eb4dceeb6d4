#include "mm/control/watchdog.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mm/control/planar.h"

namespace mm::control {
namespace {

// The base pose after moving with the base inputs u_b for dt: the base-frame twist (vx, vy,
// wz) of an omni base, (v, 0, omega) of a diff drive.
Vector3d Odometry(BaseType base, const Vector3d& pose, const VectorNd& u, double dt) {
  const bool omni = base == BaseType::kOmni;
  const Eigen::Vector2d v_B(u[0], omni ? u[1] : 0.0);
  const double wz = omni ? u[2] : u[1];
  const Eigen::Vector2d v_W = PlanarRotation(pose.z()) * v_B;
  return Vector3d(pose.x() + v_W.x() * dt, pose.y() + v_W.y() * dt, pose.z() + wz * dt);
}

}  // namespace

InputWatchdog::InputWatchdog(const WatchdogConfig& config, const Dims& dims)
    : config_((Validate(config), config)), dims_(dims), arm_prev_(VectorNd::Zero(dims.n_arm)) {
  joint_still_s_.fill(0.0);
}

void InputWatchdog::Reset() {
  started_ = false;
  faults_ = 0;
  joints_frozen_ = 0;
  joint_still_s_.fill(0.0);
  spike_count_ = identical_count_ = 0;
}

// A reading is new when its stamp moved on, or when it was taken at this tick's time (which
// also makes a caller that never sets times, t = stamps = 0, look fresh on every tick). The
// jump test needs time to have passed; after a gap in the stream (tracking lost, then found)
// the first reading is taken as it is: the robot stood still meanwhile, and the odometry has
// nothing better.
InputWatchdog::BaseReading InputWatchdog::ReadBase(const ControllerInput& in,
                                                   const VectorNd& u_prev) const {
  if (dims_.base == BaseType::kFixed) return {Vector3d::Zero(), false, true};
  const Vector3d reading = in.q.head<3>();
  const bool is_new = in.stamp.base > base_seen_stamp_ || in.stamp.base == in.t;
  if (!started_ || !config_.enabled) return {reading, is_new, true};
  const Vector3d predicted = Odometry(dims_.base, base_, u_prev, in.t - last_t_);
  if (!is_new) return {predicted, false, false};
  const bool gap = in.stamp.base - base_seen_stamp_ > config_.max_age_base_s;
  if (gap || in.t <= last_t_) return {reading, true, true};
  const Vector3d d = reading - predicted;
  const bool jump = d.head<2>().norm() > config_.jump_m ||
                    std::abs(std::remainder(d.z(), 2.0 * M_PI)) > config_.jump_rad;
  return {jump ? predicted : reading, true, !jump};
}

Vector3d InputWatchdog::BaseEstimate(const ControllerInput& in, const VectorNd& u_prev) const {
  return ReadBase(in, u_prev).pose;
}

void InputWatchdog::CheckJoints(const ControllerInput& in, const VectorNd& u_prev, double dt) {
  if (in.t - in.stamp.joints > config_.max_age_joints_s) faults_ |= kJointsStale;
  const auto arm = in.q.tail(dims_.n_arm);
  const int u0 = dims_.n_u_base();
  if (started_ && dt > 0.0) {
    for (int j = 0; j < dims_.n_arm; ++j) {
      const unsigned bit = 1u << j;
      if (arm[j] != arm_prev_[j]) {  // moving: alive (and a frozen one thawed)
        joint_still_s_[j] = 0.0;
        joints_frozen_ &= ~bit;
      } else if (std::abs(u_prev[u0 + j]) >= config_.joint_freeze_min_rate) {
        joint_still_s_[j] += dt;
        if (joint_still_s_[j] >= config_.joint_freeze_s) joints_frozen_ |= bit;
      }
    }
  }
  arm_prev_ = arm;
  if (joints_frozen_ != 0) faults_ |= kJointFrozen;
}

// Spikes and freezes are judged per new FT sample (the sensor's stamp moved on); between
// samples the held value is simply the latest.
void InputWatchdog::CheckWrench(const ControllerInput& in) {
  if (in.t - in.stamp.wrench > config_.max_age_wrench_s) faults_ |= kWrenchStale;
  const Vector6d& w = in.w_ee;
  if (!started_ || in.t <= last_t_) {  // no time has passed: nothing to judge a rate by
    wrench_good_ = wrench_prev_ = w;
    wrench_good_stamp_ = wrench_seen_stamp_ = in.stamp.wrench;
    return;
  }
  if (in.stamp.wrench > wrench_seen_stamp_) JudgeWrenchSample(w, in.stamp.wrench);
  if (spike_count_ > 0) faults_ |= kWrenchSpike;  // a sample held back, still in use
  if (config_.freeze_samples > 0 && identical_count_ >= config_.freeze_samples) {
    faults_ |= kWrenchFrozen;
  }
}

void InputWatchdog::JudgeWrenchSample(const Vector6d& w, double stamp) {
  wrench_seen_stamp_ = stamp;
  identical_count_ = w == wrench_prev_ ? identical_count_ + 1 : 0;
  wrench_prev_ = w;
  const double allowed =
      config_.max_wrench_rate_N_per_s * (stamp - wrench_good_stamp_) + config_.wrench_noise_N;
  const bool jump = (w.head<3>() - wrench_good_.head<3>()).norm() > allowed;
  if (jump && spike_count_ < config_.spike_samples) {
    ++spike_count_;
    return;
  }
  spike_count_ = 0;
  wrench_good_ = w;
  wrench_good_stamp_ = stamp;
}

const ControllerInput& InputWatchdog::Check(const ControllerInput& in, const VectorNd& u_prev) {
  checked_ = in;
  faults_ = 0;
  if (!config_.enabled) return checked_;
  const double dt = started_ ? in.t - last_t_ : 0.0;
  const BaseReading base = ReadBase(in, u_prev);
  if (base.is_new) base_seen_stamp_ = in.stamp.base;
  if (base.accepted) {
    base_good_stamp_ = in.stamp.base;
  } else if (base.is_new) {
    faults_ |= kBaseJump;
  }
  base_ = base.pose;
  const bool moving_base = dims_.base != BaseType::kFixed;
  if (moving_base && in.t - base_good_stamp_ > config_.max_age_base_s) faults_ |= kBaseStale;
  CheckJoints(in, u_prev, dt);
  CheckWrench(in);
  if (in.t - in.stamp.obstacles > config_.max_age_obstacles_s) faults_ |= kObstaclesStale;
  if (moving_base) checked_.q.head<3>() = base_;
  checked_.w_ee = wrench_good_;
  started_ = true;
  last_t_ = in.t;
  return checked_;
}

}  // namespace mm::control
