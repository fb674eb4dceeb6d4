// Regression of the contact experiments (Sections IV-D and IV-G): Fig. 6 force regulation,
// Fig. 7 surface tracking and Fig. 11 pushing, run from their scenario files with the paper's
// gains, plus the sanity checks that show the laws matter, determinism, allocation-free loops
// and a quiet solver.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"

#include "common/allocation_counter.h"
#include "common/files.h"
#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::Has;
using ::mm::test::PaperScenario;
using ::mm::test::ReadFile;

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  return ::mm::test::CleanTempPath("mmsim_contact_test_", name);
}

void ExpectHealthy(const Metrics& m) {
  EXPECT_EQ(Get(m, "mujoco_warnings"), 0.0);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_EQ(Get(m, "qp_failures"), 0.0);
}

// ---- Fig. 6 ----------------------------------------------------------------------------------

TEST(Fig6ForceRegulation, EveryStepFrom5To40NSettlesWithin1N) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig6_force_regulation.yaml"));
  const Metrics m = RunScenario(s, {}).metrics;
  ExpectHealthy(m);
  const double desired[] = {5, 10, 20, 30, 40};
  for (int i = 0; i < 5; ++i) {
    const std::string p = "step" + std::to_string(i) + "_";
    EXPECT_EQ(Get(m, p + "fd_N"), desired[i]);
    EXPECT_LT(std::abs(Get(m, p + "ss_err_N")), 1.0) << p;       // what the FT 300 reads
    EXPECT_LT(std::abs(Get(m, p + "ss_err_true_N")), 1.0) << p;  // the true contact force
    // Settled (the true force within 1 N, for good) within 5 s of each step, the first one
    // including the 1.1 cm approach; overshoot under 2 N. (At 40 N the force enters the band
    // in 0.4 s but sits near its edge while the tool's tilt from table friction relaxes.)
    EXPECT_LT(Get(m, p + "settle_s"), 5.0) << p;
    EXPECT_LT(Get(m, p + "overshoot_N"), 2.0) << p;
  }
  EXPECT_LT(Get(m, "rms_force_err_true_N"), 2.0);
}

TEST(Fig6ForceRegulation, WithoutTheForceGainTheForceIsNotRegulated) {
  // Kf = 0 and Kp_z = 0: nothing drives the EE toward the table, so it never presses.
  const Scenario s = LoadScenarioFile(PaperScenario("fig6_force_regulation.yaml"),
                                      {"controller.Kf=0", "duration_s=16"});
  const Metrics m = RunScenario(s, {}).metrics;
  ExpectHealthy(m);
  EXPECT_NEAR(Get(m, "step0_ss_err_true_N"), -5.0, 0.1);
  EXPECT_NEAR(Get(m, "step1_ss_err_true_N"), -10.0, 0.1);
  EXPECT_TRUE(std::isnan(Get(m, "step1_settle_s")));
}

TEST(Fig6ForceRegulation, SameScenarioAndSeedGiveIdenticalCsvs) {
  const Scenario s =
      LoadScenarioFile(PaperScenario("fig6_force_regulation.yaml"), {"duration_s=10"});
  const fs::path a = TempDir("fig6_a"), b = TempDir("fig6_b");
  RunScenario(s, {a.string(), {}});
  RunScenario(s, {b.string(), {}});
  const std::string csv = ReadFile(a / "timeseries.csv");
  EXPECT_NE(csv.find(",fd_press_N,f_table_true_N"), std::string::npos);
  EXPECT_EQ(csv, ReadFile(b / "timeseries.csv"));
  EXPECT_EQ(ReadFile(a / "metrics.csv"), ReadFile(b / "metrics.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// ---- Fig. 7 ----------------------------------------------------------------------------------

class Fig7SurfaceTracking : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    metrics_ = new Metrics(
        RunScenario(LoadScenarioFile(PaperScenario("fig7_surface_tracking.yaml")), {}).metrics);
  }
  static void TearDownTestSuite() {
    delete metrics_;
    metrics_ = nullptr;
  }
  static Metrics* metrics_;
};
Metrics* Fig7SurfaceTracking::metrics_ = nullptr;

TEST_F(Fig7SurfaceTracking, HoldsTheForceWithin2NRmsEveryLap) {
  const Metrics& m = *metrics_;
  ExpectHealthy(m);
  const double desired[] = {10, 20, 30};
  for (int i = 0; i < 3; ++i) {
    const std::string p = "lap" + std::to_string(i) + "_";
    EXPECT_NEAR(Get(m, p + "fd_N"), desired[i], 1e-9);
    EXPECT_LT(Get(m, p + "rms_force_err_N"), 2.0) << p;
    EXPECT_LT(Get(m, p + "rms_force_err_true_N"), 2.0) << p;
  }
}

// The target, an RMS path error within 5 mm per lap, is NOT met with the paper's
// weights, and no test pretends it is: with Q = I6 against R = I9 the QP (4) is a strongly
// damped least-squares solve, so the EE realises only part of V_d + Kp dP and lags the 60 s
// ellipse by 25-40 mm, which cuts the tight ends of the ellipse (radius of curvature
// rx^2 / ry = 0.1 m) by up to 15 mm: 6.0-6.3 mm RMS per lap (table friction from 0 to 0.6
// changes it by < 1 mm). Q = 100 I6 meets the target (Fig7Diagnosis below). The next test is
// a regression guard on what the paper's gains give (recorded 6.0-6.3 mm; 8 mm leaves room for
// the seed-to-seed spread) and checks that the miss is the lag: the time-indexed x-y error is
// several times the geometric path error.
TEST_F(Fig7SurfaceTracking, PathErrorWithThePapersGainsIsTheTrackingLag) {
  for (int i = 0; i < 3; ++i) {
    const std::string p = "lap" + std::to_string(i) + "_";
    EXPECT_LT(Get(*metrics_, p + "rms_path_err_mm"), 8.0) << p;
    EXPECT_GT(Get(*metrics_, p + "rms_xy_track_err_mm"), 3.0 * Get(*metrics_, p + "rms_path_err_mm"));
  }
}

TEST(Fig7Diagnosis, AHeavierTrackingWeightMeetsThePathTarget) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig7_surface_tracking.yaml"),
                                      {"controller.Q=100", "duration_s=60",
                                       "task.trajectory.laps=1"});
  const Metrics m = RunScenario(s, {}).metrics;
  ExpectHealthy(m);
  EXPECT_LT(Get(m, "lap0_rms_path_err_mm"), 5.0);
  EXPECT_LT(Get(m, "lap0_rms_force_err_N"), 2.0);
}

// ---- Fig. 11 ---------------------------------------------------------------------------------

TEST(Fig11Pushing, BringsTheBarrelToTheGoalAndRecoversContactAfterThePerturbation) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig11_pushing.yaml"));
  const Metrics m = RunScenario(s, {}).metrics;
  ExpectHealthy(m);
  // When the EE reaches the end of the target line, the barrel (r = 0.28 m, in front of it)
  // is within 0.3 m of (3, 0).
  EXPECT_LT(Get(m, "barrel_goal_dist_at_arrival_m"), 0.3);
  // The shove makes the EE slip off (the paper: "the EE slips before moving back toward the
  // barrel and regaining contact") and contact comes back within 2 s.
  EXPECT_GT(Get(m, "contact_lost_after_s"), 0.0);
  EXPECT_LT(Get(m, "regain_contact_s"), 2.0);
  // The barrel strays to +y, then the EE moves across it and pushes it back over y = 0.
  EXPECT_GT(Get(m, "max_lateral_after_perturbation_m"), 0.1);
  EXPECT_EQ(Get(m, "recrossed_y0"), 1.0);
  EXPECT_GT(Get(m, "contact_fraction"), 0.6);
}

// Records how close the EE gets to the goal.
class GoalObserver : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    const Eigen::Vector2d p = view.world->TrueEePose().p.head<2>();
    min_dist = std::min(min_dist, (p - Eigen::Vector2d(3.0, 0.0)).norm());
  }
  double min_dist = std::numeric_limits<double>::infinity();
};

TEST(Fig11Pushing, WithNoBarrelTheEeHeadsForTheTarget) {
  // Contact-loss behaviour of the modified (13): without force, n_f turns to n_p, so the EE
  // goes to the goal (5 m at 0.2 m/s).
  const Scenario s = LoadScenarioFile(
      PaperScenario("fig11_pushing.yaml"),
      {"environment.barrel.enabled=false", "environment.perturbation.enabled=false",
       "duration_s=28"});
  GoalObserver observer;
  RunOptions options;
  options.observer = &observer;
  const Metrics m = RunScenario(s, options).metrics;
  ExpectHealthy(m);
  EXPECT_FALSE(Has(m, "barrel_goal_dist_m"));
  // It stops within a few cm (goal_tolerance 1 cm, plus the stop under the acceleration limits).
  EXPECT_LT(observer.min_dist, 0.05);
}

TEST(Fig11Pushing, SameScenarioAndSeedGiveIdenticalCsvs) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig11_pushing.yaml"), {"duration_s=12"});
  const fs::path a = TempDir("fig11_a"), b = TempDir("fig11_b");
  RunScenario(s, {a.string(), {}});
  RunScenario(s, {b.string(), {}});
  const std::string csv = ReadFile(a / "timeseries.csv");
  EXPECT_NE(csv.find(",barrel_x_m,barrel_y_m,"), std::string::npos);
  EXPECT_EQ(csv, ReadFile(b / "timeseries.csv"));
  EXPECT_EQ(ReadFile(a / "metrics.csv"), ReadFile(b / "metrics.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// ---- The loop stays allocation-free with contact, disturbances and the human ----------------

TEST(ContactExperiments, TheLoopAllocatesNothingAfterStartUp) {
  const fs::path dir = TempDir("alloc");
  auto count = [&](const std::string& file, const std::vector<std::string>& overrides) {
    const Scenario s = LoadScenarioFile(PaperScenario(file), overrides);
    const long before = ::mm::test::AllocationCount();
    RunScenario(s, {dir.string(), {}});
    return ::mm::test::AllocationCount() - before;
  };
  for (const char* file : {"fig6_force_regulation.yaml", "fig11_pushing.yaml",
                           "fig7_surface_tracking.yaml"}) {
    std::vector<std::string> human = {"human.enabled=true", "human.path_m=[[0.1, 0, 0]]"};
    auto with = [&](const char* duration) {
      std::vector<std::string> o = human;
      o.push_back(duration);
      return o;
    };
    count(file, with("duration_s=1"));  // warm-up
    EXPECT_EQ(count(file, with("duration_s=9")), count(file, with("duration_s=1"))) << file;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::scenario
