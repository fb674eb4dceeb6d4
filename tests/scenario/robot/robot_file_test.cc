// Robot files (mm/scenario/robot/robot_file.h): the shipped robots load with their sizes, the
// URDFs put the flange where the makers' tables do, and docs/robots.md holds the key tables the
// declaration generates. The bad cases run through `mmsim robot check` (tests/cli).
#include "mm/scenario/robot/robot_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mm/scenario/scenario.h"
#include "mm/sim/mjcf_robot.h"

namespace mm::scenario {
namespace {

using ::testing::HasSubstr;

// The pose of link `to` in link `from` with the arm's movable joints at q (URDF origins,
// revolute joints about their axes).
Eigen::Isometry3d Fk(const RobotFile& r, const std::string& from, const std::string& to,
                     const std::vector<double>& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::size_t i = 0;
  for (int k : r.urdf.Path(from, to)) {
    const sim::UrdfJoint& j = r.urdf.joints[k];
    X = X * j.origin;
    if (j.movable()) X.rotate(Eigen::AngleAxisd(q[i++], j.axis));
  }
  return X;
}

TEST(RobotFile, ShippedRobotsHaveTheirSizes) {
  EXPECT_EQ(LoadRobot("ur10_ridgeback").n_u(), 9);
  EXPECT_EQ(LoadRobot("ur5e_husky").n_u(), 8);
  EXPECT_EQ(LoadRobot("ur5e_husky").n_q(), 9);
  const RobotFile panda = LoadRobot("panda_ridgeback");
  EXPECT_EQ(panda.n_arm(), 7);
  EXPECT_EQ(panda.n_u(), 10);
  EXPECT_EQ(panda.Home("ready").q.size(), 7u);
  EXPECT_THROW(panda.Home("push"), std::invalid_argument);
}

TEST(RobotFile, Ur10HomesAreTheScenarioLayers) {
  const RobotFile r = LoadRobot("ur10_ridgeback");
  for (const std::string& name : HomeNames()) {
    const control::Vector6d q = HomeArm(name);
    const std::vector<double>& file = r.Home(name).q;
    ASSERT_EQ(file.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(file[i], q[i]) << name;
  }
}

// FACTS W3.1: at q = 0 the UR5e's flange is at (-0.8172, -0.2329, 0.0628) in its Base frame.
TEST(RobotFile, Ur5eFlangeAtZeroIsUrs) {
  const RobotFile r = LoadRobot("ur5e_ridgeback");
  const Eigen::Vector3d p =
      Fk(r, "ur5e_base_link", "tool0", std::vector<double>(6, 0.0)).translation();
  EXPECT_NEAR(p.x(), -0.8172, 1e-12);
  EXPECT_NEAR(p.y(), -0.2329, 1e-12);
  EXPECT_NEAR(p.z(), 0.0628, 1e-12);
}

// FACTS W3.2: the Panda's flange at q = 0 and at Franka's ready pose.
TEST(RobotFile, PandaFlangeIsFrankas) {
  const RobotFile r = LoadRobot("panda_ridgeback");
  const Eigen::Isometry3d zero = Fk(r, "panda_link0", "panda_link8", std::vector<double>(7, 0.0));
  EXPECT_TRUE(zero.translation().isApprox(Eigen::Vector3d(0.088, 0, 0.926), 1e-12));
  EXPECT_NEAR(zero.linear()(2, 2), -1.0, 1e-12);  // z down
  const Eigen::Vector3d ready =
      Fk(r, "panda_link0", "panda_link8", r.Home("ready").q).translation();
  EXPECT_NEAR(ready.x(), 0.307, 5e-4);
  EXPECT_NEAR(ready.y(), 0.0, 1e-12);
  EXPECT_NEAR(ready.z(), 0.590, 5e-4);
}

TEST(RobotFile, UnknownRobotListsTheRobots) {
  try {
    LoadRobot("ur5e_ridgebak");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'ur5e_ridgeback'?"));
  }
}

TEST(RobotFile, DocsHoldTheGeneratedKeyTables) {
  std::ifstream in(std::string(MMSIM_SOURCE_DIR) + "/docs/robots.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_THAT(doc.str(), HasSubstr(RobotReferenceMarkdown()))
      << "docs/robots.md is stale: regenerate its key tables (build/mmsim robots --reference) "
         "and commit it.";
}

}  // namespace
}  // namespace mm::scenario
