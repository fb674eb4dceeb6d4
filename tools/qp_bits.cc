// Dumps every bit of QpSolver's answers on the instance sets of shared/qp_instances, so that
// two builds of the solver can be compared exactly (cmp on the two dumps): status,
// iterations, x, the multipliers and the objective of QP1 and QP2 on every instance, cold and
// warm, at n = 9 (the fixed-size path) and with one extra free variable (n = 10, the
// any-size path). Uses only the public API, so it compiles against any revision's header.
//
//   g++ -O2 -std=c++17 -I<tree>/include -I<tree>/tests -isystem /usr/include/eigen3 \
//       -DEIGEN_MAX_ALIGN_BYTES=32 -DEIGEN_MAX_STATIC_ALIGN_BYTES=32 -march=native -mno-avx512f \
//       tools/qp_bits.cc <build>/libmm_control.a -lurdfdom_model -o qp_bits
//   ./qp_bits /work/shared/qp_instances > bits.bin
#include <cstdio>
#include <string>
#include <vector>

#include "common/qp_instances.h"
#include "mm/control/qp.h"

namespace {

using mm::control::QpProblem;
using mm::control::QpSolution;
using mm::control::QpSolver;

void Write(const void* data, size_t bytes) { std::fwrite(data, 1, bytes, stdout); }

void Dump(const QpSolution& s, long* count) {
  const int status = static_cast<int>(s.status);
  Write(&status, sizeof status);
  Write(&s.iterations, sizeof s.iterations);
  Write(s.x.data(), sizeof(double) * s.x.size());
  Write(s.y_bounds.data(), sizeof(double) * s.y_bounds.size());
  Write(s.y_in.data(), sizeof(double) * s.y_in.size());
  Write(s.y_eq.data(), sizeof(double) * s.y_eq.size());
  Write(&s.objective, sizeof s.objective);
  for (int a : s.active_set) Write(&a, sizeof a);
  ++*count;
}

// The instance's problem with `extra` more variables, each free with H = 2, g = 0.
void Widen(const QpProblem& p, int extra, QpProblem* out) {
  const int n = p.n();
  out->H.setZero();
  out->H.topLeftCorner(n, n) = p.H;
  for (int i = n; i < n + extra; ++i) out->H(i, i) = 2.0;
  out->g.setZero();
  out->g.head(n) = p.g;
  out->lb.head(n) = p.lb;
  out->ub.head(n) = p.ub;
  out->A_in.setZero();
  out->A_in.leftCols(n) = p.A_in.topRows(p.A_in.rows());
  out->b_in.head(p.b_in.size()) = p.b_in;
  out->A_eq.setZero();
  out->A_eq.leftCols(n) = p.A_eq;
  out->b_eq.head(p.b_eq.size()) = p.b_eq;
  out->num_in = p.num_in;
  out->num_eq = p.num_eq;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s QP_INSTANCE_DIR > dump\n", argv[0]);
    return 2;
  }
  long count = 0;
  for (const char* set : {"nominal", "stress"}) {
    const auto instances = mm::testing::ReadQpInstances(std::string(argv[1]) + "/" + set + ".txt");
    for (int extra : {0, 1}) {
      const int n = mm::testing::kQpN + extra;
      for (bool warm : {false, true}) {
        QpSolver s1(n, mm::testing::kQpMaxObs, 0), s2(n, mm::testing::kQpMaxObs,
                                                     mm::testing::kQpTaskDim);
        s1.mutable_settings().warm_start = warm;
        s2.mutable_settings().warm_start = warm;
        QpProblem p = mm::testing::MakeQpProblem();
        QpProblem wide(n, mm::testing::kQpMaxObs, mm::testing::kQpTaskDim);
        for (const auto& [begin, end] : mm::testing::Trajectories(instances)) {
          s1.ResetWarmStart();
          s2.ResetWarmStart();
          for (int i = begin; i < end; ++i) {
            mm::testing::BuildQp1(instances[i], &p);
            Widen(p, extra, &wide);
            const QpSolution& a = s1.Solve(extra ? wide : p);
            Dump(a, &count);
            // QP2 on this build's own QP1 answer (as the controller does) and on the reference.
            const Eigen::Matrix<double, mm::testing::kQpN, 1> u1 = a.x.head(mm::testing::kQpN);
            for (const auto* ref : {&u1, &instances[i].u1}) {
              mm::testing::BuildQp2(instances[i], *ref, &p);
              Widen(p, extra, &wide);
              Dump(s2.Solve(extra ? wide : p), &count);
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "%ld solutions dumped\n", count);
  return 0;
}
