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

ControllerInputs::ControllerInputs(::ros::NodeHandle& nh, const control::RobotModel& model,
                                   bool with_scan)
    : names_(ArmJointNamesOf(model)) {
  clock_sub_ = Fifo(nh, kClockTopic, &clocks_);
  joints_sub_ = Fifo(nh, kJointStatesTopic, &joints_);
  mocap_sub_ = Fifo(nh, kMocapTopic, &mocap_);
  wrench_sub_ = Fifo(nh, kWrenchTopic, &wrenches_);
  if (with_scan) scan_sub_ = Fifo(nh, kScanTopic, &scans_);
}

bool ControllerInputs::Next(double dt, control::ControllerInput* in) {
  if (clocks_.empty() || joints_.empty() || mocap_.empty() || wrenches_.empty()) return false;
  if (scan_sub_ && scans_.empty()) return false;
  const double k = std::round(Seconds(clocks_.front().clock) / dt);
  in->t = k * dt;
  Fill(joints_.front(), mocap_.front(), wrenches_.front(), 0.0, in);
  clocks_.pop_front();
  joints_.pop_front();
  mocap_.pop_front();
  wrenches_.pop_front();
  if (scan_sub_) {
    scan_ = std::move(scans_.front());
    scans_.pop_front();
  }
  return true;
}

bool ControllerInputs::Latest(double t0, control::ControllerInput* in) {
  const auto keep_last = [](auto& fifo) {
    while (fifo.size() > 1) fifo.pop_front();
    return !fifo.empty();
  };
  clocks_.clear();
  const bool joints = keep_last(joints_), mocap = keep_last(mocap_);
  const bool wrench = keep_last(wrenches_);
  if (!(joints && mocap && wrench)) return false;
  if (scan_sub_) {
    if (!keep_last(scans_)) return false;
    scan_ = scans_.back();
  }
  Fill(joints_.back(), mocap_.back(), wrenches_.back(), t0, in);
  return true;
}

void ControllerInputs::Fill(const sensor_msgs::JointState& joints,
                            const geometry_msgs::TransformStamped& mocap,
                            const geometry_msgs::WrenchStamped& w, double t0,
                            control::ControllerInput* in) const {
  std::string error;
  control::Vector6d q_arm;
  if (!ArmFromJointState(joints, names_, &q_arm, &error)) {
    throw std::runtime_error(joints_sub_.getTopic() + ": " + error);
  }
  if (w.header.frame_id != kWorldFrame) {
    throw std::runtime_error(
        wrench_sub_.getTopic() + ": the wrench is in frame '" + w.header.frame_id +
        "'; the controller node takes it in frame '" + kWorldFrame +
        "' as the wrench the tool applies (mm::control's convention, docs/ros.md)");
  }
  in->q.head<3>() = PlanarPose(mocap.transform);
  in->q.tail<6>() = q_arm;
  in->w_ee = FromWrench(w.wrench);
  in->stamp.base = Seconds(mocap.header.stamp) - t0;
  in->stamp.joints = Seconds(joints.header.stamp) - t0;
  in->stamp.wrench = Seconds(w.header.stamp) - t0;
}

bool ControllerInputs::all_connected(bool need_clock) const {
  return (!need_clock || clock_sub_.getNumPublishers() > 0) &&
         joints_sub_.getNumPublishers() > 0 &&
         mocap_sub_.getNumPublishers() > 0 && wrench_sub_.getNumPublishers() > 0 &&
         (!scan_sub_ || scan_sub_.getNumPublishers() > 0);
}

TopicTypes ControllerInputs::Types() const {
  using ::ros::message_traits::datatype;
  TopicTypes types = {{clock_sub_.getTopic(), datatype<rosgraph_msgs::Clock>()},
                      {joints_sub_.getTopic(), datatype<sensor_msgs::JointState>()},
                      {mocap_sub_.getTopic(), datatype<geometry_msgs::TransformStamped>()},
                      {wrench_sub_.getTopic(), datatype<geometry_msgs::WrenchStamped>()}};
  if (scan_sub_) types.push_back({scan_sub_.getTopic(), datatype<sensor_msgs::LaserScan>()});
  return types;
}

std::string ControllerInputs::Describe() const {
  return clock_sub_.getTopic() + ", " + joints_sub_.getTopic() + ", " + mocap_sub_.getTopic() +
         ", " + wrench_sub_.getTopic() + (scan_sub_ ? ", " + scan_sub_.getTopic() : "");
}

}  // namespace mm::ros
