// The speed ladder and the pacer that turns wall time into control ticks.
#include "view/speed.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using mm::view::Speed;
using mm::view::TickPacer;

TEST(Speed, LadderFromAnEighthToMax) {
  Speed s;  // real time
  EXPECT_EQ(s.label(), "x1");
  EXPECT_DOUBLE_EQ(s.factor(), 1.0);
  for (int i = 0; i < 10; ++i) s.Slower();
  EXPECT_EQ(s.label(), "x1/8");
  EXPECT_DOUBLE_EQ(s.factor(), 0.125);
  for (int i = 0; i < 6; ++i) s.Faster();
  EXPECT_EQ(s.label(), "x8");
  s.Faster();
  EXPECT_TRUE(s.max());
  EXPECT_TRUE(std::isinf(s.factor()));
  s.Faster();
  EXPECT_EQ(s.label(), "max");
  EXPECT_EQ(Speed::Parse("1/4").label(), "x1/4");
  EXPECT_THAT([] { Speed::Parse("3"); }, ::testing::Throws<std::invalid_argument>());
}

TEST(TickPacer, KeepsRealTimeOverManyFrames) {
  TickPacer pacer(0.008);
  const Speed real;
  long ticks = 0;
  for (int frame = 0; frame < 600; ++frame) ticks += pacer.Due(1.0 / 60.0, real);  // 10 s
  EXPECT_NEAR(ticks, 1250, 1);
}

TEST(TickPacer, SpeedScalesAndAStallDoesNotRace) {
  TickPacer pacer(0.008);
  EXPECT_EQ(pacer.Due(0.08, Speed::Parse("1/8")), 1);  // 10 ms of simulated time owed
  pacer.Reset();
  EXPECT_EQ(pacer.Due(0.08, Speed::Parse("2")), 20);
  pacer.Reset();
  // A 5 s stall (a stopped debugger) is owed as 0.25 s, not 5 s; a slow 0.2 s frame in full.
  EXPECT_LE(pacer.Due(5.0, Speed()), 32);
  pacer.Reset();
  EXPECT_EQ(pacer.Due(0.2, Speed()), 25);
  EXPECT_EQ(pacer.Due(1.0, Speed::Parse("max")), 0);  // max: the caller's frame budget decides
}

}  // namespace
