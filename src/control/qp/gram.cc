// The fast path for a diagonal H (the hierarchical stage's H = 2 R) with equalities.
//
// The minimiser on a working set of independent constraints N' x = b (the equalities, then the
// warm set's inequalities) is x = x0 + H^-1 N lambda with M lambda = b - N' x0,
// M = N' H^-1 N, and lambda is the working set's multiplier u. An LDL' factor of M has short
// dependency chains (one reciprocal per column) where the Householder QR of L^-1 N has a square
// root, a division and a dot per column in series, so a tick whose working set is the
// equalities alone, or the previous tick's (most warm ticks), costs about half. It does not
// give the factor that active-set steps need: if an inequality multiplier is negative or a
// constraint is violated, Run starts over with AddEqualities and LoadWarmSet.
// M squares the conditioning of N, so one step of iterative refinement follows when the
// residual is above rounding, and rows that are dependent or nearly so (a pivot below
// kGramPivotTol of its diagonal: cond(M) past ~1e10) go to the QR path, which sets redundant
// ones aside and detects inconsistent ones.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
bool Workspace::WorkingSetByGram(bool warm) {
  const int m = GramIds<N>(warm);
  if (m == 0) return false;
  GramNormals<N>(m);
  if (!GramFactor<N>(m) || !GramSolve<N>(m)) return false;
  // The warm set is the optimal one only if its multipliers are still >= 0 (LoadWarmSet
  // repairs it otherwise).
  const int m_eq = num_eq_;
  for (int k = m_eq; k < m; ++k)
    if (u_[k] < 0.0) return false;
  for (int k = 0; k < m; ++k) in_work_[work_[k]] = 1;
  q_ = m;
  q_eq_ = m_eq;
  return true;
}

template <int N>
int Workspace::GramIds(bool warm) {
  // The equalities, then (warm) the previous working set's binding constraints, into work_.
  const int n = Dim<N>(n_);
  const int m_eq = num_eq_;
  if (m_eq == 0 || m_eq > n) return 0;
  int* __restrict ids = work_.data();
  int m = 0;
  for (int k = 0; k < m_eq; ++k) {
    const int row = num_in_ + k;
    if (sq_norm_[row] == 0.0) return 0;
    ids[m++] = RowId(row, n);
  }
  if (warm) {
    for (int idx = 0; idx < warm_count_; ++idx) {
      const int c = warm_active_[idx];
      if (IsVacuous<N>(c)) continue;
      if (m >= n) return 0;
      ids[m++] = c;
    }
  }
  return m;
}

template <int N>
void Workspace::GramNormals(int m) {
  const int n = Dim<N>(n_);
  const int* __restrict ids = work_.data();
  const double* __restrict dinv = l_inv_diag_.data();
  // Normal k: a row of normals_, or for a bound +-e_i written out in gram_n_; its norm.
  const double** nc = gram_ptr_.data();
  double* __restrict norm = gram_norm_.data();
  double* __restrict W = gram_w_.data();  // column k: H^-1 times normal k
  double* __restrict hinv = r_.data();
  for (int i = 0; i < n; ++i) hinv[i] = dinv[i] * dinv[i];
  for (int k = 0; k < m; ++k) {
    const ConstraintRef ref = DecodeConstraint(ids[k], n);
    if (ref.is_bound()) {
      double* __restrict e = &gram_n_[k * n];
      for (int i = 0; i < n; ++i) e[i] = 0.0;
      e[ref.index] = ref.kind == ConstraintKind::kLower ? 1.0 : -1.0;
      nc[k] = e;
      norm[k] = 1.0;
    } else {
      nc[k] = &normals_[static_cast<size_t>(ref.index) * n];
      norm[k] = std::sqrt(sq_norm_[ref.index]);
    }
    const double* __restrict nk = nc[k];
    double* __restrict w = &W[k * n];
    for (int i = 0; i < n; ++i) w[i] = nk[i] * hinv[i];
  }
}

template <int N>
bool Workspace::GramFactor(int m) {
  const int n = Dim<N>(n_);
  const double* const* nc = gram_ptr_.data();
  const double* __restrict W = gram_w_.data();
  // M's lower triangle (column-major, leading dimension n) in R_, which AddEqualities
  // rewrites if this path is left.
  double* __restrict M = R_.data();
  for (int j = 0; j < m; ++j)
    for (int i = j; i < m; ++i) M[j * n + i] = Dot(&W[j * n], nc[i], n);
  // LDL' in place: L unit lower below the diagonal, D on it; 1 / D in tau_.
  double* __restrict ldinv = tau_.data();
  double* __restrict t = z_.data();  // L(j, k) D(k)
  for (int j = 0; j < m; ++j) {
    double dj = M[j * n + j];
    for (int k = 0; k < j; ++k) {
      t[k] = M[k * n + j] * M[k * n + k];
      dj -= M[k * n + j] * t[k];
    }
    if (!(dj > kGramPivotTol * M[j * n + j])) return false;
    M[j * n + j] = dj;
    const double inv = 1.0 / dj;
    ldinv[j] = inv;
    for (int i = j + 1; i < m; ++i) {
      double v = M[j * n + i];
      for (int k = 0; k < j; ++k) v -= M[k * n + i] * t[k];
      M[j * n + i] = v * inv;
    }
  }
  return true;
}

template <int N>
bool Workspace::GramSolve(int m) {
  const int n = Dim<N>(n_);
  const int* __restrict ids = work_.data();
  const double* const* nc = gram_ptr_.data();
  const double* __restrict norm = gram_norm_.data();
  const double* __restrict W = gram_w_.data();
  const double* __restrict M = R_.data();
  const double* __restrict ldinv = tau_.data();
  double* __restrict x = x_.data();
  double* __restrict lambda = u_.data();
  double* __restrict r = w_.data();
  double* __restrict b = d_.data();
  std::memcpy(x, x0_.data(), sizeof(double) * n);
  for (int k = 0; k < m; ++k) {
    lambda[k] = 0.0;
    b[k] = Rhs<N>(ids[k]);
  }
  // r = b - N' x, then M delta = r: x += H^-1 N delta, lambda += delta. A second pass (one
  // step of iterative refinement) only when the first leaves a residual above rounding.
  double* __restrict res = z_.data();
  for (int k = 0; k < m; ++k) r[k] = b[k] - Dot(nc[k], x, n);
  for (int pass = 0;; ++pass) {
    for (int j = 0; j < m; ++j) {  // L y = r
      double v = r[j];
      for (int k = 0; k < j; ++k) v -= M[k * n + j] * r[k];
      r[j] = v;
    }
    for (int j = 0; j < m; ++j) r[j] *= ldinv[j];
    for (int j = m - 1; j >= 0; --j) {  // L' delta = D^-1 y
      double v = r[j];
      for (int i = j + 1; i < m; ++i) v -= M[j * n + i] * r[i];
      r[j] = v;
    }
    for (int k = 0; k < m; ++k) {
      lambda[k] += r[k];
      const double* __restrict w = &W[k * n];
      const double rk = r[k];
      for (int i = 0; i < n; ++i) x[i] += w[i] * rk;
    }
    // The residual, against the scale AddEqualities uses for redundant rows.
    double xnorm = 0.0;
    for (int i = 0; i < n; ++i) xnorm = std::max(xnorm, std::abs(x[i]));
    bool rounding = true, within = true;
    for (int k = 0; k < m; ++k) {
      res[k] = b[k] - Dot(nc[k], x, n);
      const double scale = std::abs(b[k]) + norm[k] * (1.0 + xnorm);
      rounding &= std::abs(res[k]) <= kGramRefineTol * scale;
      within &= std::abs(res[k]) <= kEqTol * scale;
    }
    if (rounding) return true;
    if (pass == 1) return within;
    std::memcpy(r, res, sizeof(double) * m);
  }
}

#define MM_QP_GRAM(N) template bool Workspace::WorkingSetByGram<N>(bool);
MM_QP_INSTANTIATE(MM_QP_GRAM)
#undef MM_QP_GRAM

}  // namespace mm::control::qp
