// The URDF reader of the MJCF generator (mm/sim/mjcf_urdf.h): trees, origins and limits read
// as written, and each fault named with its file and line.
#include "mm/sim/mjcf_urdf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace mm::sim {
namespace {

using ::testing::HasSubstr;

// A three-link chain; `joint2` is the second joint's element, to be replaced by the tests.
std::string Urdf(
    const std::string& joint2 =
        "<joint name=\"j2\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
        "<axis xyz=\"0 0 2\"/><limit lower=\"-1\" upper=\"1\" velocity=\"0.5\"/></joint>") {
  return "<robot name=\"r\">\n"
         "<link name=\"base\"/>\n"
         "<link name=\"a\"><inertial><origin xyz=\"0 0 0.1\"/><mass value=\"2\"/>"
         "<inertia ixx=\"1\" iyy=\"2\" izz=\"3\" ixy=\"0.1\"/></inertial>"
         "<collision><geometry><cylinder radius=\"0.1\" "
         "length=\"0.4\"/></geometry></collision></link>\n"
         "<link name=\"b\"/>\n"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>"
         "<origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"-2\" upper=\"2\" velocity=\"1.5\" effort=\"10\"/></joint>\n" +
         joint2 + "\n</robot>\n";
}

std::string Error(const std::string& text) {
  try {
    ParseUrdf(text, "r.urdf");
  } catch (const UrdfError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MjcfUrdf, ReadsTheTree) {
  const UrdfTree t = ParseUrdf(Urdf(), "r.urdf");
  ASSERT_EQ(t.links.size(), 3u);
  EXPECT_EQ(t.links[t.root].name, "base");
  const std::vector<int> path = t.Path("base", "b");
  ASSERT_EQ(path.size(), 2u);
  const UrdfJoint& j1 = t.joints[path[0]];
  EXPECT_EQ(j1.name, "j1");
  EXPECT_EQ(j1.type, UrdfJoint::kRevolute);
  EXPECT_TRUE(j1.origin.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(j1.origin.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  EXPECT_EQ(j1.velocity, 1.5);
  EXPECT_EQ(j1.effort, 10.0);
  const UrdfJoint& j2 = t.joints[path[1]];
  EXPECT_EQ(j2.axis, Eigen::Vector3d(0, 0, 1));  // normalized
  const UrdfLink& a = t.links[t.FindLink("a")];
  EXPECT_EQ(a.inertial.mass, 2.0);
  EXPECT_EQ(a.inertial.inertia(0, 1), 0.1);
  EXPECT_EQ(a.inertial.inertia(1, 0), 0.1);
  ASSERT_EQ(a.collisions.size(), 1u);
  EXPECT_EQ(a.collisions[0].kind, UrdfGeometry::kCylinder);
  EXPECT_EQ(a.collisions[0].length, 0.4);
  EXPECT_THAT(Error(Urdf()), "no error");
}

TEST(MjcfUrdf, PathBetweenUnrelatedLinksIsAnError) {
  const UrdfTree t = ParseUrdf(Urdf(), "r.urdf");
  EXPECT_THROW(t.Path("b", "a"), UrdfError);
  EXPECT_THROW(t.Path("base", "nope"), UrdfError);
}

TEST(MjcfUrdf, UndefinedLinkNamesTheLine) {
  EXPECT_THAT(
      Error(Urdf(
          "<joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>")),
      HasSubstr("r.urdf:6: joint 'j2' names link 'c', which is not defined"));
}

TEST(MjcfUrdf, LoopIsRefused) {
  EXPECT_THAT(
      Error(Urdf(
          "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"b\"/></joint>")),
      HasSubstr("closes a loop"));
}

TEST(MjcfUrdf, TwoParentsAreRefused) {
  EXPECT_THAT(
      Error(Urdf(
          "<joint name=\"j2\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>")),
      HasSubstr("r.urdf:6: link 'a' has two parent joints: 'j1' and 'j2'"));
}

TEST(MjcfUrdf, TwoRootsAreRefused) {
  EXPECT_THAT(Error(Urdf("")), HasSubstr("two root links: 'base' and 'b'"));
}

TEST(MjcfUrdf, RevoluteWithoutLimitIsRefused) {
  EXPECT_THAT(
      Error(Urdf(
          "<joint name=\"j2\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>")),
      HasSubstr("r.urdf:6: joint 'j2' (revolute) has no <limit"));
}

TEST(MjcfUrdf, EmptyRangeAndBadNumbersAreRefused) {
  EXPECT_THAT(
      Error(Urdf("<joint name=\"j2\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
                 "<limit lower=\"1\" upper=\"1\" velocity=\"1\"/></joint>")),
      HasSubstr("expected lower < upper"));
  EXPECT_THAT(Error(Urdf("<joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                         "<origin xyz=\"1 2\"/></joint>")),
              HasSubstr("r.urdf:6: <origin xyz=\"1 2\">: expected 3 finite numbers"));
  EXPECT_THAT(
      Error(Urdf(
          "<joint name=\"j2\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>")),
      HasSubstr("type 'floating' is not one of"));
}

TEST(MjcfUrdf, MalformedXmlNamesTheLine) {
  EXPECT_THAT(Error("<robot name=\"r\">\n<link name=\"a\">\n</robot>"), HasSubstr("r.urdf:"));
  EXPECT_THAT(Error("<notarobot/>"), HasSubstr("no <robot> element"));
  EXPECT_THAT(Error(""), HasSubstr("r.urdf"));
}

}  // namespace
}  // namespace mm::sim
