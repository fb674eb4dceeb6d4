// Regression of the obstacle and manipulability experiments (Sections IV-E, IV-F): the slalom
// of Fig. 8 with the lidar in the loop, the human-driven slalom of Fig. 9, the Fig. 10 sweep of
// the manipulability weight (the random courses are in random_course_experiments_test.cc). The
// clearance is the sim's ground truth (the base circle of radius r_b to every post), not the
// lidar's view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::PaperScenario;

Metrics RunPaper(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const Scenario s = LoadScenarioFile(PaperScenario(file), overrides);
  return RunScenario(s, RunOptions{}).metrics;
}

constexpr double kSafety = 0.1;  // d_s, m (the paper's slalom)

// ---- Fig. 8 ----------------------------------------------------------------------------------

// Why the paper's course cannot be completed here, in numbers: consecutive posts are
// sqrt(1^2 + 1^2) = 1.414 m apart, and a base circle that keeps d_s from both needs
// 2 (r_o + r_b + d_s) = 1.4 m: a 14 mm corridor, which a 0.01 m sensing margin closes. And the
// Ridgeback's chassis (0.96 x 0.793 m, docs/sources.md §2; models/ur10_ridgeback.xml) reaches 0.619
// m from the centre, more than r_b + d_s = 0.6 m: even on the circle's boundary a corner can touch.
TEST(Slalom, CourseGeometryLeavesA14MillimetreCorridor) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig8_slalom.yaml"));
  const auto& posts = s.environment.obstacles;
  ASSERT_EQ(posts.size(), 4u);
  const double r_b = s.controller.obstacles.footprint.base_radius_m;
  const double d_s = s.controller.obstacles.gains.safety_m;
  for (std::size_t i = 0; i + 1 < posts.size(); ++i) {
    const double gap = (posts[i + 1].position_m - posts[i].position_m).norm() - posts[i].radius_m -
                       posts[i + 1].radius_m - 2.0 * (r_b + d_s);
    EXPECT_NEAR(gap, 0.0142, 1e-4) << i;
    EXPECT_LT(gap, 2.0 * s.lidar.inflation_m) << "the sensing margin closes gate " << i;
  }
  EXPECT_GT(std::hypot(0.48, 0.3965), r_b + d_s);
}

// Every figure finding below holds over an ensemble: five noise seeds (lidar and sensors) with
// two starts each, the file's and one moved by 1e-9 m / 1e-9 rad per coordinate (another
// machine's rounding). Safety findings (clearance) must hold in every run; the ones about
// where a chaotic contact-free slalom ends are shares with the counts measured on one machine.
std::vector<EnsembleRun> TenRuns(const std::string& file,
                                 const std::vector<std::string>& overrides = {}) {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3, 4, 5};
  spec.starts = 2;
  spec.threads = 2;
  return RunEnsemble(PaperScenario(file), overrides, spec);
}

void PrintSpreads(const char* tag, const std::vector<EnsembleRun>& runs,
                  const std::vector<const char*>& keys) {
  for (const char* key : keys) {
    std::printf("[%s] %s\n", tag, FormatSpread(key, SpreadOf(runs, key)).c_str());
  }
}

// No run lets the base circle inside d_s, none gives a NaN command or a MuJoCo warning.
void ExpectSafeInEveryRun(const std::vector<EnsembleRun>& runs) {
  for (const EnsembleRun& r : runs) {
    EXPECT_GE(Get(r.metrics, "min_clearance_m"), kSafety) << r.label;
    EXPECT_EQ(Get(r.metrics, "clearance_violation_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "mujoco_warnings"), 0.0) << r.label;
  }
}

// On the paper's course (14 mm corridor, above) the base is stopped at the first gate. But
// when the noisy fits let it squeeze into the corridor, the circle goes a few mm inside d_s
// and the chassis corner, which reaches past r_b + d_s, touches a post by a few mm: measured
// over ten runs, d_s held in 10 (Fig. 8) and 7 (Fig. 9, the human pulling 30 N into the gate),
// the chassis stayed clear in 7 and 6; the deepest were 4.1 mm inside d_s and a 1.9 mm touch.
// The circle model with a 1 cm margin is no guarantee on an impassable course (the box and
// circles footprints of footprint_experiments_test.cc take that on), so these shares are
// printed, not claimed. What every run
// holds: the circle stays more than 9 cm from every post, the chassis touches by less than
// 5 mm (a guard on how deep the known violation goes), and the EE never gets past the gate.
void ExpectStoppedAtTheGate(const std::vector<EnsembleRun>& runs) {
  auto holds_d_s = [](const EnsembleRun& r) {
    return Get(r.metrics, "min_clearance_m") >= kSafety;
  };
  auto chassis_clear = [](const EnsembleRun& r) {
    return Get(r.metrics, "min_chassis_clearance_m") > 0.0;
  };
  std::printf("[slalom] d_s held in %.0f%% of the runs, chassis clear in %.0f%%\n",
              100 * FractionOf(runs, holds_d_s), 100 * FractionOf(runs, chassis_clear));
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "min_clearance_m"), 0.09) << r.label;
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), -0.005) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "mujoco_warnings"), 0.0) << r.label;
    EXPECT_LT(Get(r.metrics, "final_ee_x_m"), 3.0) << r.label;  // short of the line's end (3.4 m)
  }
}

TEST(Slalom, StopsAtTheFirstGateOfThePapersCourse) {
  const std::vector<EnsembleRun> runs = TenRuns("fig8_slalom.yaml");
  PrintSpreads("slalom", runs,
               {"rms_pos_err_mm", "min_clearance_m", "min_chassis_clearance_m",
                "obstacle_row_ticks", "fallback_ticks", "final_ee_x_m", "base_dx_m"});
  std::printf("[slalom] EE RMS position error of the paper, on hardware: 42.2 mm; d_s = %.2f m\n",
              kSafety);
  ExpectStoppedAtTheGate(runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "obstacle_row_ticks"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "lidar_scans"), 600.0) << r.label;  // 40 Hz over 17 s
    EXPECT_GT(Get(r.metrics, "base_dx_m"), 1.0) << r.label;      // it went up to the first gate
  }
}

// Why the margin: without it the noisy fits let the base, pressed against a post's damper,
// inside d_s, and it squeezes into the 14 mm corridor, where the chassis corner touches a post.
TEST(Slalom, WithoutTheSensingMarginTheBaseSqueezesInAndTouches) {
  const std::vector<EnsembleRun> runs = TenRuns("fig8_slalom.yaml", {"lidar.inflation_m=0"});
  PrintSpreads("slalom, no margin", runs,
               {"min_clearance_m", "min_chassis_clearance_m", "base_dx_m", "final_ee_x_m"});
  auto inside = [](const EnsembleRun& r) { return Get(r.metrics, "min_clearance_m") < kSafety; };
  auto touched = [](const EnsembleRun& r) {
    return Get(r.metrics, "min_chassis_clearance_m") < 0.0;
  };
  std::printf("[slalom, no margin] inside d_s in %.0f%%, chassis touched in %.0f%%\n",
              100 * FractionOf(runs, inside), 100 * FractionOf(runs, touched));
  // Measured 10 of 10 for both.
  EXPECT_GE(FractionOf(runs, inside), 0.9);
  EXPECT_GE(FractionOf(runs, touched), 0.9);
  for (const EnsembleRun& r : runs) {
    EXPECT_LT(Get(r.metrics, "final_ee_x_m"), 3.0)
        << r.label;  // stuck short of the line's end (3.4 m)
  }
}

// On the same course with the posts 0.1 m farther out (a 0.15 m corridor) the slalom completes:
// the EE reaches the end of its line, the base keeps d_s from every post and its chassis
// touches none.
TEST(Slalom, CompletesWhenTheGatesArePassable) {
  const std::vector<EnsembleRun> runs = TenRuns("fig8_slalom_wide_gates.yaml");
  PrintSpreads("slalom, wide gates", runs,
               {"rms_pos_err_mm", "min_clearance_m", "min_chassis_clearance_m",
                "obstacle_row_ticks", "fallback_ticks", "final_pos_err_mm"});
  ExpectSafeInEveryRun(runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_LT(Get(r.metrics, "final_pos_err_mm"), 20.0) << r.label;
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_LT(Get(r.metrics, "rms_pos_err_mm"), 50.0)
        << r.label;  // the paper's 42.2 mm is of this order
    EXPECT_GT(Get(r.metrics, "base_dx_m"), 3.5) << r.label;
  }
}

// Without the lidar the controller knows nothing of the posts, and the base drives into them:
// the clearance above is the dampers' doing.
TEST(Slalom, WithoutObstacleAvoidanceTheBaseHitsThePosts) {
  const std::vector<EnsembleRun> runs =
      TenRuns("fig8_slalom.yaml", {"controller.obstacles.enabled=false"});
  for (const EnsembleRun& r : runs) EXPECT_LT(Get(r.metrics, "min_clearance_m"), 0.0) << r.label;
}

// The lidar, the extraction and the obstacle memory run in the loop without allocating, and the
// run repeats exactly.
TEST(Slalom, TheLoopAllocatesNothingAndRepeats) {
  auto count = [&](const char* duration) {
    const Scenario s =
        LoadScenarioFile(PaperScenario("fig8_slalom.yaml"), {duration, "outputs.timeseries=false"});
    const long before = ::mm::test::AllocationCount();
    RunScenario(s, RunOptions{});
    return ::mm::test::AllocationCount() - before;
  };
  count("duration_s=1");  // warm-up
  EXPECT_EQ(count("duration_s=9"), count("duration_s=1"));
  const Metrics a = RunPaper("fig8_slalom.yaml", {"duration_s=6"});
  const Metrics b = RunPaper("fig8_slalom.yaml", {"duration_s=6"});
  EXPECT_EQ(a, b);
}

// ---- Fig. 9 ----------------------------------------------------------------------------------

TEST(AdmittanceSlalom, TheHumanPullsTheRobotUpToTheFirstGate) {
  const std::vector<EnsembleRun> runs = TenRuns("fig9_admittance_slalom.yaml");
  PrintSpreads("admittance slalom", runs,
               {"min_clearance_m", "min_chassis_clearance_m", "base_distance_m", "base_dx_m",
                "mean_human_force_N", "final_ee_x_m"});
  ExpectStoppedAtTheGate(runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "base_dx_m"), 1.0) << r.label;  // moved by the force alone (Kp = 0)
    EXPECT_GT(Get(r.metrics, "mean_human_force_N"), 1.0) << r.label;
  }
}

TEST(AdmittanceSlalom, OnPassableGatesTheHumanLeadsItThroughTheCourse) {
  const std::vector<EnsembleRun> runs = TenRuns("fig9_admittance_slalom_wide_gates.yaml");
  PrintSpreads("admittance slalom, wide gates", runs,
               {"min_clearance_m", "min_chassis_clearance_m", "base_distance_m", "base_dx_m",
                "mean_human_force_N", "final_ee_x_m"});
  ExpectSafeInEveryRun(runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "base_dx_m"), 4.0)
        << r.label;  // past the last post at x = 2 m (start -2)
    EXPECT_GT(Get(r.metrics, "final_ee_x_m"), 3.5) << r.label;
  }
}

// ---- Fig. 10 ---------------------------------------------------------------------------------

// Both forms over the weights, for two seeds with two starts each: every finding must hold for
// every member (seed and start), each normalised by its own w = 0 run.
TEST(ManipulabilitySweep, ConstraintFormKeepsTrackingObjectiveFormTradesIt) {
  const std::vector<double> weights = {0, 10, 100, 300, 1000, 3000, 10000};
  const std::vector<std::string> modes = {"objective", "constraint"};
  EnsembleSpec spec;
  spec.seeds = {1, 2};
  spec.starts = 2;
  spec.threads = 2;
  for (const std::string& mode : modes) {
    for (double w : weights) {
      std::ostringstream weight;
      weight << "controller.manipulability.weight=" << w;
      spec.variants.push_back({"controller.manipulability.mode=" + mode, weight.str()});
    }
  }
  const std::vector<EnsembleRun> runs =
      RunEnsemble(PaperScenario("fig10_manipulability.yaml"), {"outputs.timeseries=false"}, spec);
  const std::size_t members = 4, nw = weights.size();
  ASSERT_EQ(runs.size(), modes.size() * nw * members);
  for (const EnsembleRun& r : runs) EXPECT_EQ(Get(r.metrics, "qp_failures"), 0.0) << r.label;
  // Member m's metric at weight i of `mode` over its own value at w = 0.
  auto norm = [&](std::size_t mode, std::size_t i, std::size_t m, const char* key) {
    return Get(runs[(mode * nw + i) * members + m].metrics, key) /
           Get(runs[(mode * nw) * members + m].metrics, key);
  };
  const std::size_t objective = 0, constraint = 1, last = nw - 1;
  for (std::size_t mode = 0; mode < modes.size(); ++mode) {
    for (std::size_t i = 0; i < nw; ++i) {
      Spread mi, pos, ori;
      std::vector<double> v[3];
      for (std::size_t m = 0; m < members; ++m) {
        v[0].push_back(norm(mode, i, m, "mean_manipulability"));
        v[1].push_back(norm(mode, i, m, "rms_pos_err_mm"));
        v[2].push_back(norm(mode, i, m, "rms_ori_err_rad"));
      }
      std::printf(
          "[fig10] %-10s w %6g: MI %.3f-%.3f  pos %.3f-%.3f  ori %.3f-%.3f\n", modes[mode].c_str(),
          weights[i], *std::min_element(v[0].begin(), v[0].end()),
          *std::max_element(v[0].begin(), v[0].end()), *std::min_element(v[1].begin(), v[1].end()),
          *std::max_element(v[1].begin(), v[1].end()), *std::min_element(v[2].begin(), v[2].end()),
          *std::max_element(v[2].begin(), v[2].end()));
    }
  }
  for (std::size_t m = 0; m < members; ++m) {
    const std::string who = runs[m].label;
    // Constraint: the tracking error never grows (<= 1.05 everywhere), the MI rises.
    for (std::size_t i = 1; i < nw; ++i) {
      EXPECT_LE(norm(constraint, i, m, "rms_pos_err_mm"), 1.05) << weights[i] << " " << who;
      EXPECT_GT(norm(constraint, i, m, "mean_manipulability"), 1.0) << weights[i] << " " << who;
    }
    // Objective: a higher MI than the Constraint form at the large weights, paid for with the
    // tracking error, which rises with w once the MI term competes with tracking (w >= 100: at
    // the small weights it dips a little, as the Constraint form's does) and ends well above 1.
    EXPECT_GT(norm(objective, last, m, "mean_manipulability"),
              norm(constraint, last, m, "mean_manipulability"))
        << who;
    for (std::size_t i = 3; i <= last; ++i) {
      EXPECT_GE(norm(objective, i, m, "rms_pos_err_mm"),
                norm(objective, i - 1, m, "rms_pos_err_mm"))
          << weights[i] << " " << who;
      EXPECT_GE(norm(objective, i, m, "rms_ori_err_rad"),
                norm(objective, i - 1, m, "rms_ori_err_rad"))
          << weights[i] << " " << who;
    }
    EXPECT_GT(norm(objective, last, m, "rms_pos_err_mm"), 2.0) << who;
    EXPECT_GT(norm(objective, last, m, "rms_pos_err_mm"),
              norm(constraint, last, m, "rms_pos_err_mm"))
        << who;
  }
}

}  // namespace
}  // namespace mm::scenario
