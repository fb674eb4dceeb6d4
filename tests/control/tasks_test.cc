#include "mm/control/tasks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/thrown_message.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

Vector6d Vec6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

Matrix6d Diag(double a, double b, double c, double d, double e, double f) {
  return Vec6(a, b, c, d, e, f).asDiagonal();
}

using ::mm::test::ThrownMessage;

TEST(PoseTaskTest, DefaultsAreThePapers) {
  EXPECT_EQ(PoseTask().config().Kp, Matrix6d::Identity());
  EXPECT_EQ(PoseTask::name(), "pose");
}

TEST(PoseTaskTest, Equation5OnSimpleNumbers) {
  PoseTaskConfig c;
  c.Kp = Diag(1, 2, 3, 4, 5, 6);
  const PoseTask task(c);
  const Vector6d dP = Vec6(1, -1, 0.5, 0.1, 0.2, -0.3);
  const Vector6d V_d = Vec6(0.1, 0.2, 0.3, 0, 0, 1);
  // Kp dP + V_d, by hand.
  const Vector6d expected = Vec6(1 + 0.1, -2 + 0.2, 1.5 + 0.3, 0.4, 1.0, -1.8 + 1);
  EXPECT_TRUE(task.Reference(dP, V_d).isApprox(expected, 1e-15));
}

TEST(PoseTaskTest, PoseOverloadUsesPoseError) {
  const PoseTask task;
  Pose desired, actual;
  desired.p = Vector3d(1, 2, 3);
  desired.q = Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  actual.p = Vector3d(0.5, 2, 2);
  // dP = (0.5, 0, 1, 0, 0, sin(45 deg)) with Kp = I and V_d = 0.
  const Vector6d V = task.Reference(desired, actual, Vector6d::Zero());
  EXPECT_TRUE(V.isApprox(Vec6(0.5, 0, 1, 0, 0, std::sqrt(0.5)), 1e-12)) << V.transpose();
}

TEST(AdmittanceTaskTest, DefaultsAreThePapers) {
  const AdmittanceTask task;
  EXPECT_EQ(task.config().Kp, Matrix6d::Identity());
  EXPECT_EQ(task.config().Kf, Matrix6d::Zero());
  EXPECT_EQ(task.config().max_force_error_N, 100.0);
  EXPECT_EQ(AdmittanceTask::name(), "admittance");
}

TEST(AdmittanceTaskTest, Equation7OnSimpleNumbers) {
  AdmittanceTaskConfig c;
  c.Kp = Diag(1, 1, 0, 1, 1, 1);
  c.Kf = Diag(0, 0, 0.005, 0, 0, 0.1);
  const AdmittanceTask task(c);
  const Vector6d dP = Vec6(0.1, 0.2, 0.3, 0.01, 0.02, 0.03);
  const Vector6d V_d = Vec6(0.5, 0, 0, 0, 0, 0);
  const Vector6d w_d = Vec6(0, 0, -20, 0, 0, 0);
  const Vector6d w_ee = Vec6(3, 4, -30, 0, 0, 0.5);
  const AdmittanceReference r = task.Reference(dP, V_d, w_d, w_ee);
  // dw = (-3, -4, 10, 0, 0, -0.5); V = V_d + Kp dP + Kf dw.
  EXPECT_TRUE(r.dw.isApprox(Vec6(-3, -4, 10, 0, 0, -0.5), 1e-15));
  EXPECT_TRUE(r.V_ref.isApprox(Vec6(0.6, 0.2, 0.05, 0.01, 0.02, 0.03 - 0.05), 1e-15))
      << r.V_ref.transpose();
  EXPECT_FALSE(r.force_saturated);
  EXPECT_TRUE(r.wrench_valid);
}

TEST(AdmittanceTaskTest, KfZeroIsPoseTracking) {
  const AdmittanceTask ad;
  const PoseTask pose;
  const Vector6d dP = Vec6(1, 2, 3, 4, 5, 6), V_d = Vec6(6, 5, 4, 3, 2, 1);
  EXPECT_EQ(ad.Reference(dP, V_d, Vec6(0, 0, -10, 0, 0, 0), Vec6(1, 2, 3, 4, 5, 6)).V_ref,
            pose.Reference(dP, V_d));
}

TEST(AdmittanceTaskTest, PressingHarderThanDesiredBacksOff) {
  AdmittanceTaskConfig c;
  c.Kp = Diag(1, 1, 0, 1, 1, 1);
  c.Kf = Diag(0, 0, 0.005, 0, 0, 0);
  const AdmittanceTask task(c);
  const Vector6d w_d = Vec6(0, 0, -10, 0, 0, 0);  // press down with 10 N
  // EE presses down with 30 N: move up (+z).
  EXPECT_GT(
      task.Reference(Vector6d::Zero(), Vector6d::Zero(), w_d, Vec6(0, 0, -30, 0, 0, 0)).V_ref.z(),
      0.0);
  // Not touching: move down (-z).
  EXPECT_LT(task.Reference(Vector6d::Zero(), Vector6d::Zero(), w_d, Vector6d::Zero()).V_ref.z(),
            0.0);
}

// A 1-D spring world: the table top is z = 0, the foam tip has k = 3000 N/m. In contact
// (z < 0) the EE pushes the table down with k |z|, so w_ee,z = k z (applied BY the EE).
TEST(AdmittanceTaskTest, ForceLoopConvergesOnASpring) {
  AdmittanceTaskConfig c;
  c.Kp = Diag(1, 1, 0, 1, 1, 1);
  c.Kf = Diag(0, 0, 0.005, 0, 0, 0);
  const AdmittanceTask task(c);
  const double k = 3000.0, dt = 0.008;
  double z = 0.02;  // start 2 cm above the table
  for (double f_desired : {10.0, 20.0, 40.0, 5.0}) {
    const Vector6d w_d = Vec6(0, 0, -f_desired, 0, 0, 0);
    double prev_err = std::numeric_limits<double>::infinity();
    for (int tick = 0; tick < 125 * 10; ++tick) {
      const Vector6d w_ee = Vec6(0, 0, k * std::min(z, 0.0), 0, 0, 0);
      const double err = std::abs(w_ee.z() - w_d.z());
      // Once in contact the error contracts by (1 - dt Kf k) = 0.88 per tick, no overshoot.
      if (z < 0.0 && tick > 0) {
        EXPECT_LE(err, prev_err + 1e-9);
      }
      prev_err = err;
      z += dt * task.Reference(Vector6d::Zero(), Vector6d::Zero(), w_d, w_ee).V_ref.z();
    }
    EXPECT_NEAR(-k * z, f_desired, 1e-6) << "desired " << f_desired;
  }
}

// The same world fed the raw sensor reaction (+k |z|, the opposite convention) runs away: the
// EE keeps pressing harder. This is why w_ee must be the wrench applied BY the EE.
TEST(AdmittanceTaskTest, OppositeWrenchSignRunsAway) {
  AdmittanceTaskConfig c;
  c.Kp = Diag(1, 1, 0, 1, 1, 1);
  c.Kf = Diag(0, 0, 0.005, 0, 0, 0);
  const AdmittanceTask task(c);
  const double k = 3000.0, dt = 0.008;
  const Vector6d w_d = Vec6(0, 0, -10, 0, 0, 0);
  double z = 0.0;
  for (int tick = 0; tick < 125; ++tick) {
    const Vector6d wrong = Vec6(0, 0, -k * std::min(z, 0.0), 0, 0, 0);
    z += dt * task.Reference(Vector6d::Zero(), Vector6d::Zero(), w_d, wrong).V_ref.z();
  }
  EXPECT_GT(-k * z, 100.0);
}

TEST(AdmittanceTaskTest, ForceErrorIsSaturatedByNorm) {
  AdmittanceTaskConfig c;
  c.Kp = Matrix6d::Zero();
  c.Kf = 0.01 * Matrix6d::Identity();
  const AdmittanceTask task(c);
  // dw force = (300, 400, 0): norm 500 -> scaled to 100 N along the same direction.
  const AdmittanceReference r = task.Reference(Vector6d::Zero(), Vector6d::Zero(),
                                               Vec6(300, 400, 0, 2, 0, 0), Vector6d::Zero());
  EXPECT_TRUE(r.force_saturated);
  EXPECT_FALSE(r.torque_saturated);  // unbounded by default
  EXPECT_TRUE(r.dw.isApprox(Vec6(60, 80, 0, 2, 0, 0), 1e-12));
  EXPECT_TRUE(r.V_ref.isApprox(Vec6(0.6, 0.8, 0, 0.02, 0, 0), 1e-12));

  c.max_torque_error_Nm = 1.0;
  const AdmittanceReference t = AdmittanceTask(c).Reference(
      Vector6d::Zero(), Vector6d::Zero(), Vec6(0, 0, 5, 0, 0, -4), Vector6d::Zero());
  EXPECT_FALSE(t.force_saturated);
  EXPECT_TRUE(t.torque_saturated);
  EXPECT_TRUE(t.dw.isApprox(Vec6(0, 0, 5, 0, 0, -1), 1e-12));
}

TEST(AdmittanceTaskTest, NonFiniteWrenchFallsBackToPoseTracking) {
  const AdmittanceTask task;  // Kf = 0: 0 * NaN would still be NaN without the check
  const Vector6d dP = Vec6(1, 0, 0, 0, 0, 0);
  Vector6d w_ee = Vector6d::Zero();
  w_ee.z() = std::numeric_limits<double>::quiet_NaN();
  const AdmittanceReference r = task.Reference(dP, Vector6d::Zero(), Vector6d::Zero(), w_ee);
  EXPECT_FALSE(r.wrench_valid);
  EXPECT_TRUE(r.V_ref.allFinite());
  EXPECT_EQ(r.V_ref, dP);
}

TEST(AdmittanceTaskTest, BadConfigsThrowNamingTheField) {
  AdmittanceTaskConfig c;
  c.Kf(2, 2) = -0.005;
  EXPECT_THAT(ThrownMessage([&] { AdmittanceTask t(c); }), HasSubstr("AdmittanceTaskConfig.Kf"));
  c = {};
  c.Kp(0, 1) = 0.5;  // not symmetric
  EXPECT_THAT(ThrownMessage([&] { AdmittanceTask t(c); }),
              HasSubstr("AdmittanceTaskConfig.Kp: expected a finite symmetric"));
  c = {};
  c.Kp(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ThrownMessage([&] { AdmittanceTask t(c); }), HasSubstr("NaN"));
  c = {};
  c.max_force_error_N = 0.0;
  EXPECT_THAT(ThrownMessage([&] { AdmittanceTask t(c); }),
              HasSubstr("AdmittanceTaskConfig.max_force_error_N"));
  PoseTaskConfig p;
  p.Kp = -Matrix6d::Identity();
  EXPECT_THAT(ThrownMessage([&] { PoseTask t(p); }), HasSubstr("PoseTaskConfig.Kp"));
  // Singular PSD gains (the paper's) are fine.
  p.Kp = Diag(1, 1, 0, 1, 1, 1);
  EXPECT_NO_THROW(PoseTask{p});
}

}  // namespace
}  // namespace mm::control
