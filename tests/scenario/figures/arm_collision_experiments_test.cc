// Arm and tool collision avoidance over an ensemble: scenarios/footprint/
// arm_tall_post.yaml, where the EE line passes so close to a tall post that the forearm would
// hit it. Five noise seeds with two starts each (the file's, and one moved by 1e-9 per
// coordinate), as in obstacle_experiments_test.cc. Contact and clearance are MuJoCo's ground
// truth (contact_metrics.h), not what the controller believed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"
#include "mm/scenario/experiment/runner.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::SourceDir;

std::vector<EnsembleRun> TenRuns(const std::vector<std::string>& overrides = {}) {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3, 4, 5};
  spec.starts = 2;
  spec.threads = 2;
  return RunEnsemble(SourceDir() + "/scenarios/footprint/arm_tall_post.yaml", overrides, spec);
}

void Print(const char* tag, const std::vector<EnsembleRun>& runs) {
  for (const char* key : {"contacts_with_obstacles", "obstacle_contact_ticks",
                          "min_arm_clearance_m", "min_clearance_m", "min_chassis_clearance_m",
                          "rms_pos_err_mm", "max_pos_err_mm", "final_ee_x_m"}) {
    std::printf("[%s] %s\n", tag, FormatSpread(key, SpreadOf(runs, key)).c_str());
  }
}

// With the arm's dampers the arm and base shift away from the post: no run touches it, every
// link keeps clear of it, the base circle keeps its d_s, and the EE still reaches the end of its
// line (3.49 m). Measured: min arm clearance 0.080 m (seed 1), above the arm's d_s = 0.05 m.
TEST(ArmAvoidance, TheArmPassesTheTallPostClear) {
  const std::vector<EnsembleRun> runs = TenRuns();
  Print("arm avoidance on", runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_EQ(Get(r.metrics, "contacts_with_obstacles"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "min_arm_clearance_m"), 0.03) << r.label;
    EXPECT_GE(Get(r.metrics, "min_clearance_m"), 0.1 - 0.005) << r.label;  // the base's d_s
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "final_ee_x_m"), 3.4) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "mujoco_warnings"), 0.0) << r.label;
  }
}

// The circle-only controller (the paper's: base dampers only) drives the forearm into the post:
// measured on seed 1, 9 contacts over 122 ticks and a -2.7 mm clearance. A contact is chaotic,
// so it is claimed as a share of the ensemble.
TEST(ArmAvoidance, TheCircleOnlyControllerHitsThePost) {
  const std::vector<EnsembleRun> runs = TenRuns({"controller.arm_avoidance.enabled=false"});
  Print("arm avoidance off", runs);
  auto hit = [](const EnsembleRun& r) {
    return Get(r.metrics, "contacts_with_obstacles") > 0.0 &&
           Get(r.metrics, "min_arm_clearance_m") < 0.0;
  };
  std::printf("[arm avoidance off] the arm hit the post in %.0f%% of the runs\n",
              100 * FractionOf(runs, hit));
  EXPECT_GE(FractionOf(runs, hit), 0.9);
  for (const EnsembleRun& r : runs) {
    EXPECT_LT(Get(r.metrics, "min_arm_clearance_m"), 0.01) << r.label;     // never clear by much
    EXPECT_GE(Get(r.metrics, "min_clearance_m"), 0.1 - 0.005) << r.label;  // the base is fine
  }
}

// The arm's dampers, the solids refreshed each tick and the ground-truth probe allocate nothing
// in the loop: a run's allocations do not grow with its length (with posts and the lidar, and
// with the barrel as a known solid).
TEST(ArmAvoidance, TheLoopAllocatesNothingAfterStartUp) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "mmsim_arm_alloc";
  auto count = [&](const std::string& file, std::vector<std::string> overrides,
                   const char* duration) {
    overrides.push_back(duration);
    const Scenario s = LoadScenarioFile(file, overrides);
    const long before = ::mm::test::AllocationCount();
    RunScenario(s, {dir.string(), {}});
    return ::mm::test::AllocationCount() - before;
  };
  const std::string post = SourceDir() + "/scenarios/footprint/arm_tall_post.yaml";
  const std::string push = ::mm::test::PaperScenario("fig11_pushing.yaml");
  const std::vector<std::string> on = {"controller.arm_avoidance.enabled=true"};
  // Warm-ups: the first World of a scene compiles its MJCF, later ones copy the process's
  // cached model (src/sim/model_cache.h), which allocates differently; both counts below copy.
  count(post, on, "duration_s=1");
  count(push, on, "duration_s=1");
  EXPECT_EQ(count(post, on, "duration_s=6"), count(post, on, "duration_s=1"));
  EXPECT_EQ(count(push, on, "duration_s=4"), count(push, on, "duration_s=1"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::scenario
