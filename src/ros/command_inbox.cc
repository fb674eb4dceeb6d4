#include "ros/command_inbox.h"

#include <cmath>
#include <stdexcept>

#include "ros/controller_status.h"
#include "ros/messages.h"
#include "ros/topics.h"

namespace mm::ros {
namespace {

// Deep enough for a controller seconds ahead of a paused sim; a dropped message would
// misalign the FIFOs, so they must never fill.
constexpr uint32_t kQueueSize = 10000;

// Without TCP_NODELAY, Nagle's algorithm holds each small message for the previous one's ACK:
// milliseconds per lock-step round trip.
::ros::TransportHints NoDelay() { return ::ros::TransportHints().tcpNoDelay(); }

}  // namespace

CommandInbox::CommandInbox(::ros::NodeHandle& nh) {
  twist_sub_ = nh.subscribe<geometry_msgs::Twist>(
      kCmdVelTopic, kQueueSize,
      [this](const geometry_msgs::Twist::ConstPtr& m) { twists_.push_back(*m); }, {}, NoDelay());
  arm_sub_ = nh.subscribe<std_msgs::Float64MultiArray>(
      kArmCommandTopic, kQueueSize,
      [this](const std_msgs::Float64MultiArray::ConstPtr& m) { arms_.push_back(*m); }, {},
      NoDelay());
  status_sub_ = nh.subscribe<std_msgs::Float64MultiArray>(
      kStatusTopic, kQueueSize,
      [this](const std_msgs::Float64MultiArray::ConstPtr& m) { statuses_.push_back(*m); },
      {}, NoDelay());
}

bool CommandInbox::all_connected() const {
  return twist_sub_.getNumPublishers() > 0 && arm_sub_.getNumPublishers() > 0 &&
         status_sub_.getNumPublishers() > 0;
}

std::string CommandInbox::Describe() const {
  return twist_sub_.getTopic() + " (geometry_msgs/Twist), " + arm_sub_.getTopic() +
         " (std_msgs/Float64MultiArray), " + status_sub_.getTopic() +
         " (std_msgs/Float64MultiArray)";
}

bool CommandInbox::Collect(double t_wait, double dt) {
  bool on_time = false;
  while (!twists_.empty() && !arms_.empty() && !statuses_.empty()) {
    Command c;
    std::string error;
    if (!FromCommands(twists_.front(), arms_.front(), &c.out.u, &error)) {
      throw std::runtime_error(arm_sub_.getTopic() + ": " + error);
    }
    if (!UnpackStatus(statuses_.front(), &c.t, &c.out)) {
      throw std::runtime_error(status_sub_.getTopic() +
                               ": an empty status message; element 0 must be the tick's time t");
    }
    twists_.pop_front();
    arms_.pop_front();
    statuses_.pop_front();
    c.valid = true;
    ++answers_;
    const double ticks_behind = std::round((t_wait - c.t) / dt);
    if (ticks_behind > 0) {
      ++late_;
    } else if (ticks_behind == 0) {
      on_time = true;
    }
    latest_ = c;
  }
  return on_time;
}

}  // namespace mm::ros
