#include "mm/control/obstacle_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mm::control {
namespace {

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
  ObstacleMemoryConfig negative = Plain(-1, 5.0);
  EXPECT_EQ(ObstacleMemory(negative).capacity(), 0);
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

}  // namespace
}  // namespace mm::control
