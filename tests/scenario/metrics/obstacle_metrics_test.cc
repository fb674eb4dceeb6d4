#include "mm/scenario/metrics/obstacle_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;
using ::mm::test::Has;

// A tick with the probe's sample for given per-post and chassis clearances.
TickRecord Tick(const std::vector<double>& per_post, double chassis) {
  TickRecord tick;
  tick.post_clearances_m = per_post.data();
  tick.chassis_clearance_m = chassis;
  tick.clearance_m = std::numeric_limits<double>::infinity();
  for (double d : per_post) tick.clearance_m = std::min(tick.clearance_m, d);
  return tick;
}

TEST(ClearanceMetrics, MinimaPerPostViolationsAndTheChassisBox) {
  ClearanceMetrics metrics(2, 0.3);
  const std::vector<double> far = {1.4, 2.4}, near = {0.2, 3.6};
  metrics.Add(Tick(far, 1.0));
  metrics.Add(Tick(near, 0.3035));
  const Metrics m = metrics.Finish();
  EXPECT_EQ(Get(m, "min_clearance_m"), 0.2);
  EXPECT_EQ(Get(m, "min_clearance_0_m"), 0.2);
  EXPECT_EQ(Get(m, "min_clearance_1_m"), 2.4);
  EXPECT_EQ(Get(m, "clearance_violation_ticks"), 1.0);  // 0.2 m < d_s = 0.3 m
  EXPECT_EQ(Get(m, "min_chassis_clearance_m"), 0.3035);
  EXPECT_EQ(Get(m, "chassis_violation_ticks"), 0.0);  // 0.3035 m >= d_s
  EXPECT_EQ(m.size(), 6u);
  EXPECT_FALSE(Has(m, "min_clearance_2_m"));
}

TEST(ClearanceMetrics, TheChassisCountsItsOwnViolations) {
  ClearanceMetrics metrics(1, 0.3);
  const std::vector<double> clear = {0.5};
  metrics.Add(Tick(clear, 0.25));  // the box's corner nearer than d_s, the circle not
  metrics.Add(Tick(clear, -0.01));
  const Metrics m = metrics.Finish();
  EXPECT_EQ(Get(m, "clearance_violation_ticks"), 0.0);
  EXPECT_EQ(Get(m, "chassis_violation_ticks"), 2.0);
  EXPECT_EQ(Get(m, "min_chassis_clearance_m"), -0.01);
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
