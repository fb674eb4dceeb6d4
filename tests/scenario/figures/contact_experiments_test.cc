// Regression of the contact experiments (Sections IV-D and IV-G): Fig. 6 force regulation,
// Fig. 7 surface tracking and Fig. 11 pushing, run from their scenario files with the paper's
// gains, plus the sanity checks that show the laws matter, determinism, allocation-free loops
// and a quiet solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/files.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"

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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void ExpectHealthy(const Metrics& m) {
  EXPECT_EQ(Get(m, "mujoco_warnings"), 0.0);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_EQ(Get(m, "qp_failures"), 0.0);
}

// ---- Fig. 6 ----------------------------------------------------------------------------------

// Every ensemble below runs three noise seeds with two starts each (the file's, and one moved by
// 1e-9 m / 1e-9 rad per coordinate, which stands in for another machine's rounding), and the
// findings must hold in every run.
EnsembleSpec SixRuns() {
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3};
  spec.starts = 2;
  spec.threads = 2;
  return spec;
}

// The worst of `key` over the runs (the largest, or the largest magnitude with `abs`).
double Worst(const std::vector<EnsembleRun>& runs, const std::string& key, bool abs = false) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const EnsembleRun& r : runs) {
    const double v = Get(r.metrics, key);
    worst = std::max(worst, abs ? std::abs(v) : v);
    if (std::isnan(v)) return kNaN;  // a missing value fails every comparison
  }
  return worst;
}

TEST(Fig6ForceRegulation, EveryStepFrom5To40NSettlesWithin1NInEveryRun) {
  const std::vector<EnsembleRun> runs =
      RunEnsemble(PaperScenario("fig6_force_regulation.yaml"), {}, SixRuns());
  for (const EnsembleRun& r : runs) ExpectHealthy(r.metrics);
  const double desired[] = {5, 10, 20, 30, 40};
  for (int i = 0; i < 5; ++i) {
    const std::string p = "step" + std::to_string(i) + "_";
    for (const char* key : {"ss_err_true_N", "settle_s", "overshoot_N"}) {
      std::printf("[fig6 ensemble] %s\n", FormatSpread(p + key, SpreadOf(runs, p + key)).c_str());
    }
    EXPECT_EQ(SpreadOf(runs, p + "fd_N").min, desired[i]);
    EXPECT_EQ(SpreadOf(runs, p + "fd_N").max, desired[i]);
    EXPECT_LT(Worst(runs, p + "ss_err_N", true), 1.0) << p;       // what the FT 300 reads
    EXPECT_LT(Worst(runs, p + "ss_err_true_N", true), 1.0) << p;  // the true contact force
    // Settled (the true force within 1 N, for good) within 5 s of each step, the first one
    // including the 1.1 cm approach; overshoot under 2 N. At 40 N the force enters the band
    // in 0.4 s but sits near its edge while the tool's tilt from table friction relaxes, so
    // when it leaves the edge for good is not smooth in the start (3.4-5.8 s over this
    // ensemble, where the file's own run gives 3.4 s): there the claim is that it settles
    // within its 8 s step (a run that never settles reads NaN and fails).
    EXPECT_LT(Worst(runs, p + "settle_s"), i < 4 ? 5.0 : 8.0) << p;
    EXPECT_LT(Worst(runs, p + "overshoot_N"), 2.0) << p;
  }
  EXPECT_LT(Worst(runs, "rms_force_err_true_N"), 2.0);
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

// The target of an RMS path error within 5 mm per lap is NOT met with the paper's
// weights, and no test pretends it is: with Q = I6 against R = I9 the QP (4) is a strongly
// damped least-squares solve, so the EE realises only part of V_d + Kp dP and lags the 60 s
// ellipse by 25-40 mm, which cuts the tight ends of the ellipse (radius of curvature
// rx^2 / ry = 0.1 m) by up to 15 mm: 6.0-6.3 mm RMS per lap (table friction from 0 to 0.6
// changes it by < 1 mm). Q = 100 I6 meets the target (Fig7Diagnosis below). The test holds a
// regression guard on what the paper's gains give (recorded 6.0-6.3 mm; 8 mm leaves room for
// the seed-to-seed spread) and checks that the miss is the lag: the time-indexed x-y error is
// several times the geometric path error. Two seeds with two starts each (three 60 s laps).
TEST(Fig7SurfaceTracking, HoldsTheForceWithin2NRmsEveryLapAndThePathErrorIsTheLag) {
  EnsembleSpec spec = SixRuns();
  spec.seeds = {1, 2};
  const std::vector<EnsembleRun> runs =
      RunEnsemble(PaperScenario("fig7_surface_tracking.yaml"), {}, spec);
  const double desired[] = {10, 20, 30};
  for (const EnsembleRun& r : runs) {
    ExpectHealthy(r.metrics);
    for (int i = 0; i < 3; ++i) {
      const std::string p = "lap" + std::to_string(i) + "_";
      EXPECT_GT(Get(r.metrics, p + "rms_xy_track_err_mm"),
                3.0 * Get(r.metrics, p + "rms_path_err_mm"))
          << r.label << " " << p;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const std::string p = "lap" + std::to_string(i) + "_";
    for (const char* key : {"rms_force_err_true_N", "rms_path_err_mm", "rms_xy_track_err_mm"}) {
      std::printf("[fig7 ensemble] %s\n", FormatSpread(p + key, SpreadOf(runs, p + key)).c_str());
    }
    EXPECT_NEAR(SpreadOf(runs, p + "fd_N").min, desired[i], 1e-9);
    EXPECT_NEAR(SpreadOf(runs, p + "fd_N").max, desired[i], 1e-9);
    EXPECT_LT(Worst(runs, p + "rms_force_err_N"), 2.0) << p;
    EXPECT_LT(Worst(runs, p + "rms_force_err_true_N"), 2.0) << p;
    EXPECT_LT(Worst(runs, p + "rms_path_err_mm"), 8.0) << p;
  }
}

TEST(Fig7Diagnosis, AHeavierTrackingWeightMeetsThePathTargetInEveryRun) {
  EnsembleSpec spec = SixRuns();
  spec.seeds = {1, 2};
  const std::vector<EnsembleRun> runs =
      RunEnsemble(PaperScenario("fig7_surface_tracking.yaml"),
                  {"controller.Q=100", "duration_s=60", "task.trajectory.laps=1"}, spec);
  for (const EnsembleRun& r : runs) ExpectHealthy(r.metrics);
  std::printf("[fig7 Q=100 ensemble] %s\n",
              FormatSpread("lap0_rms_path_err_mm", SpreadOf(runs, "lap0_rms_path_err_mm")).c_str());
  EXPECT_LT(Worst(runs, "lap0_rms_path_err_mm"), 5.0);
  EXPECT_LT(Worst(runs, "lap0_rms_force_err_N"), 2.0);
}

// ---- Fig. 11 ---------------------------------------------------------------------------------

// Whether the EE slips off after the shove turns on the last bits of the state: at 25 N a
// 1e-9 change of the start flips it (docs/reproducibility.md). So the paper's findings
// are asserted over an ensemble: shoves of 15-35 N at 6, 8 and 10 s, three noise seeds and two
// starts each (the file's, and one moved by 1e-9 m / 1e-9 rad), 90 runs. The thresholds leave
// room for the binomial spread of the bistable cells (the comments give the counts measured
// on one machine).
TEST(Fig11Pushing, OverShovesSeedsAndStartsTheBarrelReachesTheGoalAndContactRecovers) {
  const std::vector<double> forces = {15, 20, 25, 30, 35}, times = {6, 8, 10};
  EnsembleSpec spec;
  spec.seeds = {1, 2, 3};
  spec.starts = 2;
  spec.threads = 2;
  for (double f : forces) {
    for (double t : times) {
      std::ostringstream force, time;
      force << "environment.perturbation.force_N=[0, " << f << ", 0]";
      time << "environment.perturbation.time_s=" << t;
      spec.variants.push_back({force.str(), time.str()});
    }
  }
  const std::vector<EnsembleRun> runs = RunEnsemble(PaperScenario("fig11_pushing.yaml"), {}, spec);
  ASSERT_EQ(runs.size(), 90u);
  const std::size_t per_force = runs.size() / forces.size();
  auto force_of = [&](const EnsembleRun& r) { return forces[r.variant / times.size()]; };
  auto lost = [&](const EnsembleRun& r) { return Get(r.metrics, "contact_lost_after_s") > 0.0; };
  auto at_goal = [&](const EnsembleRun& r) {
    return Get(r.metrics, "barrel_goal_dist_at_arrival_m") < 0.3;
  };
  std::vector<EnsembleRun> lost_runs;
  for (const EnsembleRun& r : runs) {
    ExpectHealthy(r.metrics);
    if (lost(r)) lost_runs.push_back(r);
  }
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const std::vector<EnsembleRun> group(runs.begin() + i * per_force,
                                         runs.begin() + (i + 1) * per_force);
    std::printf(
        "[fig11 ensemble] %2.0f N: contact lost in %2.0f%%, barrel within 0.3 m at "
        "arrival in %3.0f%%; %s; %s\n",
        forces[i], 100 * FractionOf(group, lost), 100 * FractionOf(group, at_goal),
        FormatSpread("max_lateral_after_perturbation_m",
                     SpreadOf(group, "max_lateral_after_perturbation_m"))
            .c_str(),
        FormatSpread("barrel_goal_dist_at_arrival_m",
                     SpreadOf(group, "barrel_goal_dist_at_arrival_m"))
            .c_str());
  }
  for (const char* key : {"contact_lost_after_s", "regain_contact_s", "contact_fraction"}) {
    std::printf("[fig11 ensemble] runs that lost contact: %s\n",
                FormatSpread(key, SpreadOf(lost_runs, key)).c_str());
  }
  auto regained = [&](const EnsembleRun& r) { return Get(r.metrics, "regain_contact_s") < 2.0; };
  for (const EnsembleRun& r : lost_runs) {
    if (!regained(r)) std::printf("[fig11 ensemble] no contact within 2 s: %s\n", r.label.c_str());
  }

  // The barrel gets to the goal: within 0.3 m of (3, 0) when the EE reaches the end of the
  // target line in at least 80 % (measured 84 of 90; the misses are runs whose EE lost the
  // barrel for good after a shove of 30 N or more, below).
  EXPECT_GE(FractionOf(runs, at_goal), 0.8);
  // The slip is the shove's doing: a shove of 20 N or less never makes the EE lose contact in
  // more than 1 run in 10 (measured 0 of 36), one of 30 N or more in at least 9 in 10
  // (measured 36 of 36). 25 N is the knife edge (4 of 18), so a single 25 N run proves nothing.
  auto small = [&](const EnsembleRun& r) { return force_of(r) <= 20; };
  auto large = [&](const EnsembleRun& r) { return force_of(r) >= 30; };
  EXPECT_LE(FractionOf(runs, [&](const EnsembleRun& r) { return small(r) && lost(r); }),
            0.1 * FractionOf(runs, small));
  EXPECT_GE(FractionOf(runs, [&](const EnsembleRun& r) { return large(r) && lost(r); }),
            0.9 * FractionOf(runs, large));
  // "The EE slips before moving back toward the barrel and regaining contact": in at least two
  // thirds of the runs that lost contact it came back within 2 s (measured 34 of 40). The law
  // (13)-(15) has no memory of the barrel: after a slip n_f turns to n_p, and when the shove
  // has carried the barrel clear of the EE's path to the goal the EE drives past it.
  ASSERT_GE(lost_runs.size(), 30u);
  EXPECT_GE(FractionOf(lost_runs, regained), 2.0 / 3.0);
  // The barrel strays to +y and the EE pushes it back over y = 0 (at least 80 %, measured 84
  // of 90); the stray grows with the shove (medians of each shove size, in order).
  EXPECT_GE(
      FractionOf(runs, [&](const EnsembleRun& r) { return Get(r.metrics, "recrossed_y0") == 1.0; }),
      0.8);
  for (std::size_t i = 1; i < forces.size(); ++i) {
    const std::vector<EnsembleRun> lower(runs.begin() + (i - 1) * per_force,
                                         runs.begin() + i * per_force);
    const std::vector<EnsembleRun> upper(runs.begin() + i * per_force,
                                         runs.begin() + (i + 1) * per_force);
    EXPECT_GT(SpreadOf(upper, "max_lateral_after_perturbation_m").median,
              SpreadOf(lower, "max_lateral_after_perturbation_m").median)
        << forces[i] << " N";
  }
  EXPECT_GT(SpreadOf(runs, "max_lateral_after_perturbation_m").min, 0.1);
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
  const Scenario s = LoadScenarioFile(PaperScenario("fig11_pushing.yaml"),
                                      {"environment.barrel.enabled=false",
                                       "environment.perturbation.enabled=false", "duration_s=28"});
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
  for (const char* file :
       {"fig6_force_regulation.yaml", "fig11_pushing.yaml", "fig7_surface_tracking.yaml"}) {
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
