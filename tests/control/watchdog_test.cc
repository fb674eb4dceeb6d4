#include "mm/control/watchdog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace mm::control {
namespace {

constexpr double kDt = 0.008;

// A tick at k * dt with every input fresh, and a noisy wrench (a live sensor never repeats).
ControllerInput Fresh(int k) {
  ControllerInput in;
  in.t = k * kDt;
  in.stamp = {in.t, in.t, in.t, in.t};
  in.w_ee[0] = 0.5 * std::sin(k + 1.0);
  return in;
}

TEST(Watchdog, FreshInputsPassThroughUnchanged) {
  InputWatchdog watchdog;
  const Vector9d u = Vector9d::Zero();
  for (int k = 0; k < 50; ++k) {
    ControllerInput in = Fresh(k);
    in.q << 0.01 * k, 0.0, 0.001 * k, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 + 0.001 * k;
    in.w_ee[2] = -10.0 + std::sin(k);  // noise-like: never repeats
    const ControllerInput& out = watchdog.Check(in, u);
    EXPECT_EQ(watchdog.faults(), 0u) << k;
    EXPECT_EQ(out.q, in.q);
    EXPECT_EQ(out.w_ee, in.w_ee);
  }
}

TEST(Watchdog, ACallerThatSetsNoTimesIsNeverFlagged) {
  InputWatchdog watchdog;
  Vector9d u = Vector9d::Constant(0.2);
  for (int k = 0; k < 50; ++k) {
    ControllerInput in;  // t = 0 and stamps 0 every tick, the same q and wrench
    in.w_ee[2] = -5.0;
    watchdog.Check(in, u);
    EXPECT_EQ(watchdog.faults(), 0u) << k;
  }
}

TEST(Watchdog, AStaleBasePoseIsFlaggedAfterItsMaxAgeAndTheOdometryCarriesOn) {
  InputWatchdog watchdog;
  Vector9d u = Vector9d::Zero();
  u[0] = 0.5;  // forward at 0.5 m/s in the base frame
  ControllerInput in = Fresh(0);
  in.q[2] = M_PI / 2;  // facing +y
  watchdog.Check(in, u);
  // The motion capture stops at t = 0; the base keeps moving on its command.
  for (int k = 1; k <= 10; ++k) {
    ControllerInput later = Fresh(k);
    later.stamp.base = 0.0;
    later.q = in.q;
    const ControllerInput& out = watchdog.Check(later, u);
    EXPECT_NEAR(out.q[1], 0.5 * k * kDt, 1e-12) << "dead reckoned";
    EXPECT_NEAR(out.q[0], 0.0, 1e-12);
    const bool stale = k * kDt > watchdog.config().max_age_base_s;
    EXPECT_EQ((watchdog.faults() & kBaseStale) != 0, stale) << k;
  }
  // Tracking comes back after the gap: the first reading is taken as it is.
  ControllerInput back = Fresh(11);
  back.q[1] = 0.3;
  const ControllerInput& out = watchdog.Check(back, u);
  EXPECT_EQ(watchdog.faults(), 0u);
  EXPECT_EQ(out.q[1], 0.3);
}

TEST(Watchdog, APoseThatJumpsIsRejectedUntilItComesBack) {
  InputWatchdog watchdog;
  const Vector9d u = Vector9d::Zero();
  watchdog.Check(Fresh(0), u);
  for (int k = 1; k <= 10; ++k) {
    ControllerInput in = Fresh(k);
    in.q[0] = 0.3;  // 0.3 m in one tick: no base moves at 37 m/s
    const ControllerInput& out = watchdog.Check(in, u);
    EXPECT_TRUE(watchdog.faults() & kBaseJump) << k;
    EXPECT_EQ(out.q[0], 0.0) << "the prediction is used";
    EXPECT_EQ((watchdog.faults() & kBaseStale) != 0, k * kDt > watchdog.config().max_age_base_s);
  }
  ControllerInput back = Fresh(11);
  back.q[0] = 0.001;
  watchdog.Check(back, u);
  EXPECT_EQ(watchdog.faults(), 0u);
  // A yaw jump counts too, modulo 2 pi: a reading that wraps at pi is no jump.
  ControllerInput wrap = Fresh(12);
  wrap.q[0] = 0.001;
  wrap.q[2] = 2.0 * M_PI;
  watchdog.Check(wrap, u);
  EXPECT_EQ(watchdog.faults(), 0u);
}

TEST(Watchdog, AJointThatHoldsWhileCommandedToMoveIsFrozenUntilItMoves) {
  InputWatchdog watchdog;
  Vector9d u = Vector9d::Zero();
  u[4] = 0.2;  // arm joint 2
  const int needed = static_cast<int>(std::ceil(watchdog.config().joint_freeze_s / kDt));
  for (int k = 0; k <= needed + 2; ++k) {
    ControllerInput in = Fresh(k);
    in.q[3] = 0.01 * k;  // joint 1 moves (and is not commanded: no matter)
    watchdog.Check(in, u);
    EXPECT_EQ((watchdog.faults() & kJointFrozen) != 0, k >= needed) << k;
  }
  // Not commanded, a still joint is fine; a reading that changes clears it.
  ControllerInput moved = Fresh(needed + 3);
  moved.q[4] = 1e-4;
  watchdog.Check(moved, Vector9d::Zero());
  EXPECT_EQ(watchdog.faults(), 0u);
}

TEST(Watchdog, ASpikeIsRejectedAndAStepThatPersistsIsAccepted) {
  InputWatchdog watchdog;
  const Vector9d u = Vector9d::Zero();
  double t_ft = 0.0;
  auto Sample = [&](int k, double fz) {
    ControllerInput in = Fresh(k);
    t_ft = in.t;
    in.stamp.wrench = t_ft;
    in.w_ee << 0.01 * k, 0.0, fz, 0.0, 0.0, 0.0;  // never identical
    return in;
  };
  watchdog.Check(Sample(0, -10.0), u);
  const ControllerInput& spiked = watchdog.Check(Sample(1, -110.0), u);  // +100 N in 8 ms
  EXPECT_TRUE(watchdog.faults() & kWrenchSpike);
  EXPECT_EQ(spiked.w_ee[2], -10.0) << "the last plausible sample is held";
  const ControllerInput& after = watchdog.Check(Sample(2, -10.5), u);
  EXPECT_EQ(watchdog.faults(), 0u);
  EXPECT_EQ(after.w_ee[2], -10.5);
  // A step that lasts longer than spike_samples is real.
  const int n = watchdog.config().spike_samples;
  for (int k = 3; k < 3 + n; ++k) {
    watchdog.Check(Sample(k, -160.0), u);
    EXPECT_TRUE(watchdog.faults() & kWrenchSpike) << k;
  }
  const ControllerInput& step = watchdog.Check(Sample(3 + n, -160.0), u);
  EXPECT_EQ(watchdog.faults(), 0u);
  EXPECT_EQ(step.w_ee[2], -160.0);
}

TEST(Watchdog, IdenticalFtSamplesMeanAFrozenSensor) {
  InputWatchdog watchdog;
  const Vector9d u = Vector9d::Zero();
  const int n = watchdog.config().freeze_samples;
  for (int k = 0; k <= n + 1; ++k) {
    ControllerInput in = Fresh(k);
    in.w_ee << 0.3, -0.2, -15.0, 0.01, 0.0, 0.02;  // republished, bit for bit
    watchdog.Check(in, u);
    EXPECT_EQ((watchdog.faults() & kWrenchFrozen) != 0, k >= n) << k;
  }
  // Between two samples (the stamp does not move on) the held value is no evidence.
  WatchdogConfig off;
  off.freeze_samples = 0;
  InputWatchdog no_check(off);
  for (int k = 0; k < 20; ++k) {
    no_check.Check(Fresh(k), u);
    EXPECT_EQ(no_check.faults(), 0u);
  }
}

TEST(Watchdog, OldStampsAreStale) {
  InputWatchdog watchdog;
  const Vector9d u = Vector9d::Zero();
  watchdog.Check(Fresh(0), u);
  ControllerInput in = Fresh(100);  // 0.8 s later
  in.stamp.joints = 0.0;
  in.stamp.wrench = 0.0;
  in.stamp.obstacles = 0.0;
  in.stamp.base = in.t;
  watchdog.Check(in, u);
  EXPECT_EQ(watchdog.faults(), unsigned{kJointsStale | kWrenchStale | kObstaclesStale});
}

TEST(Watchdog, DisabledItChecksNothing) {
  WatchdogConfig config;
  config.enabled = false;
  InputWatchdog watchdog(config);
  watchdog.Check(Fresh(0), Vector9d::Zero());
  ControllerInput in = Fresh(100);
  in.stamp = {};
  in.q[0] = 5.0;
  EXPECT_EQ(watchdog.Check(in, Vector9d::Zero()).q[0], 5.0);
  EXPECT_EQ(watchdog.faults(), 0u);
}

TEST(Watchdog, ABadConfigIsRefusedByName) {
  WatchdogConfig config;
  config.max_age_base_s = 0.0;
  EXPECT_THROW(InputWatchdog{config}, std::invalid_argument);
  config = {};
  config.brake_accel[4] = std::nan("");
  try {
    InputWatchdog watchdog(config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("brake_accel[4]"), std::string::npos) << e.what();
  }
  config = {};
  config.max_age_obstacles_s = std::numeric_limits<double>::infinity();  // off: allowed
  EXPECT_NO_THROW(InputWatchdog{config});
}

TEST(Watchdog, NamesEveryFault) {
  for (int bit = 0; bit < kNumInputFaults; ++bit) EXPECT_NE(InputFaultName(bit), "?") << bit;
  EXPECT_EQ(InputFaultName(kNumInputFaults), "?");
}

}  // namespace
}  // namespace mm::control
