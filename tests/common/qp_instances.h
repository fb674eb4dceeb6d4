// Reader for the QP instance files of shared/qp_instances (format in its README) and the
// builders of the two QPs the controller solves on them. Header-only: used by
// tests/control/qp_instances_test.cc and tests/bench/qp_bench.cc.
#pragma once

#include <Eigen/Core>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mm/control/qp.h"

namespace mm::testing {

inline constexpr int kQpN = 9;        // joint velocities
inline constexpr int kQpTaskDim = 6;  // twist rows of A
inline constexpr int kQpMaxObs = 8;   // obstacle half-planes per instance (README: 0-8)

struct QpInstance {
  int traj = 0;
  int step = 0;
  int line = 0;  // line of the "instance" record, for messages
  Eigen::Matrix<double, kQpTaskDim, kQpN, Eigen::RowMajor> A;
  Eigen::Matrix<double, kQpTaskDim, 1> b, Qd;
  Eigen::Matrix<double, kQpN, 1> lb, ub, g2, u1, u2;
  std::vector<Eigen::Vector3d> obs;  // nx, ny, c: nx u[0] + ny u[1] <= c
};

namespace internal {

[[noreturn]] inline void Fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

// Parses "KEY v1 ... vN" into out; every number must parse completely and be finite.
inline void ParseRecord(const std::string& path, int line_no, const std::string& line,
                        const char* key, int count, double* out) {
  std::istringstream in(line);
  std::string word;
  in >> word;
  if (word != key)
    Fail(path, line_no, std::string("expected record '") + key + "', found '" + word + "'");
  for (int i = 0; i < count; ++i) {
    std::string tok;
    if (!(in >> tok))
      Fail(path, line_no,
           std::string("record '") + key + "' needs " + std::to_string(count) + " numbers, found " +
               std::to_string(i));
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
      Fail(path, line_no, std::string("record '") + key + "': '" + tok + "' is not a number");
    out[i] = v;
  }
  std::string extra;
  if (in >> extra)
    Fail(path, line_no,
         std::string("record '") + key + "' has more than " + std::to_string(count) + " numbers");
}

}  // namespace internal

/// Reads every instance of a file; throws std::runtime_error naming file and line on any
/// malformed record. Lines starting with '#' and blank lines are skipped.
inline std::vector<QpInstance> ReadQpInstances(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open QP instance file");
  std::vector<QpInstance> out;
  std::string line;
  int line_no = 0;
  // Next non-comment line, or an error mentioning what was expected.
  auto next = [&](const char* expected) -> const std::string& {
    while (std::getline(file, line)) {
      ++line_no;
      if (!line.empty() && line[0] != '#') return line;
    }
    internal::Fail(path, line_no,
                   std::string("unexpected end of file, expected '") + expected + "'");
  };
  auto parse = [&](const char* key, int count, double* values) {
    next(key);  // reads the line and advances line_no before it is used in a message
    internal::ParseRecord(path, line_no, line, key, count, values);
  };
  for (;;) {
    bool found = false;
    while (std::getline(file, line)) {
      ++line_no;
      if (!line.empty() && line[0] != '#') {
        found = true;
        break;
      }
    }
    if (!found) break;
    QpInstance inst;
    inst.line = line_no;
    double head[3];
    internal::ParseRecord(path, line_no, line, "instance", 3, head);
    inst.traj = static_cast<int>(head[0]);
    inst.step = static_cast<int>(head[1]);
    const int nobs = static_cast<int>(head[2]);
    if (head[2] != nobs || nobs < 0 || nobs > kQpMaxObs)
      internal::Fail(
          path, line_no,
          "instance: obstacle count must be an integer in [0, " + std::to_string(kQpMaxObs) + "]");
    parse("A", kQpTaskDim * kQpN, inst.A.data());
    parse("b", kQpTaskDim, inst.b.data());
    parse("Qd", kQpTaskDim, inst.Qd.data());
    parse("lb", kQpN, inst.lb.data());
    parse("ub", kQpN, inst.ub.data());
    for (int k = 0; k < nobs; ++k) {
      Eigen::Vector3d o;
      parse("obs", 3, o.data());
      inst.obs.push_back(o);
    }
    parse("g2", kQpN, inst.g2.data());
    parse("u1", kQpN, inst.u1.data());
    parse("u2", kQpN, inst.u2.data());
    out.push_back(std::move(inst));
  }
  if (out.empty()) throw std::runtime_error(path + ": no instances");
  return out;
}

/// A QpProblem sized for both stages: 9 variables, 8 obstacle rows, 6 equality rows.
inline control::QpProblem MakeQpProblem() {
  return control::QpProblem(kQpN, kQpMaxObs, kQpTaskDim);
}

inline void FillObstacleRows(const QpInstance& inst, control::QpProblem* p) {
  p->lb = inst.lb;
  p->ub = inst.ub;
  p->num_in = static_cast<int>(inst.obs.size());
  for (int k = 0; k < p->num_in; ++k) {
    p->A_in.row(k).setZero();
    p->A_in(k, 0) = inst.obs[k][0];
    p->A_in(k, 1) = inst.obs[k][1];
    p->b_in[k] = inst.obs[k][2];
  }
}

/// QP1: H = 2 (A'QA + I), g = -2 A'Q b, bounds and obstacle rows.
inline void BuildQp1(const QpInstance& inst, control::QpProblem* p) {
  const Eigen::Matrix<double, kQpTaskDim, kQpN> QA = inst.Qd.asDiagonal() * inst.A;
  // lazyProduct: a coefficient-wise product for this small size (and no GEMM kernel, whose
  // AVX-512 path trips a false -Wmaybe-uninitialized in g++ 12).
  p->H = 2.0 * (inst.A.transpose().lazyProduct(QA) + Eigen::Matrix<double, kQpN, kQpN>::Identity());
  p->g = -2.0 * (QA.transpose() * inst.b);
  FillObstacleRows(inst, p);
  p->num_eq = 0;
}

/// QP2: minimise u'u - g2'u (H = 2 I, g = -g2) subject to A u = A u1, bounds and rows.
inline void BuildQp2(const QpInstance& inst, const Eigen::Matrix<double, kQpN, 1>& u1,
                     control::QpProblem* p) {
  p->H = 2.0 * Eigen::Matrix<double, kQpN, kQpN>::Identity();
  p->g = -inst.g2;
  FillObstacleRows(inst, p);
  p->num_eq = kQpTaskDim;
  p->A_eq.topRows(kQpTaskDim) = inst.A;
  // Plain loops: g++ 12 reports false -Warray-bounds on Eigen's AVX-512 kernel for this product.
  for (int r = 0; r < kQpTaskDim; ++r) {
    double v = 0.0;
    for (int c = 0; c < kQpN; ++c) v += inst.A(r, c) * u1[c];
    p->b_eq[r] = v;
  }
}

/// Index ranges [begin, end) of consecutive ticks of one trajectory, in file order.
inline std::vector<std::pair<int, int>> Trajectories(const std::vector<QpInstance>& set) {
  std::vector<std::pair<int, int>> out;
  int begin = 0;
  for (int i = 1; i <= static_cast<int>(set.size()); ++i) {
    if (i == static_cast<int>(set.size()) || set[i].traj != set[begin].traj ||
        set[i].step != set[i - 1].step + 1) {
      out.emplace_back(begin, i);
      begin = i;
    }
  }
  return out;
}

}  // namespace mm::testing
