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
//   kkt_max     the worst scaled KKT residual (stationarity, primal and dual feasibility,
//               complementarity, each relative to its own scale), over the first pass
// The benchmark's own Time column is one whole pass, clock reads included.
// Cold: settings.warm_start = false. Warm: the solver keeps its active set across the
// consecutive ticks of a trajectory and is reset (untimed) at each trajectory's start.
// Both reuse the Cholesky factor when H equals the previous tick's (QP2's H = 2 I), as the
// controller's stage-2 solver would.
//
// Instances: $MMSIM_QP_INSTANCES, else MMSIM_SOURCE_DIR "/../shared/qp_instances"; if neither
// holds the files, the 500-instance subsets in tests/data (announced on stderr).
//
// At the end, the warm solves' figures are printed in the units of the reference table in
// tests/bench/README.md (median / p99 us, failures, worst KKT residual), next to the reference
// solvers' rows and the targets scaled by this machine's QP1 (ratios are what carry over
// between machines). With --benchmark_repetitions, each figure is the median over repetitions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/qp_instances.h"
#include "common/qp_kkt.h"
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

// Per benchmark name, each repetition's counters, for the closing table.
struct Figures {
  std::vector<double> median_us, p99_us, failures, kkt_max;
};
std::map<std::string, Figures>& Collected() {
  static std::map<std::string, Figures> figures;
  return figures;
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
  double kkt_max = 0.0;
  bool first_pass = true;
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
      if (first_pass) {
        state.PauseTiming();
        kkt_max = std::max(kkt_max, mm::testing::CheckKkt(problems[i], s).Worst());
        state.ResumeTiming();
      }
    }
    first_pass = false;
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
  state.counters["kkt_max"] = kkt_max;
  Figures& f = Collected()[std::string(stage == 1 ? "Qp1_" : "Qp2_") + set +
                           (warm ? "_warm" : "_cold")];
  f.median_us.push_back(state.counters["median_us"]);
  f.p99_us.push_back(state.counters["p99_us"]);
  f.failures.push_back(static_cast<double>(failures));
  f.kkt_max.push_back(kkt_max);
}

double MedianOf(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// The reference rows (tests/bench/README.md): median / p99 us on a 2-vCPU Intel Xeon, Debian 12,
// g++ 12 -O3 -march=native -mno-avx512f, interleaved in one process, 40 rounds of both sets.
void PrintComparison() {
  const auto& figures = Collected();
  auto find = [&](const std::string& key) -> const Figures* {
    for (const auto& [name, f] : figures)
      if (name.find(key) != std::string::npos) return &f;
    return nullptr;
  };
  const char* keys[4] = {"Qp1_nominal_warm", "Qp2_nominal_warm", "Qp1_stress_warm",
                         "Qp2_stress_warm"};
  const Figures* f[4];
  for (int k = 0; k < 4; ++k) {
    f[k] = find(keys[k]);
    if (f[k] == nullptr) return;  // filtered out: no table
  }
  std::printf("\nWarm solves, median / p99 us (the units of tests/bench/README.md):\n");
  std::printf("| solver | nominal QP1 | nominal QP2 | stress QP1 | stress QP2 |\n");
  std::printf("|---|---|---|---|---|\n");
  std::printf("| ours, this machine |");
  for (int k = 0; k < 4; ++k)
    std::printf(" %.2f / %.2f |", MedianOf(f[k]->median_us), MedianOf(f[k]->p99_us));
  std::printf("\n| ours without the stage-2 fast paths, reference Xeon | 0.68 / 1.9 | 1.33 / 3.0 | 0.89 / 2.3 | 1.61 / 3.3 |\n");
  std::printf("| DAQP, reference Xeon | 0.78 / 2.6 | 1.00 / 2.2 | 1.05 / 3.0 | 1.14 / 2.8 |\n");
  std::printf("| eiquadprog, reference Xeon | 0.92 / 3.1 | 2.01 / 6.3 | 1.04 / 3.7 | 2.14 / 7.1 |\n");
  std::printf("| qpOASES, reference Xeon | 3.13 / 31 | 5.67 / 56 | 3.39 / 32 | 5.93 / 62 |\n");
  std::printf("failures (must be 0):");
  for (int k = 0; k < 4; ++k) std::printf(" %s %.0f", keys[k], MedianOf(f[k]->failures));
  std::printf("\nworst scaled KKT residual:");
  for (int k = 0; k < 4; ++k) std::printf(" %s %.1e", keys[k], MedianOf(f[k]->kkt_max));
  // Absolute times differ between machines; the targets (QP2 no slower than DAQP's, as ratios
  // to our QP1 nominal on the reference Xeon, 0.68 us) carry over.
  const double qp1 = MedianOf(f[0]->median_us);
  const double qp2n = MedianOf(f[1]->median_us), qp2s = MedianOf(f[3]->median_us);
  std::printf("\nQP2 / our QP1 nominal: nominal %.2f (target <= %.2f, DAQP's 1.00 / 0.68), "
              "stress %.2f (target <= %.2f, DAQP's 1.14 / 0.68)\n",
              qp2n / qp1, 1.00 / 0.68, qp2s / qp1, 1.14 / 0.68);
  std::printf("so on this machine: QP2 nominal %.2f us (target %.2f), stress %.2f us (target "
              "%.2f)\n",
              qp2n, qp1 * 1.00 / 0.68, qp2s, qp1 * 1.14 / 0.68);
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

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  PrintComparison();
  benchmark::Shutdown();
  return 0;
}
