// One joint's step along the chain world -> base x, y, yaw -> arm (robot_model.h), shared by the
// EE kinematics (kinematics.cc) and the link frames (link_kinematics.cc). Internal.
#pragma once

#include <cmath>

#include "mm/control/robot_model.h"

namespace mm::control::detail {

/// From joint i-1's moving frame (R, p) to joint i's: writes its axis and origin in the world,
/// then moves (R, p) by q_i about or along that axis.
inline void StepJoint(const RobotModel& model, int i, double q_i, Matrix3d* R, Vector3d* p,
                      Vector3d* axis_W, Vector3d* origin_W) {
  const Transform& f = model.parent_to_joint(i);
  *p += *R * f.p;
  *R = *R * f.R;
  *axis_W = R->col(2);
  *origin_W = *p;
  if (model.joints()[i].type == JointType::kRevolute) {
    // R * Rz(q): only the x and y columns turn.
    const double c = std::cos(q_i), s = std::sin(q_i);
    const Vector3d x = R->col(0), y = R->col(1);
    R->col(0) = c * x + s * y;
    R->col(1) = c * y - s * x;
  } else {
    *p += q_i * R->col(2);
  }
}

}  // namespace mm::control::detail
