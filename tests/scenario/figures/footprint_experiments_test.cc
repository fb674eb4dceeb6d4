// The paper's slalom (Fig. 8) with the dampers (8) acting on the chassis instead of the
// paper's circle: scenarios/footprint/. The clearances are the sim's ground truth against the
// true chassis box. Each finding holds over an ensemble of five seeds (lidar noise and
// sensors) with two starts each, the file's and one moved by 1e-9 (another machine's rounding).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

constexpr double kSafety = 0.1;  // d_s, m

std::string FootprintScenario(const std::string& file) {
  return ::mm::test::SourceDir() + "/scenarios/footprint/" + file;
}

std::vector<EnsembleRun> TenRuns(const std::string& file) {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3, 4, 5};
  spec.starts = 2;
  spec.threads = 2;
  return RunEnsemble(FootprintScenario(file), {"outputs.timeseries=false"}, spec);
}

void PrintSpreads(const char* tag, const std::vector<EnsembleRun>& runs) {
  for (const char* key : {"rms_pos_err_mm", "final_pos_err_mm", "min_chassis_clearance_m",
                          "min_clearance_m", "base_dx_m", "fallback_ticks"}) {
    std::printf("[%s] %s\n", tag, FormatSpread(key, SpreadOf(runs, key)).c_str());
  }
}

// Safety holds in every run: the true chassis never nearer than d_s to a post, no NaN, no
// MuJoCo warning.
void ExpectChassisSafe(const std::vector<EnsembleRun>& runs) {
  for (const EnsembleRun& r : runs) {
    EXPECT_GE(Get(r.metrics, "min_chassis_clearance_m"), kSafety) << r.label;
    EXPECT_EQ(Get(r.metrics, "chassis_violation_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "mujoco_warnings"), 0.0) << r.label;
  }
}

// The circle cover turns the base through every gate of the paper's course, which the circle
// cannot pass (obstacle_experiments_test.cc). The EE lags its 15 s line while the base turns
// (0.25 rad/s at most), so the RMS error is far above the paper's 42.2 mm on hardware, whose
// base passed with the circle; the EE still ends on the line's end.
TEST(FootprintSlalom, TheCircleCoverTurnsThroughThePapersCourse) {
  const std::vector<EnsembleRun> runs = TenRuns("fig8_slalom_circles.yaml");
  PrintSpreads("slalom, circles", runs);
  std::printf("[slalom, circles] EE RMS position error of the paper, on hardware: 42.2 mm\n");
  ExpectChassisSafe(runs);
  auto completed = [](const EnsembleRun& r) { return Get(r.metrics, "final_pos_err_mm") < 100.0; };
  std::printf("[slalom, circles] completed in %.0f%% of the runs\n",
              100 * FractionOf(runs, completed));
  EXPECT_GE(FractionOf(runs, completed), 0.9);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "base_dx_m"), 3.0) << r.label;  // past the last post (x = 2 m)
  }
}

// The box is just as safe, but the one-tick-ahead QP turns it the wrong way at the first gate
// (scenarios/footprint/fig8_slalom_box.yaml says why) and it wedges there: printed, not
// claimed as a finding.
TEST(FootprintSlalom, TheBoxIsSafeOnThePapersCourse) {
  const std::vector<EnsembleRun> runs = TenRuns("fig8_slalom_box.yaml");
  PrintSpreads("slalom, box", runs);
  ExpectChassisSafe(runs);
}

}  // namespace
}  // namespace mm::scenario
