// Link-point kinematics: the world frame of every chain joint and the 3x9 Jacobian of a point
// fixed to one of them, for the arm's collision dampers (arm_collision.h). Fixed-size types, no
// allocation per call.
#pragma once

#include <array>

#include "mm/control/dims.h"
#include "mm/control/robot_model.h"
#include "mm/control/se3.h"

namespace mm::control {

using Matrix39d = Eigen::Matrix<double, 3, kNumJoints>;

/// The moving frame of each joint after its motion (R_WJ, p_WJ: RobotModel's pre-rotated
/// frames), and each joint's axis and a point on it before its motion.
struct LinkFrames {
  std::array<Matrix3d, kNumJoints> R_WJ;
  std::array<Vector3d, kNumJoints> p_WJ;
  std::array<Vector3d, kNumJoints> axis_W;
  std::array<Vector3d, kNumJoints> origin_W;
};

void ComputeLinkFrames(const RobotModel& model, const Vector9d& q, LinkFrames* frames);

/// World position of the point p_J given in joint `joint`'s moving frame.
inline Vector3d LinkPoint(const LinkFrames& frames, int joint, const Vector3d& p_J) {
  return frames.R_WJ[joint] * p_J + frames.p_WJ[joint];
}

/// J_p (3x9): v_P = J_p qdot for the point at p_W fixed to joint `joint` (0..8); the columns of
/// the joints after it are zero.
Matrix39d PointJacobian(const RobotModel& model, const LinkFrames& frames, int joint,
                        const Vector3d& p_W);

/// J_p B(q) (3x9): v_P = J_p B u for the inputs u (base twist in the base frame), (1).
Matrix39d PointInputJacobian(const Matrix39d& J_p, double base_yaw);

}  // namespace mm::control
