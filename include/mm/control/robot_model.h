// The controller's robot model: the chain from the world through the base to one end-effector
// frame, loaded once from a URDF and immutable afterwards; its sizes (dims.h) come from the
// base type and the URDF. Buffers for computations live apart from
// it (KinematicsData), as in Pinocchio's Model/Data split.
#pragma once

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
  int joint = 0;   ///< index 0..n_q-1 of the movable joint that moves it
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

/// What RobotModel builds: the base type, the URDF (a file, or its text) and the frames.
struct RobotDescription {
  BaseType base = BaseType::kOmni;
  std::string urdf_path;  ///< read when urdf_text is empty
  std::string urdf_text;  ///< the URDF itself (tests); urdf_path then only names it in messages
  std::string ee_frame = "tool_tip";
  /// The link the arm is mounted on (the chassis). The arm is the chain's movable joints from
  /// it to ee_frame. For an omni or diff-drive base, the chain from the URDF's root to it is
  /// either the planar base's prismatic x, prismatic y and yaw joints (as in
  /// models/ur10_ridgeback.urdf) or has no movable joint, and the base's planar joints are then
  /// added at the root. For a fixed base it has no movable joint. Empty: the URDF's root, with
  /// the planar joints being the chain's first three movable joints for an omni or diff-drive
  /// base.
  std::string base_link;
};

/// The default robot: the UR10 on the omnidirectional Ridgeback, models/ur10_ridgeback.urdf,
/// with the foam tip `tool_tip` as EE.
RobotDescription DefaultRobotDescription();

/// The chain world -> base (x, y, yaw; or none) -> arm joints -> EE frame.
///
/// Each joint's frame is pre-rotated at load time so that its axis is its local z: the chain
/// is then X_W,i = X_W,i-1 * parent_to_joint[i] * Motion_z(q_i), with Motion_z a rotation about
/// z (revolute) or a translation along z (prismatic), and the EE at X_W,8 * joint_to_ee.
class RobotModel {
 public:
  /// Builds the model `description` asks for. Throws std::runtime_error naming the file when
  /// it is missing or not valid URDF, when a frame is unknown (listing the valid frames), or
  /// when the chain does not fit the base type or the capacity (listing what it found).
  static RobotModel FromDescription(const RobotDescription& description);
  /// An omnidirectional base whose planar joints are the chain's first three (base_link
  /// empty): loads `path` and extracts the chain to `ee_frame`.
  static RobotModel FromUrdfFile(const std::string& path, const std::string& ee_frame);
  /// Same, from URDF text; `source_name` stands for the file name in messages.
  static RobotModel FromUrdfString(const std::string& urdf_xml, const std::string& ee_frame,
                                   const std::string& source_name = "<urdf string>");

  /// The project's model: models/ur10_ridgeback.urdf with the foam tip `tool_tip` as EE.
  static std::string DefaultUrdfPath();
  static constexpr const char* kDefaultEeFrame = "tool_tip";

  BaseType base_type() const { return base_type_; }
  int n_q_base() const { return BaseCoordinates(base_type_); }  ///< 3 or 0
  int n_u_base() const { return BaseInputs(base_type_); }       ///< 3, 2 or 0
  int n_arm() const { return static_cast<int>(joints_.size()) - n_q_base(); }
  int n_q() const { return static_cast<int>(joints_.size()); }  ///< entries of q
  int n_u() const { return n_u_base() + n_arm(); }              ///< entries of u
  Dims dims() const { return {base_type_, n_arm()}; }

  /// The n_q coordinates' joints: the base's x, y, yaw (if it moves), then the arm's.
  const std::vector<JointInfo>& joints() const { return joints_; }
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

  VectorNd lower_limits() const;  ///< n_q position limits (+-inf: none)
  VectorNd upper_limits() const;

 private:
  RobotModel() = default;

  BaseType base_type_ = BaseType::kOmni;
  std::string source_;
  std::string ee_frame_;
  std::vector<JointInfo> joints_;
  std::vector<Transform> parent_to_joint_;
  Transform joint_to_ee_;
  std::vector<LinkFrame> links_;
  std::vector<LinkCollision> collisions_;
};

}  // namespace mm::control
