// The solver's private half: every buffer QpSolver (include/mm/control/qp.h) needs and the
// steps of the method, one named member function each. Not installed; nothing outside
// src/control includes it.
//
// The method is Goldfarb-Idnani's dual active set (Math. Programming 27, 1983). All constraints
// are held in the form n_c' x >= b_c under internal ids decoded in one place (qp_internal.h).
// Active constraints' normals N (n x q) are factored as L^-1 N = Q [R; 0] with H = L L', and
// J = L^-T Q is kept explicitly, so the primal step is z = J2 J2' n_p and the dual step
// r = R^-1 J1' n_p. All buffers are sized in Setup, so Solve never allocates; matrices are
// column-major n x n unless stated.
//
// Where the steps live (each file instantiates its own for the two sizes):
//   workspace.cc   Setup, Solve's dispatch, the outer attempt (Run) and the warm-start retry
//   prepare.cc     checks and copies of the problem, the Cholesky factor of H, x0
//   equalities.cc  the equality phase (Householder QR of J0' A_eq') and its direct solve
//   gram.cc        the fast path for a diagonal H: equalities + warm set by LDL' of N'H^-1 N
//   warm_start.cc  loading and repairing the previous working set
//   dual_loop.cc   the most violated constraint and the dual active-set loop
//   factor.cc      J0, J and the factor's update (add) and downdate (drop)
//   solution.cc    the solve on the working set and the public QpSolution
#pragma once

#include <vector>

#include "mm/control/qp.h"
#include "qp_internal.h"

namespace mm::control::qp {

class Workspace {
 public:
  /// Allocates for n variables, max_in inequality rows and max_eq equality rows (negative
  /// sizes count as 0); clears the warm start.
  void Setup(int n, int max_in, int max_eq);
  /// QpSolver::Solve: never allocates, never throws.
  const QpSolution& Solve(const QpProblem& problem, const QpSettings& settings);
  void ResetWarmStart();
  /// Tests compare the Gram path with the general one on the same problems.
  void set_gram_path(bool on) { gram_path_ = on; }

 private:
  enum class Outcome { kOptimal, kInfeasible, kIterationLimit };
  // What the dual step of one inner iteration found (DualStep).
  struct DualStepResult {
    double t1;  // partial step length: the first inequality multiplier to reach zero
    int k;      // its working-set position, -1 if none
  };
  // What adding a dependent constraint did (AddDependent).
  enum class DependentOutcome { kSetAside, kDropped, kInfeasible };

  // Each step is a template on the problem size N, instantiated for N = 9 (the controller's
  // size: loops of known length unroll and vectorise) and N = 0 (any n, read from n_).
  // MM_QP_STEP_INLINE marks the parts of a step that only that step calls, in its own file: a
  // template's vague linkage keeps g++ from treating them as called once, and a call apiece
  // on every tick is what splitting the long steps must not cost.

  // workspace.cc
  template <int N>
  QpStatus SolveImpl(const QpProblem& problem);
  template <int N>
  Outcome Run(bool warm);  // one attempt from x0 (cold) or the warm set
  void KeepWarmSet(QpStatus status);  // the next Solve's warm set, from this one's

  // prepare.cc
  template <int N>
  QpStatus Prepare(const QpProblem& problem);  // checks, copies, factors H
  template <int N> MM_QP_STEP_INLINE
  bool CopyData(const QpProblem& problem);  // g, bounds, rows in n' x >= b form; false: bad
  template <int N> MM_QP_STEP_INLINE
  bool FactorH(const double* H);  // Cholesky H = L L' (cached); false: not positive definite
  template <int N>
  void ResetActive();  // x = x0, empty working set

  // equalities.cc
  template <int N>
  bool AddEqualities(bool defer_solve);  // false: inconsistent equalities
  template <int N> MM_QP_STEP_INLINE
  void EqualityColumns();  // eq_d_ column k = J0' a_k
  template <int N> MM_QP_STEP_INLINE
  bool FactorEqualities();  // QR of the columns; true if some equality was left out
  template <int N> MM_QP_STEP_INLINE
  bool LeftOutEqualitiesHold() const;  // the skipped equalities' residuals are rounding
  template <int N>
  void SolveEqualities();  // x, u on the equalities alone, from their factor

  // gram.cc
  template <int N>
  bool WorkingSetByGram(bool warm);  // H diagonal: equalities + warm set by LDL' of N'H^-1 N
  template <int N> MM_QP_STEP_INLINE
  int GramIds(bool warm);  // the working set's ids into work_; 0: not for this path
  template <int N> MM_QP_STEP_INLINE
  void GramNormals(int m);  // normals, their norms, H^-1 times each
  template <int N> MM_QP_STEP_INLINE
  bool GramFactor(int m);  // LDL' of M = N' H^-1 N in R_; false: a pivot too small
  template <int N> MM_QP_STEP_INLINE
  bool GramSolve(int m);  // x, lambda from the factor, refined; false: residual too large

  // warm_start.cc
  template <int N>
  bool LoadWarmSet();  // previous working set, repaired; false: limit hit
  template <int N> MM_QP_STEP_INLINE
  bool DropNegativeMultipliers();  // until u >= 0 on the working set; false: limit hit

  // dual_loop.cc
  template <int N>
  int MostViolated(double* xnorm) const;  // -1 if none; xnorm = ||x||_inf
  template <int N>
  Outcome Iterate();  // the dual active-set loop
  template <int N> MM_QP_STEP_INLINE
  Outcome AddViolated(int p, double xnorm);  // adds p, dropping blocking constraints
  template <int N> MM_QP_STEP_INLINE
  DualStepResult DualStep();  // r = R^-1 d1 and the partial step it allows
  template <int N> MM_QP_STEP_INLINE
  DependentOutcome AddDependent(int p, double xnorm, const DualStepResult& step, double* up);
  template <int N> MM_QP_STEP_INLINE
  void PrimalStep(double t);  // x += t z with z = J2 d2, u -= t r

  // factor.cc
  template <int N>
  void EnsureJ0();  // J0 = L^-T, once per factorisation of H
  template <int N>
  void FormJ();  // J = J0 P_0.. (lazily: most ticks never need it)
  template <int N>
  void AddToFactor(int c);  // appends c; d_ must hold J' n_c
  template <int N>
  void ApplyReflectorToJ(int q, const double* v, double tau);
  template <int N>
  void DropFromFactor(int k);  // removes working-set position k

  // solution.cc
  template <int N>
  void SolveOnWorkingSet();  // x, u from the current factors directly
  template <int N>
  void WorkingSetMultipliers();  // w = R^-T (b - N' x0), u = R^-1 w
  template <int N>
  void WriteSolution(QpStatus status);
  template <int N> MM_QP_STEP_INLINE
  double Objective(QpStatus status, double ub_sum) const;

  // Constraint access (below, inline: every step uses them in its inner loops).
  template <int N>
  void ComputeD(int c);  // d = J' n_c
  template <int N>
  double NormalDot(int c, const double* v) const;  // n_c' v
  template <int N>
  double Rhs(int c) const;  // b_c
  template <int N>
  bool IsVacuous(int c) const;  // an infinite bound or a zero row: never binds

  QpSettings settings_;  // of the Solve in progress
  int n_ = 0, max_in_ = 0, max_eq_ = 0;
  int num_in_ = 0, num_eq_ = 0;  // of the problem being solved
  QpSolution solution_;

  std::vector<double> h_cache_;  // n x n: the H whose factor L_ / J0_ hold
  bool h_cache_valid_ = false;
  bool gram_path_ = true;            // WorkingSetByGram allowed (off only in tests)
  bool h_diagonal_ = false;         // H (so L and J0) diagonal: the hierarchical stage's 2 R
  std::vector<double> L_;           // n x n lower Cholesky factor of H (column-major)
  std::vector<double> l_inv_diag_;  // n: 1 / L(i, i)
  std::vector<double> J0_;          // n x n, L^-T (upper triangular), valid if j0_valid_
  bool j0_valid_ = false;
  std::vector<double> J_;            // n x n, L^-T Q for the current working set
  bool j_ready_ = false;             // J_ formed in this Solve
  bool eq_solve_pending_ = false;    // the equalities are factored but x, u not yet solved
  bool ws_solved_ = false;           // x_, u_ are SolveOnWorkingSet's for the current factor
  std::vector<double> R_;            // n x n upper triangular (column j: working-set entry j)
  std::vector<double> V_;            // n x n: column j the equality phase's reflector j (rows j..)
  std::vector<double> tau_;          // n: its scale
  std::vector<double> eq_d_;         // n x max_eq: the equality phase's columns J0' a_k
  std::vector<double> gram_n_, gram_w_;  // n x n: WorkingSetByGram's bound normals, H^-1 N
  std::vector<const double*> gram_ptr_;  // n: its normals (scratch, set before each use)
  std::vector<double> gram_norm_;        // n: their norms
  int refl_count_ = 0;               // reflectors not yet applied to J (J not formed)
  std::vector<double> normals_;      // (max_in + max_eq) x n, row-major, n' x >= b form
  std::vector<double> rhs_;          // max_in + max_eq
  std::vector<double> sq_norm_;      // max_in + max_eq: ||n_c||^2 (0: a zero row, skipped)
  std::vector<double> g_, lb_, ub_;  // n
  std::vector<double> x0_, x_;       // n: unconstrained minimiser, current iterate
  std::vector<double> d_, z_, r_, w_;   // n: J' n_p, primal step, dual step, scratch
  std::vector<double> u_;               // n: multipliers of the working set (n' x >= b form)
  std::vector<int> work_;               // n: constraint id at each working-set position
  std::vector<unsigned char> in_work_;  // 2n + max_in + max_eq: 1 in the working set,
                                        // kSetAside (2) set aside as redundant with it
  bool set_aside_ = false;              // some in_work_ entry is kSetAside
  int q_ = 0;                           // working-set size
  int q_eq_ = 0;                        // the first q_eq_ entries are equalities (never dropped)
  int changes_ = 0;                     // working-set additions + removals of inequalities

  std::vector<int> warm_active_;  // previous optimal inequality working set (internal ids)
  int warm_count_ = 0;
  int warm_num_in_ = -1, warm_num_eq_ = -1;  // the row counts it belongs to
};

// ---- constraint access -----------------------------------------------------------------

template <int N>
inline double Workspace::NormalDot(int c, const double* v) const {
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
inline double Workspace::Rhs(int c) const {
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
inline bool Workspace::IsVacuous(int c) const {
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
inline void Workspace::ComputeD(int c) {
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

}  // namespace mm::control::qp

// Explicit instantiation of one file's steps for the two sizes Workspace::Solve dispatches to.
#define MM_QP_INSTANTIATE(MACRO) \
  MACRO(::mm::control::qp::kFixedN) \
  MACRO(0)
