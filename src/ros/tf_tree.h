// /tf and /tf_static as the sim node publishes them (REP 105's frames, the URDF's tree):
//
//   world -> odom -> base_link -> laser -> front_laser (the scan's frame)
//                              -> ur10_base_link -> shoulder_link -> ... -> wrist_3_link
//                                 -> flange -> tool0 -> ft_sensor, ft300_link, tool_tip, ...
//
// Each link hangs below its URDF parent. The transforms across the base's and the arm's joints
// are on /tf every tick; those across fixed joints (and front_laser) on /tf_static once, as
// robot_state_publisher splits them. base_link's subtree comes from the measured joint
// positions (what robot_state_publisher computes from /joint_states); odom -> base_link is the
// odometry's pose; world -> odom is the correction that puts base_link where the motion
// capture sees it (what a localization node publishes), so world -> base_link is the measured
// base pose.
#pragma once

#include <tf2_msgs/TFMessage.h>

#include <string>
#include <vector>

#include "mm/control/link_kinematics.h"
#include "mm/control/robot_model.h"

namespace mm::ros {

/// /tf's and /tf_static's message.
using TfMessage = tf2_msgs::TFMessage;

class TfTree {
 public:
  /// `urdf_path`: the URDF `model` was built from (for each link's parent and joint type).
  /// Allocates the messages (frame names included) and fills the static one. Throws
  /// std::runtime_error naming the file when it does not parse, std::invalid_argument when
  /// the model has no link named base_link (listing its links).
  TfTree(const control::RobotModel& model, const std::string& urdf_path);

  /// This tick's moving transforms, stamped `stamp` (s): q the measured coordinates (base x,
  /// y, yaw from the motion capture, then the arm), odom_pose the odometry's (x, y, yaw) in
  /// odom. Allocates nothing.
  void Update(const control::VectorNd& q, const control::Vector3d& odom_pose, double stamp);

  const TfMessage& message() const { return msg_; }                ///< /tf, after Update
  const TfMessage& static_message() const { return static_msg_; }  ///< /tf_static, stamped 0

 private:
  struct Edge {
    int parent = 0, child = 0;  // indices into model.links()
  };
  control::Transform LinkInBase(int link) const;  // from frames_
  void AddLinks(const std::string& urdf_path);

  const control::RobotModel& model_;
  int base_joint_ = 0;        // the joint that moves base_link (the base's yaw)
  int base_link_ = -1;        // base_link's index in model.links()
  std::vector<Edge> moving_;  // msg_.transforms[2 + i]
  control::LinkFrames frames_;
  control::VectorNd q_arm_only_;  // q with the base at the origin
  TfMessage msg_, static_msg_;
};

}  // namespace mm::ros
