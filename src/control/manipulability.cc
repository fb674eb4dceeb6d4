#include "mm/control/manipulability.h"

#include <algorithm>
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

// m and M = (J_a J_a')^-1 J_a (6 x n_arm); false at a singularity. tr(M dJ') = <M, dJ>.
// A square J_a (6 joints): M = J_a^-T, from an elimination on J_a' (the condition number of
// J_a J_a' is squared); more joints: from (J_a J_a')^-1, m = sqrt(det(J_a J_a')).
bool IndexAndWeights(const Matrix6Nd& J_WE, int n_arm, double* m, Matrix6Nd* M) {
  RowMatrix6d inverse;
  if (n_arm == 6) {
    *m = std::abs(DeterminantAndInverse(J_WE.rightCols<6>().transpose(), &inverse));
    if (!(*m > kSingularIndex)) return false;
    *M = Matrix6d(inverse);
    return true;
  }
  const auto J_a = J_WE.rightCols(n_arm);
  const Matrix6d A = J_a * J_a.transpose();
  *m = std::sqrt(std::max(DeterminantAndInverse(A, &inverse), 0.0));
  if (!(*m > kSingularIndex)) return false;
  M->noalias() = Matrix6d(inverse) * J_a;
  return true;
}

// <M, dJ> with the fixed 6x6 reduction order of a 6-joint arm (dims.h). Inlined: it runs once
// per arm joint, and as a call it cost the Objective tick 1.5 % of its instructions.
[[gnu::always_inline]] inline double Contract(const Matrix6Nd& M, const Matrix6Nd& dJ_a) {
  if (M.cols() == 6) {
    using Map6 = Eigen::Map<const Matrix6d, Eigen::AlignedMax>;  // the storage is aligned
    return Map6(M.data()).cwiseProduct(Map6(dJ_a.data())).sum();
  }
  return M.cwiseProduct(dJ_a).sum();
}

}  // namespace

double ManipulabilityIndex(const Matrix6Nd& J_WE, int n_arm) {
  if (n_arm == 6) {
    // For square J_a, sqrt(det(J_a J_a')) = |det(J_a)|.
    return std::abs(DeterminantAndInverse(J_WE.rightCols<6>(), nullptr));
  }
  const auto J_a = J_WE.rightCols(n_arm);
  return std::sqrt(std::max(DeterminantAndInverse(J_a * J_a.transpose(), nullptr), 0.0));
}

double ManipulabilityGradient(const Matrix6Nd& J_WE, int n_arm,
                              const std::array<Matrix6Nd, kMaxDofs>& dJ_dq, VectorNd* gradient) {
  const int n_q = static_cast<int>(J_WE.cols());
  double m;
  Matrix6Nd M;
  gradient->setZero(n_q);
  if (!IndexAndWeights(J_WE, n_arm, &m, &M)) return m;
  for (int i = 0; i < n_q; ++i) {
    const Matrix6Nd dJ_a = dJ_dq[i].rightCols(n_arm);
    (*gradient)[i] = m * Contract(M, dJ_a);
  }
  return m;
}

double ArmManipulabilityGradient(const Matrix6Nd& J_WE, int n_arm,
                                 const std::array<Matrix6Nd, kMaxDofs>& dJa_dqa,
                                 VectorNd* gradient) {
  const int n_q = static_cast<int>(J_WE.cols());
  double m;
  Matrix6Nd M;
  gradient->setZero(n_q);
  if (!IndexAndWeights(J_WE, n_arm, &m, &M)) return m;
  for (int i = 0; i < n_arm; ++i) {
    (*gradient)[n_q - n_arm + i] = m * Contract(M, dJa_dqa[i]);
  }
  return m;
}

}  // namespace mm::control
