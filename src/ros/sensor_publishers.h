// The sim node's publishers: every tick, what the robot's drivers would send (topics.h), taken
// from the Experiment's measurement as its controller would see it (after the scenario's
// faults). Optionally each message goes into a bag as well.
#pragma once

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>

#include "mm/scenario/experiment/experiment.h"
#include "ros/bag_writer.h"
#include "ros/messages.h"
#include "ros/tf_tree.h"
#include "ros/topic_types.h"

namespace mm::ros {

class SensorPublishers {
 public:
  /// Advertises on `nh`. bag: optional, not owned.
  SensorPublishers(::ros::NodeHandle& nh, const control::RobotModel& model, BagWriter* bag);

  /// This tick's messages: `in` is experiment.Sense()'s.
  void Publish(const scenario::Experiment& experiment, const control::ControllerInput& in);

  /// The clock and the joint states have a subscriber (what any controller listens to).
  bool Subscribed() const;
  /// Every node the master lists as a subscriber of a topic is linked to its publisher here,
  /// so that none misses tick 0. (A node killed earlier stays listed: callers wait for this
  /// only a little while.)
  bool AllLinked() const;
  /// The topics and types this node publishes, for the master check (topic_types.h).
  TopicTypes Types() const;

 private:
  void PublishOdometry(const scenario::Experiment& experiment, double t);
  template <typename Msg>
  void Send(const ::ros::Publisher& pub, double t, const Msg& msg);

  ArmJointNames names_;
  BagWriter* bag_;
  ::ros::Publisher clock_, joints_, mocap_, odom_, wrench_, scan_, tf_, tf_static_;
  rosgraph_msgs::Clock clock_msg_;
  sensor_msgs::JointState joints_msg_;
  geometry_msgs::TransformStamped mocap_msg_;
  nav_msgs::Odometry odom_msg_;
  geometry_msgs::WrenchStamped wrench_msg_;
  sensor_msgs::LaserScan scan_msg_;
  TfTree tf_tree_;
  bool static_sent_ = false;
  control::Vector3d odom_pose_ = control::Vector3d::Zero();  // dead reckoning from the start
};

}  // namespace mm::ros
