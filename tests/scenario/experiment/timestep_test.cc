// The free-motion scenarios of Tables I and II step the physics at 4 ms (2 steps per tick)
// instead of 2 ms: held here to be as accurate. Each is run at its 4 ms, at 2 ms and at 1 ms
// (seed 1): the 4 ms metrics must stay within 1 % of the 2 ms ones. Measured: at most 0.33 %
// (sine, base only), where 1 ms itself moves them by up to 0.67 % (square, base only), so the
// 2 ms result is no nearer the converged one than 4 ms is to it. A real discretisation error
// shows as more: before the servo's anti-windup bound was fixed, the slaloms moved by 9 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/metrics_lookup.h"
#include "common/paper_table_files.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::SourceDir;

class FreeMotionTimestep : public ::testing::TestWithParam<std::string> {};

TEST_P(FreeMotionTimestep, FourMillisecondsTracksAsTwoDo) {
  const std::string file = SourceDir() + "/scenarios/paper/" + GetParam() + ".yaml";
  auto run = [&](const char* timestep) {
    std::vector<std::string> overrides = {"seed=1"};
    if (timestep != nullptr) overrides.push_back(std::string("sim.timestep_s=") + timestep);
    const Scenario s = LoadScenarioFile(file, overrides);
    return std::make_pair(s.sim.timestep_s, RunScenario(s, {}).metrics);
  };
  const auto [h4, m4] = run(nullptr);  // the file's own step
  ASSERT_EQ(h4, 0.004) << GetParam() << " ships with the 4 ms step";
  const auto m2 = run("0.002").second;
  const auto m1 = run("0.001").second;
  for (const char* key : {"rms_pos_err_mm", "rms_ori_err_rad", "mean_effort"}) {
    const double v2 = Get(m2, key);
    const double d4 = (Get(m4, key) - v2) / v2, d1 = (Get(m1, key) - v2) / v2;
    std::printf("%s %s: 4 ms %+.3f %%, 1 ms %+.3f %% from 2 ms\n", GetParam().c_str(), key,
                100 * d4, 100 * d1);
    EXPECT_LE(std::abs(d4), 0.01) << GetParam() << " " << key;
  }
  EXPECT_EQ(Get(m4, "qp_failures"), 0.0);
  EXPECT_EQ(Get(m4, "mujoco_warnings"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Tables, FreeMotionTimestep, ::mm::test::PaperTableFiles(),
                         ::mm::test::PaperTableTestName);

}  // namespace
}  // namespace mm::scenario
