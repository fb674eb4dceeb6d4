// The problem's data into the workspace: size checks, the copies the steps read (bounds and
// rows in n' x >= b form with their squared norms), the Cholesky factor of H and the
// unconstrained minimiser x0 = -H^-1 g that every attempt starts from.
#include <cmath>
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
QpStatus Workspace::Prepare(const QpProblem& p) {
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
  if (!CopyData<N>(p)) return QpStatus::kBadInput;
  return FactorH<N>(H) ? QpStatus::kOptimal : QpStatus::kBadInput;
}

template <int N>
bool Workspace::CopyData(const QpProblem& p) {
  const int n = Dim<N>(n_);
  std::memcpy(g_.data(), p.g.data(), sizeof(double) * n);
  bool bounds_ok = true;
  for (int i = 0; i < n; ++i) {
    const double lo = p.lb[i], hi = p.ub[i];
    // -inf / +inf mean "no bound"; NaN, lb = +inf or ub = -inf are not bounds.
    bounds_ok &= !(std::isnan(lo) || std::isnan(hi) || lo == kInf || hi == -kInf || lo > hi);
    lb_[i] = lo;
    ub_[i] = hi;
  }
  if (!bounds_ok) return false;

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
    if (!std::isfinite(sq) || !std::isfinite(b)) return false;
    rhs_[j] = b;
    sq_norm_[j] = sq;
  }
  return true;
}

template <int N>
bool Workspace::FactorH(const double* H) {
  const int n = Dim<N>(n_);
  // Cholesky H = L L' from the lower triangle, skipped when H is the one already factored
  // (the hierarchical stage's H = 2 I is the same every tick).
  if (h_cache_valid_ && std::memcmp(h_cache_.data(), H, sizeof(double) * n * n) == 0)
    return true;
  h_cache_valid_ = false;
  j0_valid_ = false;
  double* __restrict L = L_.data();
  for (int j = 0; j < n; ++j) {
    double djj = H[j * n + j];
    for (int k = 0; k < j; ++k) djj -= L[k * n + j] * L[k * n + j];
    if (!(djj > 0.0)) return false;  // not positive definite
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
  // with them then skip the zeros, with the same values (adding exact zeros changes nothing).
  bool diagonal = true;
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) diagonal &= H[j * n + i] == 0.0;
  h_diagonal_ = diagonal;
  std::memcpy(h_cache_.data(), H, sizeof(double) * n * n);
  h_cache_valid_ = true;
  return true;
}

template <int N>
void Workspace::ResetActive() {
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

#define MM_QP_PREPARE(N)                                          \
  template QpStatus Workspace::Prepare<N>(const QpProblem&);      \
  template void Workspace::ResetActive<N>();
MM_QP_INSTANTIATE(MM_QP_PREPARE)
#undef MM_QP_PREPARE

}  // namespace mm::control::qp
