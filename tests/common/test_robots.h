// Robots of other sizes than the default UR10 on the omni Ridgeback, for the size-generic
// tests: inline URDFs (a Panda-like 7-joint arm from the Panda's published modified DH table,
// optionally on a prismatic torso) and descriptions on omni, diff-drive and fixed bases.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "mm/control/robot_model.h"

namespace mm::test {

/// The Panda's modified (Craig) DH table (frankaemika.github.io/docs/control_parameters.html,
/// via ../shared/FACTS-wave3.md W3.2): a, d, alpha per joint J1..J7 and the flange's d, and its
/// joint limits (rad, rad/s).
struct PandaRow {
  double a, d, alpha, q_min, q_max, qdot_max;
};
inline const PandaRow kPandaDh[7] = {
    {0.0, 0.333, 0.0, -2.8973, 2.8973, 2.175},
    {0.0, 0.0, -M_PI / 2, -1.7628, 1.7628, 2.175},
    {0.0, 0.316, M_PI / 2, -2.8973, 2.8973, 2.175},
    {0.0825, 0.0, M_PI / 2, -3.0718, -0.0698, 2.175},
    {-0.0825, 0.384, -M_PI / 2, -2.8973, 2.8973, 2.61},
    {0.0, 0.0, M_PI / 2, -0.0175, 3.7525, 2.61},
    {0.088, 0.0, M_PI / 2, -2.8973, 2.8973, 2.61},
};
inline constexpr double kPandaFlangeD = 0.107;

/// A URDF rooted at `base_link` (a 0.4 m chassis box with a collision cylinder on the arm's
/// first link): optionally a prismatic torso (z, 0..0.5 m), then the Panda's 7 joints mounted
/// 0.3 m above the chassis, a flange and a `tool_tip` 0.1 m beyond it. Each modified DH row
/// Rx(alpha) Tx(a) Rz(theta) Tz(d) becomes a joint origin xyz (a, -d sin alpha, d cos alpha),
/// rpy (alpha, 0, 0), axis z.
inline std::string PandaUrdf(bool torso) {
  auto num = [](double v) { return std::to_string(v); };
  std::string u = "<robot name='panda_test'><link name='base_link'/>";
  std::string parent = "base_link";
  if (torso) {
    u += "<link name='torso'/><joint name='torso_joint' type='prismatic'><parent "
         "link='base_link'/><child link='torso'/><origin xyz='0 0 0.2'/><axis xyz='0 0 1'/>"
         "<limit lower='0' upper='0.5' velocity='0.1' effort='100'/></joint>";
    parent = "torso";
  }
  u += "<link name='panda_link0'/><joint name='mount' type='fixed'><parent link='" + parent +
       "'/><child link='panda_link0'/><origin xyz='0.2 0 0.3'/></joint>";
  parent = "panda_link0";
  for (int i = 0; i < 7; ++i) {
    const PandaRow& r = kPandaDh[i];
    const std::string link = "panda_link" + std::to_string(i + 1);
    u += "<link name='" + link + "'>";
    if (i == 1) {
      u += "<collision><origin xyz='0 0 0'/><geometry><cylinder radius='0.06' "
           "length='0.2'/></geometry></collision>";
    }
    u += "</link><joint name='panda_joint" + std::to_string(i + 1) +
         "' type='revolute'><parent link='" + parent + "'/><child link='" + link +
         "'/><origin xyz='" + num(r.a) + " " + num(-r.d * std::sin(r.alpha)) + " " +
         num(r.d * std::cos(r.alpha)) + "' rpy='" + num(r.alpha) +
         " 0 0'/><axis xyz='0 0 1'/><limit lower='" + num(r.q_min) + "' upper='" +
         num(r.q_max) + "' velocity='" + num(r.qdot_max) + "' effort='87'/></joint>";
    parent = link;
  }
  u += "<link name='flange'/><joint name='flange_joint' type='fixed'><parent link='" + parent +
       "'/><child link='flange'/><origin xyz='0 0 " + num(kPandaFlangeD) +
       "'/></joint><link name='tool_tip'/><joint name='tip_joint' type='fixed'><parent "
       "link='flange'/><child link='tool_tip'/><origin xyz='0 0 0.1'/></joint></robot>";
  return u;
}

inline control::RobotDescription PandaDescription(control::BaseType base, bool torso) {
  control::RobotDescription d;
  d.base = base;
  d.urdf_text = PandaUrdf(torso);
  d.urdf_path = torso ? "panda_torso_test.urdf" : "panda_test.urdf";
  d.ee_frame = "tool_tip";
  d.base_link = "base_link";
  return d;
}

/// The default URDF's UR10 (its planar joints) on a differential-drive base.
inline control::RobotDescription Ur10DiffDriveDescription() {
  control::RobotDescription d = control::DefaultRobotDescription();
  d.base = control::BaseType::kDiffDrive;
  return d;
}

/// One robot of each kind the size-generic tests cover, with a readable name.
struct TestRobot {
  const char* name;
  control::RobotDescription description;
};

inline std::vector<TestRobot> TestRobots() {
  using control::BaseType;
  return {{"ur10_omni", control::DefaultRobotDescription()},
          {"ur10_diff_drive", Ur10DiffDriveDescription()},
          {"panda_omni", PandaDescription(BaseType::kOmni, false)},
          {"panda_diff_drive", PandaDescription(BaseType::kDiffDrive, false)},
          {"panda_fixed", PandaDescription(BaseType::kFixed, false)},
          {"panda_torso_omni", PandaDescription(BaseType::kOmni, true)}};
}

}  // namespace mm::test
