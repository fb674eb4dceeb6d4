// A dense convex QP solver for the controller's small problems (about 9 variables):
//
//   minimise    1/2 x' H x + g' x
//   subject to  lb <= x <= ub,   A_in x <= b_in,   A_eq x = b_eq.
//
// Setup() allocates every buffer for the largest problem it will see; Solve() never allocates.
// Running out of solutions is a status, never an exception. The method is Goldfarb-Idnani's
// dual active set, so a tick whose unconstrained minimiser is feasible costs one Cholesky
// factorisation; degenerate data (duplicate or zero rows, lb == ub, bounds or rows spanned by
// the equalities, redundant consistent equalities) is handled, not rejected.
// With a diagonal H and equalities (the controller's hierarchical stage, H = 2 R), a tick whose
// working set is the equalities alone or the previous tick's is solved directly from the Gram
// matrix of that working set, and the active-set machinery runs only when it is not optimal;
// the answers agree with the general path to rounding (tests/control/qp_test.cc).
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

namespace mm::control {

enum class QpStatus {
  kOptimal,         ///< x satisfies the KKT conditions to the solver's tolerance
  kInfeasible,      ///< the constraints have no common point (x is the last iterate)
  kIterationLimit,  ///< QpSettings::max_iterations reached (x is the last iterate)
  kBadInput,        ///< NaN/Inf in the data, lb > ub, H not positive definite, sizes too big
};
/// "optimal", "infeasible", "iteration_limit", "bad_input".
std::string_view ToString(QpStatus status);

/// The data of one QP. Constructed once with the largest sizes; a tick fills the first
/// num_in / num_eq rows of A_in, b_in, A_eq, b_eq, so the row counts change without allocating.
/// Infinite bounds (lb = -inf, ub = +inf) mean "no bound"; lb = +inf or ub = -inf is bad input,
/// as is any non-finite entry of H, g or the used rows. Only the lower triangle of H is
/// factored (H is assumed symmetric), but all of H must be finite.
struct QpProblem {
  QpProblem() = default;
  QpProblem(int n, int max_in, int max_eq);

  int n() const { return static_cast<int>(g.size()); }

  Eigen::MatrixXd H;     ///< n x n, symmetric positive definite
  Eigen::VectorXd g;     ///< n
  Eigen::VectorXd lb;    ///< n
  Eigen::VectorXd ub;    ///< n
  Eigen::MatrixXd A_in;  ///< max_in x n, first num_in rows used
  Eigen::VectorXd b_in;  ///< max_in
  Eigen::MatrixXd A_eq;  ///< max_eq x n, first num_eq rows used
  Eigen::VectorXd b_eq;  ///< max_eq
  int num_in = 0;
  int num_eq = 0;
};

struct QpSettings {
  /// Active-set changes before kIterationLimit, >= 1 (scenario files: at most 1e6).
  int max_iterations = 100;
  bool warm_start = true;  ///< start from the previous Solve's active set
};

/// Solution and certificate. Multipliers follow L = f + y_bounds' x + y_in' (A_in x - b_in)
/// + y_eq' (A_eq x - b_eq): y_in >= 0; y_bounds[i] > 0 when x[i] sits on ub[i] and < 0 when it
/// sits on lb[i]; so stationarity reads H x + g + y_bounds + A_in' y_in + A_eq' y_eq = 0.
struct QpSolution {
  QpStatus status = QpStatus::kBadInput;
  Eigen::VectorXd x;         ///< n
  Eigen::VectorXd y_bounds;  ///< n
  Eigen::VectorXd y_in;      ///< max_in (first num_in meaningful)
  Eigen::VectorXd y_eq;      ///< max_eq (first num_eq meaningful)
  double objective = 0.0;    ///< 1/2 x'Hx + g'x
  /// Working-set changes of inequalities (additions + removals) made by this Solve, counted
  /// from its starting set: empty when cold, the previous optimal set when warm (loading the
  /// equalities or the warm set is not a change; releasing a stale warm constraint is). If a
  /// warm attempt fails and the cold retry (with its own budget) answers, both are counted.
  int iterations = 0;
  /// Active inequality constraints at x, encoded as: i in [0, n) the bound on x[i] (the sign of
  /// y_bounds[i] tells which side), n + j the row j of A_in. Capacity reserved in Setup.
  std::vector<int> active_set;
};

class QpSolver {
 public:
  QpSolver() = default;
  QpSolver(int n, int max_in, int max_eq, QpSettings settings = {});

  /// Allocates for problems of n variables with up to max_in inequality rows and max_eq
  /// equality rows. Clears the warm start. Problems must have exactly n variables (x keeps
  /// its size n so that Solve never reallocates); the row counts may be anything up to the
  /// maxima, and QpProblem's matrices may have more rows than those.
  void Setup(int n, int max_in, int max_eq, QpSettings settings = {});

  /// Solves; never allocates, never throws, never returns NaN in x. The reference stays valid
  /// until the next call. With settings().warm_start, starts from the previous kOptimal
  /// Solve's working set if the row counts are unchanged; a warm set that no longer fits is
  /// repaired (stale constraints released, dependent ones skipped), and if the warm attempt
  /// ends in anything but kOptimal the problem is re-solved cold, so statuses and answers do
  /// not depend on the warm start. Any status other than kOptimal clears the warm start.
  const QpSolution& Solve(const QpProblem& problem);

  /// Forget the previous active set: the next Solve starts cold.
  void ResetWarmStart();

  const QpSettings& settings() const { return settings_; }
  QpSettings& mutable_settings() { return settings_; }

 private:
  friend class QpSolverTester;  // tests/control/qp_test.cc: switches the fast paths off
  // Goldfarb-Idnani dual active set (Math. Programming 27, 1983). All constraints are held in
  // the form n_c' x >= b_c; internal ids: [0, n) lower bounds, [n, 2n) upper bounds,
  // 2n + j the general row j of normals_ (inequality rows first, then equalities), decoded
  // in one place (src/control/qp/qp_internal.h). The factor's update and downdate live in
  // src/control/qp/factor.cc.
  // Active constraints' normals N (n x q) are factored as L^-1 N = Q [R; 0] with H = L L', and
  // J = L^-T Q is kept explicitly, so the primal step is z = J2 J2' n_p and the dual step
  // r = R^-1 J1' n_p. All buffers below are raw arrays sized in Setup, so Solve never
  // allocates; column-major n x n unless stated.
  enum class Outcome { kOptimal, kInfeasible, kIterationLimit };

  // Each step is a template on the problem size N, instantiated for N = 9 (the controller's
  // size: loops of known length unroll and vectorise) and N = 0 (any n, read from n_).
  template <int N>
  QpStatus SolveImpl(const QpProblem& problem);
  template <int N>
  QpStatus Prepare(const QpProblem& problem);  // checks, copies, factors H
  template <int N>
  void EnsureJ0();  // J0 = L^-T, once per factorisation of H
  template <int N>
  void FormJ();  // J = J0 P_0.. (lazily: most ticks never need it)
  template <int N>
  void ResetActive();  // x = x0, empty working set
  template <int N>
  Outcome Run(bool warm);  // one attempt from x0 (cold) or the warm set
  template <int N>
  bool AddEqualities(bool defer_solve);  // false: inconsistent equalities
  template <int N>
  void SolveEqualities();  // x, u on the equalities alone, from their factor
  template <int N>
  bool WorkingSetByGram(bool warm);  // H diagonal: equalities + warm set by LDL' of N'H^-1 N
  template <int N>
  bool LoadWarmSet();  // previous working set, repaired; false: limit hit
  template <int N>
  int MostViolated(double* xnorm) const;  // -1 if none; xnorm = ||x||_inf
  template <int N>
  Outcome Iterate();  // the dual active-set loop
  template <int N>
  void ComputeD(int c);  // d = J' n_c
  template <int N>
  double NormalDot(int c, const double* v) const;  // n_c' v
  template <int N>
  double Rhs(int c) const;  // b_c
  template <int N>
  bool IsVacuous(int c) const;  // an infinite bound or a zero row: never binds
  template <int N>
  double D2Squared(double* d1sq) const;  // |d2|^2 (and |d1|^2)
  template <int N>
  void AddToFactor(int c);  // appends c; d_ must hold J' n_c
  template <int N>
  void ApplyReflectorToJ(int q, const double* v, double tau);
  template <int N>
  void DropFromFactor(int k);  // removes working-set position k
  template <int N>
  void SolveOnWorkingSet();  // x, u from the current factors directly
  template <int N>
  void WorkingSetMultipliers();  // w = R^-T (b - N' x0), u = R^-1 w
  template <int N>
  void WriteSolution(QpStatus status);

  QpSettings settings_;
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
  std::vector<const double*> gram_ptr_;  // n: its normals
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
                                        // 2 set aside as redundant with it
  bool set_aside_ = false;              // some in_work_ entry is 2
  int q_ = 0;                           // working-set size
  int q_eq_ = 0;                        // the first q_eq_ entries are equalities (never dropped)
  int changes_ = 0;                     // working-set additions + removals of inequalities

  std::vector<int> warm_active_;  // previous optimal inequality working set (internal ids)
  int warm_count_ = 0;
  int warm_num_in_ = -1, warm_num_eq_ = -1;  // the row counts it belongs to
};

}  // namespace mm::control
