#include "mm/scenario/experiment/runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include "common/allocation_counter.h"
#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::ReadFile;

namespace fs = std::filesystem;

const char* kFigure8 = R"(
controller: {Q: 100}
task:
  trajectory: {type: figure8}
)";

fs::path TempDir(const std::string& name) {
  return ::mm::test::CleanTempPath("mmsim_runner_test_", name);
}

TEST(Runner, WritesTheOutputsAndNoTemporaryFiles) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  const fs::path dir = TempDir("outputs");
  const RunSummary summary = RunScenario(scenario, {dir.string(), {}});
  EXPECT_EQ(summary.ticks, 125);
  EXPECT_DOUBLE_EQ(summary.sim_time_s, 1.0);
  EXPECT_EQ(summary.qp_failures, 0);
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "metrics.csv"));
  EXPECT_TRUE(fs::exists(dir / "timing.csv"));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
  // Header + one row per tick.
  const std::string csv = ReadFile(dir / "timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 126);
  EXPECT_EQ(csv.rfind("t_s,q_base_x_m,", 0), 0u);
  fs::remove_all(dir);
}

TEST(Runner, SameScenarioAndSeedGiveByteIdenticalCsvs) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=2"});
  const fs::path a = TempDir("det_a"), b = TempDir("det_b");
  RunScenario(scenario, {a.string(), {}});
  RunScenario(scenario, {b.string(), {}});
  EXPECT_EQ(ReadFile(a / "timeseries.csv"), ReadFile(b / "timeseries.csv"));
  EXPECT_EQ(ReadFile(a / "metrics.csv"), ReadFile(b / "metrics.csv"));
  // And the seed matters: the mocap noise differs.
  const Scenario other = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=2", "seed=2"});
  const fs::path c = TempDir("det_c");
  RunScenario(other, {c.string(), {}});
  EXPECT_NE(ReadFile(a / "timeseries.csv"), ReadFile(c / "timeseries.csv"));
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(Runner, NoiseOffTracksBetterThanNoiseOn) {
  const Scenario noisy = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=5"});
  const Scenario clean =
      LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=5", "noise.enabled=false"});
  const double e_noisy = Get(RunScenario(noisy, {}).metrics, "rms_pos_err_mm");
  const double e_clean = Get(RunScenario(clean, {}).metrics, "rms_pos_err_mm");
  EXPECT_LT(e_clean, e_noisy);
}

TEST(Runner, TheLoopAllocatesNothingAfterStartUp) {
  // Same set-up, different lengths: any allocation per tick would show as a difference. The
  // CSV writers flush a preallocated buffer, so outputs are on.
  const fs::path dir = TempDir("alloc");
  auto count = [&](const char* duration) {
    const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {duration});
    const long before = ::mm::test::AllocationCount();
    RunScenario(scenario, {dir.string(), {}});
    return ::mm::test::AllocationCount() - before;
  };
  count("duration_s=1");  // warm-up: first-use statics, the output folder
  const long short_run = count("duration_s=1");
  const long long_run = count("duration_s=4");
  EXPECT_EQ(long_run, short_run);
  fs::remove_all(dir);
}

// An observer sees every tick and cannot change the run.
class CountingObserver : public RunObserver {
 public:
  void OnStart(const Scenario&, const sim::World&) override { ++starts; }
  void OnTick(const TickView& view) override {
    ++ticks;
    sum_z += view.world->TrueEePose().p.z() + view.output->u.norm() + view.reference->pose.p.x();
  }
  void OnFinish() override { ++finishes; }
  int starts = 0, ticks = 0, finishes = 0;
  double sum_z = 0.0;
};

TEST(Runner, ObserversSeeEveryTickAndChangeNothing) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  const fs::path a = TempDir("obs_a"), b = TempDir("obs_b");
  CountingObserver observer;
  RunOptions with_observer{a.string(), {}};
  with_observer.observer = &observer;
  RunScenario(scenario, with_observer);
  RunScenario(scenario, {b.string(), {}});
  EXPECT_EQ(observer.starts, 1);
  EXPECT_EQ(observer.ticks, 125);
  EXPECT_EQ(observer.finishes, 1);
  EXPECT_EQ(ReadFile(a / "timeseries.csv"), ReadFile(b / "timeseries.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Runner, ReportsProgressUpToTheEnd) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  int calls = 0;
  double last = -1.0;
  RunScenario(scenario, {"", [&](double t, double duration) {
                           ++calls;
                           EXPECT_GE(t, last);
                           EXPECT_DOUBLE_EQ(duration, 1.0);
                           last = t;
                         }});
  EXPECT_GE(calls, 10);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST(Runner, AnUnstableSimulationStopsTheRunWithAClearError) {
  // Passes the loader's ranges but makes the servo's implicit damping overflow.
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml",
                                               {"duration_s=0.5", "sim.servo_damping_ratio=1e308"});
  try {
    RunScenario(scenario, {});
    ADD_FAILURE() << "the run went on";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the simulation became unstable at t = 0.008 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(Runner, AModelMuJoCoRefusesIsTheScenariosError) {
  const Scenario scenario = LoadScenarioString(
      kFigure8, "fig8.yaml",
      {"duration_s=0.1", "environment.barrel.enabled=true", "environment.barrel.radius_m=1e-12"});
  try {
    RunScenario(scenario, {});
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "fig8.yaml");
    EXPECT_NE(std::string(e.what()).find("the MuJoCo model of this scenario did not load"),
              std::string::npos)
        << e.what();
  }
}

// RunOptions::stop: read at the end of every tick; the run throws RunInterrupted there and
// its temporary files are gone.
TEST(Runner, StopsAtTheEndOfTheTickWhenAsked) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=10"});
  const fs::path dir = TempDir("stop");
  std::atomic<bool> stop{false};
  RunOptions options{dir.string(), {}};
  options.stop = &stop;
  // Set from inside the run (as a signal handler would): progress comes every 13 ticks
  // (0.104 s), the first at t >= 0.5 s is at t = 0.52 s, and that tick ends at 0.528 s.
  options.progress = [&](double t, double) {
    if (t >= 0.5) stop = true;
  };
  try {
    RunScenario(scenario, options);
    FAIL() << "the run went on to its end";
  } catch (const RunInterrupted& e) {
    EXPECT_EQ(e.scenario(), scenario.name);
    EXPECT_NEAR(e.t_s(), 0.528, 1e-9);
    EXPECT_EQ(e.duration_s(), 10.0);
    EXPECT_STREQ(e.what(), (scenario.name + ": interrupted at t = 0.528 s of 10 s").c_str());
  }
  ASSERT_TRUE(fs::exists(dir));
  EXPECT_TRUE(fs::is_empty(dir));  // no timeseries.csv(.tmp), timing.csv(.tmp), metrics.csv
  fs::remove_all(dir);
}

TEST(Runner, AStopFlagSetBeforeTheRunStopsAfterOneTick) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=10"});
  std::atomic<bool> stop{true};
  RunOptions options;
  options.stop = &stop;
  try {
    RunScenario(scenario, options);
    FAIL() << "the run went on to its end";
  } catch (const RunInterrupted& e) {
    EXPECT_NEAR(e.t_s(), 0.008, 1e-12);
  }
}

}  // namespace
}  // namespace mm::scenario
