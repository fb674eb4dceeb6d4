// Random slalom courses with lidar noise (scenarios/studies/random_courses.yaml, run through
// the study machinery: trial k here is trial k of `mmsim study run`), with each base footprint
// of the obstacle dampers (8): the paper's circle, the chassis box and a cover of circles. The
// clearances are the sim's ground truth against the true chassis box, not the lidar's view.
//
// The count is 200 courses (CI); MMSIM_RANDOM_COURSES=1000 runs the study's 1000, e.g.
//   MMSIM_RANDOM_COURSES=1000 build/random_course_experiments_test --gtest_filter='*Box*'
// or, with folders, manifests and shards: mmsim study run scenarios/studies/random_courses.yaml
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/study/study.h"
#include "mm/scenario/study/study_run.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

constexpr double kSafety = 0.1;          // d_s, m (the paper's slalom)
constexpr double kChassisWidth = 0.793;  // m (docs/sources.md §2)

Study CourseStudy(const std::vector<std::string>& footprint) {
  return LoadStudyFile(test::SourceDir() + "/scenarios/studies/random_courses.yaml", footprint);
}

// The narrowest free span between consecutive posts (m), the gates the base drives through.
// Below the chassis width plus 2 d_s, no footprint that holds d_s can pass it.
double NarrowestGate(const Scenario& s) {
  const auto& p = s.environment.obstacles;
  double narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    narrowest = std::min(narrowest, (p[i + 1].position_m - p[i].position_m).norm() -
                                        p[i].radius_m - p[i + 1].radius_m);
  }
  return narrowest;
}

int NumCourses() {
  const char* env = std::getenv("MMSIM_RANDOM_COURSES");
  return env != nullptr ? std::clamp(std::atoi(env), 4, 1000) : 200;
}

struct CourseResult {
  int runs = 0, completed = 0, non_finite = 0, warnings = 0;
  int circle_violations = 0;   // runs with the base circle inside d_s
  int chassis_violations = 0;  // runs with the chassis box inside d_s
  int chassis_contacts = 0;    // runs with the chassis box touching a post
  int robot_contacts = 0;      // runs with any robot geom touching a post (MuJoCo's contacts)
  double worst_arm = std::numeric_limits<double>::infinity();  // arm and tool to the posts
  double worst_circle = std::numeric_limits<double>::infinity();
  double worst_chassis = std::numeric_limits<double>::infinity();
  std::vector<int> incomplete;        // courses that were not completed
  std::vector<double> incomplete_gate;  // and their narrowest gates
};

// Each course is one trial with its own noise seed: the ensemble is the courses themselves,
// so a claim cannot rest on one trajectory. Both cores.
CourseResult RunCourses(int first, int count, const std::vector<std::string>& footprint) {
  CourseResult r;
  for (const TrialResult& run : RunStudyTrials(CourseStudy(footprint), first, count, 2)) {
    ++r.runs;
    const double circle = Get(run.metrics, "min_clearance_m");
    const double chassis = Get(run.metrics, "min_chassis_clearance_m");
    r.worst_circle = std::min(r.worst_circle, circle);
    r.worst_chassis = std::min(r.worst_chassis, chassis);
    r.circle_violations += !(circle >= kSafety);
    r.chassis_violations += !(chassis >= kSafety);
    r.chassis_contacts += !(chassis > 0.0);
    r.robot_contacts += Get(run.metrics, "contacts_with_obstacles") > 0.0;
    r.worst_arm = std::min(r.worst_arm, Get(run.metrics, "min_arm_clearance_m"));
    r.non_finite += Get(run.metrics, "non_finite_ticks") != 0.0;
    r.warnings += Get(run.metrics, "mujoco_warnings") != 0.0;
    // Completed: the EE ended within 0.1 m of the line's end (the study's "completed").
    if (Get(run.metrics, "final_pos_err_mm") < 100.0) {
      ++r.completed;
    } else {
      r.incomplete.push_back(run.index);
      r.incomplete_gate.push_back(NarrowestGate(run.scenario));
    }
  }
  return r;
}

void Print(const char* model, int first, int count, const CourseResult& r) {
  std::printf(
      "[random courses, %s, trials %d-%d] completed %d/%d; circle: worst %.4f m, "
      "%d runs inside d_s; chassis: worst %.4f m, %d runs inside d_s, %d touched a post; arm: "
      "worst %.4f m; runs with a MuJoCo robot-post contact %d; NaN runs %d\n",
      model, first, first + count - 1, r.completed, r.runs, r.worst_circle, r.circle_violations,
      r.worst_chassis, r.chassis_violations, r.chassis_contacts, r.worst_arm, r.robot_contacts,
      r.non_finite);
  for (std::size_t i = 0; i < r.incomplete.size(); ++i) {
    std::printf(
        "[random courses, %s] trial %d not completed: narrowest gate %.3f m (chassis + "
        "2 d_s = %.3f m)\n",
        model, r.incomplete[i], r.incomplete_gate[i], kChassisWidth + 2 * kSafety);
  }
}

// The courses in blocks of a quarter.
int BlockSize() { return (NumCourses() + 3) / 4; }

// The study's 1000 trials, measured on one machine (mmsim study run, see
// docs/studies.md), the chassis models with the arm's dampers on (whole-body avoidance):
//   circle:  completed 92.7 %; the circle inside d_s in 21 trials (worst 0.0907 m), the
//            chassis inside d_s in 452 and touching a post in 47 (deepest 2.0 mm): the circle
//            does not hold the chassis, whose corners reach 0.62 m;
//   box:     completed 89.1 %; no robot body touches a post (chassis worst 0.0988 m, inside
//            d_s in 1 trial; arm worst 0.0586 m); the stalls are the wrong turn of
//            scenarios/footprint/fig8_slalom_box.yaml;
//   circles: completed 98.9 %; no contact, the chassis never inside d_s (worst 0.1004 m; arm
//            worst 0.0712 m).
// Reaching d_s or finishing is chaotic (lidar noise, the last bits of the state), so those are
// claims about rates: a block fails only when its count would be a 1-in-10^4 event (exact
// one-sided binomial tail) at the rate measured over the 1000 trials, so a machine that rounds
// differently, and draws other trajectories, still passes with near certainty (24 claims: a
// false alarm in about 1 CI run of 400). What held in every one of the 1000 trials is
// asserted for every run.
constexpr double kAlpha = 1e-4;

// P(X >= k) and P(X <= k) for X ~ Binomial(n, p), summed from the pmf in logs.
double LogPmf(int k, int n, double p) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
         k * std::log(p) + (n - k) * std::log1p(-p);
}
double UpperTail(int k, int n, double p) {
  double sum = 0.0;
  for (int i = k; i <= n; ++i) sum += std::exp(LogPmf(i, n, p));
  return sum;
}
double LowerTail(int k, int n, double p) {
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) sum += std::exp(LogPmf(i, n, p));
  return sum;
}

struct Expect {
  double rate_inside_d_s;  // of the model's own clearance (circle or chassis), over 1000
  double rate_completed;   // over 1000
  bool no_chassis_contact;   // in every run
  double footprint_width_m;  // what a gate must fit, with 2 (d_s + lidar inflation)
};

void ExpectOnCourses(int block, const char* model, const std::vector<std::string>& footprint,
                     const Expect& e) {
  const int first = block * BlockSize(), count = std::min(BlockSize(), NumCourses() - first);
  const CourseResult r = RunCourses(first, count, footprint);
  Print(model, first, count, r);
  const bool circle = std::string(model) == "circle";
  const int inside = circle ? r.circle_violations : r.chassis_violations;
  EXPECT_GT(UpperTail(inside, r.runs, e.rate_inside_d_s), kAlpha)
      << model << ": " << inside << "/" << r.runs << " runs inside d_s, against "
      << e.rate_inside_d_s << " over the 1000 trials";
  EXPECT_GT(LowerTail(r.completed, r.runs, e.rate_completed), kAlpha)
      << model << ": " << r.completed << "/" << r.runs << " completed, against "
      << e.rate_completed << " over the 1000 trials";
  // Even where it goes inside d_s, the model's clearance stays above half of it.
  EXPECT_GT(circle ? r.worst_circle : r.worst_chassis, 0.5 * kSafety);
  if (e.no_chassis_contact) {
    EXPECT_EQ(r.chassis_contacts, 0);
    EXPECT_EQ(r.robot_contacts, 0);  // no body at all: chassis, arm or tool
  }
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.warnings, 0);
  if (e.footprint_width_m == 0.0) return;
  // An unfinished course must have a gate too narrow for the footprint plus 2 (d_s + the
  // lidar's 0.01 m inflation), and the cluster fits' error of up to 8 mm per side
  // (scenarios/paper/fig8_slalom.yaml).
  const double need = e.footprint_width_m + 2 * (kSafety + 0.01) + 2 * 0.008;
  for (std::size_t i = 0; i < r.incomplete.size(); ++i) {
    EXPECT_LT(r.incomplete_gate[i], need)
        << model << ": trial " << r.incomplete[i]
        << " has room for the footprint but was not completed (mmsim study replay "
           "scenarios/studies/random_courses.yaml --trial "
        << r.incomplete[i] << ")";
  }
}

// The courses in four blocks, so that ctest -j spreads them: the parameter is the block.
class RandomCourses : public ::testing::TestWithParam<int> {};

TEST_P(RandomCourses, CircleHoldsItsDistanceButNotTheChassis) {
  ExpectOnCourses(GetParam(), "circle", {}, {0.021, 0.927, false, 0.0});
}

// The box stalls where the one-tick-ahead QP turns it the wrong way at a gate
// (scenarios/footprint/fig8_slalom_box.yaml): no claim on wide gates.
TEST_P(RandomCourses, BoxNeverTouches) {
  ExpectOnCourses(GetParam(), "box",
                  {"controller.obstacles.footprint=box", "controller.arm_avoidance.enabled=true"},
                  {0.001, 0.891, true, 0.0});
}

// The cover of scenarios/footprint/fig8_slalom_circles.yaml, 2 x 0.4276 m wide.
TEST_P(RandomCourses, CirclesNeverTouchAndPassEveryGateWideEnough) {
  ExpectOnCourses(
      GetParam(), "circles",
      {"controller.obstacles.footprint=circles", "controller.arm_avoidance.enabled=true",
       "controller.obstacles.circles=[{centre_m: [-0.32, 0], radius_m: 0.4276}, "
       "{centre_m: [0, 0], radius_m: 0.4276}, {centre_m: [0.32, 0], radius_m: 0.4276}]"},
      // Never inside d_s in the 1000 trials, but by 0.4 mm at worst: whether a trial dips
      // below is chaotic, so the claim is the rate's 95 % bound for 0 of 1000 (3/1000).
      {0.003, 0.989, true, 2 * 0.4276});
}

INSTANTIATE_TEST_SUITE_P(Blocks, RandomCourses, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace mm::scenario
