#include "mm/control/link_kinematics.h"

#include <cmath>

#include "joint_step.h"

namespace mm::control {

void ComputeLinkFrames(const RobotModel& model, const Vector9d& q, LinkFrames* frames) {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    detail::StepJoint(model, i, q[i], &R, &p, &frames->axis_W[i], &frames->origin_W[i]);
    frames->R_WJ[i] = R;
    frames->p_WJ[i] = p;
  }
}

Matrix39d PointJacobian(const RobotModel& model, const LinkFrames& frames, int joint,
                        const Vector3d& p_W) {
  Matrix39d J = Matrix39d::Zero();
  for (int i = 0; i <= joint && i < kNumJoints; ++i) {
    const Vector3d& a = frames.axis_W[i];
    J.col(i) = model.joints()[i].type == JointType::kRevolute
                   ? a.cross(p_W - frames.origin_W[i]).eval()
                   : a;
  }
  return J;
}

Matrix39d PointInputJacobian(const Matrix39d& J_p, double base_yaw) {
  // B = diag(R(theta), 1, I6): only the (vx, vy) columns mix.
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  Matrix39d JB = J_p;
  JB.col(0) = c * J_p.col(0) + s * J_p.col(1);
  JB.col(1) = -s * J_p.col(0) + c * J_p.col(1);
  return JB;
}

}  // namespace mm::control
