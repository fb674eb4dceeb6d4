// A scenario's robot section: robot.model selects a robot file, and the arm's lists are that
// robot's size, with the file, line and key of what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mm/scenario/experiment/run_configs.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using ::testing::HasSubstr;

std::string Error(const std::string& yaml) {
  try {
    LoadScenarioString(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

TEST(RobotScenario, AHomeOfTheRobotFileGivesItsAngles) {
  const Scenario s = LoadScenarioString("robot: {model: panda_ridgeback, arm: ready}", "t.yaml");
  ASSERT_EQ(s.robot.arm.size(), 7);
  EXPECT_DOUBLE_EQ(s.robot.arm[3], -2.356194490192345);
  EXPECT_EQ(s.robot.arm_name, "ready");
}

TEST(RobotScenario, WithoutAnArmTheRobotStartsAtItsStandardHome) {
  const Scenario s = LoadScenarioString("robot: {model: panda_ridgeback}", "t.yaml");
  ASSERT_EQ(s.robot.arm.size(), 7);
  EXPECT_EQ(s.robot.arm_name, "standard");
  EXPECT_DOUBLE_EQ(s.robot.arm[1], 0.5);
}

TEST(RobotScenario, TheRunTakesTheRobotsSizes) {
  const RunConfigs panda = DeriveRunConfigs(
      LoadScenarioString("robot: {model: panda_ridgeback}\ncontroller: {R: 2}", "t.yaml"));
  EXPECT_EQ(panda.controller.R_diag.size(), 10);
  EXPECT_TRUE((panda.controller.R_diag.array() == 2.0).all());
  EXPECT_EQ(panda.controller.bounds.u_max.size(), 10);
  EXPECT_EQ(panda.world.robot.arm_joints.size(), 7u);
  EXPECT_TRUE(panda.world.robot.ft_site.empty());
  EXPECT_FALSE(panda.world.model_xml.empty());  // generated
  // A diff drive's inputs v and wz take the bounds' vx and wz entries.
  const RunConfigs husky = DeriveRunConfigs(LoadScenarioString(
      "robot: {model: ur5e_husky}\ncontroller: {bounds: {base: [0.4, 0.3, 0.2]}}", "t.yaml"));
  ASSERT_EQ(husky.controller.bounds.u_max.size(), 8);
  EXPECT_EQ(husky.controller.bounds.u_max[0], 0.4);
  EXPECT_EQ(husky.controller.bounds.u_max[1], 0.2);
  EXPECT_EQ(husky.controller.watchdog.brake_accel[0], 3.0);  // the robot file's limit
  // The default robot keeps the curated MJCF.
  EXPECT_TRUE(DeriveRunConfigs(LoadScenarioString("{}", "t.yaml")).world.model_xml.empty());
}

TEST(RobotScenario, WrittenAndReadBackItIsTheSame) {
  const Scenario s = LoadScenarioString("robot: {model: panda_ridgeback, arm: standard}", "t.yaml");
  const Scenario back = LoadScenarioString(ToYaml(s), "back.yaml");
  EXPECT_EQ(back.robot.model, "panda_ridgeback");
  EXPECT_EQ(back.robot.arm, s.robot.arm);
}

TEST(RobotScenario, UnknownRobotIsNamedWithTheChoices) {
  EXPECT_THAT(Error("robot:\n  model: panda_ridgebak\n"),
              HasSubstr("test.yaml:2:10: robot.model: expected a robot of "));
  EXPECT_THAT(Error("robot:\n  model: panda_ridgebak\n"),
              HasSubstr("did you mean 'panda_ridgeback'? [valid: panda_ridgeback, "
                        "ur10_ridgeback, ur5e_husky, ur5e_ridgeback]"));
}

TEST(RobotScenario, ArmListOfAnotherSizeIsRefused) {
  EXPECT_THAT(Error("robot:\n  model: panda_ridgeback\n  arm: [0, 0, 0, -1, 0, 1]\n"),
              HasSubstr("test.yaml:3:8: robot.arm: expected a home name or a list of 7 joint "
                        "angles (rad) (panda_ridgeback's arm joints), found a list of 6"));
  // The order of the keys does not matter: the robot is read first.
  EXPECT_THAT(Error("robot:\n  arm: [0, 0, 0, 0, 0, 0, 0]\n  model: ur5e_ridgeback\n"),
              HasSubstr("test.yaml:2:8: robot.arm: expected a home name or a list of 6 joint"));
}

TEST(RobotScenario, HomeOfAnotherRobotIsRefused) {
  EXPECT_THAT(Error("robot:\n  model: panda_ridgeback\n  arm: push\n"),
              HasSubstr("test.yaml:3:8: robot.arm: expected a home name or a list of 7 joint "
                        "angles (rad) (panda_ridgeback's arm joints), found 'push' [valid: "
                        "ready, standard]"));
}

TEST(RobotScenario, StartOutsideTheUrdfsLimitsIsRefused) {
  EXPECT_THAT(Error("robot:\n  model: panda_ridgeback\n  arm: [0, 2, 0, -1, 0, 1, 0]\n"),
              HasSubstr("test.yaml:3:12: robot.arm[1]: expected panda_joint2 within the URDF's "
                        "position limits"));
}

TEST(RobotScenario, ArmEntriesOfTheDefaultRobotsKeysMustBeEqualForAnotherArm) {
  EXPECT_THAT(
      Error("robot: {model: panda_ridgeback}\ncontroller:\n  R: [1, 1, 1, 1, 2, 1, 1, 1, 1]\n"),
              HasSubstr("test.yaml:3:3: controller.R: expected one value for every arm joint: "
                        "panda_ridgeback has 7 arm joints"));
  EXPECT_THAT(
      Error("robot: {model: panda_ridgeback}\ncontroller:\n"
            "  bounds: {arm_radps: [1, 2, 1, 1, 1, 1]}\n"),
      HasSubstr("controller.bounds.arm_radps: expected one value for every arm joint"));
  // A 6-joint arm takes them as they are.
  EXPECT_NO_THROW(LoadScenarioString(
      "robot: {model: ur5e_ridgeback}\ncontroller: {R: [1, 1, 1, 1, 2, 1, 1, 1, 1]}", "t.yaml"));
}

}  // namespace
}  // namespace mm::scenario
