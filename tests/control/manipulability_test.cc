#include "mm/control/manipulability.h"

#include <gtest/gtest.h>

#include <random>

#include "common/default_robot.h"
#include "common/random_config.h"
#include "mm/control/kinematics.h"

namespace mm::control {
namespace {

const RobotModel& Model() { return ::mm::test::DefaultRobot(); }

double IndexAt(const Vector9d& q) {
  KinematicsData data;
  ComputeKinematics(Model(), q, &data);
  return ManipulabilityIndex(data.J_WE, 6);
}

TEST(Manipulability, IndexIsSqrtDetJJt) {
  std::mt19937_64 rng(10);
  KinematicsData data;
  for (int k = 0; k < 200; ++k) {
    ComputeKinematics(Model(), testing::RandomConfiguration(rng), &data);
    const Matrix6d J_a = data.J_WE.rightCols<6>();
    EXPECT_NEAR(ManipulabilityIndex(data.J_WE, 6), std::sqrt((J_a * J_a.transpose()).determinant()),
                1e-12);
  }
}

TEST(Manipulability, ZeroAtTheStretchedOutSingularity) {
  Vector9d q = Vector9d::Zero();  // arm straight out: elbow singular
  EXPECT_LT(IndexAt(q), 1e-12);
  KinematicsData data;
  ComputeKinematics(Model(), q, &data);
  std::array<Matrix6Nd, kMaxDofs> dJ;
  ComputeJacobianDerivatives(Model(), data, &dJ);
  VectorNd grad;
  grad.setConstant(9, 1.0);
  ManipulabilityGradient(data.J_WE, 6, dJ, &grad);
  EXPECT_TRUE(grad.isZero());
}

TEST(Manipulability, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  constexpr double h = 1e-6;
  double worst = 0.0;
  int checked = 0;
  KinematicsData data;
  std::array<Matrix6Nd, kMaxDofs> dJ;
  while (checked < 1000) {
    const Vector9d q = testing::RandomConfiguration(rng);
    ComputeKinematics(Model(), q, &data);
    ComputeJacobianDerivatives(Model(), data, &dJ);
    VectorNd grad;
    const double m = ManipulabilityGradient(data.J_WE, 6, dJ, &grad);
    // |det| has a kink at m = 0: central differences straddling it are meaningless.
    if (m < 1e-3) continue;
    EXPECT_NEAR(m, ManipulabilityIndex(data.J_WE, 6), 1e-14);
    Vector9d fd;
    for (int i = 0; i < kNumJoints; ++i) {
      Vector9d dq = Vector9d::Zero();
      dq[i] = h;
      fd[i] = (IndexAt(q + dq) - IndexAt(q - dq)) / (2 * h);
    }
    worst = std::max(worst, (grad - fd).norm() / std::max(fd.norm(), 1e-3));
    // The base cannot change the arm's manipulability.
    EXPECT_LT(grad.head<3>().norm(), 1e-12);
    ++checked;
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Manipulability, ArmBlockGradientEqualsTheFullOne) {
  std::mt19937_64 rng(12);
  KinematicsData data;
  std::array<Matrix6Nd, kMaxDofs> dJ;
  std::array<Matrix6Nd, kMaxDofs> dJa;
  for (int k = 0; k < 1000; ++k) {
    ComputeKinematics(Model(), testing::RandomConfiguration(rng), &data);
    ComputeJacobianDerivatives(Model(), data, &dJ);
    ComputeArmJacobianDerivatives(Model(), data, &dJa);
    for (int i = 0; i < kNumArmJoints; ++i) {
      EXPECT_EQ(dJa[i], dJ[kNumBaseJoints + i].rightCols(kNumArmJoints));
    }
    VectorNd full, arm;
    EXPECT_EQ(ManipulabilityGradient(data.J_WE, 6, dJ, &full),
              ArmManipulabilityGradient(data.J_WE, 6, dJa, &arm));
    EXPECT_LT((full - arm).norm(), 1e-12 * std::max(1.0, full.norm()));
  }
}

}  // namespace
}  // namespace mm::control
