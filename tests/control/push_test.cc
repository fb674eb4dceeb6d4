#include "mm/control/push.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace mm::control {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180.0;

Vector2d Dir(double angle) { return Vector2d(std::cos(angle), std::sin(angle)); }
Vector3d Force(double angle, double magnitude, double fz = 0.0) {
  return Vector3d(magnitude * std::cos(angle), magnitude * std::sin(angle), fz);
}
double Angle(const Vector2d& v) { return std::atan2(v.y(), v.x()); }

// EE at the origin, 0.4 m up; the default goal (3, 0) is straight ahead: n_p = +x.
const Vector3d kEe(0.0, 0.0, 0.4);

TEST(PushTaskTest, DefaultsAreThePapers) {
  const PushTaskConfig c;
  EXPECT_EQ(c.v_push, 0.2);
  EXPECT_EQ(c.alpha_push, -0.5);
  EXPECT_EQ(c.alpha_f, 0.01);
  EXPECT_EQ(c.f_threshold_N, 5.0);
  EXPECT_EQ(c.goal_xy_m, Vector2d(3.0, 0.0));
  EXPECT_EQ(PushTask::name(), "push");
}

TEST(PushTaskTest, AlignedContactPushesAlongNp) {
  PushTask task;
  task.Reset(kEe);
  const Vector6d V = task.Update(kEe, Vector6d::Zero(), Force(0.0, 10.0));
  EXPECT_TRUE(task.in_contact());
  EXPECT_TRUE(task.n_f().isApprox(Vector2d::UnitX()));
  EXPECT_TRUE(task.n_push().isApprox(Vector2d::UnitX()));
  Vector6d expected = Vector6d::Zero();
  expected.x() = 0.2;
  EXPECT_TRUE(V.isApprox(expected, 1e-15)) << V.transpose();
}

TEST(PushTaskTest, MisalignedContactTurnsAwayFromNpByAlphaTimesTheAngle) {
  PushTask task;
  task.Reset(kEe);
  // Contact force 30 deg left of n_p: n_push is 15 deg (= |alpha| * 30) further left, 45 deg.
  const Vector6d V = task.Update(kEe, Vector6d::Zero(), Force(30 * kDeg, 12.0));
  EXPECT_NEAR(Angle(task.n_f()), 30 * kDeg, 1e-12);
  EXPECT_NEAR(Angle(task.n_push()), 45 * kDeg, 1e-12);
  EXPECT_TRUE(V.head<2>().isApprox(0.2 * Dir(45 * kDeg), 1e-12));
  EXPECT_NEAR(V.head<2>().norm(), 0.2, 1e-12);
  // Mirror image on the right.
  task.Update(kEe, Vector6d::Zero(), Force(-40 * kDeg, 12.0));
  EXPECT_NEAR(Angle(task.n_push()), -60 * kDeg, 1e-12);
}

TEST(PushTaskTest, WithoutForceNfSlerpsTowardNpAtAlphaF) {
  PushTask task;
  task.Reset(kEe);
  task.Update(kEe, Vector6d::Zero(), Force(90 * kDeg, 20.0));  // contact to the left
  ASSERT_NEAR(Angle(task.n_f()), 90 * kDeg, 1e-12);
  task.Update(kEe, Vector6d::Zero(), Vector3d::Zero());  // contact lost
  EXPECT_FALSE(task.in_contact());
  EXPECT_NEAR(Angle(task.n_f()), 0.99 * 90 * kDeg, 1e-12);
  for (int i = 1; i < 100; ++i) task.Update(kEe, Vector6d::Zero(), Vector3d::Zero());
  EXPECT_NEAR(Angle(task.n_f()), std::pow(0.99, 100) * 90 * kDeg, 1e-10);
  // n_push stays |alpha| * angle beyond n_f, on the far side from n_p.
  EXPECT_NEAR(Angle(task.n_push()), 1.5 * std::pow(0.99, 100) * 90 * kDeg, 1e-10);
}

TEST(PushTaskTest, ThresholdUsesTheHorizontalForceOnly) {
  PushTask task;
  task.Reset(kEe);
  task.Update(kEe, Vector6d::Zero(), Force(90 * kDeg, 4.999, /*fz=*/50.0));
  EXPECT_FALSE(task.in_contact());  // |f_xy| < f_T, however big f_z is
  EXPECT_TRUE(task.n_f().isApprox(Vector2d::UnitX()));
  task.Update(kEe, Vector6d::Zero(), Force(90 * kDeg, 5.0));
  EXPECT_TRUE(task.in_contact());  // |f_xy| >= f_T
  EXPECT_TRUE(task.n_f().isApprox(Vector2d::UnitY()));
}

TEST(PushTaskTest, NonXyRowsFollowKpOnThePoseError) {
  PushTaskConfig c;
  c.Kp = Vector6d(5, 5, 2, 3, 3, 3).asDiagonal();
  PushTask task(c);
  Pose actual, desired;
  actual.p = kEe;
  desired.p = Vector3d(-7.0, 9.0, 0.5);  // its x-y part is ignored by (15)
  desired.q = Quaterniond(Eigen::AngleAxisd(0.2, Vector3d::UnitZ()));
  const Vector6d V = task.Update(actual, desired, Vector3d::Zero());
  EXPECT_TRUE(V.head<2>().isApprox(Vector2d(0.2, 0.0), 1e-15));  // along n_p, not toward -7, 9
  EXPECT_NEAR(V[2], 2 * 0.1, 1e-12);
  EXPECT_NEAR(V[3], 0.0, 1e-15);
  EXPECT_NEAR(V[4], 0.0, 1e-15);
  EXPECT_NEAR(V[5], 3 * std::sin(0.1), 1e-12);
}

TEST(PushTaskTest, StopsPushingAtTheGoal) {
  PushTaskConfig c;
  c.goal_xy_m = Vector2d(0.005, 0.0);  // 5 mm away: inside goal_tolerance = 1 cm
  PushTask task(c);
  task.Reset(kEe);
  Vector6d dP = Vector6d::Zero();
  dP[2] = 0.1;
  const Vector6d V = task.Update(kEe, dP, Force(0.0, 10.0));
  EXPECT_TRUE(task.goal_reached());
  EXPECT_EQ(V.head<2>(), Vector2d::Zero());
  EXPECT_NEAR(V[2], 0.1, 1e-15);  // the other rows still track
  EXPECT_TRUE(V.allFinite());
  // Moving the goal resumes the push.
  task.set_goal(Vector2d(0.0, -2.0));
  task.Update(kEe, dP, Vector3d::Zero());
  EXPECT_FALSE(task.goal_reached());
  EXPECT_NEAR(task.n_p().y(), -1.0, 1e-15);
}

TEST(PushTaskTest, FirstUpdateAfterPlainResetStartsTowardTheGoal) {
  PushTaskConfig c;
  c.goal_xy_m = Vector2d(0.0, -3.0);  // n_p = -y, far from the placeholder +x
  PushTask task(c);
  task.Reset();
  EXPECT_FALSE(task.initialized());
  const Vector6d V = task.Update(kEe, Vector6d::Zero(), Vector3d::Zero());
  EXPECT_TRUE(task.initialized());
  EXPECT_TRUE(task.n_f().isApprox(Vector2d(0, -1)));
  EXPECT_TRUE(V.head<2>().isApprox(Vector2d(0, -0.2)));
}

TEST(PushTaskTest, NonFiniteInputsAreHandledAsValues) {
  PushTask task;
  task.Reset(kEe);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Vector6d V = task.Update(kEe, Vector6d::Zero(), Vector3d(nan, 10.0, 0.0));
  EXPECT_FALSE(task.in_contact());
  EXPECT_TRUE(V.allFinite());
  V = task.Update(Vector3d(nan, 0.0, 0.4), Vector6d::Zero(), Vector3d::Zero());
  EXPECT_EQ(V.head<2>(), Vector2d::Zero());  // no n_p: no x-y push
}

// A toy planar world: a disc (r = 0.28 m) touched by the EE point through a 3000 N/m foam;
// each tick the disc slides a fifth of the way out of the penetration along the normal (a
// crude quasi-static push against floor friction; about 19 N while pushing). The disc starts
// 27 deg off the EE->goal direction. Returns the final signed angle from n_f to n_p (rad)
// and the fraction of ticks in contact, after 12 s.
std::pair<double, double> PushToyDisc(double alpha_push) {
  PushTaskConfig config;
  config.alpha_push = alpha_push;
  PushTask task(config);  // goal (3, 0)
  const double dt = 0.008, k = 3000.0, r = 0.28;
  Vector2d e(0.0, 0.0), c(0.235, 0.12);  // |c - e| = 0.264 < r: in contact
  task.Reset(Vector3d(e.x(), e.y(), 0.4));
  const int ticks = 125 * 12;
  int in_contact = 0;
  for (int tick = 0; tick < ticks; ++tick) {
    const Vector2d d = c - e;
    const double pen = r - d.norm();
    Vector3d f = Vector3d::Zero();  // force the EE applies to the disc: from the EE into it
    if (pen > 0.0) f.head<2>() = k * pen * d.normalized();
    const Vector6d V = task.Update(Vector3d(e.x(), e.y(), 0.4), Vector6d::Zero(), f);
    in_contact += task.in_contact();
    e += dt * V.head<2>();
    const Vector2d d2 = c - e;
    const double pen2 = r - d2.norm();
    if (pen2 > 0.0) c += 0.2 * pen2 * d2.normalized();
  }
  const Vector2d a = task.n_f(), b = task.n_p();
  return {std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)),
          static_cast<double>(in_contact) / ticks};
}

TEST(PushTaskTest, ToyDiscTurnsTowardTheGoalWhileKeepingContact) {
  const auto [angle, contact] = PushToyDisc(-0.5);
  EXPECT_LT(std::abs(angle), 5 * kDeg);  // from 27 deg
  EXPECT_GT(contact, 0.99);
  // Control: alpha_push = 0 pushes along n_f and the misalignment grows instead.
  const auto [angle0, contact0] = PushToyDisc(0.0);
  EXPECT_GT(std::abs(angle0), 30 * kDeg);
  EXPECT_GT(contact0, 0.99);
}

TEST(PushTaskTest, BadConfigsThrowNamingTheField) {
  auto message = [](const PushTaskConfig& c) -> std::string {
    try {
      PushTask t(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "<nothing thrown>";
  };
  PushTaskConfig c;
  c.alpha_push = 0.5;  // the paper's misprint
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.alpha_push: expected a finite number in [-1, 0], found 0.5"));
  c = {};
  c.alpha_f = 1.5;
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.alpha_f_per_tick: expected a finite number in [0, 1]"));
  c = {};
  c.v_push = -0.1;
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.speed_mps: expected a finite number >= 0 (m/s)"));
  c = {};
  c.goal_tolerance_m = 0.0;
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.goal_tolerance_m"));
  c = {};
  c.goal_xy_m.x() = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.goal_m[0]: expected a finite number (m), found .inf"));
  c = {};
  c.Kp(2, 2) = -1.0;
  EXPECT_THAT(message(c), HasSubstr("PushTaskConfig.Kp"));
}

}  // namespace
}  // namespace mm::control
