// The topic names of the bridge, one place for the sim node, the controller node, the bag and
// the docs' topic map (docs/ros.md). Relative names: a node's namespace and remappings
// (`from:=to` on the command line, <remap> in a launch file) move them, as for any ROS node.
#pragma once

namespace mm::ros {

// Published by `mmsim ros sim`, every tick unless noted.
inline constexpr const char* kClockTopic = "/clock";  // rosgraph_msgs/Clock: sim time
inline constexpr const char* kJointStatesTopic = "joint_states";  // sensor_msgs/JointState
/// geometry_msgs/TransformStamped, as vicon_bridge names a segment: vicon/<Subject>/<Segment>.
inline constexpr const char* kMocapTopic = "vicon/ridgeback/ridgeback";
inline constexpr const char* kOdomTopic = "odom";  // nav_msgs/Odometry, base frame twist
/// geometry_msgs/WrenchStamped, the Robotiq driver's topic name; republished every tick with
/// the held sample's own stamp (a new sample every 10 ms: a new stamp).
inline constexpr const char* kWrenchTopic = "robotiq_ft_wrench";
inline constexpr const char* kScanTopic = "front/scan";  // sensor_msgs/LaserScan, per new scan
/// tf2_msgs/TFMessage (tf_tree.h). Absolute, as tf2's listeners expect it.
inline constexpr const char* kTfTopic = "/tf";
/// tf2_msgs/TFMessage, latched, once: the transforms across fixed joints.
inline constexpr const char* kTfStaticTopic = "/tf_static";

// Published by the controller (ours, or anyone's), subscribed by the sim.
inline constexpr const char* kCmdVelTopic = "cmd_vel";  // geometry_msgs/Twist, base frame
/// std_msgs/Float64MultiArray, 6 rates in the order pan ... wrist_3 (joint_group_vel_controller).
inline constexpr const char* kArmCommandTopic = "joint_group_vel_controller/command";
/// std_msgs/Float64MultiArray: [t of the tick the commands answer, diagnostics...]
/// (controller_status.h). It carries the lock-step stamp, which Twist and Float64MultiArray
/// cannot: the sim takes a tick's commands when this arrives for the tick.
inline constexpr const char* kStatusTopic = "mmsim/controller_status";

// Frames.
inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kBaseFrame = "base_link";
inline constexpr const char* kOdomFrame = "odom";
inline constexpr const char* kMocapChildFrame = "ridgeback";
inline constexpr const char* kLaserFrame = "front_laser";

}  // namespace mm::ros
