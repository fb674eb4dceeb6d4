#include "ros/controller_inputs.h"

#include <cmath>
#include <stdexcept>

#include <ros/message_traits.h>

#include "ros/topics.h"

namespace mm::ros {
namespace {

constexpr uint32_t kQueueSize = 10000;  // never full: a dropped message misaligns the FIFOs

template <typename Msg>
::ros::Subscriber Fifo(::ros::NodeHandle& nh, const char* topic, std::deque<Msg>* fifo) {
  return nh.subscribe<Msg>(topic, kQueueSize, [fifo](const typename Msg::ConstPtr& m) {
    fifo->push_back(*m);
  }, {}, ::ros::TransportHints().tcpNoDelay());  // Nagle would hold each small message
}

}  // namespace

ControllerInputs::ControllerInputs(::ros::NodeHandle& nh, const control::RobotModel& model)
    : names_(ArmJointNamesOf(model)) {
  clock_sub_ = Fifo(nh, kClockTopic, &clocks_);
  joints_sub_ = Fifo(nh, kJointStatesTopic, &joints_);
  mocap_sub_ = Fifo(nh, kMocapTopic, &mocap_);
  wrench_sub_ = Fifo(nh, kWrenchTopic, &wrenches_);
}

bool ControllerInputs::Next(double dt, control::ControllerInput* in) {
  if (clocks_.empty() || joints_.empty() || mocap_.empty() || wrenches_.empty()) return false;
  const double k = std::round(Seconds(clocks_.front().clock) / dt);
  in->t = k * dt;
  std::string error;
  control::Vector6d q_arm;
  if (!ArmFromJointState(joints_.front(), names_, &q_arm, &error)) {
    throw std::runtime_error(joints_sub_.getTopic() + ": " + error);
  }
  const geometry_msgs::WrenchStamped& w = wrenches_.front();
  if (w.header.frame_id != kWorldFrame) {
    throw std::runtime_error(
        wrench_sub_.getTopic() + ": the wrench is in frame '" + w.header.frame_id +
        "'; the controller node takes it in frame '" + kWorldFrame +
        "' as the wrench the tool applies (mm::control's convention, docs/ros.md)");
  }
  in->q.head<3>() = PlanarPose(mocap_.front().transform);
  in->q.tail<6>() = q_arm;
  in->w_ee = FromWrench(w.wrench);
  in->stamp.base = Seconds(mocap_.front().header.stamp);
  in->stamp.joints = Seconds(joints_.front().header.stamp);
  in->stamp.wrench = Seconds(w.header.stamp);
  clocks_.pop_front();
  joints_.pop_front();
  mocap_.pop_front();
  wrenches_.pop_front();
  return true;
}

bool ControllerInputs::all_connected() const {
  return clock_sub_.getNumPublishers() > 0 && joints_sub_.getNumPublishers() > 0 &&
         mocap_sub_.getNumPublishers() > 0 && wrench_sub_.getNumPublishers() > 0;
}

TopicTypes ControllerInputs::Types() const {
  using ::ros::message_traits::datatype;
  return {{clock_sub_.getTopic(), datatype<rosgraph_msgs::Clock>()},
          {joints_sub_.getTopic(), datatype<sensor_msgs::JointState>()},
          {mocap_sub_.getTopic(), datatype<geometry_msgs::TransformStamped>()},
          {wrench_sub_.getTopic(), datatype<geometry_msgs::WrenchStamped>()}};
}

std::string ControllerInputs::Describe() const {
  return clock_sub_.getTopic() + ", " + joints_sub_.getTopic() + ", " + mocap_sub_.getTopic() +
         ", " + wrench_sub_.getTopic();
}

}  // namespace mm::ros
