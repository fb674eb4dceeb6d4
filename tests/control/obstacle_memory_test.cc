#include "mm/control/obstacle_memory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/allocation_counter.h"
#include "common/thrown_message.h"

namespace mm::control {
namespace {

using ::mm::test::ThrownMessage;
using ::testing::AllOf;
using ::testing::HasSubstr;

CircleObstacle Circle(double x, double y, double r) {
  CircleObstacle c;
  c.p_W = Eigen::Vector2d(x, y);
  c.r = r;
  return c;
}

const Vector3d kSensor = Vector3d::Zero();
const Eigen::Vector2d kBase = Eigen::Vector2d::Zero();

// The old single-scan behaviour: every return at once, nothing kept for being near.
ObstacleMemoryConfig Plain(int capacity, double memory_s) {
  ObstacleMemoryConfig c;
  c.capacity = capacity;
  c.memory_s = memory_s;
  c.half_angle_rad = M_PI / 2;
  c.confirm_scans = 1;
  return c;
}

TEST(ObstacleMemory, KeepsWhatTheScanCannotSeeAndDropsWhatItCan) {
  ObstacleMemory memory(Plain(8, 10.0));
  const std::vector<CircleObstacle> first = {Circle(1.0, 0.0, 0.1), Circle(-1.0, 0.0, 0.1)};
  EXPECT_EQ(memory.Update(first.data(), 2, kSensor, kBase, 0.0), 2);
  // The next scan sees nothing: the one ahead is gone, the one behind is out of view and kept.
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 1.0), 1);
  EXPECT_EQ(memory.obstacles()[0].p_W, Eigen::Vector2d(-1.0, 0.0));
  // Turned around (yaw pi), the sensor sees it: dropped.
  EXPECT_EQ(memory.Update(nullptr, 0, Vector3d(0.0, 0.0, M_PI), kBase, 2.0), 0);
}

TEST(ObstacleMemory, ForgetsAfterMemorySAndWithoutMemoryKeepsOnlyTheFresh) {
  ObstacleMemory memory(Plain(8, 5.0));
  const CircleObstacle behind = Circle(-1.0, 0.0, 0.1);
  memory.Update(&behind, 1, kSensor, kBase, 0.0);
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 5.0), 1);  // seen 5 s ago
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 5.1), 0);
  ObstacleMemory none(Plain(8, 0.0));
  none.Update(&behind, 1, kSensor, kBase, 0.0);
  EXPECT_EQ(none.Update(nullptr, 0, kSensor, kBase, 0.1), 0);
}

TEST(ObstacleMemory, AnOverlappingFreshCircleRefreshesAKeptOneUnlessItIsSmaller) {
  ObstacleMemory memory(Plain(8, 5.0));
  const CircleObstacle behind = Circle(-1.0, 0.0, 0.2);
  memory.Update(&behind, 1, kSensor, kBase, 0.0);
  // A partial view of the same post: smaller, overlapping. The kept circle stays, refreshed.
  const CircleObstacle partial = Circle(-1.1, 0.05, 0.1);
  EXPECT_EQ(memory.Update(&partial, 1, kSensor, kBase, 4.0), 1);
  EXPECT_EQ(memory.obstacles()[0].r, 0.2);
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 8.5), 1) << "seen at 4 s";
  // A fuller view replaces it.
  const CircleObstacle fuller = Circle(-1.05, 0.0, 0.25);
  EXPECT_EQ(memory.Update(&fuller, 1, kSensor, kBase, 9.0), 1);
  EXPECT_EQ(memory.obstacles()[0].r, 0.25);
  EXPECT_EQ(memory.obstacles()[0].p_W.x(), -1.05);
}

TEST(ObstacleMemory, HoldsAtMostItsCapacity) {
  ObstacleMemory memory(Plain(3, 5.0));
  std::vector<CircleObstacle> fresh;
  for (int i = 0; i < 5; ++i) fresh.push_back(Circle(1.0 + i, 0.0, 0.1));
  EXPECT_EQ(memory.Update(fresh.data(), 5, kSensor, kBase, 0.0), 3);
  EXPECT_EQ(memory.size(), 3);
  EXPECT_EQ(memory.obstacles()[2].p_W.x(), 3.0);
}

TEST(ObstacleMemory, RefusesAConfigOutsideItsDeclaration) {
  EXPECT_THAT(ThrownMessage([] { ObstacleMemory m(Plain(-1, 5.0)); }),
              AllOf(HasSubstr("ObstacleMemoryConfig.capacity: expected"), HasSubstr("found -1")));
  ObstacleMemoryConfig c = Plain(8, 5.0);
  c.tracking.noise_m = 0.0;  // the filter would divide by a zero innovation variance
  EXPECT_THAT(
      ThrownMessage([&] { ObstacleMemory m(c); }),
      HasSubstr("ObstacleMemoryConfig.track_noise_m: expected a finite number > 0 (m), found 0"));
  c = Plain(8, 5.0);
  c.confirm_scans = 0;
  EXPECT_THAT(ThrownMessage([&] { ObstacleMemory m(c); }), HasSubstr("confirm_scans"));
  c = Plain(8, -1.0);  // a negative memory means none: allowed
  EXPECT_EQ(ObstacleMemory(c).capacity(), 8);
}

TEST(ObstacleMemory, AReturnBecomesAnObstacleOnlyWhenItPersists) {
  ObstacleMemoryConfig config = Plain(8, 5.0);
  config.confirm_scans = 2;
  ObstacleMemory memory(config);
  const CircleObstacle post = Circle(2.0, 0.0, 0.1);
  const CircleObstacle ghost = Circle(1.0, 0.5, 0.02);
  const std::vector<CircleObstacle> first = {post, ghost};
  EXPECT_EQ(memory.Update(first.data(), 2, kSensor, kBase, 0.0), 0);
  EXPECT_EQ(memory.num_candidates(), 2);
  // The post is seen again (a little moved by noise); the ghost is not, and a new ghost
  // appears elsewhere: only the post is confirmed.
  const std::vector<CircleObstacle> second = {Circle(2.01, 0.0, 0.1), Circle(1.5, -0.7, 0.02)};
  EXPECT_EQ(memory.Update(second.data(), 2, kSensor, kBase, 0.025), 1);
  EXPECT_NEAR(memory.obstacles()[0].p_W.x(), 2.01, 1e-12);
  EXPECT_EQ(memory.num_candidates(), 1);
  // A scan without the second ghost forgets it: candidates must be seen in successive scans.
  EXPECT_EQ(memory.Update(&post, 1, kSensor, kBase, 0.05), 1);
  EXPECT_EQ(memory.num_candidates(), 0);
}

TEST(ObstacleMemory, NeverForgetsAnObstacleWithinKeepWithin) {
  ObstacleMemoryConfig config = Plain(8, 1.0);
  config.keep_within_m = 1.5;  // e.g. d_i + r_b
  ObstacleMemory memory(config);
  const std::vector<CircleObstacle> posts = {Circle(1.2, 0.0, 0.1), Circle(3.0, 0.0, 0.1)};
  memory.Update(posts.data(), 2, kSensor, kBase, 0.0);
  // Scans that show nothing (an occluded sector), long past memory_s: the near post stays, the
  // far one in view goes.
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 0.5), 1);
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, kBase, 60.0), 1);
  EXPECT_EQ(memory.obstacles()[0].p_W.x(), 1.2);
  // Once the base has moved away, the rules of view and memory_s apply again.
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, Eigen::Vector2d(-2.0, 0.0), 61.0), 0);
}

// ---- Tracking (tracking.enabled) -----------------------------------------------------------

constexpr double kScan = 0.025;  // s, 40 Hz

// The defaults with tracking on, as the moving scenarios use them.
ObstacleMemoryConfig Tracking() {
  ObstacleMemoryConfig c;
  c.capacity = 16;
  c.half_angle_rad = M_PI / 2;
  c.tracking.enabled = true;
  return c;
}

// A post moving at constant velocity, its fitted centre with noise (the fit's ~1 cm).
struct MovingPost {
  Eigen::Vector2d p0, v;
  double r = 0.1;
  CircleObstacle At(double t, std::mt19937* rng, double noise_m = 0.01) const {
    std::normal_distribution<double> n(0.0, noise_m);
    CircleObstacle c = Circle(p0.x() + t * v.x() + n(*rng), p0.y() + t * v.y() + n(*rng), r);
    return c;
  }
};

TEST(ObstacleTracking, EstimatesTheVelocityOfAPostMovingAtConstantVelocity) {
  ObstacleMemory memory(Tracking());
  const MovingPost post{Eigen::Vector2d(2.5, 0.5), Eigen::Vector2d(-0.3, 0.1)};
  std::mt19937 rng(7);
  double worst_v = 0.0, worst_p = 0.0;
  for (int k = 0; k <= 120; ++k) {  // 3 s
    const double t = k * kScan;
    const CircleObstacle seen = post.At(t, &rng);
    ASSERT_EQ(memory.Update(&seen, 1, kSensor, kBase, t), k >= 4 ? 1 : 0) << "scan " << k;
    if (k < 40) continue;  // 1 s to settle (35 scans after it is confirmed at scan 4)
    const CircleObstacle& o = memory.obstacles()[0];
    worst_v = std::max(worst_v, (o.v_W - post.v).norm());
    worst_p = std::max(worst_p, (o.p_W - (post.p0 + t * post.v)).norm());
  }
  // Within 5 cm/s from 1 s on, with 1 cm of fit noise (the damper's margin: 5 cm/s over
  // the ~0.5 s it takes to stop costs ~2.5 cm of the 0.2 m safety distance).
  EXPECT_LT(worst_v, 0.05);
  EXPECT_LT(worst_p, 0.02);
}

TEST(ObstacleTracking, AStaticPostStaysNearlyStill) {
  ObstacleMemory memory(Tracking());
  const MovingPost post{Eigen::Vector2d(1.5, -0.3), Eigen::Vector2d::Zero()};
  std::mt19937 rng(3);
  double worst_v = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const CircleObstacle seen = post.At(k * kScan, &rng);
    memory.Update(&seen, 1, kSensor, kBase, k * kScan);
    if (k >= 40) worst_v = std::max(worst_v, memory.obstacles()[0].v_W.norm());
  }
  EXPECT_LT(worst_v, 0.05);
  EXPECT_GT(worst_v, 0.0) << "the filter does estimate";
}

TEST(ObstacleTracking, TwoClosePostsStayTwo) {
  // Overlapping circles (centres 0.25 m apart, radii 0.15 m with inflation), one still, one
  // moving past it; both near the base, where the static memory would let one refresh the
  // other.
  ObstacleMemoryConfig config = Tracking();
  config.keep_within_m = 3.0;
  ObstacleMemory memory(config);
  const MovingPost still{Eigen::Vector2d(2.0, -0.125), Eigen::Vector2d::Zero(), 0.15};
  const MovingPost mover{Eigen::Vector2d(2.6, 0.125), Eigen::Vector2d(-0.3, 0.0), 0.15};
  std::mt19937 rng(11);
  for (int k = 0; k <= 160; ++k) {  // the mover passes the still post at t = 2 s
    const double t = k * kScan;
    const std::vector<CircleObstacle> seen = {mover.At(t, &rng), still.At(t, &rng)};
    memory.Update(seen.data(), 2, kSensor, kBase, t);
    if (k < 4) continue;
    ASSERT_EQ(memory.size(), 2) << "t = " << t;
    if (k < 40) continue;
    // Each track follows its own post, whichever order the scan lists them in.
    for (int i = 0; i < 2; ++i) {
      const CircleObstacle& o = memory.obstacles()[i];
      const bool is_mover = o.p_W.y() > 0.0;
      const MovingPost& truth = is_mover ? mover : still;
      EXPECT_LT((o.p_W - (truth.p0 + t * truth.v)).norm(), 0.03) << "t = " << t;
      EXPECT_LT((o.v_W - truth.v).norm(), 0.06) << "t = " << t;
    }
  }
}

TEST(ObstacleTracking, CrossingPostsKeepTheirTracks) {
  // Two posts on parallel lines 0.2 m apart (inside the association gate), passing each other
  // at 0.6 m/s relative speed; the scan lists them in a random order.
  ObstacleMemory memory(Tracking());
  const MovingPost a{Eigen::Vector2d(1.4, 0.1), Eigen::Vector2d(0.3, 0.0)};
  const MovingPost b{Eigen::Vector2d(2.6, -0.1), Eigen::Vector2d(-0.3, 0.0)};
  std::mt19937 rng(5);
  for (int k = 0; k <= 160; ++k) {  // they cross at t = 2 s
    const double t = k * kScan;
    std::vector<CircleObstacle> seen = {a.At(t, &rng), b.At(t, &rng)};
    if (rng() % 2) std::swap(seen[0], seen[1]);
    memory.Update(seen.data(), 2, kSensor, kBase, t);
    if (k < 4) continue;
    ASSERT_EQ(memory.size(), 2);
    if (k < 40) continue;
    for (int i = 0; i < 2; ++i) {
      const CircleObstacle& o = memory.obstacles()[i];
      const MovingPost& truth = o.p_W.y() > 0.0 ? a : b;
      // A swap would show as a velocity of the wrong sign at the other post's place.
      EXPECT_LT((o.v_W - truth.v).norm(), 0.06) << "t = " << t;
      EXPECT_LT((o.p_W - (truth.p0 + t * truth.v)).norm(), 0.03) << "t = " << t;
    }
  }
}

TEST(ObstacleTracking, PredictsATrackOutOfViewThenHoldsIt) {
  ObstacleMemory memory(Tracking());
  // Moving from ahead-left to behind the sensor (bearing beyond 90 deg at x < 0).
  const MovingPost post{Eigen::Vector2d(0.6, 1.0), Eigen::Vector2d(-0.4, 0.0)};
  std::mt19937 rng(2);
  double t = 0.0;
  for (int k = 0; t < 1.4; ++k) {  // seen while x > 0
    t = k * kScan;
    const CircleObstacle seen = post.At(t, &rng, 0.005);
    memory.Update(&seen, 1, kSensor, kBase, t);
  }
  const double t_last = t;
  ASSERT_EQ(memory.size(), 1);
  // Out of view, no scan shows it: predicted along its velocity for tracking.predict_s.
  memory.Update(nullptr, 0, kSensor, kBase, t_last + 1.5);
  ASSERT_EQ(memory.size(), 1);
  const Eigen::Vector2d truth = post.p0 + (t_last + 1.5) * post.v;
  EXPECT_LT((memory.obstacles()[0].p_W - truth).norm(), 0.05);
  EXPECT_LT((memory.obstacles()[0].v_W - post.v).norm(), 0.05);
  // Past tracking.predict_s (2 s) it is held, and said to be still.
  memory.Update(nullptr, 0, kSensor, kBase, t_last + 5.0);
  const Eigen::Vector2d held = post.p0 + (t_last + 2.0) * post.v;
  EXPECT_LT((memory.obstacles()[0].p_W - held).norm(), 0.06);
  EXPECT_EQ(memory.obstacles()[0].v_W, Eigen::Vector2d::Zero());
}

TEST(ObstacleTracking, OffLeavesTheVelocityZero) {
  ObstacleMemory memory(Plain(8, 5.0));
  const MovingPost post{Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(-0.3, 0.0)};
  std::mt19937 rng(1);
  for (int k = 0; k < 40; ++k) {
    const CircleObstacle seen = post.At(k * kScan, &rng);
    memory.Update(&seen, 1, kSensor, kBase, k * kScan);
  }
  ASSERT_EQ(memory.size(), 1);
  EXPECT_EQ(memory.obstacles()[0].v_W, Eigen::Vector2d::Zero());
}

TEST(ObstacleTracking, UpdateAllocatesNothing) {
  ObstacleMemoryConfig config = Tracking();
  config.keep_within_m = 3.0;
  ObstacleMemory memory(config);
  constexpr int kScans = 30;
  std::vector<std::vector<CircleObstacle>> scans(kScans);
  std::mt19937 rng(9);
  for (int i = 0; i < 24; ++i) {  // more than the capacity: fresh ones beyond it are dropped
    const MovingPost p{Eigen::Vector2d(1.0 + 0.3 * i, -1.0 + 0.1 * i), Eigen::Vector2d(-0.2, 0.1)};
    for (int k = 0; k < kScans; ++k) scans[k].push_back(p.At(k * kScan, &rng));
  }
  const long before = test::AllocationCount();
  for (int k = 0; k < kScans; ++k) {
    // A lost scan now and then, once the tracks are confirmed: they are kept (near).
    const int n = k > 10 && k % 7 == 0 ? 0 : static_cast<int>(scans[k].size());
    memory.Update(scans[k].data(), n, kSensor, kBase, k * kScan);
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_GT(memory.size(), 0);
}

}  // namespace
}  // namespace mm::control
