// The dual active-set loop: while some constraint p is violated, step towards it, the primal
// iterate along z = J2 d2 and the working set's multipliers along -r, dropping each inequality
// whose multiplier reaches zero first (a partial step) until p itself becomes active (a full
// step). A p that is linearly dependent on the working set is either redundant (set aside) or,
// with no multiplier left to decrease, a certificate of infeasibility.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "workspace.h"

namespace mm::control::qp {

template <int N>
int Workspace::MostViolated(double* xnorm_out) const {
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
      p = UpperBoundId(i, n);
    }
  }
  for (int j = 0; j < num_in_; ++j) {
    const int c = RowId(j, n);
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
Workspace::Outcome Workspace::Iterate() {
  for (;;) {
    double xnorm;
    const int p = MostViolated<N>(&xnorm);
    if (p < 0) return Outcome::kOptimal;
    ws_solved_ = false;  // x and u move from here on
    if (!j_ready_) FormJ<N>();
    const Outcome out = AddViolated<N>(p, xnorm);
    if (out != Outcome::kOptimal) return out;
  }
}

// kOptimal: p is in the working set or set aside, the loop looks for the next violated one.
template <int N>
Workspace::Outcome Workspace::AddViolated(int p, double xnorm) {
  const int n = Dim<N>(n_);
  double up = 0.0;  // multiplier of p while it is being added
  double sp = NormalDot<N>(p, x_.data()) - Rhs<N>(p);
  for (;;) {
    if (changes_ >= settings_.max_iterations) return Outcome::kIterationLimit;
    ComputeD<N>(p);
    const int q = q_;
    double d2sq;
    const bool dependent = DependentOnWorkingSet(d_.data(), q, n, &d2sq);
    const DualStepResult step = DualStep<N>();
    if (dependent) {
      const DependentOutcome dep = AddDependent<N>(p, xnorm, step, &up);
      if (dep == DependentOutcome::kSetAside) return Outcome::kOptimal;
      if (dep == DependentOutcome::kInfeasible) return Outcome::kInfeasible;
      continue;
    }
    // Full step t2: p becomes active.
    const double t2 = -sp / d2sq;
    const double t = std::min(step.t1, t2);
    PrimalStep<N>(t);
    up += t;
    if (t2 <= step.t1) {
      AddToFactor<N>(p);
      u_[q] = up;
      ++changes_;
      return Outcome::kOptimal;
    }
    u_[step.k] = 0.0;
    DropFromFactor<N>(step.k);
    ++changes_;
    sp += t * d2sq;  // n_p' z = ||d2||^2
  }
}

template <int N>
Workspace::DualStepResult Workspace::DualStep() {
  const int n = Dim<N>(n_);
  const int q = q_;
  // Dual step r = R^-1 d1: moving along z changes the working set's multipliers by -t r.
  std::memcpy(r_.data(), d_.data(), sizeof(double) * q);
  SolveR<false>(R_.data(), n, q, r_.data());
  double rmax = 0.0;
  for (int j = q_eq_; j < q; ++j) rmax = std::max(rmax, std::abs(r_[j]));
  // Partial step t1: the first inequality multiplier to reach zero.
  DualStepResult step{kInf, -1};
  const double rtol = kDualTol * rmax;
  for (int j = q_eq_; j < q; ++j) {
    if (r_[j] > rtol) {
      const double ratio = std::max(u_[j], 0.0) / r_[j];
      if (ratio < step.t1) {
        step.t1 = ratio;
        step.k = j;
      }
    }
  }
  return step;
}

template <int N>
Workspace::DependentOutcome Workspace::AddDependent(int p, double xnorm,
                                                    const DualStepResult& step, double* up) {
  const int n = Dim<N>(n_);
  const int q = q_;
  // n_p = N r, so on the working set n_p' x = r' b_A whatever x is: p's true slack there is
  // r' b_A - b_p, free of the rounding in x that made it look violated.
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
    for (int j = 0; j < q; ++j) u_[j] += *up * r_[j];
    in_work_[p] = kSetAside;
    set_aside_ = true;
    return DependentOutcome::kSetAside;
  }
  // Otherwise r is a certificate: with every inequality's r_j <= 0, any feasible x has
  // n_p' x <= r' b_A < b_p. Unless some multiplier can decrease, no point exists.
  if (step.k < 0) return DependentOutcome::kInfeasible;
  // z = 0: a pure dual step, then drop the blocking constraint (n_p now leaves room).
  for (int j = 0; j < q; ++j) u_[j] -= step.t1 * r_[j];
  *up += step.t1;
  u_[step.k] = 0.0;
  DropFromFactor<N>(step.k);
  ++changes_;
  return DependentOutcome::kDropped;
}

template <int N>
void Workspace::PrimalStep(double t) {
  const int n = Dim<N>(n_);
  const int q = q_;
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
}

#define MM_QP_DUAL_LOOP(N)                                        \
  template int Workspace::MostViolated<N>(double*) const;         \
  template Workspace::Outcome Workspace::Iterate<N>();
MM_QP_INSTANTIATE(MM_QP_DUAL_LOOP)
#undef MM_QP_DUAL_LOOP

}  // namespace mm::control::qp
