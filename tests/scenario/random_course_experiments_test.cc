// Seeded random slalom courses with lidar noise, run with each base footprint of the obstacle
// dampers (8): the paper's circle, the chassis box and a cover of circles. The clearances are
// the sim's ground truth against the true chassis box, not the lidar's view.
//
// The count is 100 courses (CI); MMSIM_RANDOM_COURSES=1000 runs the 1000, e.g.
//   MMSIM_RANDOM_COURSES=1000 build/random_course_experiments_test --gtest_filter='*Box*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/metrics_lookup.h"
#include "mm/scenario/ensemble.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::PaperScenario;

constexpr double kSafety = 0.1;          // d_s, m (the paper's slalom)
constexpr double kChassisWidth = 0.793;  // m (docs/sources.md §2)

struct Post {
  double x, y, r;
};

// Course k: four posts, one per metre from x = -1 m, each jittered +-0.25 m in x, alternating
// sides of the line (a random first side) at |y| in [0.5, 1.0] m, radius in [0.05, 0.15] m.
std::vector<Post> Course(int k) {
  std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(k));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double side = u(rng) < 0.5 ? -1.0 : 1.0;
  std::vector<Post> posts;
  for (int i = 0; i < 4; ++i) {
    const double x = -1.0 + i + 0.5 * (u(rng) - 0.5);
    const double y = side * (0.5 + 0.5 * u(rng));
    const double r = 0.05 + 0.1 * u(rng);
    posts.push_back({x, y, r});
    side = -side;
  }
  return posts;
}

// The course as an override of the Fig. 8 scenario (line, gains, dampers, lidar settings).
std::string CourseOverride(int k) {
  std::ostringstream o;
  o.precision(6);
  o << "environment.obstacles=[";
  const std::vector<Post> posts = Course(k);
  for (std::size_t i = 0; i < posts.size(); ++i) {
    o << (i ? ", " : "") << "{position_m: [" << posts[i].x << ", " << posts[i].y
      << "], radius_m: " << posts[i].r << ", height_m: 1}";
  }
  o << "]";
  return o.str();
}

// The narrowest free span between consecutive posts (m), the gates the base drives through.
// Below the chassis width plus 2 d_s, no footprint that holds d_s can pass it.
double NarrowestGate(int k) {
  const std::vector<Post> p = Course(k);
  double narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    narrowest = std::min(
        narrowest, std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y) - p[i].r - p[i + 1].r);
  }
  return narrowest;
}

int NumCourses() {
  const char* env = std::getenv("MMSIM_RANDOM_COURSES");
  return env != nullptr ? std::max(4, std::atoi(env)) : 100;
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
  std::vector<int> incomplete;  // courses with a run that did not complete
};

// Each course runs twice: from the file's start and from one moved by 1e-9 (another
// machine's rounding), so a claim cannot rest on one trajectory. Both cores.
CourseResult RunCourses(int first, int count, const std::vector<std::string>& footprint) {
  CourseResult r;
  for (int k = first; k < first + count; ++k) {
    EnsembleSpec spec;
    spec.seeds = {static_cast<std::uint64_t>(k + 1)};
    spec.perturbations = 2;
    spec.threads = 2;
    std::vector<std::string> overrides = {CourseOverride(k), "lidar.noise=true",
                                          "outputs.timeseries=false", "outputs.metrics=false"};
    overrides.insert(overrides.end(), footprint.begin(), footprint.end());
    bool complete = true;
    for (const EnsembleRun& run : RunEnsemble(PaperScenario("fig8_slalom.yaml"), overrides, spec)) {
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
      // Completed: the EE ended within 0.1 m of the line's end.
      const bool done = Get(run.metrics, "final_pos_err_mm") < 100.0;
      r.completed += done;
      complete = complete && done;
    }
    if (!complete) r.incomplete.push_back(k);
  }
  return r;
}

void Print(const char* model, int first, int count, const CourseResult& r) {
  std::printf(
      "[random courses, %s, %d-%d, 2 starts each] completed %d/%d; circle: worst %.4f m, "
      "%d runs inside d_s; chassis: worst %.4f m, %d runs inside d_s, %d touched a post; arm: "
      "worst %.4f m; runs with a MuJoCo robot-post contact %d; NaN runs %d\n",
      model, first, first + count - 1, r.completed, r.runs, r.worst_circle, r.circle_violations,
      r.worst_chassis, r.chassis_violations, r.chassis_contacts, r.worst_arm, r.robot_contacts,
      r.non_finite);
  for (int k : r.incomplete) {
    std::printf(
        "[random courses, %s] course %d not completed: narrowest gate %.3f m (chassis + "
        "2 d_s = %.3f m)\n",
        model, k, NarrowestGate(k), kChassisWidth + 2 * kSafety);
  }
}

// The courses in blocks of a quarter.
int BlockSize() { return (NumCourses() + 3) / 4; }

// Measured over 1000 courses (2000 runs) on one machine, MMSIM_RANDOM_COURSES=1000, the chassis
// models with the arm's dampers on (whole-body avoidance):
//   circle:  completed 92.6 %; the circle inside d_s in 38 runs (worst 0.0909 m), the chassis
//            touched a post in 92 (deepest 1.7 mm): the circle does not hold the chassis,
//            whose corners reach 0.62 m;
//   box:     completed 89.9 %; no robot body touches a post (chassis 0.100 m, arm 0.059 m);
//            the stalls are the wrong turn of scenarios/footprint/fig8_slalom_box.yaml;
//   circles: completed 99.3 %; no contact, the chassis never inside d_s (worst 0.105 m).
// Reaching d_s or not is chaotic (lidar noise, the last bits of the state), so what holds in
// every run is asserted with a margin, and the rest as shares, with room for another machine.
struct Expect {
  double max_share_inside_d_s;  // of the model's own clearance (circle or chassis)
  double min_completed_share;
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
  EXPECT_LE(inside, e.max_share_inside_d_s * r.runs);
  // Even where it goes inside d_s, the model's clearance stays above half of it.
  EXPECT_GT(circle ? r.worst_circle : r.worst_chassis, 0.5 * kSafety);
  if (e.no_chassis_contact) {
    EXPECT_EQ(r.chassis_contacts, 0);
    EXPECT_EQ(r.robot_contacts, 0);  // no body at all: chassis, arm or tool
  }
  EXPECT_GE(r.completed, e.min_completed_share * r.runs);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.warnings, 0);
  if (e.footprint_width_m == 0.0) return;
  // An unfinished course must have a gate too narrow for the footprint plus 2 (d_s + the
  // lidar's 0.01 m inflation), and the cluster fits' error of up to 8 mm per side
  // (scenarios/paper/fig8_slalom.yaml).
  const double need = e.footprint_width_m + 2 * (kSafety + 0.01) + 2 * 0.008;
  for (int k : r.incomplete) {
    EXPECT_LT(NarrowestGate(k), need)
        << model << ": course " << k
        << " has room for the footprint but was not completed: " << CourseOverride(k);
  }
}

// The courses in four blocks, so that ctest -j spreads them: the parameter is the block.
class RandomCourses : public ::testing::TestWithParam<int> {};

TEST_P(RandomCourses, CircleHoldsItsDistanceButNotTheChassis) {
  ExpectOnCourses(GetParam(), "circle", {}, {0.05, 0.85, false, 0.0});
}

// The box stalls where the one-tick-ahead QP turns it the wrong way at a gate
// (scenarios/footprint/fig8_slalom_box.yaml): no claim on wide gates.
TEST_P(RandomCourses, BoxNeverTouches) {
  ExpectOnCourses(GetParam(), "box",
                  {"controller.obstacles.footprint=box", "controller.arm_avoidance.enabled=true"},
                  {0.02, 0.85, true, 0.0});
}

// The cover of scenarios/footprint/fig8_slalom_circles.yaml, 2 x 0.4276 m wide.
TEST_P(RandomCourses, CirclesNeverTouchAndPassEveryGateWideEnough) {
  ExpectOnCourses(
      GetParam(), "circles",
      {"controller.obstacles.footprint=circles", "controller.arm_avoidance.enabled=true",
       "controller.obstacles.circles=[{centre_m: [-0.32, 0], radius_m: 0.4276}, "
       "{centre_m: [0, 0], radius_m: 0.4276}, {centre_m: [0.32, 0], radius_m: 0.4276}]"},
      {0.01, 0.95, true, 2 * 0.4276});
}

INSTANTIATE_TEST_SUITE_P(Blocks, RandomCourses, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace mm::scenario
