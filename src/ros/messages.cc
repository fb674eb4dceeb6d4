#include "ros/messages.h"

#include <cmath>
#include <limits>

#include "ros/topics.h"

namespace mm::ros {

ArmJointNames ArmJointNamesOf(const control::RobotModel& model) {
  ArmJointNames names;
  for (int i = 0; i < 6; ++i) names[i] = model.joints()[3 + i].name;
  return names;
}

// Rounded to whole nanoseconds, ROS's resolution: a stamp comes back from Seconds within
// 0.5 ns, not as the same double. So the controller node takes its clock from the tick count
// (k dt, as the Experiment computes it) and the answer's stamp travels as a double in the
// status message (controller_status.h).
::ros::Time RosTime(double t) {
  const double ns = std::round(t * 1e9);
  ::ros::Time stamp;
  stamp.sec = static_cast<uint32_t>(std::floor(ns / 1e9));
  stamp.nsec = static_cast<uint32_t>(ns - 1e9 * stamp.sec);
  return stamp;
}

double Seconds(const ::ros::Time& stamp) { return stamp.sec + 1e-9 * stamp.nsec; }

void ToJointState(const ArmJointNames& names, const control::Vector9d& q, double stamp,
                  sensor_msgs::JointState* msg) {
  msg->header.stamp = RosTime(stamp);
  msg->name.assign(names.begin(), names.end());
  msg->position.resize(6);
  for (int i = 0; i < 6; ++i) msg->position[i] = q[3 + i];
}

bool ArmFromJointState(const sensor_msgs::JointState& msg, const ArmJointNames& names,
                       control::Vector6d* q_arm, std::string* error) {
  for (int i = 0; i < 6; ++i) {
    bool found = false;
    for (std::size_t j = 0; j < msg.name.size(); ++j) {
      if (msg.name[j] != names[i]) continue;
      if (j >= msg.position.size()) {
        *error = "joint_states: " + names[i] + " has no position (" +
                 std::to_string(msg.position.size()) + " positions for " +
                 std::to_string(msg.name.size()) + " names)";
        return false;
      }
      (*q_arm)[i] = msg.position[j];
      found = true;
      break;
    }
    if (!found) {
      *error = "joint_states: no joint named " + names[i];
      return false;
    }
  }
  return true;
}

void ToMocap(const control::Vector3d& pose, double stamp, geometry_msgs::TransformStamped* msg) {
  msg->header.stamp = RosTime(stamp);
  msg->header.frame_id = kWorldFrame;
  msg->child_frame_id = kMocapChildFrame;
  msg->transform.translation.x = pose[0];
  msg->transform.translation.y = pose[1];
  msg->transform.translation.z = 0.0;
  msg->transform.rotation.x = 0.0;
  msg->transform.rotation.y = 0.0;
  msg->transform.rotation.z = std::sin(0.5 * pose[2]);
  msg->transform.rotation.w = std::cos(0.5 * pose[2]);
}

// The yaw of the rotation's x axis: right for any unit quaternion, also one with roll and
// pitch noise (a real Vicon's).
control::Vector3d PlanarPose(const geometry_msgs::Transform& tf) {
  const auto& r = tf.rotation;
  const double yaw =
      std::atan2(2.0 * (r.w * r.z + r.x * r.y), 1.0 - 2.0 * (r.y * r.y + r.z * r.z));
  return {tf.translation.x, tf.translation.y, yaw};
}

void ToOdometry(const control::Vector3d& pose, const control::Vector3d& twist_B, double stamp,
                nav_msgs::Odometry* msg) {
  msg->header.stamp = RosTime(stamp);
  msg->header.frame_id = kOdomFrame;
  msg->child_frame_id = kBaseFrame;
  msg->pose.pose.position.x = pose[0];
  msg->pose.pose.position.y = pose[1];
  msg->pose.pose.orientation.z = std::sin(0.5 * pose[2]);
  msg->pose.pose.orientation.w = std::cos(0.5 * pose[2]);
  msg->twist.twist.linear.x = twist_B[0];
  msg->twist.twist.linear.y = twist_B[1];
  msg->twist.twist.angular.z = twist_B[2];
}

void ToWrench(const control::Vector6d& w, double stamp, geometry_msgs::WrenchStamped* msg) {
  msg->header.stamp = RosTime(stamp);
  msg->header.frame_id = kWorldFrame;
  msg->wrench.force.x = w[0];
  msg->wrench.force.y = w[1];
  msg->wrench.force.z = w[2];
  msg->wrench.torque.x = w[3];
  msg->wrench.torque.y = w[4];
  msg->wrench.torque.z = w[5];
}

control::Vector6d FromWrench(const geometry_msgs::Wrench& msg) {
  control::Vector6d w;
  w << msg.force.x, msg.force.y, msg.force.z, msg.torque.x, msg.torque.y, msg.torque.z;
  return w;
}

void ToLaserScan(const sim::LidarScan& scan, sensor_msgs::LaserScan* msg) {
  msg->header.stamp = RosTime(scan.t);
  msg->header.frame_id = kLaserFrame;
  msg->angle_min = static_cast<float>(scan.angle_min);
  msg->angle_increment = static_cast<float>(scan.angle_increment);
  msg->angle_max = static_cast<float>(scan.angle_min + scan.angle_increment * (scan.num_beams - 1));
  msg->range_min = static_cast<float>(scan.range_min);
  msg->range_max = static_cast<float>(scan.range_max);
  msg->ranges.resize(scan.num_beams);
  for (int i = 0; i < scan.num_beams; ++i) {
    const double r = scan.ranges[i];
    const bool hit = std::isfinite(r) && r >= scan.range_min && r <= scan.range_max;
    msg->ranges[i] = hit ? static_cast<float>(r) : std::numeric_limits<float>::infinity();
  }
}

void ToTwist(const control::Vector9d& u, geometry_msgs::Twist* msg) {
  msg->linear.x = u[0];
  msg->linear.y = u[1];
  msg->linear.z = 0.0;
  msg->angular.x = msg->angular.y = 0.0;
  msg->angular.z = u[2];
}

void ToArmCommand(const control::Vector9d& u, std_msgs::Float64MultiArray* msg) {
  msg->data.resize(6);
  for (int i = 0; i < 6; ++i) msg->data[i] = u[3 + i];
}

bool FromCommands(const geometry_msgs::Twist& base, const std_msgs::Float64MultiArray& arm,
                  control::VectorNd* u, std::string* error) {
  if (arm.data.size() != 6) {
    *error = "the arm command has " + std::to_string(arm.data.size()) +
             " rates; joint_group_vel_controller takes 6 (pan ... wrist_3)";
    return false;
  }
  u->resize(control::kNumJoints);  // the testbed's robot (fixed capacity: no allocation)
  (*u)[0] = base.linear.x;
  (*u)[1] = base.linear.y;
  (*u)[2] = base.angular.z;
  for (int i = 0; i < 6; ++i) (*u)[3 + i] = arm.data[i];
  return true;
}

}  // namespace mm::ros
