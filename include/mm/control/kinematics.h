// Forward kinematics, the world-frame geometric Jacobian of (2), its derivatives dJ/dq, and the
// input map B(q) of (1). Fixed-size types, no allocation per call.
#pragma once

#include <array>

#include "mm/control/dims.h"
#include "mm/control/robot_model.h"
#include "mm/control/se3.h"

namespace mm::control {

/// Per-call results and buffers, kept apart from the immutable RobotModel.
struct KinematicsData {
  Pose X_WE;       ///< EE pose in the world
  Matrix69d J_WE;  ///< geometric Jacobian: [v_E; omega] = J_WE qdot, world frame, v at the EE point
  std::array<Vector3d, kNumJoints> axis_W;    ///< joint axes in the world
  std::array<Vector3d, kNumJoints> origin_W;  ///< joint frame origins in the world
};

/// EE pose and Jacobian at q (q = [x_b, y_b, theta_b, q_arm]).
void ComputeKinematics(const RobotModel& model, const Vector9d& q, KinematicsData* data);

/// dJ/dq_i for all i, from the data of ComputeKinematics (analytic: for a revolute joint i at or
/// before column j, d(col_j)/dq_i = a_i x col_j; for i after j, d(v_j)/dq_i = a_j x v_i).
void ComputeJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                std::array<Matrix69d, kNumJoints>* dJ_dq);

/// d(J_a)/dq_i of the 6x6 arm block J_a (columns 3..8) for the arm joints i = 3..8 only: all
/// that the manipulability gradient needs (36 columns instead of 81).
void ComputeArmJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                   std::array<Matrix6d, kNumArmJoints>* dJa_dqa);

/// B(q) of (1): qdot = B u, with the base inputs (vx, vy, wz) in the base frame.
Matrix9d InputMap(double base_yaw);

/// J B, the map from inputs u to the EE twist, exploiting B's block structure.
Matrix69d InputJacobian(const Matrix69d& J_WE, double base_yaw);

}  // namespace mm::control
