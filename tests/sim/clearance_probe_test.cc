// The ground-truth clearance of the base circle and the chassis box to the posts, where they
// are at the tick's time.
#include "mm/sim/clearance_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace mm::sim {
namespace {

ObstacleConfig Post(double x, double y, double r) {
  ObstacleConfig post;
  post.position_m = Eigen::Vector2d(x, y);
  post.radius_m = r;
  return post;
}

const Eigen::Vector2d kChassisHalf(0.48, 0.3965);

TEST(PostClearance, IsTheGapBetweenTheBaseCircleAndThePost) {
  EXPECT_NEAR(PostClearance(Post(2.0, 0.0, 0.1), 0.5, Eigen::Vector2d::Zero(), 0.0), 1.4, 1e-12);
  EXPECT_NEAR(PostClearance(Post(0.0, 1.0, 0.2), 0.5, Eigen::Vector2d(0.0, 0.5), 0.0), -0.2, 1e-12);
}

TEST(ClearanceProbe, NearestPerPostAndTheChassisBox) {
  ClearanceProbe probe({Post(2.0, 0.0, 0.1), Post(0.0, 1.0, 0.2)}, 0.5, kChassisHalf);
  const ClearanceSample& s = probe.Measure(Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(s.per_post_m.size(), 2u);
  EXPECT_NEAR(s.per_post_m[0], 1.4, 1e-12);
  EXPECT_NEAR(s.per_post_m[1], 0.3, 1e-12);
  EXPECT_NEAR(s.nearest_m, 0.3, 1e-12);
  EXPECT_NEAR(s.chassis_m, 1.0 - 0.3965 - 0.2, 1e-12);  // the box's side faces the second post
  // Turned by 90 deg, 0.8 m from the first post: the box's side (0.3965) faces it.
  const ClearanceSample& turned = probe.Measure(Eigen::Vector3d(1.2, 0.0, M_PI / 2), 0.0);
  EXPECT_NEAR(turned.per_post_m[0], 0.2, 1e-12);
  EXPECT_NEAR(turned.chassis_m, 0.8 - 0.3965 - 0.1, 1e-12);
}

TEST(ClearanceProbe, TheChassisCornerReachesFartherThanTheBaseCircle) {
  ClearanceProbe probe({Post(1.0, 1.0, 0.1)}, 0.5, kChassisHalf);
  const ClearanceSample& s = probe.Measure(Eigen::Vector3d::Zero(), 0.0);
  // The box corner (0.48, 0.3965) to the post centre (1, 1), minus its radius.
  EXPECT_NEAR(s.chassis_m, std::hypot(0.52, 0.6035) - 0.1, 1e-12);
  EXPECT_NEAR(s.nearest_m, std::sqrt(2.0) - 0.6, 1e-12);
}

// A moving post is measured where it is at the tick's time (sim/obstacle_motion.h).
TEST(ClearanceProbe, AMovingPostIsWhereItIsAtTheTicksTime) {
  ObstacleConfig post = Post(3.0, 0.0, 0.1);
  post.velocity_mps = Eigen::Vector2d(-0.5, 0.0);  // at x = 1.0 at t = 4 s
  EXPECT_NEAR(PostClearance(post, 0.5, Eigen::Vector2d::Zero(), 0.0), 2.4, 1e-12);
  EXPECT_NEAR(PostClearance(post, 0.5, Eigen::Vector2d::Zero(), 4.0), 0.4, 1e-12);
  ClearanceProbe probe({post}, 0.5, kChassisHalf);
  const ClearanceSample& s = probe.Measure(Eigen::Vector3d::Zero(), 4.6);  // at x = 0.7
  EXPECT_NEAR(s.nearest_m, 0.1, 1e-12);
  EXPECT_NEAR(s.chassis_m, 0.7 - 0.48 - 0.1, 1e-12);
}

TEST(ClearanceProbe, WithoutPostsEverythingIsInfinite) {
  ClearanceProbe probe({}, 0.5, kChassisHalf);
  const ClearanceSample& s = probe.Measure(Eigen::Vector3d::Zero(), 0.0);
  EXPECT_EQ(s.nearest_m, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.chassis_m, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(s.per_post_m.empty());
}

}  // namespace
}  // namespace mm::sim
