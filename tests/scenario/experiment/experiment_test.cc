#include "mm/scenario/experiment/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/files.h"
#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

const char* kFigure8 = R"(
controller: {Q: 100}
task:
  trajectory: {type: figure8}
)";

std::vector<std::string> FilesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Experiment, DrivenTickByTickItGivesWhatRunScenarioGives) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  Experiment experiment(scenario, "");
  EXPECT_EQ(experiment.num_ticks(), 125);
  EXPECT_DOUBLE_EQ(experiment.dt(), 0.008);
  while (!experiment.done()) experiment.Tick();
  EXPECT_EQ(experiment.tick(), 125);
  const RunSummary manual = experiment.Finish();
  const RunSummary run = RunScenario(scenario, {});
  EXPECT_EQ(manual.metrics, run.metrics);
  EXPECT_EQ(manual.ticks, 125);
  EXPECT_DOUBLE_EQ(manual.sim_time_s, 1.0);
  EXPECT_EQ(manual.name, scenario.name);
}

// last_record() is the row timeseries.csv gets: the tick's time and the command it applied.
TEST(Experiment, LastRecordIsTheTicksRow) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=0.08"});
  Experiment experiment(scenario, "");
  while (!experiment.done()) {
    const long k = experiment.tick();
    experiment.Tick();
    const TickRecord& row = experiment.last_record();
    EXPECT_DOUBLE_EQ(row.t, k * experiment.dt());
    ASSERT_NE(row.output, nullptr);
    EXPECT_TRUE(row.output->u.allFinite());
  }
}

TEST(Experiment, FilesAppearOnlyAtFinishAndAnUnfinishedRunLeavesNone) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  const fs::path dir = ::mm::test::CleanTempPath("mmsim_experiment_test_", "files");
  {
    Experiment experiment(scenario, dir.string());
    for (int k = 0; k < 10; ++k) experiment.Tick();
    EXPECT_EQ(FilesIn(dir), (std::vector<std::string>{"timeseries.csv.tmp", "timing.csv.tmp"}));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  Experiment experiment(scenario, dir.string());
  while (!experiment.done()) experiment.Tick();
  const RunSummary summary = experiment.Finish();
  EXPECT_EQ(summary.out_dir, dir.string());
  EXPECT_EQ(FilesIn(dir),
            (std::vector<std::string>{"metrics.csv", "timeseries.csv", "timing.csv"}));
  const std::string csv = ::mm::test::ReadFile(dir / "timeseries.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 126);
  fs::remove_all(dir);
}

TEST(Experiment, FinishedEarlyItSummarisesTheTicksTaken) {
  const Scenario scenario = LoadScenarioString(kFigure8, "fig8.yaml", {"duration_s=1"});
  Experiment experiment(scenario, "");
  for (int k = 0; k < 50; ++k) experiment.Tick();
  const RunSummary summary = experiment.Finish();
  EXPECT_EQ(summary.ticks, 50);
  EXPECT_DOUBLE_EQ(summary.sim_time_s, 0.4);
  EXPECT_EQ(::mm::test::Get(summary.metrics, "ticks"), 50.0);
}

// Each part of the scene brings its metrics, in a fixed order: tracking first, the health of
// the run last.
TEST(Experiment, MetricsFollowThePartsOfTheScenarioInAFixedOrder) {
  const Scenario scenario = LoadScenarioFile(
      ::mm::test::PaperScenario("fig9_admittance_slalom.yaml"), {"duration_s=0.2"});
  Experiment experiment(scenario, "");
  while (!experiment.done()) experiment.Tick();
  const Metrics m = experiment.Finish().metrics;
  std::vector<std::string> names;
  for (const auto& kv : m) names.push_back(kv.first);
  auto at = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return it - names.begin();
  };
  EXPECT_EQ(at("rms_pos_err_mm"), 0);
  EXPECT_LT(at("ticks"), at("min_clearance_m"));
  EXPECT_LT(at("min_chassis_clearance_m"), at("lidar_scans"));
  EXPECT_LT(at("mean_obstacles_seen"), at("final_pos_err_mm"));
  EXPECT_LT(at("base_dx_m"), at("mean_human_force_N"));
  EXPECT_EQ(at("non_finite_ticks"), static_cast<long>(names.size()) - 2);
  EXPECT_EQ(names.back(), "mujoco_warnings");
  EXPECT_FALSE(::mm::test::Has(m, "arrival_s"));        // no barrel
  EXPECT_FALSE(::mm::test::Has(m, "rms_force_err_N"));  // no table
}

// Every fault type at once on the wide-gates slalom, over [0.5, 1.5) s.
const char* kEveryFault =
    "faults=["
    "{type: lidar_blackout, t_s: 0.5, duration_s: 1}, "
    "{type: lidar_ghosts, t_s: 0.5, duration_s: 1}, "
    "{type: lidar_occlusion, t_s: 0.5, duration_s: 1}, "
    "{type: ft_spike, t_s: 0.5, duration_s: 1, spike_every_s: 0.1}, "
    "{type: ft_freeze, t_s: 0.5, duration_s: 1}, "
    "{type: ft_bias_drift, t_s: 0.5, duration_s: 1}, "
    "{type: mocap_dropout, t_s: 0.5, duration_s: 1}, "
    "{type: mocap_jump, t_s: 0.5, duration_s: 1}, "
    "{type: encoder_freeze, t_s: 0.5, duration_s: 1}, "
    "{type: command_drop, t_s: 0.5, duration_s: 1}, "
    "{type: latency_jitter, t_s: 0.5, duration_s: 1}]";

Scenario WithEveryFault(const std::string& duration) {
  return LoadScenarioFile(::mm::test::PaperScenario("fig8_slalom_wide_gates.yaml"),
                          {duration, kEveryFault});
}

TEST(Experiment, FaultActiveColumnAndFaultMetrics) {
  const fs::path dir = ::mm::test::CleanTempPath("mmsim_experiment_test_", "faults");
  Experiment experiment(WithEveryFault("duration_s=2"), dir.string());
  while (!experiment.done()) experiment.Tick();
  const Metrics m = experiment.Finish().metrics;
  EXPECT_TRUE(::mm::test::Has(m, "fault_detect_s"));
  EXPECT_EQ(::mm::test::Get(m, "fault_nan_ticks"), 0.0);
  EXPECT_LE(::mm::test::Get(m, "fault_max_command_ratio"), 1.0 + 1e-9);
  const std::string csv = ::mm::test::ReadFile(dir / "timeseries.csv");
  const std::vector<std::string> lines = ::mm::test::SplitLines(csv);
  ASSERT_EQ(lines.size(), 251u);
  std::vector<std::string> header;
  std::stringstream h(lines[0]);
  for (std::string name; std::getline(h, name, ',');) header.push_back(name);
  const auto column = std::find(header.begin(), header.end(), "fault_active") - header.begin();
  ASSERT_LT(column, static_cast<long>(header.size()));
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream row(lines[k]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    const double t = std::stod(cells[0]);
    const bool active = t >= 0.5 - 1e-9 && t < 1.5 - 1e-9;
    EXPECT_EQ(cells[column], active ? "2047" : "0") << "t = " << t;
  }
  fs::remove_all(dir);
}

TEST(Experiment, TicksWithFaultsDoNotAllocate) {
  Experiment experiment(WithEveryFault("duration_s=2"), "");
  for (int k = 0; k < 10; ++k) experiment.Tick();
  const long before = ::mm::test::AllocationCount();
  while (!experiment.done()) experiment.Tick();
  EXPECT_EQ(::mm::test::AllocationCount() - before, 0);
}

// Faults that change nothing (no command lost, the nominal one-tick delay) leave the run as it
// is without them.
TEST(Experiment, IdleFaultsChangeNothing) {
  const std::string file = ::mm::test::PaperScenario("fig8_slalom_wide_gates.yaml");
  const Scenario plain = LoadScenarioFile(file, {"duration_s=2"});
  const Scenario idle = LoadScenarioFile(
      file, {"duration_s=2",
             "faults=[{type: command_drop, t_s: 0.5, duration_s: 1, probability: 0}, "
             "{type: latency_jitter, t_s: 0.5, duration_s: 1, max_ticks: 1}]"});
  const Metrics a = RunScenario(plain, {}).metrics;
  const Metrics b = RunScenario(idle, {}).metrics;
  for (const auto& [name, value] : a) {
    EXPECT_EQ(::mm::test::Get(b, name), value) << name;
  }
}

}  // namespace
}  // namespace mm::scenario
