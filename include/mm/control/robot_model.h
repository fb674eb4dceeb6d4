// The controller's robot model: the 9-joint chain from the world to one end-effector frame,
// loaded once from a URDF and immutable afterwards. Buffers for computations live apart from
// it (KinematicsData), as in Pinocchio's Model/Data split.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mm/control/dims.h"
#include "mm/control/se3.h"

namespace mm::control {

enum class JointType { kPrismatic, kRevolute };

/// One movable joint of the chain, with its URDF limits (SI units: m, rad, m/s, rad/s).
struct JointInfo {
  std::string name;
  JointType type = JointType::kRevolute;
  double lower = 0.0, upper = 0.0;  ///< position limits; +-inf for continuous joints
  double velocity = 0.0;            ///< velocity limit
  double effort = 0.0;
};

/// A rigid transform stored as rotation + translation (cheaper to compose than 4x4).
struct Transform {
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
};

/// A link rigidly attached to one chain joint's moving frame (the pre-rotated frame below).
struct LinkFrame {
  std::string link;
  int joint = 0;   ///< index 0..8 of the movable joint that moves it
  Transform X_JL;  ///< the link's frame in that joint's moving frame
};

/// A URDF <collision> cylinder (axis = the geometry frame's z) or sphere of a link in LinkFrame.
struct LinkCollision {
  std::string link;
  int joint = 0;        ///< as LinkFrame::joint
  Transform X_JG;       ///< the geometry frame in the joint's moving frame
  bool sphere = false;  ///< a sphere (length 0) instead of a cylinder
  double radius = 0.0;  ///< m
  double length = 0.0;  ///< m, the cylinder's full length
};

/// The chain world -> base x -> base y -> base yaw -> 6 arm joints -> EE frame.
///
/// Each joint's frame is pre-rotated at load time so that its axis is its local z: the chain
/// is then X_W,i = X_W,i-1 * parent_to_joint[i] * Motion_z(q_i), with Motion_z a rotation about
/// z (revolute) or a translation along z (prismatic), and the EE at X_W,8 * joint_to_ee.
class RobotModel {
 public:
  /// Loads `path` and extracts the chain to `ee_frame`. Throws std::runtime_error naming the
  /// file when it is missing or not valid URDF, when the frame is unknown (listing the valid
  /// frames), or when the chain does not have the 9 expected joints (listing what it found).
  static RobotModel FromUrdfFile(const std::string& path, const std::string& ee_frame);
  /// Same, from URDF text; `source_name` stands for the file name in messages.
  static RobotModel FromUrdfString(const std::string& urdf_xml, const std::string& ee_frame,
                                   const std::string& source_name = "<urdf string>");

  /// The project's model: models/ur10_ridgeback.urdf with the foam tip `tool_tip` as EE.
  static std::string DefaultUrdfPath();
  static constexpr const char* kDefaultEeFrame = "tool_tip";

  const std::array<JointInfo, kNumJoints>& joints() const { return joints_; }
  const std::string& ee_frame() const { return ee_frame_; }
  const std::string& source() const { return source_; }

  /// Fixed transform from joint i-1's moving frame (the world for i = 0) to joint i's frame.
  const Transform& parent_to_joint(int i) const { return parent_to_joint_[i]; }
  /// Fixed transform from the last joint's moving frame to the EE frame.
  const Transform& joint_to_ee() const { return joint_to_ee_; }

  /// Every link moved by a chain joint (sorted by name), and their collision cylinders and
  /// spheres (other collision shapes, and links fixed to the world, are not listed).
  const std::vector<LinkFrame>& links() const { return links_; }
  const std::vector<LinkCollision>& collisions() const { return collisions_; }
  /// The link named `name`; throws std::invalid_argument listing links() when it is not one.
  const LinkFrame& link(const std::string& name) const;

  Vector9d lower_limits() const;
  Vector9d upper_limits() const;

 private:
  RobotModel() = default;

  std::string source_;
  std::string ee_frame_;
  std::array<JointInfo, kNumJoints> joints_;
  std::array<Transform, kNumJoints> parent_to_joint_;
  Transform joint_to_ee_;
  std::vector<LinkFrame> links_;
  std::vector<LinkCollision> collisions_;
};

}  // namespace mm::control
