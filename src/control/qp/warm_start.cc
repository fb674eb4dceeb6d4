// The warm start: the previous optimal Solve's inequality working set, loaded on top of the
// equalities and repaired so that the dual method may start from it (stale constraints
// released, constraints now dependent on the working set left out).
#include "workspace.h"

namespace mm::control::qp {

template <int N>
bool Workspace::LoadWarmSet() {
  const int n = Dim<N>(n_);
  for (int idx = 0; idx < warm_count_; ++idx) {
    const int c = warm_active_[idx];
    if (in_work_[c] || q_ >= n) continue;
    if (IsVacuous<N>(c)) continue;
    if (!j_ready_) FormJ<N>();
    ComputeD<N>(c);
    double d2sq;
    if (DependentOnWorkingSet(d_.data(), q_, n, &d2sq)) continue;  // dependent now: leave out
    AddToFactor<N>(c);
  }
  if (q_ == q_eq_) {
    if (eq_solve_pending_) SolveEqualities<N>();
    return true;
  }
  SolveOnWorkingSet<N>();
  eq_solve_pending_ = false;
  return DropNegativeMultipliers<N>();
}

template <int N>
bool Workspace::DropNegativeMultipliers() {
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

#define MM_QP_WARM_START(N) template bool Workspace::LoadWarmSet<N>();
MM_QP_INSTANTIATE(MM_QP_WARM_START)
#undef MM_QP_WARM_START

}  // namespace mm::control::qp
