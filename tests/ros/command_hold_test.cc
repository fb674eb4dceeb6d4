// The sim's policy for missing answers (src/ros/command_hold.h), without ROS.
#include "ros/command_hold.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mm::ros {
namespace {

control::ControllerOutput Answer(double u0) {
  control::ControllerOutput out;
  out.u.setConstant(u0);
  out.manipulability = 0.5;
  return out;
}

constexpr double kDt = 0.008;

TEST(CommandHoldTest, OnTimeAnswersPassThrough) {
  CommandHold hold(0.25);
  const control::ControllerOutput a = Answer(0.1);
  const control::ControllerOutput& out = hold.Next(0.0, &a, true, true);
  EXPECT_EQ(out.u, a.u);
  EXPECT_EQ(out.manipulability, 0.5);
  EXPECT_EQ(hold.missing(), 0);
  EXPECT_TRUE(std::isnan(hold.brake_start_s()));
}

TEST(CommandHoldTest, HoldsForTheHoldTimeThenBrakes) {
  CommandHold hold(0.25);
  const control::ControllerOutput a = Answer(0.2);
  hold.Next(0.0, &a, true, true);
  long held = 0;
  double brake_at = -1.0;
  for (int k = 1; k < 100; ++k) {
    const control::ControllerOutput& out = hold.Next(k * kDt, &a, false, false);
    if (out.u.isZero()) {
      brake_at = k * kDt;
      break;
    }
    EXPECT_EQ(out.u, a.u);
    ++held;
  }
  // Ticks 1..31 are within 0.25 s of the answer at 0 (31 * 8 ms = 0.248 s); 32 brakes.
  EXPECT_EQ(held, 31);
  EXPECT_DOUBLE_EQ(brake_at, 32 * kDt);
  EXPECT_DOUBLE_EQ(hold.brake_start_s(), 32 * kDt);
  EXPECT_EQ(hold.missing(), 32);
  EXPECT_EQ(hold.held(), 31);
  EXPECT_EQ(hold.braked(), 1);
}

TEST(CommandHoldTest, NoAnswerYetBrakesAtOnce) {
  CommandHold hold(0.25);
  EXPECT_TRUE(hold.Next(0.0, nullptr, false, false).u.isZero());
  EXPECT_EQ(hold.braked(), 1);
}

// A late answer is what the robot follows, and it restarts the driver's timeout.
TEST(CommandHoldTest, LateAnswersAreFollowedAndRestartTheHold) {
  CommandHold hold(0.25);
  const control::ControllerOutput a = Answer(0.1), b = Answer(0.3);
  hold.Next(0.0, &a, true, true);
  for (int k = 1; k < 200; ++k) {
    const control::ControllerOutput& out = hold.Next(k * kDt, k % 2 ? &b : &a, false, true);
    ASSERT_FALSE(out.u.isZero()) << "braked at tick " << k;
    EXPECT_EQ(out.u, (k % 2 ? b : a).u);
  }
  EXPECT_EQ(hold.braked(), 0);
  EXPECT_EQ(hold.missing(), 199);
}

TEST(CommandHoldTest, RejectsANegativeHold) {
  EXPECT_THROW(CommandHold(-0.1), std::invalid_argument);
  EXPECT_THROW(CommandHold(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace mm::ros
