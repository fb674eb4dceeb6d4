// The MJCF generator (mm/sim/mjcf_robot.h) on inline robots: a fixed base has no base joints,
// a massless moving link gets MuJoCo's minimum mass, the FT body carries its neighbours, the EE
// rides on the foam, and a frame the robot file names must be in the URDF.
#include "mm/sim/mjcf_robot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

namespace mm::sim {
namespace {

// Six revolute joints in a row, then a tool frame with an FT body, a foam and the tip beside it.
std::string SixJointUrdf() {
  std::string s = "<robot name=\"six\"><link name=\"l0\"/>";
  for (int i = 1; i <= 6; ++i) {
    const std::string p = "l" + std::to_string(i - 1), c = "l" + std::to_string(i);
    s += "<link name=\"" + c + "\"" +
         (i == 3 ? "/>"
                 : "><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
                   "izz=\"0.01\"/></inertial></link>");
    s += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + p +
         "\"/><child link=\"" + c + "\"/><origin xyz=\"0 0 0.1\" rpy=\"" +
         (i % 2 ? "1.5707963267948966" : "0") +
         " 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" velocity=\"2\" "
         "effort=\"20\"/></joint>";
  }
  s += "<link name=\"tool\"/><joint name=\"tj\" type=\"fixed\"><parent link=\"l6\"/><child "
       "link=\"tool\"/></joint>";
  s += "<link name=\"ft\"><inertial><mass value=\"0.3\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
       "izz=\"1e-4\"/></inertial></link>"
       "<joint name=\"ftj\" type=\"fixed\"><parent link=\"tool\"/><child link=\"ft\"/><origin "
       "xyz=\"0 0 0.01\"/></joint>";
  s += "<link name=\"ft_frame\"/><joint name=\"ffj\" type=\"fixed\"><parent link=\"tool\"/><child "
       "link=\"ft_frame\"/><origin xyz=\"0 0 0.02\"/></joint>";
  s += "<link name=\"foam\"><inertial><mass value=\"0.02\"/><inertia ixx=\"1e-6\" iyy=\"1e-6\" "
       "izz=\"1e-6\"/></inertial></link>"
       "<joint name=\"foam_joint\" type=\"fixed\"><parent link=\"tool\"/><child "
       "link=\"foam\"/><origin xyz=\"0 0 0.2\"/></joint>";
  s += "<link name=\"tip\"/><joint name=\"tipj\" type=\"fixed\"><parent link=\"tool\"/><child "
       "link=\"tip\"/><origin xyz=\"0 0 0.25\"/></joint>";
  return s + "</robot>";
}

RobotSpec Spec(BaseType type) {
  RobotSpec r;
  r.name = "six";
  r.base.type = type;
  r.base.velocity_limit.assign(BaseInputs(type), 1.0);
  r.arm.base_link = "l0";
  r.arm.mount_xyz_m = Eigen::Vector3d(0.1, 0, 0.5);
  r.tool.ee_frame = "tip";
  r.tool.foam_link = "foam";
  r.ft_sensor = {"ft_frame", "ft"};
  r.lidar.frame = "lidar";
  return r;
}

struct Compiled {
  mjModel* m = nullptr;
  ~Compiled() { mj_deleteModel(m); }
};

void Compile(const std::string& text, Compiled* out) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  ASSERT_EQ(mj_makeEmptyFileVFS(vfs.get(), "six.xml", static_cast<int>(text.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "six.xml")], text.data(), text.size());
  char error[1024] = "";
  out->m = mj_loadXML("six.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  ASSERT_NE(out->m, nullptr) << error << "\n" << text;
}

TEST(MjcfRobot, FixedBaseHasOnlyTheArmAndTheFoam) {
  const UrdfTree urdf = ParseUrdf(SixJointUrdf(), "six.urdf");
  Compiled c;
  Compile(RobotMjcf(Spec(BaseType::kFixed), urdf), &c);
  EXPECT_EQ(c.m->nv, 7);  // six arm joints and the foam slide
  EXPECT_EQ(c.m->nu, 6);
  EXPECT_LT(mj_name2id(c.m, mjOBJ_JOINT, "base_x_joint"), 0);
  const int limits = mj_name2id(c.m, mjOBJ_NUMERIC, "mm_velocity_limit");
  EXPECT_EQ(c.m->numeric_size[limits], 6);
  // l3 has no inertial but moves: 1 g.
  EXPECT_EQ(c.m->body_mass[mj_name2id(c.m, mjOBJ_BODY, "l3")], 0.001);
}

TEST(MjcfRobot, FtBodyCarriesTheToolAndTheTipRidesOnTheFoam) {
  const UrdfTree urdf = ParseUrdf(SixJointUrdf(), "six.urdf");
  Compiled c;
  Compile(RobotMjcf(Spec(BaseType::kDiffDrive), urdf), &c);
  const int ft = mj_name2id(c.m, mjOBJ_BODY, "ft"), foam = mj_name2id(c.m, mjOBJ_BODY, "foam");
  ASSERT_GE(ft, 0);
  ASSERT_GE(foam, 0);
  EXPECT_EQ(c.m->body_parentid[foam], ft);
  EXPECT_EQ(c.m->site_bodyid[mj_name2id(c.m, mjOBJ_SITE, "ft_frame")], ft);
  const int tip = mj_name2id(c.m, mjOBJ_SITE, "tip");
  EXPECT_EQ(c.m->site_bodyid[tip], foam);
  EXPECT_NEAR(c.m->site_pos[3 * tip + 2], 0.05, 1e-15);  // 0.25 - 0.2
  EXPECT_EQ(c.m->jnt_type[mj_name2id(c.m, mjOBJ_JOINT, "foam_joint")], mjJNT_SLIDE);
  EXPECT_EQ(c.m->nsensor, 2);
  const int limits = mj_name2id(c.m, mjOBJ_NUMERIC, "mm_velocity_limit");
  EXPECT_EQ(c.m->numeric_size[limits], 2 + 6);  // v, wz and the arm
  EXPECT_GE(mj_name2id(c.m, mjOBJ_SITE, "lidar"), 0);
}

TEST(MjcfRobot, UnknownFramesAreErrors) {
  const UrdfTree urdf = ParseUrdf(SixJointUrdf(), "six.urdf");
  RobotSpec r = Spec(BaseType::kOmni);
  r.arm.base_link = "nope";
  EXPECT_THROW(RobotMjcf(r, urdf), UrdfError);
  r = Spec(BaseType::kOmni);
  r.tool.ee_frame = "nope";
  EXPECT_THROW(RobotMjcf(r, urdf), UrdfError);
}

}  // namespace
}  // namespace mm::sim
