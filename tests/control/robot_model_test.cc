#include "mm/control/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/files.h"
#include "mm/control/kinematics.h"

namespace mm::control {
namespace {

using ::testing::HasSubstr;

RobotModel DefaultModel() {
  return RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), RobotModel::kDefaultEeFrame);
}

TEST(RobotModel, LoadsTheNineJointChainInOrder) {
  const RobotModel model = DefaultModel();
  const char* names[] = {"base_x_joint",       "base_y_joint",        "base_yaw_joint",
                         "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                         "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(model.joints()[i].name, names[i]);
  EXPECT_EQ(model.joints()[0].type, JointType::kPrismatic);
  EXPECT_EQ(model.joints()[1].type, JointType::kPrismatic);
  for (int i = 2; i < kNumJoints; ++i) EXPECT_EQ(model.joints()[i].type, JointType::kRevolute);
  EXPECT_TRUE(std::isinf(model.joints()[2].lower));  // continuous yaw
  EXPECT_DOUBLE_EQ(model.joints()[5].upper, M_PI);   // elbow, noetic URDF
  EXPECT_DOUBLE_EQ(model.joints()[3].velocity, 2.094);
  EXPECT_DOUBLE_EQ(model.joints()[8].effort, 56.0);
}

// docs/sources.md §1: at q = 0 the flange is at (a2 + a3, -(d4 + d6), d1 - d5) in the UR Base
// frame, and the Base frame sits at (0.27, 0.01, 0.653) in the base frame.
TEST(RobotModel, FlangeAtZeroMatchesDhParameters) {
  const RobotModel model = RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), "flange");
  KinematicsData data;
  ComputeKinematics(model, Vector9d::Zero(), &data);
  const Vector3d expected = Vector3d(0.27, 0.01, 0.653) +
                            Vector3d(-0.612 - 0.5723, -(0.163941 + 0.0922), 0.1273 - 0.1157);
  EXPECT_LT((data.X_WE.p - expected).norm(), 1e-12);
}

// docs/sources.md §1: tool tip in the base frame at the home configurations, tool z along +x.
TEST(RobotModel, ToolTipAtHomeConfigurations) {
  const RobotModel model = DefaultModel();
  KinematicsData data;
  Vector9d q = Vector9d::Zero();
  q.tail<6>() << 0, -2.3562, -1.5708, -2.3562, -1.5708, 1.5708;  // standard
  ComputeKinematics(model, q, &data);
  EXPECT_LT((data.X_WE.p - Vector3d(1.4896, -0.1539, 0.6927)).norm(), 2e-4);
  EXPECT_LT((data.X_WE.q.toRotationMatrix().col(2) - Vector3d::UnitX()).norm(), 1e-4);
  q.tail<6>() << 0, -2.70526, -1.5708, -2.007128, -1.5708, 1.5708;  // push
  ComputeKinematics(model, q, &data);
  EXPECT_LT((data.X_WE.p - Vector3d(1.4487, -0.1539, 0.4046)).norm(), 2e-4);
}

TEST(RobotModel, MissingFileNamesTheFile) {
  try {
    RobotModel::FromUrdfFile("/nonexistent/robot.urdf", "tool_tip");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

TEST(RobotModel, BadXmlNamesTheSource) {
  try {
    RobotModel::FromUrdfString("<robot name='x'><link name='a'>", "a", "broken.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("broken.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("not a valid URDF"));
  }
}

// TinyXML reads past the end of a text that ends inside a UTF-8 sequence (found by the
// fuzzer: "<mass value=\"4" then 0xF2 bytes): such text is refused before any parser sees it.
TEST(RobotModel, TextThatIsNotUtf8IsRefusedWithItsLine) {
  for (const std::string& tail : {std::string("4\xF2\xF2\xF2"), std::string("\xC3"),
                                  std::string("\x80x"), std::string("a\0b", 3)}) {
    try {
      RobotModel::FromUrdfString("<robot name='x'>\n<link name='a'>\n<mass value=\"" + tail, "a",
                                 "bad.urdf");
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("'bad.urdf':3: not a valid URDF: not UTF-8 text"));
    }
  }
  // Well-formed multi-byte text is fine (it then fails as XML, not as UTF-8).
  try {
    RobotModel::FromUrdfString("<robot name='\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80'>", "a",
                               "ok.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), Not(HasSubstr("UTF-8")));
  }
}

TEST(RobotModel, UnknownFrameListsTheValidFrames) {
  try {
    RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), "gripper");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame 'gripper' not in model"));
    EXPECT_THAT(e.what(), HasSubstr("ur10_ridgeback.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("tool_tip"));
    EXPECT_THAT(e.what(), HasSubstr("ft_sensor"));
  }
}

TEST(RobotModel, ChainWithTooFewJointsIsRejected) {
  try {
    RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), "shoulder_link");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected 6 to 9 movable arm joints to 'shoulder_link'"));
    EXPECT_THAT(e.what(), HasSubstr("found 1 (movable joints: 4)"));
    EXPECT_THAT(e.what(), HasSubstr("shoulder_pan_joint"));
  }
}

TEST(RobotModel, BaseMustMoveAlongWorldAxes) {
  // A 9-joint chain whose first prismatic joint slides along z: B(q) would not apply.
  std::string urdf = "<robot name='r'><link name='world'/>";
  const char* axes[] = {"0 0 1", "0 1 0", "0 0 1", "0 0 1", "0 1 0",
                        "0 1 0", "0 1 0", "0 0 1", "0 1 0"};
  std::string parent = "world";
  for (int i = 0; i < 9; ++i) {
    const std::string child = "l" + std::to_string(i);
    urdf += "<link name='" + child + "'/><joint name='j" + std::to_string(i) + "' type='" +
            (i < 2 ? "prismatic" : "revolute") + "'><parent link='" + parent + "'/><child link='" +
            child + "'/><origin xyz='0 0 0.1'/><axis xyz='" + axes[i] +
            "'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>";
    parent = child;
  }
  urdf += "</robot>";
  try {
    RobotModel::FromUrdfString(urdf, "l8", "inline.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("inline.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("base joint 'j0' does not move along the world x axis"));
  }
}

// Found by urdf_loader_fuzz (tests/fuzz/corpus/urdf_loader_fuzz/regress_*): urdfdom accepts
// a joint whose parent link is its child. The walk to the root looped forever, and, when
// urdfdom rejected the model for another fault, its links (a shared_ptr cycle) leaked, which
// LeakSanitizer reports in tools/test.sh --sanitize.
std::string DefaultUrdfWith(const std::string& from, const std::string& to) {
  std::string urdf = mm::test::ReadFile(RobotModel::DefaultUrdfPath());
  const std::size_t at = urdf.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) urdf.replace(at, from.size(), to);
  return urdf;
}

std::string RuntimeErrorOf(const std::string& urdf) {
  try {
    RobotModel::FromUrdfString(urdf, RobotModel::kDefaultEeFrame, "loop.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

const char kWrist3Parent[] = "<parent link=\"wrist_2_link\"/><child link=\"wrist_3_link\"/>";
const char kWrist3Self[] = "<parent link=\"wrist_3_link\"/><child link=\"wrist_3_link\"/>";

TEST(RobotModel, JointThatIsItsOwnParentIsRejected) {
  const std::string message = RuntimeErrorOf(DefaultUrdfWith(kWrist3Parent, kWrist3Self));
  EXPECT_THAT(message, HasSubstr("loop.urdf"));
  EXPECT_THAT(message,
              HasSubstr("joint 'wrist_3_joint' closes a loop: link 'wrist_3_link' would be its "
                        "own ancestor"));
}

TEST(RobotModel, LoopOfTwoJointsIsRejected) {
  // flange's fixed joint made the parent of wrist_3_link: wrist_3 -> flange -> wrist_3.
  const std::string message = RuntimeErrorOf(
      DefaultUrdfWith(kWrist3Parent, "<parent link=\"flange\"/><child link=\"wrist_3_link\"/>"));
  EXPECT_THAT(message, HasSubstr("closes a loop"));
}

TEST(RobotModel, LoopInAModelUrdfdomRejectsIsReportedWithoutLeaking) {
  // Two roots as well (base_x_joint removed): urdfdom would build the cyclic tree, then fail.
  std::string urdf = DefaultUrdfWith(kWrist3Parent, kWrist3Self);
  const std::size_t begin = urdf.find("<joint name=\"base_x_joint\"");
  ASSERT_NE(begin, std::string::npos);
  urdf.erase(begin, urdf.find("</joint>", begin) + 8 - begin);
  EXPECT_THAT(RuntimeErrorOf(urdf), HasSubstr("joint 'wrist_3_joint' closes a loop"));
}

}  // namespace
}  // namespace mm::control
