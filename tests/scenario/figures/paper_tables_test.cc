// Regression on the experiments of Tables I and II (Sections IV-B, IV-C): every scenario in
// scenarios/paper/table{1,2} is run for three noise seeds, as the paper averages three runs,
// and held to the recorded values in golden/paper_tables.csv and to the paper's findings.
//
// Tolerances. The simulation is deterministic: the same binary gives the same numbers to the
// last bit, so the tolerances only absorb what a different compiler, flag set or standard
// library may change (floating-point contraction, and std::normal_distribution, whose
// algorithm is library-specific and so changes the noise realisation). The measured spread of
// one run's metrics across seeds is at most 1.5 % (position), 0.2 % (orientation with
// orientation tracking; 0.03 % without) and 0.03 % (effort), so a three-seed mean moves by
// less than that: we allow 5 %, 5 % and 1 %. A real change to the controller or the simulated
// robot (gains, latency, limits, noise levels) moves them by more: one more tick of latency
// roughly doubles the position errors.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "common/metrics_lookup.h"
#include "common/paper_table_files.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::SourceDir;

struct TableMetrics {
  double rms_pos_err_mm = 0.0, rms_ori_err_rad = 0.0, mean_effort = 0.0;
};

// The mean over seeds 1, 2, 3 of one scenario file, e.g. "table1/line_pose".
TableMetrics RunThreeSeeds(const std::string& file) {
  TableMetrics mean;
  for (int seed = 1; seed <= 3; ++seed) {
    const Scenario scenario = LoadScenarioFile(SourceDir() + "/scenarios/paper/" + file + ".yaml",
                                               {"seed=" + std::to_string(seed)});
    const RunSummary summary = RunScenario(scenario, {});
    EXPECT_EQ(summary.qp_failures, 0) << file << " seed " << seed;
    EXPECT_EQ(Get(summary.metrics, "mujoco_warnings"), 0.0) << file << " seed " << seed;
    mean.rms_pos_err_mm += Get(summary.metrics, "rms_pos_err_mm") / 3;
    mean.rms_ori_err_rad += Get(summary.metrics, "rms_ori_err_rad") / 3;
    mean.mean_effort += Get(summary.metrics, "mean_effort") / 3;
  }
  return mean;
}

std::map<std::string, TableMetrics> ReadGolden() {
  std::ifstream in(SourceDir() + "/tests/scenario/golden/paper_tables.csv");
  EXPECT_TRUE(in) << "golden/paper_tables.csv missing";
  std::map<std::string, TableMetrics> golden;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string name, a, b, c;
    std::getline(row, name, ',');
    std::getline(row, a, ',');
    std::getline(row, b, ',');
    std::getline(row, c, ',');
    golden[name] = {std::stod(a), std::stod(b), std::stod(c)};
  }
  return golden;
}

// ---- recorded values --------------------------------------------------------------------

class GoldenMetrics : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenMetrics, MatchTheRecordedValues) {
  const std::string file = GetParam();
  const std::string name = file.substr(file.find('/') + 1);
  const auto golden = ReadGolden();
  ASSERT_TRUE(golden.count(name)) << name << " not in golden/paper_tables.csv";
  const TableMetrics want = golden.at(name);
  const TableMetrics got = RunThreeSeeds(file);
  EXPECT_NEAR(got.rms_pos_err_mm, want.rms_pos_err_mm, 0.05 * want.rms_pos_err_mm) << name;
  EXPECT_NEAR(got.rms_ori_err_rad, want.rms_ori_err_rad, 0.05 * want.rms_ori_err_rad) << name;
  EXPECT_NEAR(got.mean_effort, want.mean_effort, 0.01 * want.mean_effort) << name;
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, GoldenMetrics, ::mm::test::PaperTableFiles(),
                         ::mm::test::PaperTableTestName);

// ---- the paper's findings -----------------------------------------------------------------

// Table I, per trajectory. Position errors at or below the paper's hardware values (1.8-5.6
// mm): the simulated robot has the real one's latency, limits and sensor noise, but none of
// its calibration errors or flexibility. Orientation tracking cuts the orientation error by
// "about two orders of magnitude"; we require at least 10x.
struct Table1Row {
  const char* trajectory;
  double paper_pos_only_mm, paper_full_pose_mm;
};

class PaperTable1 : public ::testing::TestWithParam<Table1Row> {};

TEST_P(PaperTable1, FullPoseCutsOrientationErrorTenfoldAndPositionErrorsBeatHardware) {
  const Table1Row row = GetParam();
  const std::string t = row.trajectory;
  const TableMetrics pose = RunThreeSeeds("table1/" + t + "_pose");
  EXPECT_LE(pose.rms_pos_err_mm, row.paper_full_pose_mm);
  if (row.paper_pos_only_mm > 0) {  // Rotate only moves with orientation tracking
    const TableMetrics position = RunThreeSeeds("table1/" + t + "_position");
    EXPECT_LE(position.rms_pos_err_mm, row.paper_pos_only_mm);
    EXPECT_GE(position.rms_ori_err_rad, 10.0 * pose.rms_ori_err_rad);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Trajectories, PaperTable1,
    ::testing::Values(Table1Row{"line", 1.91, 1.84}, Table1Row{"sine", 5.58, 5.60},
                      Table1Row{"figure8", 3.76, 4.51}, Table1Row{"square", 4.81, 5.24},
                      Table1Row{"ellipse", 3.07, 3.07}, Table1Row{"spiral", 4.59, 5.56},
                      Table1Row{"rotate", 0.0, 3.27}),
    [](const ::testing::TestParamInfo<Table1Row>& info) {
      return std::string(info.param.trajectory);
    });

// Table II: "For all trajectories, the control effort is increased when only one subsystem is
// used", and most with the arm alone.
struct Table2Row {
  const char* trajectory;
  bool arm_only, base_only;
};

class PaperTable2 : public ::testing::TestWithParam<Table2Row> {};

TEST_P(PaperTable2, CombinedEffortIsBelowEitherSubsystemAlone) {
  const Table2Row row = GetParam();
  const std::string t = row.trajectory;
  const double combined = RunThreeSeeds("table1/" + t + "_position").mean_effort;
  double arm = 0.0, base = 0.0;
  if (row.arm_only) {
    arm = RunThreeSeeds("table2/" + t + "_arm_only").mean_effort;
    EXPECT_LT(combined, arm);
  }
  if (row.base_only) {
    base = RunThreeSeeds("table2/" + t + "_base_only").mean_effort;
    EXPECT_LT(combined, base);
  }
  if (row.arm_only && row.base_only) {
    EXPECT_GT(arm, base);
  }
}

INSTANTIATE_TEST_SUITE_P(Trajectories, PaperTable2,
                         ::testing::Values(Table2Row{"line", false, true},
                                           Table2Row{"sine", false, true},
                                           Table2Row{"figure8", true, false},
                                           Table2Row{"square", false, true},
                                           Table2Row{"ellipse", true, true}),
                         [](const ::testing::TestParamInfo<Table2Row>& info) {
                           return std::string(info.param.trajectory);
                         });

}  // namespace
}  // namespace mm::scenario
