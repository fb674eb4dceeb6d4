#include "mm/control/kinematics.h"

#include <cmath>

#include "joint_step.h"
#include "mm/control/planar.h"

namespace mm::control {

void ComputeKinematics(const RobotModel& model, const VectorNd& q, KinematicsData* data) {
  const int n = model.n_q();
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    detail::StepJoint(model, i, q[i], &R, &p, &data->axis_W[i], &data->origin_W[i]);
  }
  const Transform& tail = model.joint_to_ee();
  p += R * tail.p;
  R = R * tail.R;
  data->X_WE.p = p;
  data->X_WE.q = Quaterniond(R);

  data->J_WE.resize(6, n);
  for (int i = 0; i < n; ++i) {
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
  const Matrix6Nd& J = data.J_WE;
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
                                std::array<Matrix6Nd, kMaxDofs>* dJ_dq) {
  const int n = model.n_q();
  for (int i = 0; i < n; ++i) {
    (*dJ_dq)[i].resize(6, n);
    for (int j = 0; j < n; ++j) ColumnDerivative(model, data, i, j, (*dJ_dq)[i].col(j));
  }
}

void ComputeArmJacobianDerivatives(const RobotModel& model, const KinematicsData& data,
                                   std::array<Matrix6Nd, kMaxDofs>* dJa_dqa) {
  const int n_arm = model.n_arm(), base = model.n_q_base();
  for (int i = 0; i < n_arm; ++i) {
    (*dJa_dqa)[i].resize(6, n_arm);
    for (int j = 0; j < n_arm; ++j) {
      ColumnDerivative(model, data, base + i, base + j, (*dJa_dqa)[i].col(j));
    }
  }
}

MatrixNNd InputMap(const RobotModel& model, double base_yaw) {
  const int n_q = model.n_q(), n_u = model.n_u();
  MatrixNNd B = MatrixNNd::Zero(n_q, n_u);
  const int arm_q = model.n_q_base(), arm_u = model.n_u_base();
  B.block(arm_q, arm_u, model.n_arm(), model.n_arm()).setIdentity();
  const PlanarRotation R(base_yaw);
  switch (model.base_type()) {
    case BaseType::kOmni:
      B.topLeftCorner<2, 2>() = R.matrix();
      B(2, 2) = 1.0;
      break;
    case BaseType::kDiffDrive:  // v along the base's heading, omega about z
      B(0, 0) = R.cos();
      B(1, 0) = R.sin();
      B(2, 1) = 1.0;
      break;
    case BaseType::kFixed:
      break;
  }
  return B;
}

void InputJacobian(const RobotModel& model, const Matrix6Nd& J_WE, double base_yaw, Matrix6Nd* JB) {
  switch (model.base_type()) {
    case BaseType::kOmni:
      // Only the two base translation columns mix: [Jx Jy] R(theta).
      JB->resize(6, J_WE.cols());
      AtDefaultSize(J_WE.cols(), [&](auto size) {
        using Matrix = Eigen::Matrix<double, 6, decltype(size)::value>;
        Eigen::Map<Matrix> out(JB->data(), 6, J_WE.cols());
        const Eigen::Map<const Matrix> in(J_WE.data(), 6, J_WE.cols());
        out = in;
        out.template leftCols<2>().noalias() =
            in.template leftCols<2>() * PlanarRotation(base_yaw).matrix();
      });
      return;
    case BaseType::kDiffDrive: {
      // [Jx Jy] (cos, sin)' for v, the yaw column for omega, then the arm's.
      const PlanarRotation R(base_yaw);
      JB->resize(6, model.n_u());
      JB->col(0) = J_WE.col(0) * R.cos() + J_WE.col(1) * R.sin();
      JB->rightCols(model.n_u() - 1) = J_WE.rightCols(model.n_q() - 2);
      return;
    }
    case BaseType::kFixed:
      break;
  }
  *JB = J_WE;
}

Matrix6Nd InputJacobian(const RobotModel& model, const Matrix6Nd& J_WE, double base_yaw) {
  Matrix6Nd JB;
  InputJacobian(model, J_WE, base_yaw, &JB);
  return JB;
}

}  // namespace mm::control
