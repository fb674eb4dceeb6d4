// The generated MJCF (mjcf_robot.h): the model's options, assets, the base and the actuators;
// the arm's bodies come from mjcf_robot_arm.cc.
#include "mm/sim/mjcf_robot.h"

#include <cmath>
#include <string>
#include <vector>

namespace mm::sim {
namespace {

using control::FormatNumber;
using detail::PoseAttributes;
using detail::Vec3;

// The options, rendering and collision classes of the curated UR10 model
// (models/ur10_ridgeback.xml explains each), so that every robot runs in the same world.
constexpr const char* kHeader = R"(  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality offsamples="4"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.26 0.28 0.3"
             width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="20 20" reflectance="0.05"/>
    <material name="chassis" rgba="0.95 0.75 0.1 1"/>
    <material name="robot" rgba="0.7 0.72 0.75 1"/>
  </asset>
  <default>
    <default class="robot">
      <geom group="2" contype="3" conaffinity="0"/>
      <default class="chassis">
        <geom contype="1" conaffinity="0"/>
      </default>
    </default>
  </default>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 6" dir="0.3 0.2 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" size="30 30 0.05" material="floor" contype="1"
          conaffinity="2" friction="0.4 0.005 0.0001"/>
)";

constexpr const char* kCameras =
    R"(      <camera name="side" mode="track" pos="0.8 -3.6 1.5" xyaxes="1 0 0 0 0.35 1"/>
      <camera name="overview" mode="track" pos="-2.6 -2.6 2.4" xyaxes="1 -1 0 0.45 0.45 1"/>
)";

// The planar base's joints; the caller closes the three bodies.
constexpr const char* kPlanarJoints = R"(    <body name="base_x_link">
    <joint name="base_x_joint" type="slide" axis="1 0 0"/>
    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
    <body name="base_y_link">
    <joint name="base_y_joint" type="slide" axis="0 1 0"/>
    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
    <body name="base_link" childclass="robot">
      <joint name="base_yaw_joint" type="hinge" axis="0 0 1"/>
)";

// The chassis, riser, cameras and lidar inside base_link.
std::string BaseContents(const RobotSpec& r, double mass_kg) {
  const RobotBaseSpec& b = r.base;
  std::string out = "      <inertial pos=\"" + Vec3(b.com_m) + "\" mass=\"" +
                    FormatNumber(mass_kg) + "\" diaginertia=\"" + Vec3(b.inertia_kg_m2) + "\"/>\n";
  const Eigen::Vector3d chassis(0.0, 0.0, b.clearance_m + 0.5 * b.size_m.z());
  out += "      <geom name=\"chassis\" class=\"chassis\" type=\"box\" pos=\"" + Vec3(chassis) +
         "\" size=\"" + Vec3(0.5 * b.size_m) + "\" material=\"chassis\"/>\n";
  const double deck = b.clearance_m + b.size_m.z();
  const Eigen::Vector3d& m = r.arm.mount_xyz_m;
  if (b.riser_radius_m > 0.0 && m.z() > deck) {
    const Eigen::Vector3d at(m.x(), m.y(), 0.5 * (deck + m.z()));
    out += "      <geom name=\"riser\" class=\"chassis\" type=\"cylinder\" pos=\"" + Vec3(at) +
           "\" size=\"" + FormatNumber(b.riser_radius_m) + " " +
           FormatNumber(0.5 * (m.z() - deck)) + "\" material=\"chassis\"/>\n";
  }
  // The curated model's viewpoints, following the base.
  out += kCameras;
  if (!r.lidar.frame.empty()) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = r.lidar.xyz_m;
    X.linear() = RpyToRotation(Eigen::Vector3d(0.0, 0.0, r.lidar.yaw_rad));
    out += "      <site name=\"" + r.lidar.frame + "\"" + PoseAttributes(X) +
           " size=\"0.01\" rgba=\"1 0 0 1\"/>\n";
  }
  return out;
}

// The base joints in separate bodies (the curated model says why) and base_link; the caller
// closes the bodies it opened. Returns how many it opened.
int OpenBase(const RobotSpec& r, std::string* out) {
  if (r.base.type == BaseType::kFixed) {
    *out +=
        "    <body name=\"base_link\" childclass=\"robot\">\n" + BaseContents(r, r.base.mass_kg);
    return 1;
  }
  // Both kinds of moving base have the planar pose as joints; a diff-drive base's actuation
  // keeps its sideways velocity at zero (World), as its wheels would.
  *out += kPlanarJoints;
  // The two slide bodies' 2 g come off the base's mass.
  *out += BaseContents(r, r.base.mass_kg - 0.002);
  return 3;
}

std::string Actuators(const RobotSpec& r, const UrdfTree& urdf, const std::vector<int>& arm) {
  std::string out = "  <actuator>\n";
  if (r.base.type != BaseType::kFixed) {
    const std::string range =
        "-" + FormatNumber(r.base.effort_limit) + " " + FormatNumber(r.base.effort_limit);
    for (const char* j : {"base_x_joint", "base_y_joint", "base_yaw_joint"}) {
      out += "    <motor name=\"" + std::string(j) + "\" joint=\"" + j + "\" ctrlrange=\"" + range +
             "\"/>\n";
    }
  }
  for (int k : arm) {
    const UrdfJoint& j = urdf.joints[k];
    const std::string range = j.effort > 0.0 ? " ctrlrange=\"-" + FormatNumber(j.effort) + " " +
                                                   FormatNumber(j.effort) + "\""
                                             : "";
    out += "    <motor name=\"" + j.name + "\" joint=\"" + j.name + "\"" + range + "/>\n";
  }
  return out + "  </actuator>\n";
}

}  // namespace

std::vector<int> ArmJoints(const RobotSpec& robot, const UrdfTree& urdf) {
  std::vector<int> movable;
  for (int k : urdf.Path(robot.arm.base_link, robot.tool.ee_frame)) {
    if (urdf.joints[k].movable()) movable.push_back(k);
  }
  return movable;
}

std::string RobotMjcf(const RobotSpec& robot, const UrdfTree& urdf) {
  const std::vector<int> arm = ArmJoints(robot, urdf);
  std::string out = "<!-- Generated by mmsim from " + robot.source + " and " + urdf.source +
                    " (mm::sim::RobotMjcf); do not edit. -->\n<mujoco model=\"" + robot.name +
                    "\">\n";
  out += kHeader;
  const int open = OpenBase(robot, &out);
  out += detail::ArmBodiesXml(robot, urdf);
  for (int i = 0; i < open; ++i) out += "    </body>\n";
  out += "  </worldbody>\n";
  if (!robot.ft_sensor.frame.empty()) {
    out += "  <sensor>\n    <force name=\"ft_force\" site=\"" + robot.ft_sensor.frame +
           "\"/>\n    <torque name=\"ft_torque\" site=\"" + robot.ft_sensor.frame +
           "\"/>\n  </sensor>\n";
  }
  std::string limits;
  for (double v : robot.base.velocity_limit)
    limits += (limits.empty() ? "" : " ") + FormatNumber(v);
  for (int k : arm) limits += (limits.empty() ? "" : " ") + FormatNumber(urdf.joints[k].velocity);
  out += "  <custom>\n    <numeric name=\"mm_velocity_limit\" data=\"" + limits +
         "\"/>\n  </custom>\n";
  out += Actuators(robot, urdf, arm);
  return out + "</mujoco>\n";
}

}  // namespace mm::sim
