// The generated MJCF of ur10_ridgeback runs the paper's Table I like the curated model: every
// trajectory's position and orientation RMS and maximum errors within 5 % of the curated
// model's (the kinematics agree to 1e-15; masses and inertias are the URDF's in both).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/robot/robot_file.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;

TEST(RobotTable1, GeneratedUr10MatchesTheCuratedModelWithin5Percent) {
  const fs::path mjcf = test::CleanTempPath("mm_robot_", "ur10_generated.xml");
  std::ofstream(mjcf) << GeneratedMjcf(LoadRobot("ur10_ridgeback"));
  std::vector<Scenario> runs;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(test::PaperScenario("table1"))) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 13u);
  for (const std::string& name : names) {
    const std::string file = test::PaperScenario("table1/" + name);
    runs.push_back(LoadScenarioFile(file));
    runs.push_back(LoadScenarioFile(file, {"sim.model_path=" + mjcf.string()}));
  }
  const std::vector<Metrics> m = RunAllMetrics(runs, 2);
  fs::remove(mjcf);
  double worst = 0.0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    for (const char* key :
         {"rms_pos_err_mm", "max_pos_err_mm", "rms_ori_err_rad", "max_ori_err_rad"}) {
      const double curated = test::Get(m[2 * i], key), generated = test::Get(m[2 * i + 1], key);
      EXPECT_NEAR(generated, curated, 0.05 * curated) << key;
      worst = std::max(worst, std::abs(generated - curated) / curated);
    }
    EXPECT_EQ(test::Get(m[2 * i + 1], "qp_failures"), 0.0);
  }
  std::printf("worst relative difference of a Table I error: %.3g\n", worst);
}

}  // namespace
}  // namespace mm::scenario
