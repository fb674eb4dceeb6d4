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
#include <memory>
#include <string_view>
#include <vector>

#include "mm/control/enum_names.h"

namespace mm::control {

namespace qp {
class Workspace;  // src/control/qp/workspace.h
}  // namespace qp

enum class QpStatus {
  kOptimal,         ///< x satisfies the KKT conditions to the solver's tolerance
  kInfeasible,      ///< the constraints have no common point (x is the last iterate)
  kIterationLimit,  ///< QpSettings::max_iterations reached (x is the last iterate)
  kBadInput,        ///< NaN/Inf in the data, lb > ub, H not positive definite, sizes too big
};
inline constexpr auto kQpStatusNames =
    MakeEnumNames<QpStatus>("QP status", {{QpStatus::kOptimal, "optimal"},
                                          {QpStatus::kInfeasible, "infeasible"},
                                          {QpStatus::kIterationLimit, "iteration_limit"},
                                          {QpStatus::kBadInput, "bad_input"}});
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
  QpSolver();  ///< n = 0: Setup before the first useful Solve
  QpSolver(int n, int max_in, int max_eq, QpSettings settings = {});
  ~QpSolver();
  QpSolver(const QpSolver& other);  ///< a deep copy, warm start included
  QpSolver& operator=(const QpSolver& other);
  QpSolver(QpSolver&& other) noexcept;  ///< the moved-from solver may only be assigned to
  QpSolver& operator=(QpSolver&& other) noexcept;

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
  void UseGramPath(bool on);

  QpSettings settings_;
  // The buffers and the steps of the method (src/control/qp/workspace.h). Held through a
  // pointer so that this header shows only the API: Solve dereferences it once and every step
  // then runs as a member of the workspace, so the indirection costs one load per Solve, and
  // the buffers were on the heap already (sized at Setup). A fixed opaque member (aligned bytes
  // here) would save that load but pin the workspace's size in the public header.
  std::unique_ptr<qp::Workspace> workspace_;
};

}  // namespace mm::control
