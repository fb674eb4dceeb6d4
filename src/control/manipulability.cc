#include "mm/control/manipulability.h"

#include <cmath>
#include <utility>

namespace mm::control {
namespace {

constexpr double kSingularIndex = 1e-12;
using RowMatrix6d = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;

// det(A) and, when `inverse` is given, A^-1, by Gauss-Jordan elimination with partial
// pivoting on [A | I]. Written out for 6x6 because Eigen's PartialPivLU routes a 6x6 inverse
// through its general blocked kernels, which cost more than the rest of the gradient together.
double DeterminantAndInverse(RowMatrix6d a, RowMatrix6d* inverse) {
  RowMatrix6d x = RowMatrix6d::Identity();
  double det = 1.0;
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r) {
      if (std::abs(a(r, c)) > std::abs(a(p, c))) p = r;
    }
    if (a(p, c) == 0.0) return 0.0;
    if (p != c) {
      a.row(p).swap(a.row(c));
      x.row(p).swap(x.row(c));
      det = -det;
    }
    const double pivot = a(c, c);
    det *= pivot;
    a.row(c) /= pivot;
    x.row(c) /= pivot;
    for (int r = 0; r < 6; ++r) {
      const double f = a(r, c);
      if (r == c || f == 0.0) continue;
      a.row(r) -= f * a.row(c);
      x.row(r) -= f * x.row(c);
    }
  }
  if (inverse) *inverse = x;
  return det;
}

// m and M = (J_a J_a')^-1 J_a = J_a^-T; false at a singularity. tr(M dJ') = <M, dJ>.
// Eliminating on J_a' gives (J_a')^-1 = J_a^-T directly.
bool IndexAndWeights(const Matrix69d& J_WE, double* m, Matrix6d* M) {
  RowMatrix6d inverse;
  *m = std::abs(DeterminantAndInverse(J_WE.rightCols<kNumArmJoints>().transpose(), &inverse));
  if (!(*m > kSingularIndex)) return false;
  *M = inverse;
  return true;
}

}  // namespace

double ManipulabilityIndex(const Matrix69d& J_WE) {
  // For square J_a, sqrt(det(J_a J_a')) = |det(J_a)|.
  return std::abs(DeterminantAndInverse(J_WE.rightCols<kNumArmJoints>(), nullptr));
}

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
