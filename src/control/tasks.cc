#include "mm/control/tasks.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mm::control {

RuleError GainIsPsd(const Matrix6d& K, const char* key) {
  const std::string expected = "expected a finite symmetric positive semidefinite 6x6 matrix, ";
  if (!K.allFinite()) return {key, expected + "found a NaN or Inf entry"};
  const double scale = 1.0 + K.cwiseAbs().maxCoeff();
  if ((K - K.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    return {key, expected + "found a non-symmetric one"};
  }
  // PSD test without an eigen-solver: K + tol I must have a Cholesky factor. (A plain LLT
  // of K would reject singular PSD gains such as diag(1, 1, 0, 1, 1, 1).)
  const Matrix6d shifted = K + 1e-12 * scale * Matrix6d::Identity();
  if (Eigen::LLT<Matrix6d>(shifted).info() != Eigen::Success) {
    return {key, expected + "found an indefinite one"};
  }
  return {};
}

void ValidateGainMatrix(const Matrix6d& K, std::string_view field) {
  const RuleError e = GainIsPsd(K, "K");
  if (!e.path.empty()) throw std::invalid_argument(std::string(field) + ": " + e.message);
}

namespace {

// Scales v to norm `limit` if it is longer; returns whether it did.
bool ClipNorm(Eigen::Ref<Vector3d> v, double limit) {
  const double n = v.norm();
  if (n > limit) {
    v *= limit / n;
    return true;
  }
  return false;
}

}  // namespace

PoseTask::PoseTask(const PoseTaskConfig& config) : config_(config) {
  Validate(config_);
}

Vector6d PoseTask::Reference(const Vector6d& dP, const Vector6d& V_d) const {
  return config_.Kp * dP + V_d;  // (5)
}

Vector6d PoseTask::Reference(const Pose& desired, const Pose& actual, const Vector6d& V_d) const {
  return Reference(PoseError(desired, actual), V_d);
}

AdmittanceTask::AdmittanceTask(const AdmittanceTaskConfig& config) : config_(config) {
  Validate(config_);
}

AdmittanceReference AdmittanceTask::Reference(const Vector6d& dP, const Vector6d& V_d,
                                              const Vector6d& w_d, const Vector6d& w_ee) const {
  AdmittanceReference out;
  out.dw = w_d - w_ee;  // dw of (6); w_ee is applied BY the EE, world frame (see tasks.h)
  if (!out.dw.allFinite()) {
    out.wrench_valid = false;
    out.dw.setZero();
  }
  out.force_saturated = ClipNorm(out.dw.head<3>(), config_.max_force_error_N);
  out.torque_saturated = ClipNorm(out.dw.tail<3>(), config_.max_torque_error_Nm);
  out.V_ref = V_d + config_.Kp * dP + config_.Kf * out.dw;  // (7)
  return out;
}

AdmittanceReference AdmittanceTask::Reference(const Pose& desired, const Pose& actual,
                                              const Vector6d& V_d, const Vector6d& w_d,
                                              const Vector6d& w_ee) const {
  return Reference(PoseError(desired, actual), V_d, w_d, w_ee);
}

}  // namespace mm::control
