// The planar base rotation R(theta) and the input map B(q) of (1) it builds.
//
// The base's inputs (vx, vy) are in the base frame; the world sees R(theta) (vx, vy), with
// theta the base yaw. Every x-y frame change in the controller (base or sensor to world, and
// back) goes through PlanarRotation, so the sign convention is written once.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "mm/control/dims.h"
#include "mm/control/se3.h"

namespace mm::control {

/// R(theta) = [c -s; s c], the rotation by theta (rad) about the world z axis, restricted to
/// the x-y plane. cos and sin are evaluated once, at construction, so applying it in a loop
/// costs four multiplications per vector.
class PlanarRotation {
 public:
  explicit PlanarRotation(double theta) : c_(std::cos(theta)), s_(std::sin(theta)) {}

  double cos() const { return c_; }
  double sin() const { return s_; }

  /// R(theta)' = R(-theta): maps world-frame vectors back into the rotated frame.
  PlanarRotation inverse() const { return PlanarRotation(c_, -s_); }

  /// R(theta) v.
  Vector2d operator*(const Vector2d& v) const {
    return Vector2d(c_ * v.x() - s_ * v.y(), s_ * v.x() + c_ * v.y());
  }

  Eigen::Matrix2d matrix() const {
    Eigen::Matrix2d R;
    R << c_, -s_, s_, c_;
    return R;
  }

 private:
  PlanarRotation(double c, double s) : c_(c), s_(s) {}

  double c_, s_;
};

/// p_W = p_WF + R(theta_WF) p_F: a point given in frame F (pose X_WF = (x, y, theta), m and
/// rad) in world coordinates.
inline Vector2d TransformPoint(const Vector3d& X_WF, const Vector2d& p_F) {
  return X_WF.head<2>() + PlanarRotation(X_WF.z()) * p_F;
}

/// B(q) u of (1): qdot from the inputs. Only the base translation turns, by R(theta_b).
inline Vector9d ApplyInputMap(const PlanarRotation& R_WB, const Vector9d& u) {
  Vector9d qdot = u;
  qdot.head<2>() = R_WB * u.head<2>();
  return qdot;
}

/// B(q)' v: a gradient in q pulled back to the inputs, as the manipulability term of (11)
/// needs.
inline Vector9d ApplyInputMapTranspose(const PlanarRotation& R_WB, const Vector9d& v) {
  Vector9d Bt_v = v;
  Bt_v.head<2>() = R_WB.inverse() * v.head<2>();
  return Bt_v;
}

}  // namespace mm::control
