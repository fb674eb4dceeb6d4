#include "mm/sim/human.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mm::sim {
namespace {

using ::testing::HasSubstr;

HumanConfig Pulling() {
  HumanConfig c;
  c.enabled = true;
  c.stiffness_N_per_m = 200.0;
  c.damping_Ns_per_m = 0.0;
  c.max_force_N = 30.0;
  c.noise_N = 0.0;
  c.speed_mps = 0.5;
  c.path_m = {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.0)};
  return c;
}

WorldConfig Quiet() {
  WorldConfig w;
  w.noise.enabled = false;
  return w;
}

TEST(VirtualHuman, LeaderWalksThePathAtTheSetSpeed) {
  World world(Quiet());
  VirtualHuman human(Pulling(), world, 1);
  const Eigen::Vector3d p0(0.5, 0.0, 1.0);
  human.Reset(p0);
  EXPECT_TRUE(human.Leader(0.0).isApprox(p0));
  EXPECT_TRUE(human.Leader(1.0).isApprox(p0 + Eigen::Vector3d(0.5, 0.0, 0.0)));
  EXPECT_TRUE(human.Leader(3.0).isApprox(p0 + Eigen::Vector3d(1.0, 0.5, 0.0)));
  EXPECT_TRUE(human.Leader(100.0).isApprox(p0 + Eigen::Vector3d(1.0, 1.0, 0.0)));
  EXPECT_NEAR(human.LeaderVelocity(1.0).norm(), 0.5, 1e-12);
  EXPECT_NEAR(human.LeaderVelocity(100.0).norm(), 0.0, 1e-12);
}

TEST(VirtualHuman, ForcePointsTowardTheLeaderAndSaturates) {
  World world(Quiet());
  VirtualHuman human(Pulling(), world, 1);
  human.Reset(Eigen::Vector3d::Zero());
  // Leader at (0.5, 0, 0) at t = 1: 5 cm behind it gives a spring force of 10 N toward it.
  Eigen::Vector3d f =
      human.Force(1.0, Eigen::Vector3d(0.45, 0.0, 0.0), Eigen::Vector3d::Zero(), 0.008);
  EXPECT_NEAR(f.x(), 10.0, 1e-9);
  EXPECT_NEAR(f.tail<2>().norm(), 0.0, 1e-9);
  // 1 m behind: 200 N of spring, saturated to 30 N, still toward the leader.
  f = human.Force(1.0, Eigen::Vector3d(0.5, -1.0, 0.0), Eigen::Vector3d::Zero(), 0.008);
  EXPECT_NEAR(f.norm(), 30.0, 1e-9);
  EXPECT_NEAR(f.normalized().dot(Eigen::Vector3d::UnitY()), 1.0, 1e-12);
}

TEST(VirtualHuman, NoiseIsSeededAndHasTheSetSize) {
  World world(Quiet());
  HumanConfig c = Pulling();
  c.stiffness_N_per_m = 0.0;
  c.noise_N = 2.0;
  c.noise_time_constant_s = 0.05;
  VirtualHuman a(c, world, 7), b(c, world, 7), other(c, world, 8);
  double sum_sq = 0.0;
  bool differs = false;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d fa =
        a.Force(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.008);
    const Eigen::Vector3d fb =
        b.Force(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.008);
    const Eigen::Vector3d fo =
        other.Force(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.008);
    ASSERT_EQ(fa, fb);
    differs = differs || fa != fo;
    sum_sq += fa.x() * fa.x();
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 2.0, 0.25);
}

TEST(VirtualHuman, ApplyPullsTheToolAndTheFtSensorFeelsIt) {
  World world(Quiet());
  Eigen::Matrix<double, 9, 1> q;
  q << 0, 0, 0, 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;
  world.Reset(q);
  HumanConfig c = Pulling();
  c.path_m.clear();  // the leader stays at the start: a hand holding the tool
  VirtualHuman human(c, world, 1);
  human.Reset(world.TrueEePose().p + Eigen::Vector3d(0.0, 0.1, 0.0));  // 10 cm to the side
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int k = 0; k < 20; ++k) {
    f = human.Apply(world.time(), 0.008, &world);
    world.Step();
  }
  EXPECT_GT(f.y(), 12.0);  // 200 N/m * ~0.1 m, less what the arm yields
  // The FT reads the wrench the EE applies to the environment: the opposite of the pull.
  const Measurement& m = world.Measure();
  EXPECT_NEAR(m.w_ee[1], -f.y(), 3.0);
  HumanConfig off = c;
  off.enabled = false;
  VirtualHuman idle(off, world, 1);
  EXPECT_EQ(idle.Apply(world.time(), 0.008, &world), Eigen::Vector3d::Zero());
}

TEST(HumanConfig, RejectsBadValuesNamingTheField) {
  HumanConfig c;
  c.max_force_N = 0.0;
  try {
    ValidateHumanConfig(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("HumanConfig.max_force_N: expected a finite number > 0 (N), found 0"));
  }
}

}  // namespace
}  // namespace mm::sim
