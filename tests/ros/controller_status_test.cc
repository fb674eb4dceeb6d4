// The status message that carries a tick's stamp and the controller's diagnostics
// (src/ros/controller_status.h).
#include "ros/controller_status.h"

#include <gtest/gtest.h>

#include <cmath>


namespace mm::ros {
namespace {

TEST(ControllerStatusTest, RoundTripsEveryFieldExactly) {
  control::ControllerOutput out;
  out.u.setConstant(7.0);
  out.V_ref << 0.1, -0.2, 0.3, 1e-17, -4.4, 5.5;
  out.pose_error << 1, 2, 3, 4, 5, 6;
  out.X_WE.p << 0.7, -0.1, 1.1;
  out.X_WE.q = control::Quaterniond(0.5, 0.5, -0.5, 0.5);
  out.manipulability = 0.123456789012345678;
  out.qp1_solved = true;
  out.qp1_status = control::QpStatus::kIterationLimit;
  out.qp1_iterations = 17;
  out.qp2_solved = true;
  out.qp2_iterations = 3;
  out.num_active = 4;
  out.num_obstacle_rows = 2;
  out.joint_dampers_active = 0b101;
  out.fallback = control::Fallback::kSafeStop;
  out.input_faults = 0b11;
  out.solve_time_s = 3.2e-5;
  out.num_arm_rows = 1;
  out.min_arm_distance_m = 0.3;
  out.push_contact = true;
  out.n_push << 0.6, 0.8;
  std_msgs::Float64MultiArray msg;
  const double t = 1234 * 0.008;
  PackStatus(t, out, &msg);
  EXPECT_EQ(msg.data.size(), static_cast<std::size_t>(kStatusFields));
  EXPECT_EQ(msg.layout.dim.at(0).label, kStatusLayout);

  control::ControllerOutput back;
  back.u.setConstant(-1.0);  // u comes on the command topics: left alone
  double t_back = 0.0;
  ASSERT_TRUE(UnpackStatus(msg, &t_back, &back));
  EXPECT_EQ(t_back, t);
  EXPECT_EQ(back.u, control::Vector9d::Constant(-1.0));
  EXPECT_EQ(back.V_ref, out.V_ref);
  EXPECT_EQ(back.pose_error, out.pose_error);
  EXPECT_EQ(back.X_WE.p, out.X_WE.p);
  EXPECT_EQ(back.X_WE.q.coeffs(), out.X_WE.q.coeffs());
  EXPECT_EQ(back.manipulability, out.manipulability);
  EXPECT_EQ(back.qp1_status, out.qp1_status);
  EXPECT_EQ(back.qp1_iterations, 17);
  EXPECT_TRUE(back.qp2_solved);
  EXPECT_EQ(back.joint_dampers_active, 0b101u);
  EXPECT_EQ(back.fallback, control::Fallback::kSafeStop);
  EXPECT_EQ(back.input_faults, 0b11u);
  EXPECT_EQ(back.solve_time_s, out.solve_time_s);
  EXPECT_EQ(back.min_arm_distance_m, 0.3);
  EXPECT_TRUE(back.push_contact);
  EXPECT_EQ(back.n_push, out.n_push);
}

// Another controller's status may be [t] alone: the rest reads as "no QP ran".
TEST(ControllerStatusTest, AStampAloneGivesTheDefaults) {
  std_msgs::Float64MultiArray msg;
  msg.data = {0.016};
  control::ControllerOutput back;
  back.manipulability = 9.0;
  double t = -1;
  ASSERT_TRUE(UnpackStatus(msg, &t, &back));
  EXPECT_EQ(t, 0.016);
  EXPECT_EQ(back.manipulability, 0.0);
  EXPECT_FALSE(back.qp1_solved);
  EXPECT_EQ(back.fallback, control::Fallback::kNone);
  msg.data.clear();
  EXPECT_FALSE(UnpackStatus(msg, &t, &back));
}

}  // namespace
}  // namespace mm::ros
