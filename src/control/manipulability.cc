#include "mm/control/manipulability.h"

#include <cmath>

#include <Eigen/LU>

namespace mm::control {
namespace {
constexpr double kSingularIndex = 1e-12;
}

double ManipulabilityIndex(const Matrix69d& J_WE) {
  const Matrix6d J_a = J_WE.rightCols<kNumArmJoints>();
  // For square J_a, sqrt(det(J_a J_a')) = |det(J_a)|.
  return std::abs(J_a.determinant());
}

namespace {

// m and M = (J_a J_a')^-1 J_a = J_a^-T; false at a singularity. tr(M dJ') = <M, dJ>.
bool IndexAndWeights(const Matrix69d& J_WE, double* m, Matrix6d* M) {
  const Eigen::PartialPivLU<Matrix6d> lu(J_WE.rightCols<kNumArmJoints>());
  *m = std::abs(lu.determinant());
  if (!(*m > kSingularIndex)) return false;
  *M = lu.inverse().transpose();
  return true;
}

}  // namespace

double ManipulabilityGradient(const Matrix69d& J_WE, const std::array<Matrix69d, kNumJoints>& dJ_dq,
                              Vector9d* gradient) {
  double m;
  Matrix6d M;
  gradient->setZero();
  if (!IndexAndWeights(J_WE, &m, &M)) return m;
  for (int i = 0; i < kNumJoints; ++i) {
    (*gradient)[i] = m * M.cwiseProduct(dJ_dq[i].rightCols<kNumArmJoints>()).sum();
  }
  return m;
}

double ManipulabilityGradient(const Matrix69d& J_WE,
                              const std::array<Matrix6d, kNumArmJoints>& dJa_dqa,
                              Vector9d* gradient) {
  double m;
  Matrix6d M;
  gradient->setZero();
  if (!IndexAndWeights(J_WE, &m, &M)) return m;
  for (int i = 0; i < kNumArmJoints; ++i) {
    (*gradient)[kNumBaseJoints + i] = m * M.cwiseProduct(dJa_dqa[i]).sum();
  }
  return m;
}

}  // namespace mm::control
