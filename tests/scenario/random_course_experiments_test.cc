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
#include <tuple>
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
      "%d runs inside d_s; chassis: worst %.4f m, %d runs inside d_s, %d touched a post; NaN "
      "runs %d\n",
      model, first, first + count - 1, r.completed, r.runs, r.worst_circle, r.circle_violations,
      r.worst_chassis, r.chassis_violations, r.chassis_contacts, r.non_finite);
  for (int k : r.incomplete) {
    std::printf(
        "[random courses, %s] course %d not completed: narrowest gate %.3f m (chassis + "
        "2 d_s = %.3f m)\n",
        model, k, NarrowestGate(k), kChassisWidth + 2 * kSafety);
  }
}

// The courses in blocks of a quarter, so that ctest -j spreads them.
int BlockSize() { return (NumCourses() + 3) / 4; }

// The paper's circle: it holds d_s for the circle in every run, but the circle does not hold
// the chassis, whose corners reach 0.62 m: measured over the 100 courses, 5 touched a post.
// What every run holds: no NaN, no MuJoCo warning, and the circle's d_s.
class CircleFootprint : public ::testing::TestWithParam<int> {};

TEST_P(CircleFootprint, HoldsTheCirclesSafetyDistance) {
  const int first = GetParam() * BlockSize(), count = std::min(BlockSize(), NumCourses() - first);
  const CourseResult r = RunCourses(first, count, {});
  Print("circle", first, count, r);
  EXPECT_EQ(r.circle_violations, 0);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.warnings, 0);
}

INSTANTIATE_TEST_SUITE_P(Courses, CircleFootprint, ::testing::Values(0, 1, 2, 3));

// The chassis models: the dampers act on the true shape, so the chassis must hold d_s in every
// run (and so never touch), and a course may go unfinished only behind a gate too narrow for
// the chassis plus 2 d_s.
class ChassisFootprint : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(ChassisFootprint, HoldsTheChassisSafetyDistanceAndPassesEveryWideGate) {
  const char* model = std::get<0>(GetParam());
  const int block = std::get<1>(GetParam());
  const int first = block * BlockSize(), count = std::min(BlockSize(), NumCourses() - first);
  std::vector<std::string> footprint = {std::string("controller.obstacles.footprint=") + model};
  // The cover of scenarios/footprint/fig8_slalom_circles.yaml.
  if (std::string(model) == "circles") {
    footprint.push_back(
        "controller.obstacles.circles=[{centre_m: [-0.32, 0], radius_m: 0.4276}, "
        "{centre_m: [0, 0], radius_m: 0.4276}, {centre_m: [0.32, 0], radius_m: 0.4276}]");
  }
  const CourseResult r = RunCourses(first, count, footprint);
  Print(model, first, count, r);
  EXPECT_EQ(r.chassis_violations, 0);
  EXPECT_EQ(r.chassis_contacts, 0);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.warnings, 0);
  for (int k : r.incomplete) {
    EXPECT_LT(NarrowestGate(k), kChassisWidth + 2 * kSafety)
        << model << ": course " << k
        << " has room for the chassis but was not completed: " << CourseOverride(k);
  }
}

INSTANTIATE_TEST_SUITE_P(Courses, ChassisFootprint,
                         ::testing::Combine(::testing::Values("box", "circles"),
                                            ::testing::Values(0, 1, 2, 3)));

}  // namespace
}  // namespace mm::scenario
