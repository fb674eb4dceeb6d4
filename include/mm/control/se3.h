// Small rigid-body helpers shared by the whole controller: fixed-size types, poses, the
// orientation error of (5) and the planar slerp of (14).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "mm/control/dims.h"

namespace mm::control {

using Vector2d = Eigen::Vector2d;
using Vector3d = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Quaterniond = Eigen::Quaterniond;
// The default robot's fixed sizes (dims.h), for the layers that still hold it fixed; the
// controller's own vectors are VectorNd, Matrix6Nd.
using Vector9d = Eigen::Matrix<double, kNumJoints, 1>;
using Matrix9d = Eigen::Matrix<double, kNumJoints, kNumJoints>;
using Matrix69d = Eigen::Matrix<double, 6, kNumJoints>;

/// A rigid pose: position p (m) and unit orientation quaternion q, both in the parent frame
/// (the world frame unless a name says otherwise). A twist is [v; omega] (m/s, rad/s) and a
/// wrench [f; tau] (N, N m), linear part first, as in the paper.
struct Pose {
  Vector3d p = Vector3d::Zero();
  Quaterniond q = Quaterniond::Identity();
};

/// Orientation error of (5): the vector part of dQ = Q_d * Q_ee^-1, in the world frame.
/// q and -q are the same rotation, so dQ is taken with a non-negative scalar part; the error is
/// then the short way round, of norm sin(angle / 2).
inline Vector3d OrientationError(const Quaterniond& q_desired, const Quaterniond& q_actual) {
  const Quaterniond dq = q_desired * q_actual.conjugate();
  return dq.w() >= 0.0 ? Vector3d(dq.vec()) : Vector3d(-dq.vec());
}

/// Pose error dP = [p_d - p_ee; d_eps] of (5), world frame.
inline Vector6d PoseError(const Pose& desired, const Pose& actual) {
  Vector6d e;
  e.head<3>() = desired.p - actual.p;
  e.tail<3>() = OrientationError(desired.q, actual.q);
  return e;
}

/// Spherical linear interpolation of two planar unit vectors, (14):
///   slerp(a, b, alpha) = sin((1 - alpha) theta) / sin(theta) a + sin(alpha theta) / sin(theta) b.
/// In the plane this is a rotated by alpha times the signed angle from a to b, which is what we
/// compute: it equals the formula wherever the formula is defined, stays finite as theta -> 0,
/// and takes the counter-clockwise way when a and b are opposite. alpha < 0 turns a away from
/// b, as the pushing law wants.
inline Vector2d Slerp(const Vector2d& a, const Vector2d& b, double alpha) {
  const double theta = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  const double c = std::cos(alpha * theta), s = std::sin(alpha * theta);
  return Vector2d(c * a.x() - s * a.y(), s * a.x() + c * a.y());
}

/// Skew-symmetric matrix [v]x with [v]x w = v x w.
inline Matrix3d Skew(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace mm::control
