// The output estimate against what real runs write: an upper bound, and not a loose one.
#include "mm/scenario/output/output_estimate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/output/csv.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

std::string Paper(const std::string& file) {
  return ::mm::test::SourceDir() + "/scenarios/paper/" + file;
}

// The bound must hold for any values, and for the paper's runs be within this factor of the
// bytes written: 1.5 is about what the per-column worst cases cost (a real value may take 16
// chars, "-1.23456789e-100"; the paper's runs average 11-12; measured 1.29-1.37x), and is tight
// enough that a refusal ("need 9 GB, 8 GB free") is a false alarm by at most that factor.
constexpr double kMaxOverestimate = 1.5;

class OutputEstimateTest : public ::testing::TestWithParam<const char*> {};

TEST_P(OutputEstimateTest, BoundsWhatAShortRunWrites) {
  const Scenario s = LoadScenarioFile(Paper(GetParam()), {"duration_s=3"});
  const fs::path dir =
      ::mm::test::CleanTempPath("mmsim_estimate_", fs::path(GetParam()).stem().string());
  RunScenario(s, {dir.string(), {}});
  const OutputEstimate e = EstimateOutputBytes(s);
  EXPECT_EQ(e.timeseries_rows, 375u);
  const double timeseries = static_cast<double>(fs::file_size(dir / "timeseries.csv"));
  const double timing = static_cast<double>(fs::file_size(dir / "timing.csv"));
  const double metrics = static_cast<double>(fs::file_size(dir / "metrics.csv"));
  const double yaml = static_cast<double>(ToYaml(s).size());
  RecordProperty("timeseries_estimate_over_actual", std::to_string(e.timeseries_csv / timeseries));
  EXPECT_GE(e.timeseries_csv, timeseries);
  EXPECT_LE(e.timeseries_csv, kMaxOverestimate * timeseries);
  EXPECT_GE(e.timing_csv, timing);
  // Solve times print in 3-6 chars of the 16 allowed, so timing.csv is bounded loosely (2.4x
  // measured); it is 1/20 of the timeseries' bytes, so the total stays within the factor.
  EXPECT_LE(e.timing_csv, 3.0 * timing);
  EXPECT_GE(e.metrics_csv, metrics);
  EXPECT_EQ(e.scenario_yaml, yaml);
  const double total = timeseries + timing + metrics + yaml;
  EXPECT_GE(e.Total(), total);
  EXPECT_LE(e.Total(), kMaxOverestimate * total + 8192);  // + the fixed metrics allowance
  std::printf("%s: estimate %llu B, written %.0f B (timeseries %.3fx)\n", GetParam(),
              static_cast<unsigned long long>(e.Total()), total, e.timeseries_csv / timeseries);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, OutputEstimateTest,
                         ::testing::Values("fig8_slalom.yaml", "fig6_force_regulation.yaml",
                                           "fig9_admittance_slalom.yaml", "fig11_pushing.yaml",
                                           "table1/figure8_pose.yaml"));

TEST(OutputEstimate, GrowsWithTheRowsWritten) {
  const Scenario s = LoadScenarioFile(Paper("fig8_slalom.yaml"), {"duration_s=50000"});
  const OutputEstimate e = EstimateOutputBytes(s);
  EXPECT_EQ(e.timeseries_rows, 6250000u);
  // 6.25 M rows of 56 columns, at most 714 bytes each: 4.46 GB (3.35 GB written, 1.33x).
  EXPECT_GT(e.timeseries_csv, 4e9);
  EXPECT_LT(e.timeseries_csv, 5e9);
  const OutputEstimate every10 = EstimateOutputBytes(LoadScenarioFile(
      Paper("fig8_slalom.yaml"), {"duration_s=50000", "outputs.timeseries_every=10"}));
  EXPECT_EQ(every10.timeseries_rows, 625000u);
  EXPECT_NEAR(static_cast<double>(every10.timeseries_csv), e.timeseries_csv / 10.0, 1000.0);
  const OutputEstimate none = EstimateOutputBytes(LoadScenarioFile(
      Paper("fig8_slalom.yaml"), {"duration_s=50000", "outputs.timeseries=false"}));
  EXPECT_EQ(none.timeseries_csv, 0u);
  EXPECT_EQ(none.timing_csv, 0u);
  EXPECT_LT(none.Total(), 100000u);
}

// outputs.states: states.bin is counted, and its bound holds: exactly the bytes written for a
// run without lidar (no variable parts), above them for the slalom's obstacles and returns.
// The lidar's part is the worst any scene can give (every 4th beam returning, the obstacle
// memory full: 1179 doubles a tick against the 144 of the slalom's first 2 s), so it is loose
// there, but it is a disk-space check, and states.bin is off by default.
TEST(OutputEstimate, CountsTheStatesRecord) {
  for (const char* file : {"table1/figure8_pose.yaml", "fig8_slalom.yaml"}) {
    SCOPED_TRACE(file);
    const Scenario s = LoadScenarioFile(Paper(file), {"duration_s=2", "outputs.states=true"});
    const fs::path dir = ::mm::test::CleanTempPath("mmsim_estimate_states_",
                                                   fs::path(file).stem().string());
    RunScenario(s, {dir.string(), {}});
    const OutputEstimate e = EstimateOutputBytes(s);
    const auto written = fs::file_size(dir / "states.bin");
    if (std::string(file) == "fig8_slalom.yaml") {
      EXPECT_GE(e.states_bin, written);
      EXPECT_LE(e.states_bin, 10 * written);
    } else {
      EXPECT_EQ(e.states_bin, written);
    }
    EXPECT_EQ(e.Total(), e.scenario_yaml + e.timeseries_csv + e.timing_csv + e.metrics_csv +
                             e.states_bin);
    std::uintmax_t all = 0;
    for (const auto& f : fs::directory_iterator(dir)) all += f.file_size();
    EXPECT_GE(e.Total(), all);
    const OutputEstimate off = EstimateOutputBytes(LoadScenarioFile(Paper(file), {"duration_s=2"}));
    EXPECT_EQ(off.states_bin, 0u);
    fs::remove_all(dir);
  }
}

TEST(OutputEstimate, FormatsBytesInDecimalUnits) {
  EXPECT_EQ(FormatBytes(0), "0 B");
  EXPECT_EQ(FormatBytes(999), "999 B");
  EXPECT_EQ(FormatBytes(1000), "1.00 kB");
  EXPECT_EQ(FormatBytes(12345678), "12.3 MB");
  EXPECT_EQ(FormatBytes(12300000000ull), "12.3 GB");
  EXPECT_EQ(FormatBytes(80100000000ull), "80.1 GB");
  EXPECT_EQ(FormatBytes(999400000000ull), "999 GB");
  EXPECT_EQ(FormatBytes(3200000000000ull), "3.20 TB");
}

}  // namespace
}  // namespace mm::scenario
