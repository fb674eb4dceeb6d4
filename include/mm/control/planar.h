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

/// B(q) u of (1): qdot (n_q) from the inputs u (n_u). Omni: only the base translation turns,
/// by R(theta_b); diff drive: (v, omega) become (cos theta v, sin theta v, omega); fixed: none.
inline VectorNd ApplyInputMap(BaseType base, const PlanarRotation& R_WB, const VectorNd& u) {
  if (base == BaseType::kFixed) return u;
  if (base == BaseType::kOmni) {
    VectorNd qdot = u;
    qdot.head<2>() = R_WB * u.head<2>();
    return qdot;
  }
  VectorNd qdot(u.size() + 1);
  qdot[0] = R_WB.cos() * u[0];
  qdot[1] = R_WB.sin() * u[0];
  qdot.tail(u.size() - 1) = u.tail(u.size() - 1);
  return qdot;
}

/// B(q)' v: a gradient in q (n_q) pulled back to the inputs (n_u), as the manipulability term
/// of (11) needs.
inline VectorNd ApplyInputMapTranspose(BaseType base, const PlanarRotation& R_WB,
                                       const VectorNd& v) {
  if (base == BaseType::kFixed) return v;
  if (base == BaseType::kOmni) {
    VectorNd Bt_v = v;
    Bt_v.head<2>() = R_WB.inverse() * v.head<2>();
    return Bt_v;
  }
  VectorNd Bt_v(v.size() - 1);
  Bt_v[0] = R_WB.cos() * v[0] + R_WB.sin() * v[1];
  Bt_v.tail(v.size() - 2) = v.tail(v.size() - 2);
  return Bt_v;
}

}  // namespace mm::control
