#include "ros/sensor_publishers.h"

#include <cmath>

#include <ros/message_traits.h>

#include "ros/topics.h"

namespace mm::ros {
namespace {

// A subscriber that falls behind (rviz, a slow logger) drops old messages rather than holding
// the sim; the lock-step controller keeps up by construction.
constexpr uint32_t kQueueSize = 1000;

}  // namespace

SensorPublishers::SensorPublishers(::ros::NodeHandle& nh, const control::RobotModel& model,
                                   BagWriter* bag)
    : names_(ArmJointNamesOf(model)), bag_(bag), tf_tree_(model, model.source()) {
  clock_ = nh.advertise<rosgraph_msgs::Clock>(kClockTopic, kQueueSize);
  joints_ = nh.advertise<sensor_msgs::JointState>(kJointStatesTopic, kQueueSize);
  mocap_ = nh.advertise<geometry_msgs::TransformStamped>(kMocapTopic, kQueueSize);
  odom_ = nh.advertise<nav_msgs::Odometry>(kOdomTopic, kQueueSize);
  wrench_ = nh.advertise<geometry_msgs::WrenchStamped>(kWrenchTopic, kQueueSize);
  scan_ = nh.advertise<sensor_msgs::LaserScan>(kScanTopic, kQueueSize);
  tf_ = nh.advertise<TfMessage>(kTfTopic, kQueueSize);
  tf_static_ = nh.advertise<TfMessage>(kTfStaticTopic, 1, /*latch=*/true);
}

template <typename Msg>
void SensorPublishers::Send(const ::ros::Publisher& pub, double t, const Msg& msg) {
  pub.publish(msg);
  if (bag_ != nullptr) bag_->Write(pub.getTopic(), t, msg);
}

void SensorPublishers::Publish(const scenario::Experiment& experiment,
                               const control::ControllerInput& in) {
  const double t = experiment.tick() * experiment.dt();
  clock_msg_.clock = RosTime(t);
  Send(clock_, t, clock_msg_);
  ToMocap(in.q.head<3>(), in.stamp.base, &mocap_msg_);
  Send(mocap_, t, mocap_msg_);
  ToWrench(in.w_ee, in.stamp.wrench, &wrench_msg_);
  Send(wrench_, t, wrench_msg_);
  tf_tree_.Update(in.q, odom_pose_, in.stamp.joints);  // odom_pose_ before this tick's step
  Send(tf_, t, tf_tree_.message());
  if (!static_sent_) {
    Send(tf_static_, t, tf_tree_.static_message());
    static_sent_ = true;
  }
  PublishOdometry(experiment, t);
  const sim::LidarScan* scan = experiment.scan();
  // Every tick, the latest scan (a new stamp at the lidar's rate), as the wrench: a lock-step
  // controller then finds each tick's scan in its FIFO, whatever the order of arrival.
  if (scan != nullptr) {
    ToLaserScan(*scan, &scan_msg_);
    Send(scan_, t, scan_msg_);
  }
  ToJointState(names_, in.q, in.stamp.joints, &joints_msg_);
  Send(joints_, t, joints_msg_);
}

// Wheel odometry without slip: the base's true velocity in its own frame, integrated from
// the start (so it drifts from the motion capture only by the integration).
void SensorPublishers::PublishOdometry(const scenario::Experiment& experiment, double t) {
  const control::Vector9d q = experiment.world().TrueQ();
  const control::Vector9d qd = experiment.world().TrueQdot();
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  const control::Vector3d v_B(c * qd[0] + s * qd[1], -s * qd[0] + c * qd[1], qd[2]);
  ToOdometry(odom_pose_, v_B, t, &odom_msg_);
  Send(odom_, t, odom_msg_);
  const double dt = experiment.dt();
  const double co = std::cos(odom_pose_[2]), so = std::sin(odom_pose_[2]);
  odom_pose_ += dt * control::Vector3d(co * v_B[0] - so * v_B[1], so * v_B[0] + co * v_B[1],
                                       v_B[2]);
}

bool SensorPublishers::Subscribed() const {
  return clock_.getNumSubscribers() > 0 && joints_.getNumSubscribers() > 0;
}

bool SensorPublishers::AllLinked() const {
  for (const ::ros::Publisher* pub :
       {&clock_, &joints_, &mocap_, &odom_, &wrench_, &scan_, &tf_}) {
    // The bag (in this process) is no subscriber; the master counts nodes, roscpp links.
    if (static_cast<int>(pub->getNumSubscribers()) < MasterSubscriberCount(pub->getTopic())) {
      return false;
    }
  }
  return true;
}

TopicTypes SensorPublishers::Types() const {
  using ::ros::message_traits::datatype;
  return {{clock_.getTopic(), datatype<rosgraph_msgs::Clock>()},
          {joints_.getTopic(), datatype<sensor_msgs::JointState>()},
          {mocap_.getTopic(), datatype<geometry_msgs::TransformStamped>()},
          {odom_.getTopic(), datatype<nav_msgs::Odometry>()},
          {wrench_.getTopic(), datatype<geometry_msgs::WrenchStamped>()},
          {scan_.getTopic(), datatype<sensor_msgs::LaserScan>()},
          {tf_.getTopic(), datatype<TfMessage>()},
          {tf_static_.getTopic(), datatype<TfMessage>()}};
}

}  // namespace mm::ros
