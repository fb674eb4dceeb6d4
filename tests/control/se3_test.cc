#include "mm/control/se3.h"

#include <gtest/gtest.h>

namespace mm::control {
namespace {

Quaterniond AboutAxis(double angle, const Vector3d& axis) {
  return Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

TEST(Se3, OrientationErrorIsZeroForEqualRotations) {
  const Quaterniond q = AboutAxis(0.8, Vector3d(1, 2, 3));
  EXPECT_LT(OrientationError(q, q).norm(), 1e-15);
}

TEST(Se3, OrientationErrorIsTheVectorPartOfQdTimesQeeInverse) {
  // Desired = 0.4 rad about z applied (in the world) after the actual: error = sin(0.2) z.
  const Quaterniond actual = AboutAxis(1.1, Vector3d(0, 1, 1));
  const Quaterniond desired = AboutAxis(0.4, Vector3d::UnitZ()) * actual;
  EXPECT_LT((OrientationError(desired, actual) - std::sin(0.2) * Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(Se3, OrientationErrorIgnoresTheQuaternionSign) {
  const Quaterniond actual = AboutAxis(1.1, Vector3d(0, 1, 1));
  const Quaterniond desired = AboutAxis(0.4, Vector3d::UnitZ()) * actual;
  const Quaterniond neg_desired(-desired.w(), -desired.x(), -desired.y(), -desired.z());
  const Quaterniond neg_actual(-actual.w(), -actual.x(), -actual.y(), -actual.z());
  const Vector3d e = OrientationError(desired, actual);
  EXPECT_LT((OrientationError(neg_desired, actual) - e).norm(), 1e-15);
  EXPECT_LT((OrientationError(desired, neg_actual) - e).norm(), 1e-15);
  EXPECT_LT((OrientationError(neg_desired, neg_actual) - e).norm(), 1e-15);
}

TEST(Se3, OrientationErrorTakesTheShortWayRound) {
  // 350 deg about z is -10 deg: the error must point along -z with norm sin(5 deg).
  const Quaterniond desired = AboutAxis(350.0 * M_PI / 180.0, Vector3d::UnitZ());
  const Vector3d e = OrientationError(desired, Quaterniond::Identity());
  EXPECT_NEAR(e.z(), -std::sin(5.0 * M_PI / 180.0), 1e-15);
  EXPECT_NEAR(e.head<2>().norm(), 0.0, 1e-15);
}

TEST(Se3, PoseErrorStacksPositionAndOrientation) {
  Pose desired{Vector3d(1, 2, 3), AboutAxis(0.2, Vector3d::UnitX())};
  Pose actual{Vector3d(0.5, 2, 4), Quaterniond::Identity()};
  const Vector6d e = PoseError(desired, actual);
  EXPECT_EQ(e.head<3>(), Vector3d(0.5, 0, -1));
  EXPECT_NEAR(e[3], std::sin(0.1), 1e-15);
}

TEST(Se3, SlerpMatchesTheFormula) {
  const Vector2d a(1, 0), b = Vector2d(1, 1).normalized();
  const double theta = M_PI / 4;
  for (double alpha : {0.0, 0.25, 0.5, 1.0, -0.5, -1.0}) {
    const Vector2d formula = std::sin((1 - alpha) * theta) / std::sin(theta) * a +
                             std::sin(alpha * theta) / std::sin(theta) * b;
    EXPECT_LT((Slerp(a, b, alpha) - formula).norm(), 1e-15) << alpha;
  }
}

TEST(Se3, SlerpWithNegativeAlphaTurnsAwayFromTheTarget) {
  const Vector2d a(1, 0), b(0, 1);  // b is 90 deg counter-clockwise of a
  const Vector2d s = Slerp(a, b, -0.5);
  EXPECT_NEAR(std::atan2(s.y(), s.x()), -M_PI / 4, 1e-15);
}

TEST(Se3, SlerpIsFiniteForEqualAndOppositeVectors) {
  const Vector2d a(0, 1);
  EXPECT_LT((Slerp(a, a, 0.3) - a).norm(), 1e-15);
  const Vector2d s = Slerp(a, -a, 0.5);
  EXPECT_TRUE(s.allFinite());
  EXPECT_NEAR(s.norm(), 1.0, 1e-15);
  EXPECT_NEAR(s.dot(a), 0.0, 1e-15);
}

TEST(Se3, SkewIsTheCrossProduct) {
  const Vector3d v(1, -2, 3), w(0.5, 4, -1);
  EXPECT_LT((Skew(v) * w - v.cross(w)).norm(), 1e-15);
}

}  // namespace
}  // namespace mm::control
