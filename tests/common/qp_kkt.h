// The KKT certificate of a QP solution (mm/control/qp.h's sign convention), each residual
// scaled by the size of the terms it is made of: asserted by tests/control/qp_test.cc, reported
// by tests/bench/qp_bench.cc.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mm/control/qp.h"

namespace mm::testing {

struct Kkt {
  double stationarity = 0.0;  // each residual divided by its own scale
  double primal = 0.0;
  double dual = 0.0;
  double complementarity = 0.0;
  double active_set = 0.0;  // multipliers of constraints not listed as active
  double Worst() const {
    return std::max({stationarity, primal, dual, complementarity, active_set});
  }
};

inline Kkt CheckKkt(const control::QpProblem& p, const control::QpSolution& s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = p.n();
  Kkt k;
  const Eigen::VectorXd& x = s.x;
  const double xn = x.lpNorm<Eigen::Infinity>();
  // Stationarity: H x + g + y_b + A_in' y_in + A_eq' y_eq = 0, relative to the largest term.
  Eigen::VectorXd r = p.H * x + p.g + s.y_bounds;
  Eigen::VectorXd scale = (p.H.cwiseAbs() * x.cwiseAbs()) + p.g.cwiseAbs() + s.y_bounds.cwiseAbs();
  for (int j = 0; j < p.num_in; ++j) {
    r += p.A_in.row(j).transpose() * s.y_in[j];
    scale += p.A_in.row(j).transpose().cwiseAbs() * std::abs(s.y_in[j]);
  }
  for (int j = 0; j < p.num_eq; ++j) {
    r += p.A_eq.row(j).transpose() * s.y_eq[j];
    scale += p.A_eq.row(j).transpose().cwiseAbs() * std::abs(s.y_eq[j]);
  }
  for (int i = 0; i < n; ++i)
    k.stationarity = std::max(k.stationarity, std::abs(r[i]) / (1.0 + scale[i]));

  // Primal feasibility, each slack relative to 1 + |b| + |a|.|x| (its rounding scale).
  auto primal = [&](double violation, double size) {
    k.primal = std::max(k.primal, std::max(violation, 0.0) / (1.0 + size));
  };
  for (int i = 0; i < n; ++i) {
    if (p.lb[i] > -kInf) primal(p.lb[i] - x[i], std::abs(p.lb[i]) + std::abs(x[i]));
    if (p.ub[i] < kInf) primal(x[i] - p.ub[i], std::abs(p.ub[i]) + std::abs(x[i]));
  }
  for (int j = 0; j < p.num_in; ++j) {
    const double ax = p.A_in.row(j).dot(x);
    primal(ax - p.b_in[j], std::abs(p.b_in[j]) + p.A_in.row(j).cwiseAbs().dot(x.cwiseAbs()));
  }
  for (int j = 0; j < p.num_eq; ++j) {
    const double ax = p.A_eq.row(j).dot(x);
    primal(std::abs(ax - p.b_eq[j]),
           std::abs(p.b_eq[j]) + p.A_eq.row(j).cwiseAbs().dot(x.cwiseAbs()));
  }

  // Dual feasibility and complementarity: y_in >= 0; y_b > 0 only on ub, < 0 only on lb.
  // Complementarity |y| * slack relative to (1 + |y|) (1 + slack scale).
  const double ymax =
      std::max({s.y_bounds.lpNorm<Eigen::Infinity>(),
                p.num_in > 0 ? s.y_in.head(p.num_in).lpNorm<Eigen::Infinity>() : 0.0, 1.0});
  auto comp = [&](double y, double slack, double size) {
    k.complementarity =
        std::max(k.complementarity, std::abs(y * slack) / ((1.0 + std::abs(y)) * (1.0 + size)));
  };
  std::vector<bool> listed(n + p.num_in, false);
  for (int c : s.active_set) {
    if (c < 0 || c >= n + p.num_in) {
      k.active_set = 1.0;
      continue;
    }
    listed[c] = true;
  }
  for (int i = 0; i < n; ++i) {
    const double y = s.y_bounds[i];
    if (y > 0.0) {
      if (p.ub[i] == kInf)
        k.dual = std::max(k.dual, y / ymax);
      else
        comp(y, p.ub[i] - x[i], std::abs(p.ub[i]) + xn);
    } else if (y < 0.0) {
      if (p.lb[i] == -kInf)
        k.dual = std::max(k.dual, -y / ymax);
      else
        comp(y, x[i] - p.lb[i], std::abs(p.lb[i]) + xn);
    }
    if (!listed[i]) k.active_set = std::max(k.active_set, std::abs(y) / ymax);
  }
  for (int j = 0; j < p.num_in; ++j) {
    const double y = s.y_in[j];
    k.dual = std::max(k.dual, -y / ymax);
    comp(y, p.b_in[j] - p.A_in.row(j).dot(x),
         std::abs(p.b_in[j]) + p.A_in.row(j).cwiseAbs().dot(x.cwiseAbs()));
    if (!listed[n + j]) k.active_set = std::max(k.active_set, std::abs(y) / ymax);
  }
  return k;
}

}  // namespace mm::testing
