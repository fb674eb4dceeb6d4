#include "mm/control/link_kinematics.h"

#include <cmath>

#include "joint_step.h"

namespace mm::control {

void ComputeLinkFrames(const RobotModel& model, const VectorNd& q, LinkFrames* frames) {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < model.n_q(); ++i) {
    detail::StepJoint(model, i, q[i], &R, &p, &frames->axis_W[i], &frames->origin_W[i]);
    frames->R_WJ[i] = R;
    frames->p_WJ[i] = p;
  }
}

Matrix3Nd PointJacobian(const RobotModel& model, const LinkFrames& frames, int joint,
                        const Vector3d& p_W) {
  const int n = model.n_q();
  Matrix3Nd J = Matrix3Nd::Zero(3, n);
  for (int i = 0; i <= joint && i < n; ++i) {
    const Vector3d& a = frames.axis_W[i];
    J.col(i) = model.joints()[i].type == JointType::kRevolute
                   ? a.cross(p_W - frames.origin_W[i]).eval()
                   : a;
  }
  return J;
}

Matrix3Nd PointInputJacobian(const RobotModel& model, const Matrix3Nd& J_p, double base_yaw) {
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  switch (model.base_type()) {
    case BaseType::kOmni: {
      // B = diag(R(theta), 1, I): only the (vx, vy) columns mix.
      Matrix3Nd JB = J_p;
      JB.col(0) = c * J_p.col(0) + s * J_p.col(1);
      JB.col(1) = -s * J_p.col(0) + c * J_p.col(1);
      return JB;
    }
    case BaseType::kDiffDrive: {
      // v moves the point along the heading (cos, sin); omega is the yaw column.
      Matrix3Nd JB(3, model.n_u());
      JB.col(0) = c * J_p.col(0) + s * J_p.col(1);
      JB.rightCols(model.n_u() - 1) = J_p.rightCols(model.n_q() - 2);
      return JB;
    }
    case BaseType::kFixed:
      break;
  }
  return J_p;
}

}  // namespace mm::control
