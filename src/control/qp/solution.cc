// The minimiser on the current working set straight from its factors, and the public
// QpSolution: x, the multipliers in the public sign convention, the active set, the objective.
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
void Workspace::SolveOnWorkingSet() {
  // With L^-1 N = Q1 R, N' H^-1 N = R'R and H^-1 N = J1 R, so w = R^-T (b - N' x0),
  // x = x0 + J1 w, u = R^-1 w. Used after loading a warm set and once at the end, where it
  // also removes the rounding that the incremental steps accumulate (so cold and warm agree
  // to rounding).
  const int n = Dim<N>(n_);
  const int q = q_;
  const double* __restrict J = J_.data();
  WorkingSetMultipliers<N>();
  const double* __restrict w = w_.data();
  double* __restrict x = x_.data();
  std::memcpy(x, x0_.data(), sizeof(double) * n);
  for (int j = 0; j < q; ++j) {
    const double* col = &J[j * n];
    const double wj = w[j];
    for (int i = 0; i < n; ++i) x[i] += wj * col[i];
  }
  ws_solved_ = true;
}

template <int N>
void Workspace::WorkingSetMultipliers() {
  const int n = Dim<N>(n_);
  const int q = q_;
  const double* __restrict R = R_.data();
  double* __restrict w = w_.data();
  double* __restrict u = u_.data();
  for (int j = 0; j < q; ++j) {
    const int c = work_[j];
    w[j] = Rhs<N>(c) - NormalDot<N>(c, x0_.data());
  }
  SolveR<true>(R, n, q, w);
  std::memcpy(u, w, sizeof(double) * q);
  SolveR<false>(R, n, q, u);
}

template <int N>
void Workspace::WriteSolution(QpStatus status) {
  const int n = Dim<N>(n_);
  QpSolution& s = solution_;
  s.status = status;
  s.iterations = changes_;
  s.y_bounds.setZero();
  s.y_in.setZero();
  s.y_eq.setZero();
  s.active_set.clear();
  if (status == QpStatus::kBadInput) {
    s.x.setZero();
    s.objective = 0.0;
    return;
  }
  double* xs = s.x.data();
  const double* __restrict x = x_.data();
  for (int i = 0; i < n; ++i) xs[i] = x[i];
  // In the n' x >= b form H x + g = N u, so the public multipliers are -u on a lower bound and
  // on an equality (n = a), +u on an upper bound and on a row (n = -e_i, -a_j).
  double ub_sum = 0.0;
  for (int j = 0; j < q_; ++j) {
    const int c = work_[j];
    const double u = u_[j];
    ub_sum += u * Rhs<N>(c);
    const ConstraintRef ref = DecodeConstraint(c, n);
    if (ref.kind == ConstraintKind::kLower) {
      s.y_bounds[ref.index] = -u;
      s.active_set.push_back(ref.index);
    } else if (ref.kind == ConstraintKind::kUpper) {
      s.y_bounds[ref.index] = u;
      s.active_set.push_back(ref.index);
    } else if (ref.index < num_in_) {
      s.y_in[ref.index] = u;
      s.active_set.push_back(n + ref.index);
    } else {
      s.y_eq[ref.index - num_in_] = -u;
    }
  }
  s.objective = Objective<N>(status, ub_sum);
}

template <int N>
double Workspace::Objective(QpStatus status, double ub_sum) const {
  // At the optimum x' H x = u' b_A - g' x, hence f = (g' x + u' b_A) / 2 without touching H.
  const int n = Dim<N>(n_);
  const double* __restrict x = x_.data();
  double gx = 0.0;
  for (int i = 0; i < n; ++i) gx += g_[i] * x[i];
  if (status == QpStatus::kOptimal) return 0.5 * (gx + ub_sum);
  // Elsewhere the identity does not hold: f = x' H x / 2 + g' x, H from the factor's cache.
  const double* H = h_cache_.data();
  double f = gx;
  for (int j = 0; j < n; ++j) f += 0.5 * x[j] * Dot(&H[j * n], x, n);
  return f;
}

#define MM_QP_SOLUTION(N)                                 \
  template void Workspace::SolveOnWorkingSet<N>();        \
  template void Workspace::WorkingSetMultipliers<N>();    \
  template void Workspace::WriteSolution<N>(QpStatus);
MM_QP_INSTANTIATE(MM_QP_SOLUTION)
#undef MM_QP_SOLUTION

}  // namespace mm::control::qp
