#include "mm/control/kinematics.h"

#include <cmath>

#include "joint_step.h"
#include "mm/control/planar.h"

namespace mm::control {

void ComputeKinematics(const RobotModel& model, const Vector9d& q, KinematicsData* data) {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    detail::StepJoint(model, i, q[i], &R, &p, &data->axis_W[i], &data->origin_W[i]);
  }
  const Transform& tail = model.joint_to_ee();
  p += R * tail.p;
  R = R * tail.R;
  data->X_WE.p = p;
  data->X_WE.q = Quaterniond(R);

  for (int i = 0; i < kNumJoints; ++i) {
    const Vector3d& a = data->axis_W[i];
    if (model.joints()[i].type == JointType::kRevolute) {
      data->J_WE.col(i).head<3>() = a.cross(p - data->origin_W[i]);
      data->J_WE.col(i).tail<3>() = a;
    } else {
      data->J_WE.col(i).head<3>() = a;
      data->J_WE.col(i).tail<3>().setZero();
    }
  }
}

namespace {

// d(column j of J)/dq_i.
template <typename Column>
void ColumnDerivative(const RobotModel& model, const KinematicsData& data, int i, int j,
                      Column&& out) {
  const Matrix69d& J = data.J_WE;
  if (i <= j) {
    // Joint i moves everything distal to it rigidly: a revolute joint turns column j,
    // a prismatic one only translates it (no change).
    if (model.joints()[i].type == JointType::kRevolute) {
      const Vector3d& a_i = data.axis_W[i];
      out.template head<3>() = a_i.cross(J.col(j).template head<3>());
      out.template tail<3>() = a_i.cross(J.col(j).template tail<3>());
    } else {
      out.setZero();
    }
  } else {
    // Joint i is distal to j: axis j stays, the EE point moves by J_v,i dq_i.
    if (model.joints()[j].type == JointType::kRevolute) {
      out.template head<3>() = data.axis_W[j].cross(J.col(i).template head<3>());
    } else {
      out.template head<3>().setZero();
    }
    out.template tail<3>().setZero();
  }
}

}  // namespace

void ComputeJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                std::array<Matrix69d, kNumJoints>* dJ_dq) {
  for (int i = 0; i < kNumJoints; ++i) {
    for (int j = 0; j < kNumJoints; ++j) ColumnDerivative(model, data, i, j, (*dJ_dq)[i].col(j));
  }
}

void ComputeArmJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                   std::array<Matrix6d, kNumArmJoints>* dJa_dqa) {
  for (int i = 0; i < kNumArmJoints; ++i) {
    for (int j = 0; j < kNumArmJoints; ++j) {
      ColumnDerivative(model, data, kNumBaseJoints + i, kNumBaseJoints + j, (*dJa_dqa)[i].col(j));
    }
  }
}

Matrix9d InputMap(double base_yaw) {
  Matrix9d B = Matrix9d::Identity();
  B.topLeftCorner<2, 2>() = PlanarRotation(base_yaw).matrix();
  return B;
}

Matrix69d InputJacobian(const Matrix69d& J_WE, double base_yaw) {
  // Only the two base translation columns mix: [Jx Jy] R(theta).
  Matrix69d JB = J_WE;
  JB.leftCols<2>().noalias() = J_WE.leftCols<2>() * PlanarRotation(base_yaw).matrix();
  return JB;
}

}  // namespace mm::control
