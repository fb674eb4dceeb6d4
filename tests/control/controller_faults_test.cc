// The controller's answer to bad inputs (watchdog.h): a safe stop at the acceleration limits
// when an input is stale, backing away when the FT sensor froze in contact, and the force
// bound of the admittance.
#include <gtest/gtest.h>

#include <cmath>

#include "common/default_robot.h"
#include "mm/control/controller.h"

namespace mm::control {
namespace {

constexpr double kDt = 0.008;

Vector9d Home() {
  Vector9d q;
  q << 0.0, 0.0, 0.0, 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  return q;
}

Pose EePose(const Vector9d& q) {
  KinematicsData data;
  ComputeKinematics(::mm::test::DefaultRobot(), q, &data);
  return data.X_WE;
}

ControllerInput Fresh(int k, const Vector9d& q) {
  ControllerInput in;
  in.t = k * kDt;
  in.stamp = {in.t, in.t, in.t, in.t};
  in.q = q;
  in.desired = EePose(Home());
  in.desired.p += Vector3d(0.5, 0.3, 0.0);  // far: the command saturates
  in.w_ee[0] = 0.5 * std::sin(k + 1.0);     // a live sensor's noise
  return in;
}

// The robot following u exactly for one period (the base command is in the base frame).
void Follow(const Vector9d& u, Vector9d* q) {
  const double c = std::cos((*q)[2]), s = std::sin((*q)[2]);
  (*q)[0] += (c * u[0] - s * u[1]) * kDt;
  (*q)[1] += (s * u[0] + c * u[1]) * kDt;
  q->tail<7>() += u.tail<7>() * kDt;
}

bool Within(const Vector9d& u, const VelocityBounds& b) {
  return (u.array() >= b.u_min.array()).all() && (u.array() <= b.u_max.array()).all();
}

TEST(ControllerFaults, AStaleBasePoseBrakesToRestAtTheAccelerationLimitsThenResumes) {
  ControllerConfig config;
  WholeBodyController controller(::mm::test::DefaultRobot(), config);
  Vector9d q = Home();
  int k = 0;
  for (; k < 20; ++k) Follow(controller.Update(Fresh(k, q)).u, &q);
  const Vector9d moving = controller.Update(Fresh(k++, q)).u;
  Follow(moving, &q);
  ASSERT_GT(moving.head<2>().norm(), 0.1);
  const double lost_at = k * kDt;
  const double detect_by = lost_at + config.watchdog.max_age_base_s + kDt;
  const double rest_by =
      detect_by + (moving.cwiseAbs().cwiseQuotient(config.watchdog.brake_accel)).maxCoeff();
  Vector9d u_prev = moving;
  double stopped_at = -1.0;
  for (; k * kDt < rest_by + 0.1; ++k) {
    ControllerInput in = Fresh(k, q);
    in.stamp.base = lost_at;
    const ControllerOutput& out = controller.Update(in);
    EXPECT_TRUE(Within(out.u, config.bounds)) << k;
    EXPECT_TRUE(out.u.allFinite());
    if (in.t > detect_by) {
      EXPECT_EQ(out.fallback, Fallback::kSafeStop) << k;
      EXPECT_TRUE(out.input_faults & kBaseStale);
      const Vector9d decel = (out.u - u_prev).cwiseAbs() / kDt;
      EXPECT_TRUE((decel.array() <= config.watchdog.brake_accel.array() + 1e-9).all()) << k;
      EXPECT_TRUE((out.u.cwiseAbs().array() <= u_prev.cwiseAbs().array()).all()) << k;
    }
    if (stopped_at < 0.0 && out.u.isZero(0.0)) stopped_at = in.t;
    u_prev = out.u;
    Follow(out.u, &q);
  }
  ASSERT_GE(stopped_at, 0.0);
  EXPECT_LE(stopped_at, rest_by + kDt);
  // Fresh again: the QP runs again.
  const ControllerOutput& back = controller.Update(Fresh(k, q));
  EXPECT_EQ(back.fallback, Fallback::kNone);
  EXPECT_EQ(back.input_faults, 0u);
  EXPECT_EQ(back.qp1_status, QpStatus::kOptimal);
}

ControllerConfig Admittance() {
  ControllerConfig config;
  config.task = TaskMode::kAdmittance;
  config.admittance.Kf = Matrix6d::Zero();
  config.admittance.Kf.topLeftCorner<3, 3>() = 0.005 * Matrix3d::Identity();
  config.admittance.Kp = Matrix6d::Identity();
  return config;
}

TEST(ControllerFaults, AFrozenFtSensorInContactBacksAwayAlongTheContactNormalThenHolds) {
  const ControllerConfig config = Admittance();
  WholeBodyController controller(::mm::test::DefaultRobot(), config);
  Vector9d q = Home();
  Vector6d frozen;
  frozen << 0.0, 0.0, -20.0, 0.0, 0.0, 0.0;  // the EE presses down with 20 N
  const int n = config.watchdog.freeze_samples;
  const int backing = static_cast<int>(
      std::ceil(config.watchdog.back_away_m / (config.watchdog.back_away_speed_mps * kDt)));
  for (int k = 0; k < n + backing + 5; ++k) {
    ControllerInput in = Fresh(k, q);
    in.desired = EePose(q);
    in.w_d << 0.0, 0.0, -20.0, 0.0, 0.0, 0.0;
    in.w_ee = frozen;
    const ControllerOutput& out = controller.Update(in);
    if (k < n) {
      EXPECT_EQ(out.fallback, Fallback::kNone) << k;
    } else if (k < n + backing - 1) {
      EXPECT_EQ(out.fallback, Fallback::kBackAway) << k;
      EXPECT_NEAR(out.V_ref[2], config.watchdog.back_away_speed_mps, 1e-12) << "up, off the table";
      EXPECT_NEAR(out.V_ref.head<2>().norm(), 0.0, 1e-12);
    } else if (k > n + backing) {  // the sum of the steps may take one more
      EXPECT_EQ(out.fallback, Fallback::kBackAway) << k;
      EXPECT_TRUE(out.V_ref.isZero(0.0)) << k << ": backed " << config.watchdog.back_away_m << " m";
    }
    Follow(out.u, &q);
  }
}

TEST(ControllerFaults, AFrozenFtSensorOutOfContactStopsTheRobot) {
  const ControllerConfig config = Admittance();
  WholeBodyController controller(::mm::test::DefaultRobot(), config);
  ControllerOutput last;
  for (int k = 0; k < 20; ++k) {
    ControllerInput in = Fresh(k, Home());
    in.w_ee.setZero();  // a frozen zero reading: the EE would press on blindly
    last = controller.Update(in);
  }
  EXPECT_EQ(last.fallback, Fallback::kSafeStop);
  EXPECT_TRUE(last.input_faults & kWrenchFrozen);
}

TEST(ControllerFaults, AboveTheForceBoundTheAdmittanceMayOnlyRetreat) {
  const ControllerConfig config = Admittance();
  WholeBodyController controller(::mm::test::DefaultRobot(), config);
  ControllerInput in = Fresh(0, Home());
  in.desired = EePose(Home());
  in.desired.p.z() -= 0.2;  // the pose task pulls down into the surface
  in.w_d << 0.0, 0.0, -10.0, 0.0, 0.0, 0.0;
  in.w_ee << 0.0, 0.0, -26.0, 0.0, 0.0, 0.0;  // above 1.5 * 10 + 10 = 25 N
  const ControllerOutput& out = controller.Update(in);
  EXPECT_GE(out.V_ref[2], -1e-12) << "no further down";
  // Below the bound the same pull goes down.
  WholeBodyController fresh(::mm::test::DefaultRobot(), config);
  in.w_ee[2] = -24.0;
  EXPECT_LT(fresh.Update(in).V_ref[2], 0.0);
}

TEST(ControllerFaults, APoseTaskIgnoresTheWrenchAndAControllerWithoutObstaclesTheScan) {
  ControllerConfig config;
  config.avoid_obstacles = false;
  WholeBodyController controller(::mm::test::DefaultRobot(), config);
  Vector9d q = Home();
  for (int k = 0; k < 20; ++k) {
    ControllerInput in = Fresh(k, q);
    in.stamp.wrench = 0.0;
    in.stamp.obstacles = 0.0;
    in.w_ee.setZero();
    const ControllerOutput& out = controller.Update(in);
    EXPECT_EQ(out.input_faults, 0u) << k;
    EXPECT_EQ(out.fallback, Fallback::kNone) << k;
    Follow(out.u, &q);
  }
}

}  // namespace
}  // namespace mm::control
