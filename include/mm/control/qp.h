// A dense convex QP solver for the controller's small problems (about 9 variables):
//
//   minimise    1/2 x' H x + g' x
//   subject to  lb <= x <= ub,   A_in x <= b_in,   A_eq x = b_eq.
//
// Setup() allocates every buffer for the largest problem it will see; Solve() never allocates.
// Running out of solutions is a status, never an exception.
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace mm::control {

enum class QpStatus {
  kOptimal,         ///< x satisfies the KKT conditions to the solver's tolerance
  kInfeasible,      ///< the constraints have no common point (x is the last iterate)
  kIterationLimit,  ///< QpSettings::max_iterations reached (x is the last iterate)
  kBadInput,        ///< NaN/Inf in the data, lb > ub, H not positive definite, sizes too big
};
std::string_view ToString(QpStatus status);

/// The data of one QP. Constructed once with the largest sizes; a tick fills the first
/// num_in / num_eq rows of A_in, b_in, A_eq, b_eq, so the row counts change without allocating.
/// Infinite bounds (+-inf) mean "no bound".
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
  int max_iterations = 100;  ///< active-set changes before kIterationLimit
  bool warm_start = true;    ///< start from the previous Solve's active set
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
  int iterations = 0;        ///< active-set changes (additions + removals)
  /// Active inequality constraints at x, encoded as: i in [0, n) the bound on x[i] (the sign of
  /// y_bounds[i] tells which side), n + j the row j of A_in. Capacity reserved in Setup.
  std::vector<int> active_set;
};

class QpSolver {
 public:
  QpSolver() = default;
  QpSolver(int n, int max_in, int max_eq, QpSettings settings = {});

  /// Allocates for problems of n variables with up to max_in inequality rows and max_eq
  /// equality rows. Clears the warm start.
  void Setup(int n, int max_in, int max_eq, QpSettings settings = {});

  /// Solves; never allocates, never throws. The reference stays valid until the next call.
  const QpSolution& Solve(const QpProblem& problem);

  /// Forget the previous active set: the next Solve starts cold.
  void ResetWarmStart();

  const QpSettings& settings() const { return settings_; }
  QpSettings& mutable_settings() { return settings_; }

 private:
  // Workspace, sized in Setup (the implementer may reshape this private part freely).
  QpSettings settings_;
  int n_ = 0, max_in_ = 0, max_eq_ = 0;
  QpSolution solution_;
  std::vector<int> warm_active_;
};

}  // namespace mm::control
