// Whole-run speed: simulated seconds per wall second of a pose-tracking scenario without
// outputs or rendering (target: >= 100x real time on one core), and the wall time of the full
// Table I + II suite (19 scenarios x 3 seeds, run one after another on one core).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

std::string PaperDir() {
  const char* env = std::getenv("MMSIM_SOURCE_DIR");
  return std::string(env ? env : MMSIM_SOURCE_DIR) + "/scenarios/paper/";
}

void BM_Figure8FullPoseRun(benchmark::State& state) {
  const Scenario scenario = LoadScenarioFile(PaperDir() + "table1/figure8_pose.yaml");
  double sim_s = 0.0;
  for (auto _ : state) sim_s += RunScenario(scenario, {}).sim_time_s;
  state.counters["x_real_time"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  // The reference figure (tests/bench/README.md), from a 2-vCPU Xeon (Debian 12, g++ 12), at the
  // 2 ms step it had then.
  state.SetLabel("reference: 160-200x real time, target 2x");
}
BENCHMARK(BM_Figure8FullPoseRun)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_PaperTablesSuite(benchmark::State& state) {
  const char* files[] = {
      "table1/line_position",    "table1/line_pose",        "table1/sine_position",
      "table1/sine_pose",        "table1/figure8_position", "table1/figure8_pose",
      "table1/square_position",  "table1/square_pose",      "table1/ellipse_position",
      "table1/ellipse_pose",     "table1/spiral_position",  "table1/spiral_pose",
      "table1/rotate_pose",      "table2/figure8_arm_only", "table2/ellipse_arm_only",
      "table2/line_base_only",   "table2/sine_base_only",   "table2/square_base_only",
      "table2/ellipse_base_only"};
  long runs = 0;
  for (auto _ : state) {
    for (const char* file : files) {
      for (int seed = 1; seed <= 3; ++seed) {
        const Scenario s =
            LoadScenarioFile(PaperDir() + file + ".yaml", {"seed=" + std::to_string(seed)});
        benchmark::DoNotOptimize(RunScenario(s, {}).ticks);
        ++runs;
      }
    }
  }
  state.counters["runs"] = static_cast<double>(runs) / state.iterations();
}
BENCHMARK(BM_PaperTablesSuite)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace mm::scenario
