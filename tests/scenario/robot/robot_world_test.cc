// The testbed at every shipped robot's sizes: World on the robot's MJCF (generated, or the
// UR10's curated one) takes n_q, n_u, its joints and sites from the robot file; its EE site is
// the controller's EE frame; it follows commands of n_u inputs without allocating; a run of a
// scenario that names the robot allocates nothing per tick either; a differential-drive base
// never slides sideways.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/allocation_counter.h"
#include "common/metrics_lookup.h"
#include "mm/control/kinematics.h"
#include "mm/scenario/experiment/experiment.h"
#include "mm/scenario/robot/robot_runtime.h"
#include "mm/sim/world.h"

namespace mm::scenario {
namespace {

using control::VectorNd;

const std::vector<std::string>& ShippedRobots() {
  static const std::vector<std::string> robots = RobotNames();
  return robots;
}

sim::WorldConfig WorldOf(const RobotFile& robot) {
  sim::WorldConfig c;
  c.noise.enabled = false;
  const RobotMjcfSource mjcf = MjcfSourceOf(robot);
  c.model_path = mjcf.path;
  c.model_xml = mjcf.text;
  c.robot = WorldRobotOf(robot);
  return c;
}

// The base at the origin, the arm at the robot file's `standard` home.
VectorNd Home(const RobotFile& robot) {
  VectorNd q = VectorNd::Zero(robot.n_q());
  const std::vector<double>& arm = robot.Home("standard").q;
  for (int j = 0; j < robot.n_arm(); ++j) q[robot.n_q() - robot.n_arm() + j] = arm[j];
  return q;
}

class RobotWorld : public ::testing::TestWithParam<std::string> {
 protected:
  RobotFile robot_ = LoadRobot(GetParam());
};

TEST(RobotWorld, EveryRobotShipsAndTheDefaultIsAmongThem) {
  EXPECT_THAT(ShippedRobots(), ::testing::IsSupersetOf({"ur10_ridgeback", "ur5e_ridgeback",
                                                        "panda_ridgeback", "ur5e_husky"}));
}

TEST_P(RobotWorld, SizesJointsAndSensorsAreTheRobotFiles) {
  sim::World world(WorldOf(robot_));
  EXPECT_EQ(world.n_q(), robot_.n_q());
  EXPECT_EQ(world.n_u(), robot_.n_u());
  EXPECT_EQ(world.has_ft_sensor(), !robot_.spec.ft_sensor.frame.empty());
  EXPECT_EQ(world.lidar_site_id() >= 0, !robot_.spec.lidar.frame.empty());
  world.Reset(Home(robot_));
  EXPECT_EQ(world.Measure().q.size(), robot_.n_q());
  EXPECT_EQ(world.TrueQdot().size(), robot_.n_q());
  EXPECT_EQ(world.FollowedVelocity().size(), robot_.n_u());
  EXPECT_TRUE(world.TrueQ().isApprox(Home(robot_), 1e-12));
  if (!world.has_ft_sensor()) EXPECT_TRUE(world.Measure().w_ee.isZero(0.0));
}

TEST_P(RobotWorld, ResetRefusesAStartOfAnotherSize) {
  sim::World world(WorldOf(robot_));
  EXPECT_THROW(world.Reset(VectorNd::Zero(robot_.n_q() + 1)), std::invalid_argument);
}

// The world's EE site against the controller's EE frame, both from the same URDF: equal up to
// the foam's static deflection along the tool axis (the site rides on the foam's slide).
TEST_P(RobotWorld, EeSiteIsTheControllersEeFrameAtRandomConfigurations) {
  sim::World world(WorldOf(robot_));
  const control::RobotModel model =
      control::RobotModel::FromDescription(ControllerDescription(robot_));
  ASSERT_EQ(model.n_q(), world.n_q());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    VectorNd q = Home(robot_);
    q.head(3) << angle(rng), angle(rng), angle(rng);
    for (int j = 3; j < q.size(); ++j) q[j] += 0.3 * angle(rng);
    world.Reset(q);
    control::KinematicsData kin;
    control::ComputeKinematics(model, world.TrueQ(), &kin);
    const double gap = (kin.X_WE.p - world.TrueEePose().p).norm();
    worst = std::max(worst, gap - std::abs(world.foam_deflection()));
    EXPECT_LT(RotationAngle(kin.X_WE.q, world.TrueEePose().q), 1e-9);
  }
  EXPECT_LT(worst, 1e-9);
}

// The base's first input and wz, and the first arm joint, commanded; after 2 s every input
// follows its command (the acceleration limits are reached well within it), and 200 ticks of
// Measure, SetCommand and Step allocate nothing.
TEST_P(RobotWorld, FollowsACommandOfItsInputsWithoutAllocating) {
  sim::World world(WorldOf(robot_));
  world.Reset(Home(robot_));
  const int n_ub = world.dims().n_u_base();
  VectorNd u = VectorNd::Zero(world.n_u());
  u[0] = 0.2;
  u[n_ub - 1] = 0.1;
  u[n_ub] = 0.1;
  for (int k = 0; k < 50; ++k) {
    world.Measure();
    world.SetCommand(u);
    world.Step();
  }
  const long before = test::AllocationCount();
  for (int k = 0; k < 200; ++k) {
    world.Measure();
    world.SetCommand(u);
    world.Step();
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(world.FollowedVelocity().isApprox(u, 1e-12));
  EXPECT_NEAR(world.TrueQdot()[world.dims().n_q_base()], 0.1, 1e-3);
  EXPECT_NEAR(world.TrueQdot()[2], 0.1, 1e-3);  // the base's yaw rate
}

// A run of a scenario that names the robot (its Table I figure 8) allocates nothing per tick.
TEST_P(RobotWorld, ATickOfARunOnTheRobotDoesNotAllocate) {
  const Scenario s = LoadScenarioFile(
      test::SourceDir() + "/scenarios/robots/" + GetParam() + "/figure8_pose.yaml",
      {"duration_s=1"});
  Experiment experiment(s, "");
  for (int k = 0; k < 10; ++k) experiment.Tick();
  const long before = test::AllocationCount();
  while (!experiment.done()) experiment.Tick();
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_EQ(experiment.world().n_u(), robot_.n_u());
}

// robot.model: ur10_ridgeback names the default robot: the same URDF, the curated MJCF and the
// same limits, so the run is the default's bit for bit (measured on the full 30 s figure 8 too:
// metrics.csv and timeseries.csv identical).
TEST(RobotWorld, NamingTheDefaultRobotChangesNothing) {
  const std::string file = test::SourceDir() + "/scenarios/paper/table1/figure8_pose.yaml";
  auto metrics = [](const Scenario& s) {
    Experiment experiment(s, "");
    while (!experiment.done()) experiment.Tick();
    return experiment.Finish().metrics;
  };
  const Metrics plain = metrics(LoadScenarioFile(file, {"duration_s=2"}));
  const Metrics named =
      metrics(LoadScenarioFile(file, {"duration_s=2", "robot.model=ur10_ridgeback"}));
  EXPECT_EQ(named, plain);
}

INSTANTIATE_TEST_SUITE_P(Shipped, RobotWorld, ::testing::ValuesIn(ShippedRobots()),
                         [](const auto& info) { return info.param; });

// The base's velocity along its own y axis (m/s).
double Sideways(const VectorNd& q, const VectorNd& qdot) {
  return -std::sin(q[2]) * qdot[0] + std::cos(q[2]) * qdot[1];
}

// A differential-drive base turning while driving, with the arm swinging its two heaviest
// joints (their reaction pushes the base sideways): the servo follows B(q) u, which has no
// sideways column, and the wheels' no-slip constraint (World) removes what the feedback and the
// reactions would add, so the base's sideways velocity stays at rounding level. Measured: at
// most 5e-17 m/s here against 0.5 m/s forward (without the constraint: 1.3e-5 m/s on a
// figure 8); the bound leaves a factor of 200 for another CPU's rounding.
TEST(RobotWorld, DiffDriveBaseNeverSlidesSideways) {
  const RobotFile robot = LoadRobot("ur5e_husky");
  ASSERT_EQ(robot.spec.base.type, sim::BaseType::kDiffDrive);
  sim::World world(WorldOf(robot));
  world.Reset(Home(robot));
  VectorNd u = VectorNd::Zero(world.n_u());
  u << 0.5, 0.5, 0.4, -0.4, 0.3, 0.0, 0.0, 0.0;
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    if (k == 250) u.tail(6) = -u.tail(6);  // a reversal: the largest reaction
    world.SetCommand(u);
    world.Step();
    worst = std::max(worst, std::abs(Sideways(world.TrueQ(), world.TrueQdot())));
  }
  std::printf("diff drive: worst sideways velocity %.3g m/s\n", worst);
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(world.TrueQ().head<2>().norm(), 0.5);  // it did drive
}

}  // namespace
}  // namespace mm::scenario
