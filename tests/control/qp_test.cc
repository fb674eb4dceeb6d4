// QpSolver against KKT certificates on random and degenerate problems, infeasible and bad
// input, warm starts, and a check that Solve does not allocate.

// g++ 12 with -march=native on an AVX-512 machine reports a false -Wmaybe-uninitialized inside
// the AVX-512 intrinsics that Eigen's dynamic-size kernels inline here (GCC bug 105593, fixed
// in g++ 13). The test's Eigen arithmetic is checking code, not the solver; the solver's own
// translation unit compiles clean without this.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "mm/control/qp.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>

#include "common/allocation_counter.h"
#include "common/qp_instances.h"
#include "common/qp_kkt.h"

namespace mm::control {

// Switches QpSolver's fast path for diagonal H off, so that a test can compare it with the
// general path (the Householder factor of the equalities) on the same problems.
class QpSolverTester {
 public:
  static void UseGramPath(QpSolver* solver, bool on) { solver->UseGramPath(on); }
};

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- KKT certificate ------------------------------------------------------------------------

// Checks the KKT conditions of `s` for `p` in the header's sign convention. Each residual is
// compared with kTol times the size of the terms it is made of, because the solver's rounding
// error is proportional to those (about 1e-16 times them, times the conditioning of the working
// set): a stationarity residual next to terms of size 1e3 is judged on 1e-6, one next to terms
// of size 1 on 1e-9. The problems here are O(1)..O(10) in size with H's condition number up to
// about 1e4, so 1e-9 is several orders above rounding and far below any real error.
constexpr double kTol = 1e-9;

using mm::testing::CheckKkt;
using mm::testing::Kkt;

void ExpectKkt(const QpProblem& p, const QpSolution& s, const std::string& what = "") {
  ASSERT_EQ(s.status, QpStatus::kOptimal) << what << " status " << ToString(s.status);
  const Kkt k = CheckKkt(p, s);
  EXPECT_LE(k.stationarity, kTol) << what;
  EXPECT_LE(k.primal, kTol) << what;
  EXPECT_LE(k.dual, kTol) << what;
  EXPECT_LE(k.complementarity, kTol) << what;
  EXPECT_LE(k.active_set, kTol) << what;
  const double f = 0.5 * s.x.dot(p.H * s.x) + p.g.dot(s.x);
  EXPECT_NEAR(s.objective, f, 1e-9 * (1.0 + std::abs(f))) << what;
}

// ---- random problems shaped like the controller's -----------------------------------------

class Random {
 public:
  explicit Random(uint64_t seed) : rng_(seed) {}
  double Normal() { return normal_(rng_); }
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  VectorXd Vector(int n) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = Normal();
    return v;
  }
  MatrixXd Matrix(int r, int c) {
    MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = Normal();
    return m;
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

constexpr int kN = 9, kMaxIn = 10, kMaxEq = 6;

// H = M'M + R with R > 0 diagonal; a random point x* (its constraints interior or exactly on
// the boundary) makes the problem feasible by construction; g is unrelated to x*, so a random
// subset of constraints ends up active.
QpProblem RandomProblem(Random& rnd, int num_in, int num_eq) {
  QpProblem p(kN, kMaxIn, kMaxEq);
  const MatrixXd M = rnd.Matrix(kN, kN) * std::pow(10.0, rnd.Uniform(-1.0, 1.0));
  p.H = M.transpose() * M;
  for (int i = 0; i < kN; ++i) p.H(i, i) += rnd.Uniform(0.1, 2.0);
  p.g = rnd.Vector(kN) * std::pow(10.0, rnd.Uniform(-1.0, 1.5));
  const VectorXd xs = rnd.Vector(kN) * 0.5;
  for (int i = 0; i < kN; ++i) {
    p.lb[i] = rnd.Chance(0.1) ? -kInf : xs[i] - (rnd.Chance(0.2) ? 0.0 : rnd.Uniform(0.0, 1.0));
    p.ub[i] = rnd.Chance(0.1) ? kInf : xs[i] + (rnd.Chance(0.2) ? 0.0 : rnd.Uniform(0.0, 1.0));
  }
  p.num_in = num_in;
  for (int j = 0; j < num_in; ++j) {
    p.A_in.row(j) = rnd.Vector(kN).transpose();
    p.b_in[j] = p.A_in.row(j).dot(xs) + (rnd.Chance(0.3) ? 0.0 : rnd.Uniform(0.0, 1.0));
  }
  p.num_eq = num_eq;
  for (int j = 0; j < num_eq; ++j) {
    p.A_eq.row(j) = rnd.Vector(kN).transpose();
    p.b_eq[j] = p.A_eq.row(j).dot(xs);
  }
  return p;
}

TEST(QpSolverTest, TenThousandRandomProblemsSatisfyKkt) {
  Random rnd(20240601);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  solver.mutable_settings().warm_start = false;
  int worst_iterations = 0;
  double worst = 0.0;
  long active = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const QpProblem p = RandomProblem(rnd, rnd.Int(0, kMaxIn), rnd.Int(0, kMaxEq));
    const QpSolution& s = solver.Solve(p);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    const Kkt k = CheckKkt(p, s);
    worst = std::max(worst, k.Worst());
    if (k.Worst() > kTol) {
      ExpectKkt(p, s, "trial " + std::to_string(trial));
      FAIL() << "trial " << trial;
    }
    worst_iterations = std::max(worst_iterations, s.iterations);
    active += static_cast<long>(s.active_set.size());
  }
  std::printf("    worst scaled KKT residual %.3g, worst iterations %d, mean active %.2f\n", worst,
              worst_iterations, active / 10000.0);
  EXPECT_GT(active, 10000);  // the set exercises the active-set logic, not only x0
}

TEST(QpSolverTest, UnconstrainedIsTheNewtonPoint) {
  Random rnd(1);
  QpProblem p = RandomProblem(rnd, 0, 0);
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  const VectorXd x = -p.H.llt().solve(p.g);
  EXPECT_LE((s.x - x).lpNorm<Eigen::Infinity>(), 1e-12 * (1 + x.lpNorm<Eigen::Infinity>()));
  EXPECT_EQ(s.iterations, 0);
  EXPECT_TRUE(s.active_set.empty());
}

TEST(QpSolverTest, TinyViolationsAreCorrected) {
  // The unconstrained minimiser is 1e-8 beyond the bounds and a row: far above rounding, so
  // each must be made active, not accepted as "feasible enough".
  QpProblem p(3, 1, 0);
  p.H = MatrixXd::Identity(3, 3);
  p.g << -(1.0 + 1e-8), (1.0 + 1e-8), -0.5;
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  p.num_in = 1;
  p.A_in.row(0) << 0, 0, 1;
  p.b_in << 0.5 - 1e-8;
  QpSolver solver(3, 1, 0);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.x[1], -1.0, 1e-14);
  EXPECT_NEAR(s.x[2], 0.5 - 1e-8, 1e-14);
  EXPECT_EQ(s.active_set.size(), 3u);
}

// ---- degenerate problems --------------------------------------------------------------------

// A small problem whose unconstrained minimiser (2, 2, ...) lies outside the box [-1, 1].
QpProblem PushedProblem(int n, int max_in, int max_eq) {
  QpProblem p(n, max_in, max_eq);
  p.H = MatrixXd::Identity(n, n) * 2.0;
  p.g = VectorXd::Constant(n, -4.0);
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  return p;
}

TEST(QpSolverTest, DuplicateRows) {
  QpProblem p = PushedProblem(3, 6, 0);
  // x0 + x1 <= 1 three times (once scaled), and a copy of an upper bound as a row.
  p.num_in = 4;
  p.A_in.row(0) << 1, 1, 0;
  p.A_in.row(1) << 1, 1, 0;
  p.A_in.row(2) << 2, 2, 0;
  p.A_in.row(3) << 0, 0, 1;
  p.b_in << 1, 1, 2, 1, 0, 0;
  QpSolver solver(3, 6, 0);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x[0], 0.5, 1e-12);
  EXPECT_NEAR(s.x[1], 0.5, 1e-12);
  EXPECT_NEAR(s.x[2], 1.0, 1e-12);
}

TEST(QpSolverTest, ZeroRowWithNonnegativeRightHandSideIsIgnored) {
  QpProblem p = PushedProblem(3, 3, 0);
  p.num_in = 2;
  p.A_in.setZero();
  p.b_in << 0.0, 1.0, 0.0;
  QpSolver solver(3, 3, 0);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_LE((s.x - VectorXd::Ones(3)).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(s.y_in[0], 0.0);
  EXPECT_EQ(s.y_in[1], 0.0);
}

TEST(QpSolverTest, ZeroRowWithNegativeRightHandSideIsInfeasible) {
  QpProblem p = PushedProblem(3, 3, 0);
  p.num_in = 2;
  p.A_in.setZero();
  p.b_in << 1.0, -1e-6, 0.0;
  QpSolver solver(3, 3, 0);
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
}

TEST(QpSolverTest, BoundsActiveTogetherWithEqualities) {
  // x0 + x1 = 2 with x0, x1 <= 1 pins both on their bounds: three constraints active in a
  // two-dimensional span. The objective pulls x0 and x1 up, so the bounds carry multipliers.
  QpProblem p = PushedProblem(4, 0, 2);
  p.num_eq = 2;
  p.A_eq.row(0) << 1, 1, 0, 0;
  p.A_eq.row(1) << 0, 0, 1, 0;  // x2 = 1: an equality on a bound's value
  p.b_eq << 2, 1;
  QpSolver solver(4, 0, 2);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x[0], 1.0, 1e-12);
  EXPECT_NEAR(s.x[1], 1.0, 1e-12);
  EXPECT_NEAR(s.x[2], 1.0, 1e-12);
  EXPECT_NEAR(s.x[3], 1.0, 1e-12);
}

TEST(QpSolverTest, EqualityPinsAVariableOnItsLowerBound) {
  QpProblem p = PushedProblem(3, 0, 1);
  p.g = VectorXd::Constant(3, 4.0);  // pulls every variable down, below lb = -1
  p.num_eq = 1;
  p.A_eq.row(0) << 1, 0, 0;
  p.b_eq << -1;
  QpSolver solver(3, 0, 1);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_LE((s.x - VectorXd::Constant(3, -1.0)).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(QpSolverTest, RedundantConsistentEqualities) {
  Random rnd(7);
  QpProblem p = RandomProblem(rnd, 4, 0);
  QpProblem q(kN, kMaxIn, kMaxEq);
  q = p;
  // Rows: a, b, a (duplicate), 2a - 3b (combination), -a (negated copy), c.
  const VectorXd xs = VectorXd::Constant(kN, 0.05);
  const VectorXd a = rnd.Vector(kN), b = rnd.Vector(kN), c = rnd.Vector(kN);
  q.num_eq = 6;
  q.A_eq.row(0) = a.transpose();
  q.A_eq.row(1) = b.transpose();
  q.A_eq.row(2) = a.transpose();
  q.A_eq.row(3) = (2 * a - 3 * b).transpose();
  q.A_eq.row(4) = -a.transpose();
  q.A_eq.row(5) = c.transpose();
  q.lb.setConstant(-1.0);
  q.ub.setConstant(1.0);
  q.b_in = q.A_in * xs + VectorXd::Constant(kMaxIn, 0.1);
  q.b_eq = q.A_eq * xs;
  QpSolver solver(kN, kMaxIn, kMaxEq);
  const QpSolution& s = solver.Solve(q);
  ExpectKkt(q, s);
  // The same problem with only the independent rows a, b, c has the same solution.
  QpProblem r = q;
  r.num_eq = 3;
  r.A_eq.row(2) = c.transpose();
  r.b_eq[2] = q.b_eq[5];
  QpSolver solver2(kN, kMaxIn, kMaxEq);
  const VectorXd x = s.x;
  EXPECT_LE((solver2.Solve(r).x - x).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(QpSolverTest, InconsistentEqualitiesAreInfeasible) {
  QpProblem p = PushedProblem(3, 0, 3);
  p.num_eq = 2;
  p.A_eq.row(0) << 1, 1, 0;
  p.A_eq.row(1) << 2, 2, 0;
  p.b_eq << 0.5, 1.5, 0;
  QpSolver solver(3, 0, 3);
  const QpSolution& s = solver.Solve(p);
  EXPECT_EQ(s.status, QpStatus::kInfeasible);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(QpSolverTest, ZeroEqualityRows) {
  QpProblem p = PushedProblem(3, 0, 2);
  p.num_eq = 1;
  p.A_eq.setZero();
  p.b_eq.setZero();
  QpSolver solver(3, 0, 2);
  ExpectKkt(p, solver.Solve(p));
  p.b_eq[0] = 1.0;  // 0 = 1
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
}

TEST(QpSolverTest, EqualLowerAndUpperBounds) {
  Random rnd(11);
  QpProblem p = RandomProblem(rnd, 5, 2);
  for (int i : {0, 3, 8}) p.lb[i] = p.ub[i] = 0.5 * (p.lb[i] + p.ub[i]);
  // Keep the problem feasible: rebuild the rows around a point that honours the fixed values.
  VectorXd xs = 0.5 * (p.lb + p.ub);
  for (int i = 0; i < kN; ++i)
    if (!std::isfinite(xs[i]))
      xs[i] = std::isfinite(p.lb[i]) ? p.lb[i] : (std::isfinite(p.ub[i]) ? p.ub[i] : 0.0);
  p.b_in.head(p.num_in) = p.A_in.topRows(p.num_in) * xs + VectorXd::Constant(p.num_in, 0.2);
  p.b_eq.head(p.num_eq) = p.A_eq.topRows(p.num_eq) * xs;
  QpSolver solver(kN, kMaxIn, kMaxEq);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  for (int i : {0, 3, 8}) EXPECT_NEAR(s.x[i], p.lb[i], 1e-12);
}

TEST(QpSolverTest, DegenerateVertexWithMoreActiveRowsThanVariables) {
  // Six rows through the point (1, 1) in the plane, plus the two upper bounds there: eight
  // constraints active at a vertex of a two-variable problem.
  QpProblem p = PushedProblem(2, 6, 0);
  p.num_in = 6;
  for (int j = 0; j < 6; ++j) {
    const double t = 0.15 + 0.25 * j;  // directions in the first quadrant
    p.A_in(j, 0) = std::cos(t);
    p.A_in(j, 1) = std::sin(t);
    p.b_in[j] = std::cos(t) + std::sin(t);
  }
  QpSolver solver(2, 6, 0);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x[0], 1.0, 1e-12);
  EXPECT_NEAR(s.x[1], 1.0, 1e-12);
}

TEST(QpSolverTest, OpposedRowsActAsAnEquality) {
  QpProblem p = PushedProblem(3, 4, 0);
  p.num_in = 2;
  p.A_in.row(0) << 1, -1, 0;
  p.A_in.row(1) << -1, 1, 0;
  p.b_in << 0.25, -0.25, 0, 0;  // x0 - x1 = 0.25
  QpSolver solver(3, 4, 0);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x[0] - s.x[1], 0.25, 1e-12);
}

TEST(QpSolverTest, DegenerateRandomProblems) {
  // Random problems with duplicated rows, rows copied from equalities and bounds, and bounds
  // pinned on the equality solution, each type mixed at random.
  Random rnd(99);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  for (int trial = 0; trial < 2000; ++trial) {
    const int num_eq = rnd.Int(1, kMaxEq);
    QpProblem p = RandomProblem(rnd, rnd.Int(2, kMaxIn), num_eq);
    const int num_in = p.num_in;
    for (int j = 0; j < num_in; ++j) {
      const double pick = rnd.Uniform(0, 1);
      if (pick < 0.2 && j > 0) {
        p.A_in.row(j) = p.A_in.row(j - 1) * rnd.Uniform(0.5, 2.0);  // scaled duplicate
        p.b_in[j] = p.b_in[j - 1] * (p.A_in(j, 0) / p.A_in(j - 1, 0));
      } else if (pick < 0.4) {
        const int e = rnd.Int(0, num_eq - 1);  // a row that copies an equality
        p.A_in.row(j) = p.A_eq.row(e);
        p.b_in[j] = p.b_eq[e];
      }
    }
    if (rnd.Chance(0.3)) {  // a redundant equality
      const int e = rnd.Int(0, num_eq - 1);
      if (p.num_eq < kMaxEq) {
        p.A_eq.row(p.num_eq) = -2.0 * p.A_eq.row(e);
        p.b_eq[p.num_eq] = -2.0 * p.b_eq[e];
        ++p.num_eq;
      }
    }
    const QpSolution& s = solver.Solve(p);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    if (CheckKkt(p, s).Worst() > kTol) {
      ExpectKkt(p, s, "trial " + std::to_string(trial));
      FAIL() << "trial " << trial;
    }
  }
}

TEST(QpSolverTest, IllConditionedDegenerateProblemsStayFeasible) {
  // cond(H) up to 1e6 and |x0| up to 1e4 make rounding in x large enough that a row copying an
  // equality (either sign), a duplicate row or the partner of lb == ub can look violated while
  // it is only spanned by the working set; the solver must not call such problems infeasible.
  Random rnd(2024);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  solver.mutable_settings().warm_start = false;
  for (int trial = 0; trial < 3000; ++trial) {
    QpProblem p(kN, kMaxIn, kMaxEq);
    const MatrixXd V = Eigen::HouseholderQR<MatrixXd>(rnd.Matrix(kN, kN)).householderQ();
    VectorXd eig(kN);
    for (int i = 0; i < kN; ++i) eig[i] = std::pow(10.0, rnd.Uniform(-4.0, 2.0));
    p.H = V * eig.asDiagonal() * V.transpose();
    p.H = 0.5 * (p.H + p.H.transpose()).eval();
    p.g = rnd.Vector(kN) * std::pow(10.0, rnd.Uniform(-1.0, 2.0));
    const VectorXd xs = rnd.Vector(kN) * 0.5;
    for (int i = 0; i < kN; ++i) {
      p.lb[i] = xs[i] - (rnd.Chance(0.3) ? 0.0 : rnd.Uniform(0.0, 1.0));
      p.ub[i] = xs[i] + (rnd.Chance(0.3) ? 0.0 : rnd.Uniform(0.0, 1.0));
    }
    p.num_eq = rnd.Int(1, kMaxEq);
    for (int j = 0; j < p.num_eq; ++j) {
      p.A_eq.row(j) = rnd.Vector(kN).transpose();
      p.b_eq[j] = p.A_eq.row(j).dot(xs);
    }
    p.num_in = rnd.Int(1, kMaxIn);
    for (int j = 0; j < p.num_in; ++j) {
      const double pick = rnd.Uniform(0.0, 1.0);
      if (pick < 0.3)
        p.A_in.row(j) = p.A_eq.row(rnd.Int(0, p.num_eq - 1)) * (rnd.Chance(0.5) ? 1.0 : -1.0);
      else if (pick < 0.5 && j > 0)
        p.A_in.row(j) = p.A_in.row(j - 1) * rnd.Uniform(0.5, 2.0);
      else
        p.A_in.row(j) = rnd.Vector(kN).transpose();
      p.b_in[j] = p.A_in.row(j).dot(xs) + (rnd.Chance(0.5) ? 0.0 : rnd.Uniform(0.0, 0.5));
    }
    const QpSolution& s = solver.Solve(p);
    ASSERT_EQ(s.status, QpStatus::kOptimal) << "trial " << trial;
    // Rounding scales with cond(H) here (1e6 instead of ~1e2), so the certificate is judged
    // on 1e-7 instead of 1e-9.
    EXPECT_LE(CheckKkt(p, s).Worst(), 1e-7) << "trial " << trial;
  }
}

// ---- infeasible problems ----------------------------------------------------------------------

TEST(QpSolverTest, ContradictoryRowsAreInfeasible) {
  QpProblem p = PushedProblem(3, 3, 0);
  p.lb.setConstant(-10);
  p.ub.setConstant(10);
  p.num_in = 3;
  p.A_in.row(0) << 1, 1, 0;   // x0 + x1 <= -1
  p.A_in.row(1) << -1, 0, 0;  // x0 >= 0
  p.A_in.row(2) << 0, -1, 0;  // x1 >= 0
  p.b_in << -1, 0, 0;
  QpSolver solver(3, 3, 0);
  const QpSolution& s = solver.Solve(p);
  EXPECT_EQ(s.status, QpStatus::kInfeasible);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(QpSolverTest, EqualityOutsideTheBoundsIsInfeasible) {
  QpProblem p = PushedProblem(3, 0, 1);
  p.num_eq = 1;
  p.A_eq.row(0) << 1, 1, 1;
  p.b_eq << 3.5;  // the box allows at most 3
  QpSolver solver(3, 0, 1);
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
  p.b_eq << 3.0;  // exactly the corner: feasible, every bound active with the equality
  ExpectKkt(p, solver.Solve(p));
}

TEST(QpSolverTest, RowsAgainstBoundsAreInfeasible) {
  QpProblem p = PushedProblem(3, 1, 0);
  p.num_in = 1;
  p.A_in.row(0) << 0, 0, 1;
  p.b_in << -1.5;  // x2 <= -1.5 but lb = -1
  QpSolver solver(3, 1, 0);
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
}

TEST(QpSolverTest, LowerAboveUpperIsBadInput) {
  QpProblem p = PushedProblem(3, 0, 0);
  p.lb[1] = 0.5;
  p.ub[1] = 0.4;
  QpSolver solver(3, 0, 0);
  const QpSolution& s = solver.Solve(p);
  EXPECT_EQ(s.status, QpStatus::kBadInput);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(QpSolverTest, InfeasibleAfterAWarmStartThenFeasibleAgain) {
  QpProblem p = PushedProblem(3, 1, 0);
  QpSolver solver(3, 1, 0);
  ExpectKkt(p, solver.Solve(p));  // all three upper bounds active: a warm set
  p.num_in = 1;
  p.A_in.row(0) << 0, 0, 1;
  p.b_in << -1.5;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
  p.b_in << 0.5;
  ExpectKkt(p, solver.Solve(p));
}

// ---- bad input ----------------------------------------------------------------------------------

TEST(QpSolverTest, NonFiniteDataIsBadInput) {
  Random rnd(3);
  const QpProblem base = RandomProblem(rnd, 4, 2);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  ASSERT_EQ(solver.Solve(base).status, QpStatus::kOptimal);
  for (double bad : {kNaN, kInf, -kInf}) {
    std::vector<std::pair<std::string, QpProblem>> cases;
    auto add = [&](const std::string& name, auto&& edit) {
      QpProblem p = base;
      edit(p);
      cases.emplace_back(name, p);
    };
    add("H", [&](QpProblem& p) { p.H(2, 5) = bad; });
    add("H diagonal", [&](QpProblem& p) { p.H(4, 4) = bad; });
    add("g", [&](QpProblem& p) { p.g[8] = bad; });
    add("A_in", [&](QpProblem& p) { p.A_in(3, 1) = bad; });
    add("b_in", [&](QpProblem& p) { p.b_in[0] = bad; });
    add("A_eq", [&](QpProblem& p) { p.A_eq(1, 7) = bad; });
    add("b_eq", [&](QpProblem& p) { p.b_eq[1] = bad; });
    if (std::isnan(bad)) {
      add("lb", [&](QpProblem& p) { p.lb[2] = bad; });
      add("ub", [&](QpProblem& p) { p.ub[6] = bad; });
    }
    for (const auto& [name, p] : cases) {
      const QpSolution& s = solver.Solve(p);
      EXPECT_EQ(s.status, QpStatus::kBadInput) << name << " = " << bad;
      EXPECT_TRUE(s.x.allFinite()) << name;
    }
  }
  // +inf as a lower bound or -inf as an upper bound is not "no bound".
  QpProblem p = base;
  p.lb[0] = kInf;
  p.ub[0] = kInf;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p = base;
  p.ub[0] = -kInf;
  p.lb[0] = -kInf;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  // Rows beyond num_in / num_eq are not used data.
  p = base;
  p.A_in(kMaxIn - 1, 0) = kNaN;
  p.A_eq(kMaxEq - 1, 0) = kNaN;
  ExpectKkt(p, solver.Solve(p));
  // Infinite bounds mean no bound.
  p = base;
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  ExpectKkt(p, solver.Solve(p));
}

TEST(QpSolverTest, NotPositiveDefiniteIsBadInput) {
  QpProblem p = PushedProblem(3, 0, 0);
  QpSolver solver(3, 0, 0);
  p.H(2, 2) = 0.0;  // semidefinite
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p.H(2, 2) = -1.0;  // indefinite
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p.H << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // positive diagonal, indefinite
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p.H = MatrixXd::Identity(3, 3);
  ExpectKkt(p, solver.Solve(p));
}

TEST(QpSolverTest, SizesBeyondSetupAreBadInput) {
  QpSolver solver(3, 2, 1);
  QpProblem p = PushedProblem(3, 4, 2);
  p.num_in = 3;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p.num_in = 0;
  p.num_eq = 2;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  p.num_eq = -1;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kBadInput);
  QpProblem big = PushedProblem(4, 0, 0);
  EXPECT_EQ(solver.Solve(big).status, QpStatus::kBadInput);
  p.num_eq = 0;
  p.num_in = 2;
  p.A_in.row(0) << 1, 0, 0;
  p.A_in.row(1) << 0, 1, 0;
  p.b_in << 0.5, 0.5, 0, 0;
  ExpectKkt(p, solver.Solve(p));  // a problem built bigger than Setup but using less is fine
  EXPECT_EQ(ToString(QpStatus::kBadInput), "bad_input");
}

TEST(QpSolverTest, IterationLimit) {
  Random rnd(5);
  QpProblem p = PushedProblem(kN, kMaxIn, 0);
  QpSolver solver(kN, kMaxIn, 0);
  solver.mutable_settings().max_iterations = 3;
  const QpSolution& s = solver.Solve(p);  // needs nine bound additions
  EXPECT_EQ(s.status, QpStatus::kIterationLimit);
  EXPECT_EQ(s.iterations, 3);
  EXPECT_TRUE(s.x.allFinite());
  solver.mutable_settings().max_iterations = 100;
  ExpectKkt(p, solver.Solve(p));
}

// ---- warm start
// ----------------------------------------------------------------------------------

TEST(QpSolverTest, WarmStartGivesTheSameAnswerInFewerIterations) {
  Random rnd(42);
  long warm_total = 0, cold_total = 0;
  for (int seq = 0; seq < 50; ++seq) {
    QpProblem base = RandomProblem(rnd, rnd.Int(3, kMaxIn), rnd.Int(0, 3));
    base.g *= 3.0;  // push the minimiser out so that several constraints are active
    const VectorXd dg = rnd.Vector(kN), db = rnd.Vector(kMaxIn);
    QpSolver warm(kN, kMaxIn, kMaxEq), cold(kN, kMaxIn, kMaxEq);
    cold.mutable_settings().warm_start = false;
    for (int tick = 0; tick < 100; ++tick) {
      // A slow drift of the objective and the right-hand sides, as between control ticks.
      QpProblem p = base;
      const double t = 0.02 * tick;
      p.g += std::sin(t) * dg;
      p.b_in += 0.1 * (1.0 - std::cos(t)) * db.cwiseAbs();
      const QpSolution& sw = warm.Solve(p);
      const QpSolution& sc = cold.Solve(p);
      ASSERT_EQ(sw.status, QpStatus::kOptimal);
      ASSERT_EQ(sc.status, QpStatus::kOptimal);
      EXPECT_LE((sw.x - sc.x).lpNorm<Eigen::Infinity>(),
                1e-9 * (1 + sc.x.lpNorm<Eigen::Infinity>()))
          << "sequence " << seq << " tick " << tick;
      EXPECT_LE(sw.iterations, sc.iterations) << "sequence " << seq << " tick " << tick;
      ExpectKkt(p, sw);
      warm_total += sw.iterations;
      cold_total += sc.iterations;
    }
  }
  std::printf("    iterations over 5000 ticks: warm %ld, cold %ld\n", warm_total, cold_total);
  EXPECT_LT(warm_total * 5, cold_total);
}

TEST(QpSolverTest, ResetWarmStartForgetsTheActiveSet) {
  QpProblem p = PushedProblem(kN, 0, 0);
  QpSolver solver(kN, 0, 0);
  EXPECT_EQ(solver.Solve(p).iterations, kN);
  EXPECT_EQ(solver.Solve(p).iterations, 0);  // the warm set is the answer
  solver.ResetWarmStart();
  EXPECT_EQ(solver.Solve(p).iterations, kN);
  solver.mutable_settings().warm_start = false;
  EXPECT_EQ(solver.Solve(p).iterations, kN);
}

// The workspace sits behind a pointer: a copy must own its own, warm start and settings
// included, and a moved-to solver must carry on where the source left off.
TEST(QpSolverTest, CopiesAndMovesCarryTheirOwnWorkspace) {
  QpProblem p = PushedProblem(kN, 0, 0);
  QpSolver solver(kN, 0, 0);
  solver.mutable_settings().max_iterations = 50;
  const VectorXd x = solver.Solve(p).x;
  QpSolver copy(solver);
  EXPECT_EQ(copy.settings().max_iterations, 50);
  EXPECT_EQ(copy.Solve(p).iterations, 0);  // the copied warm set is the answer
  EXPECT_EQ(copy.Solve(p).x, x);
  solver.ResetWarmStart();  // the copy's warm set is its own
  EXPECT_EQ(copy.Solve(p).iterations, 0);
  EXPECT_EQ(solver.Solve(p).iterations, kN);

  QpSolver assigned(1, 0, 0);
  assigned = copy;
  EXPECT_EQ(assigned.Solve(p).iterations, 0);
  copy.ResetWarmStart();
  EXPECT_EQ(assigned.Solve(p).iterations, 0);

  QpSolver moved(std::move(assigned));
  EXPECT_EQ(moved.Solve(p).iterations, 0);
  EXPECT_EQ(moved.Solve(p).x, x);
  QpSolver move_assigned;
  move_assigned = std::move(moved);
  EXPECT_EQ(move_assigned.Solve(p).x, x);
}

TEST(QpSolverTest, DefaultConstructedSolverNeedsSetup) {
  QpSolver solver;
  EXPECT_EQ(solver.Solve(PushedProblem(kN, 0, 0)).status, QpStatus::kBadInput);
  solver.Setup(kN, 0, 0);
  EXPECT_EQ(solver.Solve(PushedProblem(kN, 0, 0)).status, QpStatus::kOptimal);
}

TEST(QpSolverTest, InconsistentWarmSetRecovers) {
  // Warm sets that are wrong in every way the next tick can make them: constraints that
  // should be released, constraints now dependent on the equalities, a problem turned around.
  Random rnd(77);
  QpSolver warm(kN, kMaxIn, kMaxEq), cold(kN, kMaxIn, kMaxEq);
  cold.mutable_settings().warm_start = false;
  for (int trial = 0; trial < 500; ++trial) {
    const int num_in = rnd.Int(0, kMaxIn), num_eq = rnd.Int(0, kMaxEq);
    QpProblem p = RandomProblem(rnd, num_in, num_eq);
    ASSERT_EQ(warm.Solve(p).status, QpStatus::kOptimal);
    QpProblem q = RandomProblem(rnd, num_in, num_eq);  // same sizes: the warm set is used
    if (trial % 3 == 0) q.g = -p.g;
    if (trial % 5 == 0 && num_eq > 0) {
      // An active bound of the last solution now spanned by the equalities.
      q.A_eq.row(0).setZero();
      q.A_eq(0, trial % kN) = 1.0;
      q.b_eq[0] = q.lb[trial % kN] > -kInf ? q.lb[trial % kN] : 0.0;
      if (q.ub[trial % kN] < q.b_eq[0]) q.b_eq[0] = q.ub[trial % kN];
      // Keep it feasible: move the other rows so that x* with that component still works.
      VectorXd xs = 0.5 * (q.lb + q.ub);
      for (int i = 0; i < kN; ++i)
        if (!std::isfinite(xs[i]))
          xs[i] = std::isfinite(q.lb[i]) ? q.lb[i] : (std::isfinite(q.ub[i]) ? q.ub[i] : 0.0);
      xs[trial % kN] = q.b_eq[0];
      q.b_in.head(num_in) = q.A_in.topRows(num_in) * xs + VectorXd::Constant(num_in, 0.1);
      q.b_eq.head(num_eq) = q.A_eq.topRows(num_eq) * xs;
    }
    const QpSolution& sw = warm.Solve(q);
    const QpSolution& sc = cold.Solve(q);
    ASSERT_EQ(sw.status, sc.status) << "trial " << trial;
    if (sc.status != QpStatus::kOptimal) continue;
    ExpectKkt(q, sw, "trial " + std::to_string(trial));
    EXPECT_LE((sw.x - sc.x).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + sc.x.lpNorm<Eigen::Infinity>()));
  }
}

TEST(QpSolverTest, WarmSetTooCostlyToRepairFallsBackCold) {
  // Nine active bounds, then an interior optimum: releasing them all would exceed the limit,
  // so the solver starts over cold and still answers.
  QpProblem p = PushedProblem(kN, 0, 0);
  QpSolver solver(kN, 0, 0);
  solver.mutable_settings().max_iterations = kN;
  ASSERT_EQ(solver.Solve(p).status, QpStatus::kOptimal);
  solver.mutable_settings().max_iterations = 4;
  p.g.setConstant(0.5);
  const QpSolution& s = solver.Solve(p);
  ExpectKkt(p, s);
  EXPECT_LE((s.x + VectorXd::Constant(kN, 0.25)).lpNorm<Eigen::Infinity>(), 1e-14);
}

TEST(QpSolverTest, ChangedRowCountsStartCold) {
  Random rnd(8);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  for (int trial = 0; trial < 200; ++trial) {
    const QpProblem p = RandomProblem(rnd, rnd.Int(0, kMaxIn), rnd.Int(0, kMaxEq));
    ExpectKkt(p, solver.Solve(p), "trial " + std::to_string(trial));
  }
}

// ---- the hierarchical stage: H diagonal, equalities, fast paths ------------------------------

// Both solutions optimal and equal: x to tol (absolute, these x are O(1)), the multipliers to
// tol relative to their size; the fast one carries its own KKT certificate.
void ExpectSameSolution(const QpProblem& p, const QpSolution& fast, const QpSolution& plain,
                        double tol, const std::string& what) {
  ASSERT_EQ(fast.status, plain.status) << what;
  if (fast.status != QpStatus::kOptimal) return;
  ExpectKkt(p, fast, what);
  EXPECT_LE((fast.x - plain.x).lpNorm<Eigen::Infinity>(), tol) << what;
  const double ysize = 1.0 + plain.y_eq.lpNorm<Eigen::Infinity>() +
                       plain.y_bounds.lpNorm<Eigen::Infinity>() +
                       plain.y_in.lpNorm<Eigen::Infinity>();
  EXPECT_LE((fast.y_eq - plain.y_eq).lpNorm<Eigen::Infinity>(), tol * ysize) << what;
  EXPECT_LE((fast.y_bounds - plain.y_bounds).lpNorm<Eigen::Infinity>(), tol * ysize) << what;
  EXPECT_LE((fast.y_in - plain.y_in).lpNorm<Eigen::Infinity>(), tol * ysize) << what;
  EXPECT_NEAR(fast.objective, plain.objective, tol * (1.0 + std::abs(plain.objective))) << what;
}

// The controller's stage 2 on the recorded instances (tests/data, 2 x 500): the Gram path (the
// equalities alone when cold, with the warm set when warm) and the deferred equality solve of a
// warm start that falls back give the general path's solution to 1e-9, cold and warm, each
// with a KKT certificate.
TEST(QpSolverTest, HierarchicalStageFastPathsMatchTheGeneralPathOnTheInstanceSets) {
  for (const char* set : {"nominal", "stress"}) {
    const std::string path =
        std::string(MMSIM_SOURCE_DIR) + "/tests/data/qp_" + set + "_500.txt";
    const std::vector<mm::testing::QpInstance> instances = mm::testing::ReadQpInstances(path);
    ASSERT_EQ(instances.size(), 500u) << path;
    for (bool warm : {false, true}) {
      QpSolver fast(mm::testing::kQpN, mm::testing::kQpMaxObs, mm::testing::kQpTaskDim);
      QpSolver plain(mm::testing::kQpN, mm::testing::kQpMaxObs, mm::testing::kQpTaskDim);
      QpSolverTester::UseGramPath(&plain, false);
      fast.mutable_settings().warm_start = warm;
      plain.mutable_settings().warm_start = warm;
      QpProblem p = mm::testing::MakeQpProblem();
      int active = 0;
      for (const auto& [begin, end] : mm::testing::Trajectories(instances)) {
        fast.ResetWarmStart();
        plain.ResetWarmStart();
        for (int i = begin; i < end; ++i) {
          mm::testing::BuildQp2(instances[i], instances[i].u1, &p);
          const QpSolution& a = fast.Solve(p);
          const QpSolution& b = plain.Solve(p);
          ASSERT_EQ(a.status, QpStatus::kOptimal) << set << " " << i;
          ExpectSameSolution(p, a, b, 1e-9,
                             std::string(set) + (warm ? " warm " : " cold ") + std::to_string(i));
          EXPECT_EQ(a.active_set, b.active_set) << set << " " << i;
          active += !a.active_set.empty();
        }
      }
      // Both paths are exercised: ticks with the equalities alone and ticks with bounds.
      EXPECT_GT(active, 50) << set;
      EXPECT_LT(active, 450) << set;
    }
  }
}

// H = 2 R diagonal, as in the hierarchical stage, on random problems with 1 to 6 equalities and
// the degenerate cases the Gram path must hand over to the general one: duplicate, nearly
// dependent, zero and inconsistent equality rows, and more equalities than the Gram path takes.
TEST(QpSolverTest, DiagonalHessianMatchesTheGeneralPathOnRandomAndDegenerateProblems) {
  Random rnd(20261216);
  QpSolver fast(kN, kMaxIn, kN + 1);
  QpSolver plain(kN, kMaxIn, kN + 1);
  QpSolverTester::UseGramPath(&plain, false);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int kind = trial % 8;
    const int num_eq = kind == 7 ? kN : rnd.Int(1, kMaxEq);
    QpProblem base = RandomProblem(rnd, rnd.Int(0, kMaxIn), std::min(num_eq, kMaxEq));
    QpProblem p(kN, kMaxIn, kN + 1);
    p.H.setZero();
    for (int i = 0; i < kN; ++i) p.H(i, i) = 2.0 * std::pow(10.0, rnd.Uniform(-2.0, 2.0));
    p.g = base.g;
    p.lb = base.lb;
    p.ub = base.ub;
    p.num_in = base.num_in;
    p.A_in = base.A_in;
    p.b_in = base.b_in;
    p.num_eq = std::min(num_eq, kMaxEq);
    p.A_eq.topRows(kMaxEq) = base.A_eq;
    p.b_eq.head(kMaxEq) = base.b_eq;
    const int last = p.num_eq - 1;
    switch (kind) {
      case 1:  // a duplicate row
        if (p.num_eq > 1) {
          p.A_eq.row(last) = p.A_eq.row(0);
          p.b_eq[last] = p.b_eq[0];
        }
        break;
      case 2:  // a nearly dependent row: a combination of two others, perturbed by 1e-2
               // (at 1e-4 to 1e-7 the general path itself misses the 1e-9 KKT or objective tolerance on
               // some: the multipliers are ill-conditioned)
        if (p.num_eq > 2) {
          p.A_eq.row(last) = p.A_eq.row(0) - 2.0 * p.A_eq.row(1);
          p.A_eq(last, rnd.Int(0, kN - 1)) += 1e-2;
          p.b_eq[last] = p.A_eq.row(last).dot(
              p.A_eq.topRows(2).colPivHouseholderQr().solve(p.b_eq.head(2)));
        }
        break;
      case 3:  // a zero row
        p.A_eq.row(last).setZero();
        p.b_eq[last] = 0.0;
        break;
      case 4:  // an inconsistent duplicate
        if (p.num_eq > 1) {
          p.A_eq.row(last) = p.A_eq.row(0);
          p.b_eq[last] = p.b_eq[0] + 1.0;
        }
        break;
      case 5:  // rows of very different sizes
        p.A_eq.row(0) *= 1e4;
        p.b_eq[0] *= 1e4;
        break;
      case 7:  // n equalities: the point is fixed
        for (int j = kMaxEq; j < kN; ++j) {
          p.A_eq.row(j) = rnd.Vector(kN).transpose();
          p.b_eq[j] = 0.0;
        }
        p.num_eq = kN;
        break;
      default:
        break;
    }
    for (bool warm : {false, true}) {
      fast.mutable_settings().warm_start = warm;
      plain.mutable_settings().warm_start = warm;
      const QpSolution& a = fast.Solve(p);
      const QpSolution& b = plain.Solve(p);
      const double tol = 1e-9;
      ExpectSameSolution(p, a, b, tol, "trial " + std::to_string(trial) + " kind " +
                                           std::to_string(kind) + (warm ? " warm" : " cold"));
      if (kind != 2 && kind != 4 && kind != 7) {
        EXPECT_EQ(a.status, QpStatus::kOptimal) << "trial " << trial;
      }
      optimal += a.status == QpStatus::kOptimal;
      infeasible += a.status == QpStatus::kInfeasible;
    }
  }
  std::printf("    %d optimal, %d infeasible of 8000\n", optimal, infeasible);
  EXPECT_GT(optimal, 5000);
  EXPECT_GT(infeasible, 1000);  // the inconsistent duplicates and most fixed points
}

// ---- no allocation in Solve --------------------------------------------------------------------

TEST(QpSolverTest, AllocationCounterWorks) {
  const long before = ::mm::test::AllocationCount();
  VectorXd v(100);  // Eigen: malloc
  std::vector<int>* w = new std::vector<int>(10);
  const long after = ::mm::test::AllocationCount();
  delete w;
  v.setZero();
  EXPECT_GE(after - before, 2);
}

TEST(QpSolverTest, SolveDoesNotAllocate) {
  Random rnd(13);
  std::vector<QpProblem> problems;
  for (int i = 0; i < 300; ++i)
    problems.push_back(RandomProblem(rnd, rnd.Int(0, kMaxIn), rnd.Int(0, kMaxEq)));
  for (int i = 0; i < 100; ++i) {  // diagonal H with equalities: the Gram path
    QpProblem p = RandomProblem(rnd, rnd.Int(0, kMaxIn), rnd.Int(1, kMaxEq));
    const VectorXd d = p.H.diagonal();
    p.H = d.asDiagonal();
    problems.push_back(p);
  }
  QpProblem bad = problems[0];
  bad.H(0, 0) = kNaN;
  problems.push_back(bad);
  QpProblem infeasible = PushedProblem(kN, kMaxIn, kMaxEq);
  infeasible.num_eq = 1;
  infeasible.A_eq.row(0).setOnes();
  infeasible.b_eq[0] = 100.0;
  problems.push_back(infeasible);
  QpSolver solver(kN, kMaxIn, kMaxEq);
  long allocations = 0;
  for (bool warm : {true, false}) {
    solver.mutable_settings().warm_start = warm;
    for (const QpProblem& p : problems) {
      const long before = ::mm::test::AllocationCount();
      const QpSolution& s = solver.Solve(p);
      allocations += ::mm::test::AllocationCount() - before;
      EXPECT_TRUE(s.x.allFinite());
    }
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace mm::control
