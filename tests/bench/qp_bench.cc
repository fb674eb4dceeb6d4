// QpSolver on the recorded controller instances (shared/qp_instances, 2 x 2000 instances).
//
// What is timed: QpSolver::Solve only, one call at a time, on problems built before the timed
// region (H, g, bounds, rows; QP2's right-hand side A u1 uses the reference u1). Each
// benchmark iteration is one pass over the whole set in file order; each Solve is timed with
// steady_clock and the clock's own cost (the median of an empty timed region, measured at
// start-up) is subtracted, so the counters are per solve:
//   median_us   median over all timed solves (the figure to compare with the README)
//   p90_us, p99_us, max_us  the tail
//   raw_median_us  the median without the clock-cost correction
//   failures    solves not kOptimal or off the reference by more than 1e-8 (must be 0)
//   mean_iters  mean QpSolution::iterations (working-set changes)
// The benchmark's own Time column is one whole pass, clock reads included.
// Cold: settings.warm_start = false. Warm: the solver keeps its active set across the
// consecutive ticks of a trajectory and is reset (untimed) at each trajectory's start.
// Both reuse the Cholesky factor when H equals the previous tick's (QP2's H = 2 I), as the
// controller's stage-2 solver would.
//
// Instances: $MMSIM_QP_INSTANCES, else MMSIM_SOURCE_DIR "/../shared/qp_instances"; if neither
// holds the files, the 500-instance subsets in tests/data (announced on stderr).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "common/qp_instances.h"
#include "mm/control/qp.h"

namespace {

using mm::control::QpProblem;
using mm::control::QpSolver;
using mm::control::QpStatus;
using mm::testing::QpInstance;
using Clock = std::chrono::steady_clock;

constexpr double kMatchTol = 1e-8;
constexpr int kPasses = 25;  // passes over the set per benchmark (50,000 timed solves)

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

std::string InstancePath(const std::string& set) {
  const char* env = std::getenv("MMSIM_QP_INSTANCES");
  if (env != nullptr && *env != '\0' && Exists(std::string(env) + "/" + set + ".txt"))
    return std::string(env) + "/" + set + ".txt";
  const std::string shared =
      std::string(MMSIM_SOURCE_DIR) + "/../shared/qp_instances/" + set + ".txt";
  if (Exists(shared)) return shared;
  const std::string subset = std::string(MMSIM_SOURCE_DIR) + "/tests/data/qp_" + set + "_500.txt";
  std::fprintf(stderr, "qp_bench: full instance set '%s' not found; using the subset %s\n",
               set.c_str(), subset.c_str());
  return subset;
}

struct Case {
  std::vector<QpInstance> instances;
  std::vector<QpProblem> qp1, qp2;
  std::vector<bool> first_of_trajectory;
};

const Case& GetCase(const std::string& set) {
  static std::map<std::string, Case> cache;
  auto it = cache.find(set);
  if (it != cache.end()) return it->second;
  Case c;
  const std::string path = InstancePath(set);
  c.instances = mm::testing::ReadQpInstances(path);
  std::fprintf(stderr, "qp_bench: %zu instances from %s\n", c.instances.size(), path.c_str());
  c.first_of_trajectory.assign(c.instances.size(), false);
  for (const auto& [begin, end] : mm::testing::Trajectories(c.instances)) {
    (void)end;
    c.first_of_trajectory[begin] = true;
  }
  for (const QpInstance& inst : c.instances) {
    c.qp1.push_back(mm::testing::MakeQpProblem());
    mm::testing::BuildQp1(inst, &c.qp1.back());
    c.qp2.push_back(mm::testing::MakeQpProblem());
    mm::testing::BuildQp2(inst, inst.u1, &c.qp2.back());
  }
  return cache.emplace(set, std::move(c)).first->second;
}

double ClockOverheadNs() {
  static const double overhead = [] {
    std::vector<double> t(20001);
    for (double& v : t) {
      const auto t0 = Clock::now();
      benchmark::ClobberMemory();
      const auto t1 = Clock::now();
      v = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    return t[t.size() / 2];
  }();
  return overhead;
}

double Quantile(std::vector<double>* v, double q) {
  const size_t k = std::min(v->size() - 1, static_cast<size_t>(q * v->size()));
  std::nth_element(v->begin(), v->begin() + k, v->end());
  return (*v)[k];
}

void BM_Qp(benchmark::State& state, const char* set, int stage, bool warm) {
  const Case& c = GetCase(set);
  const std::vector<QpProblem>& problems = stage == 1 ? c.qp1 : c.qp2;
  const int num_eq = stage == 1 ? 0 : mm::testing::kQpTaskDim;
  QpSolver solver(mm::testing::kQpN, mm::testing::kQpMaxObs, num_eq);
  solver.mutable_settings().warm_start = warm;
  const double overhead = ClockOverheadNs();
  std::vector<double> times;
  times.reserve(static_cast<size_t>(kPasses) * problems.size());
  long failures = 0, iterations = 0, solves = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < problems.size(); ++i) {
      if (c.first_of_trajectory[i]) solver.ResetWarmStart();
      const auto t0 = Clock::now();
      const auto& s = solver.Solve(problems[i]);
      benchmark::DoNotOptimize(&s);
      benchmark::ClobberMemory();
      const auto t1 = Clock::now();
      times.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      const auto& ref = stage == 1 ? c.instances[i].u1 : c.instances[i].u2;
      if (s.status != QpStatus::kOptimal || !((s.x - ref).lpNorm<Eigen::Infinity>() <= kMatchTol))
        ++failures;
      iterations += s.iterations;
      ++solves;
    }
  }
  std::vector<double> corrected(times);
  for (double& t : corrected) t -= overhead;
  state.counters["median_us"] = Quantile(&corrected, 0.5) * 1e-3;
  state.counters["p90_us"] = Quantile(&corrected, 0.9) * 1e-3;
  state.counters["p99_us"] = Quantile(&corrected, 0.99) * 1e-3;
  state.counters["max_us"] = *std::max_element(corrected.begin(), corrected.end()) * 1e-3;
  state.counters["raw_median_us"] = Quantile(&times, 0.5) * 1e-3;
  state.counters["clock_us"] = overhead * 1e-3;
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["mean_iters"] = static_cast<double>(iterations) / std::max(solves, 1L);
  state.counters["solves"] = static_cast<double>(solves);
}

#define MMSIM_QP_BENCH(name, set, stage, warm)     \
  BENCHMARK_CAPTURE(BM_Qp, name, set, stage, warm) \
      ->Iterations(kPasses)                        \
      ->Unit(benchmark::kMicrosecond)

MMSIM_QP_BENCH(Qp1_nominal_cold, "nominal", 1, false);
MMSIM_QP_BENCH(Qp1_nominal_warm, "nominal", 1, true);
MMSIM_QP_BENCH(Qp2_nominal_cold, "nominal", 2, false);
MMSIM_QP_BENCH(Qp2_nominal_warm, "nominal", 2, true);
MMSIM_QP_BENCH(Qp1_stress_cold, "stress", 1, false);
MMSIM_QP_BENCH(Qp1_stress_warm, "stress", 1, true);
MMSIM_QP_BENCH(Qp2_stress_cold, "stress", 2, false);
MMSIM_QP_BENCH(Qp2_stress_warm, "stress", 2, true);

}  // namespace
