#include "mm/scenario/metrics/obstacle_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::Has;

sim::ObstacleConfig Post(double x, double y, double r) {
  sim::ObstacleConfig post;
  post.position_m = Eigen::Vector2d(x, y);
  post.radius_m = r;
  return post;
}

TickRecord BaseAt(const std::vector<sim::ObstacleConfig>& posts, double x, double y, double yaw,
                  double base_radius) {
  TickRecord tick;
  tick.q.head<3>() << x, y, yaw;
  tick.clearance_m = NearestPostClearance(posts, base_radius, Eigen::Vector2d(x, y), tick.t);
  return tick;
}

TEST(PostClearance, IsTheGapBetweenTheBaseCircleAndThePost) {
  const std::vector<sim::ObstacleConfig> posts = {Post(2.0, 0.0, 0.1), Post(0.0, 1.0, 0.2)};
  EXPECT_NEAR(PostClearance(posts[0], 0.5, Eigen::Vector2d::Zero(), 0.0), 1.4, 1e-12);
  EXPECT_NEAR(NearestPostClearance(posts, 0.5, Eigen::Vector2d::Zero(), 0.0), 0.3, 1e-12);
  EXPECT_EQ(NearestPostClearance({}, 0.5, Eigen::Vector2d::Zero(), 0.0),
            std::numeric_limits<double>::infinity());
}

TEST(ClearanceMetrics, MinimaPerPostViolationsAndTheChassisBox) {
  const std::vector<sim::ObstacleConfig> posts = {Post(2.0, 0.0, 0.1), Post(-3.0, 0.0, 0.1)};
  ClearanceMetrics metrics(posts, 0.5, 0.3, Eigen::Vector2d(0.48, 0.3965));
  metrics.Add(BaseAt(posts, 0.0, 0.0, 0.0, 0.5));
  // Turned by 90 deg 0.8 m from the first post: the box's side (0.3965) faces it.
  metrics.Add(BaseAt(posts, 1.2, 0.0, M_PI / 2, 0.5));
  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "min_clearance_m"), 0.2, 1e-12);
  EXPECT_NEAR(Get(m, "min_clearance_0_m"), 0.2, 1e-12);
  EXPECT_NEAR(Get(m, "min_clearance_1_m"), 2.4, 1e-12);
  EXPECT_EQ(Get(m, "clearance_violation_ticks"), 1.0);
  EXPECT_NEAR(Get(m, "min_chassis_clearance_m"), 0.8 - 0.3965 - 0.1, 1e-12);
  EXPECT_EQ(Get(m, "chassis_violation_ticks"), 0.0);  // 0.3035 m >= d_s = 0.3 m
  EXPECT_EQ(m.size(), 6u);
  EXPECT_FALSE(Has(m, "min_clearance_2_m"));
}

TEST(ClearanceMetrics, TheChassisCornerReachesFartherThanTheBaseCircle) {
  const std::vector<sim::ObstacleConfig> posts = {Post(1.0, 1.0, 0.1)};
  ClearanceMetrics metrics(posts, 0.5, 0.3, Eigen::Vector2d(0.48, 0.3965));
  metrics.Add(BaseAt(posts, 0.0, 0.0, 0.0, 0.5));
  const Metrics m = metrics.Finish();
  // The box corner (0.48, 0.3965) to the post centre (1, 1), minus its radius.
  EXPECT_NEAR(Get(m, "min_chassis_clearance_m"), std::hypot(0.52, 0.6035) - 0.1, 1e-12);
  EXPECT_NEAR(Get(m, "min_clearance_m"), std::sqrt(2.0) - 0.6, 1e-12);
}

// A moving post is measured where it is at the tick's time (sim/obstacle_motion.h), by the
// clearance, the chassis clearance and the violation count alike.
TEST(ClearanceMetrics, AMovingPostIsWhereItIsAtTheTicksTime) {
  std::vector<sim::ObstacleConfig> posts = {Post(3.0, 0.0, 0.1)};
  posts[0].velocity_mps = Eigen::Vector2d(-0.5, 0.0);  // at x = 1.0 at t = 4 s
  EXPECT_NEAR(PostClearance(posts[0], 0.5, Eigen::Vector2d::Zero(), 0.0), 2.4, 1e-12);
  EXPECT_NEAR(PostClearance(posts[0], 0.5, Eigen::Vector2d::Zero(), 4.0), 0.4, 1e-12);
  ClearanceMetrics metrics(posts, 0.5, 0.3, Eigen::Vector2d(0.48, 0.3965));
  TickRecord tick = BaseAt(posts, 0.0, 0.0, 0.0, 0.5);  // t = 0: 2.4 m
  metrics.Add(tick);
  tick.t = 4.6;  // the post at x = 0.7: 0.1 m from the base circle, 0.12 m from the box
  tick.clearance_m = NearestPostClearance(posts, 0.5, Eigen::Vector2d::Zero(), tick.t);
  metrics.Add(tick);
  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "min_clearance_m"), 0.1, 1e-12);
  EXPECT_NEAR(Get(m, "min_chassis_clearance_m"), 0.7 - 0.48 - 0.1, 1e-12);
  EXPECT_EQ(Get(m, "clearance_violation_ticks"), 1.0);
}

TEST(PerceptionMetrics, CountsScansAndAveragesTheObstaclesSeen) {
  PerceptionMetrics metrics;
  EXPECT_EQ(Get(metrics.Finish(), "mean_obstacles_seen"), 0.0);
  const int seen[] = {1, 2, 3, 0};
  for (int k = 0; k < 4; ++k) {
    TickRecord tick;
    tick.new_scan = k % 2 == 0;
    tick.obstacles_seen = seen[k];
    metrics.Add(tick);
  }
  const Metrics m = metrics.Finish();
  EXPECT_EQ(Get(m, "lidar_scans"), 2.0);
  EXPECT_EQ(Get(m, "mean_obstacles_seen"), 1.5);
}

}  // namespace
}  // namespace mm::scenario
