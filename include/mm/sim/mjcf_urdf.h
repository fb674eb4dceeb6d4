// A URDF as the MJCF generator (mjcf_robot.h) and `mmsim robot check` need it: links with their
// inertials and collision primitives, joints with origins, axes and limits, each with the line
// it was written on, so that a fault is reported as FILE:LINE. Parsed with TinyXML (what
// urdfdom is built on) rather than urdfdom itself, which gives neither line numbers nor a
// message for a link that a joint names but nobody defines.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace mm::sim {

/// A fault in a URDF: "FILE:LINE: what". line() is 0 when the fault has no line (no <robot>).
class UrdfError : public std::runtime_error {
 public:
  UrdfError(const std::string& message, int line) : std::runtime_error(message), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll), URDF's convention.
Eigen::Matrix3d RpyToRotation(const Eigen::Vector3d& rpy);

struct UrdfGeometry {
  enum Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full extents
  double radius = 0.0;
  double length = 0.0;  ///< the cylinder's full length
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

struct UrdfInertial {
  bool present = false;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  double mass = 0.0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CoM, in the origin's frame
};

struct UrdfLink {
  std::string name;
  int line = 0;
  UrdfInertial inertial;
  std::vector<UrdfGeometry> collisions;
  int parent_joint = -1;          ///< index in UrdfTree::joints; -1 for the root
  std::vector<int> child_joints;  ///< in file order
};

struct UrdfJoint {
  enum Type { kFixed, kRevolute, kContinuous, kPrismatic, kOther };
  std::string name;
  int line = 0;
  Type type = kFixed;
  std::string type_name;
  std::string parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, in the joint frame
  bool has_limit = false;
  double lower = 0.0, upper = 0.0, velocity = 0.0, effort = 0.0;
  bool movable() const { return type == kRevolute || type == kContinuous || type == kPrismatic; }
};

struct UrdfTree {
  std::string source;  ///< the file, for messages
  std::string name;    ///< <robot name>
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  int root = -1;  ///< the one link without a parent

  /// Index of link `name`, or -1.
  int FindLink(const std::string& name) const;
  /// The joints from link `from` down to link `to`, root side first. Throws UrdfError naming
  /// both when `to` is not `from` or below it.
  std::vector<int> Path(const std::string& from, const std::string& to) const;
  /// "a, b, c" of every link (for "available: ..." in messages).
  std::string LinkNames() const;
};

/// Parses URDF text. Throws UrdfError "SOURCE:LINE: ..." for malformed XML, a missing or
/// duplicate name, a joint naming an undefined link, a link with two parents, a loop or more
/// than one root, a revolute or prismatic joint without <limit lower upper velocity>, and
/// numbers that are not numbers.
UrdfTree ParseUrdf(const std::string& text, const std::string& source);
/// The file's text parsed; a missing file is a UrdfError naming it.
UrdfTree ReadUrdfFile(const std::string& path);

}  // namespace mm::sim
