// /tf as the sim node publishes it every tick (REP 105's frames):
//
//   world -> odom -> base_link -> every link of the URDF the base or the arm moves
//                                 (laser, ur10_base_link, ..., wrist_3_link, ft_sensor,
//                                 tool_tip), and front_laser, the scan's frame
//
// base_link -> link comes from the measured joint positions (what robot_state_publisher would
// compute from /joint_states); odom -> base_link is the odometry's pose; world -> odom is the
// correction that puts base_link where the motion capture sees it (what a localization node
// publishes), so world -> base_link is the measured base pose. The links hang directly below
// base_link rather than in the URDF's own chain: tf composes either the same, and one parent
// per link keeps a tick to a single pass over the chain.
#pragma once

#include <string>
#include <vector>

#include "mm/control/link_kinematics.h"
#include "mm/control/robot_model.h"
#include "ros/tf_message.h"

namespace mm::ros {

class TfTree {
 public:
  /// Allocates the message (frame names included) once. Throws std::invalid_argument when the
  /// model has no link named base_link (listing its links).
  explicit TfTree(const control::RobotModel& model);

  /// This tick's transforms, stamped `stamp` (s): q the measured coordinates (base x, y, yaw
  /// from the motion capture, then the arm), odom_pose the odometry's (x, y, yaw) in odom.
  /// Allocates nothing.
  void Update(const control::VectorNd& q, const control::Vector3d& odom_pose, double stamp);

  const TfMessage& message() const { return msg_; }

 private:
  const control::RobotModel& model_;
  int base_joint_ = 0;                  // the joint that moves base_link (the base's yaw)
  control::Transform X_JB_;             // base_link in that joint's frame
  std::vector<int> links_;              // indices into model.links() below base_link
  control::Transform X_BL_laser_;       // front_laser in base_link
  control::LinkFrames frames_;
  control::VectorNd q_arm_only_;        // q with the base at the origin
  TfMessage msg_;
};

}  // namespace mm::ros
