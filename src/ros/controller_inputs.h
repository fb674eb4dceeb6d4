// The controller node's side of the lock-step protocol: the sim publishes the clock, the joint
// states, the motion capture and the wrench once per tick (topics.h), each on its own TCP
// connection, so a tick's four messages may arrive in any order. Each topic has its own FIFO;
// a tick is complete when every FIFO holds a message, and the fronts are that tick's. In a
// scenario with a lidar the scan is a fifth per-tick topic (the latest scan, republished
// every tick as the wrench is).
#pragma once

#include <deque>
#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>

#include "mm/control/controller_input.h"
#include "ros/messages.h"
#include "ros/topic_types.h"

namespace mm::ros {

class ControllerInputs {
 public:
  /// with_scan: also subscribe to the lidar's scan (a tick needs one).
  ControllerInputs(::ros::NodeHandle& nh, const control::RobotModel& model, bool with_scan);

  /// Pops the next complete tick into `in` (t = the clock's tick k times dt, exactly as the
  /// runner computes it; q, w_ee and the stamps from the messages). False when no tick is
  /// complete. Throws std::runtime_error for a joint state without the arm's joints or a
  /// wrench not in the world frame.
  bool Next(double dt, control::ControllerInput* in);
  /// Free-running (the real robot's drivers, each at its own rate): the latest message of
  /// each topic, stamps relative to `t0` (s of ROS time); in->t is left to the caller. False
  /// until every topic has sent one. Throws as Next.
  bool Latest(double t0, control::ControllerInput* in);

  /// The scan of the tick Next or Latest last gave (with_scan only).
  const sensor_msgs::LaserScan& scan() const { return scan_; }

  /// Every sensor topic has a publisher (the clock only when `need_clock`).
  bool all_connected(bool need_clock = true) const;
  /// The clock's publisher (the sim) is there.
  bool clock_connected() const { return clock_sub_.getNumPublishers() > 0; }
  TopicTypes Types() const;
  std::string Describe() const;

 private:
  void Fill(const sensor_msgs::JointState& joints, const geometry_msgs::TransformStamped& mocap,
            const geometry_msgs::WrenchStamped& w, double t0, control::ControllerInput* in) const;

  ArmJointNames names_;
  std::deque<rosgraph_msgs::Clock> clocks_;
  std::deque<sensor_msgs::JointState> joints_;
  std::deque<geometry_msgs::TransformStamped> mocap_;
  std::deque<geometry_msgs::WrenchStamped> wrenches_;
  std::deque<sensor_msgs::LaserScan> scans_;
  sensor_msgs::LaserScan scan_;
  ::ros::Subscriber clock_sub_, joints_sub_, mocap_sub_, wrench_sub_, scan_sub_;
};

}  // namespace mm::ros
