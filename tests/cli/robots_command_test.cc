// mmsim robots lists the shipped robots with their sizes; mmsim robot check DIR validates a
// robot folder and reports each kind of fault at robot.yaml's file:line:column and key, exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.h"
#include "common/mmsim_process.h"
#include "mm/scenario/robot/robot_file.h"

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class RobotsCommandTest : public ::mm::test::MmsimProcessTest {
 protected:
  // A copy of ur5e_ridgeback in the test's folder, its robot.yaml and URDF texts edited by
  // `yaml` and `urdf` (replace the first `from` by `to`; empty `from`: unchanged).
  std::string Robot(const std::string& yaml_from, const std::string& yaml_to,
                    const std::string& urdf_from = "", const std::string& urdf_to = "") {
    const fs::path src = source_ / "models/robots/ur5e_ridgeback";
    yaml_ = Edit(mm::test::ReadFile(src / "robot.yaml"), yaml_from, yaml_to);
    const std::string urdf =
        Edit(mm::test::ReadFile(src / "ur5e_ridgeback.urdf"), urdf_from, urdf_to);
    Write("ur5e_ridgeback/ur5e_ridgeback.urdf", urdf);
    return Write("ur5e_ridgeback/robot.yaml", yaml_);
  }
  static std::string Edit(std::string text, const std::string& from, const std::string& to) {
    if (from.empty()) return text;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  // "robot.yaml:LINE:" of the first line of the edited robot.yaml holding `text`.
  std::string At(const std::string& text) const {
    const std::size_t at = yaml_.find(text);
    EXPECT_NE(at, std::string::npos) << text;
    int line = 1;
    for (std::size_t i = 0; i < at; ++i) line += yaml_[i] == '\n';
    return "robot.yaml:" + std::to_string(line) + ":";
  }
  void ExpectBad(const std::string& where, const std::string& key, const std::string& what) {
    const auto r = Mmsim("robot check ur5e_ridgeback");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(where));
    EXPECT_THAT(r.err, HasSubstr(key));
    EXPECT_THAT(r.err, HasSubstr(what));
  }
  std::string yaml_;
};

TEST_F(RobotsCommandTest, ListsEveryRobotWithItsSizes) {
  const auto r = Mmsim("robots");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ur10_ridgeback     omni          9    9    6  yes"));
  EXPECT_THAT(r.out, HasSubstr("ur5e_ridgeback     omni          9    9    6  yes"));
  EXPECT_THAT(r.out, HasSubstr("panda_ridgeback    omni         10   10    7  no"));
  EXPECT_THAT(r.out, HasSubstr("ur5e_husky         diff_drive    9    8    6  yes"));
}

TEST_F(RobotsCommandTest, ReferencePrintsTheKeyTables) {
  const auto r = Mmsim("robots --reference");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, mm::scenario::RobotReferenceMarkdown());
}

TEST_F(RobotsCommandTest, EveryShippedRobotChecksOk) {
  for (const std::string& name : mm::scenario::RobotNames()) {
    const auto r = Mmsim("robot check '" + (source_ / "models/robots" / name).string() + "'");
    EXPECT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("ok: " + name));
  }
}

TEST_F(RobotsCommandTest, MissingLinkNamesTheUrdfLine) {
  Robot("", "", "<child link=\"wrist_3_link\"/>", "<child link=\"wrist_9_link\"/>");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf",
            "joint 'wrist_3_joint' names link 'wrist_9_link', which is not defined");
}

TEST_F(RobotsCommandTest, CycleIsRefused) {
  Robot("", "", "<parent link=\"ur5e_base_link\"/><child link=\"shoulder_link\"/>",
        "<parent link=\"wrist_3_link\"/><child link=\"shoulder_link\"/>");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf", "closes a loop");
}

// More arm joints than the controller's capacity (12 coordinates, 3 of them the base's):
// refused here, not later by the controller's model.
TEST_F(RobotsCommandTest, ArmOfTenJointsIsRefused) {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>";
  std::string chain = "<child link=\"extra_link1\"/>" + limit + "</joint>";
  for (int k = 1; k <= 4; ++k) {
    const std::string next = k < 4 ? "extra_link" + std::to_string(k + 1) : "wrist_3_link";
    chain += "<link name=\"extra_link" + std::to_string(k) + "\"/><joint name=\"extra_joint" +
             std::to_string(k) + "\" type=\"revolute\"><parent link=\"extra_link" +
             std::to_string(k) + "\"/><child link=\"" + next + "\"/>" +
             (k < 4 ? "<axis xyz=\"0 0 1\"/>" + limit + "</joint>" : "");
  }
  Robot("", "", "<child link=\"wrist_3_link\"/>", chain);
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf",
            "has 10 movable joints; expected at most 9 for base type 'omni'");
}

// The controller's URDF parser refuses a text that is not UTF-8 (the MJCF generator's reads
// it): the robot file's check names it (a finding of urdf_loader_fuzz).
TEST_F(RobotsCommandTest, UrdfThatIsNotUtf8IsRefused) {
  Robot("", "", "<robot name=", "<!-- \xff --><robot name=");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf", "the controller's model");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf", "UTF-8");
}

TEST_F(RobotsCommandTest, ArmOfTwoJointsIsRefused) {
  Robot("ee_frame: tool_tip", "ee_frame: upper_arm_link");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf",
            "has 2 movable joints [shoulder_pan_joint, shoulder_lift_joint]; expected at least 6");
}

TEST_F(RobotsCommandTest, UrdfWithoutLimitsIsRefused) {
  Robot("", "",
        "<limit lower=\"-3.141592653589793\" upper=\"3.141592653589793\" "
        "velocity=\"3.141592653589793\" effort=\"150\"/>",
        "");
  ExpectBad(At("urdf: ur5e_ridgeback.urdf"), "arm.urdf",
            "joint 'elbow_joint' (revolute) has no <limit");
}

TEST_F(RobotsCommandTest, FootprintThatDoesNotEncloseTheBaseIsRefused) {
  Robot("footprint: [[0.48, 0.3965], [-0.48, 0.3965], [-0.48, -0.3965], [0.48, -0.3965]]",
        "footprint: [[0.3, 0.3], [-0.3, 0.3], [-0.3, -0.3], [0.3, -0.3]]");
  ExpectBad(At("footprint:"), "base.footprint", "the footprint does not enclose the base");
}

TEST_F(RobotsCommandTest, HomeOfTheWrongSizeIsRefused) {
  Robot("{name: push, q: [0.0, -2.70526,", "{name: push, q: [");
  ExpectBad(At("{name: push, q:"), "homes[1].q", "expected 6 values (one per arm joint");
}

TEST_F(RobotsCommandTest, UnknownKeyIsRefusedWithASuggestion) {
  Robot("  clearance_m: 0.018", "  clearence_m: 0.018");
  ExpectBad(At("clearence_m"), "base.clearence_m", "did you mean 'clearance_m'?");
}

TEST_F(RobotsCommandTest, BaseLimitsMustMatchTheBaseType) {
  Robot("type: omni", "type: diff_drive");
  ExpectBad(At("velocity_limit:"), "base.velocity_limit",
            "expected 2 values (one per input of a diff_drive base), found 3");
}

}  // namespace
