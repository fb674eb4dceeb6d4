#include "mm/control/planar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/default_robot.h"
#include "mm/control/kinematics.h"

namespace mm::control {
namespace {

constexpr double kPi = M_PI;

// The form the controller used to write out by hand at each call site.
Vector2d HandRotate(double theta, const Vector2d& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
Vector2d HandRotateBack(double theta, const Vector2d& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
}

TEST(PlanarRotationTest, QuarterTurnsMoveTheAxes) {
  const Vector2d ex = Vector2d::UnitX(), ey = Vector2d::UnitY();
  const PlanarRotation R0(0.0);
  EXPECT_EQ(R0 * Vector2d(0.3, -0.7), Vector2d(0.3, -0.7));  // exact: c = 1, s = 0
  EXPECT_EQ(R0.matrix(), Eigen::Matrix2d::Identity());

  const PlanarRotation R90(kPi / 2);
  EXPECT_NEAR((R90 * ex - ey).norm(), 0.0, 1e-16);  // base x points along world y
  EXPECT_NEAR((R90 * ey + ex).norm(), 0.0, 1e-16);  // base y along world -x
  EXPECT_NEAR((R90.inverse() * ey - ex).norm(), 0.0, 1e-16);

  const PlanarRotation R180(kPi);
  EXPECT_NEAR((R180 * Vector2d(0.3, -0.7) - Vector2d(-0.3, 0.7)).norm(), 0.0, 1e-15);
  EXPECT_EQ(R180.cos(), -1.0);
  EXPECT_NEAR(R180.sin(), 0.0, 1e-15);
}

TEST(PlanarRotationTest, MatchesTheHandWrittenFormAndEigen) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-4.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double theta = U(rng);
    const Vector2d v(U(rng), U(rng));
    const PlanarRotation R(theta);
    EXPECT_NEAR((R * v - HandRotate(theta, v)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((R.inverse() * v - HandRotateBack(theta, v)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((R * v - Eigen::Rotation2Dd(theta) * v).norm(), 0.0, 1e-14);
    EXPECT_NEAR((R.matrix() - Eigen::Rotation2Dd(theta).toRotationMatrix()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((R.inverse() * (R * v) - v).norm(), 0.0, 1e-14);
    EXPECT_EQ(R.inverse().matrix(), R.matrix().transpose());
  }
}

TEST(PlanarRotationTest, TransformPointComposesPositionAndYaw) {
  // A sensor 0.4 m ahead of a base at (1, 2) facing world +y is at (1, 2.4).
  const Vector2d p_W = TransformPoint(Vector3d(1.0, 2.0, kPi / 2), Vector2d(0.4, 0.0));
  EXPECT_NEAR((p_W - Vector2d(1.0, 2.4)).norm(), 0.0, 1e-15);
  EXPECT_EQ(TransformPoint(Vector3d(1.0, 2.0, 0.0), Vector2d(0.4, -0.1)), Vector2d(1.4, 1.9));
}

TEST(PlanarRotationTest, InputMapProductsMatchTheMatrix) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-4.0, 4.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double yaw = trial == 0 ? 0.0 : U(rng);
    Vector9d u, v;
    for (int i = 0; i < kNumJoints; ++i) {
      u[i] = U(rng);
      v[i] = U(rng);
    }
    const MatrixNNd B = InputMap(::mm::test::DefaultRobot(), yaw);
    const PlanarRotation R(yaw);
    EXPECT_NEAR((ApplyInputMap(BaseType::kOmni, R, u) - B * u).norm(), 0.0, 1e-14);
    EXPECT_NEAR((ApplyInputMapTranspose(BaseType::kOmni, R, v) - B.transpose() * v).norm(), 0.0, 1e-14);
    EXPECT_EQ(ApplyInputMap(BaseType::kOmni, R, u).tail<7>(), u.tail<7>());  // wz and the arm pass through
  }
}

}  // namespace
}  // namespace mm::control
