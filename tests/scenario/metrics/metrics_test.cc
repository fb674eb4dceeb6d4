#include "mm/scenario/metrics/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/metrics_lookup.h"

namespace mm::scenario {
namespace {

using ::mm::test::Get;

TickRecord TrackingTick(double pos_err_m, double ori_err_rad,
                        const control::ControllerOutput& out) {
  TickRecord tick;
  tick.pos_err_m = pos_err_m;
  tick.ori_err_rad = ori_err_rad;
  tick.output = &out;
  return tick;
}

TEST(TrackingMetrics, RmsMaxMeansAndHealthOfThreeTicks) {
  TrackingMetrics metrics;
  control::ControllerOutput out;
  out.qp1_solved = true;
  out.qp1_status = control::QpStatus::kOptimal;
  out.u = control::Vector9d::Zero();
  out.u[0] = 3.0;
  out.u[1] = 4.0;  // |u| = 5
  out.manipulability = 0.2;
  out.qp1_iterations = 2;
  metrics.Add(TrackingTick(0.001, 0.1, out));
  out.num_obstacle_rows = 2;
  out.qp2_iterations = 3;  // 2 + 3 = 5 iterations this tick
  out.qp1_status = control::QpStatus::kInfeasible;  // the solver failed: a QP failure
  out.fallback = control::Fallback::kZeroCommand;
  metrics.Add(TrackingTick(0.002, 0.2, out));
  out.qp1_solved = false;  // the watchdog stopped the robot: no QP, so no QP failure
  out.qp1_status = control::QpStatus::kBadInput;
  out.u.setZero();
  out.num_obstacle_rows = 0;
  out.fallback = control::Fallback::kSafeStop;
  out.qp1_iterations = out.qp2_iterations = 0;
  metrics.Add(TrackingTick(0.002, 0.2, out));

  const Metrics m = metrics.Finish();
  EXPECT_NEAR(Get(m, "rms_pos_err_mm"), std::sqrt((1.0 + 4.0 + 4.0) / 3.0), 1e-12);
  EXPECT_NEAR(Get(m, "max_pos_err_mm"), 2.0, 1e-12);
  EXPECT_NEAR(Get(m, "rms_ori_err_rad"), std::sqrt((0.01 + 0.04 + 0.04) / 3.0), 1e-12);
  EXPECT_NEAR(Get(m, "max_ori_err_rad"), 0.2, 1e-12);
  EXPECT_NEAR(Get(m, "mean_effort"), 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(Get(m, "mean_manipulability"), 0.2, 1e-12);
  EXPECT_EQ(Get(m, "qp_failures"), 1.0);
  EXPECT_EQ(Get(m, "fallback_ticks"), 2.0);
  EXPECT_EQ(Get(m, "watchdog_stop_ticks"), 1.0);
  EXPECT_EQ(Get(m, "obstacle_row_ticks"), 1.0);
  EXPECT_NEAR(Get(m, "mean_qp_iterations"), 7.0 / 3.0, 1e-12);
  EXPECT_EQ(Get(m, "max_qp_iterations"), 5.0);
  EXPECT_EQ(Get(m, "ticks"), 3.0);
  EXPECT_EQ(metrics.ticks(), 3);
  EXPECT_EQ(metrics.qp_failures(), 1);
  EXPECT_EQ(metrics.health().watchdog_stops(), 1);
}

TEST(TrackingMetrics, NoTicksGiveZerosNotNaN) {
  const Metrics m = TrackingMetrics().Finish();
  for (const auto& [name, value] : m) EXPECT_EQ(value, 0.0) << name;
}

TEST(SimHealthMetrics, CountsNonFiniteCommandsAndTakesTheRunsWarnings) {
  SimHealthMetrics metrics;
  control::ControllerOutput out;
  metrics.Add(TrackingTick(0.0, 0.0, out));
  out.u[4] = std::nan("");
  metrics.Add(TrackingTick(0.0, 0.0, out));
  EndRecord end;
  end.mujoco_warnings = 3;
  metrics.End(end);
  const Metrics m = metrics.Finish();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].first, "non_finite_ticks");
  EXPECT_EQ(m[0].second, 1.0);
  EXPECT_EQ(m[1].first, "mujoco_warnings");
  EXPECT_EQ(m[1].second, 3.0);
}

TEST(RotationAngle, IsTheAngleOfTheRelativeRotationAndIgnoresTheQuaternionSign) {
  const control::Quaterniond a(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const control::Quaterniond b(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(RotationAngle(a, b), 0.8, 1e-12);
  const control::Quaterniond minus_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(RotationAngle(a, minus_b), 0.8, 1e-12);
  EXPECT_NEAR(RotationAngle(a, a), 0.0, 1e-12);
  const control::Quaterniond c(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 2, 2).normalized()));
  EXPECT_NEAR(RotationAngle(c, control::Quaterniond::Identity()), 3.0, 1e-12);
}

}  // namespace
}  // namespace mm::scenario
