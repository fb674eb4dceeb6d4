// Someone else's controller, scored by `mmsim ros sim`: a resolved-rate law (no QP),
// u = (J B)^+ (V_d + K e), clamped into the velocity bounds, as a plain roscpp node. It uses
// mm::control only for the kinematics and the reference; the protocol is docs/ros.md's.
#include <cmath>
#include <deque>
#include <memory>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include "mm/control/kinematics.h"
#include "mm/control/limits.h"
#include "mm/control/trajectory.h"

using namespace mm::control;

// One FIFO per topic: the sim sends each once per tick, over separate connections.
std::deque<rosgraph_msgs::Clock> clocks;
std::deque<sensor_msgs::JointState> joints;
std::deque<geometry_msgs::TransformStamped> mocap;

int main(int argc, char** argv) {
  ros::init(argc, argv, "resolved_rate_controller");
  ros::NodeHandle nh;
  const RobotModel model = RobotModel::FromUrdfFile(RobotModel::DefaultUrdfPath(), "tool_tip");
  const VelocityBounds bounds;
  const double gain = ros::param::param("~gain", 1.0);  // 1/s on the pose error
  TrajectoryConfig path;
  path.type = TrajectoryType::kLine;  // Table I's line, 3 m along x in 30 s
  std::unique_ptr<Trajectory> trajectory;  // from the first pose seen
  auto hint = ros::TransportHints().tcpNoDelay();
  using Clock = rosgraph_msgs::Clock;
  using Joints = sensor_msgs::JointState;
  using Mocap = geometry_msgs::TransformStamped;
  using Array = std_msgs::Float64MultiArray;
  auto s1 = nh.subscribe<Clock>("/clock", 1000, [](const Clock::ConstPtr& m) { clocks.push_back(*m); }, {}, hint);
  auto s2 = nh.subscribe<Joints>("joint_states", 1000, [](const Joints::ConstPtr& m) { joints.push_back(*m); }, {}, hint);
  auto s3 = nh.subscribe<Mocap>("vicon/ridgeback/ridgeback", 1000, [](const Mocap::ConstPtr& m) { mocap.push_back(*m); }, {}, hint);
  while (ros::ok() && !(s1.getNumPublishers() && s2.getNumPublishers() && s3.getNumPublishers())) {
    ros::WallDuration(0.01).sleep();
    ros::spinOnce();
  }
  auto base_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1000);
  auto arm_pub = nh.advertise<Array>("joint_group_vel_controller/command", 1000);
  auto stamp_pub = nh.advertise<Array>("mmsim/controller_status", 1000);
  while (ros::ok() && s1.getNumPublishers() > 0) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
    for (; !clocks.empty() && !joints.empty() && !mocap.empty();
         clocks.pop_front(), joints.pop_front(), mocap.pop_front()) {
      const double t = std::round(clocks.front().clock.toSec() / 0.008) * 0.008;
      Vector9d q;
      const auto& tf = mocap.front().transform;
      q.head<3>() << tf.translation.x, tf.translation.y,
          2 * std::atan2(tf.rotation.z, tf.rotation.w);
      const sensor_msgs::JointState& js = joints.front();
      for (int i = 0; i < 6; ++i)  // by name: a real driver sends them in another order
        for (std::size_t j = 0; j < js.name.size(); ++j)
          if (js.name[j] == model.joints()[3 + i].name) q[3 + i] = js.position[j];
      KinematicsData kin;
      ComputeKinematics(model, q, &kin);
      if (!trajectory) trajectory = std::make_unique<Trajectory>(path, kin.X_WE);
      const TrajectorySample ref = trajectory->Evaluate(t);
      const Vector6d v = ref.twist + gain * PoseError(ref.pose, kin.X_WE);
      const Matrix69d JB = InputJacobian(model, kin.J_WE, q[2]);
      const Matrix6d JJt = JB * JB.transpose() + 1e-4 * Matrix6d::Identity();  // damped
      Vector9d u = JB.transpose() * JJt.ldlt().solve(v);
      const double over = (u.array() / bounds.u_max.array()).abs().maxCoeff();
      if (over > 1.0) u /= over;  // keep the direction, as the bounds allow
      geometry_msgs::Twist base;
      base.linear.x = u[0], base.linear.y = u[1], base.angular.z = u[2];
      Array arm, stamp;
      arm.data.assign(u.data() + 3, u.data() + 9);
      stamp.data = {t};  // the tick these commands answer (the lock-step stamp)
      base_pub.publish(base), arm_pub.publish(arm), stamp_pub.publish(stamp);
    }
  }
}
