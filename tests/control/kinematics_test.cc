#include "mm/control/kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "common/default_robot.h"
#include "common/random_config.h"

namespace mm::control {
namespace {

constexpr int kSamples = 1000;
constexpr double kStep = 1e-6;  // central differences: truncation ~h^2, rounding ~eps/h

const RobotModel& Model() { return ::mm::test::DefaultRobot(); }

// Relative error with a floor of 1 on the scale: entries of J and dJ/dq are O(1) (metres,
// unitless), so this is a relative error for the large entries and an absolute one near zero.
double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

Matrix69d FiniteDifferenceJacobian(const Vector9d& q) {
  Matrix69d J;
  KinematicsData plus, minus;
  for (int i = 0; i < kNumJoints; ++i) {
    Vector9d dq = Vector9d::Zero();
    dq[i] = kStep;
    ComputeKinematics(Model(), q + dq, &plus);
    ComputeKinematics(Model(), q - dq, &minus);
    J.col(i).head<3>() = (plus.X_WE.p - minus.X_WE.p) / (2 * kStep);
    // omega from the rotation between the two samples: R+ = exp([w] 2h) R-.
    const Eigen::AngleAxisd delta(plus.X_WE.q * minus.X_WE.q.conjugate());
    J.col(i).tail<3>() = delta.axis() * delta.angle() / (2 * kStep);
  }
  return J;
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(1);
  double worst = 0.0;
  KinematicsData data;
  for (int k = 0; k < kSamples; ++k) {
    const Vector9d q = testing::RandomConfiguration(rng);
    ComputeKinematics(Model(), q, &data);
    worst = std::max(worst, RelativeError(data.J_WE, FiniteDifferenceJacobian(q)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Kinematics, JacobianDerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  KinematicsData data, plus, minus;
  std::array<Matrix6Nd, kMaxDofs> dJ;
  for (int k = 0; k < kSamples; ++k) {
    const Vector9d q = testing::RandomConfiguration(rng);
    ComputeKinematics(Model(), q, &data);
    ComputeJacobianDerivatives(Model(), data, &dJ);
    for (int i = 0; i < kNumJoints; ++i) {  // includes the base yaw, i = 2
      Vector9d dq = Vector9d::Zero();
      dq[i] = kStep;
      ComputeKinematics(Model(), q + dq, &plus);
      ComputeKinematics(Model(), q - dq, &minus);
      const Matrix69d fd = (plus.J_WE - minus.J_WE) / (2 * kStep);
      worst = std::max(worst, RelativeError(dJ[i], fd));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Kinematics, BaseYawRotatesTheWholeRobot) {
  // Turning the base by theta turns the EE position about the base origin by theta.
  std::mt19937_64 rng(3);
  KinematicsData a, b;
  for (int k = 0; k < 100; ++k) {
    Vector9d q = testing::RandomConfiguration(rng);
    q[2] = 0.0;
    ComputeKinematics(Model(), q, &a);
    const double theta = 0.7;
    q[2] = theta;
    ComputeKinematics(Model(), q, &b);
    const Vector3d base(q[0], q[1], 0.0);
    const Vector3d expected =
        base + Eigen::AngleAxisd(theta, Vector3d::UnitZ()) * (a.X_WE.p - base);
    EXPECT_LT((b.X_WE.p - expected).norm(), 1e-12);
  }
}

TEST(Kinematics, InputMapRotatesBaseFrameVelocities) {
  // A velocity (vx, vy) in the base frame at yaw theta is R(theta) (vx, vy) in the world.
  for (double theta : {0.0, 0.3, M_PI / 2, -2.0, M_PI}) {
    Vector9d u;
    u << 0.4, -0.2, 0.1, 1, 2, 3, 4, 5, 6;
    const Vector9d qdot = InputMap(Model(), theta) * u;
    const Vector2d world = Eigen::Rotation2Dd(theta) * Vector2d(0.4, -0.2);
    EXPECT_NEAR(qdot[0], world.x(), 1e-15);
    EXPECT_NEAR(qdot[1], world.y(), 1e-15);
    EXPECT_EQ(qdot.tail<7>(), u.tail<7>());
  }
}

TEST(Kinematics, InputMapDrivesTheBaseAsThePaperModel) {
  // q_{t+1} = q_t + dt B(q_t) u: driving +x in the base frame at yaw 90 deg moves the base
  // along +y in the world, and the EE with it.
  Vector9d q = Vector9d::Zero();
  q[2] = M_PI / 2;
  Vector9d u = Vector9d::Zero();
  u[0] = 0.5;
  KinematicsData before, after;
  ComputeKinematics(Model(), q, &before);
  ComputeKinematics(Model(), q + 0.008 * InputMap(Model(), q[2]) * u, &after);
  EXPECT_LT((after.X_WE.p - before.X_WE.p - Vector3d(0, 0.004, 0)).norm(), 1e-12);
}

TEST(Kinematics, InputJacobianEqualsJTimesB) {
  std::mt19937_64 rng(4);
  KinematicsData data;
  for (int k = 0; k < 100; ++k) {
    const Vector9d q = testing::RandomConfiguration(rng);
    ComputeKinematics(Model(), q, &data);
    EXPECT_LT((InputJacobian(Model(), data.J_WE, q[2]) - data.J_WE * InputMap(Model(), q[2])).norm(),
              1e-14);
  }
}

}  // namespace
}  // namespace mm::control
