#include "mm/scenario/metrics/travel_metrics.h"

#include <gtest/gtest.h>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

TEST(TravelMetrics, PathLengthOfTheBaseAndTheEndPoint) {
  TravelMetrics metrics(Eigen::Vector2d(0.0, 0.0));
  TickRecord tick;
  tick.q.head<2>() << 1.0, 0.0;
  metrics.Add(tick);
  tick.q.head<2>() << 1.0, 1.0;
  metrics.Add(tick);
  EndRecord end;
  end.q.head<2>() << 2.0, 1.0;  // the last step's travel is not in the ticks' path
  end.ee.p << 1.0, 2.0, 3.0;
  end.ee_desired.p << 1.0, 2.0, 3.001;
  metrics.End(end);
  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "base_distance_m"), 2.0, 1e-12);
  EXPECT_NEAR(Get(m, "base_dx_m"), 2.0, 1e-12);
  EXPECT_NEAR(Get(m, "final_pos_err_mm"), 1.0, 1e-9);
  EXPECT_EQ(Get(m, "final_ee_x_m"), 1.0);
  EXPECT_EQ(m.front().first, "final_pos_err_mm");
}

TEST(HumanForceMetrics, MeanMagnitudeOverTheTicks) {
  HumanForceMetrics metrics;
  EXPECT_EQ(Get(metrics.Finish(), "mean_human_force_N"), 0.0);
  TickRecord tick;
  tick.f_human_N << 3.0, 4.0, 0.0;
  metrics.Add(tick);
  tick.f_human_N.setZero();
  metrics.Add(tick);
  EXPECT_EQ(Get(metrics.Finish(), "mean_human_force_N"), 2.5);
}

}  // namespace
}  // namespace mm::scenario
