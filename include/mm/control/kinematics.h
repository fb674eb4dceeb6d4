// Forward kinematics, the world-frame geometric Jacobian of (2), its derivatives dJ/dq, and the
// input map B(q) of (1), for the robot's sizes (dims.h). No allocation per call.
#pragma once

#include <array>

#include "mm/control/dims.h"
#include "mm/control/robot_model.h"
#include "mm/control/se3.h"

namespace mm::control {

/// Per-call results and buffers, kept apart from the immutable RobotModel.
struct KinematicsData {
  Pose X_WE;  ///< EE pose in the world
  /// 6 x n_q geometric Jacobian: [v_E; omega] = J_WE qdot, world frame, v at the EE point.
  Matrix6Nd J_WE = Matrix6Nd::Zero(6, kNumJoints);
  std::array<Vector3d, kMaxDofs> axis_W;    ///< joint axes in the world (first n_q)
  std::array<Vector3d, kMaxDofs> origin_W;  ///< joint frame origins in the world (first n_q)
};

/// EE pose and Jacobian at q (n_q entries: [base coordinates; q_arm]).
void ComputeKinematics(const RobotModel& model, const VectorNd& q, KinematicsData* data);

/// dJ/dq_i for the n_q joints i (each 6 x n_q), from the data of ComputeKinematics (analytic:
/// for a revolute joint i at or before column j, d(col_j)/dq_i = a_i x col_j; for i after j,
/// d(v_j)/dq_i = a_j x v_i).
void ComputeJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                std::array<Matrix6Nd, kMaxDofs>* dJ_dq);

/// d(J_a)/dq_i of the 6 x n_arm arm block J_a (the last n_arm columns) for the arm joints
/// only: all that the manipulability gradient needs.
void ComputeArmJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                   std::array<Matrix6Nd, kMaxDofs>* dJa_dqa);

/// B(q) of (1), n_q x n_u: qdot = B u, with the base inputs in the base frame: omni (vx, vy,
/// wz), diff drive (v, omega: qdot_b = (cos theta v, sin theta v, omega)), fixed (none).
MatrixNNd InputMap(const RobotModel& model, double base_yaw);

/// J B (6 x n_u), the map from inputs u to the EE twist, exploiting B's block structure.
/// `base_yaw` is q[2] (unused for a fixed base).
Matrix6Nd InputJacobian(const RobotModel& model, const Matrix6Nd& J_WE, double base_yaw);
/// The same into *JB (resized to 6 x n_u): the control loop keeps JB in its workspace.
void InputJacobian(const RobotModel& model, const Matrix6Nd& J_WE, double base_yaw, Matrix6Nd* JB);

}  // namespace mm::control
