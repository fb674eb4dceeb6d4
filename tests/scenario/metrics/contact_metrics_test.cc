// The contact metric's counting of what the probe reported.
#include "mm/scenario/metrics/contact_metrics.h"

#include <gtest/gtest.h>

namespace mm::scenario {
namespace {

TEST(ContactMetrics, CountsContactsAsTheyBeginAndTheTicksInContact) {
  ContactMetrics metrics(true);
  TickRecord tick;
  for (const int contacts : {0, 2, 2, 0, 1, 0}) {
    tick.obstacle_contacts = contacts;
    tick.arm_clearance_m = contacts > 0 ? -0.002 * contacts : 0.05;
    metrics.Add(tick);
  }
  const Metrics out = metrics.Finish();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].first, "contacts_with_obstacles");
  EXPECT_EQ(out[0].second, 2.0);
  EXPECT_EQ(out[1].second, 3.0);
  EXPECT_EQ(out[2].first, "min_arm_clearance_m");
  EXPECT_DOUBLE_EQ(out[2].second, -0.004);
  EXPECT_EQ(ContactMetrics(false).Finish().size(), 2u);  // no posts: no clearance
}

}  // namespace
}  // namespace mm::scenario
