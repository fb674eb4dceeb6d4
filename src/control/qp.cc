// Goldfarb-Idnani dual active-set method for small dense strictly convex QPs.
//
// Written from the paper's mathematics (D. Goldfarb, A. Idnani, "A numerically stable dual
// method for solving strictly convex quadratic programs", Math. Programming 27, 1983). The
// dual method starts at the unconstrained minimiser x0 = -H^-1 g, which is dual feasible, and
// adds violated constraints one at a time, dropping active ones whose multiplier would turn
// negative; every iterate minimises the objective on its working set. So a tick whose
// unconstrained minimiser is feasible (most of the controller's ticks) costs one Cholesky
// factorisation and two triangular solves, and J = L^-T is only formed when needed.
//
// Everything is held as n_c' x >= b_c:
//   lower bound i:  n = e_i,  b = lb_i        upper bound i: n = -e_i, b = -ub_i
//   row j of A_in:  n = -a_j, b = -b_in_j     equality k:    n = a_k,  b = b_eq_k
// with multipliers u >= 0 (free for equalities) and H x + g = N u at every iterate; the
// public sign convention is recovered in WriteSolution. Equalities enter first and are never
// dropped; a constraint linearly dependent on the working set is either redundant (set aside)
// or, with no multiplier left to decrease, a certificate of infeasibility.
//
// Layout: this file holds the method (prepare, the equality phase, the warm start, the dual
// loop, the solution); src/control/qp/factor.cc the factor's update and downdate;
// src/control/qp/qp_internal.h the constants, the constraint-id decoder and the triangular
// solve they share. WorkingSetByGram is the fast path for a diagonal H (see there).

#include "mm/control/qp.h"

#include "qp/qp_internal.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace mm::control {

using qp_internal::AllFinite;
using qp_internal::ConstraintKind;
using qp_internal::ConstraintRef;
using qp_internal::DecodeConstraint;
using qp_internal::Dim;
using qp_internal::Dot;
using qp_internal::kDepTol;
using qp_internal::kDualTol;
using qp_internal::kEqTol;
using qp_internal::kFeasTol;
using qp_internal::kFixedN;
using qp_internal::kGramPivotTol;
using qp_internal::kGramRefineTol;
using qp_internal::kInf;
using qp_internal::kSetAside;
using qp_internal::MakeReflector;
using qp_internal::SolveR;

std::string_view ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration_limit";
    case QpStatus::kBadInput:
      return "bad_input";
  }
  return "unknown";
}

QpProblem::QpProblem(int n, int max_in, int max_eq)
    : H(Eigen::MatrixXd::Zero(n, n)),
      g(Eigen::VectorXd::Zero(n)),
      lb(Eigen::VectorXd::Constant(n, -kInf)),
      ub(Eigen::VectorXd::Constant(n, kInf)),
      A_in(Eigen::MatrixXd::Zero(max_in, n)),
      b_in(Eigen::VectorXd::Zero(max_in)),
      A_eq(Eigen::MatrixXd::Zero(max_eq, n)),
      b_eq(Eigen::VectorXd::Zero(max_eq)) {}

QpSolver::QpSolver(int n, int max_in, int max_eq, QpSettings settings) {
  Setup(n, max_in, max_eq, settings);
}

void QpSolver::Setup(int n, int max_in, int max_eq, QpSettings settings) {
  n = std::max(n, 0);
  max_in = std::max(max_in, 0);
  max_eq = std::max(max_eq, 0);
  settings_ = settings;
  n_ = n;
  max_in_ = max_in;
  max_eq_ = max_eq;
  const int nn = n * n;
  const int m = max_in + max_eq;
  h_cache_.assign(nn, 0.0);
  h_cache_valid_ = false;
  L_.assign(nn, 0.0);
  l_inv_diag_.assign(n, 0.0);
  J0_.assign(nn, 0.0);
  j0_valid_ = false;
  J_.assign(nn, 0.0);
  R_.assign(nn, 0.0);
  V_.assign(nn, 0.0);
  tau_.assign(n, 0.0);
  refl_count_ = 0;
  normals_.assign(static_cast<size_t>(m) * n, 0.0);
  rhs_.assign(m, 0.0);
  sq_norm_.assign(m, 0.0);
  g_.assign(n, 0.0);
  lb_.assign(n, -kInf);
  ub_.assign(n, kInf);
  x0_.assign(n, 0.0);
  x_.assign(n, 0.0);
  d_.assign(n, 0.0);
  z_.assign(n, 0.0);
  r_.assign(n, 0.0);
  w_.assign(n, 0.0);
  u_.assign(n, 0.0);
  work_.assign(n, 0);
  in_work_.assign(2 * n + m, 0);
  eq_d_.assign(static_cast<size_t>(n) * max_eq, 0.0);
  gram_n_.assign(nn, 0.0);
  gram_ptr_.assign(n, nullptr);
  gram_norm_.assign(n, 0.0);
  gram_w_.assign(nn, 0.0);
  warm_active_.assign(n, 0);
  warm_count_ = 0;
  warm_num_in_ = warm_num_eq_ = -1;
  q_ = q_eq_ = 0;

  solution_ = QpSolution{};
  solution_.x = Eigen::VectorXd::Zero(n);
  solution_.y_bounds = Eigen::VectorXd::Zero(n);
  solution_.y_in = Eigen::VectorXd::Zero(max_in);
  solution_.y_eq = Eigen::VectorXd::Zero(max_eq);
  solution_.active_set.clear();
  solution_.active_set.reserve(n + max_in);
}

void QpSolver::ResetWarmStart() {
  warm_count_ = 0;
  warm_num_in_ = warm_num_eq_ = -1;
}

const QpSolution& QpSolver::Solve(const QpProblem& problem) {
  if (n_ == kFixedN)
    SolveImpl<kFixedN>(problem);
  else
    SolveImpl<0>(problem);
  return solution_;
}

// ---- data preparation ------------------------------------------------------------------

template <int N>
QpStatus QpSolver::Prepare(const QpProblem& p) {
  const int n = Dim<N>(n_);
  if (p.n() != n || p.H.rows() != n || p.H.cols() != n || p.lb.size() != n || p.ub.size() != n ||
      p.num_in < 0 || p.num_in > max_in_ || p.num_eq < 0 || p.num_eq > max_eq_) {
    return QpStatus::kBadInput;
  }
  if (p.num_in > 0 && (p.A_in.rows() < p.num_in || p.A_in.cols() != n || p.b_in.size() < p.num_in))
    return QpStatus::kBadInput;
  if (p.num_eq > 0 && (p.A_eq.rows() < p.num_eq || p.A_eq.cols() != n || p.b_eq.size() < p.num_eq))
    return QpStatus::kBadInput;
  num_in_ = p.num_in;
  num_eq_ = p.num_eq;

  const double* H = p.H.data();
  if (!AllFinite(H, n * n) || !AllFinite(p.g.data(), n)) return QpStatus::kBadInput;
  std::memcpy(g_.data(), p.g.data(), sizeof(double) * n);
  bool bounds_ok = true;
  for (int i = 0; i < n; ++i) {
    const double lo = p.lb[i], hi = p.ub[i];
    // -inf / +inf mean "no bound"; NaN, lb = +inf or ub = -inf are not bounds.
    bounds_ok &= !(std::isnan(lo) || std::isnan(hi) || lo == kInf || hi == -kInf || lo > hi);
    lb_[i] = lo;
    ub_[i] = hi;
  }
  if (!bounds_ok) return QpStatus::kBadInput;

  // Rows, copied contiguous (row-major) in n' x >= b form with their squared norms.
  for (int j = 0; j < num_in_ + num_eq_; ++j) {
    const bool is_eq = j >= num_in_;
    const int row = is_eq ? j - num_in_ : j;
    const Eigen::MatrixXd& A = is_eq ? p.A_eq : p.A_in;
    const double sign = is_eq ? 1.0 : -1.0;
    const double* src = A.data() + row;
    const Eigen::Index ld = A.rows();
    double* nj = &normals_[static_cast<size_t>(j) * n];
    double sq = 0.0;
    for (int i = 0; i < n; ++i) {
      nj[i] = sign * src[i * ld];
      sq += nj[i] * nj[i];
    }
    const double b = sign * (is_eq ? p.b_eq[row] : p.b_in[row]);
    if (!std::isfinite(sq) || !std::isfinite(b)) return QpStatus::kBadInput;
    rhs_[j] = b;
    sq_norm_[j] = sq;
  }

  // Cholesky H = L L' from the lower triangle, skipped when H is the one already factored
  // (the hierarchical stage's H = 2 I is the same every tick).
  if (h_cache_valid_ && std::memcmp(h_cache_.data(), H, sizeof(double) * n * n) == 0)
    return QpStatus::kOptimal;
  h_cache_valid_ = false;
  j0_valid_ = false;
  double* __restrict L = L_.data();
  for (int j = 0; j < n; ++j) {
    double djj = H[j * n + j];
    for (int k = 0; k < j; ++k) djj -= L[k * n + j] * L[k * n + j];
    if (!(djj > 0.0)) return QpStatus::kBadInput;  // not positive definite
    const double ljj = std::sqrt(djj);
    L[j * n + j] = ljj;
    const double inv = 1.0 / ljj;
    l_inv_diag_[j] = inv;  // the triangular solves multiply: no divide on their serial chains
    for (int i = j + 1; i < n; ++i) {
      double v = H[j * n + i];
      for (int k = 0; k < j; ++k) v -= L[k * n + i] * L[k * n + j];
      L[j * n + i] = v * inv;
    }
  }
  // A diagonal H (the hierarchical stage's 2 R) gives a diagonal L and J0 = L^-T: the products
  // with them below then skip the zeros, with the same values (adding exact zeros changes
  // nothing).
  bool diagonal = true;
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) diagonal &= H[j * n + i] == 0.0;
  h_diagonal_ = diagonal;
  std::memcpy(h_cache_.data(), H, sizeof(double) * n * n);
  h_cache_valid_ = true;
  return QpStatus::kOptimal;
}

template <int N>
void QpSolver::ResetActive() {
  const int n = Dim<N>(n_);
  // x0 = -H^-1 g by forward and back substitution with L.
  const double* __restrict L = L_.data();
  const double* __restrict dinv = l_inv_diag_.data();
  double* __restrict x0 = x0_.data();
  if (h_diagonal_) {
    for (int i = 0; i < n; ++i) x0[i] = (-g_[i] * dinv[i]) * dinv[i];
  } else {
    for (int i = 0; i < n; ++i) {
      double v = -g_[i];
      for (int k = 0; k < i; ++k) v -= L[k * n + i] * x0[k];
      x0[i] = v * dinv[i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double v = x0[i];
      for (int k = i + 1; k < n; ++k) v -= L[i * n + k] * x0[k];
      x0[i] = v * dinv[i];
    }
  }
  std::memcpy(x_.data(), x0, sizeof(double) * n);
  q_ = q_eq_ = 0;
  refl_count_ = 0;
  j_ready_ = false;
  ws_solved_ = false;
  eq_solve_pending_ = false;
  std::memset(in_work_.data(), 0, 2 * n + num_in_ + num_eq_);
  set_aside_ = false;
}

// ---- constraint access -----------------------------------------------------------------

template <int N>
double QpSolver::NormalDot(int c, const double* v) const {
  const int n = Dim<N>(n_);
  const ConstraintRef ref = DecodeConstraint(c, n);
  switch (ref.kind) {
    case ConstraintKind::kLower:
      return v[ref.index];
    case ConstraintKind::kUpper:
      return -v[ref.index];
    case ConstraintKind::kRow:
      break;
  }
  return Dot(&normals_[static_cast<size_t>(ref.index) * n], v, n);
}

template <int N>
double QpSolver::Rhs(int c) const {
  const ConstraintRef ref = DecodeConstraint(c, Dim<N>(n_));
  switch (ref.kind) {
    case ConstraintKind::kLower:
      return lb_[ref.index];
    case ConstraintKind::kUpper:
      return -ub_[ref.index];
    case ConstraintKind::kRow:
      break;
  }
  return rhs_[ref.index];
}

template <int N>
bool QpSolver::IsVacuous(int c) const {
  const ConstraintRef ref = DecodeConstraint(c, Dim<N>(n_));
  switch (ref.kind) {
    case ConstraintKind::kLower:
      return lb_[ref.index] == -kInf;
    case ConstraintKind::kUpper:
      return ub_[ref.index] == kInf;
    case ConstraintKind::kRow:
      break;
  }
  return sq_norm_[ref.index] == 0.0;
}

template <int N>
void QpSolver::ComputeD(int c) {
  const int n = Dim<N>(n_);
  const double* __restrict J = J_.data();
  double* __restrict d = d_.data();
  const ConstraintRef ref = DecodeConstraint(c, n);
  if (ref.is_bound()) {
    // A bound's normal is +-e_i, so J' n is +- row i of J.
    const int i = ref.index;
    const double sign = ref.kind == ConstraintKind::kLower ? 1.0 : -1.0;
    for (int j = 0; j < n; ++j) d[j] = sign * J[j * n + i];
    return;
  }
  const double* __restrict a = &normals_[static_cast<size_t>(ref.index) * n];
  for (int j = 0; j < n; ++j) d[j] = Dot(&J[j * n], a, n);
}

template <int N>
double QpSolver::D2Squared(double* d1sq) const {
  const int n = Dim<N>(n_);
  const double* d = d_.data();
  *d1sq = Dot(d, d, q_);
  return Dot(d + q_, d + q_, n - q_);
}

template <int N>
void QpSolver::SolveOnWorkingSet() {
  // The minimiser on the working set, straight from the factors: with L^-1 N = Q1 R,
  // N' H^-1 N = R'R and H^-1 N = J1 R, so w = R^-T (b - N' x0), x = x0 + J1 w, u = R^-1 w.
  // Used after loading a warm set and once at the end, where it also removes the rounding
  // that the incremental steps accumulate (so cold and warm agree to rounding).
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
void QpSolver::WorkingSetMultipliers() {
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

// ---- the method --------------------------------------------------------------------------

template <int N>
void QpSolver::SolveEqualities() {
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

template <int N>
bool QpSolver::AddEqualities(bool defer_solve) {
  // All independent equalities go into the factor first and x follows in one direct solve;
  // an equality spanned by earlier ones is left out and only has to be consistent with them.
  // J is not formed here: with J = L^-T P_0 ... P_{q-1}, d = J' a is J0' a reflected by
  // P_0 .. P_{q-1}, and the reflectors are kept (V_, tau_) so that J is built only if an
  // inequality ever has to be added. That skips about two thirds of the equality phase's work
  // on the (typical) ticks that end with the equalities alone.
  if (num_eq_ == 0) return true;
  const int n = Dim<N>(n_);
  EnsureJ0<N>();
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
  // Householder QR of [d_0 .. d_k], right-looking: each new reflector is applied at once to
  // every later column, whose dots are independent of each other (the left-looking order, one
  // column through all earlier reflectors, is one long dependent chain). Each column still
  // meets the same reflectors in the same order, so the values are the same.
  bool skipped = false;
  for (int k = 0; k < num_eq_; ++k) {
    const int row = num_in_ + k;
    if (sq_norm_[row] == 0.0 || q_ >= n) {
      skipped = true;
      continue;
    }
    const int c = qp_internal::RowId(row, n);
    double* __restrict d = &D[k * n];
    const int q = q_;
    const double d1sq = Dot(d, d, q);
    const double d2sq = Dot(d + q, d + q, n - q);
    if (d2sq <= kDepTol * kDepTol * (d1sq + d2sq)) {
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
  // A warm start that adds a constraint solves on the whole working set (SolveOnWorkingSet),
  // so the equalities' own direct solve waits until LoadWarmSet knows it is needed.
  if (!skipped && defer_solve) {
    eq_solve_pending_ = true;
    return true;
  }
  SolveEqualities<N>();
  if (!skipped) return true;
  double xnorm = 0.0;
  for (int i = 0; i < n; ++i) xnorm = std::max(xnorm, std::abs(x_[i]));
  for (int k = 0; k < num_eq_; ++k) {
    const int row = num_in_ + k;
    const int c = qp_internal::RowId(row, n);
    if (in_work_[c]) continue;
    const double r = NormalDot<N>(c, x_.data()) - rhs_[row];
    // Residual relative to the row's size: |r| <= tol (|b| + ||a|| (1 + ||x||)).
    const double norm = std::sqrt(sq_norm_[row]);
    if (std::abs(r) > kEqTol * (std::abs(rhs_[row]) + norm * (1.0 + xnorm))) return false;
  }
  return true;
}

template <int N>
bool QpSolver::WorkingSetByGram(bool warm) {
  // With H diagonal (the hierarchical stage's H = 2 R), the minimiser on a working set of
  // independent constraints N' x = b (the equalities, then the warm set's inequalities) is
  // x = x0 + H^-1 N lambda with M lambda = b - N' x0, M = N' H^-1 N, and lambda is the working
  // set's multiplier u. An LDL' factor of M has short dependency chains (one reciprocal per
  // column) where the Householder QR of L^-1 N has a square root, a division and a dot per
  // column in series, so a tick whose working set is the equalities alone, or the previous
  // tick's (most warm ticks), costs about half. It does not give the factor that active-set
  // steps need: if an inequality multiplier is negative or a constraint is violated, Run
  // starts over with AddEqualities and LoadWarmSet.
  // M squares the conditioning of N, so one step of iterative refinement follows when the
  // residual is above rounding, and rows that are dependent or nearly so (a pivot below
  // kGramPivotTol of its diagonal: cond(M) past ~1e10) go to the QR path, which sets
  // redundant ones aside and detects inconsistent ones.
  const int n = Dim<N>(n_);
  const int m_eq = num_eq_;
  if (m_eq == 0 || m_eq > n) return false;
  int* __restrict ids = work_.data();
  int m = 0;
  for (int k = 0; k < m_eq; ++k) {
    const int row = num_in_ + k;
    if (sq_norm_[row] == 0.0) return false;
    ids[m++] = qp_internal::RowId(row, n);
  }
  if (warm) {
    for (int idx = 0; idx < warm_count_; ++idx) {
      const int c = warm_active_[idx];
      if (IsVacuous<N>(c)) continue;
      if (m >= n) return false;
      ids[m++] = c;
    }
  }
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
    if (rounding) break;
    if (pass == 1) {
      if (within) break;
      return false;
    }
    std::memcpy(r, res, sizeof(double) * m);
  }
  // The warm set is the optimal one only if its multipliers are still >= 0 (LoadWarmSet
  // repairs it otherwise).
  for (int k = m_eq; k < m; ++k)
    if (lambda[k] < 0.0) return false;
  for (int k = 0; k < m; ++k) in_work_[ids[k]] = 1;
  q_ = m;
  q_eq_ = m_eq;
  return true;
}

template <int N>
bool QpSolver::LoadWarmSet() {
  const int n = Dim<N>(n_);
  for (int idx = 0; idx < warm_count_; ++idx) {
    const int c = warm_active_[idx];
    if (in_work_[c] || q_ >= n) continue;
    if (IsVacuous<N>(c)) continue;
    if (!j_ready_) FormJ<N>();
    ComputeD<N>(c);
    double d1sq;
    const double d2sq = D2Squared<N>(&d1sq);
    if (d2sq <= kDepTol * kDepTol * (d1sq + d2sq)) continue;  // dependent now: leave it out
    AddToFactor<N>(c);
  }
  if (q_ == q_eq_) {
    if (eq_solve_pending_) SolveEqualities<N>();
    return true;
  }
  SolveOnWorkingSet<N>();
  eq_solve_pending_ = false;
  // The warm set is the right one only if every multiplier is still >= 0; while one is not,
  // drop the most negative and re-solve. The result minimises f on its working set with
  // u >= 0, the pair the dual method may start from.
  for (;;) {
    int k = -1;
    double most = 0.0;
    for (int j = q_eq_; j < q_; ++j) {
      if (u_[j] < most) {
        most = u_[j];
        k = j;
      }
    }
    if (k < 0) return true;
    if (changes_ >= settings_.max_iterations) return false;
    DropFromFactor<N>(k);
    ++changes_;
    SolveOnWorkingSet<N>();
  }
}

template <int N>
int QpSolver::MostViolated(double* xnorm_out) const {
  const int n = Dim<N>(n_);
  const double* __restrict lb = lb_.data();
  const double* __restrict ub = ub_.data();
  // The most violated constraint, each measured in its own normalised units.
  const double* __restrict x = x_.data();
  double xnorm = 0.0;
  for (int i = 0; i < n; ++i) xnorm = std::max(xnorm, std::abs(x[i]));
  const double base_tol = kFeasTol * (1.0 + xnorm);
  int p = -1;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    // Infinite bounds give +inf slack, never below the (finite, negative) threshold.
    const double s_lo = x[i] - lb[i];
    if (s_lo < -(base_tol + kFeasTol * std::abs(lb[i])) && s_lo < worst && !in_work_[i]) {
      worst = s_lo;
      p = i;
    }
    const double s_hi = ub[i] - x[i];
    if (s_hi < -(base_tol + kFeasTol * std::abs(ub[i])) && s_hi < worst && !in_work_[n + i]) {
      worst = s_hi;
      p = qp_internal::UpperBoundId(i, n);
    }
  }
  for (int j = 0; j < num_in_; ++j) {
    const int c = qp_internal::RowId(j, n);
    const double s = NormalDot<N>(c, x) - rhs_[j];
    if (s >= 0.0 || sq_norm_[j] == 0.0 || in_work_[c]) continue;
    // Normalise only the (rare) rows with negative slack.
    const double inv = 1.0 / std::sqrt(sq_norm_[j]);
    const double sn = s * inv;
    if (sn < -(base_tol + kFeasTol * std::abs(rhs_[j]) * inv) && sn < worst) {
      worst = sn;
      p = c;
    }
  }
  *xnorm_out = xnorm;
  return p;
}

template <int N>
QpSolver::Outcome QpSolver::Iterate() {
  const int n = Dim<N>(n_);
  const int max_changes = settings_.max_iterations;
  for (;;) {
    double xnorm;
    const int p = MostViolated<N>(&xnorm);
    if (p < 0) return Outcome::kOptimal;
    ws_solved_ = false;  // x and u move from here on
    if (!j_ready_) FormJ<N>();

    double up = 0.0;  // multiplier of p while it is being added
    double sp = NormalDot<N>(p, x_.data()) - Rhs<N>(p);
    for (;;) {
      if (changes_ >= max_changes) return Outcome::kIterationLimit;
      ComputeD<N>(p);
      const int q = q_;
      double d1sq;
      const double d2sq = D2Squared<N>(&d1sq);
      const bool dependent = d2sq <= kDepTol * kDepTol * (d1sq + d2sq);
      // Dual step r = R^-1 d1: moving along z changes the working set's multipliers by -t r.
      std::memcpy(r_.data(), d_.data(), sizeof(double) * q);
      SolveR<false>(R_.data(), n, q, r_.data());
      double rmax = 0.0;
      for (int j = q_eq_; j < q; ++j) rmax = std::max(rmax, std::abs(r_[j]));
      // Partial step t1: the first inequality multiplier to reach zero.
      double t1 = kInf;
      int k = -1;
      const double rtol = kDualTol * rmax;
      for (int j = q_eq_; j < q; ++j) {
        if (r_[j] > rtol) {
          const double ratio = std::max(u_[j], 0.0) / r_[j];
          if (ratio < t1) {
            t1 = ratio;
            k = j;
          }
        }
      }
      if (dependent) {
        // n_p = N r, so on the working set n_p' x = r' b_A whatever x is: p's true slack
        // there is r' b_A - b_p, free of the rounding in x that made it look violated.
        double rb = 0.0, rb_abs = 0.0;
        for (int j = 0; j < q; ++j) {
          const double v = r_[j] * Rhs<N>(work_[j]);
          rb += v;
          rb_abs += std::abs(v);
        }
        const double bp = Rhs<N>(p);
        const ConstraintRef pref = DecodeConstraint(p, n);
        const double inv = pref.is_bound() ? 1.0 : 1.0 / std::sqrt(sq_norm_[pref.index]);
        const double dep_tol = kEqTol * (1.0 + xnorm + (std::abs(bp) + rb_abs) * inv);
        if ((rb - bp) * inv >= -dep_tol) {
          // Redundant with the working set: set it aside until the working set shrinks. A
          // multiplier it picked up in partial steps moves onto the rows that span it.
          for (int j = 0; j < q; ++j) u_[j] += up * r_[j];
          in_work_[p] = kSetAside;
          set_aside_ = true;
          break;
        }
        // Otherwise r is a certificate: with every inequality's r_j <= 0, any feasible x has
        // n_p' x <= r' b_A < b_p. Unless some multiplier can decrease, no point exists.
        if (k < 0) return Outcome::kInfeasible;
        // z = 0: a pure dual step, then drop the blocking constraint (n_p now leaves room).
        for (int j = 0; j < q; ++j) u_[j] -= t1 * r_[j];
        up += t1;
        u_[k] = 0.0;
        DropFromFactor<N>(k);
        ++changes_;
        continue;
      }
      // Full step t2: p becomes active.
      const double t2 = -sp / d2sq;
      const double t = std::min(t1, t2);
      double* __restrict z = z_.data();
      for (int i = 0; i < n; ++i) z[i] = 0.0;
      for (int j = q; j < n; ++j) {
        const double* col = &J_[j * n];
        const double dj = d_[j];
        for (int i = 0; i < n; ++i) z[i] += dj * col[i];
      }
      double* __restrict xm = x_.data();
      for (int i = 0; i < n; ++i) xm[i] += t * z[i];
      for (int j = 0; j < q; ++j) u_[j] -= t * r_[j];
      up += t;
      if (t2 <= t1) {
        AddToFactor<N>(p);
        u_[q] = up;
        ++changes_;
        break;
      }
      u_[k] = 0.0;
      DropFromFactor<N>(k);
      ++changes_;
      sp += t * d2sq;  // n_p' z = ||d2||^2
    }
  }
}

template <int N>
QpSolver::Outcome QpSolver::Run(bool warm) {
  ResetActive<N>();
  if (gram_path_ && h_diagonal_ && num_eq_ > 0) {
    // The equalities and the warm set by their Gram matrix; kept only if it is optimal.
    double xnorm;
    if (WorkingSetByGram<N>(warm) && MostViolated<N>(&xnorm) < 0) return Outcome::kOptimal;
    ResetActive<N>();
  }
  if (!AddEqualities<N>(warm)) return Outcome::kInfeasible;
  if (warm && !LoadWarmSet<N>()) return Outcome::kIterationLimit;
  const Outcome out = Iterate<N>();
  // Without J only x0 or the equalities' direct solve was used: x is exact already.
  // After a warm set that needed no change, x and u are that direct solve's already.
  if (out == Outcome::kOptimal && j_ready_ && !ws_solved_) SolveOnWorkingSet<N>();
  return out;
}

template <int N>
QpStatus QpSolver::SolveImpl(const QpProblem& problem) {
  changes_ = 0;
  q_ = q_eq_ = 0;
  if (Prepare<N>(problem) != QpStatus::kOptimal) {
    WriteSolution<N>(QpStatus::kBadInput);
    return QpStatus::kBadInput;
  }
  // 0' x <= b with b < 0 can never hold; other zero rows are ignored (sq_norm_ = 0).
  for (int j = 0; j < num_in_; ++j) {
    if (sq_norm_[j] == 0.0 && rhs_[j] > 0.0) {
      ResetActive<N>();
      ResetWarmStart();
      WriteSolution<N>(QpStatus::kInfeasible);
      return QpStatus::kInfeasible;
    }
  }
  const bool warm =
      settings_.warm_start && warm_count_ > 0 && warm_num_in_ == num_in_ && warm_num_eq_ == num_eq_;
  Outcome out = Run<N>(warm);
  // A warm set that leads nowhere (it can only mislead, never change the answer) is retried
  // cold, so a failure is always the cold method's verdict.
  // The retry gets the full iteration budget; iterations reports both attempts' changes.
  if (warm && out != Outcome::kOptimal) {
    const int spent = changes_;
    changes_ = 0;
    out = Run<N>(false);
    changes_ += spent;
  }

  QpStatus status = out == Outcome::kOptimal      ? QpStatus::kOptimal
                    : out == Outcome::kInfeasible ? QpStatus::kInfeasible
                                                  : QpStatus::kIterationLimit;
  if (!AllFinite(x_.data(), n_)) {
    // Only data near the overflow range gets here; never hand out NaN.
    std::fill(x_.begin(), x_.end(), 0.0);
    q_ = q_eq_ = 0;
    status = QpStatus::kBadInput;
  }
  if (status == QpStatus::kOptimal) {
    warm_count_ = 0;
    for (int j = q_eq_; j < q_; ++j) warm_active_[warm_count_++] = work_[j];
    warm_num_in_ = num_in_;
    warm_num_eq_ = num_eq_;
  } else {
    ResetWarmStart();
  }
  WriteSolution<N>(status);
  return status;
}

template <int N>
void QpSolver::WriteSolution(QpStatus status) {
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
  // on an equality (n = a), +u on an upper bound and on a row (n = -e_i, -a_j). At the optimum
  // x' H x = u' b_A - g' x, hence f = (g' x + u' b_A) / 2 without touching H.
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
  double gx = 0.0;
  for (int i = 0; i < n; ++i) gx += g_[i] * x[i];
  if (status == QpStatus::kOptimal) {
    s.objective = 0.5 * (gx + ub_sum);
    return;
  }
  // Elsewhere the identity does not hold: f = x' H x / 2 + g' x, H from the factor's cache.
  const double* H = h_cache_.data();
  double f = gx;
  for (int j = 0; j < n; ++j) f += 0.5 * x[j] * Dot(&H[j * n], x, n);
  s.objective = f;
}

}  // namespace mm::control
