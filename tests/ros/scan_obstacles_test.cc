// The controller node's obstacles from a published scan against `mmsim run`'s perception on the
// same ticks: the same circles (to the float32 rounding of LaserScan's ranges), the same scan
// stamps, a repeated scan not taken twice, and no allocation per tick.
#include "ros/scan_obstacles.h"

#include <gtest/gtest.h>

#include <string>

#include "common/allocation_counter.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/experiment/run_configs.h"
#include "ros/messages.h"

namespace mm::ros {
namespace {

TEST(ScanObstacles, MatchTheExperimentsPerception) {
  scenario::Scenario s = scenario::LoadScenarioFile(std::string(MMSIM_SOURCE_DIR) +
                                                    "/scenarios/paper/fig8_slalom_wide_gates.yaml");
  s.duration_s = 4.0;  // the first two posts in view
  const scenario::RunConfigs configs = scenario::DeriveRunConfigs(s);
  scenario::Experiment e(s, "");
  ScanObstacles obstacles(scenario::PerceptionOf(s, configs), configs.controller.watchdog);
  sensor_msgs::LaserScan msg;
  control::VectorNd u_prev = control::VectorNd::Zero(9);
  int most_seen = 0;
  long allocations = 0;
  while (!e.done()) {
    const control::ControllerInput& theirs = e.Sense();
    control::ControllerInput ours;
    ours.t = theirs.t;
    ours.q = theirs.q;
    ours.stamp = theirs.stamp;
    ToLaserScan(*e.scan(), &msg);
    const long before = test::AllocationCount();
    obstacles.Update(msg, e.dt(), u_prev, &ours);
    if (e.tick() > 0) allocations += test::AllocationCount() - before;
    ASSERT_EQ(ours.num_obstacles, theirs.num_obstacles) << "t = " << theirs.t;
    EXPECT_EQ(ours.stamp.obstacles, theirs.stamp.obstacles) << "t = " << theirs.t;
    for (int i = 0; i < ours.num_obstacles; ++i) {
      EXPECT_LT((ours.obstacles[i].p_W - theirs.obstacles[i].p_W).norm(), 1e-5) << theirs.t;
      EXPECT_NEAR(ours.obstacles[i].r, theirs.obstacles[i].r, 1e-5) << theirs.t;
    }
    most_seen = std::max(most_seen, ours.num_obstacles);
    e.Tick();
    u_prev = e.last_record().output->u;
  }
  EXPECT_GE(most_seen, 2);
  EXPECT_EQ(allocations, 0) << "ScanObstacles::Update allocated";
}

}  // namespace
}  // namespace mm::ros
