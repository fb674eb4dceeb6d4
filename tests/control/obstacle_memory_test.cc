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

// The sensor at the origin looking along +x; +-90 deg counts as "in view".
constexpr double kHalfAngle = M_PI / 2;
const Vector3d kSensor = Vector3d::Zero();

TEST(ObstacleMemory, KeepsWhatTheScanCannotSeeAndDropsWhatItCan) {
  ObstacleMemory memory(8);
  const std::vector<CircleObstacle> first = {Circle(1.0, 0.0, 0.1), Circle(-1.0, 0.0, 0.1)};
  EXPECT_EQ(memory.Update(first.data(), 2, kSensor, 0.0, kHalfAngle, 10.0), 2);
  // The next scan sees nothing: the one ahead is gone, the one behind is out of view and kept.
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, 1.0, kHalfAngle, 10.0), 1);
  EXPECT_EQ(memory.obstacles()[0].p_W, Eigen::Vector2d(-1.0, 0.0));
  // Turned around (yaw pi), the sensor sees it: dropped.
  EXPECT_EQ(memory.Update(nullptr, 0, Vector3d(0.0, 0.0, M_PI), 2.0, kHalfAngle, 10.0), 0);
}

TEST(ObstacleMemory, ForgetsAfterMemorySAndWithoutMemoryKeepsOnlyTheFresh) {
  ObstacleMemory memory(8);
  const CircleObstacle behind = Circle(-1.0, 0.0, 0.1);
  memory.Update(&behind, 1, kSensor, 0.0, kHalfAngle, 5.0);
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, 5.0, kHalfAngle, 5.0), 1);  // seen 5 s ago
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, 5.1, kHalfAngle, 5.0), 0);
  ObstacleMemory none(8);
  none.Update(&behind, 1, kSensor, 0.0, kHalfAngle, 0.0);
  EXPECT_EQ(none.Update(nullptr, 0, kSensor, 0.1, kHalfAngle, 0.0), 0);
}

TEST(ObstacleMemory, AnOverlappingFreshCircleRefreshesAKeptOneUnlessItIsSmaller) {
  ObstacleMemory memory(8);
  const CircleObstacle behind = Circle(-1.0, 0.0, 0.2);
  memory.Update(&behind, 1, kSensor, 0.0, kHalfAngle, 5.0);
  // A partial view of the same post: smaller, overlapping. The kept circle stays, refreshed.
  const CircleObstacle partial = Circle(-1.1, 0.05, 0.1);
  EXPECT_EQ(memory.Update(&partial, 1, kSensor, 4.0, kHalfAngle, 5.0), 1);
  EXPECT_EQ(memory.obstacles()[0].r, 0.2);
  EXPECT_EQ(memory.Update(nullptr, 0, kSensor, 8.5, kHalfAngle, 5.0), 1) << "seen at 4 s";
  // A fuller view replaces it.
  const CircleObstacle fuller = Circle(-1.05, 0.0, 0.25);
  EXPECT_EQ(memory.Update(&fuller, 1, kSensor, 9.0, kHalfAngle, 5.0), 1);
  EXPECT_EQ(memory.obstacles()[0].r, 0.25);
  EXPECT_EQ(memory.obstacles()[0].p_W.x(), -1.05);
}

TEST(ObstacleMemory, HoldsAtMostItsCapacity) {
  ObstacleMemory memory(3);
  std::vector<CircleObstacle> fresh;
  for (int i = 0; i < 5; ++i) fresh.push_back(Circle(1.0 + i, 0.0, 0.1));
  EXPECT_EQ(memory.Update(fresh.data(), 5, kSensor, 0.0, kHalfAngle, 5.0), 3);
  EXPECT_EQ(memory.size(), 3);
  EXPECT_EQ(memory.obstacles()[2].p_W.x(), 3.0);
  EXPECT_EQ(ObstacleMemory(-1).capacity(), 0);
}

}  // namespace
}  // namespace mm::control
