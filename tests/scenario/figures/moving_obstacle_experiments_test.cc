// Moving obstacles: the authors' dynamic slalom (two posts closing at 0.1 m/s on the Fig. 8
// line), a post crossing the robot's path, and a post coming head-on, with the lidar and the
// obstacle memory's tracker in the loop (scenarios/moving/). The clearances are the sim's
// ground truth against each post where it is at the tick's time (sim/obstacle_motion.h): the
// base circle (min_clearance_m) and the chassis box (min_chassis_clearance_m), and MuJoCo's
// contacts between any robot geom and a post (post_contact_ticks, counted here by an observer
// of the run, independently of the run's contact metrics). Each finding holds over an ensemble
// of five noise seeds with two starts each (as obstacle_experiments_test.cc); the figures are
// printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/metrics_lookup.h"
#include "mm/scenario/study/ensemble.h"
#include "mm/scenario/experiment/runner.h"
#include "mm/scenario/scenario.h"
#include "mm/sim/obstacle_motion.h"
#include "mm/sim/world.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::SourceDir;

std::string MovingScenario(const std::string& name) {
  return SourceDir() + "/scenarios/moving/" + name;
}

constexpr double kSafety = 0.15;  // d_s of the moving scenarios, m

// Watches a run: the true base path, and how well the tracks the controller used match the
// true posts' velocities (a track within 0.15 m of a post's true axis is taken as its track).
class Watch : public RunObserver {
 public:
  explicit Watch(std::vector<sim::ObstacleConfig> posts) : posts_(std::move(posts)) {}
  void OnStart(const Scenario&, const sim::World& world) override {
    const mjModel* m = world.model();
    robot_root_ = m->body_rootid[mj_name2id(m, mjOBJ_BODY, "base_link")];
    for (std::size_t i = 0; i < posts_.size(); ++i) {
      post_geoms_.push_back(mj_name2id(m, mjOBJ_GEOM, ("obstacle" + std::to_string(i)).c_str()));
    }
  }
  void OnTick(const TickView& v) override {
    base_.push_back(v.world->TrueQ().head<2>());
    contact_ticks_ += TouchesAPost(*v.world);
    for (const sim::ObstacleConfig& post : posts_) {
      const sim::ObstacleState truth = sim::ObstacleAt(post, v.t);
      for (int i = 0; i < v.input->num_obstacles; ++i) {
        const control::CircleObstacle& o = v.input->obstacles[i];
        if ((o.p_W - truth.p_W).norm() > 0.15) continue;
        sum_v_err_ += (o.v_W - truth.v_W).norm();
        ++n_v_;
        break;
      }
    }
  }
  const std::vector<Eigen::Vector2d>& base() const { return base_; }
  double mean_velocity_error() const { return n_v_ > 0 ? sum_v_err_ / n_v_ : 0.0; }
  long contact_ticks() const { return contact_ticks_; }

 private:
  // Whether any MuJoCo contact joins a robot geom (chassis, wheels, arm, tool) and a post.
  bool TouchesAPost(const sim::World& world) const {
    const mjModel* m = world.model();
    const mjData* d = world.data();
    auto is_post = [&](int g) {
      return std::find(post_geoms_.begin(), post_geoms_.end(), g) != post_geoms_.end();
    };
    auto is_robot = [&](int g) { return m->body_rootid[m->geom_bodyid[g]] == robot_root_; };
    for (int i = 0; i < d->ncon; ++i) {
      const int a = d->contact[i].geom1, b = d->contact[i].geom2;
      if ((is_post(a) && is_robot(b)) || (is_post(b) && is_robot(a))) return true;
    }
    return false;
  }

  std::vector<sim::ObstacleConfig> posts_;
  std::vector<int> post_geoms_;
  int robot_root_ = -1;
  long contact_ticks_ = 0;
  std::vector<Eigen::Vector2d> base_;
  double sum_v_err_ = 0.0;
  long n_v_ = 0;
};

// The base path of the same run without any post: what "yielding" departs from.
std::vector<Eigen::Vector2d> NominalBasePath(const std::string& file) {
  Scenario s = LoadScenarioFile(MovingScenario(file), {"environment.obstacles=[]"});
  Watch watch({});
  RunOptions options;
  options.observer = &watch;
  RunScenario(s, options);
  return watch.base();
}

// Five noise seeds with two starts each (the file's, and one moved by 1e-9 m / rad per
// coordinate), as TenRuns in obstacle_experiments_test.cc, on one thread. Each run's metrics
// get two more: max_path_deviation_m, the farthest the base was from where it would have been
// without the posts at the same time, and mean_velocity_error_mps of the tracks.
std::vector<EnsembleRun> TenRuns(const std::string& file,
                                 const std::vector<std::string>& overrides = {}) {
  const std::vector<Eigen::Vector2d> nominal = NominalBasePath(file);
  std::vector<EnsembleRun> runs;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<std::string> o = overrides;
    o.push_back("seed=" + std::to_string(seed));
    const Scenario loaded = LoadScenarioFile(MovingScenario(file), o);
    for (int p = 0; p < 2; ++p) {
      Scenario s = loaded;
      PerturbStart(seed, p, 1e-9, 1e-9, &s.robot);
      Watch watch(s.environment.obstacles);
      RunOptions options;
      options.observer = &watch;
      EnsembleRun run;
      run.seed = seed;
      run.perturbation = p;
      run.label = file + " seed=" + std::to_string(seed) + " p=" + std::to_string(p);
      run.metrics = RunScenario(s, options).metrics;
      double deviation = 0.0;
      const std::size_t n = std::min(nominal.size(), watch.base().size());
      for (std::size_t k = 0; k < n; ++k) {
        deviation = std::max(deviation, (watch.base()[k] - nominal[k]).norm());
      }
      run.metrics.emplace_back("max_path_deviation_m", deviation);
      run.metrics.emplace_back("mean_velocity_error_mps", watch.mean_velocity_error());
      run.metrics.emplace_back("post_contact_ticks", static_cast<double>(watch.contact_ticks()));
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

void PrintSpreads(const char* tag, const std::vector<EnsembleRun>& runs) {
  for (const char* key :
       {"min_clearance_m", "min_chassis_clearance_m", "clearance_violation_ticks",
        "post_contact_ticks", "max_path_deviation_m", "mean_velocity_error_mps", "final_ee_x_m",
        "rms_pos_err_mm", "fallback_ticks", "min_arm_clearance_m", "contacts_with_obstacles"}) {
    std::printf("[%s] %s\n", tag, FormatSpread(key, SpreadOf(runs, key)).c_str());
  }
}

// In every run: the chassis box never touches a moving post (ground truth), the base circle
// keeps d_s (the dampers' claim, which holds here: the posts never trap the base against
// something it cannot leave), no NaN, no MuJoCo warning; and the base gave way, more than
// `yield_m` from its path without posts.
void ExpectYieldedWithoutTouching(const std::vector<EnsembleRun>& runs, double yield_m) {
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "post_contact_ticks"), 0.0) << r.label;  // nor the arm or tool
    EXPECT_GE(Get(r.metrics, "min_clearance_m"), kSafety) << r.label;
    EXPECT_EQ(Get(r.metrics, "clearance_violation_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "mujoco_warnings"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "max_path_deviation_m"), yield_m) << r.label;
    // The tracks' velocities are those of the posts, to a few cm/s on average (the first
    // second of a track, from rest, included).
    EXPECT_LT(Get(r.metrics, "mean_velocity_error_mps"), 0.05) << r.label;
  }
}

// ---- The authors' dynamic slalom -------------------------------------------------------------

// The two posts close on the base at 0.1 m/s in a gate too narrow for it: the base swerves
// round the first, is stopped by the gate, and then backs off at the posts' pace until the
// run ends, keeping d_s from both.
TEST(MovingSlalom, TheBaseGivesWayToTwoClosingPostsAndTouchesNone) {
  const std::vector<EnsembleRun> runs = TenRuns("slalom_dynamic.yaml");
  PrintSpreads("dynamic slalom", runs);
  ExpectYieldedWithoutTouching(runs, 1.0);
  for (const EnsembleRun& r : runs) {
    EXPECT_LT(Get(r.metrics, "final_ee_x_m"), 2.0) << r.label;  // held back by the gate
  }
}

// Without the velocity estimate the dampers treat the posts as still: the base stops at d_s,
// the post keeps coming, and it is pressed inside d_s.
TEST(MovingSlalom, WithoutVelocityTrackingTheBaseIsPressedInsideTheSafetyDistance) {
  const std::vector<EnsembleRun> runs =
      TenRuns("slalom_dynamic.yaml", {"lidar.track_velocity=false"});
  PrintSpreads("dynamic slalom, no tracking", runs);
  auto inside = [](const EnsembleRun& r) { return Get(r.metrics, "min_clearance_m") < kSafety; };
  auto touched = [](const EnsembleRun& r) {
    return Get(r.metrics, "min_chassis_clearance_m") < 0.0;
  };
  std::printf("[dynamic slalom, no tracking] inside d_s in %.0f%%, chassis touched in %.0f%%\n",
              100 * FractionOf(runs, inside), 100 * FractionOf(runs, touched));
  EXPECT_EQ(FractionOf(runs, inside), 1.0);
}

// ---- A post crossing the path ----------------------------------------------------------------

// The base waits for the post to cross (or swerves behind it), then completes the line.
TEST(MovingCrossing, TheBaseLetsThePostCrossAndCompletesTheLine) {
  const std::vector<EnsembleRun> runs = TenRuns("crossing.yaml");
  PrintSpreads("crossing", runs);
  ExpectYieldedWithoutTouching(runs, 0.3);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "final_ee_x_m"), 3.3) << r.label;  // the line's end, 3.49 m
  }
}

// ---- A post coming head-on -------------------------------------------------------------------

// The base steps aside (or backs off) as the post comes down its line, lets it pass, and
// completes the line.
TEST(MovingHeadOn, TheBaseStepsAsideAndCompletesTheLine) {
  const std::vector<EnsembleRun> runs = TenRuns("head_on.yaml");
  PrintSpreads("head-on", runs);
  ExpectYieldedWithoutTouching(runs, 0.3);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "final_ee_x_m"), 3.3) << r.label;
  }
}

// The control: the same runs with the velocity estimate off. The dampers treat the post as
// still, so the base only backs off once inside d_s, in proportion to how far, and the post
// reaches the chassis. This is what the tracker prevents.
TEST(MovingHeadOn, WithoutVelocityTrackingThePostRunsIntoTheChassis) {
  const std::vector<EnsembleRun> runs = TenRuns("head_on.yaml", {"lidar.track_velocity=false"});
  PrintSpreads("head-on, no tracking", runs);
  auto touched = [](const EnsembleRun& r) {
    return Get(r.metrics, "min_chassis_clearance_m") < 0.0;
  };
  std::printf("[head-on, no tracking] chassis touched in %.0f%% of the runs\n",
              100 * FractionOf(runs, touched));
  EXPECT_GE(FractionOf(runs, touched), 0.9);
  for (const EnsembleRun& r : runs) {
    EXPECT_LT(Get(r.metrics, "min_clearance_m"), kSafety) << r.label;
    EXPECT_GT(Get(r.metrics, "post_contact_ticks"), 0.0) << r.label;       // MuJoCo agrees
    EXPECT_GT(Get(r.metrics, "mean_velocity_error_mps"), 0.1) << r.label;  // v_W = 0
  }
}

// What the base's dampers do not cover: the arm. It reaches 1.7 m ahead of the base along
// the EE's line, so a post as tall as the slalom's (1 m) coming down that line meets the
// forearm while the chassis keeps clear; head_on.yaml's post is 0.45 m tall (above the
// lidar's 0.26 m and the chassis' 0.33 m, below the arm) for that reason.
constexpr const char* kTallHeadOnPost =
    "environment.obstacles=[{position_m: [2.5, 0], radius_m: 0.1, height_m: 1, "
    "velocity_mps: [-0.3, 0]}]";

TEST(MovingHeadOn, ATallPostMeetsTheArmThoughTheChassisKeepsClear) {
  const std::vector<EnsembleRun> runs = TenRuns("head_on.yaml", {kTallHeadOnPost});
  PrintSpreads("head-on, 1 m post", runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "post_contact_ticks"), 0.0) << r.label;
  }
}

// The arm's dampers (controller.arm_avoidance), which bound the approach relative to the
// tracked post's velocity too, keep every body off it.
TEST(MovingHeadOn, WithArmAvoidanceATallPostTouchesNothing) {
  const std::vector<EnsembleRun> runs =
      TenRuns("head_on.yaml", {kTallHeadOnPost, "controller.arm_avoidance.enabled=true"});
  PrintSpreads("head-on, 1 m post, arm avoidance", runs);
  for (const EnsembleRun& r : runs) {
    EXPECT_EQ(Get(r.metrics, "contacts_with_obstacles"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "post_contact_ticks"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "min_arm_clearance_m"), 0.0) << r.label;
    EXPECT_GT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
    EXPECT_EQ(Get(r.metrics, "non_finite_ticks"), 0.0) << r.label;
  }
}

// And without avoidance at all the post runs into the base in every scenario.
TEST(MovingObstacles, WithoutAvoidanceEveryPostReachesTheChassis) {
  for (const char* file : {"slalom_dynamic.yaml", "crossing.yaml", "head_on.yaml"}) {
    const std::vector<EnsembleRun> runs = TenRuns(file, {"controller.obstacles.enabled=false"});
    for (const EnsembleRun& r : runs) {
      EXPECT_LT(Get(r.metrics, "min_chassis_clearance_m"), 0.0) << r.label;
      EXPECT_GT(Get(r.metrics, "post_contact_ticks"), 0.0) << r.label;
    }
  }
}

// The moving posts (mocap bodies), the tracker and the relative dampers run in the loop
// without allocating, and the run repeats exactly.
TEST(MovingObstacles, TheLoopAllocatesNothingAndRepeats) {
  auto count = [&](const char* duration) {
    const Scenario s = LoadScenarioFile(MovingScenario("slalom_dynamic.yaml"),
                                        {duration, "outputs.timeseries=false"});
    const long before = ::mm::test::AllocationCount();
    RunScenario(s, RunOptions{});
    return ::mm::test::AllocationCount() - before;
  };
  count("duration_s=1");  // warm-up
  EXPECT_EQ(count("duration_s=9"), count("duration_s=1"));
  const Scenario s = LoadScenarioFile(MovingScenario("head_on.yaml"), {"duration_s=8"});
  EXPECT_EQ(RunScenario(s, RunOptions{}).metrics, RunScenario(s, RunOptions{}).metrics);
}

}  // namespace
}  // namespace mm::scenario
