#include "mm/scenario/metrics/push_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

// A tick with the true barrel and EE positions and the measured EE force, in x-y.
TickRecord PushTick(double t, const Eigen::Vector2d& barrel_xy, const Eigen::Vector2d& ee_xy,
                    const Eigen::Vector2d& f_xy) {
  TickRecord tick;
  tick.t = t;
  tick.barrel.p.head<2>() = barrel_xy;
  tick.ee.p.head<2>() = ee_xy;
  tick.w_measured.head<2>() = f_xy;
  return tick;
}

// A scripted push along x toward (3, 0): the barrel strays to y = 0.2 after t = 8 s, the contact
// drops for 0.5 s, then the barrel comes back across y = 0.
TEST(PushMetrics, ScriptedPushWithAPerturbation) {
  PushMetrics metrics(Eigen::Vector2d(3.0, 0.0), 5.0, 8.0);
  const double dt = 0.008;
  for (int k = 0; k <= 2500; ++k) {
    const double t = k * dt;
    const double x_ee = std::min(3.0, 0.15 * t);
    double y = 0.0;
    if (t > 8.0) y = 0.2 * std::sin(M_PI * (t - 8.0) / 8.0);  // up to 0.2, back below 0 at 16 s
    const bool contact = !(t >= 8.2 && t < 8.7);
    metrics.Add(PushTick(t, Eigen::Vector2d(x_ee + 0.28, y), Eigen::Vector2d(x_ee, 0.0),
                         contact ? Eigen::Vector2d(30.0, 1.0) : Eigen::Vector2d(2.0, 1.0)));
  }
  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "arrival_s"), 20.0, 0.01);
  EXPECT_NEAR(Get(m, "barrel_goal_dist_at_arrival_m"), std::hypot(0.28, 0.2 * std::sin(1.5 * M_PI)),
              0.01);
  EXPECT_NEAR(Get(m, "contact_lost_after_s"), 0.2, 0.01);
  EXPECT_NEAR(Get(m, "regain_contact_s"), 0.7, 0.01);
  EXPECT_NEAR(Get(m, "max_lateral_after_perturbation_m"), 0.2, 1e-3);
  EXPECT_EQ(Get(m, "recrossed_y0"), 1.0);
  EXPECT_NEAR(Get(m, "contact_fraction"), 1.0 - 0.5 / 20.0, 0.002);
}

TEST(PushMetrics, NoPerturbationAndNoLoss) {
  PushMetrics none(Eigen::Vector2d(3.0, 0.0), 5.0, -1.0);
  none.Add(
      PushTick(0.0, Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()));
  const Metrics a = none.Finish();
  EXPECT_TRUE(std::isnan(Get(a, "regain_contact_s")));
  EXPECT_TRUE(std::isnan(Get(a, "arrival_s")));
  EXPECT_EQ(Get(a, "recrossed_y0"), 0.0);
  PushMetrics kept(Eigen::Vector2d(3.0, 0.0), 5.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    kept.Add(PushTick(k * 0.008, Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d::Zero(),
                      Eigen::Vector2d(10.0, 0.0)));
  }
  const Metrics b = kept.Finish();
  EXPECT_EQ(Get(b, "contact_lost_after_s"), 0.0);
  EXPECT_EQ(Get(b, "regain_contact_s"), 0.0);
  EXPECT_EQ(Get(b, "contact_fraction"), 1.0);
}

}  // namespace
}  // namespace mm::scenario
