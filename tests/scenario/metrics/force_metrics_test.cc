#include "mm/scenario/metrics/force_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

// A tick with the desired, measured and true pressing forces (N) and, for the surface, the
// true and desired EE positions in x-y.
TickRecord ForceTick(double t, double f_desired, double f_measured, double f_true,
                     const Eigen::Vector2d& p_xy = Eigen::Vector2d::Zero(),
                     const Eigen::Vector2d& p_des_xy = Eigen::Vector2d::Zero()) {
  TickRecord tick;
  tick.t = t;
  tick.f_desired_N = f_desired;
  tick.f_measured_N = f_measured;
  tick.f_table_N = f_true;
  tick.ee.p.head<2>() = p_xy;
  tick.ee_desired.p.head<2>() = p_des_xy;
  return tick;
}

TEST(ForceStepMetrics, SteadyStateSettlingAndOvershootOfASyntheticResponse) {
  // Steps 0 -> 10 N at t = 0 and 10 -> 20 N at t = 5; first-order response with time constant
  // 0.5 s from the previous value, plus a bump of 3 N over 20 N around t = 8.
  ForceStepMetrics metrics({0.0, 5.0}, {10.0, 20.0}, 10.0, 1.0, 1.0);
  const double dt = 0.008;
  for (int k = 0; k < 1250; ++k) {
    const double t = k * dt;
    double f =
        t < 5.0 ? 10.0 * (1.0 - std::exp(-t / 0.5)) : 20.0 - 10.0 * std::exp(-(t - 5.0) / 0.5);
    if (t > 7.9 && t < 8.1) f += 3.0;
    const double fd = t < 5.0 ? 10.0 : 20.0;
    metrics.Add(ForceTick(t, fd, f + 0.2, f));  // the "sensor" reads 0.2 N high
  }
  const Metrics m = metrics.Finish();
  EXPECT_EQ(Get(m, "step0_fd_N"), 10.0);
  EXPECT_NEAR(Get(m, "step0_ss_err_N"), 0.2, 0.01);
  EXPECT_NEAR(Get(m, "step0_ss_err_true_N"), 0.0, 0.01);
  // Within 1 N of 10 N once 10 e^(-t/0.5) <= 1: t = 0.5 ln 10 = 1.151 s.
  EXPECT_NEAR(Get(m, "step0_settle_s"), 0.5 * std::log(10.0), 0.01);
  EXPECT_NEAR(Get(m, "step0_overshoot_N"), 0.0, 1e-9);
  // The bump leaves the band at 8.1 s: settled for good only after it.
  EXPECT_NEAR(Get(m, "step1_settle_s"), 3.1, 0.01);
  EXPECT_GT(Get(m, "step1_overshoot_N"), 2.9);
  EXPECT_NEAR(Get(m, "max_abs_ss_err_N"), 0.2, 0.01);
  EXPECT_GT(Get(m, "rms_force_err_true_N"), 0.5);
}

TEST(ForceStepMetrics, NeverSettledIsNaNAndBadStepsThrow) {
  ForceStepMetrics metrics({0.0}, {5.0}, 1.0);
  for (int k = 0; k < 125; ++k) metrics.Add(ForceTick(k * 0.008, 5.0, 0.0, 0.0));
  const Metrics m = metrics.Finish();
  EXPECT_TRUE(std::isnan(Get(m, "step0_settle_s")));
  EXPECT_NEAR(Get(m, "step0_ss_err_true_N"), -5.0, 1e-12);
  EXPECT_TRUE(std::isnan(Get(m, "rms_force_err_N")));  // never in contact
  EXPECT_THROW(ForceStepMetrics({0.0, 0.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(ForceStepMetrics({0.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
}

TEST(SurfaceMetrics, PathErrorIgnoresTimingTrackingErrorDoesNot) {
  // A unit circle; the "EE" runs 1 cm outside it and a quarter turn behind.
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2.0 * M_PI * i / 1000;
    circle.emplace_back(std::cos(a), std::sin(a));
  }
  SurfaceMetrics metrics(10.0, 2, circle);
  EXPECT_NEAR(metrics.PathDistance(Eigen::Vector2d(0.0, 1.5)), 0.5, 1e-4);
  for (int k = 0; k < 2500; ++k) {
    const double t = k * 0.008, a = 2.0 * M_PI * t / 10.0;
    const Eigen::Vector2d des(std::cos(a), std::sin(a));
    const Eigen::Vector2d ee = 1.01 * Eigen::Vector2d(std::cos(a - 0.1), std::sin(a - 0.1));
    metrics.Add(ForceTick(t, t < 10.0 ? 10.0 : 20.0, t < 10.0 ? 11.0 : 20.5, 10.0, ee, des));
  }
  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "lap0_rms_path_err_mm"), 10.0, 0.1);
  EXPECT_GT(Get(m, "lap0_rms_xy_track_err_mm"), 90.0);
  EXPECT_NEAR(Get(m, "lap0_rms_force_err_N"), 1.0, 1e-9);
  EXPECT_NEAR(Get(m, "lap1_rms_force_err_N"), 0.5, 1e-9);
  EXPECT_NEAR(Get(m, "lap1_fd_N"), 20.0, 1e-9);
  EXPECT_NEAR(Get(m, "max_lap_rms_force_err_N"), 1.0, 1e-9);
}

}  // namespace
}  // namespace mm::scenario
