// The conversions between mmsim's measurements and commands and ROS messages
// (src/ros/messages.h).
#include "ros/messages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace mm::ros {
namespace {

// ur_robot_driver publishes the joints in alphabetical order: matched by name.
TEST(MessagesTest, JointStatesAreMatchedByName) {
  const ArmJointNames names = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                               "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  sensor_msgs::JointState msg;
  msg.name = {"elbow_joint",   "shoulder_lift_joint", "shoulder_pan_joint",
              "wrist_1_joint", "wrist_2_joint",       "wrist_3_joint"};
  msg.position = {3.0, 2.0, 1.0, 4.0, 5.0, 6.0};
  control::Vector6d q;
  std::string error;
  ASSERT_TRUE(ArmFromJointState(msg, names, &q, &error)) << error;
  EXPECT_EQ(q, (control::Vector6d() << 1, 2, 3, 4, 5, 6).finished());
  msg.name[0] = "elbow";
  EXPECT_FALSE(ArmFromJointState(msg, names, &q, &error));
  EXPECT_EQ(error, "joint_states: no joint named elbow_joint");
}

// The motion capture's yaw goes through a quaternion: equal to within an ulp or so, not
// always exactly (the one difference between a lock-step ROS run and `mmsim run`).
TEST(MessagesTest, MocapYawRoundTripsToWithinUlps) {
  long inexact = 0;
  for (int i = -1000; i <= 1000; ++i) {
    const double yaw = 3.1 * i / 1000.0;
    geometry_msgs::TransformStamped tf;
    ToMocap(control::Vector3d(1.5, -2.0, yaw), 0.008, &tf);
    const control::Vector3d back = PlanarPose(tf.transform);
    EXPECT_EQ(back[0], 1.5);
    EXPECT_EQ(back[1], -2.0);
    EXPECT_NEAR(back[2], yaw, 4e-16 * std::max(1.0, std::abs(yaw)));
    inexact += back[2] != yaw;
  }
  EXPECT_GT(inexact, 0);  // if this ever fails, the ROS runs' timeseries match exactly too
}

TEST(MessagesTest, CommandsNeedSixArmRates) {
  geometry_msgs::Twist twist;
  twist.linear.x = 0.1;
  twist.angular.z = -0.2;
  std_msgs::Float64MultiArray arm;
  arm.data = {1, 2, 3, 4, 5, 6};
  control::VectorNd u;
  std::string error;
  ASSERT_TRUE(FromCommands(twist, arm, &u, &error));
  EXPECT_EQ(control::Vector9d(u), (control::Vector9d() << 0.1, 0, -0.2, 1, 2, 3, 4, 5, 6).finished());
  arm.data.pop_back();
  EXPECT_FALSE(FromCommands(twist, arm, &u, &error));
  EXPECT_NE(error.find("has 5 rates"), std::string::npos) << error;
}

}  // namespace
}  // namespace mm::ros
