// The sim's side of the lock-step protocol: the commands a controller sends for one tick are a
// Twist (cmd_vel), an arm Float64MultiArray and the status message that carries their tick's
// time (controller_status.h). The three travel on three TCP connections, so they may arrive in
// any order; each topic keeps its own FIFO and the i-th message of each belongs to the i-th
// answer (a controller publishes all three per tick, in any order). An answer is on time when
// its stamp is the tick the sim waits for, late when it is an earlier tick's.
#pragma once

#include <deque>
#include <string>

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>

#include "mm/control/controller.h"

namespace mm::ros {

/// A whole answer: the commands of one tick and the controller's diagnostics.
struct Command {
  double t = -1.0;  ///< s, the tick it answers
  control::ControllerOutput out;
  bool valid = false;  ///< false until the first answer
};

class CommandInbox {
 public:
  /// Subscribes on `nh` (its callback queue) to the three topics (names from topics.h,
  /// resolved and remapped by `nh`).
  explicit CommandInbox(::ros::NodeHandle& nh);

  /// Moves every complete answer out of the FIFOs: the latest becomes latest(); answers for
  /// ticks before `t_wait` (s) count as late. True once an answer for `t_wait` (to within half
  /// a tick `dt`) is in. Throws std::runtime_error for a malformed command (an arm command
  /// without 6 rates, an empty status).
  bool Collect(double t_wait, double dt);

  const Command& latest() const { return latest_; }
  long late() const { return late_; }
  long answers() const { return answers_; }  ///< complete answers taken so far
  /// Whether a controller publishes the status topic (it went away when this turns false).
  bool connected() const { return status_sub_.getNumPublishers() > 0; }
  /// Every command topic has a publisher.
  bool all_connected() const;
  /// The topics' resolved names, for messages.
  std::string Describe() const;
  const ::ros::Subscriber& twist_sub() const { return twist_sub_; }
  const ::ros::Subscriber& arm_sub() const { return arm_sub_; }
  const ::ros::Subscriber& status_sub() const { return status_sub_; }

 private:
  std::deque<geometry_msgs::Twist> twists_;
  std::deque<std_msgs::Float64MultiArray> arms_, statuses_;
  ::ros::Subscriber twist_sub_, arm_sub_, status_sub_;
  Command latest_;
  long late_ = 0, answers_ = 0;
};

}  // namespace mm::ros
