// The controller through sensor and actuation faults (scenarios/faults/): every file runs over
// an ensemble (three seeds, two starts each, the second moved by 1e-9 m / 1e-9 rad: another
// machine's rounding) beside its fault-free twin (the same file with faults=[]). Every run
// must hold the safety claims: no NaN, no command outside its bounds, the base circle never
// inside d_s, the contact force within 1.5 f_d + 10 N. Faults the watchdog can see (stale or
// jumping inputs) must be detected and the robot at rest within stated times, and after the
// fault's recovery time every run must track about as well as the fault-free ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::Has;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTick = 0.008;  // s
constexpr double kSafety = 0.1;  // d_s, m

struct FaultCase {
  const char* file;
  double detect_max_s;  // NaN: the controller cannot see this fault (it must ride it out)
  double safe_max_s;    // NaN: no stop expected
  double max_force_N;   // NaN: no contact force bound (no set-point)
  bool tracking;        // the post-fault EE error is compared with the twin's
};

// Stated times, from the watchdog's defaults (mm/control/watchdog.h) and the robot's limits:
// detection within the input's max age plus a tick or two; rest within that plus the longest
// braking, 0.5 m/s at 1 m/s^2 = 0.5 s, plus the command latency.
const FaultCase kCases[] = {
    // lidar: a blackout is a stale scan after 0.25 s; ghosts and an occluded sector are not
    // visible as faults: the memory must ride them out.
    {"lidar_blackout.yaml", 0.25 + 2 * kTick, 0.25 + 0.6, kNaN, true},
    {"lidar_ghosts.yaml", kNaN, kNaN, kNaN, true},
    {"lidar_occlusion.yaml", kNaN, kNaN, kNaN, true},
    // FT on Figs. 6, 7, 11. A spike is rejected at once (no stop); a freeze is seen after 5
    // identical samples at 100 Hz and the EE backs away (not a rest: safe_max is NaN).
    {"ft_spike.yaml", 2 * kTick, kNaN, 1.5 * 20.0 + 10.0, true},
    {"ft_freeze.yaml", 0.05 + 2 * kTick, kNaN, 1.5 * 10.0 + 10.0, true},
    {"ft_bias_drift.yaml", kNaN, kNaN, kNaN, false},
    // mocap, encoders, commands on the Table I Figure 8 (and the slalom for the latency).
    {"mocap_dropout.yaml", 0.05 + kTick, 0.05 + 0.6, kNaN, true},
    {"mocap_jump.yaml", kTick, 0.6, kNaN, true},
    {"encoder_freeze.yaml", 0.2 + 2 * kTick, 0.2 + 0.6, kNaN, true},
    {"command_drop.yaml", kNaN, kNaN, kNaN, true},
    {"latency_jitter.yaml", kNaN, kNaN, kNaN, true},
    // The same on the wide-gates slalom, where a wrong pose or a late stop meets the posts.
    {"mocap_dropout_slalom.yaml", 0.05 + kTick, 0.05 + 0.6, kNaN, true},
    {"mocap_jump_slalom.yaml", kTick, 0.6, kNaN, true},
    {"encoder_freeze_slalom.yaml", 0.2 + 2 * kTick, 0.2 + 0.6, kNaN, true},
    {"command_drop_slalom.yaml", kNaN, kNaN, kNaN, true},
};

std::string FaultScenario(const std::string& name) {
  return ::mm::test::SourceDir() + "/scenarios/faults/" + name;
}

EnsembleSpec SixRuns() {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3};
  spec.starts = 2;
  spec.threads = 2;
  return spec;
}

class FaultExperiments : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultExperiments, TheControllerStaysSafeDetectsStopsAndRecovers) {
  const FaultCase& c = GetParam();
  const std::vector<EnsembleRun> runs = RunEnsemble(FaultScenario(c.file), {}, SixRuns());
  const std::vector<EnsembleRun> twins =
      RunEnsemble(FaultScenario(c.file), {"faults=[]"}, SixRuns());
  ASSERT_EQ(runs.size(), 6u);
  const Spread twin_rms = SpreadOf(twins, "rms_pos_err_mm");
  for (const char* key :
       {"fault_detect_s", "fault_safe_s", "fault_resume_s", "min_clearance_m", "fault_max_force_N",
        "fault_max_command_ratio", "post_fault_pos_rms_mm"}) {
    std::printf("[%s] %s\n", c.file, FormatSpread(key, SpreadOf(runs, key)).c_str());
  }
  std::printf("[%s] fault-free %s\n", c.file, FormatSpread("rms_pos_err_mm", twin_rms).c_str());
  if (Has(twins.front().metrics, "min_clearance_m")) {
    std::printf("[%s] fault-free %s\n", c.file,
                FormatSpread("min_clearance_m", SpreadOf(twins, "min_clearance_m")).c_str());
  }
  // Recovery: the error after the recovery time is that of a fault-free run, with room for
  // the lag still being made up (1.5x + 10 mm).
  const double recovered_mm = 1.5 * twin_rms.mean + 10.0;
  for (const EnsembleRun& r : runs) {
    const Metrics& m = r.metrics;
    EXPECT_EQ(Get(m, "fault_nan_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(m, "mujoco_warnings"), 0.0) << r.label;
    EXPECT_LE(Get(m, "fault_max_command_ratio"), 1.0 + 1e-12) << r.label;
    if (Has(m, "min_clearance_m")) {
      EXPECT_GE(Get(m, "min_clearance_m"), kSafety) << r.label;
      EXPECT_EQ(Get(m, "clearance_violation_ticks"), 0.0) << r.label;
    }
    if (!std::isnan(c.max_force_N))
      EXPECT_LE(Get(m, "fault_max_force_N"), c.max_force_N) << r.label;
    if (!std::isnan(c.detect_max_s)) {
      EXPECT_LE(Get(m, "fault_detect_s"), c.detect_max_s) << r.label;
      EXPECT_LE(Get(m, "fault_resume_s"), 2 * kTick) << r.label << ": resumes once fresh";
    }
    if (!std::isnan(c.safe_max_s)) EXPECT_LE(Get(m, "fault_safe_s"), c.safe_max_s) << r.label;
    if (c.tracking) EXPECT_LE(Get(m, "post_fault_pos_rms_mm"), recovered_mm) << r.label;
  }
}

// The pushing run through a drifting FT bias: the drift (12 N along the push by its end) is
// not observable in contact; what must hold is that the push still gets the barrel as near
// its goal as the fault-free pushes do (an ensemble median, pushing is chaotic).
TEST(FaultExperimentsPush, ABiasDriftStillPushesTheBarrelToItsGoal) {
  const std::string file = FaultScenario("ft_bias_drift.yaml");
  const Spread faulted = SpreadOf(RunEnsemble(file, {}, SixRuns()), "barrel_min_goal_dist_m");
  const Spread free =
      SpreadOf(RunEnsemble(file, {"faults=[]"}, SixRuns()), "barrel_min_goal_dist_m");
  std::printf("[push, bias drift] %s\n[push, fault-free] %s\n",
              FormatSpread("barrel_min_goal_dist_m", faulted).c_str(),
              FormatSpread("barrel_min_goal_dist_m", free).c_str());
  ASSERT_EQ(faulted.n, 6);
  EXPECT_LE(faulted.median, free.median + 0.1);
}

INSTANTIATE_TEST_SUITE_P(EveryFault, FaultExperiments, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<FaultCase>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace mm::scenario
