// Regression of the obstacle and manipulability experiments (Sections IV-E, IV-F): the slalom
// of Fig. 8 with the lidar in the loop, the human-driven slalom of Fig. 9, the Fig. 10 sweep of
// the manipulability weight, and 100 seeded random courses with lidar noise. The clearance is
// the sim's ground truth (the base circle of radius r_b to every post), not the lidar's view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mm/scenario/runner.h"
#include "mm/scenario/scenario.h"

#include "common/allocation_counter.h"
#include "common/metrics_lookup.h"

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
// Ridgeback's chassis (0.96 x 0.793 m, FACTS 2; models/ur10_ridgeback.xml) reaches 0.619 m from
// the centre, more than r_b + d_s = 0.6 m: even on the circle's boundary a corner can touch.
TEST(Slalom, CourseGeometryLeavesA14MillimetreCorridor) {
  const Scenario s = LoadScenarioFile(PaperScenario("fig8_slalom.yaml"));
  const auto& posts = s.environment.obstacles;
  ASSERT_EQ(posts.size(), 4u);
  const double r_b = s.controller.obstacles.base_radius;
  const double d_s = s.controller.obstacles.safety_distance;
  for (std::size_t i = 0; i + 1 < posts.size(); ++i) {
    const double gap = (posts[i + 1].position_m - posts[i].position_m).norm() -
                       posts[i].radius_m - posts[i + 1].radius_m - 2.0 * (r_b + d_s);
    EXPECT_NEAR(gap, 0.0142, 1e-4) << i;
    EXPECT_LT(gap, 2.0 * s.lidar.inflation_m) << "the sensing margin closes gate " << i;
  }
  EXPECT_GT(std::hypot(0.48, 0.3965), r_b + d_s);
}

TEST(Slalom, StaysClearOfEveryPostWithTheLidarInTheLoop) {
  const Metrics m = RunPaper("fig8_slalom.yaml");
  const double rms = Get(m, "rms_pos_err_mm");
  std::printf("[slalom] EE RMS position error %.1f mm (paper, hardware: 42.2 mm); min clearance "
              "%.4f m (d_s = %.2f); damper rows active %g ticks; fallbacks %g; EE final x %.3f "
              "m, error %.0f mm; base moved %.2f m in x\n",
              rms, Get(m, "min_clearance_m"), kSafety, Get(m, "obstacle_row_ticks"),
              Get(m, "fallback_ticks"), Get(m, "final_ee_x_m"), Get(m, "final_pos_err_mm"),
              Get(m, "base_dx_m"));
  EXPECT_GE(Get(m, "min_clearance_m"), kSafety);
  EXPECT_EQ(Get(m, "clearance_violation_ticks"), 0.0);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_EQ(Get(m, "mujoco_warnings"), 0.0);
  EXPECT_GT(Get(m, "obstacle_row_ticks"), 0.0);
  EXPECT_GT(Get(m, "lidar_scans"), 600.0);  // 40 Hz over 17 s
  // Every post was seen and kept apart: the base went up to the first gate and stopped there
  // (the corridor above is closed), so the EE did not reach the end of its line.
  EXPECT_GT(Get(m, "base_dx_m"), 1.0);
  EXPECT_GT(Get(m, "min_chassis_clearance_m"), 0.0);
}

// Why the margin: without it the noisy fits let the base, pressed against a post's damper,
// inside d_s, and it squeezes into the 14 mm corridor, where the chassis corner touches a post.
TEST(Slalom, WithoutTheSensingMarginTheBaseSqueezesInAndTouches) {
  const Metrics m = RunPaper("fig8_slalom.yaml", {"lidar.inflation_m=0"});
  std::printf("[slalom, no margin] min clearance %.4f m, chassis %.4f m, base moved %.2f m in x\n",
              Get(m, "min_clearance_m"), Get(m, "min_chassis_clearance_m"), Get(m, "base_dx_m"));
  EXPECT_LT(Get(m, "min_clearance_m"), kSafety);
  EXPECT_LT(Get(m, "min_chassis_clearance_m"), 0.0);
  EXPECT_LT(Get(m, "final_ee_x_m"), 3.0);  // stuck short of the line's end (x = 3.4 m)
}

// On the same course with the posts 0.1 m farther out (a 0.15 m corridor) the slalom completes:
// the EE reaches the end of its line, the base keeps d_s from every post and its chassis
// touches none.
TEST(Slalom, CompletesWhenTheGatesArePassable) {
  const Metrics m = RunPaper("fig8_slalom_wide_gates.yaml");
  std::printf("[slalom, wide gates] EE RMS position error %.1f mm (paper, hardware: 42.2 mm); "
              "min clearance %.4f m, chassis %.4f m; damper rows %g ticks; fallbacks %g; final "
              "error %.1f mm\n",
              Get(m, "rms_pos_err_mm"), Get(m, "min_clearance_m"),
              Get(m, "min_chassis_clearance_m"), Get(m, "obstacle_row_ticks"),
              Get(m, "fallback_ticks"), Get(m, "final_pos_err_mm"));
  EXPECT_LT(Get(m, "final_pos_err_mm"), 20.0);
  EXPECT_GE(Get(m, "min_clearance_m"), kSafety);
  EXPECT_GT(Get(m, "min_chassis_clearance_m"), 0.0);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_LT(Get(m, "rms_pos_err_mm"), 50.0);  // the paper's 42.2 mm is of this order
  EXPECT_GT(Get(m, "base_dx_m"), 3.5);
}

// Without the lidar the controller knows nothing of the posts, and the base drives into them:
// the clearance above is the dampers' doing.
TEST(Slalom, WithoutObstacleAvoidanceTheBaseHitsThePosts) {
  const Metrics m = RunPaper("fig8_slalom.yaml", {"controller.obstacles.enabled=false"});
  EXPECT_LT(Get(m, "min_clearance_m"), 0.0);
}

// The lidar, the extraction and the obstacle memory run in the loop without allocating, and the
// run repeats exactly.
TEST(Slalom, TheLoopAllocatesNothingAndRepeats) {
  auto count = [&](const char* duration) {
    const Scenario s = LoadScenarioFile(PaperScenario("fig8_slalom.yaml"),
                                        {duration, "outputs.timeseries=false"});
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

TEST(AdmittanceSlalom, TheHumanPullsTheRobotWhileItKeepsClear) {
  const Metrics m = RunPaper("fig9_admittance_slalom.yaml");
  std::printf("[admittance slalom] min clearance %.4f m; base path %.2f m (%.2f m in x); mean "
              "hand force %.1f N; EE final x %.3f m\n",
              Get(m, "min_clearance_m"), Get(m, "base_distance_m"), Get(m, "base_dx_m"),
              Get(m, "mean_human_force_N"), Get(m, "final_ee_x_m"));
  EXPECT_GE(Get(m, "min_clearance_m"), kSafety);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_GT(Get(m, "base_dx_m"), 1.0);  // moved by the force alone (Kp = 0)
  EXPECT_GT(Get(m, "mean_human_force_N"), 1.0);
}

TEST(AdmittanceSlalom, OnPassableGatesTheHumanLeadsItThroughTheCourse) {
  const Metrics m = RunPaper("fig9_admittance_slalom_wide_gates.yaml");
  std::printf("[admittance slalom, wide gates] min clearance %.4f m, chassis %.4f m; base path "
              "%.2f m (%.2f m in x); mean hand force %.1f N; EE final x %.3f m\n",
              Get(m, "min_clearance_m"), Get(m, "min_chassis_clearance_m"),
              Get(m, "base_distance_m"), Get(m, "base_dx_m"), Get(m, "mean_human_force_N"),
              Get(m, "final_ee_x_m"));
  EXPECT_GE(Get(m, "min_clearance_m"), kSafety);
  EXPECT_GT(Get(m, "min_chassis_clearance_m"), 0.0);
  EXPECT_EQ(Get(m, "non_finite_ticks"), 0.0);
  EXPECT_GT(Get(m, "base_dx_m"), 4.0);  // past the last post at x = 2 m (the base starts at -2)
  EXPECT_GT(Get(m, "final_ee_x_m"), 3.5);
}

// ---- Fig. 10 ---------------------------------------------------------------------------------

TEST(ManipulabilitySweep, ConstraintFormKeepsTrackingObjectiveFormTradesIt) {
  const std::vector<double> weights = {0, 10, 100, 300, 1000, 3000, 10000};
  std::map<std::string, std::vector<Metrics>> runs;
  for (const char* mode : {"objective", "constraint"}) {
    for (double w : weights) {
      std::ostringstream weight;
      weight << "controller.manipulability.weight=" << w;
      runs[mode].push_back(RunPaper("fig10_manipulability.yaml",
                               {std::string("controller.manipulability.mode=") + mode,
                                weight.str(), "outputs.timeseries=false"}));
    }
  }
  auto norm = [&](const std::string& mode, std::size_t i, const std::string& key) {
    return Get(runs[mode][i], key) / Get(runs[mode][0], key);
  };
  for (const char* mode : {"objective", "constraint"}) {
    for (std::size_t i = 0; i < weights.size(); ++i) {
      std::printf("[fig10] %-10s w %6g: MI %.3f  pos %.3f  ori %.3f\n", mode, weights[i],
                  norm(mode, i, "mean_manipulability"), norm(mode, i, "rms_pos_err_mm"),
                  norm(mode, i, "rms_ori_err_rad"));
      EXPECT_EQ(Get(runs[mode][i], "qp_failures"), 0.0) << mode << " w " << weights[i];
    }
  }
  // Constraint: the tracking error never grows (<= 1.05 everywhere), the MI rises.
  for (std::size_t i = 1; i < weights.size(); ++i) {
    EXPECT_LE(norm("constraint", i, "rms_pos_err_mm"), 1.05) << weights[i];
    EXPECT_GT(norm("constraint", i, "mean_manipulability"), 1.0) << weights[i];
  }
  // Objective: a higher MI than the Constraint form at the large weights, paid for with the
  // tracking error, which rises with w once the MI term competes with tracking (w >= 100: at
  // the small weights it dips a little, as the Constraint form's does) and ends well above 1.
  const std::size_t last = weights.size() - 1;
  EXPECT_GT(norm("objective", last, "mean_manipulability"),
            norm("constraint", last, "mean_manipulability"));
  for (std::size_t i = 3; i <= last; ++i) {
    EXPECT_GE(norm("objective", i, "rms_pos_err_mm"), norm("objective", i - 1, "rms_pos_err_mm"))
        << weights[i];
    EXPECT_GE(norm("objective", i, "rms_ori_err_rad"),
              norm("objective", i - 1, "rms_ori_err_rad"))
        << weights[i];
  }
  EXPECT_GT(norm("objective", last, "rms_pos_err_mm"), 2.0);
  EXPECT_GT(norm("objective", last, "rms_pos_err_mm"), norm("constraint", last, "rms_pos_err_mm"));
}

// ---- Robustness: seeded random courses with lidar noise ------------------------------------

// Course k: four posts, one per metre from x = -1 m, each jittered +-0.25 m in x, alternating
// sides of the line (a random first side) at |y| in [0.5, 1.0] m, radius in [0.05, 0.15] m;
// lidar noise on, the course's seed for the lidar and the sensors. The Fig. 8 scenario
// otherwise (line, gains, dampers, lidar settings).
std::string CourseOverride(int k) {
  std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(k));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double side = u(rng) < 0.5 ? -1.0 : 1.0;
  std::ostringstream o;
  o.precision(6);
  o << "environment.obstacles=[";
  for (int i = 0; i < 4; ++i) {
    const double x = -1.0 + i + 0.5 * (u(rng) - 0.5);
    const double y = side * (0.5 + 0.5 * u(rng));
    const double r = 0.05 + 0.1 * u(rng);
    o << (i ? ", " : "") << "{position_m: [" << x << ", " << y << "], radius_m: " << r
      << ", height_m: 1}";
    side = -side;
  }
  o << "]";
  return o.str();
}

struct CourseResult {
  int completed = 0, violations = 0, non_finite = 0;
  double worst = std::numeric_limits<double>::infinity();
  double worst_chassis = std::numeric_limits<double>::infinity();
  int chassis_contacts = 0;
};

CourseResult RunCourses(int first, int count) {
  CourseResult r;
  for (int k = first; k < first + count; ++k) {
    const Metrics m = RunPaper("fig8_slalom.yaml",
                          {CourseOverride(k), "seed=" + std::to_string(k + 1), "lidar.noise=true",
                           "outputs.timeseries=false", "outputs.metrics=false"});
    const double clearance = Get(m, "min_clearance_m");
    r.worst = std::min(r.worst, clearance);
    const double chassis = Get(m, "min_chassis_clearance_m");
    r.worst_chassis = std::min(r.worst_chassis, chassis);
    r.chassis_contacts += chassis <= 0.0;
    r.violations += clearance < kSafety;
    r.non_finite += Get(m, "non_finite_ticks") > 0.0;
    // Completed: the EE ended within 0.1 m of the line's end.
    r.completed += Get(m, "final_pos_err_mm") < 100.0;
    EXPECT_GE(clearance, kSafety) << "course " << k << ": " << CourseOverride(k);
  }
  return r;
}

// 100 courses in 4 tests of 25 (about 5 s each on one core), so ctest -j spreads them.
class RandomCourses : public ::testing::TestWithParam<int> {};

TEST_P(RandomCourses, NoClearanceViolationsAndNoNaN) {
  const int block = GetParam();
  const CourseResult r = RunCourses(25 * block, 25);
  std::printf("[random courses %d-%d] completed %d/25, worst clearance %.4f m, violations %d, "
              "NaN runs %d; chassis: worst %.4f m, %d courses touched a post\n",
              25 * block, 25 * block + 24, r.completed, r.worst, r.violations, r.non_finite,
              r.worst_chassis, r.chassis_contacts);
  EXPECT_EQ(r.violations, 0);
  EXPECT_EQ(r.non_finite, 0);
}

INSTANTIATE_TEST_SUITE_P(HundredCourses, RandomCourses, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace mm::scenario
