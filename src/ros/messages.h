// Conversions between mmsim's measurements and commands and the ROS 1 messages that carry them
// (docs/ros.md has the topic map). The messages are the ones the real robot's drivers use, so
// that the controller node runs against either; the frame and sign conventions are stated at
// each function.
#pragma once

#include <array>
#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float64MultiArray.h>

#include "mm/control/robot_model.h"
#include "mm/control/se3.h"
#include "mm/sim/lidar.h"

namespace mm::ros {

using ArmJointNames = std::array<std::string, 6>;

/// The arm's joint names in q's order (pan ... wrist_3), from the robot model's URDF.
ArmJointNames ArmJointNamesOf(const control::RobotModel& model);

/// ROS time of a sim time t >= 0 (s); exact for the control ticks' multiples of 8 ms.
::ros::Time RosTime(double t);
double Seconds(const ::ros::Time& stamp);

/// Positions only, the 6 arm joints by name (q[3..8]). `msg` keeps its buffers between calls.
void ToJointState(const ArmJointNames& names, const control::Vector9d& q, double stamp,
                  sensor_msgs::JointState* msg);
/// The arm's q (pan ... wrist_3) from a JointState in any order (ur_robot_driver's is
/// alphabetical), matched by name. False, with what is missing in *error, when a joint is not
/// there or the message has fewer positions than names.
bool ArmFromJointState(const sensor_msgs::JointState& msg, const ArmJointNames& names,
                       control::Vector6d* q_arm, std::string* error);

/// The base pose (x, y, yaw; m, m, rad, world frame) as vicon_bridge sends a segment: frame_id
/// world, child the subject, z 0 (the planar base).
void ToMocap(const control::Vector3d& pose, double stamp, geometry_msgs::TransformStamped* msg);
/// (x, y, yaw) of a TransformStamped; yaw = atan2 of the rotation's x axis.
control::Vector3d PlanarPose(const geometry_msgs::Transform& tf);

/// Odometry: pose in the odom frame, twist (vx, vy, wz) in the base frame.
void ToOdometry(const control::Vector3d& pose, const control::Vector3d& twist_B, double stamp,
                nav_msgs::Odometry* msg);

/// The wrench the EE applies to the environment, world frame (mm::control's convention,
/// tasks.h): force then torque, frame_id "world".
void ToWrench(const control::Vector6d& w, double stamp, geometry_msgs::WrenchStamped* msg);
control::Vector6d FromWrench(const geometry_msgs::Wrench& msg);

/// A scan with the sensor's geometry, range limits and noisy ranges; a beam with no return is
/// +inf (REP 117). Stamped with the scan's time.
void ToLaserScan(const sim::LidarScan& scan, sensor_msgs::LaserScan* msg);

/// The base's (vx, vy, wz) and the arm's rates as the robot takes them.
void ToTwist(const control::Vector9d& u, geometry_msgs::Twist* msg);
void ToArmCommand(const control::Vector9d& u, std_msgs::Float64MultiArray* msg);
/// u from the two commands. False, with the reason, for an arm command without 6 rates.
bool FromCommands(const geometry_msgs::Twist& base, const std_msgs::Float64MultiArray& arm,
                  control::VectorNd* u, std::string* error);

}  // namespace mm::ros
