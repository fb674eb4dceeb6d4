// Setup (every allocation), Solve's dispatch on the problem size, the outer attempt and the
// cold retry of a warm start that leads nowhere.
//
// The method in brief. The dual method starts at the unconstrained minimiser x0 = -H^-1 g,
// which is dual feasible, and adds violated constraints one at a time, dropping active ones
// whose multiplier would turn negative; every iterate minimises the objective on its working
// set. So a tick whose unconstrained minimiser is feasible (most of the controller's ticks)
// costs one Cholesky factorisation and two triangular solves, and J = L^-T is only formed when
// needed. Everything is held as n_c' x >= b_c:
//   lower bound i:  n = e_i,  b = lb_i        upper bound i: n = -e_i, b = -ub_i
//   row j of A_in:  n = -a_j, b = -b_in_j     equality k:    n = a_k,  b = b_eq_k
// with multipliers u >= 0 (free for equalities) and H x + g = N u at every iterate; the
// public sign convention is recovered in WriteSolution. Equalities enter first and are never
// dropped.
#include <algorithm>

#include "workspace.h"

namespace mm::control::qp {

void Workspace::Setup(int n, int max_in, int max_eq) {
  n = std::max(n, 0);
  max_in = std::max(max_in, 0);
  max_eq = std::max(max_eq, 0);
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
  for (std::vector<double>* v : {&x0_, &x_, &d_, &z_, &r_, &w_, &u_}) v->assign(n, 0.0);
  work_.assign(n, 0);
  in_work_.assign(2 * n + m, 0);
  eq_d_.assign(static_cast<size_t>(n) * max_eq, 0.0);
  gram_n_.assign(nn, 0.0);
  gram_ptr_.assign(n, nullptr);
  gram_norm_.assign(n, 0.0);
  gram_w_.assign(nn, 0.0);
  warm_active_.assign(n, 0);
  ResetWarmStart();
  q_ = q_eq_ = 0;

  solution_ = QpSolution{};
  solution_.x = Eigen::VectorXd::Zero(n);
  solution_.y_bounds = Eigen::VectorXd::Zero(n);
  solution_.y_in = Eigen::VectorXd::Zero(max_in);
  solution_.y_eq = Eigen::VectorXd::Zero(max_eq);
  solution_.active_set.reserve(n + max_in);
}

void Workspace::ResetWarmStart() {
  warm_count_ = 0;
  warm_num_in_ = warm_num_eq_ = -1;
}

const QpSolution& Workspace::Solve(const QpProblem& problem, const QpSettings& settings) {
  settings_ = settings;
  if (n_ == kFixedN)
    SolveImpl<kFixedN>(problem);
  else
    SolveImpl<0>(problem);
  return solution_;
}

template <int N>
QpStatus Workspace::SolveImpl(const QpProblem& problem) {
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
  // cold, so a failure is always the cold method's verdict. The retry gets the full iteration
  // budget; iterations reports both attempts' changes.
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
  KeepWarmSet(status);
  WriteSolution<N>(status);
  return status;
}

void Workspace::KeepWarmSet(QpStatus status) {
  if (status != QpStatus::kOptimal) {
    ResetWarmStart();
    return;
  }
  warm_count_ = 0;
  for (int j = q_eq_; j < q_; ++j) warm_active_[warm_count_++] = work_[j];
  warm_num_in_ = num_in_;
  warm_num_eq_ = num_eq_;
}

template <int N>
Workspace::Outcome Workspace::Run(bool warm) {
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

}  // namespace mm::control::qp
