// The equality phase: every independent equality goes into the factor first and x follows in
// one direct solve; an equality spanned by earlier ones is left out and only has to be
// consistent with them.
//
// J is not formed here: with J = L^-T P_0 ... P_{q-1}, d = J' a is J0' a reflected by
// P_0 .. P_{q-1}, and the reflectors are kept (V_, tau_) so that J is built only if an
// inequality ever has to be added. That skips about two thirds of the equality phase's work
// on the (typical) ticks that end with the equalities alone.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
bool Workspace::AddEqualities(bool defer_solve) {
  if (num_eq_ == 0) return true;
  EnsureJ0<N>();
  EqualityColumns<N>();
  const bool skipped = FactorEqualities<N>();
  // A warm start that adds a constraint solves on the whole working set (SolveOnWorkingSet),
  // so the equalities' own direct solve waits until LoadWarmSet knows it is needed.
  if (!skipped && defer_solve) {
    eq_solve_pending_ = true;
    return true;
  }
  SolveEqualities<N>();
  return !skipped || LeftOutEqualitiesHold<N>();
}

template <int N>
void Workspace::EqualityColumns() {
  const int n = Dim<N>(n_);
  const double* __restrict J0 = J0_.data();
  double* __restrict D = eq_d_.data();  // column k: J0' a_k, then reflected as the factor grows
  // d_k = J0' a_k with J0 upper triangular. The explicit inverse, not a substitution with L:
  // R must come from the same L^-1 as the J that x and later steps are built from, or the
  // equalities' residuals grow with cond(L). (J0 is stored in full, zeros included: a
  // full-length dot of known size is cheaper than a triangular one of varying size.)
  for (int k = 0; k < num_eq_; ++k) {
    const int row = num_in_ + k;
    const double* __restrict a = &normals_[static_cast<size_t>(row) * n];
    double* __restrict d = &D[k * n];
    if (h_diagonal_) {
      for (int j = 0; j < n; ++j) d[j] = J0[j * n + j] * a[j];
    } else {
      for (int j = 0; j < n; ++j) d[j] = Dot(&J0[j * n], a, n);
    }
  }
}

template <int N>
bool Workspace::FactorEqualities() {
  // Householder QR of [d_0 .. d_k], right-looking: each new reflector is applied at once to
  // every later column, whose dots are independent of each other (the left-looking order, one
  // column through all earlier reflectors, is one long dependent chain). Each column still
  // meets the same reflectors in the same order, so the values are the same.
  const int n = Dim<N>(n_);
  double* __restrict D = eq_d_.data();
  bool skipped = false;
  for (int k = 0; k < num_eq_; ++k) {
    const int row = num_in_ + k;
    if (sq_norm_[row] == 0.0 || q_ >= n) {
      skipped = true;
      continue;
    }
    const int c = RowId(row, n);
    double* __restrict d = &D[k * n];
    const int q = q_;
    double d2sq;
    if (DependentOnWorkingSet(d, q, n, &d2sq)) {
      skipped = true;
      continue;
    }
    double tau;
    const double beta = MakeReflector(d, q, n, &tau);
    double* __restrict v = &V_[q * n];
    for (int i = q; i < n; ++i) v[i] = d[i];
    tau_[q] = tau;
    double* __restrict rc = &R_[q * n];
    for (int i = 0; i < q; ++i) rc[i] = d[i];
    rc[q] = beta;
    work_[q] = c;
    in_work_[c] = 1;
    q_ = q + 1;
    ++q_eq_;
    refl_count_ = q_;
    for (int k2 = k + 1; k2 < num_eq_; ++k2) {
      double* __restrict d2 = &D[k2 * n];
      const double t = tau * Dot(v + q, d2 + q, n - q);
      for (int i = q; i < n; ++i) d2[i] -= t * v[i];
    }
  }
  return skipped;
}

template <int N>
bool Workspace::LeftOutEqualitiesHold() const {
  const int n = Dim<N>(n_);
  double xnorm = 0.0;
  for (int i = 0; i < n; ++i) xnorm = std::max(xnorm, std::abs(x_[i]));
  for (int k = 0; k < num_eq_; ++k) {
    const int row = num_in_ + k;
    const int c = RowId(row, n);
    if (in_work_[c]) continue;
    const double r = NormalDot<N>(c, x_.data()) - rhs_[row];
    // Residual relative to the row's size: |r| <= tol (|b| + ||a|| (1 + ||x||)).
    const double norm = std::sqrt(sq_norm_[row]);
    if (std::abs(r) > kEqTol * (std::abs(rhs_[row]) + norm * (1.0 + xnorm))) return false;
  }
  return true;
}

template <int N>
void Workspace::SolveEqualities() {
  const int n = Dim<N>(n_);
  const double* __restrict J0 = J0_.data();
  eq_solve_pending_ = false;
  if (q_ == 0) return;
  // w = R^-T (b - N' x0), u = R^-1 w, x = x0 + J1 w = x0 + L^-T P_0 .. P_{q-1} [w; 0].
  const int q = q_;
  WorkingSetMultipliers<N>();
  const double* __restrict w = w_.data();
  double* __restrict y = z_.data();
  for (int i = 0; i < n; ++i) y[i] = i < q ? w[i] : 0.0;
  for (int j = q - 1; j >= 0; --j) {
    const double* __restrict v = &V_[j * n];
    const double t = tau_[j] * Dot(v + j, y + j, n - j);
    for (int i = j; i < n; ++i) y[i] -= t * v[i];
  }
  double* __restrict x = x_.data();  // x = x0 + J0 y
  std::memcpy(x, x0_.data(), sizeof(double) * n);
  if (h_diagonal_) {
    for (int i = 0; i < n; ++i) x[i] += J0[i * n + i] * y[i];
  } else {
    for (int j = 0; j < n; ++j) {
      const double* __restrict col = &J0[j * n];
      const double yj = y[j];
      for (int i = 0; i <= j; ++i) x[i] += col[i] * yj;
    }
  }
}

#define MM_QP_EQUALITIES(N)                      \
  template bool Workspace::AddEqualities<N>(bool); \
  template void Workspace::SolveEqualities<N>();
MM_QP_INSTANTIATE(MM_QP_EQUALITIES)
#undef MM_QP_EQUALITIES

}  // namespace mm::control::qp
