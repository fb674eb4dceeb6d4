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

double ManipulabilityGradient(const Matrix69d& J_WE, const std::array<Matrix69d, kNumJoints>& dJ_dq,
                              Vector9d* gradient) {
  const Matrix6d J_a = J_WE.rightCols<kNumArmJoints>();
  const Eigen::PartialPivLU<Matrix6d> lu(J_a);
  const double m = std::abs(lu.determinant());
  if (!(m > kSingularIndex)) {
    gradient->setZero();
    return m;
  }
  // M = (J_a J_a')^-1 J_a = J_a^-T, and tr(M dJ') = <M, dJ> (Frobenius).
  const Matrix6d M = lu.inverse().transpose();
  for (int i = 0; i < kNumJoints; ++i) {
    (*gradient)[i] = m * M.cwiseProduct(dJ_dq[i].rightCols<kNumArmJoints>()).sum();
  }
  return m;
}

}  // namespace mm::control
