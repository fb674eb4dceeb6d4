// Link-point kinematics: the world frame of every chain joint and the 3 x n Jacobian of a point
// fixed to one of them, for the arm's collision dampers (arm_collision.h). Fixed-capacity
// types (dims.h), no allocation per call.
#pragma once

#include <array>

#include "mm/control/dims.h"
#include "mm/control/robot_model.h"
#include "mm/control/se3.h"

namespace mm::control {

/// The moving frame of each joint after its motion (R_WJ, p_WJ: RobotModel's pre-rotated
/// frames), and each joint's axis and a point on it before its motion.
/// The first n_q entries are used.
struct LinkFrames {
  std::array<Matrix3d, kMaxDofs> R_WJ;
  std::array<Vector3d, kMaxDofs> p_WJ;
  std::array<Vector3d, kMaxDofs> axis_W;
  std::array<Vector3d, kMaxDofs> origin_W;
};

void ComputeLinkFrames(const RobotModel& model, const VectorNd& q, LinkFrames* frames);

/// World position of the point p_J given in joint `joint`'s moving frame.
inline Vector3d LinkPoint(const LinkFrames& frames, int joint, const Vector3d& p_J) {
  return frames.R_WJ[joint] * p_J + frames.p_WJ[joint];
}

/// J_p (3 x n_q): v_P = J_p qdot for the point at p_W fixed to joint `joint` (0..n_q-1); the
/// columns of the joints after it are zero.
Matrix3Nd PointJacobian(const RobotModel& model, const LinkFrames& frames, int joint,
                        const Vector3d& p_W);

/// J_p B(q) (3 x n_u): v_P = J_p B u for the inputs u (base inputs in the base frame), (1).
Matrix3Nd PointInputJacobian(const RobotModel& model, const Matrix3Nd& J_p, double base_yaw);

}  // namespace mm::control
